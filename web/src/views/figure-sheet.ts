// A figure laid out like the paper's: panels (a), (b), … in rows and columns, each with its
// axes, drawn from data (not from the screen, whose layout depends on the window), and a caption
// of the parameters under them. One standalone SVG document; `sheetPng` rasterises it.

import * as d3 from 'd3';
import { gridPath } from './grid-projection';
import { contourLines } from '../shared/contour-lines';

/** The event a figure gets before it is exported: a view that draws only near the screen
 *  (the phase portrait) draws then. */
export const BEFORE_SNAPSHOT = 'before-snapshot';

export interface SheetLine {
  x: ArrayLike<number>;
  y: ArrayLike<number>;
  colour: string;
  label?: string;
  dash?: string;
}

interface PanelBase {
  title: string;
  xLabel: string;
  yLabel: string;
}

/** Curves over x; `equal`: one unit is as long on both axes (a trajectory in the plane). */
export interface LinePanel extends PanelBase {
  kind: 'lines';
  lines: SheetLine[];
  equal?: boolean;
  /** open circles: the start (green) and the end (red), as in the paper */
  marks?: { x: number; y: number; colour: string }[];
  /** dashed vertical lines at these x (the transitions m*) */
  vlines?: number[];
}

/** A map of cells (row 0 at the bottom) over the given extents, with optional contour lines. */
export interface MapPanel extends PanelBase {
  kind: 'map';
  cols: number;
  rows: number;
  xDomain: [number, number];
  yDomain: [number, number];
  /** the colour of cell k (row-major) */
  colour: (k: number) => readonly [number, number, number];
  contours?: { values: ArrayLike<number>; levels: number[]; colour: string; width?: number }[];
  legend?: { colour: string; label: string }[];
  /** a colour bar beside the map: colour(v) for v from 0 to max, ticks as `format` writes them */
  colourBar?: { colour: (v: number) => string; max: number; format: (v: number) => string };
}

export type SheetPanel = LinePanel | MapPanel;

/** A panel's size: a figure of one panel gets a larger one. */
const PANEL = { w: 320, h: 250 };
const SINGLE = { w: 560, h: 430 };
const MARGIN = { top: 26, right: 12, bottom: 40, left: 58 };
/** room for a colour bar at the right of a map */
const BAR_ROOM = 56;
const CAPTION_LINE = 15;
const FONT = 'Helvetica, Arial, sans-serif';

/** Lines of at most `width` characters, broken at spaces. */
function wrap(text: string, width = 118): string[] {
  const out: string[] = [];
  let line = '';
  for (const word of text.split(' ')) {
    if (line && line.length + 1 + word.length > width) {
      out.push(line);
      line = word;
    } else line = line ? `${line} ${word}` : word;
  }
  if (line) out.push(line);
  return out;
}

function extent(values: Iterable<number>): [number, number] {
  let lo = Infinity;
  let hi = -Infinity;
  for (const v of values) {
    if (!Number.isFinite(v)) continue;
    if (v < lo) lo = v;
    if (v > hi) hi = v;
  }
  if (lo > hi) return [0, 1];
  if (lo === hi) return [lo - 1, hi + 1];
  return [lo, hi];
}

function drawLines(g: d3.Selection<SVGGElement, unknown, null, undefined>, p: LinePanel, w: number, h: number, id: string) {
  let xd = extent(p.lines.flatMap((l) => Array.from(l.x)));
  let yd = extent(p.lines.flatMap((l) => Array.from(l.y)));
  if (p.equal) {
    // the same scale on both axes, centred on the data
    const span = Math.max((xd[1] - xd[0]) / w, (yd[1] - yd[0]) / h);
    const cx = (xd[0] + xd[1]) / 2;
    const cy = (yd[0] + yd[1]) / 2;
    xd = [cx - (span * w) / 2, cx + (span * w) / 2];
    yd = [cy - (span * h) / 2, cy + (span * h) / 2];
  }
  const x = d3.scaleLinear().domain(xd).range([0, w]);
  const y = d3.scaleLinear().domain(yd).range([h, 0]);
  if (!p.equal) {
    x.nice();
    y.nice();
  }
  axes(g, x, y, w, h);
  const clip = `clip-${id}`;
  g.append('clipPath').attr('id', clip).append('rect').attr('width', w).attr('height', h);
  const body = g.append('g').attr('clip-path', `url(#${clip})`);
  for (const l of p.lines) {
    const pts: [number, number][] = [];
    for (let i = 0; i < l.x.length; i++) if (Number.isFinite(l.x[i]) && Number.isFinite(l.y[i])) pts.push([x(l.x[i]), y(l.y[i])]);
    body
      .append('path')
      .attr('d', d3.line()(pts) ?? '')
      .attr('fill', 'none')
      .attr('stroke', l.colour)
      .attr('stroke-width', 1.2)
      .attr('stroke-dasharray', l.dash ?? null);
  }
  for (const v of p.vlines ?? [])
    body.append('line').attr('x1', x(v)).attr('x2', x(v)).attr('y1', 0).attr('y2', h).attr('stroke', '#555').attr('stroke-dasharray', '3 3');
  for (const m of p.marks ?? [])
    body.append('circle').attr('cx', x(m.x)).attr('cy', y(m.y)).attr('r', 4).attr('fill', 'none').attr('stroke', m.colour).attr('stroke-width', 1.5);
  const labelled = p.lines.filter((l) => l.label);
  labelled.forEach((l, i) => {
    const row = g.append('g').attr('transform', `translate(${w - 6},${12 + i * 13})`);
    row
      .append('line')
      .attr('x1', -44)
      .attr('x2', -30)
      .attr('y1', -4)
      .attr('y2', -4)
      .attr('stroke', l.colour)
      .attr('stroke-width', 2)
      .attr('stroke-dasharray', l.dash ?? null);
    row
      .append('text')
      .attr('x', -26)
      .attr('y', 0)
      .attr('font-size', 10)
      .text(l.label ?? '');
  });
}

