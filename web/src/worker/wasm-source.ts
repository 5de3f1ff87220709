// Where a worker's WASM comes from: the two builds beside the page (dist/assets/). The one-file
// offline build swaps this module for wasm-source.inline.ts, where the page hands them over.

import simdWasm from '../../wasm/pkg/rototaxis_core_bg.wasm?url';
import scalarWasm from '../../wasm/pkg/rototaxis_core_scalar_bg.wasm?url';
import type { Kernel } from '../shared/kernel';

/** The build of `kernel`, as wasm-bindgen's `init` takes it. */
export async function wasmSource(kernel: Kernel): Promise<string | ArrayBuffer> {
  return kernel === 'scalar' ? scalarWasm : simdWasm;
}
