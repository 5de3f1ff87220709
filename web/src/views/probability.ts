// The noisy probability map: beside the noise-free phase diagram, each cell coloured
// by the fraction of its K noisy realisations still confined at T, from the paper's escaping
// yellow (0) through grey to its confined blue (1); its own p = ½ contour solid and the
// noise-free domain walls dashed; a colour bar; CSV and JSON with every count.

import * as d3 from 'd3';
import { ProbabilityAccumulator, summarise } from '../phase/probability';
import { CONFINED, ESCAPED, FAILED } from '../shared/tiles';
import { button } from './button';
import { COLOURS, type CellStyle, PhaseMapView } from './phasemap';

/** 0 … 1 in 256 steps, interpolated in CIELAB between the escaping and the confined colour;
 *  built at its first use, not in the page's first task. */
let ramp: readonly (readonly [number, number, number])[] | null = null;
export function rampColour(p: number): readonly [number, number, number] {
  ramp ??= (() => {
    const [e, c] = [COLOURS[ESCAPED], COLOURS[CONFINED]];
    const lab = d3.interpolateLab(d3.rgb(...e), d3.rgb(...c));
    return Array.from({ length: 256 }, (_, i) => {
      const { r, g, b } = d3.rgb(lab(i / 255));
      return [Math.round(r), Math.round(g), Math.round(b)] as const;
    });
  })();
  return ramp[Math.round(p * 255)];
}
const NONE = COLOURS[FAILED];

export const PROBABILITY_STYLE: CellStyle = {
  rgb: (_code, p) => (Number.isNaN(p) ? NONE : rampColour(p)),
  text: (_code, p) => (Number.isNaN(p) ? 'every realisation failed' : `P(confined) = ${p.toFixed(3)}`),
  summary: 'mean value',
};

export interface ProbabilityOptions {
  onPick: (phi: number, r: number) => void;
  export: (format: 'csv' | 'json') => void;
}

export class ProbabilityPanel {
  readonly root: HTMLElement;
  readonly view: PhaseMapView;
  readonly sink: ProbabilityAccumulator;
  private note: HTMLElement;
  private summary: HTMLElement;
  private target = 0;
  /** the noise-free map of the same grid, when complete */
  private reference: { res: number; codes: Uint8Array } | null = null;

  constructor(container: HTMLElement, opts: ProbabilityOptions) {
    this.root = document.createElement('div');
    this.root.className = 'probability';
    this.root.id = 'probability';
    this.root.hidden = true;
    container.appendChild(this.root);
    this.view = new PhaseMapView(this.root, { title: 'P(confined)', cell: PROBABILITY_STYLE, onPick: opts.onPick });
    this.view.root.id = 'probabilitymap';
    this.sink = new ProbabilityAccumulator(this.view);
    this.sink.onRealizations = (k) => {
      this.titled(k);
      this.summarise();
    };
    this.view.onComplete = () => this.summarise();
    // the colour bar and the dashed walls' key, then the exports
    const legend = document.createElement('div');
    legend.className = 'probability-legend';
    const bar = document.createElement('span');
    bar.className = 'probability-bar';
    bar.setAttribute('role', 'img');
    bar.setAttribute('aria-label', 'colour scale: yellow, escapes in every realisation (P = 0), to blue, confined in every one (P = 1)');
    bar.style.background = `linear-gradient(to right, ${[0, 0.25, 0.5, 0.75, 1].map((p) => `rgb(${rampColour(p).join(',')}) ${p * 100}%`).join(', ')})`;
    legend.append(text('P = 0'), bar, text('1'), text('┄ walls without noise', 'probability-walls'));
    const exports = document.createElement('div');
    exports.className = 'probability-exports';
    exports.append(
      button('CSV', () => opts.export('csv'), { aria: 'CSV of the probability map' }),
      button('JSON', () => opts.export('json'), { aria: 'JSON of the probability map' }),
    );
    this.summary = document.createElement('p');
    this.summary.className = 'probability-summary';
    this.summary.setAttribute('aria-live', 'polite');
    const caption = this.view.root.querySelector('figcaption');
    this.view.root.insertBefore(legend, caption);
    this.view.root.insertBefore(this.summary, caption);
    this.view.root.insertBefore(exports, caption);
    this.note = document.createElement('p');
    this.note.className = 'probability-note';
    this.note.textContent = 'Without noise (D_t = D_r = 0) every realisation is the map beside: set D_t or D_r above 0 in Noise.';
    this.root.appendChild(this.note);
  }

  /** Shown with pmap=1; the map itself only with noise. */
  show(visible: boolean, noisy: boolean): void {
    // only what changes: this runs on every change of the map's inputs
    if (this.root.hidden === visible) this.root.hidden = !visible;
    if (this.view.root.hidden === noisy) this.view.root.hidden = !noisy;
    if (this.note.hidden !== noisy) this.note.hidden = noisy;
  }

  /** A new map refining to `k` realisations per cell. */
  begin(k: number): void {
    this.target = k;
    this.titled(0);
    this.summary.textContent = '';
  }

  /** The noise-free map beside it (null: not complete): its walls dashed, and the summary. */
  setReference(res: number, codes: Uint8Array | null): void {
    this.reference = codes ? { res, codes } : null;
    this.view.setReferenceWalls(res, codes);
    this.summarise();
  }

  /** The paper's second claim in numbers: the undecided cells, and where they are. */
  private summarise(): void {
    const counts = this.sink.finestCounts();
    const k = this.sink.realizations;
    if (!counts || k === 0 || !this.reference || this.reference.res !== counts.res) {
      this.summary.textContent = '';
      return;
    }
    const s = summarise(counts, this.reference.codes);
    const pct = (x: number, of: number) => `${((100 * x) / Math.max(1, of)).toFixed(1)} %`;
    this.summary.textContent = `K = ${k}: ${pct(s.undecided, s.cells)} of the cells undecided (0 < P < 1), ${pct(s.onWalls, s.undecided)} of those on a noise-free wall; ${pct(s.flipped, s.cells)} change fate`;
    Object.assign(this.summary.dataset, { undecided: String(s.undecided), onWalls: String(s.onWalls), flipped: String(s.flipped), cells: String(s.cells) });
  }

  private titled(k: number): void {
    const done = k === 0 ? 'first pass' : `K = ${k}${k < this.target ? ` of ${this.target}` : ''}`;
    this.view.setTitle(`with noise: P(confined), ${done}`);
    this.view.root.dataset.realizations = String(k);
  }
}

function text(t: string, className = ''): HTMLElement {
  const e = document.createElement('span');
  e.textContent = t;
  if (className) e.className = className;
  return e;
}