function drawMap(g: d3.Selection<SVGGElement, unknown, null, undefined>, p: MapPanel, w: number, h: number) {
  const x = d3.scaleLinear().domain(p.xDomain).range([0, w]);
  const y = d3.scaleLinear().domain(p.yDomain).range([h, 0]);
  const canvas = document.createElement('canvas');
  canvas.width = p.cols;
  canvas.height = p.rows;
  const ctx = canvas.getContext('2d');
  if (ctx) {
    const img = ctx.createImageData(p.cols, p.rows);
    for (let row = 0; row < p.rows; row++) {
      for (let col = 0; col < p.cols; col++) {
        const [r, gg, b] = p.colour(row * p.cols + col);
        // row 0 is the bottom of the map, the last line of the image
        const o = 4 * ((p.rows - 1 - row) * p.cols + col);
        img.data[o] = r;
        img.data[o + 1] = gg;
        img.data[o + 2] = b;
        img.data[o + 3] = 255;
      }
    }
    ctx.putImageData(img, 0, 0);
  }
  g.append('image')
    .attr('href', canvas.toDataURL('image/png'))
    .attr('width', w)
    .attr('height', h)
    .attr('preserveAspectRatio', 'none')
    .attr('style', 'image-rendering:pixelated');
  const path = gridPath(p.cols, p.rows, [0, w], [h, 0]);
  for (const c of p.contours ?? []) {
    for (const level of c.levels)
      g.append('path')
        .attr('d', path(contourLines(c.values, p.cols, p.rows, level)) ?? '')
        .attr('fill', 'none')
        .attr('stroke', c.colour)
        .attr('stroke-width', c.width ?? 1);
  }
  axes(g, x, y, w, h);
  if (p.colourBar) colourBar(g, p.colourBar, w, h);
  // the legend at the right of the panel's title line
  const legend = p.legend ?? [];
  legend.forEach((l, i) => {
    const row = g.append('g').attr('transform', `translate(${w - (legend.length - i) * 78},${-8})`);
    row.append('rect').attr('width', 9).attr('height', 9).attr('y', -8).attr('fill', l.colour).attr('stroke', '#333').attr('stroke-width', 0.5);
    row.append('text').attr('x', 12).attr('font-size', 10).text(l.label);
  });
}

function colourBar(g: d3.Selection<SVGGElement, unknown, null, undefined>, bar: NonNullable<MapPanel['colourBar']>, w: number, h: number) {
  const steps = 32;
  const y = d3.scaleLinear().domain([0, bar.max]).range([h, 0]);
  const box = g.append('g').attr('transform', `translate(${w + 10},0)`);
  for (let i = 0; i < steps; i++) {
    const v0 = (bar.max * i) / steps;
    box
      .append('rect')
      .attr('y', y((bar.max * (i + 1)) / steps))
      .attr('width', 12)
      .attr('height', h / steps + 0.5)
      .attr('fill', bar.colour(v0 + bar.max / steps / 2));
  }
  box.append('rect').attr('width', 12).attr('height', h).attr('fill', 'none').attr('stroke', '#333').attr('stroke-width', 0.8);
  box
    .append('g')
    .attr('transform', 'translate(12,0)')
    .call(
      d3
        .axisRight(y)
        .ticks(5)
        .tickFormat((v) => bar.format(Number(v))),
    );
}

