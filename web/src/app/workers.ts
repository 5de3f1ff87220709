// Where the workers come from: module workers next to the page (dist/). The one-file offline
// build swaps this module for workers.inline.ts (see vite.offline.config.ts).

import { workerName, type KernelChoice } from '../shared/kernel';

export function createEngineWorker(kernel: KernelChoice): Worker {
  return new Worker(new URL('../worker/engine.worker.ts', import.meta.url), { type: 'module', name: workerName('engine', kernel) });
}

export function createTileWorker(kernel: KernelChoice): Worker {
  return new Worker(new URL('../worker/tile.worker.ts', import.meta.url), { type: 'module', name: workerName('tile', kernel) });
}

export function createFitWorker(kernel: KernelChoice): Worker {
  return new Worker(new URL('../worker/fit.worker.ts', import.meta.url), { type: 'module', name: workerName('fit', kernel) });
}

/** A figure bundle's zip (no WASM): one per bundle, ended when it has answered. */
export function createZipWorker(): Worker {
  return new Worker(new URL('../worker/zip.worker.ts', import.meta.url), { type: 'module', name: 'zip' });
}
