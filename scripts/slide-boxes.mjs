// Print the boxes of every scene of the lecture in presentation mode at the given viewports:
// node scripts/slide-boxes.mjs [1920x1080,1280x720] [scenes 1-7] [shots dir]
import { launchChromium, startPreview, waitIdle } from './chromium.mjs';

const sizes = (process.argv[2] ?? '1920x1080,1366x768,1280x720').split(',').map((s) => s.split('x').map(Number));
const scenes = (process.argv[3] ?? '1,2,3,4,5,6,7').split(',').map(Number);
const shots = process.argv[4] ?? '';
const server = await startPreview();
const browser = await launchChromium();
for (const [w, h] of sizes) {
  const page = await browser.newPage({ viewport: { width: w, height: h } });
  page.on('console', (m) => m.type() === 'error' && console.log('console error:', m.text()));
  for (const n of scenes) {
    await page.goto(`${server.url}?scene=${n}&pres=1&theme=projector`);
    await waitIdle(page);
    const boxes = await page.evaluate(() => {
      const r = (el) => {
        const b = el.getBoundingClientRect();
        return `${Math.round(b.left)},${Math.round(b.top)} ${Math.round(b.width)}×${Math.round(b.height)}`;
      };
      const out = { scroll: `${document.documentElement.scrollWidth}×${document.documentElement.scrollHeight}` };
      for (const el of document.querySelectorAll('.views > *')) if (el.getClientRects().length) out[el.id || el.className] = r(el);
      for (const sel of ['.frame', '.series-plot', '.phasemap-plot', '.portrait-plot', '.stability-plot', '.accuracy-plot']) {
        for (const [i, el] of [...document.querySelectorAll(sel)].entries()) if (el.getClientRects().length) out[`${sel}${i}`] = r(el);
      }
      out.font = getComputedStyle(document.querySelector('.scene-text')).fontSize;
      return out;
    });
    console.log(`${w}×${h} scene ${n}`, JSON.stringify(boxes));
    if (shots) await page.screenshot({ path: `${shots}/s${n}-${w}.png` });
  }
  await page.close();
}
await browser.close();
await server.close();
