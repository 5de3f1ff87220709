// Page metrics for the notes: load → first trajectory drawn, frame rate while animating.
// node scripts/measure-page.mjs [query]
import { launchChromium, startPreview, waitIdle } from './chromium.mjs';

const query = process.argv[2] ?? '?v=1&m=0.05&T=2000';
const server = await startPreview();
const browser = await launchChromium();
const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
const t0 = Date.now();
await page.goto(`${server.url}${query}`);
await page.waitForFunction(() => Number.isFinite(window.__rototaxis?.firstTrajectoryMs));
const first = await page.evaluate(() => window.__rototaxis.firstTrajectoryMs);
await waitIdle(page);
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
console.log(
  `page ${query}: first trajectory drawn ${first.toFixed(0)} ms after navigation started; idle ${idle} ms after navigation; ${fps.toFixed(1)} frames/s while animating (player ${playerFps.toFixed(1)})`,
);
await browser.close();
await server.close();
