// A phase diagram of initial conditions (Fig. 4): φ_int across, R_int up; confined cells blue,
// escaping ones yellow, failed ones red; tiles painted as they arrive, coarse first; domain walls
// as contours; a hover readout; a click opens that initial condition in the trajectory view.

import * as d3 from 'd3';
import type { Level, MapSink } from '../phase/controller';
import { gridPath } from './grid-projection';
import { contourLines } from '../shared/contour-lines';
import { type Margins, marginsFor, placeTitles, xTickPadding } from './plot-margins';
import type { CachedTile } from '../phase/cache';
import { CONFINED, ESCAPED, FAILED, OUTCOMES, UNKNOWN, type MapInputs, type Rect, type StepChoice } from '../shared/tiles';

/** The paper's two colours and a third for failed cells (RGB), as the core defines them. */
export const COLOURS: Record<number, readonly [number, number, number]> = Object.fromEntries(OUTCOMES.map((o) => [o.code, o.rgb]));
const UNKNOWN_RGB: [number, number, number] = [236, 238, 241];
/** While a map fills in, its new pixels and its progress line reach the screen at most this
 *  often (a whole level at once): a tile arrives every few milliseconds, and every frame that
 *  changes the page costs its paint and commit, which the two cores then do not give the tile
 *  workers. */
const PAINT_EVERY_MS = 100;

export interface PhaseMapOptions {
  title: string;
  /** small multiple: fewer labels */
  compact?: boolean;
  onPick?: (phi: number, r: number) => void;
  /** cells coloured by their value instead of their code (the noisy probability map) */
  cell?: CellStyle;
  /** a plane of other quantities than (φ_int, R_int): its axis titles, plain ticks */
  axes?: { x: string; y: string };
}

/** How a map whose cells carry a number (a probability) paints and reads them. */
export interface CellStyle {
  rgb(code: number, value: number): readonly [number, number, number];
  /** the hover readout of a cell */
  text(code: number, value: number): string;
  /** the complete map's summary (its mean value), for data-confined and the canvas label */
  summary: 'mean value';
  /** the cells inside the drawn walls (default: the escaped ones) */
  inside?: (code: number, value: number) => boolean;
}

export interface PaintRecord {
  gen: number;
  m: number;
  level: number;
}

/** Margins (and where the axis titles sit) for the page's type, small multiples, and presentation
 *  mode's larger type (ticks 24 px, titles 28 px). */
const MARGIN = { top: 28, right: 12, bottom: 42, left: 50, labelX: 8, labelY: 14 };
const COMPACT = { top: 22, right: 6, bottom: 22, left: 28, labelX: 4, labelY: 10 };
const MARGIN_PRES = { top: 54, right: 18, bottom: 80, left: 92, labelX: 10, labelY: 26 };
const COMPACT_PRES = { top: 52, right: 12, bottom: 44, left: 64, labelX: 4, labelY: 22 };

let clipIds = 0;

/** 1234567 → "1,234,567": toLocaleString made an ICU formatter per progress line (90 ms of a
 *  phone's load at 4× CPU). */
function grouped(n: number): string {
  return String(n).replace(/\B(?=(\d{3})+(?!\d))/g, ',');
}

export class PhaseMapView implements MapSink {
  readonly root: HTMLElement;
  private canvas: HTMLCanvasElement;
  private svg: d3.Selection<SVGSVGElement, unknown, null, undefined>;
  private readout: HTMLElement;
  private progressText: HTMLElement;
  /** what the default view shows of the computation: a short status; the engine's account
   *  (tiles, cells/s, kernel, scheme and step) is one tap away, in `details` */
  private status: HTMLElement;
  private warning: HTMLElement;
  private image: ImageData | null = null;
  private res = 0;
  /** codes and values per level; the finest known one answers the hover */
  /** per level: codes and values row-major, and the core's cell centres of each column and row */
  private grids: { res: number; codes: Uint8Array; values: Float64Array; phis: Float64Array; radii: Float64Array; known: number }[] = [];
  private inputs: MapInputs | null = null;
  private gen = 0;
  private marker: { phi: number; r: number } | null = null;
  private x = d3.scaleLinear();
  private y = d3.scaleLinear();
  private size = { w: 0, h: 0 };
  readonly paints: PaintRecord[] = [];
  onComplete: (() => void) | null = null;
  /** how the map is computed (no shortcut, or which exact shortcuts), shown in the caption */
  mode = '';
  /** how the cells are stepped (the core's step and its stability limit), and the failed cells */
  private integration: HTMLElement;
  private failedNote: HTMLElement;
  private step: StepChoice | null | undefined;
  onBusy: ((busy: boolean) => void) | null = null;
  private title: string;

