// `npm run mutants`: mutation testing of the physics core (cargo-mutants) and of the page's state,
// URL codec and validation (Stryker with the Vitest runner). Too slow for CI: it runs one module
// (or one shard of a module) at a time and resumes, and at the end prints the score per module.
//
//   npm run mutants                          both, every module
//   npm run mutants -- rust                  every module of the core, one run each
//   npm run mutants -- rust overdamped       one module
//   npm run mutants -- rust classify --shard 2/4
//                                            one quarter of a module's mutants
//   npm run mutants -- rust --jobs 2         two mutants at once (each in its own copy of the
//                                            crate: about a quarter faster on two cores)
//   npm run mutants -- web                   the state modules (Stryker, incremental)
//   npm run mutants -- web --force --mutate web/src/state/url.ts
//                                            one module, every mutant again (after new tests)
//   npm run mutants -- rust classify --retest
//                                            only the module's survivors, every test of its
//                                            selection (after new tests: minutes, not the hour of
//                                            a whole run)
//   npm run mutants -- report                only the scores of what has run so far
//
// The core's settings (the test selection, the timeout, the equivalent mutants excluded with
// their reasons) are in wasm-core/.cargo/mutants.toml, so a bare `cargo mutants` uses them too.
// Each module's runs go to reports/mutants/rust-<module>[-<k>-of-<n>]/. A run is made with
// --iterate, which skips what an earlier run there caught or found unviable and retests the
// rest (a stopped run resumes where it stopped); the outcomes of each earlier run are kept beside
// it as outcomes-<i>.json and the score takes each mutant's newest outcome. Stryker keeps
// reports/mutants/stryker-incremental.json and retests only what changed. Delete reports/mutants/
// to start over. Stryker's equivalent mutants are disabled by `// Stryker disable` comments beside
// the code, each with its reason.
import { spawnSync } from 'node:child_process';
import { copyFileSync, existsSync, mkdirSync, readdirSync, readFileSync, statSync, utimesSync } from 'node:fs';
import { join } from 'node:path';

const OUT = 'reports/mutants';
/** The modules whose mutation score the project holds to a target (issue #19). */
const RUST_MODULES = ['models', 'params', 'overdamped', 'limit_cycles', 'integrate', 'classify'];
const RUST_TARGET = 0.9;
/**
 * The tests each module's mutants run (cargo runs them in this crate's order: the unit tests,
 * then the files by name, stopping at the first that fails). The exact results of physics.rs
 * and symmetry.rs, the parameter guard, the map's inputs, the noise ensembles, the no-panic
 * properties and the planes run in about 2 s. Left out for all: figure_commands (19 s: the figure CLI on every
 * figure, whose physics the files above hold at smaller sizes), cli (the CLI's arguments; it
 * would link the binary for every mutant) and ts_bindings (the TypeScript declarations). A
 * mutant only a left-out test would catch counts as missed: the scores are a lower bound.
 */
const CORE_TESTS = ['ensemble', 'map_inputs', 'no_panic', 'params_guard', 'physics', 'planes', 'symmetry'];
/**
 * The classifier's mutants that survive the core tests get a second pass with the maps' tests
 * too (convergence, early stopping, refinement: 10 s more, and cargo would run convergence
 * before physics.rs). Running them for every mutant made a classify mutant cost 8 s of tests
 * instead of 2 and a timeout 38 s instead of 10; most mutants die in the core tests.
 */
const SECOND_PASS = { classify: ['convergence', 'early_stopping', 'refinement'] };
function testSelection(files) {
  return ['--cargo-arg=--lib', ...files.map((f) => `--cargo-arg=--test=${f}`)];
}
/** A mutant's name as a regex that matches it alone (cargo-mutants' -F matches the names of --list). */
function exactly(name) {
  return `^${name.replace(/[^A-Za-z0-9_\s<>]/g, (c) => (c.charCodeAt(0) < 128 ? `\\${c}` : c))}$`;
}
const WEB_TARGET = 0.85;

