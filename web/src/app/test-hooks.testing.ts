// The page's test hooks, in the test build only (vite.config.ts swaps test-hooks.ts for this
// file in `--mode test`). `window.__rototaxis` holds the page's internals for the browser tests
// and the benchmarks, and `crashTileWorker(i, reason)` makes tile worker i crash or trap
// (tile-hooks.testing.ts).

interface Internals {
  phase?: { scheduler: unknown };
  [key: string]: unknown;
}

export function exposeForTests(internals: Internals): void {
  const crashTileWorker = (i: number, reason: 'crash' | 'trap' = 'crash') => {
    // the workers start with the first tiles: start them, so that worker i exists to be told
    const scheduler = internals.phase?.scheduler as { slots?: { worker: Worker }[]; startWorkers?: () => void } | undefined;
    scheduler?.startWorkers?.();
    const slots = scheduler?.slots;
    slots?.[i]?.worker.postMessage({ type: 'crash', reason });
  };
  internals.crashTileWorker = crashTileWorker;
  (window as unknown as { __rototaxis: unknown }).__rototaxis = internals;
}
