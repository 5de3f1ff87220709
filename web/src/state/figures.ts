// The paper's figures as data: each figure's link, its key and its words. It imports nothing, so
// the build can write the header's figure chips from it (vite.config.ts); presets.ts adds the
// links from the current state.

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

/** How a key is named on the page: `L` for Fig. 5 left's `l`. */
export function keyName(hotkey: string): string {
  return hotkey === 'l' ? 'L' : hotkey;
}

/** A figure's chip in the header: its short label and its tooltip. The build writes the chips
 *  into index.html (vite.config.ts), so the header has its final size at the first paint. */
export function presetChip(p: Preset): { label: string; title: string } {
  const side = p.id.endsWith('left') ? ' L' : p.id.endsWith('right') ? ' R' : '';
  return { label: `Fig. ${p.figure}${side}`, title: `${p.title}: ${p.caption} (key ${keyName(p.hotkey)})` };
}
