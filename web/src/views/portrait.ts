// The overdamped phase portrait (Fig. 2) in the R–α plane: the flow of eqs. (10)–(11)
// as arrows, the closed orbits as level curves of the invariant of eq. (12), the fixed
// points (R*, ±π/2), the invariant lines α = 0, ±π, and the current trajectory moving on it.

import * as d3 from 'd3';
import type { TrajectoryBuffer } from '../trajectory/buffer';
import type { PortraitData } from '../shared/protocol';
import { BEFORE_SNAPSHOT } from './figure-sheet';
import { PixelPath } from './pixel-path';
import { nextTask } from './next-task';
import { finish, orbitSteps, type PortraitOrbits } from '../shared/portrait-orbits';
import { gridPath } from './grid-projection';
import { marginsFor, placeTitles, xTickPadding } from './plot-margins';

/** Margins (and where the axis titles sit) for the page's type and presentation mode's. */
const MARGINS = {
  normal: { top: 30, right: 14, bottom: 44, left: 52, labelX: 8, labelY: 14 },
  pres: { top: 54, right: 18, bottom: 82, left: 84, labelX: 10, labelY: 26 },
};
const margin = () => marginsFor(MARGINS.normal, MARGINS.pres);

export function wrapAngle(a: number): number {
  return Math.atan2(Math.sin(a), Math.cos(a));
}

export class PortraitView {
  readonly root: HTMLElement;
  private svg: d3.Selection<SVGSVGElement, unknown, null, undefined>;
  private x = d3.scaleLinear().domain([-Math.PI, Math.PI]);
  private y = d3.scaleLinear();
  private data: PortraitData | null = null;
  private buffer: TrajectoryBuffer | null = null;
  private size = { w: 0, h: 0 };
  private index = -1;

  /** `onBusy`: the view's orbits are being traced (true) or are drawn (false): the page's state. */
  constructor(
    container: HTMLElement,
    private readonly onPick: (r: number, alpha: number) => void,
    private readonly onBusy: (busy: boolean) => void = () => {},
  ) {
    this.root = document.createElement('figure');
    this.root.className = 'portrait';
    this.root.dataset.state = 'idle';
    container.appendChild(this.root);
    const plot = document.createElement('div');
    plot.className = 'portrait-plot';
    this.root.appendChild(plot);
    this.nowMarker = document.createElement('div');
    this.nowMarker.className = 'portrait-now';
    this.nowMarker.setAttribute('aria-hidden', 'true');
    this.nowMarker.hidden = true;
    this.svg = d3.select(plot).append('svg').attr('role', 'img').attr('aria-label', 'overdamped phase portrait in the R–α plane');
    this.svg.append('text').attr('class', 'map-title').attr('x', MARGINS.normal.left).attr('y', 20).text('flow, eqs. (10)–(11); orbits of I, eq. (12)');
    for (const c of ['arrows', 'lines', 'orbits', 'orbit-ic', 'trajectory', 'fixed', 'now', 'axis-x', 'axis-y']) this.svg.append('g').attr('class', c);
    this.svg.append('text').attr('class', 'axis-label axis-label-x').attr('text-anchor', 'middle').text('α = θ − φ');
    this.svg.append('text').attr('class', 'axis-label axis-label-y').attr('text-anchor', 'middle').text('R / l');
    // a failure's message above the plot's (hidden) place, where the figure was
    this.failureNote = document.createElement('p');
    this.failureNote.className = 'failure-note';
    this.failureNote.setAttribute('role', 'status');
    this.failureNote.hidden = true;
    this.root.insertBefore(this.failureNote, plot);
    plot.appendChild(this.nowMarker);
    const caption = document.createElement('figcaption');
    this.caption = caption;
    caption.textContent =
      'Closed curves: R sin α · e^(−κ0R²/2v0) = const. Dots: fixed points (R*, ±π/2). Dashed: α = 0, ±π (straight escape or collapse). Click to start an overdamped run there.';
    this.root.appendChild(caption);
    plot.addEventListener('click', (e) => {
      const rect = plot.getBoundingClientRect();
      const a = this.x.invert(e.clientX - rect.left);
      const r = this.y.invert(e.clientY - rect.top);
      if (this.data && r > 0 && r < this.data.rMax && Math.abs(a) <= Math.PI) this.onPick(r, a);
    });
    new ResizeObserver(() => this.resize()).observe(plot);
    // drawn only near the screen: the orbits are traced on the main thread (a sixth of a
    // phone's load, under a page whose first screen does not show them)
    new IntersectionObserver(
      ([entry]) => {
        this.near = entry.isIntersecting;
        if (this.near && this.pending) this.draw();
      },
      { rootMargin: '50% 0px' },
    ).observe(this.root);
    // an export of the figure (a PNG, an SVG, a figure bundle) draws it first, wherever it is
    this.root.addEventListener(BEFORE_SNAPSHOT, () => {
      if (this.pending) this.draw(true);
      this.snapshotNow();
    });
  }

