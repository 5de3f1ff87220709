// Every spelling the link codec accepts and every one it refuses, with the field named in the
// message (issue #19: the survivors of a Stryker run over web/src/state/url.ts, each killed by a
// test of the behaviour it changed).
import { describe, expect, it } from 'vitest';
import { DEFAULTS, FIELD_BY_KEY } from '../../web/src/state/schema';
import { decodeUrl, encodeUrl, formatNumber, parseNumber, sceneBase, shown } from '../../web/src/state/url';
import { SCENES } from '../../web/src/state/scenes';

describe('parseNumber: the accepted spellings', () => {
  it.each([
    ['0.5', 0.5],
    ['.5', 0.5],
    ['.25', 0.25],
    ['5.', 5],
    ['+2', 2],
    ['1e5', 1e5],
    ['1E5', 1e5],
    ['1e+5', 1e5],
    ['2.5e-3', 0.0025],
    ['  0.5  ', 0.5],
    ['pi', Math.PI],
    ['PI', Math.PI],
    ['π', Math.PI],
    ['12pi', 12 * Math.PI],
    ['1.25pi', 1.25 * Math.PI],
    ['12.5pi', 12.5 * Math.PI],
    ['.25pi', 0.25 * Math.PI],
    ['2*pi', 2 * Math.PI],
    ['pi/12', Math.PI / 12],
    ['pi/2.5', Math.PI / 2.5],
    ['pi/12.5', Math.PI / 12.5],
    ['+pi/4', Math.PI / 4],
    ['-pi/4', -Math.PI / 4],
    [' 3pi/4 ', (3 * Math.PI) / 4],
  ])('%j is %d', (text, value) => {
    expect(parseNumber(text)).toBe(value);
  });

  it('writes every zero as +0: a link means the same number whichever zero it spells', () => {
    for (const z of ['0', '-0', '-0.0', '-0e3', '-0pi', '0pi/4']) expect(Object.is(parseNumber(z), 0), z).toBe(true);
  });
});

describe('parseNumber: the refused spellings', () => {
  it.each(['.', '.e5', '1e', '1e+', 'e5', '--1', '1.2.3', 'xpi', 'pi/4x', 'pipi', 'pi/', 'pi/-4', 'pi/0', '2 pi', 'p i', '1/2', '0x1p3'])(
    '%j is NaN',
    (text) => {
      expect(parseNumber(text)).toBeNaN();
    },
  );
});

describe('formatNumber: kπ/n for the angles, the shortest decimal otherwise', () => {
  it.each([
    [Math.PI, 'pi'],
    [-Math.PI, '-pi'],
    [Math.PI / 3, 'pi/3'],
    [(5 * Math.PI) / 12, '5pi/12'],
    [(48 * Math.PI) / 7, '48pi/7'],
    [2 * Math.PI, '2pi'],
    [-(7 * Math.PI) / 6, '-7pi/6'],
  ])('%d is %j', (v, text) => {
    expect(formatNumber(v, true)).toBe(text);
    // and reads back as the same number
    expect(parseNumber(text)).toBe(v);
  });

  it('keeps zero, a numerator past 48, a denominator past 12 and a number that is not kπ/n decimal', () => {
    expect(formatNumber(0, true)).toBe('0');
    expect(formatNumber((50 * Math.PI) / 7, true)).toBe(String((50 * Math.PI) / 7));
    expect(formatNumber(Math.PI / 13, true)).toBe(String(Math.PI / 13));
    expect(formatNumber(1e-300, true)).toBe('1e-300');
    expect(formatNumber(0.7853, true)).toBe('0.7853');
  });

  it('writes a quantity that is not an angle as a decimal, even when it is a multiple of π', () => {
    expect(formatNumber(Math.PI)).toBe(String(Math.PI));
    expect(formatNumber(Math.PI / 4, false)).toBe(String(Math.PI / 4));
  });
});

describe('shown: a value in a message', () => {
  it('is quoted, and cut with … only past 40 characters', () => {
    expect(shown('a'.repeat(40))).toBe(JSON.stringify('a'.repeat(40)));
    expect(shown('a'.repeat(41))).toBe(JSON.stringify(`${'a'.repeat(40)}…`));
    expect(shown('"<')).toBe('"\\"<"');
  });
});

