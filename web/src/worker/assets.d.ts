// Vite's `?url` imports, for the worker build (which leaves out vite/client's DOM types).
declare module '*.wasm?url' {
  const url: string;
  export default url;
}
