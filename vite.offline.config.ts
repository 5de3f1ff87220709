// The one-file offline build: dist/offline/index.html with the page, both workers (classic,
// inlined) and the WASM (a data: URL) inside, so it works when opened from file:// with no network.
import { fileURLToPath } from 'node:url';
import { defineConfig, mergeConfig } from 'vite';
import { viteSingleFile } from 'vite-plugin-singlefile';
import { config } from './vite.config';

const inlineWorkers = fileURLToPath(new URL('./web/src/app/workers.inline.ts', import.meta.url));

export default mergeConfig(
  config('production'),
  defineConfig({
    plugins: [
      // everything is inline in the one file, which the page's 'self'-only policy would block
      {
        name: 'offline-csp',
        transformIndexHtml: (html: string) => html.replace(/<!-- only the page's own[^>]*-->\s*<meta\s+http-equiv="Content-Security-Policy"[^>]*\/>/, ''),
      },
      viteSingleFile({ removeViteModuleLoader: true }),
    ],
    resolve: { alias: [{ find: /^(\.\.?\/app|\.)\/workers$/, replacement: inlineWorkers }] },
    worker: { format: 'iife' },
    build: {
      outDir: '../dist/offline',
      emptyOutDir: false,
      assetsInlineLimit: 100_000_000,
      chunkSizeWarningLimit: 100_000,
    },
  }),
);
