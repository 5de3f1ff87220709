// The trajectory section: the two frames, the time series and the theory panel, fed by one
// trajectory from the engine worker and played back by the player; its exports (CSV, JSON,
// video, PNG/SVG of the frames).

import { Deferral } from './deferral';
import { type CoarseGate, OPEN_GATE, Signal } from './signal';
import { provenanceLink } from './links';
import { type EngineClient, escapeRadius, trajectorySettings } from '../engine/client';
import type { AnalysisResult } from '../shared/protocol';
import { affects, coreInitial, coreParams, type State } from '../state/schema';
import { formatNumber, linkPrecision } from '../state/url';
import type { Store } from '../state/store';
import { TrajectoryBuffer } from '../trajectory/buffer';
import { type Cloud, FrameView, type Overlay, type TrackOverlay } from '../views/frames';
import type { Messages } from '../views/messages';
import { TheoryPanel } from '../views/theory';
import { PANELS, TimeSeriesView } from '../views/timeseries';
import { CITATION, type ComparisonRun, download, trajectoryCsv, trajectoryJson, unusedParams } from './export';
import { Player } from './player';
import { addFigureExports, exportMenu } from './snapshot';
import type { Status } from './status';
import { recordVideo, videoSupported } from './video';
import { button } from '../views/button';
import { nextTask } from '../views/next-task';
import { decodeComparison, describeComparison, encodeComparison } from '../state/compare';
import { PRESETS } from '../state/presets';
import { decodeUrl } from '../state/url';

declare const ENGINE_VERSION: string;

/** A run expected to take longer than this (s) shows its progress. */
const PROGRESS_AFTER_S = 3;

/** The longest video the page records, in seconds of playback. */
const VIDEO_MAX_SECONDS = 120;

/** Views elsewhere on the page that follow the trajectory (the phase portrait draws it too). */
export interface TrajectoryFollower {
  show(index: number): void;
  setTrajectory(buffer: TrajectoryBuffer): void;
}

function $(id: string): HTMLElement {
  const e = document.getElementById(id);
  if (!e) throw new Error(`missing #${id}`);
  return e;
}

/** The two frames, built in a task before the rest of the section (`TrajectorySection.build`). */
interface Frames {
  rest: FrameView;
  rotating: FrameView;
}

function buildFrames(store: Store, status: Status): Frames {
  return {
    rest: new FrameView($('frames'), {
      kind: 'rest',
      title: 'rest frame',
      onPlace: (x, y) => store.set({ R0: linkPrecision(Math.hypot(x, y)), th0: linkPrecision(Math.atan2(y, x)) }),
      onAim: (phi) => store.set({ ph0: linkPrecision(phi) }),
      onDrawing: (drawing) => status.set('path-rest', drawing),
    }),
    rotating: new FrameView($('frames'), {
      kind: 'rotating',
      title: 'rotating frame',
      onDrawing: (drawing) => status.set('path-rotating', drawing),
    }),
  };
}

export class TrajectorySection {
  /** The section, built in two tasks: the frames, then the series, the theory panel, the player
   *  and the exports (in one task they were a phone's longest build step at load,
   *  19–49 ms at Lighthouse's 1× on this machine). */
  static async build(store: Store, engine: EngineClient, status: Status, messages: Messages, metrics: Record<string, unknown>): Promise<TrajectorySection> {
    const frames = buildFrames(store, status);
    await nextTask();
    return new TrajectorySection(store, engine, status, messages, metrics, frames);
  }

