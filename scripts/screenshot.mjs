// Screenshot the built explorer: node scripts/screenshot.mjs "<query>" out.png [width] [height] [full|wait|returning]
// (`returning`: as a returning visitor, without the first visit's welcome)
import { launchChromium, startPreview, waitIdle } from './chromium.mjs';

/** The localStorage key of web/src/app/welcome.ts: the welcome was seen. */
const WELCOME_SEEN = 'rototaxis.welcomed';

const [query = '', out = 'shot.png', w = '1280', h = '800', extra = ''] = process.argv.slice(2);
const server = await startPreview();
const browser = await launchChromium();
const page = await browser.newPage({ viewport: { width: Number(w), height: Number(h) } });
if (extra === 'returning') await page.addInitScript((key) => localStorage.setItem(key, '1'), WELCOME_SEEN);
page.on('console', (m) => m.type() === 'error' && console.log('console error:', m.text()));
page.on('pageerror', (e) => console.log('page error:', String(e)));
const t0 = Date.now();
await page.goto(`${server.url}${query}`);
await waitIdle(page);
console.log('idle after', Date.now() - t0, 'ms');
await page.waitForTimeout(extra === 'wait' ? 3000 : 300);
await page.screenshot({ path: out, fullPage: extra === 'full' });
await browser.close();
await server.close();