  constructor(
    container: HTMLElement,
    private readonly opts: PhaseMapOptions,
  ) {
    this.title = opts.title;
    this.root = document.createElement('figure');
    this.root.className = `phasemap${opts.compact ? ' compact' : ''}`;
    this.root.dataset.state = 'idle';
    container.appendChild(this.root);
    const plot = document.createElement('div');
    plot.className = 'phasemap-plot';
    this.root.appendChild(plot);
    this.canvas = document.createElement('canvas');
    this.canvas.setAttribute('role', 'img');
    this.canvas.setAttribute('aria-label', opts.title);
    plot.appendChild(this.canvas);
    this.svg = d3.select(plot).append('svg');
    const m = this.margin;
    this.svg
      .append('text')
      .attr('class', 'map-title')
      .attr('x', m.left)
      .attr('y', m.top - 8)
      .text(opts.title);
    this.svg.append('g').attr('class', 'axis axis-x');
    this.svg.append('g').attr('class', 'axis axis-y');
    if (!opts.compact) {
      this.svg
        .append('text')
        .attr('class', 'axis-label axis-label-x')
        .attr('text-anchor', 'middle')
        .text(opts.axes?.x ?? 'φ_int');
      this.svg
        .append('text')
        .attr('class', 'axis-label axis-label-y')
        .attr('text-anchor', 'middle')
        .text(opts.axes?.y ?? 'R_int / l');
    }
    // the walls inside the plot area less 2 px: d3's contour rings close along the map's edge,
    // and drawn there they would frame the map
    const clip = `walls-clip-${++clipIds}`;
    this.svg.append('clipPath').attr('id', clip).append('rect').attr('class', 'walls-clip');
    this.svg.append('path').attr('class', 'walls').attr('clip-path', `url(#${clip})`);
    this.svg.append('path').attr('class', 'walls-reference').attr('clip-path', `url(#${clip})`);
    // the comparison B's point (the parameter planes)
    const mb = this.svg.append('g').attr('class', 'ic-marker-b').attr('visibility', 'hidden');
    mb.append('rect').attr('x', -6).attr('y', -6).attr('width', 12).attr('height', 12).attr('transform', 'rotate(45)');
    const mk = this.svg.append('g').attr('class', 'ic-marker').attr('visibility', 'hidden');
    mk.append('circle').attr('r', 7);
    mk.append('line').attr('x1', -11).attr('x2', 11);
    mk.append('line').attr('y1', -11).attr('y2', 11);
    const caption = document.createElement('figcaption');
    this.progressText = document.createElement('span');
    this.progressText.className = 'map-progress';
    this.integration = document.createElement('span');
    this.integration.className = 'map-integration';
    this.failedNote = document.createElement('span');
    this.failedNote.className = 'map-failed';
    this.failedNote.setAttribute('role', 'status');
    this.failedNote.hidden = true;
    this.readout = document.createElement('span');
    this.readout.className = 'map-readout';
    this.warning = document.createElement('span');
    this.warning.className = 'map-warning';
    this.warning.hidden = true;
    const details = document.createElement('details');
    details.className = 'map-details';
    this.status = document.createElement('summary');
    this.status.className = 'map-status';
    // a map below the screen is computed when it comes near (app/deferral.ts)
    this.status.textContent = 'not computed yet: it starts on screen';
    details.append(this.status, this.progressText, this.integration);
    caption.append(this.warning, this.failedNote, details, this.readout);
    this.root.appendChild(caption);
    plot.addEventListener('pointermove', (e) => this.hover(e));
    plot.addEventListener('pointerleave', () => (this.readout.textContent = ''));
    plot.addEventListener('click', (e) => this.click(e));
    new ResizeObserver(() => this.layout()).observe(plot);
  }

