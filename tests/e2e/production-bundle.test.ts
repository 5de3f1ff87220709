// The production build holds no test hook: neither the page's `window.__rototaxis`, nor the tile
// workers' crash message, nor the core's trap (they exist only in `vite build --mode test`, whose
// bundle this test reads too, so that it would see a hook if one leaked).
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';

/** What only the test hooks contain. */
const HOOKS = ['__rototaxis', 'crashTileWorker', 'trapForTest', 'trap_for_test', 'test hook', 'trap requested by a test'];

function files(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const p = join(dir, name);
    return statSync(p).isDirectory() ? files(p) : [p];
  });
}

function hooksIn(dir: string): Record<string, string[]> {
  const found: Record<string, string[]> = {};
  for (const f of files(dir).filter((p) => /\.(js|html|wasm)$/.test(p))) {
    const text = readFileSync(f).toString('latin1');
    const hits = HOOKS.filter((h) => text.includes(h));
    if (hits.length) found[f] = hits;
  }
  return found;
}

describe('the production bundle', () => {
  it('dist/ (the site and the offline file) and the committed WASM hold no test hook', () => {
    expect(hooksIn('dist')).toEqual({});
    expect(hooksIn('web/wasm/pkg')).toEqual({});
  });

  it('while the test build does hold them (so the check above can see one)', () => {
    const found = Object.values(hooksIn('dist-test')).flat();
    for (const h of ['__rototaxis', 'crashTileWorker', 'trapForTest']) expect(found).toContain(h);
  });

  it('Plotly’s chunk, and only it, starts with V8’s compile hint (vite.config.ts, eagerCompileHint)', () => {
    const HINT = '//# allFunctionsCalledOnLoad';
    const chunks = readdirSync('dist/assets').filter((f) => f.endsWith('.js'));
    const hinted = chunks.filter((f) => readFileSync(join('dist/assets', f), 'utf8').startsWith(HINT));
    expect(hinted).toHaveLength(1);
    expect(hinted[0]).toMatch(/^plotly-basic\.min-.*\.js$/);
  });

  it('the offline file holds each WASM build once, gzipped, not a data: URL in every worker', () => {
    const html = readFileSync('dist/offline/index.html', 'latin1');
    expect(html).not.toContain('data:application/wasm');
    // the two builds as base64 strings of gzip streams (1f 8b 08: "H4sI" in base64), nothing else
    expect(html.match(/[`'"]H4sI/g)?.length).toBe(2);
  });
});
