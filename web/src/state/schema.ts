// The explorer's state: every parameter and view setting, its URL key, default and allowed range.
// Keys, once published, are never reused with another meaning (schema version v=1).

import { CORE_SCHEMA } from '../shared/core-schema.generated';
import type { KernelChoice } from '../shared/kernel';

export const SCHEMA_VERSION = 1;

import type { CoreInitial, CoreParams, Model } from '../shared/protocol';
import type { InitVelocity } from '../shared/core-types.generated';

export type { CoreInitial, CoreParams, InitVelocity, Model };

export interface State {
  model: Model;
  /** paper units: v0 follows 1/γ and l = ω = 1 */
  pu: boolean;
  m: number;
  g: number;
  gr: number;
  v0: number;
  mu: number;
  w: number;
  l: number;
  M: number;
  Dt: number;
  Dr: number;
  seed: number;
  iv: InitVelocity;
  R0: number;
  th0: number;
  ph0: number;
  T: number;
  speed: number;
  /** draw the predicted circles (R*, b) as dashed lines */
  circ: boolean;
  /** start playing on load */
  play: boolean;
  /** show the phase diagram of initial conditions (Fig. 4) */
  map: boolean;
  /** phase diagram: cells per side */
  res: number;
  /** phase diagram: final time T of the classification */
  mapT: number;
  /** phase diagram: radial cut-off */
  cut: number;
  /** phase diagram box: φ_int ∈ (phmin, phmax), R_int ∈ (rmin, rmax) */
  phmin: number;
  phmax: number;
  rmin: number;
  rmax: number;
  /** tomography (Fig. 4): the masses of the small multiples; empty: none */
  tomo: number[];
  /** phase diagram shortcuts, all exact: stop cells settled on a stable circle, also certified escapes, or none */
  early: 'settle' | 'all' | 'off';
  /** which WASM build the workers run (read at load; results are bit-identical) */
  kernel: KernelChoice;
  /** boundary-only refinement of the maps (approximate, opt-in) */
  refine: 'off' | '2' | '4';
  /** show the overdamped phase portrait (Fig. 2) */
  portrait: boolean;
  /** show the stability of the circular limit cycles against m (Fig. 6) */
  stab: boolean;
  /** Fig. 6: the range of masses and their number */
  smin: number;
  smax: number;
  sn: number;
  /** show the linear-theory accuracy map (Fig. 7) */
  acc: boolean;
  /** Fig. 7: the half-width of the box in δR0/R* and δα0/π, and its resolution */
  accx: number;
  accn: number;
  /** show a noise ensemble: N swimmers with the noise D_t, D_r from a cloud around the initial condition */
  ens: boolean;
  ensN: number;
  /** the cloud: R_int ± ensdr, φ_int ± ensdp */
  ensdr: number;
  ensdp: number;
  /** the ensemble's first swimmers as a moving cloud in both frames: points, points with tails, or none */
  enscl: 'points' | 'tails' | 'off';
  /** beside the ensemble: the fraction confined at T against D_r */
  enssw: boolean;
  /** beside the noise-free phase diagram: the probability of confinement over noisy realisations */
  pmap: boolean;
  /** the realisations per cell the probability map refines to */
  pK: number;
  /** the parameter planes: stability and confinement over (m, γ_R) or (m, γ) */
  plane: boolean;
  ply: 'gr' | 'g';
  /** the planes' box: m ∈ [plm0, plm1], γ_R (γ) ∈ [ply0, ply1], both ends included */
  plm0: number;
  plm1: number;
  ply0: number;
  ply1: number;
  /** points per side of the stability plane and of the confinement plane */
  plres: number;
  plfres: number;
  /** initial conditions per side of each confinement-plane point's map */
  plic: number;
  /** presentation mode: only play/pause, large type, thick lines */
  pres: boolean;
  /** colour theme: the default, or light high contrast for projectors */
  theme: 'default' | 'projector';
  /** how much of the interface an embed shows */
  ui: 'full' | 'basic' | 'none';
  /** embedded in another page (an iframe): no header */
  embed: boolean;
  /** the lecture sequence's scene on screen, counted from 1; 0: none */
  scene: number;
  /** a lecturer's own sequence (state/sequence.ts); '': the built-in one */
  seq: string;
  /** a second parameter set B drawn over the first (state/compare.ts); '': none */
  cmp: string;
}

/**
 * What a field is: the physics (a preset or a scene changes it), how a view is set up, how the
 * page is shown (`display`: presets, figure keys and scenes keep it), or where a lecture
 * sequence stands (`lecture`: a scene's state is the base its link is written against; a preset
 * leaves the sequence).
 */
