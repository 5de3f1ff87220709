// Stability of the circular limit cycle against m (Fig. 6, Plotly): (a) R(T)/b from simulation
// from the current initial condition, (b) Re λ* and (c) Im λ* from eq. (23) for every
// circle branch, the transitions m* found by root finding, and the current m.

import type PlotlyType from 'plotly.js-basic-dist-min';
import { nextTask } from './next-task';
import { loadPlotly, plotConfig } from './plotly';
import type { StabilityRow, Transition } from '../shared/protocol';
import { button } from './button';
import { csvFormat } from 'd3-dsv';

const BRANCH_COLOURS: Record<string, string> = { A: '#7a7a7a', 'B-': '#c8321e', 'B+': '#1f5fbf', M: '#6a3d9a' };
/** R(T)/b is drawn up to this value; escaping runs sit on the top edge. */
const RATIO_CLIP = 3;

export class StabilityView {
  readonly root: HTMLElement;
  private div: HTMLDivElement;
  private rows: StabilityRow[] = [];
  onExport: ((format: 'CSV' | 'JSON') => void) | null = null;
  private transitions: Transition[] = [];
  private zoom = false;
  private failureNote: HTMLElement;

  constructor(container: HTMLElement) {
    this.root = document.createElement('figure');
    this.root.className = 'stability';
    this.root.dataset.state = 'idle';
    container.appendChild(this.root);
    const bar = document.createElement('div');
    bar.className = 'view-bar';
    const zoom = button('Zoom near m*', (b) => {
      this.zoom = !this.zoom;
      b.setAttribute('aria-pressed', String(this.zoom));
      b.textContent = this.zoom ? 'Whole range' : 'Zoom near m*';
      void this.draw(NaN);
    });
    zoom.setAttribute('aria-pressed', 'false');
    bar.appendChild(zoom);
    for (const format of ['CSV', 'JSON'] as const) {
      bar.appendChild(button(format, () => this.onExport?.(format), { aria: `${format} of the stability curves` }));
    }
    this.root.appendChild(bar);
    this.div = document.createElement('div');
    this.div.className = 'stability-plot';
    this.root.appendChild(this.div);
    this.failureNote = document.createElement('p');
    this.failureNote.className = 'failure-note';
    this.failureNote.setAttribute('role', 'status');
    this.failureNote.hidden = true;
    this.root.appendChild(this.failureNote);
    const cap = document.createElement('figcaption');
    cap.textContent =
      '(a) R(T)/b from simulation (b of branch B+; escaping runs on the top edge). (b) Re λ* and (c) Im λ* of each circle, eq. (23), zero mode excluded. Dashed: m* where Re λ* = 0; orange: the current m.';
    this.root.appendChild(cap);
  }

  begin(): void {
    this.rows = [];
    this.transitions = [];
    this.root.dataset.state = 'busy';
    this.div.hidden = false;
    // Plotly's module is evaluated while the worker sweeps, not in the task of the first draw
    void loadPlotly();
  }

  add(rows: StabilityRow[]): void {
    this.rows.push(...rows);
  }

  finish(transitions: Transition[] | null): void {
    this.transitions = transitions ?? [];
    this.root.dataset.mStar = this.transitions.map((t) => `${t.branch}:${t.m}`).join(',');
  }

