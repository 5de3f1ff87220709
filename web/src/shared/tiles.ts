// The tile workers' message map: the phase-diagram scheduler on the page and the tile workers
// import these types and nothing else of each other.

import type { ClassifySettings, Grid, Params, PlaneAxes, StepChoice, TileRect } from './core-types.generated';
import { CORE_SCHEMA } from './core-schema.generated';

export type { ClassifySettings, StepChoice };
/** The box of initial conditions of a map (classify/mod.rs `Grid`). */
export type GridSpec = Grid;
export type Rect = TileRect;

/** Everything a tile depends on except its rectangle. */
export interface MapInputs {
  params: Params;
  grid: GridSpec;
  settings: ClassifySettings;
}

/** A Fig. 7 map: |Δ_R − 1| per cell of the (δR0/R*, δα0/π) box `bounds`. */
export interface AccuracySpec {
  bounds: [number, number, number, number];
  nx: number;
  ny: number;
  periods: number;
}

/** Realisations `from` to `to` (at most 255) of every cell of a noisy map. */
export interface RealizationRange {
  from: number;
  to: number;
}

/** What a tile computes, one kind each: a map of initial conditions (confined, escaped or
 *  failed per cell), the probability of confinement over realisations of a noisy map, Fig. 7's
 *  accuracy, or a block of a parameter plane. */
export type TileWork =
  | { kind: 'map' }
  | { kind: 'probability'; realizations: RealizationRange }
  | { kind: 'accuracy'; accuracy: AccuracySpec }
  /** its points are (m, γ_R) or (m, γ) of `plane.axes`, the other parameters `inputs.params`; a
   *  confinement plane classifies each point's map `plane.grid` with `inputs.settings` */
  | { kind: 'plane'; plane: PlaneSpec };
export type TileKind = TileWork['kind'];

/** One tile of one map: who asked, for which generation of its inputs, what it computes. */
export type TileJob = TileWork & {
  /** who asked (one map on the page) and for which generation of its inputs */
  owner: string;
  gen: number;
  /** cache key of this tile: every input, the rectangle and the engine version */
  key: string;
  inputs: MapInputs;
  rect: Rect;
  /** how many times this tile was already handed to a worker that failed on it */
  attempt?: number;
  /** its place in the workers' queue when not its owner's (lower first): a map's full level */
  rank?: number;
};

/** A parameter plane: the stability codes (planes.rs bits) or the confined fraction per point. */
export interface PlaneSpec {
  kind: 'stability' | 'fraction';
  axes: PlaneAxes;
  /** a confinement plane: each point's map of initial conditions */
  grid?: Grid;
}

/**
 * A finished tile. `phis`, `radii`: the cell centres of its columns and rows (empty for a Fig. 7
 * tile). For a probability tile (`realizations`), `codes` holds the realisations counted per
 * cell (those that did not fail) and `values` the realisations confined at T. For a plane tile,
 * `phis` and `radii` are the masses and γ_R (γ) of its columns and rows; a stability tile's
 * `codes` are the bit masks, a confinement tile's `values` the fractions (its `codes` the
 * majority: confined from one half).
 */
export interface TileResult {
  owner: string;
  gen: number;
  key: string;
  rect: Rect;
  codes: Uint8Array;
  values: Float64Array;
  phis: Float64Array;
  radii: Float64Array;
  steps: number;
  ms: number;
  /** a map or probability tile: the fixed step its cells take and its stability limit (null for
   *  dopri5, whose step adapts; absent for other tiles) */
  step?: StepChoice | null;
}

/** The fate of a cell: its code, name and map colour, as the core defines them (classify::Outcome). */
export const OUTCOMES = CORE_SCHEMA.outcomes;
const code = (name: string): number => OUTCOMES.find((o) => o.name === name)!.code;
/** Codes of a cell, as the core returns them. */
export const CONFINED = code('confined');
export const ESCAPED = code('escaped');
export const FAILED = code('failed');
/** not computed yet (only on the page) */
export const UNKNOWN = 255;
