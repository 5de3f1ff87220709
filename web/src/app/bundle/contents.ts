// What a figure bundle holds: for one of the paper's figures, every panel's data
// as CSV and JSON with its provenance and the command line that regenerates the CSV, and the
// figure drawn like the paper's (views/figure-sheet.ts). Built from what the page computed and
// shows; a part still computing is a `BundleError` naming it.

import { trajectorySettings } from '../../engine/client';
import type { PortraitData } from '../../shared/protocol';
import { SERIES } from '../../shared/protocol';
import { CONFINED, ESCAPED } from '../../shared/tiles';
import { coreInitial, coreParams, type State } from '../../state/schema';
import type { TrajectoryBuffer } from '../../trajectory/buffer';
import { CONTOUR, FAILED_COLOUR, SCALE_MAX } from '../../views/accuracy';
import type { LinePanel, MapPanel, SheetPanel } from '../../views/figure-sheet';
import { COLOURS } from '../../views/phasemap';
import * as d3 from 'd3';
import { orbitLevels } from '../../shared/portrait-orbits';
import { csvHeader, trajectoryRows } from '../export';
import { type PhaseExport, phaseRows } from '../phase';
import { accuracyMapCommand, phaseDiagramCommand, portraitCommand, stabilityCurveCommand, trajectoryCommand } from './commands';

/** A part of the figure that is not ready (still computing, hidden, or failed). */
export class BundleError extends Error {}

/** One data file pair of a bundle: `<file>.csv` (header lines `# …`, then the rows its
 *  command prints) and `<file>.json`. */
export interface BundlePanel {
  file: string;
  /** what it holds, in words: "(a) m = 0.08" */
  title: string;
  /** the provenance and inputs, in the CSV's header and the JSON */
  meta: Record<string, unknown>;
  /** the CSV's rows, header row first, ending with a line break */
  rows: string;
  /** the data as JSON */
  data: Record<string, unknown>;
  /** the CLI command line that prints `rows` */
  command: string;
}

export interface FigureContents {
  figure: number;
  title: string;
  /** the caption under the sheet: the parameters */
  caption: string[];
  panels: BundlePanel[];
  sheet: { panels: SheetPanel[]; columns: number };
}

/** What the page computed, as the bundle reads it (null: not complete). */
export interface BundleSources {
  provenance(): { citation: string; link: string; engine: string };
  runs(): { main: { buffer: TrajectoryBuffer; state: State }; comparison: { buffer: TrajectoryBuffer; state: State } | null } | null;
  tomography(): PhaseExport[] | null;
  stability(): { state: State; masses: number[]; csv: string; data: { rows: unknown[]; transitions: unknown[] } } | null;
  accuracy(): { state: State; n: number; half: number; periods: number; codes: Uint8Array; values: Float64Array; xs: Float64Array; ys: Float64Array } | null;
  portrait(): { state: State; nr: number; na: number; data: PortraitData } | null;
}

const sig = (v: number) => String(Number(v.toPrecision(4)));

/** The parameters in words, for a caption. */
function parameters(s: State): string {
  const p = coreParams(s);
  const noise = p.noise_t || p.noise_r ? `, D_t = ${p.noise_t}, D_r = ${p.noise_r}` : '';
  return `${s.model}: m = ${sig(p.m)}, γ = ${sig(p.gamma)}, γ_R = ${sig(p.gamma_r)}, v0 = ${sig(p.v0)}, μ̃ = ${sig(p.mu)}, l = ${sig(p.l)}, ω = ${sig(p.omega)}${noise}`;
}

function initialWords(s: State): string {
  return `R_int = ${sig(s.R0)}, θ_int = ${sig(s.th0)}, φ_int = ${sig(s.ph0)} (initial velocity: ${s.iv})`;
}

function needRuns(src: BundleSources) {
  const runs = src.runs();
  if (!runs) throw new BundleError('the trajectory is still computing');
  if (runs.main.buffer.decimation !== 1) throw new BundleError('the trajectory is longer than the page keeps whole (samples were dropped): lower T');
  return runs;
}

