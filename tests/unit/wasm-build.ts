// A built .wasm, loaded in Node, against the native CLI: the same inputs give the same bits.
// Shared by the two builds' test files (one module instance per file: the glue is initialised once).
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';
import { EnsembleRun, initSync, TileRun, TrajectoryRun, analysis } from '../../web/wasm/pkg/rototaxis_core.js';
import { SERIES, ROW } from '../../web/src/shared/protocol';
import { targetFeatures } from './wasm-sections';

const CLI = 'wasm-core/target/release/rototaxis';

function cli(args: string[]): Record<string, unknown> {
  return JSON.parse(execFileSync(CLI, args, { encoding: 'utf8', maxBuffer: 1 << 28 }));
}

export function testBuild(file: string, simd128: boolean): void {
  const bytes = readFileSync(file);

  beforeAll(() => {
    initSync({ module: bytes });
  });

  describe(`the build ${file}`, () => {
    it(simd128 ? 'uses 128-bit SIMD' : 'uses no SIMD, for browsers without it', () => {
      expect(targetFeatures(bytes).includes('simd128')).toBe(simd128);
      // and the features every build has
      expect(targetFeatures(bytes)).toContain('mutable-globals');
    });
  });

  const fig5 = { m: 0.15, mu: 1, l: 1, gamma: 0.5, gamma_r: 0.25, v0: 2, omega: 1, torque_m: 0, noise_t: 0, noise_r: 0, seed: 1 };

  describe('TrajectoryRun (WASM) and `rototaxis trajectory` (native)', () => {
    it('give bit-identical samples for the Fig. 5 swimmer', () => {
      const settings = { model: 'inertial', method: { kind: 'dopri5', rtol: 1e-9, atol: 1e-11, dt_max: 0.1 }, t_end: 50, samples: 501 };
      const run = new TrajectoryRun(
        JSON.stringify(fig5),
        JSON.stringify({ r0: 2.5, theta0: 0, phi0: Math.PI / 4, init_velocity: 'rest' }),
        JSON.stringify(settings),
      );
      const rows = run.advance(Infinity, 1_000_000);
      expect(run.done()).toBe(true);
      expect(rows.length).toBe(501 * ROW);
      const native = cli([
        'trajectory',
        '--m',
        '0.15',
        '--gamma',
        '0.5',
        '--gamma-r',
        '0.25',
        '--r0',
        '2.5',
        '--theta0',
        '0',
        '--phi0',
        String(Math.PI / 4),
        '--t',
        '50',
        '--samples',
        '501',
      ]);
      SERIES.forEach((name, c) => {
        const col = native[name] as number[];
        for (let k = 0; k < 501; k++) expect(rows[k * ROW + c], `${name}[${k}]`).toBe(col[k]);
      });
      // and the physics: it settles towards b ≈ 2.582
      expect(Math.abs(rows[500 * ROW + SERIES.indexOf('r')] - 2.582)).toBeLessThan(0.05);
    });

    it('reject bad input with the field named', () => {
      expect(() => new TrajectoryRun(JSON.stringify({ ...fig5, m: -1 }), '{}', '{}')).toThrow('m = -1 is not allowed: a finite number in (0, 1000]');
      expect(() => new TrajectoryRun(JSON.stringify({ ...fig5, mass: 1 }), '{}', '{}')).toThrow(/params: unknown field `mass`/);
    });
  });

  describe('TileRun (WASM) and `rototaxis phase-diagram` (native)', () => {
    // the maps' default (auto: classical RK4 here, the settled-cell certificate firing at
    // m = 0.2), brute force's step, ETDRK4, classical RK4, the per-lane adaptive kernel, and the
    // default at the sliders' stiffest corner (γ_R/J = 2e5), where auto runs ETDRK4
    const corner = { m: 0.01, gamma: 5, gamma_r: 5, l: 0.1, omega: 3, v0: 10 };
    const cornerFlags = ['--m', '0.01', '--gamma', '5', '--gamma-r', '5', '--l', '0.1', '--omega', '3', '--v0', '10'];
    it.each([
      { label: 'the default integration', settings: {}, flags: [] as string[], at: {} },
      { label: 'the default at dt = 0.025', settings: { dt: 0.025 }, flags: ['--dt', '0.025'], at: {} },
      { label: 'ETDRK4', settings: { method: 'etdrk4' }, flags: ['--method', 'etdrk4'], at: {} },
      { label: 'classical RK4', settings: { method: 'rk4' }, flags: ['--method', 'rk4'], at: {} },
      { label: 'DP5 per lane', settings: { method: 'dopri5' }, flags: ['--method', 'dopri5'], at: {} },
      { label: 'the default (ETDRK4) at the stiffest corner', settings: {}, flags: cornerFlags, at: corner },
    ])('give bit-identical codes and values on a Fig. 4 grid: $label', ({ settings, flags, at }) => {
      const params = { ...fig5, m: 0.2, gamma_r: 0.2, ...at };
      const grid = { nx: 24, ny: 16, phi_min: -Math.PI, phi_max: Math.PI, r_min: 0, r_max: 10, theta0: 0, init_velocity: 'rest' };
      const tile = new TileRun(
        JSON.stringify(params),
        JSON.stringify(grid),
        JSON.stringify({ col0: 0, row0: 0, cols: 24, rows: 16 }),
        JSON.stringify({ model: 'inertial', t_end: 100, cutoff: 50, ...settings }),
      );
      let chunks = 0;
      while (!tile.run(5_000)) chunks++;
      expect(chunks).toBeGreaterThan(2);
      const point = 'm' in at ? [] : ['--m', '0.2', '--gamma-r', '0.2'];
      const native = cli(['phase-diagram', ...point, '--nx', '24', '--ny', '16', '--t', '100', '--cutoff', '50', ...flags]);
      expect(native.codes).not.toContain(2);
      expect(Array.from(tile.codes())).toEqual(native.codes);
      const values = native.values as number[];
      for (const [k, v] of Array.from(tile.values()).entries()) expect(v, `cell ${k}`).toBe(values[k]);
    });
  });

  describe('EnsembleRun (WASM) and `rototaxis ensemble` (native)', () => {
    it('give the same bits for the same seed, in any chunks', () => {
      const params = { ...fig5, m: 0.2, gamma_r: 0.2, noise_t: 0.01, noise_r: 0.05, seed: 4 };
      const initial = { r0: 2.5, theta0: 0, phi0: 0.5, init_velocity: 'rest' };
      const settings = { model: 'inertial', n: 40, t_end: 20, samples: 5, dt: 0.02, cutoff: 30, spread_r: 0.3, spread_phi: 0.2, bins: 8 };
      const run = new EnsembleRun(JSON.stringify(params), JSON.stringify(initial), JSON.stringify(settings));
      let chunks = 0;
      while (!run.run(2_000)) chunks++;
      expect(chunks).toBeGreaterThan(3);
      const wasm = JSON.parse(run.stats());
      run.free();
      const native = cli([
        'ensemble',
        '--m',
        '0.2',
        '--gamma-r',
        '0.2',
        '--noise-t',
        '0.01',
        '--noise-r',
        '0.05',
        '--seed',
        '4',
        '--r0',
        '2.5',
        '--phi0',
        '0.5',
        '--n',
        '40',
        '--t',
        '20',
        '--samples',
        '5',
        '--dt',
        '0.02',
        '--cutoff',
        '30',
        '--ic-spread-r',
        '0.3',
        '--ic-spread-phi',
        '0.2',
        '--bins',
        '8',
        '--threads',
        '2',
      ]);
      for (const key of ['times', 'msd', 'msd_se', 'orientation_correlation', 'confined_fraction', 'r_histogram', 'mfpt', 'n', 'failed'])
        expect(wasm[key], key).toEqual(native[key]);
    });

    it('reject a bad setting with the field named', () => {
      expect(() => new EnsembleRun(JSON.stringify(fig5), '{}', JSON.stringify({ n: 0 }))).toThrow('n = 0 is not allowed: an integer in [1, 1000000]');
    });
  });

  describe('analysis (WASM)', () => {
    it('finds the Fig. 5 circle b ≈ 2.582 as stable', () => {
      const r = JSON.parse(analysis(JSON.stringify(fig5), JSON.stringify({ r0: 2.5, theta0: 0, phi0: Math.PI / 4, init_velocity: 'rest' })));
      const bplus = r.circles.find((c: { branch: string }) => c.branch === 'B+');
      expect(bplus.b).toBeCloseTo(Math.sqrt(2 / 0.3), 12);
      expect(bplus.stable).toBe(true);
      expect(r.overdamped.r_star).toBeCloseTo(Math.sqrt(2 / 0.3), 12);
    });
  });
}
