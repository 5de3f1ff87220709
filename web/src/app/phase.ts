// The phase-diagram section: the main map (Fig. 4) and its tomography over masses, fed by one
// worker pool and one tile cache; exports with provenance.

import { linkPrecision } from '../state/url';
import { provenanceLink } from './links';
import { csvFormatRows } from 'd3-dsv';
import { MapController, QUEUE_ORDER } from '../phase/controller';
import { TileCache, inputsKey } from '../phase/cache';
import { Deferral } from './deferral';
import { Scheduler, poolSize, type WorkerLike } from '../phase/scheduler';
import { OUTCOMES, type MapInputs, type StepChoice } from '../shared/tiles';
import { affects, coreParams, type State } from '../state/schema';
import type { Store } from '../state/store';
import { PhaseMapView } from '../views/phasemap';
import { CITATION, download, unusedParams } from './export';
import { TrajectoryPreview } from '../views/preview';
import { addFigureExports, exportMenu, figurePng } from './snapshot';
import { createTileWorker } from './workers';
import { button } from '../views/button';
import { CORE_SCHEMA } from '../shared/core-schema.generated';
import { ProbabilityPanel } from '../views/probability';

/** How every map integrates: the core's defaults (RK4 at the convergence study's step). */
export const MAP_INTEGRATION = CORE_SCHEMA.map_integration;
/** How a map was computed, as its caption says. */
const MODE_LABELS: Record<State['early'], string> = {
  settle: 'exact shortcut: cells settled on a stable circle stop early',
  all: 'exact shortcuts: settled cells and certified escapes stop early (escape times are upper bounds)',
  off: 'no shortcut: every cell integrated to T or the cut-off',
};
/** The overdamped model's shortcut: the orbit of its invariant (wasm-core/src/classify/orbit.rs). */
const OVERDAMPED_MODE_LABELS: Record<State['early'], string> = {
  settle: 'exact: each cell decided by its orbit of the invariant (eq. 12), without integrating',
  all: 'exact: each cell decided by its orbit of the invariant (eq. 12), without integrating',
  off: 'no shortcut: every cell integrated to T or the cut-off',
};

/** Tomography panels are computed at most at this resolution. */
const TOMO_RES = 128;

/** A tomography panel's coarse level: a quarter of its side, as the main map's 64² is of 256²,
 *  so that the six panels are whole soon after the main map (its m = 0.08 and 0.1 take the
 *  longest: no circle is stable there, so every cell runs to T). */
const TOMO_COARSE = 32;

/** A page that opens on its maps: a tomography (Fig. 4's link), or a link to the phase section. */
function opensOnMaps(s: State): boolean {
  return s.map && (s.tomo.length > 0 || location.hash === '#phase');
}

/** The tile workers' pool. A page that opens on its maps starts its workers at once, so that
 *  they load the core while the page is built; any other page starts them with its first tiles. */
export function tileScheduler(s: State): Scheduler {
  const scheduler = new Scheduler(() => createTileWorker(s.kernel) as unknown as WorkerLike, poolSize(navigator.hardwareConcurrency));
  if (opensOnMaps(s)) scheduler.warm();
  return scheduler;
}

/** A map's inputs; `noise` false: the noise-free map (beside a probability map). */
export function mapInputs(s: State, m = s.m, res = s.res, noise = true): MapInputs {
  const params = noise ? { ...coreParams(s), m } : { ...coreParams(s), m, noise_t: 0, noise_r: 0 };
  return {
    params,
    grid: { nx: res, ny: res, phi_min: s.phmin, phi_max: s.phmax, r_min: s.rmin, r_max: s.rmax, theta0: s.th0, init_velocity: s.iv },
    settings: {
      model: s.model,
      t_end: s.mapT,
      cutoff: s.cut,
      method: MAP_INTEGRATION.method,
      rtol: MAP_INTEGRATION.rtol,
      // the core's accuracy step for the map's noise (ClassifySettings::dt_for)
      dt: null,
      early: { escape: s.early === 'all', settle: s.early !== 'off' },
      refine: s.refine === 'off' ? 1 : Number(s.refine),
    },
  };
}

