// The noise ensemble: four small plots of what N noisy swimmers do — the confined
// fraction against time, the MSD (linear or log–log), the orientation correlation, and P(R) at T
// with R* and the stable circle's b marked — and a line with the mean first-passage time. Drawn
// with D3 as the statistics stream in from the engine worker.

import * as d3 from 'd3';
import type { EnsembleStats, SweepPoint } from '../shared/protocol';
import { button } from './button';

interface Panel {
  svg: d3.Selection<SVGSVGElement, unknown, null, undefined>;
  title: string;
  y: string;
}

const W = 320;
const H = 200;
const M = { top: 26, right: 12, bottom: 42, left: 52 };
/** The x axis title's baseline: clear of the tick labels in presentation mode's larger type. */
const LABEL_Y = H - 3;

/** Short tick labels: SI prefixes (20M, not 20,000,000), and exponents past the prefixes (the MSD
 *  of escaping swimmers grows like e^{2t}: 2e+44, not 200000000000000000000Y). */
function tickSpec(max: number): string {
  return Math.abs(max) >= 1e15 ? '.0e' : '~s';
}

export class EnsembleView {
  readonly root: HTMLElement;
  private panels: Panel[];
  private summary: HTMLElement;
  private logButton: HTMLButtonElement;
  private log = false;
  private sweepSvg: d3.Selection<SVGSVGElement, unknown, null, undefined>;
  /** the D_r sweep on screen */
  sweepPoints: SweepPoint[] = [];
  /** the statistics on screen (the tests compare them with the CLI's) */
  last: EnsembleStats | null = null;
  private marks: { rStar: number | null; b: number | null } = { rStar: null, b: null };
  /** CSV or JSON of the statistics, with provenance (the page's side writes them) */
  onExport: ((format: 'CSV' | 'JSON') => void) | null = null;

  constructor(container: HTMLElement) {
    this.root = document.createElement('figure');
    this.root.className = 'ensemble';
    const grid = document.createElement('div');
    grid.className = 'ensemble-grid';
    const make = (title: string, y: string): Panel => {
      const svg = d3.select(grid).append('svg').attr('viewBox', `0 0 ${W} ${H}`).attr('role', 'img').attr('aria-label', title);
      return { svg, title, y };
    };
    this.panels = [
      make('confined fraction', 'not yet past the cut-off'),
      make('mean squared displacement', '⟨|R(t) − R(0)|²⟩'),
      make('orientation correlation', '⟨cos(φ(t) − φ(0))⟩'),
      make('P(R) at T', 'swimmers'),
    ];
    this.sweepSvg = d3.select(grid).append('svg').attr('viewBox', `0 0 ${W} ${H}`).attr('class', 'ensemble-sweep').attr('role', 'img');
    this.sweepSvg.attr('aria-label', 'confined at T against D_r');
    this.showSweep(false);
    const caption = document.createElement('figcaption');
    this.summary = document.createElement('span');
    this.summary.className = 'ensemble-summary';
    this.logButton = document.createElement('button');
    this.logButton.type = 'button';
    this.logButton.className = 'ensemble-log';
    this.logButton.textContent = 'MSD log–log';
    this.logButton.setAttribute('aria-pressed', 'false');
    this.logButton.addEventListener('click', () => {
      this.log = !this.log;
      this.logButton.setAttribute('aria-pressed', String(this.log));
      if (this.last) this.draw(this.last);
    });
    const exports = [
      button('CSV', () => this.onExport?.('CSV'), { aria: 'CSV of the ensemble statistics' }),
      button('JSON', () => this.onExport?.('JSON'), { aria: 'JSON of the ensemble statistics' }),
    ];
    caption.append(this.summary, this.logButton, ...exports);
    this.root.append(grid, caption);
    container.appendChild(this.root);
  }

  /** R* (overdamped fixed point) and b (the stable circle), marked on P(R); null: none. */
  setMarks(rStar: number | null, b: number | null): void {
    this.marks = { rStar, b };
    if (this.last) this.draw(this.last);
  }

  showSweep(on: boolean): void {
    (this.sweepSvg.node() as SVGSVGElement).style.display = on ? '' : 'none';
    if (!on) this.sweepPoints = [];
  }

