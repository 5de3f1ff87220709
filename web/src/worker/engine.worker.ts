// The engine worker: owns one WASM instance, integrates trajectories in chunks (so a newer
// request or a cancel is seen between chunks) and answers analysis requests.

import { EnsembleRun, TrajectoryRun, analysis, engineVersion, finalRadius, portrait, stabilityCurve, transitions } from '../../wasm/pkg/rototaxis_core.js';
import { failureOf } from '../shared/failure';
import { loadCore } from './core';
import { heard, mainThreadBusy } from './pulse';
import type { AnalysisResult, CircleStability, PortraitData, Request, Requests, Response, StabilityRow, SweepPoint, Transition } from '../shared/protocol';

declare const self: DedicatedWorkerGlobalScope;

/** Time spent integrating before the worker posts what it has and looks at its inbox. */
const CHUNK_MS = 12;
const STEPS_PER_CALL = 400;

const ready = loadCore();

/** Between two chunks: the inbox (a newer request, a cancel), then a wait while the main thread
 *  misses its beats (worker/pulse.ts). */
async function nextChunk(): Promise<void> {
  await new Promise((r) => setTimeout(r, 0));
  await mainThreadBusy();
}
type Slot = 'main' | 'cmp';
/** The running trajectory of each slot: the first parameter set's and the comparison's. */
const currents: Record<Slot, { id: number; run: TrajectoryRun; slot: Slot } | null> = { main: null, cmp: null };

function post(msg: Response, transfer: Transferable[] = []): void {
  self.postMessage(msg, transfer);
}

function stop(slot: Slot): void {
  currents[slot]?.run.free();
  currents[slot] = null;
}

/** Integrate one chunk of `job`; a chunk loop whose job was replaced or cancelled just ends. */
function pump(job: { id: number; run: TrajectoryRun; slot: Slot }): void {
  if (currents[job.slot] !== job) return;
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
  if (done) stop(job.slot);
  else void nextChunk().then(() => pump(job));
}

/** The running Fig. 6 sweep: one mass per step, so a newer request is seen between masses. */
let sweep: { id: number } | null = null;

/** Fig. 6's R(T) of one mass, as the core integrates it (trajectory::final_radius). */
function finalRadiusOf(req: Requests['stability'], m: number): { rT: number | null; rTFailure: string | null; escaped: boolean } {
  const r = JSON.parse(finalRadius(JSON.stringify({ ...req.params, m }), JSON.stringify(req.initial), req.model, req.t_end)) as {
    r_t: number | null;
    failure: string | null;
    escaped: boolean;
  };
  return { rT: r.r_t, rTFailure: r.failure, escaped: r.escaped };
}

/** Masses sampled for a sign change of Re λ* before the root is refined. */
const TRANSITION_SAMPLES = 400;

async function stabilitySweep(req: Requests['stability']): Promise<void> {
  const job = { id: req.id };
  sweep = job;
  const params = JSON.stringify(req.params);
  let batch: StabilityRow[] = [];
  let last = performance.now();
  for (let k = 0; k < req.masses.length; k++) {
    if (sweep !== job) return;
    const m = req.masses[k];
    const row = JSON.parse(stabilityCurve(params, new Float64Array([m])))[0] as { circles: CircleStability[] | null; error: string | null };
    batch.push({ m, circles: row.circles ?? [], error: row.error, ...finalRadiusOf(req, m) });
    if (performance.now() - last > 60) {
      post({ type: 'stability', id: req.id, rows: batch, done: false, transitions: null });
      batch = [];
      last = performance.now();
      await nextChunk();
    }
  }
  const lo = Math.min(...req.masses);
  const hi = Math.max(...req.masses);
  const ts = JSON.parse(transitions(params, lo, hi, TRANSITION_SAMPLES)) as Transition[];
  if (sweep === job) post({ type: 'stability', id: req.id, rows: batch, done: true, transitions: ts });
  sweep = null;
}

/** The running ensemble: swimmers in chunks of about CHUNK_MS, its statistics posted after each. */
let ensemble: { id: number; run: EnsembleRun; cloud: number; cloudSent: boolean } | null = null;
/** Swimmer-steps per call between clock checks. */
const ENSEMBLE_STEPS = 20_000;

function stopEnsemble(): void {
  ensemble?.run.free();
  ensemble = null;
}

function pumpEnsemble(job: NonNullable<typeof ensemble>): void {
  if (ensemble !== job) return;
  const start = performance.now();
  let done = false;
  do done = job.run.run(ENSEMBLE_STEPS);
  while (!done && performance.now() - start < 4 * CHUNK_MS);
  // the cloud's swimmers come first: their positions go to the frames once, while the rest run
  const stats = JSON.parse(job.run.stats());
  if (!job.cloudSent && job.cloud > 0 && job.run.swimmersDone() >= job.cloud) {
    job.cloudSent = true;
    const cloud = job.run.cloud();
    post({ type: 'ensemble', id: job.id, stats, done, cloud }, [cloud.buffer]);
  } else post({ type: 'ensemble', id: job.id, stats, done });
  if (done) stopEnsemble();
  else void nextChunk().then(() => pumpEnsemble(job));
}

