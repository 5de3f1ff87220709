// An SVG path of a long trajectory at the screen's resolution: each segment between two points
// a half pixel apart is written once, however often the trajectory runs over it. A closed orbit
// run a hundred times is one orbit's path, not a hundred (a T = 10⁴ run is 200,001 samples: a
// path that long took the raster threads 0.3 s of CPU each time a marker moved over it). While
// a run streams in, the path grows by the new points only.

/** Half a pixel: the grid the points are snapped to before segments are compared. */
const GRID = 2;

/** Where the points are: pixels of sample i, and whether the pen lifts before i (a jump that is
 *  not a segment of the curve, as α wrapping around ±π). */
export interface PathPoints {
  x(i: number): number;
  y(i: number): number;
  breakBefore(i: number): boolean;
}

/** A path built point by point: `add` the points from where the last call ended. */
export class PixelPath {
  private readonly seen = new Set<string>();
  private readonly parts: string[] = [];
  private penDown = false;
  private lastX = Number.NaN;
  private lastY = Number.NaN;
  /** the points added so far: the next `add` starts here */
  length = 0;

  /**
   * Points `length`…n−1. A segment already written, in either direction, lifts the pen; a point
   * within the same half pixel as the last one is skipped; a point that is not finite lifts it.
   */
  add(n: number, p: PathPoints): void {
    for (let i = this.length; i < n; i++) {
      const qx = Math.round(p.x(i) * GRID);
      const qy = Math.round(p.y(i) * GRID);
      if (!Number.isFinite(qx) || !Number.isFinite(qy) || (i > 0 && p.breakBefore(i))) {
        this.penDown = false;
        this.lastX = Number.NaN;
        if (!Number.isFinite(qx) || !Number.isFinite(qy)) continue;
      }
      if (qx === this.lastX && qy === this.lastY) continue;
      if (!Number.isNaN(this.lastX)) this.segment(qx, qy);
      this.lastX = qx;
      this.lastY = qy;
    }
    this.length = Math.max(this.length, n);
  }

  private segment(qx: number, qy: number): void {
    const a = `${this.lastX},${this.lastY}`;
    const b = `${qx},${qy}`;
    const key = a < b ? `${a};${b}` : `${b};${a}`;
    if (this.seen.has(key)) {
      this.penDown = false;
      return;
    }
    this.seen.add(key);
    if (!this.penDown) this.parts.push(`M${this.lastX / GRID},${this.lastY / GRID}`);
    this.parts.push(`L${qx / GRID},${qy / GRID}`);
    this.penDown = true;
  }

  /** The path's `d`. */
  get d(): string {
    return this.parts.join('');
  }
}

/** The path through points 0…n−1 at once. */
export function pixelPath(n: number, x: (i: number) => number, y: (i: number) => number, breakBefore: (i: number) => boolean): string {
  const path = new PixelPath();
  path.add(n, { x, y, breakBefore });
  return path.d;
}
