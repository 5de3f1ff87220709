// Page metrics for the notes: load → first trajectory drawn, frame rate while animating.
// node scripts/measure-page.mjs [query]
import { preview } from 'vite';
import { chromium } from 'playwright-core';

const query = process.argv[2] ?? '?v=1&m=0.05&T=2000';
const server = await preview({ configFile: 'vite.config.ts', preview: { port: 0, host: '127.0.0.1', open: false }, logLevel: 'error' });
const { port } = server.httpServer.address();
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
const t0 = Date.now();
await page.goto(`http://127.0.0.1:${port}/${query}`);
await page.waitForFunction(() => Number.isFinite(window.__rototaxis?.firstTrajectoryMs));
const first = await page.evaluate(() => window.__rototaxis.firstTrajectoryMs);
await page.waitForFunction(() => document.documentElement.dataset.state === 'idle', undefined, { timeout: 120000 });
const idle = Date.now() - t0;
// animate for 3 s and count frames
const fps = await page.evaluate(
  () =>
    new Promise((resolve) => {
      let frames = 0;
      const start = performance.now();
      const tick = (now) => {
        frames++;
        if (now - start < 3000) requestAnimationFrame(tick);
        else resolve((frames * 1000) / (now - start));
      };
      requestAnimationFrame(tick);
    }),
);
const playerFps = await page.evaluate(() => window.__rototaxis.fps);
console.log(`page ${query}: first trajectory drawn ${first.toFixed(0)} ms after navigation started; idle ${idle} ms after navigation; ${fps.toFixed(1)} frames/s while animating (player ${playerFps.toFixed(1)})`);
await browser.close();
await server.close();
