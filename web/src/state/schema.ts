// The explorer's state, declared once: every parameter and view setting as a field of SECTIONS,
// with its URL key, default, allowed range, control group and the views it moves. The `State`
// type, DEFAULTS, the control groups and their order, docs/links.md and the views' dependencies
// are all derived from it. Keys, once published, are never reused with another meaning (links
// are versioned: state/link-versions.ts).

import { CORE_SCHEMA } from '../shared/core-schema.generated';
import type { CoreInitial, CoreParams, Model } from '../shared/protocol';
import type { InitVelocity } from '../shared/core-types.generated';

export const SCHEMA_VERSION = 1;

export type { CoreInitial, CoreParams, InitVelocity, Model };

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

/** A field of the core: `group.name` in `rototaxis schema` (wasm-core/src/schema.rs). */
export type CoreRef = `${Exclude<keyof typeof CORE_SCHEMA, 'enums' | 'grid_side_max' | 'map_integration' | 'outcomes' | 'plane_bits'>}.${string}`;

/** What every field declares about itself, whatever its kind. */
interface FieldBase {
  category: Category;
  /** the views that depend on it (the time series and frames follow `trajectory`) */
  affects: readonly View[];
  /** its unit, in the paper's units γv0 (force), l (length), 1/ω (time); '' for a pure number */
  unit?: string;
  /** shown in the basic interface (`ui=basic`): the paper's parameters and the initial condition */
  basic?: true;
  label: string;
  help: string;
}

/** A number: a slider and a numeric input. */
interface NumberSpec extends FieldBase {
  kind: 'number';
  key: string;
  default: number;
  /** the symbol shown beside the slider */
  symbol: string;
  min: number;
  max: number;
  /** the lower bound itself is not allowed */
  openMin?: boolean;
  /** the core's field it is passed to: its range is the core's, or lies inside it (`core()`) */
  core?: CoreRef;
  integer?: boolean;
  /** the slider's own range (the numeric input accepts the whole allowed range) */
  slider: { min: number; max: number; log?: boolean };
  /** an angle: written as a multiple of π in links when it is one */
  angle?: boolean;
}

/** One of a list of options: a select. */
interface EnumSpec extends FieldBase {
  kind: 'enum';
  key: string;
  default: string;
  options: readonly string[];
  /** what the control shows for each option (the link keeps the option itself) */
  optionLabels?: Readonly<Record<string, string>>;
}

/** A switch: a checkbox. */
interface BoolSpec extends FieldBase {
  kind: 'bool';
  key: string;
  default: boolean;
}

/** A comma-separated list of numbers. */
interface ListSpec extends FieldBase {
  kind: 'list';
  key: string;
  default: readonly number[];
  min: number;
  max: number;
  openMin?: boolean;
  core?: CoreRef;
  maxItems: number;
}

/** Free text (a lecture sequence); what it holds is checked where it is read. */
interface TextSpec extends FieldBase {
  kind: 'text';
  key: string;
  default: string;
  maxLength: number;
}

type FieldSpec = NumberSpec | EnumSpec | BoolSpec | ListSpec | TextSpec;

/** A group of controls, in the order the panel shows them; `controls: false`: set by other
 *  parts of the page (the lecture sequence, the comparison), with no control of their own. */
interface Section {
  title: string;
  /** open on a first visit: the paper's parameters and the most used controls */
  open?: boolean;
  controls?: false;
  fields: readonly FieldSpec[];
}

const PI = Math.PI;

type CoreRange = { min: number; max: number; open_min: boolean; integer?: boolean };

/** The range of a core field, as the core validates it: the page's validation is the core's. A
 *  field may narrow it (`within`), never widen it: a bound outside the core's throws here. */
function core(
  ref: CoreRef,
  within: { min?: number; max?: number; openMin?: boolean } = {},
): { core: CoreRef; min: number; max: number; openMin: boolean; integer?: true } {
  const [group, name] = ref.split('.') as [keyof typeof CORE_SCHEMA, string];
  const r = (CORE_SCHEMA[group] as unknown as Record<string, CoreRange>)[name];
  if (!r) throw new Error(`the core has no field ${ref}`);
  const min = within.min ?? r.min;
  const max = within.max ?? r.max;
  const openMin = within.openMin ?? (min === r.min && r.open_min);
  const inside = min >= r.min && max <= r.max && min <= max && !(min === r.min && r.open_min && !openMin);
  if (!inside) throw new Error(`${ref}: [${min}, ${max}] is not inside the core's range`);
  return { core: ref, min, max, openMin, ...(r.integer ? { integer: true as const } : {}) };
}

