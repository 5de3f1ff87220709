// The URL is the state: `?v=1&m=0.15&g=0.5&gr=0.25…`. Decoding never throws: a bad value keeps
// its default and yields a message naming the key, the value and the allowed range.

import { SCENES } from './scenes';
import { LINK_BASES } from './link-versions';
import { COMPARISON_KEYS, FIELD_BY_KEY, FIELDS, SCHEMA_VERSION, describeRange, inRange, type Field, type State } from './schema';
import { decodeSequence } from './sequence';

export interface UrlMessage {
  key: string;
  value: string;
  message: string;
}

export interface Decoded {
  state: State;
  messages: UrlMessage[];
}

/** Keys that were renamed keep working forever: old key → current key. None yet. */
export const ALIASES: Readonly<Record<string, string>> = {};

const MAX_SHOWN = 40;

/** A value as the user typed it, shortened and safe to show as text. */
export function shown(value: string): string {
  const v = value.length > MAX_SHOWN ? `${value.slice(0, MAX_SHOWN)}…` : value;
  return JSON.stringify(v);
}

const DECIMAL = /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i;
const PI_EXPR = /^([+-]?)(\d+\.?\d*|\.\d+)?\*?(?:pi|π)(?:\/(\d+\.?\d*))?$/i;

/** "0.15", "-2e-3", "pi/4", "-3pi/4", "2π" → a number; anything else → NaN. */
export function parseNumber(text: string): number {
  const s = text.trim();
  // + 0 turns −0 into 0: a link must mean the same number whichever zero it writes
  if (DECIMAL.test(s)) return Number(s) + 0;
  const m = PI_EXPR.exec(s);
  if (m) {
    const k = m[2] === undefined ? 1 : Number(m[2]);
    const n = m[3] === undefined ? 1 : Number(m[3]);
    if (n === 0) return NaN;
    return (m[1] === '-' ? -1 : 1) * ((k * Math.PI) / n) + 0;
  }
  return NaN;
}

/** A value a drag, a click or a slider writes into the link: four significant digits, so the
 *  link stays short and reads as typed. */
export function linkPrecision(v: number): number {
  return Number(v.toPrecision(4));
}

/** kπ/n for small k, n when v is exactly that number, else the shortest decimal. */
export function formatNumber(v: number, angle = false): string {
  if (angle) {
    for (let n = 1; n <= 12; n++) {
      const k = Math.round((Math.abs(v) * n) / Math.PI);
      // k = 0 is zero itself (or a tiny angle): written as a decimal
      if (k === 0 || k > 48) continue;
      if ((k * Math.PI) / n === Math.abs(v)) {
        // Stryker disable next-line EqualityOperator: v = 0 never comes here (k = 0 above)
        const sign = v < 0 ? '-' : '';
        return `${sign}${k === 1 ? '' : k}pi${n === 1 ? '' : `/${n}`}`;
      }
    }
  }
  return String(v);
}

/** Is every `key:value` of a comparison a parameter of B with a value its field allows? */
function comparisonPairsValid(raw: string): boolean {
  return raw.split(',').every((part) => {
    const at = part.indexOf(':');
    // no key before a colon (at ≤ 0 can name no field with a value it takes: the key would be ""
    // or all but the part's last character, the value the whole part)
    // Stryker disable next-line ConditionalExpression,EqualityOperator: equivalent, see above
    if (at <= 0) return false;
    const f = FIELD_BY_KEY.get(part.slice(0, at));
    return f !== undefined && COMPARISON_KEYS.has(f.key) && decodeValue(f, part.slice(at + 1)).ok;
  });
}

function decodeValue(f: Field, raw: string): { ok: true; value: unknown } | { ok: false; allowed: string } {
  switch (f.kind) {
    case 'number': {
      const v = parseNumber(raw);
      return inRange(f, v) ? { ok: true, value: v } : { ok: false, allowed: describeRange(f) };
    }
    case 'enum':
      return f.options.includes(raw) ? { ok: true, value: raw } : { ok: false, allowed: `one of ${f.options.join(', ')}` };
    case 'bool':
      if (raw === '1' || raw === 'true') return { ok: true, value: true };
      if (raw === '0' || raw === 'false') return { ok: true, value: false };
      return { ok: false, allowed: '1 or 0' };
    case 'text': {
      if (raw.length > f.maxLength) return { ok: false, allowed: `text of at most ${f.maxLength} characters` };
      // the comparison: key:value pairs of B's parameters, each value as its field allows
      if (f.key === 'cmp' && raw !== '' && !comparisonPairsValid(raw)) {
        return { ok: false, allowed: 'comma-separated key:value pairs of the parameters (m:0.05,gr:0.2), each in its range' };
      }
      return { ok: true, value: raw };
    }
    case 'list': {
      const allowed = `up to ${f.maxItems} comma-separated numbers, each ${describeRange(f)}`;
      if (raw.trim() === '') return { ok: true, value: [] };
      const items = raw.split(',').map(parseNumber);
      if (items.length > f.maxItems || !items.every((v) => inRange(f, v))) return { ok: false, allowed };
      return { ok: true, value: items };
    }
  }
}

