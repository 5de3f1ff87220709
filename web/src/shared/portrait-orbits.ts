// The closed orbits of the overdamped portrait (Fig. 2): level curves of the invariant I of
// eq. (12) on the core's grid. The page traces them one level per task (all fifteen in one
// took a task of 40–100 ms on a busy machine).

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

/** The values of I drawn for `grid` ([I, Ṙ, α̇] per cell): LEVELS × the largest |I|, both signs. */
export function orbitLevels(grid: Float64Array, fixedPointInvariant: number | null): number[] {
  let largest = 0;
  for (let i = 0; i < grid.length; i += 3) {
    const a = Math.abs(grid[i]);
    if (a > largest) largest = a;
  }
  const iMax = fixedPointInvariant ?? (largest > 0 ? largest : 1);
  return [...LEVELS.map((f) => f * iMax), ...LEVELS.map((f) => -f * iMax)];
}

/** The orbits of `grid` ([I, Ṙ, α̇] per cell, row-major, nr rows of na cells), one level per
 *  step: each `next()` traces one (2–7 ms), and the last returns them all. */
export function* orbitSteps(
  grid: Float64Array,
  nr: number,
  na: number,
  fixedPointInvariant: number | null,
  level: number | null,
): Generator<void, PortraitOrbits> {
  const inv = new Array<number>(nr * na);
  for (let i = 0; i < nr * na; i++) inv[i] = grid[3 * i];
  const levels = orbitLevels(grid, fixedPointInvariant);
  const all: ContourLines[] = [];
  for (const v of levels) {
    yield;
    all.push(contourLines(inv, na, nr, v));
  }
  const ic: ContourLines[] = [];
  if (level !== null && Number.isFinite(level)) {
    yield;
    ic.push(contourLines(inv, na, nr, level));
  }
  return { levels, all, ic };
}

/** Every step of `steps` now. */
export function finish(steps: Generator<void, PortraitOrbits>): PortraitOrbits {
  for (;;) {
    const r = steps.next();
    if (r.done) return r.value;
  }
}

/** The orbits of `grid` at once. */
export function traceOrbits(grid: Float64Array, nr: number, na: number, fixedPointInvariant: number | null, level: number | null): PortraitOrbits {
  return finish(orbitSteps(grid, nr, na, fixedPointInvariant, level));
}
