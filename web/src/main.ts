// Rototaxis Explorer: wires the store, the engine worker and the views.

import './style.css';
import { AnalysisSection } from './app/analysis';
import { CITATION, download, trajectoryCsv, trajectoryJson } from './app/export';
import { Lecture } from './app/lecture';
import { addFigureExports } from './app/snapshot';
import { recordVideo, videoSupported } from './app/video';
import { PhaseSection } from './app/phase';
import { Player } from './app/player';
import { Status } from './app/status';
import { exposeForTests } from './app/test-hooks';
import { createEngineWorker } from './app/workers';
import { EngineClient, escapeRadius } from './engine/client';
import type { AnalysisResult } from './shared/protocol';
import { PRESETS, presetLink } from './state/presets';
import { affects, coreParams, type State } from './state/schema';
import { Store } from './state/store';
import { decodeUrl } from './state/url';
import { TrajectoryBuffer } from './trajectory/buffer';
import { Controls } from './views/controls';
import { FrameView, type Overlay } from './views/frames';
import { Messages } from './views/messages';
import { TheoryPanel } from './views/theory';
import { TimeSeriesView } from './views/timeseries';

declare const ENGINE_VERSION: string;

const metrics: Record<string, unknown> = { start: performance.now(), firstTrajectoryMs: NaN, fps: 0 };
exposeForTests(metrics);

function $(id: string): HTMLElement {
  const e = document.getElementById(id);
  if (!e) throw new Error(`missing #${id}`);
  return e;
}

const decoded = decodeUrl(location.search);
const store = new Store(decoded.state);
const status = new Status();
store.onUrlPending = (pending) => status.set('url', pending);
status.describe = (view) => {
  if (view === 'map') {
    const m = document.getElementById('phasemap');
    return `phase diagram ${m?.dataset.tilesDone ?? 0} of ${m?.dataset.tilesTotal ?? '?'} tiles`;
  }
  const names: Record<string, string> = {
    trajectory: 'trajectory',
    series: 'time series',
    theory: 'theory',
    tomography: 'tomography',
    portrait: 'phase portrait',
    stability: 'stability sweep',
    accuracy: 'linear-theory map',
  };
  return names[view] ?? view;
};
const messages = new Messages($('messages'));
for (const [i, m] of decoded.messages.entries()) messages.set(`url-${i}`, m.message);

const buffer = new TrajectoryBuffer();
const rest = new FrameView($('frames'), {
  kind: 'rest',
  title: 'rest frame',
  onPlace: (x, y) => store.set({ R0: round(Math.hypot(x, y)), th0: round(Math.atan2(y, x)) }),
  onAim: (phi) => store.set({ ph0: round(phi) }),
});
const rotating = new FrameView($('frames'), { kind: 'rotating', title: 'rotating frame' });
const series = new TimeSeriesView($('series'));
const theory = new TheoryPanel($('theory'));
new Controls($('controls'), store);

function round(v: number): number {
  return Number(v.toPrecision(4));
}

// ---- playback ----
const playButton = $('play') as HTMLButtonElement;
const clock = $('clock');
let computing = false;
let escapedAt: number | null = null;
const player = new Player(
  () => (computing ? buffer.lastTime : Infinity),
  () => escapedAt ?? store.get().T,
  (t) => showTime(t),
  (playing) => {
    playButton.textContent = playing ? 'Pause' : 'Play';
    playButton.setAttribute('aria-pressed', String(playing));
    metrics.fps = player.fps;
  },
);
player.speed = store.get().speed;

function showTime(t: number): void {
  const i = buffer.indexAt(t);
  rest.show(i);
  rotating.show(i);
  analysisView?.show(i);
  clock.textContent = `t = ${t.toFixed(1)} / ${store.get().T}`;
  series.setCursor(t);
  metrics.fps = player.fps;
}

