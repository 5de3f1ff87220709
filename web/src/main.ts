// Rototaxis Explorer: builds the store, the workers and the page's sections, and connects them:
// each section gets what it needs at construction or by `connect` on another's signal, and no
// callback is ever replaced (docs/architecture.md).

import './style.css';
import './slide.css';
import { AnalysisSection } from './app/analysis';
import { CITATION, download } from './app/export';
import { provenanceLink } from './app/links';
import { FigureBundles } from './app/bundles';
import { FitSection } from './app/fit';
import { buildGallery } from './app/gallery';
import { landOnView } from './app/landing';
import { Lecture } from './app/lecture';
import { SequenceSection } from './app/sequence';
import { showWelcome } from './app/welcome';
import { PhaseSection, tileScheduler } from './app/phase';
import { inputFirst } from './app/input-priority';
import { Pulse } from './app/pulse';
import { addFigureExports, exportMenu } from './app/snapshot';
import { PlanesSection } from './app/planes';
import { Status } from './app/status';
import { observeResponsiveness } from './app/responsiveness';
import { exposeForTests } from './app/test-hooks';
import { TrajectorySection } from './app/trajectory';
import { createEngineWorker } from './app/workers';
import { startAllDeferred } from './app/deferral';
import { EngineClient } from './engine/client';
import { Store } from './state/store';
import { decodeUrl } from './state/url';
import { Controls, QUICK } from './views/controls';
import { Drawer, trackStrip } from './views/drawer';
import { Messages } from './views/messages';
import { nextTask } from './views/next-task';
import { reflectShown } from './views/shown-class';

declare const ENGINE_VERSION: string;

/** Load and frame-rate figures, for the benchmarks and the tests (test build only). */
const metrics: Record<string, unknown> = { start: performance.now(), firstTrajectoryMs: NaN, fps: 0, responsiveness: observeResponsiveness() };
exposeForTests(metrics);

function $(id: string): HTMLElement {
  const e = document.getElementById(id);
  if (!e) throw new Error(`missing #${id}`);
  return e;
}

// ---- the state, from the link, and what the page says about it ----
const decoded = decodeUrl(location.search);
const store = new Store(decoded.state);
const status = new Status();
store.onUrlPending = (pending) => status.set('url', pending);
const VIEW_NAMES: Record<string, string> = {
  trajectory: 'trajectory',
  frames: 'trajectory',
  'path-rest': 'trajectory',
  'path-rotating': 'trajectory',
  series: 'time series',
  'series-fit': 'time series',
  theory: 'theory',
  tomography: 'tomography',
  portrait: 'phase portrait',
  stability: 'stability sweep',
  accuracy: 'linear-theory map',
  scene: 'lecture scene',
  bundle: 'figure bundle',
  fit: 'the fit of a track',
  key: 'a key’s change',
  start: 'the page',
};
status.describe = (view) => {
  if (view === 'map') {
    const m = document.getElementById('phasemap');
    return `phase diagram ${m?.dataset.tilesDone ?? 0} of ${m?.dataset.tilesTotal ?? '?'} tiles`;
  }
  return VIEW_NAMES[view] ?? view;
};
// the page is built in a task per section, so that no one task holds the main thread for the
// sum (a phone at Lighthouse's 4× slowdown counted every task past 50 ms as blocking): the
// controls and the trajectory first, then the maps, the planes, the analysis and the bundles,
// then the start. Busy until the last has run.
status.set('start', true);
const messages = new Messages($('messages'));
// a drag, a slider or a key that wrote a value out of range: clamped or refused, and said so
store.onAdjusted = (key, message) => messages.set(`adjusted-${String(key)}`, message);
for (const [i, m] of decoded.messages.entries()) messages.set(`url-${i}`, m.message);

// ---- the sections ----
const engine = new EngineClient(createEngineWorker(store.get().kernel), (m) => {
  messages.set('engine', m, 'error');
  status.set('trajectory', false);
  status.set('theory', false);
});
// the tile workers: started here when the page opens on its maps (a figure's link), else with the first tiles
const tiles = tileScheduler(store.get());
inputFirst(tiles);
// the main thread's pulse while the page computes: a worker that misses its beats leaves it the cores
const pulse = new Pulse([tiles, engine]);
status.onChange = (busy) => pulse.setBusy(busy);
pulse.setBusy(document.documentElement.dataset.state === 'busy');
// the module's evaluation is a task of its own (Lighthouse's phone counted it with the controls)
await nextTask();
new Controls($('controls'), store);
await nextTask();
// on a phone: m, γ, γ_R in the sticky strip beside the views, every control in a drawer
new Controls($('quick'), store, QUICK, 'quick-');
new Drawer($('controls'), $('controls-button'));
const views = document.querySelector('.views')!;
reflectShown(views, 'shows-phase', [$('phase')]);
trackStrip(document.querySelector('.playbar')!);
await nextTask();
const trajectory = await TrajectorySection.build(store, engine, status, messages, metrics);
await nextTask();
buildGallery($('presets'), $('gallery'), store);
await nextTask();
const sequence = new SequenceSection(store, engine, status);
trajectory.analysed.connect((r) => sequence.setAnalysis(r));
sequence.layoutChanged.connect(() => trajectory.relayout());
sequence.sceneOpened.connect((scene) => (scene.play ? trajectory.player.play() : trajectory.player.pause()));
new Lecture(store, trajectory.player, trajectory.stepSize, sequence, (busy) => status.set('key', busy));
await nextTask();

