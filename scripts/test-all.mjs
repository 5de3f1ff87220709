// `npm test`: everything, in order — what the tests need (installed when missing, see
// scripts/requirements.mjs), the committed WASM stamp, a fresh WASM build from source into a
// scratch directory compared with the committed one bit for bit, cargo
// tests, clippy and rustfmt, the TypeScript type checks and lint, Vitest unit tests (including
// WASM against the native CLI), the production build and the browser tests in headless Chromium.
// It writes no tracked file (checked last). Ends with one line: `all: N passed, N failed`.
import { spawn, spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, rmSync } from 'node:fs';
import { join } from 'node:path';
import { ensure } from './requirements.mjs';

// before any test: node_modules, Rust's wasm32 target and tools, wasm-bindgen-cli, Chromium
const env = ensure(['node_modules', 'cargo', 'clippy', 'rustfmt', 'wasm32', 'wasm-bindgen', 'chromium']);

const results = [];

/** `git status --porcelain` of the tracked files, or null outside a git checkout. */
function trackedChanges() {
  const r = spawnSync('git', ['status', '--porcelain', '--untracked-files=no'], { encoding: 'utf8' });
  return r.status === 0 ? r.stdout : null;
}
const trackedBefore = trackedChanges();

function run(name, cmd, args, opts = {}) {
  return new Promise((resolve) => {
    console.log(`\n=== ${name}: ${cmd} ${args.join(' ')}`);
    const child = spawn(cmd, args, { stdio: ['ignore', 'pipe', 'pipe'], env, ...opts });
    let out = '';
    child.stdout.on('data', (d) => {
      out += d;
      process.stdout.write(d);
    });
    child.stderr.on('data', (d) => {
      out += d;
      process.stderr.write(d);
    });
    child.on('close', (code) => resolve({ code: code ?? 1, out }));
    child.on('error', (e) => resolve({ code: 1, out: String(e) }));
  });
}

/** A step that is one check: passed or failed. */
async function check(name, cmd, args, opts) {
  const r = await run(name, cmd, args, opts);
  results.push({ name, passed: r.code === 0 ? 1 : 0, failed: r.code === 0 ? 0 : 1 });
  return r.code === 0;
}

async function cargoTests() {
  // --features ts: also the check that the generated TypeScript wire types are up to date
  const r = await run('cargo test', 'cargo', ['test', '--features', 'ts', '--color', 'never'], { cwd: 'wasm-core', env: FRESH_BUILD });
  let passed = 0;
  let failed = 0;
  for (const m of r.out.matchAll(/test result: \w+\. (\d+) passed; (\d+) failed/g)) {
    passed += Number(m[1]);
    failed += Number(m[2]);
  }
  if (r.code !== 0 && failed === 0) failed = 1; // a build error
  results.push({ name: 'cargo test', passed, failed });
}

async function vitest(name, config) {
  mkdirSync('test-results', { recursive: true });
  const json = join('test-results', `${name.replace(/\W+/g, '-')}.json`);
  rmSync(json, { force: true });
  const args = ['vitest', 'run', '--reporter=default', '--reporter=json', `--outputFile.json=${json}`];
  if (config) args.push('-c', config);
  const r = await run(name, 'npx', args);
  let passed = 0;
  let failed = 0;
  const failures = [];
  const retried = [];
  if (existsSync(json)) {
    const report = JSON.parse(readFileSync(json, 'utf8'));
    passed = report.numPassedTests;
    failed = report.numFailedTests + (report.numRuntimeErrorTestSuites ?? 0);
    failures.push(...failedTests(report));
    retried.push(...retriedTests(report));
  }
  if (r.code !== 0 && failed === 0) failed = 1;
  results.push({ name, passed, failed, failures, retried });
}

/** Each failed test of a Vitest JSON report as `file › test: first line of the message`. */
function failedTests(report) {
  const lines = [];
  for (const file of report.testResults ?? []) {
    const where = file.name.replace(`${process.cwd()}/`, '');
    if (file.status === 'failed' && !(file.assertionResults ?? []).some((a) => a.status === 'failed')) {
      lines.push(`${where}: ${firstLine(file.message)}`);
    }
    for (const a of file.assertionResults ?? []) {
      if (a.status === 'failed') lines.push(`${where} › ${a.fullName ?? a.title}: ${firstLine(a.failureMessages?.[0])}`);
    }
  }
  return lines;
}

/** Tests that passed only on their retry (the browser tests retry once, vitest.e2e.config.ts):
 *  said by name in the summary, so a flaky test is seen and mended, not hidden. */
