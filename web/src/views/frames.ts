// The trajectory in the rest frame or in the rotating frame (Figs. 3a–b, 5a–d): the path on a
// canvas, and in SVG the axes (units of l), the rotation centre, the predicted circles, the
// initial (green) and current (red) positions and the dumbbell with its swim direction.

import * as d3 from 'd3';
import type { TrajectoryBuffer } from '../trajectory/buffer';
import { nextTask } from './next-task';
import { marginsFor, xTickPadding } from './plot-margins';

export type FrameKind = 'rest' | 'rotating';

export interface Geometry {
  l: number;
  mu: number;
  omega: number;
}

export interface Overlay {
  r: number;
  label: string;
  /** unstable circles are drawn fainter */
  stable: boolean;
}

export interface Initial {
  x: number;
  y: number;
  phi: number;
}

/** An ensemble's swimmers, moving with the clock: their rest-frame positions at
 *  `samples` times evenly spaced on [0, tEnd], swimmer-major, x then y. */
export interface Cloud {
  xy: Float64Array;
  swimmers: number;
  samples: number;
  tEnd: number;
  omega: number;
  tails: boolean;
}

/** A measured track over the frames (a fit's data): rest-frame samples, t from the fitted
 *  state's time 0, and ω to turn them into the rotating frame. */
export interface TrackOverlay {
  t: Float64Array;
  x: Float64Array;
  y: Float64Array;
  omega: number;
}

/** Samples behind each point of a cloud with tails. */
const TAIL_SAMPLES = 4;

export interface FrameOptions {
  kind: FrameKind;
  title: string;
  /** drag the swimmer's start marker: place it (rest frame only) */
  onPlace?: (x: number, y: number) => void;
  /** drag the initial arrow: set φ_int */
  onAim?: (phi: number) => void;
  /** the path is being drawn over several animation frames (true), or is whole again (false) */
  onDrawing?: (drawing: boolean) => void;
}

/** Margins and axis-label offsets, for the page's type and presentation mode's larger type. */
const MARGINS = {
  normal: { top: 34, right: 14, bottom: 52, left: 58, labelX: 46, labelY: 44 },
  pres: { top: 46, right: 18, bottom: 78, left: 92, labelX: 70, labelY: 62 },
};
const margin = () => marginsFor(MARGINS.normal, MARGINS.pres);
const ARROW_PX = 46;
/** half the side of a drag's touch target */
const HIT_RADIUS = 22;

/** Segments per stroke of the path. */
const STROKE_PIECE = 256;
/** What a software rasteriser (Chromium without a GPU) takes per segment of a stroked path:
 *  30,000 segments of a rosette took 220–265 ms on a 1200² canvas, 1–7 ms to record (2026-12) */
const RASTER_MS_PER_SEGMENT = 0.008;
/** The most segments of the path, and of the trail, one animation frame draws. The canvas is
 *  rasterised on the main thread in the frame's commit: an overdamped T = 10⁴ run arrived in one
 *  or two messages, and its 25,000 segments held one frame for 150–250 ms (a trace: 186 ms of CPU
 *  in one BeginMainFrame, 12 ms of it script). A longer path is drawn over the next frames. */
const SEGMENTS_PER_FRAME = 2000;

/** What the canvas and the legend take from the style sheet, read once per look (below). */
interface FrameLook {
  pathWidth: number;
  path: string;
  future: string;
  comparison: string;
  cloud: string;
  /** the legend's font, for measuring its labels on a canvas rather than in the layout */
  legendFont: string;
  /** the frame title's right end, in px from the svg's left edge */
  titleEnd: number;
  /** the width kept clear at the top right for the figure's PNG/SVG buttons */
  exportsWidth: number;
}

/** How many times the viewport has been resized: the type scales with it in a slide. Counted
 *  from the resize event, because reading window.innerWidth in every draw forced a layout there
 *  (866 ms of a phone's load at Lighthouse's 4× slowdown). */
let viewportEpoch = 0;
addEventListener('resize', () => viewportEpoch++);

/** The style sheet's inputs to a frame's look: the mode, the theme, the interface and the
 *  viewport. */
function lookKey(size: number): string {
  const html = document.documentElement.dataset;
  return [html.pres, html.theme, html.ui, size, viewportEpoch].join(' ');
}

/** One observer for both frames: a report measures every frame before any resizes, so that the
 *  second frame's measure does not lay out again what the first one's resize just wrote (a
 *  forced layout of 67 ms in a phone's load at Lighthouse's 4× slowdown, 2026-12).
 *  A frame's first size is drawn in a task of its own, after the paint: in the observer, the
 *  two frames' first drawing (their axes, layers and marks, in code not yet compiled) was
 *  60–112 ms of the load's longest frame, 200 ms under random use (2026-12-25). Later sizes are
 *  drawn at once, so that a resized frame never shows its old drawing. */
const framesOf = new WeakMap<Element, FrameView>();
let frameObserver: ResizeObserver | null = null;
function observeFrame(frame: FrameView): void {
  frameObserver ??= new ResizeObserver((entries) => {
    const sized = entries.flatMap((e) => {
      const f = framesOf.get(e.target);
      return f ? [[f, f.measureSize(), f.drawn] as const] : [];
    });
    for (const [f, size, drawn] of sized) {
      if (drawn) f.resize(size);
      else void nextTask().then(() => f.resize(size));
    }
  });
  framesOf.set(frame.root, frame);
  frameObserver.observe(frame.root);
}

