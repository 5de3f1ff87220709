// The field table: every URL field declares its kind, range, default, unit, category and the
// views it affects, and the page's key sets are derived from it.
import { describe, expect, it } from 'vitest';
import { BASIC_KEYS, DEFAULTS, FIELDS, KEYS_OF_VIEW, VIEWS, affects, keysOf, type State } from '../../web/src/state/schema';

const sorted = (s: ReadonlySet<string>) => [...s].sort();

describe('FIELDS', () => {
  it('declares every key of the state once, with a default, a category and valid views', () => {
    expect(FIELDS.map((f) => f.key).sort()).toEqual(Object.keys(DEFAULTS).sort());
    expect(new Set(FIELDS.map((f) => f.key)).size).toBe(FIELDS.length);
    for (const f of FIELDS) {
      expect(['physics', 'view', 'display', 'lecture']).toContain(f.category);
      for (const v of f.affects) expect(VIEWS).toContain(v);
    }
  });

  it('keeps the display fields apart: pres, theme, ui, embed and the kernel', () => {
    expect(sorted(keysOf('display'))).toEqual(['embed', 'kernel', 'pres', 'theme', 'ui']);
    for (const k of keysOf('display')) for (const v of VIEWS) expect(KEYS_OF_VIEW[v].has(k)).toBe(false);
  });

  it('every physics field moves the trajectory, every number field has a unit', () => {
    for (const k of keysOf('physics')) expect(KEYS_OF_VIEW.trajectory.has(k), k).toBe(true);
    for (const f of FIELDS) if (f.kind === 'number' && f.category === 'physics') expect(f.unit, f.key).toBeDefined();
  });
});

describe('KEYS_OF_VIEW', () => {
  // the sets the page wrote by hand before the table declared them: the derived ones must equal them
  const before: Record<string, (keyof State)[]> = {
    trajectory: ['model', 'pu', 'm', 'g', 'gr', 'v0', 'mu', 'w', 'l', 'M', 'Dt', 'Dr', 'seed', 'iv', 'R0', 'th0', 'ph0', 'T'],
    theory: ['model', 'pu', 'm', 'g', 'gr', 'v0', 'mu', 'w', 'l', 'M', 'R0', 'th0', 'ph0', 'iv'],
    map: [
      'early',
      'refine',
      'model',
      'pu',
      'm',
      'g',
      'gr',
      'v0',
      'mu',
      'w',
      'l',
      'M',
      'Dt',
      'Dr',
      'seed',
      'iv',
      'th0',
      'map',
      'res',
      'mapT',
      'cut',
      'phmin',
      'phmax',
      'rmin',
      'rmax',
      'tomo',
      'pmap',
      'pK',
    ],
    portrait: ['portrait', 'pu', 'm', 'g', 'gr', 'v0', 'mu', 'w', 'l', 'M', 'R0', 'th0', 'ph0'],
    stability: ['stab', 'model', 'pu', 'g', 'gr', 'v0', 'mu', 'w', 'l', 'M', 'Dt', 'Dr', 'seed', 'iv', 'R0', 'th0', 'ph0', 'T', 'smin', 'smax', 'sn'],
    accuracy: ['acc', 'pu', 'm', 'g', 'gr', 'v0', 'mu', 'w', 'l', 'accx', 'accn'],
    // the ensemble moves with everything the trajectory does, and its own N and cloud
    ensemble: [
      'model',
      'pu',
      'm',
      'g',
      'gr',
      'v0',
      'mu',
      'w',
      'l',
      'M',
      'Dt',
      'Dr',
      'seed',
      'iv',
      'R0',
      'th0',
      'ph0',
      'T',
      'ens',
      'ensN',
      'ensdr',
      'ensdp',
      'enssw',
    ],
  };
  for (const v of VIEWS) {
    it(`derives the keys of the ${v} view`, () => expect(sorted(KEYS_OF_VIEW[v])).toEqual([...before[v]].sort()));
  }

  it('affects(view, changed) is true exactly when a changed key is one of the view', () => {
    expect(affects('map', new Set<keyof State>(['R0']))).toBe(false);
    expect(affects('map', new Set<keyof State>(['R0', 'th0']))).toBe(true);
    expect(affects('stability', ['m'])).toBe(false);
    expect(affects('trajectory', ['theme', 'pres', 'speed'])).toBe(false);
  });

  it('the basic interface shows the paper parameters and the initial condition', () => {
    // and the interface level itself, so that basic can be left from the page
    expect(sorted(BASIC_KEYS)).toEqual(['R0', 'T', 'g', 'gr', 'm', 'model', 'ph0', 'speed', 'th0', 'ui']);
  });
});