const phase = new PhaseSection($('phase'), store, tiles, {
  busy: (view, busy) => status.set(view, busy),
  message: (id, text) => messages.set(id, text, 'error'),
  engine: () => ENGINE_VERSION,
});
trajectory.waitFor(phase);
// the test build's handles, each as soon as its section exists (the page is built over tasks)
Object.defineProperty(metrics, 'cloud', { get: () => trajectory.cloudData });
Object.defineProperty(metrics, 'mapTimings', { get: () => phase.timings });
Object.defineProperty(metrics, 'paints', { get: () => phase.main.paints });
Object.defineProperty(metrics, 'phase', { get: () => phase });
Object.defineProperty(metrics, 'mapData', { get: () => () => phase.exportData() });
trajectory.completed.connect((buffer, escaped) => phase.preview.draw(buffer, store.get().R0, escaped));
await nextTask();

const planes = new PlanesSection($('planes'), store, phase.scheduler, phase.cache, {
  busy: (view, busy) => status.set(view, busy),
  engine: () => ENGINE_VERSION,
});
Object.defineProperty(metrics, 'planes', { get: () => planes });
await nextTask();

const analysis = new AnalysisSection(
  $('analysis'),
  store,
  engine,
  phase.scheduler,
  phase.cache,
  () => ENGINE_VERSION,
  (view, busy) => status.set(view, busy),
  (key, f) => phase.afterCoarseLatest(key, f),
);
trajectory.follow(analysis);
Object.defineProperty(metrics, 'analysis', { get: () => analysis });
reflectShown(views, 'shows-portrait', [$('view-portrait')]);
reflectShown($('analysis'), 'shows-none', [...$('analysis').querySelectorAll<HTMLElement>(':scope > .analysis-view')], 'none');
reflectShown($('phase'), 'shows-tomography', [...$('phase').querySelectorAll<HTMLElement>('.tomography')]);
analysis.cloudChanged.connect((cloud) => trajectory.setCloud(cloud));
trajectory.analysed.connect((r) => analysis.setAnalysis(r));
addFigureExports(phase.main.root, 'phase-diagram', download, phase.exportMenu);
addFigureExports(phase.probability.view.root, 'probability-map', download, phase.exportMenu);
addFigureExports(analysis.portrait.root, 'phase-portrait', download, exportMenu($('view-portrait').querySelector('h2')!));
addFigureExports(analysis.accuracy.root, 'linear-accuracy', download, exportMenu($('view-accuracy').querySelector('h2')!));
await nextTask();

// a measured track, fitted in a worker of its own (docs/fit.md)
const fit = new FitSection($('fit'), store, { busy: (busy) => status.set('fit', busy), showTrack: (track) => trajectory.setTrack(track) });
Object.defineProperty(metrics, 'fit', { get: () => fit });
await nextTask();

// one zip per paper figure: its data, its drawing and the commands that regenerate it
new FigureBundles(
  $('gallery'),
  store,
  {
    provenance: () => {
      store.flushUrl();
      return { citation: CITATION, link: provenanceLink(), engine: ENGINE_VERSION };
    },
    runs: () => trajectory.completeRuns(),
    tomography: () => phase.tomographyExports(),
    stability: () => analysis.stabilityData(),
    accuracy: () => analysis.accuracyData(),
    portrait: () => analysis.portraitData(),
  },
  () => ENGINE_VERSION,
  (busy) => status.set('bundle', busy),
  download,
);

store.subscribe((_s, changed) => {
  if (changed.has('kernel')) {
    // the workers load their WASM build once: a new choice takes a fresh start, the URL kept
    store.flushUrl();
    location.reload();
  }
});

await nextTask();

// a first visit says what the page shows and what its symbols mean (not on a projector or in an embed)
{
  const s = store.get();
  showWelcome($('frames'), s.pres || s.embed || s.scene > 0 || s.ui === 'none');
}

// ---- start ----
// a lecture scene opened by its link shows its views at once (below the screen or not)
if (store.get().scene > 0) startAllDeferred();
trajectory.compute();
trajectory.analyse();
if (store.get().play) trajectory.player.play();
// a link may name a view to open at (#view-stability …): the views exist only now
if (location.hash) landOnView(decodeURIComponent(location.hash.slice(1)));
// and a link within the page (Fig. 2 → Fig. 3 share their state and differ in the view)
addEventListener('hashchange', () => landOnView(decodeURIComponent(location.hash.slice(1))));
status.set('start', false);