describe('decodeUrl: switches, text and lists', () => {
  it('reads a switch as 1/true or 0/false and refuses anything else, naming the key', () => {
    for (const on of ['1', 'true']) expect(decodeUrl(`?circ=${on}`)).toMatchObject({ state: { circ: true }, messages: [] });
    for (const off of ['0', 'false']) expect(decodeUrl(`?circ=${off}`)).toMatchObject({ state: { circ: false }, messages: [] });
    for (const bad of ['yes', 'TRUE', '2', '']) {
      const { state, messages } = decodeUrl(`?circ=${bad}`);
      expect(state.circ).toBe(DEFAULTS.circ);
      expect(messages).toHaveLength(1);
      expect(messages[0].key).toBe('circ');
      expect(messages[0].message).toBe(`circ = ${JSON.stringify(bad)} is not allowed (1 or 0): the default ${DEFAULTS.circ ? '1' : '0'} is used`);
    }
  });

  it('takes text up to its field’s length and refuses one character more', () => {
    const max = (FIELD_BY_KEY.get('cmp') as { maxLength: number }).maxLength;
    // m:000…0.05, exactly max characters: leading zeros are still the number 0.05
    const padded = `m:${'0'.repeat(max - 6)}0.05`;
    expect(padded.length).toBe(max);
    const ok = decodeUrl(`?cmp=${encodeURIComponent(padded)}`);
    expect(ok.messages).toEqual([]);
    expect(ok.state.cmp).toBe(padded);
    const { state, messages } = decodeUrl(`?cmp=${encodeURIComponent(`${padded}5`)}`);
    expect(state.cmp).toBe(DEFAULTS.cmp);
    expect(messages[0].key).toBe('cmp');
    expect(messages[0].message).toContain(`(text of at most ${max} characters)`);
  });

  it('reads an empty or blank list as no entries, and a list of exactly its most entries', () => {
    expect(decodeUrl('?tomo=')).toMatchObject({ state: { tomo: [] }, messages: [] });
    expect(decodeUrl('?tomo=%20%20')).toMatchObject({ state: { tomo: [] }, messages: [] });
    const max = (FIELD_BY_KEY.get('tomo') as { maxItems: number }).maxItems;
    const list = Array.from({ length: max }, (_, i) => 0.05 + 0.01 * i);
    const exact = decodeUrl(`?tomo=${list.join(',')}`);
    expect(exact.messages).toEqual([]);
    expect(exact.state.tomo).toEqual(list);
    const over = decodeUrl(`?tomo=${[...list, 0.5].join(',')}`);
    expect(over.state.tomo).toEqual([]);
    expect(over.messages[0].key).toBe('tomo');
    expect(over.messages[0].message).toContain(`up to ${max} comma-separated numbers`);
  });

  it('names a link version it does not know, and reads the link as v=1', () => {
    const { state, messages } = decodeUrl('?v=2&m=0.2');
    expect(state.m).toBe(0.2);
    expect(messages).toEqual([{ key: 'v', value: '2', message: 'v = "2" is not a known link version: read as v=1' }]);
    expect(decodeUrl('?v=1&m=0.2').messages).toEqual([]);
  });
});

describe('decodeUrl: the lecture sequence', () => {
  it('names a sequence it cannot read and uses the built-in one', () => {
    const { state, messages } = decodeUrl('?seq=zzz-not-a-sequence&scene=2');
    expect(state.seq).toBe('');
    expect(state.scene).toBe(2);
    expect(messages[0].key).toBe('seq');
    expect(messages[0].message).toMatch(/^seq = "zzz-not-a-sequence" is not a lecture sequence \(.+\): the built-in sequence is used$/);
  });

  it('opens the last scene for one past the end, and says so with the key', () => {
    const { state, messages } = decodeUrl(`?scene=${SCENES.length + 1}`);
    expect(state.scene).toBe(SCENES.length);
    expect(messages).toEqual([
      {
        key: 'scene',
        value: String(SCENES.length + 1),
        message: `scene = ${SCENES.length + 1} is past the sequence's ${SCENES.length} scenes (an integer in [1, ${SCENES.length}]): scene ${SCENES.length} is opened`,
      },
    ]);
  });

  it('reads a scene from its own query with the display and lecture fields at their defaults', () => {
    // a scene's state: its physics, never presentation mode or another scene from its query
    for (let n = 1; n <= SCENES.length; n++) {
      const s = sceneBase('', n);
      expect(s.pres).toBe(DEFAULTS.pres);
      expect(s.theme).toBe(DEFAULTS.theme);
      expect(s.scene).toBe(DEFAULTS.scene);
      expect(s.seq).toBe(DEFAULTS.seq);
    }
    // a sequence whose scene sets pres=1 and theme=projector in its query
    const seq = JSON.stringify([{ title: 'T', text: 'x', query: 'm=0.3&pres=1&theme=projector&scene=1', show: ['frames'] }]);
    const own = decodeUrl(`?seq=${encodeURIComponent(seq)}&scene=1`);
    expect(own.state.m).toBe(0.3);
    expect(own.state.pres).toBe(DEFAULTS.pres);
    expect(own.state.theme).toBe(DEFAULTS.theme);
    // the scene's own state: display and lecture fields at their defaults, whatever its query says
    expect(sceneBase(seq, 1)).toMatchObject({ m: 0.3, pres: DEFAULTS.pres, theme: DEFAULTS.theme, scene: DEFAULTS.scene, seq: DEFAULTS.seq });
  });

  it("names the scene's value, not the default, as the one kept", () => {
    // a scene whose γ_R differs from the default
    const n = SCENES.findIndex((_, i) => sceneBase('', i + 1).gr !== DEFAULTS.gr) + 1;
    expect(n).toBeGreaterThan(0);
    const sceneGr = sceneBase('', n).gr;
    const { state, messages } = decodeUrl(`?scene=${n}&gr=-1`);
    expect(state.gr).toBe(sceneGr);
    expect(messages[0].message).toMatch(new RegExp(`^gr = "-1" is not allowed \\(.+\\): the scene's ${formatNumber(sceneGr).replace('.', '\\.')} is used$`));
    // a scene whose value equals the default names it the default
    const same = SCENES.findIndex((_, i) => sceneBase('', i + 1).g === DEFAULTS.g) + 1;
    expect(decodeUrl(`?scene=${same}&g=-1`).messages[0].message).toContain('the default');
  });
});

