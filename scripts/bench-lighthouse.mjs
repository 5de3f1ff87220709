// `npm run bench`, Lighthouse: the production build (dist/) served with gzip as a static host
// serves it, audited by Lighthouse 12.2.3 (pinned in bench/lighthouse/, installed there on first
// use so that `npm test` never needs it) in Debian's Chromium, mobile and desktop. Printed
// figures, each next to its target, never assertions. LIGHTHOUSE_RUNS=… runs each preset that
// many times (default 5) and prints the median and the range, with Lighthouse's own measure of
// the host's speed at each run (its benchmark index): the blocking time depends on the machine's
// load as much as on the page (docs/performance.md, 2026-12-25, fifth sitting).
import { execFile, execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { promisify } from 'node:util';
import { CHROMIUM } from './chromium.mjs';
import { serveStatic } from './static-gzip.mjs';

const HOME = 'bench/lighthouse';
const CLI = join(HOME, 'node_modules', 'lighthouse', 'cli', 'index.js');
const RUNS = Number(process.env.LIGHTHOUSE_RUNS ?? 5);

if (!existsSync(CLI)) {
  console.log(`installing Lighthouse into ${HOME} (npm ci, once)`);
  execFileSync('npm', ['ci', '--no-audit', '--no-fund', '--prefix', HOME], { stdio: 'inherit' });
}
if (!existsSync('dist/index.html')) throw new Error('no dist/: run `npm run build` first');

const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

/** Chromium's flags: headless, and none of its background traffic into the closed network. */
const FLAGS =
  '--headless=new --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking --disable-component-update --disable-sync';

/** One Lighthouse run of `url` with a preset ('mobile' is Lighthouse's default). Asynchronous:
 *  the server that answers it runs in this process. */
async function audit(url, preset) {
  const dir = mkdtempSync(join(tmpdir(), 'lighthouse-'));
  const out = join(dir, 'report.json');
  try {
    await promisify(execFile)(
      process.execPath,
      [
        CLI,
        url,
        '--quiet',
        '--output=json',
        `--output-path=${out}`,
        '--only-categories=performance,accessibility',
        `--chrome-flags=${FLAGS}`,
        ...(preset === 'desktop' ? ['--preset=desktop'] : []),
      ],
      { env: { ...process.env, CHROME_PATH: CHROMIUM }, timeout: 300_000, maxBuffer: 1 << 26 },
    );
    const report = JSON.parse(readFileSync(out, 'utf8'));
    const metric = (id) => report.audits[id]?.numericValue ?? NaN;
    return {
      performance: Math.round(report.categories.performance.score * 100),
      accessibility: Math.round(report.categories.accessibility.score * 100),
      fcp: metric('first-contentful-paint'),
      lcp: metric('largest-contentful-paint'),
      tbt: metric('total-blocking-time'),
      cls: metric('cumulative-layout-shift'),
      si: metric('speed-index'),
      dom: metric('dom-size'),
      bootup: metric('bootup-time'),
      benchmark: report.environment?.benchmarkIndex ?? NaN,
      failed: report.categories.accessibility.auditRefs.filter((a) => report.audits[a.id]?.score === 0 && a.weight > 0).map((a) => a.id),
    };
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

const server = await serveStatic('dist');
try {
  console.log(`Lighthouse 12.2.3 on dist/ served with gzip (${server.url}), ${RUNS} run(s) per preset`);
  for (const preset of ['mobile', 'desktop']) {
    const runs = [];
    for (let i = 0; i < RUNS; i++) runs.push(await audit(server.url, preset));
    const row = (name, key, target, unit = '', digits = 0) => {
      const xs = runs.map((r) => r[key]);
      const f = (v) => (digits ? v.toFixed(digits) : Math.round(v).toLocaleString('en-US'));
      const range = xs.length > 1 ? ` (${f(Math.min(...xs))}–${f(Math.max(...xs))})` : '';
      console.log(`  ${preset.padEnd(8)}${name.padEnd(26)}${`${f(median(xs))}${unit}${range}`.padEnd(26)}${target}`);
    };
    row('performance', 'performance', preset === 'mobile' ? 'target ≥ 90' : '');
    row('accessibility', 'accessibility', 'target 100');
    row('first contentful paint', 'fcp', '', ' ms');
    row('largest contentful paint', 'lcp', '', ' ms');
    row('total blocking time', 'tbt', preset === 'mobile' ? 'target ≤ 200 ms' : '', ' ms');
    row('cumulative layout shift', 'cls', 'target ≤ 0.05', '', 3);
    row('speed index', 'si', '', ' ms');
    row('script evaluation', 'bootup', '', ' ms');
    row('DOM elements', 'dom', '');
    row('host benchmark index', 'benchmark', 'higher is faster');
    if (preset === 'mobile') console.log(`  ${preset.padEnd(8)}blocking time per run (ms): ${runs.map((r) => Math.round(r.tbt)).join(', ')}`);
    const failed = [...new Set(runs.flatMap((r) => r.failed))];
    if (failed.length) console.log(`  ${preset.padEnd(8)}accessibility audits failed: ${failed.join(', ')}`);
  }
} finally {
  await server.close();
}
