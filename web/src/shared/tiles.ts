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

export interface TileJob {
  /** who asked (one map on the page) and for which generation of its inputs */
  owner: string;
  gen: number;
  /** cache key of this tile: every input, the rectangle and the engine version */
  key: string;
  inputs: MapInputs;
  rect: Rect;
  /** how many times this tile was already handed to a worker that failed on it */
  attempt?: number;
  /** a Fig. 7 tile instead of a classification tile: |Δ_R − 1| per cell of the (δR0/R*, δα0/π) box */
  accuracy?: { bounds: [number, number, number, number]; nx: number; ny: number; periods: number };
  /** a probability tile of a noisy map instead (issue #15): realisations `from` to `to` (at most 255) of every cell */
  realizations?: { from: number; to: number };
  /** a block of a parameter plane instead (issue #16): its points are (m, γ_R) or (m, γ) of
   *  `axes`, the other parameters `inputs.params`; a confinement plane classifies each point's
   *  map `grid` of initial conditions with `inputs.settings` (`inputs.grid` is the plane's box) */
  plane?: PlaneSpec;
}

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