/** A canvas layer of a frame (`.frame canvas` stacks them over one another). */
function layer(): HTMLCanvasElement {
  const c = document.createElement('canvas');
  c.setAttribute('aria-hidden', 'true');
  return c;
}

/** The layers that hold nothing since their last resize or clear: clearing one of them again is
 *  work for nothing (a load cleared the path and the trail layers before anything was drawn, and
 *  the top layer, B's and the cloud's, is blank unless they are on). */
const blank = new WeakSet<HTMLCanvasElement>();

/** Clear a whole canvas (nothing to do when it is blank). */
function clear(c: HTMLCanvasElement): void {
  if (blank.has(c)) return;
  blank.add(c);
  const ctx = c.getContext('2d');
  if (!ctx) return;
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.clearRect(0, 0, c.width, c.height);
}

export class FrameView {
  readonly root: HTMLElement;
  private canvas: HTMLCanvasElement;
  private svg: d3.Selection<SVGSVGElement, unknown, null, undefined>;
  private plot: d3.Selection<SVGGElement, unknown, null, undefined>;
  private x = d3.scaleLinear();
  private y = d3.scaleLinear();
  private size = 0;
  private margin: (typeof MARGINS)['normal'] = MARGINS.normal;
  private extent = 3;
  private buffer: TrajectoryBuffer | null = null;
  private geometry: Geometry = { l: 1, mu: 1, omega: 1 };
  private initial: Initial = { x: 0, y: 0, phi: 0 };
  private index = -1;
  /** the clock (the cloud follows it between samples) */
  private time = 0;
  private cloud: Cloud | null = null;
  private track: TrackOverlay | null = null;
  /** the comparison's trajectory (B), drawn over the path; its whole path cached like the path */
  private comparison: TrajectoryBuffer | null = null;
  private comparisonCache = document.createElement('canvas');
  private comparisonDirty = true;
  /** the whole path, on its own canvas under the trail: the compositor stacks the layers, so a
   *  frame of the animation strokes only the trail's new segments, and copies no full-size
   *  image (two copies per frame and view were most of a frame's cost without a GPU) */
  private pathCache = layer();
  private pathDirty = true;
  /** the cache is drawn again from the start (a new scale, run or look), not only extended */
  private pathFull = true;
  /** the cache holds the path up to this sample; while a run streams in only the rest is added */
  private pathDrawn = 0;
  private pathLook = '';
  /** the trail up to sample `pastUpto`, extended as the animation advances, on its own layer */
  private pastCache = layer();
  private pastUpto = -1;
  private pastDecimation = 1;
  private lastLength = 0;
  private lastBuffer: TrajectoryBuffer | null = null;
  /** while samples stream in, the whole path is redrawn at most this often (adaptive) */
  private streaming = false;
  private nextPathAt = 0;
  private pathTimer: ReturnType<typeof setTimeout> | undefined;
  /** the animation frame that goes on drawing a path or trail longer than SEGMENTS_PER_FRAME */
  private pathFrame = 0;
  /** the style sheet's values, read again only when their inputs change: a computed-style read
   *  after a change of the DOM recalculates the page's style, and a slider move changes it */
  private look: FrameLook | null = null;
  private lookFor = '';
  /** a canvas repaint is due: the calls of one task (new data, the clock, B) paint once */
  private paintPending = false;
  private measure = document.createElement('canvas').getContext('2d');