export type Category = 'physics' | 'view' | 'display' | 'lecture';

/** The views that recompute when a field changes. */
export const VIEWS = ['trajectory', 'theory', 'map', 'portrait', 'stability', 'accuracy', 'ensemble'] as const;
export type View = (typeof VIEWS)[number];

/** What every field declares about itself, whatever its kind. */
interface FieldBase {
  category: Category;
  /** the views that depend on it (the time series and frames follow `trajectory`) */
  affects: readonly View[];
  /** its unit, in the paper's units γv0 (force), l (length), 1/ω (time); '' for a pure number */
  unit?: string;
  /** shown in the basic interface (`ui=basic`): the paper's parameters and the initial condition */
  basic?: true;
}

export type NumberKey = { [K in keyof State]: State[K] extends number ? K : never }[keyof State];

export interface NumberField extends FieldBase {
  kind: 'number';
  key: NumberKey;
  label: string;
  /** the symbol shown beside the slider */
  symbol: string;
  min: number;
  max: number;
  /** the lower bound itself is not allowed */
  openMin?: boolean;
  /** the core's field it is passed to: its range is the core's, or lies inside it (tested) */
  core?: CoreRef;
  integer?: boolean;
  /** the slider's own range (the numeric input accepts the whole allowed range) */
  slider: { min: number; max: number; log?: boolean };
  /** an angle: written as a multiple of π in links when it is one */
  angle?: boolean;
  help: string;
}

export interface EnumField<K extends keyof State = keyof State> extends FieldBase {
  kind: 'enum';
  key: K;
  label: string;
  options: readonly string[];
  /** what the control shows for each option (the link keeps the option itself) */
  optionLabels?: Readonly<Record<string, string>>;
  help: string;
}

export interface BoolField extends FieldBase {
  kind: 'bool';
  key: 'pu' | 'circ' | 'play' | 'map' | 'portrait' | 'stab' | 'acc' | 'ens' | 'enssw' | 'pmap' | 'plane' | 'pres' | 'embed';
  label: string;
  help: string;
}

/** A comma-separated list of numbers. */
export interface ListField extends FieldBase {
  kind: 'list';
  key: 'tomo';
  label: string;
  min: number;
  max: number;
  openMin?: boolean;
  core?: CoreRef;
  maxItems: number;
  help: string;
}

/** Free text (a lecture sequence); what it holds is checked where it is read. */
export interface TextField extends FieldBase {
  kind: 'text';
  key: 'seq' | 'cmp';
  label: string;
  maxLength: number;
  help: string;
}

export type Field = NumberField | EnumField | BoolField | ListField | TextField;

const PI = Math.PI;

/** A field of the core: `group.name` in `rototaxis schema` (wasm-core/src/schema.rs). */
export type CoreRef = `${'params' | 'initial' | 'classify' | 'grid' | 'trajectory'}.${string}`;

/** The range of a core field, as the core validates it: the page's validation is the core's. */
function core(ref: CoreRef): { core: CoreRef; min: number; max: number; openMin: boolean } {
  const [group, name] = ref.split('.') as [keyof typeof CORE_SCHEMA, string];
  const r = (CORE_SCHEMA[group] as Record<string, { min: number; max: number; open_min: boolean }>)[name];
  if (!r) throw new Error(`the core has no field ${ref}`);
  return { core: ref, min: r.min, max: r.max, openMin: r.open_min };
}

export const DEFAULTS: Readonly<State> = Object.freeze({
  model: 'inertial',
  pu: true,
  m: 0.15,
  g: 0.5,
  gr: 0.25,
  v0: 2,
  mu: 1,
  w: 1,
  l: 1,
  M: 0,
  Dt: 0,
  Dr: 0,
  seed: 1,
  iv: 'rest',
  R0: 2.5,
  th0: 0,
  ph0: PI / 4,
  T: 200,
  speed: 4,
  circ: true,
  play: true,
  map: true,
  res: 128,
  mapT: 200,
  cut: 50,
  phmin: -PI,
  phmax: PI,
  rmin: 0,
  rmax: 10,
  tomo: [],
  early: 'settle',
  kernel: 'auto',
  refine: 'off',
  portrait: true,
  stab: false,
  smin: 0.02,
  smax: 1,
  sn: 60,
  acc: false,
  accx: 0.1,
  accn: 24,
  ens: false,
  ensN: 512,
  ensdr: 0,
  ensdp: 0,
  enscl: 'points',
  enssw: false,
  pmap: false,
  pK: 32,
  plane: false,
  ply: 'gr',
  plm0: 0.02,
  plm1: 1,
  ply0: 0.05,
  ply1: 1,
  plres: 64,
  plfres: 16,
  plic: 32,
  pres: false,
  theme: 'default',
  ui: 'full',
  embed: false,
  scene: 0,
  seq: '',
  cmp: '',
});

