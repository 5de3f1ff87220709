// One typed message map shared by the page and the workers. Neither side imports the other's
// internals: only these types cross the boundary.

import type { Kernel } from './kernel';
import type { CoreInitial, CoreParams, Model } from '../state/schema';

export interface TrajectorySettings {
  model: Model;
  method: { kind: 'dopri5'; rtol: number; atol: number; dt_max: number } | { kind: 'rk4'; dt: number };
  t_end: number;
  samples: number;
  /** stop once R passes this radius: escaped */
  r_stop: number | null;
}

/** Columns of a sample row, in order. */
export const SERIES = ['t', 'x', 'y', 'x_rot', 'y_rot', 'phi', 'theta', 'phi_dot', 'theta_dot', 'r', 'r_dot', 'torque', 'v2'] as const;
export type SeriesName = (typeof SERIES)[number];
export const ROW = SERIES.length;

export interface Requests {
  /** compute a trajectory; supersedes any earlier one */
  trajectory: { id: number; params: CoreParams; initial: CoreInitial; settings: TrajectorySettings };
  /** the theory panel */
  analysis: { id: number; params: CoreParams; initial: CoreInitial };
  /** the overdamped phase portrait (Fig. 2): [I, Ṙ, α̇] on an nr × na grid of R ∈ (0, rMax), α ∈ (−π, π) */
  portrait: { id: number; params: CoreParams; rMax: number; nr: number; na: number };
  /** Fig. 6: circles and λ* at each mass, and R(T)/b from simulation */
  stability: { id: number; params: CoreParams; initial: CoreInitial; masses: number[]; t_end: number; model: Model };
  /** stop request `id` */
  cancel: { id: number };
}

export interface Responses {
  ready: { engine: string; kernel: Kernel };
  /** new samples, rows of ROW numbers (the buffer is transferred) */
  samples: { id: number; rows: Float64Array; time: number; done: boolean; failure: string | null; escaped: number | null };
  analysis: { id: number; result: AnalysisResult };
  portrait: { id: number; grid: Float64Array; nr: number; na: number; rMax: number };
  /** rows computed so far (streamed); `transitions` comes with the last */
  stability: { id: number; rows: StabilityRow[]; done: boolean; transitions: Transition[] | null };
  error: { id: number; message: string };
}

export interface StabilityRow {
  m: number;
  circles: CircleStability[];
  /** R(T) of the simulation from the current initial condition (null: it failed) */
  rT: number | null;
  escaped: boolean;
}

export interface Transition {
  branch: CircleStability['branch'];
  m: number;
  direction: 'stabilizes' | 'destabilizes';
}

export type Request = { [K in keyof Requests]: { type: K } & Requests[K] }[keyof Requests];
export type Response = { [K in keyof Responses]: { type: K } & Responses[K] }[keyof Responses];

export interface Eigen {
  re: number;
  im: number;
}

export interface CircleStability {
  branch: 'A' | 'B-' | 'B+' | 'M';
  R0: number;
  omega0: number;
  delta: number;
  b: number;
  lambda_star: Eigen | null;
  stable: boolean | null;
  eigenvalues: Eigen[];
}

export interface AnalysisResult {
  overdamped: {
    kappa0: number;
    r_star: number | null;
    linear_frequency: number | null;
    alpha_int: number;
    invariant: number | null;
    epicycle_amplitude: number | null;
  };
  circles: CircleStability[];
  engine: string;
}
