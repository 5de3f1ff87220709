// Screenshot one element of the built explorer: node scripts/shot-element.mjs "<query>" "<selector>" out.png [width] [height]
import { launchChromium, startPreview, waitIdle } from './chromium.mjs';

const [query = '', selector = 'body', out = 'shot.png', w = '1280', h = '900'] = process.argv.slice(2);
const server = await startPreview();
const browser = await launchChromium();
const page = await browser.newPage({ viewport: { width: Number(w), height: Number(h) } });
await page.goto(`${server.url}${query}`);
await waitIdle(page);
await page.locator(selector).first().screenshot({ path: out });
await browser.close();
await server.close();
