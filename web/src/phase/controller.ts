// One phase diagram: turns inputs into tiles (a coarse level first, then full resolution), takes
// finished tiles from the cache at once, submits the rest to the scheduler and hands every tile
// of the current generation to its view.

import { CORE_SCHEMA } from '../shared/core-schema.generated';
import type { AccuracySpec, MapInputs, PlaneSpec, RealizationRange, Rect, TileJob, TileWork } from '../shared/tiles';
import { tileKey, type CachedTile, type TileCache } from './cache';
import type { Scheduler, TileDone } from './scheduler';

/** Side of the coarse level drawn first. */
export const COARSE = 64;

/**
 * The order the tile workers take the page's maps in, lower first. Every map's coarse level
 * comes before any full level, so Fig. 4's main map and its six panels are whole (at 64² and
 * 32²) before one of them refines; then the full levels in the same order, then the parameter planes and
 * Fig. 7's map.
 */
export const QUEUE_ORDER = {
  main: 0,
  probability: 0.5,
  /** panel i of the tomography: 1 + i (six panels: 1 to 6) */
  tomography: (i: number) => 1 + i,
  /** added to a map's priority for its full level */
  full: 10,
  stabilityPlane: 20,
  fractionPlane: 21,
  accuracy: 30,
} as const;

export interface Level {
  res: number;
  /** 0: coarse, 1: full (a probability map: one per resolution, its passes share the finest) */
  index: number;
  tiles: Rect[];
  /** a probability map's pass: the realisations it adds to every cell */
  realizations?: RealizationRange;
}

export function tilesFor(res: number, tile: number): Rect[] {
  const out: Rect[] = [];
  for (let row0 = 0; row0 < res; row0 += tile) {
    for (let col0 = 0; col0 < res; col0 += tile) {
      out.push({ col0, row0, cols: Math.min(tile, res - col0), rows: Math.min(tile, res - row0) });
    }
  }
  return out;
}

/** The side of a full-resolution tile of a map of `res` cells per side, as the core's table has
 *  it (classify::mosaic::TILE_SIDES: the CLI's `--tile` defaults to the same). */
export function tileSide(res: number): number {
  return [...CORE_SCHEMA.map_tiles].reverse().find((t) => res >= t.from)?.tile ?? CORE_SCHEMA.map_tiles[0].tile;
}

/** The levels of a map of `res` cells per side: a coarse `coarse`² first (64², or a
 *  tomography panel's 32²) when res is larger. */
export function levels(res: number, coarse = COARSE): Level[] {
  const tile = tileSide(res);
  const full: Level = { res, index: 1, tiles: tilesFor(res, tile) };
  if (res <= coarse) return [{ ...full, index: 0 }];
  return [{ res: coarse, index: 0, tiles: tilesFor(coarse, 16) }, full];
}

/** Realisations of the first pass of a probability map, at every resolution. */
export const FIRST_REALIZATIONS = 8;
/** Sides of the coarse passes drawn before the full resolution. */
const PROBABILITY_COARSE = [32, 64];

/**
 * The passes of a probability map of `res` cells per side and up to `k` realisations per cell:
 * the first 8 realisations at 32², 64² and then `res`², and then the full resolution again with
 * the realisations doubled each pass (8 to 16, 16 to 32, … to `k`, at most 128 more a pass), so the map is whole in about a
 * second and sharpens after.
 */
export function probabilityLevels(res: number, k: number): Level[] {
  // small tiles: a noisy cell costs its whole run (no shortcut), and the pool stays busy to the end
  const side = (s: number) => (s <= 32 ? 8 : s >= 256 ? 32 : 16);
  const first = Math.min(FIRST_REALIZATIONS, k);
  const sides = [...PROBABILITY_COARSE.filter((s) => s < res), res];
  const out: Level[] = sides.map((s, index) => ({ res: s, index, tiles: tilesFor(s, side(s)), realizations: { from: 0, to: first } }));
  const full = sides.length - 1;
  // every pass at the full side in the tiles of its first (the accumulator counts per tile); a
  // pass adds at most 128 realisations, so a tile's counts fit a byte per cell
  for (let from = first; from < k; ) {
    const to = Math.min(from + Math.min(from, 128), k);
    out.push({ res, index: full, tiles: out[full].tiles, realizations: { from, to } });
    from = to;
  }
  return out;
}

/** A parameter plane of `res` points per side: a stability plane in one level of 16² blocks; a
 *  confinement plane (a whole map per point) 8² first, in blocks of 4² points. */
export function planeLevels(res: number, kind: PlaneSpec['kind']): Level[] {
  if (kind === 'stability') return [{ res, index: 0, tiles: tilesFor(res, 16) }];
  const full: Level = { res, index: 1, tiles: tilesFor(res, 4) };
  return res <= 8 ? [{ ...full, index: 0 }] : [{ res: 8, index: 0, tiles: tilesFor(8, 4) }, full];
}

export type { AccuracySpec };

/** What a whole map computes, one kind each (its tiles' `TileWork`): a map of initial
 *  conditions, a noisy map's probability of confinement over `realizations` realisations, a
 *  Fig. 7 map, or a parameter plane. */
