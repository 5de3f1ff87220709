// What a link means, by its version `v=`. A link is read against the base of its version: the
// state of every key it does not name. The base of v=1 is written out below, as the defaults were
// when v=1 was published, and never changes: a link made today reads the same in years.
//
// The page's own defaults (state/schema.ts) must equal the newest version's base (tested). To
// change a default, add a version: copy V1_BASE to V2_BASE with the new value, add it to
// LINK_BASES, raise SCHEMA_VERSION to 2 and say so in docs/links.md. v=1 links then keep their
// meaning, new links are written as v=2, and a link without `v` reads as the newest version.

import type { State } from './schema';

/** The base of a v=1 link: the defaults of v=1, frozen. */
export const V1_BASE: Readonly<State> = Object.freeze({
  model: 'inertial',
  pu: true,
  iv: 'rest',
  m: 0.15,
  g: 0.5,
  gr: 0.25,
  R0: 2.5,
  th0: 0,
  ph0: Math.PI / 4,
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
  phmin: -Math.PI,
  phmax: Math.PI,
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
});

/** Every published version's base. */
export const LINK_BASES: Readonly<Record<number, Readonly<State>>> = Object.freeze({ 1: V1_BASE });
