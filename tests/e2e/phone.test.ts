// A student opens the link on a phone (Chromium's emulation with touch, 360×740 and 412×915) or
// for the first time on a 1366×768 laptop: swipes scroll, only the swimmer's own handles move
// it, nothing overflows, every control is a finger's size and covers no heading or legend, a
// tapped cell's trajectory appears where the person looks, and the first visit explains itself.
import fc from 'fast-check';
import type { BrowserContext, CDPSession, Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { PRESETS } from '../../web/src/state/presets';
import { decodeUrl } from '../../web/src/state/url';
import { seeView, useEnvironment, waitIdle, watch } from './browser';

const env = useEnvironment();

const PHONES = [
  { width: 360, height: 740 },
  { width: 412, height: 915 },
];

async function phone(viewport: { width: number; height: number }, welcomed = true): Promise<BrowserContext> {
  const context = await env.browser.newContext({ viewport, hasTouch: true, isMobile: true, deviceScaleFactor: 1 });
  // the first-visit card is tested on its own: the other tests start as a returning visitor
  if (welcomed) await context.addInitScript(() => localStorage.setItem('rototaxis.welcomed', '1'));
  return context;
}

async function open(context: BrowserContext, query: string): Promise<Page> {
  const page = await context.newPage();
  await page.goto(`${env.url}${query}`);
  await waitIdle(page, 60_000);
  return page;
}

/** A finger on the screen: down at (x, y), moved by (dx, dy) in steps, lifted. */
async function swipe(cdp: CDPSession, x: number, y: number, dx: number, dy: number, steps = 8): Promise<void> {
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x, y }] });
  for (let i = 1; i <= steps; i++) {
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: x + (dx * i) / steps, y: y + (dy * i) / steps }] });
  }
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
}

/** Wait until the page stops scrolling (a fling ends), then for idle. */
async function settle(page: Page): Promise<void> {
  await page.waitForFunction(
    () =>
      new Promise<boolean>((resolve) => {
        const y = window.scrollY;
        requestAnimationFrame(() => requestAnimationFrame(() => resolve(window.scrollY === y)));
      }),
  );
  await waitIdle(page, 60_000);
}

const VIEWS = ['.frame-rest', '.frame-rotating', '#series .series-plot', '#phasemap .phasemap-plot', '#view-portrait .portrait-plot'];

describe('touch on a phone', () => {
  for (const viewport of PHONES) {
    it(`${viewport.width}×${viewport.height}: a swipe over each view scrolls the page and changes no setting`, async () => {
      const context = await phone(viewport);
      const page = await open(context, '?v=1&play=0');
      const cdp = await context.newCDPSession(page);
      const seen = watch(page);
      for (const sel of VIEWS) {
        // the view in the middle of the screen, then a swipe up from its middle; from a point of
        // the view that is on screen and not under the sticky strip (a view taller than the
        // screen, or one the strip overlaps, is swiped where a person would). A section above
        // that is laid out late can still move the view after the scroll (under load in CI it
        // went under the strip): then it is brought back, as a person would scroll to it again.
        const pick = () =>
          page
            .locator(sel)
            .first()
            .evaluate((e) => {
              const b = e.getBoundingClientRect();
              const strip = document.querySelector('.playbar')?.getBoundingClientRect();
              const top = Math.max(b.top, strip && getComputedStyle(document.querySelector('.playbar')!).position === 'sticky' ? strip.bottom : 0);
              const bottom = Math.min(b.bottom, innerHeight);
              // the first point of a few on the view that nothing lies over (a notice or the strip
              // can still be settling over the one picked first)
              let covered = '';
              for (const fy of [0.6, 0.75, 0.45, 0.9, 0.3]) {
                for (const fx of [0.3, 0.6]) {
                  const x = b.left + b.width * fx;
                  const y = top + (bottom - top) * fy;
                  const hit = document.elementFromPoint(x, y);
                  if (hit !== null && e.contains(hit)) return { x, y, inside: true, covered };
                  covered ||= hit ? `${hit.tagName.toLowerCase()}.${hit.className}` : 'nothing';
                }
              }
              return { x: 0, y: 0, inside: false, covered };
            });
        let start = { x: 0, y: 0, inside: false, covered: '' };
        for (let attempt = 0; attempt < 3 && !start.inside; attempt++) {
          await page
            .locator(sel)
            .first()
            .evaluate((e) => e.scrollIntoView({ block: 'center', behavior: 'instant' }));
          await settle(page);
          start = await pick();
        }
        const before = { y: await page.evaluate(() => window.scrollY), url: page.url() };
        expect(start.inside, `${sel}: the swipe starts on the view (covered by ${start.covered})`).toBe(true);
        await swipe(cdp, start.x, start.y, 0, -200);
        await settle(page);
        const after = { y: await page.evaluate(() => window.scrollY), url: page.url() };
        expect(after.y - before.y, `${sel}: scrolled`).toBeGreaterThan(100);
        expect(after.url, `${sel}: no setting changed`).toBe(before.url);
      }
      expect(seen.consoleErrors).toEqual([]);
      await context.close();
    });
  }

  it("dragging the swimmer's green ring places it, its handle aims it; both are 44 px targets", async () => {
    const context = await phone(PHONES[1]);
    const page = await open(context, `${PRESETS.find((p) => p.id === 'fig5-right')!.query}&play=0&map=0`);
    const cdp = await context.newCDPSession(page);
    for (const sel of ['.frame-rest .hit-place', '.frame-rest .hit-aim']) {
      const b = (await page.locator(sel).boundingBox())!;
      expect(Math.min(b.width, b.height), sel).toBeGreaterThanOrEqual(44);
    }
    await page.locator('.frame-rest').evaluate((e) => e.scrollIntoView({ block: 'center', behavior: 'instant' }));
    await settle(page);
    const y0 = await page.evaluate(() => window.scrollY);
    const ring = (await page.locator('.frame-rest .hit-place').boundingBox())!;
    await swipe(cdp, ring.x + ring.width / 2, ring.y + ring.height / 2, -60, -80);
    await settle(page);
    const q = new URL(page.url()).searchParams;
    expect(Number(q.get('R0'))).toBeGreaterThan(2.6);
    expect(Number(q.get('th0'))).toBeGreaterThan(0.3);
    // a drag of the swimmer does not scroll the page
    expect(await page.evaluate(() => window.scrollY)).toBe(y0);
    expect(decodeUrl(new URL(page.url()).search).messages).toEqual([]);
    await context.close();
  });
});

