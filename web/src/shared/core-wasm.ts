// The offline build's hand-over of the WASM from the page to its workers (see
// web/src/worker/wasm-source.inline.ts): the message's name and shape.

export const CORE_WASM_MESSAGE = 'core-wasm';

export interface CoreWasmMessage {
  type: typeof CORE_WASM_MESSAGE;
  /** the simd128 build, gzipped */
  simd: Uint8Array<ArrayBuffer>;
  /** the scalar build, gzipped */
  scalar: Uint8Array<ArrayBuffer>;
}