  readonly buffer = new TrajectoryBuffer();
  /** the comparison's trajectory (B, `cmp=`), empty when there is none */
  readonly comparison = new TrajectoryBuffer();
  private comparisonKey = '';
  /** the states the trajectory and B's were computed for, and whether each is complete */
  private mainRun: { state: State; done: boolean } | null = null;
  private comparisonRun: { state: State; done: boolean } | null = null;
  private compareText!: HTMLElement;
  readonly rest: FrameView;
  readonly rotating: FrameView;
  readonly player: Player;
  private series: TimeSeriesView;
  /** the time series are drawn once they come near the screen (below a phone's first screen) */
  private seriesNear: Deferral;
  private theory: TheoryPanel;
  private computing = false;
  private escapedAt: number | null = null;
  private overlays: Overlay[] = [];
  private lastAnalysis: AnalysisResult | null = null;
  private follower: TrajectoryFollower | null = null;
  private plotTimer: ReturnType<typeof setTimeout> | undefined;
  private plotting = 0;
  /** a redraw of the frames is scheduled (`scheduleFrames`), and another is due after it */
  private framePending = false;
  private frameAgain = false;
  /** a trajectory is complete (the map's preview draws it) */
  readonly completed = new Signal<[buffer: TrajectoryBuffer, escaped: boolean]>();
  /** each analysis the theory panel shows (the lecture card names its numbers) */
  readonly analysed = new Signal<[r: AnalysisResult]>();
  /** heavy redraws wait until the phase diagram's coarse level is drawn (`waitFor`) */
  private gate: CoarseGate = OPEN_GATE;

  private constructor(
    private readonly store: Store,
    private readonly engine: EngineClient,
    private readonly status: Status,
    private readonly messages: Messages,
    private readonly metrics: Record<string, unknown>,
    frames: Frames,
  ) {
    this.rest = frames.rest;
    this.rotating = frames.rotating;
    this.series = new TimeSeriesView($('series'));
    this.seriesNear = new Deferral($('series'), 'series', (view, busy) => status.set(view, busy));
    this.series.onBusy = (busy) => this.status.set('series-fit', busy);
    this.theory = new TheoryPanel($('theory'));
    this.player = this.makePlayer();
    this.wireExports();
    // on touch the playbar's exports and the frames' go into one menu, under the frames (the
    // sticky strip on a phone keeps only play and the three main parameters)
    const exports = document.querySelector('.playbar-exports')!;
    const menu = exportMenu($('frames'));
    if (matchMedia('(pointer: coarse)').matches) menu.append(...exports.children);
    addFigureExports(this.rest.root, 'rest-frame', download, menu);
    addFigureExports(this.rotating.root, 'rotating-frame', download, menu);
    for (const [k, figure] of [...$('series').querySelectorAll<HTMLElement>('figure.series')].entries()) {
      addFigureExports(figure, `time-series-${PANELS[k].id}`, download, menu);
    }
    this.showParameters(store.get());
    this.buildCompareBar();
    store.subscribe((s, changed) => {
      this.player.speed = s.speed;
      if (affects('trajectory', changed)) this.showParameters(s);
      if (affects('trajectory', changed)) this.compute();
      if (affects('theory', changed)) this.analyse();
      if (changed.has('circ')) this.setOverlays(this.lastAnalysis);
      if (changed.has('enscl') || changed.has('ens')) this.showCloud();
      if (changed.has('cmp') || changed.has('T') || affects('trajectory', changed)) this.computeComparison();
      // type sizes and colours come from the style sheet: redraw with the new ones
      if (changed.has('pres') || changed.has('theme') || changed.has('ui')) this.relayout();
    });
  }

  /** Redraw the frames and the time series at their boxes' sizes (after a display change, or a
   *  scene that shows or hides them). */
  relayout(): void {
    requestAnimationFrame(() => {
      this.redrawFrames();
      this.replot();
    });
  }

  /** The strip of presentation mode: the parameters and the start of what is on screen. */
  private showParameters(s: State): void {
    const n = (v: number, angle = false) => {
      const f = formatNumber(v, angle);
      return f.includes('pi') ? f.replace('pi', 'π') : String(Number(v.toPrecision(4)));
    };
    const model = s.model === 'overdamped' ? 'overdamped · ' : '';
    $('param-strip').textContent =
      `${model}m = ${n(s.m)}   γ = ${n(s.g)}   γ_R = ${n(s.gr)}   ·   R_int = ${n(s.R0)}   θ_int = ${n(s.th0, true)}   φ_int = ${n(s.ph0, true)}`;
  }

  private cloud: Omit<Cloud, 'tails'> | null = null;