export interface PhaseSectionHooks {
  busy(view: string, busy: boolean): void;
  message(id: string, text: string): void;
  engine(): string;
}

export class PhaseSection {
  readonly cache = new TileCache();
  readonly main: PhaseMapView;
  /** the picked cell's trajectory, under the map (shown on a phone) */
  readonly preview: TrajectoryPreview;
  /** the touch menu of the maps' PNG and SVG exports */
  readonly exportMenu: HTMLElement;
  private mainCtl: MapController;
  /** the noisy map's probability of confinement, beside the noise-free map (pmap=1) */
  readonly probability: ProbabilityPanel;
  private probabilityCtl: MapController;
  private lastProbability = '';
  private tomoViews: PhaseMapView[] = [];
  private tomoCtls: MapController[] = [];
  private tomoBox: HTMLElement;
  private lastMain = '';
  private lastTomo = '';
  timings = { changedAt: 0, coarseMs: NaN, fullMs: NaN };
  /** the maps' tiles wait until the section comes near the screen (a phone's load) */
  readonly deferral: Deferral;
  /** work done inside the tile workers: integration steps, cells, milliseconds */
  readonly workerStats = { steps: 0, cells: 0, ms: 0 };

  constructor(
    private readonly root: HTMLElement,
    private readonly store: Store,
    /** the tile workers (`tileScheduler`), shared with the planes and the analysis */
    readonly scheduler: Scheduler,
    private readonly hooks: PhaseSectionHooks,
  ) {
    this.deferral = new Deferral(root, 'phase', hooks.busy);
    // the maps a link opens on are asked for now, not after the page's first layout
    if (opensOnMaps(store.get())) this.deferral.start();
    const busy = this.deferral.busy;
    this.scheduler.onKernel = () => this.main.setMode(this.modeLabel(this.store.get()));
    this.scheduler.onRestart = (reason) => this.hooks.message('worker', `A tile worker ${reason} and was replaced; its tiles are computed again.`);
    this.scheduler.onResult = (r) => {
      this.cache.set(r.key, { codes: r.codes, values: r.values, phis: r.phis, radii: r.radii, step: r.step });
      this.workerStats.steps += r.steps;
      this.workerStats.ms += r.ms;
      this.workerStats.cells += r.codes.length;
    };
    const head = document.createElement('div');
    head.className = 'phase-head';
    const h = document.createElement('h2');
    h.textContent = 'Phase diagram of initial conditions (Fig. 4)';
    head.appendChild(h);
    head.appendChild(this.exportButtons());
    root.appendChild(head);
    this.exportMenu = exportMenu(head);
    const mainBox = document.createElement('div');
    mainBox.className = 'phase-main';
    root.appendChild(mainBox);
    this.main = new PhaseMapView(mainBox, {
      title: 'confined (blue) · escaping (yellow)',
      onPick: (phi, r) => {
        this.preview.show();
        this.store.set({ ph0: linkPrecision(phi), R0: linkPrecision(r) });
      },
    });
    this.probability = new ProbabilityPanel(mainBox, {
      onPick: (phi, r) => {
        this.preview.show();
        this.store.set({ ph0: linkPrecision(phi), R0: linkPrecision(r) });
      },
      export: (format) => this.exportProbability(format),
    });
    this.probability.view.onBusy = (b) => busy('probability', b);
    this.probabilityCtl = new MapController('probability', this.scheduler, this.cache, hooks.engine, this.probability.sink, QUEUE_ORDER.probability);
    this.preview = new TrajectoryPreview(mainBox);
    this.main.root.id = 'phasemap';
    this.main.onBusy = (b) => busy('map', b);
    this.main.onComplete = () => {
      if (Number.isNaN(this.timings.fullMs)) this.timings.fullMs = performance.now() - this.timings.changedAt;
      // the noise-free walls, dashed over the probability map
      const d = this.main.data();
      if (d && this.store.get().pmap) this.probability.setReference(d.res, d.codes);
    };
    this.mainCtl = new MapController('main', this.scheduler, this.cache, hooks.engine, this.sinkWithTimings(), QUEUE_ORDER.main);
    this.tomoBox = document.createElement('div');
    this.tomoBox.className = 'tomography';
    root.appendChild(this.tomoBox);
    store.subscribe((s, changed) => {
      if (affects('map', changed)) this.update();
      if (changed.has('R0') || changed.has('ph0')) this.mark(s);
    });
    this.update();
    this.mark(store.get());
  }

