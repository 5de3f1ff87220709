// Debian's Chromium under playwright-core with the flags this machine needs, and `vite preview`
// of dist/ on a free port: shared by the browser tests, the benchmarks and the screenshot tools.
import { chromium } from 'playwright-core';
import { preview } from 'vite';

export const CHROMIUM = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';

/** Without the background-networking flags Chromium floods the closed network. */
export const CHROMIUM_ARGS = [
  '--headless',
  '--no-sandbox',
  '--disable-gpu',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  // window.gc(): the memory tests measure the heap after a full collection; and
  // performance.memory exact and current (without the flag Chromium rounds it to buckets and
  // updates it at most every few seconds, so a heap read after gc() can be an older, coarser value)
  '--js-flags=--expose-gc',
  '--enable-precise-memory-info',
];

export function launchChromium() {
  return chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS });
}

/**
 * Serve a build on 127.0.0.1: the test build (dist-test/, with the test hooks) or the production
 * one (dist/); resolves to its URL and a close function.
 */
export async function startPreview(mode = 'test') {
  const server = await preview({
    configFile: 'vite.config.ts',
    mode,
    preview: { port: 0, host: '127.0.0.1', strictPort: false, open: false },
    logLevel: 'error',
  });
  const address = server.httpServer.address();
  if (!address || typeof address === 'string') throw new Error('preview server has no port');
  return { url: `http://127.0.0.1:${address.port}/`, close: () => server.close() };
}

/** Wait for <html data-state="idle">. */
export function waitIdle(page, timeout = 120_000) {
  return page.waitForFunction(() => document.documentElement.dataset.state === 'idle', undefined, { timeout });
}