function run(cmd, args, opts = {}) {
  console.log(`$ ${cmd} ${args.join(' ')}`);
  const r = spawnSync(cmd, args, { stdio: 'inherit', ...opts });
  return r.status ?? 1;
}

function hasCargoMutants() {
  return spawnSync('cargo', ['mutants', '--version'], { stdio: 'ignore' }).status === 0;
}

/** One module's runs, or one shard of them ([k, n], k from 0). */
function runDir(module, shard) {
  return join(OUT, shard ? `rust-${module}-${shard[0] + 1}-of-${shard[1]}` : `rust-${module}`);
}

/**
 * Keeps the last run's outcomes before the next run replaces them. The copy keeps the run's
 * time: the score orders outcome files by modification time, and a copy stamped now would
 * override the outcomes of any run (a --retest) made after that one.
 */
function keepLastOutcomes(dir) {
  const last = join(dir, 'mutants.out', 'outcomes.json');
  if (!existsSync(last)) return;
  const kept = readdirSync(dir).filter((f) => /^outcomes-\d+\.json$/.test(f)).length;
  const copy = join(dir, `outcomes-${kept + 1}.json`);
  copyFileSync(last, copy);
  const { atime, mtime } = statSync(last);
  utimesSync(copy, atime, mtime);
}

/** One cargo-mutants run over the crate (installing cargo-mutants first if it is missing). */
function cargoMutants(args, jobs, env = {}) {
  if (!hasCargoMutants()) {
    console.log('cargo-mutants is missing: installing it (cargo install cargo-mutants --locked), a few minutes once');
    if (run('cargo', ['install', 'cargo-mutants', '--locked']) !== 0) {
      console.error('npm run mutants cannot run: install cargo-mutants with `cargo install cargo-mutants --locked`.');
      process.exit(1);
    }
  }
  const status = run('cargo', ['mutants', '--dir', 'wasm-core', '--jobs', String(jobs), ...args], {
    env: { ...env, ...process.env, PROPTEST_CASES: '64' },
  });
  // exit codes: 0 all caught, 2 some missed, 3 some timed out; only others are failures
  if (![0, 2, 3].includes(status)) process.exit(status);
}

/** The source files of one module, as cargo-mutants' -f arguments. */
function moduleFiles(module) {
  return ['-f', `src/${module}.rs`, '-f', `src/${module}/*.rs`];
}

function rust(modules, shard, jobs) {
  for (const module of modules) {
    const dir = runDir(module, shard);
    mkdirSync(dir, { recursive: true });
    keepLastOutcomes(dir);
    const files = moduleFiles(module);
    const sharding = shard ? ['--shard', `${shard[0]}/${shard[1]}`, '--sharding', 'round-robin'] : [];
    // a mutant that breaks the integrator often makes a test crawl: 10 s at least (3× the
    // unmutated tests' time) before it counts as caught by timeout, not cargo-mutants' 20 s
    cargoMutants(['--iterate', '--output', dir, ...sharding, ...files, ...testSelection(CORE_TESTS)], jobs, {
      CARGO_MUTANTS_MINIMUM_TEST_TIMEOUT: '10',
    });
    const more = SECOND_PASS[module];
    if (!more) continue;
    // the survivors of this run, every one of them again with the longer tests (a fresh run in
    // its own directory, newer than the first pass, so its outcome is the one the score takes)
    const out = JSON.parse(readFileSync(join(dir, 'mutants.out', 'outcomes.json'), 'utf8'));
    const survivors = out.outcomes.filter((o) => o.summary === 'MissedMutant').map((o) => o.scenario.Mutant.name);
    console.log(`${survivors.length} survivors of the core tests: again with ${more.join(', ')}`);
    if (survivors.length === 0) continue;
    const second = `${dir}-maps`;
    mkdirSync(second, { recursive: true });
    keepLastOutcomes(second);
    cargoMutants(['--output', second, ...files, ...survivors.flatMap((n) => ['-F', exactly(n)]), ...testSelection([...CORE_TESTS, ...more])], jobs);
  }
}

/** Each module's survivors (the newest outcome of each mutant of the source as it stands), run
 *  again with the module's whole test selection into rust-<module>-retest/. */
