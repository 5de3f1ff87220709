// Debian's Chromium under playwright-core, with the flags this machine needs.
import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll } from 'vitest';
import { launchChromium, startPreview } from '../../scripts/chromium.mjs';

export const launch = launchChromium;

export interface Watched {
  consoleErrors: string[];
  failedRequests: string[];
}

/** Record console errors, page errors and failed requests. */
export function watch(page: Page): Watched {
  const w: Watched = { consoleErrors: [], failedRequests: [] };
  page.on('console', (m) => {
    if (m.type() === 'error') w.consoleErrors.push(m.text());
  });
  page.on('pageerror', (e) => w.consoleErrors.push(String(e)));
  page.on('requestfailed', (r) => w.failedRequests.push(`${r.url()} ${r.failure()?.errorText ?? ''}`));
  page.on('response', (r) => {
    if (r.status() >= 400) w.failedRequests.push(`${r.url()} ${r.status()}`);
  });
  return w;
}

/** Wait until the page says everything shown is complete: <html data-state="idle">. */
export async function waitIdle(page: Page, timeout = 30_000): Promise<void> {
  await page.waitForFunction(() => document.documentElement.dataset.state === 'idle', undefined, { timeout });
}

/**
 * Scroll to a view as a person does (its top at the top of the screen) and wait until it and
 * everything else shown is complete. A section below the screen starts its work only when it
 * comes near (web/src/app/deferral.ts), so a test looks at it the way a person does: after
 * scrolling to it, never by reading it from below the screen.
 */
export async function seeView(page: Page, selector: string, timeout = 60_000): Promise<void> {
  await page
    .locator(selector)
    .first()
    .evaluate((e) => e.scrollIntoView({ block: 'start', behavior: 'instant' }));
  await page.waitForFunction((sel) => !document.querySelector(sel)?.closest('[data-deferred]'), selector, { timeout });
  await waitIdle(page, timeout);
}

export interface Environment {
  browser: Browser;
  url: string;
}

/** One Chromium and one preview server per test file, started before its tests and closed after. */
export function useEnvironment(): Environment {
  const env = {} as Environment;
  let close: (() => Promise<void>) | null = null;
  beforeAll(async () => {
    const server = await startPreview();
    close = server.close;
    env.url = server.url;
    env.browser = await launchChromium();
  });
  afterAll(async () => {
    await env.browser?.close();
    await close?.();
  });
  return env;
}
