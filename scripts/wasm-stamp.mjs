// The stamp of the committed WASM build (web/wasm/pkg/STAMP.json): a SHA-256 over the sources
// the browser build is made from, so that anyone can tell, without Rust, whether the committed
// .wasm files were built from the Rust sources beside them.
import { createHash } from 'node:crypto';
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, relative, sep } from 'node:path';
import { fileURLToPath } from 'node:url';

export const root = join(dirname(fileURLToPath(import.meta.url)), '..');
export const pkgDir = join(root, 'web', 'wasm', 'pkg');
export const stampFile = join(pkgDir, 'STAMP.json');
/** What the page loads: both builds share one glue. */
export const pkgFiles = ['rototaxis_core.js', 'rototaxis_core.d.ts', 'rototaxis_core_bg.wasm', 'rototaxis_core_scalar_bg.wasm'];

function walk(dir, out) {
  for (const name of readdirSync(dir).sort()) {
    const p = join(dir, name);
    if (statSync(p).isDirectory()) walk(p, out);
    else out.push(p);
  }
  return out;
}

/**
 * The files a browser build depends on: the crate's manifest, lock file and cargo config, its
 * library sources (the CLI in src/bin is not in the browser build) and the build script.
 */
export function sourceFiles() {
  const core = join(root, 'wasm-core');
  const lib = walk(join(core, 'src'), []).filter((p) => !relative(core, p).split(sep).includes('bin') && p.endsWith('.rs'));
  return [
    join(root, 'rust-toolchain.toml'),
    join(core, 'Cargo.toml'),
    join(core, 'Cargo.lock'),
    join(core, '.cargo', 'config.toml'),
    ...lib,
    join(root, 'scripts', 'build-wasm.mjs'),
  ].map((p) => relative(root, p).split(sep).join('/'));
}

/** SHA-256 over every source file's path and bytes, in a fixed order. */
export function sourceHash() {
  const h = createHash('sha256');
  for (const f of sourceFiles()) {
    h.update(`${f}\0`);
    // line endings do not change the build: hash them as LF so a Windows checkout agrees
    h.update(readFileSync(join(root, f), 'utf8').replace(/\r\n/g, '\n'));
    h.update('\0');
  }
  return h.digest('hex');
}

export function readStamp() {
  if (!existsSync(stampFile)) return null;
  try {
    return JSON.parse(readFileSync(stampFile, 'utf8'));
  } catch {
    return null;
  }
}

/** 'fresh': the committed build is from these sources; 'stale': it is not; 'missing': there is none. */
export function stampStatus() {
  if (!pkgFiles.every((f) => existsSync(join(pkgDir, f)))) return 'missing';
  const stamp = readStamp();
  if (!stamp) return 'missing';
  return stamp.sources_sha256 === sourceHash() ? 'fresh' : 'stale';
}

/** SHA-256 of each built file in `dir` (the committed build by default), for the stamp and for
 *  comparing a fresh build with the committed one. A missing file hashes as ''. */
export function builtHashes(dir = pkgDir) {
  return Object.fromEntries(
    pkgFiles.map((f) => [
      f,
      existsSync(join(dir, f))
        ? createHash('sha256')
            .update(readFileSync(join(dir, f)))
            .digest('hex')
        : '',
    ]),
  );
}
