// The comparison (issue #16): a second parameter set B over the first, as a person uses it —
// from the gallery's Fig. 5 left-against-right link, or by keeping the current state as B and
// moving on; B's path in both frames, its time series over the first's, its words under the
// frames, and all of it in the link; the trajectory exports with B beside the first run.
import { readFileSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { COMPARISONS } from '../../web/src/state/presets';
import { useEnvironment, waitIdle, watch } from './browser';
import { seenPixels } from './frame-pixels';

const env = useEnvironment();

async function open(query: string): Promise<Page> {
  const page = await env.browser.newPage({ viewport: { width: 1366, height: 900 } });
  await page.goto(`${env.url}${query}`);
  await waitIdle(page, 60_000);
  return page;
}

/** Pixels in B's purple on a frame's canvas. */
const purple = async (page: Page, frame: 'rest' | 'rotating') => (await seenPixels(page, `.frame-${frame}`, 'purple'))[0];

describe('the comparison B', () => {
  it('Fig. 5 left against right: B on its epicycles over the locked circle, in both frames and the time series', async () => {
    const page = await open('?v=1&map=0&portrait=0&play=0');
    const seen = watch(page);
    const link = page.locator(`a[data-comparison="${COMPARISONS[0].id}"]`);
    await Promise.all([page.waitForURL(/cmp=m:0\.05/), link.click()]);
    await waitIdle(page, 60_000);
    expect(await page.locator('#compare-bar .compare-text').textContent()).toBe('B: m = 0.05 (purple, dashed)');
    for (const f of ['rest', 'rotating'] as const) {
      expect(Number(await page.getAttribute(`.frame-${f}`, 'data-comparison'))).toBeGreaterThan(1000);
      expect(await purple(page, f)).toBeGreaterThan(200);
    }
    // every time-series panel has B's traces over the first's, named in its legend
    const names = await page.evaluate(() =>
      [...document.querySelectorAll('#series .series-plot')].map((d) => [...d.querySelectorAll('.series-legend-name')].map((t) => t.textContent ?? '')),
    );
    expect(names.length).toBeGreaterThanOrEqual(4);
    for (const panel of names) expect(panel.some((n) => n.endsWith('(B)'))).toBe(true);
    // the trajectory exports hold B beside the first run, with B's inputs
    const [json] = await Promise.all([page.waitForEvent('download'), page.click('#export-json')]);
    const data = JSON.parse(readFileSync((await json.path())!, 'utf8'));
    expect([data.params.m, data.comparison.params.m, data.comparison.settings.t_end]).toEqual([0.15, 0.05, data.settings.t_end]);
    expect(data.comparison.series.r.length).toBeGreaterThan(1000);
    expect(data.comparison.series.r).not.toEqual(data.series.r);
    const [csv] = await Promise.all([page.waitForEvent('download'), page.click('#export-csv')]);
    const lines = readFileSync((await csv.path())!, 'utf8')
      .trim()
      .split('\n');
    expect(JSON.parse(lines.find((l) => l.startsWith('# comparison: '))!.slice('# comparison: '.length)).params.m).toBe(0.05);
    const header = lines.find((l) => !l.startsWith('#'))!.split(',');
    expect(header.slice(0, 2)).toEqual(['t', 'x']);
    expect(header.slice(13, 15)).toEqual(['B_t', 'B_x']);
    const rIndex = header.indexOf('B_r');
    const firstRow = lines[lines.findIndex((l) => !l.startsWith('#')) + 1].split(',');
    expect(Number(firstRow[rIndex])).toBe(data.comparison.series.r[0]);
    await page.locator('#frames').screenshot({ path: 'test-results/comparison-fig5.png' });
    expect(seen.consoleErrors).toEqual([]);
    await page.close();
  });

  it('keeps this state as B while the first set moves on, and clears it; the link holds it', async () => {
    const page = await open('?v=1&m=0.15&map=0&portrait=0&play=0');
    expect(await page.locator('#compare-bar .compare-text').textContent()).toBe('Comparison: none');
    await page.getByRole('button', { name: 'Compare: keep this as B' }).click();
    await waitIdle(page, 60_000);
    expect(new URL(page.url()).searchParams.get('cmp')).toBe('m:0.15');
    // the first set moves: B stays
    await page.fill('#ctl-m', '0.3');
    await page.press('#ctl-m', 'Enter');
    await waitIdle(page, 60_000);
    expect(await page.locator('#compare-bar .compare-text').textContent()).toBe('B: m = 0.15 (purple, dashed)');
    expect(new URL(page.url()).searchParams.get('cmp')).toBe('m:0.15');
    // a reload of the link shows the same
    await page.reload();
    await waitIdle(page, 60_000);
    expect(await page.locator('#compare-bar .compare-text').textContent()).toBe('B: m = 0.15 (purple, dashed)');
    expect(await purple(page, 'rest')).toBeGreaterThan(200);
    await page.getByRole('button', { name: 'Clear B' }).click();
    await waitIdle(page, 60_000);
    expect(new URL(page.url()).searchParams.get('cmp')).toBeNull();
    expect(await purple(page, 'rest')).toBe(0);
    // a bad B is named, the page works on
    await page.goto(`${env.url}?v=1&map=0&portrait=0&play=0&cmp=m:-2`);
    await waitIdle(page, 60_000);
    expect(await page.locator('#messages').textContent()).toContain('cmp = "m:-2" is not allowed (comma-separated key:value pairs of the parameters');
    await page.close();
  });

  it('B from a figure: choosing Fig. 5 left under the frames draws its epicycles over the first set', async () => {
    const page = await open('?v=1&m=0.15&map=0&portrait=0&play=0');
    const seen = watch(page);
    const picker = page.getByLabel('B from a figure');
    await picker.scrollIntoViewIfNeeded();
    expect(await picker.isVisible()).toBe(true);
    await picker.selectOption('fig5-left');
    await page.waitForURL(/cmp=m:0\.05/);
    await waitIdle(page, 60_000);
    expect(await page.locator('#compare-bar .compare-text').textContent()).toBe('B: m = 0.05 (purple, dashed)');
    expect(await purple(page, 'rest')).toBeGreaterThan(200);
    // the picker is back at its prompt, ready for another figure
    expect(await picker.inputValue()).toBe('');
    // an overdamped figure as B: its model is part of B
    await picker.selectOption('fig3');
    await waitIdle(page, 60_000);
    expect(new URL(page.url()).searchParams.get('cmp')).toContain('model:overdamped');
    expect(await page.locator('#compare-bar .compare-text').textContent()).toMatch(/^B: .*model = overdamped|^B: .*overdamped/);
    expect(await purple(page, 'rest')).toBeGreaterThan(200);
    expect(seen.consoleErrors).toEqual([]);
    await page.close();
  });
});
