// The offline build's workers: inlined into the one HTML file as classic (IIFE) workers, since a
// module worker from a blob: URL fails when the page is opened from file://.

import EngineWorker from '../worker/engine.worker.ts?worker&inline';
import TileWorker from '../worker/tile.worker.ts?worker&inline';

import { workerName, type KernelChoice } from '../shared/kernel';

export function createEngineWorker(kernel: KernelChoice): Worker {
  return new EngineWorker({ name: workerName('engine', kernel) });
}

export function createTileWorker(kernel: KernelChoice): Worker {
  return new TileWorker({ name: workerName('tile', kernel) });
}
