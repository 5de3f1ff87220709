// An SVG path of a long trajectory at the screen's resolution: each segment between two points
// a half pixel apart is written once, however often the trajectory runs over it. A closed orbit
// run a hundred times is one orbit's path, not a hundred (a T = 10⁴ run is 200,001 samples: a
// path that long took the raster threads 0.3 s of CPU each time a marker moved over it).

/** Half a pixel: the grid the points are snapped to before segments are compared. */
const GRID = 2;

/**
 * The path through points 0…n−1 (`x`, `y` in pixels), lifted where `breakBefore(i)` (a jump
 * that is not a segment of the curve, as α wrapping around ±π). A segment already written, in
 * either direction, lifts the pen; a point within the same half pixel as the last one is skipped.
 */
export function pixelPath(n: number, x: (i: number) => number, y: (i: number) => number, breakBefore: (i: number) => boolean): string {
  const seen = new Set<string>();
  const parts: string[] = [];
  let penDown = false;
  let lastX = Number.NaN;
  let lastY = Number.NaN;
  for (let i = 0; i < n; i++) {
    const qx = Math.round(x(i) * GRID);
    const qy = Math.round(y(i) * GRID);
    if (!Number.isFinite(qx) || !Number.isFinite(qy)) {
      penDown = false;
      lastX = Number.NaN;
      continue;
    }
    if (i > 0 && breakBefore(i)) {
      penDown = false;
      lastX = Number.NaN;
    }
    if (qx === lastX && qy === lastY) continue;
    if (!Number.isNaN(lastX)) {
      const a = `${lastX},${lastY}`;
      const b = `${qx},${qy}`;
      const key = a < b ? `${a};${b}` : `${b};${a}`;
      if (seen.has(key)) {
        penDown = false;
      } else {
        seen.add(key);
        if (!penDown) parts.push(`M${lastX / GRID},${lastY / GRID}`);
        parts.push(`L${qx / GRID},${qy / GRID}`);
        penDown = true;
      }
    }
    lastX = qx;
    lastY = qy;
  }
  return parts.join('');
}