  private get margin(): Margins {
    return this.opts.compact ? marginsFor(COMPACT, COMPACT_PRES) : marginsFor(MARGIN, MARGIN_PRES);
  }

  private layout(): void {
    const plot = this.canvas.parentElement!;
    const w = plot.clientWidth;
    const h = plot.clientHeight;
    if (w <= 0 || h <= 0) return;
    this.size = { w, h };
    const m = this.margin;
    this.svg.attr('width', w).attr('height', h);
    this.svg
      .select('.walls-clip')
      .attr('x', m.left + 2)
      .attr('y', m.top + 2)
      .attr('width', Math.max(0, w - m.left - m.right - 4))
      .attr('height', Math.max(0, h - m.top - m.bottom - 4));
    Object.assign(this.canvas.style, {
      left: `${m.left}px`,
      top: `${m.top}px`,
      width: `${Math.max(0, w - m.left - m.right)}px`,
      height: `${Math.max(0, h - m.top - m.bottom)}px`,
    });
    this.axes();
  }

  private axes(): void {
    if (!this.inputs || this.size.w === 0) return;
    const g = this.inputs.grid;
    const m = this.margin;
    const { w, h } = this.size;
    this.x.domain([g.phi_min, g.phi_max]).range([m.left, w - m.right]);
    this.y.domain([g.r_min, g.r_max]).range([h - m.bottom, m.top]);
    // the axes and titles are laid out again only when what they show changes: placing the title
    // measures it (a layout read), and every change of a slider begins a map
    const html = document.documentElement.dataset;
    const title = this.svg.select('.map-title').text();
    const key = [g.phi_min, g.phi_max, g.r_min, g.r_max, w, h, html.pres, html.theme, html.ui, title, ...this.names].join(' ');
    if (key !== this.axesFor) {
      this.axesFor = key;
      this.drawAxes(w, h);
    }
    this.drawWalls();
    this.drawReference();
    this.drawMarker();
  }

  private axesFor = '';

  private drawAxes(w: number, h: number): void {
    const g = this.inputs!.grid;
    const m = this.margin;
    const ticks = this.opts.compact ? 3 : 5;
    const span = g.phi_max - g.phi_min;
    const step = this.opts.compact ? Math.PI : span > 1.5 * Math.PI ? Math.PI / 2 : Math.PI / 4;
    const values: number[] = [];
    for (let v = Math.ceil(g.phi_min / step - 1e-9) * step; v <= g.phi_max + 1e-9; v += step) values.push(v);
    const axisX = d3.axisBottom(this.x).tickPadding(xTickPadding());
    const piTicks = span >= Math.PI / 2 && !this.opts.axes ? axisX.tickValues(values).tickFormat((v) => piLabel(Number(v))) : axisX.ticks(ticks);
    this.svg
      .select<SVGGElement>('.axis-x')
      .attr('transform', `translate(0,${h - m.bottom})`)
      .call(piTicks);
    this.svg.select<SVGGElement>('.axis-y').attr('transform', `translate(${m.left},0)`).call(d3.axisLeft(this.y).ticks(ticks));
    placeTitles(this.svg, m, w, h);
  }

  // ---- MapSink ----

  begin(levels: Level[], inputs: MapInputs, gen: number): void {
    this.inputs = inputs;
    this.gen = gen;
    const res = levels[levels.length - 1].res;
    this.res = res;
    // one grid per level index (passes of a probability map add realisations to the same grid)
    const distinct = levels.filter((l, i) => levels.findIndex((o) => o.index === l.index) === i);
    this.grids = distinct.map((l) => ({
      res: l.res,
      codes: new Uint8Array(l.res * l.res).fill(UNKNOWN),
      values: new Float64Array(l.res * l.res),
      phis: new Float64Array(l.res).fill(Number.NaN),
      radii: new Float64Array(l.res).fill(Number.NaN),
      known: 0,
    }));
    this.canvas.width = res;
    this.canvas.height = res;
    const ctx = this.canvas.getContext('2d')!;
    this.image = ctx.createImageData(res, res);
    // one 32-bit fill (little-endian RGBA), not a loop of small arrays: this runs on every change
    new Uint32Array(this.image.data.buffer).fill((255 << 24) | (UNKNOWN_RGB[2] << 16) | (UNKNOWN_RGB[1] << 8) | UNKNOWN_RGB[0]);
    ctx.putImageData(this.image, 0, 0);
    clearTimeout(this.flushTimer);
    this.flushTimer = undefined;
    this.dirty = null;
    this.svg.select('.walls').attr('d', null);
    this.step = undefined;
    this.integration.textContent = '';
    this.failedNote.hidden = true;
    this.root.dataset.state = 'busy';
    this.root.dataset.res = String(res);
    delete this.root.dataset.whole;
    this.onBusy?.(true);
    this.axes();
  }

