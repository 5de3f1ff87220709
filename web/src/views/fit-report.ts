// What a fit found (docs/fit.md, "The output"), drawn: per model a table of the estimates with
// their standard errors beside the fixed values, the noise, the criteria and what the fitted
// swimmer does; and the residual plot, data minus model at every sample, x and y in units of l
// (φ in radians on its own axis when the track has it).

import * as d3 from 'd3';
import type { FitReport, ModelFitReport } from '../shared/protocol';

/** The parameters' JSON names, as the page labels them. */
const LABELS: Record<string, string> = {
  m: 'm',
  gamma: 'γ',
  gamma_r: 'γ_R',
  mu: 'μ̃',
  v0: 'v0',
  l: 'l',
  omega: 'ω',
  torque_m: 'M',
};

/** What each model's kinematics can tell apart (docs/fit.md, "What the track can tell apart"). */
export const IDENTIFIABLE: Record<string, string> = {
  inertial: 'eqs. (1)–(2) see only γv0/m, γ/m, ω, γ_R/J, (M + γ_R ω)/J and (m/2)μ̃lω²/J, with J = m l²/4',
  overdamped: 'eqs. (5)–(6) see only v0, ω, κ0 = (m/2)μ̃lω²/γ_R and M/γ_R',
};

/** A value and its standard error, each to the digits the error allows. */
export function withError(v: number, se: number): string {
  if (!Number.isFinite(se) || se <= 0) return `${v.toPrecision(6)} ± ?`;
  const digits = Math.max(0, Math.min(12, 1 - Math.floor(Math.log10(se))));
  return `${v.toFixed(digits)} ± ${se.toPrecision(2)}`;
}

/** What the fitted swimmer does, in words that hold for its outcome. */
export function fateText(f: ModelFitReport): string {
  const o = f.outcome;
  if (!o) return 'its fate could not be computed (the fitted model left the finite numbers)';
  if (o.class === 'escaping') return `escaping: R passes 50 at t = ${o.t_escape?.toFixed(1)} after the first sample`;
  if (!o.circle) return `confined: R = ${o.r_final.toFixed(3)} at T = 200`;
  const c = o.circle;
  const stable = c.stable === true ? 'stable' : c.stable === false ? 'unstable' : 'of unknown stability';
  return `confined, on circle ${c.branch} (R0 = ${c.R0.toFixed(3)}, ω0 = ${c.omega0.toFixed(3)}), ${stable}`;
}

/** Why a fit did not converge, in words (fit::why_not says it at length in the report's failure). */
function notConverged(f: ModelFitReport): string {
  if (f.termination === 'Misfit') return `it does not follow the track (${f.windows} windows)`;
  if (f.termination === 'RangeEdge') return `${f.at_range_edge ?? 'a parameter'} stopped at the end of its range`;
  if (f.termination === 'Budget') return 'the evaluations ran out';
  return f.termination;
}

function table(f: ModelFitReport, preferred: FitReport['preferred']): HTMLElement {
  const box = document.createElement('div');
  box.className = 'fit-model';
  box.dataset.model = f.model;
  const h = document.createElement('h3');
  const prefers = [preferred.bic === f.model ? 'BIC' : '', preferred.aic === f.model ? 'AIC' : ''].filter(Boolean);
  h.textContent = `${f.model === 'inertial' ? 'Inertial, eqs. (1)–(2)' : 'Overdamped, eqs. (5)–(6)'}${prefers.length ? ` — preferred by ${prefers.join(' and ')}` : ''}`;
  box.appendChild(h);
  const t = document.createElement('table');
  t.className = 'fit-table';
  const row = (cells: string[], head = false) => {
    const tr = t.insertRow();
    for (const c of cells) {
      const cell = document.createElement(head ? 'th' : 'td');
      cell.textContent = c;
      tr.appendChild(cell);
    }
  };
  row(['parameter', 'estimate ± standard error'], true);
  // in the order of the parameters' list, not the JSON object's
  const order = Object.keys(LABELS);
  const names = Object.keys(f.estimates).sort((a, b) => order.indexOf(a) - order.indexOf(b));
  for (const k of names) row([LABELS[k] ?? k, withError(f.estimates[k], f.standard_errors[k])]);
  const own = f.noise_from_differences.positions;
  row([
    'σ (x, y)',
    `${f.sigma.toPrecision(3)} l (the track's own noise is at most ${own.toPrecision(3)} l${f.follows_track ? '' : ': the model does not follow the track'})`,
  ]);
  if (f.sigma_phi !== null) row(['σ_φ', `${f.sigma_phi.toPrecision(3)} rad`]);
  row(['AIC, BIC', `${f.aic.toFixed(1)}, ${f.bic.toFixed(1)}`]);
  row(['converged', f.converged ? `yes (${f.iterations} evaluations, ${f.windows} windows)` : `no: ${notConverged(f)}`]);
  row(['the fitted swimmer', fateText(f)]);
  const pn = f.process_noise;
  if (pn) {
    const e = pn.standard_errors;
    row([
      'process noise (Kalman)',
      `D_t = ${withError(pn.noise_t, e.noise_t)}, D_r = ${withError(pn.noise_r, e.noise_r)}, σ = ${withError(pn.sigma, e.sigma)}`,
    ]);
    for (const k of Object.keys(pn.estimates)) row([`${LABELS[k] ?? k} with the noise`, withError(pn.estimates[k], pn.estimate_errors[k])]);
  } else if (pn === null) row(['process noise (Kalman)', 'the filter could not run at the fitted parameters']);
  box.appendChild(t);
  const note = document.createElement('p');
  note.className = 'fit-note';
  note.textContent = `From the track alone, ${IDENTIFIABLE[f.model]}.`;
  box.appendChild(note);
  return box;
}