  /** The whole Fig. 6 figure in one Plotly call. long: its traces, the m* lines and
   *  their labels, and the three stacked axes share one layout and must be built together. */
  async draw(currentM: number): Promise<void> {
    if (!Number.isNaN(currentM)) this.currentM = currentM;
    const Plotly = await loadPlotly();
    // a task of its own: the sweep's last message, or Plotly's evaluation, came just before, and
    // a timer or an input that has waited through it runs first (a Fig. 6 page's load held the
    // main thread 280–360 ms in one stretch: the evaluation, then this plot, 2026-12-25)
    await nextTask();
    const ms = this.rows.map((r) => r.m);
    const ratio = this.rows.map((r) => {
      const b = r.circles.find((c) => c.branch === 'B+')?.b;
      if (r.escaped) return RATIO_CLIP;
      return b && r.rT !== null ? Math.min(RATIO_CLIP, r.rT / b) : null;
    });
    const traces: Partial<PlotlyType.PlotData>[] = [
      { x: ms, y: ratio, mode: 'lines+markers', name: 'R(T)/b', line: { color: '#222', width: 1.5 }, marker: { size: 4 }, xaxis: 'x', yaxis: 'y' },
    ];
    for (const branch of ['A', 'B-', 'B+', 'M']) {
      const re = this.rows.map((r) => r.circles.find((c) => c.branch === branch)?.lambda_star?.re ?? null);
      const im = this.rows.map((r) => r.circles.find((c) => c.branch === branch)?.lambda_star?.im ?? null);
      if (re.every((v) => v === null)) continue;
      const line = { color: BRANCH_COLOURS[branch], width: 2 };
      traces.push({ x: ms, y: re, mode: 'lines', name: `Re λ* (${branch})`, line, xaxis: 'x', yaxis: 'y2', legendgroup: branch });
      traces.push({
        x: ms,
        y: im,
        mode: 'lines',
        name: `Im λ* (${branch})`,
        line: { ...line, dash: 'dot' },
        xaxis: 'x',
        yaxis: 'y3',
        legendgroup: branch,
        showlegend: false,
      });
    }
    const css = getComputedStyle(document.documentElement);
    const font = parseFloat(css.getPropertyValue('--plot-font')) || 13;
    const titleFont = parseFloat(css.getPropertyValue('--plot-title-font')) || font;
    const height = parseFloat(css.getPropertyValue('--stability-height')) || 560;
    const axisTitle = (text: string) => ({ text, font: { size: titleFont } });
    const vline = (m: number, colour: string, dash: 'dash' | 'solid') => ({
      type: 'line' as const,
      xref: 'x' as const,
      yref: 'paper' as const,
      x0: m,
      x1: m,
      y0: 0,
      y1: 1,
      line: { color: colour, width: 1.5, dash },
    });
    // each branch's intervals of stability from its transitions (exact, births included), as a
    // band under the Re λ* panel at least 0.6 % of the axis wide: a window narrower than the
    // sampling of the curves is marked, not lost between two masses
    const span = ms.length > 1 ? ms[ms.length - 1] - ms[0] : 1;
    const bands = stableWindows(this.transitions, ms[0] ?? 0, ms[ms.length - 1] ?? 1).map((w) => {
      const mid = 0.5 * (w.from + w.to);
      const half = Math.max(0.5 * (w.to - w.from), 0.003 * span);
      return {
        type: 'rect' as const,
        xref: 'x' as const,
        yref: 'paper' as const,
        x0: mid - half,
        x1: mid + half,
        y0: 0.34,
        y1: 0.355,
        fillcolor: BRANCH_COLOURS[w.branch] ?? '#444',
        line: { width: 0 },
      };
    });
    const shapes = [
      ...this.transitions.map((t) => vline(t.m, BRANCH_COLOURS[t.branch] ?? '#444', 'dash')),
      ...bands,
      ...(Number.isFinite(this.currentM) ? [vline(this.currentM, '#e08a00', 'solid')] : []),
    ];
    const lower = this.transitions.find((t) => t.branch === 'B+' && t.direction === 'stabilizes') ?? this.transitions[0];
    const range = this.zoom && lower ? [lower.m * 0.8, lower.m * 1.25] : undefined;
    const annotations = this.transitions.map((t) => ({
      x: t.m,
      y: 1,
      xref: 'x' as const,
      yref: 'paper' as const,
      text:
        t.kind === 'crossing'
          ? `m* = ${Number(t.m.toPrecision(4))} (${t.branch})`
          : `${t.branch} ${t.kind === 'birth' ? 'born' : 'dies'} stable, m = ${Number(t.m.toPrecision(5))}`,
      showarrow: false,
      yanchor: 'bottom' as const,
      font: { size: font },
    }));
    const layout: Partial<PlotlyType.Layout> = {
      height,
      // the m* labels above the plot, the legend below the m axis: neither on the other
      margin: { l: 3.2 * font + titleFont, r: 12, t: font * 1.8, b: titleFont * 1.8 + font * 3.2 },
      font: { size: font, color: css.getPropertyValue('--fg').trim() || '#222' },
      paper_bgcolor: 'rgba(0,0,0,0)',
      plot_bgcolor: 'rgba(0,0,0,0)',
      xaxis: { title: axisTitle('m'), range, anchor: 'y3' },
      yaxis: { title: axisTitle('R(T)/b'), domain: [0.7, 1], range: [0, RATIO_CLIP * 1.05], anchor: 'x' },
      yaxis2: { title: axisTitle('Re λ*'), domain: [0.36, 0.66], zeroline: true, zerolinecolor: '#888', anchor: 'x' },
      yaxis3: { title: axisTitle('Im λ*'), domain: [0, 0.32], anchor: 'x' },
      shapes,
      annotations,
      legend: { orientation: 'h', x: 0, y: 0, yref: 'container', yanchor: 'bottom' },
    };
    await Plotly.react(this.div, traces as PlotlyType.Data[], layout, plotConfig());
    this.root.dataset.points = String(this.rows.length);
    const failed = this.failures();
    this.root.dataset.failed = String(failed.length);
    this.failureNote.hidden = failed.length === 0;
    this.failureNote.textContent = failed.length
      ? `${failed.length} of ${this.rows.length} masses failed and are left out (gaps): m = ${failed[0].m.toPrecision(4)}: ${failed[0].error ?? failed[0].rTFailure}`
      : '';
  }

