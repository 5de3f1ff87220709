// The paper's analysis, live (Figs. 2, 6, 7): each view follows the current parameters, is
// computed in the workers and shows its own busy/idle state.

import { Deferral } from './deferral';
import { linkPrecision } from '../state/url';
import { Signal } from './signal';
import { provenanceLink } from './links';
import type { EngineClient } from '../engine/client';
import type { TileCache } from '../phase/cache';
import type { Scheduler } from '../phase/scheduler';
import type { AnalysisResult, PortraitData } from '../shared/protocol';
import { affects, coreInitial, coreParams, type State } from '../state/schema';
import type { Store } from '../state/store';
import type { TrajectoryBuffer } from '../trajectory/buffer';
import { MapController, QUEUE_ORDER } from '../phase/controller';
import { AccuracyView, PERIODS } from '../views/accuracy';
import { PortraitView } from '../views/portrait';
import { EnsembleView } from '../views/ensemble';
import type { Cloud } from '../views/frames';
import { StabilityView } from '../views/stability';
import { CITATION, csvHeader, download, type Provenance } from './export';
import { mapInputs } from './phase';
import { ENSEMBLE_DT, ensembleSettings } from '../engine/client';

/** The D_r of the sweep beside the ensemble, and its swimmers per value (at most). */
const SWEEP_NOISE_R = [0, 1e-14, 1e-12, 1e-10, 1e-8, 1e-6, 1e-4, 1e-2];
const SWEEP_SWIMMERS = 256;

/** The portrait's grid: cells in R and α. */
const PORTRAIT_CELLS = { nr: 140, na: 180 };

/** The page runs at most this many swimmer-steps in an ensemble (about a minute in one worker). */
const MAX_ENSEMBLE_STEPS = 4e8;

/** The masses of a Fig. 6 sweep: evenly spaced from smin to smax. */
export function sweepMasses(s: State): number[] {
  const n = Math.max(2, s.sn);
  return Array.from({ length: n }, (_, i) => Number((s.smin + ((s.smax - s.smin) * i) / (n - 1)).toPrecision(6)));
}

export class AnalysisSection {
  readonly portrait: PortraitView;
  readonly stability: StabilityView;
  readonly accuracy: AccuracyView;
  private accuracyMap: MapController;
  private portraitBox: HTMLElement;
  private stabilityBox: HTMLElement;
  private accuracyBox: HTMLElement;
  readonly ensemble: EnsembleView;
  /** the ensemble's cloud for the frames (null: a new ensemble started, or none) */
  readonly cloudChanged = new Signal<[cloud: Omit<Cloud, 'tails'> | null]>();
  private ensembleBox: HTMLElement;
  /** the state and masses of the Fig. 6 sweep shown, and whether it is complete */
  private stabilityRun: { state: State; masses: number[]; done: boolean } | null = null;
  /** the states the portrait and the Fig. 7 map shown were asked for */
  private portraitRun: { state: State; done: boolean } | null = null;
  private accuracyState: State | null = null;
  private readonly deferral: Deferral;
  private readonly busy: (view: string, busy: boolean) => void;
  private readonly afterCoarse: (key: string, f: () => void) => void;

  constructor(
    root: HTMLElement,
    private readonly store: Store,
    private readonly engine: EngineClient,
    scheduler: Scheduler,
    cache: TileCache,
    engineVersion: () => string,
    report: (view: string, busy: boolean) => void,
    /** run the newest request under a key once the main map's coarse level is drawn */
    coarse: (key: string, f: () => void) => void = (_key, f) => f(),
  ) {
    // the views' requests wait until the section comes near the screen
    this.deferral = new Deferral(root, 'analysis', report);
    this.busy = this.deferral.busy;
    this.afterCoarse = (key, f) => this.deferral.run(key, () => coarse(key, f));
    const box = (id: string, title: string) => {
      const s = document.createElement('section');
      s.id = id;
      s.className = 'analysis-view';
      const h = document.createElement('h2');
      h.textContent = title;
      s.appendChild(h);
      root.appendChild(s);
      return s;
    };
    this.portraitBox = box('view-portrait', 'Overdamped phase portrait (Fig. 2)');
    this.portrait = new PortraitView(
      this.portraitBox,
      (r, a) => this.store.set({ model: 'overdamped', R0: linkPrecision(r), th0: linkPrecision(a), ph0: 0 }),
      (b) => this.busy('portrait-orbits', b),
    );
    this.stabilityBox = box('view-stability', 'Stability of the circular limit cycle against m (Fig. 6)');
    this.stability = new StabilityView(this.stabilityBox);
    // what every export of these views carries: the citation, the link, the engine and the inputs
    const provenance = () => {
      this.store.flushUrl();
      const s = this.store.get();
      return { s, p: { citation: CITATION, link: provenanceLink(), engine: engineVersion(), params: coreParams(s), initial: coreInitial(s) } };
    };
    this.stability.onExport = (format) => {
      const { s, p: base } = provenance();
      const p = { ...base, t_end: s.T, model: s.model };
      if (format === 'JSON') download(new Blob([JSON.stringify({ ...p, ...this.stability.data() })], { type: 'application/json' }), 'stability.json');
      else
        download(
          new Blob([`${[...csvHeader({ ...p, transitions: this.stability.data().transitions }), this.stability.csv()].join('\n')}\n`], { type: 'text/csv' }),
          'stability.csv',
        );
    };
    this.accuracyBox = box('view-accuracy', 'Accuracy of the linear theory (Fig. 7)');
    this.accuracy = new AccuracyView(this.accuracyBox);
    this.accuracy.onBusy = (b) => this.busy('accuracy', b);
    this.accuracyMap = new MapController('accuracy', scheduler, cache, engineVersion, this.accuracy, QUEUE_ORDER.accuracy);
    this.ensembleBox = box('view-ensemble', 'Noise ensemble: N swimmers with D_t and D_r');
    this.ensemble = new EnsembleView(this.ensembleBox);
    this.ensemble.onExport = (format) => this.exportEnsemble(format, provenance);
    store.subscribe((s, changed) => {
      if (affects('portrait', changed)) this.updatePortrait(s);
      if (affects('stability', changed)) this.updateStability(s);
      else if (changed.has('m') && s.stab) this.deferral.run('stability-m', () => void this.stability.draw(this.store.get().m));
      if (affects('accuracy', changed)) this.updateAccuracy(s);
      if (affects('ensemble', changed)) this.updateEnsemble(s);
    });
    const s = store.get();
    this.updatePortrait(s);
    this.updateStability(s);
    this.updateAccuracy(s);
    this.updateEnsemble(s);
  }

