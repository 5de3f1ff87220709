// The module graph of the physics core (wasm-core/src, the library; the CLI in src/bin is its
// own crate): which module uses which, read from the `crate::`, `super::`, `self::` and child
// paths in the code (tests, comments and strings left out). A path to an item that a module
// re-exports (`pub use child::Item`) leads to the module that defines it, so a facade `mod.rs`
// that only re-exports does not tie its children together. `npm test` fails on a cycle
// (tests/unit/core-structure.test.ts); `node scripts/core-modules.mjs` prints the graph.
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative, sep } from 'node:path';
import { fileURLToPath } from 'node:url';
import { root } from './wasm-stamp.mjs';

const src = join(root, 'wasm-core', 'src');

function walk(dir, out = []) {
  for (const name of readdirSync(dir).sort()) {
    const p = join(dir, name);
    if (statSync(p).isDirectory()) {
      if (name !== 'bin') walk(p, out);
    } else if (name.endsWith('.rs')) out.push(p);
  }
  return out;
}

/** `a/b.rs` → `a::b`, `a/mod.rs` → `a`, `lib.rs` → `crate`. */
function moduleName(file) {
  const parts = relative(src, file).split(sep);
  parts[parts.length - 1] = parts[parts.length - 1].replace(/\.rs$/, '');
  if (parts.at(-1) === 'mod' || parts.at(-1) === 'lib') parts.pop();
  return parts.length ? parts.join('::') : 'crate';
}

/** The code without its tests, comments and string literals. */
export function codeOnly(text) {
  const cut = text.search(/#\[cfg\(test\)\]\s*(pub\s+)?mod tests\b/);
  let code = cut >= 0 ? text.slice(0, cut) : text;
  code = code.replace(/\/\*[\s\S]*?\*\//g, '');
  code = code.replace(/"(?:[^"\\]|\\.)*"/g, '""');
  return code
    .split('\n')
    .map((l) => l.replace(/\/\/.*$/, ''))
    .join('\n');
}

/** The inline modules of `code` (`mod name { … }`): their names and the span of their bodies. */
function inlineModules(code) {
  const out = [];
  for (const m of code.matchAll(/\bmod\s+([a-z_0-9]+)\s*\{/g)) {
    let depth = 0;
    let i = m.index + m[0].length - 1;
    for (; i < code.length; i++) {
      if (code[i] === '{') depth++;
      else if (code[i] === '}' && --depth === 0) break;
    }
    out.push({ name: m[1], from: m.index + m[0].length, to: i });
  }
  return out;
}

/** Split a `use` group's body at its top-level commas. */
function members(body) {
  const parts = [];
  let depth = 0;
  let start = 0;
  for (let i = 0; i < body.length; i++) {
    if (body[i] === '{') depth++;
    else if (body[i] === '}') depth--;
    else if (body[i] === ',' && depth === 0) {
      parts.push(body.slice(start, i));
      start = i + 1;
    }
  }
  parts.push(body.slice(start));
  return parts;
}

/** The paths of one `use` tree, a group expanded into its members. */
function useTree(prefix, body, out) {
  for (const raw of members(body)) {
    const part = raw.trim().replace(/\s+as\s+\w+$/, '');
    if (!part) continue;
    const brace = part.indexOf('{');
    if (brace >= 0) useTree([...prefix, ...part.slice(0, brace).split('::').filter(Boolean)], part.slice(brace + 1, part.lastIndexOf('}')), out);
    else out.push([...prefix, ...part.split('::').filter(Boolean)]);
  }
  return out;
}

/** Every path written in `code` (`crate::a::B`, `super::{x, y::Z}` …), with the inline module it
 *  is written in (`''`: the file's own). */
function paths(code) {
  const inline = inlineModules(code);
  const within = (at) =>
    inline
      .filter((m) => m.from <= at && at <= m.to)
      .map((m) => m.name)
      .join('::');
  const out = [];
  for (const m of code.matchAll(/\buse\s+([^;]+);/g)) for (const segs of useTree([], m[1], [])) out.push({ segs, inline: within(m.index) });
  const rest = code.replace(/\buse\s+[^;]+;/g, (u) => ' '.repeat(u.length));
  for (const m of rest.matchAll(/\b((?:crate|super|self|[a-z_][a-z0-9_]*)(?:::[A-Za-z_][A-Za-z0-9_]*)+)/g))
    out.push({ segs: m[1].split('::'), inline: within(m.index) });
  return out;
}

/** The modules of the core, each with its children, its re-exports and the paths it writes. */
export function readModules() {
  const modules = new Map();
  for (const file of walk(src)) {
    const name = moduleName(file);
    const code = codeOnly(readFileSync(file, 'utf8'));
    const children = new Set([...code.matchAll(/^\s*(?:pub(?:\([^)]*\))?\s+)?mod\s+([a-z_0-9]+)\s*;/gm)].map((m) => m[1]));
    modules.set(name, { name, file: relative(root, file), code, children, reexports: new Map(), paths: paths(code) });
  }
  for (const m of modules.values()) {
    for (const u of m.code.matchAll(/\bpub(?:\([^)]*\))?\s+use\s+([^;]+);/g)) {
      const alias = u[1].match(/as\s+(\w+)\s*$/);
      for (const p of useTree([], u[1], [])) m.reexports.set(alias && !u[1].includes('{') ? alias[1] : p.at(-1), p);
    }
  }
  return modules;
}

