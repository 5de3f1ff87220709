// Where the workers come from: module workers next to the page (dist/). The one-file offline
// build swaps this module for workers.inline.ts (see vite.offline.config.ts).

export function createEngineWorker(): Worker {
  return new Worker(new URL('../worker/engine.worker.ts', import.meta.url), { type: 'module' });
}

export function createTileWorker(): Worker {
  return new Worker(new URL('../worker/tile.worker.ts', import.meta.url), { type: 'module' });
}
