// A lecture sequence in a link (`seq=`): the scenes as JSON, compressed with lz-string's
// URI-safe form (prefixed `z`) once the plain form passes about 2,000 characters. Empty: the
// built-in sequence (state/scenes.ts). Decoding never throws: a bad `seq=` gets a message naming
// the field and what is allowed, and the built-in sequence is used.

import { compressToEncodedURIComponent, decompressFromEncodedURIComponent } from 'lz-string';
import { SCENE_BLOCKS, SCENES, SERIES_PANELS, type Scene, type SceneBlock, type SeriesPanel } from './scenes';
import { FIELD_BY_KEY, type NumberField } from './schema';

/** Past this many characters (URI-encoded) the sequence is compressed. */
export const COMPRESS_ABOVE = 2000;
/** As many scenes as `scene=` can count. */
export const MAX_SCENES = (FIELD_BY_KEY.get('scene') as NumberField).max;

/** The longest text each part of a scene may hold. */
const LIMITS: Readonly<Record<Exclude<keyof Scene, 'show' | 'series'>, number>> = {
  title: 120,
  text: 600,
  unlocked: 600,
  equation: 160,
  tryThis: 300,
  tryQuery: 400,
  query: 2000,
};

export function encodeSequence(scenes: readonly Scene[]): string {
  const json = JSON.stringify(scenes.map((s) => ({ ...s, query: s.query.replace(/^\?/, ''), tryQuery: s.tryQuery.replace(/^\?/, '') })));
  return encodeURIComponent(json).length > COMPRESS_ABOVE ? `z${compressToEncodedURIComponent(json)}` : json;
}

export type DecodedSequence = { ok: true; scenes: Scene[] } | { ok: false; reason: string };

/** A `seq=` value: '' is the built-in sequence. */
export function decodeSequence(text: string): DecodedSequence {
  if (text === '') return { ok: true, scenes: [...SCENES] };
  let json: string | null = text;
  if (text.startsWith('z')) {
    try {
      json = decompressFromEncodedURIComponent(text.slice(1));
    } catch {
      json = null;
    }
    if (!json) return { ok: false, reason: 'the compressed form does not decompress' };
  }
  let raw: unknown;
  try {
    raw = JSON.parse(json);
  } catch {
    return { ok: false, reason: 'it is neither JSON nor a compressed sequence' };
  }
  if (!Array.isArray(raw) || raw.length === 0 || raw.length > MAX_SCENES) {
    return { ok: false, reason: `it must be a list of 1 to ${MAX_SCENES} scenes` };
  }
  const scenes: Scene[] = [];
  for (const [i, item] of raw.entries()) {
    const r = sceneOf(item);
    if (typeof r === 'string') return { ok: false, reason: `scene ${i + 1}: ${r}` };
    scenes.push(r);
  }
  return { ok: true, scenes };
}

function sceneOf(item: unknown): Scene | string {
  if (typeof item !== 'object' || item === null) return 'not an object';
  const o = item as Record<string, unknown>;
  const scene = {} as Record<keyof typeof LIMITS, string>;
  for (const [key, max] of Object.entries(LIMITS) as [keyof typeof LIMITS, number][]) {
    // a text for another regime is there only when a scene has one
    if (key === 'unlocked' && o[key] === undefined) continue;
    const v = o[key] ?? (key === 'title' || key === 'query' ? undefined : '');
    if (typeof v !== 'string') return `${key} must be text`;
    if (v.length > max) return `${key} is longer than ${max} characters`;
    scene[key] = v;
  }
  if (scene.title.trim() === '') return 'title is empty';
  const show = o.show ?? [...SCENE_BLOCKS];
  if (!Array.isArray(show) || !show.every((b): b is SceneBlock => (SCENE_BLOCKS as readonly unknown[]).includes(b))) {
    return `show must list some of ${SCENE_BLOCKS.join(', ')}`;
  }
  const series = o.series;
  if (series === undefined) return { ...scene, show: [...new Set(show)] };
  if (
    !Array.isArray(series) ||
    series.length === 0 ||
    series.length > 2 ||
    !series.every((p): p is SeriesPanel => (SERIES_PANELS as readonly unknown[]).includes(p))
  ) {
    return `series must list one or two of ${SERIES_PANELS.join(', ')}`;
  }
  return { ...scene, show: [...new Set(show)], series: [...new Set(series)] };
}

/** How many scenes a `seq=` value holds (a bad one: the built-in sequence's). */
export function sequenceLength(seq: string): number {
  const d = decodeSequence(seq);
  return d.ok ? d.scenes.length : SCENES.length;
}

/**
 * The lecture fields as a link may hold them: a sequence that cannot be read is refused (the
 * old one kept), a scene past the sequence's end is its last. `message` says which, naming the
 * field and what is allowed.
 */
export function admitLecture(next: { scene: number; seq: string }, previousSeq: string): { scene: number; seq: string; message?: string } {
  let { scene, seq } = next;
  let message: string | undefined;
  // an unchanged sequence was admitted before: decoding it again gives the same (the test only
  // saves the work)
  // Stryker disable next-line ConditionalExpression: equivalent, see above
  if (seq !== previousSeq) {
    const d = decodeSequence(seq);
    if (!d.ok) {
      message = `seq is not a lecture sequence (${d.reason}): the sequence is kept`;
      seq = previousSeq;
    }
  }
  const count = sequenceLength(seq);
  if (scene > count) {
    message = `scene = ${scene} is past the sequence's ${count} scenes (an integer in [1, ${count}]): set to ${count}`;
    scene = count;
  }
  return { scene, seq, message };
}
