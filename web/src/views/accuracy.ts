// Linear-theory accuracy (Fig. 7): the deviation |Δ_R − 1| of the linear epicycle amplitude
// δR̃max from the numerical max_t |R(t) − R*| over initial deviations δR0/R* and δα0/π, computed
// tile by tile in the worker pool, with the 5 % contour.

import * as d3 from 'd3';
import type { Scheduler, TileDone } from '../phase/scheduler';
import type { TileCache } from '../phase/cache';
import { tileKey } from '../phase/cache';
import { tilesFor } from '../phase/controller';
import { gridPath } from './grid-projection';
import type { MapInputs, Rect, TileJob } from '../shared/tiles';

const MARGIN = { top: 30, right: 70, bottom: 46, left: 60 };
/** The colour scale saturates at this deviation. */
const SCALE_MAX = 0.1;
export const CONTOUR = 0.05;
const PERIODS = 3;

export class AccuracyView {
  readonly root: HTMLElement;
  private canvas: HTMLCanvasElement;
  private svg: d3.Selection<SVGSVGElement, unknown, null, undefined>;
  private values = new Float64Array(0);
  private known = new Uint8Array(0);
  private n = 0;
  private half = 0.1;
  private gen = 0;
  private done = 0;
  private total = 0;
  private x = d3.scaleLinear();
  private y = d3.scaleLinear();
  onBusy: ((busy: boolean) => void) | null = null;

  constructor(container: HTMLElement, private readonly scheduler: Scheduler, private readonly cache: TileCache, private readonly engine: () => string) {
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
    this.svg.append('text').attr('class', 'map-title').attr('x', MARGIN.left).attr('y', 20).text('linear-theory accuracy |Δ_R − 1| (Fig. 7)');
    for (const c of ['axis-x', 'axis-y', 'contour', 'legend']) this.svg.append('g').attr('class', c);
    this.svg.append('text').attr('class', 'axis-label axis-label-x').attr('text-anchor', 'middle').text('δR0 / R*');
    this.svg.append('text').attr('class', 'axis-label axis-label-y').attr('text-anchor', 'middle').text('δα0 / π');
    const cap = document.createElement('figcaption');
    cap.className = 'accuracy-caption';
    this.root.appendChild(cap);
    new ResizeObserver(() => this.layout()).observe(plot);
  }

  update(inputs: MapInputs, n: number, half: number): void {
    const gen = ++this.gen;
    this.n = n;
    this.half = half;
    this.values = new Float64Array(n * n);
    this.known = new Uint8Array(n * n);
    this.canvas.width = n;
    this.canvas.height = n;
    this.canvas.getContext('2d')!.clearRect(0, 0, n, n);
    this.svg.select('.contour').selectAll('path').remove();
    this.root.dataset.state = 'busy';
    this.onBusy?.(true);
    const accuracy = { bounds: [-half, half, -half, half] as [number, number, number, number], nx: n, ny: n, periods: PERIODS };
    const rects = tilesFor(n, 8);
    this.done = 0;
    this.total = rects.length;
    const jobs: TileJob[] = [];
    for (const rect of rects) {
      const key = `acc|${JSON.stringify(accuracy)}|${tileKey(this.engine(), inputs, rect)}`;
      const hit = this.cache.get(key);
      if (hit) this.paint(rect, hit.values);
      else jobs.push({ owner: 'accuracy', gen, key, inputs, rect, accuracy });
    }
    this.scheduler.submit('accuracy', gen, jobs, { onTile: (r: TileDone) => this.paint(r.rect, r.values), onError: (m) => this.fail(m) }, 10);
    this.layout();
    this.caption();
  }

  stop(): void {
    this.scheduler.cancel('accuracy');
    this.root.dataset.state = 'idle';
    this.onBusy?.(false);
  }

  private fail(message: string): void {
    this.root.querySelector('.accuracy-caption')!.textContent = `error: ${message}`;
    this.root.dataset.state = 'idle';
    this.onBusy?.(false);
  }