playButton.addEventListener('click', () => player.toggle());
function provenance() {
  store.flushUrl();
  const s = store.get();
  return {
    citation: CITATION,
    link: location.href,
    engine: ENGINE_VERSION,
    params: coreParams(s),
    model: s.model,
    initial: { r0: s.R0, theta0: s.th0, phi0: s.ph0, init_velocity: s.iv },
    t_end: s.T,
  };
}
$('export-csv').addEventListener('click', () => download(new Blob([trajectoryCsv(provenance(), buffer)], { type: 'text/csv' }), 'trajectory.csv'));
$('export-json').addEventListener('click', () => download(new Blob([trajectoryJson(provenance(), buffer)], { type: 'application/json' }), 'trajectory.json'));
const videoButton = $('export-video') as HTMLButtonElement;
if (!videoSupported()) {
  videoButton.disabled = true;
  videoButton.title = 'video export needs MediaRecorder with WebM, which this browser lacks';
}
videoButton.addEventListener('click', () => {
  videoButton.disabled = true;
  videoButton.textContent = 'Recording…';
  player.reset();
  player.play();
  void recordVideo([rest.root, rotating.root], () => !player.playing)
    .then((blob) => download(blob, 'rototaxis.webm'))
    .catch((e: unknown) => messages.set('video', `Video export failed: ${e instanceof Error ? e.message : String(e)}`, 'error'))
    .finally(() => {
      videoButton.disabled = false;
      videoButton.textContent = 'Video';
    });
});
$('reset').addEventListener('click', () => player.reset());
$('step').addEventListener('click', () => player.step(stepSize()));
function stepSize(): number {
  return Math.max(0.05, store.get().T / 400);
}

// ---- computing ----
let plotTimer: ReturnType<typeof setTimeout> | undefined;
let plotting = 0;

function geometry(s: State) {
  const p = coreParams(s);
  return { l: p.l, mu: p.mu, omega: p.omega };
}

function initialPoint(s: State) {
  return { x: s.R0 * Math.cos(s.th0), y: s.R0 * Math.sin(s.th0), phi: s.ph0 };
}

let overlays: Overlay[] = [];
/** set once the analysis views exist (they follow the trajectory) */
let analysisView: AnalysisSection | null = null;

function redrawFrames(): void {
  const s = store.get();
  const minExtent = Math.max(3, ...overlays.map((o) => (o.stable && o.r < 50 ? o.r * 1.15 : 0)));
  rest.setData(buffer, geometry(s), initialPoint(s), minExtent, computing);
  rotating.setData(buffer, geometry(s), initialPoint(s), minExtent, computing);
  analysisView?.setTrajectory(buffer);
  rest.root.dataset.decimation = String(buffer.decimation);
  showTime(player.time);
}

/** Heavy redraws wait until the phase diagram's coarse level is drawn (set once it exists). */
let whenCoarseDrawn: (f: () => void) => void = (f) => f();

function replot(): void {
  clearTimeout(plotTimer);
  plotTimer = undefined;
  plotting++;
  status.set('series', true);
  whenCoarseDrawn(() => {
    void series.update(buffer, store.get().T).finally(() => {
      plotting--;
      if (plotting === 0) status.set('series', false);
    });
  });
}

/** While samples stream in, the plots follow once a second (Plotly redraws are not cheap). */
function schedulePlot(): void {
  if (plotTimer === undefined) plotTimer = setTimeout(replot, 1000);
}

/** Frames redraw at most once per animation frame however fast samples arrive. */
let framePending = false;
function scheduleFrames(): void {
  if (framePending) return;
  framePending = true;
  requestAnimationFrame(() => {
    framePending = false;
    redrawFrames();
  });
}

function compute(): void {
  const s = store.get();
  buffer.clear();
  computing = true;
  escapedAt = null;
  status.set('trajectory', true);
  messages.set('engine', '');
  player.seek(0);
  engine.trajectory(s, {
    onRows(rows) {
      buffer.append(rows);
      rest.root.dataset.decimation = String(buffer.decimation);
      if (Number.isNaN(metrics.firstTrajectoryMs) && buffer.length > 1) {
        // since navigation start (performance.timeOrigin)
        metrics.firstTrajectoryMs = performance.now();
      }
      scheduleFrames();
      schedulePlot();
    },
    onDone(failure, escaped) {
      computing = false;
      if (failure) messages.set('engine', `The integration stopped early: ${failure}. The trajectory up to there is shown.`, 'error');
      escapedAt = escaped;
      messages.set(
        'escaped',
        escaped === null ? '' : `Escaped: R passed ${escapeRadius(store.get())} at t = ${escaped.toFixed(1)} (positive rototaxis); the run stops there.`,
      );
      redrawFrames();
      replot();
      status.set('trajectory', false);
    },
    onError(message) {
      computing = false;
      messages.set('engine', message, 'error');
      redrawFrames();
      status.set('trajectory', false);
    },
  });
}

