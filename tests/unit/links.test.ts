// Published links and the full state each must decode to — forever. Add rows; never change one.
// The state is written out here, not taken from the page's defaults: a default changed in
// state/schema.ts must not change what a published link means (state/link-versions.ts).
import { describe, expect, it } from 'vitest';
import { LINK_BASES, V1_BASE } from '../../web/src/state/link-versions';
import { DEFAULTS, SCHEMA_VERSION, type State } from '../../web/src/state/schema';
import { decodeUrl, encodeUrl } from '../../web/src/state/url';

const PI = Math.PI;

/** Every field of a v=1 link that names none, as published with v=1. */
const V1: State = {
  model: 'inertial',
  pu: true,
  iv: 'rest',
  m: 0.15,
  g: 0.5,
  gr: 0.25,
  R0: 2.5,
  th0: 0,
  ph0: PI / 4,
  T: 200,
  speed: 4,
  circ: true,
  play: true,
  ui: 'full',
  v0: 2,
  mu: 1,
  w: 1,
  l: 1,
  M: 0,
  Dt: 0,
  Dr: 0,
  seed: 1,
  ens: false,
  ensN: 512,
  ensdr: 0,
  ensdp: 0,
  enscl: 'points',
  enssw: false,
  pmap: false,
  pK: 32,
  map: true,
  res: 128,
  mapT: 200,
  cut: 50,
  phmin: -PI,
  phmax: PI,
  rmin: 0,
  rmax: 10,
  early: 'settle',
  refine: 'off',
  kernel: 'auto',
  tomo: [],
  plane: false,
  ply: 'gr',
  plm0: 0.02,
  plm1: 1,
  ply0: 0.05,
  ply1: 1,
  plres: 64,
  plfres: 16,
  plic: 32,
  portrait: true,
  stab: false,
  smin: 0.02,
  smax: 1,
  sn: 60,
  acc: false,
  accx: 0.1,
  accn: 24,
  pres: false,
  theme: 'default',
  embed: false,
  scene: 0,
  seq: '',
  cmp: '',
};

const PUBLISHED: [string, Partial<State>][] = [
  ['?v=1', {}],
  ['?v=1&m=0.05&g=0.5&gr=0.25&R0=2.5&th0=0&ph0=pi/4&T=200', { m: 0.05, g: 0.5, gr: 0.25, R0: 2.5, th0: 0, ph0: PI / 4, T: 200 }],
  ['?v=1&m=0.15&g=0.5&gr=0.25&R0=2.5&th0=0&ph0=pi/4&T=200', { m: 0.15 }],
  [
    '?v=1&model=overdamped&pu=0&m=2&g=1&gr=1&v0=1&mu=1&w=1&l=1&R0=5&th0=pi/4&ph0=0&T=60&map=0',
    { model: 'overdamped', pu: false, m: 2, g: 1, gr: 1, v0: 1, mu: 1, w: 1, l: 1, R0: 5, th0: PI / 4, ph0: 0, T: 60, map: false },
  ],
  ['?v=1&m=0.2&g=0.5&gr=0.2&mu=1&tomo=0.08,0.1,0.15,0.2,0.25,0.4', { m: 0.2, gr: 0.2, tomo: [0.08, 0.1, 0.15, 0.2, 0.25, 0.4] }],
  [
    '?v=1&m=0.15&g=0.5&gr=0.25&R0=2.5&th0=0&ph0=pi/4&T=200&stab=1&smin=0.02&smax=1&sn=60&map=0&play=0',
    { stab: true, smin: 0.02, smax: 1, sn: 60, map: false, play: false },
  ],
  [
    '?v=1&model=overdamped&pu=0&m=1&mu=1&gr=2&v0=1&g=1&w=1&l=1&R0=2.2&th0=pi/2&ph0=0&T=60&acc=1&map=0',
    { model: 'overdamped', pu: false, m: 1, mu: 1, gr: 2, v0: 1, g: 1, w: 1, l: 1, R0: 2.2, th0: PI / 2, ph0: 0, T: 60, acc: true, map: false },
  ],
  ['?v=1&iv=fluid&Dt=0.01&Dr=0.02&seed=7&M=0.1&circ=0&speed=10', { iv: 'fluid', Dt: 0.01, Dr: 0.02, seed: 7, M: 0.1, circ: false, speed: 10 }],
  ['?v=1&res=256&mapT=400&cut=100&phmin=-pi/2&phmax=pi/2&rmin=1&rmax=5', { res: 256, mapT: 400, cut: 100, phmin: -PI / 2, phmax: PI / 2, rmin: 1, rmax: 5 }],
  ['?v=1&pres=1&theme=projector', { pres: true, theme: 'projector' }],
  ['?v=1&ui=basic&embed=1', { ui: 'basic', embed: true }],
  ['?v=1&accx=0.2&accn=32&portrait=0', { accx: 0.2, accn: 32, portrait: false }],
];

describe('published links', () => {
  for (const [link, expected] of PUBLISHED) {
    it(`decode ${link}`, () => {
      const { state, messages } = decodeUrl(link);
      expect(messages).toEqual([]);
      expect(state).toEqual({ ...V1, ...expected });
    });
  }
});

describe('link versions', () => {
  it('v=1 is read against its frozen base, which is the state written out above', () => {
    expect(V1_BASE).toEqual(V1);
    expect(Object.isFrozen(V1_BASE)).toBe(true);
  });

  it("the page's defaults are the newest version's base: a changed default needs a new version", () => {
    // if this fails after a default was changed: add v=2 in state/link-versions.ts (its header
    // says how) rather than editing V1_BASE
    expect(DEFAULTS).toEqual(LINK_BASES[SCHEMA_VERSION]);
  });

  it('a link without v reads as the newest version; an unknown v says so and reads as it', () => {
    expect(decodeUrl('?m=0.2')).toEqual(decodeUrl(`?v=${SCHEMA_VERSION}&m=0.2`));
    const { state, messages } = decodeUrl('?v=7&m=0.2');
    expect(state.m).toBe(0.2);
    expect(messages.map((m) => m.message)).toEqual([`v = "7" is not a known link version: read as v=${SCHEMA_VERSION}`]);
  });

  it('every link written is read back to its state', () => {
    for (const [link] of PUBLISHED) {
      const { state } = decodeUrl(link);
      expect(decodeUrl(encodeUrl(state)).state).toEqual(state);
    }
  });
});

describe('link length', () => {
  it('stays far below the ~2000 characters places accept, so no compressed form is needed', async () => {
    const { encodeUrl } = await import('../../web/src/state/url');
    const { FIELDS } = await import('../../web/src/state/schema');
    // every setting away from its default, numbers with many digits, the longest list
    const s: Record<string, unknown> = { ...DEFAULTS, pu: false };
    for (const f of FIELDS) {
      if (f.kind === 'number') s[f.key] = f.integer ? f.max : -123.456789012345;
      else if (f.kind === 'list') s[f.key] = Array.from({ length: f.maxItems }, (_, i) => 0.123456789012345 + i);
      else if (f.kind === 'enum') s[f.key] = f.options[f.options.length - 1];
      // a lecturer's own sequence is the one field that may be long: it is compressed (sequence.ts)
      else if (f.kind === 'text') s[f.key] = '';
      else s[f.key] = !DEFAULTS[f.key];
    }
    const link = `https://example.org/rototaxis/${encodeUrl(s as unknown as State)}`;
    expect(link.length).toBeLessThan(1500);
  });
});