function trajectoryPanel(src: BundleSources, file: string, title: string, buffer: TrajectoryBuffer, s: State): BundlePanel {
  const params = coreParams(s);
  const initial = coreInitial(s);
  const settings = trajectorySettings(s);
  const series: Record<string, number[]> = {};
  for (const name of SERIES) series[name] = Array.from(buffer.column(name));
  return {
    file,
    title,
    meta: { ...src.provenance(), model: s.model, params, initial, settings },
    rows: trajectoryRows(buffer),
    data: { series },
    command: trajectoryCommand(params, initial, settings),
  };
}

const GREEN = '#1a9850';
const RED = '#d73027';
const BLUE = '#2166ac';

/** The frames of one trajectory: rest and rotating, with the start and the end marked. */
function framePanels(b: TrajectoryBuffer, label: string): [LinePanel, LinePanel] {
  const ends = (x: Float64Array, y: Float64Array) => [
    { x: x[0], y: y[0], colour: GREEN },
    { x: x[x.length - 1], y: y[y.length - 1], colour: RED },
  ];
  const frame = (xs: 'x' | 'x_rot', ys: 'y' | 'y_rot', title: string): LinePanel => ({
    kind: 'lines',
    title: `${title}${label}`,
    xLabel: xs === 'x' ? 'x / l' : 'x′ / l',
    yLabel: ys === 'y' ? 'y / l' : 'y′ / l',
    equal: true,
    lines: [{ x: b.column(xs), y: b.column(ys), colour: '#222' }],
    marks: ends(b.column(xs), b.column(ys)),
  });
  return [frame('x', 'y', 'rest frame'), frame('x_rot', 'y_rot', 'rotating frame')];
}

function timePanel(
  b: TrajectoryBuffer,
  title: string,
  yLabel: string,
  lines: { name: (typeof SERIES)[number]; colour: string; label: string; dash?: string }[],
): LinePanel {
  const t = b.column('t');
  return {
    kind: 'lines',
    title,
    xLabel: 't ω',
    yLabel,
    lines: lines.map((l) => ({ x: t, y: b.column(l.name), colour: l.colour, label: l.label, dash: l.dash })),
  };
}

function fig3(src: BundleSources): FigureContents {
  const { main } = needRuns(src);
  const b = main.buffer;
  const [rest, rot] = framePanels(b, '');
  return {
    figure: 3,
    title: 'Fig. 3 — overdamped dynamics: a rosette',
    caption: [`${parameters(main.state)}; ${initialWords(main.state)}; T = ${main.state.T}.`],
    panels: [trajectoryPanel(src, 'fig3-trajectory', '(a)–(f) the trajectory: every series', b, main.state)],
    sheet: {
      columns: 2,
      panels: [
        rest,
        rot,
        timePanel(b, 'phases', 'angle (rad)', [
          { name: 'phi', colour: BLUE, label: 'φ' },
          { name: 'theta', colour: RED, label: 'θ' },
        ]),
        timePanel(b, 'phase velocities', 'rate (ω)', [
          { name: 'phi_dot', colour: BLUE, label: 'φ̇' },
          { name: 'theta_dot', colour: RED, label: 'θ̇' },
        ]),
        timePanel(b, 'rototactic torque', 'τ', [{ name: 'torque', colour: '#e08214', label: 'τ' }]),
        timePanel(b, 'radial motion', 'Ṙ, v², R', [
          { name: 'r_dot', colour: '#222', label: 'Ṙ' },
          { name: 'v2', colour: '#222', label: 'v²', dash: '4 3' },
          { name: 'r', colour: BLUE, label: 'R' },
        ]),
      ],
    },
  };
}

