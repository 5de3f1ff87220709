// `npm run bench`: printed figures, never assertions. The Fig. 4 grid: m = 0.2, γ = 0.5,
// γ_R = 0.2, μ̃ = 1, 128×128, T = 200, cut-off 100, single thread, native and WASM in one run.
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { initSync, TileRun } from '../web/wasm/pkg/rototaxis_core.js';

const N = 128;
const T = 200;
const CUTOFF = 100;
const DT = 0.025;

const nativeBench = (early) =>
  JSON.parse(
    execFileSync('wasm-core/target/release/rototaxis', ['bench', '--n', String(N), '--t', String(T), '--cutoff', String(CUTOFF), '--dt', String(DT), '--early', early], {
      encoding: 'utf8',
      stdio: ['ignore', 'pipe', 'ignore'],
    }),
  );
const native = nativeBench('settle');
const nativeBrute = nativeBench('off');

initSync({ module: readFileSync('web/wasm/pkg/rototaxis_core_bg.wasm') });
const params = { m: 0.2, mu: 1, l: 1, gamma: 0.5, gamma_r: 0.2, v0: 2, omega: 1, torque_m: 0, noise_t: 0, noise_r: 0, seed: 1 };
const grid = { nx: N, ny: N, phi_min: -Math.PI, phi_max: Math.PI, r_min: 0, r_max: 10, theta0: 0, init_velocity: 'rest' };
const settings = { model: 'inertial', t_end: T, cutoff: CUTOFF, dt: DT, early: { escape: false, settle: true } };
function wasmRun(s = settings) {
  const tile = new TileRun(JSON.stringify(params), JSON.stringify(grid), JSON.stringify({ col0: 0, row0: 0, cols: N, rows: N }), JSON.stringify(s));
  const t0 = performance.now();
  tile.run(Number.MAX_SAFE_INTEGER);
  const secs = (performance.now() - t0) / 1000;
  const codes = tile.codes();
  tile.free();
  return { secs, codes };
}
wasmRun(); // warm-up: compile tiers
const best = [wasmRun(), wasmRun()].sort((a, b) => a.secs - b.secs)[0];
const wasmRate = (N * N) / best.secs;
const brute = { ...settings, early: { escape: false, settle: false } };
const bestBrute = [wasmRun(brute), wasmRun(brute)].sort((a, b) => a.secs - b.secs)[0];
const wasmBruteRate = (N * N) / bestBrute.secs;
const same = JSON.stringify(Array.from(best.codes)) === JSON.stringify(
  JSON.parse(execFileSync('wasm-core/target/release/rototaxis', ['phase-diagram', '--m', '0.2', '--gamma-r', '0.2', '--nx', String(N), '--ny', String(N), '--t', String(T), '--cutoff', String(CUTOFF), '--dt', String(DT), '--threads', '2'], { encoding: 'utf8', maxBuffer: 1 << 28 })).codes,
);
const fmt = (v) => Math.round(v).toLocaleString('en-US');
console.log(`Fig. 4 grid ${N}×${N}, m = 0.2, T = ${T}, cut-off ${CUTOFF}, RK4 dt = ${DT}, one thread`);
console.log(`  brute force: native ${fmt(nativeBrute.cells_per_second)} cells/s, WASM (Node ${process.version}, simd128) ${fmt(wasmBruteRate)} cells/s = ${(wasmBruteRate / nativeBrute.cells_per_second).toFixed(2)} × native`);
console.log(`  default (exact shortcut: settled cells stop): native ${fmt(native.cells_per_second)} cells/s, WASM ${fmt(wasmRate)} cells/s = ${(wasmRate / native.cells_per_second).toFixed(2)} × native`);
console.log(`  same codes as native: ${same}`);

// ---- in the browser: slider release → coarse 64² map and full 256² map, two tile workers ----
const { launchChromium, startPreview } = await import('./chromium.mjs');
const server = await startPreview();
const browser = await launchChromium();
const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
await page.goto(`${server.url}?v=1&m=0.2&gr=0.2&res=256&play=0`);
const idle = () => page.waitForFunction(() => document.documentElement.dataset.state === 'idle', undefined, { timeout: 120000 });
await idle();
const workers = await page.evaluate(() => Math.max(2, Math.min(8, navigator.hardwareConcurrency || 2)));
const rows = [];
for (const m of ['0.21', '0.19', '0.18']) {
  await page.evaluate((m) => {
    const input = document.querySelector('#ctl-m');
    input.value = m;
    input.dispatchEvent(new Event('change'));
  }, m);
  await idle();
  rows.push({ m, ...(await page.evaluate(() => window.__rototaxis.mapTimings)) });
}
await browser.close();
await server.close();
console.log(`Browser (Chromium, ${workers} tile workers), Fig. 4 parameters, 256×256, T = 200, cut-off 50:`);
for (const r of rows) console.log(`  m = ${r.m}: coarse 64×64 map ${Math.round(r.coarseMs)} ms, full 256×256 map ${Math.round(r.fullMs)} ms after the change`);