/** Boxes of what a person can tap, and of headings and legends, in the page, once a person has
 *  scrolled through it: a phone lays out a section below the first screen only when it comes
 *  near the screen (content-visibility: auto), and until then its content is measured against
 *  the height the section holds for it, which nobody sees. */
async function targets(page: Page) {
  await page.evaluate(async () => {
    const frame = () => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve)));
    for (let y = 0; y < document.documentElement.scrollHeight; y += innerHeight / 2) {
      scrollTo(0, y);
      await frame();
    }
    scrollTo(0, 0);
    await frame();
  });
  await waitIdle(page);
  return page.evaluate(() => {
    const shown = (e: Element) => {
      const r = e.getBoundingClientRect();
      const inClosedDetails = e.closest('details:not([open])') !== null && e.tagName !== 'SUMMARY';
      return (
        r.width > 0 &&
        r.height > 0 &&
        !inClosedDetails &&
        e.closest('[inert], [hidden], dialog:not([open])') === null &&
        getComputedStyle(e).visibility !== 'hidden'
      );
    };
    const box = (e: Element) => {
      const r = e.getBoundingClientRect();
      return { x: r.x, y: r.y + window.scrollY, w: r.width, h: r.height };
    };
    const name = (e: Element) =>
      `${e.tagName.toLowerCase()}${e.id ? `#${e.id}` : ''} "${(e.textContent || e.getAttribute('aria-label') || '').trim().slice(0, 24)}"`;
    // a checkbox's target is its label; a link inside running text is exempt (WCAG 2.5.8)
    const controls = [...document.querySelectorAll('button, select, input, summary, a[href]')]
      .filter(shown)
      .filter((e) => !(e.tagName === 'A' && e.closest('p, li, .cite')))
      .map((e) => (e instanceof HTMLInputElement && e.type === 'checkbox' ? (e.closest('label') ?? e) : e));
    const headings = [...document.querySelectorAll('h1, h2, h3, .frame-title, .map-title, .gtitle, .frame .overlay text, .legend, .symbol-legend')].filter(
      shown,
    );
    return {
      controls: controls.map((e) => ({ name: name(e), ...box(e) })),
      headings: headings.map((e) => ({ name: name(e), ...box(e) })),
      width: document.documentElement.scrollWidth,
      inner: window.innerWidth,
    };
  });
}