function retest(modules, jobs) {
  const scores = rustScores();
  for (const module of modules) {
    const survivors = scores.get(module)?.survivors ?? [];
    console.log(`${module}: ${survivors.length} survivors to test again`);
    if (survivors.length === 0) continue;
    const dir = join(OUT, `rust-${module}-retest`);
    mkdirSync(dir, { recursive: true });
    keepLastOutcomes(dir);
    const tests = [...CORE_TESTS, ...(SECOND_PASS[module] ?? [])];
    cargoMutants(['--output', dir, ...moduleFiles(module), ...survivors.flatMap((n) => ['-F', exactly(n)]), ...testSelection(tests)], jobs);
  }
}

/** Stryker; `--force` reruns every mutant (the incremental file reuses a survivor's result even
 *  after a new test file covers it), `--mutate FILE` one module. */
function web(extra) {
  const status = run('npx', ['stryker', 'run', 'stryker.config.mjs', ...extra]);
  if (status !== 0) process.exit(status);
}

/** The mutants of the modules as the source stands now (names as cargo-mutants writes them). */
function currentMutants() {
  const files = RUST_MODULES.flatMap(moduleFiles);
  const r = spawnSync('cargo', ['mutants', '--dir', 'wasm-core', '--list', ...files], { encoding: 'utf8' });
  if (r.status !== 0) return null;
  return r.stdout.split('\n').filter((line) => line.trim() !== '');
}

/** Every run's outcomes, oldest first: the earlier runs kept as outcomes-<i>.json and the last. */
function outcomeFiles() {
  const files = [];
  for (const d of readdirSync(OUT).filter((x) => x.startsWith('rust-'))) {
    const dir = join(OUT, d);
    if (!statSync(dir).isDirectory()) continue;
    for (const f of readdirSync(dir).filter((f) => /^outcomes-\d+\.json$/.test(f))) files.push(join(dir, f));
    files.push(join(dir, 'mutants.out', 'outcomes.json'));
  }
  return files.filter(existsSync).sort((a, b) => statSync(a).mtimeMs - statSync(b).mtimeMs);
}

/**
 * Caught / (caught + missed + timed out) per module, unviable mutants left out. Each mutant of
 * the source as it stands takes its newest outcome; a mutant of an older source (its line has
 * changed) no longer counts, and one no run has tested yet is counted as untested.
 */
