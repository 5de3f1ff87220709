// Screenshot one element of the built explorer: node scripts/shot-element.mjs "<query>" "<selector>" out.png [width] [height]
import { preview } from 'vite';
import { chromium } from 'playwright-core';

const [query = '', selector = 'body', out = 'shot.png', w = '1280', h = '900'] = process.argv.slice(2);
const server = await preview({ configFile: 'vite.config.ts', preview: { port: 0, host: '127.0.0.1', open: false }, logLevel: 'error' });
const { port } = server.httpServer.address();
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
const page = await browser.newPage({ viewport: { width: Number(w), height: Number(h) } });
await page.goto(`http://127.0.0.1:${port}/${query}`);
await page.waitForFunction(() => document.documentElement.dataset.state === 'idle', undefined, { timeout: 120000 });
await page.locator(selector).first().screenshot({ path: out });
await browser.close();
await server.close();