export type MapWork =
  | { kind: 'map' }
  | { kind: 'probability'; realizations: number }
  | { kind: 'accuracy'; accuracy: AccuracySpec }
  | { kind: 'plane'; plane: PlaneSpec };

/** The levels of a map of `res` cells per side. */
function levelsOf(work: MapWork, res: number, coarse: number): Level[] {
  switch (work.kind) {
    case 'map':
      return levels(res, coarse);
    case 'probability':
      return probabilityLevels(res, work.realizations);
    // a Fig. 7 map in one level of 8² tiles
    case 'accuracy':
      return [{ res, index: 0, tiles: tilesFor(res, 8) }];
    case 'plane':
      return planeLevels(res, work.plane.kind);
  }
}

/** What one tile of `level` computes, and the prefix of its cache key (a map's tile: none). */
function tileWork(work: MapWork, level: Level): { work: TileWork; prefix: string } {
  switch (work.kind) {
    case 'map':
      return { work, prefix: '' };
    case 'probability': {
      const r = level.realizations!;
      return { work: { kind: 'probability', realizations: r }, prefix: `real|${r.from}|${r.to}|` };
    }
    case 'accuracy':
      return { work, prefix: `acc|${JSON.stringify(work.accuracy)}|` };
    case 'plane': {
      const plane = { ...work.plane, axes: { ...work.plane.axes, nx: level.res, ny: level.res } };
      return { work: { kind: 'plane', plane }, prefix: `plane|${JSON.stringify(plane)}|` };
    }
  }
}

export interface MapSink {
  /** a new map starts: clear */
  begin(levels: Level[], inputs: MapInputs, gen: number): void;
  tile(level: Level, rect: Rect, tile: CachedTile, fromCache: boolean): void;
  progress(done: number, total: number, cellsPerSecond: number): void;
  complete(): void;
  error(message: string): void;
}

export class MapController {
  private gen = 0;
  private done = 0;
  private total = 0;
  private started = 0;
  private cellsComputed = 0;
  private levelsNow: Level[] = [];
  /** the level and rectangle of every outstanding key */
  private outstanding = new Map<string, { level: Level; rect: Rect }>();
  complete = true;
  private stopped = true;

  constructor(
    readonly name: string,
    private readonly scheduler: Scheduler,
    private readonly cache: TileCache,
    private readonly engine: () => string,
    private readonly sink: MapSink,
    private readonly priority = 0,
    /** the side of a map's coarse level (`levels`) */
    private readonly coarse = COARSE,
  ) {}

  get generation(): number {
    return this.gen;
  }

  /** A new map of `res` cells per side: what `work` says, of `inputs`. */
  update(inputs: MapInputs, res: number, work: MapWork = { kind: 'map' }): void {
    this.stopped = false;
    const gen = ++this.gen;
    this.levelsNow = levelsOf(work, res, this.coarse);
    this.outstanding.clear();
    this.done = 0;
    this.cellsComputed = 0;
    this.total = this.levelsNow.reduce((n, l) => n + l.tiles.length, 0);
    this.started = performance.now();
    this.complete = false;
    this.sink.begin(this.levelsNow, inputs, gen);
    const jobs: TileJob[] = [];
    for (const level of this.levelsNow) {
      const levelInputs: MapInputs = { ...inputs, grid: { ...inputs.grid, nx: level.res, ny: level.res } };
      const { work: tile, prefix } = tileWork(work, level);
      for (const rect of level.tiles) {
        const key = `${prefix}${tileKey(this.engine(), levelInputs, rect)}`;
        const hit = this.cache.get(key);
        if (hit) {
          this.done++;
          this.sink.tile(level, rect, hit, true);
        } else {
          this.outstanding.set(key, { level, rect });
          const full = work.kind === 'map' && level.index > 0;
          jobs.push({ ...tile, owner: this.name, gen, key, inputs: levelInputs, rect, ...(full && { rank: this.priority + QUEUE_ORDER.full }) });
        }
      }
    }
    this.scheduler.submit(
      this.name,
      gen,
      jobs,
      {
        onTile: (r) => this.receive(r),
        onError: (m) => this.sink.error(m),
      },
      this.priority,
    );
    this.report();
  }

  /** Stop computing (the view was hidden). Once stopped, a stop costs nothing: a hidden view is
   *  told to stop on every change of the state. */
  stop(): void {
    if (this.stopped) return;
    this.stopped = true;
    this.gen++;
    this.scheduler.submit(this.name, this.gen, [], { onTile: () => {}, onError: () => {} }, this.priority);
    this.outstanding.clear();
    this.complete = true;
  }

  private receive(r: TileDone): void {
    const where = this.outstanding.get(r.key);
    if (!where || r.gen !== this.gen) return;
    this.outstanding.delete(r.key);
    this.done++;
    this.cellsComputed += r.codes.length;
    this.sink.tile(where.level, where.rect, { codes: r.codes, values: r.values, phis: r.phis, radii: r.radii, step: r.step }, false);
    this.report();
  }

  private report(): void {
    const secs = (performance.now() - this.started) / 1000;
    this.sink.progress(this.done, this.total, secs > 0 ? this.cellsComputed / secs : 0);
    if (this.done === this.total && !this.complete) {
      this.complete = true;
      this.sink.complete();
    }
  }
}
