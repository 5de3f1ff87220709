// The core owns the ranges (wasm-core/src/schema.rs): the page's field table takes them from the
// generated module, which must be what `rototaxis schema` prints today, and a field the page
// narrows must stay inside the core's range.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { coreSchemaModule } from '../../scripts/gen-core-schema.mjs';
import { CORE_SCHEMA } from '../../web/src/shared/core-schema.generated';
import { FIELD_BY_KEY, FIELDS, inRange, type NumberField } from '../../web/src/state/schema';

type CoreRange = { min: number; max: number; open_min: boolean };
const lookup = (ref: string): CoreRange => {
  const [group, name] = ref.split('.');
  return (CORE_SCHEMA as unknown as Record<string, Record<string, CoreRange>>)[group][name];
};

describe('web/src/shared/core-schema.generated.ts', () => {
  it('is what `rototaxis schema` prints (run `npm run gen` after changing wasm-core/src/schema.rs)', () => {
    expect(readFileSync('web/src/shared/core-schema.generated.ts', 'utf8')).toBe(coreSchemaModule());
  });
});

describe('FIELDS against the core', () => {
  const withCore = FIELDS.filter((f): f is NumberField => (f.kind === 'number' || f.kind === 'list') && 'core' in f && f.core !== undefined);

  it('maps every physics number and the initial condition to a core field', () => {
    const keys = withCore.map((f) => f.key);
    for (const k of ['m', 'g', 'gr', 'v0', 'mu', 'w', 'l', 'M', 'Dt', 'Dr', 'R0', 'th0', 'ph0', 'T', 'mapT', 'cut', 'phmin', 'phmax', 'rmin', 'rmax'])
      expect(keys).toContain(k);
  });

  for (const f of withCore) {
    it(`${f.key}: its range lies inside the core's ${f.core}`, () => {
      const c = lookup(f.core!);
      expect(c, f.core).toBeDefined();
      expect(f.min).toBeGreaterThanOrEqual(c.min);
      expect(f.max).toBeLessThanOrEqual(c.max);
      // an open bound where the core's is closed is narrower, never the other way round
      if (f.min === c.min && c.open_min) expect(f.openMin).toBe(true);
      // and the values at the page's bounds are the ones the core accepts
      const inCore = (v: number) => Number.isFinite(v) && v <= c.max && (c.open_min ? v > c.min : v >= c.min);
      for (const v of [f.min, f.max, f.min - 1e-9, f.max + 1e-9]) if (inRange(f, v)) expect(inCore(v), `${f.key} = ${v}`).toBe(true);
    });
  }

  it('offers the models and initial velocities the core knows, no more', () => {
    const opts = (k: string) => (FIELD_BY_KEY.get(k) as { options: readonly string[] }).options;
    expect([...opts('model')]).toEqual([...CORE_SCHEMA.enums.model]);
    expect([...opts('iv')]).toEqual([...CORE_SCHEMA.enums.init_velocity]);
  });
});