function retriedTests(report) {
  const lines = [];
  for (const file of report.testResults ?? []) {
    const where = file.name.replace(`${process.cwd()}/`, '');
    for (const a of file.assertionResults ?? []) {
      if (a.status === 'passed' && a.failureMessages?.length) lines.push(`${where} › ${a.fullName ?? a.title}: ${firstLine(a.failureMessages[0])}`);
    }
  }
  return lines;
}

function firstLine(text) {
  return (
    String(text ?? '')
      .split('\n')
      .find((l) => l.trim()) ?? ''
  );
}

// the committed build (what `npm start` serves without Rust) must come from these sources: its
// stamp, then a build from source beside it that must be the same bits; the tests then run on it
await check('committed WASM stamp matches the Rust sources', 'node', ['scripts/build-wasm.mjs', '--check']);
const built =
  (await check('a build from source is the committed WASM, bit for bit', 'node', ['scripts/build-wasm.mjs', '--verify'])) &&
  (await check('build wasm with test hooks', 'node', ['scripts/build-wasm.mjs', '--test-hooks']));
// CI builds from nothing: incremental compilation's bookkeeping only costs there (12 s of the
// test build's 2m50 on two cores)
const FRESH_BUILD = { ...env, CARGO_INCREMENTAL: '0' };
// the CLI the tests run, without the release profile's link-time optimisation (40 s less on two
// cores): the same bits, since no optimisation contracts or reorders floating point
const CLI_FOR_TESTS = { ...env, CARGO_PROFILE_RELEASE_LTO: 'false', CARGO_PROFILE_RELEASE_CODEGEN_UNITS: '16' };
if (built) await check('build native CLI', 'cargo', ['build', '--release', '--bin', 'rototaxis'], { cwd: 'wasm-core', env: CLI_FOR_TESTS });
await cargoTests();
await check('cargo fmt --check', 'cargo', ['fmt', '--check'], { cwd: 'wasm-core' });
await check('cargo clippy -D warnings', 'cargo', ['clippy', '--all-targets', '--features', 'ts', '--color', 'never', '--', '-D', 'warnings'], {
  cwd: 'wasm-core',
  env: FRESH_BUILD,
});
if (built) {
  await check('typecheck page', 'npx', ['tsc', '-p', 'web/tsconfig.json', '--noEmit']);
  await check('typecheck worker', 'npx', ['tsc', '-p', 'web/src/worker/tsconfig.json', '--noEmit']);
  await check('typecheck tests', 'npx', ['tsc', '-p', 'tests/tsconfig.json', '--noEmit']);
  await check('biome check (lint and format)', 'npx', ['biome', 'check', '--error-on-warnings']);
  await check('dependency rules (.dependency-cruiser.cjs)', 'npx', ['depcruise', 'web/src', '--config', '.dependency-cruiser.cjs']);
  await vitest('unit tests');
  const site = await check('vite build', 'npx', ['vite', 'build']);
  const offline = site && (await check('vite build (offline, one file)', 'npx', ['vite', 'build', '-c', 'vite.offline.config.ts']));
  const testBuild = offline && (await check('vite build --mode test (with test hooks)', 'npx', ['vite', 'build', '--mode', 'test']));
  if (testBuild) await vitest('browser tests', 'vitest.e2e.config.ts');
}

// the tests wrote no tracked file (their builds and reports go to ignored directories)
if (trackedBefore !== null) {
  const after = trackedChanges();
  const wrote = after === trackedBefore;
  if (!wrote) console.log(`\n=== npm test changed tracked files:\n${after}`);
  results.push({ name: 'npm test wrote no tracked file', passed: wrote ? 1 : 0, failed: wrote ? 0 : 1 });
}

console.log('\n=== summary');
let passed = 0;
let failed = 0;
for (const r of results) {
  console.log(`${r.failed ? 'FAIL' : 'ok  '} ${r.name}: ${r.passed} passed, ${r.failed} failed`);
  // the failed tests by name, so that the tail of a CI log says which and why
  for (const f of r.failures ?? []) console.log(`       ✗ ${f.slice(0, 300)}`);
  for (const f of r.retried ?? []) console.log(`       ⚠ passed on its retry: ${f.slice(0, 300)}`);
  passed += r.passed;
  failed += r.failed;
}
console.log(`all: ${passed} passed, ${failed} failed`);
process.exit(failed === 0 && passed > 0 ? 0 : 1);
