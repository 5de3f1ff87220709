import { existsSync, readFileSync } from 'node:fs';
import { defineConfig, type Plugin, type UserConfig } from 'vite';

// the physics core's version, carried by cache keys and exported data
const engine = /^version = "([^"]+)"/m.exec(readFileSync(new URL('./wasm-core/Cargo.toml', import.meta.url), 'utf8'))?.[1] ?? 'unknown';

/**
 * The test build (`vite build --mode test`, into dist-test/): every module with a sibling
 * `NAME.testing.ts` is replaced by it, and the WASM glue by the one built with the core's
 * `test-hooks` feature (web/wasm/pkg-test/). The production build holds no test hook; a unit
 * test reads it to make sure.
 */
function testHooks(): Plugin {
  return {
    name: 'rototaxis-test-hooks',
    enforce: 'pre',
    async resolveId(source, importer, options) {
      if (source.includes('/wasm/pkg/')) return this.resolve(source.replace('/wasm/pkg/', '/wasm/pkg-test/'), importer, { ...options, skipSelf: true });
      const r = await this.resolve(source, importer, { ...options, skipSelf: true });
      if (!r?.id.endsWith('.ts') || r.id.endsWith('.testing.ts')) return r;
      const testing = r.id.replace(/\.ts$/, '.testing.ts');
      return existsSync(testing) && importer !== testing ? testing : r;
    },
  };
}

export function config(mode: string): UserConfig {
  const test = mode === 'test';
  return {
    root: 'web',
    base: './',
    publicDir: '../public',
    plugins: test ? [testHooks()] : [],
    build: {
      outDir: test ? '../dist-test' : '../dist',
      emptyOutDir: true,
      target: 'es2022',
      chunkSizeWarningLimit: 6000,
    },
    worker: { format: 'es', plugins: () => (test ? [testHooks()] : []) },
    define: { ENGINE_VERSION: JSON.stringify(engine) },
    server: { open: !process.env.CI && !process.env.NO_OPEN },
  };
}

export default defineConfig(({ mode }) => config(mode));