  constructor(
    container: HTMLElement,
    private readonly opts: FrameOptions,
  ) {
    this.root = document.createElement('figure');
    this.root.className = `frame frame-${opts.kind}`;
    this.root.dataset.frame = opts.kind;
    container.appendChild(this.root);
    // three layers, bottom up: the path, the trail, and B with the cloud (this.canvas)
    this.canvas = layer();
    this.root.append(this.pathCache, this.pastCache, this.canvas);
    this.svg = d3.select(this.root).append('svg').attr('role', 'img');
    this.svg.append('title').text(opts.title);
    this.plot = this.svg.append('g');
    this.plot.append('g').attr('class', 'axis axis-x');
    this.plot.append('g').attr('class', 'axis axis-y');
    this.plot
      .append('text')
      .attr('class', 'axis-label axis-label-x')
      .attr('text-anchor', 'middle')
      .text(opts.kind === 'rest' ? 'x / l' : 'x′ / l');
    this.plot
      .append('text')
      .attr('class', 'axis-label axis-label-y')
      .attr('text-anchor', 'middle')
      .text(opts.kind === 'rest' ? 'y / l' : 'y′ / l');
    this.svg.append('text').attr('class', 'frame-title').attr('x', MARGINS.normal.left).attr('y', 22).text(opts.title);
    this.plot.append('g').attr('class', 'overlays');
    const centre = this.plot.append('g').attr('class', 'centre');
    centre.append('line').attr('x1', -7).attr('x2', 7);
    centre.append('line').attr('y1', -7).attr('y2', 7);
    this.plot.append('circle').attr('class', 'marker-initial').attr('r', 7);
    this.plot.append('circle').attr('class', 'marker-current').attr('r', 7);
    const body = this.plot.append('g').attr('class', 'dumbbell');
    body.append('line').attr('class', 'rod');
    body.append('line').attr('class', 'swim').attr('marker-end', `url(#arrow-${opts.kind})`);
    body.append('circle').attr('class', 'bead bead-heavy');
    body.append('circle').attr('class', 'bead bead-light');
    const defs = this.svg.append('defs');
    defs
      .append('marker')
      .attr('id', `arrow-${opts.kind}`)
      .attr('viewBox', '0 0 10 10')
      .attr('refX', 8)
      .attr('refY', 5)
      .attr('markerWidth', 5)
      .attr('markerHeight', 5)
      .attr('orient', 'auto-start-reverse')
      .append('path')
      .attr('d', 'M0,0 L10,5 L0,10 z');
    if (opts.onAim) {
      const aim = this.plot.append('g').attr('class', 'aim');
      aim.append('line').attr('marker-end', `url(#arrow-${opts.kind})`);
      aim.append('circle').attr('class', 'aim-handle').attr('r', 9);
    }
    // the touch targets of the two drags, 44 px across (WCAG 2.5.5): elsewhere a swipe scrolls
    if (opts.onPlace) this.plot.append('circle').attr('class', 'hit hit-place').attr('r', HIT_RADIUS).attr('aria-hidden', 'true');
    if (opts.onAim) this.plot.append('circle').attr('class', 'hit hit-aim').attr('r', HIT_RADIUS).attr('aria-hidden', 'true');
    if (opts.onPlace || opts.onAim) this.enableDrag();
    // a hidden legend label, there from the start: the look reads the legend's font from it in
    // the observer's first report, where the layout is clean, not when the circles first come
    this.plot.append('g').attr('class', 'legend-probe').attr('visibility', 'hidden').attr('aria-hidden', 'true').append('text');
    // the first size comes with the observer's first report, after the page's first layout: a
    // measure here would lay out the page while it is still being built
    observeFrame(this);
  }

  /** Whether the frame has been drawn at a size yet. */
  get drawn(): boolean {
    return this.size > 0;
  }

  /** The observer's first half: the size and the look read while the layout is clean (before
   *  any frame of this report writes); the second half, `resize`, writes. */
  measureSize(): number {
    const size = Math.floor(Math.min(this.root.clientWidth, this.root.clientHeight || this.root.clientWidth));
    if (size > 0) this.currentLook(size);
    return size;
  }

  resize(size = this.measureSize()): void {
    const m = margin();
    if (size <= 0 || (size === this.size && m === this.margin)) return;
    this.size = size;
    this.margin = m;
    const dpr = window.devicePixelRatio || 1;
    for (const c of [this.pathCache, this.pastCache, this.canvas]) {
      c.width = size * dpr;
      c.height = size * dpr;
      c.style.width = `${size}px`;
      c.style.height = `${size}px`;
      blank.add(c);
    }
    // a new size cleared every layer: the path is drawn again now, not after a streaming pause
    this.nextPathAt = 0;
    this.svg.attr('width', size).attr('height', size).attr('viewBox', `0 0 ${size} ${size}`);
    this.rescale();
  }

  private rescale(): void {
    const M = this.margin;
    const inner = this.size - Math.max(M.left + M.right, M.top + M.bottom);
    const x0 = M.left;
    const y0 = M.top;
    this.x.domain([-this.extent, this.extent]).range([x0, x0 + inner]);
    this.y.domain([-this.extent, this.extent]).range([y0 + inner, y0]);
    const ticks = this.size > 420 ? 7 : 5;
    this.plot
      .select<SVGGElement>('.axis-x')
      .attr('transform', `translate(0,${y0 + inner})`)
      .call(d3.axisBottom(this.x).ticks(ticks).tickPadding(xTickPadding()));
    this.plot.select<SVGGElement>('.axis-y').attr('transform', `translate(${x0},0)`).call(d3.axisLeft(this.y).ticks(ticks));
    this.plot
      .select('.axis-label-x')
      .attr('x', x0 + inner / 2)
      .attr('y', y0 + inner + M.labelX);
    this.plot.select('.axis-label-y').attr('transform', `translate(${x0 - M.labelY},${y0 + inner / 2}) rotate(-90)`);
    this.svg
      .select('.frame-title')
      .attr('x', x0)
      .attr('y', M.top - 12);
    this.plot.select('.centre').attr('transform', `translate(${this.x(0)},${this.y(0)})`);
    this.pathDirty = true;
    this.pathFull = true;
    this.comparisonDirty = true;
    this.draw();
  }

