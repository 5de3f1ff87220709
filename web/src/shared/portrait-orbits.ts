// The closed orbits of the overdamped portrait (Fig. 2): level curves of the invariant I of
// eq. (12) on the core's grid. The engine worker traces them (a main-thread task of 40–100 ms
// on a busy machine), the page only projects them to pixels.

import { max } from 'd3';
import { type ContourLines, contourLines } from './contour-lines';

/** Fractions of the largest |I| (the core's I at the fixed point, R* e^(−1/2)) at which the closed orbits are drawn. */
export const LEVELS = [0.15, 0.3, 0.45, 0.6, 0.75, 0.88, 0.96];

/** The orbits on one grid, in grid coordinates (x: the column, α; y: the row, R). */
export interface PortraitOrbits {
  /** the values of I drawn: LEVELS × the largest |I|, both signs */
  levels: number[];
  /** one contour per level */
  all: ContourLines[];
  /** the initial condition's own orbit (none when its I is unknown) */
  ic: ContourLines[];
}

/** Trace the orbits of `grid` ([I, Ṙ, α̇] per cell, row-major, nr rows of na cells). */
export function traceOrbits(grid: Float64Array, nr: number, na: number, fixedPointInvariant: number | null, level: number | null): PortraitOrbits {
  const inv = new Array<number>(nr * na);
  for (let i = 0; i < nr * na; i++) inv[i] = grid[3 * i];
  const iMax = fixedPointInvariant ?? max(inv, Math.abs) ?? 1;
  const levels = [...LEVELS.map((f) => f * iMax), ...LEVELS.map((f) => -f * iMax)];
  return {
    levels,
    all: levels.map((v) => contourLines(inv, na, nr, v)),
    ic: level !== null && Number.isFinite(level) ? [contourLines(inv, na, nr, level)] : [],
  };
}
