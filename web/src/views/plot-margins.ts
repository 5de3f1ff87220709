// The margins of a plot with axes, for the page's type and for presentation mode's larger type,
// and the placing of the plot's title and axis titles in them: one mechanism for the frames, the
// phase diagrams and the phase portrait.

import type * as d3 from 'd3';

export interface Margins {
  top: number;
  right: number;
  bottom: number;
  left: number;
  /** the x-axis title's baseline, up from the bottom edge */
  labelX: number;
  /** the y-axis title's centre, in from the left edge */
  labelY: number;
}

/** The margins for the current mode: presentation mode (`pres=1`) or the page's own. */
export function marginsFor<M extends Margins>(normal: M, pres: M): M {
  return document.documentElement.dataset.pres === '1' ? pres : normal;
}

/** The gap between the x axis and its labels: in presentation mode the labels sit below the
 *  lowest y label, so the two first labels at the corner never overprint. */
export function xTickPadding(): number {
  return document.documentElement.dataset.pres === '1' ? 15 : 3;
}

/** Place `.map-title`, `.axis-label-x` and `.axis-label-y` of a w × h plot with margins m. */
export function placeTitles(svg: d3.Selection<SVGSVGElement, unknown, null, undefined>, m: Margins, w: number, h: number): void {
  svg
    .select('.axis-label-x')
    .attr('x', (m.left + w - m.right) / 2)
    .attr('y', h - m.labelX);
  svg.select('.axis-label-y').attr('transform', `translate(${m.labelY},${(m.top + h - m.bottom) / 2}) rotate(-90)`);
  // the title starts over the plot, or as far left as it must to end inside the figure; shifted
  // over the y axis's labels it is lifted clear of the top one
  const title = svg.select<SVGTextElement>('.map-title');
  const node = title.node();
  const width = node?.textContent ? node.getComputedTextLength() : 0;
  const x = Math.max(2, Math.min(m.left, w - width - 2));
  const size = node ? parseFloat(getComputedStyle(node).fontSize) || 14 : 14;
  title.attr('x', x).attr('y', m.top - (x < m.left ? Math.max(10, size * 0.8) : 10));
}