/** The running D_r sweep: one ensemble per value, a point posted after each. */
let sweepJob: { id: number } | null = null;

async function ensembleSweep(req: Requests['ensembleSweep']): Promise<void> {
  const job = { id: req.id };
  sweepJob = job;
  const points: SweepPoint[] = [];
  for (const noiseR of req.noiseR) {
    const run = new EnsembleRun(JSON.stringify({ ...req.params, noise_r: noiseR }), JSON.stringify(req.initial), JSON.stringify(req.settings));
    try {
      while (!run.run(ENSEMBLE_STEPS * 4)) {
        await nextChunk();
        if (sweepJob !== job) return;
      }
      const stats = JSON.parse(run.stats()) as { confined_fraction: number[]; n: number };
      points.push({ noiseR, confined: stats.confined_fraction[stats.confined_fraction.length - 1], n: stats.n });
    } finally {
      run.free();
    }
    if (sweepJob !== job) return;
    post({ type: 'ensembleSweep', id: req.id, points: [...points], done: points.length === req.noiseR.length });
  }
  sweepJob = null;
}

/** One request of the page. long: one case per request type of shared/protocol.ts, each a few
 *  lines, in one switch so that a new type is added in one place. */
function handle(req: Request): void {
  switch (req.type) {
    case 'trajectory': {
      const slot = req.slot ?? 'main';
      stop(slot);
      try {
        const run = new TrajectoryRun(JSON.stringify(req.params), JSON.stringify(req.initial), JSON.stringify(req.settings));
        const job = { id: req.id, run, slot };
        currents[slot] = job;
        pump(job);
      } catch (e) {
        post({ type: 'error', id: req.id, ...failureOf(e) });
      }
      break;
    }
    case 'ensemble': {
      stopEnsemble();
      try {
        const run = new EnsembleRun(JSON.stringify(req.params), JSON.stringify(req.initial), JSON.stringify(req.settings));
        ensemble = { id: req.id, run, cloud: req.settings.cloud, cloudSent: false };
        pumpEnsemble(ensemble);
      } catch (e) {
        post({ type: 'error', id: req.id, ...failureOf(e) });
      }
      break;
    }
    case 'ensembleSweep':
      ensembleSweep(req).catch((e: unknown) => post({ type: 'error', id: req.id, ...failureOf(e) }));
      break;
    case 'pulse':
      heard(req.on);
      break;
    case 'cancel':
      if (sweepJob?.id === req.id) sweepJob = null;
      if (ensemble?.id === req.id) stopEnsemble();
      for (const slot of ['main', 'cmp'] as const) if (currents[slot]?.id === req.id) stop(slot);
      if (sweep?.id === req.id) sweep = null;
      break;
    case 'portrait':
      try {
        const p = portrait(JSON.stringify(req.params), JSON.stringify(req.initial), req.nr, req.na);
        const data: PortraitData = {
          grid: p.grid(),
          nr: req.nr,
          na: req.na,
          rMax: p.rMax(),
          rCentres: p.rCentres(),
          alphaCentres: p.alphaCentres(),
          rStar: p.rStar() ?? null,
          fixedPointInvariant: p.fixedPointInvariant() ?? null,
          level: p.level() ?? null,
        };
        p.free();
        post({ type: 'portrait', id: req.id, portrait: data }, [data.grid.buffer]);
      } catch (e) {
        post({ type: 'error', id: req.id, ...failureOf(e) });
      }
      break;
    case 'stability':
      stabilitySweep(req).catch((e: unknown) => post({ type: 'error', id: req.id, ...failureOf(e) }));
      break;
    case 'tile':
    case 'cancelTiles':
      post({ type: 'error', id: 'id' in req ? req.id : -1, code: 'internal', message: `the engine worker computes no tiles (${req.type})` });
      break;
    case 'transitions':
      try {
        post({
          type: 'transitions',
          id: req.id,
          transitions: JSON.parse(transitions(JSON.stringify(req.params), req.lo, req.hi, TRANSITION_SAMPLES)) as Transition[],
        });
      } catch (e) {
        post({ type: 'error', id: req.id, ...failureOf(e) });
      }
      break;
    case 'analysis':
      try {
        const result = JSON.parse(analysis(JSON.stringify(req.params), JSON.stringify(req.initial))) as AnalysisResult;
        post({ type: 'analysis', id: req.id, result });
      } catch (e) {
        post({ type: 'error', id: req.id, ...failureOf(e) });
      }
      break;
  }
}

self.onmessage = (e: MessageEvent<Request>) => {
  void ready
    .then(() => handle(e.data))
    .catch((err: unknown) => {
      const id = 'id' in e.data ? e.data.id : -1;
      post({ type: 'error', id, code: 'internal', message: `engine failed to start: ${failureOf(err).message}` });
    });
};

void ready.then((kernel) => post({ type: 'ready', engine: engineVersion(), kernel }));
