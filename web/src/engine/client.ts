// The page's side of the engine worker: requests with ids, stale answers dropped.

import type {
  AnalysisResult,
  EnsembleSettings,
  EnsembleStats,
  PortraitData,
  Request,
  Response,
  StabilityRow,
  SweepPoint,
  Transition,
  TrajectorySettings,
} from '../shared/protocol';
import { coreInitial, coreParams, type State } from '../state/schema';

export interface TrajectoryHandlers {
  onRows(rows: Float64Array, time: number): void;
  onDone(failure: string | null, escaped: number | null): void;
  onError(message: string): void;
}

/** Samples per unit of time: 20 (a rotation period of 2π gets 125). */
const SAMPLES_PER_TIME = 20;
const MAX_SAMPLES = 400_001;

export function trajectorySettings(s: State): TrajectorySettings {
  const samples = Math.min(MAX_SAMPLES, Math.max(2, Math.ceil(s.T * SAMPLES_PER_TIME) + 1));
  return {
    model: s.model,
    method: { kind: 'dopri5', rtol: 1e-9, atol: 1e-11, dt_max: 0.05 },
    t_end: s.T,
    samples,
    r_stop: escapeRadius(s),
  };
}

/** Samples of an ensemble's statistics over [0, T], both ends included. */
const ENSEMBLE_SAMPLES = 201;
/** The ensembles' stochastic Heun step. */
export const ENSEMBLE_DT = 0.01;
/** Swimmers of an ensemble whose positions the frames animate (the first ones). */
export const CLOUD_SWIMMERS = 256;

/** How the page runs an ensemble: the state's model, T and cut-off, N and the cloud (ensemble.rs). */
export function ensembleSettings(s: State): EnsembleSettings {
  return {
    model: s.model,
    n: s.ensN,
    t_end: s.T,
    samples: ENSEMBLE_SAMPLES,
    dt: ENSEMBLE_DT,
    cutoff: s.cut,
    spread_r: s.ensdr,
    spread_phi: s.ensdp,
    bins: 40,
    cloud: Math.min(s.ensN, CLOUD_SWIMMERS),
  };
}

/** Past this radius a swimmer has escaped: the run stops (escape is exponential). */
export function escapeRadius(s: State): number {
  return Math.max(100, 20 * s.R0);
}

export class EngineClient {
  private worker: Worker;
  private nextId = 1;
  private trajectoryId = 0;
  private analysisId = 0;
  private handlers: TrajectoryHandlers | null = null;
  private onAnalysis: ((r: AnalysisResult) => void) | null = null;
  private onAnalysisError: ((m: string) => void) | null = null;
  engine = '';

  /** `worker`: the engine worker (app/workers.ts makes it; the one-file build inlines it). */
  constructor(worker: Worker, onFatal: (message: string) => void) {
    this.worker = worker;
    this.worker.onmessage = (e: MessageEvent<Response>) => this.receive(e.data);
    this.worker.onerror = (e) => onFatal(`the engine worker failed: ${e.message || 'unknown error'}`);
  }

  private send(req: Request): void {
    this.worker.postMessage(req);
  }

  /** The main thread's beat (app/pulse.ts). */
  pulse(on: boolean): void {
    this.send({ type: 'pulse', on });
  }

  /** Start a trajectory; any running one is cancelled and its late messages are ignored. */
  trajectory(state: State, handlers: TrajectoryHandlers): void {
    if (this.trajectoryId) this.send({ type: 'cancel', id: this.trajectoryId });
    const id = this.nextId++;
    this.trajectoryId = id;
    this.handlers = handlers;
    this.send({ type: 'trajectory', id, params: coreParams(state), initial: coreInitial(state), settings: trajectorySettings(state) });
  }

  private comparisonId = 0;
  private comparisonHandlers: TrajectoryHandlers | null = null;

  /** The comparison's trajectory (B), beside the first one; a newer one replaces it. */
  comparison(state: State, handlers: TrajectoryHandlers): void {
    this.cancelComparison();
    const id = this.nextId++;
    this.comparisonId = id;
    this.comparisonHandlers = handlers;
    this.send({ type: 'trajectory', id, params: coreParams(state), initial: coreInitial(state), settings: trajectorySettings(state), slot: 'cmp' });
  }

  cancelComparison(): void {
    if (this.comparisonId) this.send({ type: 'cancel', id: this.comparisonId });
    this.comparisonId = 0;
  }

  analysis(state: State, onResult: (r: AnalysisResult) => void, onError: (m: string) => void): void {
    const id = this.nextId++;
    this.analysisId = id;
    this.onAnalysis = onResult;
    this.onAnalysisError = onError;
    this.send({ type: 'analysis', id, params: coreParams(state), initial: coreInitial(state) });
  }

  private portraitId = 0;
  private onPortrait: ((p: PortraitData) => void) | null = null;
  private stabilityId = 0;
  private onStability: ((rows: StabilityRow[], done: boolean, transitions: Transition[] | null) => void) | null = null;
  private onOtherError = new Map<number, (m: string) => void>();

  /** The Fig. 2 portrait around the state's initial condition on an nr × na grid. */
  portrait(state: State, nr: number, na: number, onResult: (p: PortraitData) => void, onError: (m: string) => void): void {
    const id = this.nextId++;
    this.portraitId = id;
    this.onPortrait = onResult;
    this.onOtherError.set(id, onError);
    this.send({ type: 'portrait', id, params: coreParams(state), initial: coreInitial(state), nr, na });
  }

