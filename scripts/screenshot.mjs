// Screenshot the built explorer: node scripts/screenshot.mjs "<query>" out.png [width] [height]
import { preview } from 'vite';
import { chromium } from 'playwright-core';

const [query = '', out = 'shot.png', w = '1280', h = '800', extra = ''] = process.argv.slice(2);
const server = await preview({ configFile: 'vite.config.ts', preview: { port: 0, host: '127.0.0.1', open: false }, logLevel: 'error' });
const { port } = server.httpServer.address();
const browser = await chromium.launch({
  executablePath: '/usr/bin/chromium',
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
const page = await browser.newPage({ viewport: { width: Number(w), height: Number(h) } });
page.on('console', (m) => m.type() === 'error' && console.log('console error:', m.text()));
page.on('pageerror', (e) => console.log('page error:', String(e)));
const t0 = Date.now();
await page.goto(`http://127.0.0.1:${port}/${query}`);
await page.waitForFunction(() => document.documentElement.dataset.state === 'idle', undefined, { timeout: 60000 });
console.log('idle after', Date.now() - t0, 'ms', JSON.stringify(await page.evaluate(() => window.__rototaxis)));
if (extra === 'end') await page.evaluate(() => document.getElementById('play')?.click());
await page.waitForTimeout(extra === 'wait' ? 3000 : 300);
await page.screenshot({ path: out, fullPage: extra === 'full' });
await browser.close();
await server.close();
