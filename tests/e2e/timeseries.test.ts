// The time series (Figs. 3c–f, 5e–f) as a person uses them: four panels over t from 0 to T, the
// values under the pointer (the same numbers as the trajectory's CSV), a drag that zooms all four
// to a time window and a double-click or "whole run" that goes back, a panel's PNG and SVG; on a
// phone, static plots a swipe scrolls past.
import { readFileSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { seeView, useEnvironment, waitIdle, watch } from './browser';

const env = useEnvironment();
const FIG5_RIGHT = '?v=1&m=0.15&g=0.5&gr=0.25&R0=2.5&th0=0&ph0=pi/4&T=200&play=0&map=0&portrait=0';
const PANELS = ['angles', 'rates', 'torque', 'radial'];

async function open(query: string, viewport = { width: 1366, height: 900 }): Promise<Page> {
  const page = await env.browser.newPage({ viewport });
  await page.goto(`${env.url}${query}`);
  await waitIdle(page, 60_000);
  await page.locator('#series').scrollIntoViewIfNeeded();
  return page;
}

/** Each panel's x tick values, as printed under its axis. */
const xTicks = (page: Page) =>
  page.$$eval('#series .series-plot', (plots) =>
    plots.map((p) => [...p.querySelectorAll('.axis-x .tick text')].map((t) => Number((t.textContent ?? '').replace('−', '-')))),
  );

/** A point inside panel `id`'s plot area, at fraction u of its width. */
async function at(page: Page, id: string, u: number): Promise<{ x: number; y: number }> {
  const box = (await page.locator(`.series-plot[data-panel=${id}] .series-brush .overlay`).boundingBox())!;
  return { x: box.x + u * box.width, y: box.y + box.height / 2 };
}

describe('the time series', () => {
  it('draws four panels over t from 0 to T, and the values under the pointer are the CSV’s', async () => {
    const page = await open(FIG5_RIGHT);
    const seen = watch(page);
    for (const ticks of await xTicks(page)) {
      expect(ticks[0]).toBe(0);
      expect(ticks.at(-1)).toBe(200);
    }
    const legends = await page.$$eval('#series .series-plot', (plots) =>
      plots.map((p) => [...p.querySelectorAll('.series-legend-name')].map((t) => t.textContent)),
    );
    expect(legends).toEqual([['φ (orientation)', 'θ (position)'], ['φ̇', 'θ̇'], ['τ'], ['Ṙ', 'v²', 'R']]);
    // every trace is a drawn line, thinned to at most four points per pixel column
    const paths = await page.$$eval('#series .series-trace', (ps) => ps.map((p) => (p.getAttribute('d') ?? '').split(/[ML]/).length - 1));
    expect(paths).toHaveLength(8);
    for (const n of paths) expect(n).toBeGreaterThan(200);
    // hover the torque panel: the tip names t and τ there
    const p = await at(page, 'torque', 0.5);
    await page.mouse.move(p.x, p.y);
    const tip = page.locator('.series-plot[data-panel=torque] ~ .series-tip');
    await expect.poll(() => tip.isVisible()).toBe(true);
    const [tLine, tauLine] = (await tip.textContent())!.split('\n');
    const t = Number(tLine.replace('t = ', ''));
    const tau = Number(tauLine.replace('τ = ', ''));
    expect(t).toBeGreaterThan(80);
    expect(t).toBeLessThan(120);
    // the same sample in the CSV a person downloads
    const [csv] = await Promise.all([page.waitForEvent('download'), page.click('#export-csv')]);
    const rows = readFileSync((await csv.path())!, 'utf8')
      .trim()
      .split('\n')
      .filter((l) => !l.startsWith('#'));
    const header = rows[0].split(',');
    const row = rows
      .slice(1)
      .map((r) => r.split(',').map(Number))
      .reduce((best, r) => (Math.abs(r[0] - t) < Math.abs(best[0] - t) ? r : best));
    expect(row[header.indexOf('torque')]).toBeCloseTo(tau, 3);
    await page.mouse.move(0, 0);
    await expect.poll(() => tip.isVisible()).toBe(false);
    expect(seen.consoleErrors).toEqual([]);
    await page.close();
  });

  it('zooms all four panels to a dragged time window; double-click and "whole run" go back', async () => {
    const page = await open(FIG5_RIGHT);
    const seen = watch(page);
    const drag = async (a: number, b: number) => {
      const p = await at(page, 'torque', a);
      const q = await at(page, 'torque', b);
      await page.mouse.move(p.x, p.y);
      await page.mouse.down();
      await page.mouse.move(q.x, q.y, { steps: 6 });
      await page.mouse.up();
      await waitIdle(page);
    };
    await drag(0.25, 0.5);
    for (const ticks of await xTicks(page)) {
      // 50 to 100 chosen: every tick inside it, and more than one
      expect(ticks.length).toBeGreaterThan(2);
      expect(Math.min(...ticks)).toBeGreaterThanOrEqual(45);
      expect(Math.max(...ticks)).toBeLessThanOrEqual(105);
    }
    const unzoom = page.locator('.series-unzoom');
    expect(await unzoom.evaluateAll((bs) => bs.filter((b) => !(b as HTMLElement).hidden).length)).toBe(4);
    // the animation cursor at t = 0 is outside the window: hidden
    expect(
      await page
        .locator('.series-cursor')
        .first()
        .evaluate((c) => getComputedStyle(c).visibility),
    ).toBe('hidden');
    await unzoom.first().click();
    await waitIdle(page);
    for (const ticks of await xTicks(page)) expect([ticks[0], ticks.at(-1)]).toEqual([0, 200]);
    expect(await unzoom.evaluateAll((bs) => bs.filter((b) => !(b as HTMLElement).hidden).length)).toBe(0);
    await drag(0.6, 0.8);
    expect(Math.min(...(await xTicks(page))[0])).toBeGreaterThan(100);
    const p = await at(page, 'angles', 0.5);
    await page.mouse.dblclick(p.x, p.y);
    await waitIdle(page);
    for (const ticks of await xTicks(page)) expect([ticks[0], ticks.at(-1)]).toEqual([0, 200]);
    expect(seen.consoleErrors).toEqual([]);
    await page.close();
  });

  it('zoomed within its zoom again and again, stops at a window of four samples, its axis still labelled', async () => {
    const page = await open(FIG5_RIGHT);
    const seen = watch(page);
    // each drag keeps 2 % of the window: eight of them would leave 5e-12 of T
    for (let i = 0; i < 8; i++) {
      const p = await at(page, 'torque', 0.49);
      const q = await at(page, 'torque', 0.51);
      await page.mouse.move(p.x, p.y);
      await page.mouse.down();
      await page.mouse.move(q.x, q.y, { steps: 4 });
      await page.mouse.up();
      await waitIdle(page);
    }
    // the window stops at four samples' spacing: every panel still has labelled ticks inside it
    for (const ticks of await xTicks(page)) {
      expect(ticks.length).toBeGreaterThanOrEqual(2);
      expect(ticks.every(Number.isFinite)).toBe(true);
      const span = Math.max(...ticks) - Math.min(...ticks);
      expect(span).toBeGreaterThan(1e-6);
      expect(span).toBeLessThan(2);
    }
    expect(seen.consoleErrors).toEqual([]);
    await page.close();
  });

  it('draws all four panels at the ends of the doubles (m = 1e-300: a torque of 1e-300), their y labels in powers of ten', async () => {
    const page = await open('?v=1&model=overdamped&m=1e-300&g=1&gr=1&R0=5&th0=pi/4&ph0=0&T=60&v0=1&map=0&play=0&portrait=0');
    const seen = watch(page);
    const yLabels = await page.$$eval('#series .series-plot', (plots) =>
      plots.map((p) => [...p.querySelectorAll('.axis-y .tick text')].map((t) => t.textContent ?? '')),
    );
    expect(yLabels).toHaveLength(4);
    for (const labels of yLabels) expect(labels.length).toBeGreaterThanOrEqual(2);
    // the torque panel (the third): labels like 1e-290, not a row of zeros
    expect(yLabels[2].some((l) => /e-/.test(l))).toBe(true);
    expect(seen.consoleErrors).toEqual([]);
    await page.close();
  });

  it('exports a panel as PNG and as SVG, with its title and legend', async () => {
    const page = await open(FIG5_RIGHT);
    await page.hover('.series-plot[data-panel=radial]');
    const figure = page.locator('figure.series', { has: page.locator('[data-panel=radial]') });
    const [png] = await Promise.all([page.waitForEvent('download'), figure.getByRole('button', { name: 'PNG of time-series-radial' }).click()]);
    expect(png.suggestedFilename()).toBe('time-series-radial.png');
    expect(
      readFileSync((await png.path())!)
        .subarray(0, 4)
        .toString('hex'),
    ).toBe('89504e47');
    const [svg] = await Promise.all([page.waitForEvent('download'), figure.getByRole('button', { name: 'SVG of time-series-radial' }).click()]);
    const text = readFileSync((await svg.path())!, 'utf8');
    expect(text).toContain('R, Ṙ and v² (Fig. 3f)');
    expect(text).toContain('>v²<');
    expect(text).toContain('stroke-dasharray');
    await page.close();
  });

  it('on a phone: static plots (no drag handler holds a swipe), one panel per row, all of them drawn', async () => {
    const context = await env.browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
    const page = await context.newPage();
    await page.goto(`${env.url}${FIG5_RIGHT}`);
    await waitIdle(page, 60_000);
    // below the phone's first screen: drawn once scrolled to
    await seeView(page, '#series');
    expect(await page.locator('#series .series-brush').count()).toBe(0);
    const boxes = await page.$$eval('#series .series-plot', (ps) => ps.map((p) => p.getBoundingClientRect().toJSON() as DOMRect));
    expect(boxes.map((b) => b.width)).toEqual(boxes.map(() => boxes[0].width));
    for (const [i, b] of boxes.entries()) {
      expect(b.right).toBeLessThanOrEqual(390);
      if (i > 0) expect(b.top).toBeGreaterThan(boxes[i - 1].bottom);
    }
    expect(await page.$$eval('#series .series-plot', (ps) => ps.map((p) => (p as HTMLElement).dataset.panel))).toEqual(PANELS);
    expect(await page.locator('#series .series-trace').count()).toBe(8);
    await context.close();
  });

  it('are drawn without Plotly: the default page never fetches it, Fig. 6 does', async () => {
    const fetched = async (query: string) => {
      const page = await env.browser.newPage();
      const urls: string[] = [];
      page.on('request', (r) => urls.push(r.url()));
      await page.goto(`${env.url}${query}`);
      await waitIdle(page, 60_000);
      await page.close();
      return urls.filter((u) => /plotly/i.test(u));
    };
    expect(await fetched(FIG5_RIGHT)).toEqual([]);
    expect((await fetched('?v=1&stab=1&map=0&portrait=0&play=0')).length).toBe(1);
  });
});
