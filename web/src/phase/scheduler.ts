// Hands tiles to a pool of workers, one tile per worker at a time. A new submission from an
// owner drops that owner's queued tiles and cancels its running ones (generation ids); a result
// of an old generation is never delivered, though it may still be cached (a tile is a pure
// function of its key).

import type { Request, Response } from '../shared/protocol';
import { FAILED, type TileJob, type TileResult } from '../shared/tiles';

export interface WorkerLike {
  postMessage(msg: Request): void;
  onmessage: ((e: { data: Response }) => void) | null;
  onerror?: ((e: unknown) => void) | null;
  terminate(): void;
}

export type TileDone = TileResult;

export interface Owner {
  /** a tile of the owner's current generation is done */
  onTile(result: TileDone): void;
  onError(message: string): void;
}

interface Slot {
  worker: WorkerLike;
  /** the tile running and the ones waiting behind it: the worker never idles between tiles,
   *  even while the main thread is busy for a moment (a Plotly redraw) */
  jobs: Dispatched[];
}

/** Cells handed to one worker ahead of time: the 16 tiles of a coarse 64² map all go out at
 *  once (8 × 256 cells per worker), so they are computed while the main thread is busy with the
 *  change; full-resolution tiles (1024 cells) four at a time, so a worker still has work while
 *  the main thread draws for 100 ms after the coarse map (the full 256² map in Chromium on two
 *  cores: median 730–800 ms with two at a time, 450–590 ms with four, no better with eight). A
 *  cancel drops queued tiles in the worker at once. */
export const DEPTH_CELLS = 4096;
/** and never more tiles than this per worker */
export const DEPTH_MAX = 8;

interface Queued {
  job: TileJob;
  priority: number;
  order: number;
}

/** A tile handed to a worker, with the id of its request (every answer carries it). */
type Dispatched = TileJob & { id: number };

function cells(jobs: TileJob[]): number {
  return jobs.reduce((n, j) => n + j.rect.cols * j.rect.rows, 0);
}

/** A tile delivered as failed cells (code 2, red; a probability tile: no realisation counted), so
 *  the map completes and says so. No centres: the map takes them from the tiles that share its
 *  columns and rows. */
function failedTile(job: TileJob): TileResult {
  const n = job.rect.cols * job.rect.rows;
  const none = new Float64Array(0);
  return {
    owner: job.owner,
    gen: job.gen,
    key: job.key,
    rect: job.rect,
    codes: new Uint8Array(n).fill(job.kind === 'probability' ? 0 : FAILED),
    values: new Float64Array(n),
    phis: none,
    radii: none,
    steps: 0,
    ms: 0,
  };
}

export class Scheduler {
  private slots: Slot[] = [];
  private queue: Queued[] = [];
  private owners = new Map<string, { gen: number; owner: Owner; priority: number }>();
  private order = 0;
  /** every result, current or stale, for the cache */
  onResult: ((r: TileDone) => void) | null = null;

  /** The workers start with the first tiles, not before: a page whose maps are all below the
   *  screen loads no tile worker (and no copy of the core) until one comes near it. */
  constructor(
    private readonly factory: () => WorkerLike,
    readonly size: number,
  ) {}

  private terminated = false;

  /** Start the workers now, before the first tiles: a page that opens on its maps (a figure's
   *  link) lets them load the core while the page is still being built. */
  warm(): void {
    this.startWorkers();
  }

  private startWorkers(): void {
    if (this.slots.length > 0 || this.terminated) return;
    for (let i = 0; i < this.size; i++) this.slots.push(this.spawn());
  }

  private spawn(): Slot {
    const slot: Slot = { worker: this.factory(), jobs: [] };
    this.attach(slot);
    return slot;
  }

  private attach(slot: Slot): void {
    slot.worker.onmessage = (e) => this.receive(slot, e.data);
    slot.worker.onerror = (e) => {
      (e as Event | undefined)?.preventDefault?.();
      this.replace(slot, 'crashed');
    };
  }

  /** The WASM build the workers report running ('' until the first says). */
  kernel = '';
  onKernel: ((kernel: string) => void) | null = null;

  /** Workers replaced after a crash or a trap, for the record. */
  restarts = 0;
  onRestart: ((reason: string) => void) | null = null;

  /** A dead or poisoned worker: start a new one in its place and hand its tiles out again. */
  private replace(slot: Slot, reason: string): void {
    slot.worker.onmessage = null;
    slot.worker.onerror = null;
    slot.worker.terminate();
    slot.worker = this.factory();
    this.attach(slot);
    const orphans = slot.jobs;
    slot.jobs = [];
    // back to the front of the queue, if their generation is still wanted
    const wanted = orphans.filter((j) => this.owners.get(j.owner)?.gen === j.gen);
    this.queue.unshift(...wanted.map((job) => ({ job, priority: this.owners.get(job.owner)?.priority ?? 0, order: -1 })));
    this.restarts++;
    this.onRestart?.(reason);
    this.dispatch();
  }

