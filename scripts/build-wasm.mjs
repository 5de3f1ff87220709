// Build the physics core for the browser: installs the wasm32 target and the pinned
// wasm-bindgen-cli when they are missing, then cargo build + wasm-bindgen --target web.
import { execFileSync, spawnSync } from 'node:child_process';
import { copyFileSync, existsSync, mkdirSync, readFileSync, rmSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const core = join(root, 'wasm-core');
const out = join(root, 'web', 'wasm', 'pkg');

// the wasm-bindgen crate pin in Cargo.toml is the CLI version we need
const cargoToml = readFileSync(join(core, 'Cargo.toml'), 'utf8');
const pinned = /wasm-bindgen = "=([0-9.]+)"/.exec(cargoToml)?.[1];
if (!pinned) throw new Error('wasm-core/Cargo.toml must pin wasm-bindgen with "=x.y.z"');

function run(cmd, args, opts = {}) {
  console.log(`$ ${cmd} ${args.join(' ')}`);
  execFileSync(cmd, args, { stdio: 'inherit', ...opts });
}

function output(cmd, args) {
  const r = spawnSync(cmd, args, { encoding: 'utf8' });
  return r.status === 0 ? r.stdout : '';
}

if (!output('rustup', ['target', 'list', '--installed']).split('\n').includes('wasm32-unknown-unknown')) {
  run('rustup', ['target', 'add', 'wasm32-unknown-unknown']);
}
if (!output('wasm-bindgen', ['--version']).includes(pinned)) {
  // --locked fails here (one locked dependency is not served); 3-5 min from source
  run('cargo', ['install', 'wasm-bindgen-cli', '--version', pinned, '--no-default-features']);
}
// Two builds of the same source: with simd128 (the default, .cargo/config.toml) and without, for
// browsers that lack it; the workers pick one at run time. Neither forms a fused multiply-add,
// so both give the same bits. One JS glue serves both: the build checks that they agree.
const builds = [
  { name: 'simd128', targetDir: join(core, 'target'), env: {} },
  { name: 'scalar', targetDir: join(core, 'target', 'wasm-scalar'), env: { RUSTFLAGS: '-C target-feature=-simd128' } },
];
const scratch = join(root, 'web', 'wasm', 'scalar-glue');
for (const b of builds) {
  run('cargo', ['build', '--lib', '--release', '--target', 'wasm32-unknown-unknown', '--target-dir', b.targetDir], { cwd: core, env: { ...process.env, ...b.env } });
  const wasm = join(b.targetDir, 'wasm32-unknown-unknown', 'release', 'rototaxis_core.wasm');
  if (!existsSync(wasm)) throw new Error(`missing ${wasm}`);
  const dir = b.name === 'simd128' ? out : scratch;
  mkdirSync(dir, { recursive: true });
  run('wasm-bindgen', ['--target', 'web', '--out-dir', dir, '--out-name', 'rototaxis_core', wasm]);
}
const glue = (dir) => readFileSync(join(dir, 'rototaxis_core.js'), 'utf8');
if (glue(out) !== glue(scratch)) throw new Error('the simd128 and scalar builds need different JS glue: one glue cannot load both');
copyFileSync(join(scratch, 'rototaxis_core_bg.wasm'), join(out, 'rototaxis_core_scalar_bg.wasm'));
rmSync(scratch, { recursive: true, force: true });
