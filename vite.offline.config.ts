// The one-file offline build: dist/offline/index.html with the page, both workers (classic,
// inlined) and the WASM inside, so it works when opened from file:// with no network. The two
// WASM builds are in the file once, gzipped and base64 (the page hands them to its workers),
// not as a data: URL in every worker.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';
import { defineConfig, mergeConfig, type Plugin } from 'vite';
import { viteSingleFile } from 'vite-plugin-singlefile';
import { config } from './vite.config';

const inlineWorkers = fileURLToPath(new URL('./web/src/app/workers.inline.ts', import.meta.url));
const inlineWasmSource = fileURLToPath(new URL('./web/src/worker/wasm-source.inline.ts', import.meta.url));

/** `virtual:core-wasm-gz`: both WASM builds, gzipped (level 9) and base64. */
function coreWasmGz(): Plugin {
  const id = '\0core-wasm-gz';
  const gz = (file: string) => gzipSync(readFileSync(new URL(`./web/wasm/pkg/${file}`, import.meta.url)), { level: 9 }).toString('base64');
  return {
    name: 'rototaxis-core-wasm-gz',
    resolveId: (source) => (source === 'virtual:core-wasm-gz' ? id : null),
    load: (source) =>
      source === id
        ? `export const simdGz = ${JSON.stringify(gz('rototaxis_core_bg.wasm'))};\nexport const scalarGz = ${JSON.stringify(gz('rototaxis_core_scalar_bg.wasm'))};\n`
        : null,
  };
}

/** The glue's default WASM address (`new URL('…_bg.wasm', import.meta.url)`), which would inline
 *  the WASM into every worker: the offline workers always pass the bytes to `init`. */
function noDefaultWasm(): Plugin {
  return {
    name: 'rototaxis-no-default-wasm',
    enforce: 'pre',
    transform(code, id) {
      if (!id.endsWith('rototaxis_core.js')) return null;
      const out = code.replace(/new URL\('rototaxis_core_bg\.wasm', import\.meta\.url\)/, "undefined /* the offline build passes the WASM's bytes */");
      if (out === code) this.error("the WASM glue's default address was not found: the offline build would carry the WASM in every worker");
      return out;
    },
  };
}

export default mergeConfig(
  config('production'),
  defineConfig({
    plugins: [
      // everything is inline in the one file, which the page's 'self'-only policy would block
      {
        name: 'offline-csp',
        transformIndexHtml: (html: string) => html.replace(/<!-- only the page's own[^>]*-->\s*<meta\s+http-equiv="Content-Security-Policy"[^>]*\/>/, ''),
      },
      coreWasmGz(),
      viteSingleFile({ removeViteModuleLoader: true }),
    ],
    resolve: {
      alias: [
        { find: /^(\.\.?\/app|\.)\/workers$/, replacement: inlineWorkers },
        { find: /^\.\/wasm-source$/, replacement: inlineWasmSource },
      ],
    },
    worker: { format: 'iife', plugins: () => [noDefaultWasm()] },
    build: {
      outDir: '../dist/offline',
      emptyOutDir: false,
      assetsInlineLimit: 100_000_000,
      chunkSizeWarningLimit: 100_000,
    },
  }),
);