  tile(level: Level, rect: Rect, tile: CachedTile, _fromCache: boolean): void {
    const grid = this.grids[level.index];
    if (!grid || !this.image) return;
    if (tile.step !== undefined && this.step === undefined) this.showStep(tile.step);
    // the core's centres (a tile that failed in its worker brings none: its neighbours have them)
    tile.phis.forEach((v, j) => {
      grid.phis[rect.col0 + j] = v;
    });
    tile.radii.forEach((v, i) => {
      grid.radii[rect.row0 + i] = v;
    });
    for (let k = 0; k < rect.rows * rect.cols; k++) {
      const col = rect.col0 + (k % rect.cols);
      const row = rect.row0 + Math.floor(k / rect.cols);
      const i = row * grid.res + col;
      if (grid.codes[i] === UNKNOWN && tile.codes[k] !== UNKNOWN) grid.known++;
      grid.codes[i] = tile.codes[k];
      grid.values[i] = tile.values[k];
    }
    // a coarse tile paints blocks only where the full level has nothing yet
    const scale = this.res / level.res;
    const data = this.image.data;
    const x0 = Math.floor(rect.col0 * scale);
    const x1 = Math.ceil((rect.col0 + rect.cols) * scale);
    const y0 = Math.floor(rect.row0 * scale);
    const y1 = Math.ceil((rect.row0 + rect.rows) * scale);
    for (let fy = y0; fy < y1; fy++) {
      for (let fx = x0; fx < x1; fx++) {
        if (level.index < this.grids.length - 1 && this.finerKnown(level.index, fx, fy)) continue;
        const cc = Math.min(grid.res - 1, Math.floor(fx / scale));
        const cr = Math.min(grid.res - 1, Math.floor(fy / scale));
        const c = cr * grid.res + cc;
        const rgb =
          grid.codes[c] === UNKNOWN
            ? UNKNOWN_RGB
            : this.opts.cell
              ? this.opts.cell.rgb(grid.codes[c], grid.values[c])
              : (COLOURS[grid.codes[c]] ?? UNKNOWN_RGB);
        // image row 0 is the top: the largest R_int
        const pi = ((this.res - 1 - fy) * this.res + fx) * 4;
        data[pi] = rgb[0];
        data[pi + 1] = rgb[1];
        data[pi + 2] = rgb[2];
      }
    }
    this.dirty = this.dirty
      ? { x0: Math.min(this.dirty.x0, x0), x1: Math.max(this.dirty.x1, x1), y0: Math.min(this.dirty.y0, y0), y1: Math.max(this.dirty.y1, y1) }
      : { x0, x1, y0, y1 };
    this.paints.push({ gen: this.gen, m: this.inputs?.params.m ?? NaN, level: level.index });
    if (grid.known === grid.res * grid.res) {
      // a whole picture on screen, at this level's resolution (the bench times Fig. 4's seven)
      this.flush();
      this.root.dataset.whole = String(level.res);
      this.drawWalls();
    } else if (this.flushTimer === undefined) {
      this.flushTimer = setTimeout(() => this.flush(), PAINT_EVERY_MS);
    }
  }

  /** The pixels written since the last flush, onto the canvas in one put. */
  private flush(): void {
    clearTimeout(this.flushTimer);
    this.flushTimer = undefined;
    const d = this.dirty;
    if (!d || !this.image) return;
    this.dirty = null;
    this.canvas.getContext('2d')!.putImageData(this.image, 0, 0, d.x0, this.res - d.y1, d.x1 - d.x0, d.y1 - d.y0);
  }