export function decodeUrl(search: string): Decoded {
  const messages: UrlMessage[] = [];
  // URLSearchParams reads any string (a bad %-escape stays as it is): nothing here throws
  const params = new URLSearchParams(search);
  const version = linkVersion(params.get('v'), messages);
  // the lecture sequence first: a scene's state is the base the rest of the link is read against
  const lecture = decodeLecture(params, version, messages);
  const base = lecture.scene > 0 ? sceneBase(lecture.seq, lecture.scene, messages, version) : LINK_BASES[version];
  const state = decodeInto(params, { ...base, ...lecture }, messages, LECTURE_KEYS, version);
  return { state, messages };
}

/** The version a link is read as: its `v=`, or the newest when it has none or an unknown one
 *  (state/link-versions.ts). */
function linkVersion(raw: string | null, messages: UrlMessage[]): number {
  if (raw === null) return SCHEMA_VERSION;
  const v = Number(raw);
  if (String(v) === raw && LINK_BASES[v] !== undefined) return v;
  messages.push({ key: 'v', value: raw, message: `v = ${shown(raw)} is not a known link version: read as v=${SCHEMA_VERSION}` });
  return SCHEMA_VERSION;
}

const LECTURE_KEYS: ReadonlySet<string> = new Set(['scene', 'seq']);

/** `scene=` and `seq=`: a bad sequence falls back to the built-in one, a scene past its end to
 *  its last scene, each with a message. */
function decodeLecture(params: URLSearchParams, version: number, messages: UrlMessage[]): { scene: number; seq: string } {
  const lectureOnly = new URLSearchParams([...params].filter(([k]) => LECTURE_KEYS.has(ALIASES[k] ?? k)));
  const picked = decodeInto(lectureOnly, { ...LINK_BASES[version] }, messages, new Set(), version);
  let { seq, scene } = picked;
  const decoded = decodeSequence(seq);
  if (!decoded.ok) {
    messages.push({ key: 'seq', value: seq, message: `seq = ${shown(seq)} is not a lecture sequence (${decoded.reason}): the built-in sequence is used` });
    seq = '';
  }
  const count = decoded.ok ? decoded.scenes.length : SCENES.length;
  if (scene > count) {
    messages.push({
      key: 'scene',
      value: String(scene),
      message: `scene = ${scene} is past the sequence's ${count} scenes (an integer in [1, ${count}]): scene ${count} is opened`,
    });
    scene = count;
  }
  return { scene, seq };
}

const baseCache = new Map<string, { state: State; messages: UrlMessage[] }>();

/** The state of scene `n` (from 1) of a sequence: its query over the base of link version
 *  `version`, with the display and lecture fields at that base's. */
// Stryker disable next-line ArrayDeclaration: the messages of a caller that passes none are not read
export function sceneBase(seq: string, n: number, messages: UrlMessage[] = [], version = SCHEMA_VERSION): State {
  const key = `${version}|${n}|${seq}`;
  const linkBase = LINK_BASES[version];
  let hit = baseCache.get(key);
  // Stryker disable next-line ConditionalExpression: the cache; computing again gives the same state
  if (!hit) {
    const decoded = decodeSequence(seq);
    const scenes = decoded.ok ? decoded.scenes : SCENES;
    const scene = scenes[Math.min(Math.max(1, n), scenes.length) - 1];
    const own: UrlMessage[] = [];
    const state = decodeInto(new URLSearchParams(scene.query), { ...linkBase }, own, new Set(), version);
    for (const f of FIELDS) if (f.category === 'display' || f.category === 'lecture') (state as unknown as Record<string, unknown>)[f.key] = linkBase[f.key];
    hit = { state, messages: own.map((m) => ({ ...m, message: `scene ${n}: ${m.message}` })) };
    // Stryker disable next-line ConditionalExpression,EqualityOperator: the cache's bound; clearing it sooner or later changes no result
    if (baseCache.size > 64) baseCache.clear();
    baseCache.set(key, hit);
  }
  messages.push(...hit.messages);
  return hit.state;
}

