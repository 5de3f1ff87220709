// `npm run bench`, the fit (docs/fit.md): a 2,000-sample synthetic track with four free
// parameters (m, γ_R, v0, μ̃), fitted natively by the CLI and in the page's fit worker; the
// median of three runs each, next to its target. The track: the CLI's converged trajectory (Fig. 5's confined swimmer with μ̃ = 0.8,
// T = 50) with Gaussian noise σ = 0.03 on x and y from a seeded generator.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { launchChromium, startPreview, waitIdle } from './chromium.mjs';

const CLI = 'wasm-core/target/release/rototaxis';
const truth = { m: 0.15, 'gamma-r': 0.2, v0: 2, mu: 0.8 };
const guess = { m: 0.2, 'gamma-r': 0.25, v0: 2.3, mu: 1 };
const flags = (p) => Object.entries(p).flatMap(([k, v]) => [`--${k}`, String(v)]);

/** A seeded standard normal (mulberry32 and Box–Muller): the same track on every run. */
function normals(seed) {
  let a = seed >>> 0;
  const uniform = () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
  return () => Math.sqrt(-2 * Math.log(1 - uniform())) * Math.cos(2 * Math.PI * uniform());
}

const run = JSON.parse(execFileSync(CLI, ['trajectory', ...flags(truth), '--t', '50', '--samples', '2000'], { encoding: 'utf8', maxBuffer: 1 << 28 }));
const noise = normals(33);
const rows = run.t.map((t, i) => `${t},${run.x[i] + 0.03 * noise()},${run.y[i] + 0.03 * noise()}`);
const dir = mkdtempSync(join(tmpdir(), 'bench-fit-'));
const file = join(dir, 'track.csv');
writeFileSync(file, `t,x,y\n${rows.join('\n')}\n`);
const times = [];
let out;
for (let i = 0; i < 3; i++) {
  const t0 = performance.now();
  out = JSON.parse(execFileSync(CLI, ['fit', '--data', file, '--free', 'm,gamma_r,v0,mu', ...flags(guess)], { encoding: 'utf8', maxBuffer: 1 << 28 }));
  times.push(performance.now() - t0);
}
rmSync(dir, { recursive: true, force: true });
const fit = out.fits[0];
const median = times.sort((a, b) => a - b)[1];

// the page (the test build, npm run build:test): the same track and guesses, the fit worker's
// time from the press of Fit to the report on screen, as the section says it
const csv = `t,x,y\n${rows.join('\n')}\n`;
const server = await startPreview();
const browser = await launchChromium();
const pageTimes = [];
for (let i = 0; i < 3; i++) {
  const page = await browser.newPage({ viewport: { width: 1366, height: 900 } });
  await page.goto(`${server.url}?v=1&pu=0&m=${guess.m}&gr=${guess['gamma-r']}&v0=${guess.v0}&mu=${guess.mu}&map=0&play=0`);
  await waitIdle(page);
  await page.evaluate((text) => window.__rototaxis.fit.load(text, 'track.csv'), csv);
  await page.locator('#fit input[value="mu"]').check();
  const t0 = Date.now();
  await page.locator('#fit').getByRole('button', { name: 'Fit', exact: true }).click();
  await waitIdle(page, 120_000);
  pageTimes.push(Date.now() - t0);
  const said = await page.locator('#fit .fit-status').textContent();
  if (!/fitted in/.test(said ?? '')) console.log(`  the page's fit did not report: ${said}`);
  await page.close();
}
await browser.close();
await server.close();
console.log('\nFit: 2,000 samples over T = 50, σ = 0.03, free m, γ_R, v0, μ̃ (guesses 15-33 % off), native CLI, one thread');
console.log(`  time, median of 3: ${(median / 1000).toFixed(2)} s   (target ≤ 2 s)`);
console.log(
  `  in the page (Chromium, the fit worker, from Fit to the report), median of 3: ${(pageTimes.sort((a, b) => a - b)[1] / 1000).toFixed(2)} s   (target ≤ 5 s)`,
);
const [name, want] = [Object.keys(fit.estimates), { m: 0.15, gamma_r: 0.2, v0: 2, mu: 0.8 }];
console.log(
  `  estimates: ${name.map((k) => `${k} = ${fit.estimates[k].toPrecision(5)} ± ${fit.standard_errors[k].toPrecision(2)} (truth ${want[k]})`).join(', ')}`,
);
console.log(`  sigma = ${fit.sigma.toPrecision(3)} (truth 0.03), ${fit.windows} windows, ${fit.iterations} evaluations, converged: ${fit.converged}`);
