// Linear-theory accuracy (Fig. 7): the deviation |Δ_R − 1| of the linear epicycle amplitude
// δR̃max from the numerical max_t |R(t) − R*| over initial deviations δR0/R* and δα0/π, with the
// 5 % contour. A sink of a map controller (app/analysis.ts), which computes it tile by tile in the
// worker pool. A failed cell is drawn as failed and left out of the largest deviation.

import * as d3 from 'd3';
import type { CachedTile } from '../phase/cache';
import type { Level, MapSink } from '../phase/controller';
import { gridPath } from './grid-projection';
import { marginsFor, placeTitles, xTickPadding } from './plot-margins';
import { FAILED, type Rect } from '../shared/tiles';

const MARGIN = { top: 30, right: 70, bottom: 46, left: 60, labelX: 8, labelY: 16 };
/** presentation mode: room for 24 px ticks and 28 px titles (tests/e2e/presentation.test.ts) */
const MARGIN_PRES = { top: 54, right: 118, bottom: 86, left: 104, labelX: 12, labelY: 30 };
/** The colour scale saturates at this deviation. */
export const SCALE_MAX = 0.1;
export const CONTOUR = 0.05;
export const PERIODS = 3;
/** how a failed cell is drawn */
export const FAILED_COLOUR = [220, 0, 120] as const;

/** The largest deviation over the cells with a result (`known` 1), and the number that failed (`known` 2). */
export function summarize(values: Float64Array, known: Uint8Array): { max: number; failed: number } {
  let max = 0;
  let failed = 0;
  for (let i = 0; i < values.length; i++) {
    if (known[i] === 2) failed++;
    else if (known[i] === 1 && values[i] > max) max = values[i];
  }
  return { max, failed };
}

export class AccuracyView implements MapSink {
  readonly root: HTMLElement;
  private canvas: HTMLCanvasElement;
  private svg: d3.Selection<SVGSVGElement, unknown, null, undefined>;
  private values = new Float64Array(0);
  /** the cells' centres in δR0/R* and δα0/π, as the core computed them (its tiles') */
  private xs = new Float64Array(0);
  private ys = new Float64Array(0);
  private known = new Uint8Array(0);
  private n = 0;
  private half = 0.1;
  private done = 0;
  private total = 0;
  private x = d3.scaleLinear();
  private y = d3.scaleLinear();
  onBusy: ((busy: boolean) => void) | null = null;

  constructor(container: HTMLElement) {
    this.root = document.createElement('figure');
    this.root.className = 'accuracy';
    this.root.dataset.state = 'idle';
    container.appendChild(this.root);
    const plot = document.createElement('div');
    plot.className = 'accuracy-plot';
    this.root.appendChild(plot);
    this.canvas = document.createElement('canvas');
    this.canvas.setAttribute('role', 'img');
    this.canvas.setAttribute('aria-label', 'map of the linear-theory deviation |Δ_R − 1|');
    plot.appendChild(this.canvas);
    this.svg = d3.select(plot).append('svg');
    this.svg.append('text').attr('class', 'map-title').text('linear-theory accuracy |Δ_R − 1| (Fig. 7)');
    for (const c of ['axis axis-x', 'axis axis-y', 'contour', 'legend axis']) this.svg.append('g').attr('class', c);
    this.svg.append('text').attr('class', 'axis-label axis-label-x').attr('text-anchor', 'middle').text('δR0 / R*');
    this.svg.append('text').attr('class', 'axis-label axis-label-y').attr('text-anchor', 'middle').text('δα0 / π');
    const cap = document.createElement('figcaption');
    cap.className = 'accuracy-caption';
    this.root.appendChild(cap);
    new ResizeObserver(() => this.layout()).observe(plot);
  }

  /** The box ±half in δR0/R* and δα0/π: set before the controller begins a map. */
  setBox(half: number): void {
    this.half = half;
  }

  begin(levels: Level[]): void {
    const n = levels[0].res;
    this.n = n;
    this.values = new Float64Array(n * n);
    this.known = new Uint8Array(n * n);
    this.xs = new Float64Array(n);
    this.ys = new Float64Array(n);
    this.canvas.width = n;
    this.canvas.height = n;
    this.canvas.getContext('2d')!.clearRect(0, 0, n, n);
    this.svg.select('.contour').selectAll('path').remove();
    this.done = 0;
    this.total = levels[0].tiles.length;
    this.root.dataset.state = 'busy';
    this.onBusy?.(true);
    this.layout();
    this.caption();
  }

  tile(_level: Level, rect: Rect, tile: CachedTile): void {
    this.paint(rect, tile);
  }

  progress(): void {}

  complete(): void {
    this.contour();
    this.root.dataset.state = 'idle';
    this.onBusy?.(false);
  }

  stop(): void {
    this.root.dataset.state = 'idle';
    this.onBusy?.(false);
  }

  error(message: string): void {
    this.root.querySelector('.accuracy-caption')!.textContent = `error: ${message}`;
    this.root.dataset.state = 'idle';
    this.onBusy?.(false);
  }