/** The tables of every model's fit. */
export function renderTables(host: HTMLElement, report: FitReport): void {
  host.replaceChildren(...report.fits.map((f) => table(f, report.preferred)));
}

/** room above the plot for the legend, so that it never lies over the axes' labels */
const MARGIN = { top: 28, right: 56, bottom: 40, left: 60 };
const COLOURS = { x: '#1f4e9c', y: '#c0392b', phi: '#2e7d32' };

/** The residuals of one fit against t: x and y on the left axis (l), φ on the right (rad). */
export function renderResiduals(host: HTMLElement, f: ModelFitReport): void {
  host.replaceChildren();
  const width = Math.max(280, host.clientWidth || 600);
  const height = 236;
  const svg = d3
    .select(host)
    .append('svg')
    .attr('class', 'fit-residuals')
    .attr('width', width)
    .attr('height', height)
    .attr('role', 'img')
    .attr('aria-label', `residuals of the ${f.model} fit: data minus model at every sample`);
  const r = f.residuals;
  const finite = (v: (number | null)[]) => v.filter((u): u is number => u !== null && Number.isFinite(u));
  const xy = [...finite(r.x), ...finite(r.y)];
  const phi = finite(r.phi);
  const span = (v: number[]) => Math.max(1e-12, ...v.map(Math.abs));
  const x = d3
    .scaleLinear()
    .domain(d3.extent(r.t) as [number, number])
    .range([MARGIN.left, width - MARGIN.right]);
  const y = d3
    .scaleLinear()
    .domain([-span(xy), span(xy)])
    .nice()
    .range([height - MARGIN.bottom, MARGIN.top]);
  svg
    .append('g')
    .attr('transform', `translate(0,${height - MARGIN.bottom})`)
    .call(d3.axisBottom(x).ticks(6));
  svg.append('g').attr('transform', `translate(${MARGIN.left},0)`).call(d3.axisLeft(y).ticks(5));
  svg
    .append('text')
    .attr('x', (MARGIN.left + width - MARGIN.right) / 2)
    .attr('y', height - 6)
    .attr('text-anchor', 'middle')
    .text('t (1/ω)');
  svg
    .append('text')
    .attr('transform', `translate(14,${height / 2}) rotate(-90)`)
    .attr('text-anchor', 'middle')
    .text('x, y residual / l');
  const dots = (values: (number | null)[], scale: d3.ScaleLinear<number, number>, colour: string, name: string) => {
    const pts = r.t.map((t, i) => [t, values[i]] as const).filter((p): p is readonly [number, number] => p[1] !== null && Number.isFinite(p[1]));
    svg
      .append('g')
      .attr('class', `fit-residual-${name}`)
      .selectAll('circle')
      .data(pts)
      .join('circle')
      .attr('cx', (p) => x(p[0]))
      .attr('cy', (p) => scale(p[1]))
      .attr('r', 1.8)
      .attr('fill', colour);
  };
  dots(r.x, y, COLOURS.x, 'x');
  dots(r.y, y, COLOURS.y, 'y');
  if (phi.length > 0) {
    const yp = d3
      .scaleLinear()
      .domain([-span(phi), span(phi)])
      .nice()
      .range([height - MARGIN.bottom, MARGIN.top]);
    svg
      .append('g')
      .attr('transform', `translate(${width - MARGIN.right},0)`)
      .call(d3.axisRight(yp).ticks(5));
    dots(r.phi, yp, COLOURS.phi, 'phi');
  }
  legendOf(svg, phi.length > 0);
}

/** The residual plot's legend: x, y and, with φ, φ on the right axis. */
function legendOf(svg: d3.Selection<SVGSVGElement, unknown, null, undefined>, withPhi: boolean): void {
  const legend = svg.append('g').attr('transform', `translate(${MARGIN.left + 8},12)`);
  const names: [keyof typeof COLOURS, string][] = [
    ['x', 'x'],
    ['y', 'y'],
  ];
  if (withPhi) names.push(['phi', 'φ, rad (right)']);
  names.forEach(([k, label], i) => {
    legend
      .append('circle')
      .attr('cx', i * 70)
      .attr('cy', 0)
      .attr('r', 4)
      .attr('fill', COLOURS[k]);
    legend
      .append('text')
      .attr('x', i * 70 + 8)
      .attr('y', 4)
      .text(label);
  });
}
