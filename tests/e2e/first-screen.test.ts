// The first screen a person sees, measured: on a phone's first visit (360×740, 390×844) and on a
// laptop (1366×768), the swimmer is on the first screen, nothing jumps while the page loads
// (cumulative layout shift through a `layout-shift` PerformanceObserver), every touch target is
// a finger's size, an error is readable, the default view carries no engine jargon, and no
// console error is logged.
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { useEnvironment, waitIdle, watch } from './browser';

const env = useEnvironment();

const SCREENS = [
  { name: 'phone 360', viewport: { width: 360, height: 740 }, touch: true },
  { name: 'phone 390', viewport: { width: 390, height: 844 }, touch: true },
  { name: 'laptop 1366', viewport: { width: 1366, height: 768 }, touch: false },
];

/** Record every layout shift from the first paint on (before the page's own script runs). */
async function recordShifts(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const w = window as unknown as { __shifts: { value: number; t: number; sources: string[] }[] };
    w.__shifts = [];
    new PerformanceObserver((list) => {
      for (const e of list.getEntries() as unknown as { value: number; hadRecentInput: boolean; startTime: number; sources?: { node?: Node }[] }[]) {
        if (e.hadRecentInput) continue;
        const sources = (e.sources ?? []).map((s) => {
          const n = s.node as Element | undefined;
          return n
            ? `${n.nodeName.toLowerCase()}${n.id ? `#${n.id}` : ''}${n.className && typeof n.className === 'string' ? `.${n.className.split(' ')[0]}` : ''}`
            : '?';
        });
        w.__shifts.push({ value: e.value, t: e.startTime, sources });
      }
    }).observe({ type: 'layout-shift', buffered: true });
  });
}

/** The largest session window of shifts (gaps under 1 s, windows under 5 s): CLS as Chrome
 *  reports it. */
function cls(shifts: { value: number; t: number }[]): number {
  let best = 0;
  let current = 0;
  let start = -Infinity;
  let last = -Infinity;
  for (const s of shifts) {
    if (s.t - last > 1000 || s.t - start > 5000) {
      current = 0;
      start = s.t;
    }
    current += s.value;
    last = s.t;
    best = Math.max(best, current);
  }
  return best;
}

describe('the first screen', () => {
  for (const screen of SCREENS) {
    it(`${screen.name}: the swimmer on the first screen, no layout shift, finger-sized targets, no jargon`, async () => {
      const context = await env.browser.newContext({
        viewport: screen.viewport,
        hasTouch: screen.touch,
        isMobile: screen.touch,
        deviceScaleFactor: 1,
      });
      const page = await context.newPage();
      const seen = watch(page);
      await recordShifts(page);
      // a first visit: nothing in localStorage, the default link
      await page.goto(env.url);
      await waitIdle(page, 60_000);
      const shifts = await page.evaluate(() => (window as unknown as { __shifts: { value: number; t: number; sources: string[] }[] }).__shifts);
      const score = cls(shifts);
      expect(score, `layout shifts: ${JSON.stringify(shifts.filter((s) => s.value > 0.001))}`).toBeLessThanOrEqual(0.05);
      // the animated swimmer: the rest frame's plot is on the first screen, its centre inside it
      const frame = (await page.locator('.frame-rest svg').first().boundingBox())!;
      expect(frame.y, 'the rest frame starts on the first screen').toBeLessThan(screen.viewport.height * 0.5);
      expect(frame.y + frame.height / 2, "the swimmer's centre is on the first screen").toBeLessThan(screen.viewport.height);
      // the first visit's line is on screen, over the frames, with the legend one tap away
      const welcome = page.locator('#welcome');
      expect(await welcome.isVisible()).toBe(true);
      expect(await welcome.locator('.symbol-legend').isVisible()).toBe(false);
      // the header is one line on a phone
      const header = (await page.locator('header.top').boundingBox())!;
      if (screen.touch) expect(header.height, 'the header').toBeLessThanOrEqual(64);
      // every visible target on touch is a finger's size: links and buttons of the page
      if (screen.touch) {
        const small = await page.evaluate(() => {
          const out: string[] = [];
          for (const e of document.querySelectorAll<HTMLElement>('a[href], button, select, summary, input')) {
            const r = e.getBoundingClientRect();
            if (r.width === 0 || r.height === 0 || getComputedStyle(e).visibility === 'hidden') continue;
            // a range input is as tall as its thumb's target; an inline link within text is not a control
            if (e.closest('p, dd, .scene-card, figcaption')) continue;
            if (r.height < 44 - 0.5)
              out.push(`${e.tagName.toLowerCase()} "${(e.textContent ?? '').trim().slice(0, 30)}" ${Math.round(r.width)}×${Math.round(r.height)}`);
          }
          return out;
        });
        expect(small).toEqual([]);
      }
      // no engine jargon in the default view: the map's tiles, cells/s and kernel are in its details
      const map = page.locator('#phasemap .map-progress');
      if ((await page.locator('#phasemap').count()) > 0) expect(await map.isVisible()).toBe(false);
      // an error is readable on a phone: at least 16 px
      if (screen.touch) {
        // the phone's strip, beside the views
        await page.fill('#quick-m', '-1');
        await page.press('#quick-m', 'Enter');
        const error = page.locator('#quick .control[data-key="m"] .control-error');
        await error.waitFor({ state: 'visible' });
        const size = await error.evaluate((e) => parseFloat(getComputedStyle(e).fontSize));
        expect(size).toBeGreaterThanOrEqual(16);
      }
      await page.screenshot({ path: `test-results/first-screen-${screen.viewport.width}.png` });
      expect(seen.consoleErrors).toEqual([]);
      await context.close();
    });
  }

  it('laptop 1366×900: no view lies over another anywhere down the page, the parameter planes on', async () => {
    const page = await env.browser.newPage({ viewport: { width: 1366, height: 900 } });
    const seen = watch(page);
    await page.goto(`${env.url}?v=1&plane=1`);
    await waitIdle(page, 60_000);
    // the phase portrait far below the first screen is not drawn at load, only when it comes near
    const orbits = () => page.locator('#view-portrait .orbits path').count();
    expect(await orbits(), 'the portrait drawn while far below the screen').toBe(0);
    const height = await page.evaluate(() => document.documentElement.scrollHeight);
    for (let y = 0; y < height; y += 450) {
      await page.evaluate((top) => window.scrollTo(0, top), y);
      // the boxes as the person sees them at this scroll: any two views that share area
      const overlaps = await page.evaluate(() => {
        const blocks = [...document.querySelectorAll('.views > *')].filter((e) => e.getClientRects().length > 0 && !e.classList.contains('welcome'));
        const out: string[] = [];
        for (const [i, a] of blocks.entries()) {
          for (const b of blocks.slice(i + 1)) {
            const p = a.getBoundingClientRect();
            const q = b.getBoundingClientRect();
            const w = Math.min(p.right, q.right) - Math.max(p.left, q.left);
            const h = Math.min(p.bottom, q.bottom) - Math.max(p.top, q.top);
            if (w > 1 && h > 1) out.push(`${a.id || a.className} × ${b.id || b.className}: ${Math.round(w)}×${Math.round(h)}`);
          }
        }
        return out;
      });
      expect(overlaps, `scrolled to ${y}`).toEqual([]);
    }
    await page.waitForSelector('#view-portrait .portrait[data-levels]');
    expect(await orbits(), 'the portrait drawn once it came near').toBeGreaterThan(0);
    expect(seen.consoleErrors).toEqual([]);
    await page.close();
  });
});
