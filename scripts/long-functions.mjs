// The functions of the core and the page longer than 80 lines: `npm test` fails on one that
// does not say why just above it (a comment with "long:"), tests/unit/core-structure.test.ts.
// `node scripts/long-functions.mjs` lists them all with their lengths.
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';
import { root } from './wasm-stamp.mjs';

export const LIMIT = 80;

function walk(dir, ext, out = []) {
  for (const name of readdirSync(dir).sort()) {
    const p = join(dir, name);
    if (statSync(p).isDirectory()) walk(p, ext, out);
    else if (ext.test(name) && !name.includes('.generated.')) out.push(p);
  }
  return out;
}

/** Blank out strings, template literals, character literals and comments, keeping the length
 *  and the line breaks, so that braces can be counted. */
function skeleton(text, rust) {
  let out = '';
  for (let i = 0; i < text.length; ) {
    const two = text.slice(i, i + 2);
    const blank = (n) => {
      out += text.slice(i, i + n).replace(/[^\n]/g, ' ');
      i += n;
    };
    if (two === '//') {
      const e = text.indexOf('\n', i);
      blank((e < 0 ? text.length : e) - i);
    } else if (two === '/*') {
      const e = text.indexOf('*/', i + 2);
      blank((e < 0 ? text.length : e + 2) - i);
    } else if (text[i] === '"' || (!rust && (text[i] === "'" || text[i] === '`'))) {
      const q = text[i];
      let j = i + 1;
      while (j < text.length && text[j] !== q) j += text[j] === '\\' ? 2 : 1;
      blank(j + 1 - i);
    } else if (rust && text[i] === "'" && /^'(\\.|[^\\'])'/.test(text.slice(i, i + 4))) {
      blank(text.slice(i).match(/^'(\\.|[^\\'])'/)[0].length);
    } else {
      out += text[i];
      i++;
    }
  }
  return out;
}

const RUST_FN = /^\s*(?:pub(?:\([^)]*\))?\s+)?(?:const\s+)?(?:unsafe\s+)?(?:extern\s+"C"\s+)?fn\s+(\w+)/;
const TS_FN =
  /^\s*(?:export\s+)?(?:async\s+)?function\s*\*?\s*(\w+)|^\s*(?:(?:private|public|protected|static|readonly|async|override)\s+)*(?!if\b|for\b|while\b|switch\b|catch\b|return\b)(\w+)\s*(?:<[^>]*>)?\([^;]*\)\s*(?::\s*[^={;]+)?\{\s*$/;

/** Every function of a file with its first line and its length in lines. */
export function functions(file) {
  const rust = file.endsWith('.rs');
  const text = readFileSync(file, 'utf8');
  const lines = text.split('\n');
  const code = skeleton(text, rust).split('\n');
  const out = [];
  for (let i = 0; i < lines.length; i++) {
    // a TypeScript signature over several lines: `name(` alone, the parameters, `): T {`
    const multi = !rust && /^\s*(?:(?:export|async|private|public|protected|static|readonly|override|function)\s+)*(\w+)\s*(?:<[^>]*>)?\($/.exec(code[i]);
    const m = (rust ? RUST_FN : TS_FN).exec(code[i]) ?? multi;
    if (!m) continue;
    if (multi && !m[2]) {
      m[2] = m[1];
      let k = i + 1;
      while (k < code.length && !/^\s*\)/.test(code[k])) k++;
      if (k >= code.length || !/\{\s*$/.test(code[k])) continue;
    }
    // the body: from the first `{` after the signature to its match (a declaration without one has none)
    let depth = 0;
    let opened = false;
    let end = -1;
    for (let j = i; j < lines.length && end < 0; j++) {
      for (const ch of code[j]) {
        if (ch === ';' && !opened && depth === 0) {
          end = j;
          break;
        }
        if (ch === '{') {
          depth++;
          opened = true;
        } else if (ch === '}' && --depth === 0 && opened) {
          end = j;
          break;
        }
      }
    }
    if (!opened || end < 0) continue;
    const above = lines.slice(Math.max(0, i - 6), i).join('\n');
    out.push({ file: relative(root, file), name: m[1] ?? m[2], line: i + 1, length: end - i + 1, reason: /\blong:/.test(above) });
  }
  return out;
}

/** The functions of wasm-core/src and web/src over LIMIT lines. */
export function longFunctions() {
  const files = [...walk(join(root, 'wasm-core', 'src'), /\.rs$/), ...walk(join(root, 'web', 'src'), /\.ts$/)];
  return files.flatMap(functions).filter((f) => f.length > LIMIT);
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  for (const f of longFunctions().sort((a, b) => b.length - a.length))
    console.log(`${String(f.length).padStart(4)}  ${f.file}:${f.line} ${f.name}${f.reason ? '  (says why)' : ''}`);
}
