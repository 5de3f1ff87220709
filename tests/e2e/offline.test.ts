// The one-file offline build, opened from file:// with no server: a trajectory and a small phase
// diagram are computed (classic inlined workers, WASM as a data: URL).
import { existsSync } from 'node:fs';
import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import type { Browser } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { launch, waitIdle, watch } from './browser';

const FILE = resolve('dist/offline/index.html');
let browser: Browser;

beforeAll(async () => {
  browser = await launch();
});

afterAll(async () => {
  await browser?.close();
});

describe('the offline build (dist/offline/index.html)', () => {
  it('runs a trajectory and a small phase diagram from file://', async () => {
    expect(existsSync(FILE)).toBe(true);
    const context = await browser.newContext({ offline: true });
    const page = await context.newPage();
    const seen = watch(page);
    const requests: string[] = [];
    page.on('request', (r) => {
      if (!r.url().startsWith('file:') && !r.url().startsWith('data:') && !r.url().startsWith('blob:')) requests.push(r.url());
    });
    await page.goto(`${pathToFileURL(FILE).href}?v=1&m=0.2&gr=0.2&res=16&play=0`);
    await waitIdle(page, 60_000);
    expect(Number(await page.getAttribute('.frame-rest', 'data-points'))).toBeGreaterThan(100);
    expect(await page.getAttribute('#phasemap', 'data-state')).toBe('idle');
    expect(await page.getAttribute('#phasemap', 'data-tiles-done')).toBe(await page.getAttribute('#phasemap', 'data-tiles-total'));
    const confined = Number(await page.getAttribute('#phasemap', 'data-confined'));
    expect(confined).toBeGreaterThan(0.1);
    expect(confined).toBeLessThan(0.6);
    expect(await page.locator('.theory tr[data-branch="B+"]').count()).toBe(1);
    expect(seen.consoleErrors).toEqual([]);
    expect(requests).toEqual([]);
    await context.close();
  });

  it('runs the lecture sequence from file://: a scene with its numbers, PageDown to the next', async () => {
    const context = await browser.newContext({ offline: true, viewport: { width: 1920, height: 1080 } });
    const page = await context.newPage();
    const seen = watch(page);
    await page.goto(`${pathToFileURL(FILE).href}?scene=4&pres=1&theme=projector`);
    await waitIdle(page, 60_000);
    expect(await page.locator('.scene-count').textContent()).toBe('Scene 4 of 7');
    expect(await page.locator('.scene-text').textContent()).toMatch(/m\* = 0\.0796\d/);
    await page.keyboard.press('PageDown');
    await page.waitForFunction(() => document.querySelector('.scene-count')?.textContent === 'Scene 5 of 7');
    await waitIdle(page, 120_000);
    expect(await page.getAttribute('#phasemap', 'data-tiles-done')).toBe(await page.getAttribute('#phasemap', 'data-tiles-total'));
    expect(new URL(page.url()).searchParams.get('scene')).toBe('5');
    expect(await page.evaluate(() => document.documentElement.dataset.pres)).toBe('1');
    expect(seen.consoleErrors).toEqual([]);
    await context.close();
  });
});