  /** The confined fraction at T against D_r (log axis; D_r = 0 in the title), ± 2 binomial errors. */
  sweep(points: SweepPoint[], total: number, done: boolean): void {
    this.sweepPoints = points;
    const svg = this.sweepSvg;
    svg.attr('data-state', done ? 'idle' : 'busy').attr('data-points', String(points.length));
    const positive = points.filter((p) => p.noiseR > 0);
    const zero = points.find((p) => p.noiseR === 0);
    const x = d3
      .scaleLog()
      .domain([1e-14, 1e-2])
      .range([M.left, W - M.right]);
    const y = d3
      .scaleLinear()
      .domain([0, 1])
      .range([H - M.bottom, M.top]);
    svg.selectAll('*').remove();
    const title = `confined at T vs D_r${zero ? ` (0: ${(100 * zero.confined).toFixed(0)} %)` : ''}${done ? '' : ` · ${points.length}/${total}`}`;
    svg.append('text').attr('class', 'ensemble-title').attr('x', M.left).attr('y', 16).text(title);
    svg
      .append('g')
      .attr('class', 'axis')
      .attr('transform', `translate(0,${H - M.bottom})`)
      .call(d3.axisBottom(x).tickValues([1e-14, 1e-10, 1e-6, 1e-2]).tickFormat(d3.format('.0e')));
    // no label at 0: it would meet the first D_r label in the corner
    svg
      .append('g')
      .attr('class', 'axis')
      .attr('transform', `translate(${M.left},0)`)
      .call(d3.axisLeft(y).tickValues([0.25, 0.5, 0.75, 1]));
    svg
      .append('text')
      .attr('class', 'axis-label')
      .attr('x', (M.left + W - M.right) / 2)
      .attr('y', LABEL_Y)
      .attr('text-anchor', 'middle')
      .text('D_r (log)');
    const se = (p: SweepPoint) => 2 * Math.sqrt((p.confined * (1 - p.confined)) / Math.max(1, p.n));
    svg
      .append('g')
      .selectAll('line')
      .data(positive)
      .join('line')
      .attr('class', 'ensemble-mark')
      .attr('x1', (p) => x(p.noiseR))
      .attr('x2', (p) => x(p.noiseR))
      .attr('y1', (p) => y(Math.max(0, p.confined - se(p))))
      .attr('y2', (p) => y(Math.min(1, p.confined + se(p))));
    const path = d3
      .line<SweepPoint>()
      .x((p) => x(p.noiseR))
      .y((p) => y(p.confined));
    svg.append('path').attr('class', 'ensemble-line').attr('d', path(positive));
    svg
      .append('g')
      .selectAll('circle')
      .data(positive)
      .join('circle')
      .attr('class', 'ensemble-point')
      .attr('r', 3.5)
      .attr('cx', (p) => x(p.noiseR))
      .attr('cy', (p) => y(p.confined));
  }

  busy(total: number): void {
    this.root.dataset.state = 'busy';
    this.summary.textContent = `0 / ${total} swimmers …`;
  }

  error(message: string): void {
    this.root.dataset.state = 'idle';
    this.summary.textContent = message;
  }

  update(stats: EnsembleStats, total: number, done: boolean): void {
    this.last = stats;
    this.root.dataset.state = done ? 'idle' : 'busy';
    this.root.dataset.swimmers = String(stats.n + stats.failed);
    this.draw(stats);
    const f = stats.confined_fraction[stats.confined_fraction.length - 1];
    const mfpt = stats.mfpt;
    const passage =
      mfpt.mean === null
        ? 'none escaped by T'
        : `mean first-passage time ${mfpt.mean.toFixed(2)}${mfpt.ci95 ? ` (95 %: ${mfpt.ci95[0].toFixed(2)}–${mfpt.ci95[1].toFixed(2)})` : ''} over ${mfpt.escaped} escaped`;
    const failed = stats.failed > 0 ? ` · ${stats.failed} failed (left out)` : '';
    this.summary.textContent = `${stats.n + stats.failed} / ${total} swimmers${done ? '' : ' …'} · confined at T: ${(100 * f).toFixed(1)} % · ${passage}${failed}`;
  }

  private draw(s: EnsembleStats): void {
    const t = s.times;
    const [conf, msd, corr, hist] = this.panels;
    this.line(conf, t, s.confined_fraction, [0, 1], false);
    // the moments are over the swimmers still inside the cut-off: none at a sample once all
    // have escaped (null there), and nothing is drawn for it
    const kept = s.msd.map((_, i) => i).filter((i) => s.msd[i] !== null && (!this.log || (t[i] > 0 && (s.msd[i] as number) > 0)));
    this.line(
      msd,
      kept.map((i) => t[i]),
      kept.map((i) => s.msd[i] as number),
      null,
      this.log,
      kept.map((i) => s.msd_se[i] as number),
    );
    const inside = t.map((_, i) => i).filter((i) => s.orientation_correlation[i] !== null);
    this.line(
      corr,
      inside.map((i) => t[i]),
      inside.map((i) => s.orientation_correlation[i] as number),
      [-1, 1],
      false,
      inside.map((i) => s.orientation_se[i] as number),
    );
    this.histogram(hist, s);
  }

