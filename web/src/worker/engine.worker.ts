// The engine worker: owns one WASM instance, integrates trajectories in chunks (so a newer
// request or a cancel is seen between chunks) and answers analysis requests.

import init, { TrajectoryRun, analysis, engineVersion } from '../../wasm/pkg/rototaxis_core.js';
import type { AnalysisResult, Request, Response } from '../shared/protocol';

declare const self: DedicatedWorkerGlobalScope;

/** Time spent integrating before the worker posts what it has and looks at its inbox. */
const CHUNK_MS = 12;
const STEPS_PER_CALL = 400;

const ready = init();
let current: { id: number; run: TrajectoryRun } | null = null;

function post(msg: Response, transfer: Transferable[] = []): void {
  self.postMessage(msg, transfer);
}

function message(e: unknown): string {
  return e instanceof Error ? e.message : String(e);
}

function stop(): void {
  current?.run.free();
  current = null;
}

/** Integrate one chunk of `job`; a chunk loop whose job was replaced or cancelled just ends. */
function pump(job: { id: number; run: TrajectoryRun }): void {
  if (current !== job) return;
  const parts: Float64Array[] = [];
  let length = 0;
  const start = performance.now();
  let done = false;
  do {
    const rows = job.run.advance(Infinity, STEPS_PER_CALL);
    if (rows.length > 0) {
      parts.push(rows);
      length += rows.length;
    }
    done = job.run.done();
  } while (!done && performance.now() - start < CHUNK_MS);
  const rows = new Float64Array(length);
  let offset = 0;
  for (const p of parts) {
    rows.set(p, offset);
    offset += p.length;
  }
  const failure = job.run.failure() ?? null;
  const escaped = job.run.escaped() ?? null;
  post({ type: 'samples', id: job.id, rows, time: job.run.time(), done, failure, escaped }, [rows.buffer]);
  if (done) stop();
  else setTimeout(() => pump(job), 0);
}

function handle(req: Request): void {
  switch (req.type) {
    case 'trajectory': {
      stop();
      try {
        const run = new TrajectoryRun(JSON.stringify(req.params), JSON.stringify(req.initial), JSON.stringify(req.settings));
        current = { id: req.id, run };
        pump(current);
      } catch (e) {
        post({ type: 'error', id: req.id, message: message(e) });
      }
      break;
    }
    case 'cancel':
      if (current?.id === req.id) stop();
      break;
    case 'analysis':
      try {
        const result = JSON.parse(analysis(JSON.stringify(req.params), JSON.stringify(req.initial))) as AnalysisResult;
        post({ type: 'analysis', id: req.id, result });
      } catch (e) {
        post({ type: 'error', id: req.id, message: message(e) });
      }
      break;
  }
}

self.onmessage = (e: MessageEvent<Request>) => {
  void ready.then(() => handle(e.data)).catch((err: unknown) => {
    post({ type: 'error', id: 'id' in e.data ? e.data.id : -1, message: `engine failed to start: ${message(err)}` });
  });
};

void ready.then(() => post({ type: 'ready', engine: engineVersion() }));