  /** True from a change until the main map's coarse level is drawn. */
  private coarsePending = false;
  private coarseGen = 0;
  private coarseWaiters: (() => void)[] = [];

  /**
   * Run `f` once the main map's coarse level is drawn, at most `maxMs` from now: heavy redraws
   * (Plotly) wait for it, so the workers are fed the map's first tiles without a pause.
   */
  afterCoarse(f: () => void, maxMs = 250): void {
    if (!this.coarsePending) {
      f();
      return;
    }
    let ran = false;
    const once = () => {
      if (ran) return;
      ran = true;
      f();
    };
    this.coarseWaiters.push(once);
    setTimeout(once, maxMs);
  }

  private latest = new Map<string, () => void>();

  /**
   * As `afterCoarse`, keeping only the newest `f` given under `key`: the theory panel and the
   * analysis views ask the engine worker for their numbers only once the coarse map is drawn, and
   * a change made meanwhile replaces the request instead of adding a stale one.
   */
  afterCoarseLatest(key: string, f: () => void): void {
    const queued = this.latest.has(key);
    this.latest.set(key, f);
    if (queued) return;
    this.afterCoarse(() => {
      const g = this.latest.get(key);
      this.latest.delete(key);
      g?.();
    });
  }

  private coarseDrawn(): void {
    this.coarsePending = false;
    const waiters = this.coarseWaiters;
    this.coarseWaiters = [];
    for (const w of waiters) w();
  }

  /** The main map's sink, timing the coarse level and the full map from the last change. */
  private sinkWithTimings() {
    const view = this.main;
    let coarseTiles = 0;
    let coarseDone = 0;
    return {
      begin: (levels: Parameters<PhaseMapView['begin']>[0], inputs: MapInputs, gen: number) => {
        coarseTiles = levels[0].tiles.length;
        coarseDone = 0;
        this.coarsePending = true;
        this.coarseGen = gen;
        view.begin(levels, inputs, gen);
      },
      tile: (...a: Parameters<PhaseMapView['tile']>) => {
        view.tile(...a);
        if (a[0].index === 0 && ++coarseDone === coarseTiles) {
          if (Number.isNaN(this.timings.coarseMs)) this.timings.coarseMs = performance.now() - this.timings.changedAt;
          // after this tile is painted, not inside the loop that paints cached ones
          const gen = this.coarseGen;
          queueMicrotask(() => gen === this.coarseGen && this.coarseDrawn());
        }
      },
      progress: (d: number, t: number, r: number) => view.progress(d, t, r),
      complete: () => view.complete(),
      error: (m: string) => {
        view.error(m);
        this.hooks.message('map', `Phase diagram: ${m}`);
      },
    };
  }

  /** Hand a map controller its work now, or when the section comes near the screen (the newest
   *  request per controller). */
  private feed(controller: string, f: () => void): void {
    this.deferral.run(controller, f);
  }

  private mark(s: State): void {
    this.main.setMarker(s.ph0, s.R0);
  }

  update(): void {
    const s = this.store.get();
    if (this.root.hidden === s.map) this.root.hidden = !s.map;
    if (!s.map) {
      this.coarseDrawn();
      this.feed('main', () => this.mainCtl.stop());
      this.feed('probability', () => this.probabilityCtl.stop());
      for (const [i, c] of this.tomoCtls.entries()) this.feed(`tomo-${i}`, () => c.stop());
      this.deferral.busy('map', false);
      this.deferral.busy('probability', false);
      this.deferral.busy('tomography', false);
      this.lastProbability = '';
      return;
    }
    // beside a probability map the main map is the noise-free one
    const inputs = mapInputs(s, s.m, s.res, !s.pmap);
    this.main.setTitle(s.pmap ? 'without noise' : 'confined (blue) · escaping (yellow)');
    const key = `${inputsKey(this.hooks.engine(), inputs)}|${s.res}`;
    if (key !== this.lastMain) {
      this.lastMain = key;
      this.hooks.message('map', '');
      this.main.mode = this.modeLabel(s);
      this.probability.setReference(0, null);
      this.feed('main', () => {
        this.timings = { changedAt: performance.now(), coarseMs: NaN, fullMs: NaN };
        this.mainCtl.update(inputs, s.res);
      });
    }
    this.updateProbability(s);
    this.updateTomography(s);
  }

