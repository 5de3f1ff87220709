// A tile worker: one WASM instance, one tile at a time, computed in chunks so that a cancel (a
// slider moved) is seen within one chunk.

import { FractionTileRun, RealizationTileRun, TileRun, accuracyTile, engineVersion, planeBlockValues, stabilityTile } from '../../wasm/pkg/rototaxis_core.js';
import { loadCore } from './core';
import { heard, mainThreadBusy } from './pulse';
import { betweenChunks, testMessage } from './tile-hooks';
import { TileQueue } from './tile-queue';
import { failureOf } from '../shared/failure';
import type { Request, Response } from '../shared/protocol';
import type { StepChoice, TileJob, TileKind } from '../shared/tiles';

declare const self: DedicatedWorkerGlobalScope;

/** Integration steps per chunk: a few milliseconds of work. */
const CHUNK_STEPS = 60_000;

/**
 * A warm-up tile at start: V8 first runs WASM in its baseline compiler and compiles the hot
 * kernel with its optimising one in the background once it has run a little, and a WASM call
 * never switches tier midway. A few milliseconds of kernel at start-up (8 × 8 cells, T = 20)
 * start that compile, so the first map after a change runs on optimised code (the figures:
 * docs/performance.md).
 */
function warmUp(): void {
  const params = { m: 0.2, mu: 1, l: 1, gamma: 0.5, gamma_r: 0.2, v0: 2, omega: 1, torque_m: 0, noise_t: 0, noise_r: 0, seed: 1 };
  const grid = { nx: 8, ny: 8, phi_min: -Math.PI, phi_max: Math.PI, r_min: 0, r_max: 10, theta0: 0, init_velocity: 'rest' };
  const rect = { col0: 0, row0: 0, cols: 8, rows: 8 };
  const tile = new TileRun(JSON.stringify(params), JSON.stringify(grid), JSON.stringify(rect), JSON.stringify({ model: 'inertial', t_end: 20, cutoff: 50 }));
  while (!tile.run(2_000)) {}
  tile.free();
}

const ready = loadCore().then((kernel) => {
  warmUp();
  return kernel;
});
/** a tile job with the id of the request that brought it */
interface Queued {
  id: number;
  job: TileJob;
}
let running: { id: number; job: TileJob; cancelled: boolean } | null = null;

function post(msg: Response, transfer: Transferable[] = []): void {
  self.postMessage(msg, transfer);
}

/** Yield to the event loop (a MessageChannel round trip, not a clamped setTimeout). */
const channel = new MessageChannel();
const waiting: (() => void)[] = [];
channel.port1.onmessage = () => waiting.shift()?.();
function yieldToInbox(): Promise<void> {
  return new Promise((resolve) => {
    waiting.push(resolve);
    channel.port2.postMessage(null);
  });
}

/** A hold of the main thread's (`holdTiles`): the time it ends, and who waits for it. */
let holdEnds = 0;
let resumeHold: (() => void) | null = null;
function release(): void {
  holdEnds = 0;
  resumeHold?.();
  resumeHold = null;
}
/** Wait out a hold: until `releaseTiles`, or its time is up (a hold never outlives its `ms`). */
function heldBack(): Promise<void> | null {
  const left = holdEnds - performance.now();
  if (!(left > 0)) return null;
  return new Promise((resolve) => {
    const timer = setTimeout(release, left);
    resumeHold = () => {
      clearTimeout(timer);
      resolve();
    };
  });
}

/** A tile being computed: `run` takes about `budget` steps and says whether it is done;
 *  `result` is then what the tile holds (TileResult); `free` releases the core's memory. */
interface TileCompute {
  run(budget: number): boolean;
  result(): { codes: Uint8Array; values: Float64Array; phis: Float64Array; radii: Float64Array; steps: number; step?: StepChoice | null };
  free(): void;
}

type JobOf<K extends TileKind> = Extract<TileJob, { kind: K }>;
const json = (v: unknown) => JSON.stringify(v);

/** A computation done at once (no chunks). */
function done(result: ReturnType<TileCompute['result']>): TileCompute {
  return { run: () => true, result: () => result, free: () => {} };
}

/** A map tile or a probability tile: the core's TileRun or RealizationTileRun, in chunks. */
function classification(job: JobOf<'map'> | JobOf<'probability'>): TileCompute {
  const { params, grid, settings } = job.inputs;
  const args = [json(params), json(grid), json(job.rect), json(settings)] as const;
  if (job.kind === 'probability') {
    const run = new RealizationTileRun(...args, job.realizations.from, job.realizations.to);
    return {
      run: (budget) => run.run(budget),
      // the realisations counted and confined per cell (TileResult)
      result: () => ({
        codes: run.counted(),
        values: Float64Array.from(run.confined()),
        phis: run.phis(),
        radii: run.radii(),
        steps: run.steps(),
        step: JSON.parse(run.step()),
      }),
      free: () => run.free(),
    };
  }
  const run = new TileRun(...args);
  return {
    run: (budget) => run.run(budget),
    result: () => ({ codes: run.codes(), values: run.values(), phis: run.phis(), radii: run.radii(), steps: run.steps(), step: JSON.parse(run.step()) }),
    free: () => run.free(),
  };
}

