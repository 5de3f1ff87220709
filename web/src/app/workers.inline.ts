// The offline build's workers: inlined into the one HTML file as classic (IIFE) workers, since a
// module worker from a blob: URL fails when the page is opened from file://.

import EngineWorker from '../worker/engine.worker.ts?worker&inline';
import TileWorker from '../worker/tile.worker.ts?worker&inline';

export function createEngineWorker(): Worker {
  return new EngineWorker();
}

export function createTileWorker(): Worker {
  return new TileWorker();
}