  /** Replace `owner`'s work with `jobs` (all of generation `gen`), lower priority first. */
  submit(name: string, gen: number, jobs: TileJob[], owner: Owner, priority = 0): void {
    const prev = this.owners.get(name);
    if (prev && prev.gen > gen) throw new Error(`generation went back for ${name}`);
    this.owners.set(name, { gen, owner, priority });
    if (jobs.length > 0) this.startWorkers();
    this.queue = this.queue.filter((q) => q.job.owner !== name || q.job.gen >= gen);
    for (const slot of this.slots) {
      if (slot.jobs.some((j) => j.owner === name && j.gen < gen)) slot.worker.postMessage({ type: 'cancelTiles', owner: name, gen });
    }
    for (const job of jobs) this.queue.push({ job, priority: job.rank ?? priority, order: this.order++ });
    this.queue.sort((a, b) => a.priority - b.priority || a.order - b.order);
    // an input that asks for tiles, or cancels them, wants that now: its hold ends
    this.release();
    this.dispatch();
  }

  private held = false;

  /** Pause the workers between two chunks (within about a millisecond) for at most `ms`, until
   *  `release` or a submission: the main thread then has the cores for an input's handlers and
   *  its frame. */
  hold(ms: number): void {
    if (this.held) return;
    this.held = true;
    for (const slot of this.slots) if (slot.jobs.length > 0) slot.worker.postMessage({ type: 'holdTiles', ms });
  }

  release(): void {
    if (!this.held) return;
    this.held = false;
    for (const slot of this.slots) slot.worker.postMessage({ type: 'releaseTiles' });
  }

  /** The main thread's beat to every worker (app/pulse.ts). */
  pulse(on: boolean): void {
    for (const slot of this.slots) slot.worker.postMessage({ type: 'pulse', on });
  }

  /** Stop all of `owner`'s work. */
  cancel(name: string): void {
    const o = this.owners.get(name);
    if (!o) return;
    this.submit(name, o.gen + 1, [], o.owner, o.priority);
  }

  /** True while a worker still holds a tile of `owner` from another generation than `gen`. */
  private draining(owner: string, gen: number): boolean {
    return this.slots.some((s) => s.jobs.some((j) => j.owner === owner && j.gen !== gen));
  }

  private dispatch(): void {
    // one tile per worker per round, so every worker's first place fills before any second one;
    // a new generation waits until the cancelled tiles of its owner have left the workers
    // (within one chunk), so at most one generation of an owner is ever in flight
    for (let round = 0; round < DEPTH_MAX; round++) {
      for (const slot of this.slots) {
        if (slot.jobs.length > round) continue;
        if (slot.jobs.length > 0 && cells(slot.jobs) >= DEPTH_CELLS) continue;
        const i = this.queue.findIndex((q) => !this.draining(q.job.owner, q.job.gen));
        if (i < 0) return;
        const [next] = this.queue.splice(i, 1);
        const id = this.nextId++;
        slot.jobs.push({ ...next.job, id });
        slot.worker.postMessage({ type: 'tile', id, job: next.job });
      }
    }
  }

  private nextId = 1;

  private receive(slot: Slot, msg: Response): void {
    if (msg.type === 'ready') {
      if (msg.kernel !== this.kernel) {
        this.kernel = msg.kernel;
        this.onKernel?.(msg.kernel);
      }
      return;
    }
    if (msg.type !== 'tile' && msg.type !== 'tileCancelled' && msg.type !== 'error') return;
    const i = slot.jobs.findIndex((j) => j.id === msg.id);
    if (i < 0) return;
    const [{ id: _id, ...job }] = slot.jobs.splice(i, 1);
    const o = this.owners.get(job.owner);
    const current = o !== undefined && o.gen === job.gen;
    if (msg.type === 'tile') {
      const { id: _answer, type: _type, ...result } = msg;
      this.onResult?.(result);
      if (current) o.owner.onTile(result);
    } else if (msg.type === 'error' && msg.code === 'invalid-input') {
      // the core refused an input: the worker is sound and a retry would fail the same way
      if (current) {
        o.owner.onTile(failedTile(job));
        o.owner.onError(msg.message);
      }
    } else if (msg.type === 'error') {
      // a trap may leave the WASM instance broken: never reuse it. The tile gets one more try on
      // a fresh worker; if it fails again it is delivered as failed cells
      if (current) {
        if ((job.attempt ?? 0) < 1) {
          this.queue.unshift({ job: { ...job, attempt: (job.attempt ?? 0) + 1 }, priority: o.priority, order: -1 });
        } else {
          o.owner.onTile(failedTile(job));
        }
        o.owner.onError(msg.message);
      }
      this.replace(slot, 'trapped');
      return;
    }
    this.dispatch();
  }

  /** Tiles waiting and running, by owner and generation (for tests and the progress line). */
  pending(name: string): { queued: number; running: number; generations: number[] } {
    const gens = new Set<number>();
    let running = 0;
    for (const s of this.slots) {
      for (const j of s.jobs) {
        if (j.owner !== name) continue;
        running++;
        gens.add(j.gen);
      }
    }
    const queued = this.queue.filter((q) => q.job.owner === name);
    for (const q of queued) gens.add(q.job.gen);
    return { queued: queued.length, running, generations: [...gens].sort((a, b) => a - b) };
  }

  terminate(): void {
    for (const s of this.slots) s.worker.terminate();
    this.slots = [];
    this.terminated = true;
    this.queue = [];
  }
}

/** Workers for this machine: one per core but at least two, at most eight (the main thread only draws). */
export function poolSize(cores: number | undefined): number {
  const n = cores && cores > 0 ? cores : 2;
  return Math.max(2, Math.min(8, n));
}
