// The explorer in headless Chromium: every test waits for <html data-state="idle">, never a sleep,
// then asserts on what the user sees.
import { mkdirSync, readFileSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { beforeAll, describe, expect, it } from 'vitest';
import { PRESETS } from '../../web/src/state/presets';
import { seeView, useEnvironment, waitIdle, watch, type Watched } from './browser';
import { seenPixels } from './frame-pixels';

const env = useEnvironment();
const SHOTS = 'test-results';

beforeAll(() => {
  mkdirSync(SHOTS, { recursive: true });
});

async function open(query: string, viewport = { width: 1280, height: 800 }): Promise<{ page: Page; seen: Watched }> {
  const page = await env.browser.newPage({ viewport });
  const seen = watch(page);
  await page.goto(`${env.url}${query}`);
  await waitIdle(page);
  return { page, seen };
}

/** Pixels of a frame's canvases that are not background: the drawn path. */
async function inkedPixels(page: Page, frame: 'rest' | 'rotating'): Promise<number> {
  return (await seenPixels(page, `.frame-${frame}`, 'any'))[0];
}

function messages(page: Page): Promise<string[]> {
  return page.$$eval('#messages li .text', (els) => els.map((e) => e.textContent ?? ''));
}

const fig5right = PRESETS.find((p) => p.id === 'fig5-right')!;

describe('the Fig. 5 (m = 0.15) link', () => {
  it('draws the trajectory in both frames and shows b ≈ 2.582 in the theory panel', async () => {
    const { page, seen } = await open(fig5right.query.replace('&T=200', '&T=200&play=0'));
    for (const f of ['rest', 'rotating'] as const) {
      const points = Number(await page.getAttribute(`.frame-${f}`, 'data-points'));
      expect(points).toBeGreaterThan(1000);
      expect(await inkedPixels(page, f)).toBeGreaterThan(500);
    }
    const bplus = page.locator('.theory tr[data-branch="B+"]');
    expect(Number(await bplus.getAttribute('data-b'))).toBeCloseTo(2.582, 3);
    expect(await bplus.getAttribute('data-stable')).toBe('true');
    expect(await page.locator('.theory tr[data-branch="B+"] td').first().textContent()).toBe('B+');
    // the time series are plotted from the same samples, once scrolled to
    await seeView(page, '#series');
    const panels = await page.$$eval('.series-plot', (els) => els.map((e) => Number((e as HTMLElement).dataset.points)));
    expect(panels).toHaveLength(4);
    for (const n of panels) expect(n).toBeGreaterThan(1000);
    await page.screenshot({ path: `${SHOTS}/fig5-right.png`, fullPage: true });
    // the trajectory exports carry their provenance and parse back
    const [csv] = await Promise.all([page.waitForEvent('download'), page.click('#export-csv')]);
    const lines = readFileSync((await csv.path())!, 'utf8')
      .trim()
      .split('\n');
    expect(lines[0]).toContain('Zheng and H. Löwen');
    expect(lines.find((l) => l.startsWith('# link: '))).toContain('play=0');
    // served from 127.0.0.1: the provenance says the link is local
    expect(lines.find((l) => l.startsWith('# link: '))).toContain('(local: opens only on this computer)');
    const header = lines.find((l) => !l.startsWith('#'))!;
    expect(header).toBe('t,x,y,x_rot,y_rot,phi,theta,phi_dot,theta_dot,r,r_dot,torque,v2');
    const [json] = await Promise.all([page.waitForEvent('download'), page.click('#export-json')]);
    const data = JSON.parse(readFileSync((await json.path())!, 'utf8'));
    expect(data.params.m).toBe(0.15);
    expect(data.engine).toMatch(/^\d+\.\d+\.\d+$/);
    // what made it, under the CLI's keys (docs/cli.md, "The contract"): its adaptive step has no
    // one integration
    expect([data.model, data.unused, data.settings.method.kind, data.integration]).toEqual(['inertial', ['seed'], 'dopri5', null]);
    expect(Object.keys(data.initial).sort()).toEqual(['init_velocity', 'phi0', 'r0', 'theta0']);
    expect(data.series.r).toHaveLength(lines.length - lines.indexOf(header) - 1);
    expect(seen.consoleErrors).toEqual([]);
    expect(seen.failedRequests).toEqual([]);
    await page.close();
  });
});

describe('moving the m slider', () => {
  it('rewrites the URL and redraws with the new mass', async () => {
    const { page, seen } = await open(`${fig5right.query}&play=0`);
    const before = await page.getAttribute('.theory tr[data-branch="A"]', 'data-b');
    const slider = page.locator('#controls .control[data-key="m"] input[type="range"]');
    await slider.focus();
    for (let i = 0; i < 40; i++) await page.keyboard.press('ArrowRight');
    await page.waitForFunction(() => /[?&]m=0\.1[6-9]|[?&]m=0\.[2-9]/.test(location.search));
    await waitIdle(page);
    const url = new URL(page.url());
    const m = Number(url.searchParams.get('m'));
    expect(m).toBeGreaterThan(0.15);
    expect(Number(await page.inputValue('#ctl-m'))).toBe(m);
    // branch A sits at R0 = γv0/(mω²) = 1/m: the theory panel follows the slider
    const after = await page.getAttribute('.theory tr[data-branch="A"]', 'data-b');
    expect(after).not.toBe(before);
    expect(Number(after)).toBeCloseTo(1 / m, 6);
    expect(seen.consoleErrors).toEqual([]);
    await page.close();
  });
});

describe('dragging in the rest frame', () => {
  it('places the swimmer by its start marker, and dragging its arrow aims it; elsewhere nothing moves', async () => {
    const { page } = await open(`${fig5right.query}&play=0&map=0`);
    const svg = page.locator('.frame-rest svg');
    const box = (await svg.boundingBox())!;
    // a drag that does not start on the swimmer changes nothing
    const before = page.url();
    await page.mouse.move(box.x + box.width * 0.3, box.y + box.height * 0.7);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width * 0.2, box.y + box.height * 0.2, { steps: 5 });
    await page.mouse.up();
    await waitIdle(page);
    expect(page.url()).toBe(before);
    // drag the start marker towards the upper right
    const marker = (await page.locator('.frame-rest .marker-initial').boundingBox())!;
    await page.mouse.move(marker.x + marker.width / 2, marker.y + marker.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width * 0.7, box.y + box.height * 0.3, { steps: 5 });
    await page.mouse.up();
    await waitIdle(page);
    const url = new URL(page.url());
    const r0 = Number(url.searchParams.get('R0'));
    const th0 = Number(url.searchParams.get('th0'));
    expect(r0).toBeGreaterThan(2.6);
    expect(th0).toBeGreaterThan(0.3);
    expect(th0).toBeLessThan(1.3);
    // the aim handle sits at the arrow tip of the initial position
    const handle = (await page.locator('.frame-rest .aim-handle').boundingBox())!;
    await page.mouse.move(handle.x + handle.width / 2, handle.y + handle.height / 2);
    await page.mouse.down();
    // aim straight down
    await page.mouse.move(handle.x, handle.y + 120, { steps: 5 });
    await page.mouse.up();
    await waitIdle(page);
    const ph0 = Number(new URL(page.url()).searchParams.get('ph0'));
    expect(ph0).toBeLessThan(-0.8);
    expect(ph0).toBeGreaterThan(-2.4);
    await page.close();
  });
});

