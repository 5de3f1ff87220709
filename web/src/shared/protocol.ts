// One typed message map shared by the page and both workers (the engine worker answers the
// trajectory, analysis, portrait and stability requests; a tile worker the tile ones). Every
// request carries an id and every answer the id of its request; a failure carries a code.
// Neither side imports the other's internals: only these types cross the boundary.

import type {
  Analysis,
  Eigen,
  EnsembleSettings,
  EnsembleStats,
  Initial,
  ModelKind,
  Params,
  Stability,
  TrajectorySettings as CoreTrajectorySettings,
  Transition,
} from './core-types.generated';
import type { Kernel } from './kernel';
import type { TileJob, TileResult } from './tiles';

/**
 * Why a request failed: `invalid-input` (the core refused a value, the message names the field
 * and the allowed range: retrying cannot help), `trap` (the WASM instance trapped: the worker
 * must be replaced) or `internal` (anything else).
 */
export type FailureCode = 'invalid-input' | 'trap' | 'internal';

export type { Eigen, EnsembleSettings, EnsembleStats, Transition };
/** The physics core's parameters and initial condition (wasm-core/src/params.rs). */
export type CoreParams = Params;
export type CoreInitial = Initial;
export type Model = ModelKind;
/** A circle and its linear stability (limit_cycles.rs). */
export type CircleStability = Stability;
/** The theory panel's answer (lib.rs `Analysis`). */
export type AnalysisResult = Analysis;
/** A trajectory's settings; `max_steps` is left to the core's default. */
export type TrajectorySettings = Omit<CoreTrajectorySettings, 'max_steps'>;

/** Columns of a sample row, in order. */
export const SERIES = ['t', 'x', 'y', 'x_rot', 'y_rot', 'phi', 'theta', 'phi_dot', 'theta_dot', 'r', 'r_dot', 'torque', 'v2'] as const;
export type SeriesName = (typeof SERIES)[number];
export const ROW = SERIES.length;

export interface Requests {
  /** compute a trajectory; supersedes any earlier one */
  /** `slot`: 'cmp' for the comparison's trajectory, which runs beside the first one (a new
   *  request replaces only the one of its slot) */
  trajectory: { id: number; params: CoreParams; initial: CoreInitial; settings: TrajectorySettings; slot?: 'main' | 'cmp' };
  /** the theory panel */
  analysis: { id: number; params: CoreParams; initial: CoreInitial };
  /** the overdamped phase portrait (Fig. 2): [I, Ṙ, α̇] on an nr × na grid of R ∈ (0, rMax), α ∈ (−π, π) */
  portrait: { id: number; params: CoreParams; initial: CoreInitial; nr: number; na: number };
  /** Fig. 6: circles and λ* at each mass, and R(T)/b from simulation */
  stability: { id: number; params: CoreParams; initial: CoreInitial; masses: number[]; t_end: number; model: Model };
  /** the masses m* in [lo, hi] where Re λ* of a circle crosses zero (eq. 24), for a scene's card */
  transitions: { id: number; params: CoreParams; lo: number; hi: number };
  /** a noise ensemble (ensemble.rs), its statistics streamed as swimmers finish; supersedes any earlier one */
  ensemble: { id: number; params: CoreParams; initial: CoreInitial; settings: EnsembleSettings };
  /** the confined fraction at T against D_r: one ensemble per value, streamed */
  ensembleSweep: { id: number; params: CoreParams; initial: CoreInitial; settings: EnsembleSettings; noiseR: number[] };
  /** stop request `id` */
  cancel: { id: number };
  /** a tile worker: compute one tile */
  tile: { id: number; job: TileJob };
  /** a tile worker: drop the queued and running tiles of `owner` older than `gen` */
  cancelTiles: { owner: string; gen: number };
  /** a tile worker: pause between two chunks until `releaseTiles`, for at most `ms` (the main
   *  thread is handling an input and drawing its frame: app/input-priority.ts) */
  holdTiles: { ms: number };
  /** a tile worker: go on */
  releaseTiles: { reason?: never };
  /** the tile workers and the engine: the main thread's beat (`on`), or the end of its pulse
   *  (app/pulse.ts, worker/pulse.ts) */
  pulse: { on: boolean };
  /** the fit worker: fit the model to a track (wasm-core/src/fit, docs/fit.md) */
  fit: { id: number; csv: string; file: string; request: FitRequest };
}

