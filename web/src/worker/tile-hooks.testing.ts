// The tile worker's test hooks, in the test build only (vite.config.ts swaps tile-hooks.ts for
// this file in `--mode test`, and every import of web/wasm/pkg/ for web/wasm/pkg-test/, the core
// built with `--features test-hooks`, which this file imports directly):
//   { type: 'crash' }                  die with an uncaught error before the next chunk
//   { type: 'crash', reason: 'trap' }  trap inside the WASM kernel at the next chunk

import { trapForTest } from '../../wasm/pkg-test/rototaxis_core.js';

let trapNext = false;

export function testMessage(msg: { type: string; reason?: string }): boolean {
  if (msg.type !== 'crash') return false;
  if (msg.reason === 'trap') trapNext = true;
  else
    setTimeout(() => {
      throw new Error('tile worker crashed (test hook)');
    });
  return true;
}

export function betweenChunks(): void {
  if (trapNext) {
    trapNext = false;
    trapForTest();
  }
}
