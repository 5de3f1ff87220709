// Random use (issue #17): a seeded stream of clicks, drags, keys, slider moves, selects, text,
// wheel turns and resizes over the whole page, at 1366×768 with a mouse and 390×844 with touch.
// It must end with no page or console error, the page back to idle, and a link the codec takes
// whole; the longest stall of the main thread (a probe every 50 ms, how late it runs), how long an
// input-priority task waited, the slowest interaction and the long frames are printed.
// A failing run prints its seed: RANDOM_USE_SEED=… RANDOM_USE_S=… replays it (npm run fuzz runs
// longer ones).
import type { BrowserContext, Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { decodeUrl } from '../../web/src/state/url';
import { useEnvironment, waitIdle } from './browser';
import { withSources } from './source-of';

const env = useEnvironment();
const SECONDS = Number(process.env.RANDOM_USE_S ?? 10);
const SEED = Number(process.env.RANDOM_USE_SEED ?? 20261216);

/** mulberry32: a small seeded generator, the same stream on every machine. */
function generator(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const KEYS = [' ', 'r', '.', 'ArrowLeft', 'ArrowRight', 'h', 't', '2', '3', '4', '5', '6', '7', 'l', 's', 'PageDown', 'PageUp', '?', 'Escape', 'Tab'];
const TEXT = ['0.1', '2', '-3', 'NaN', '1e9', 'abc', '', '0.05', 'pi/4', '1e-300'];
const VIEWS = [
  '.frame-rest',
  '.frame-rotating',
  '#phasemap',
  '#series',
  '#view-portrait',
  '#view-stability',
  '#view-accuracy',
  '#planes',
  '#gallery',
  '.theory',
];
const SIZES = [
  [1366, 768],
  [1920, 1080],
  [1024, 700],
  [800, 900],
];

/** A long animation frame (Chromium's Long Animation Frames API): when it began (ms since the
 *  epoch), how long it took, and the scripts that ran in it, longest first. */
interface LongFrame {
  at: number;
  ms: number;
  scripts: string[];
}

interface Run {
  actions: number;
  stall: number;
  /** the action during which the longest stall came */
  stallAfter: string;
  /** when the longest stall ended (ms since the epoch), and the document it was measured in */
  stallAt: number;
  stallIn: string;
  /** the longest an input-priority task waited (scheduler.postTask, 'user-blocking'), and when */
  urgent: number;
  urgentAfter: string;
  /** the slowest interaction (Event Timing: from the input to the next paint) */
  slowest: number;
  slowestWhat: string;
  errors: string[];
  log: string[];
  /** when each action of `log` began (ms since the epoch) */
  began: number[];
  frames: LongFrame[];
}

/** The action under way when `at` came: the last begun at or before it ('the load' before any). */
function actionAt(run: Run, at: number): string {
  let k = -1;
  for (let i = 0; i < run.began.length && run.began[i] <= at; i++) k = i;
  return k < 0 ? 'the load' : `action ${k + 1} (${run.log[k]})`;
}

/** The five longest frames, each with the action under way when it began and its scripts. */
function worstFrames(run: Run): string[] {
  return [...run.frames]
    .sort((a, b) => b.ms - a.ms)
    .slice(0, 5)
    .map((f) => `${f.ms.toFixed(0)} ms in ${actionAt(run, f.at)}: ${f.scripts.slice(0, 3).map(withSources).join('; ') || 'no script (style, layout, paint)'}`);
}

/** The long frames that overlap the longest stall and how much of it they fill, or that none
 *  did (then the main thread was not running a long frame of this page: short tasks, a document
 *  loading, a collection, the browser itself). */
function framesDuring(run: Run): string {
  const from = run.stallAt - run.stall - 50;
  const during = run.frames.filter((f) => f.at < run.stallAt && f.at + f.ms > from);
  if (during.length === 0) return 'no long frame (50 ms or more) overlapped it';
  const filled = during.reduce((n, f) => n + Math.min(run.stallAt, f.at + f.ms) - Math.max(from, f.at), 0);
  const worst = [...during].sort((a, b) => b.ms - a.ms).slice(0, 3);
  return `${during.length} long frames overlapped it, filling ${filled.toFixed(0)} ms of its ${(run.stall + 50).toFixed(0)}; the longest: ${worst.map((f) => `${f.ms.toFixed(0)} ms (${f.scripts.slice(0, 2).map(withSources).join('; ') || 'no script'})`).join(', ')}`;
}

/** A probe in every document of the page: every 50 ms it measures how late it runs and reports
 *  each new worst to the test. */
async function probe(context: BrowserContext, page: Page, run: Run): Promise<void> {
  await page.exposeFunction('__reportStall', (ms: number, at: number, where: string) => {
    if (ms > run.stall) {
      run.stall = ms;
      run.stallAt = at;
      run.stallIn = where;
      run.stallAfter = run.log.at(-1) ?? 'the load';
    }
  });
  await page.exposeFunction('__reportFrame', (f: LongFrame) => run.frames.push(f));
  await page.exposeFunction('__reportUrgent', (ms: number) => {
    if (ms > run.urgent) {
      run.urgent = ms;
      run.urgentAfter = run.log.at(-1) ?? 'the load';
    }
  });
  await page.exposeFunction('__reportEvent', (ms: number, type: string) => {
    if (ms > run.slowest) {
      run.slowest = ms;
      run.slowestWhat = `${type} in ${run.log.at(-1) ?? 'the load'}`;
    }
  });
  await context.addInitScript(() => {
    // every long frame (50 ms or more), with its scripts (where Chromium has the Long Animation Frames API)
    type Script = { duration: number; sourceURL: string; sourceFunctionName: string; sourceCharPosition: number; invoker: string };
    type Frame = PerformanceEntry & { scripts: Script[]; renderStart: number; styleAndLayoutStart: number; blockingDuration: number };
    if (PerformanceObserver.supportedEntryTypes.includes('long-animation-frame')) {
      new PerformanceObserver((list) => {
        for (const e of list.getEntries() as Frame[]) {
          const scripts = [...e.scripts]
            .sort((a, b) => b.duration - a.duration)
            // the function and its offset in the bundle: where a source map finds the code
            .map(
              (s) =>
                // an invoker can be an image's whole data: URL (a figure's PNG export): its start names it
                `${(s.invoker || '?').replace(/(data:[^,;"]{0,40})[^\]]*/, '$1…')} ${s.duration.toFixed(0)} ms (${(s.sourceURL.split('/').pop() ?? '').split('?')[0]}${s.sourceFunctionName ? ` ${s.sourceFunctionName}` : ''}${s.sourceCharPosition >= 0 ? ` @${s.sourceCharPosition}` : ''})`,
            );
          // the frame's rendering: style and layout, then the rest of the update (paint)
          const end = e.startTime + e.duration;
          const layout = e.styleAndLayoutStart > 0 ? end - e.styleAndLayoutStart : 0;
          const render = e.renderStart > 0 ? end - e.renderStart : 0;
          scripts.unshift(`rendering ${render.toFixed(0)} ms, of it style and layout ${layout.toFixed(0)} ms`);
          (window as unknown as { __reportFrame?: (f: unknown) => void }).__reportFrame?.({
            at: performance.timeOrigin + e.startTime,
            ms: e.duration,
            scripts,
          });
        }
      }).observe({ type: 'long-animation-frame', buffered: true });
    }
  });
  await context.addInitScript(() => {
    let last = performance.now();
    let worst = 0;
    setInterval(() => {
      const now = performance.now();
      const late = now - last - 50;
      last = now;
      if (late > worst && document.visibilityState === 'visible') {
        worst = late;
        const at = performance.timeOrigin + now;
        const where = `${location.search.slice(0, 60)}, ${(now / 1000).toFixed(1)} s after its load`;
        // a mark in a trace (RANDOM_USE_TRACE) where the stall ended
        performance.mark(`stall ${late.toFixed(0)}`);
        (window as unknown as { __reportStall?: (ms: number, at: number, w: string) => void }).__reportStall?.(late, at, where);
      }
    }, 50);
  });
  // what a person's input meets: Chromium runs input before timers and worker messages, so a
  // timer late behind many short tasks is not yet a page that cannot answer. A delayed task of
  // input's priority ('user-blocking') says how late after its 50 ms it ran; and every
  // interaction's latency (Event Timing, as INP counts it)
  await context.addInitScript(() => {
    type Report = (ms: number, type?: string) => void;
    const w = window as unknown as {
      __reportUrgent?: Report;
      __reportEvent?: Report;
      scheduler?: { postTask(f: () => void, o: { priority: string; delay: number }): Promise<void> };
    };
    let worst = 0;
    const loop = () => {
      const due = performance.now() + 50;
      void w.scheduler?.postTask(
        () => {
          const waited = performance.now() - due;
          if (waited > worst && document.visibilityState === 'visible') {
            worst = waited;
            w.__reportUrgent?.(waited);
          }
          loop();
        },
        { priority: 'user-blocking', delay: 50 },
      );
    };
    if (w.scheduler) loop();
    if (PerformanceObserver.supportedEntryTypes.includes('event')) {
      new PerformanceObserver((list) => {
        for (const e of list.getEntries() as (PerformanceEntry & { interactionId?: number })[]) if (e.interactionId) w.__reportEvent?.(e.duration, e.name);
      }).observe({ type: 'event', buffered: true, durationThreshold: 16 } as PerformanceObserverInit);
    }
  });
}

/** The elements of `selector` a person could reach now (shown, with a box), found in one call. */
async function visible(page: Page, selector: string) {
  const indices = await page
    .evaluate(
      (sel) =>
        [...document.querySelectorAll(sel)]
          .map((e, i) => ({ e, i }))
          .filter(({ e }) => e.checkVisibility() && e.getBoundingClientRect().width > 0)
          .map(({ i }) => i),
      selector,
    )
    .catch(() => [] as number[]);
  const all = page.locator(selector);
  return indices.map((i) => all.nth(i));
}

async function act(page: Page, rnd: () => number, touch: boolean, run: Run): Promise<void> {
  const pick = <T>(xs: readonly T[]): T => xs[Math.floor(rnd() * xs.length)];
  const kind = pick(['click', 'click', 'point', 'drag', 'key', 'key', 'slider', 'select', 'text', 'wheel', touch ? 'wheel' : 'resize'] as const);
  run.log.push(kind);
  run.began.push(Date.now());
  switch (kind) {
    case 'click': {
      // buttons, summaries, and links within the page (a gallery link opens another state)
      const els = await visible(page, 'button, summary, a[href^="?"], a[href^="#"], input[type=checkbox]');
      if (els.length === 0) return;
      const el = pick(els);
      if (touch) await el.tap({ timeout: 2000 }).catch(() => {});
      else await el.click({ timeout: 2000 }).catch(() => {});
      return;
    }
    case 'point':
    case 'drag': {
      const els = await visible(page, VIEWS.join(', '));
      if (els.length === 0) return;
      const el = pick(els);
      await el.scrollIntoViewIfNeeded({ timeout: 2000 }).catch(() => {});
      const b = await el.boundingBox();
      if (!b) return;
      const x = b.x + b.width * (0.05 + 0.9 * rnd());
      const y = b.y + b.height * (0.05 + 0.9 * rnd());
      if (kind === 'point') {
        if (touch) await page.touchscreen.tap(x, y);
        else await page.mouse.click(x, y);
        return;
      }
      const [dx, dy] = [(rnd() - 0.5) * 300, (rnd() - 0.5) * 300];
      await page.mouse.move(x, y);
      await page.mouse.down();
      for (let i = 1; i <= 6; i++) await page.mouse.move(x + (dx * i) / 6, y + (dy * i) / 6);
      await page.mouse.up();
      return;
    }
    case 'key':
      await page.keyboard.press(pick(KEYS));
      return;
    case 'slider': {
      const els = await visible(page, 'input[type=range]');
      if (els.length === 0) return;
      const el = pick(els);
      await el.focus().catch(() => {});
      const key = rnd() < 0.5 ? 'ArrowLeft' : rnd() < 0.5 ? 'ArrowRight' : rnd() < 0.5 ? 'Home' : 'End';
      for (let i = 0, n = 1 + Math.floor(rnd() * 8); i < n; i++) await page.keyboard.press(key);
      return;
    }
    case 'select': {
      const els = await visible(page, 'select');
      if (els.length === 0) return;
      const el = pick(els);
      const values = await el.evaluate((s: HTMLSelectElement) => [...s.options].map((o) => o.value));
      const value = pick(values);
      // the log names the select and its new value (a stall or an error after it says what changed)
      const name = await el.evaluate((s: HTMLSelectElement) => s.id || s.getAttribute('aria-label') || s.name || '?');
      run.log[run.log.length - 1] = `select ${name} = ${value}`;
      await el.selectOption(value, { timeout: 2000 }).catch(() => {});
      return;
    }
    case 'text': {
      const els = await visible(page, 'input.number');
      if (els.length === 0) return;
      const el = pick(els);
      await el.fill(pick(TEXT), { timeout: 2000 }).catch(() => {});
      await el.press('Enter').catch(() => {});
      return;
    }
    case 'wheel':
      if (touch) await page.evaluate((d) => window.scrollBy(0, d), (rnd() - 0.5) * 1600);
      else await page.mouse.wheel(0, (rnd() - 0.5) * 1600);
      return;
    case 'resize': {
      const [w, h] = pick(SIZES);
      await page.setViewportSize({ width: w, height: h });
      return;
    }
  }
}

async function randomUse(options: { width: number; height: number; touch: boolean }, seed: number): Promise<Run> {
  const context = await env.browser.newContext({
    viewport: { width: options.width, height: options.height },
    hasTouch: options.touch,
    isMobile: options.touch,
  });
  // no action of a person waits long for an element: a locator that does not resolve gives up
  context.setDefaultTimeout(5_000);
  const page = await context.newPage();
  const run: Run = {
    actions: 0,
    stall: 0,
    stallAfter: '',
    stallAt: 0,
    stallIn: '',
    urgent: 0,
    urgentAfter: '',
    slowest: 0,
    slowestWhat: '',
    errors: [],
    log: [],
    began: [],
    frames: [],
  };
  // a page error with the top of its stack (the test build's bundle offsets: tests/e2e/source-of.ts)
  page.on('pageerror', (e) =>
    run.errors.push(`page error: ${e.message} ${(e.stack ?? '').split('\n').slice(1, 4).join(' ').trim()} (in ${new URL(page.url()).search})`),
  );
  page.on('console', (m) => {
    if (m.type() === 'error') run.errors.push(`console: ${m.text()}`);
  });
  // a link that opens a new window (the paper's DOI) is closed at once
  context.on('page', (p) => {
    if (p !== page) void p.close();
  });
  await probe(context, page, run);
  // RANDOM_USE_TRACE=file.json: a Chromium trace of the whole run, to find what a stall was
  // (diagnosis only; RANDOM_USE_TRACE_CATEGORIES overrides the categories)
  const trace = process.env.RANDOM_USE_TRACE;
  const categories = (process.env.RANDOM_USE_TRACE_CATEGORIES ?? 'toplevel,devtools.timeline,blink.user_timing,v8').split(',');
  if (trace) await env.browser.startTracing(page, { path: trace, categories });
  await page.goto(`${env.url}?v=1&res=64`);
  await waitIdle(page, 120_000);
  const rnd = generator(seed);
  const end = Date.now() + SECONDS * 1000;
  while (Date.now() < end) {
    // a click on a figure's link (or a figure key) opens another page: an action cut short by it
    // is the page's doing, not a failure
    // an action that does not return within 30 s is a hang of the page (or of the harness): it is
    // named with the actions before it, not left to the test's timeout
    let timer: ReturnType<typeof setTimeout> | undefined;
    const hung = new Promise<never>((_, reject) => {
      timer = setTimeout(() => reject(new Error(`action ${run.actions} (${run.log.at(-1)}) did not return within 30 s`)), 30_000);
    });
    await Promise.race([act(page, rnd, options.touch, run), hung])
      .catch((e: Error) => {
        if (e.message.includes('did not return')) run.errors.push(e.message);
        else if (!/context was destroyed|navigat|Target closed|Timeout \d+ms exceeded/i.test(e.message)) throw e;
      })
      .finally(() => clearTimeout(timer));
    if (run.errors.some((e) => e.includes('did not return'))) break;
    run.actions++;
  }
  await page.keyboard.press('Escape');
  await waitIdle(page, 180_000);
  if (trace) await env.browser.stopTracing();
  const decoded = decodeUrl(new URL(page.url()).search);
  for (const m of decoded.messages) run.errors.push(`the link: ${m.message}`);
  await context.close();
  return run;
}

describe('random use', () => {
  for (const [name, options] of [
    ['1366×768, mouse and keys', { width: 1366, height: 768, touch: false }],
    ['390×844, touch', { width: 390, height: 844, touch: true }],
  ] as const) {
    it(
      `${name}: ${SECONDS} s of random actions end idle, without an error, with a link the codec takes`,
      async () => {
        const run = await randomUse(options, SEED);
        console.log(
          `random use, ${name}, seed ${SEED}: ${run.actions} actions, longest stall ${run.stall.toFixed(0)} ms (in: ${run.stallAfter}; document ${run.stallIn}); ${framesDuring(run)}`,
        );
        console.log(
          `random use, ${name}, seed ${SEED}: an input-priority task waited at most ${run.urgent.toFixed(0)} ms (in: ${run.urgentAfter}); the slowest interaction ${run.slowest.toFixed(0)} ms (${run.slowestWhat})`,
        );
        for (const f of worstFrames(run)) console.log(`random use, ${name}, seed ${SEED}, long frame: ${f}`);
        expect(run.errors, `seed ${SEED} (replay: RANDOM_USE_SEED=${SEED} RANDOM_USE_S=${SECONDS}); the last actions: ${run.log.slice(-12).join(' ')}`).toEqual(
          [],
        );
      },
      (SECONDS + 300) * 1000,
    );
  }
});
