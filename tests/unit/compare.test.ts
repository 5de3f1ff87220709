// The comparison B (`cmp=`, issue #16): its text round-trips, names a bad field and its range,
// leaves the rest at the defaults, and describes what differs from the first set.
import { describe, expect, it } from 'vitest';
import { decodeComparison, describeComparison, encodeComparison } from '../../web/src/state/compare';
import { DEFAULTS } from '../../web/src/state/schema';
import { decodeUrl, encodeUrl } from '../../web/src/state/url';

describe('cmp=', () => {
  it('holds the physics that differ from the defaults and reads back to the same parameters', () => {
    const a = { ...DEFAULTS, m: 0.05, gr: 0.2, R0: 3, ph0: Math.PI / 2, Dr: 1e-4, model: 'overdamped' as const };
    const text = encodeComparison(a);
    expect(text).toBe('model:overdamped,m:0.05,gr:0.2,R0:3,ph0:pi/2,Dr:0.0001');
    const { state, messages } = decodeComparison(text, { ...DEFAULTS, T: 50, m: 0.3, map: false });
    expect(messages).toEqual([]);
    expect(state).toMatchObject({ model: 'overdamped', m: 0.05, gr: 0.2, R0: 3, ph0: Math.PI / 2, Dr: 1e-4, g: DEFAULTS.g });
    // the views and the clock are the first set's
    expect(state).toMatchObject({ T: 50, map: false });
    expect(encodeComparison(DEFAULTS)).toBe('');
    expect(decodeComparison('', DEFAULTS).state).toBeNull();
  });

  it('names a bad value with its range, and a key that is not a parameter, keeping the defaults', () => {
    const { state, messages } = decodeComparison('m:-1,foo:2,gr:0.3,T:9', DEFAULTS);
    expect(state?.m).toBe(DEFAULTS.m);
    expect(state?.gr).toBe(0.3);
    expect(messages).toHaveLength(3);
    expect(messages[0]).toContain('"foo:2" is not a parameter of the comparison');
    expect(messages[1]).toContain('"T:9" is not a parameter');
    expect(messages[2]).toMatch(/^cmp: m = "-1" is not allowed \(a number in \(0, 1000\]\)/);
  });

  it('travels in the link and says what B changes', () => {
    const s = { ...DEFAULTS, m: 0.15, cmp: 'm:0.05,gr:0.2' };
    const back = decodeUrl(encodeUrl(s));
    expect(back.messages).toEqual([]);
    expect(back.state.cmp).toBe('m:0.05,gr:0.2');
    expect(encodeUrl(s)).toContain('cmp=m:0.05,gr:0.2');
    const b = decodeComparison(back.state.cmp, back.state).state!;
    expect(describeComparison(b, back.state)).toBe('B: m = 0.05, γ_R = 0.2');
    expect(describeComparison(back.state, back.state)).toBe('B: the same parameters');
  });
});
