import { describe, expect, it } from 'vitest';
import { ROW } from '../../web/src/shared/protocol';
import { TrajectoryBuffer } from '../../web/src/trajectory/buffer';

function rows(from: number, count: number): Float64Array {
  const out = new Float64Array(count * ROW);
  for (let k = 0; k < count; k++) for (let c = 0; c < ROW; c++) out[k * ROW + c] = c === 0 ? from + k : (from + k) * 10 + c;
  return out;
}

describe('TrajectoryBuffer', () => {
  it('keeps every sample while there is room', () => {
    const b = new TrajectoryBuffer(8);
    b.append(rows(0, 5));
    expect(Array.from(b.column('t'))).toEqual([0, 1, 2, 3, 4]);
    expect(b.column('x')[2]).toBe(21);
  });

  it('halves itself when full and keeps evenly spaced samples, whatever the chunking', () => {
    for (const chunk of [1, 3, 7, 1000]) {
      const b = new TrajectoryBuffer(8);
      for (let t = 0; t < 100; t += chunk) b.append(rows(t, Math.min(chunk, 100 - t)));
      const t = Array.from(b.column('t'));
      expect(b.length).toBeLessThanOrEqual(8);
      expect(t[0]).toBe(0);
      const d = t[1] - t[0];
      expect(d).toBe(b.decimation);
      for (let i = 1; i < t.length; i++) expect(t[i] - t[i - 1]).toBe(d);
      // the newest kept sample is at most one spacing behind the newest computed one
      expect(99 - t[t.length - 1]).toBeLessThan(d);
    }
  });

  it('starts a new generation when kept samples move or go (a clear, a halving), not on an append with room', () => {
    const b = new TrajectoryBuffer(8);
    const g0 = b.generation;
    b.append(rows(0, 8));
    expect(b.generation).toBe(g0);
    b.append(rows(8, 1));
    expect(b.generation).toBe(g0 + 1);
    b.clear();
    expect(b.generation).toBe(g0 + 2);
    b.append(rows(0, 3));
    expect(b.generation).toBe(g0 + 2);
  });

  it('finds the sample at a time', () => {
    const b = new TrajectoryBuffer(16);
    b.append(rows(0, 10));
    expect(b.indexAt(-1)).toBe(-1);
    expect(b.indexAt(0)).toBe(0);
    expect(b.indexAt(4.5)).toBe(4);
    expect(b.indexAt(100)).toBe(9);
  });
});