  private updateProbability(s: State): void {
    const noisy = s.Dt > 0 || s.Dr > 0;
    const box = this.root.querySelector('.phase-main')!;
    if (box.classList.contains('compare') !== s.pmap) {
      box.classList.toggle('compare', s.pmap);
      // the page's layout gives two maps more width (style.css)
      this.root.parentElement?.classList.toggle('map-compare', s.pmap);
    }
    this.probability.show(s.pmap, noisy);
    if (!s.pmap || !noisy) {
      this.feed('probability', () => this.probabilityCtl.stop());
      this.deferral.busy('probability', false);
      this.lastProbability = '';
      return;
    }
    const inputs = mapInputs(s);
    const key = JSON.stringify([inputsKey(this.hooks.engine(), inputs), s.res, s.pK]);
    if (key === this.lastProbability) return;
    this.lastProbability = key;
    this.probability.begin(s.pK);
    this.feed('probability', () => this.probabilityCtl.update(inputs, s.res, { kind: 'probability', realizations: s.pK }));
    const d = this.main.data();
    if (d && this.main.root.dataset.state === 'idle') this.probability.setReference(d.res, d.codes);
  }

  /** The probability map with its provenance: per cell the realisations confined and counted. */
  private exportProbability(format: 'csv' | 'json'): void {
    const d = this.probability.view.data();
    const counts = this.probability.sink.finestCounts();
    if (!d || !counts || counts.res !== d.res) return;
    const data = {
      ...this.provenance(d.inputs, d.step),
      realizations: this.probability.sink.realizations,
      seeds: 'realisation r of cell k: Rng::stream(seed + r * 0x9E3779B97F4A7C15, k), k = row * nx + column',
      layout: 'row-major, row 0 = smallest R_int, cell centres',
      nx: d.res,
      ny: d.res,
      axes: { phi_int: Array.from(d.phis), R_int: Array.from(d.radii) },
      confined: Array.from(counts.confined),
      counted: Array.from(counts.counted),
    };
    if (format === 'json') {
      download(new Blob([JSON.stringify(data)], { type: 'application/json' }), 'probability-map.json');
      return;
    }
    const head = [
      `# ${data.citation}`,
      `# link: ${data.link}`,
      `# engine: rototaxis-core ${data.engine} (WASM ${data.kernel})`,
      `# params: ${JSON.stringify(data.params)}`,
      `# grid: ${JSON.stringify(data.grid)}`,
      `# settings: ${JSON.stringify(data.settings)}`,
      `# realizations per cell: ${data.realizations}; ${data.seeds}`,
      '# probability = confined / counted (a realisation that failed is not counted)',
    ];
    const rows: string[][] = [['phi_int', 'R_int', 'confined', 'counted', 'probability']];
    for (let row = 0; row < d.res; row++) {
      for (let col = 0; col < d.res; col++) {
        const k = row * d.res + col;
        rows.push([
          String(data.axes.phi_int[col]),
          String(data.axes.R_int[row]),
          String(data.confined[k]),
          String(data.counted[k]),
          String(data.confined[k] / data.counted[k]),
        ]);
      }
    }
    download(new Blob([`${[...head, csvFormatRows(rows)].join('\n')}\n`], { type: 'text/csv' }), 'probability-map.csv');
  }