  /** New data (or more of it): the extent follows the largest radius. */
  setData(buffer: TrajectoryBuffer, geometry: Geometry, initial: Initial, minExtent: number, streaming = false): void {
    // presentation mode changes the margins even where the frame keeps its size (a size of its
    // own comes with the observer: a measure here would lay the page out on every new sample)
    if (margin() !== this.margin) this.resize();
    if (buffer !== this.buffer) this.pathFull = true;
    this.buffer = buffer;
    this.geometry = geometry;
    this.initial = initial;
    this.streaming = streaming;
    // a thinned buffer (every other sample dropped, the kept ones at half their index) holds the
    // same curve: what is drawn stays, and its indices follow. Redrawing it instead rasterised
    // tens of thousands of segments in the next frame's commit, twice per view, each time a long
    // run filled the buffer (300–750 ms stalls of the main thread under random use)
    const thinned = buffer.decimation / this.pastDecimation;
    if (buffer === this.lastBuffer && thinned > 1 && Number.isInteger(thinned) && buffer.length >= Math.floor(this.lastLength / thinned)) {
      this.pathDrawn = Math.floor(this.pathDrawn / thinned);
      if (this.pastUpto > 0) this.pastUpto = Math.floor(this.pastUpto / thinned);
    } else if (buffer.length < this.lastLength || buffer.decimation !== this.pastDecimation) {
      // a new run: the trail's indices changed
      this.pastUpto = -1;
      this.pathFull = true;
    }
    this.lastBuffer = buffer;
    this.lastLength = buffer.length;
    this.pastDecimation = buffer.decimation;
    // B's path fits the view too
    const rmax = Math.max(buffer.maxRadius, Math.hypot(initial.x, initial.y), this.comparison?.maxRadius ?? 0);
    this.pathDirty = true;
    const want = niceExtent(Math.max(rmax * 1.08, minExtent, geometry.l * 1.5));
    if (want !== this.extent) {
      this.extent = want;
      this.rescale();
    } else {
      this.draw();
    }
  }

  setOverlays(all: Overlay[]): void {
    // circles of one radius (B− and B+ both sit on R*) share one line and one label
    const overlays: Overlay[] = [];
    for (const o of all) {
      const same = overlays.find((x) => Math.abs(x.r - o.r) <= 1e-9 * Math.max(1, o.r));
      if (same) {
        same.label = `${same.label}, ${o.label}`;
        same.stable ||= o.stable;
      } else overlays.push({ ...o });
    }
    // the legend is filled from the right in this order, and what does not fit is left out:
    // the stable circles (where the swimmer may settle) come first
    overlays.sort((a, b) => Number(b.stable) - Number(a.stable));

    const sel = this.plot
      .select('.overlays')
      .selectAll<SVGGElement, Overlay>('g')
      .data(overlays.filter((o) => Number.isFinite(o.r) && o.r > 0));
    const enter = sel.enter().append('g').attr('class', 'overlay');
    enter.append('circle');
    enter.append('line');
    enter.append('text');
    sel.exit().remove();
    this.overlayVersion++;
    this.drawOverlays();
  }

  /** what the overlays were last laid out for: they are laid out again only when it changes */
  private overlayKey = '';
  private overlayVersion = 0;

  private drawOverlays(): void {
    const cx = this.x(0);
    const cy = this.y(0);
    const k = this.x(1) - this.x(0);
    // a hidden frame (a scene without it) has no width: nothing to lay out, and no negative radius
    if (!(k > 0)) return;
    const extent = this.extent * 1.02;
    const M = this.margin;
    // their labels are measured (a layout read): not in every frame of the animation, only when
    // the scale, the size, the circles or the type size (presentation mode, theme) change
    const html = document.documentElement.dataset;
    const key = [cx, cy, k, extent, this.size, M.left, M.right, M.top, this.overlayVersion, html.pres, html.theme, html.ui].join(' ');
    if (key === this.overlayKey) return;
    this.overlayKey = key;
    // the circles' labels form a legend in the row above the plot, right-aligned, each after a
    // sample of its circle's line: a label never lies on the path, on a circle or on another
    // label. One that would reach the frame's title is left out, its circle kept.
    const look = this.currentLook();
    const title = look.titleEnd + 16;
    // and clear of the frame's PNG/SVG buttons, where they are shown
    const reserved = look.exportsWidth > 0 ? look.exportsWidth + 10 : 0;
    let right = this.size - M.right - reserved;
    const baseline = M.top - 12;
    const width = (text: string) => this.textWidth(text, look);
    this.plot
      .select('.overlays')
      .selectAll<SVGGElement, Overlay>('g')
      .each(function (o) {
        // a circle larger than the view is left out rather than drawn across the axes
        const visible = o.r <= extent;
        const g = d3
          .select(this)
          .attr('class', `overlay${o.stable ? '' : ' unstable'}`)
          .attr('visibility', visible ? 'visible' : 'hidden');
        g.select('circle')
          .attr('cx', cx)
          .attr('cy', cy)
          .attr('r', o.r * k);
        const text = g.select<SVGTextElement>('text').attr('text-anchor', 'end').attr('x', right).attr('y', baseline).text(o.label);
        const w = visible ? width(o.label) : 0;
        const sample = Math.max(18, 0.03 * right);
        const fits = visible && right - w - sample - 8 >= title;
        text.attr('visibility', fits ? null : 'hidden');
        g.select('line')
          .attr('x1', right - w - sample - 6)
          .attr('x2', right - w - 6)
          .attr('y1', baseline - 5)
          .attr('y2', baseline - 5)
          .attr('visibility', fits ? null : 'hidden');
        if (fits) right -= w + sample + 24;
      });
  }

