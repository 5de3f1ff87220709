// Load: a slider storm while a 256×256 map computes, and a long run. Figures are printed, not
// asserted (speed is for benchmarks); what is asserted is correctness under load.
import { describe, expect, it } from 'vitest';
import { launch, useEnvironment, waitIdle, watch } from './browser';

const env = useEnvironment();

/** The JS heap after a full collection (Chromium runs with --expose-gc), in bytes. */
declare function heapAfterGc(): number;
async function installHeapProbe(page: import('playwright-core').Page): Promise<void> {
  await page.addInitScript(() => {
    (window as unknown as { heapAfterGc: () => number }).heapAfterGc = () => {
      (window as unknown as { gc?: () => void }).gc?.();
      return (performance as unknown as { memory?: { usedJSHeapSize: number } }).memory?.usedJSHeapSize ?? 0;
    };
  });
}

type Rt = { __rototaxis: { paints: { m: number }[]; phase: { scheduler: { pending: (o: string) => { generations: number[] } } } } };

describe('a slider storm', () => {
  it('200 values of m in 2 s: one stale generation at most in flight, none painted, the page keeps answering', async () => {
    const page = await env.browser.newPage({ viewport: { width: 1280, height: 900 } });
    const seen = watch(page);
    await page.addInitScript(() => {
      (window as unknown as { __long: number[] }).__long = [];
      new PerformanceObserver((list) => {
        for (const e of list.getEntries()) (window as unknown as { __long: number[] }).__long.push(e.duration);
      }).observe({ type: 'longtask', buffered: true });
    });
    await page.goto(`${env.url}?v=1&m=0.2&gr=0.2&res=256&play=0&portrait=0`);
    // everything loaded first (Plotly's 4.6 MB parse is one long task at start-up, not the storm's)
    await waitIdle(page, 60_000);
    const storm = await page.evaluate(
      () =>
        new Promise<{ maxGenerations: number; paintsBefore: number; lags: number[] }>((resolve) => {
          const w = window as unknown as Rt & { __long: number[] };
          w.__long.length = 0;
          const slider = document.querySelector<HTMLInputElement>('.control[data-key="m"] input[type="range"]')!;
          let i = 0;
          let maxGenerations = 0;
          const lags: number[] = [];
          let last = performance.now();
          const tick = () => {
            const now = performance.now();
            lags.push(now - last - 10);
            last = now;
            slider.value = String(300 + (i % 100) * 2);
            slider.dispatchEvent(new Event('input'));
            maxGenerations = Math.max(maxGenerations, w.__rototaxis.phase.scheduler.pending('main').generations.length);
            if (++i < 200) setTimeout(tick, 10);
            else resolve({ maxGenerations, paintsBefore: w.__rototaxis.paints.length, lags });
          };
          tick();
        }),
    );
    await waitIdle(page, 120_000);
    const result = await page.evaluate(() => {
      const w = window as unknown as Rt & { __long: number[] };
      const m = Number(new URL(location.href).searchParams.get('m'));
      return { m, after: w.__rototaxis.paints.slice(0).map((p) => p.m), long: Math.max(0, ...w.__long) };
    });
    // while dragging: one generation at most is in the workers (a stale one draining, or the
    // current one); with the queue, at most two exist
    expect(storm.maxGenerations).toBeLessThanOrEqual(2);
    // after the storm, only the final m is painted
    expect(result.after.slice(storm.paintsBefore).every((m) => m === result.m)).toBe(true);
    expect(seen.consoleErrors).toEqual([]);
    console.log(`slider storm: longest main-thread task ${result.long.toFixed(0)} ms, worst timer lag ${Math.max(...storm.lags).toFixed(0)} ms`);
    await page.close();
    // its own waits (the load, 200 moves, the last map) add up to more than the default timeout
  }, 240_000);
});

describe('a long run (T = 5000, 100,001 samples)', () => {
  it('keeps the trajectory memory bounded: samples are thinned, never piled up', async () => {
    const page = await env.browser.newPage({ viewport: { width: 1280, height: 900 } });
    await installHeapProbe(page);
    await page.goto(`${env.url}?v=1&T=5000&m=0.15&map=0&portrait=0&play=0`);
    // the buffer keeps at most 40,000 samples: once full it halves and keeps every second one
    await page.waitForFunction(() => Number(document.querySelector('.frame-rest')?.getAttribute('data-decimation')) >= 2, undefined, {
      timeout: 150_000,
      polling: 500,
    });
    const points = Number(await page.getAttribute('.frame-rest', 'data-points'));
    expect(points).toBeLessThanOrEqual(40_000);
    const heap = await page.evaluate(() => heapAfterGc());
    console.log(
      `long run: ${points} samples kept (decimation ${await page.getAttribute('.frame-rest', 'data-decimation')}), JS heap after GC ${(heap / 1e6).toFixed(1)} MB`,
    );
    await page.close();
  });
});

