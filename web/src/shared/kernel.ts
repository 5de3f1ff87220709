// Which build of the WASM core the workers run. The page passes its choice in the worker's name
// (the one thing a worker knows before its first message).

export type Kernel = 'simd128' | 'scalar';
export type KernelChoice = 'auto' | Kernel;

export function workerName(role: 'tile' | 'engine' | 'fit', choice: KernelChoice): string {
  return `${role} kernel=${choice}`;
}

export function kernelFromWorkerName(name: string): KernelChoice {
  const m = /kernel=(auto|simd128|scalar)\b/.exec(name);
  return m ? (m[1] as KernelChoice) : 'auto';
}
