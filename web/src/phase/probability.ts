// A noisy map's probability of confinement: adds up the realisations of its passes
// (probabilityLevels) per cell and hands the map view, per tile, the majority fate as the code
// and the fraction confined as the value. The sum does not depend on the order tiles arrive in.

import { CONFINED, ESCAPED, FAILED, UNKNOWN, type MapInputs, type Rect } from '../shared/tiles';
import type { CachedTile } from './cache';
import type { Level, MapSink } from './controller';

/** The counts of one resolution, row-major from the smallest R. */
export interface Counts {
  res: number;
  confined: Uint16Array;
  counted: Uint16Array;
}

/** The code of a cell with `confined` of `counted` realisations: the majority (a tie: confined). */
export function majority(confined: number, counted: number): number {
  if (counted === 0) return FAILED;
  return 2 * confined >= counted ? CONFINED : ESCAPED;
}

export class ProbabilityAccumulator implements MapSink {
  private counts: Counts[] = [];
  /** per tile of the finest level: realisations received */
  private received = new Map<string, number>();
  private finestTiles = 0;
  private finest = 0;
  /** the realisations every cell of the finest level has (0 until its first pass is whole) */
  realizations = 0;
  /** called when `realizations` grows */
  onRealizations: ((k: number) => void) | null = null;
  /** from `begin`: the first pass whole at the coarsest side, at the full side, and the last pass (ms) */
  timings = { firstPassMs: Number.NaN, fullFirstMs: Number.NaN, completeMs: Number.NaN };
  private began = 0;
  private coarsestTiles = 0;
  private coarsestDone = 0;

  constructor(private readonly view: MapSink) {}

  begin(levels: Level[], inputs: MapInputs, gen: number): void {
    this.finest = Math.max(...levels.map((l) => l.index));
    this.counts = [];
    for (const l of levels) {
      this.counts[l.index] ??= { res: l.res, confined: new Uint16Array(l.res * l.res), counted: new Uint16Array(l.res * l.res) };
    }
    this.finestTiles = levels.find((l) => l.index === this.finest)!.tiles.length;
    this.received.clear();
    this.realizations = 0;
    this.began = performance.now();
    this.timings = { firstPassMs: Number.NaN, fullFirstMs: Number.NaN, completeMs: Number.NaN };
    this.coarsestTiles = levels[0].tiles.length;
    this.coarsestDone = 0;
    this.view.begin(levels, inputs, gen);
  }

  tile(level: Level, rect: Rect, tile: CachedTile, fromCache: boolean): void {
    const c = this.counts[level.index];
    const n = rect.cols * rect.rows;
    const codes = new Uint8Array(n).fill(UNKNOWN);
    const values = new Float64Array(n);
    for (let k = 0; k < n; k++) {
      const i = (rect.row0 + Math.floor(k / rect.cols)) * c.res + rect.col0 + (k % rect.cols);
      c.counted[i] += tile.codes[k];
      c.confined[i] += tile.values[k];
      codes[k] = majority(c.confined[i], c.counted[i]);
      values[k] = c.counted[i] > 0 ? c.confined[i] / c.counted[i] : Number.NaN;
    }
    this.view.tile(level, rect, { codes, values, phis: tile.phis, radii: tile.radii }, fromCache);
    if (level.index === 0 && ++this.coarsestDone === this.coarsestTiles) this.timings.firstPassMs = performance.now() - this.began;
    if (level.index === this.finest && level.realizations) {
      const key = `${rect.col0},${rect.row0}`;
      this.received.set(key, (this.received.get(key) ?? 0) + level.realizations.to - level.realizations.from);
      const k = this.received.size === this.finestTiles ? Math.min(...this.received.values()) : 0;
      if (k > this.realizations) {
        if (this.realizations === 0) this.timings.fullFirstMs = performance.now() - this.began;
        this.realizations = k;
        this.onRealizations?.(k);
      }
    }
  }

  progress(done: number, total: number, cellsPerSecond: number): void {
    this.view.progress(done, total, cellsPerSecond);
  }

  complete(): void {
    this.timings.completeMs = performance.now() - this.began;
    this.view.complete();
  }

  error(message: string): void {
    this.view.error(message);
  }

  /** The finest level's counts (for the exports). */
  finestCounts(): Counts | null {
    return this.counts[this.finest] ?? null;
  }
}

/** What a probability map says about the noise-free one (the paper's second claim). */
export interface ProbabilitySummary {
  cells: number;
  /** cells with 0 < P < 1: some realisations confined, some escaped */
  undecided: number;
  /** of those, cells on a noise-free domain wall: their 3 × 3 neighbourhood in the noise-free
   *  map holds both fates */
  onWalls: number;
  /** cells whose majority differs from the noise-free fate */
  flipped: number;
}

/**
 * Count the undecided cells of a probability map and how many of them sit on a domain wall of
 * the noise-free map of the same grid (`codes`, row-major, `res` per side).
 */
export function summarise(counts: Counts, codes: Uint8Array): ProbabilitySummary {
  const { res } = counts;
  const out: ProbabilitySummary = { cells: res * res, undecided: 0, onWalls: 0, flipped: 0 };
  const fate = (row: number, col: number) => codes[row * res + col];
  for (let row = 0; row < res; row++) {
    for (let col = 0; col < res; col++) {
      const i = row * res + col;
      const c = counts.confined[i];
      const n = counts.counted[i];
      if (n > 0 && majority(c, n) !== fate(row, col)) out.flipped++;
      if (n === 0 || c === 0 || c === n) continue;
      out.undecided++;
      let wall = false;
      for (let dr = -1; dr <= 1 && !wall; dr++) {
        for (let dc = -1; dc <= 1 && !wall; dc++) {
          const r = row + dr;
          const k = col + dc;
          if (r >= 0 && k >= 0 && r < res && k < res && fate(r, k) !== fate(row, col)) wall = true;
        }
      }
      if (wall) out.onWalls++;
    }
  }
  return out;
}
