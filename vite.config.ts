import { existsSync, readFileSync } from 'node:fs';
import { defineConfig, type Plugin, type UserConfig } from 'vite';
import { PRESETS, presetChip, presetLink } from './web/src/state/figures.ts';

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

/** Whether `npm start` can open a browser here: a desktop (macOS, Windows, or X11/Wayland with
 *  xdg-open on the PATH), not CI, not NO_OPEN. Elsewhere vite prints the URL alone, with no
 *  "spawn xdg-open ENOENT" stack trace after it. */
export function canOpenBrowser(env: NodeJS.ProcessEnv = process.env, platform: NodeJS.Platform = process.platform): boolean {
  if (env.CI || env.NO_OPEN) return false;
  if (platform === 'darwin' || platform === 'win32') return true;
  const display = Boolean(env.DISPLAY || env.WAYLAND_DISPLAY);
  const path = (env.PATH ?? '').split(':');
  return display && path.some((dir) => dir !== '' && existsSync(`${dir}/xdg-open`));
}

/** The header's figure chips, written into index.html, so that the header has its final size at
 *  the first paint and nothing below it moves when the script runs (no layout shift). */
function figureChips(): Plugin {
  const attr = (t: string) => t.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;');
  return {
    name: 'rototaxis-figure-chips',
    transformIndexHtml(html) {
      const chips = PRESETS.map((p) => {
        const c = presetChip(p);
        return `<a data-preset="${p.id}" title="${attr(c.title)}" href="${attr(presetLink(p))}">${attr(c.label)}</a>`;
      }).join('');
      return html.replace(
        '<nav id="presets" class="presets" aria-label="Paper figures"></nav>',
        `<nav id="presets" class="presets" aria-label="Paper figures">${chips}</nav>`,
      );
    },
  };
}

/**
 * Plotly's chunk starts with V8's explicit compile hint (Chromium 136 and later; a comment to
 * every other engine): its functions are compiled on a background thread while it loads, not
 * one by one on the main thread as its evaluation calls them. Without it the evaluation was one
 * task of 107–122 ms on an idle page here (86 % of it lazy compilation, in a trace), 180 ms and
 * more under random use; with it no frame of the import reaches 50 ms. The page's own bundle
 * gains nothing from it: a cold load stalled as long, for more work on the background threads.
 */
export function eagerCompileHint(chunk: { name: string }): string {
  return chunk.name.startsWith('plotly') ? '//# allFunctionsCalledOnLoad' : '';
}

export function config(mode: string): UserConfig {
  const test = mode === 'test';
  return {
    root: 'web',
    base: './',
    publicDir: '../public',
    plugins: test ? [testHooks(), figureChips()] : [figureChips()],
    build: {
      outDir: test ? '../dist-test' : '../dist',
      emptyOutDir: true,
      target: 'es2022',
      chunkSizeWarningLimit: 6000,
      // the test build keeps maps beside its bundles (never referenced from them), so that a long
      // frame's script offset names its source (scripts/source-of.mjs)
      sourcemap: test ? 'hidden' : false,
      rolldownOptions: { output: { postBanner: eagerCompileHint } },
    },
    worker: { format: 'es', plugins: () => (test ? [testHooks()] : []) },
    define: { ENGINE_VERSION: JSON.stringify(engine) },
    server: { open: canOpenBrowser() },
  };
}

export default defineConfig(({ mode }) => config(mode));