export interface Responses {
  ready: { engine: string; kernel: Kernel };
  /** new samples, rows of ROW numbers (the buffer is transferred) */
  samples: { id: number; rows: Float64Array; time: number; done: boolean; failure: string | null; escaped: number | null };
  analysis: { id: number; result: AnalysisResult };
  portrait: { id: number; portrait: PortraitData };
  /** rows computed so far (streamed); `transitions` comes with the last */
  stability: { id: number; rows: StabilityRow[]; done: boolean; transitions: Transition[] | null };
  transitions: { id: number; transitions: Transition[] };
  /** the statistics of the swimmers done so far */
  /** `cloud`: once, as soon as the cloud's swimmers are done: their x, y at every sample
   *  (swimmer-major, EnsembleRun::cloud) */
  ensemble: { id: number; stats: EnsembleStats; done: boolean; cloud?: Float64Array };
  /** the sweep's points so far */
  ensembleSweep: { id: number; points: SweepPoint[]; done: boolean };
  /** a tile is done, or was dropped by a `cancelTiles` */
  tile: { id: number } & TileResult;
  tileCancelled: { id: number; owner: string; gen: number; key: string };
  /** the fit worker: the stage that begins */
  fitProgress: { id: number; stage: string };
  /** the fit worker: the report (fit::report, docs/fit.md "The output") */
  fit: { id: number; report: FitReport };
  error: { id: number; code: FailureCode; message: string };
}

/** A fit's request (fit::report::Request): the parameters' JSON names in `free`. */
export interface FitRequest {
  models: Model[];
  free: string[];
  params: CoreParams;
  windows: number | null;
  starts: number;
  /** also estimate D_t and D_r of the inertial fit (the Kalman filter, kalman.rs) */
  process_noise: boolean;
}

/** Per sample t, x, y and φ (null without φ). */
export interface FitSeries {
  t: number[];
  x: number[];
  y: number[];
  phi: (number | null)[];
}

/** One model's fit (fit::report::model_json). */
export interface ModelFitReport {
  model: Model;
  estimates: Record<string, number>;
  standard_errors: Record<string, number>;
  correlation: Record<string, Record<string, number>>;
  sigma: number;
  sigma_phi: number | null;
  log_likelihood: number;
  aic: number;
  bic: number;
  converged: boolean;
  termination: string;
  iterations: number;
  windows: number;
  continuity: number;
  /** the noise the track's third differences show, no model needed: an upper bound of σ */
  noise_from_differences: { positions: number; phi: number | null };
  /** σ (and σ_φ) within twice that bound: the model follows the track */
  follows_track: boolean;
  /** a positive parameter stopped at the end of its range, or null */
  at_range_edge: string | null;
  initial_state: Record<string, number>;
  params: CoreParams;
  residuals: FitSeries;
  fitted: FitSeries;
  outcome: {
    class: 'confined' | 'escaping';
    t_escape: number | null;
    r_final: number;
    circle: (CircleStability & { stable: boolean | null }) | null;
  } | null;
  page_link: string;
  page_link_initial_velocity: { convention: string; difference: number } | null;
  /** with `process_noise`: D_t, D_r, σ and the free parameters fitted with them */
  process_noise?: {
    noise_t: number;
    noise_r: number;
    sigma: number;
    standard_errors: { noise_t: number; noise_r: number; sigma: number };
    estimates: Record<string, number>;
    estimate_errors: Record<string, number>;
    converged: boolean;
  } | null;
}

/** The report of a fit (docs/fit.md, "The output"). */
export interface FitReport {
  fits: ModelFitReport[];
  preferred: { bic: Model; aic: Model };
  data: { file: string; samples: number; phi: boolean; ignored_columns: string[] };
  failure: string | null;
}

/** One ensemble of a D_r sweep: the fraction confined at T out of n counted swimmers. */
export interface SweepPoint {
  noiseR: number;
  confined: number;
  n: number;
}

/** The overdamped phase portrait (Fig. 2) as the core computes it (overdamped.rs `Portrait`). */
export interface PortraitData {
  /** [I, Ṙ, α̇] per cell, row-major, row 0 = smallest R */
  grid: Float64Array;
  nr: number;
  na: number;
  rMax: number;
  /** R of each row's centre, α of each column's centre */
  rCentres: Float64Array;
  alphaCentres: Float64Array;
  rStar: number | null;
  /** I at the fixed point, the largest |I| of the closed orbits (null when M ≠ 0) */
  fixedPointInvariant: number | null;
  /** I at the initial condition: its orbit is drawn bold (null when M ≠ 0) */
  level: number | null;
}

export interface StabilityRow {
  m: number;
  /** every circle at this mass; empty when there is none (and `error` is null) */
  circles: CircleStability[];
  /** why the limit-cycle analysis failed at this mass: the point is a failure, not "no circle" */
  error: string | null;
  /** R(T) of the simulation from the current initial condition (null: it failed, see rTFailure) */
  rT: number | null;
  rTFailure: string | null;
  escaped: boolean;
}

export type Request = { [K in keyof Requests]: { type: K } & Requests[K] }[keyof Requests];
export type Response = { [K in keyof Responses]: { type: K } & Responses[K] }[keyof Responses];