  private paint(rect: Rect, tile: CachedTile): void {
    this.xs.set(tile.phis, rect.col0);
    this.ys.set(tile.radii, rect.row0);
    const ctx = this.canvas.getContext('2d')!;
    const img = ctx.createImageData(rect.cols, rect.rows);
    for (let k = 0; k < rect.cols * rect.rows; k++) {
      const col = rect.col0 + (k % rect.cols);
      const row = rect.row0 + Math.floor(k / rect.cols);
      const failed = tile.codes[k] === FAILED;
      this.values[row * this.n + col] = tile.values[k];
      this.known[row * this.n + col] = failed ? 2 : 1;
      const c = failed
        ? { r: FAILED_COLOUR[0], g: FAILED_COLOUR[1], b: FAILED_COLOUR[2] }
        : d3.rgb(d3.interpolateViridis(Math.min(1, tile.values[k] / SCALE_MAX)));
      // image row 0 is the top (largest δα0): flip within the tile
      const pi = ((rect.rows - 1 - Math.floor(k / rect.cols)) * rect.cols + (k % rect.cols)) * 4;
      img.data.set([c.r, c.g, c.b, 255], pi);
    }
    ctx.putImageData(img, rect.col0, this.n - rect.row0 - rect.rows);
    this.done++;
    this.caption();
  }

  /** The map as computed: n × n cells over ±half, row-major from the smallest δα0; per cell
   *  the core's code (0 a deviation, 2 failed) and value. Null until every tile is in. */
  data(): { n: number; half: number; codes: Uint8Array; values: Float64Array; xs: Float64Array; ys: Float64Array } | null {
    if (this.n === 0 || this.total === 0 || this.done < this.total) return null;
    const codes = Uint8Array.from(this.known, (k) => (k === 2 ? FAILED : 0));
    return { n: this.n, half: this.half, codes, values: this.values.slice(), xs: this.xs.slice(), ys: this.ys.slice() };
  }

  /** The largest deviation over the cells with a result: the paper says within 5 % inside ±10 %. */
  maxDeviation(): number {
    return summarize(this.values, this.known).max;
  }

  private caption(): void {
    const { max, failed } = summarize(this.values, this.known);
    this.root.dataset.max = String(max);
    this.root.dataset.failed = String(failed);
    const failures = failed ? ` · ${failed} cells FAILED (magenta), left out of the largest deviation` : '';
    this.canvas.setAttribute(
      'aria-label',
      `map of the linear-theory deviation |Δ_R − 1|: largest ${(max * 100).toFixed(1)} % inside ±${(this.half * 100).toFixed(0)} %${failures}`,
    );
    this.root.querySelector('.accuracy-caption')!.textContent =
      `tiles ${this.done} / ${this.total} · largest |Δ_R − 1| inside ±${(this.half * 100).toFixed(0)} %: ${(max * 100).toFixed(2)} %${failures} · black line: ${CONTOUR * 100} % · overdamped, ${PERIODS} linear periods, Δ_R = δR̃max / max_t |R(t) − R*|`;
  }

  private layout(): void {
    const plot = this.canvas.parentElement!;
    const w = plot.clientWidth;
    const h = plot.clientHeight;
    if (w <= 0) return;
    const m = marginsFor(MARGIN, MARGIN_PRES);
    this.svg.attr('width', w).attr('height', h);
    Object.assign(this.canvas.style, {
      left: `${m.left}px`,
      top: `${m.top}px`,
      width: `${w - m.left - m.right}px`,
      height: `${h - m.top - m.bottom}px`,
    });
    this.x.domain([-this.half, this.half]).range([m.left, w - m.right]);
    this.y.domain([-this.half, this.half]).range([h - m.bottom, m.top]);
    this.svg
      .select<SVGGElement>('.axis-x')
      .attr('transform', `translate(0,${h - m.bottom})`)
      .call(d3.axisBottom(this.x).ticks(5).tickPadding(xTickPadding()));
    this.svg.select<SVGGElement>('.axis-y').attr('transform', `translate(${m.left},0)`).call(d3.axisLeft(this.y).ticks(5));
    placeTitles(this.svg, m, w, h);
    // colour legend
    const ly = d3
      .scaleLinear()
      .domain([0, SCALE_MAX])
      .range([h - m.bottom, m.top]);
    const legend = this.svg.select<SVGGElement>('.legend').attr('transform', `translate(${w - m.right + 12},0)`);
    legend
      .selectAll('rect')
      .data(d3.range(0, 1, 0.02))
      .join('rect')
      .attr('x', 0)
      .attr('width', 12)
      .attr('y', (u) => ly((u + 0.02) * SCALE_MAX))
      .attr('height', (ly(0) - ly(SCALE_MAX)) / 50 + 1)
      .attr('fill', (u) => d3.interpolateViridis(u));
    legend
      .selectAll<SVGGElement, unknown>('g.ticks')
      .data([0])
      .join('g')
      .attr('class', 'ticks')
      .attr('transform', 'translate(12,0)')
      .call(
        d3
          .axisRight(ly)
          .ticks(4)
          .tickFormat((v) => `${Math.round(Number(v) * 100)}%`),
      );
    if (this.done === this.total && this.total > 0) this.contour();
  }

  private contour(): void {
    if (this.n === 0) return;
    // a failed cell has no deviation: NaN lies below every threshold
    const grid = Array.from(this.values, (v, i) => (this.known[i] === 1 ? v : NaN));
    const [c] = d3.contours().size([this.n, this.n]).thresholds([CONTOUR])(grid);
    const path = gridPath(this.n, this.n, this.x.range(), this.y.range());
    this.svg
      .select('.contour')
      .selectAll('path')
      .data([c])
      .join('path')
      .attr('d', (g) => path(g) ?? '');
  }
}