  /** Under the frames: what B is, and the buttons that keep this state as B or drop it. */
  private buildCompareBar(): void {
    const bar = document.createElement('div');
    bar.className = 'compare-bar';
    bar.id = 'compare-bar';
    this.compareText = document.createElement('span');
    this.compareText.className = 'compare-text';
    bar.append(
      this.compareText,
      // the visible words are the accessible names (WCAG 2.5.3)
      button('Compare: keep this as B', () => this.store.set({ cmp: encodeComparison(this.store.get()) || `m:${this.store.get().m}` }), {
        className: 'compare-keep',
      }),
      this.presetPicker(),
      button('Clear B', () => this.store.set({ cmp: '' }), { className: 'compare-clear' }),
    );
    // in the frames' grid, across both frames (the page's layout places only known blocks)
    $('frames').appendChild(bar);
    this.computeComparison();
  }

  /** "B from a figure": B becomes the physics of one of the paper's figures. */
  private presetPicker(): HTMLElement {
    const label = document.createElement('label');
    label.className = 'compare-preset';
    label.append('B from a figure ');
    const select = document.createElement('select');
    select.id = 'compare-preset';
    select.append(new Option('choose…', ''));
    for (const p of PRESETS) select.append(new Option(p.title.split(' — ')[0], p.id));
    select.addEventListener('change', () => {
      const p = PRESETS.find((x) => x.id === select.value);
      select.value = '';
      if (!p) return;
      const target = decodeUrl(p.query).state;
      // B is written as the fields that differ from the defaults; the defaults themselves as m
      this.store.set({ cmp: encodeComparison(target) || `m:${target.m}` });
    });
    label.append(select);
    return label;
  }

  /** B's trajectory (`cmp=`), beside the first one; its words and any bad field visible. */
  private computeComparison(): void {
    const s = this.store.get();
    const { state: b, messages } = decodeComparison(s.cmp, s);
    this.messages.set('cmp', messages.join(' · '));
    const key = b ? JSON.stringify([coreParams(b), coreInitial(b), b.model, b.T]) : '';
    const bar = $('compare-bar');
    bar.dataset.active = String(b !== null);
    this.compareText.textContent = b ? `${describeComparison(b, s)} (purple, dashed)` : 'Comparison: none';
    (bar.querySelector('.compare-clear') as HTMLButtonElement).disabled = b === null;
    if (key === this.comparisonKey) return;
    this.comparisonKey = key;
    this.comparison.clear();
    this.comparisonRun = b ? { state: b, done: false } : null;
    const run = this.comparisonRun;
    if (!b) {
      this.engine.cancelComparison();
      this.status.set('comparison', false);
      this.rest.setComparison(null);
      this.rotating.setComparison(null);
      this.replot();
      return;
    }
    this.status.set('comparison', true);
    this.rest.setComparison(this.comparison);
    this.rotating.setComparison(this.comparison);
    this.engine.comparison(b, {
      onRows: (rows) => {
        this.comparison.append(rows);
        this.scheduleFrames();
      },
      onDone: () => {
        if (run) run.done = true;
        this.redrawFrames();
        this.replot();
        this.status.set('comparison', false);
      },
      onError: (message) => {
        this.messages.set('cmp', `Comparison B: ${message}`, 'error');
        this.status.set('comparison', false);
      },
    });
  }

  /** The trajectory and B's (`cmp=`) with the states they were computed for, once both are
   *  complete (B null when there is none); null while either is computing. */
  completeRuns(): { main: { buffer: TrajectoryBuffer; state: State }; comparison: { buffer: TrajectoryBuffer; state: State } | null } | null {
    if (!this.mainRun?.done || (this.comparisonRun && !this.comparisonRun.done)) return null;
    return {
      main: { buffer: this.buffer, state: this.mainRun.state },
      comparison: this.comparisonRun ? { buffer: this.comparison, state: this.comparisonRun.state } : null,
    };
  }

  /** The cloud the frames were given (for tests: the positions are the core's). */
  get cloudData(): Omit<Cloud, 'tails'> | null {
    return this.cloud;
  }