function rustScores() {
  const byModule = new Map();
  if (!existsSync(OUT)) return byModule;
  const newest = new Map();
  const first = new Map();
  for (const file of outcomeFiles()) {
    for (const o of JSON.parse(readFileSync(file, 'utf8')).outcomes ?? []) {
      const mutant = o.scenario?.Mutant;
      if (!mutant) continue;
      newest.set(mutant.name, o.summary);
      if (!first.has(mutant.name)) first.set(mutant.name, o.summary);
    }
  }
  if (newest.size === 0) return byModule;
  const names = currentMutants() ?? [...newest.keys()];
  for (const name of names) {
    const module = name.replace(/^src\//, '').split(/[/.:]/)[0];
    const s = byModule.get(module) ?? { caught: 0, missed: 0, timeout: 0, unviable: 0, untested: 0, missedFirst: 0, survivors: [] };
    const summary = newest.get(name);
    if (first.get(name) === 'MissedMutant') s.missedFirst++;
    if (summary === 'CaughtMutant') s.caught++;
    else if (summary === 'MissedMutant') {
      s.missed++;
      s.survivors.push(name);
    } else if (summary === 'Timeout') s.timeout++;
    else if (summary === 'Unviable') s.unviable++;
    else s.untested++;
    byModule.set(module, s);
  }
  return byModule;
}

function webScores() {
  const file = join(OUT, 'stryker.json');
  const byFile = new Map();
  if (!existsSync(file)) return byFile;
  const report = JSON.parse(readFileSync(file, 'utf8'));
  for (const [path, f] of Object.entries(report.files ?? {})) {
    const s = { caught: 0, missed: 0, timeout: 0, unviable: 0, survivors: [] };
    for (const m of f.mutants) {
      if (m.status === 'Killed') s.caught++;
      else if (m.status === 'Timeout') s.timeout++;
      else if (m.status === 'Survived' || m.status === 'NoCoverage') {
        s.missed++;
        s.survivors.push(`${path}:${m.location.start.line} ${m.mutatorName}: ${m.replacement ?? ''}`);
      } else s.unviable++;
    }
    byFile.set(path, s);
  }
  return byFile;
}

function report() {
  let ok = true;
  const show = (title, scores, target) => {
    if (scores.size === 0) return;
    console.log(`\n${title} (target ${target * 100} %)`);
    for (const [name, s] of [...scores].sort()) {
      const tested = s.caught + s.missed + s.timeout;
      const score = tested ? (s.caught + s.timeout) / tested : 1;
      console.log(
        `  ${name.padEnd(36)} ${tested ? `${(score * 100).toFixed(1).padStart(5)} %` : '   none'}  caught ${s.caught}, missed ${s.missed}, timeout ${s.timeout}, unviable ${s.unviable}${s.untested ? `, not yet tested ${s.untested}` : ''}${s.missedFirst !== undefined && s.missedFirst !== s.missed ? ` (first run: ${(((tested - s.missedFirst) / tested) * 100).toFixed(1)} %)` : ''}`,
      );
      for (const v of s.survivors.slice(0, 20)) console.log(`      survived: ${v}`);
    }
    const all = [...scores.values()].reduce((a, s) => ({ c: a.c + s.caught + s.timeout, t: a.t + s.caught + s.missed + s.timeout }), { c: 0, t: 0 });
    const total = all.t ? all.c / all.t : 1;
    console.log(`  ${'all'.padEnd(36)} ${(total * 100).toFixed(1).padStart(5)} %`);
    if (total < target) ok = false;
  };
  show('cargo-mutants, wasm-core', rustScores(), RUST_TARGET);
  show('Stryker, web/src/state', webScores(), WEB_TARGET);
  return ok;
}

const args = process.argv.slice(2);
const what = args.find((a) => ['rust', 'web', 'all', 'report'].includes(a)) ?? 'all';
const shardAt = args.indexOf('--shard');
const shard = shardAt >= 0 ? args[shardAt + 1].split('/').map(Number) : null;
if (shard) {
  if (!(shard.length === 2 && Number.isInteger(shard[0]) && Number.isInteger(shard[1]) && shard[0] >= 1 && shard[0] <= shard[1])) {
    console.error(`--shard ${args[shardAt + 1]}: give k/n with 1 ≤ k ≤ n, such as 2/4`);
    process.exit(1);
  }
  shard[0] -= 1; // the command line counts shards from 1, cargo-mutants from 0
}
const jobsAt = args.indexOf('--jobs');
const jobs = jobsAt >= 0 ? Number(args[jobsAt + 1]) : 1;
if (!(Number.isInteger(jobs) && jobs >= 1 && jobs <= 16)) {
  console.error(`--jobs ${args[jobsAt + 1]}: give a whole number of parallel mutants from 1 to 16`);
  process.exit(1);
}
const named = args.filter((a) => RUST_MODULES.includes(a));
const unknown =
  what === 'rust' ? args.filter((a, i) => !a.startsWith('-') && a !== 'rust' && !['--shard', '--jobs'].includes(args[i - 1]) && !named.includes(a)) : [];
if (unknown.length > 0) {
  console.error(`${unknown.join(', ')}: not a module of the core; give one of ${RUST_MODULES.join(', ')}`);
  process.exit(1);
}
if (what === 'rust' && args.includes('--retest')) retest(named.length > 0 ? named : RUST_MODULES, jobs);
else if (what === 'rust' || what === 'all') rust(named.length > 0 ? named : RUST_MODULES, shard, jobs);
const mutateAt = args.indexOf('--mutate');
const strykerArgs = [...(args.includes('--force') ? ['--force'] : []), ...(mutateAt >= 0 ? ['--mutate', args[mutateAt + 1]] : [])];
if (what === 'web' || what === 'all') web(strykerArgs);
process.exit(report() ? 0 : 2);
