// Build the physics core for the browser: installs the wasm32 target and the pinned
// wasm-bindgen-cli when they are missing, then cargo build + wasm-bindgen --target web.
import { execFileSync, spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync } from 'node:fs';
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
run('cargo', ['build', '--lib', '--release', '--target', 'wasm32-unknown-unknown'], { cwd: core });
mkdirSync(out, { recursive: true });
const wasm = join(core, 'target', 'wasm32-unknown-unknown', 'release', 'rototaxis_core.wasm');
if (!existsSync(wasm)) throw new Error(`missing ${wasm}`);
run('wasm-bindgen', ['--target', 'web', '--out-dir', out, '--out-name', 'rototaxis_core', wasm]);