const join2 = (a, b) => (a === 'crate' ? b : `${a}::${b}`);
const parent = (name) => (name.includes('::') ? name.slice(0, name.lastIndexOf('::')) : 'crate');

/** The module a path written in module `from` leads to, or undefined (an outside crate). */
function resolve(modules, from, segs, seen = new Set()) {
  let at;
  let i = 0;
  if (segs[0] === 'crate') [at, i] = ['crate', 1];
  else if (segs[0] === 'self') [at, i] = [from, 1];
  else if (segs[0] === 'super') {
    at = from;
    while (segs[i] === 'super') [at, i] = [parent(at), i + 1];
  } else if (modules.get(from)?.children.has(segs[0])) at = from;
  else if (modules.has(segs[0]) && from === 'crate') at = 'crate';
  else return undefined;
  for (; i < segs.length; i++) {
    const m = modules.get(at);
    if (!m) return at;
    const seg = segs[i];
    if (m.children.has(seg) && modules.has(join2(at, seg))) {
      at = join2(at, seg);
      continue;
    }
    const re = m.reexports.get(seg);
    const key = `${at}:${seg}`;
    if (re && !seen.has(key)) {
      seen.add(key);
      return resolve(modules, at, [...re, ...segs.slice(i + 1)], seen) ?? at;
    }
    return at;
  }
  return at;
}

/** module → the modules it uses. */
export function moduleGraph(modules = readModules()) {
  const graph = new Map();
  for (const m of modules.values()) {
    const deps = new Set();
    for (const { segs, inline } of m.paths) {
      const to = resolve(modules, inline ? join2(m.name, inline) : m.name, segs);
      if (to && to !== m.name && modules.has(to)) deps.add(to);
    }
    graph.set(m.name, deps);
  }
  return graph;
}

/** The cycles of a graph, each as the list of its modules (one per strongly connected set). */
export function cycles(graph) {
  let index = 0;
  const idx = new Map();
  const low = new Map();
  const stack = [];
  const on = new Set();
  const out = [];
  const visit = (v) => {
    idx.set(v, index);
    low.set(v, index++);
    stack.push(v);
    on.add(v);
    for (const w of graph.get(v) ?? []) {
      if (!idx.has(w)) {
        visit(w);
        low.set(v, Math.min(low.get(v), low.get(w)));
      } else if (on.has(w)) low.set(v, Math.min(low.get(v), idx.get(w)));
    }
    if (low.get(v) === idx.get(v)) {
      const scc = [];
      let w;
      do {
        w = stack.pop();
        on.delete(w);
        scc.push(w);
      } while (w !== v);
      if (scc.length > 1) out.push(scc.sort());
    }
  };
  for (const v of [...graph.keys()].sort()) if (!idx.has(v)) visit(v);
  return out;
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  const graph = moduleGraph();
  for (const [m, deps] of [...graph].sort()) console.log(`${m} -> ${[...deps].sort().join(', ')}`);
  const found = cycles(graph);
  console.log(found.length ? `\ncycles:\n${found.map((c) => `  ${c.join(' <-> ')}`).join('\n')}` : '\nno cycles');
}
