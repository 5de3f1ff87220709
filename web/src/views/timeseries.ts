// The time series of Figs. 3c–f and 5e–f, drawn with D3 as SVG: φ and θ; φ̇ and θ̇; the torque τ;
// R, Ṙ and v². A vertical cursor follows the animation. With a mouse, hovering reads the values at
// a time in every panel, and dragging across a panel zooms all four to that time window (a
// double-click, or "whole run", goes back). On touch the plots are static, so a swipe scrolls.

import * as d3 from 'd3';
import type { SeriesName } from '../shared/protocol';
import type { TrajectoryBuffer } from '../trajectory/buffer';
import type { SeriesPanel } from '../state/scenes';
import { afterNextPaint } from './next-task';

/** The y axis's widest and narrowest extent (panelLayout): within both ends of the doubles. */
const Y_LIMIT = 1e300;
const Y_SPAN_MIN = 1e-290;

interface Trace {
  series: SeriesName;
  name: string;
  colour: string;
  dash?: boolean;
}

interface Panel {
  id: SeriesPanel;
  title: string;
  yTitle: string;
  traces: Trace[];
}

const BLUE = '#1f5fbf';
const RED = '#c8321e';
/** the text colour of the theme */
const INK = 'currentColor';
/** The comparison B's colour, in the frames (--comparison) and here. */
const COMPARISON_COLOUR = '#9b2d9b';

export const PANELS: readonly Panel[] = [
  {
    id: 'angles',
    title: 'phases (Fig. 3c, 5e)',
    yTitle: 'angle / rad',
    traces: [
      { series: 'phi', name: 'φ (orientation)', colour: BLUE },
      { series: 'theta', name: 'θ (position)', colour: RED },
    ],
  },
  {
    id: 'rates',
    title: 'phase velocities (Fig. 3d)',
    yTitle: 'rate · ω⁻¹',
    traces: [
      { series: 'phi_dot', name: 'φ̇', colour: BLUE },
      { series: 'theta_dot', name: 'θ̇', colour: RED },
    ],
  },
  { id: 'torque', title: 'rototactic torque τ, eq. (4) (Fig. 3e, 5f)', yTitle: 'τ', traces: [{ series: 'torque', name: 'τ', colour: INK }] },
  {
    id: 'radial',
    title: 'R, Ṙ and v² (Fig. 3f)',
    yTitle: '',
    traces: [
      { series: 'r_dot', name: 'Ṙ', colour: INK },
      { series: 'v2', name: 'v²', colour: INK, dash: true },
      { series: 'r', name: 'R', colour: BLUE },
    ],
  },
];

/** A trace as drawn: its legend name, style and samples (the whole run, not thinned). */
export interface Line {
  name: string;
  colour: string;
  dash: boolean;
  width: number;
  t: Float64Array;
  y: Float64Array;
}

interface Margins {
  l: number;
  r: number;
  t: number;
  b: number;
}

/** The type of the plots: the theme's sizes (presentation mode's larger ones too). */
interface Type {
  font: number;
  title: number;
  height: number;
  family: string;
}

function readType(): Type {
  const css = getComputedStyle(document.documentElement);
  const font = parseFloat(css.getPropertyValue('--plot-font')) || 13;
  return {
    font,
    title: parseFloat(css.getPropertyValue('--plot-title-font')) || font + 1,
    height: parseFloat(css.getPropertyValue('--plot-height')) || 220,
    family: css.fontFamily || 'sans-serif',
  };
}

/** Text widths without a layout read: a canvas measures in the plot's font. */
const measurer = typeof document === 'undefined' ? null : document.createElement('canvas').getContext('2d');
function textWidth(text: string, size: number, family: string): number {
  if (!measurer) return text.length * size * 0.6;
  measurer.font = `${size}px ${family}`;
  return measurer.measureText(text).width;
}

/** The legend's rows: entries right-aligned, wrapped to `width`; the first row shares the title's
 *  line when it fits beside it. */