function axes(
  g: d3.Selection<SVGGElement, unknown, null, undefined>,
  x: d3.ScaleLinear<number, number>,
  y: d3.ScaleLinear<number, number>,
  w: number,
  h: number,
) {
  g.append('g').attr('transform', `translate(0,${h})`).call(d3.axisBottom(x).ticks(5));
  g.append('g').call(d3.axisLeft(y).ticks(5));
  g.append('rect').attr('width', w).attr('height', h).attr('fill', 'none').attr('stroke', '#333').attr('stroke-width', 0.8);
}

/** The whole figure: its title, the panels `columns` to a row, the caption under them. */
export function sheetSvg(title: string, panels: SheetPanel[], columns: number, caption: string[]): string {
  const rows = Math.ceil(panels.length / columns);
  const size = panels.length === 1 ? SINGLE : PANEL;
  const barRoom = panels.some((p) => p.kind === 'map' && p.colourBar) ? BAR_ROOM : 0;
  const PANEL_W = size.w + barRoom;
  const PANEL_H = size.h;
  const width = columns * PANEL_W;
  const lines = caption.flatMap((c) => wrap(c, Math.round(width / 6.4)));
  const top = 28;
  const height = top + rows * PANEL_H + 10 + lines.length * CAPTION_LINE + 8;
  const ns = 'http://www.w3.org/2000/svg';
  const svg = d3.select(document.createElementNS(ns, 'svg') as SVGSVGElement);
  svg.attr('xmlns', ns).attr('width', width).attr('height', height).attr('viewBox', `0 0 ${width} ${height}`).attr('font-family', FONT).attr('font-size', 11);
  svg.append('rect').attr('width', width).attr('height', height).attr('fill', '#fff');
  svg.append('text').attr('x', 10).attr('y', 19).attr('font-size', 14).attr('font-weight', 'bold').text(title);
  const w = PANEL_W - barRoom - MARGIN.left - MARGIN.right;
  const h = PANEL_H - MARGIN.top - MARGIN.bottom;
  panels.forEach((p, i) => {
    const ox = (i % columns) * PANEL_W;
    const oy = top + Math.floor(i / columns) * PANEL_H;
    const cell = svg.append('g').attr('transform', `translate(${ox},${oy})`).attr('class', 'panel');
    if (panels.length > 1) cell.append('text').attr('x', 6).attr('y', 14).attr('font-weight', 'bold').text(`(${'abcdefghijkl'[i]})`);
    cell.append('text').attr('x', MARGIN.left).attr('y', 14).text(p.title);
    const g = cell.append('g').attr('transform', `translate(${MARGIN.left},${MARGIN.top})`);
    if (p.kind === 'lines') drawLines(g, p, w, h, String(i));
    else drawMap(g, p, w, h);
    g.append('text')
      .attr('x', w / 2)
      .attr('y', h + 32)
      .attr('text-anchor', 'middle')
      .text(p.xLabel);
    g.append('text')
      .attr('transform', `translate(${-44},${h / 2}) rotate(-90)`)
      .attr('text-anchor', 'middle')
      .text(p.yLabel);
  });
  lines.forEach((line, i) => {
    svg
      .append('text')
      .attr('x', 10)
      .attr('y', top + rows * PANEL_H + 10 + (i + 1) * CAPTION_LINE - 3)
      .attr('font-size', 11)
      .text(line);
  });
  return new XMLSerializer().serializeToString(svg.node()!);
}

/** An SVG document (a sheet, or a view's snapshot) as a PNG at `scale` times its size. */
export function sheetPng(svg: string, scale = 2): Promise<Blob> {
  const w = Number(/width="(\d+)"/.exec(svg)?.[1] ?? 800);
  const h = Number(/height="(\d+)"/.exec(svg)?.[1] ?? 600);
  return new Promise((resolve, reject) => {
    const img = new Image();
    img.onload = () => {
      const c = document.createElement('canvas');
      c.width = w * scale;
      c.height = h * scale;
      const ctx = c.getContext('2d');
      if (!ctx) return reject(new Error('no 2D canvas for the PNG'));
      ctx.scale(scale, scale);
      ctx.drawImage(img, 0, 0);
      c.toBlob((b) => (b ? resolve(b) : reject(new Error('the PNG could not be encoded'))), 'image/png');
    };
    img.onerror = () => reject(new Error('the SVG could not be drawn for the PNG'));
    img.src = `data:image/svg+xml;charset=utf-8,${encodeURIComponent(svg)}`;
  });
}