  /** near the screen (or on it): a new grid is drawn at once, else when it comes near */
  private near = false;
  /** a grid or a size waits to be drawn until the view comes near the screen */
  private pending = false;

  busy(): void {
    this.root.dataset.state = 'busy';
  }

  private resize(): void {
    const plot = this.svg.node()!.parentElement!;
    this.size = { w: plot.clientWidth, h: plot.clientHeight };
    this.svg.attr('width', this.size.w).attr('height', this.size.h);
    this.draw();
  }

  /** The grid drawn now (null before the first). */
  current(): PortraitData | null {
    return this.data;
  }

  set(data: PortraitData): void {
    this.data = data;
    this.failureNote.hidden = true;
    this.caption.hidden = false;
    this.svg.attr('visibility', null);
    this.draw();
    this.root.dataset.state = 'idle';
  }

  /** The core gave no portrait for these parameters: its message in place of the plot (no
   *  portrait of other parameters stays beside these ones). */
  fail(message: string): void {
    this.data = null;
    this.tracing = null;
    this.svg.attr('visibility', 'hidden');
    this.nowMarker.hidden = true;
    this.caption.hidden = true;
    this.failureNote.hidden = false;
    this.failureNote.textContent = `The portrait cannot be drawn for these parameters (it spans R up to 2.6 R* or 1.25 R_int, at most 10⁴ l): ${message}`;
    this.root.dataset.state = 'idle';
  }

  private failureNote: HTMLElement;
  private caption: HTMLElement;
  private readonly nowMarker: HTMLElement;

  setTrajectory(buffer: TrajectoryBuffer): void {
    this.buffer = buffer;
    if (this.near) this.drawTrajectory();
    else this.pending ||= this.data !== null;
  }

  /** The animation's sample: away from the screen it only waits for the next draw. */
  show(index: number): void {
    this.index = index;
    if (this.nowInSvg) {
      this.svg.select('.now').selectAll('circle').remove();
      this.nowInSvg = false;
    }
    if (this.near) this.drawNow();
    else this.pending ||= this.data !== null;
  }

  private draw(now = false): void {
    const d = this.data;
    const { w, h } = this.size;
    if (!d || w === 0) return;
    const MARGIN = margin();
    this.x.range([MARGIN.left, w - MARGIN.right]);
    this.y.domain([0, d.rMax]).range([h - MARGIN.bottom, MARGIN.top]);
    const ticks = [-Math.PI, -Math.PI / 2, 0, Math.PI / 2, Math.PI];
    const labels = ['−π', '−π/2', '0', 'π/2', 'π'];
    this.svg
      .select<SVGGElement>('.axis-x')
      .attr('transform', `translate(0,${h - MARGIN.bottom})`)
      .call(
        d3
          .axisBottom(this.x)
          .tickPadding(xTickPadding())
          .tickValues(ticks)
          .tickFormat((_, i) => labels[i]),
      );
    this.svg.select<SVGGElement>('.axis-y').attr('transform', `translate(${MARGIN.left},0)`).call(d3.axisLeft(this.y).ticks(6));
    placeTitles(this.svg, MARGIN, w, h);
    // the axes and titles always (cheap, and in place for whoever reads the figure); the orbits,
    // the flow and the trajectory once the view is near the screen
    this.pending = !(this.near || now);
    if (this.pending) return;
    this.drawOrbits(d, now);
    this.drawFlow(d);
    this.drawFixedPoints(d);
    this.drawTrajectory();
  }