  /** A measured track's samples over both frames (a fit's data; null: none). */
  setTrack(track: TrackOverlay | null): void {
    this.rest.setTrack(track);
    this.rotating.setTrack(track);
  }

  /** The noise ensemble's cloud over both frames (null: none yet, or a new ensemble started). */
  setCloud(cloud: Omit<Cloud, 'tails'> | null): void {
    this.cloud = cloud;
    this.showCloud();
  }

  private showCloud(): void {
    const s = this.store.get();
    const c = this.cloud && s.ens && s.enscl !== 'off' ? { ...this.cloud, tails: s.enscl === 'tails' } : null;
    this.rest.setCloud(c);
    this.rotating.setCloud(c);
  }

  /** The analysis views follow the trajectory once they exist. */
  /** From now on heavy redraws wait for `gate` (the phase diagram, once it exists). */
  waitFor(gate: CoarseGate): void {
    if (this.gate !== OPEN_GATE) throw new Error('the trajectory already waits for a phase diagram');
    this.gate = gate;
  }

  follow(f: TrajectoryFollower): void {
    this.follower = f;
    f.setTrajectory(this.buffer);
  }

  /** The step of the Step button and key: T/400, at least 0.05. */
  stepSize = (): number => Math.max(0.05, this.store.get().T / 400);

  private makePlayer(): Player {
    const playButton = $('play') as HTMLButtonElement;
    const player = new Player(
      () => (this.computing ? this.buffer.lastTime : Infinity),
      () => this.escapedAt ?? this.store.get().T,
      (t) => this.showTime(t),
      (playing) => {
        playButton.textContent = playing ? 'Pause' : 'Play';
        playButton.setAttribute('aria-pressed', String(playing));
        this.metrics.fps = player.fps;
      },
    );
    player.speed = this.store.get().speed;
    playButton.addEventListener('click', () => player.toggle());
    $('reset').addEventListener('click', () => player.reset());
    $('step').addEventListener('click', () => player.step(this.stepSize()));
    return player;
  }

  private showTime(t: number): void {
    const i = this.buffer.indexAt(t);
    this.rest.show(i, t);
    this.rotating.show(i, t);
    this.follower?.show(i);
    $('clock').textContent = `t = ${t.toFixed(1)} / ${this.store.get().T}`;
    this.series.setCursor(t);
    this.metrics.fps = this.player.fps;
  }

  private provenance() {
    this.store.flushUrl();
    const s = this.store.get();
    return { citation: CITATION, link: provenanceLink(), engine: ENGINE_VERSION, ...made(s) };
  }

  /** The comparison B as the exports hold it: its inputs and samples, once its run is complete. */
  private comparisonExport(): ComparisonRun | null {
    const run = this.comparisonRun;
    return run?.done ? { made: made(run.state), buffer: this.comparison } : null;
  }

  private wireExports(): void {
    $('export-csv').addEventListener('click', () =>
      download(new Blob([trajectoryCsv(this.provenance(), this.buffer, this.comparisonExport())], { type: 'text/csv' }), 'trajectory.csv'),
    );
    $('export-json').addEventListener('click', () =>
      download(new Blob([trajectoryJson(this.provenance(), this.buffer, this.comparisonExport())], { type: 'application/json' }), 'trajectory.json'),
    );
    const video = $('export-video') as HTMLButtonElement;
    if (!videoSupported()) {
      video.disabled = true;
      video.title = 'video export needs MediaRecorder with WebM, which this browser lacks';
    }
    video.addEventListener('click', () => {
      // the whole run, or its limit said before it starts
      const end = this.escapedAt ?? this.store.get().T;
      const seconds = end / this.player.speed;
      this.messages.set(
        'video',
        seconds > VIDEO_MAX_SECONDS
          ? `The run plays for ${Math.round(seconds)} s at speed ${this.player.speed}: the video records its first ${VIDEO_MAX_SECONDS} s, to t = ${Math.round(VIDEO_MAX_SECONDS * this.player.speed)}. A higher speed records all of it.`
          : '',
      );
      video.disabled = true;
      video.textContent = 'Recording…';
      this.player.reset();
      this.player.play();
      void recordVideo([this.rest.root, this.rotating.root], () => !this.player.playing, VIDEO_MAX_SECONDS)
        .then((blob) => download(blob, 'rototaxis.webm'))
        .catch((e: unknown) => this.messages.set('video', `Video export failed: ${e instanceof Error ? e.message : String(e)}`, 'error'))
        .finally(() => {
          video.disabled = false;
          video.textContent = 'Video';
        });
    });
  }

