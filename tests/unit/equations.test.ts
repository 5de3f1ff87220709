// Equation numbers: the paper's equations are cited by number, everywhere the same way. The one
// table is docs/physics.md, "Equation numbers"; every citation in the core, the page's code and
// text and the docs names a number from it, and a quantity is cited by its own number.
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';
import { describe, expect, it } from 'vitest';

const root = join(__dirname, '..', '..');

/** The numbers of the table in docs/physics.md ("13–17" and "20, 21" expanded). */
function tableNumbers(): Set<number> {
  const text = readFileSync(join(root, 'docs', 'physics.md'), 'utf8');
  const table = text.slice(text.indexOf('## Equation numbers'));
  const out = new Set<number>();
  for (const m of table.matchAll(/^\| ([0-9–, ]+) \|/gm)) {
    for (const part of m[1].split(',')) {
      const [a, b] = part.trim().split('–').map(Number);
      for (let n = a; n <= (b ?? a); n++) out.add(n);
    }
  }
  return out;
}

function files(dir: string, ext: RegExp, out: string[] = []): string[] {
  for (const name of readdirSync(dir).sort()) {
    const p = join(dir, name);
    if (statSync(p).isDirectory()) {
      if (!['node_modules', 'target', 'pkg', 'pkg-test'].includes(name)) files(p, ext, out);
    } else if (ext.test(name) && !name.includes('.generated.')) out.push(p);
  }
  return out;
}

/** A citation: "eq. (4)", "eqs. (1)–(2)", "eq. 12", "eqs. 5–6", "eqs. (1), (2), (4)". */
const CITATION = /\b[Ee]qs?\.\s*\(?(\d+)\)?((?:\s*(?:[–-]|,|and)\s*\(?\d+\)?)*)/g;

function citations(line: string): { at: number; end: number; numbers: number[] }[] {
  const out: { at: number; end: number; numbers: number[] }[] = [];
  for (const m of line.matchAll(CITATION)) {
    const numbers = [Number(m[1])];
    let last = Number(m[1]);
    for (const p of m[2].matchAll(/([–-]|,|and)\s*\(?(\d+)\)?/g)) {
      const n = Number(p[2]);
      if (p[1] === '–' || p[1] === '-') for (let k = last + 1; k <= n; k++) numbers.push(k);
      else numbers.push(n);
      last = n;
    }
    out.push({ at: m.index ?? 0, end: (m.index ?? 0) + m[0].length, numbers });
  }
  return out;
}

/** Quantities with one number: named just before a citation, it must be theirs. */
const QUANTITIES: { name: string; before: RegExp; after?: RegExp; number: number }[] = [
  { name: 'the rototactic torque τ', before: /(?:(?<![\p{L}])τ(?![\p{L}/])|rototactic torque)[^()]{0,40}$/u, after: /^\)?:\s*τ\s*=/u, number: 4 },
  { name: 'the invariant', before: /invariant[^()]{0,30}$/, number: 12 },
  { name: 'the circles’ radius b', before: /\bb = γ v0|radius b[^()]{0,20}$/, number: 22 },
];

function sources(): string[] {
  return [
    ...files(join(root, 'wasm-core', 'src'), /\.rs$/),
    ...files(join(root, 'web'), /\.(ts|html|css)$/),
    ...files(join(root, 'docs'), /\.md$/),
    join(root, 'README.md'),
  ];
}

describe('equation numbers', () => {
  const known = tableNumbers();

  it('the table holds the paper’s numbered equations', () => {
    expect([...known].sort((a, b) => a - b)).toEqual(Array.from({ length: 30 }, (_, i) => i + 1));
  });

  it('every citation names a number of the table, and a quantity its own number', () => {
    const bad: string[] = [];
    let count = 0;
    for (const file of sources()) {
      const lines = readFileSync(file, 'utf8').split('\n');
      lines.forEach((line, i) => {
        for (const c of citations(line)) {
          count++;
          const where = `${relative(root, file)}:${i + 1}`;
          for (const n of c.numbers) if (!known.has(n)) bad.push(`${where}: eq. ${n} is not in the table: ${line.trim()}`);
          for (const q of QUANTITIES) {
            const named = q.before.test(line.slice(0, c.at)) || (q.after?.test(line.slice(c.end)) ?? false);
            if (named && !c.numbers.includes(q.number)) bad.push(`${where}: ${q.name} is eq. (${q.number}), cited as ${c.numbers.join(', ')}: ${line.trim()}`);
          }
        }
      });
    }
    expect(count, 'citations found').toBeGreaterThan(100);
    expect(bad).toEqual([]);
  });

  it('reads citations as they are written', () => {
    expect(citations('eqs. (1)–(2)')[0].numbers).toEqual([1, 2]);
    expect(citations('eqs. 5–6')[0].numbers).toEqual([5, 6]);
    expect(citations('eqs. (1), (2), (4) with')[0].numbers).toEqual([1, 2, 4]);
    expect(citations('the invariant I (eq. 12)')[0].numbers).toEqual([12]);
    const line = 'τ from eq. (3) = −(m/2)μ̃lω²';
    const c = citations(line)[0];
    expect(QUANTITIES[0].before.test(line.slice(0, c.at)) && !c.numbers.includes(4)).toBe(true);
    const written = 'eq. (3): τ = −(m/2) μ̃ l ω² R sin(θ − φ)';
    expect(QUANTITIES[0].after?.test(written.slice(citations(written)[0].end))).toBe(true);
  });
});
