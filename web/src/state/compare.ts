// The comparison: a second parameter set B, drawn over the first. In the link it is
// `cmp=m:0.05,gr:0.25`: the physics fields of B that differ from the defaults, in the link's own
// notation (the rest of B is the defaults), so B stays what it was when the first set moves.

import { COMPARISON_KEYS, DEFAULTS, FIELDS, type State } from './schema';
import { decodeUrl, formatValue, sameValue } from './url';

const PHYSICS = COMPARISON_KEYS;

/** B's text for the physics of `s`. */
export function encodeComparison(s: State): string {
  const parts: string[] = [];
  for (const f of FIELDS) {
    if (!PHYSICS.has(f.key)) continue;
    // in paper units v0, l and ω follow from γ
    if (s.pu && (f.key === 'v0' || f.key === 'l' || f.key === 'w')) continue;
    if (sameValue(s[f.key], DEFAULTS[f.key])) continue;
    parts.push(`${f.key}:${formatValue(f, s[f.key])}`);
  }
  return parts.join(',');
}

/**
 * B as a whole state: `base` (the page's views, T) with the defaults' physics and B's fields; or
 * null for an empty text. A field that is not a parameter, or a value out of its range, is named
 * in `messages` and left at its default.
 */
export function decodeComparison(text: string, base: State): { state: State | null; messages: string[] } {
  if (text.trim() === '') return { state: null, messages: [] };
  const messages: string[] = [];
  const pairs: string[] = [];
  for (const part of text.split(',')) {
    const [key, ...rest] = part.split(':');
    const value = rest.join(':');
    if (!PHYSICS.has(key as keyof State) || rest.length === 0) {
      messages.push(`cmp: "${part.slice(0, 40)}" is not a parameter of the comparison (key:value, e.g. m:0.05)`);
      continue;
    }
    pairs.push(`${key}=${encodeURIComponent(value)}`);
  }
  const decoded = decodeUrl(`?v=1&${pairs.join('&')}`);
  for (const m of decoded.messages) messages.push(`cmp: ${m.message}`);
  const physics: Partial<State> = {};
  for (const k of PHYSICS) (physics as Record<string, unknown>)[k] = decoded.state[k];
  return { state: { ...base, ...physics }, messages };
}

/** What B is, in words: its fields that differ from the first set's. */
export function describeComparison(b: State, a: State): string {
  const differ = FIELDS.filter((f) => PHYSICS.has(f.key) && !sameValue(a[f.key], b[f.key]) && !(b.pu && (f.key === 'v0' || f.key === 'l' || f.key === 'w')));
  if (differ.length === 0) return 'B: the same parameters';
  return `B: ${differ.map((f) => `${'symbol' in f ? f.symbol : f.key} = ${formatValue(f, b[f.key])}`).join(', ')}`;
}