  /** The invariant lines α = 0, ±π and the closed orbits: level curves of the invariant, eq. (12). */
  private drawOrbits(d: PortraitData, now = false): void {
    this.svg
      .select('.lines')
      .selectAll('line')
      .data([-Math.PI, 0, Math.PI])
      .join('line')
      .attr('x1', (a) => this.x(a))
      .attr('x2', (a) => this.x(a))
      .attr('y1', this.y(0))
      .attr('y2', this.y(d.rMax));
    // closed orbits: contours of I on the grid, traced once per grid a level per task (cell
    // centres → pixels here; a resize only projects them again); none of an older grid meanwhile.
    // An export (`now`) traces what is left at once
    const orbits = this.orbitsOf(d, now);
    const { levels, all, ic } = orbits ?? { levels: [], all: [], ic: [] };
    const path = gridPath(d.na, d.nr, this.x.range(), this.y.range());
    this.svg
      .select('.orbits')
      .selectAll('path')
      .data(all)
      .join('path')
      .attr('d', (c) => path(c) ?? '');
    this.svg
      .select('.orbit-ic')
      .selectAll('path')
      .data(ic)
      .join('path')
      .attr('d', (c) => path(c) ?? '');
    // how many orbits are drawn: none said while they are being traced
    if (orbits) this.root.dataset.levels = String(levels.length + ic.length);
    else delete this.root.dataset.levels;
  }

  /** The orbits of grid `d` if traced; else their tracing is started (`now`: finished at once). */
  private orbitsOf(d: PortraitData, now: boolean): PortraitOrbits | null {
    if (this.orbits?.data === d) return this.orbits.orbits;
    if (this.tracing?.data !== d) {
      this.tracing = { data: d, steps: orbitSteps(d.grid, d.nr, d.na, d.fixedPointInvariant, d.level) };
      if (!now) void this.trace(this.tracing);
    }
    if (!now) return null;
    this.orbits = { data: d, orbits: finish(this.tracing.steps) };
    this.tracing = null;
    return this.orbits.orbits;
  }

  /** One level per task; then the orbits are drawn (a newer grid, or an export, ends this). */
  private async trace(job: { data: PortraitData; steps: Generator<void, PortraitOrbits> }): Promise<void> {
    this.onBusy(true);
    try {
      for (;;) {
        await nextTask();
        if (this.tracing !== job) return;
        const r = job.steps.next();
        if (r.done) {
          this.tracing = null;
          this.orbits = { data: job.data, orbits: r.value };
          if (this.data === job.data) this.drawOrbits(job.data);
          return;
        }
      }
    } finally {
      this.onBusy(false);
    }
  }

  private tracing: { data: PortraitData; steps: Generator<void, PortraitOrbits> } | null = null;
  private orbits: { data: PortraitData; orbits: PortraitOrbits } | null = null;

  /** The flow (Ṙ, α̇) of eqs. (10)–(11) as arrows on a coarse subgrid of the core's cells. */
  private drawFlow(d: PortraitData): void {
    const arrows: { x: number; y: number; dx: number; dy: number }[] = [];
    const stepR = Math.max(1, Math.round(d.nr / 12));
    const stepA = Math.max(1, Math.round(d.na / 16));
    for (let i = Math.floor(stepR / 2); i < d.nr; i += stepR) {
      for (let j = Math.floor(stepA / 2); j < d.na; j += stepA) {
        const k = 3 * (i * d.na + j);
        const r = d.rCentres[i];
        const a = d.alphaCentres[j];
        // screen direction of (α̇, Ṙ)
        const dx = this.x(a + d.grid[k + 2]) - this.x(a);
        const dy = this.y(r + d.grid[k + 1]) - this.y(r);
        const n = Math.hypot(dx, dy);
        if (n > 0) arrows.push({ x: this.x(a), y: this.y(r), dx: (dx / n) * 11, dy: (dy / n) * 11 });
      }
    }
    this.svg
      .select('.arrows')
      .selectAll('line')
      .data(arrows)
      .join('line')
      .attr('x1', (a) => a.x - a.dx / 2)
      .attr('y1', (a) => a.y - a.dy / 2)
      .attr('x2', (a) => a.x + a.dx / 2)
      .attr('y2', (a) => a.y + a.dy / 2)
      .attr('marker-end', 'url(#portrait-arrow)');
    if (this.svg.select('defs').empty()) {
      this.svg
        .append('defs')
        .append('marker')
        .attr('id', 'portrait-arrow')
        .attr('viewBox', '0 0 10 10')
        .attr('refX', 6)
        .attr('refY', 5)
        .attr('markerWidth', 5)
        .attr('markerHeight', 5)
        .attr('orient', 'auto')
        .append('path')
        .attr('d', 'M0,0 L10,5 L0,10 z');
    }
  }