/** What computes each kind of tile. */
const HANDLERS: { [K in TileKind]: (job: JobOf<K>) => TileCompute } = {
  map: classification,
  probability: classification,
  accuracy: (job) => {
    const { bounds, nx, ny, periods } = job.accuracy;
    const r = job.rect;
    const t = accuracyTile(json(job.inputs.params), ...bounds, nx, ny, r.col0, r.row0, r.cols, r.rows, periods);
    // its cells' centres in δR0/R* (columns) and δα0/π (rows), as the core places them
    const result = { codes: t.codes(), values: t.values(), phis: t.xs(), radii: t.ys(), steps: 0 };
    t.free();
    return done(result);
  },
  plane: (job) => {
    // its columns' masses and its rows' γ_R (γ), as the core spaces them
    const { axes, kind, grid } = job.plane;
    const r = job.rect;
    const both = planeBlockValues(json(axes), json(r));
    const [phis, radii] = [both.slice(0, r.cols), both.slice(r.cols)];
    const p = json(job.inputs.params);
    if (kind === 'stability') {
      const codes = stabilityTile(p, json(axes), json(r));
      return done({ codes, values: new Float64Array(codes.length), phis, radii, steps: 0 });
    }
    const run = new FractionTileRun(p, json(axes), json(r), json(grid), json(job.inputs.settings));
    return {
      run: (budget) => run.run(budget),
      result: () => {
        const values = run.fractions();
        // the majority: confined from one half
        return { codes: Uint8Array.from(values, (f) => (f >= 0.5 ? 0 : 1)), values, phis, radii, steps: run.steps() };
      },
      free: () => run.free(),
    };
  },
};

function start(job: TileJob): TileCompute {
  return (HANDLERS[job.kind] as (job: TileJob) => TileCompute)(job);
}

/** One tile: its handler run in chunks, a cancel seen between two of them. */
async function compute({ id, job }: Queued): Promise<void> {
  const current = { id, job, cancelled: false };
  running = current;
  const t0 = performance.now();
  let tile: TileCompute | null = null;
  try {
    tile = start(job);
    while (!tile.run(CHUNK_STEPS)) {
      await pause();
      betweenChunks();
      if (current.cancelled) {
        post({ type: 'tileCancelled', id, owner: job.owner, gen: job.gen, key: job.key });
        return;
      }
    }
    const r = tile.result();
    post({ type: 'tile', id, owner: job.owner, gen: job.gen, key: job.key, rect: job.rect, ...r, ms: performance.now() - t0 }, [
      r.codes.buffer,
      r.values.buffer,
      r.phis.buffer,
      r.radii.buffer,
    ]);
  } catch (e) {
    post({ type: 'error', id, ...failureOf(e) });
  } finally {
    tile?.free();
    running = null;
  }
}

/** Between two chunks, and before a tile (tile-queue.ts): the inbox (a cancel), then a hold
 *  of the main thread's or its missed beats. */
async function pause(): Promise<void> {
  await yieldToInbox();
  await (heldBack() ?? mainThreadBusy());
}

const queue = new TileQueue<Queued>(pause, compute);

self.onmessage = (e: MessageEvent<Request | { type: string }>) => {
  const msg = e.data as Request;
  if (msg.type === 'tile') {
    queue.push({ id: msg.id, job: msg.job });
    void ready.then(() => queue.drain());
  } else if (msg.type === 'cancelTiles') {
    if (running && running.job.owner === msg.owner && running.job.gen < msg.gen) running.cancelled = true;
    for (const { id, job } of queue.remove(({ job }) => job.owner === msg.owner && job.gen < msg.gen)) {
      post({ type: 'tileCancelled', id, owner: job.owner, gen: job.gen, key: job.key });
    }
  } else if (msg.type === 'holdTiles') {
    holdEnds = Math.max(holdEnds, performance.now() + msg.ms);
  } else if (msg.type === 'releaseTiles') {
    release();
  } else if (msg.type === 'pulse') {
    heard(msg.on);
  } else if (!testMessage(e.data)) {
    const id = 'id' in msg ? msg.id : -1;
    post({ type: 'error', id, code: 'internal', message: `a tile worker computes no ${msg.type}` });
  }
};

void ready.then((kernel) => post({ type: 'ready', engine: engineVersion(), kernel }));