function fig5(src: BundleSources): FigureContents {
  const { main, comparison } = needRuns(src);
  if (!comparison) throw new BundleError('Fig. 5 needs the comparison B (m = 0.05) beside the first set: open "Fig. 5 left against right"');
  // the paper's left column is the light swimmer: whichever of the two has the smaller m
  const [left, right] = comparison.state.m <= main.state.m ? [comparison, main] : [main, comparison];
  const [restL, rotL] = framePanels(left.buffer, `, m = ${sig(left.state.m)}`);
  const [restR, rotR] = framePanels(right.buffer, `, m = ${sig(right.state.m)}`);
  const torque = (r: typeof left) => timePanel(r.buffer, `torque, m = ${sig(r.state.m)}`, 'τ', [{ name: 'torque', colour: '#e08214', label: 'τ' }]);
  return {
    figure: 5,
    title: 'Fig. 5 — inertial swimmers: epicycles (left) and the limit cycle (right)',
    caption: [`left: ${parameters(left.state)}; right: m = ${sig(right.state.m)}, otherwise the same.`, `${initialWords(left.state)}; T = ${left.state.T}.`],
    panels: [
      trajectoryPanel(src, 'fig5-left', `(a, c, e) m = ${sig(left.state.m)}`, left.buffer, left.state),
      trajectoryPanel(src, 'fig5-right', `(b, d, f) m = ${sig(right.state.m)}`, right.buffer, right.state),
    ],
    sheet: { columns: 2, panels: [restL, restR, rotL, rotR, torque(left), torque(right)] },
  };
}

const rgbOf = (c: string): [number, number, number] => {
  const r = d3.rgb(c);
  return [r.r, r.g, r.b];
};

function fig4(src: BundleSources): FigureContents {
  const maps = src.tomography();
  if (!maps) throw new BundleError('the tomography panels (the masses of Fig. 4) are still computing, or not shown');
  const letters = 'abcdefghijkl';
  const first = maps[0];
  const hex = (c: readonly number[]) => d3.rgb(c[0], c[1], c[2]).formatHex();
  return {
    figure: 4,
    title: 'Fig. 4 — phase diagrams of initial conditions over m',
    caption: [
      `γ = ${sig(first.params.gamma)}, γ_R = ${sig(first.params.gamma_r)}, v0 = ${sig(first.params.v0)}, μ̃ = ${sig(first.params.mu)}; θ_int = ${first.grid.theta0}, initial velocity ${first.grid.init_velocity}; ${first.nx}² cells; confined: R(T) within the cut-off ${first.settings.cutoff} at T = ${first.settings.t_end}.`,
    ],
    panels: maps.map((d, i) => ({
      file: `fig4-${letters[i]}`,
      title: `(${letters[i]}) m = ${sig(d.params.m)}`,
      meta: {
        citation: d.citation,
        link: d.link,
        engine: d.engine,
        kernel: d.kernel,
        model: d.model,
        params: d.params,
        unused: d.unused,
        grid: d.grid,
        settings: d.settings,
        integration: d.integration,
      },
      rows: phaseRows(d),
      data: { codes_legend: d.codes_legend, layout: d.layout, nx: d.nx, ny: d.ny, axes: d.axes, codes: d.codes, values: d.values },
      command: phaseDiagramCommand(d.params, d.grid, d.settings),
    })),
    sheet: {
      columns: 3,
      panels: maps.map(
        (d): MapPanel => ({
          kind: 'map',
          title: `m = ${sig(d.params.m)}`,
          xLabel: 'φ_int',
          yLabel: 'R_int',
          cols: d.nx,
          rows: d.ny,
          xDomain: [d.grid.phi_min, d.grid.phi_max],
          yDomain: [d.grid.r_min, d.grid.r_max],
          colour: (k) => COLOURS[d.codes[k]] ?? [128, 128, 128],
          legend: [
            { colour: hex(COLOURS[CONFINED]), label: 'confined' },
            { colour: hex(COLOURS[ESCAPED]), label: 'escaping' },
          ],
        }),
      ),
    },
  };
}

interface Row {
  m: number;
  rT: number | null;
  circles: { branch: string; b: number; lambda_star: { re: number; im: number } | null }[];
}

