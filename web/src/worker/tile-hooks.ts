// The tile worker's test hooks: none in the production build. The test build (`vite build
// --mode test`, see vite.config.ts) swaps this module for tile-hooks.testing.ts.

/** A message the tile protocol does not know: handled by a test hook? */
export function testMessage(_msg: { type: string }): boolean {
  return false;
}

/** Called between two chunks of a tile. */
export function betweenChunks(): void {}