/** The masses of Fig. 4 (a)–(f). */
export const FIG4_MASSES: readonly number[] = [0.08, 0.1, 0.15, 0.2, 0.25, 0.4];

/** Every field in the order of the controls and of the links. */
export const FIELDS: readonly Field[] = [
  {
    kind: 'enum',
    key: 'model',
    category: 'physics',
    basic: true,
    affects: ['trajectory', 'theory', 'map', 'stability', 'ensemble'],
    label: 'Model',
    options: ['inertial', 'overdamped'],
    help: 'inertial: eqs. (1)–(2); overdamped: eqs. (5)–(6)',
  },
  {
    kind: 'bool',
    key: 'pu',
    category: 'physics',
    affects: ['trajectory', 'theory', 'map', 'portrait', 'stability', 'accuracy', 'ensemble'],
    label: 'Paper units (v0 = 1/γ, l = ω = 1)',
    help: 'γv0, l and 1/ω are the units of force, length and time',
  },
  {
    kind: 'number',
    key: 'm',
    category: 'physics',
    basic: true,
    affects: ['trajectory', 'theory', 'map', 'portrait', 'accuracy', 'ensemble'],
    unit: 'γv0/(lω²)',
    label: 'mass',
    symbol: 'm',
    ...core('params.m'),
    slider: { min: 0.01, max: 2, log: true },
    help: 'total mass m = m1 + m2',
  },
  {
    kind: 'number',
    key: 'g',
    category: 'physics',
    basic: true,
    affects: ['trajectory', 'theory', 'map', 'portrait', 'stability', 'accuracy', 'ensemble'],
    unit: 'γv0/(lω)',
    label: 'friction',
    symbol: 'γ',
    ...core('params.gamma'),
    slider: { min: 0.05, max: 5, log: true },
    help: 'translational friction γ',
  },
  {
    kind: 'number',
    key: 'gr',
    category: 'physics',
    basic: true,
    affects: ['trajectory', 'theory', 'map', 'portrait', 'stability', 'accuracy', 'ensemble'],
    unit: 'γv0·l/ω',
    label: 'rotational friction',
    symbol: 'γ_R',
    ...core('params.gamma_r'),
    slider: { min: 0.01, max: 5, log: true },
    help: 'rotational friction γ_R',
  },
  {
    kind: 'number',
    key: 'v0',
    category: 'physics',
    affects: ['trajectory', 'theory', 'map', 'portrait', 'stability', 'accuracy', 'ensemble'],
    unit: 'lω',
    label: 'swim speed',
    symbol: 'v0',
    ...core('params.v0'),
    slider: { min: 0, max: 10 },
    help: 'self-propulsion speed v0',
  },
  {
    kind: 'number',
    key: 'mu',
    category: 'physics',
    affects: ['trajectory', 'theory', 'map', 'portrait', 'stability', 'accuracy', 'ensemble'],
    unit: '',
    label: 'mass asymmetry',
    symbol: 'μ̃',
    ...core('params.mu'),
    slider: { min: -1, max: 1 },
    help: 'μ̃ = (m1 − m2)/m; μ̃ > 0: bottom heavy',
  },
  {
    kind: 'number',
    key: 'w',
    category: 'physics',
    affects: ['trajectory', 'theory', 'map', 'portrait', 'stability', 'accuracy', 'ensemble'],
    unit: 'ω',
    label: 'rotation rate',
    symbol: 'ω',
    ...core('params.omega'),
    slider: { min: -3, max: 3 },
    help: 'global rotation ω (> 0: counter-clockwise)',
  },
  {
    kind: 'number',
    key: 'l',
    category: 'physics',
    affects: ['trajectory', 'theory', 'map', 'portrait', 'stability', 'accuracy', 'ensemble'],
    unit: 'l',
    label: 'rod length',
    symbol: 'l',
    ...core('params.l'),
    slider: { min: 0.1, max: 3 },
    help: 'rod length l',
  },
  {
    kind: 'number',
    key: 'M',
    category: 'physics',
    affects: ['trajectory', 'theory', 'map', 'portrait', 'stability', 'ensemble'],
    unit: 'γv0·l',
    label: 'internal torque',
    symbol: 'M',
    ...core('params.torque_m'),
    slider: { min: -1, max: 1 },
    help: 'internal torque M (circle swimmers)',
  },
  {
    kind: 'number',
    key: 'Dt',
    category: 'physics',
    affects: ['trajectory', 'map', 'stability', 'ensemble'],
    unit: 'l²ω',
    label: 'translational noise',
    symbol: 'D_t',
    ...core('params.noise_t'),
    slider: { min: 0, max: 0.5 },
    help: 'f = γ√(2D_t) ξ(t)',
  },
  {
    kind: 'number',
    key: 'Dr',
    category: 'physics',
    affects: ['trajectory', 'map', 'stability', 'ensemble'],
    unit: 'ω',
    label: 'rotational noise',
    symbol: 'D_r',
    ...core('params.noise_r'),
    slider: { min: 0, max: 0.5 },
    help: 'g = γ_R√(2D_r) ξ(t)',
  },
  {
    kind: 'number',
    key: 'seed',
    category: 'physics',
    affects: ['trajectory', 'map', 'stability', 'ensemble'],
    unit: '',
    label: 'noise seed',
    symbol: 'seed',
    min: 0,
    max: 2 ** 53 - 1,
    integer: true,
    slider: { min: 0, max: 100 },
    help: 'seed of the noise',
  },
  {
    kind: 'enum',
    key: 'iv',
    category: 'physics',
    affects: ['trajectory', 'theory', 'map', 'stability', 'ensemble'],
    label: 'Initial velocity',
    options: ['rest', 'fluid', 'swim'],
    help: 'rest: Ṙ = 0, φ̇ = 0; fluid: co-moving with the fluid; swim: the overdamped velocities',
  },
  {
    kind: 'number',
    key: 'R0',
    category: 'physics',
    basic: true,
    affects: ['trajectory', 'theory', 'portrait', 'stability', 'ensemble'],
    unit: 'l',
    label: 'initial radius',
    symbol: 'R_int',
    ...core('initial.r0'),
    slider: { min: 0, max: 15 },
    help: 'initial distance from the rotation centre',
  },
  {
    kind: 'number',
    key: 'th0',
    category: 'physics',
    basic: true,
    affects: ['trajectory', 'theory', 'map', 'portrait', 'stability', 'ensemble'],
    unit: 'rad',
    label: 'initial position angle',
    symbol: 'θ_int',
    ...core('initial.theta0'),
    slider: { min: -PI, max: PI },
    angle: true,
    help: 'initial polar angle of the centre R',
  },
  {
    kind: 'number',
    key: 'ph0',
    category: 'physics',
    basic: true,
    affects: ['trajectory', 'theory', 'portrait', 'stability', 'ensemble'],
    unit: 'rad',
    label: 'initial swim direction',
    symbol: 'φ_int',
    ...core('initial.phi0'),
    slider: { min: -PI, max: PI },
    angle: true,
    help: 'initial swim direction n̂ = (cos φ, sin φ)',
  },
  {
    kind: 'number',
    key: 'T',
    core: 'trajectory.t',
    category: 'physics',
    basic: true,
    affects: ['trajectory', 'stability', 'ensemble'],
    unit: '1/ω',
    label: 'duration',
    symbol: 'T',
    min: 0,
    openMin: true,
    max: 1e6,
    slider: { min: 10, max: 10000, log: true },
    help: 'simulated time, in units of 1/ω',
  },
  {
    kind: 'number',
    key: 'speed',
    category: 'view',
    basic: true,
    affects: [],
    unit: '(1/ω) per s',
    label: 'playback speed',
    symbol: 'speed',
    min: 0,
    openMin: true,
    max: 1000,
    slider: { min: 0.1, max: 100, log: true },
    help: 'simulated time per second of animation (not the integration step)',
  },
  {
    kind: 'bool',
    key: 'circ',
    category: 'view',
    affects: [],
    label: 'Predicted circles',
    help: 'dashed: R* (overdamped fixed point) and b of each limit cycle',
  },
  { kind: 'bool', key: 'play', category: 'view', affects: [], label: 'Play on load', help: 'start the animation when the page opens' },
  {
    kind: 'bool',
    key: 'map',
    category: 'view',
    affects: ['map'],
    label: 'Phase diagram',
    help: 'the map of initial conditions: confined (blue) or escaping (yellow), Fig. 4',
  },
  {
    kind: 'number',
    key: 'res',
    category: 'view',
    affects: ['map'],
    label: 'map resolution',
    symbol: 'cells',
    min: 8,
    max: 512,
    integer: true,
    slider: { min: 16, max: 512, log: true },
    help: 'cells per side of the phase diagram',
  },
  {
    kind: 'number',
    key: 'mapT',
    core: 'classify.t',
    category: 'view',
    affects: ['map'],
    unit: '1/ω',
    label: 'classification time',
    symbol: 'T_map',
    min: 0,
    openMin: true,
    max: 1e5,
    slider: { min: 10, max: 1000, log: true },
    help: 'a cell is confined when R(T) stays below the cut-off (docs/physics.md: 200)',
  },
  {
    kind: 'number',
    key: 'cut',
    core: 'classify.cutoff',
    category: 'view',
    affects: ['map'],
    unit: 'l',
    label: 'radial cut-off',
    symbol: 'R_c',
    min: 0,
    openMin: true,
    max: 1e4,
    slider: { min: 5, max: 500, log: true },
    help: 'escaped once R passes it (docs/physics.md: 50; keep it well above γv0/(mω²))',
  },
  {
    kind: 'number',
    key: 'phmin',
    category: 'view',
    affects: ['map'],
    unit: 'rad',
    label: 'map φ_int from',
    symbol: 'φ_min',
    ...core('grid.phi_min'),
    slider: { min: -PI, max: PI },
    angle: true,
    help: 'left edge of the map',
  },
  {
    kind: 'number',
    key: 'phmax',
    category: 'view',
    affects: ['map'],
    unit: 'rad',
    label: 'map φ_int to',
    symbol: 'φ_max',
    ...core('grid.phi_max'),
    slider: { min: -PI, max: PI },
    angle: true,
    help: 'right edge of the map',
  },
  {
    kind: 'number',
    key: 'rmin',
    category: 'view',
    affects: ['map'],
    unit: 'l',
    label: 'map R_int from',
    symbol: 'R_min',
    ...core('grid.r_min'),
    slider: { min: 0, max: 20 },
    help: 'bottom edge of the map',
  },
  {
    kind: 'number',
    key: 'rmax',
    core: 'grid.r_max',
    category: 'view',
    affects: ['map'],
    unit: 'l',
    label: 'map R_int to',
    symbol: 'R_max',
    min: 0,
    openMin: true,
    max: 10000,
    slider: { min: 0.5, max: 30 },
    help: 'top edge of the map',
  },
  {
    kind: 'bool',
    key: 'portrait',
    category: 'view',
    affects: ['portrait'],
    label: 'Overdamped phase portrait (Fig. 2)',
    help: 'the R–α plane: flow, closed orbits of the invariant, fixed points',
  },
  {
    kind: 'bool',
    key: 'stab',
    category: 'view',
    affects: ['stability'],
    label: 'Limit-cycle stability vs m (Fig. 6)',
    help: 'R(T)/b from simulation and Re, Im λ* from eq. (23) against m',
  },
  {
    kind: 'number',
    key: 'smin',
    category: 'view',
    affects: ['stability'],
    unit: 'γv0/(lω²)',
    label: 'Fig. 6 m from',
    symbol: 'm_min',
    ...core('params.m'),
    slider: { min: 0.005, max: 1, log: true },
    help: 'smallest mass of the sweep',
  },
  {
    kind: 'number',
    key: 'smax',
    category: 'view',
    affects: ['stability'],
    unit: 'γv0/(lω²)',
    label: 'Fig. 6 m to',
    symbol: 'm_max',
    ...core('params.m'),
    slider: { min: 0.05, max: 5, log: true },
    help: 'largest mass of the sweep',
  },
  {
    kind: 'number',
    key: 'sn',
    category: 'view',
    affects: ['stability'],
    label: 'Fig. 6 masses',
    symbol: 'n_m',
    min: 4,
    max: 2000,
    integer: true,
    slider: { min: 8, max: 400, log: true },
    help: 'number of masses in the sweep',
  },
  {
    kind: 'bool',
    key: 'acc',
    category: 'view',
    affects: ['accuracy'],
    label: 'Linear-theory accuracy (Fig. 7)',
    help: 'Δ_R over δR0/R* and δα0/π, overdamped',
  },
  {
    kind: 'number',
    key: 'accx',
    category: 'view',
    affects: ['accuracy'],
    unit: '',
    label: 'Fig. 7 half-width',
    symbol: '±δ',
    min: 0,
    openMin: true,
    max: 0.9,
    slider: { min: 0.01, max: 0.5, log: true },
    help: 'the box is ±δ in δR0/R* and in δα0/π (paper: 0.1)',
  },
  {
    kind: 'number',
    key: 'accn',
    category: 'view',
    affects: ['accuracy'],
    label: 'Fig. 7 resolution',
    symbol: 'cells',
    min: 4,
    max: 256,
    integer: true,
    slider: { min: 8, max: 128, log: true },
    help: 'cells per side of the Fig. 7 map',
  },
  {
    kind: 'bool',
    key: 'ens',
    category: 'view',
    affects: ['ensemble'],
    label: 'Noise ensemble',
    help: 'N swimmers with the noise D_t, D_r: confined fraction, MSD, orientation correlation, P(R), mean first-passage time',
  },
  {
    kind: 'number',
    key: 'ensN',
    category: 'view',
    affects: ['ensemble'],
    label: 'ensemble swimmers',
    symbol: 'N',
    min: 1,
    max: 10000,
    integer: true,
    slider: { min: 16, max: 10000, log: true },
    help: 'swimmers of the ensemble, each with its own noise stream of the seed',
  },
  {
    kind: 'number',
    key: 'ensdr',
    category: 'view',
    affects: ['ensemble'],
    unit: 'l',
    label: 'cloud in R',
    symbol: 'ΔR',
    min: 0,
    max: 100,
    slider: { min: 0, max: 5 },
    help: 'the swimmers start with R_int uniform in R_int ± ΔR',
  },
  {
    kind: 'number',
    key: 'ensdp',
    category: 'view',
    affects: ['ensemble'],
    unit: 'rad',
    label: 'cloud in φ',
    symbol: 'Δφ',
    min: 0,
    max: 100,
    slider: { min: 0, max: PI },
    help: 'the swimmers start with φ_int uniform in φ_int ± Δφ',
  },
  {
    kind: 'enum',
    key: 'enscl',
    category: 'view',
    affects: [],
    label: 'Cloud in the frames',
    options: ['points', 'tails', 'off'],
    optionLabels: { points: 'points', tails: 'points with short tails', off: 'off' },
    help: 'the first 256 swimmers of the ensemble move with the clock in the rest and the rotating frame',
  },
  {
    kind: 'bool',
    key: 'enssw',
    category: 'view',
    affects: ['ensemble'],
    label: 'Confined fraction against D_r',
    help: 'beside the ensemble: one ensemble per D_r = 0, 10⁻¹⁴ … 10⁻², and the fraction still within the cut-off at T',
  },
  {
    kind: 'bool',
    key: 'pmap',
    category: 'view',
    affects: ['map'],
    label: 'Noisy probability map',
    help: 'the phase diagram without noise, and beside it the probability of confinement of each cell over K realisations of the noise D_t, D_r, with the noise-free domain walls dashed',
  },
  {
    kind: 'number',
    key: 'pK',
    category: 'view',
    affects: ['map'],
    label: 'realisations per cell',
    symbol: 'K',
    min: 1,
    max: 1024,
    integer: true,
    slider: { min: 8, max: 1024, log: true },
    help: 'the probability map refines to K realisations per cell: 8 first, then doubling',
  },
  {
    kind: 'bool',
    key: 'plane',
    category: 'view',
    affects: [],
    label: 'Parameter planes',
    help: 'over (m, γ_R) or (m, γ): which circles are stable (the m* curves as contours), and the confined fraction of the map of initial conditions; click a point to go there',
  },
  {
    kind: 'enum',
    key: 'ply',
    category: 'view',
    affects: [],
    label: 'planes: vertical axis',
    options: ['gr', 'g'],
    optionLabels: { gr: 'γ_R', g: 'γ (v0 = 1/γ in paper units)' },
    help: 'the parameter the planes vary upwards; m varies across',
  },
  {
    kind: 'number',
    key: 'plm0',
    category: 'view',
    affects: [],
    label: 'planes: smallest m',
    symbol: 'm₀',
    min: 0.001,
    max: 1000,
    slider: { min: 0.01, max: 10, log: true },
    help: 'the planes start at this mass',
  },
  {
    kind: 'number',
    key: 'plm1',
    category: 'view',
    affects: [],
    label: 'planes: largest m',
    symbol: 'm₁',
    min: 0.001,
    max: 1000,
    slider: { min: 0.01, max: 10, log: true },
    help: 'the planes end at this mass',
  },
  {
    kind: 'number',
    key: 'ply0',
    category: 'view',
    affects: [],
    label: 'planes: smallest γ_R (γ)',
    symbol: 'y₀',
    min: 0.001,
    max: 1000,
    slider: { min: 0.01, max: 10, log: true },
    help: 'the planes start at this γ_R (or γ)',
  },
  {
    kind: 'number',
    key: 'ply1',
    category: 'view',
    affects: [],
    label: 'planes: largest γ_R (γ)',
    symbol: 'y₁',
    min: 0.001,
    max: 1000,
    slider: { min: 0.01, max: 10, log: true },
    help: 'the planes end at this γ_R (or γ)',
  },
  {
    kind: 'number',
    key: 'plres',
    category: 'view',
    affects: [],
    label: 'stability plane resolution',
    symbol: 'points',
    min: 4,
    max: 256,
    integer: true,
    slider: { min: 8, max: 256, log: true },
    help: 'points per side of the stability plane',
  },
  {
    kind: 'number',
    key: 'plfres',
    category: 'view',
    affects: [],
    label: 'confinement plane resolution',
    symbol: 'points',
    min: 2,
    max: 128,
    integer: true,
    slider: { min: 4, max: 128, log: true },
    help: 'points per side of the confinement plane (each point is a whole map of initial conditions)',
  },
  {
    kind: 'number',
    key: 'plic',
    category: 'view',
    affects: [],
    label: 'initial conditions per point',
    symbol: 'N',
    min: 2,
    max: 256,
    integer: true,
    slider: { min: 4, max: 128, log: true },
    help: 'each confinement-plane point classifies an N × N map over the phase diagram’s box',
  },
  {
    kind: 'bool',
    key: 'pres',
    category: 'display',
    affects: [],
    label: 'Presentation mode (h)',
    help: 'only play/pause, large type and thick lines, for the back of a hall',
  },
  { kind: 'enum', key: 'theme', category: 'display', affects: [], label: 'Theme', options: ['default', 'projector'], help: 'projector: light, high contrast' },
  {
    kind: 'enum',
    key: 'ui',
    category: 'display',
    // shown in the basic interface too: the way back to every control
    basic: true,
    affects: [],
    label: 'Interface',
    options: ['full', 'basic', 'none'],
    help: "full: every control; basic: the paper's parameters and the initial condition; none: the views only",
  },
  { kind: 'bool', key: 'embed', category: 'display', affects: [], label: 'Embedded', help: 'for an iframe: no page header' },
  {
    kind: 'number',
    key: 'scene',
    category: 'lecture',
    affects: [],
    label: 'Lecture scene',
    symbol: 'scene',
    min: 0,
    max: 30,
    integer: true,
    slider: { min: 0, max: 30 },
    help: 'the scene of the lecture sequence on screen, counted from 1 (0: none)',
  },
  {
    kind: 'text',
    key: 'seq',
    category: 'lecture',
    affects: [],
    label: 'Lecture sequence',
    maxLength: 20000,
    help: "a lecturer's own sequence of scenes; empty: the built-in one",
  },
  {
    kind: 'text',
    key: 'cmp',
    category: 'view',
    affects: [],
    label: 'Comparison',
    maxLength: 400,
    help: 'a second parameter set B over the first: its parameters that differ from the defaults, as key:value pairs (m:0.05,gr:0.25)',
  },
  {
    kind: 'enum',
    key: 'early',
    category: 'view',
    affects: ['map'],
    label: 'Map shortcuts (exact)',
    options: ['settle', 'all', 'off'],
    help: 'settle: a cell on a stable circle stops; all: also certified escapes (their time is then an upper bound); off: none, every cell integrated to T or the cut-off',
  },
  {
    kind: 'enum',
    key: 'refine',
    category: 'view',
    affects: ['map'],
    label: 'Boundary refinement (approximate)',
    options: ['off', '2', '4'],
    optionLabels: { off: 'off (every cell integrated)', '2': 'every 2nd cell first', '4': 'every 4th cell first' },
    help: 'compute every 2nd or 4th cell first and integrate the rest only near a domain wall; cells in uniform regions are filled from their neighbours and a small island can be missed (at most 6 and 39 of 16,384 cells changed on the Fig. 4 and 5 maps)',
  },
  {
    kind: 'enum',
    key: 'kernel',
    category: 'display',
    affects: [],
    label: 'WASM kernel',
    options: ['auto', 'simd128', 'scalar'],
    optionLabels: { auto: 'auto (SIMD where available)', simd128: 'simd128', scalar: 'scalar' },
    help: 'auto: the 128-bit SIMD build where the browser has it, else the scalar one; both give the same bits (changing it reloads the page)',
  },
  {
    kind: 'list',
    key: 'tomo',
    category: 'view',
    affects: ['map'],
    unit: 'γv0/(lω²)',
    label: 'Tomography masses',
    ...core('params.m'),
    maxItems: 12,
    help: 'small multiples of the map over these masses, e.g. 0.08,0.1,0.15,0.2,0.25,0.4 (Fig. 4)',
  },
];