  /** Show the state at sample `index` (−1: the initial condition only) and clock `t`. */
  show(index: number, t = 0): void {
    this.index = index;
    this.time = t;
    this.draw();
  }

  /** The comparison's trajectory B over the path (null: none); more of it as it streams in. */
  setComparison(buffer: TrajectoryBuffer | null): void {
    this.comparison = buffer;
    this.comparisonDirty = true;
    this.root.dataset.comparison = String(buffer?.length ?? 0);
    this.draw();
  }

  /** B's whole path, dashed in the comparison colour, and a dot where B is at the clock. */
  private drawComparison(ctx: CanvasRenderingContext2D, dpr: number): void {
    const b = this.comparison;
    if (!b || b.length < 2) return;
    const look = this.currentLook();
    const colour = look.comparison;
    const [xs, ys] = this.opts.kind === 'rest' ? [b.column('x'), b.column('y')] : [b.column('x_rot'), b.column('y_rot')];
    if (this.comparisonDirty) {
      this.comparisonDirty = false;
      const cache = this.comparisonCache;
      cache.width = this.canvas.width;
      cache.height = this.canvas.height;
      const c = cache.getContext('2d');
      if (!c) return;
      c.setTransform(dpr, 0, 0, dpr, 0, 0);
      c.strokeStyle = colour;
      c.lineWidth = look.pathWidth * 0.9;
      c.setLineDash([6, 4]);
      // at most 20,000 segments: the line is for the eye, the numbers are in B's own exports
      const stride = Math.max(1, Math.ceil(b.length / 20_000));
      c.beginPath();
      c.moveTo(this.x(xs[0]), this.y(ys[0]));
      for (let i = stride; i < b.length; i += stride) c.lineTo(this.x(xs[i]), this.y(ys[i]));
      c.lineTo(this.x(xs[b.length - 1]), this.y(ys[b.length - 1]));
      c.stroke();
    }
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.drawImage(this.comparisonCache, 0, 0);
    blank.delete(this.canvas);
    const i = Math.min(b.indexAt(this.time), b.length - 1);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.fillStyle = colour;
    ctx.beginPath();
    ctx.arc(this.x(xs[Math.max(0, i)]), this.y(ys[Math.max(0, i)]), 6, 0, 2 * Math.PI);
    ctx.fill();
  }

  /** Save the context, in CSS pixels, clipped to the plot area (the caller restores it). */
  private clipToPlot(ctx: CanvasRenderingContext2D, dpr: number): void {
    const [x0, x1] = this.x.range();
    const [y1, y0] = this.y.range();
    ctx.save();
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.beginPath();
    ctx.rect(x0, y0, x1 - x0, y1 - y0);
    ctx.clip();
  }

  /** A measured track's samples over the path (null: none). */
  setTrack(track: TrackOverlay | null): void {
    this.track = track;
    this.root.dataset.track = String(track?.t.length ?? 0);
    this.draw();
  }

  /** The track's samples as rings, each in this frame at its own time: the data the fitted
   *  model is run against, all of them whatever the clock. */
  private drawTrack(ctx: CanvasRenderingContext2D, dpr: number): void {
    const tr = this.track;
    if (!tr || tr.t.length === 0) return;
    blank.delete(this.canvas);
    this.clipToPlot(ctx, dpr);
    ctx.strokeStyle = this.currentLook().cloud;
    ctx.lineWidth = 1.2;
    const rotating = this.opts.kind === 'rotating';
    ctx.beginPath();
    for (let i = 0; i < tr.t.length; i++) {
      const a = rotating ? -tr.omega * tr.t[i] : 0;
      const [c, s] = [Math.cos(a), Math.sin(a)];
      const px = this.x(c * tr.x[i] - s * tr.y[i]);
      const py = this.y(s * tr.x[i] + c * tr.y[i]);
      ctx.moveTo(px + 2.5, py);
      ctx.arc(px, py, 2.5, 0, 2 * Math.PI);
    }
    ctx.stroke();
    ctx.restore();
  }

  /** An ensemble's cloud of swimmers over the path (null: none). */
  setCloud(cloud: Cloud | null): void {
    this.cloud = cloud;
    this.root.dataset.cloud = String(cloud?.swimmers ?? 0);
    this.draw();
  }

  /**
   * Swimmer w at time t, in this frame: between two samples interpolated in polar coordinates
   * (a swimmer circling the centre stays on its circle between samples a radian apart), then
   * turned by −ωt in the rotating frame (x′ + iy′ = e^{−iωt}(x + iy)).
   */
  private cloudPoint(c: Cloud, w: number, t: number): [number, number] | null {
    const u = Math.max(0, Math.min(c.samples - 1, (t / c.tEnd) * (c.samples - 1)));
    const k = Math.min(c.samples - 2, Math.floor(u));
    const f = u - k;
    const at = (w * c.samples + k) * 2;
    const [xa, ya, xb, yb] = [c.xy[at], c.xy[at + 1], c.xy[at + 2], c.xy[at + 3]];
    if (!Number.isFinite(xa + ya + xb + yb)) return null;
    const ra = Math.hypot(xa, ya);
    const rb = Math.hypot(xb, yb);
    const aa = Math.atan2(ya, xa);
    let d = Math.atan2(yb, xb) - aa;
    d -= 2 * Math.PI * Math.round(d / (2 * Math.PI));
    const r = ra + f * (rb - ra);
    const a = aa + f * d - (this.opts.kind === 'rotating' ? c.omega * t : 0);
    return [r * Math.cos(a), r * Math.sin(a)];
  }