describe('the phone layout', () => {
  for (const viewport of PHONES) {
    for (const [what, query] of [
      ['the default page', '?v=1&play=0'],
      ['Fig. 4', `${PRESETS.find((p) => p.id === 'fig4')!.query}&play=0`],
      ['Fig. 5 right', `${PRESETS.find((p) => p.id === 'fig5-right')!.query}&play=0`],
    ] as const) {
      it(`${viewport.width} px, ${what}: no sideways scroll, every control ≥ 44 px, none over a heading or legend`, async () => {
        const context = await phone(viewport);
        const page = await open(context, query);
        const t = await targets(page);
        expect(t.width).toBeLessThanOrEqual(t.inner);
        const small = t.controls.filter((c) => c.w < 44 || c.h < 44).map((c) => `${c.name} ${c.w.toFixed(0)}×${c.h.toFixed(0)}`);
        expect(small).toEqual([]);
        const covering: string[] = [];
        for (const c of t.controls)
          for (const h of t.headings) {
            if (c.x < h.x + h.w - 1 && h.x < c.x + c.w - 1 && c.y < h.y + h.h - 1 && h.y < c.y + c.h - 1) covering.push(`${c.name} × ${h.name}`);
          }
        expect(covering).toEqual([]);
        // the strip with play, m, γ, γ_R stays on screen while the views scroll under it
        await page.locator('#series').evaluate((e) => e.scrollIntoView({ behavior: 'instant' }));
        for (const sel of ['#play', '#quick-m', '#quick-g', '#quick-gr']) {
          const b = (await page.locator(sel).boundingBox())!;
          expect(b.y, sel).toBeGreaterThanOrEqual(0);
          expect(b.y + b.height, sel).toBeLessThanOrEqual(viewport.height);
        }
        await page.screenshot({ path: `test-results/phone-${viewport.width}-${what.replace(/[^a-z0-9]+/gi, '-')}.png` });
        await context.close();
      });
    }
  }

  it('412 px: each section below the first screen holds at load the height it has once drawn', async () => {
    // the placeholders of style.css (`--placeholder`, the heights measured at 412 px): a section
    // that is laid out only when it comes near the screen must not grow or shrink then
    const context = await phone(PHONES[1]);
    // the default page, and one with the parameter planes (light settings: their layout does not
    // depend on the resolution)
    for (const query of ['?v=1&play=0', '?v=1&play=0&plane=1&plres=32&plfres=4&plic=8&mapT=60']) {
      const page = await open(context, query);
      const heights = () =>
        page.evaluate(() =>
          Object.fromEntries(
            ['theory', 'planes', 'analysis', 'fit', 'gallery'].map((id) => [id, Math.round(document.getElementById(id)!.getBoundingClientRect().height)]),
          ),
        );
      const atLoad = await heights();
      await targets(page);
      const drawn = await heights();
      for (const [id, h] of Object.entries(drawn))
        expect(Math.abs(atLoad[id] - h), `${query} #${id}: ${atLoad[id]} px at load, ${h} px drawn`).toBeLessThanOrEqual(4);
      await page.close();
    }
    await context.close();
  });

  it('the drawer holds every control: Controls opens it, Close and Esc shut it', async () => {
    const context = await phone(PHONES[0]);
    const page = await open(context, '?v=1&play=0');
    expect(await page.locator('#ctl-R0').isVisible()).toBe(false);
    await page.tap('#controls-button');
    expect(await page.locator('#ctl-R0').isVisible()).toBe(true);
    await page.fill('#ctl-R0', '3');
    await page.locator('#ctl-R0').dispatchEvent('change');
    await waitIdle(page);
    expect(new URL(page.url()).searchParams.get('R0')).toBe('3');
    await page.keyboard.press('Escape');
    expect(await page.locator('#ctl-R0').isVisible()).toBe(false);
    await page.tap('#controls-button');
    await page.tap('.drawer-close');
    expect(await page.locator('#ctl-R0').isVisible()).toBe(false);
    // the strip's sliders write the same field
    await page.fill('#quick-m', '0.2');
    await page.locator('#quick-m').dispatchEvent('change');
    await waitIdle(page);
    expect(new URL(page.url()).searchParams.get('m')).toBe('0.2');
    await context.close();
  });
});

