// The lecture sequence as data and in links: the built-in scenes are well-formed published
// states, `scene=` opens one and is written against it, `seq=` round-trips (compressed past
// about 2,000 characters), and a bad `seq=` or `scene=` is named and falls back.
import { describe, expect, it } from 'vitest';
import { SCENE_BLOCKS, SCENES, type Scene } from '../../web/src/state/scenes';
import { DEFAULTS, FIELD_BY_KEY, keysOf, type State } from '../../web/src/state/schema';
import { COMPRESS_ABOVE, MAX_SCENES, decodeSequence, encodeSequence } from '../../web/src/state/sequence';
import { Store } from '../../web/src/state/store';
import { decodeUrl, encodeUrl, sceneBase } from '../../web/src/state/url';

/** The tokens the card fills from the core (app/sequence.ts). */
const CORE_TOKENS = new Set(['R*', 'kappa0', 'b', 'm*', 'm*hi']);

function custom(n: number, words = 3): Scene[] {
  return Array.from({ length: n }, (_, i) => ({
    title: `My scene ${i + 1}`,
    text: `${'the swimmer circles the centre '.repeat(words)}{R*}`,
    equation: 'eq. (22)',
    tryThis: '',
    tryQuery: '',
    query: `m=${(0.05 + i * 0.01).toFixed(2)}&g=0.5&gr=0.25`,
    show: ['frames'],
  }));
}