/** The masses of Fig. 4 (a)–(f). */
export const FIG4_MASSES: readonly number[] = [0.08, 0.1, 0.15, 0.2, 0.25, 0.4];

/** Every field in the order of the controls and of the links. */
export const SECTIONS = [
  {
    title: 'Model',
    open: true,
    fields: [
      {
        kind: 'enum',
        key: 'model',
        default: 'inertial',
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
        default: true,
        category: 'physics',
        affects: ['trajectory', 'theory', 'map', 'portrait', 'stability', 'accuracy', 'ensemble'],
        label: 'Paper units (v0 = 1/γ, l = ω = 1)',
        help: 'γv0, l and 1/ω are the units of force, length and time',
      },
      {
        kind: 'enum',
        key: 'iv',
        default: 'rest',
        category: 'physics',
        affects: ['trajectory', 'theory', 'map', 'stability', 'ensemble'],
        label: 'Initial velocity',
        options: ['rest', 'fluid', 'swim'],
        help: 'rest: Ṙ = 0, φ̇ = 0; fluid: co-moving with the fluid; swim: the overdamped velocities',
      },
    ],
  },
  {
    title: 'Parameters',
    open: true,
    fields: [
      {
        kind: 'number',
        key: 'm',
        default: 0.15,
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
        default: 0.5,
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
        default: 0.25,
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
    ],
  },
  {
    title: 'Initial condition',
    open: true,
    fields: [
      {
        kind: 'number',
        key: 'R0',
        default: 2.5,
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
        default: 0,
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
        default: PI / 4,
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
    ],
  },
  {
    title: 'Run and view',
    // the interface level in an open group: ui=basic can always be left from the page
    open: true,
    fields: [
      {
        kind: 'number',
        key: 'T',
        default: 200,
        category: 'physics',
        basic: true,
        affects: ['trajectory', 'stability', 'ensemble'],
        unit: '1/ω',
        label: 'duration',
        symbol: 'T',
        ...core('trajectory.t', { max: 1e6 }),
        slider: { min: 10, max: 10000, log: true },
        help: 'simulated time, in units of 1/ω',
      },
      {
        kind: 'number',
        key: 'speed',
        default: 4,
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
        default: true,
        category: 'view',
        affects: [],
        label: 'Predicted circles',
        help: 'dashed: R* (overdamped fixed point) and b of each limit cycle',
      },
      { kind: 'bool', key: 'play', default: true, category: 'view', affects: [], label: 'Play on load', help: 'start the animation when the page opens' },
      {
        kind: 'enum',
        key: 'ui',
        default: 'full',
        category: 'display',
        // shown in the basic interface too: the way back to every control
        basic: true,
        affects: [],
        label: 'Interface',
        options: ['full', 'basic', 'none'],
        help: "full: every control; basic: the paper's parameters and the initial condition; none: the views only",
      },
    ],
  },
  {
    title: 'More parameters',
    fields: [
      {
        kind: 'number',
        key: 'v0',
        default: 2,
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
        default: 1,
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
        default: 1,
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
        default: 1,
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
        default: 0,
        category: 'physics',
        affects: ['trajectory', 'theory', 'map', 'portrait', 'stability', 'ensemble', 'accuracy'],
        unit: 'γv0·l',
        label: 'internal torque',
        symbol: 'M',
        ...core('params.torque_m'),
        slider: { min: -1, max: 1 },
        help: 'internal torque M (circle swimmers)',
      },
    ],
  },
  {
    title: 'Noise',
    fields: [
      {
        kind: 'number',
        key: 'Dt',
        default: 0,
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
        default: 0,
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
        default: 1,
        category: 'physics',
        affects: ['trajectory', 'map', 'stability', 'ensemble'],
        unit: '',
        label: 'noise seed',
        symbol: 'seed',
        ...core('params.seed'),
        slider: { min: 0, max: 100 },
        help: 'seed of the noise',
      },
      {
        kind: 'bool',
        key: 'ens',
        default: false,
        category: 'view',
        affects: ['ensemble'],
        label: 'Noise ensemble',
        help: 'N swimmers with the noise D_t, D_r: confined fraction, MSD, orientation correlation, P(R), mean first-passage time',
      },
      {
        kind: 'number',
        key: 'ensN',
        default: 512,
        category: 'view',
        affects: ['ensemble'],
        label: 'ensemble swimmers',
        symbol: 'N',
        ...core('ensemble.n', { max: 10000 }),
        slider: { min: 16, max: 10000, log: true },
        help: 'swimmers of the ensemble, each with its own noise stream of the seed',
      },
      {
        kind: 'number',
        key: 'ensdr',
        default: 0,
        category: 'view',
        affects: ['ensemble'],
        unit: 'l',
        label: 'cloud in R',
        symbol: 'ΔR',
        ...core('ensemble.ic_spread_r', { max: 100 }),
        slider: { min: 0, max: 5 },
        help: 'the swimmers start with R_int uniform in R_int ± ΔR',
      },
      {
        kind: 'number',
        key: 'ensdp',
        default: 0,
        category: 'view',
        affects: ['ensemble'],
        unit: 'rad',
        label: 'cloud in φ',
        symbol: 'Δφ',
        ...core('ensemble.ic_spread_phi', { max: 100 }),
        slider: { min: 0, max: PI },
        help: 'the swimmers start with φ_int uniform in φ_int ± Δφ',
      },
      {
        kind: 'enum',
        key: 'enscl',
        default: 'points',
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
        default: false,
        category: 'view',
        affects: ['ensemble'],
        label: 'Confined fraction against D_r',
        help: 'beside the ensemble: one ensemble per D_r = 0, 10⁻¹⁴ … 10⁻², and the fraction still within the cut-off at T',
      },
      {
        kind: 'bool',
        key: 'pmap',
        default: false,
        category: 'view',
        affects: ['map'],
        label: 'Noisy probability map',
        help: 'the phase diagram without noise, and beside it the probability of confinement of each cell over K realisations of the noise D_t, D_r, with the noise-free domain walls dashed',
      },
      {
        kind: 'number',
        key: 'pK',
        default: 32,
        category: 'view',
        affects: ['map'],
        label: 'realisations per cell',
        symbol: 'K',
        ...core('classify.realizations', { max: 1024 }),
        slider: { min: 8, max: 1024, log: true },
        help: 'the probability map refines to K realisations per cell: 8 first, then doubling',
      },
    ],
  },
  {
    title: 'Phase diagram',
    fields: [
      {
        kind: 'bool',
        key: 'map',
        default: true,
        category: 'view',
        affects: ['map'],
        label: 'Phase diagram',
        help: 'the map of initial conditions: confined (blue) or escaping (yellow), Fig. 4',
      },
      {
        kind: 'number',
        key: 'res',
        default: 128,
        category: 'view',
        affects: ['map'],
        label: 'map resolution',
        symbol: 'cells',
        ...core('grid.nx', { min: 8, max: 512 }),
        slider: { min: 16, max: 512, log: true },
        help: 'cells per side of the phase diagram',
      },
      {
        kind: 'number',
        key: 'mapT',
        default: 200,
        category: 'view',
        affects: ['map'],
        unit: '1/ω',
        label: 'classification time',
        symbol: 'T_map',
        ...core('classify.t', { max: 1e5 }),
        slider: { min: 10, max: 1000, log: true },
        help: 'a cell is confined when R(T) stays below the cut-off (docs/physics.md: 200)',
      },
      {
        kind: 'number',
        key: 'cut',
        default: 50,
        category: 'view',
        affects: ['map', 'ensemble'],
        unit: 'l',
        label: 'radial cut-off',
        symbol: 'R_c',
        ...core('classify.cutoff', { max: 1e4 }),
        slider: { min: 5, max: 500, log: true },
        help: 'escaped once R passes it (docs/physics.md: 50; keep it well above γv0/(mω²))',
      },
      {
        kind: 'number',
        key: 'phmin',
        default: -PI,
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
        default: PI,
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
        default: 0,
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
        default: 10,
        category: 'view',
        affects: ['map'],
        unit: 'l',
        label: 'map R_int to',
        symbol: 'R_max',
        ...core('grid.r_max', { openMin: true }),
        slider: { min: 0.5, max: 30 },
        help: 'top edge of the map',
      },
      {
        kind: 'enum',
        key: 'early',
        default: 'settle',
        category: 'view',
        affects: ['map'],
        label: 'Map shortcuts (exact)',
        options: ['settle', 'all', 'off'],
        help: 'settle: a cell on a stable circle stops; all: also certified escapes (their time is then an upper bound); off: none, every cell integrated to T or the cut-off',
      },
      {
        kind: 'enum',
        key: 'refine',
        default: 'off',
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
        default: 'auto',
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
        default: [],
        category: 'view',
        affects: ['map'],
        unit: 'γv0/(lω²)',
        label: 'Tomography masses',
        ...core('params.m'),
        maxItems: 12,
        help: 'small multiples of the map over these masses, e.g. 0.08,0.1,0.15,0.2,0.25,0.4 (Fig. 4)',
      },
    ],
  },
  {
    title: 'Parameter planes',
    fields: [
      {
        kind: 'bool',
        key: 'plane',
        default: false,
        category: 'view',
        affects: [],
        label: 'Parameter planes',
        help: 'over (m, γ_R) or (m, γ): which circles are stable (the m* curves as contours), and the confined fraction of the map of initial conditions; click a point to go there',
      },
      {
        kind: 'enum',
        key: 'ply',
        default: 'gr',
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
        default: 0.02,
        category: 'view',
        affects: [],
        label: 'planes: smallest m',
        symbol: 'm₀',
        ...core('planes.m_min', { min: 0.001 }),
        slider: { min: 0.01, max: 10, log: true },
        help: 'the planes start at this mass',
      },
      {
        kind: 'number',
        key: 'plm1',
        default: 1,
        category: 'view',
        affects: [],
        label: 'planes: largest m',
        symbol: 'm₁',
        ...core('planes.m_max', { min: 0.001 }),
        slider: { min: 0.01, max: 10, log: true },
        help: 'the planes end at this mass',
      },
      {
        kind: 'number',
        key: 'ply0',
        default: 0.05,
        category: 'view',
        affects: [],
        label: 'planes: smallest γ_R (γ)',
        symbol: 'y₀',
        ...core('planes.y_min', { min: 0.001 }),
        slider: { min: 0.01, max: 10, log: true },
        help: 'the planes start at this γ_R (or γ)',
      },
      {
        kind: 'number',
        key: 'ply1',
        default: 1,
        category: 'view',
        affects: [],
        label: 'planes: largest γ_R (γ)',
        symbol: 'y₁',
        ...core('planes.y_max', { min: 0.001 }),
        slider: { min: 0.01, max: 10, log: true },
        help: 'the planes end at this γ_R (or γ)',
      },
      {
        kind: 'number',
        key: 'plres',
        default: 64,
        category: 'view',
        affects: [],
        label: 'stability plane resolution',
        symbol: 'points',
        ...core('planes.nx', { min: 4, max: 256 }),
        slider: { min: 8, max: 256, log: true },
        help: 'points per side of the stability plane',
      },
      {
        kind: 'number',
        key: 'plfres',
        default: 16,
        category: 'view',
        affects: [],
        label: 'confinement plane resolution',
        symbol: 'points',
        ...core('planes.nx', { min: 2, max: 128 }),
        slider: { min: 4, max: 128, log: true },
        help: 'points per side of the confinement plane (each point is a whole map of initial conditions)',
      },
      {
        kind: 'number',
        key: 'plic',
        default: 32,
        category: 'view',
        affects: [],
        label: 'initial conditions per point',
        symbol: 'N',
        ...core('grid.nx', { min: 2, max: 256 }),
        slider: { min: 4, max: 128, log: true },
        help: 'each confinement-plane point classifies an N × N map over the phase diagram’s box',
      },
    ],
  },
  {
    title: 'Theory views',
    fields: [
      {
        kind: 'bool',
        key: 'portrait',
        default: true,
        category: 'view',
        affects: ['portrait'],
        label: 'Overdamped phase portrait (Fig. 2)',
        help: 'the R–α plane: flow, closed orbits of the invariant, fixed points',
      },
      {
        kind: 'bool',
        key: 'stab',
        default: false,
        category: 'view',
        affects: ['stability'],
        label: 'Limit-cycle stability vs m (Fig. 6)',
        help: 'R(T)/b from simulation and Re, Im λ* from eq. (23) against m',
      },
      {
        kind: 'number',
        key: 'smin',
        default: 0.02,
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
        default: 1,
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
        default: 60,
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
        default: false,
        category: 'view',
        affects: ['accuracy'],
        label: 'Linear-theory accuracy (Fig. 7)',
        help: 'Δ_R over δR0/R* and δα0/π, overdamped',
      },
      {
        kind: 'number',
        key: 'accx',
        default: 0.1,
        category: 'view',
        affects: ['accuracy'],
        unit: '',
        label: 'Fig. 7 half-width',
        symbol: '±δ',
        ...core('overdamped.box', { max: 0.9 }),
        slider: { min: 0.01, max: 0.5, log: true },
        help: 'the box is ±δ in δR0/R* and in δα0/π (paper: 0.1)',
      },
      {
        kind: 'number',
        key: 'accn',
        default: 24,
        category: 'view',
        affects: ['accuracy'],
        label: 'Fig. 7 resolution',
        symbol: 'cells',
        ...core('overdamped.nx', { min: 4, max: 256 }),
        slider: { min: 8, max: 128, log: true },
        help: 'cells per side of the Fig. 7 map',
      },
    ],
  },
  {
    title: 'Display',
    fields: [
      {
        kind: 'bool',
        key: 'pres',
        default: false,
        category: 'display',
        affects: [],
        label: 'Presentation mode (h)',
        help: 'only play/pause, large type and thick lines, for the back of a hall',
      },
      {
        kind: 'enum',
        key: 'theme',
        default: 'default',
        category: 'display',
        affects: [],
        label: 'Theme',
        options: ['default', 'projector'],
        help: 'projector: light, high contrast',
      },
      { kind: 'bool', key: 'embed', default: false, category: 'display', affects: [], label: 'Embedded', help: 'for an iframe: no page header' },
    ],
  },
  {
    title: 'Lecture and comparison',
    // set by the lecture sequence and the comparison panel, not by controls of their own
    controls: false,
    fields: [
      {
        kind: 'number',
        key: 'scene',
        default: 0,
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
        default: '',
        category: 'lecture',
        affects: [],
        label: 'Lecture sequence',
        maxLength: 20000,
        help: "a lecturer's own sequence of scenes; empty: the built-in one",
      },
      {
        kind: 'text',
        key: 'cmp',
        default: '',
        category: 'view',
        affects: [],
        label: 'Comparison',
        maxLength: 400,
        help: 'a second parameter set B over the first: its parameters that differ from the defaults, as key:value pairs (m:0.05,gr:0.25)',
      },
    ],
  },
] as const satisfies readonly Section[];

type Spec = (typeof SECTIONS)[number]['fields'][number];
type ValueOf<F> = F extends { kind: 'number' }
  ? number
  : F extends { kind: 'bool' }
    ? boolean
    : F extends { kind: 'enum'; options: readonly (infer O)[] }
      ? O
      : F extends { kind: 'list' }
        ? number[]
        : F extends { kind: 'text' }
          ? string
          : never;

/** The explorer's state: one value per field. */
export type State = { [F in Spec as F['key']]: ValueOf<F> };

type KeyOf<T> = { [K in keyof State]: State[K] extends T ? K : never }[keyof State];
export type NumberKey = KeyOf<number>;

export interface NumberField extends Omit<NumberSpec, 'key'> {
  key: NumberKey;
}
export interface EnumField<K extends keyof State = keyof State> extends Omit<EnumSpec, 'key'> {
  key: K;
}
export interface BoolField extends Omit<BoolSpec, 'key'> {
  key: KeyOf<boolean>;
}
export interface ListField extends Omit<ListSpec, 'key'> {
  key: KeyOf<number[]>;
}
export interface TextField extends Omit<TextSpec, 'key'> {
  key: KeyOf<string> & Extract<Spec, { kind: 'text' }>['key'];
}
export type Field = NumberField | EnumField | BoolField | ListField | TextField;

/** Every field, in the order of the controls and of the links. */
export const FIELDS: readonly Field[] = SECTIONS.flatMap((s) => s.fields as readonly Field[]);

/** Each field's default (a list's copied, so that no state shares the table's array). */
export const DEFAULTS: Readonly<State> = Object.freeze(
  Object.fromEntries(FIELDS.map((f) => [f.key, Array.isArray(f.default) ? [...f.default] : f.default])) as unknown as State,
);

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