  private drawCloud(ctx: CanvasRenderingContext2D, dpr: number): void {
    const c = this.cloud;
    if (!c || c.swimmers === 0) return;
    blank.delete(this.canvas);
    const look = this.currentLook();
    const colour = look.cloud;
    this.clipToPlot(ctx, dpr);
    const t = this.time;
    const step = c.tEnd / (c.samples - 1);
    const dot = Math.max(1.8, look.pathWidth * 1.3);
    ctx.fillStyle = colour;
    ctx.strokeStyle = colour;
    ctx.lineWidth = dot * 0.6;
    for (let w = 0; w < c.swimmers; w++) {
      const p = this.cloudPoint(c, w, t);
      if (!p) continue;
      const [px, py] = [this.x(p[0]), this.y(p[1])];
      if (c.tails && t > 0) {
        ctx.beginPath();
        ctx.moveTo(px, py);
        for (let j = 1; j <= TAIL_SAMPLES * 4; j++) {
          const q = this.cloudPoint(c, w, Math.max(0, t - (j * step) / 4));
          if (!q) break;
          ctx.lineTo(this.x(q[0]), this.y(q[1]));
        }
        ctx.globalAlpha = 0.45;
        ctx.stroke();
        ctx.globalAlpha = 1;
      }
      ctx.beginPath();
      ctx.arc(px, py, dot, 0, 2 * Math.PI);
      ctx.fill();
    }
    ctx.restore();
  }

  private point(i: number): [number, number, number] {
    const b = this.buffer!;
    if (this.opts.kind === 'rest') return [b.column('x')[i], b.column('y')[i], b.column('phi')[i]];
    const t = b.column('t')[i];
    return [b.column('x_rot')[i], b.column('y_rot')[i], b.column('phi')[i] - this.geometry.omega * t];
  }

  private currentLook(size = this.size): FrameLook {
    const key = lookKey(size);
    if (this.look && key === this.lookFor) return this.look;
    const style = getComputedStyle(this.root);
    const css = (name: string, fallback: string) => style.getPropertyValue(name).trim() || fallback;
    const legend = this.plot.select<SVGTextElement>('.legend-probe text').node();
    const font = legend ? getComputedStyle(legend) : style;
    const exports = this.root.querySelector<HTMLElement>('.figure-exports');
    this.look = {
      pathWidth: parseFloat(css('--path-width', '1.6')) || 1.6,
      path: css('--path', '#1f4e9c'),
      future: css('--path-future', '#bbb'),
      comparison: css('--comparison', '#9b2d9b'),
      cloud: css('--cloud', 'rgba(208, 49, 45, 0.55)'),
      legendFont: `${font.fontStyle} ${font.fontWeight} ${font.fontSize} ${font.fontFamily}`,
      // the margins of the current mode: the observer reads the look before `resize` sets them
      titleEnd: (this.svg.select<SVGTextElement>('.frame-title').node()?.getBBox?.().width ?? 0) + margin().left,
      exportsWidth: exports && exports.offsetWidth > 0 ? exports.offsetWidth : 0,
    };
    // the buttons are added after the frame
    this.lookFor = exports ? key : '';
    return this.look;
  }

  /** A label's width in the legend's font. */
  private textWidth(text: string, look: FrameLook): number {
    const ctx = this.measure;
    if (!ctx) return 8 * text.length;
    ctx.font = look.legendFont;
    return ctx.measureText(text).width;
  }