  private frame(p: Panel, x: d3.AxisScale<number>, y: d3.AxisScale<number>, xLabel: string): void {
    p.svg.selectAll('*').remove();
    p.svg.append('text').attr('class', 'ensemble-title').attr('x', M.left).attr('y', 16).text(p.title);
    p.svg
      .append('g')
      .attr('class', 'axis')
      .attr('transform', `translate(0,${H - M.bottom})`)
      .call(d3.axisBottom(x).ticks(4));
    // short tick labels: they fit the margin in large type too
    const top = Math.max(...y.domain().map(Math.abs));
    p.svg
      .append('g')
      .attr('class', 'axis')
      .attr('transform', `translate(${M.left},0)`)
      .call(d3.axisLeft(y).ticks(4, tickSpec(top)));
    p.svg
      .append('text')
      .attr('class', 'axis-label')
      .attr('x', (M.left + W - M.right) / 2)
      .attr('y', LABEL_Y)
      .attr('text-anchor', 'middle')
      .text(xLabel);
  }

  /** A curve, with a band of ± 2 standard errors when `se` is given. */
  private line(p: Panel, xs: number[], ys: number[], yDomain: [number, number] | null, log: boolean, se?: number[]): void {
    if (xs.length === 0) return;
    const x = (log ? d3.scaleLog() : d3.scaleLinear()).domain([xs[0] || 1e-3, xs[xs.length - 1]]).range([M.left, W - M.right]);
    const hi = Math.max(...ys, 1e-12);
    const lo = log ? Math.min(...ys.filter((v) => v > 0), hi) : 0;
    const y = (log ? d3.scaleLog() : d3.scaleLinear()).domain(yDomain ?? [lo, hi]).range([H - M.bottom, M.top]);
    if (!log) y.nice();
    this.frame(p, x, y, log ? 't (log)' : 't');
    if (se) {
      const [y0, y1] = y.range();
      const clamp = (v: number) => Math.max(Math.min(y0, y1), Math.min(Math.max(y0, y1), v));
      const band = d3
        .area<number>()
        .x((_, i) => x(xs[i]))
        .y0((v, i) => clamp(y(log ? Math.max(v - 2 * se[i], v / 10) : v - 2 * se[i])))
        .y1((v, i) => clamp(y(v + 2 * se[i])));
      p.svg.append('path').attr('class', 'ensemble-band').attr('d', band(ys));
    }
    const path = d3
      .line<number>()
      .x((_, i) => x(xs[i]))
      .y((v) => y(v));
    p.svg.append('path').attr('class', 'ensemble-line').attr('d', path(ys));
  }

  private histogram(p: Panel, s: EnsembleStats): void {
    const { edges, counts } = s.r_histogram;
    const x = d3
      .scaleLinear()
      .domain([edges[0], edges[edges.length - 1]])
      .range([M.left, W - M.right]);
    const y = d3
      .scaleLinear()
      .domain([0, Math.max(1, ...counts)])
      .nice()
      .range([H - M.bottom, M.top]);
    this.frame(p, x, y, 'R at T');
    p.svg
      .append('g')
      .selectAll('rect')
      .data(counts)
      .join('rect')
      .attr('class', 'ensemble-bar')
      .attr('x', (_, i) => x(edges[i]))
      .attr('width', (_, i) => Math.max(0.5, x(edges[i + 1]) - x(edges[i]) - 0.5))
      .attr('y', (c) => y(c))
      .attr('height', (c) => y(0) - y(c));
    const marks: [string, number | null][] = [
      ['R*', this.marks.rStar],
      ['b', this.marks.b],
    ];
    // the beyond count in the title: escaped swimmers lie past the cut-off, off this axis
    p.svg.select('.ensemble-title').text(`${p.title}${s.r_histogram.beyond > 0 ? ` · ${s.r_histogram.beyond} beyond` : ''}`);
    let row = 0;
    for (const [label, r] of marks) {
      if (r === null || !(r >= edges[0] && r <= edges[edges.length - 1])) continue;
      p.svg
        .append('line')
        .attr('class', 'ensemble-mark')
        .attr('x1', x(r))
        .attr('x2', x(r))
        .attr('y1', M.top)
        .attr('y2', H - M.bottom);
      p.svg
        .append('text')
        .attr('class', 'ensemble-mark-label')
        .attr('x', x(r) + 3)
        .attr('y', M.top + 12 + 14 * row++)
        .text(label);
    }
  }
}
