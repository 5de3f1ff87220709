// What a person at the back of a hall can read, measured in the page: the type sizes of every
// visible tick and title, text that runs out of its figure or its box, and labels that overprint
// one another.
import type { Page } from 'playwright-core';

export interface Legibility {
  /** the smallest visible label (tick, annotation) and title, in px (Infinity when there is none) */
  smallestTick: number;
  smallestTitle: number;
  /** texts that leave their figure, or their HTML box */
  clipped: string[];
  /** pairs of labels in one figure whose boxes intersect */
  overprinted: string[];
}

/** Measure the visible views inside `scope` (a selector). */
export function legibility(page: Page, scope = '.views'): Promise<Legibility> {
  return page.evaluate((root) => {
    // labels (ticks, Plotly's annotations such as the m* lines) and titles
    const TICK = '.tick text, .xtick text, .ytick text, .y2tick text, .y3tick text, .annotation-text, .ensemble-mark-label';
    const TITLE = '.map-title, .axis-label, .frame-title, .ensemble-title, .series-title, .gtitle, .xtitle, .ytitle, .y2title, .y3title';
    const visible = (e: Element) => {
      const r = e.getBoundingClientRect();
      return r.width > 0 && r.height > 0 && (e as HTMLElement).closest('[hidden]') === null && getComputedStyle(e).visibility !== 'hidden';
    };
    const name = (e: Element) => `${e.closest('[id]')?.id ?? '?'}:"${(e.textContent ?? '').trim().slice(0, 30)}"`;
    const scopeEl = document.querySelector(root)!;
    const texts = [...scopeEl.querySelectorAll('svg text')].filter(visible).filter((e) => (e.textContent ?? '').trim() !== '');
    // the size on screen: the CSS size times the scale of the text's SVG user units (a viewBox)
    const onScreen = (e: Element) => {
      const ctm = (e as SVGGraphicsElement).getScreenCTM?.();
      return parseFloat(getComputedStyle(e).fontSize) * (ctm ? Math.hypot(ctm.a, ctm.b) : 1);
    };
    const sizes = (sel: string) => texts.filter((e) => e.matches(sel)).map(onScreen);
    const clipped: string[] = [];
    const overprinted: string[] = [];
    const bySvg = new Map<Element, DOMRect[]>();
    const named = new Map<DOMRect, string>();
    for (const t of texts) {
      // the outermost svg of the figure: Plotly nests its layers
      let svg: Element = t.closest('svg')!;
      while (svg.parentElement?.closest('svg')) svg = svg.parentElement.closest('svg')!;
      const figure = (
        svg.parentElement?.closest('.frame, .phasemap-plot, .portrait-plot, .accuracy-plot, .series-plot, .js-plotly-plot') ?? svg
      ).getBoundingClientRect();
      const r = t.getBoundingClientRect();
      if (r.left < figure.left - 1 || r.right > figure.right + 1 || r.top < figure.top - 1 || r.bottom > figure.bottom + 1) clipped.push(name(t));
      const list = bySvg.get(svg) ?? [];
      list.push(r);
      named.set(r, name(t));
      bySvg.set(svg, list);
    }
    for (const list of bySvg.values()) {
      for (const [i, a] of list.entries()) {
        for (const b of list.slice(i + 1)) {
          // 1 px of slack: glyph boxes of neighbouring ticks touch
          const apart = a.right <= b.left + 1 || b.right <= a.left + 1 || a.bottom <= b.top + 1 || b.bottom <= a.top + 1;
          if (!apart) overprinted.push(`${named.get(a)} × ${named.get(b)}`);
        }
      }
    }
    for (const e of scopeEl.querySelectorAll('h2, p, .param-strip, .scene-card button')) {
      if (visible(e) && e.scrollWidth > e.clientWidth + 1) clipped.push(`${name(e)} ${e.scrollWidth} > ${e.clientWidth}`);
    }
    return {
      smallestTick: Math.min(...sizes(TICK)),
      smallestTitle: Math.min(...sizes(TITLE)),
      clipped,
      overprinted,
    };
  }, scope);
}