  private currentM = NaN;

  /** The curves: per mass, R(T) and every circle with b, ω0, Δ and λ*. */
  data(): { rows: StabilityRow[]; transitions: Transition[] } {
    return { rows: this.rows, transitions: this.transitions };
  }

  /** Masses where the analysis or the run failed: drawn as gaps, named in the caption and the exports. */
  failures(): StabilityRow[] {
    return this.rows.filter((r) => r.error !== null || r.rTFailure !== null);
  }

  csv(): string {
    const rows: Record<string, unknown>[] = [];
    for (const r of this.rows) {
      const failure = [r.error && `analysis failed: ${r.error}`, r.rTFailure && `R(T) failed: ${r.rTFailure}`].filter(Boolean).join('; ');
      const base = { m: r.m, R_T: r.rT ?? '', escaped: r.escaped, failure };
      if (r.circles.length === 0) rows.push(base);
      for (const c of r.circles)
        rows.push({
          ...base,
          branch: c.branch,
          b: c.b,
          omega0: c.omega0,
          delta: c.delta,
          re_lambda_star: c.lambda_star?.re ?? '',
          im_lambda_star: c.lambda_star?.im ?? '',
          stable: c.stable ?? '',
        });
    }
    return csvFormat(rows, ['m', 'R_T', 'escaped', 'branch', 'b', 'omega0', 'delta', 're_lambda_star', 'im_lambda_star', 'stable', 'failure']);
  }

  done(): void {
    this.root.dataset.state = 'idle';
  }

  /** The sweep failed as a whole: its message in place of the plot (no curve of other parameters
   *  stays beside these ones). */
  fail(message: string): void {
    this.rows = [];
    this.transitions = [];
    this.div.hidden = true;
    this.failureNote.hidden = false;
    this.failureNote.textContent = `The stability sweep cannot be computed for these parameters: ${message}`;
    this.root.dataset.state = 'idle';
  }
}

/** The intervals of m where a branch is stable, from its transitions in [lo, hi] (sorted by m):
 *  each "stabilizes" opens one and each "destabilizes" closes one; a branch whose first
 *  transition destabilizes was stable from lo, one whose last stabilizes stays so to hi. */
export function stableWindows(transitions: readonly Transition[], lo: number, hi: number): { branch: string; from: number; to: number }[] {
  const out: { branch: string; from: number; to: number }[] = [];
  for (const branch of new Set(transitions.map((t) => t.branch))) {
    let open: number | null = null;
    let first = true;
    for (const t of transitions.filter((t) => t.branch === branch)) {
      if (t.direction === 'stabilizes') open = t.m;
      else {
        const from = open ?? (first ? lo : null);
        if (from !== null) out.push({ branch, from, to: t.m });
        open = null;
      }
      first = false;
    }
    if (open !== null) out.push({ branch, from: open, to: hi });
  }
  return out;
}
