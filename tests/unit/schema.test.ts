// The field table: every URL field declares its kind, range, default, unit, category and the
// views it affects, and the page's key sets are derived from it.
import { describe, expect, it } from 'vitest';
import { sweepMasses } from '../../web/src/app/analysis';
import { mapInputs } from '../../web/src/app/phase';
import { ensembleSettings, trajectorySettings } from '../../web/src/engine/client';
import {
  BASIC_KEYS,
  DEFAULTS,
  FIELDS,
  KEYS_OF_VIEW,
  VIEWS,
  affects,
  coreInitial,
  coreParams,
  inRange,
  keysOf,
  type Field,
  type State,
  type View,
} from '../../web/src/state/schema';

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
  // what each view computes from the state: the requests it sends the core (and its own switches)
  const without = <T extends object>(o: T, ...keys: (keyof T)[]) => ({ ...o, ...Object.fromEntries(keys.map((k) => [k, undefined])) });
  // the analysis of the noise-free equations: the core reads no noise, nor a seed
  const noiseFree = (s: State) => without(coreParams(s), 'noise_t', 'noise_r', 'seed');
  const INPUTS: Record<View, (s: State) => unknown> = {
    trajectory: (s) => [coreParams(s), coreInitial(s), trajectorySettings(s)],
    theory: (s) => [noiseFree(s), coreInitial(s), s.model],
    map: (s) => [mapInputs(s), s.map, s.tomo, s.pmap, s.pK],
    // the overdamped plane: no initial velocity
    portrait: (s) => [noiseFree(s), without(coreInitial(s), 'init_velocity'), s.portrait],
    // the Fig. 6 sweep sets m itself
    stability: (s) => [without(coreParams(s), 'm'), coreInitial(s), sweepMasses(s), s.model, s.T, s.stab],
    accuracy: (s) => [noiseFree(s), s.acc, s.accx, s.accn],
    ensemble: (s) => [coreParams(s), coreInitial(s), ensembleSettings(s), s.ens, s.enssw],
  };

  /** Another allowed value of field f than v. */
  function another(f: Field, v: unknown): unknown {
    switch (f.kind) {
      case 'number': {
        for (const u of [0.37, 0.61, 0.83]) {
          const x = f.slider.min + u * (f.slider.max - f.slider.min);
          const w = f.integer ? Math.round(x) : Number(x.toPrecision(4));
          if (w !== v && inRange(f, w)) return w;
        }
        throw new Error(`${f.key}: no other value`);
      }
      case 'enum':
        return f.options.find((o) => o !== v);
      case 'bool':
        return !v;
      case 'list':
        return [0.1, 0.2];
      case 'text':
        return v;
    }
  }

  const bases: [string, State][] = [
    ['the defaults', { ...DEFAULTS }],
    ['explicit units', { ...DEFAULTS, pu: false }],
    ['the overdamped model', { ...DEFAULTS, model: 'overdamped' }],
    ['noise', { ...DEFAULTS, Dt: 0.1, Dr: 0.1 }],
  ];
  for (const v of VIEWS) {
    it(`holds every key whose change changes what the ${v} view computes`, () => {
      const missing: string[] = [];
      for (const [name, base] of bases) {
        const before = JSON.stringify(INPUTS[v](base));
        for (const f of FIELDS) {
          const changed = { ...base, [f.key]: another(f, base[f.key]) } as State;
          if (JSON.stringify(INPUTS[v](changed)) !== before && !KEYS_OF_VIEW[v].has(f.key)) missing.push(`${f.key} (from ${name})`);
        }
      }
      expect(missing).toEqual([]);
    });
  }

  it('a view moves with no field that only shows the page', () => {
    for (const v of VIEWS)
      for (const k of [...keysOf('display'), 'speed', 'play', 'circ'] as (keyof State)[]) expect(KEYS_OF_VIEW[v].has(k), `${v} ${k}`).toBe(false);
  });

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
