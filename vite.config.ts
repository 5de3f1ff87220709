import { readFileSync } from 'node:fs';
import { defineConfig } from 'vite';

// the physics core's version, carried by cache keys and exported data
const engine = /^version = "([^"]+)"/m.exec(readFileSync(new URL('./wasm-core/Cargo.toml', import.meta.url), 'utf8'))?.[1] ?? 'unknown';

export default defineConfig({
  root: 'web',
  base: './',
  publicDir: '../public',
  build: {
    outDir: '../dist',
    emptyOutDir: true,
    target: 'es2022',
    chunkSizeWarningLimit: 6000,
  },
  worker: { format: 'es' },
  define: { ENGINE_VERSION: JSON.stringify(engine) },
  server: { open: !process.env.CI && !process.env.NO_OPEN },
});
