// The analysis views' data come from the core and agree with it.
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';
import { initSync, TrajectoryRun, portrait, transitions } from '../../web/wasm/pkg/rototaxis_core.js';
import { sweepMasses } from '../../web/src/app/analysis';
import { decodeUrl } from '../../web/src/state/url';
import { PRESETS } from '../../web/src/state/presets';
import { coreInitial, coreParams } from '../../web/src/state/schema';
import type { ContourLines } from '../../web/src/shared/contour-lines';
import { traceOrbits } from '../../web/src/shared/portrait-orbits';
import { wrapAngle } from '../../web/src/views/portrait';

beforeAll(() => {
  initSync({ module: readFileSync('web/wasm/pkg/rototaxis_core_bg.wasm') });
});

describe('the Fig. 6 view', () => {
  it('finds the same m* as `rototaxis transition`', () => {
    const s = decodeUrl(PRESETS.find((p) => p.id === 'fig6')!.query).state;
    const masses = sweepMasses(s);
    const view = JSON.parse(transitions(JSON.stringify(coreParams(s)), Math.min(...masses), Math.max(...masses), 400));
    const cli = JSON.parse(
      execFileSync(
        'wasm-core/target/release/rototaxis',
        ['transition', '--m', String(s.m), '--gamma', String(s.g), '--gamma-r', String(s.gr), '--m-min', String(s.smin), '--m-max', String(s.smax)],
        { encoding: 'utf8' },
      ),
    );
    expect(view.map((t: { m: number }) => t.m)).toEqual(cli.m_star.map((t: { m: number }) => t.m));
    expect(view).toHaveLength(2);
    expect(view[0].m).toBeCloseTo(0.0797, 4);
  });
});

describe('the Fig. 2 view', () => {
  it('draws an invariant contour through the simulated overdamped trajectory', () => {
    const s = decodeUrl('?v=1&model=overdamped&pu=0&m=2&g=1&gr=1&v0=1&mu=1&w=1&l=1&R0=2.2&th0=2.3&ph0=0&T=20').state;
    const p = coreParams(s);
    const [nr, na] = [140, 180];
    // what the page draws: the core's portrait, with the invariant's value at the start
    const pt = portrait(JSON.stringify(p), JSON.stringify(coreInitial(s)), nr, na);
    const grid = pt.grid();
    const rMax = pt.rMax();
    const level = pt.level()!;
    // eq. (12) at the start, written out here independently: R sin α e^(−κ0R²/2v0)
    const kappa0 = (0.5 * p.m * p.mu * p.l) / p.gamma_r;
    expect(rMax).toBeCloseTo(Math.max(2.6 * Math.sqrt(p.v0 / kappa0), 1.25 * s.R0, 1), 12);
    expect(level).toBeCloseTo(s.R0 * Math.sin(s.th0 - s.ph0) * Math.exp((-kappa0 * s.R0 ** 2) / (2 * p.v0)), 14);
    // the orbits as the engine worker traces them for the page
    const orbits = traceOrbits(grid, nr, na, pt.fixedPointInvariant() ?? null, level);
    // a contour's vertices in (α, R): d3 places value k at k + 1/2, the centre of cell k (as
    // views/grid-projection.ts draws them; the core's centres are checked here too)
    expect(pt.alphaCentres()[0]).toBeCloseTo(-Math.PI + Math.PI / na, 12);
    expect(pt.rCentres()[0]).toBeCloseTo(rMax / nr / 2, 12);
    const vertices = (c: ContourLines) =>
      c.coordinates.flatMap((line) => line.map(([x, y]): [number, number] => [-Math.PI + (x * 2 * Math.PI) / na, (y * rMax) / nr]));
    const pts = vertices(orbits.ic[0]);
    expect(pts.length).toBeGreaterThan(50);
    // every drawn orbit lies on its level of eq. (12), written out here: within the change of I
    // over half a cell (the contour interpolates linearly between cell centres)
    const invariant = (a: number, r: number) => r * Math.sin(a) * Math.exp((-kappa0 * r ** 2) / (2 * p.v0));
    const iStar = Math.sqrt(p.v0 / kappa0) * Math.exp(-0.5);
    expect(orbits.levels).toHaveLength(14);
    expect(Math.max(...orbits.levels.map(Math.abs))).toBeCloseTo(0.96 * iStar, 10);
    orbits.levels.forEach((v, i) => {
      const on = vertices(orbits.all[i]);
      expect(on.length, `level ${v}`).toBeGreaterThan(20);
      for (const [a, r] of on) expect(Math.abs(invariant(a, r) - v), `level ${v} at (${a}, ${r})`).toBeLessThan(2e-3 * iStar);
    });
    const run = new TrajectoryRun(
      JSON.stringify(p),
      JSON.stringify(coreInitial(s)),
      JSON.stringify({ model: 'overdamped', method: { kind: 'dopri5', rtol: 1e-10, atol: 1e-12, dt_max: 0.05 }, t_end: 20, samples: 401 }),
    );
    const rows = run.advance(Infinity, 1e7);
    const cell = Math.hypot((2 * Math.PI) / na, rMax / nr);
    let worst = 0;
    for (let k = 0; k < 401; k++) {
      const r = rows[k * 13 + 9];
      const a = wrapAngle(rows[k * 13 + 6] - rows[k * 13 + 5]);
      let best = Infinity;
      for (const [pa, pr] of pts) best = Math.min(best, Math.hypot(pa - a, pr - r));
      worst = Math.max(worst, best);
    }
    // plotting accuracy: within one grid cell of the drawn curve
    expect(worst).toBeLessThan(cell);
  });
});