function fig6(src: BundleSources): FigureContents {
  const st = src.stability();
  if (!st) throw new BundleError('the Fig. 6 sweep is still computing, or not shown');
  const s = st.state;
  const params = coreParams(s);
  const initial = coreInitial(s);
  const rows = st.data.rows as Row[];
  const branch = (name: string) => rows.map((r) => ({ m: r.m, rT: r.rT, c: r.circles.find((c) => c.branch === name) ?? null }));
  const colours: Record<string, string> = { A: '#888', 'B-': BLUE, 'B+': RED };
  const names = ['A', 'B-', 'B+'];
  const curve = (f: (c: NonNullable<ReturnType<typeof branch>[number]['c']>) => number | undefined) =>
    names.map((n) => {
      const pts = branch(n);
      return { x: pts.map((p) => p.m), y: pts.map((p) => (p.c ? (f(p.c) ?? NaN) : NaN)), colour: colours[n], label: n };
    });
  const bPlus = branch('B+');
  const transitions = (st.data.transitions as { branch: string; m: number }[]).filter((t) => t.branch === 'B+').map((t) => t.m);
  const mStar = transitions.length ? `; dashed: m* of B+ at ${transitions.map(sig).join(' and ')} (Re λ* = 0)` : '';
  return {
    figure: 6,
    title: 'Fig. 6 — stability of the circular limit cycle against m',
    caption: [
      `${parameters(s)}; ${initialWords(s)}; R(T) at T = ${s.T}; m from ${st.masses[0]} to ${st.masses[st.masses.length - 1]} (${st.masses.length} masses)${mStar}; R(T) of an escaping swimmer is off the scale.`,
    ],
    panels: [
      {
        file: 'fig6-stability',
        title: '(a)–(c) per mass and branch: R(T), b, λ*',
        meta: { ...src.provenance(), model: s.model, params, initial, t_end: s.T, masses: st.masses, transitions: st.data.transitions },
        rows: st.csv,
        data: st.data as unknown as Record<string, unknown>,
        command: stabilityCurveCommand(s.model, params, initial, st.masses, s.T),
      },
    ],
    sheet: {
      columns: 3,
      panels: [
        {
          kind: 'lines',
          title: 'R(T) / b of branch B+',
          xLabel: 'm',
          yLabel: 'R(T) / b',
          lines: [{ x: bPlus.map((p) => p.m), y: bPlus.map((p) => (p.c && p.rT !== null && p.rT < 1e3 ? p.rT / p.c.b : NaN)), colour: '#222' }],
          vlines: transitions,
        },
        { kind: 'lines', title: 'Re λ*', xLabel: 'm', yLabel: 'Re λ*', lines: curve((c) => c.lambda_star?.re), vlines: transitions },
        { kind: 'lines', title: 'Im λ*', xLabel: 'm', yLabel: 'Im λ*', lines: curve((c) => c.lambda_star?.im), vlines: transitions },
      ],
    },
  };
}

function fig7(src: BundleSources): FigureContents {
  const a = src.accuracy();
  if (!a) throw new BundleError('the Fig. 7 map is still computing, or not shown');
  const params = coreParams(a.state);
  const x0 = -a.half;
  const x1 = a.half;
  // the cells' centres as the core placed them (overdamped::cell_centre)
  const rows: string[] = ['dR0_over_Rstar,dalpha0_over_pi,code,value'];
  for (let k = 0; k < a.n * a.n; k++) rows.push(`${a.xs[k % a.n]},${a.ys[Math.floor(k / a.n)]},${a.codes[k]},${a.values[k]}`);
  const viridis = (v: number) => rgbOf(d3.interpolateViridis(Math.min(1, v / SCALE_MAX)));
  return {
    figure: 7,
    title: 'Fig. 7 — accuracy of the linear theory',
    caption: [
      `${parameters(a.state)}; |Δ_R − 1| over δR0/R* and δα0/π within ±${a.half}, ${a.n}² cells, ${a.periods} linear periods; black: the ${CONTOUR * 100} % contour; colour saturates at ${SCALE_MAX * 100} %.`,
    ],
    panels: [
      {
        file: 'fig7-accuracy',
        title: '|Δ_R − 1| per initial deviation',
        meta: { ...src.provenance(), params, n: a.n, box: a.half, periods: a.periods },
        rows: `${rows.join('\n')}\n`,
        data: { layout: 'row-major, row 0 = smallest dalpha0, cell centres', nx: a.n, ny: a.n, codes: Array.from(a.codes), values: Array.from(a.values) },
        command: accuracyMapCommand(params, a.n, a.half, a.periods),
      },
    ],
    sheet: {
      columns: 1,
      panels: [
        {
          kind: 'map',
          title: '|Δ_R − 1|',
          xLabel: 'δR0 / R*',
          yLabel: 'δα0 / π',
          cols: a.n,
          rows: a.n,
          xDomain: [x0, x1],
          yDomain: [x0, x1],
          colour: (k) => (a.codes[k] === 0 ? viridis(a.values[k]) : FAILED_COLOUR),
          colourBar: { colour: (v) => d3.interpolateViridis(v / SCALE_MAX), max: SCALE_MAX, format: (v) => `${Math.round(v * 100)} %` },
          contours: [{ values: Array.from(a.values, (v, k) => (a.codes[k] === 0 ? v : NaN)), levels: [CONTOUR], colour: '#000', width: 1.5 }],
        },
      ],
    },
  };
}

