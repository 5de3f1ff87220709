// `npm run bench`, the tile kernel's rate in integration steps per second of one worker, three
// ways, the same committed WASM build (web/wasm/pkg, simd128) and the same map (the Fig. 4 grid at
// m = 0.2, 128 × 128, T = 200, cut-off 50, no shortcut):
// - in Node, one thread;
// - in Chromium, one module worker on an empty page (nothing else running);
// - in the page, the tile workers' own count while the default page computes its map
//   (PhaseSection.workerStats: the steps and the milliseconds inside the workers).
// Printed figures, never assertions: if Chromium alone reaches Node's rate, the page's own
// work is what slows its workers; if not, the browser's WASM is.
import { readFileSync } from 'node:fs';
import { launchChromium, startPreview, waitIdle } from './chromium.mjs';
import { serveStatic } from './static-gzip.mjs';

const PKG = 'web/wasm/pkg';
const params = { m: 0.2, mu: 1, l: 1, gamma: 0.5, gamma_r: 0.2, v0: 2, omega: 1, torque_m: 0, noise_t: 0, noise_r: 0, seed: 1 };
const grid = { nx: 128, ny: 128, phi_min: -Math.PI, phi_max: Math.PI, r_min: 0, r_max: 10, theta0: 0, init_velocity: 'rest' };
// no shortcut: every cell integrated to T or the cut-off, so that the three count the same work
const settings = { model: 'inertial', t_end: 200, cutoff: 50, early: { escape: false, settle: false }, refine: 1 };
/** One row of tiles at a time, as the page cuts a map: 128 × 16 cells each. */
const ROWS = 16;

/** The map in tiles on `TileRun` (the glue's class), after a warm-up tile; steps per second. */
function kernelRate(TileRun) {
  const json = JSON.stringify;
  const run = (rect, t) => {
    const tile = new TileRun(json(params), json(grid), json(rect), json({ ...settings, t_end: t }));
    while (!tile.run(60_000)) {}
    const steps = tile.steps();
    tile.free();
    return steps;
  };
  // the page's warm-up tile (tile.worker.ts), then the map twice: the first pass as the page's
  // first map after its start runs, the second on code the optimising compiler has finished
  run({ col0: 0, row0: 0, cols: 8, rows: 8 }, 20);
  const pass = () => {
    const t0 = performance.now();
    let steps = 0;
    for (let row0 = 0; row0 < grid.ny; row0 += ROWS) steps += run({ col0: 0, row0, cols: grid.nx, rows: ROWS }, settings.t_end);
    return { steps, ms: performance.now() - t0 };
  };
  const first = pass();
  return { first, second: pass() };
}

const rate = ({ steps, ms }) => `${(steps / ms / 1000).toFixed(1)} M steps/s (${(steps / 1e6).toFixed(0)} M steps in ${(ms / 1000).toFixed(2)} s)`;

// Node
const glue = await import(`../${PKG}/rototaxis_core.js`);
glue.initSync({ module: readFileSync(`${PKG}/rototaxis_core_bg.wasm`) });
const node = kernelRate(glue.TileRun);

// Chromium, a worker alone
const browser = await launchChromium();
const pkg = await serveStatic(PKG);
const alone = await (async () => {
  const page = await browser.newPage();
  await page.goto(`${pkg.url}STAMP.json`);
  const source = `import init, { TileRun } from '${pkg.url}rototaxis_core.js';
await init();
const kernelRate = ${kernelRate.toString()};
const params = ${JSON.stringify(params)}, grid = ${JSON.stringify(grid)}, settings = ${JSON.stringify(settings)}, ROWS = ${ROWS};
postMessage(kernelRate(TileRun));`;
  const r = await page.evaluate(
    (src) =>
      new Promise((resolve, reject) => {
        const w = new Worker(URL.createObjectURL(new Blob([src], { type: 'text/javascript' })), { type: 'module' });
        w.onmessage = (e) => resolve(e.data);
        w.onerror = (e) => reject(new Error(e.message));
      }),
    source,
  );
  await page.close();
  return r;
})();
await pkg.close();

// the page: its own workers, while the default page computes its 128² map (and draws the rest)
const preview = await startPreview('test');
const inPage = await (async () => {
  const page = await browser.newPage({ viewport: { width: 1366, height: 768 } });
  await page.goto(`${preview.url}?v=1&m=0.2&gr=0.2&res=128&mapT=200&cut=50&early=off&refine=off`);
  await waitIdle(page);
  const s = await page.evaluate(() => window.__rototaxis.phase.workerStats);
  await page.close();
  return s;
})();
await preview.close();
await browser.close();

console.log('\nThe tile kernel, one worker, Fig. 4 grid 128² at m = 0.2, T = 200 (the committed simd128 build):');
const both = (r) => `first pass ${rate(r.first)}; second ${rate(r.second)}`;
console.log(`  Node, one thread:                    ${both(node)}`);
console.log(`  Chromium, a worker alone:            ${both(alone)}`);
console.log(`  the page's workers during its map:   ${rate(inPage)}   (its first map: two workers on this machine's cores, while the page plays and draws)`);
