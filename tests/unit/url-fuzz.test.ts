// Property test: random and adversarial query strings always decode to a valid state or to named
// field messages; nothing throws, and encoding the decoded state and decoding again is stable.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { DEFAULTS, FIELDS, inRange, type State } from '../../web/src/state/schema';
import { decodeComparison } from '../../web/src/state/compare';
import { decodeUrl, encodeUrl } from '../../web/src/state/url';
import { decodeSequence } from '../../web/src/state/sequence';

const RUNS = Number(process.env.FUZZ_RUNS ?? 10_000);

const keys = [...FIELDS.map((f) => f.key as string), 'v', 'foo', 'M ', 'm%00', '__proto__', 'constructor', 'toString'];
const nasty = fc.constantFrom(
  'NaN',
  'Infinity',
  '-Infinity',
  '1e999',
  '-1e999',
  '1e-320',
  '0x10',
  '',
  ' ',
  '0',
  '-0',
  '1,5',
  'pi',
  '-pi/0',
  '3pi/4',
  '2π',
  '<script>alert(1)</script>',
  '"><img src=x onerror=alert(1)>',
  'javascript:alert(1)',
  '%00',
  '\u202e',
  '😀',
  'true',
  'false',
  '1',
  'rest',
  'overdamped',
  '0.08,0.1,0.15',
  '1,'.repeat(20),
  'a'.repeat(5000),
);
const value = fc.oneof(nasty, fc.string({ maxLength: 40 }), fc.double().map(String), fc.integer().map(String), fc.string({ unit: 'grapheme', maxLength: 12 }));
const pair = fc.tuple(fc.oneof(fc.constantFrom(...keys), fc.string({ maxLength: 10 })), value);
const query = fc.oneof(
  fc.array(pair, { maxLength: 12 }).map((ps) => `?${ps.map(([k, v]) => `${encodeURIComponent(k)}=${encodeURIComponent(v)}`).join('&')}`),
  fc.string({ maxLength: 200 }),
  fc.array(pair, { maxLength: 6 }).map((ps) => `?${ps.map(([k, v]) => `${k}=${v}`).join('&')}`),
);

function valid(s: State): boolean {
  const scenes = decodeSequence(s.seq);
  if (scenes.ok && s.scene > scenes.scenes.length) return false;
  return FIELDS.every((f) => {
    const v = s[f.key];
    if (f.kind === 'number') return inRange(f, v as number);
    if (f.kind === 'enum') return f.options.includes(v as string);
    if (f.kind === 'bool') return typeof v === 'boolean';
    if (f.kind === 'text' && f.key === 'cmp') return typeof v === 'string' && v.length <= f.maxLength && decodeComparison(v, DEFAULTS).messages.length === 0;
    if (f.kind === 'text') return typeof v === 'string' && v.length <= f.maxLength && decodeSequence(v).ok;
    return Array.isArray(v) && v.length <= f.maxItems && v.every((x) => inRange(f, x));
  });
}

describe('decodeUrl on random and adversarial links', () => {
  it(
    `never throws, gives a valid state or named messages, and round-trips (${RUNS} cases)`,
    () => {
      fc.assert(
        fc.property(query, (q) => {
          const { state, messages } = decodeUrl(q);
          expect(valid(state)).toBe(true);
          for (const m of messages) {
            expect(typeof m.message).toBe('string');
            expect(m.message.length).toBeLessThan(400);
          }
          // no own property outside the schema (no prototype pollution)
          expect(Object.keys(state).sort()).toEqual(FIELDS.map((f) => f.key).sort());
          const again = decodeUrl(encodeUrl(state));
          expect(again.messages).toEqual([]);
          const pu = state.pu ? { v0: again.state.v0, l: again.state.l, w: again.state.w } : {};
          expect(again.state).toEqual({ ...state, ...pu });
        }),
        { numRuns: RUNS },
      );
    },
    30_000 + RUNS,
  );
});