  /** The ensemble's statistics with their provenance, as JSON or CSV. */
  private exportEnsemble(format: 'CSV' | 'JSON', provenance: () => { s: State; p: Provenance }): void {
    const stats = this.ensemble.last;
    if (!stats) return;
    const { s, p: base } = provenance();
    const p = { ...base, settings: ensembleSettings(s) };
    if (format === 'JSON') {
      download(new Blob([JSON.stringify({ ...p, ...stats })], { type: 'application/json' }), 'ensemble.json');
      return;
    }
    const rows = [['t', 'msd', 'msd_se', 'orientation_correlation', 'orientation_se', 'confined_fraction'].join(',')];
    for (let i = 0; i < stats.times.length; i++)
      rows.push(
        [stats.times[i], stats.msd[i], stats.msd_se[i], stats.orientation_correlation[i], stats.orientation_se[i], stats.confined_fraction[i]].join(','),
      );
    const extra = { n: stats.n, failed: stats.failed, mfpt: stats.mfpt, r_histogram: stats.r_histogram };
    download(new Blob([`${[...csvHeader({ ...p, ...extra }), ...rows].join('\n')}\n`], { type: 'text/csv' }), 'ensemble.csv');
  }

  /** R* and the stable circle's b from the theory panel's analysis, marked on P(R). */
  setAnalysis(r: AnalysisResult): void {
    const stable = r.circles.find((c) => c.stable === true);
    this.ensemble.setMarks(r.overdamped.r_star ?? null, stable ? stable.b : null);
  }

  private updateEnsemble(s: State): void {
    this.ensembleBox.hidden = !s.ens;
    if (!s.ens) {
      this.engine.cancelEnsemble();
      this.engine.cancelSweep();
      this.busy('ensemble', false);
      return;
    }
    const steps = (s.ensN + (s.enssw ? SWEEP_NOISE_R.length * Math.min(s.ensN, SWEEP_SWIMMERS) : 0)) * (s.T / ENSEMBLE_DT);
    if (steps > MAX_ENSEMBLE_STEPS) {
      this.engine.cancelEnsemble();
      this.engine.cancelSweep();
      this.ensemble.error(
        `${s.ensN} swimmers to T = ${s.T} are ${steps.toExponential(1)} swimmer-steps, more than the page runs (${MAX_ENSEMBLE_STEPS.toExponential(0)}): lower N or T (the CLI's rototaxis ensemble runs any)`,
      );
      this.busy('ensemble', false);
      return;
    }
    // the ensemble's cloud is drawn over the frames, on the first screen: it runs wherever its view is
    if (s.enscl !== 'off') this.deferral.start();
    this.busy('ensemble', true);
    this.ensemble.busy(s.ensN);
    this.cloudChanged.emit(null);
    this.ensemble.showSweep(s.enssw);
    if (!s.enssw) this.engine.cancelSweep();
    let pending = s.enssw ? 2 : 1;
    const finished = () => {
      if (--pending === 0) this.busy('ensemble', false);
    };
    this.afterCoarse('ensemble', () => {
      const now = this.store.get();
      if (!now.ens) return;
      this.engine.ensemble(
        now,
        (stats, done, cloud) => {
          this.ensemble.update(stats, now.ensN, done);
          if (cloud) {
            const samples = stats.times.length;
            this.cloudChanged.emit({ xy: cloud, swimmers: cloud.length / (2 * samples), samples, tEnd: now.T, omega: coreParams(now).omega });
          }
          if (done) finished();
        },
        (message) => {
          this.ensemble.error(message);
          finished();
        },
      );
      if (now.enssw) {
        this.engine.ensembleSweep(
          now,
          Math.min(now.ensN, SWEEP_SWIMMERS),
          SWEEP_NOISE_R,
          (points, done) => {
            this.ensemble.sweep(points, SWEEP_NOISE_R.length, done);
            if (done) finished();
          },
          (message) => {
            this.ensemble.error(message);
            finished();
          },
        );
      }
    });
  }