describe('a link with bad values', () => {
  it('names each bad key, value and range, and the rest of the page works', async () => {
    const { page, seen } = await open('?v=1&m=-1&g=abc&mu=1e999&foo=<b>x</b>&T=50&play=0');
    const text = (await messages(page)).join('\n');
    expect(text).toContain('m = "-1" is not allowed (a number in (0, 1000])');
    expect(text).toContain('g = "abc" is not allowed (a number in (0, 1000])');
    expect(text).toContain('mu = "1e999" is not allowed (a number in [-1, 1])');
    expect(text).toContain('unknown key "foo" ignored');
    // shown as text, not as HTML
    expect(await page.locator('#messages b').count()).toBe(0);
    // defaults took their place and the swimmer was computed
    expect(await page.inputValue('#ctl-m')).toBe('0.15');
    expect(Number(await page.getAttribute('.frame-rest', 'data-points'))).toBeGreaterThan(500);
    expect(await page.locator('.theory tr[data-branch="B+"]').count()).toBe(1);
    // a bad number typed into a field is refused with its range, and the setting is kept
    await page.fill('#ctl-gr', '-3');
    await page.press('#ctl-gr', 'Enter');
    expect(await page.textContent('.control[data-key="gr"] .control-error')).toContain('γ_R = -3 is not allowed: a number in (0, 1000]');
    expect(new URL(page.url()).searchParams.get('gr')).toBeNull();
    await page.screenshot({ path: `${SHOTS}/bad-link.png` });
    expect(seen.consoleErrors).toEqual([]);
    expect(seen.failedRequests).toEqual([]);
    await page.close();
  });
});

