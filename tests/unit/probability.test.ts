// The noisy probability map's passes and sums (issue #15): every realisation of every cell of
// the full resolution is asked for exactly once, a pass fits a byte per cell, the counts add up
// whatever the order the tiles arrive in, and the summary finds the undecided cells on the walls.
import { describe, expect, it } from 'vitest';
import { FIRST_REALIZATIONS, type Level, probabilityLevels } from '../../web/src/phase/controller';
import { ProbabilityAccumulator, majority, summarise } from '../../web/src/phase/probability';
import type { CachedTile } from '../../web/src/phase/cache';
import { CONFINED, ESCAPED, FAILED, type MapInputs, type Rect } from '../../web/src/shared/tiles';

describe('probabilityLevels', () => {
  it('draws 8 realisations at 32², 64² and the full side first, then doubles to K at the full side', () => {
    const ls = probabilityLevels(128, 32);
    expect(ls.map((l) => [l.res, l.index, l.realizations!.from, l.realizations!.to])).toEqual([
      [32, 0, 0, 8],
      [64, 1, 0, 8],
      [128, 2, 0, 8],
      [128, 2, 8, 16],
      [128, 2, 16, 32],
    ]);
    expect(probabilityLevels(32, 8).map((l) => l.res)).toEqual([32]);
    // a 32² map: its passes in the same 8² tiles
    expect(probabilityLevels(32, 16).map((l) => l.tiles.length)).toEqual([16, 16]);
    expect(probabilityLevels(48, 4).map((l) => [l.res, l.realizations!.to])).toEqual([
      [32, 4],
      [48, 4],
    ]);
  });

  it('covers 0 … K once at the full side, at most 128 realisations a pass, for any K', () => {
    for (const k of [1, 7, 8, 9, 100, 255, 256, 300, 1024]) {
      const full = probabilityLevels(64, k).filter((l) => l.res === 64);
      let next = 0;
      for (const l of full) {
        expect(l.realizations!.from).toBe(next);
        expect(l.realizations!.to - l.realizations!.from).toBeLessThanOrEqual(128);
        next = l.realizations!.to;
      }
      expect(next).toBe(k);
      expect(full[0].realizations!.to).toBe(Math.min(FIRST_REALIZATIONS, k));
      // every cell of the full side is in exactly one tile of each pass, the same tiles each pass
      for (const l of full) expect(l.tiles.reduce((n, t) => n + t.cols * t.rows, 0)).toBe(64 * 64);
      for (const l of full) expect(l.tiles).toEqual(full[0].tiles);
    }
  });
});

/** A view that keeps what it is handed. */
function recorder() {
  const got = new Map<string, { codes: Uint8Array; values: Float64Array }>();
  return {
    got,
    begin() {},
    tile(level: Level, rect: Rect, tile: CachedTile) {
      got.set(`${level.index}:${rect.col0},${rect.row0}`, { codes: tile.codes, values: tile.values });
    },
    progress() {},
    complete() {},
    error() {},
  };
}

/** A probability tile: `counted` and `confined` per cell (TileResult's layout). */
function tile(counted: number[], confined: number[]): CachedTile {
  return { codes: Uint8Array.from(counted), values: Float64Array.from(confined), phis: new Float64Array(0), radii: new Float64Array(0) };
}

describe('ProbabilityAccumulator', () => {
  const inputs = {} as MapInputs;

  it('adds the passes of a cell in any order and hands on the majority and the fraction', () => {
    const levels = probabilityLevels(2, 24).map((l) => ({ ...l, tiles: [{ col0: 0, row0: 0, cols: 2, rows: 1 }] }));
    const passes = [tile([8, 8], [8, 1]), tile([8, 7], [3, 7]), tile([8, 8], [0, 8])];
    for (const order of [
      [0, 1, 2],
      [2, 0, 1],
    ]) {
      const view = recorder();
      const acc = new ProbabilityAccumulator(view);
      const seen: number[] = [];
      acc.onRealizations = (k) => seen.push(k);
      acc.begin(levels, inputs, 1);
      for (const i of order) acc.tile(levels[i], levels[i].tiles[0], passes[i], false);
      const last = view.got.get('0:0,0')!;
      // cell 0: 11 of 24 confined; cell 1: 16 of 23 (one realisation failed)
      expect(Array.from(last.values)).toEqual([11 / 24, 16 / 23]);
      expect(Array.from(last.codes)).toEqual([ESCAPED, CONFINED]);
      expect(acc.finestCounts()!.counted[1]).toBe(23);
      // K: the realisations every tile of the full side has, whichever passes they came from
      expect(seen).toEqual([8, 16, 24]);
      expect(acc.realizations).toBe(24);
    }
  });

  it('calls a tie confined and a cell with no counted realisation failed', () => {
    expect(majority(4, 8)).toBe(CONFINED);
    expect(majority(3, 8)).toBe(ESCAPED);
    expect(majority(0, 0)).toBe(FAILED);
  });
});

describe('summarise', () => {
  it('counts the undecided cells, those on a noise-free wall, and the flipped ones', () => {
    // 4 × 4: the noise-free map confined in the left half, escaped in the right
    const res = 4;
    const codes = Uint8Array.from({ length: 16 }, (_, i) => (i % 4 < 2 ? CONFINED : ESCAPED));
    const counted = new Uint16Array(16).fill(16);
    const confined = Uint16Array.from({ length: 16 }, (_, i) => (i % 4 < 2 ? 16 : 0));
    confined[1] = 9; // on the wall, undecided, still confined by majority
    confined[2] = 12; // on the wall, flipped to confined
    confined[12] = 15; // far from the wall (column 0), undecided
    const s = summarise({ res, confined, counted }, codes);
    expect(s).toEqual({ cells: 16, undecided: 3, onWalls: 2, flipped: 1 });
  });
});
