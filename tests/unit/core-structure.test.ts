// The core's structure: no import cycle between its modules, and no range written outside
// wasm-core/src/schema.rs (docs/architecture.md, "The core").
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';
import { describe, expect, it } from 'vitest';
import { codeOnly, cycles, moduleGraph } from '../../scripts/core-modules.mjs';
import { functions, LIMIT, longFunctions } from '../../scripts/long-functions.mjs';

const root = join(__dirname, '..', '..');
const src = join(root, 'wasm-core', 'src');

function rustFiles(dir: string, out: string[] = []): string[] {
  for (const name of readdirSync(dir).sort()) {
    const p = join(dir, name);
    if (statSync(p).isDirectory()) rustFiles(p, out);
    else if (name.endsWith('.rs')) out.push(p);
  }
  return out;
}

function tsFiles(dir: string, out: string[] = []): string[] {
  for (const name of readdirSync(dir).sort()) {
    const p = join(dir, name);
    if (statSync(p).isDirectory()) tsFiles(p, out);
    else if (/\.(ts|css|html)$/.test(name) && !name.includes('.generated.')) out.push(p);
  }
  return out;
}

/** The string literals of a file's code (its tests left out). */
function literals(text: string): string[] {
  const cut = text.search(/#\[cfg\(test\)\]\s*(pub\s+)?mod tests\b/);
  const code = (cut >= 0 ? text.slice(0, cut) : text)
    .split('\n')
    .filter((l) => !l.trim().startsWith('//'))
    .join('\n');
  return [...code.matchAll(/"((?:[^"\\]|\\.)*)"/g)].map((m) => m[1]);
}

/** A message that states a range in its own words: "a finite number in [0, 1]", "an integer
 *  in [1, 4096]", "1 to 2048 cells". */
const RANGE_TEXT = /\b(?:an integer|a (?:finite |positive )?number|a tolerance|a step|a half width)\b[^"]*\b(?:in|within) [[(]|\b\d+ to \d+\b/;

describe('the core', () => {
  it('has no import cycle between its modules', () => {
    const graph = moduleGraph();
    expect(graph.size).toBeGreaterThan(30);
    // the graph is read: the layers it must see are there
    expect([...(graph.get('params') ?? [])]).toContain('schema');
    expect([...(graph.get('classify::job') ?? [])]).toContain('classify::kernel');
    expect(graph.get('schema')?.size, 'schema.rs imports nothing of the crate').toBe(0);
    expect(cycles(graph)).toEqual([]);
  });

  it('finds a cycle when there is one', () => {
    const g = new Map([
      ['a', new Set(['b'])],
      ['b', new Set(['c'])],
      ['c', new Set(['a'])],
      ['d', new Set(['a'])],
    ]);
    expect(cycles(g)).toEqual([['a', 'b', 'c']]);
  });

  it('reads paths from code, not from comments or strings', () => {
    const code = codeOnly('// crate::x::Y\nlet s = "crate::z";\nuse crate::w;\n#[cfg(test)]\nmod tests { use crate::v; }');
    expect(code).toContain('crate::w');
    expect(code).not.toMatch(/crate::[xzv]/);
  });

  it('declares every range in schema.rs: no range check or range message elsewhere', () => {
    const found: string[] = [];
    for (const file of rustFiles(src)) {
      const rel = relative(root, file);
      if (rel === 'wasm-core/src/schema.rs') continue;
      const text = readFileSync(file, 'utf8');
      if (/\bcheck_range\s*\(|\bcheck_interval\s*\(/.test(codeOnly(text))) found.push(`${rel}: a range check by hand`);
      for (const lit of literals(text)) if (RANGE_TEXT.test(lit)) found.push(`${rel}: "${lit}"`);
    }
    expect(found).toEqual([]);
  });

  it('the sources carry no issue numbers: what a comment says stands on its own', () => {
    const found: string[] = [];
    const files = [...rustFiles(src), ...tsFiles(join(root, 'web', 'src'))];
    for (const file of files) {
      readFileSync(file, 'utf8')
        .split('\n')
        .forEach((line, i) => {
          if (/\bissues? #\d+|\(#\d+\)/i.test(line)) found.push(`${relative(root, file)}:${i + 1}: ${line.trim()}`);
        });
    }
    expect(found).toEqual([]);
  });

  it('the range test sees a range written by hand', () => {
    expect(RANGE_TEXT.test('a finite number in [0, 10]')).toBe(true);
    expect(RANGE_TEXT.test('an integer in [1, 4096]')).toBe(true);
    expect(RANGE_TEXT.test('1 to 2048 cells per side')).toBe(true);
    expect(RANGE_TEXT.test('a block inside the grid')).toBe(false);
  });
});

describe('small pieces', () => {
  it(`no function of the core or the page is longer than ${LIMIT} lines without saying why ("long:" above it)`, () => {
    const unexplained = longFunctions()
      .filter((f) => !f.reason)
      .map((f) => `${f.file}:${f.line} ${f.name}: ${f.length} lines`);
    expect(unexplained).toEqual([]);
  });

  it('measures a function from its signature to its closing brace', () => {
    const mine = functions(join(root, 'web', 'src', 'app', 'signal.ts'));
    expect(mine.map((f) => [f.name, f.length])).toEqual([
      ['connect', 3],
      ['emit', 3],
    ]);
  });
});
