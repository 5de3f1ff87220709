// What `npm test` and `npm start` need on this machine, and what to do when a piece is missing:
// install it when we can (root with apt, rustup, cargo), else stop with one line that names the
// command to run. `plan()` is the decision alone (unit-tested); `ensure()` gathers the facts and
// carries it out.
import { spawnSync } from 'node:child_process';
import { accessSync, constants, existsSync, readFileSync, symlinkSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');

export const DEFAULT_CHROMIUM = '/usr/bin/chromium';

/** The wasm-bindgen version pinned in wasm-core/Cargo.toml (the CLI must equal it). */
export function pinnedWasmBindgen() {
  const toml = readFileSync(join(root, 'wasm-core', 'Cargo.toml'), 'utf8');
  const v = /wasm-bindgen = "=([0-9.]+)"/.exec(toml)?.[1];
  if (!v) throw new Error('wasm-core/Cargo.toml must pin wasm-bindgen with "=x.y.z"');
  return v;
}

/**
 * Decide, from the facts of this machine, what each requirement needs.
 * facts: { need: string[], nodeModules, cargo, clippy, rustfmt, wasmTarget, rustup, wasmBindgen
 *   (installed version or null), pinned, chromium: { path, fromEnv, exists }, isRoot, aptGet
 *   (the apt-get command, or null when there is none) }
 * Returns one step per needed requirement: { what, action: 'ok' | 'run' | 'stop', commands?, line? }.
 */
export function plan(facts) {
  const steps = [];
  const want = new Set(facts.need);
  if (want.has('node_modules')) {
    steps.push(
      facts.nodeModules
        ? { what: 'node_modules', action: 'ok' }
        : { what: 'node_modules', action: 'run', commands: [['npm', 'ci', '--no-audit', '--no-fund']] },
    );
  }
  const rust = ['wasm32', 'wasm-bindgen', 'clippy', 'rustfmt', 'cargo'].some((w) => want.has(w));
  if (rust && !facts.cargo) {
    steps.push({ what: 'cargo', action: 'stop', line: 'Rust is missing: install it with rustup (https://rustup.rs), then run the command again.' });
    return steps;
  }
  if (want.has('cargo')) steps.push({ what: 'cargo', action: 'ok' });
  for (const tool of ['clippy', 'rustfmt']) {
    if (!want.has(tool)) continue;
    steps.push(
      facts[tool]
        ? { what: tool, action: 'ok' }
        : { what: tool, action: 'stop', line: `cargo ${tool === 'clippy' ? 'clippy' : 'fmt'} is missing: run \`rustup component add ${tool}\`.` },
    );
  }
  if (want.has('wasm32')) {
    if (facts.wasmTarget) steps.push({ what: 'wasm32', action: 'ok' });
    else if (facts.rustup) steps.push({ what: 'wasm32', action: 'run', commands: [['rustup', 'target', 'add', 'wasm32-unknown-unknown']] });
    else
      steps.push({
        what: 'wasm32',
        action: 'stop',
        line: 'the wasm32-unknown-unknown target is missing and rustup is not here: install the target for your Rust toolchain.',
      });
  }
  if (want.has('wasm-bindgen')) {
    // --locked fails here (one locked dependency is not served); 3-5 min from source
    if (facts.wasmBindgen === facts.pinned) steps.push({ what: 'wasm-bindgen', action: 'ok' });
    else
      steps.push({
        what: 'wasm-bindgen',
        action: 'run',
        commands: [['cargo', 'install', 'wasm-bindgen-cli', '--version', facts.pinned, '--no-default-features']],
      });
  }
  if (want.has('chromium')) steps.push(chromiumStep(facts));
  return steps;
}

function chromiumStep(facts) {
  const { path, exists } = facts.chromium;
  if (exists) return { what: 'chromium', action: 'ok' };
  if (facts.isRoot && facts.aptGet) {
    return {
      what: 'chromium',
      action: 'run',
      commands: [
        [facts.aptGet, 'update'],
        [facts.aptGet, 'install', '-y', 'chromium'],
      ],
    };
  }
  const how = facts.aptGet ? 'run `sudo apt-get install -y chromium`' : 'install Chromium with your package manager';
  return { what: 'chromium', action: 'stop', line: `Chromium is missing at ${path}: ${how}, or set CHROMIUM_PATH to a Chromium binary.` };
}

function ran(cmd, args) {
  const r = spawnSync(cmd, args, { encoding: 'utf8' });
  return r.status === 0 ? r.stdout : null;
}

function executable(path) {
  try {
    accessSync(path, constants.X_OK);
    return true;
  } catch {
    return false;
  }
}

/** The Chromium the browser tests launch: CHROMIUM_PATH, else Debian's. */
export function chromiumPath(env = process.env) {
  return env.CHROMIUM_PATH || DEFAULT_CHROMIUM;
}

/** The apt-get to use (ROTOTAXIS_APT_GET overrides it for tests; empty: none). */
function aptGet(env) {
  if (env.ROTOTAXIS_APT_GET !== undefined) return env.ROTOTAXIS_APT_GET || null;
  return ran('sh', ['-c', 'command -v apt-get']) ? 'apt-get' : null;
}

/** The Rust release rust-toolchain.toml pins ("1.95.0"), or null without one. */
export function pinnedToolchain(text = readIfThere(join(root, 'rust-toolchain.toml'))) {
  return /^\s*channel\s*=\s*"([^"]+)"/m.exec(text ?? '')?.[1] ?? null;
}