describe('the built-in sequence', () => {
  it('has the seven scenes of the paper’s story, each a state a link may hold', () => {
    expect(SCENES.length).toBe(7);
    const display = keysOf('display');
    for (const [i, s] of SCENES.entries()) {
      const what = `scene ${i + 1}`;
      const decoded = decodeUrl(`?${s.query}`);
      expect(decoded.messages, what).toEqual([]);
      // a scene changes the physics and the views, never how the page is shown
      for (const k of new URLSearchParams(s.query).keys()) expect(display.has(k as keyof State), `${what}: ${k}`).toBe(false);
      expect(decodeUrl(`?${s.tryQuery}`).messages, `${what} try`).toEqual([]);
      expect(s.tryQuery, what).not.toBe('');
      // one to three plain sentences, one equation cited by its number
      const sentences = s.text.split(/[.!?](\s|$)/).filter((x) => x.trim().length > 1);
      expect(sentences.length, what).toBeGreaterThanOrEqual(1);
      expect(sentences.length, what).toBeLessThanOrEqual(3);
      expect(s.equation, what).toMatch(/^eqs?\. \(\d+\)/);
      // the card writes no number of its own: values come from tokens (symbols such as v0,
      // figure numbers, the lines α = 0, the condition Re λ* < 0 and the paper's 5 % aside)
      for (const text of [s.text, s.tryThis]) {
        const rest = text.replace(/\{[^{}]+\}|Fig\. \d+|α = 0|5 %|\(2v0\)|< 0/g, '');
        expect(rest, what).not.toMatch(/(^|[\s=(±])[\d.]*\d/);
      }
      for (const t of [s.text, s.equation, s.tryThis].flatMap((x) => [...x.matchAll(/\{([^{}]+)\}/g)].map((m) => m[1]))) {
        const tried = t.startsWith('try:') ? t.slice(4) : null;
        if (tried) expect(new URLSearchParams(s.tryQuery).has(tried), `${what}: {${t}} is set by the try-this`).toBe(true);
        else expect(CORE_TOKENS.has(t) || FIELD_BY_KEY.has(t), `${what}: {${t}}`).toBe(true);
      }
      for (const b of s.show) expect(SCENE_BLOCKS).toContain(b);
      // a scene shows something: a block of the trajectory or a view of its own
      const st = decoded.state;
      expect(s.show.length > 0 || st.map || st.portrait || st.stab || st.acc, what).toBe(true);
    }
  });

  it('tells the story in the paper’s order, citing the equations the issue names', () => {
    expect(SCENES.map((s) => s.equation.match(/\((\d+)\)/)?.[1])).toEqual(['3', '12', '11', '22', '1', '23', '17']);
    expect(decodeUrl(`?${SCENES[4].query}`).state.tomo).toEqual([0.08, 0.1, 0.15, 0.2, 0.25, 0.4]);
    expect(decodeUrl(`?${SCENES[2].query}`).state.Dr).toBeGreaterThan(0);
    expect(decodeUrl(`?${SCENES[5].query}`).state.stab).toBe(true);
    expect(decodeUrl(`?${SCENES[6].query}`).state.acc).toBe(true);
  });
});

describe('scene= in a link', () => {
  it('opens the scene’s state, with the link’s own fields over it', () => {
    const d = decodeUrl('?v=1&scene=4&pres=1&theme=projector');
    expect(d.messages).toEqual([]);
    expect(d.state).toEqual({ ...sceneBase('', 4), scene: 4, pres: true, theme: 'projector' });
    expect(d.state.m).toBe(0.15);
    expect(decodeUrl('?v=1&scene=4&m=0.05').state.m).toBe(0.05);
  });

  it('is written against the scene: an untouched scene is one short link, a change one key more', () => {
    const s = decodeUrl('?scene=4&pres=1').state;
    expect(encodeUrl(s)).toBe('?v=1&scene=4&pres=1');
    expect(encodeUrl({ ...s, m: 0.05 })).toBe('?v=1&scene=4&m=0.05&pres=1');
    // a value set back to the page's default differs from the scene's: it is written
    const fig2 = decodeUrl('?scene=2').state;
    expect(fig2.model).toBe('overdamped');
    const back = { ...fig2, model: DEFAULTS.model };
    expect(decodeUrl(encodeUrl(back)).state).toEqual(back);
  });

  it('past the end opens the last scene, and says so', () => {
    const d = decodeUrl('?scene=12');
    expect(d.state.scene).toBe(7);
    expect(d.messages.map((m) => m.message)).toEqual(["scene = 12 is past the sequence's 7 scenes (an integer in [1, 7]): scene 7 is opened"]);
    expect(decodeUrl('?scene=-1').messages[0].message).toMatch(/^scene = "-1" is not allowed \(an integer in \[0, 30\]\)/);
  });
});

describe('seq= in a link', () => {
  it('round-trips a lecturer’s own sequence, plain while short', () => {
    const scenes = custom(3);
    const seq = encodeSequence(scenes);
    expect(seq.startsWith('[')).toBe(true);
    const link = encodeUrl({ ...sceneBase(seq, 2), seq, scene: 2 });
    expect(link).toBe(`?v=1&scene=2&seq=${encodeURIComponent(seq).replace(/%2F/g, '/').replace(/%2C/g, ',')}`);
    const d = decodeUrl(link);
    expect(d.messages).toEqual([]);
    expect(d.state.seq).toBe(seq);
    expect(d.state.scene).toBe(2);
    expect(d.state.m).toBe(0.06);
    expect(decodeSequence(d.state.seq)).toEqual({ ok: true, scenes });
  });

  it(`is compressed once it passes ${COMPRESS_ABOVE} characters, and still round-trips`, () => {
    const scenes = custom(12, 8);
    expect(encodeURIComponent(JSON.stringify(scenes)).length).toBeGreaterThan(COMPRESS_ABOVE);
    const seq = encodeSequence(scenes);
    expect(seq.startsWith('z')).toBe(true);
    expect(seq.length).toBeLessThan(encodeURIComponent(JSON.stringify(scenes)).length / 3);
    const d = decodeUrl(encodeUrl({ ...sceneBase(seq, 12), seq, scene: 12 }));
    expect(d.messages).toEqual([]);
    expect(decodeSequence(d.state.seq)).toEqual({ ok: true, scenes });
    expect(d.state.m).toBe(0.16);
  });

  it('holds queries without their "?", and at most 30 scenes', () => {
    const [one] = custom(1);
    const back = decodeSequence(encodeSequence([{ ...one, query: '?m=0.1&g=0.5', tryQuery: '?m=0.2' }]));
    expect(back).toEqual({ ok: true, scenes: [{ ...one, query: 'm=0.1&g=0.5', tryQuery: 'm=0.2' }] });
    // a "?" inside a query is the query's own: only the leading one goes
    expect((decodeSequence(encodeSequence([{ ...one, query: 'a=?' }])) as { scenes: Scene[] }).scenes[0].query).toBe('a=?');
    expect(decodeSequence(encodeSequence(custom(MAX_SCENES))).ok).toBe(true);
    expect(decodeSequence(encodeSequence(custom(MAX_SCENES + 1)))).toEqual({ ok: false, reason: `it must be a list of 1 to ${MAX_SCENES} scenes` });
  });

  it.each([
    ['not json', 'it is neither JSON nor a compressed sequence'],
    ['zzzz', 'the compressed form does not decompress'],
    ['[]', `it must be a list of 1 to ${MAX_SCENES} scenes`],
    ['{"title":"a"}', `it must be a list of 1 to ${MAX_SCENES} scenes`],
    ['[{"query":"m=0.1"}]', 'scene 1: title must be text'],
    ['[{"title":"","query":""}]', 'scene 1: title is empty'],
    ['[{"title":"a","query":"","show":["map"]}]', 'scene 1: show must list some of frames, series, theory'],
    [JSON.stringify([{ title: 'x'.repeat(121), query: '' }]), 'scene 1: title is longer than 120 characters'],
  ])('refuses %j, names why, and uses the built-in sequence', (seq, reason) => {
    const d = decodeUrl(`?scene=3&seq=${encodeURIComponent(seq)}`);
    expect(d.state.seq).toBe('');
    expect(d.state.scene).toBe(3);
    expect(d.state.m).toBe(sceneBase('', 3).m);
    expect(d.messages).toHaveLength(1);
    expect(d.messages[0].message).toContain(`(${reason}): the built-in sequence is used`);
  });

  it('compresses only past the bound: a sequence of exactly that many characters stays plain', () => {
    const [one] = custom(1);
    const plainLength = (s: Scene[]) => encodeURIComponent(JSON.stringify(s)).length;
    const pad = COMPRESS_ABOVE - plainLength([{ ...one, text: '' }]);
    const at = [{ ...one, text: 'x'.repeat(pad) }];
    expect(plainLength(at)).toBe(COMPRESS_ABOVE);
    expect(encodeSequence(at).startsWith('[')).toBe(true);
    const past = [{ ...one, text: 'x'.repeat(pad + 1) }];
    expect(encodeSequence(past).startsWith('z')).toBe(true);
  });

  it('drops only the leading "?" of a try-this query too', () => {
    const [one] = custom(1);
    const back = decodeSequence(encodeSequence([{ ...one, tryQuery: 'm=0.2&note=?' }]));
    expect((back as { scenes: Scene[] }).scenes[0].tryQuery).toBe('m=0.2&note=?');
  });

  it('fills what a scene leaves out: no text, equation or try-this is empty, no show is every block', () => {
    expect(decodeSequence('[{"title":"Only a title","query":"m=0.1"}]')).toEqual({
      ok: true,
      scenes: [{ title: 'Only a title', text: '', equation: '', tryThis: '', tryQuery: '', query: 'm=0.1', show: [...SCENE_BLOCKS] }],
    });
    // a block listed twice is shown once
    const twice = decodeSequence('[{"title":"a","query":"","show":["series","frames","series"]}]');
    expect((twice as { scenes: Scene[] }).scenes[0].show).toEqual(['series', 'frames']);
  });

  it("keeps a scene's time-series panels, one or two of them, through a link", () => {
    const [one] = custom(1);
    for (const series of [['radial'], ['rates', 'torque']] as const) {
      const back = decodeSequence(encodeSequence([{ ...one, series: [...series] }]));
      expect(back).toEqual({ ok: true, scenes: [{ ...one, series: [...series] }] });
    }
    // the built-in scenes with frames and series each name two panels, which a link carries
    for (const scene of SCENES.filter((x) => x.show.includes('series'))) expect(scene.series).toHaveLength(2);
    expect(decodeSequence(encodeSequence(SCENES))).toEqual({ ok: true, scenes: [...SCENES] });
  });

  it('takes each text up to its bound, and refuses one character more', () => {
    const limits = { title: 120, text: 600, equation: 160, tryThis: 300, tryQuery: 400, query: 2000 };
    for (const [key, max] of Object.entries(limits)) {
      const at = decodeSequence(JSON.stringify([{ title: 'a', query: '', [key]: 'x'.repeat(max) }]));
      expect(at.ok, `${key} of ${max}`).toBe(true);
      const past = decodeSequence(JSON.stringify([{ title: 'a', query: '', [key]: 'x'.repeat(max + 1) }]));
      expect(past, `${key} of ${max + 1}`).toEqual({ ok: false, reason: `scene 1: ${key} is longer than ${max} characters` });
    }
  });

  it.each([
    ['[null]', 'scene 1: not an object'],
    ['[3]', 'scene 1: not an object'],
    ['["a title"]', 'scene 1: not an object'],
    ['[{"title":"a","query":""},false]', 'scene 2: not an object'],
    ['[{"title":"a"}]', 'scene 1: query must be text'],
    ['[{"title":"a","query":"","text":7}]', 'scene 1: text must be text'],
    ['[{"title":"a","query":"","equation":["eq. (3)"]}]', 'scene 1: equation must be text'],
    ['[{"title":"   ","query":""}]', 'scene 1: title is empty'],
    ['[{"title":"a","query":"","show":"frames"}]', 'scene 1: show must list some of frames, series, theory'],
    ['[{"title":"a","query":"","show":["frames","map"]}]', 'scene 1: show must list some of frames, series, theory'],
    ['[{"title":"a","query":"","series":"torque"}]', 'scene 1: series must list one or two of angles, rates, torque, radial'],
    ['[{"title":"a","query":"","series":[]}]', 'scene 1: series must list one or two of angles, rates, torque, radial'],
    ['[{"title":"a","query":"","series":["angles","rates","torque"]}]', 'scene 1: series must list one or two of angles, rates, torque, radial'],
    ['[{"title":"a","query":"","series":["torque","R"]}]', 'scene 1: series must list one or two of angles, rates, torque, radial'],
  ])('refuses the scene in %j, saying %j', (seq, reason) => {
    expect(decodeSequence(seq)).toEqual({ ok: false, reason });
  });

  it('says which scene of a custom sequence holds a bad value', () => {
    const seq = JSON.stringify([{ title: 'a', query: 'm=-3' }]);
    const d = decodeUrl(`?scene=1&seq=${encodeURIComponent(seq)}`);
    expect(d.messages.map((m) => m.message)).toEqual([expect.stringMatching(/^scene 1: m = "-3" is not allowed/)]);
    expect(d.state.m).toBe(DEFAULTS.m);
  });
});

describe('the store keeps a scene inside its sequence', () => {
  it('clamps a scene past the end and refuses a sequence it cannot read, saying so', () => {
    const said: string[] = [];
    const s = new Store(DEFAULTS, () => {});
    s.onAdjusted = (_k, m) => said.push(m);
    s.set({ scene: 12 });
    expect(s.get().scene).toBe(7);
    s.set({ seq: 'nonsense' });
    expect(s.get().seq).toBe('');
    const seq = encodeSequence(custom(2));
    s.set({ seq });
    // the new sequence has two scenes: scene 7 is now past its end
    expect(s.get()).toMatchObject({ seq, scene: 2 });
    expect(said).toEqual([
      "scene = 12 is past the sequence's 7 scenes (an integer in [1, 7]): set to 7",
      'seq is not a lecture sequence (it is neither JSON nor a compressed sequence): the sequence is kept',
      "scene = 7 is past the sequence's 2 scenes (an integer in [1, 2]): set to 2",
    ]);
    // a scene inside the sequence, or a readable sequence that holds it, is taken without a word
    s.set({ scene: 1 });
    s.set({ seq: encodeSequence(custom(3)) });
    expect(s.get().scene).toBe(1);
    expect(said).toHaveLength(3);
  });
});