export const FIELD_BY_KEY: ReadonlyMap<string, Field> = new Map(FIELDS.map((f) => [f.key, f]));

/** For each view, the keys whose change makes it recompute (derived from the fields). */
export const KEYS_OF_VIEW = Object.fromEntries(
  VIEWS.map((v) => [v, new Set(FIELDS.filter((f) => f.affects.includes(v)).map((f) => f.key))]),
) as unknown as Readonly<Record<View, ReadonlySet<keyof State>>>;

/** Does a change of `changed` make `view` recompute? */
export function affects(view: View, changed: Iterable<keyof State>): boolean {
  const keys = KEYS_OF_VIEW[view];
  for (const k of changed) if (keys.has(k)) return true;
  return false;
}

/** The comparison B's own fields (`cmp=`, state/compare.ts): the physics but T, which the two
 *  share with the clock. */
export const COMPARISON_KEYS: ReadonlySet<keyof State> = new Set(FIELDS.filter((f) => f.category === 'physics' && f.key !== 'T').map((f) => f.key));

/** The keys the basic interface shows. */
export const BASIC_KEYS: ReadonlySet<keyof State> = new Set(FIELDS.filter((f) => f.basic).map((f) => f.key));

/** The keys of a category. */
export function keysOf(category: Category): ReadonlySet<keyof State> {
  return new Set(FIELDS.filter((f) => f.category === category).map((f) => f.key));
}

