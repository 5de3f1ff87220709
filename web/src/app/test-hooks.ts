// The page's test hooks: none in the production build. The test build (`vite build --mode
// test`, see vite.config.ts) swaps this module for test-hooks.testing.ts, which exposes the
// page's internals to the browser tests as `window.__rototaxis`.

export function exposeForTests(_internals: Record<string, unknown>): void {}