  private paint(rect: Rect, values: Float64Array): void {
    const ctx = this.canvas.getContext('2d')!;
    const img = ctx.createImageData(rect.cols, rect.rows);
    for (let k = 0; k < rect.cols * rect.rows; k++) {
      const col = rect.col0 + (k % rect.cols);
      const row = rect.row0 + Math.floor(k / rect.cols);
      this.values[row * this.n + col] = values[k];
      this.known[row * this.n + col] = 1;
      const c = d3.rgb(d3.interpolateViridis(Math.min(1, values[k] / SCALE_MAX)));
      // image row 0 is the top (largest δα0): flip within the tile
      const pi = ((rect.rows - 1 - Math.floor(k / rect.cols)) * rect.cols + (k % rect.cols)) * 4;
      img.data.set([c.r, c.g, c.b, 255], pi);
    }
    ctx.putImageData(img, rect.col0, this.n - rect.row0 - rect.rows);
    this.done++;
    this.caption();
    if (this.done === this.total) {
      this.contour();
      this.root.dataset.state = 'idle';
      this.onBusy?.(false);
    }
  }

  /** The largest deviation over the box: the paper says within 5 % inside ±10 %. */
  maxDeviation(): number {
    let m = 0;
    for (let i = 0; i < this.values.length; i++) if (this.known[i] && this.values[i] > m) m = this.values[i];
    return m;
  }

  private caption(): void {
    const max = this.maxDeviation();
    this.root.dataset.max = String(max);
    this.canvas.setAttribute('aria-label', `map of the linear-theory deviation |Δ_R − 1|: largest ${(max * 100).toFixed(1)} % inside ±${(this.half * 100).toFixed(0)} %`);
    this.root.querySelector('.accuracy-caption')!.textContent =
      `tiles ${this.done} / ${this.total} · largest |Δ_R − 1| inside ±${(this.half * 100).toFixed(0)} %: ${(max * 100).toFixed(2)} % · black line: ${CONTOUR * 100} % · overdamped, ${PERIODS} linear periods, Δ_R = δR̃max / max_t |R(t) − R*|`;
  }

  private layout(): void {
    const plot = this.canvas.parentElement!;
    const w = plot.clientWidth;
    const h = plot.clientHeight;
    if (w <= 0) return;
    this.svg.attr('width', w).attr('height', h);
    Object.assign(this.canvas.style, { left: `${MARGIN.left}px`, top: `${MARGIN.top}px`, width: `${w - MARGIN.left - MARGIN.right}px`, height: `${h - MARGIN.top - MARGIN.bottom}px` });
    this.x.domain([-this.half, this.half]).range([MARGIN.left, w - MARGIN.right]);
    this.y.domain([-this.half, this.half]).range([h - MARGIN.bottom, MARGIN.top]);
    this.svg.select<SVGGElement>('.axis-x').attr('transform', `translate(0,${h - MARGIN.bottom})`).call(d3.axisBottom(this.x).ticks(5));
    this.svg.select<SVGGElement>('.axis-y').attr('transform', `translate(${MARGIN.left},0)`).call(d3.axisLeft(this.y).ticks(5));
    this.svg.select('.axis-label-x').attr('x', (MARGIN.left + w - MARGIN.right) / 2).attr('y', h - 8);
    this.svg.select('.axis-label-y').attr('transform', `translate(16,${(MARGIN.top + h - MARGIN.bottom) / 2}) rotate(-90)`);
    // colour legend
    const ly = d3.scaleLinear().domain([0, SCALE_MAX]).range([h - MARGIN.bottom, MARGIN.top]);
    const legend = this.svg.select<SVGGElement>('.legend').attr('transform', `translate(${w - MARGIN.right + 12},0)`);
    legend.selectAll('rect').data(d3.range(0, 1, 0.02)).join('rect').attr('x', 0).attr('width', 12).attr('y', (u) => ly((u + 0.02) * SCALE_MAX)).attr('height', (ly(0) - ly(SCALE_MAX)) / 50 + 1).attr('fill', (u) => d3.interpolateViridis(u));
    legend.selectAll<SVGGElement, unknown>('g.ticks').data([0]).join('g').attr('class', 'ticks').attr('transform', 'translate(12,0)').call(d3.axisRight(ly).ticks(4).tickFormat((v) => `${Math.round(Number(v) * 100)}%`));
    if (this.done === this.total && this.total > 0) this.contour();
  }

  private contour(): void {
    if (this.n === 0) return;
    const [c] = d3.contours().size([this.n, this.n]).thresholds([CONTOUR])(Array.from(this.values));
    const path = gridPath(this.n, this.n, this.x.range(), this.y.range());
    this.svg.select('.contour').selectAll('path').data([c]).join('path').attr('d', (g) => path(g) ?? '');
  }
}
