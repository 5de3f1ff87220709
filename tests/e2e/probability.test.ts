// The noisy probability map (issue #15): beside the noise-free phase diagram, the fraction of K
// noisy realisations per cell confined at T. What the person sees: the two maps side by side,
// the count of realisations in the title, the colour bar, the dashed noise-free walls, the
// summary line; the numbers are the native CLI's; a noise move recomputes only the noisy map.
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { type Watched, useEnvironment, waitIdle, watch } from './browser';

const env = useEnvironment();

async function open(query: string, width = 1366): Promise<{ page: Page; seen: Watched }> {
  const page = await env.browser.newPage({ viewport: { width, height: 900 } });
  const seen = watch(page);
  await page.goto(`${env.url}${query}`);
  await waitIdle(page, 120_000);
  return { page, seen };
}

const QUERY = '?v=1&m=0.2&g=0.5&gr=0.2&Dt=1e-3&Dr=1e-3&seed=3&pmap=1&pK=16&res=32&mapT=100&play=0&portrait=0';

/** `rototaxis phase-diagram --realizations` for the same map: the probability per cell. */
function cli(noiseR: string): number[] {
  const out = execFileSync(
    'wasm-core/target/release/rototaxis',
    [
      'phase-diagram',
      ...['--m', '0.2', '--gamma', '0.5', '--gamma-r', '0.2', '--mu', '1', '--noise-t', '1e-3', '--noise-r', noiseR, '--seed', '3'],
      ...['--nx', '32', '--ny', '32', '--t', '100', '--realizations', '16'],
    ],
    { encoding: 'utf8', maxBuffer: 1 << 26 },
  );
  return JSON.parse(out).values;
}

describe('the noisy probability map', () => {
  it('stands beside the noise-free map with K realisations per cell, the CLI numbers and the noise-free walls', async () => {
    const { page, seen } = await open(QUERY);
    const main = page.locator('#phasemap');
    const noisy = page.locator('#probabilitymap');
    await noisy.scrollIntoViewIfNeeded();
    expect(await noisy.isVisible()).toBe(true);
    // side by side: the same top, the probability map to the right, neither over the other
    const a = (await main.boundingBox())!;
    const b = (await noisy.boundingBox())!;
    expect(Math.abs(a.y - b.y)).toBeLessThan(4);
    expect(b.x).toBeGreaterThanOrEqual(a.x + a.width);
    expect(b.width).toBeGreaterThan(200);
    expect(Math.abs(a.width - b.width)).toBeLessThan(4);
    expect(await main.locator('.map-title').textContent()).toBe('without noise');
    expect(await noisy.locator('.map-title').textContent()).toBe('with noise: P(confined), K = 16');
    expect(await noisy.getAttribute('data-realizations')).toBe('16');
    // the colour bar and its key, the dashed walls of the noise-free map, its own p = ½ contour
    expect(await noisy.locator('.probability-bar').isVisible()).toBe(true);
    expect(await noisy.locator('.probability-legend').textContent()).toContain('walls without noise');
    expect((await noisy.locator('path.walls-reference').getAttribute('d'))?.length).toBeGreaterThan(20);
    expect((await noisy.locator('path.walls').getAttribute('d'))?.length).toBeGreaterThan(20);
    const summary = page.locator('.probability-summary');
    expect(await summary.isVisible()).toBe(true);
    expect(await summary.textContent()).toMatch(
      /^K = 16: \d+\.\d % of the cells undecided \(0 < P < 1\), \d+\.\d % of those on a noise-free wall; \d+\.\d % change fate$/,
    );
    expect(Number(await summary.getAttribute('data-undecided'))).toBeGreaterThan(0);
    // the exports: every count, with its provenance; the page's probabilities are the CLI's
    const [json] = await Promise.all([page.waitForEvent('download'), noisy.getByRole('button', { name: 'JSON of the probability map' }).click()]);
    const data = JSON.parse(readFileSync((await json.path())!, 'utf8'));
    expect(data.realizations).toBe(16);
    expect(data.link).toContain('pmap=1');
    expect(data.counted.every((n: number) => n === 16)).toBe(true);
    const page32 = data.confined.map((c: number, i: number) => c / data.counted[i]);
    expect(page32).toEqual(cli('1e-3'));
    const [csv] = await Promise.all([page.waitForEvent('download'), noisy.getByRole('button', { name: 'CSV of the probability map' }).click()]);
    const lines = readFileSync((await csv.path())!, 'utf8')
      .trim()
      .split('\n');
    expect(lines[0]).toContain('Zheng and H. Löwen');
    expect(lines.find((l) => !l.startsWith('#'))).toBe('phi_int,R_int,confined,counted,probability');
    expect(lines.filter((l) => !l.startsWith('#')).length).toBe(1 + 32 * 32);
    // the hover readout says the probability of the cell under the pointer
    const canvas = (await noisy.locator('canvas').boundingBox())!;
    await page.mouse.move(canvas.x + 0.3 * canvas.width, canvas.y + 0.6 * canvas.height);
    expect(await noisy.locator('.map-readout').textContent()).toMatch(/^φ_int = -?\d\.\d{3}, R_int = \d\.\d{3}: P\(confined\) = [01]\.\d{3}$/);
    await page.locator('#phase').screenshot({ path: 'test-results/probability-map.png' });
    expect(seen.consoleErrors).toEqual([]);
    await page.close();
  });

  it('recomputes only the noisy map when the noise moves, and says what it needs without noise', async () => {
    const { page, seen } = await open(QUERY);
    const tiles = await page.evaluate(
      () => (window as unknown as { __rototaxis: { phase: { workerStats: { cells: number } } } }).__rototaxis.phase.workerStats.cells,
    );
    await page.locator('details[data-group="Noise"]').evaluate((d) => ((d as HTMLDetailsElement).open = true));
    const set = async (id: string, value: string) => {
      await page.locator(`#ctl-${id}`).fill(value);
      await page.locator(`#ctl-${id}`).press('Enter');
    };
    await set('Dr', '2e-3');
    await waitIdle(page, 120_000);
    const after = await page.evaluate(
      () => (window as unknown as { __rototaxis: { phase: { workerStats: { cells: number } } } }).__rototaxis.phase.workerStats.cells,
    );
    // the noise-free map came from the cache: only the probability map's tiles were computed
    // (32² at 8, then 32² at 8 more: 2 × 1024 cells)
    expect(after - tiles).toBe(2 * 32 * 32);
    const [json] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'JSON of the probability map' }).click()]);
    const data = JSON.parse(readFileSync((await json.path())!, 'utf8'));
    expect(data.confined.map((c: number, i: number) => c / data.counted[i])).toEqual(cli('2e-3'));
    // without noise there is nothing to estimate: the note says what to set, the map is gone
    await set('Dt', '0');
    await set('Dr', '0');
    await waitIdle(page, 60_000);
    expect(await page.locator('#probabilitymap').isVisible()).toBe(false);
    expect(await page.locator('.probability-note').textContent()).toContain('set D_t or D_r above 0');
    expect(await page.locator('.probability-note').isVisible()).toBe(true);
    expect(seen.consoleErrors).toEqual([]);
    await page.close();
  });
});