/** The soak run's T: 10⁵ in `npm test`, 10⁶ in `npm run fuzz`; either way the page keeps its
 *  most samples, 400,001 (engine/client.ts), so the buffer thins as far. */
const SOAK_T = Number(process.env.SOAK_T ?? 1e5);
const SOAK_SAMPLES = Math.min(400_001, Math.ceil(SOAK_T * 20) + 1);

describe(`a run of T = ${SOAK_T} (${SOAK_SAMPLES} samples)`, () => {
  it('keeps its memory bounded to the end: the buffer thins, the heap does not grow with t', async () => {
    // a browser of its own: a renderer that earlier tests' pages shared would lend them its heap
    const browser = await launch();
    const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
    const seen = watch(page);
    await installHeapProbe(page);
    const t0 = Date.now();
    await page.goto(`${env.url}?v=1&T=${SOAK_T}&m=0.15&map=0&portrait=0&play=0`);
    const snapshot = () =>
      page.evaluate(() => ({
        heap: heapAfterGc(),
        points: Number(document.querySelector('.frame-rest')!.getAttribute('data-points')),
        decimation: Number(document.querySelector('.frame-rest')!.getAttribute('data-decimation')),
        t: Number(document.querySelector('.frame-rest')!.getAttribute('data-t-last')),
      }));
    await page.waitForFunction(() => Number(document.querySelector('.frame-rest')?.getAttribute('data-decimation')) >= 2, undefined, {
      timeout: 150_000,
      polling: 200,
    });
    const early = await snapshot();
    // still running, still answering
    expect(await page.evaluate(() => document.documentElement.dataset.state)).toBe('busy');
    // a run this long says how far it is and how long it has left, and the bar goes at the end
    // (the bar comes once the run has taken 0.5 s: the buffer can thin before that)
    const progress = page.locator('#run-progress');
    await expect.poll(() => progress.isVisible(), { timeout: 10_000 }).toBe(true);
    expect(await progress.locator('.run-progress-text').textContent()).toMatch(/^computing t = [\d.e+]+ of [\d.e+]+ · \d+ (s|min) left$/);
    const value = await progress.locator('progress').evaluate((p) => (p as HTMLProgressElement).value);
    expect(value).toBeGreaterThan(0);
    expect(value).toBeLessThan(1);
    await waitIdle(page, 170_000);
    expect(await progress.isVisible()).toBe(false);
    const end = await snapshot();
    expect(end.t).toBe(SOAK_T);
    expect(end.points).toBeLessThanOrEqual(40_000);
    expect(end.decimation).toBeGreaterThanOrEqual(Math.floor(SOAK_SAMPLES / 40_000));
    // five times the samples of `early` have streamed in; kept, they would add > 40 MB
    expect(
      end.heap - early.heap,
      `heap ${(early.heap / 1e6).toFixed(1)} MB at t ≈ ${early.t.toFixed(0)} (${early.points} samples), ${(end.heap / 1e6).toFixed(1)} MB at the end`,
    ).toBeLessThan(10e6);
    expect(seen.consoleErrors).toEqual([]);
    console.log(
      `T = ${SOAK_T} run: ${((Date.now() - t0) / 1000).toFixed(0)} s; at t ≈ ${early.t.toFixed(0)} ${early.points} samples kept, JS heap after GC ${(early.heap / 1e6).toFixed(1)} MB; at t = ${SOAK_T} ${end.points} samples (decimation ${end.decimation}), JS heap after GC ${(end.heap / 1e6).toFixed(1)} MB`,
    );
    await browser.close();
  }, 200_000);
});

describe('a 512×512 map', () => {
  it('completes with every cell known', async () => {
    const page = await env.browser.newPage({ viewport: { width: 1280, height: 900 } });
    await installHeapProbe(page);
    await page.goto(`${env.url}?v=1&res=512&mapT=20&T=20&portrait=0&play=0`);
    await waitIdle(page, 150_000);
    const map = await page.evaluate(() => {
      const d = (window as unknown as { __rototaxis: { mapData: () => { codes: number[] } } }).__rototaxis.mapData();
      return { n: d.codes.length, unknown: d.codes.filter((c) => c > 2).length };
    });
    expect(map).toEqual({ n: 512 * 512, unknown: 0 });
    const heap = await page.evaluate(() => heapAfterGc());
    console.log(`512×512 map: JS heap after GC ${(heap / 1e6).toFixed(1)} MB`);
    await page.close();
  });
});