/** Read the keys of a link onto `base`, skipping `skip`; every refused value keeps the base's
 *  and says why. */
function decodeInto(params: URLSearchParams, base: State, messages: UrlMessage[], skip: ReadonlySet<string>, version: number): State {
  const state: State = { ...base };
  const seen = new Set<string>();
  const given = new Set<string>();
  for (const [rawKey, raw] of params) {
    const key = ALIASES[rawKey] ?? rawKey;
    if (skip.has(key)) continue;
    // (read first, by linkVersion)
    if (key === 'v') continue;
    const f = FIELD_BY_KEY.get(key);
    if (!f) {
      messages.push({ key: rawKey, value: raw, message: `unknown key ${shown(rawKey)} ignored` });
      continue;
    }
    if (seen.has(key)) {
      messages.push({ key, value: raw, message: `${key} given twice: the first value is used, ${shown(raw)} ignored` });
      continue;
    }
    seen.add(key);
    const r = decodeValue(f, raw);
    if (r.ok) {
      (state as unknown as Record<string, unknown>)[key] = r.value;
      given.add(key);
    } else {
      const whose = sameValue(base[f.key], LINK_BASES[version][f.key]) ? 'default' : "scene's";
      // an empty default (no tomography masses) is named, not left as a gap in the sentence
      const kept = formatValue(f, base[f.key]);
      const value = kept === '' ? `, ${f.kind === 'list' ? 'an empty list' : 'an empty value'},` : ` ${kept}`;
      messages.push({ key, value: raw, message: `${key} = ${shown(raw)} is not allowed (${r.allowed}): the ${whose}${value} is used` });
    }
  }
  // a link that sets v0, l or ω itself means explicit units, unless it says pu=1
  if (!given.has('pu') && (given.has('v0') || given.has('l') || given.has('w'))) state.pu = false;
  if (state.pu) {
    for (const key of ['v0', 'l', 'w'] as const) {
      if (given.has(key)) messages.push({ key, value: String(state[key]), message: `${key} is ignored with paper units on (pu=1)` });
    }
  }
  return state;
}

export function formatValue(f: Field, v: unknown): string {
  if (f.kind === 'number') return formatNumber(v as number, f.angle);
  if (f.kind === 'bool') return v ? '1' : '0';
  // Stryker disable next-line ConditionalExpression,StringLiteral: equivalent, String() of a list of numbers writes the same
  if (f.kind === 'list') return (v as number[]).map((x) => formatNumber(x)).join(',');
  return String(v);
}

/** Two values of a field are the same (lists element by element). */
export function sameValue(a: unknown, b: unknown): boolean {
  // Stryker disable next-line LogicalOperator: a field's two values are both lists or neither
  if (Array.isArray(a) && Array.isArray(b)) return a.length === b.length && a.every((x, i) => x === b[i]);
  return a === b;
}

/** The order of a link's keys: the lecture's first (a scene is the base of the rest), then the
 *  fields in the order of the controls. */
const LINK_ORDER: readonly Field[] = [...FIELDS.filter((f) => f.category === 'lecture'), ...FIELDS.filter((f) => f.category !== 'lecture')];

/** The link for a state: the newest version and every value that differs from that version's
 *  base; in a lecture sequence, `scene=` (and `seq=`) and every value that differs from the
 *  scene's. */
export function encodeUrl(state: State): string {
  const parts = [`v=${SCHEMA_VERSION}`];
  const base = state.scene > 0 ? sceneBase(state.seq, state.scene) : LINK_BASES[SCHEMA_VERSION];
  for (const f of LINK_ORDER) {
    const v = state[f.key];
    // a scene's base has its display and lecture fields at their defaults (sceneBase)
    const d = base[f.key];
    // paper units: v0, l, ω are derived, so not written
    if (state.pu && (f.key === 'v0' || f.key === 'l' || f.key === 'w')) continue;
    // explicit units: write v0, l, ω always, so the link reads the same if defaults ever change
    // (and pu=0 with them: it differs from its default, pu=1)
    const explicit = !state.pu && (f.key === 'v0' || f.key === 'l' || f.key === 'w');
    if (sameValue(v, d) && !explicit) continue;
    const text = formatValue(f, v);
    // "/" may stand in a query: keep "pi/4" readable; the comparison's "m:0.05" too
    const encoded = encodeURIComponent(text).replace(/%2F/g, '/').replace(/%2C/g, ',');
    parts.push(`${f.key}=${f.key === 'cmp' ? encoded.replace(/%3A/g, ':') : encoded}`);
  }
  return `?${parts.join('&')}`;
}
