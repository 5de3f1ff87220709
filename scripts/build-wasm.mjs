// Build the physics core for the browser: cargo build + wasm-bindgen --target web, twice (with and
// without simd128), into web/wasm/pkg/, and stamp the build with the hash of its Rust sources.
//
// The build is committed (as Squoosh commits its codecs), so Node alone starts the page:
//   node scripts/build-wasm.mjs              rebuild and restamp (needs Rust; installs the
//                                            wasm32 target and the pinned wasm-bindgen-cli)
//   node scripts/build-wasm.mjs --if-stale   rebuild only when the stamp does not match the
//                                            sources (npm start, npm run build)
//   node scripts/build-wasm.mjs --check      exit 1 when the committed stamp does not match
//                                            the sources, or the committed files their hashes
//   node scripts/build-wasm.mjs --verify     build from source into a scratch directory
//                                            (wasm-core/target/pkg-verify) and exit 1 unless
//                                            its files are the committed ones, bit for bit
//                                            (npm test: it writes no tracked file)
//   node scripts/build-wasm.mjs --test-hooks the browser tests' build, with the core's
//                                            test-hooks feature, into web/wasm/pkg-test/
//                                            (not tracked)
import { execFileSync, spawnSync } from 'node:child_process';
import { copyFileSync, existsSync, mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { ensure } from './requirements.mjs';
import { builtHashes, pkgDir, pkgFiles, readStamp, root, sourceHash, stampFile, stampStatus } from './wasm-stamp.mjs';

const core = join(root, 'wasm-core');
const mode = process.argv[2] ?? '';

/** The committed files whose bytes are not the ones the stamp names. */
function tamperedFiles() {
  const stamp = readStamp();
  const now = builtHashes();
  return pkgFiles.filter((f) => stamp?.files_sha256?.[f] !== now[f]);
}

if (mode === '--check') {
  const status = stampStatus();
  if (status === 'fresh') {
    const bad = tamperedFiles();
    if (bad.length) {
      console.error(`web/wasm/pkg: ${bad.join(', ')} differ from the hashes in STAMP.json: run \`npm run build:wasm\` and commit web/wasm/pkg.`);
      process.exit(1);
    }
    console.log('web/wasm/pkg: the committed WASM build matches the Rust sources and its stamp');
    process.exit(0);
  }
  console.error(
    `web/wasm/pkg: the committed WASM build is ${status === 'stale' ? 'stale (its stamp does not match the Rust sources)' : 'missing'}: run \`npm run build:wasm\` and commit web/wasm/pkg.`,
  );
  process.exit(1);
}

const hasCargo = spawnSync('cargo', ['--version']).status === 0;
if (mode === '--if-stale') {
  const status = stampStatus();
  if (status === 'fresh') {
    console.log('web/wasm/pkg: the committed WASM build matches the Rust sources (no Rust needed)');
    process.exit(0);
  }
  if (!hasCargo) {
    if (status === 'missing') {
      console.error('web/wasm/pkg is missing and Rust is not installed: install Rust (rustup) or restore web/wasm/pkg from git.');
      process.exit(1);
    }
    console.warn('web/wasm/pkg: the Rust sources changed since the committed build, and Rust is not installed: the committed build is used.');
    process.exit(0);
  }
}

function run(cmd, args, opts = {}) {
  console.log(`$ ${cmd} ${args.join(' ')}`);
  execFileSync(cmd, args, { stdio: 'inherit', ...opts });
}

ensure(['wasm32', 'wasm-bindgen']);

// Two builds of the same source: with simd128 and without, for browsers that lack it; the
// workers pick one at run time. Neither forms a fused multiply-add, so both give the same bits.
// One JS glue serves both: the build checks that they agree. --remap-path-prefix keeps the
// machine's paths out of the binaries, so a build is the same wherever the repository is cloned
// (CARGO_ENCODED_RUSTFLAGS: one flag per \x1f-separated field, so paths may hold spaces).
const cargoHome = process.env.CARGO_HOME ?? join(process.env.HOME ?? '', '.cargo');
const flags = (simd) =>
  ['-C', `target-feature=${simd}simd128`, `--remap-path-prefix=${root}=/rototaxis`, `--remap-path-prefix=${cargoHome}=/cargo`].join('\x1f');

/** Build both into `dir`; `testHooks`: with the core's test-hooks feature (the test build). */
function buildInto(dir, testHooks) {
  const suffix = testHooks ? '-test' : '';
  const builds = [
    { name: 'simd128', targetDir: join(core, 'target', `wasm${suffix}`), rustflags: flags('+') },
    { name: 'scalar', targetDir: join(core, 'target', `wasm-scalar${suffix}`), rustflags: flags('-') },
  ];
  const scratch = join(core, 'target', `scalar-glue${suffix}`);
  for (const b of builds) {
    const features = testHooks ? ['--features', 'test-hooks'] : [];
    // the test build skips link-time optimisation (Cargo.toml, profile wasm-test): same bits, a
    // quarter of the build time
    const profile = testHooks ? ['--profile', 'wasm-test'] : ['--release'];
    run('cargo', ['build', '--lib', ...profile, '--target', 'wasm32-unknown-unknown', '--target-dir', b.targetDir, ...features], {
      cwd: core,
      env: { ...process.env, RUSTFLAGS: undefined, CARGO_ENCODED_RUSTFLAGS: b.rustflags },
    });
    const wasm = join(b.targetDir, 'wasm32-unknown-unknown', testHooks ? 'wasm-test' : 'release', 'rototaxis_core.wasm');
    if (!existsSync(wasm)) throw new Error(`missing ${wasm}`);
    const out = b.name === 'simd128' ? dir : scratch;
    mkdirSync(out, { recursive: true });
    run('wasm-bindgen', ['--target', 'web', '--out-dir', out, '--out-name', 'rototaxis_core', wasm]);
  }
  const glue = (d) => readFileSync(join(d, 'rototaxis_core.js'), 'utf8');
  if (glue(dir) !== glue(scratch)) throw new Error('the simd128 and scalar builds need different JS glue: one glue cannot load both');
  copyFileSync(join(scratch, 'rototaxis_core_bg.wasm'), join(dir, 'rototaxis_core_scalar_bg.wasm'));
  rmSync(scratch, { recursive: true, force: true });
  // wasm-bindgen writes these for bundlers and npm; the page needs neither
  for (const f of ['rototaxis_core_bg.wasm.d.ts', 'package.json', '.gitignore']) rmSync(join(dir, f), { force: true });
}

if (mode === '--verify') {
  // a build from source beside the committed one, never over it
  const scratch = join(core, 'target', 'pkg-verify');
  rmSync(scratch, { recursive: true, force: true });
  buildInto(scratch, false);
  const stamp = readStamp();
  const fresh = builtHashes(scratch);
  const differ = pkgFiles.filter((f) => fresh[f] !== stamp?.files_sha256?.[f]);
  if (differ.length) {
    console.error(
      `a build from these sources differs from the committed web/wasm/pkg in ${differ.join(', ')} (its STAMP.json files_sha256): run \`npm run build:wasm\` and commit web/wasm/pkg (with the pinned toolchain, rust-toolchain.toml).`,
    );
    process.exit(1);
  }
  const tampered = tamperedFiles();
  if (tampered.length) {
    console.error(`web/wasm/pkg: ${tampered.join(', ')} differ from STAMP.json: run \`npm run build:wasm\` and commit web/wasm/pkg.`);
    process.exit(1);
  }
  console.log(`web/wasm/pkg: a build from source (${scratch}) is the committed one, bit for bit`);
  process.exit(0);
}

if (mode === '--test-hooks') {
  // the browser tests' build (not committed): web/wasm/pkg-test, loaded by `vite build --mode test`
  buildInto(join(root, 'web', 'wasm', 'pkg-test'), true);
  process.exit(0);
}
buildInto(pkgDir, false);

const rustc = spawnSync('rustc', ['--version'], { encoding: 'utf8' }).stdout.trim();
const stamp = { sources_sha256: sourceHash(), rustc, files_sha256: builtHashes(), how: 'npm run build:wasm (scripts/build-wasm.mjs)' };
writeFileSync(stampFile, `${JSON.stringify(stamp, null, 2)}\n`);
console.log(`web/wasm/pkg stamped: sources ${stamp.sources_sha256.slice(0, 12)}… (${rustc})`);
