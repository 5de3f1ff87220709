import { describe, expect, it } from 'vitest';
import { PRESETS } from '../../web/src/state/presets';
import { DEFAULTS, FIELDS, FIG4_MASSES, type State } from '../../web/src/state/schema';
import { decodeUrl, encodeUrl, formatNumber, parseNumber, sceneBase } from '../../web/src/state/url';
import { SCENES } from '../../web/src/state/scenes';

describe('parseNumber(text)', () => {
  it('reads decimals, exponents and multiples of π', () => {
    expect(parseNumber('0.15')).toBe(0.15);
    expect(parseNumber('-2e-3')).toBe(-0.002);
    expect(parseNumber('pi/4')).toBe(Math.PI / 4);
    expect(parseNumber('-3pi/4')).toBe(-(3 * Math.PI) / 4);
    expect(parseNumber('2π')).toBe(2 * Math.PI);
  });
  it('rejects everything else', () => {
    for (const s of ['abc', '', '1,5', '0x10', 'Infinity', 'NaN', '1e', 'pi/0', '<script>']) expect(parseNumber(s)).toBeNaN();
  });
});

describe('formatNumber(v, angle)', () => {
  it('writes exact multiples of π as such and everything else as the shortest decimal', () => {
    expect(formatNumber(Math.PI / 4, true)).toBe('pi/4');
    expect(formatNumber(-(3 * Math.PI) / 4, true)).toBe('-3pi/4');
    expect(formatNumber(0.7853, true)).toBe('0.7853');
    expect(formatNumber(0.15)).toBe('0.15');
  });
});

describe('decodeUrl(search)', () => {
  it('reads the Fig. 5 link', () => {
    const { state, messages } = decodeUrl('?v=1&m=0.05&g=0.5&gr=0.25&R0=2.5&th0=0&ph0=pi/4&T=200');
    expect(messages).toEqual([]);
    expect(state).toMatchObject({ m: 0.05, g: 0.5, gr: 0.25, R0: 2.5, th0: 0, ph0: Math.PI / 4, T: 200, pu: true });
  });

  it('rejects a negative mass with the field name, the value and the range, keeping the default', () => {
    const { state, messages } = decodeUrl('?v=1&m=-1');
    expect(state.m).toBe(DEFAULTS.m);
    expect(messages).toHaveLength(1);
    expect(messages[0].key).toBe('m');
    expect(messages[0].message).toBe('m = "-1" is not allowed (a number in (0, 1000]): the default 0.15 is used');
  });

  it('names an empty default instead of leaving a gap: tomography without masses', () => {
    const { state, messages } = decodeUrl('?v=1&tomo=0.1,abc');
    expect(state.tomo).toEqual([]);
    expect(messages[0].message).toMatch(/^tomo = "0\.1,abc" is not allowed \(.+\): the default, an empty list, is used$/);
  });

  it('names a non-number, an overflow and an unknown key', () => {
    const { state, messages } = decodeUrl('?g=abc&m=1e999&foo=3');
    expect(state.g).toBe(DEFAULTS.g);
    expect(state.m).toBe(DEFAULTS.m);
    const text = messages.map((m) => m.message).join('\n');
    expect(text).toContain('g = "abc" is not allowed (a number in (0, 1000])');
    expect(text).toContain('m = "1e999" is not allowed');
    expect(text).toContain('unknown key "foo" ignored');
  });

  it('keeps the first of duplicated keys', () => {
    const { state, messages } = decodeUrl('?m=0.2&m=0.3');
    expect(state.m).toBe(0.2);
    expect(messages[0].message).toContain('m given twice');
  });

  it('turns paper units off when a link sets v0, l or ω itself', () => {
    expect(decodeUrl('?v0=1.5').state).toMatchObject({ pu: false, v0: 1.5 });
    const { state, messages } = decodeUrl('?pu=1&v0=1.5');
    expect(state.pu).toBe(true);
    expect(messages[0].message).toContain('v0 is ignored with paper units on');
  });

  it('reads the tomography list and rejects a bad entry', () => {
    expect(decodeUrl('?tomo=0.08,0.1,0.15').state.tomo).toEqual([0.08, 0.1, 0.15]);
    const { state, messages } = decodeUrl('?tomo=0.08,-1');
    expect(state.tomo).toEqual([]);
    expect(messages[0].message).toContain('tomo = "0.08,-1" is not allowed (up to 12 comma-separated numbers, each a number in (0, 1000])');
  });

  it('checks enums and switches', () => {
    const { state, messages } = decodeUrl('?model=quantum&iv=fluid&circ=maybe');
    expect(state.model).toBe('inertial');
    expect(state.iv).toBe('fluid');
    expect(messages.map((m) => m.key)).toEqual(['model', 'circ']);
    expect(messages[0].message).toContain('one of inertial, overdamped');
  });

  it('shows hostile values as quoted, shortened text', () => {
    const { messages } = decodeUrl(`?m=${encodeURIComponent('<img src=x onerror=alert(1)>'.repeat(5))}`);
    expect(messages[0].message).toMatch(/^m = "<img src=x onerror=alert\(1\)><img src=x.*…" is not allowed/);
  });
});