describe('encodeUrl: explicit units', () => {
  it('writes v0, l, ω and pu=0 always when paper units are off, and none of them when on', () => {
    const off = encodeUrl({ ...DEFAULTS, pu: false });
    for (const key of ['v0', 'l', 'w', 'pu']) expect(new URLSearchParams(off).has(key), key).toBe(true);
    expect(new URLSearchParams(off).get('pu')).toBe('0');
    // and nothing else that is at its default
    expect([...new URLSearchParams(off).keys()].sort()).toEqual(['l', 'pu', 'v', 'v0', 'w']);
    const on = encodeUrl({ ...DEFAULTS, pu: true, v0: 3 });
    for (const key of ['v0', 'l', 'w', 'pu']) expect(new URLSearchParams(on).has(key), key).toBe(false);
  });
});

describe('decodeUrl: the comparison B', () => {
  it('takes key:value pairs of B’s parameters, each in its range, and an empty one', () => {
    expect(decodeUrl('?cmp=m:0.05,gr:0.2')).toMatchObject({ state: { cmp: 'm:0.05,gr:0.2' }, messages: [] });
    expect(decodeUrl('?cmp=')).toMatchObject({ state: { cmp: '' }, messages: [] });
  });

  it.each(['m:-1', 'm:0.05,foo:1', 'm:0.05,gr:-1', 'm5', ':0.05', 'm:', 'pres:1', 'm:0.05,'])('refuses %j, naming cmp and what it takes', (raw) => {
    const { state, messages } = decodeUrl(`?cmp=${encodeURIComponent(raw)}`);
    expect(state.cmp).toBe(DEFAULTS.cmp);
    expect(messages).toHaveLength(1);
    expect(messages[0].key).toBe('cmp');
    expect(messages[0].message).toBe(
      `cmp = ${JSON.stringify(raw)} is not allowed (comma-separated key:value pairs of the parameters (m:0.05,gr:0.2), each in its range): the default, an empty value, is used`,
    );
  });
});

describe('a link within a scene', () => {
  const n = SCENES.findIndex((s) => s.query.includes('tomo=')) + 1;

  it('writes only the scene and what differs from the scene: its list kept as it is, a changed one written', () => {
    expect(n).toBeGreaterThan(0);
    const { state } = decodeUrl(`?scene=${n}`);
    expect(state.tomo.length).toBeGreaterThan(0);
    expect(encodeUrl(state)).toBe(`?v=1&scene=${n}`);
    // an equal list that is another array is the same value
    expect(encodeUrl({ ...state, tomo: [...state.tomo] })).toBe(`?v=1&scene=${n}`);
    const changed = [...state.tomo.slice(0, -1), 0.5];
    expect(encodeUrl({ ...state, tomo: changed })).toBe(`?v=1&scene=${n}&tomo=${changed.join(',')}`);
  });

  it("names the scene's list as the one kept when a link's list is refused", () => {
    const base = sceneBase('', n);
    const { state, messages } = decodeUrl(`?scene=${n}&tomo=abc`);
    expect(state.tomo).toEqual(base.tomo);
    expect(messages[0].message).toMatch(new RegExp(`the scene's ${base.tomo.join(',').replace(/\./g, '\\.')} is used$`));
  });
});

describe('decodeUrl: explicit units', () => {
  it.each(['v0=1.5', 'l=2', 'w=0.5'])('%s alone turns paper units off', (q) => {
    expect(decodeUrl(`?${q}`)).toMatchObject({ state: { pu: false }, messages: [] });
  });
});
