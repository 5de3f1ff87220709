// The tile worker's test hooks, in the test build only (vite.config.ts swaps tile-hooks.ts for
// this file in `--mode test`, and the WASM glue for the one built with `--features test-hooks`):
//   { type: 'crash' }                  die with an uncaught error before the next chunk
//   { type: 'crash', reason: 'trap' }  trap inside the WASM kernel at the next chunk

import { trapForTest } from '../../wasm/pkg/rototaxis_core.js';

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