  private updateTomography(s: State): void {
    const res = Math.min(s.res, TOMO_RES);
    const key = JSON.stringify([s.tomo, inputsKey(this.hooks.engine(), mapInputs(s, 0, res))]);
    if (key === this.lastTomo) return;
    this.lastTomo = key;
    // rebuild the panels when the list of masses changes
    if (this.tomoViews.length !== s.tomo.length) {
      for (const c of this.tomoCtls) c.stop();
      this.tomoBox.replaceChildren();
      // the small multiples' exports in the touch menu go with their panels
      for (const b of this.exportMenu.querySelectorAll('[data-panel]')) b.remove();
      this.tomoViews = [];
      this.tomoCtls = [];
      const letters = 'abcdefghijkl';
      s.tomo.forEach((_, i) => {
        const v = new PhaseMapView(this.tomoBox, {
          title: '',
          compact: true,
          onPick: (phi, r) => {
            this.preview.show();
            this.store.set({ m: this.store.get().tomo[i], ph0: linkPrecision(phi), R0: linkPrecision(r) });
          },
        });
        v.root.dataset.panel = letters[i];
        const before = this.exportMenu.children.length;
        addFigureExports(v.root, `phase-diagram-${letters[i]}`, download, this.exportMenu, {
          csv: () => {
            const d = this.exportData(v);
            return d && new Blob([toCsv(d)], { type: 'text/csv' });
          },
          json: () => {
            const d = this.exportData(v);
            return d && new Blob([JSON.stringify(d)], { type: 'application/json' });
          },
        });
        for (const b of [...this.exportMenu.children].slice(before)) (b as HTMLElement).dataset.panel = letters[i];
        v.onBusy = () =>
          this.deferral.busy(
            'tomography',
            this.tomoViews.some((x) => x.root.dataset.state === 'busy'),
          );
        this.tomoViews.push(v);
        this.tomoCtls.push(new MapController(`tomo-${i}`, this.scheduler, this.cache, this.hooks.engine, v, QUEUE_ORDER.tomography(i), TOMO_COARSE));
      });
    }
    this.tomoBox.hidden = s.tomo.length === 0;
    s.tomo.forEach((m, i) => {
      const v = this.tomoViews[i];
      v.root.dataset.m = String(m);
      v.root.querySelector('.map-title')!.textContent = `(${'abcdefghijkl'[i]}) m = ${m}`;
      const ctl = this.tomoCtls[i];
      this.feed(`tomo-${i}`, () => ctl.update(mapInputs(s, m, res), res));
    });
    if (s.tomo.length === 0) this.deferral.busy('tomography', false);
  }

  private exportButtons(): HTMLElement {
    const box = document.createElement('div');
    box.className = 'exports';
    box.append(
      // the map with its axes and a caption of its parameters, not the bare raster of its cells
      button('PNG', () => void figurePng(this.main.root, 2, this.caption(this.main)).then((blob) => blob && download(blob, 'phase-diagram.png'))),
      button('CSV', () => {
        const d = this.exportData();
        if (d) download(new Blob([toCsv(d)], { type: 'text/csv' }), 'phase-diagram.csv');
      }),
      button('JSON', () => {
        const d = this.exportData();
        if (d) download(new Blob([JSON.stringify(d)], { type: 'application/json' }), 'phase-diagram.json');
      }),
    );
    return box;
  }

  /** The caption's account of how the map is computed: its shortcuts and the WASM build. */
  private modeLabel(s: State): string {
    const refine =
      s.refine === 'off'
        ? ''
        : ` · APPROXIMATE: boundary refinement, every ${s.refine === '2' ? '2nd' : '4th'} cell first, uniform regions filled from neighbours`;
    const noisy = s.Dt > 0 || s.Dr > 0;
    const labels = s.model === 'overdamped' && !(noisy && !s.pmap) ? OVERDAMPED_MODE_LABELS : MODE_LABELS;
    return `${labels[s.early]}${refine} · WASM ${this.scheduler.kernel || (s.kernel === 'auto' ? 'loading' : s.kernel)}`;
  }

  /** A map's caption in a PNG: its parameters and resolution, the engine, the paper. */
  private caption(view: PhaseMapView): string[] {
    const d = view.data();
    if (!d) return [];
    const p = d.inputs.params;
    const sig = (v: number) => String(Number(v.toPrecision(4)));
    return [
      `m = ${sig(p.m)}, γ = ${sig(p.gamma)}, γ_R = ${sig(p.gamma_r)}, v0 = ${sig(p.v0)}, μ̃ = ${sig(p.mu)}, l = ${sig(p.l)}, ω = ${sig(p.omega)}${p.noise_t || p.noise_r ? `, D_t = ${p.noise_t}, D_r = ${p.noise_r}` : ''} · T = ${d.inputs.settings.t_end}, cut-off ${d.inputs.settings.cutoff}, ${d.res}² cells`,
      `rototaxis-core ${this.hooks.engine()} · ${CITATION}`,
    ];
  }

