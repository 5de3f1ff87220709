// The offline build's workers: inlined into the one HTML file as classic (IIFE) workers, since a
// module worker from a blob: URL fails when the page is opened from file://. The WASM is in the
// file once, gzipped (virtual:core-wasm-gz, made by vite.offline.config.ts), and every worker
// gets it as its first message (web/src/worker/wasm-source.inline.ts).

import EngineWorker from '../worker/engine.worker.ts?worker&inline';
import FitWorker from '../worker/fit.worker.ts?worker&inline';
import TileWorker from '../worker/tile.worker.ts?worker&inline';
import ZipWorker from '../worker/zip.worker.ts?worker&inline';
import { scalarGz, simdGz } from 'virtual:core-wasm-gz';

import { CORE_WASM_MESSAGE, type CoreWasmMessage } from '../shared/core-wasm';
import { workerName, type KernelChoice } from '../shared/kernel';

let builds: CoreWasmMessage | null = null;

function bytes(base64: string): Uint8Array<ArrayBuffer> {
  const s = atob(base64);
  const out = new Uint8Array(s.length);
  for (let i = 0; i < s.length; i++) out[i] = s.charCodeAt(i);
  return out;
}

/** Hand the WASM to a new worker (a copy: each worker unzips and instantiates its own). */
function withCore(worker: Worker): Worker {
  builds ??= { type: CORE_WASM_MESSAGE, simd: bytes(simdGz), scalar: bytes(scalarGz) };
  worker.postMessage(builds);
  return worker;
}

export function createEngineWorker(kernel: KernelChoice): Worker {
  return withCore(new EngineWorker({ name: workerName('engine', kernel) }));
}

export function createTileWorker(kernel: KernelChoice): Worker {
  return withCore(new TileWorker({ name: workerName('tile', kernel) }));
}

export function createFitWorker(kernel: KernelChoice): Worker {
  return withCore(new FitWorker({ name: workerName('fit', kernel) }));
}

export function createZipWorker(): Worker {
  return new ZipWorker({ name: 'zip' });
}