function analyse(): void {
  status.set('theory', true);
  theory.busy();
  engine.analysis(
    store.get(),
    (r) => {
      theory.render(r, store.get());
      setOverlays(r);
      status.set('theory', false);
    },
    (m) => {
      theory.error(m);
      status.set('theory', false);
    },
  );
}

let lastAnalysis: AnalysisResult | null = null;
function setOverlays(r: AnalysisResult | null): void {
  lastAnalysis = r;
  const s = store.get();
  overlays = [];
  if (r && s.circ) {
    if (r.overdamped.r_star !== null && s.model === 'overdamped') overlays.push({ r: r.overdamped.r_star, label: 'R*', stable: true });
    if (s.model === 'inertial') {
      for (const c of r.circles) overlays.push({ r: c.b, label: `b (${c.branch}${c.stable ? '' : ', unstable'})`, stable: c.stable === true });
    }
  }
  rest.setOverlays(overlays);
  rotating.setOverlays(overlays);
  redrawFrames();
}

const engine = new EngineClient(createEngineWorker(store.get().kernel), (m) => {
  messages.set('engine', m, 'error');
  status.set('trajectory', false);
  status.set('theory', false);
});

store.subscribe((s, changed) => {
  player.speed = s.speed;
  if (affects('trajectory', changed)) compute();
  if (affects('theory', changed)) analyse();
  if (changed.has('circ')) setOverlays(lastAnalysis);
  // type sizes and colours come from the style sheet: redraw with the new ones
  if (changed.has('kernel')) {
    // the workers load their WASM build once: a new choice takes a fresh start, the URL kept
    store.flushUrl();
    location.reload();
  }
  if (changed.has('pres') || changed.has('theme') || changed.has('ui')) {
    requestAnimationFrame(() => {
      redrawFrames();
      replot();
    });
  }
});

// ---- presets: the header links and the gallery ----
const presetList = $('presets');
const gallery = $('gallery');
for (const p of PRESETS) {
  const a = document.createElement('a');
  a.href = presetLink(p);
  a.textContent = `Fig. ${p.figure}${p.id.endsWith('left') ? ' L' : p.id.endsWith('right') ? ' R' : ''}`;
  a.title = `${p.title}: ${p.caption} (key ${p.hotkey})`;
  a.dataset.preset = p.id;
  presetList.appendChild(a);
  const item = document.createElement('li');
  const link = document.createElement('a');
  link.href = presetLink(p);
  link.textContent = p.title;
  link.dataset.preset = p.id;
  const cap = document.createElement('span');
  cap.className = 'caption';
  cap.textContent = ` ${p.caption} Tests ${p.equation}. (key ${p.hotkey})`;
  item.append(link, cap);
  gallery.querySelector('ul')!.appendChild(item);
}

// ---- PNG and SVG of every drawn view (Plotly's own export for the plots) ----
addFigureExports(rest.root, 'rest-frame', download);
addFigureExports(rotating.root, 'rotating-frame', download);

// ---- lecture: presentation mode, keyboard, help, share ----
new Lecture(store, player, stepSize);

// ---- phase diagrams ----
const phase = new PhaseSection($('phase'), store, {
  busy: (view, busy) => status.set(view, busy),
  message: (id, text) => messages.set(id, text, 'error'),
  engine: () => ENGINE_VERSION,
});
whenCoarseDrawn = (f) => phase.afterCoarse(f);
Object.defineProperty(metrics, 'mapTimings', { get: () => phase.timings });
Object.defineProperty(metrics, 'paints', { get: () => phase.main.paints });
Object.defineProperty(metrics, 'phase', { get: () => phase });
Object.defineProperty(metrics, 'mapData', { get: () => () => phase.exportData() });

// ---- the paper's analysis (Figs. 2, 6, 7) ----
const analysis = new AnalysisSection(
  $('analysis'),
  store,
  engine,
  phase.scheduler,
  phase.cache,
  () => ENGINE_VERSION,
  (view, busy) => status.set(view, busy),
);
analysisView = analysis;
Object.defineProperty(metrics, 'analysis', { get: () => analysis });
addFigureExports(phase.main.root, 'phase-diagram', download);
addFigureExports(analysis.portrait.root, 'phase-portrait', download);
addFigureExports(analysis.accuracy.root, 'linear-accuracy', download);

compute();
analyse();
if (store.get().play) player.play();
// a link may name a view to open at (#view-stability …): the views exist only now
if (location.hash) document.getElementById(decodeURIComponent(location.hash.slice(1)))?.scrollIntoView();