describe('target sizes with a mouse', () => {
  it('1366×768: every control is at least 24 × 24 px (WCAG 2.5.8)', async () => {
    const page = await env.browser.newPage({ viewport: { width: 1366, height: 768 } });
    await page.goto(`${env.url}?v=1&play=0&m=-1`);
    await waitIdle(page, 60_000);
    // a message (m = -1 refused) brings its dismiss button
    await page.waitForSelector('#messages .dismiss');
    await page.$$eval('#controls details', (ds) => {
      for (const d of ds) (d as HTMLDetailsElement).open = true;
    });
    const t = await targets(page);
    const small = t.controls.filter((c) => c.w < 24 || c.h < 24).map((c) => `${c.name} ${c.w.toFixed(0)}×${c.h.toFixed(0)}`);
    expect(small).toEqual([]);
    await page.close();
  });
});

describe("a phone's load", () => {
  it('computes only what its first screen shows: the map starts, with its workers, when scrolled to', async () => {
    const context = await phone(PHONES[1]);
    const page = await open(context, '?v=1&m=0.2&gr=0.2&play=0&res=32');
    const state = () =>
      page.evaluate(() => {
        const map = document.getElementById('phasemap')!;
        const phase = (window as unknown as { __rototaxis: { phase: { scheduler: { slots: unknown[] } } } }).__rototaxis.phase;
        return {
          deferred: [...document.querySelectorAll('[data-deferred]')].map((e) => e.id),
          workers: phase.scheduler.slots.length,
          tiles: [map.dataset.tilesDone ?? null, map.dataset.tilesTotal ?? null],
          status: map.querySelector('.map-status')!.textContent,
          traces: document.querySelectorAll('#series .series-trace').length,
        };
      });
    // idle with the map, the series and the analysis below the screen, none of them started
    const before = await state();
    expect(before).toEqual({
      deferred: ['series', 'phase', 'planes', 'analysis'],
      workers: 0,
      tiles: [null, null],
      status: 'not computed yet: it starts on screen',
      traces: 0,
    });
    await seeView(page, '#phase');
    const after = await state();
    expect(after.deferred).not.toContain('phase');
    expect(after.workers).toBeGreaterThan(0);
    expect(after.tiles[0]).toBe(after.tiles[1]);
    expect(Number(after.tiles[1])).toBeGreaterThan(0);
    expect(after.status).toBe('how this map was computed');
    await seeView(page, '#series');
    expect(await page.locator('#series .series-trace').count()).toBeGreaterThan(0);
    await context.close();
  });
});

describe('linked views', () => {
  it('on a phone, tapping a map cell draws its trajectory right under the map', async () => {
    const context = await phone(PHONES[1]);
    const page = await open(context, '?v=1&m=0.2&gr=0.2&play=0&res=32');
    const map = page.locator('#phasemap canvas').first();
    await seeView(page, '#phasemap canvas', 60_000);
    const b = (await map.boundingBox())!;
    await page.touchscreen.tap(b.x + b.width * 0.25, b.y + b.height * 0.7);
    await waitIdle(page, 60_000);
    const preview = page.locator('.trajectory-preview');
    expect(await preview.isVisible()).toBe(true);
    expect(Number(await preview.getAttribute('data-points'))).toBeGreaterThan(100);
    const p = (await preview.boundingBox())!;
    // on screen, or one short scroll below the map: its top is inside the window
    expect(p.y).toBeLessThan(915);
    expect(p.y).toBeGreaterThan(b.y);
    expect(await preview.locator('figcaption').textContent()).toMatch(/the swimmer (escapes|stays confined)/);
    await context.close();
  });

  it('from 1024 px, clicking a map cell shows its trajectory beside the map', async () => {
    const page = await env.browser.newPage({ viewport: { width: 1366, height: 768 } });
    await page.addInitScript(() => localStorage.setItem('rototaxis.welcomed', '1'));
    await page.goto(`${env.url}?v=1&m=0.2&gr=0.2&play=0&res=32`);
    await waitIdle(page, 60_000);
    const map = (await page.locator('#phasemap canvas').first().boundingBox())!;
    const rest = (await page.locator('.frame-rest').boundingBox())!;
    // side by side: the same rows of the screen
    expect(rest.x + rest.width).toBeLessThanOrEqual(map.x);
    expect(Math.abs(rest.y - map.y)).toBeLessThan(200);
    await page.mouse.click(map.x + map.width * 0.25, map.y + map.height * 0.7);
    await waitIdle(page, 60_000);
    const after = (await page.locator('.frame-rest').boundingBox())!;
    expect(after.y).toBeLessThan(768 / 2);
    expect(after.y + after.height / 2).toBeGreaterThan(0);
    await page.close();
  });
});

