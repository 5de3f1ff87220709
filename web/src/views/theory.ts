// The theory panel: κ0, R*, the linear frequency and every circular limit cycle with its
// stability, each with the paper's equation.

import type { AnalysisResult } from '../shared/protocol';
import type { State } from '../state/schema';

function fmt(v: number | null | undefined, digits = 4): string {
  if (v === null || v === undefined || !Number.isFinite(v)) return '—';
  if (v !== 0 && (Math.abs(v) < 1e-3 || Math.abs(v) >= 1e5)) return v.toExponential(digits - 1);
  return Number(v.toPrecision(digits)).toString();
}

function el<K extends keyof HTMLElementTagNameMap>(tag: K, text?: string, cls?: string): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  if (text !== undefined) e.textContent = text;
  if (cls) e.className = cls;
  return e;
}

export class TheoryPanel {
  private body: HTMLElement;

  constructor(private readonly root: HTMLElement) {
    root.appendChild(el('h2', 'Theory'));
    this.body = el('div');
    root.appendChild(this.body);
  }

  busy(): void {
    this.root.dataset.state = 'busy';
  }

  error(message: string): void {
    this.body.replaceChildren(el('p', message, 'error'));
    this.root.dataset.state = 'idle';
  }

  render(r: AnalysisResult, s: State): void {
    const od = r.overdamped;
    const dl = el('dl', undefined, 'theory-values');
    const add = (term: string, value: string, eq: string, key: string) => {
      const dt = el('dt', term);
      const dd = el('dd');
      const v = el('span', value, 'value');
      v.dataset.key = key;
      dd.append(v, el('span', eq, 'eq'));
      dl.append(dt, dd);
    };
    add('κ0 = (m/2)μ̃lω²/γ_R', fmt(od.kappa0), 'Sec. II', 'kappa0');
    add('R* = √(v0/κ0)', fmt(od.r_star), 'fixed point (R*, ±π/2)', 'r_star');
    add('√(2κ0 v0)', fmt(od.linear_frequency), 'linear frequency about R*', 'linear_frequency');
    add('R sin α · e^(−κ0R²/2v0)', fmt(od.invariant), 'invariant, eq. (12)', 'invariant');
    add('δR̃max', fmt(od.epicycle_amplitude), 'epicycle amplitude (linear)', 'epicycle_amplitude');
    const parts: HTMLElement[] = [dl];
    if (s.model === 'overdamped') {
      parts.push(el('p', 'The overdamped rosette is closed in the (R, α) plane but quasi-periodic in real space: it does not close.', 'note'));
    }
    const h = el('h3', 'Circular limit cycles — eq. (22), stability from eq. (23)');
    parts.push(h);
    if (r.circles.length === 0) {
      parts.push(el('p', s.M !== 0 ? 'No circular orbit for these parameters.' : 'No circular orbit (needs v0 > 0 and ω ≠ 0).', 'note'));
    } else {
      const table = el('table', undefined, 'circles');
      const head = el('tr');
      for (const c of ['branch', 'R0 = b', 'ω0', 'Δ', 'Re λ*', 'Im λ*', '']) head.appendChild(el('th', c));
      table.appendChild(el('thead')).appendChild(head);
      const tbody = el('tbody');
      for (const c of r.circles) {
        const tr = el('tr');
        tr.dataset.branch = c.branch;
        tr.dataset.b = String(c.b);
        tr.dataset.stable = String(c.stable);
        // a real eigenvalue's imaginary part is a rounding error (−1.1e-16): written as the 0 it is
        const im = c.lambda_star && Math.abs(c.lambda_star.im) <= 1e-12 * Math.max(1, Math.abs(c.lambda_star.re)) ? 0 : c.lambda_star?.im;
        // so is a frequency ω0 of 1e-16 (B− at ω0 = 0, Fig. 2)
        const omega0 = Math.abs(c.omega0) < 1e-12 ? 0 : c.omega0;
        const cells = [c.branch, fmt(c.b), fmt(omega0), fmt(c.delta), fmt(c.lambda_star?.re), fmt(im)];
        for (const v of cells) tr.appendChild(el('td', v));
        const verdict = c.failure !== null ? 'failed' : c.stable === null ? 'unknown' : c.stable ? 'stable' : 'unstable';
        const cell = el('td', verdict, `verdict ${verdict}`);
        if (c.failure !== null) cell.title = c.failure;
        tr.appendChild(cell);
        tbody.appendChild(tr);
      }
      table.appendChild(tbody);
      parts.push(table);
      parts.push(el('p', 'A: co-rotating, ω0 = ω, Δ = π.  B±: R0 = R*, ω0 from m²ω0⁴ + γ²(ω0 − ω)² = γ²v0κ0.', 'note'));
    }
    this.body.replaceChildren(...parts);
    this.root.dataset.state = 'idle';
  }
}