  /** Start a Fig. 6 sweep over `masses`; any running one is dropped. */
  stability(
    state: State,
    masses: number[],
    onRows: (rows: StabilityRow[], done: boolean, transitions: Transition[] | null) => void,
    onError: (m: string) => void,
  ): void {
    if (this.stabilityId) this.send({ type: 'cancel', id: this.stabilityId });
    const id = this.nextId++;
    this.stabilityId = id;
    this.onStability = onRows;
    this.onOtherError.set(id, onError);
    this.send({ type: 'stability', id, params: coreParams(state), initial: coreInitial(state), masses, t_end: state.T, model: state.model });
  }

  private ensembleId = 0;
  private onEnsemble: ((stats: EnsembleStats, done: boolean, cloud?: Float64Array) => void) | null = null;

  /** A noise ensemble for the state; any running one is cancelled. Its statistics stream in. */
  ensemble(state: State, onStats: (stats: EnsembleStats, done: boolean, cloud?: Float64Array) => void, onError: (m: string) => void): void {
    if (this.ensembleId) this.send({ type: 'cancel', id: this.ensembleId });
    const id = this.nextId++;
    this.ensembleId = id;
    this.onEnsemble = onStats;
    this.onOtherError.set(id, onError);
    this.send({ type: 'ensemble', id, params: coreParams(state), initial: coreInitial(state), settings: ensembleSettings(state) });
  }

  private sweepId = 0;
  private onSweep: ((points: SweepPoint[], done: boolean) => void) | null = null;

  /** The confined fraction at T against D_r (one ensemble of `n` swimmers per value); a newer sweep replaces it. */
  ensembleSweep(state: State, n: number, noiseR: number[], onPoints: (points: SweepPoint[], done: boolean) => void, onError: (m: string) => void): void {
    if (this.sweepId) this.send({ type: 'cancel', id: this.sweepId });
    const id = this.nextId++;
    this.sweepId = id;
    this.onSweep = onPoints;
    this.onOtherError.set(id, onError);
    this.send({
      type: 'ensembleSweep',
      id,
      params: coreParams(state),
      initial: coreInitial(state),
      settings: { ...ensembleSettings(state), n, samples: 2, cloud: 0 },
      noiseR,
    });
  }

  cancelSweep(): void {
    if (this.sweepId) this.send({ type: 'cancel', id: this.sweepId });
    this.sweepId = 0;
  }

  /** Stop the running ensemble (its view was switched off). */
  cancelEnsemble(): void {
    if (this.ensembleId) this.send({ type: 'cancel', id: this.ensembleId });
    this.ensembleId = 0;
  }

  private transitionsId = 0;
  private onTransitions: ((t: Transition[]) => void) | null = null;

  /** The masses m* in [lo, hi] where a circle changes stability (eq. 24); a newer request
   *  supersedes an older one. */
  transitions(state: State, lo: number, hi: number, onResult: (t: Transition[]) => void, onError: (m: string) => void): void {
    const id = this.nextId++;
    this.transitionsId = id;
    this.onTransitions = onResult;
    this.onOtherError.set(id, onError);
    this.send({ type: 'transitions', id, params: coreParams(state), lo, hi });
  }

  private receive(msg: Response): void {
    switch (msg.type) {
      case 'ready':
        this.engine = msg.engine;
        break;
      case 'samples': {
        const h = msg.id === this.trajectoryId ? this.handlers : msg.id === this.comparisonId ? this.comparisonHandlers : null;
        if (!h) return;
        h.onRows(msg.rows, msg.time);
        if (msg.done) h.onDone(msg.failure, msg.escaped);
        break;
      }
      case 'analysis':
        if (msg.id === this.analysisId) this.onAnalysis?.(msg.result);
        break;
      case 'portrait':
        if (msg.id === this.portraitId) this.onPortrait?.(msg.portrait);
        break;
      case 'stability':
        if (msg.id === this.stabilityId) this.onStability?.(msg.rows, msg.done, msg.transitions);
        break;
      case 'ensemble':
        if (msg.id === this.ensembleId) this.onEnsemble?.(msg.stats, msg.done, msg.cloud);
        break;
      case 'ensembleSweep':
        if (msg.id === this.sweepId) this.onSweep?.(msg.points, msg.done);
        break;
      case 'transitions':
        if (msg.id === this.transitionsId) this.onTransitions?.(msg.transitions);
        this.onOtherError.delete(msg.id);
        break;
      case 'error':
        if (msg.id === this.trajectoryId) this.handlers?.onError(msg.message);
        else if (msg.id === this.comparisonId) this.comparisonHandlers?.onError(msg.message);
        else if (msg.id === this.analysisId) this.onAnalysisError?.(msg.message);
        else if (
          (msg.id === this.portraitId ||
            msg.id === this.stabilityId ||
            msg.id === this.transitionsId ||
            msg.id === this.ensembleId ||
            msg.id === this.sweepId) &&
          this.onOtherError.has(msg.id)
        ) {
          this.onOtherError.get(msg.id)?.(msg.message);
        }
        break;
    }
  }
}