function fig2(src: BundleSources): FigureContents {
  const pt = src.portrait();
  if (!pt) throw new BundleError('the phase portrait is still computing, or not shown');
  const d = pt.data;
  const params = coreParams(pt.state);
  const initial = coreInitial(pt.state);
  const rows: string[] = ['R,alpha,invariant,R_dot,alpha_dot'];
  for (let k = 0; k < d.nr * d.na; k++) {
    const i = Math.floor(k / d.na);
    const j = k % d.na;
    rows.push(`${d.rCentres[i]},${d.alphaCentres[j]},${d.grid[3 * k]},${d.grid[3 * k + 1]},${d.grid[3 * k + 2]}`);
  }
  const inv = Array.from({ length: d.nr * d.na }, (_, k) => d.grid[3 * k]);
  const levels = orbitLevels(d.grid, d.fixedPointInvariant);
  return {
    figure: 2,
    title: 'Fig. 2 — the overdamped phase portrait in the R–α plane',
    caption: [
      `${parameters(pt.state)}; R* = ${d.rStar === null ? 'none' : sig(d.rStar)}. Red: closed orbits, level sets of the invariant I (eq. 12); black: the orbit of ${initialWords(pt.state)}. Shading: Ṙ > 0 (orange), Ṙ < 0 (blue).`,
    ],
    panels: [
      {
        file: 'fig2-portrait',
        title: 'the invariant and the flow per cell',
        meta: {
          ...src.provenance(),
          params,
          initial,
          nr: d.nr,
          na: d.na,
          r_max: d.rMax,
          r_star: d.rStar,
          fixed_point_invariant: d.fixedPointInvariant,
          level: d.level,
        },
        rows: `${rows.join('\n')}\n`,
        data: {
          layout: '[invariant, R_dot, alpha_dot] per cell, row-major, row 0 = smallest R',
          R: Array.from(d.rCentres),
          alpha: Array.from(d.alphaCentres),
          grid: Array.from(d.grid),
        },
        command: portraitCommand(params, initial, d.nr, d.na),
      },
    ],
    sheet: {
      columns: 1,
      panels: [
        {
          kind: 'map',
          title: 'R–α plane',
          xLabel: 'α = θ − φ',
          yLabel: 'R / l',
          cols: d.na,
          rows: d.nr,
          xDomain: [-Math.PI, Math.PI],
          yDomain: [0, d.rMax],
          colour: (k) => (d.grid[3 * k + 1] > 0 ? [253, 224, 197] : [209, 229, 240]),
          contours: [
            { values: inv, levels, colour: RED, width: 1 },
            ...(d.level !== null && Number.isFinite(d.level) ? [{ values: inv, levels: [d.level], colour: '#000', width: 2 }] : []),
          ],
        },
      ],
    },
  };
}

/** The figures that have a bundle, by number. */
export const BUNDLED_FIGURES = [2, 3, 4, 5, 6, 7] as const;

export function figureContents(figure: number, src: BundleSources): FigureContents {
  switch (figure) {
    case 2:
      return fig2(src);
    case 3:
      return fig3(src);
    case 4:
      return fig4(src);
    case 5:
      return fig5(src);
    case 6:
      return fig6(src);
    case 7:
      return fig7(src);
    default:
      throw new BundleError(`Fig. ${figure} has no data to bundle (Fig. 1 is a schematic)`);
  }
}

/** A panel's CSV file: its provenance as `# key: value` lines, then its rows. */
export function panelCsv(p: BundlePanel): string {
  return `${csvHeader(p.meta as Parameters<typeof csvHeader>[0]).join('\n')}\n${p.rows}`;
}

export function panelJson(p: BundlePanel): string {
  return JSON.stringify({ ...p.meta, ...p.data });
}
