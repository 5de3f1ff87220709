// `npm run bench`: printed figures, never assertions. The Fig. 4 grid: m = 0.2, γ = 0.5,
// γ_R = 0.2, μ̃ = 1, 128×128, T = 200, single thread, native and both WASM builds in one run;
// then the six Fig. 4 panels with the shortcuts; then the page in Chromium.
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';

const N = 128;
const T = 200;
const CLI = 'wasm-core/target/release/rototaxis';
const fmt = (v) => Math.round(v).toLocaleString('en-US');

const nativeBench = ({ m = 0.2, dt, cutoff, early = 'off', refine = 1, tile = 16, isa = 'auto' }) =>
  JSON.parse(
    execFileSync(
      CLI,
      [
        'bench',
        '--m',
        String(m),
        '--n',
        String(N),
        '--t',
        String(T),
        '--cutoff',
        String(cutoff),
        '--dt',
        String(dt),
        '--early',
        early,
        '--refine',
        String(refine),
        '--tile',
        String(tile),
        '--isa',
        isa,
      ],
      {
        encoding: 'utf8',
        stdio: ['ignore', 'pipe', 'ignore'],
      },
    ),
  );

/** One module instance per build: the glue is initialised once per instance. */
async function wasmBuild(file, tag) {
  const core = await import(`../web/wasm/pkg/rototaxis_core.js?${tag}`);
  core.initSync({ module: readFileSync(file) });
  return core;
}
const builds = [
  { name: 'simd128', core: await wasmBuild('web/wasm/pkg/rototaxis_core_bg.wasm', 'simd128') },
  { name: 'scalar', core: await wasmBuild('web/wasm/pkg/rototaxis_core_scalar_bg.wasm', 'scalar') },
];

const params = { m: 0.2, mu: 1, l: 1, gamma: 0.5, gamma_r: 0.2, v0: 2, omega: 1, torque_m: 0, noise_t: 0, noise_r: 0, seed: 1 };
const grid = { nx: N, ny: N, phi_min: -Math.PI, phi_max: Math.PI, r_min: 0, r_max: 10, theta0: 0, init_velocity: 'rest' };
const EARLY = { off: { escape: false, settle: false }, settle: { escape: false, settle: true } };

/** Best of two timed runs (after a warm-up) of the whole grid as one tile. */
function wasmRate(core, { dt, cutoff, early = 'off' }) {
  const settings = { model: 'inertial', t_end: T, cutoff, dt, early: EARLY[early], refine: 1 };
  const run = () => {
    const tile = new core.TileRun(
      JSON.stringify(params),
      JSON.stringify(grid),
      JSON.stringify({ col0: 0, row0: 0, cols: N, rows: N }),
      JSON.stringify(settings),
    );
    const t0 = performance.now();
    tile.run(Number.MAX_SAFE_INTEGER);
    const secs = (performance.now() - t0) / 1000;
    const codes = Array.from(tile.codes());
    tile.free();
    return { rate: (N * N) / secs, codes };
  };
  run();
  const [a, b] = [run(), run()];
  return { rate: Math.max(a.rate, b.rate), codes: a.codes };
}