  /** Both frames and what follows them (the portrait, the clock) get the samples so far. */
  private redrawFrames(): void {
    this.feedFrame(this.rest);
    this.feedFrame(this.rotating);
    this.followFrames();
  }

  /** One frame gets the samples so far, B's, and the extent the predicted circles ask for. */
  private feedFrame(frame: FrameView): void {
    const s = this.store.get();
    const p = coreParams(s);
    const geometry = { l: p.l, mu: p.mu, omega: p.omega };
    const start = { x: s.R0 * Math.cos(s.th0), y: s.R0 * Math.sin(s.th0), phi: s.ph0 };
    const minExtent = Math.max(3, ...this.overlays.map((o) => (o.stable && o.r < 50 ? o.r * 1.15 : 0)));
    frame.setComparison(this.comparison.length > 0 ? this.comparison : null);
    frame.setData(this.buffer, geometry, start, minExtent, this.computing);
  }

  /** After the frames: the portrait's trajectory, the decimation the tests read, the clock. */
  private followFrames(): void {
    this.follower?.setTrajectory(this.buffer);
    this.rest.root.dataset.decimation = String(this.buffer.decimation);
    this.showTime(this.player.time);
  }

  /** Redraw the time series (at their boxes' current sizes). */
  private replot(): void {
    clearTimeout(this.plotTimer);
    this.plotTimer = undefined;
    if (this.seriesNear.waiting) {
      this.seriesNear.run('plot', () => this.replot());
      return;
    }
    this.plotting++;
    this.status.set('series', true);
    this.gate.afterCoarse(() => {
      const drawn = this.series.update(this.buffer, this.store.get().T, this.comparison.length > 0 ? this.comparison : null);
      void drawn.finally(() => {
        this.plotting--;
        if (this.plotting === 0) this.status.set('series', false);
      });
    });
  }

  /** While samples stream in, the plots follow once a second (a redraw is four panels of up to 6 traces). */
  private schedulePlot(): void {
    if (this.plotTimer === undefined) this.plotTimer = setTimeout(() => this.replot(), 1000);
  }

  /** New samples, a run's end or new circles: the rest frame is redrawn in the next animation
   *  frame and the rotating frame in the one after, however fast samples arrive (both frames'
   *  axes and paths in one task were a phone's longest task at load, 43 ms at Lighthouse's 1×).
   *  A call while one is under way redraws both again after it; busy until the last has drawn. */
  private scheduleFrames(): void {
    if (this.framePending) {
      this.frameAgain = true;
      return;
    }
    this.framePending = true;
    this.frameAgain = false;
    this.status.set('frames', true);
    requestAnimationFrame(() => {
      this.feedFrame(this.rest);
      requestAnimationFrame(() => {
        this.feedFrame(this.rotating);
        this.followFrames();
        if (this.computing) this.showProgress(false);
        this.framePending = false;
        if (this.frameAgain) this.scheduleFrames();
        // after the frames' own microtasks, which say whether a path goes on over more frames
        queueMicrotask(() => this.status.set('frames', this.framePending));
      });
    });
  }

  private computeStarted = 0;

  /**
   * A run expected to take longer than PROGRESS_AFTER_S shows a bar and the time left, from
   * the rate so far (T = 10⁶ takes about 40 s); hidden again when it ends.
   */
  private showProgress(done: boolean): void {
    const box = $('run-progress');
    const T = this.store.get().T;
    const fraction = Math.min(1, this.buffer.lastTime / T);
    const elapsed = (performance.now() - this.computeStarted) / 1000;
    const total = fraction > 0 ? elapsed / fraction : Infinity;
    const show = !done && elapsed > 0.5 && total > PROGRESS_AFTER_S;
    if (box.hidden === show) box.hidden = !show;
    if (!show) return;
    box.querySelector('progress')!.value = fraction;
    const left = Math.max(0, total - elapsed);
    box.querySelector('.run-progress-text')!.textContent =
      `computing t = ${formatNumber(Math.round(this.buffer.lastTime))} of ${formatNumber(T)} · ${left < 60 ? `${Math.ceil(left)} s` : `${Math.ceil(left / 60)} min`} left`;
  }