/** "a number in (0, 1000]" */
export function describeRange(f: NumberField | ListField): string {
  const lo = f.openMin ? '(' : '[';
  const what = f.kind === 'number' && f.integer ? 'an integer' : 'a number';
  return `${what} in ${lo}${formatBound(f.min)}, ${formatBound(f.max)}]`;
}

function formatBound(v: number): string {
  return Math.abs(v) >= 1e5 ? v.toExponential().replace('e+', 'e') : String(v);
}

export function inRange(f: NumberField | ListField, v: number): boolean {
  if (!Number.isFinite(v)) return false;
  if (f.kind === 'number' && f.integer && !Number.isInteger(v)) return false;
  return (f.openMin ? v > f.min : v >= f.min) && v <= f.max;
}

/** The parameters the physics core sees (paper units applied). */
export function coreParams(s: State): CoreParams {
  return {
    m: s.m,
    mu: s.mu,
    l: s.pu ? 1 : s.l,
    gamma: s.g,
    gamma_r: s.gr,
    v0: s.pu ? 1 / s.g : s.v0,
    omega: s.pu ? 1 : s.w,
    torque_m: s.M,
    noise_t: s.Dt,
    noise_r: s.Dr,
    seed: s.seed,
  };
}

export function coreInitial(s: State): CoreInitial {
  return { r0: s.R0, theta0: s.th0, phi0: s.ph0, init_velocity: s.iv };
}

