// Level curves without the grid's edge (web/src/shared/contour-lines.ts).
import { describe, expect, it } from 'vitest';
import { contourLines } from '../../web/src/shared/contour-lines';

/** values of f at the cells' centres (k + 1/2, d3's convention), row-major */
function sample(cols: number, rows: number, f: (x: number, y: number) => number): number[] {
  return Array.from({ length: cols * rows }, (_, k) => f((k % cols) + 0.5, Math.floor(k / cols) + 0.5));
}

describe('contourLines', () => {
  it('gives a linear field’s level as one straight line, without the edges of the region above it', () => {
    // x = 2.25: the region above it meets three of the grid's sides
    const c = contourLines(
      sample(6, 4, (x) => x),
      6,
      4,
      2.25,
    );
    expect(c.coordinates).toHaveLength(1);
    const [line] = c.coordinates;
    for (const [x] of line) expect(x).toBeCloseTo(2.25, 12);
    const ys = line.map(([, y]) => y).sort((a, b) => a - b);
    // from the bottom edge to the top edge, through every row
    expect(ys[0]).toBe(0);
    expect(ys.at(-1)).toBe(4);
    expect(line.length).toBe(6);
  });

  it('keeps a curve inside the grid as one closed line', () => {
    const r = (x: number, y: number) => Math.hypot(x - 8, y - 8);
    const c = contourLines(sample(16, 16, r), 16, 16, 5);
    expect(c.coordinates).toHaveLength(1);
    const [line] = c.coordinates;
    expect(line[0]).toEqual(line.at(-1));
    // on the circle to the accuracy of linear interpolation between centres
    for (const [x, y] of line) expect(Math.abs(r(x, y) - 5)).toBeLessThan(0.05);
  });

  it('draws nothing along the edge, nor across its corners, where a level encloses a hole', () => {
    // the region above −0.5 is the whole grid but one cell: d3's ring runs around the grid's edge
    const v = sample(6, 4, (x, y) => (x === 2.5 && y === 1.5 ? -1 : 0));
    const c = contourLines(v, 6, 4, -0.5);
    expect(c.coordinates).toHaveLength(1);
    const onEdge = ([x, y]: [number, number]) => x === 0 || x === 6 || y === 0 || y === 4;
    expect(c.coordinates[0].filter(onEdge)).toEqual([]);
    // the hole's ring around the cell at (2.5, 1.5), closed
    expect(c.coordinates[0][0]).toEqual(c.coordinates[0].at(-1));
    for (const [x, y] of c.coordinates[0]) expect(Math.abs(x - 2.5) + Math.abs(y - 1.5)).toBeCloseTo(0.5, 12);
  });

  it('splits a ring that meets the edge twice into two lines', () => {
    // the band 1.5 ≤ x ≤ 4.5 of a field that peaks in the middle column
    const c = contourLines(
      sample(6, 3, (x) => 3 - Math.abs(x - 3)),
      6,
      3,
      1.5,
    );
    expect(c.coordinates).toHaveLength(2);
    const xs = c.coordinates.map((l) => l.map(([x]) => x));
    for (const l of xs) expect(new Set(l.map((x) => x.toFixed(9))).size).toBe(1);
    expect(xs.map((l) => l[0]).sort()).toEqual([1.5, 4.5]);
  });
});