describe('parameters the portrait cannot span', () => {
  it('say so in its place, with the core’s range, and a good value draws it again', async () => {
    // μ̃ = 10⁻⁶: R* = √(2 γ_R v0 /(m μ̃ l ω²)) ≈ 3·10⁵ l, past the portrait's 10⁴ l
    const { page, seen } = await open('?v=1&model=overdamped&m=0.01&gr=5&mu=0.000001&v0=10&l=0.1&play=0');
    await seeView(page, '#view-portrait');
    const note = page.locator('#view-portrait .failure-note');
    await expect.poll(() => note.isVisible()).toBe(true);
    expect(await note.textContent()).toContain('r_max = 822192.19');
    expect(await note.textContent()).toContain('is not allowed: a finite number in (0, 10000]');
    // the message where the figure was, and no drawing or caption of other parameters beside it
    const noteBox = (await note.boundingBox())!;
    const viewBox = (await page.locator('#view-portrait').boundingBox())!;
    expect(noteBox.y - viewBox.y).toBeLessThan(80);
    expect(await page.locator('#view-portrait svg').isVisible()).toBe(false);
    expect(await page.locator('#view-portrait figcaption').isVisible()).toBe(false);
    await page.fill('#ctl-mu', '1');
    await page.press('#ctl-mu', 'Enter');
    await seeView(page, '#view-portrait');
    expect(await note.isVisible()).toBe(false);
    expect(await page.locator('#view-portrait svg').isVisible()).toBe(true);
    expect(await page.locator('#view-portrait .orbits path').count()).toBe(14);
    expect(seen.consoleErrors).toEqual([]);
    await page.close();
  });
});

describe('a long run (T = 10⁴)', () => {
  it('stays interactive, is cancelled by a slider move and keeps its memory bounded', async () => {
    const page = await env.browser.newPage({ viewport: { width: 1280, height: 800 } });
    const seen = watch(page);
    await page.goto(`${env.url}?v=1&T=10000&m=0.05`);
    await page.waitForFunction(() => Number(document.querySelector('.frame-rest')?.getAttribute('data-points')) > 100);
    // the main thread answers while the worker integrates
    expect(await page.evaluate(() => document.documentElement.dataset.state)).toBe('busy');
    // change the mass mid-run: the old run is dropped, the new one completes
    await page.fill('#ctl-m', '0.16');
    await page.press('#ctl-m', 'Enter');
    await waitIdle(page, 60_000);
    expect(new URL(page.url()).searchParams.get('m')).toBe('0.16');
    const points = Number(await page.getAttribute('.frame-rest', 'data-points'));
    expect(points).toBeGreaterThan(1000);
    expect(points).toBeLessThanOrEqual(40_000);
    // the run that completed is the m = 0.16 one: it ends on its circle b = R* = 2.5, not on the
    // epicycles of m = 0.05
    const b = Number(await page.getAttribute('.theory tr[data-branch="B+"]', 'data-b'));
    expect(b).toBeCloseTo(2.5, 9);
    expect(Number(await page.getAttribute('.frame-rest', 'data-r-last'))).toBeCloseTo(b, 4);
    expect(seen.consoleErrors).toEqual([]);
    await page.close();
  });
});

