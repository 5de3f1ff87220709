// The parameter planes (issue #16), as a researcher uses them: the stability plane and the
// confinement plane side by side, the numbers the CLI's (stability-map, fraction-map), the
// current point marked in both, the values under the pointer, and a click that moves the state.
import { execFileSync } from 'node:child_process';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { seeView, useEnvironment, waitIdle, watch } from './browser';

const env = useEnvironment();
const QUERY = '?v=1&plane=1&map=0&portrait=0&play=0&m=0.2&gr=0.2&plres=32&plfres=4&plic=8&mapT=60';

/** What the planes print (docs/cli.md): the codes or fractions, row-major, and the axes' values. */
function cli(args: string[]): { codes: number[]; confined_fraction: number[]; axes: Record<string, number[]> } {
  return JSON.parse(execFileSync('wasm-core/target/release/rototaxis', args, { encoding: 'utf8', maxBuffer: 1 << 26 }));
}

type Planes = { __rototaxis: { planes: Record<'stability' | 'fraction', { data(): { codes: Uint8Array; values: Float64Array } | null }> } };
const data = (page: Page, which: 'stability' | 'fraction') =>
  page.evaluate((w) => {
    const d = (window as unknown as Planes).__rototaxis.planes[w].data()!;
    return { codes: Array.from(d.codes), values: Array.from(d.values) };
  }, which);

describe('the parameter planes', () => {
  it('show the stable circles and the confined fraction over (m, γ_R), the CLI numbers, linked to the state', async () => {
    const page = await env.browser.newPage({ viewport: { width: 1366, height: 900 } });
    const seen = watch(page);
    await page.goto(`${env.url}${QUERY}`);
    await waitIdle(page, 120_000);
    const stability = page.locator('#stability-plane');
    const fraction = page.locator('#fraction-plane');
    await seeView(page, '#stability-plane', 120_000);
    expect(await stability.isVisible()).toBe(true);
    const a = (await stability.boundingBox())!;
    const b = (await fraction.boundingBox())!;
    expect(Math.abs(a.y - b.y)).toBeLessThan(4);
    expect(b.x).toBeGreaterThanOrEqual(a.x + a.width);
    expect(a.width).toBeGreaterThan(250);
    // the page's codes and fractions are the CLI's, bit for bit
    const s = cli([
      'stability-map',
      '--gamma',
      '0.5',
      '--mu',
      '1',
      '--m-min',
      '0.02',
      '--m-max',
      '1',
      '--gr-min',
      '0.05',
      '--gr-max',
      '1',
      '--nx',
      '32',
      '--ny',
      '32',
    ]);
    expect((await data(page, 'stability')).codes).toEqual(s.codes);
    // B+ stable somewhere and not everywhere: the m* contour is drawn
    expect(s.codes.some((c) => (c & 4) !== 0) && s.codes.some((c) => (c & 4) === 0)).toBe(true);
    expect((await stability.locator('path.walls').getAttribute('d'))?.length).toBeGreaterThan(20);
    const f = cli([
      'fraction-map',
      ...['--gamma', '0.5', '--mu', '1', '--m-min', '0.02', '--m-max', '1', '--nx', '4', '--gr-min', '0.05', '--gr-max', '1', '--ny', '4'],
      ...['--ic-n', '8', '--t', '60', '--threads', '2'],
    ]);
    expect((await data(page, 'fraction')).values).toEqual(f.confined_fraction);
    // the current point, marked in both planes; the comparison B's too once there is one
    for (const plane of [stability, fraction]) expect(await plane.locator('.ic-marker').getAttribute('visibility')).toBe('visible');
    for (const plane of [stability, fraction]) expect(await plane.locator('.ic-marker-b').getAttribute('visibility')).toBe('hidden');
    // the values under the pointer
    const canvas = (await stability.locator('canvas').boundingBox())!;
    await page.mouse.move(canvas.x + 0.5 * canvas.width, canvas.y + 0.5 * canvas.height);
    expect(await stability.locator('.map-readout').textContent()).toMatch(/^m = 0\.\d{3}, γ_R = 0\.\d{3}: (B\+ stable|A stable only|B± exist, none stable)/);
    await page.screenshot({ path: 'test-results/planes.png' });
    // a click sets m and γ_R to the point's values: the link, the sliders and the marker follow
    await page.mouse.click(canvas.x + 0.8 * canvas.width, canvas.y + 0.2 * canvas.height);
    await waitIdle(page, 60_000);
    const url = new URL(page.url());
    const m = Number(url.searchParams.get('m'));
    const gr = Number(url.searchParams.get('gr'));
    expect(m).toBeGreaterThan(0.7);
    expect(gr).toBeGreaterThan(0.7);
    expect(await page.locator('#ctl-m').inputValue()).toBe(String(m));
    const mark = (await stability.locator('.ic-marker').boundingBox())!;
    expect(Math.abs(mark.x + mark.width / 2 - (canvas.x + 0.8 * canvas.width))).toBeLessThan(canvas.width / 32 + 2);
    expect(seen.consoleErrors).toEqual([]);
    // with a comparison B, its point is marked in both planes too (a diamond)
    await page.goto(`${env.url}${QUERY}&cmp=m:0.5,gr:0.6`);
    await waitIdle(page, 120_000);
    await seeView(page, '#stability-plane', 120_000);
    for (const plane of [stability, fraction]) expect(await plane.locator('.ic-marker-b').getAttribute('visibility')).toBe('visible');
    const bMark = (await stability.locator('.ic-marker-b').boundingBox())!;
    const cross = (await stability.locator('.ic-marker').boundingBox())!;
    expect(bMark.x).toBeGreaterThan(cross.x + 20);
    expect(bMark.y).toBeLessThan(cross.y - 20);
    await page.close();
  });

  it('over (m, γ) in paper units (v0 = 1/γ): the codes of stability-map --g-min --g-max', async () => {
    const page = await env.browser.newPage({ viewport: { width: 1366, height: 900 } });
    await page.goto(`${env.url}?v=1&plane=1&ply=g&map=0&portrait=0&play=0&gr=0.25&plm0=0.05&plm1=0.6&ply0=0.2&ply1=1.2&plres=16&plfres=2&plic=4&mapT=20`);
    await waitIdle(page, 120_000);
    await seeView(page, '#stability-plane', 120_000);
    expect(await page.locator('#stability-plane .axis-label-y').textContent()).toBe('γ');
    const s = cli([
      'stability-map',
      '--gamma-r',
      '0.25',
      '--mu',
      '1',
      '--m-min',
      '0.05',
      '--m-max',
      '0.6',
      '--g-min',
      '0.2',
      '--g-max',
      '1.2',
      '--nx',
      '16',
      '--ny',
      '16',
    ]);
    expect(s.axes.gamma).toHaveLength(16);
    expect((await data(page, 'stability')).codes).toEqual(s.codes);
    // a click sets γ, and v0 follows it in paper units
    await page.locator('#stability-plane').scrollIntoViewIfNeeded();
    const canvas = (await page.locator('#stability-plane canvas').boundingBox())!;
    await page.mouse.click(canvas.x + 0.5 * canvas.width, canvas.y + 0.5 * canvas.height);
    await waitIdle(page, 60_000);
    const g = Number(new URL(page.url()).searchParams.get('g'));
    expect(g).toBeGreaterThan(0.6);
    expect(g).toBeLessThan(0.8);
    await page.close();
  });
});
