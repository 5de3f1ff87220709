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
});