  /** The trajectory (any model) moves on the portrait. */
  setTrajectory(buffer: TrajectoryBuffer): void {
    if (this.store.get().portrait) this.portrait.setTrajectory(buffer);
  }

  show(index: number): void {
    if (this.store.get().portrait) this.portrait.show(index);
  }

  private updatePortrait(s: State): void {
    this.portraitBox.hidden = !s.portrait;
    if (!s.portrait) {
      this.busy('portrait', false);
      return;
    }
    this.busy('portrait', true);
    this.portrait.busy();
    const run = { state: s, done: false };
    this.portraitRun = run;
    // asked for once the main map's coarse level is drawn (the first map after a change first)
    this.afterCoarse('portrait', () => {
      if (!this.store.get().portrait) return;
      this.engine.portrait(
        run.state,
        PORTRAIT_CELLS.nr,
        PORTRAIT_CELLS.na,
        (data) => {
          if (this.portraitRun === run) run.done = true;
          this.portrait.set(data);
          this.busy('portrait', false);
        },
        (message) => {
          this.portrait.fail(message);
          this.busy('portrait', false);
        },
      );
    });
  }

  private updateStability(s: State): void {
    this.stabilityBox.hidden = !s.stab;
    if (!s.stab) {
      this.busy('stability', false);
      return;
    }
    this.busy('stability', true);
    this.stability.begin();
    this.stabilityRun = null;
    this.afterCoarse('stability', () => {
      if (this.store.get().stab) this.sweepStability(this.store.get());
    });
  }

  private sweepStability(s: State): void {
    let last = 0;
    const run = { state: s, masses: sweepMasses(s), done: false };
    this.stabilityRun = run;
    this.engine.stability(
      s,
      run.masses,
      (rows, done, transitions) => {
        this.stability.add(rows);
        if (done) {
          run.done = true;
          this.stability.finish(transitions);
          void this.stability.draw(this.store.get().m).then(() => {
            this.stability.done();
            this.busy('stability', false);
          });
        } else if (performance.now() - last > 500) {
          last = performance.now();
          void this.stability.draw(this.store.get().m);
        }
      },
      (message) => {
        this.stability.fail(message);
        this.busy('stability', false);
      },
    );
  }

  /** The Fig. 6 sweep shown, once complete, with the state and masses it was computed for. */
  stabilityData(): { state: State; masses: number[]; csv: string; data: ReturnType<StabilityView['data']> } | null {
    const run = this.stabilityRun;
    if (!run?.done || this.stabilityBox.hidden) return null;
    return { state: run.state, masses: run.masses, csv: `${this.stability.csv()}\n`, data: this.stability.data() };
  }

  /** The portrait shown, once computed, with the state it was computed for. */
  portraitData(): { state: State; nr: number; na: number; data: PortraitData } | null {
    const run = this.portraitRun;
    const data = this.portrait.current();
    if (!run?.done || !data || this.portraitBox.hidden) return null;
    return { state: run.state, nr: data.nr, na: data.na, data };
  }

  /** The Fig. 7 map shown, once complete, with the state it was computed for. */
  accuracyData(): {
    state: State;
    n: number;
    half: number;
    periods: number;
    codes: Uint8Array;
    values: Float64Array;
    xs: Float64Array;
    ys: Float64Array;
  } | null {
    const d = this.accuracy.data();
    if (!d || !this.accuracyState || this.accuracyBox.hidden || this.accuracyBox.querySelector('[data-state="busy"]')) return null;
    return { state: this.accuracyState, periods: PERIODS, ...d };
  }

  private updateAccuracy(s: State): void {
    this.accuracyBox.hidden = !s.acc;
    if (!s.acc) {
      this.deferral.run('accuracy-map', () => this.accuracyMap.stop());
      this.accuracy.stop();
      return;
    }
    this.accuracy.setBox(s.accx);
    this.accuracyState = s;
    this.deferral.run('accuracy-map', () =>
      this.accuracyMap.update(mapInputs(s), s.accn, {
        kind: 'accuracy',
        accuracy: { bounds: [-s.accx, s.accx, -s.accx, s.accx], nx: s.accn, ny: s.accn, periods: PERIODS },
      }),
    );
  }
}
