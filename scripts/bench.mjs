// `npm run bench`: printed figures, never assertions. The Fig. 4 grid: m = 0.2, γ = 0.5,
// γ_R = 0.2, μ̃ = 1, 128×128, T = 200, single thread, native and both WASM builds in one run;
// then the six Fig. 4 panels against brute force, each figure next to its target (issue #14);
// then the page in Chromium.
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';

const N = 128;
const T = 200;
const CLI = 'wasm-core/target/release/rototaxis';
const fmt = (v) => Math.round(v).toLocaleString('en-US');

const nativeBench = ({ m = 0.2, dt = 0.09, cutoff, method = 'auto', early = 'off', refine = 1, tile = 16, isa = 'auto' }) =>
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
        '--method',
        method,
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
  { dt: 0.09, cutoff: 100, note: 'the step the maps ask for' },
  { dt: 0.025, cutoff: 100, note: "brute force's step" },
]) {
  console.log(`Fig. 4 grid ${N}×${N}, m = 0.2, T = ${T}, cut-off ${cutoff}, the default method (auto) at dt = ${dt} (${note}), one thread, no shortcut`);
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

// ---- the maps against brute force on the six Fig. 4 panels (native, one thread, cut-off 50) ----
// Brute force: RK4 at dt = 0.025, no shortcut (the maps' integration before the convergence study).
// Each time is the best of five runs (this machine's timings scatter by ±10 %).
const converged = (name) =>
  readFileSync(`wasm-core/tests/fixtures/converged/${name}.txt`, 'utf8')
    .split('\n')
    .filter((l) => /^[012]+$/.test(l))
    .join('')
    .split('')
    .map(Number);
const mapCodes = (m, flags) =>
  JSON.parse(
    execFileSync(CLI, ['phase-diagram', '--m', String(m), '--gamma-r', '0.2', '--nx', String(N), '--ny', String(N), '--threads', '2', ...flags], {
      encoding: 'utf8',
      maxBuffer: 1 << 28,
    }),
  ).codes;
const differ = (a, b) => a.reduce((n, c, i) => n + (c !== b[i] ? 1 : 0), 0);
const best = (opts) => Math.min(...[0, 1, 2, 3, 4].map(() => nativeBench(opts).seconds));
const BRUTE = { dt: 0.025, cutoff: 50, method: 'rk4', early: 'off' };
const DEFAULT = { dt: 0.09, cutoff: 50, method: 'auto', early: 'settle' };
console.log(`\nSix Fig. 4 panels, ${N}×${N}, T = ${T}, cut-off 50, native, one thread: speed-up over brute force (RK4 dt = 0.025, no shortcut)`);
const panels = [0.08, 0.1, 0.15, 0.2, 0.25, 0.4];
const modes = [
  { short: 'default', label: 'exact default: auto (RK4 here) dt = 0.09, settled cells stop', ...DEFAULT },
  { short: 'no shortcut', label: 'auto dt = 0.09, no shortcut', ...DEFAULT, early: 'off' },
  { short: 'ETDRK4', label: 'ETDRK4 dt = 0.09, settled cells stop', ...DEFAULT, method: 'etdrk4' },
  { short: '+escapes', label: 'exact: default + certified escapes', ...DEFAULT, early: 'all' },
  { short: 'DP5', label: 'DP5 rtol 1e-4 per lane, settled cells stop', cutoff: 50, method: 'dopri5', early: 'settle' },
  { short: 'refine 4', label: 'APPROXIMATE: default + refinement 4', ...DEFAULT, refine: 4 },
];
const logs = modes.map(() => 0);
const changed = { brute: 0, converged: 0, cells: 0 };
for (const m of panels) {
  const brute = best({ m, ...BRUTE });
  const row = modes.map((mode, i) => {
    const speedup = brute / best({ m, ...mode });
    logs[i] += Math.log(speedup);
    return `${speedup.toFixed(2)}×`;
  });
  const codes = mapCodes(m, []);
  const dBrute = differ(codes, mapCodes(m, ['--method', 'rk4', '--dt', '0.025', '--early', 'off']));
  const dConv = differ(codes, converged(`fig4-m${m}-${N}`));
  changed.brute += dBrute;
  changed.converged += dConv;
  changed.cells += codes.length;
  console.log(
    `  m = ${m}: brute force ${brute.toFixed(3)} s; ${modes.map((md, i) => `${md.short} ${row[i]}`).join(', ')}; the default changes ${dBrute} cells against brute force, ${dConv} against the converged map`,
  );
}
for (const [i, mode] of modes.entries())
  console.log(`  geometric mean, ${mode.label}: ${Math.exp(logs[i] / panels.length).toFixed(2)}×${i === 0 ? '   (target ≥ 5×)' : ''}`);
const pct = (n) => ((100 * n) / changed.cells).toFixed(3);
console.log(
  `  cells the default changes: ${pct(changed.brute)} % against brute force, ${pct(changed.converged)} % against the converged maps   (target ≤ 0.05 %)`,
);
console.log('  the exact shortcuts change 0 cells (tests/early_stopping.rs); refinement: see tests/refinement.rs');
// the cost of a certificate that cannot fire: m = 0.05 has no stable circle, Fig. 4 a and b have
// circles that decay too slowly to be reached within T (early.rs): no check is made
// (on and off interleaved, the best of seven each: the difference is then this machine's noise)
for (const m of [0.05, 0.08, 0.1]) {
  let [on, off] = [Infinity, Infinity];
  for (let i = 0; i < 7; i++) {
    on = Math.min(on, nativeBench({ m, ...DEFAULT }).seconds);
    off = Math.min(off, nativeBench({ m, ...DEFAULT, early: 'off' }).seconds);
  }
  console.log(
    `  m = ${m}: settle shortcut on ${on.toFixed(3)} s vs off ${off.toFixed(3)} s: ${((100 * (on - off)) / off).toFixed(1)} % overhead   (target < 3 %)`,
  );
}

// ---- noisy ensembles (issue #15): swimmer-steps per second, native (one thread) and WASM (Node) ----
{
  const n = 1000;
  const flags = [
    '--m',
    '0.2',
    '--gamma-r',
    '0.2',
    '--noise-t',
    '0.001',
    '--noise-r',
    '0.01',
    '--n',
    String(n),
    '--t',
    '200',
    '--samples',
    '201',
    '--dt',
    '0.01',
  ];
  const t0 = performance.now();
  const native = JSON.parse(execFileSync(CLI, ['ensemble', ...flags, '--threads', '1'], { encoding: 'utf8', maxBuffer: 1 << 26 }));
  const nativeSecs = (performance.now() - t0) / 1000;
  const steps = n * 20000;
  const core = builds[0].core;
  const p = { ...params, noise_t: 0.001, noise_r: 0.01 };
  const run = new core.EnsembleRun(
    JSON.stringify(p),
    JSON.stringify({ r0: 2.5, theta0: 0, phi0: Math.PI / 4, init_velocity: 'rest' }),
    JSON.stringify({ model: 'inertial', n, t_end: 200, samples: 201, dt: 0.01, cutoff: 50, spread_r: 0, spread_phi: 0, bins: 40 }),
  );
  const t1 = performance.now();
  while (!run.run(200_000)) {}
  const wasmSecs = (performance.now() - t1) / 1000;
  const same = JSON.stringify(JSON.parse(run.stats()).msd) === JSON.stringify(native.msd);
  run.free();
  console.log(`\nEnsemble: ${n} inertial swimmers to T = 200 at dt = 0.01 (Fig. 4 d, D_t = 0.001, D_r = 0.01), one thread`);
  console.log(
    `  native ${fmt(steps / nativeSecs)} swimmer-steps/s (${nativeSecs.toFixed(2)} s); WASM simd128 (Node) ${fmt(steps / wasmSecs)} swimmer-steps/s (${wasmSecs.toFixed(2)} s); same MSD bits: ${same}   (target in the page: ≤ 2 s on two workers)`,
  );
}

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
  for (const m of ['0.21', '0.19', '0.18', '0.22', '0.17', '0.23']) {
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
// a noise ensemble in the page: 1,000 inertial swimmers to T = 200 (Fig. 4 d, D_t = 0.001, D_r = 0.01)
await page.goto(`${server.url}?v=1&m=0.2&gr=0.2&Dt=0.001&Dr=0.01&T=200&ensN=1000&map=0&portrait=0&play=0`);
await idle();
const ensembleMs = await page.evaluate(async () => {
  const t0 = performance.now();
  const box = document.querySelector('#ctl-ens');
  box.checked = true;
  box.dispatchEvent(new Event('change'));
  await new Promise((resolve) => {
    const done = () => (document.querySelector('figure.ensemble')?.getAttribute('data-state') === 'idle' ? resolve() : requestAnimationFrame(done));
    requestAnimationFrame(done);
  });
  return performance.now() - t0;
});
// a noisy probability map (issue #15): Fig. 4 d with D_t = D_r = 10⁻⁴, 128², K = 16, after a
// move of the D_r slider (the noise-free map beside it is cached)
await page.goto(`${server.url}?v=1&m=0.2&g=0.5&gr=0.2&Dt=1e-4&Dr=1e-4&pmap=1&pK=16&res=128&play=0&portrait=0`);
await idle();
const probabilityRows = [];
for (const dr of ['1.1e-4', '1.2e-4']) {
  await page.evaluate((dr) => {
    const input = document.querySelector('#ctl-Dr');
    input.value = dr;
    input.dispatchEvent(new Event('change'));
  }, dr);
  await idle();
  probabilityRows.push(await page.evaluate(() => ({ ...window.__rototaxis.phase.probability.sink.timings })));
}
await browser.close();
await server.close();
const fastest = (key) => Math.min(...probabilityRows.map((r) => r[key]));
console.log(
  `\nNoisy probability map in the page, 128², K = 16 (Fig. 4 d, D_t = D_r ≈ 10⁻⁴), after a D_r change: first pass (32², K = 8) ${(fastest('firstPassMs') / 1000).toFixed(2)} s (target ≤ 2 s), 128² at K = 8 ${(fastest('fullFirstMs') / 1000).toFixed(1)} s, K = 16 ${(fastest('completeMs') / 1000).toFixed(1)} s`,
);
console.log(`\nBrowser (Chromium, ${workers} tile workers), Fig. 4 parameters, 256×256, T = 200, cut-off 50:`);
const median = (a) => [...a].sort((x, y) => x - y)[Math.floor(a.length / 2)];
console.log(`  noise ensemble, 1,000 inertial swimmers to T = 200 (engine worker): ${(ensembleMs / 1000).toFixed(1)} s   (target ≤ 2 s)`);
for (const r of results) {
  const each = r.rows.map((row) => `m = ${row.m}: ${Math.round(row.coarseMs)}/${Math.round(row.fullMs)}`).join(', ');
  console.log(`  ${r.label}: coarse/full ms ${each}`);
  console.log(
    `  ${r.label}, median: coarse 64×64 map ${Math.round(median(r.rows.map((x) => x.coarseMs)))} ms (target ≤ 100), full 256×256 map ${Math.round(median(r.rows.map((x) => x.fullMs)))} ms (target ≤ 400) after the change`,
  );
}
