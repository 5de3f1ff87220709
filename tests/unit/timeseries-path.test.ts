// The time series' thinned lines: at most four points per pixel column, the extremes of every
// column kept (a fast oscillation keeps its envelope), a sample that is not finite breaking the line.
import { describe, expect, it } from 'vitest';
import { type Line, pathOf } from '../../web/src/views/timeseries';

function line(n: number, f: (t: number) => number): Line {
  const t = Float64Array.from({ length: n }, (_, i) => (i * 100) / (n - 1));
  return { name: 'y', colour: '#000', dash: false, width: 1, t, y: t.map(f) };
}

/** The path's points as [x, y] pairs, and the number of pen-ups. */
function points(d: string): { xy: [number, number][]; moves: number } {
  const xy = [...d.matchAll(/[ML](-?[\d.]+),(-?[\d.]+)/g)].map((m) => [Number(m[1]), Number(m[2])] as [number, number]);
  return { xy, moves: (d.match(/M/g) ?? []).length };
}

const X = (t: number) => t * 5; // 100 time units over 500 px
const Y = (v: number) => -v * 100;

describe('pathOf', () => {
  it('draws every sample when there are few', () => {
    const l = line(300, Math.sin);
    const { xy, moves } = points(pathOf(l, 0, 299, X, Y, 500));
    expect(xy).toHaveLength(300);
    expect(moves).toBe(1);
  });

  it('keeps at most four points per column, with each column’s lowest and highest', () => {
    // 200,000 samples of an oscillation far faster than a pixel: a stride would alias it
    const l = line(200_000, (t) => Math.sin(37 * t) + 0.001 * t);
    const { xy } = points(pathOf(l, 0, 199_999, X, Y, 500));
    expect(xy.length).toBeLessThanOrEqual(4 * 501);
    // the envelope: in every column the line reaches the data's lowest and highest of that column
    // (its points are written to 0.1 px, so a column's last one may print as the next's x)
    for (let c = 10; c < 490; c += 37) {
      const inColumn = xy.filter(([x]) => x >= c && x <= c + 1);
      const ys = inColumn.map(([, y]) => y);
      let lo = Infinity;
      let hi = -Infinity;
      for (let i = 0; i < l.t.length; i++) {
        if (Math.floor(X(l.t[i])) !== c) continue;
        lo = Math.min(lo, Y(l.y[i]));
        hi = Math.max(hi, Y(l.y[i]));
      }
      expect(Math.min(...ys)).toBeLessThanOrEqual(lo + 0.06);
      expect(Math.max(...ys)).toBeGreaterThanOrEqual(hi - 0.06);
    }
    // time order: x never goes back
    for (let i = 1; i < xy.length; i++) expect(xy[i][0]).toBeGreaterThanOrEqual(xy[i - 1][0]);
  });

  it('breaks the line at a sample that is not finite, thinned or not', () => {
    for (const n of [300, 100_000]) {
      const l = line(n, (t) => (t > 40 && t < 41 ? Number.NaN : Math.cos(t)));
      const { xy, moves } = points(pathOf(l, 0, n - 1, X, Y, 500));
      expect(moves).toBe(2);
      for (const [x, y] of xy) expect(Number.isFinite(x) && Number.isFinite(y)).toBe(true);
      expect(xy.some(([x]) => x > 200 && x < 205)).toBe(false);
    }
  });
});