  /** The fixed points (R*, ±π/2). */
  private drawFixedPoints(d: PortraitData): void {
    const fixed = d.rStar !== null && d.rStar < d.rMax ? [Math.PI / 2, -Math.PI / 2] : [];
    this.svg
      .select('.fixed')
      .selectAll('circle')
      .data(fixed)
      .join('circle')
      .attr('cx', (a) => this.x(a))
      .attr('cy', this.y(d.rStar ?? 0))
      .attr('r', 5);
  }

  private drawTrajectory(): void {
    const b = this.buffer;
    if (!b || !this.data || this.size.w === 0) return;
    const r = b.column('r');
    const th = b.column('theta');
    const ph = b.column('phi');
    const rTop = this.data.rMax * 1.05;
    const alpha = (i: number) => wrapAngle(th[i] - ph[i]);
    // at the screen's resolution, each stretch once; the line breaks where α wraps around ±π.
    // While a run streams in, only the new samples are added (the frames redraw this every
    // animation frame): a new run or a halved buffer (a new generation) or new scales start the
    // path again
    const key = `${b.generation} ${this.x.range()} ${this.y.domain()} ${this.y.range()}`;
    if (this.traced?.buffer !== b || this.traced.key !== key || b.length < this.traced.path.length) {
      this.traced = { buffer: b, key, path: new PixelPath() };
    }
    this.traced.path.add(b.length, {
      x: (i) => this.x(alpha(i)),
      y: (i) => this.y(Math.min(r[i], rTop)),
      breakBefore: (i) => Math.abs(alpha(i) - alpha(i - 1)) > Math.PI,
    });
    const d = this.traced.path.d;
    this.svg
      .select('.trajectory')
      .selectAll('path')
      .data([d])
      .join('path')
      .attr('d', (s) => s);
    this.root.dataset.points = String(b.length);
    this.drawNow();
  }

  /** The trajectory's path as drawn: its buffer, the buffer's generation and the scales it was traced at. */
  private traced: { buffer: TrajectoryBuffer; key: string; path: PixelPath } | null = null;

  /** Where the animation is: a marker of its own over the plot, moved by the compositor (in the
   *  SVG, each move made the raster threads draw the orbits and the path under it again). */
  private drawNow(): void {
    const p = this.nowPoint();
    if (!p) {
      this.nowMarker.hidden = true;
      return;
    }
    this.nowMarker.hidden = false;
    this.nowMarker.style.transform = `translate(${p[0].toFixed(1)}px, ${p[1].toFixed(1)}px)`;
  }

  /** The marker's place in the plot's pixels (null: nothing to mark). */
  private nowPoint(): [number, number] | null {
    const b = this.buffer;
    if (!b || !this.data || b.length === 0) return null;
    const i = Math.max(0, Math.min(this.index, b.length - 1));
    const a = wrapAngle(b.column('theta')[i] - b.column('phi')[i]);
    return [this.x(a), this.y(Math.min(b.column('r')[i], this.data.rMax))];
  }

  /** An export draws the marker into the SVG, where the copy finds it; the next move takes it out. */
  private snapshotNow(): void {
    const p = this.nowPoint();
    this.svg
      .select('.now')
      .selectAll('circle')
      .data(p ? [p] : [])
      .join('circle')
      .attr('cx', (q) => q[0])
      .attr('cy', (q) => q[1])
      .attr('r', 6);
    this.nowInSvg = p !== null;
  }

  private nowInSvg = false;
}
