// `npm run convergence`: the accuracy of the maps, measured (docs/physics.md, "Accuracy of the
// maps"). Two studies, each against converged solutions computed here:
//
// 1. The paper's nine maps (the six Fig. 4 panels and Fig. 5 at 128², and m = 0.05 and 0.2 at
//    256²): the converged map is classical RK4 at dt = 0.00625 and DP5 at rtol 1e-10, equal in
//    every cell; written to wasm-core/tests/fixtures/converged/.
// 2. The domain study: a seeded random sample of the whole box the sliders, the planes and the CLI
//    let a user reach (both models, μ̃ of both signs, every initial-velocity convention, M ≠ 0,
//    ω ≠ 1, m down to the planes' 0.001, γ and γ_R up to the sliders' 5), plus its stiffest
//    corners. At each point a 32² map (smaller where the references would cost too much) against
//    two independent references, DP5 at rtol 1e-10 and classical RK4 at a quarter of its stable
//    step (and at most 0.01), and DP5 again from starts moved by 1e-8 in R and φ: a cell is
//    decided where all three agree. A cell on a domain wall, or in a chaotic region where a 1e-8
//    change of the start changes the fate by T, is undecided and left out (no run in double
//    precision determines it). Written to wasm-core/tests/fixtures/domain.jsonl, which
//    `cargo test` (tests/domain.rs) holds the maps to.
//
// It prints, for every candidate integration, the cells off and the worst maps with where they
// are. About half an hour on two cores; not part of `npm test`, which reads the fixtures.
//
//   npm run convergence                      both studies, fixtures rewritten
//   npm run convergence -- --paper           the nine maps only
//   npm run convergence -- --domain          the domain study only
//   npm run convergence -- --no-write        the studies only
//   npm run convergence -- --points 40       a smaller domain sample (the first 40 points)
//   npm run convergence -- --fixtures        the candidates against the committed references
//                                            (no reference is recomputed, nothing written:
//                                            minutes, for a change of the kernels)
import { execFileSync } from 'node:child_process';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { availableParallelism } from 'node:os';
import { join } from 'node:path';

const CLI = process.env.ROTOTAXIS_CLI ?? 'wasm-core/target/release/rototaxis';
const FIXTURES = 'wasm-core/tests/fixtures';
const args = process.argv.slice(2);
const fromFixtures = args.includes('--fixtures');
const write = !args.includes('--no-write') && !fromFixtures;
const only = args.includes('--paper') ? 'paper' : args.includes('--domain') ? 'domain' : 'both';
const pointsFlag = args.indexOf('--points');
const threads = String(Math.max(1, availableParallelism()));

/** At most this share of the cells of a map may differ from the converged one (the paper's maps). */
const PAPER_BOUND = 0.0005;
/** The domain study's bound: per map, and over every decided cell of the sample. */
const MAP_BOUND = 0.005;
const OVERALL_BOUND = 0.0005;
/** A map whose references disagree on more than this share of its cells is sensitive to its
 *  starts (chaotic at T): no cell-wise bound holds there at any step, so it is reported apart and
 *  held only to differ no more than the references differ from each other (tests/domain.rs). */
const SENSITIVE = 0.05;

/** The CLI's JSON; a run that exits 1 (part of it failed: its JSON says which) is read too. */
function cli(argv) {
  try {
    return JSON.parse(execFileSync(CLI, argv, { encoding: 'utf8', maxBuffer: 1 << 30, stdio: ['ignore', 'pipe', 'ignore'] }));
  } catch (e) {
    if (e.status === 1 && e.stdout) return JSON.parse(e.stdout);
    throw e;
  }
}

const differ = (a, b) => a.reduce((n, c, i) => n + (c !== b[i] ? 1 : 0), 0);
const pct = (x) => `${(100 * x).toFixed(3)} %`;

// ---------------------------------------------------------------------------------------------
// 1. the paper's nine maps

