// A tile worker's queue: one tile at a time, and a pause before each tile as between two chunks
// (the inbox, then a hold of the main thread's or its missed beats: worker/pulse.ts). A tile
// computed at once (a stability or an accuracy tile, about 20 ms) is one task, and a queue of
// them used to run back to back without hearing the pulse: in a Chromium trace, the main thread's
// frames waited 300 ms for the cores while a slider moved (2026-12-25).

export class TileQueue<T> {
  private readonly waiting: T[] = [];
  private draining = false;

  /** `pause` is awaited before each item; `compute` is one item's whole computation. */
  constructor(
    private readonly pause: () => Promise<void>,
    private readonly compute: (item: T) => Promise<void>,
  ) {}

  push(item: T): void {
    this.waiting.push(item);
  }

  /** Take the waiting items `drop` picks out of the queue (a cancel), in their order. */
  remove(drop: (item: T) => boolean): T[] {
    const dropped = this.waiting.filter(drop);
    this.waiting.splice(0, this.waiting.length, ...this.waiting.filter((item) => !drop(item)));
    return dropped;
  }

  /** Compute the queue, a pause before each item; a call while it drains returns at once. */
  async drain(): Promise<void> {
    if (this.draining) return;
    this.draining = true;
    try {
      while (this.waiting.length > 0) {
        await this.pause();
        const next = this.waiting.shift();
        if (next !== undefined) await this.compute(next);
      }
    } finally {
      this.draining = false;
    }
  }
}