describe('a path of 25,001 samples (overdamped, T = 10⁴)', () => {
  it('is drawn over several animation frames, and the page is busy until it is whole', async () => {
    const page = await env.browser.newPage({ viewport: { width: 1366, height: 768 } });
    const seen = watch(page);
    // every value the frames' data-drawing takes, from the document's start
    await page.addInitScript(() => {
      const w = window as unknown as { __drawing: string[] };
      w.__drawing = [];
      new MutationObserver((records) => {
        for (const r of records) w.__drawing.push(`${(r.target as HTMLElement).dataset.frame}=${(r.target as HTMLElement).dataset.drawing}`);
      }).observe(document, { subtree: true, attributes: true, attributeFilter: ['data-drawing'] });
    });
    await page.goto(`${env.url}?v=1&model=overdamped&m=0.1539&gr=0.7853981633974483&R0=9.15&T=10000&play=0`);
    await waitIdle(page, 60_000);
    expect(await page.getAttribute('.frame-rest', 'data-points')).toBe('25001');
    const drawing = await page.evaluate(() => (window as unknown as { __drawing: string[] }).__drawing);
    // more than one frame's segments: the path was drawn in parts, and is whole at idle
    for (const f of ['rest', 'rotating']) {
      expect(drawing).toContain(`${f}=true`);
      expect(drawing.filter((d) => d.startsWith(`${f}=`)).at(-1)).toBe(`${f}=false`);
    }
    const atIdle = await seenPixels(page, '.frame', 'any');
    // nothing is left to draw after idle: ten animation frames later the frames hold the same ink
    await page.evaluate(
      () =>
        new Promise<void>((resolve) => {
          let n = 0;
          const tick = () => (++n >= 10 ? resolve() : requestAnimationFrame(tick));
          requestAnimationFrame(tick);
        }),
    );
    expect(await seenPixels(page, '.frame', 'any')).toEqual(atIdle);
    // and it covers the rosette out to R_int = 9.15: far more than a part of it would
    for (const n of atIdle) expect(n).toBeGreaterThan(40_000);
    expect(seen.consoleErrors).toEqual([]);
    await page.close();
  });
});

describe('the Content Security Policy', () => {
  it('allows only the page’s own scripts, workers and WASM, and the page works under it', async () => {
    const page = await env.browser.newPage();
    const seen = watch(page);
    await page.addInitScript(() => {
      (window as unknown as { __csp: string[] }).__csp = [];
      document.addEventListener('securitypolicyviolation', (e) =>
        (window as unknown as { __csp: string[] }).__csp.push(`${e.violatedDirective} ${e.blockedURI}`),
      );
    });
    await page.goto(`${env.url}?v=1&res=16&stab=1&sn=6&play=0`);
    await waitIdle(page);
    const csp = await page.getAttribute('meta[http-equiv="Content-Security-Policy"]', 'content');
    expect(csp).toContain("script-src 'self' 'wasm-unsafe-eval'");
    // no plain 'unsafe-eval' or 'unsafe-inline' for scripts
    expect(csp).not.toMatch(/(^|[\s'])unsafe-eval/);
    expect(csp).toMatch(/script-src 'self' 'wasm-unsafe-eval';/);
    expect(await page.evaluate(() => (window as unknown as { __csp: string[] }).__csp)).toEqual([]);
    expect(Number(await page.getAttribute('.frame-rest', 'data-points'))).toBeGreaterThan(100);
    expect(await page.getAttribute('#phasemap', 'data-state')).toBe('idle');
    expect(seen.consoleErrors).toEqual([]);
    await page.close();
  });
});

describe("Plotly's toolbar", () => {
  it('shows only the buttons that work: no "Share chart...", no selections', async () => {
    const { page } = await open('?v=1&play=0&stab=1');
    await seeView(page, '#view-stability');
    const titles = await page.evaluate(() =>
      [...document.querySelectorAll('.js-plotly-plot')].map((p) => [...p.querySelectorAll('.modebar-btn')].map((b) => b.getAttribute('data-title'))),
    );
    expect(titles.length).toBeGreaterThanOrEqual(1);
    for (const list of titles) {
      expect(list).toContain('Download plot as a PNG');
      expect(list).not.toContain('Share chart...');
      expect(list).not.toContain('Lasso Select');
      expect(list).not.toContain('Box Select');
    }
    await page.close();
  });
});
