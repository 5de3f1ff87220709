// `npm run convergence`: the accuracy each map cell needs, measured (docs/physics.md, "Accuracy of
// the maps"). For each of the nine test maps it computes two converged solutions — RK4 at
// dt = 0.00625 and adaptive Dormand–Prince 5(4) at rtol 1e-10, no shortcut — checks that they
// agree, writes the RK4 one to wasm-core/tests/fixtures/converged/ (which tests/convergence.rs
// compares the page's maps with), and prints, for every candidate integration, the cells that
// differ from it and the right-hand-side evaluations it spends per cell. About 6 minutes on two
// cores; not part of `npm test`, which reads the committed fixtures.
//
//   npm run convergence                 the whole study, fixtures rewritten
//   npm run convergence -- --no-write   the study only
import { execFileSync } from 'node:child_process';
import { mkdirSync, writeFileSync } from 'node:fs';
import { availableParallelism } from 'node:os';
import { join } from 'node:path';

const CLI = process.env.ROTOTAXIS_CLI ?? 'wasm-core/target/release/rototaxis';
const FIXTURES = 'wasm-core/tests/fixtures/converged';
const write = !process.argv.includes('--no-write');
const threads = String(Math.max(1, availableParallelism()));

/** The nine test maps: the six Fig. 4 panels and Fig. 5 at 128², and two at 256² (m = 0.05 with its islands, and Fig. 4 d). */
const fig4 = (m) => ['--m', String(m), '--gamma-r', '0.2'];
const MAPS = [
  ...[0.08, 0.1, 0.15, 0.2, 0.25, 0.4].map((m) => ({ name: `fig4-m${m}-128`, flags: fig4(m), n: 128 })),
  { name: 'fig5-128', flags: ['--m', '0.15', '--gamma', '0.5', '--v0', '2', '--gamma-r', '0.25'], n: 128 },
  { name: 'fig4-m0.05-256', flags: fig4(0.05), n: 256 },
  { name: 'fig4-m0.2-256', flags: fig4(0.2), n: 256 },
];
const COMMON = ['--t', '200', '--cutoff', '50', '--threads', threads];

/** The candidates: fixed-step RK4 (the kernel the maps run, no shortcut) and adaptive DP5. */
const CANDIDATES = [
  ...[0.025, 0.05, 0.08, 0.09, 0.1, 0.125, 0.15].map((dt) => ({ label: `RK4 dt=${dt}`, flags: ['--dt', String(dt), '--early', 'off'], evalsPerStep: 4 })),
  { label: 'RK4 dt=0.09 + shortcuts (the default)', flags: [], evalsPerStep: 4 },
  // the per-lane adaptive kernel; `steps` counts its trial steps, six evaluations each (FSAL)
  ...['1e-4', '1e-5', '1e-6'].map((r) => ({ label: `DP5 rtol=${r}`, flags: ['--method', 'dopri5', '--rtol', r, '--early', 'off'], evalsPerStep: 6 })),
];

function map(m, extra) {
  const out = execFileSync(CLI, ['phase-diagram', ...m.flags, '--nx', String(m.n), '--ny', String(m.n), ...COMMON, ...extra], {
    encoding: 'utf8',
    maxBuffer: 1 << 30,
  });
  return JSON.parse(out);
}

const differ = (a, b) => a.reduce((n, c, i) => n + (c !== b[i] ? 1 : 0), 0);
const BOUND = 0.0005; // at most 0.05 % of the cells may differ from the converged map

console.log(`Convergence study: T = 200, cut-off 50, the converged map = RK4 dt = 0.00625 = DP5 rtol 1e-10 (checked per map); ${threads} threads`);
const worst = new Map(CANDIDATES.map((c) => [c.label, 0]));
const evals = new Map(CANDIDATES.map((c) => [c.label, []]));
for (const m of MAPS) {
  const rk4 = map(m, ['--dt', '0.00625', '--early', 'off']);
  const dp5 = map(m, ['--method', 'reference', '--rtol', '1e-10']);
  const disagree = differ(rk4.codes, dp5.codes);
  const cells = rk4.codes.length;
  console.log(
    `\n${m.name} (${m.flags.join(' ')}, ${m.n}²): the two converged maps differ in ${disagree} cells; confined ${(rk4.confined_fraction * 100).toFixed(2)} %`,
  );
  if (disagree > 0) {
    console.error(`  the references disagree: no fixture written for ${m.name}`);
    process.exitCode = 1;
    continue;
  }
  if (write) {
    mkdirSync(FIXTURES, { recursive: true });
    const header = { name: m.name, params: rk4.params, grid: rk4.grid, settings: { t_end: 200, cutoff: 50 }, engine: rk4.engine };
    const rows = [];
    for (let r = 0; r < m.n; r++) rows.push(rk4.codes.slice(r * m.n, (r + 1) * m.n).join(''));
    const text = [
      `# The converged map ${m.name}: RK4 dt = 0.00625, no shortcut, equal in every cell to DP5 at rtol 1e-10.`,
      '# Written by `npm run convergence`; one row of codes per line (0 confined, 1 escaped, 2 failed), the first line the smallest R.',
      JSON.stringify(header),
      ...rows,
      '',
    ].join('\n');
    writeFileSync(join(FIXTURES, `${m.name}.txt`), text);
  }
  for (const c of CANDIDATES) {
    const r = map(m, c.flags);
    const d = differ(r.codes, rk4.codes);
    const perCell = (r.steps * c.evalsPerStep) / cells;
    worst.set(c.label, Math.max(worst.get(c.label), d / cells));
    evals.get(c.label).push(perCell);
    const flag = d / cells > BOUND ? '  ✗ beyond 0.05 %' : '';
    console.log(
      `  ${c.label.padEnd(38)} ${String(d).padStart(6)} cells differ (${((100 * d) / cells).toFixed(3)} %), ${Math.round(perCell).toLocaleString('en-US').padStart(7)} rhs evaluations per cell${flag}`,
    );
  }
}
console.log('\nSummary: worst share of cells that differ from the converged map, and the geometric mean of the evaluations per cell');
for (const c of CANDIDATES) {
  const e = evals.get(c.label);
  const gm = Math.exp(e.reduce((s, v) => s + Math.log(v), 0) / e.length);
  console.log(
    `  ${c.label.padEnd(38)} worst ${(100 * worst.get(c.label)).toFixed(3)} %  ${Math.round(gm).toLocaleString('en-US').padStart(7)} evaluations per cell${worst.get(c.label) > BOUND ? '  ✗' : ''}`,
  );
}
