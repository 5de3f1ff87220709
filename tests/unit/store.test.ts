// Every value the UI writes is admitted as a link would be: whatever a drag, a slider or a key
// sends, the state stays one that decodeUrl accepts, and a clamped or refused value is named.
import fc from 'fast-check';
import { afterEach, describe, expect, it, vi } from 'vitest';
import { DEFAULTS, FIELDS, type State } from '../../web/src/state/schema';
import { Store } from '../../web/src/state/store';
import { decodeUrl, encodeUrl } from '../../web/src/state/url';
import { encodeSequence } from '../../web/src/state/sequence';

function store() {
  const s = new Store({ ...DEFAULTS }, () => {});
  const said: [string, string][] = [];
  s.onAdjusted = (k, m) => said.push([String(k), m]);
  return { s, said };
}

describe('Store.set(patch)', () => {
  it('clamps a drag far past the range and names the field and the range', () => {
    const { s, said } = store();
    s.set({ R0: 2_860_000 });
    expect(s.get().R0).toBe(10000);
    expect(said).toEqual([['R0', 'R_int = 2860000 is past a number in [0, 10000]: set to 10000']]);
  });

  it('refuses what cannot be clamped (NaN, a mass of 0 or below, an unknown option) and keeps the value', () => {
    const { s, said } = store();
    s.set({ m: -1 });
    s.set({ m: Number.NaN });
    s.set({ m: 0 });
    s.set({ model: 'quantum' as State['model'] });
    expect(s.get().m).toBe(DEFAULTS.m);
    expect(s.get().model).toBe(DEFAULTS.model);
    expect(said.map(([k]) => k)).toEqual(['m', 'm', 'm', 'model']);
    expect(said[0][1]).toContain('(0, 1000]');
  });

  it('rounds an integer field and passes values in range untouched, without a message', () => {
    const { s, said } = store();
    s.set({ res: 100.4, m: 0.2 });
    expect(s.get().res).toBe(100);
    expect(s.get().m).toBe(0.2);
    expect(said).toEqual([]);
  });

  it('whatever is written, the state is one a link may hold (property)', () => {
    const numbers = FIELDS.filter((f) => f.kind === 'number');
    const anyNumber = fc.oneof(fc.double(), fc.constantFrom(Number.NaN, Number.POSITIVE_INFINITY, -0, 1e300, -1e300, 2.86e6));
    fc.assert(
      fc.property(fc.array(fc.tuple(fc.constantFrom(...numbers.map((f) => f.key)), anyNumber), { maxLength: 12 }), (writes) => {
        const { s } = store();
        for (const [k, v] of writes) s.set({ [k]: v } as Partial<State>);
        const link = encodeUrl(s.get());
        const back = decodeUrl(link);
        expect(back.messages.filter((m) => !m.message.includes('ignored with paper units'))).toEqual([]);
        // in paper units v0, l and ω are derived, not carried by the link
        const carried = (st: State) => (st.pu ? { ...st, v0: 0, l: 0, w: 0 } : st);
        expect(carried(back.state)).toEqual(carried(s.get()));
      }),
      { numRuns: 2000 },
    );
  });
});

describe('Store: who is told what, and when the link is written', () => {
  afterEach(() => vi.useRealTimers());

  it('tells its listeners the changed keys only, and nobody when nothing changed', () => {
    const s = new Store({ ...DEFAULTS }, () => {});
    const heard: string[][] = [];
    const stop = s.subscribe((_st, changed) => heard.push([...changed].map(String).sort()));
    s.set({ m: DEFAULTS.m, g: DEFAULTS.g });
    expect(heard).toEqual([]);
    s.set({ m: 0.2, g: DEFAULTS.g });
    expect(heard).toEqual([['m']]);
    // a refused value changes nothing, so tells nobody
    s.set({ m: Number.NaN });
    expect(heard).toEqual([['m']]);
    stop();
    s.set({ m: 0.3 });
    expect(heard).toEqual([['m']]);
  });

  it('works with no one listening for adjustments: a clamp is silent, not an error', () => {
    const s = new Store({ ...DEFAULTS }, () => {});
    expect(() => s.set({ R0: 1e9, scene: 99 })).not.toThrow();
    expect(s.get().R0).toBe(10000);
    expect(s.get().scene).toBe(7);
  });

  it('names the lecture field it adjusted, and a refused sequence tells nobody', () => {
    const s = new Store({ ...DEFAULTS }, () => {});
    const said: string[] = [];
    s.onAdjusted = (k) => said.push(String(k));
    const heard: string[][] = [];
    s.subscribe((_st, changed) => heard.push([...changed].map(String)));
    s.set({ seq: 'not a sequence' });
    expect(said).toEqual(['seq']);
    expect(heard).toEqual([]);
    s.set({ scene: 12 });
    expect(said).toEqual(['seq', 'scene']);
    expect(heard).toEqual([['scene']]);
    s.set({ seq: encodeSequence([{ title: 'one', text: '', equation: '', tryThis: '', tryQuery: '', query: '', show: [] }]) });
    expect(said).toEqual(['seq', 'scene', 'seq']);
    expect(s.get().scene).toBe(1);
  });

  it('writes the link once, 120 ms after the last change, and says when a write is pending', () => {
    vi.useFakeTimers();
    const written: string[] = [];
    const s = new Store({ ...DEFAULTS }, (q) => written.push(q));
    const pending: boolean[] = [];
    s.onUrlPending = (p) => pending.push(p);
    s.set({ m: 0.2 });
    s.set({ m: 0.25 });
    expect(pending).toEqual([true, true]);
    vi.advanceTimersByTime(119);
    expect(written).toEqual([]);
    vi.advanceTimersByTime(1);
    expect(written).toEqual(['?v=1&m=0.25']);
    expect(pending).toEqual([true, true, false]);
    // flushUrl writes at once and cancels the pending write
    s.set({ m: 0.3 });
    s.flushUrl();
    expect(written).toEqual(['?v=1&m=0.25', '?v=1&m=0.3']);
    vi.advanceTimersByTime(500);
    expect(written).toHaveLength(2);
    expect(pending.at(-1)).toBe(false);
  });
});