  /** the part of the image written but not yet put on the canvas, in full-resolution pixels */
  private dirty: { x0: number; x1: number; y0: number; y1: number } | null = null;
  private flushTimer: ReturnType<typeof setTimeout> | undefined;

  /** Is pixel (fx, fy) of the full resolution known in a level finer than `index`? */
  private finerKnown(index: number, fx: number, fy: number): boolean {
    for (let k = index + 1; k < this.grids.length; k++) {
      const g = this.grids[k];
      const s = this.res / g.res;
      if (g.codes[Math.floor(fy / s) * g.res + Math.floor(fx / s)] !== UNKNOWN) return true;
    }
    return false;
  }

  private lastProgress: [number, number, number] = [0, 0, 0];

  /** Say how the map is computed (the caption's last part). */
  setMode(mode: string): void {
    this.mode = mode;
    this.writeProgress();
  }

  /** The progress line follows with the pixels (PAINT_EVERY_MS): a tile arrives every few
   *  milliseconds. */
  progress(done: number, total: number, cellsPerSecond: number): void {
    this.lastProgress = [done, total, cellsPerSecond];
    if (this.progressTimer !== undefined) return;
    this.progressTimer = setTimeout(() => this.writeProgress(), PAINT_EVERY_MS);
  }

  private progressTimer: ReturnType<typeof setTimeout> | undefined;

  private writeProgress(): void {
    clearTimeout(this.progressTimer);
    this.progressTimer = undefined;
    const [done, total, cellsPerSecond] = this.lastProgress;
    const rate = cellsPerSecond > 0 ? ` · ${grouped(Math.round(cellsPerSecond))} cells/s` : '';
    this.progressText.textContent = `tiles ${done} / ${total}${rate}${this.mode ? ` · ${this.mode}` : ''}`;
    this.status.textContent = total > 0 && done < total ? `computing: ${done} of ${total} tiles` : 'how this map was computed';
    // an approximate map says so in the default view, not only in the details
    const approximate = this.mode.includes('APPROXIMATE');
    this.warning.hidden = !approximate;
    this.warning.textContent = approximate ? this.mode.slice(this.mode.indexOf('APPROXIMATE')) : '';
    this.root.dataset.mode = this.mode;
    this.root.dataset.tilesDone = String(done);
    this.root.dataset.tilesTotal = String(total);
  }

  /** The caption's account of the step the cells take: the one asked for, or the scheme's
   *  stability limit where that is smaller (wasm-core/src/step_limit.rs). */
  private showStep(step: StepChoice | null): void {
    this.step = step;
    if (!step) {
      this.integration.textContent = 'adaptive DP5, a step per cell';
      this.root.dataset.dt = '';
      return;
    }
    const names: Record<StepChoice['scheme'], string> = { etdrk4: 'ETDRK4', exp_heun: 'exponential Heun', rk4: 'RK4', heun: 'Heun' };
    const dt = (v: number) => String(Number(v.toPrecision(3)));
    const settings = this.inputs?.settings;
    const overdamped = settings?.model === 'overdamped';
    // eqs. (5)–(6) have no friction to solve exactly: the exponential schemes are RK4 and Heun there
    const scheme = overdamped && step.scheme === 'etdrk4' ? 'RK4' : overdamped && step.scheme === 'exp_heun' ? 'Heun' : names[step.scheme];
    // the accuracy step is dt in the parameters' time unit, 1/max(1, |ω| + v0/R_c, |ω + M/γ_R|)
    // (step_limit.rs); the stability limit can be smaller still
    const limited = step.used < step.accuracy;
    const scaled = step.accuracy < step.requested ? ` (${dt(step.requested)} in units of the fastest turning rate)` : '';
    const stepped = limited
      ? `${scheme}, dt = ${dt(step.used)}: the stability limit at these parameters, below the accuracy step ${dt(step.accuracy)}`
      : `${scheme}, dt = ${dt(step.used)}${scaled}`;
    // a noise-free overdamped cell is decided by its orbit of the invariant (classify/orbit.rs)
    const orbit = overdamped && step.scheme === 'etdrk4' && settings?.early.settle;
    this.integration.textContent = orbit ? `exact orbits of the invariant (eq. 12); ${stepped} where an orbit is degenerate` : stepped;
    this.root.dataset.dt = String(step.used);
    this.root.dataset.dtLimited = String(limited);
  }

