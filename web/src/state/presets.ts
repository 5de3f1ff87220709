// The paper's figures as links. The tests use the same data.

export interface Preset {
  id: string;
  /** the key that opens it (1–9) */
  hotkey: string;
  title: string;
  caption: string;
  query: string;
}

export const PRESETS: readonly Preset[] = [
  {
    id: 'fig3',
    hotkey: '1',
    title: 'Fig. 3 — overdamped rosette',
    caption:
      'Overdamped swimmer from R_int = 5, θ_int = π/4, φ_int = 0 with κ0 = v0 = 1: a rosette about R* = 1, closed in (R, α) but quasi-periodic in real space (eqs. eom_o, transcedental).',
    query: '?v=1&model=overdamped&pu=0&m=2&g=1&gr=1&v0=1&mu=1&w=1&l=1&R0=5&th0=pi/4&ph0=0&T=60',
  },
  {
    id: 'fig4',
    hotkey: '4',
    title: 'Fig. 4 — phase diagrams over m',
    caption:
      'Fates of initial conditions φ_int ∈ (−π, π), R_int ∈ (0, 10) for γ_R = 0.2, γ = 0.5, μ̃ = 1: confined (blue) or escaping (yellow), at m = 0.08 … 0.40. Spiral domain walls; the confined domain grows as m falls.',
    query: '?v=1&m=0.2&g=0.5&gr=0.2&mu=1&tomo=0.08,0.1,0.15,0.2,0.25,0.4',
  },
  {
    id: 'fig5-left',
    hotkey: '2',
    title: 'Fig. 5 left — m = 0.05, epicycles',
    caption:
      'Light swimmer (m = 0.05, γ = 0.5, γ_R = 0.25) from R_int = 2.5, φ_int = π/4: below m* the circle is unstable and the orbit stays epicyclic, with an oscillating torque.',
    query: '?v=1&m=0.05&g=0.5&gr=0.25&R0=2.5&th0=0&ph0=pi/4&T=200',
  },
  {
    id: 'fig5-right',
    hotkey: '3',
    title: 'Fig. 5 right — m = 0.15, limit cycle',
    caption:
      'Heavier swimmer (m = 0.15): the phases lock, the torque becomes constant and the orbit settles on the circle of radius b ≈ 2.582 (eq. radius_limit, branch B+).',
    query: '?v=1&m=0.15&g=0.5&gr=0.25&R0=2.5&th0=0&ph0=pi/4&T=200',
  },
];