const fig4 = (m) => ['--m', String(m), '--gamma-r', '0.2'];
const PAPER_MAPS = [
  ...[0.08, 0.1, 0.15, 0.2, 0.25, 0.4].map((m) => ({ name: `fig4-m${m}-128`, flags: fig4(m), n: 128 })),
  { name: 'fig5-128', flags: ['--m', '0.15', '--gamma', '0.5', '--v0', '2', '--gamma-r', '0.25'], n: 128 },
  { name: 'fig4-m0.05-256', flags: fig4(0.05), n: 256 },
  { name: 'fig4-m0.2-256', flags: fig4(0.2), n: 256 },
];
const PAPER_COMMON = ['--t', '200', '--cutoff', '50', '--threads', threads];

/** The candidates: the kernel the maps run (no shortcut) at several steps, the default, and DP5. */
const PAPER_CANDIDATES = [
  ...[0.025, 0.05, 0.09].map((dt) => ({ label: `RK4 dt=${dt}`, flags: ['--method', 'rk4', '--dt', String(dt), '--early', 'off'] })),
  ...[0.05, 0.09].map((dt) => ({ label: `ETDRK4 dt=${dt}`, flags: ['--dt', String(dt), '--early', 'off'] })),
  { label: 'auto dt=0.09 + settle (the default)', flags: [] },
  { label: 'ETDRK4 dt=0.09 + settle', flags: ['--method', 'etdrk4'] },
  { label: 'DP5 rtol=1e-4', flags: ['--method', 'dopri5', '--early', 'off'] },
];

/** A committed converged map, as the CLI's JSON would have it (codes only). */
function paperFixture(name) {
  const text = readFileSync(join(FIXTURES, 'converged', `${name}.txt`), 'utf8');
  const lines = text.split('\n').filter((l) => l && !l.startsWith('#'));
  const codes = lines.slice(1).flatMap((row) => [...row].map(Number));
  return { codes, confined_fraction: codes.filter((c) => c === 0).length / codes.length };
}

/** The committed domain study's converged codes by point name. */
function domainFixtures() {
  const text = readFileSync(join(FIXTURES, 'domain.jsonl'), 'utf8');
  const points = text
    .split('\n')
    .filter((l) => l && !l.startsWith('#'))
    .map((l) => JSON.parse(l));
  return new Map(points.map((p) => [p.name, p]));
}

function paperStudy() {
  const paperMap = (m, extra) => cli(['phase-diagram', ...m.flags, '--nx', String(m.n), '--ny', String(m.n), ...PAPER_COMMON, ...extra]);
  console.log(`The paper's maps: T = 200, cut-off 50, the converged map = RK4 dt = 0.00625 = DP5 rtol 1e-10 (checked per map); ${threads} threads`);
  const worst = new Map(PAPER_CANDIDATES.map((c) => [c.label, 0]));
  for (const m of PAPER_MAPS) {
    const rk4 = fromFixtures ? paperFixture(m.name) : paperMap(m, ['--method', 'rk4', '--dt', '0.00625', '--early', 'off']);
    const dp5 = fromFixtures ? rk4 : paperMap(m, ['--method', 'reference', '--rtol', '1e-10']);
    const disagree = differ(rk4.codes, dp5.codes);
    const cells = rk4.codes.length;
    console.log(`\n${m.name} (${m.flags.join(' ')}, ${m.n}²): the two converged maps differ in ${disagree} cells; confined ${pct(rk4.confined_fraction)}`);
    if (disagree > 0) {
      console.error(`  the references disagree: no fixture written for ${m.name}`);
      process.exitCode = 1;
      continue;
    }
    if (write) {
      mkdirSync(join(FIXTURES, 'converged'), { recursive: true });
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
      writeFileSync(join(FIXTURES, 'converged', `${m.name}.txt`), text);
    }
    for (const c of PAPER_CANDIDATES) {
      const r = paperMap(m, c.flags);
      const d = differ(r.codes, rk4.codes);
      worst.set(c.label, Math.max(worst.get(c.label), d / cells));
      const flag = d / cells > PAPER_BOUND ? '  ✗ beyond 0.05 %' : '';
      const dt = r.integration ? `dt ${Number(r.integration.used.toPrecision(4))}` : 'adaptive';
      console.log(
        `  ${c.label.padEnd(40)} ${String(d).padStart(6)} cells differ (${pct(d / cells)}), ${dt}, ${Math.round(r.steps / cells).toLocaleString('en-US')} steps per cell${flag}`,
      );
    }
  }
  console.log('\nThe paper maps, worst share of cells that differ from the converged map:');
  for (const c of PAPER_CANDIDATES) console.log(`  ${c.label.padEnd(40)} ${pct(worst.get(c.label))}${worst.get(c.label) > PAPER_BOUND ? '  ✗' : ''}`);
}