function readIfThere(path) {
  return existsSync(path) ? readFileSync(path, 'utf8') : null;
}

/**
 * rustup runs the toolchain rust-toolchain.toml pins. Where it is not installed under its own
 * name but the default (stable) toolchain is that release, it is linked to it (rustup's download
 * server may be out of reach: nothing is fetched); else stop with the command that installs it.
 */
function ensurePinnedToolchain(env) {
  const channel = pinnedToolchain();
  if (!channel || ran('rustup', ['--version']) === null) return;
  const quiet = { ...env, RUSTUP_AUTO_INSTALL: '0' };
  const list = spawnSync('rustup', ['toolchain', 'list'], { encoding: 'utf8', env: quiet }).stdout ?? '';
  if (list.split('\n').some((l) => l.startsWith(`${channel}-`))) return;
  const stable = spawnSync('rustc', ['+stable', '-vV'], { encoding: 'utf8', env: quiet }).stdout ?? '';
  const host = /^host: (\S+)/m.exec(stable)?.[1];
  const home = (spawnSync('rustup', ['show', 'home'], { encoding: 'utf8', env: quiet }).stdout ?? '').trim();
  if (host && home && stable.includes(`release: ${channel}\n`)) {
    const to = join(home, 'toolchains', `${channel}-${host}`);
    console.log(`$ ln -s ${join(home, 'toolchains', `stable-${host}`)} ${to}   (rust-toolchain.toml pins ${channel}, the installed stable)`);
    symlinkSync(join(home, 'toolchains', `stable-${host}`), to);
    return;
  }
  console.error(
    `\nnpm test cannot run: Rust ${channel} (rust-toolchain.toml) is missing: run \`rustup toolchain install ${channel} --component clippy rustfmt --target wasm32-unknown-unknown\`.`,
  );
  process.exit(1);
}

/** Gather the facts `plan` decides on. */
export function facts(need, env = process.env) {
  const cargo = ran('cargo', ['--version']) !== null;
  const path = chromiumPath(env);
  return {
    need,
    nodeModules: existsSync(join(root, 'node_modules', '.package-lock.json')),
    cargo,
    clippy: cargo && need.includes('clippy') && ran('cargo', ['clippy', '--version']) !== null,
    rustfmt: cargo && need.includes('rustfmt') && ran('cargo', ['fmt', '--version']) !== null,
    rustup: ran('rustup', ['--version']) !== null,
    wasmTarget: (ran('rustup', ['target', 'list', '--installed']) ?? '').split('\n').includes('wasm32-unknown-unknown'),
    wasmBindgen: /wasm-bindgen ([0-9.]+)/.exec(ran('wasm-bindgen', ['--version']) ?? '')?.[1] ?? null,
    pinned: pinnedWasmBindgen(),
    chromium: { path, exists: executable(path) },
    isRoot: typeof process.getuid === 'function' && process.getuid() === 0,
    aptGet: aptGet(env),
  };
}

/**
 * Make sure every requirement in `need` is met: install what can be installed, else print one
 * line and exit(1). Returns the environment the tests should run with.
 */
export function ensure(need, env = process.env) {
  if (need.some((w) => ['cargo', 'clippy', 'rustfmt', 'wasm32', 'wasm-bindgen'].includes(w))) ensurePinnedToolchain(env);
  const steps = plan(facts(need, env));
  const out = { ...env };
  for (const s of steps) {
    if (s.action === 'stop') {
      console.error(`\nnpm test cannot run: ${s.line}`);
      process.exit(1);
    }
    if (s.action !== 'run') continue;
    for (const [cmd, ...args] of s.commands) {
      console.log(`$ ${cmd} ${args.join(' ')}`);
      const r = spawnSync(cmd, args, { stdio: 'inherit', cwd: root, env: { ...env, DEBIAN_FRONTEND: 'noninteractive' } });
      if (r.status !== 0) {
        console.error(`\n${s.what}: \`${cmd} ${args.join(' ')}\` failed (exit ${r.status ?? r.signal}); run it by hand and try again.`);
        process.exit(1);
      }
    }
    if (s.what === 'chromium') {
      // apt installs Debian's chromium; a CHROMIUM_PATH that is still missing falls back to it
      const path = chromiumPath(env);
      if (!executable(path)) {
        if (!executable(DEFAULT_CHROMIUM)) {
          console.error(`\nChromium is still missing at ${path} after apt-get: set CHROMIUM_PATH to a Chromium binary.`);
          process.exit(1);
        }
        out.CHROMIUM_PATH = DEFAULT_CHROMIUM;
      }
    }
  }
  return out;
}

// `node scripts/requirements.mjs chromium wasm32 …`: ensure those alone (used by the tests of
// this module, and handy by hand); prints the Chromium the tests would launch.
if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  const env = ensure(process.argv.slice(2));
  console.log(`requirements met; Chromium: ${chromiumPath(env)}`);
}
