// `npm run mutants`: mutation testing of the physics core (cargo-mutants) and of the page's state,
// URL codec and validation (Stryker with the Vitest runner). Too slow for CI: it runs in shards
// and resumes, so it can be stopped and started again; at the end it prints the score per module.
//
//   npm run mutants                      both, every shard
//   npm run mutants -- rust --shard 2/8  one shard of the core (cargo-mutants --shard)
//   npm run mutants -- web               the state modules (Stryker, incremental)
//   npm run mutants -- web --force --mutate web/src/state/url.ts
//                                        one module, every mutant again (after new tests)
//   npm run mutants -- report            only the scores of what has run so far
//
// Resuming: cargo-mutants keeps each shard's outcomes in reports/mutants/rust-<k>-of-<n>/ and is
// run with --iterate, which skips the mutants an earlier run already caught; Stryker keeps
// reports/mutants/stryker-incremental.json and retests only what changed. Delete reports/mutants/
// to start over. Equivalent mutants are excluded with their reason in wasm-core/.cargo/mutants.toml
// and in `// Stryker disable` comments beside the code.
import { spawnSync } from 'node:child_process';
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';

const OUT = 'reports/mutants';
/** The modules whose mutation score the project holds to a target (issue #19). */
const RUST_MODULES = ['models', 'params', 'overdamped', 'limit_cycles', 'integrate', 'classify'];
const RUST_TARGET = 0.9;
const WEB_TARGET = 0.85;

function run(cmd, args, opts = {}) {
  console.log(`$ ${cmd} ${args.join(' ')}`);
  const r = spawnSync(cmd, args, { stdio: 'inherit', ...opts });
  return r.status ?? 1;
}

function hasCargoMutants() {
  return spawnSync('cargo', ['mutants', '--version'], { stdio: 'ignore' }).status === 0;
}

function rust(shard) {
  if (!hasCargoMutants()) {
    console.log('cargo-mutants is missing: installing it (cargo install cargo-mutants --locked), a few minutes once');
    if (run('cargo', ['install', 'cargo-mutants', '--locked']) !== 0) {
      console.error('npm run mutants cannot run: install cargo-mutants with `cargo install cargo-mutants --locked`.');
      process.exit(1);
    }
  }
  const [k, n] = shard ?? [0, 1];
  const shards = shard ? [k] : Array.from({ length: n }, (_, i) => i);
  for (const i of shards) {
    const dir = join(OUT, `rust-${i}-of-${n}`);
    const files = RUST_MODULES.flatMap((m) => ['-f', `src/${m}.rs`, '-f', `src/${m}/*.rs`]);
    // exit codes: 0 all caught, 2 some missed, 3 some timed out; only others are failures
    const status = run(
      'cargo',
      ['mutants', '--dir', 'wasm-core', '--iterate', '--shard', `${i}/${n}`, '--output', dir, '--timeout-multiplier', '3', ...files, '--', '--release'],
      { env: { ...process.env, PROPTEST_CASES: '64' } },
    );
    if (![0, 2, 3].includes(status)) process.exit(status);
  }
}

/** Stryker; `--force` reruns every mutant (the incremental file reuses a survivor's result even
 *  after a new test file covers it), `--mutate FILE` one module. */
function web(extra) {
  const status = run('npx', ['stryker', 'run', 'stryker.config.mjs', ...extra]);
  if (status !== 0) process.exit(status);
}

/** Caught / (caught + missed + timed out) per module, unviable mutants left out. */
function rustScores() {
  const byModule = new Map();
  if (!existsSync(OUT)) return byModule;
  for (const d of readdirSync(OUT).filter((x) => x.startsWith('rust-'))) {
    const file = join(OUT, d, 'mutants.out', 'outcomes.json');
    if (!existsSync(file)) continue;
    for (const o of JSON.parse(readFileSync(file, 'utf8')).outcomes ?? []) {
      const mutant = o.scenario?.Mutant;
      if (!mutant) continue;
      const module = mutant.file.replace(/^src\//, '').split(/[/.]/)[0];
      const s = byModule.get(module) ?? { caught: 0, missed: 0, timeout: 0, unviable: 0, survivors: [] };
      if (o.summary === 'CaughtMutant') s.caught++;
      else if (o.summary === 'MissedMutant') {
        s.missed++;
        s.survivors.push(
          `${mutant.file}:${mutant.span?.start?.line ?? '?'} ${mutant.name ?? mutant.function?.function_name ?? ''} → ${mutant.replacement ?? ''}`,
        );
      } else if (o.summary === 'Timeout') s.timeout++;
      else if (o.summary === 'Unviable') s.unviable++;
      byModule.set(module, s);
    }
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
        `  ${name.padEnd(36)} ${(score * 100).toFixed(1).padStart(5)} %  caught ${s.caught}, missed ${s.missed}, timeout ${s.timeout}, unviable ${s.unviable}`,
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
if (shard) shard[0] -= 1; // the command line counts shards from 1, cargo-mutants from 0
if (what === 'rust' || what === 'all') rust(shard ?? (what === 'all' ? [0, 1] : null));
const mutateAt = args.indexOf('--mutate');
const strykerArgs = [...(args.includes('--force') ? ['--force'] : []), ...(mutateAt >= 0 ? ['--mutate', args[mutateAt + 1]] : [])];
if (what === 'web' || what === 'all') web(strykerArgs);
process.exit(report() ? 0 : 2);