  complete(): void {
    this.flush();
    this.writeProgress();
    this.root.dataset.state = 'idle';
    const full = this.grids[this.grids.length - 1];
    let confined = 0;
    let failed = 0;
    if (this.opts.cell) for (const v of full.values) confined += v;
    else for (const c of full.codes) if (c === CONFINED) confined++;
    if (!this.opts.cell) for (const c of full.codes) if (c === FAILED) failed++;
    // a failed cell is no result: left out of the fraction, and said
    const fraction = confined / Math.max(1, full.codes.length - failed);
    this.root.dataset.failed = String(failed);
    this.failedNote.hidden = failed === 0;
    this.failedNote.textContent = failed
      ? `${failed} ${failed === 1 ? 'cell' : 'cells'} failed (red): the integration left the bounds of the equations there; left out of the confined fraction`
      : '';
    this.root.dataset.confined = String(fraction);
    const what = this.opts.cell ? 'mean probability of confinement' : 'confined fraction';
    this.canvas.setAttribute('aria-label', `${this.title}: ${what} ${(fraction * 100).toFixed(0)} %`);
    this.drawWalls();
    this.onBusy?.(false);
    this.onComplete?.();
  }

  /** A tile failed; the scheduler still delivers it (as failed cells), so the map completes. */
  error(message: string): void {
    this.progressText.textContent = `error: ${message}`;
  }

  // ---- reading ----

  /** The finest known cell at (φ, R), or null. */
  cellAt(phi: number, r: number): { code: number; value: number; phi: number; r: number } | null {
    const g = this.inputs?.grid;
    if (!g) return null;
    for (let k = this.grids.length - 1; k >= 0; k--) {
      const grid = this.grids[k];
      const col = Math.floor(((phi - g.phi_min) / (g.phi_max - g.phi_min)) * grid.res);
      const row = Math.floor(((r - g.r_min) / (g.r_max - g.r_min)) * grid.res);
      if (col < 0 || row < 0 || col >= grid.res || row >= grid.res) return null;
      const code = grid.codes[row * grid.res + col];
      if (code === UNKNOWN) continue;
      // the cell's centre, as the core sampled it
      return { code, value: grid.values[row * grid.res + col], phi: grid.phis[col], r: grid.radii[row] };
    }
    return null;
  }

  /** The full-resolution codes (row 0 = smallest R) and values, with the map's inputs and the
   *  step its cells took (null: adaptive DP5). */
  data(): { res: number; codes: Uint8Array; values: Float64Array; phis: Float64Array; radii: Float64Array; inputs: MapInputs; step: StepChoice | null } | null {
    const full = this.grids[this.grids.length - 1];
    if (!full || !this.inputs) return null;
    return { res: full.res, codes: full.codes, values: full.values, phis: full.phis, radii: full.radii, inputs: this.inputs, step: this.step ?? null };
  }

  setMarker(phi: number, r: number): void {
    this.marker = { phi, r };
    this.drawMarker();
  }

  private markerB: { phi: number; r: number } | null = null;

  /** A second point, the comparison B's (null: none). */
  setMarkerB(point: { phi: number; r: number } | null): void {
    this.markerB = point;
    this.drawMarker();
  }

  private drawMarker(): void {
    const g = this.inputs?.grid;
    if (!g) return;
    const place = (sel: string, p: { phi: number; r: number } | null) => {
      const inside = p !== null && p.phi >= g.phi_min && p.phi <= g.phi_max && p.r >= g.r_min && p.r <= g.r_max;
      const mk = this.svg.select(sel).attr('visibility', inside ? 'visible' : 'hidden');
      if (p) mk.attr('transform', `translate(${this.x(p.phi)},${this.y(p.r)})`);
    };
    place('.ic-marker', this.marker);
    place('.ic-marker-b', this.markerB);
  }

  private reference: { res: number; escaped: number[] } | null = null;

  /** Another map's domain walls drawn over this one, dashed (the noise-free walls over the
   *  probability map); its codes row-major at `res` per side. */
  setReferenceWalls(res: number, codes: Uint8Array | null): void {
    this.reference = codes ? { res, escaped: Array.from(codes, (c) => (c === ESCAPED ? 1 : 0)) } : null;
    if (!codes) this.svg.select('.walls-reference').attr('d', null);
    this.drawReference();
  }

