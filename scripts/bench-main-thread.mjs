// The main-thread budget (issue #17), measured, not asserted: what the default page sends
// (JavaScript and WASM, gzipped) and the offline file's size; at load, the longest task and the
// total blocking time until the page is idle; for each flow of the people the page is for, the
// worst interaction latency (INP, Event Timing) with the longest task and the blocking time; the
// longest stall of the seeded random-use test at six seeds.
// Reads the page's own observer (web/src/app/responsiveness.ts) in the test build, and the
// production build's files (dist/) for the sizes. Part of `npm run bench`.
import { spawnSync } from 'node:child_process';
import { readFileSync, statSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { launchChromium, startPreview } from './chromium.mjs';

const kB = (n) => `${(n / 1024).toFixed(0)} kB`;
const idle = (page) => page.waitForFunction(() => document.documentElement.dataset.state === 'idle', undefined, { timeout: 180_000 });
const metrics = (page) =>
  page.evaluate(() => {
    const r = window.__rototaxis.responsiveness;
    return { longest: r.longestTask, tbt: r.totalBlocking, inp: r.inp, worst: r.worst, interactions: r.interactions };
  });
const reset = (page) => page.evaluate(() => window.__rototaxis.responsiveness.reset());

// ---- what the default page sends: the production build, every script and WASM it fetches ----
const browser = await launchChromium();
{
  const server = await startPreview('production');
  const page = await browser.newPage({ viewport: { width: 1366, height: 768 } });
  const fetched = new Set();
  page.on('response', (r) => {
    const path = new URL(r.url()).pathname;
    if (/\.(js|mjs|wasm)$/.test(path)) fetched.add(path);
  });
  await page.goto(`${server.url}?v=1`);
  await idle(page);
  let raw = 0;
  let gz = 0;
  const rows = [];
  for (const path of [...fetched].sort()) {
    const bytes = readFileSync(`dist${decodeURIComponent(path)}`);
    const z = gzipSync(bytes, { level: 9 }).length;
    raw += bytes.length;
    gz += z;
    rows.push(`    ${path}: ${kB(bytes.length)}, ${kB(z)} gzipped`);
  }
  console.log(`\nThe default page sends ${fetched.size} scripts and WASM files: ${kB(raw)}, ${kB(gz)} gzipped (target ≤ 600 kB gzipped)`);
  console.log(rows.join('\n'));
  console.log(`  the scalar WASM fetched: ${[...fetched].some((p) => p.includes('scalar')) ? 'yes' : 'no (simd128 works here)'}`);
  const offline = statSync('dist/offline/index.html').size;
  console.log(`  the offline file (dist/offline/index.html): ${(offline / 1e6).toFixed(2)} MB (target ≤ 2.5 MB)`);
  await page.close();
  await server.close();
}

// ---- load and the flows: the test build (the page's observer in window.__rototaxis) ----
const server = await startPreview();
const url = server.url;

async function load(query, viewport = { width: 1366, height: 768 }, touch = false) {
  const context = await browser.newContext({ viewport, hasTouch: touch, isMobile: touch });
  const page = await context.newPage();
  const t0 = Date.now();
  await page.goto(`${url}${query}`);
  await idle(page);
  const ms = Date.now() - t0;
  return { context, page, ms, ...(await metrics(page)) };
}

console.log('\nAt load, until the page is idle (1366×768; targets: longest task ≤ 200 ms, total blocking ≤ 300 ms):');
for (const [name, query] of [
  ['default page', '?v=1'],
  ['Fig. 5 left', '?v=1&m=0.05&g=0.5&gr=0.25&R0=2.5&th0=0&ph0=pi/4&T=200'],
  ['Fig. 4', '?v=1&m=0.2&g=0.5&gr=0.2&mu=1&tomo=0.08,0.1,0.15,0.2,0.25,0.4#phase'],
  // Plotly's evaluation and its first plots (vite.config.ts, eagerCompileHint)
  ['Fig. 6', '?v=1&m=0.15&g=0.5&gr=0.25&R0=2.5&th0=0&ph0=pi/4&T=200&stab=1&smin=0.02&smax=1&sn=60&map=0&play=0#view-stability'],
]) {
  const r = await load(query);
  // Fig. 4 is idle once its main map and the six panels are complete: all seven on screen
  const seven = name === 'Fig. 4' ? ' (all seven maps complete; target ≤ 1 s)' : '';
  console.log(`  ${name}: idle after ${r.ms} ms${seven}; longest task ${r.longest.toFixed(0)} ms, total blocking ${r.tbt.toFixed(0)} ms`);
  await r.context.close();
}

// Fig. 4's key on the default page: a new document with seven maps. Timed from the key to the
// first whole picture of all seven (every map painted at its coarse level at least, data-whole),
// and to idle (all seven complete), three times.
{
  const context = await browser.newContext({ viewport: { width: 1366, height: 768 } });
  const page = await context.newPage();
  const runs = [];
  for (let run = 0; run < 3; run++) {
    await page.goto(`${url}?v=1&play=0`);
    await idle(page);
    const t0 = Date.now();
    await page.keyboard.press('4');
    await page.waitForURL(/tomo=/);
    await page.waitForFunction(
      () => {
        const maps = [...document.querySelectorAll('#phasemap, #phase .tomography figure.phasemap')];
        return maps.length === 7 && maps.every((m) => m.dataset.whole);
      },
      undefined,
      { timeout: 120_000, polling: 'raf' },
    );
    const whole = Date.now() - t0;
    await idle(page);
    runs.push({ whole, idle: Date.now() - t0 });
  }
  const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
  console.log(
    `\nFig. 4's key (1366×768, three runs): all seven maps whole on screen after ${median(runs.map((r) => r.whole))} ms (median; target ≤ 1 s), all seven complete after ${median(runs.map((r) => r.idle))} ms; runs ${runs.map((r) => `${r.whole}/${r.idle}`).join(', ')} ms`,
  );
  await context.close();
}

/** A flow: from an idle page, the actions, then idle again; the interactions' worst latency. */
async function flow(name, query, viewport, touch, actions) {
  const r = await load(query, viewport, touch);
  await reset(r.page);
  await actions(r.page);
  await idle(r.page);
  const m = await metrics(r.page);
  console.log(
    `  ${name}: INP ${m.inp.toFixed(0)} ms over ${m.interactions} interactions (worst: ${m.worst ? `${m.worst.type} ${m.worst.duration.toFixed(0)} ms` : 'none'}); longest task ${m.longest.toFixed(0)} ms, total blocking ${m.tbt.toFixed(0)} ms`,
  );
  await r.context.close();
  return m.inp;
}

const keys = async (page, list) => {
  for (const k of list) {
    await page.keyboard.press(k);
    await idle(page);
  }
};

console.log('\nThe flows (targets: worst interaction latency ≤ 200 ms):');
const inps = [];
inps.push(
  await flow(
    'lecturer, 1920×1080: presentation on and off, the sequence with PageDown and PageUp',
    '?v=1&theme=projector',
    { width: 1920, height: 1080 },
    false,
    async (page) => {
      await keys(page, ['h', 'h', 'h', 's', 'PageDown', 'PageDown', 'PageDown', 'PageUp', 's', 'h']);
    },
  ),
);
// a figure key opens the figure's link: a new document, whose load is what the lecturer waits for
{
  const r = await load('?v=1&theme=projector&pres=1', { width: 1920, height: 1080 });
  const worst = [];
  for (const key of ['2', '3', '4', '5', '6', '7']) {
    await Promise.all([r.page.waitForNavigation(), r.page.keyboard.press(key)]);
    await idle(r.page);
    const m = await metrics(r.page);
    worst.push(`${key}: ${m.longest.toFixed(0)}/${m.tbt.toFixed(0)}`);
  }
  console.log(`  lecturer, the figure keys 2–7 in presentation mode, each a new page: longest task/total blocking ms until idle: ${worst.join(', ')}`);
  await r.context.close();
}
inps.push(
  await flow('first visit, 1366×768: "Got it", play, the m field, the γ_R slider', '?v=1', { width: 1366, height: 768 }, false, async (page) => {
    const got = page.getByRole('button', { name: 'Got it' });
    if (await got.isVisible().catch(() => false)) await got.click();
    await keys(page, [' ']);
    await page.locator('#ctl-m').fill('0.1');
    await page.locator('#ctl-m').press('Enter');
    await idle(page);
    const slider = page.locator('input[type=range][aria-label*="(γ_R)"]').first();
    await slider.focus();
    await keys(page, ['ArrowRight', 'ArrowRight', 'ArrowLeft']);
  }),
);
inps.push(
  await flow(
    'researcher, 1366×768: a map cell, a drag in the rest frame, Share, an export',
    '?v=1&res=128',
    { width: 1366, height: 768 },
    false,
    async (page) => {
      const map = await page.locator('#phasemap canvas').first().boundingBox();
      if (map) {
        await page.mouse.click(map.x + map.width * 0.3, map.y + map.height * 0.6);
        await idle(page);
      }
      const ring = await page.locator('.frame-rest .hit-place').boundingBox();
      if (ring) {
        await page.mouse.move(ring.x + ring.width / 2, ring.y + ring.height / 2);
        await page.mouse.down();
        for (let i = 1; i <= 10; i++) await page.mouse.move(ring.x + ring.width / 2 + 4 * i, ring.y + ring.height / 2 - 3 * i);
        await page.mouse.up();
        await idle(page);
      }
      await page.getByRole('button', { name: 'Share' }).first().click();
      await page.keyboard.press('Escape');
      await idle(page);
    },
  ),
);
inps.push(
  await flow('student, 390×844 touch: play, the m slider in the strip, a map cell', '?v=1&res=64', { width: 390, height: 844 }, true, async (page) => {
    const play = page.locator('.playbar button').first();
    await play.tap();
    await idle(page);
    const slider = page.locator('#quick input[type=range]').first();
    const b = await slider.boundingBox();
    if (b) {
      await page.touchscreen.tap(b.x + b.width * 0.7, b.y + b.height / 2);
      await idle(page);
    }
    const map = page.locator('#phasemap canvas').first();
    await map.scrollIntoViewIfNeeded();
    const m = await map.boundingBox();
    if (m) {
      await page.touchscreen.tap(m.x + m.width * 0.4, m.y + m.height * 0.5);
      await idle(page);
    }
  }),
);
console.log(`  the worst over the flows: ${Math.max(...inps).toFixed(0)} ms (target ≤ 200 ms)`);
await browser.close();
await server.close();

// ---- random use: the seeded test of npm test at six seeds, its longest stalls ----
console.log(
  '\nRandom use (tests/e2e/random-use.test.ts, 30 s per viewport; target: longest stall ≤ 250 ms), with the five longest frames of each run, the action under way and their scripts:',
);
// npm test's seed, and the seeds #34 names
for (const seed of [20261216, 7, 11, 12, 13, 99]) {
  const r = spawnSync('npx', ['vitest', 'run', '-c', 'vitest.e2e.config.ts', 'tests/e2e/random-use.test.ts'], {
    env: { ...process.env, RANDOM_USE_SEED: String(seed), RANDOM_USE_S: '30', NO_COLOR: '1' },
    encoding: 'utf8',
  });
  const lines = `${r.stdout}`.split('\n').filter((l) => l.startsWith('random use,'));
  for (const l of lines) console.log(`  ${l}`);
  if (r.status !== 0) {
    // what failed: the assertion lines vitest printed (a failure under the bench's load may not
    // come back alone)
    const why = `${r.stdout}\n${r.stderr}`.split('\n').filter((l) => /(AssertionError|Error:|expected )/.test(l));
    console.log(`  seed ${seed}: the test failed (exit ${r.status}): ${[...new Set(why)].slice(0, 3).join(' | ') || 'no assertion printed'}`);
  }
}