  private draw(): void {
    if (this.size <= 0) return;
    this.drawOverlays();
    if (!this.paintPending) {
      this.paintPending = true;
      queueMicrotask(() => {
        this.paintPending = false;
        this.drawPath();
      });
    }
    const { x, y } = this;
    const init = this.initial;
    // each frame sets only what moved: an attribute set again to its value still costs the
    // element a style recalc and the SVG a layout (measured in a trace, 2026-12-25)
    const node = (selector: string) => this.plot.select<SVGElement>(selector).node();
    const [ix, iy] = [x(init.x), y(init.y)];
    setChanged(node('.marker-initial'), { cx: ix, cy: iy });
    setChanged(node('.hit-place'), { cx: ix, cy: iy });
    if (node('.aim')) {
      const tip = [ix + ARROW_PX * Math.cos(init.phi), iy - ARROW_PX * Math.sin(init.phi)];
      setChanged(node('.aim line'), { x1: ix, y1: iy, x2: tip[0], y2: tip[1] });
      setChanged(node('.aim .aim-handle'), { cx: tip[0], cy: tip[1] });
      setChanged(node('.hit-aim'), { cx: tip[0], cy: tip[1] });
    }
    const n = this.buffer?.length ?? 0;
    const i = Math.min(this.index, n - 1);
    const [cx, cy, phi] = i >= 0 ? this.point(i) : [init.x, init.y, init.phi];
    setChanged(node('.marker-current'), { cx: x(cx), cy: y(cy), visibility: i >= 0 ? 'visible' : 'hidden' });
    // beads: r1 = R − (l/2) n̂ (mass m1, heavy for μ̃ > 0), r2 = R + (l/2) n̂ (eq. above eq. 3)
    const { l, mu } = this.geometry;
    const k = x(1) - x(0);
    const halfPx = Math.max((l / 2) * k, 9);
    const [nx, ny] = [Math.cos(phi), -Math.sin(phi)];
    const [px, py] = [x(cx), y(cy)];
    const r1 = [px - halfPx * nx, py - halfPx * ny];
    const r2 = [px + halfPx * nx, py + halfPx * ny];
    setChanged(node('.dumbbell .rod'), { x1: r1[0], y1: r1[1], x2: r2[0], y2: r2[1] });
    const m1 = (1 + mu) / 2;
    const m2 = (1 - mu) / 2;
    setChanged(node('.dumbbell .bead-heavy'), { cx: r1[0], cy: r1[1], r: 3 + 6 * Math.sqrt(m1) });
    setChanged(node('.dumbbell .bead-light'), { cx: r2[0], cy: r2[1], r: 3 + 6 * Math.sqrt(m2) });
    setChanged(node('.dumbbell .swim'), { x1: r2[0], y1: r2[1], x2: r2[0] + 22 * nx, y2: r2[1] + 22 * ny });
    if (this.root.dataset.points !== String(n)) {
      const b = this.buffer;
      const tEnd = b && n > 0 ? b.column('t')[n - 1] : 0;
      this.svg.attr(
        'aria-label',
        `${this.opts.title}: trajectory of ${n} samples up to t = ${tEnd.toFixed(1)}, largest radius ${(b?.maxRadius ?? 0).toFixed(2)} l`,
      );
    }
    this.root.dataset.points = String(n);
    this.root.dataset.rLast = n > 0 ? String(this.buffer!.column('r')[n - 1]) : '';
    this.root.dataset.tLast = n > 0 ? String(this.buffer!.column('t')[n - 1]) : '';
    this.root.dataset.shown = String(Math.max(i + 1, 0));
  }

  private stroke(ctx: CanvasRenderingContext2D, from: number, to: number, colour: string, width: number): void {
    blank.delete(ctx.canvas);
    ctx.strokeStyle = colour;
    ctx.lineWidth = width;
    ctx.lineJoin = 'round';
    ctx.lineCap = 'round';
    // in pieces: one stroke of tens of thousands of crossing segments (a thinned long run is
    // all chords) costs a rasteriser seconds; pieces of a few hundred cost it milliseconds
    const b = this.buffer!;
    // the columns once, not per point: a path has tens of thousands of points
    const [xs, ys] = this.opts.kind === 'rest' ? [b.column('x'), b.column('y')] : [b.column('x_rot'), b.column('y_rot')];
    for (let start = from; start < to; start += STROKE_PIECE) {
      const end = Math.min(to, start + STROKE_PIECE);
      ctx.beginPath();
      ctx.moveTo(this.x(xs[start]), this.y(ys[start]));
      for (let i = start + 1; i <= end; i++) ctx.lineTo(this.x(xs[i]), this.y(ys[i]));
      ctx.stroke();
    }
  }

  private drawPath(): void {
    const ctx = this.canvas.getContext('2d');
    if (!ctx) return;
    const dpr = window.devicePixelRatio || 1;
    const n = this.buffer?.length ?? 0;
    const upto = Math.min(this.index, n - 1);
    const look = this.currentLook();
    const base = look.pathWidth;
    const now = performance.now();
    let rebuilt = false;
    let segments = 0;
    if (this.pathDirty && this.streaming && now < this.nextPathAt) {
      // tens of thousands of segments cost a software rasteriser a lot: while samples stream
      // in, redraw the whole path only after four times the last redraw took
      if (this.pathTimer === undefined) {
        this.pathTimer = setTimeout(() => {
          this.pathTimer = undefined;
          this.draw();
        }, this.nextPathAt - now);
      }
    } else if (this.pathDirty) {
      this.pathDirty = false;
      const pen = `${look.future} ${base}`;
      if (this.pathFull || n - 1 < this.pathDrawn || this.pathLook !== pen) {
        this.pathFull = false;
        this.pathLook = pen;
        this.pathDrawn = 0;
        this.pastUpto = -1;
        for (const cache of [this.pathCache, this.pastCache]) clear(cache);
      }
      // a streaming run only adds to its path: the new segments, not the whole path again
      const c = this.pathCache.getContext('2d');
      if (c && n >= 2 && n - 1 > this.pathDrawn) {
        c.setTransform(dpr, 0, 0, dpr, 0, 0);
        const to = Math.min(n - 1, this.pathDrawn + SEGMENTS_PER_FRAME);
        segments = to - this.pathDrawn;
        this.stroke(c, this.pathDrawn, to, look.future, base * 0.75);
        this.pathDrawn = to;
        if (to < n - 1) this.pathDirty = true;
      }
      rebuilt = true;
    }
    // the top layer holds B, the cloud and the track of the moment: cleared unless it is blank
    clear(this.canvas);
    if (n < 2) {
      // no run (yet): no path and no trail
      if (this.pathDrawn > 0 || this.pastUpto > 0) {
        for (const cache of [this.pathCache, this.pastCache]) clear(cache);
        this.pathDrawn = 0;
        this.pastUpto = -1;
      }
      this.drawCloud(ctx, dpr);
      this.drawTrack(ctx, dpr);
      this.continueDrawing(false);
      return;
    }
    // the strokes are recorded here and rasterised in the frame's commit, after this returns:
    // the cost to space out is the larger of the recording and the raster's estimate
    if (rebuilt) this.nextPathAt = performance.now() + 4 * Math.max(performance.now() - now, segments * RASTER_MS_PER_SEGMENT);
    const past = this.pastCache.getContext('2d');
    if (past && (upto < this.pastUpto || this.pastUpto < 0 || upto <= 0)) {
      if (this.pastUpto !== 0) clear(this.pastCache);
      this.pastUpto = 0;
    }
    if (past && upto > this.pastUpto) {
      // only the new part of the trail: drawing it all every frame would cost as much as the path
      past.setTransform(dpr, 0, 0, dpr, 0, 0);
      const to = Math.min(upto, this.pastUpto + SEGMENTS_PER_FRAME);
      this.stroke(past, this.pastUpto, to, look.path, base);
      this.pastUpto = to;
    }
    this.drawComparison(ctx, dpr);
    this.drawCloud(ctx, dpr);
    this.drawTrack(ctx, dpr);
    this.continueDrawing((this.pathDirty && !this.streaming) || (past !== null && upto > this.pastUpto));
  }