  /** the hover readout's names of the two axes */
  private names: [string, string] = ['φ_int', 'R_int'];

  /** Another plane's axis titles (and the readout's names). */
  setAxes(x: string, y: string): void {
    if (this.names[0] === x && this.names[1] === y) return;
    this.names = [x, y];
    this.svg.select('.axis-label-x').text(x);
    this.svg.select('.axis-label-y').text(y);
  }

  /** The title over the map. */
  setTitle(title: string): void {
    // a change of the DOM costs the next forced layout of the page: only when it changes
    if (title === this.title) return;
    this.title = title;
    this.svg.select('.map-title').text(title);
    this.canvas.setAttribute('aria-label', title);
  }

  private drawReference(): void {
    if (!this.reference || this.size.w === 0) return;
    const { res, escaped } = this.reference;
    const wall = contourLines(escaped, res, res, 0.5);
    this.svg.select('.walls-reference').attr('d', gridPath(res, res, this.x.range(), this.y.range())(wall) ?? null);
  }

  private drawWalls(): void {
    // the finest complete level: walls are the contour between escaped (1) and the rest (0), not
    // the map's edge
    const grid = [...this.grids].reverse().find((gr) => gr.known === gr.res * gr.res);
    const g = this.inputs?.grid;
    if (!grid || !g || this.size.w === 0) return;
    const inside = this.opts.cell?.inside;
    const escaped = Array.from(grid.codes, (c, i) => ((inside ? inside(c, grid.values[i]) : c === ESCAPED) ? 1 : 0));
    const wall = contourLines(escaped, grid.res, grid.res, 0.5);
    this.svg.select('.walls').attr('d', gridPath(grid.res, grid.res, this.x.range(), this.y.range())(wall) ?? null);
  }

  private local(e: PointerEvent | MouseEvent): { phi: number; r: number } | null {
    const rect = this.canvas.getBoundingClientRect();
    if (e.clientX < rect.left || e.clientX > rect.right || e.clientY < rect.top || e.clientY > rect.bottom) return null;
    const plot = this.canvas.parentElement!.getBoundingClientRect();
    return { phi: this.x.invert(e.clientX - plot.left), r: this.y.invert(e.clientY - plot.top) };
  }

  private hover(e: PointerEvent): void {
    const p = this.local(e);
    const c = p && this.cellAt(p.phi, p.r);
    if (!c) {
      this.readout.textContent = '';
      return;
    }
    if (this.opts.cell) {
      const [x, y] = this.names;
      this.readout.textContent = `${x} = ${c.phi.toFixed(3)}, ${y} = ${c.r.toFixed(3)}: ${this.opts.cell.text(c.code, c.value)}`;
      return;
    }
    const fate = Number.isNaN(c.value)
      ? `${c.code === CONFINED ? 'confined' : 'escapes'} (filled from its neighbours by the refinement, not integrated)`
      : c.code === CONFINED
        ? `confined, R(T) = ${c.value.toFixed(3)}`
        : c.code === ESCAPED
          ? `escapes at t = ${c.value.toFixed(1)}`
          : `failed at t = ${c.value.toFixed(1)}`;
    this.readout.textContent = `φ_int = ${c.phi.toFixed(3)}, R_int = ${c.r.toFixed(3)}: ${fate}`;
  }

  private click(e: MouseEvent): void {
    const p = this.local(e);
    const c = p && this.cellAt(p.phi, p.r);
    if (c && this.opts.onPick) this.opts.onPick(c.phi, c.r);
  }
}

function piLabel(v: number): string {
  const k = Math.round((v / Math.PI) * 4);
  if (Math.abs(v - (k * Math.PI) / 4) > 1e-9) return v.toFixed(1);
  if (k === 0) return '0';
  const map: Record<number, string> = { 4: 'π', [-4]: '−π', 2: 'π/2', [-2]: '−π/2', 1: 'π/4', [-1]: '−π/4', 3: '3π/4', [-3]: '−3π/4' };
  return map[k] ?? `${k / 4}π`;
}