describe('encodeUrl(state)', () => {
  it('writes only what differs from the defaults, with v=1', () => {
    expect(encodeUrl({ ...DEFAULTS })).toBe('?v=1');
    expect(encodeUrl({ ...DEFAULTS, m: 0.05, ph0: -Math.PI / 2 })).toBe('?v=1&m=0.05&ph0=-pi/2');
  });

  it('round-trips every preset and random states', () => {
    for (const p of PRESETS) {
      const a = decodeUrl(p.query);
      expect(a.messages).toEqual([]);
      expect(decodeUrl(encodeUrl(a.state)).state).toEqual(a.state);
    }
    let seed = 7;
    const rand = () => {
      seed = (seed * 16807) % 2147483647;
      return seed / 2147483647;
    };
    for (let k = 0; k < 500; k++) {
      const s: State = { ...DEFAULTS };
      for (const f of FIELDS) {
        const r = rand();
        if (f.kind === 'number') {
          const span = f.slider.max - f.slider.min;
          let v = Number((f.slider.min + r * span).toPrecision(4));
          if (f.integer) v = Math.round(v);
          if (f.openMin && v <= f.min) v = f.slider.max;
          // a scene of the built-in sequence (0: none): the link is then written against its state
          if (f.key === 'scene') v = Math.floor(r * (SCENES.length + 1));
          (s as unknown as Record<string, unknown>)[f.key] = v;
        } else if (f.kind === 'enum') (s as unknown as Record<string, unknown>)[f.key] = f.options[Math.floor(r * f.options.length)];
        else if (f.kind === 'list') (s as unknown as Record<string, unknown>)[f.key] = FIG4_MASSES.slice(0, Math.floor(r * 7));
        else if (f.kind === 'text') (s as unknown as Record<string, unknown>)[f.key] = '';
        else (s as unknown as Record<string, unknown>)[f.key] = r < 0.5;
      }
      const back = decodeUrl(encodeUrl(s));
      expect(back.messages).toEqual([]);
      const base = s.scene > 0 ? sceneBase('', s.scene) : DEFAULTS;
      const expected = s.pu ? { ...s, v0: base.v0, l: base.l, w: base.w } : s;
      expect(back.state).toEqual(expected);
    }
  });
});

describe('the published keys', () => {
  // A key, once published in a link, keeps its meaning for good: this list only ever grows. A
  // failure here means a key was renamed, removed or changed kind — old links would break.
  const PUBLISHED: [key: string, kind: string][] = [
    ['model', 'enum'],
    ['pu', 'bool'],
    ['m', 'number'],
    ['g', 'number'],
    ['gr', 'number'],
    ['v0', 'number'],
    ['mu', 'number'],
    ['w', 'number'],
    ['l', 'number'],
    ['M', 'number'],
    ['Dt', 'number'],
    ['Dr', 'number'],
    ['seed', 'number'],
    ['iv', 'enum'],
    ['R0', 'number'],
    ['th0', 'number'],
    ['ph0', 'number'],
    ['T', 'number'],
    ['speed', 'number'],
    ['circ', 'bool'],
    ['play', 'bool'],
    ['map', 'bool'],
    ['res', 'number'],
    ['mapT', 'number'],
    ['cut', 'number'],
    ['phmin', 'number'],
    ['phmax', 'number'],
    ['rmin', 'number'],
    ['rmax', 'number'],
    ['portrait', 'bool'],
    ['stab', 'bool'],
    ['smin', 'number'],
    ['smax', 'number'],
    ['sn', 'number'],
    ['acc', 'bool'],
    ['accx', 'number'],
    ['accn', 'number'],
    ['ens', 'bool'],
    ['ensN', 'number'],
    ['ensdr', 'number'],
    ['ensdp', 'number'],
    ['enscl', 'enum'],
    ['enssw', 'bool'],
    ['pmap', 'bool'],
    ['pK', 'number'],
    ['plane', 'bool'],
    ['ply', 'enum'],
    ['plm0', 'number'],
    ['plm1', 'number'],
    ['ply0', 'number'],
    ['ply1', 'number'],
    ['plres', 'number'],
    ['plfres', 'number'],
    ['plic', 'number'],
    ['cmp', 'text'],
    ['pres', 'bool'],
    ['theme', 'enum'],
    ['ui', 'enum'],
    ['embed', 'bool'],
    ['early', 'enum'],
    ['refine', 'enum'],
    ['kernel', 'enum'],
    ['tomo', 'list'],
    ['scene', 'number'],
    ['seq', 'text'],
  ];

  it('are all still read, with the same kind', () => {
    const byKey = new Map(FIELDS.map((f) => [f.key as string, f.kind as string]));
    for (const [key, kind] of PUBLISHED) expect(byKey.get(key), key).toBe(kind);
  });

  it('are the only keys: a new one is added to the list above', () => {
    expect(FIELDS.map((f) => f.key as string).sort()).toEqual(PUBLISHED.map(([k]) => k).sort());
  });

  it('keep every option an enum ever offered', () => {
    const options = (key: string) => (FIELDS.find((f) => f.key === key) as { options: readonly string[] }).options;
    expect(options('early')).toEqual(expect.arrayContaining(['settle', 'all', 'off']));
    expect(options('refine')).toEqual(expect.arrayContaining(['off', '2', '4']));
    expect(options('kernel')).toEqual(expect.arrayContaining(['auto', 'simd128', 'scalar']));
    expect(options('iv')).toEqual(expect.arrayContaining(['rest', 'fluid', 'swim']));
    expect(options('model')).toEqual(expect.arrayContaining(['inertial', 'overdamped']));
    expect(options('ui')).toEqual(expect.arrayContaining(['full', 'basic', 'none']));
  });
});
