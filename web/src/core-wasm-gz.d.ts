// The offline build's virtual module (vite.offline.config.ts): both WASM builds, gzipped, base64.
declare module 'virtual:core-wasm-gz' {
  export const simdGz: string;
  export const scalarGz: string;
}
