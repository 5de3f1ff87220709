// The paper's figures as links: the header, the gallery, the figure keys (key n opens Fig. n;
// `l` opens Fig. 5 left) and the tests all use this list. A preset sets the physics and the
// views; the display fields (presentation mode, theme, ui, embed, kernel) stay as they are.

import { keysOf, type State } from './schema';
import { decodeUrl, encodeUrl } from './url';
import type { Preset } from './figures';

export { keyName, PRESETS, presetChip, presetLink, type Preset } from './figures';

/** Each preset's state, decoded once: the gallery sets some fifty links at load and again on a
 *  change of the display fields. */
const decoded = new Map<string, State>();

/** The link of a preset from the current state: its physics and views, the current display
 *  fields (pres, theme, ui, embed, kernel), opening at its view. */
export function presetHref(p: Pick<Preset, 'query' | 'view'>, current: State): string {
  let target = decoded.get(p.query);
  if (!target) {
    target = decodeUrl(p.query).state;
    decoded.set(p.query, target);
  }
  const display: Partial<Record<keyof State, unknown>> = {};
  for (const k of keysOf('display')) display[k] = current[k];
  return `${encodeUrl({ ...target, ...display } as State)}#${p.view}`;
}

/** A claim of the paper that the explorer tests beyond its figures, as a link. */
export interface Claim {
  id: string;
  title: string;
  /** what the link shows, and what the ensemble finds */
  caption: string;
  query: string;
  view: string;
}

export const CLAIMS: readonly Claim[] = [
  {
    id: 'claim-noise-localizes',
    title: 'Noise makes the overdamped swimmer localize',
    caption:
      'Started on the line α = 0 (R_int = 2.5, θ_int = φ_int = 0) the overdamped swimmer swims straight out, past the cut-off 10 at t = 3.8 without noise. The line is unstable (α̇ ∝ (κ0R − v0/R) sin α): with D_r = 10⁻⁸, 44 % of 512 swimmers turn back and stay within the cut-off to T = 100, and with a cut-off of 20 even rounding errors turn every one. Beside it, the fraction against D_r from 0 to 10⁻²: the paper\'s "always negative rototaxis where noise is present".',
    query: '?v=1&model=overdamped&m=0.2&g=0.5&gr=0.2&mu=1&R0=2.5&th0=0&ph0=0&T=100&Dr=1e-8&cut=10&ens=1&ensN=512&enssw=1&map=0&portrait=0',
    view: 'view-ensemble',
  },
  {
    id: 'claim-domains-robust',
    title: 'The domains of positive rototaxis survive noise',
    caption:
      'Fig. 4 (d), m = 0.2, with D_t = D_r = 10⁻⁴. Beside the noise-free 64² map, the probability of confinement over 16 noisy realisations per cell: 2.7 % of the cells are undecided, every one of them on a noise-free domain wall, and the majority changes the fate of 0.3 % (rototaxis phase-diagram --realizations 16 gives the same counts). Below, a cloud of 512 swimmers started inside the escaping domain (R_int = 8 ± 0.5, φ_int = ± 0.3) still escapes, every one (mean first-passage time 9.4).',
    query: '?v=1&m=0.2&g=0.5&gr=0.2&mu=1&R0=8&th0=0&ph0=0&T=200&Dt=1e-4&Dr=1e-4&res=64&pmap=1&pK=16&ens=1&ensN=512&ensdr=0.5&ensdp=0.3',
    view: 'phase',
  },
];

/** Two parameter sets side by side: the first in the frames, B (`cmp=`) over it. */
export const COMPARISONS: readonly Claim[] = [
  {
    id: 'fig5-left-right',
    title: 'Fig. 5 left against right — m = 0.05 against m = 0.15',
    caption:
      'The same start (R_int = 2.5, φ_int = π/4), γ = 0.5 and γ_R = 0.25: the heavier swimmer (m = 0.15) locks onto the circle b ≈ 2.582, the light one (B, m = 0.05, purple and dashed) stays on its epicycles; in the time series, B over the first, its torque still oscillating where the first is constant.',
    query: '?v=1&m=0.15&g=0.5&gr=0.25&R0=2.5&th0=0&ph0=pi/4&T=200&cmp=m:0.05',
    view: 'frames',
  },
];
