// Level curves of a grid as lines: d3.contours gives the region above a level as polygons, and
// where that region meets the grid's edge its rings run along the edge. A curve drawn from those
// rings would draw the edge too (a frame around a plot, over what lies on it), so the edge's
// segments are dropped here and each ring becomes the lines between them.

import { contours } from 'd3';

/** A GeoJSON MultiLineString in d3.contours' grid units (x: columns, y: rows; value k at k + 1/2). */
export interface ContourLines {
  type: 'MultiLineString';
  coordinates: [number, number][][];
}

/** The curve `values = level` on a cols × rows grid (row-major), without the grid's edge. */
export function contourLines(values: ArrayLike<number>, cols: number, rows: number, level: number): ContourLines {
  const region = contours().size([cols, rows]).contour(Array.from(values), level);
  // an edge of a ring that runs along the grid's edge, or cuts across one of its corners: both
  // ends on the edge (d3 leaves the points there where they are; a point of the curve itself
  // lies strictly inside)
  const onEdge = (p: number[]) => p[0] === 0 || p[0] === cols || p[1] === 0 || p[1] === rows;
  const alongEdge = (a: number[], b: number[]) => onEdge(a) && onEdge(b);
  const lines: [number, number][][] = [];
  for (const polygon of region.coordinates) {
    for (const ring of polygon) {
      // the ring is closed (its last point is its first): edge i runs from point i to point i + 1
      const n = ring.length - 1;
      const first = ring.findIndex((p, i) => i < n && alongEdge(p, ring[i + 1]));
      if (first < 0) {
        lines.push(ring.map(([x, y]) => [x, y]));
        continue;
      }
      // walk the edges once, from the one after the first edge segment, splitting at each
      let line: [number, number][] = [];
      for (let k = 1; k <= n; k++) {
        const i = (first + k) % n;
        const a = ring[i];
        const b = ring[i + 1];
        if (alongEdge(a, b)) {
          if (line.length > 1) lines.push(line);
          line = [];
        } else {
          if (line.length === 0) line.push([a[0], a[1]]);
          line.push([b[0], b[1]]);
        }
      }
      if (line.length > 1) lines.push(line);
    }
  }
  for (const line of lines) {
    if (line.length < 3) continue;
    meetEdge(line[0], line[1], line[2], cols, rows);
    meetEdge(line[line.length - 1], line[line.length - 2], line[line.length - 3], cols, rows);
  }
  return { type: 'MultiLineString', coordinates: lines };
}

/** Where a line ends on the grid's edge at `end`, d3 puts the end at the middle of its cell's
 *  side (the curve's last half cell, outside the outermost centres, is not interpolated): move it
 *  along the edge to where the line's last segment, from q to p, continued meets the edge (at p's
 *  place along it, if the segment runs away from or along the edge). */
function meetEdge(end: [number, number], p: [number, number], q: [number, number], cols: number, rows: number): void {
  const onRow = end[1] === 0 || end[1] === rows;
  if (!onRow && end[0] !== 0 && end[0] !== cols) return;
  const across = onRow ? 1 : 0;
  const along = onRow ? 0 : 1;
  const d = p[across] - q[across];
  const t = d === 0 ? 0 : Math.max(0, (end[across] - p[across]) / d);
  end[along] = Math.min(onRow ? cols : rows, Math.max(0, p[along] + t * (p[along] - q[along])));
}