for (const { dt, cutoff, note } of [
  { dt: 0.1, cutoff: 100, note: "the issue's reference grid" },
  { dt: 0.025, cutoff: 100, note: 'the step the maps use' },
]) {
  console.log(`Fig. 4 grid ${N}×${N}, m = 0.2, T = ${T}, cut-off ${cutoff}, RK4 dt = ${dt} (${note}), one thread, brute force`);
  const native = nativeBench({ dt, cutoff });
  const nativeCodes = JSON.parse(
    execFileSync(
      CLI,
      [
        'phase-diagram',
        '--m',
        '0.2',
        '--gamma-r',
        '0.2',
        '--nx',
        String(N),
        '--ny',
        String(N),
        '--t',
        String(T),
        '--cutoff',
        String(cutoff),
        '--dt',
        String(dt),
        '--early',
        'off',
        '--threads',
        '2',
      ],
      { encoding: 'utf8', maxBuffer: 1 << 28 },
    ),
  ).codes;
  const baseline = nativeBench({ dt, cutoff, isa: 'baseline' });
  console.log(
    `  native (AVX2, 4 f64 per register): ${fmt(native.cells_per_second)} cells/s; native without AVX2 (SSE2, 2 per register, the width of simd128): ${fmt(baseline.cells_per_second)} cells/s`,
  );
  for (const b of builds) {
    const w = wasmRate(b.core, { dt, cutoff });
    const same = JSON.stringify(w.codes) === JSON.stringify(nativeCodes);
    console.log(
      `  WASM ${b.name} (Node ${process.version}): ${fmt(w.rate)} cells/s = ${(w.rate / native.cells_per_second).toFixed(2)} × native, ${(w.rate / baseline.cells_per_second).toFixed(2)} × native at equal SIMD width; same codes as native: ${same}`,
    );
  }
}

// ---- the shortcuts on the six Fig. 4 panels (native, one thread, the maps' dt and cut-off) ----
console.log(`\nSix Fig. 4 panels, ${N}×${N}, T = ${T}, cut-off 50, dt = 0.025, native, one thread (16-cell tiles for refinement, as the page at 128²)`);
const panels = [0.08, 0.1, 0.15, 0.2, 0.25, 0.4];
const modes = [
  { label: 'exact: settled cells stop (default)', early: 'settle' },
  { label: 'exact: settled cells and certified escapes', early: 'all' },
  { label: 'APPROXIMATE: default + refinement 2', early: 'settle', refine: 2 },
  { label: 'APPROXIMATE: default + refinement 4', early: 'settle', refine: 4 },
];
const sums = modes.map(() => 0);
for (const m of panels) {
  const brute = nativeBench({ m, dt: 0.025, cutoff: 50 });
  const row = modes.map((mode, i) => {
    const r = nativeBench({ m, dt: 0.025, cutoff: 50, ...mode });
    const speedup = brute.seconds / r.seconds;
    sums[i] += speedup;
    return `${speedup.toFixed(2)}×`;
  });
  console.log(
    `  m = ${m}: brute force ${fmt(brute.cells_per_second)} cells/s; speed-up ${modes.map((md, i) => `${md.refine ? `refine ${md.refine}` : md.early} ${row[i]}`).join(', ')}`,
  );
}
for (const [i, mode] of modes.entries()) console.log(`  average speed-up, ${mode.label}: ${(sums[i] / panels.length).toFixed(2)}×`);
console.log('  cells changed: 0 for the exact modes (tests/early_stopping.rs); refinement: see tests/refinement.rs');

// ---- in the browser: slider release → coarse 64² map and full 256² map, two tile workers ----
const { launchChromium, startPreview } = await import('./chromium.mjs');
const server = await startPreview();
const browser = await launchChromium();
const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
const idle = () => page.waitForFunction(() => document.documentElement.dataset.state === 'idle', undefined, { timeout: 120000 });
async function browserRows(query) {
  await page.goto(`${server.url}?v=1&m=0.2&gr=0.2&res=256&play=0${query}`);
  await idle();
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
  return rows;
}
const workers = await page.evaluate(() => Math.max(2, Math.min(8, navigator.hardwareConcurrency || 2)));
const runs = [
  { label: 'default (exact)', query: '' },
  { label: 'kernel=scalar', query: '&kernel=scalar' },
  { label: 'APPROXIMATE refine=4', query: '&refine=4' },
];
const results = [];
for (const r of runs) results.push({ ...r, rows: await browserRows(r.query) });
await browser.close();
await server.close();
console.log(`\nBrowser (Chromium, ${workers} tile workers), Fig. 4 parameters, 256×256, T = 200, cut-off 50:`);
for (const r of results) {
  for (const row of r.rows)
    console.log(`  ${r.label}, m = ${row.m}: coarse 64×64 map ${Math.round(row.coarseMs)} ms, full 256×256 map ${Math.round(row.fullMs)} ms after the change`);
}