/**
 * A value the UI is about to write (a drag, a slider, a key), admitted as a link would be: a
 * number past a bound is clamped to it, one that cannot be (NaN, the open lower bound) or an
 * unknown option is refused. `message` names the field and the allowed range when the value
 * was changed or refused; `value` is undefined when refused.
 */
export function admit<K extends keyof State>(key: K, value: State[K]): { value: State[K] | undefined; message?: string } {
  const f = FIELD_BY_KEY.get(key);
  if (!f) return { value };
  const name = f.kind === 'number' ? f.symbol : key;
  switch (f.kind) {
    case 'number': {
      const v = value as number;
      // + 0: −0 is written as 0, as a link reads it
      if (inRange(f, v)) return { value: (v + 0) as State[K] };
      const allowed = describeRange(f);
      if (Number.isFinite(v)) {
        if (v > f.max) return { value: f.max as State[K], message: `${name} = ${v} is past ${allowed}: set to ${f.max}` };
        if (!f.openMin && v < f.min) return { value: f.min as State[K], message: `${name} = ${v} is past ${allowed}: set to ${f.min}` };
        if (f.integer && inRange(f, Math.round(v))) return { value: Math.round(v) as State[K] };
      }
      return { value: undefined, message: `${name} = ${v} is not allowed (${allowed}): the value is kept` };
    }
    case 'enum':
      return f.options.includes(value as string)
        ? { value }
        : { value: undefined, message: `${key} = ${String(value)} is not one of ${f.options.join(', ')}: the value is kept` };
    case 'list': {
      const items = value as number[];
      const kept = items.filter((x) => inRange(f, x)).slice(0, f.maxItems);
      return kept.length === items.length
        ? { value }
        : { value: kept as State[K], message: `${key}: ${items.length - kept.length} value(s) outside ${describeRange(f)} or past ${f.maxItems} left out` };
    }
    case 'bool':
      return { value: Boolean(value) as State[K] };
    case 'text':
      return typeof value === 'string' && value.length <= f.maxLength
        ? { value }
        : { value: undefined, message: `${key} is not text of at most ${f.maxLength} characters: the value is kept` };
  }
}