// ---------------------------------------------------------------------------------------------
// 2. the domain study

/** mulberry32: a small seeded generator, so the sample is the same on every machine. */
function generator(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const SEED = 20261219;
const SAMPLE = 240;

/** A point of the allowed box: its flags. */
function samplePoint(u, k) {
  const log = (a, b) => Math.exp(Math.log(a) + u() * (Math.log(b) - Math.log(a)));
  const pick = (xs) => xs[Math.min(xs.length - 1, Math.floor(u() * xs.length))];
  const model = u() < 0.25 ? 'overdamped' : 'inertial';
  const gamma = log(0.05, 5);
  const paperUnits = u() < 0.5;
  const p = {
    model,
    m: log(0.001, 2),
    gamma,
    gamma_r: log(0.01, 5),
    mu: -1 + 2 * u(),
    l: paperUnits ? 1 : 0.1 + 2.9 * u(),
    omega: paperUnits ? 1 : -3 + 6 * u(),
    v0: paperUnits ? 1 / gamma : 10 * u(),
    torque_m: u() < 0.3 ? -1 + 2 * u() : 0,
    init_velocity: pick(['rest', 'fluid', 'swim']),
    t: log(10, 1000),
    cutoff: log(5, 500),
    r_max: log(2, 30),
  };
  return { name: `d${String(k).padStart(3, '0')}`, ...p };
}

/** The stiffest corners the sliders and the planes reach, and the issue's reported points. */
/** The paper's units at the Fig. 5 friction (v0 = 1/γ, l = ω = 1), the map the page opens with. */
const PAPER_UNITS = { model: 'inertial', gamma: 0.5, mu: 1, l: 1, omega: 1, v0: 2, torque_m: 0, init_velocity: 'rest', t: 200, cutoff: 50, r_max: 10 };
const CORNERS = [
  { ...PAPER_UNITS, name: 'corner-light-stiff', m: 0.01, gamma: 5, gamma_r: 5, l: 0.1, omega: 3, v0: 10, t: 20 },
  { ...PAPER_UNITS, name: 'corner-plane-light', m: 0.001, gamma: 5, gamma_r: 5, v0: 0.2, t: 50 },
  {
    ...PAPER_UNITS,
    name: 'corner-heavy-spin',
    m: 2,
    gamma: 0.05,
    gamma_r: 0.01,
    l: 3,
    omega: 3,
    v0: 10,
    torque_m: 1,
    init_velocity: 'swim',
    t: 50,
    cutoff: 500,
    r_max: 30,
  },
  {
    ...PAPER_UNITS,
    name: 'corner-negative-mu',
    m: 0.01,
    gamma: 0.05,
    gamma_r: 0.01,
    mu: -1,
    l: 0.1,
    omega: -3,
    v0: 10,
    torque_m: -1,
    init_velocity: 'fluid',
    t: 50,
    cutoff: 5,
  },
  { ...PAPER_UNITS, name: 'issue-m0.02-gr0.3033', m: 0.02, gamma_r: 0.3033 },
  { ...PAPER_UNITS, name: 'issue-m0.032-gr0.25', m: 0.032, gamma_r: 0.25 },
  { ...PAPER_UNITS, name: 'issue-m0.03-gr1', m: 0.03, gamma_r: 1 },
  { ...PAPER_UNITS, name: 'od-kappa5', model: 'overdamped', m: 1, gamma_r: 0.1 },
  { ...PAPER_UNITS, name: 'od-kappa20', model: 'overdamped', m: 2, gamma_r: 0.05 },
  { ...PAPER_UNITS, name: 'od-kappa-negative', model: 'overdamped', m: 2, gamma_r: 0.01, mu: -1, l: 3, omega: 3, torque_m: 0.5 },
];

function pointFlags(p) {
  const f = (k, v) => [`--${k}`, String(v)];
  return [
    ...f('model', p.model),
    ...f('m', p.m),
    ...f('gamma', p.gamma),
    ...f('gamma-r', p.gamma_r),
    ...f('mu', p.mu),
    ...f('l', p.l),
    ...f('omega', p.omega),
    ...f('v0', p.v0),
    ...f('torque-m', p.torque_m),
    ...f('init-velocity', p.init_velocity),
    ...f('t', p.t),
    ...f('cutoff', p.cutoff),
    ...f('r-max', p.r_max),
  ];
}

/** Cells per side at a point: 32, fewer where the references' work would pass about 1.5e9
 *  right-hand-side evaluations. ρ (wasm-core/src/step_limit.rs) is 2/ETDRK4's stable step and
 *  `friction` 2/classical RK4's (max(ρ, γ/m, γ_R/J)); DP5 at rtol 1e-10 takes about 100 steps per
 *  unit of ρT where oscillations set its step, and friction·T/3 where a stiff decay does. */
function side(p, rho, friction) {
  let n = 32;
  while (n > 8 && n * n * p.t * (100 * rho + friction / 3) * 6 > 1.5e9) n /= 2;
  return n;
}

function domainStudy() {
  const count = pointsFlag >= 0 ? Number(args[pointsFlag + 1]) : SAMPLE;
  const u = generator(SEED);
  const points = [...CORNERS];
  for (let k = 0; k < SAMPLE; k++) {
    const p = samplePoint(u, k);
    if (k < count) points.push(p);
  }
  console.log(
    `\nThe domain study: ${points.length} points (${CORNERS.length} corners, ${points.length - CORNERS.length} of the seeded sample ${SEED}); per map ≤ ${pct(MAP_BOUND)}, overall ≤ ${pct(OVERALL_BOUND)} of the decided cells; ${threads} threads`,
  );
  const candidates = [
    { label: 'the default (auto dt 0.09; overdamped: the orbit)', flags: [] },
    { label: 'ETDRK4 without shortcut', flags: ['--method', 'etdrk4', '--early', 'off'] },
    { label: 'RK4 dt 0.09 (stability-limited)', flags: ['--method', 'rk4', '--early', 'off'] },
    { label: 'DP5 rtol 1e-4', flags: ['--method', 'dopri5', '--early', 'off'] },
  ];
  const totals = candidates.map(() => ({ off: 0, worst: [] }));
  let decided = 0;
  let undecided = 0;
  const sensitive = [];
  const lines = [];
  const fixtures = fromFixtures ? domainFixtures() : null;
  for (const p of points) {
    const started = Date.now();
    const cell = pointFlags(p).filter((a, i, all) => all[i - 1] !== '--r-max' && a !== '--r-max');
    let n;
    let ref;
    let dp5;
    let rk4Limit;
    if (fixtures) {
      const f = fixtures.get(p.name);
      n = f.grid.nx;
      ref = [...f.codes].map(Number);
    } else {
      // ρ from ETDRK4's limit 2/ρ (asked for by name: auto may run RK4), and RK4's own limit
      rk4Limit = cli(['classify', ...cell, '--method', 'rk4']).integration.limit;
      const rho = 2 / cli(['classify', ...cell, '--method', 'etdrk4']).integration.limit;
      n = side(p, rho, 2 / rk4Limit);
    }
    const base = [...pointFlags(p), '--nx', String(n), '--ny', String(n), '--threads', threads];
    if (!fixtures) {
      dp5 = cli(['phase-diagram', ...base, '--method', 'reference', '--rtol', '1e-10']);
      const dtRk4 = Math.min(0.01, rk4Limit / 4);
      const rk4 = cli(['phase-diagram', ...base, '--method', 'rk4', '--dt', String(dtRk4), '--early', 'off']);
      // the same starts moved by 1e-8: a fate that changes with them is not determined
      const nudged = base.map((a, i) => (['--r-max'].includes(base[i - 1]) ? String(Number(a) + 1e-8) : a));
      const moved = cli([
        'phase-diagram',
        ...nudged,
        '--r-min',
        '1e-8',
        '--phi-min',
        String(-Math.PI + 1e-8),
        '--phi-max',
        String(Math.PI + 1e-8),
        '--method',
        'reference',
        '--rtol',
        '1e-10',
      ]);
      ref = dp5.codes.map((c, i) => (c === rk4.codes[i] && c === moved.codes[i] && c !== 2 ? c : 9));
    }
    const open = ref.filter((c) => c === 9).length;
    if (open / ref.length > SENSITIVE) sensitive.push({ name: p.name, open, cells: ref.length });
    else {
      decided += ref.length - open;
      undecided += open;
    }
    const offs = candidates.map((c, k) => {
      const r = cli(['phase-diagram', ...base, ...c.flags]);
      const d = r.codes.reduce((s, code, i) => s + (ref[i] !== 9 && code !== ref[i] ? 1 : 0), 0);
      const share = d / (ref.length - open || 1);
      if (open / ref.length <= SENSITIVE) {
        totals[k].off += d;
        totals[k].worst.push({ name: p.name, share, d, cells: ref.length - open, p, dt: r.integration?.used });
      }
      return d;
    });
    console.log(
      `${p.name.padEnd(22)} ${n}² ${p.model.padEnd(10)} m ${p.m.toPrecision(3)} γ ${p.gamma.toPrecision(3)} γ_R ${p.gamma_r.toPrecision(3)} μ̃ ${p.mu.toFixed(2)} l ${p.l.toFixed(2)} ω ${p.omega.toFixed(2)} v0 ${p.v0.toFixed(2)} M ${p.torque_m.toFixed(2)} ${p.init_velocity} T ${p.t.toFixed(0)} cut ${p.cutoff.toFixed(0)}: undecided ${open}, off ${offs.join(' / ')} (${((Date.now() - started) / 1000).toFixed(1)} s)`,
    );
    if (dp5)
      lines.push(
        JSON.stringify({ name: p.name, model: p.model, params: dp5.params, grid: dp5.grid, settings: { t_end: p.t, cutoff: p.cutoff }, codes: ref.join('') }),
      );
  }
  console.log(`\nDecided cells ${decided}, undecided (the references disagree or a cell failed in one: a wall, or chaos) ${undecided}`);
  for (const s of sensitive) console.log(`  sensitive (chaotic at T, counted apart): ${s.name}, ${s.open} of ${s.cells} cells undecided`);
  for (const [k, c] of candidates.entries()) {
    const t = totals[k];
    const worst = t.worst.sort((a, b) => b.share - a.share).slice(0, 5);
    const over = t.worst.filter((w) => w.share > MAP_BOUND).length;
    console.log(`  ${c.label.padEnd(52)} overall ${pct(t.off / decided)}, maps beyond ${pct(MAP_BOUND)}: ${over}`);
    for (const w of worst) if (w.d > 0) console.log(`      ${w.name}: ${w.d} of ${w.cells} (${pct(w.share)})${w.dt ? `, dt ${w.dt.toPrecision(3)}` : ''}`);
  }
  if (write) {
    mkdirSync(FIXTURES, { recursive: true });
    const head = [
      `# The domain study (scripts/convergence.mjs): per point its inputs and the converged codes, row-major from the smallest R,`,
      '# 0 confined, 1 escaped, 9 undecided (DP5 rtol 1e-10, RK4 at a quarter of its stable step and DP5 from starts moved by 1e-8 disagree, or one failed). Written by `npm run convergence`.',
    ];
    writeFileSync(join(FIXTURES, 'domain.jsonl'), `${[...head, ...lines].join('\n')}\n`);
  }
}

if (only !== 'domain') paperStudy();
if (only !== 'paper') domainStudy();
