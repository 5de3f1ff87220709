// Where a long frame's script came from: Chromium's Long Animation Frames name a bundle and a
// character offset in it; the test build's hidden source maps (vite.config.ts) turn that into
// the TypeScript file and line, so that the random-use run's worst frames say what to fix.
import { existsSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { originalPositionFor, TraceMap } from '@jridgewell/trace-mapping';

const ASSETS = join(import.meta.dirname, '../../dist-test/assets');

interface Bundle {
  /** the offset at which each line of the bundle starts */
  lineStarts: number[];
  map: TraceMap;
}

const bundles = new Map<string, Bundle | null>();

function load(file: string): Bundle | null {
  const path = join(ASSETS, file);
  if (!existsSync(path) || !existsSync(`${path}.map`)) return null;
  const text = readFileSync(path, 'utf8');
  const lineStarts = [0];
  for (let i = 0; i < text.length; i++) if (text.charCodeAt(i) === 10) lineStarts.push(i + 1);
  return { lineStarts, map: new TraceMap(readFileSync(`${path}.map`, 'utf8')) };
}

/** "web/src/app/foo.ts:123" for a character offset in a test-build bundle, or null. */
export function sourceOf(file: string, offset: number): string | null {
  if (!bundles.has(file)) bundles.set(file, load(file));
  const b = bundles.get(file);
  if (!b) return null;
  let line = 0;
  while (line + 1 < b.lineStarts.length && b.lineStarts[line + 1] <= offset) line++;
  const pos = originalPositionFor(b.map, { line: line + 1, column: offset - b.lineStarts[line] });
  if (pos.source === null) return null;
  const source = pos.source.replace(/^(\.\.\/)+/, '');
  return `${source}:${pos.line}${pos.name ? ` ${pos.name}` : ''}`;
}

/** Each "(bundle.js fn @offset)" of a frame's script list with its source appended. */
export function withSources(script: string): string {
  return script.replace(/\(([\w.-]+\.js)([^@)]*)@(\d+)\)/, (whole, file: string, fn: string, offset: string) => {
    const at = sourceOf(file, Number(offset));
    return at ? `(${file}${fn}@${offset} = ${at})` : whole;
  });
}
