// The offline build's WASM: the page holds each build once, gzipped (workers.inline.ts), and
// posts both to every worker as its first message, instead of every worker carrying its own
// copies as data: URLs (four copies, 2.6 MB of the one file). The worker unzips the one it runs.

import { CORE_WASM_MESSAGE, type CoreWasmMessage } from '../shared/core-wasm';
import type { Kernel } from '../shared/kernel';

declare const self: DedicatedWorkerGlobalScope;

// listening from the module's first line: the page posts the builds right after `new Worker`
const received = new Promise<CoreWasmMessage>((resolve) => {
  const listen = (e: MessageEvent) => {
    if ((e.data as { type?: string } | null)?.type !== CORE_WASM_MESSAGE) return;
    // the worker's own handler (set later) never sees it
    e.stopImmediatePropagation();
    self.removeEventListener('message', listen);
    resolve(e.data as CoreWasmMessage);
  };
  self.addEventListener('message', listen);
});

export async function wasmSource(kernel: Kernel): Promise<string | ArrayBuffer> {
  const { simd, scalar } = await received;
  const gz = kernel === 'scalar' ? scalar : simd;
  return new Response(new Blob([gz]).stream().pipeThrough(new DecompressionStream('gzip'))).arrayBuffer();
}
