// The paper's figures as links: the header, the gallery, the figure keys (key n opens Fig. n;
// `l` opens Fig. 5 left) and the tests all use this list. A preset sets the physics and the
// views; the display fields (presentation mode, theme, ui, embed, kernel) stay as they are.

import { keysOf, type State } from './schema';
import { decodeUrl, encodeUrl } from './url';

export interface Preset {
  id: string;
  /** the key that opens it: the figure's number, `l` for Fig. 5 left */
  hotkey: string;
  /** the paper's figure number */
  figure: number;
  title: string;
  caption: string;
  /** the equation the figure tests */
  equation: string;
  /** the link: a query and the view it opens at */
  query: string;
  view: string;
}

export const PRESETS: readonly Preset[] = [
  {
    id: 'fig2',
    hotkey: '2',
    figure: 2,
    title: 'Fig. 2 — overdamped phase portrait',
    caption: 'The R–α plane: the flow, closed orbits around the fixed points (R*, ±π/2), and the lines α = 0, ±π that no other orbit reaches.',
    equation: 'eqs. (10)–(11), invariant eq. (12)',
    query: '?v=1&model=overdamped&pu=0&m=2&g=1&gr=1&v0=1&mu=1&w=1&l=1&R0=5&th0=pi/4&ph0=0&T=60&map=0',
    view: 'view-portrait',
  },
  {
    id: 'fig3',
    hotkey: '3',
    figure: 3,
    title: 'Fig. 3 — overdamped rosette',
    caption:
      'Overdamped swimmer from R_int = 5, θ_int = π/4, φ_int = 0 with κ0 = v0 = 1: a rosette about R* = 1, closed in (R, α) but quasi-periodic in real space.',
    equation: 'eqs. (5)–(6), R* = √(v0/κ0)',
    query: '?v=1&model=overdamped&pu=0&m=2&g=1&gr=1&v0=1&mu=1&w=1&l=1&R0=5&th0=pi/4&ph0=0&T=60&map=0',
    view: 'frames',
  },
  {
    id: 'fig4',
    hotkey: '4',
    figure: 4,
    title: 'Fig. 4 — phase diagrams over m',
    caption:
      'Fates of initial conditions φ_int ∈ (−π, π), R_int ∈ (0, 10) for γ_R = 0.2, γ = 0.5, μ̃ = 1: confined (blue) or escaping (yellow) at m = 0.08 … 0.40. Spiral domain walls; the confined domain grows as m falls.',
    equation: 'eqs. (1), (2), (4) with a radial cut-off at time T',
    query: '?v=1&m=0.2&g=0.5&gr=0.2&mu=1&tomo=0.08,0.1,0.15,0.2,0.25,0.4',
    view: 'phase',
  },
  {
    id: 'fig5-left',
    hotkey: 'l',
    figure: 5,
    title: 'Fig. 5 left — m = 0.05, epicycles',
    caption:
      'Light swimmer (m = 0.05, γ = 0.5, γ_R = 0.25) from R_int = 2.5, φ_int = π/4: below m* the circle is unstable and the orbit stays epicyclic, with an oscillating torque.',
    equation: 'eqs. (1), (2), (4)',
    query: '?v=1&m=0.05&g=0.5&gr=0.25&R0=2.5&th0=0&ph0=pi/4&T=200',
    view: 'frames',
  },
  {
    id: 'fig5-right',
    hotkey: '5',
    figure: 5,
    title: 'Fig. 5 right — m = 0.15, limit cycle',
    caption: 'Heavier swimmer (m = 0.15): the phases lock, the torque becomes constant and the orbit settles on the circle of radius b ≈ 2.582 (branch B+).',
    equation: 'eq. (22)',
    query: '?v=1&m=0.15&g=0.5&gr=0.25&R0=2.5&th0=0&ph0=pi/4&T=200',
    view: 'frames',
  },
  {
    id: 'fig6',
    hotkey: '6',
    figure: 6,
    title: 'Fig. 6 — stability of the circle',
    caption:
      'R(T)/b from simulation and Re, Im λ* of the linearisation against m, for the Fig. 5 parameters and initial condition: the circle is stable between the two transitions m*.',
    equation: 'eq. (23), Re λ*(m*) = 0',
    query: '?v=1&m=0.15&g=0.5&gr=0.25&R0=2.5&th0=0&ph0=pi/4&T=200&stab=1&smin=0.02&smax=1&sn=60&map=0&play=0',
    view: 'view-stability',
  },
  {
    id: 'fig7',
    hotkey: '7',
    figure: 7,
    title: 'Fig. 7 — accuracy of the linear theory',
    caption:
      'Δ_R over initial deviations of ±10 % from the fixed point for μ̃ = 1, m = 1, γ_R = 2 (R* = 2): the linear epicycle amplitude is within 5 % of the numerics.',
    equation: 'δR̃max = √(v0 δα0²/(2κ0) + δR0²)',
    query: '?v=1&model=overdamped&pu=0&m=1&mu=1&gr=2&v0=1&g=1&w=1&l=1&R0=2.2&th0=pi/2&ph0=0&T=60&acc=1&map=0',
    view: 'view-accuracy',
  },
];

/** The link of a preset, opening at its view. */
export function presetLink(p: Preset): string {
  return `${p.query}#${p.view}`;
}

/** The link of a preset from the current state: its physics and views, the current display
 *  fields (pres, theme, ui, embed, kernel), opening at its view. */
export function presetHref(p: Pick<Preset, 'query' | 'view'>, current: State): string {
  const target = decodeUrl(p.query).state;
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