  /** A path or trail longer than one frame's segments goes on in the next animation frame (a
   *  streaming run's path waits for its next redraw instead); the frame says while it draws. */
  private continueDrawing(more: boolean): void {
    if (more && this.pathFrame === 0) {
      this.pathFrame = requestAnimationFrame(() => {
        this.pathFrame = 0;
        this.drawPath();
      });
    }
    const drawing = more || this.pathFrame !== 0;
    if ((this.root.dataset.drawing === 'true') !== drawing) {
      this.root.dataset.drawing = String(drawing);
      this.opts.onDrawing?.(drawing);
    }
  }

  /**
   * Dragging the start marker places the swimmer, dragging the arrow's handle aims it; a press
   * anywhere else does nothing, so a swipe over the view scrolls the page. The scales are frozen
   * for the drag: the view rescaling under the pointer (an escaping run) cannot throw it out.
   */
  private enableDrag(): void {
    const svg = this.svg.node()!;
    let drag: { mode: 'place' | 'aim'; x: d3.ScaleLinear<number, number>; y: d3.ScaleLinear<number, number> } | null = null;
    const local = (e: PointerEvent) => {
      const rect = svg.getBoundingClientRect();
      return [e.clientX - rect.left, e.clientY - rect.top];
    };
    svg.addEventListener('pointerdown', (e) => {
      const target = e.target as Element;
      const mode = target.classList.contains('hit-aim') ? 'aim' : target.classList.contains('hit-place') ? 'place' : null;
      if (!mode) return;
      drag = { mode, x: this.x.copy(), y: this.y.copy() };
      svg.setPointerCapture(e.pointerId);
      this.root.classList.add('dragging');
      e.preventDefault();
    });
    const move = (e: PointerEvent) => {
      if (!drag) return;
      const [px, py] = local(e);
      if (drag.mode === 'place') this.opts.onPlace?.(drag.x.invert(px), drag.y.invert(py));
      else {
        const init = this.initial;
        this.opts.onAim?.(Math.atan2(-(py - drag.y(init.y)), px - drag.x(init.x)));
      }
    };
    // a touch that starts on a handle is a drag, not a scroll (touch-action on an SVG shape is not
    // honoured everywhere, so the touch is held here)
    svg.addEventListener(
      'touchstart',
      (e) => {
        if (e.cancelable && (e.target as Element).classList.contains('hit')) e.preventDefault();
      },
      { passive: false },
    );
    svg.addEventListener('pointermove', move);
    const end = () => {
      drag = null;
      this.root.classList.remove('dragging');
    };
    svg.addEventListener('pointerup', end);
    svg.addEventListener('pointercancel', end);
  }
}

/** The first of 1, 1.2, 1.5, 2, 2.5, 3, 4, 5, 6, 7, 8 × 10^k at or above v. */
export function niceExtent(v: number): number {
  if (!(v > 0) || !Number.isFinite(v)) return 3;
  const p = 10 ** Math.floor(Math.log10(v));
  for (const s of [1, 1.2, 1.5, 2, 2.5, 3, 4, 5, 6, 7, 8, 10]) if (s * p >= v) return s * p;
  return 10 * p;
}

/** Set the attributes whose value differs from what the element holds (null: no element). */
function setChanged(el: Element | null, attrs: Record<string, number | string>): void {
  if (!el) return;
  for (const [name, value] of Object.entries(attrs)) {
    const text = String(value);
    if (el.getAttribute(name) !== text) el.setAttribute(name, text);
  }
}