function legendRows(names: string[], type: Type, width: number, titleWidth: number): { rows: { names: string[]; widths: number[] }[]; beside: boolean } {
  const swatch = Math.round(type.font * 1.8);
  const gap = Math.round(type.font * 0.9);
  const entry = (n: string) => swatch + 4 + textWidth(n, type.font, type.family);
  const widths = names.map(entry);
  const total = widths.reduce((a, b) => a + b, 0) + gap * Math.max(0, names.length - 1);
  if (total <= width - titleWidth - 2 * gap) return { rows: [{ names, widths }], beside: true };
  const rows: { names: string[]; widths: number[] }[] = [];
  let row = { names: [] as string[], widths: [] as number[] };
  let used = 0;
  names.forEach((n, i) => {
    const w = widths[i] + (row.names.length > 0 ? gap : 0);
    if (row.names.length > 0 && used + w > width) {
      rows.push(row);
      row = { names: [], widths: [] };
      used = 0;
    }
    row.names.push(n);
    row.widths.push(widths[i]);
    used += widths[i] + (row.names.length > 1 ? gap : 0);
  });
  if (row.names.length > 0) rows.push(row);
  return { rows, beside: false };
}

/** Index of the first sample at or after time `at` (t ascending). */
function lowerBound(t: Float64Array, at: number): number {
  let lo = 0;
  let hi = t.length;
  while (lo < hi) {
    const mid = (lo + hi) >>> 1;
    if (t[mid] < at) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}

/**
 * The SVG path of samples i0..i1 (inclusive), at most four points per pixel column: the first, the
 * lowest, the highest and the last of each column, in time order, so a fast oscillation keeps its
 * envelope (a stride would alias it). A value that is not finite breaks the line.
 */
export function pathOf(line: Line, i0: number, i1: number, x: (v: number) => number, y: (v: number) => number, columns: number): string {
  const out: string[] = [];
  let pen = false;
  const put = (i: number) => {
    const v = line.y[i];
    if (!Number.isFinite(v)) {
      pen = false;
      return;
    }
    out.push(`${pen ? 'L' : 'M'}${x(line.t[i]).toFixed(1)},${y(v).toFixed(1)}`);
    pen = true;
  };
  if (i1 - i0 <= 4 * columns) {
    for (let i = i0; i <= i1; i++) put(i);
    return out.join('');
  }
  const x0 = x(line.t[i0]);
  const span = x(line.t[i1]) - x0 || 1;
  let column = -1;
  let first = -1;
  let lo = -1;
  let hi = -1;
  let last = -1;
  const flush = () => {
    if (first < 0) return;
    for (const i of [...new Set([first, lo, hi, last])].sort((a, b) => a - b)) put(i);
  };
  for (let i = i0; i <= i1; i++) {
    const c = Math.floor(((x(line.t[i]) - x0) / span) * columns);
    const v = line.y[i];
    if (c !== column) {
      flush();
      column = c;
      first = lo = hi = last = i;
    }
    if (!Number.isFinite(v)) {
      // a gap: what came before is drawn, the line breaks, the column starts again after it
      flush();
      put(i);
      first = lo = hi = last = -1;
      column = -1;
      continue;
    }
    if (first < 0) first = lo = hi = i;
    if (v < line.y[lo]) lo = i;
    if (v > line.y[hi]) hi = i;
    last = i;
  }
  flush();
  return out.join('');
}

type SeriesSvg = d3.Selection<SVGSVGElement, null, HTMLDivElement, unknown>;

/** Where everything of a panel goes: its size, margins, scales and ticks, and its legend's rows. */
interface PanelLayout {
  w: number;
  h: number;
  m: Margins;
  x: d3.ScaleLinear<number, number>;
  y: d3.ScaleLinear<number, number>;
  xTicks: number;
  yValues: number[];
  yFormat: (v: d3.NumberValue) => string;
  /** the gap between a tick and its label */
  pad: number;
  /** the title's line (and half a label under it) */
  titleRow: number;
  legend: ReturnType<typeof legendRows>;
  /** the height of a legend row under the title */
  row: number;
  /** each trace's samples inside the time window */
  ranges: (readonly [number, number])[];
}

/** Lay panel `p` out in a box of w × h px over the time window: the margins hold the title and
 *  the legend above, the x labels and title below, the widest y label and the y title left. */
function panelLayout(p: Panel, lines: Line[], [t0, t1]: readonly [number, number], { w, h }: { w: number; h: number }, type: Type): PanelLayout {
  const { font, title } = type;
  const titleWidth = textWidth(p.title, title, type.family);
  const legend = legendRows(
    lines.map((l) => l.name),
    type,
    w - 16,
    titleWidth + 8,
  );
  const row = Math.round(font * 1.35);
  // the title's line, and half a label under it: the top y label is centred on the plot's top
  const titleRow = Math.ceil(1.3 * title + 0.6 * font + 2);
  const top = titleRow + (legend.beside ? 0 : legend.rows.length * row);
  // the x labels (a 6 px tick, a gap, a line of type) and the x title's line under them, apart
  const pad = Math.round(font * 0.4);
  const bottom = Math.ceil(6 + pad + 1.15 * font + 1.2 * title);
  // y: the extent of what is on screen, A and B
  let lo = Infinity;
  let hi = -Infinity;
  const ranges = lines.map((l) => {
    const i0 = Math.max(0, lowerBound(l.t, t0) - 1);
    const i1 = Math.min(l.t.length - 1, lowerBound(l.t, t1));
    for (let i = i0; i <= i1; i++) {
      const v = l.y[i];
      if (v < lo) lo = v;
      if (v > hi) hi = v;
    }
    return [i0, i1] as const;
  });
  if (!(lo <= hi)) [lo, hi] = [-1, 1];
  if (lo === hi) [lo, hi] = [lo - (Math.abs(lo) || 1) * 0.1, hi + (Math.abs(hi) || 1) * 0.1];
  // d3 steps its ticks in powers of ten, which stop at the ends of the doubles: a span of
  // subnormal numbers (m = 1e-300 gives torques near 1e-310) or one past 1e308 asked it for an
  // array of no length, and the panels after this one were never drawn
  [lo, hi] = [Math.max(lo, -Y_LIMIT), Math.min(hi, Y_LIMIT)];
  if (hi - lo < Y_SPAN_MIN) [lo, hi] = [(lo + hi) / 2 - Y_SPAN_MIN, (lo + hi) / 2 + Y_SPAN_MIN];
  const yTicks = Math.max(2, Math.floor((h - top - bottom) / (font * 1.9)));
  const y = d3
    .scaleLinear()
    .domain([lo, hi])
    .nice(yTicks)
    .range([h - bottom, top]);
  // as many y labels as fit apart: d3's count is a hint, so a low plot drops every other one
  let yValues = y.ticks(yTicks);
  while (yValues.length > 2 && (yValues.length - 1) * font * 1.3 > h - top - bottom) yValues = yValues.filter((_, i) => i % 2 === 0);
  // the left margin holds the widest y label and the y title beside it, apart
  // ticks far from 1 (a torque of 1e-300, a speed past 1e7) in powers of ten, not in dozens of digits
  const [d0, d1] = y.domain();
  const far = Math.max(Math.abs(d0), Math.abs(d1)) >= 1e7 || d1 - d0 < 1e-4;
  const yFormat = y.tickFormat(yTicks, far ? '~e' : undefined);
  const labels = Math.max(...yValues.map((v) => textWidth(yFormat(v), font, type.family)), font);
  // the right margin holds half the last x label, which is centred on its tick
  const x = d3.scaleLinear().domain([t0, t1]);
  const xTicks = Math.max(2, Math.floor((w - 3 * font - labels) / (font * 5.5)));
  const lastTick = x.ticks(xTicks).at(-1) ?? t1;
  const r = Math.max(12, Math.ceil(textWidth(x.tickFormat(xTicks)(lastTick), font, type.family) / 2 + 4));
  const m: Margins = { l: Math.ceil(6 + pad + labels + (p.yTitle ? title * 1.5 : 4)), r, t: top, b: bottom };
  x.range([m.l, w - m.r]);
  return { w, h, m, x, y, xTicks, yValues, yFormat, pad, titleRow, legend, row, ranges };
}

/** The grid, then the axes with their ticks. */
function drawAxes(svg: SeriesSvg, { w, h, m, x, y, xTicks, yValues, yFormat, pad }: PanelLayout, font: number): void {
  const grid = (axis: d3.Axis<d3.NumberValue>, at: string, across: number) =>
    svg
      .append('g')
      .attr('class', 'series-gridlines')
      .attr('transform', at)
      .call(axis.tickSize(-Math.max(0, across)).tickFormat(() => ''))
      .call((g) => g.select('.domain').remove());
  grid(d3.axisBottom(x).ticks(xTicks), `translate(0,${h - m.b})`, h - m.t - m.b);
  grid(d3.axisLeft(y).tickValues(yValues), `translate(${m.l},0)`, w - m.l - m.r);
  svg
    .append('g')
    .attr('class', 'axis axis-x')
    .attr('transform', `translate(0,${h - m.b})`)
    .call(d3.axisBottom(x).ticks(xTicks).tickSizeOuter(0).tickPadding(pad))
    .attr('font-size', font)
    .attr('font-family', null);
  svg
    .append('g')
    .attr('class', 'axis axis-y')
    .attr('transform', `translate(${m.l},0)`)
    .call(d3.axisLeft(y).tickValues(yValues).tickFormat(yFormat).tickSizeOuter(0).tickPadding(pad))
    .attr('font-size', font)
    .attr('font-family', null);
}

/** The traces, clipped to the plot (`clip`: the clip path's id, one per panel). */
function drawTraces(svg: SeriesSvg, { w, h, m, x, y, ranges }: PanelLayout, lines: Line[], clip: string): void {
  svg
    .append('defs')
    .append('clipPath')
    .attr('id', clip)
    .append('rect')
    .attr('x', m.l)
    .attr('y', m.t)
    .attr('width', Math.max(0, w - m.l - m.r))
    .attr('height', Math.max(0, h - m.t - m.b));
  const columns = Math.max(1, Math.round(w - m.l - m.r));
  const traces = svg.append('g').attr('class', 'series-traces').attr('clip-path', `url(#${clip})`);
  lines.forEach((l, i) => {
    traces
      .append('path')
      .attr('class', 'series-trace')
      .attr('data-trace', l.name)
      .attr('fill', 'none')
      .attr('stroke', l.colour)
      .attr('stroke-width', l.width)
      .attr('stroke-dasharray', l.dash ? '5 3' : null)
      .attr('d', pathOf(l, ranges[i][0], ranges[i][1], x, y, columns));
  });
}

/** The panel's title and the axis titles. */
function drawTitles(svg: SeriesSvg, { w, h, m, titleRow }: PanelLayout, p: Panel, type: Type): void {
  const { title } = type;
  svg
    .append('text')
    .attr('class', 'series-title')
    .attr('x', 8)
    .attr('y', Math.round(title * 1.05))
    .attr('font-size', title)
    .text(p.title);
  svg
    .append('text')
    .attr('class', 'axis-label axis-label-x')
    .attr('x', (m.l + w - m.r) / 2)
    .attr('y', h - Math.round(title * 0.25))
    .attr('text-anchor', 'middle')
    .attr('font-size', title)
    .text('t  (1/ω)');
  if (!p.yTitle) return;
  // centred on the plot; on a low plot moved down, clear of the title's line
  const half = textWidth(p.yTitle, title, type.family) / 2;
  const centre = Math.max((m.t + h - m.b) / 2, titleRow + half + 2);
  svg
    .append('text')
    .attr('class', 'axis-label axis-label-y')
    .attr('transform', `translate(${Math.round(title * 0.95)},${Math.min(centre, h - half - 2)}) rotate(-90)`)
    .attr('text-anchor', 'middle')
    .attr('font-size', title)
    .text(p.yTitle);
}

/** The legend: a line sample and the name of each trace, right-aligned, beside the title or in
 *  rows under it. */
function drawLegend(svg: SeriesSvg, { w, m, legend, titleRow, row }: PanelLayout, lines: Line[], type: Type): void {
  const { font, title } = type;
  const swatch = Math.round(font * 1.8);
  const gap = Math.round(font * 0.9);
  const g = svg.append('g').attr('class', 'series-legend');
  legend.rows.forEach((r, ri) => {
    const baseline = legend.beside ? Math.round(title * 1.05) : titleRow + ri * row + Math.round(font * 0.2);
    // right-aligned: the lefts from the right edge, then the entries in reading order
    const lefts: number[] = [];
    let right = w - m.r;
    for (let j = r.names.length - 1; j >= 0; j--) {
      lefts[j] = right - r.widths[j];
      right = lefts[j] - gap;
    }
    for (const [j, left] of lefts.entries()) {
      const l = lines.find((line) => line.name === r.names[j])!;
      const mid = baseline - font * 0.35;
      g.append('line')
        .attr('x1', left)
        .attr('x2', left + swatch)
        .attr('y1', mid)
        .attr('y2', mid)
        .attr('stroke', l.colour)
        .attr('stroke-width', Math.max(2, l.width))
        .attr('stroke-dasharray', l.dash ? '5 3' : null);
      g.append('text')
        .attr('class', 'series-legend-name')
        .attr('x', left + swatch + 4)
        .attr('y', baseline)
        .attr('font-size', font)
        .text(r.names[j]);
    }
  });
}

export class TimeSeriesView {
  private divs: HTMLDivElement[] = [];
  private cursors: HTMLDivElement[] = [];
  private tips: HTMLDivElement[] = [];
  private unzoom: HTMLButtonElement[] = [];
  private cursor = 0;
  private tMax = 1;
  /** the time window on screen: [0, T], or what a drag chose */
  private window: [number, number] | null = null;
  private buffer: TrajectoryBuffer | null = null;
  private comparison: TrajectoryBuffer | null = null;
  /** each panel's geometry as last drawn: the cursor and the hover are placed from it, never read
   *  from the layout in the animation's frames */
  private drawn: { w: number; h: number; m: Margins; x: d3.ScaleLinear<number, number> | null }[] = [];
  /** the newest draw: an older one still yielding between its panels stops */
  private generation = 0;
  private readonly mouse = typeof matchMedia === 'undefined' || !matchMedia('(pointer: coarse)').matches;

  constructor(container: HTMLElement) {
    for (const p of PANELS) {
      const fig = document.createElement('figure');
      fig.className = 'series';
      fig.setAttribute('role', 'group');
      const div = document.createElement('div');
      div.className = 'series-plot';
      div.dataset.panel = p.id;
      // the animation cursor is a plain element over the plot: moving it redraws nothing
      const cursor = document.createElement('div');
      cursor.className = 'series-cursor';
      cursor.setAttribute('aria-hidden', 'true');
      const tip = document.createElement('div');
      tip.className = 'series-tip';
      tip.hidden = true;
      const unzoom = document.createElement('button');
      unzoom.type = 'button';
      unzoom.className = 'series-unzoom';
      unzoom.textContent = 'whole run';
      unzoom.title = 'Show t from 0 to T again (or double-click the plot)';
      unzoom.hidden = true;
      unzoom.addEventListener('click', () => this.zoom(null));
      fig.append(div, cursor, tip, unzoom);
      container.appendChild(fig);
      this.divs.push(div);
      this.cursors.push(cursor);
      this.tips.push(tip);
      this.unzoom.push(unzoom);
      this.drawn.push({ w: 0, h: 0, m: { l: 0, r: 0, t: 0, b: 0 }, x: null });
    }
    // a new size (the window, presentation mode, a scene's slide) redraws the plots, one per frame
    let size = '';
    new ResizeObserver(() => {
      const now = `${container.clientWidth}×${container.clientHeight}`;
      if (now === size || !this.buffer) return;
      size = now;
      this.busyWhile(this.redraw());
    }).observe(container);
  }

  private redrawing = 0;
  /** Told when a redraw of its own (a resize, a zoom) starts and ends (the page's busy state). */
  onBusy: (busy: boolean) => void = () => {};

  private busyWhile(work: Promise<unknown>): void {
    if (this.redrawing++ === 0) this.onBusy(true);
    void work.finally(() => {
      if (--this.redrawing === 0) this.onBusy(false);
    });
  }

  /** The traces of panel `p`: the run's, then the comparison B's over them, dashed in B's colour. */
  private lines(p: Panel): Line[] {
    const lines: Line[] = [];
    const b = this.buffer;
    if (b) {
      const t = b.column('t');
      for (const tr of p.traces) lines.push({ name: tr.name, colour: tr.colour, dash: tr.dash ?? false, width: 1.6, t, y: b.column(tr.series) });
    }
    const c = this.comparison;
    if (c) {
      const t = c.column('t');
      for (const tr of p.traces) lines.push({ name: `${tr.name} (B)`, colour: COMPARISON_COLOUR, dash: true, width: 1.4, t, y: c.column(tr.series) });
    }
    return lines;
  }

  /** Draw panel k at its box's size, over the time window: its layout, then the axes, the
   *  traces, the titles and the legend. */
  private drawPanel(k: number, type: Type): void {
    const p = PANELS[k];
    const div = this.divs[k];
    const lines = this.lines(p);
    const window = this.window ?? [0, this.tMax];
    // a hidden panel (a scene without the series) is drawn when it shows: the resize redraws it
    if (div.clientWidth === 0) return;
    // the box's size: the theme's --plot-height, or what a slide leaves for the panel
    const box = { w: Math.max(160, div.clientWidth), h: div.clientHeight || type.height };
    const layout = panelLayout(p, lines, window, box, type);
    const { w, h, m, x } = layout;
    this.drawn[k] = { w, h, m, x };

    const svg = d3.select(div).selectAll<SVGSVGElement, null>('svg').data([null]).join('svg');
    svg.attr('width', w).attr('height', h).attr('class', 'series-svg').attr('font-size', type.font).attr('font-family', type.family);
    svg.selectAll('*').remove();
    drawAxes(svg, layout, type.font);
    drawTraces(svg, layout, lines, `series-clip-${p.id}`);
    drawTitles(svg, layout, p, type);
    drawLegend(svg, layout, lines, type);
    if (this.mouse && w - m.l - m.r > 4 && h - m.t - m.b > 4) this.interact(svg, k, x, m, w, h);
    const n = this.buffer?.length ?? 0;
    div.dataset.points = String(n);
    div.dataset.traces = lines.map((l) => l.name).join('|');
    const [t0, t1] = window;
    div.parentElement!.setAttribute(
      'aria-label',
      `${p.title}: ${p.traces.map((tr) => tr.name).join(', ')} against t from ${+t0.toPrecision(4)} to ${+t1.toPrecision(4)}, ${n} samples`,
    );
    this.unzoom[k].hidden = this.window === null;
  }

  /** Hover and zoom, with a mouse: a line and the values at the time under the pointer; a drag
   *  across the plot zooms every panel to its time window, a double-click goes back. */
  private interact(svg: SeriesSvg, k: number, x: d3.ScaleLinear<number, number>, m: Margins, w: number, h: number): void {
    const hover = svg
      .append('line')
      .attr('class', 'series-hover')
      .attr('y1', m.t)
      .attr('y2', h - m.b)
      .attr('visibility', 'hidden');
    const brush = d3
      .brushX<null>()
      .extent([
        [m.l, m.t],
        [w - m.r, h - m.b],
      ])
      .on('end', (event: d3.D3BrushEvent<null>) => {
        if (!event.selection || !event.sourceEvent) return;
        const [a, b] = event.selection as [number, number];
        g.call(brush.clear);
        if (b - a >= 4) this.zoom([x.invert(a), x.invert(b)]);
      });
    const g = svg.append('g').attr('class', 'series-brush').call(brush);
    g.on('dblclick', () => this.zoom(null));
    g.on('pointermove', (e: PointerEvent) => {
      const [px] = d3.pointer(e, svg.node());
      this.hoverAt(x.invert(px), k, px);
      hover.attr('x1', px).attr('x2', px).attr('visibility', 'visible');
    });
    g.on('pointerleave', () => {
      hover.attr('visibility', 'hidden');
      this.hoverAt(null, k, 0);
    });
  }

  /** The values at time `t` in panel k's tip (null: hide it). */
  private hoverAt(t: number | null, k: number, px: number): void {
    const tip = this.tips[k];
    if (t === null || !this.buffer) {
      tip.hidden = true;
      return;
    }
    const rows: string[] = [];
    const lines = this.lines(PANELS[k]);
    let at = t;
    for (const l of lines) {
      const i = Math.min(l.t.length - 1, lowerBound(l.t, t));
      if (i < 0 || l.t.length === 0) continue;
      if (rows.length === 0) at = l.t[i];
      rows.push(`${l.name} = ${+l.y[i].toPrecision(4)}`);
    }
    tip.textContent = [`t = ${+at.toPrecision(5)}`, ...rows].join('\n');
    tip.hidden = false;
    const d = this.drawn[k];
    // beside the pointer, on the side with more room
    const left = px < d.w / 2;
    tip.style.left = left ? `${px + 10}px` : '';
    tip.style.right = left ? '' : `${d.w - px + 10}px`;
    tip.style.top = `${d.m.t + 4}px`;
  }

  /** Zoom every panel to the time window (null: the whole run), at least `narrowest` wide. */
  private zoom(window: [number, number] | null): void {
    this.window = window && this.narrowest(window);
    for (const tip of this.tips) tip.hidden = true;
    this.busyWhile(this.redraw());
  }

  /** A window at least four samples wide (and far wider than the rounding of its ends): drags
   *  within drags narrowed it by a hundred each, until its ends were one rounding apart and the
   *  axis asked d3 for more ticks than an array can hold. */
  private narrowest([a, b]: [number, number]): [number, number] {
    const t = this.buffer?.column('t');
    const spacing = t && t.length > 1 ? (t[t.length - 1] - t[0]) / (t.length - 1) : this.tMax / 1000;
    const min = Math.max(4 * spacing, 1e-9 * Math.max(1, Math.abs(a), Math.abs(b)));
    if (b - a >= min) return [a, b];
    const c = (a + b) / 2;
    return [c - min / 2, c + min / 2];
  }

  /** Draw the four panels, one per frame after the next paint (what the person changed shows
   *  first); a newer draw stops an older one between panels. */
  private redraw(): Promise<void> {
    const generation = ++this.generation;
    const run = async () => {
      let type: Type | null = null;
      for (let k = 0; k < PANELS.length; k++) {
        await afterNextPaint();
        if (generation !== this.generation) return;
        type ??= readType(); // a change of theme or mode after this starts a newer draw
        this.drawPanel(k, type);
      }
      this.placeCursors();
    };
    return run();
  }

  /** Redraw every panel from the buffer; resolves when all four are drawn. */
  update(buffer: TrajectoryBuffer, tMax: number, comparison: TrajectoryBuffer | null = null): Promise<unknown> {
    // a new run (another T, or a new start) shows all of it
    if (this.window && tMax !== this.tMax) this.window = null;
    this.buffer = buffer;
    this.comparison = comparison;
    this.tMax = tMax;
    return this.redraw();
  }

  /** Move the cursor to time t. */
  setCursor(t: number): void {
    this.cursor = t;
    this.placeCursors();
  }

  /** The cursors are layers of their own, moved by a transform: a frame of the animation lays
   *  nothing out and paints nothing (moved by `left`, each frame had the raster threads draw the
   *  panels' traces under both places again: 0.6 s of CPU a second at T = 10⁴, 2026-12-25). */
  private placeCursors(): void {
    for (let k = 0; k < this.divs.length; k++) {
      const { m, x, h } = this.drawn[k];
      const c = this.cursors[k];
      if (!x) continue;
      const [a, b] = x.domain();
      const inside = this.cursor >= a && this.cursor <= b;
      const visibility = inside ? '' : 'hidden';
      if (c.style.visibility !== visibility) c.style.visibility = visibility;
      c.style.transform = `translateX(${x(Math.min(b, Math.max(a, this.cursor))).toFixed(1)}px)`;
      const top = `${m.t}px`;
      const height = `${Math.max(0, h - m.t - m.b)}px`;
      if (c.style.top !== top) c.style.top = top;
      if (c.style.height !== height) c.style.height = height;
    }
  }
}
