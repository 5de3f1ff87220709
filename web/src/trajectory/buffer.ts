// A trajectory's samples, held column by column with bounded memory: when the buffer is full,
// every other sample is dropped and from then on only every second (fourth, …) sample is kept.

import { ROW, SERIES, type SeriesName } from '../shared/protocol';

const R_COLUMN = SERIES.indexOf('r');

export class TrajectoryBuffer {
  readonly capacity: number;
  private cols: Float64Array[];
  private n = 0;
  /** keep one incoming sample out of `stride` */
  private stride = 1;
  private seen = 0;
  private rmax = 0;
  /** Changes whenever kept samples are dropped or moved (a clear, a halving): a drawing that
   *  follows the samples by index starts again then. */
  generation = 0;

  constructor(capacity = 40_000) {
    if (capacity < 4 || capacity % 2 !== 0) throw new Error('capacity must be an even number ≥ 4');
    this.capacity = capacity;
    this.cols = SERIES.map(() => new Float64Array(capacity));
  }

  get length(): number {
    return this.n;
  }

  /** How many computed samples each kept sample stands for. */
  get decimation(): number {
    return this.stride;
  }

  /** The largest radius among the kept samples. */
  get maxRadius(): number {
    return this.rmax;
  }

  clear(): void {
    this.generation++;
    this.rmax = 0;
    this.n = 0;
    this.stride = 1;
    this.seen = 0;
  }

  /** Append rows of ROW numbers (t, x, y, …) as sent by the worker. */
  append(rows: Float64Array): void {
    const count = Math.floor(rows.length / ROW);
    for (let k = 0; k < count; k++) {
      const keep = this.seen % this.stride === 0;
      this.seen++;
      if (!keep) continue;
      if (this.n === this.capacity) this.halve();
      for (let c = 0; c < ROW; c++) this.cols[c][this.n] = rows[k * ROW + c];
      const r = rows[k * ROW + R_COLUMN];
      if (r > this.rmax) this.rmax = r;
      this.n++;
    }
  }

  private halve(): void {
    this.generation++;
    for (const col of this.cols) {
      for (let i = 0; i < this.n / 2; i++) col[i] = col[2 * i];
    }
    this.n /= 2;
    this.stride *= 2;
    // the sample being stored now sits on the new spacing: count from it
    this.seen = 1;
  }

  /** A view of one series (valid until the next append). */
  column(name: SeriesName): Float64Array {
    return this.cols[SERIES.indexOf(name)].subarray(0, this.n);
  }

  get lastTime(): number {
    return this.n > 0 ? this.cols[0][this.n - 1] : 0;
  }

  /** Index of the last sample with time ≤ t (−1 when none). */
  indexAt(t: number): number {
    const time = this.cols[0];
    let lo = 0;
    let hi = this.n - 1;
    if (this.n === 0 || time[0] > t) return -1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (time[mid] <= t) lo = mid;
      else hi = mid - 1;
    }
    return lo;
  }
}
