// A tile worker: one WASM instance, one tile at a time, computed in chunks so that a cancel (a
// slider moved) is seen within one chunk.

import { FractionTileRun, RealizationTileRun, TileRun, accuracyTile, engineVersion, stabilityTile } from '../../wasm/pkg/rototaxis_core.js';
import { loadCore } from './core';
import { betweenChunks, testMessage } from './tile-hooks';
import { failureOf } from '../shared/failure';
import type { Request, Response } from '../shared/protocol';
import type { StepChoice, TileJob } from '../shared/tiles';

declare const self: DedicatedWorkerGlobalScope;

/** Integration steps per chunk: a few milliseconds of work. */
const CHUNK_STEPS = 60_000;

/**
 * A warm-up tile at start: V8 first runs WASM in its baseline compiler and compiles the hot
 * kernel with its optimising one in the background once it has run a little, and a WASM call
 * never switches tier midway. A few milliseconds of kernel at start-up (8 × 8 cells, T = 20)
 * start that compile, so the first map after a change runs on optimised code (measured in
 * Chromium: 18 M steps/s in the first 50 ms of a cold worker, 35–49 after a warm-up).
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
const queue: Queued[] = [];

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

async function compute({ id, job }: Queued): Promise<void> {
  const current = { id, job, cancelled: false };
  running = current;
  const t0 = performance.now();
  let tile: TileRun | RealizationTileRun | FractionTileRun | null = null;
  try {
    if (job.accuracy) {
      const a = job.accuracy;
      const r = job.rect;
      const t = accuracyTile(JSON.stringify(job.inputs.params), ...a.bounds, a.nx, a.ny, r.col0, r.row0, r.cols, r.rows, a.periods);
      const codes = t.codes();
      const values = t.values();
      t.free();
      const none = new Float64Array(0);
      post(
        {
          type: 'tile',
          id,
          owner: job.owner,
          gen: job.gen,
          key: job.key,
          rect: r,
          codes,
          values,
          phis: none,
          radii: none,
          steps: 0,
          ms: performance.now() - t0,
        },
        [codes.buffer, values.buffer],
      );
      return;
    }
    if (job.plane) {
      // a block of a parameter plane: its columns' masses and its rows' γ_R (γ), as the core spaces them
      const { axes, kind } = job.plane;
      const r = job.rect;
      const spaced = (lo: number, hi: number, n: number, i: number) => (n === 1 ? lo : lo + ((hi - lo) * i) / (n - 1));
      const phis = Float64Array.from({ length: r.cols }, (_, i) => spaced(axes.m_min, axes.m_max, axes.nx, r.col0 + i));
      const radii = Float64Array.from({ length: r.rows }, (_, j) => spaced(axes.y_min, axes.y_max, axes.ny, r.row0 + j));
      let codes: Uint8Array;
      let values: Float64Array;
      let steps = 0;
      const p = JSON.stringify(job.inputs.params);
      if (kind === 'stability') {
        codes = stabilityTile(p, JSON.stringify(axes), JSON.stringify(r));
        values = new Float64Array(codes.length);
      } else {
        const run = new FractionTileRun(p, JSON.stringify(axes), JSON.stringify(r), JSON.stringify(job.plane.grid), JSON.stringify(job.inputs.settings));
        tile = run;
        while (!run.run(CHUNK_STEPS)) {
          await yieldToInbox();
          betweenChunks();
          if (current.cancelled) {
            post({ type: 'tileCancelled', id, owner: job.owner, gen: job.gen, key: job.key });
            return;
          }
        }
        values = run.fractions();
        codes = Uint8Array.from(values, (f) => (f >= 0.5 ? 0 : 1));
        steps = run.steps();
      }
      post({ type: 'tile', id, owner: job.owner, gen: job.gen, key: job.key, rect: r, codes, values, phis, radii, steps, ms: performance.now() - t0 }, [
        codes.buffer,
        values.buffer,
        phis.buffer,
        radii.buffer,
      ]);
      return;
    }
    const { params, grid, settings } = job.inputs;
    const json = [JSON.stringify(params), JSON.stringify(grid), JSON.stringify(job.rect), JSON.stringify(settings)] as const;
    const run = job.realizations ? new RealizationTileRun(...json, job.realizations.from, job.realizations.to) : new TileRun(...json);
    tile = run;
    while (!run.run(CHUNK_STEPS)) {
      await yieldToInbox();
      betweenChunks();
      if (current.cancelled) {
        post({ type: 'tileCancelled', id, owner: job.owner, gen: job.gen, key: job.key });
        return;
      }
    }
    // a probability tile: the realisations counted and confined per cell (TileResult)
    const [codes, values] = run instanceof RealizationTileRun ? [run.counted(), Float64Array.from(run.confined())] : [run.codes(), run.values()];
    const phis = run.phis();
    const radii = run.radii();
    const step = JSON.parse(run.step()) as StepChoice | null;
    const done = {
      owner: job.owner,
      gen: job.gen,
      key: job.key,
      rect: job.rect,
      codes,
      values,
      phis,
      radii,
      steps: run.steps(),
      ms: performance.now() - t0,
      step,
    };
    post({ type: 'tile', id, ...done }, [codes.buffer, values.buffer, phis.buffer, radii.buffer]);
  } catch (e) {
    post({ type: 'error', id, ...failureOf(e) });
  } finally {
    tile?.free();
    running = null;
  }
}

async function drain(): Promise<void> {
  while (queue.length > 0 && !running) await compute(queue.shift()!);
}

self.onmessage = (e: MessageEvent<Request | { type: string }>) => {
  const msg = e.data as Request;
  if (msg.type === 'tile') {
    queue.push({ id: msg.id, job: msg.job });
    void ready.then(drain);
  } else if (msg.type === 'cancelTiles') {
    if (running && running.job.owner === msg.owner && running.job.gen < msg.gen) running.cancelled = true;
    for (let i = queue.length - 1; i >= 0; i--) {
      if (queue[i].job.owner === msg.owner && queue[i].job.gen < msg.gen) {
        const [{ id, job }] = queue.splice(i, 1);
        post({ type: 'tileCancelled', id, owner: job.owner, gen: job.gen, key: job.key });
      }
    }
  } else if (!testMessage(e.data)) {
    const id = 'id' in msg ? msg.id : -1;
    post({ type: 'error', id, code: 'internal', message: `a tile worker computes no ${msg.type}` });
  }
};

void ready.then((kernel) => post({ type: 'ready', engine: engineVersion(), kernel }));