  /** A new trajectory for the current state; the running one is dropped. */
  compute(): void {
    const s = this.store.get();
    this.buffer.clear();
    const run = { state: s, done: false };
    this.mainRun = run;
    this.computeStarted = performance.now();
    this.computing = true;
    this.escapedAt = null;
    this.status.set('trajectory', true);
    this.messages.set('engine', '');
    this.player.seek(0);
    this.engine.trajectory(s, {
      onRows: (rows) => {
        this.buffer.append(rows);
        this.rest.root.dataset.decimation = String(this.buffer.decimation);
        if (Number.isNaN(this.metrics.firstTrajectoryMs) && this.buffer.length > 1) {
          // since navigation start (performance.timeOrigin)
          this.metrics.firstTrajectoryMs = performance.now();
        }
        this.scheduleFrames();
        this.schedulePlot();
      },
      onDone: (failure, escaped) => {
        run.done = true;
        this.computing = false;
        this.showProgress(true);
        if (failure) this.messages.set('engine', `The integration stopped early: ${failure}. The trajectory up to there is shown.`, 'error');
        this.escapedAt = escaped;
        // the note is about the frames: a scene that hides them does not show it
        this.messages.set(
          'escaped',
          escaped === null || $('frames').hidden
            ? ''
            : `Escaped: R passed ${escapeRadius(this.store.get())} at t = ${escaped.toFixed(1)} (positive rototaxis); the run stops there.`,
        );
        this.scheduleFrames();
        this.replot();
        this.completed.emit(this.buffer, escaped !== null);
        this.status.set('trajectory', false);
      },
      onError: (message) => {
        this.computing = false;
        this.showProgress(true);
        this.messages.set('engine', message, 'error');
        this.redrawFrames();
        this.status.set('trajectory', false);
      },
    });
  }

  /** The theory panel and the predicted circles of the frames. */
  analyse(): void {
    this.status.set('theory', true);
    this.theory.busy();
    // the first map after a change comes first: the engine is asked once its coarse level is drawn
    this.gate.afterCoarseLatest('theory', () =>
      this.engine.analysis(
        this.store.get(),
        (r) => {
          this.theory.render(r, this.store.get());
          this.setOverlays(r);
          this.analysed.emit(r);
          this.status.set('theory', false);
        },
        (m) => {
          this.theory.error(m);
          this.status.set('theory', false);
        },
      ),
    );
  }

  private setOverlays(r: AnalysisResult | null): void {
    this.lastAnalysis = r;
    const s = this.store.get();
    this.overlays = [];
    if (r && s.circ) {
      if (r.overdamped.r_star !== null && s.model === 'overdamped') this.overlays.push({ r: r.overdamped.r_star, label: 'R*', stable: true });
      if (s.model === 'inertial') {
        for (const c of r.circles) this.overlays.push({ r: c.b, label: `b (${c.branch}${c.stable ? '' : ', unstable'})`, stable: c.stable === true });
      }
    }
    this.rest.setOverlays(this.overlays);
    this.rotating.setOverlays(this.overlays);
    this.scheduleFrames();
  }
}

/** What made a run, under the key names every export uses: the model, the parameters, the
 *  initial condition and T. */
/** What made a trajectory, under the CLI's keys (docs/cli.md, "The contract"): the model, the
 *  parameters and those it does not read, the initial condition, the settings as run; its
 *  adaptive step has no one `integration`. */
function made(s: State) {
  const params = coreParams(s);
  return { model: s.model, params, unused: unusedParams(s.model, params), initial: coreInitial(s), settings: trajectorySettings(s), integration: null };
}
