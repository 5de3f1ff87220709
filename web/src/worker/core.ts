// Loads the physics core in a worker: the simd128 build where the browser validates 128-bit
// SIMD, the scalar build elsewhere (or when the page asks for it with kernel=…). Both builds
// come from the same source with no fused multiply-add, so they give the same bits.

import init from '../../wasm/pkg/rototaxis_core.js';
import { simd } from 'wasm-feature-detect';
import { kernelFromWorkerName, type Kernel } from '../shared/kernel';
import { wasmSource } from './wasm-source';

declare const self: DedicatedWorkerGlobalScope;

/** Instantiate the core; resolves to the build that runs. */
export async function loadCore(): Promise<Kernel> {
  const wanted = kernelFromWorkerName(self.name);
  const kernel: Kernel = wanted !== 'scalar' && (await simd()) ? 'simd128' : 'scalar';
  await init({ module_or_path: await wasmSource(kernel) });
  return kernel;
}