describe('a first visit', () => {
  it('says what the page shows, with a legend of the symbols; closed, it stays closed; ? has the legend', async () => {
    const context = await env.browser.newContext({ viewport: { width: 1366, height: 768 } });
    const page = await context.newPage();
    await page.goto(`${env.url}?v=1&play=0`);
    await waitIdle(page, 60_000);
    const card = page.locator('#welcome');
    expect(await card.isVisible()).toBe(true);
    expect(await card.locator('.welcome-line').textContent()).toContain('rest frame and the rotating frame');
    expect(await card.locator('.symbol-legend dd').count()).toBe(8);
    expect((await card.boundingBox())!.y).toBeLessThan(200);
    await page.click('.welcome-close');
    expect(await card.count()).toBe(0);
    await page.reload();
    await waitIdle(page, 60_000);
    expect(await page.locator('#welcome').count()).toBe(0);
    await page.keyboard.press('?');
    expect(await page.locator('#help .symbol-legend dd').count()).toBe(8);
    expect(await page.locator('#help .symbol-legend').isVisible()).toBe(true);
    await context.close();
  });

  it('is quiet in presentation mode, an embed and a lecture scene', async () => {
    const context = await env.browser.newContext({ viewport: { width: 1366, height: 768 } });
    for (const q of ['?pres=1', '?embed=1', '?scene=2']) {
      const page = await context.newPage();
      await page.goto(`${env.url}${q}&play=0`);
      await waitIdle(page, 60_000);
      expect(await page.locator('#welcome').count(), q).toBe(0);
      await page.close();
    }
    await context.close();
  });

  it('the default interface: the paper parameters open, the rest in collapsed groups', async () => {
    const page = await env.browser.newPage({ viewport: { width: 1366, height: 768 } });
    await page.goto(`${env.url}?v=1&play=0`);
    await waitIdle(page, 60_000);
    const groups = await page.$$eval('#controls details', (ds) => ds.map((d) => [d.dataset.group, (d as HTMLDetailsElement).open]));
    expect(groups).toEqual([
      ['Model', true],
      ['Parameters', true],
      ['Initial condition', true],
      ['Run and view', true],
      ['More parameters', false],
      ['Noise', false],
      ['Phase diagram', false],
      ['Parameter planes', false],
      ['Theory views', false],
      ['Display', false],
    ]);
    // a link that sets a value of a collapsed group opens it
    await page.goto(`${env.url}?v=1&play=0&Dr=0.01`);
    await waitIdle(page, 60_000);
    expect(await page.locator('#ctl-Dr').isVisible()).toBe(true);
    await page.close();
  });
});

describe('random gestures (property)', () => {
  it('whatever taps, drags and swipes do, the state stays one a link may hold', async () => {
    const context = await phone({ width: 390, height: 844 });
    const page = await open(context, '?v=1&play=0&res=32');
    const cdp = await context.newCDPSession(page);
    const seen = watch(page);
    const gesture = fc.record({
      view: fc.constantFrom(...VIEWS, '.frame-rest .hit-place', '.frame-rest .hit-aim'),
      u: fc.double({ min: 0.05, max: 0.95, noNaN: true }),
      v: fc.double({ min: 0.05, max: 0.95, noNaN: true }),
      dx: fc.integer({ min: -400, max: 400 }),
      dy: fc.integer({ min: -600, max: 600 }),
      kind: fc.constantFrom('tap', 'swipe', 'drag'),
    });
    await fc.assert(
      fc.asyncProperty(fc.array(gesture, { minLength: 4, maxLength: 8 }), async (gestures) => {
        for (const g of gestures) {
          const el = page.locator(g.view).first();
          if ((await el.count()) === 0 || !(await el.isVisible())) continue;
          await el.evaluate((e) => e.scrollIntoView({ block: 'center', behavior: 'instant' }));
          const b = await el.boundingBox();
          if (!b) continue;
          const x = b.x + b.width * g.u;
          const y = b.y + b.height * g.v;
          if (g.kind === 'tap') await page.touchscreen.tap(x, y);
          else await swipe(cdp, x, y, g.dx, g.dy, g.kind === 'drag' ? 12 : 5);
        }
        await settle(page);
        const decoded = decodeUrl(new URL(page.url()).search);
        expect(decoded.messages).toEqual([]);
      }),
      { numRuns: 6, seed: 20261216 },
    );
    expect(seen.consoleErrors).toEqual([]);
    await context.close();
  });
});