  /** What every map export carries: the paper, the link that reproduces it (the URL flushed
   *  first), the engine and its WASM build, the map's inputs. */
  private provenance(inputs: MapInputs, step: StepChoice | null) {
    this.store.flushUrl();
    const model = inputs.settings.model;
    return {
      citation: CITATION,
      link: provenanceLink(),
      engine: this.hooks.engine(),
      kernel: this.scheduler.kernel,
      // the CLI's keys (docs/cli.md, "The contract"): the model, the parameters and those the
      // run does not read, the grid and settings, the step taken (null: adaptive)
      model,
      params: inputs.params,
      unused: unusedParams(model, inputs.params),
      grid: inputs.grid,
      settings: inputs.settings,
      integration: step,
    };
  }

  /** The tomography's panels with their provenance, once every one is complete (else null). */
  tomographyExports(): PhaseExport[] | null {
    if (this.tomoBox.hidden || this.tomoViews.length === 0) return null;
    if (this.tomoViews.some((v) => v.root.dataset.state === 'busy')) return null;
    const out = this.tomoViews.map((v) => this.exportData(v));
    return out.every((d) => d !== null) ? (out as PhaseExport[]) : null;
  }

  /** The main map with its provenance: parameters, the link that reproduces it, the engine. */
  exportData(view: PhaseMapView = this.main): PhaseExport | null {
    const d = view.data();
    if (!d) return null;
    return {
      ...this.provenance(d.inputs, d.step),
      codes_legend: Object.fromEntries(OUTCOMES.map((o) => [o.code, o.name])),
      layout: 'row-major, row 0 = smallest R_int, cell centres',
      nx: d.res,
      ny: d.res,
      axes: { phi_int: Array.from(d.phis), R_int: Array.from(d.radii) },
      codes: Array.from(d.codes),
      values: Array.from(d.values),
    };
  }
}

export interface PhaseExport {
  citation: string;
  link: string;
  engine: string;
  /** the WASM build that computed it (the bits are the same in either) */
  kernel: string;
  model: MapInputs['settings']['model'];
  params: MapInputs['params'];
  /** the parameters the map does not read (export.ts unusedParams) */
  unused: string[];
  grid: MapInputs['grid'];
  settings: MapInputs['settings'];
  /** the fixed step its cells took (null: adaptive DP5) */
  integration: StepChoice | null;
  codes_legend: Record<number, string>;
  layout: string;
  nx: number;
  ny: number;
  /** the core's cell centres: φ_int of each column, R_int of each row */
  axes: { phi_int: number[]; R_int: number[] };
  codes: number[];
  values: number[];
}

export function toCsv(d: PhaseExport): string {
  const lines = [
    `# ${d.citation}`,
    `# link: ${d.link}`,
    `# engine: rototaxis-core ${d.engine} (WASM ${d.kernel})`,
    `# params: ${JSON.stringify(d.params)}`,
    `# grid: ${JSON.stringify(d.grid)}`,
    `# settings: ${JSON.stringify(d.settings)}`,
    '# value: R(T) when confined, the escape time when escaped; NaN: filled by the boundary refinement, not integrated',
  ];
  return `${lines.join('\n')}\n${phaseRows(d)}`;
}

/** The cells of a map, a row each from the smallest R_int: what `rototaxis phase-diagram
 *  --format csv` prints for the same inputs, byte for byte. */
export function phaseRows(d: PhaseExport): string {
  const rows: string[][] = [['phi_int', 'R_int', 'code', 'fate', 'value']];
  for (let row = 0; row < d.ny; row++) {
    for (let col = 0; col < d.nx; col++) {
      const k = row * d.nx + col;
      rows.push([String(d.axes.phi_int[col]), String(d.axes.R_int[row]), String(d.codes[k]), d.codes_legend[d.codes[k]] ?? 'unknown', String(d.values[k])]);
    }
  }
  return `${csvFormatRows(rows)}\n`;
}
