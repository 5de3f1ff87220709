// Presentation mode as a lecturer meets it: toggled live it lays the page out exactly as a link
// with pres=1 does, at any size and in either direction; the figure keys keep presentation mode
// and the theme; the theme can be changed from the keyboard.
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { CLAIMS, PRESETS } from '../../web/src/state/presets';
import { decodeUrl } from '../../web/src/state/url';
import { seeView, useEnvironment, waitIdle, watch } from './browser';
import { legibility } from './legibility';

const env = useEnvironment();

/** The views a person looks at, and the four time-series plots. */
const VIEWS = ['#frames .frame-rest', '#frames .frame-rotating', '#series', '.series-plot', '#theory', '#phasemap', '#view-portrait'];

type Box = [number, number, number, number];

async function boxes(page: Page): Promise<Record<string, Box[]>> {
  return page.evaluate((sels) => {
    const out: Record<string, Box[]> = {};
    for (const sel of sels) {
      out[sel] = [...document.querySelectorAll(sel)].map((e) => {
        const r = e.getBoundingClientRect();
        return [r.x + window.scrollX, r.y + window.scrollY, r.width, r.height] as Box;
      });
    }
    return out;
  }, VIEWS);
}

/** Views whose content is wider than their box (a defect: something is clipped). */
async function overflowing(page: Page): Promise<string[]> {
  return page.evaluate((sels) => {
    const bad: string[] = [];
    for (const sel of sels)
      for (const e of document.querySelectorAll(sel)) if (e.scrollWidth > e.clientWidth + 1) bad.push(`${sel} ${e.scrollWidth} > ${e.clientWidth}`);
    return bad;
  }, VIEWS);
}

function expectSameBoxes(got: Record<string, Box[]>, want: Record<string, Box[]>, what: string): void {
  for (const sel of VIEWS) {
    expect(got[sel].length, `${what}: ${sel}`).toBe(want[sel].length);
    for (const [i, b] of got[sel].entries()) {
      for (let k = 0; k < 4; k++)
        expect(Math.abs(b[k] - want[sel][i][k]), `${what}: ${sel}[${i}] ${JSON.stringify(b)} vs ${JSON.stringify(want[sel][i])}`).toBeLessThanOrEqual(2);
      // and none collapses: the plots keep a readable height
      expect(b[3], `${what}: ${sel}[${i}] height`).toBeGreaterThan(100);
    }
  }
}

async function open(query: string, viewport: { width: number; height: number }): Promise<Page> {
  const page = await env.browser.newPage({ viewport });
  await page.goto(`${env.url}${query}`);
  await waitIdle(page, 120_000);
  return page;
}

const BASE = '?v=1&theme=projector&play=0';

describe('presentation mode toggled live', () => {
  for (const viewport of [
    { width: 1920, height: 1080 },
    { width: 1366, height: 768 },
  ]) {
    it(`at ${viewport.width}×${viewport.height} equals a pres=1 load, in either direction`, async () => {
      const ref = await open(`${BASE}&pres=1`, viewport);
      const presBoxes = await boxes(ref);
      await ref.close();
      const plain = await open(BASE, viewport);
      const plainBoxes = await boxes(plain);
      const seen = watch(plain);
      await plain.keyboard.press('h');
      await waitIdle(plain);
      expect(await plain.getAttribute('html', 'data-pres')).toBe('1');
      expectSameBoxes(await boxes(plain), presBoxes, 'h on');
      expect(await overflowing(plain)).toEqual([]);
      await plain.screenshot({ path: `test-results/presentation-live-${viewport.width}.png` });
      await plain.keyboard.press('h');
      await waitIdle(plain);
      expectSameBoxes(await boxes(plain), plainBoxes, 'h off');
      expect(await overflowing(plain)).toEqual([]);
      expect(seen.consoleErrors).toEqual([]);
      await plain.close();
    });
  }

  it('stays right when the window is resized', async () => {
    const ref = await open(`${BASE}&pres=1`, { width: 1920, height: 1080 });
    const want = await boxes(ref);
    await ref.close();
    const page = await open(`${BASE}&pres=1`, { width: 1366, height: 768 });
    await page.setViewportSize({ width: 1920, height: 1080 });
    await page.waitForFunction(() => document.documentElement.dataset.state === 'idle');
    await page.waitForFunction((w) => Math.abs(document.querySelector('.series-plot')!.getBoundingClientRect().width - w) <= 2, want['.series-plot'][0][2]);
    expectSameBoxes(await boxes(page), want, 'resized');
    await page.close();
  });
});

describe('the figure keys in a lecture', () => {
  const byKey: [string, string][] = [
    ['2', 'fig2'],
    ['3', 'fig3'],
    ['4', 'fig4'],
    ['5', 'fig5-right'],
    ['l', 'fig5-left'],
    ['6', 'fig6'],
    ['7', 'fig7'],
  ];
  for (const [key, id] of byKey) {
    it(`${key} opens ${id} and keeps presentation mode and the projector theme`, async () => {
      const page = await open(`${BASE}&pres=1&map=0`, { width: 1920, height: 1080 });
      await page.locator('body').click({ position: { x: 5, y: 5 } });
      await Promise.all([page.waitForURL((u) => u.hash !== ''), page.keyboard.press(key)]);
      await waitIdle(page, 90_000);
      const url = new URL(page.url());
      const preset = PRESETS.find((p) => p.id === id)!;
      expect(preset.figure).toBe(id === 'fig5-left' ? 5 : Number(key));
      expect(url.hash).toBe(`#${preset.view}`);
      expect(url.searchParams.get('pres')).toBe('1');
      expect(url.searchParams.get('theme')).toBe('projector');
      expect(await page.getAttribute('html', 'data-pres')).toBe('1');
      expect(await page.getAttribute('html', 'data-theme')).toBe('projector');
      // the physics and views are the figure's
      const { pres: _p, theme: _t, ...got } = decodeUrl(url.search).state;
      const { pres: _q, theme: _u, ...want } = decodeUrl(preset.query).state;
      expect(got).toEqual(want);
      await page.close();
    });
  }

  it('t changes the theme in presentation mode, and the help names the keys', async () => {
    const page = await open(`${BASE}&pres=1&map=0`, { width: 1920, height: 1080 });
    await page.locator('body').click({ position: { x: 5, y: 5 } });
    await page.keyboard.press('t');
    // the key's notice is painted at once, then the theme changes
    expect(await page.locator('.toast').textContent()).toBe('Default theme');
    await waitIdle(page);
    expect(await page.getAttribute('html', 'data-theme')).toBe('default');
    await page.keyboard.press('t');
    await waitIdle(page);
    expect(await page.getAttribute('html', 'data-theme')).toBe('projector');
    await page.keyboard.press('?');
    const help = await page.textContent('#help');
    expect(help).toContain('theme');
    expect(help).toContain('Fig. 5 left');
    expect(help).toContain('5: Fig. 5 right');
    await page.close();
  });
});

describe('presentation mode, read from the back row (1920×1080, projector theme)', () => {
  it('ticks ≥ 22 px, titles ≥ 26 px, thick lines, labels clear of the plot and of each other, a parameter strip, no status captions', async () => {
    const page = await open(`${BASE}&pres=1`, { width: 1920, height: 1080 });
    // the map and the series lie below the first screen: scrolled to, as the lecturer does
    await seeView(page, '#phasemap');
    await seeView(page, '#series');
    await page.evaluate(() => scrollTo(0, 0));
    const m = await page.evaluate(() => {
      const size = (sel: string) =>
        [...document.querySelectorAll(sel)]
          .filter((e) => (e as SVGGraphicsElement).getBBox?.().width !== 0)
          .map((e) => parseFloat(getComputedStyle(e).fontSize));
      const rects = (sel: string) =>
        [...document.querySelectorAll(sel)]
          .filter((e) => getComputedStyle(e).visibility !== 'hidden' && e.getBoundingClientRect().width > 0)
          .map((e) => e.getBoundingClientRect());
      const frame = document.querySelector('.frame-rest')!;
      const plotTop = frame.querySelector('.axis-y')!.getBoundingClientRect().top;
      return {
        frameTicks: size('.frame .axis .tick text'),
        frameTitles: size('.frame .frame-title, .frame .axis-label'),
        mapTicks: size('#phasemap .axis .tick text'),
        mapTitles: size('#phasemap .map-title, #phasemap .axis-label'),
        plotTicks: size('#series .tick text'),
        plotTitles: size('#series .series-title, #series .axis-label'),
        path: parseFloat(getComputedStyle(document.documentElement).getPropertyValue('--path-width')),
        labels: rects('.frame-rest .overlay text').map((r) => ({ top: r.top, bottom: r.bottom, left: r.left, right: r.right })),
        title: frame.querySelector('.frame-title')!.getBoundingClientRect().right,
        plotTop,
        strip: document.getElementById('param-strip')!.textContent,
        stripSize: parseFloat(getComputedStyle(document.getElementById('param-strip')!).fontSize),
        captions: rects('#phase figcaption').length,
        mapWidth: document.getElementById('phasemap')!.getBoundingClientRect().width,
        viewsWidth: document.querySelector('.views')!.getBoundingClientRect().width,
      };
    });
    for (const [what, sizes, min] of [
      ['frame ticks', m.frameTicks, 22],
      ['frame titles', m.frameTitles, 26],
      ['map ticks', m.mapTicks, 22],
      ['map titles', m.mapTitles, 26],
      ['time-series ticks', m.plotTicks, 22],
      ['time-series titles', m.plotTitles, 26],
    ] as const) {
      expect(sizes.length, what).toBeGreaterThan(0);
      expect(Math.min(...sizes), what).toBeGreaterThanOrEqual(min);
    }
    expect(m.path).toBeGreaterThanOrEqual(3);
    // the circles' labels: above the plot, right of the title, apart from each other
    expect(m.labels.length).toBeGreaterThan(0);
    for (const [i, a] of m.labels.entries()) {
      expect(a.bottom).toBeLessThanOrEqual(m.plotTop + 1);
      expect(a.left).toBeGreaterThan(m.title);
      for (const b of m.labels.slice(i + 1)) expect(a.right <= b.left || b.right <= a.left || a.bottom <= b.top || b.bottom <= a.top).toBe(true);
    }
    expect(m.strip).toContain('m = 0.15');
    expect(m.strip).toContain('γ_R = 0.25');
    expect(m.strip).toContain('φ_int = π/4');
    expect(m.stripSize).toBeGreaterThanOrEqual(26);
    expect(m.captions).toBe(0);
    expect(m.mapWidth).toBeGreaterThanOrEqual(m.viewsWidth / 2);
    await page.screenshot({ path: 'test-results/presentation-1920.png' });
    await page.close();
  });

  for (const id of ['fig2', 'fig4', 'fig5-right', 'fig6', 'fig7']) {
    it(`${id}: every label ≥ 22 px and title ≥ 26 px, none clipped or overprinted`, async () => {
      const p = PRESETS.find((x) => x.id === id)!;
      const page = await open(`${p.query}&pres=1&theme=projector#${p.view}`, { width: 1920, height: 1080 });
      const read = await legibility(page);
      expect(read.smallestTick).toBeGreaterThanOrEqual(22);
      expect(read.smallestTitle).toBeGreaterThanOrEqual(26);
      expect(read.clipped).toEqual([]);
      expect(read.overprinted).toEqual([]);
      await page.close();
    });
  }

  it('the parameter planes: every label ≥ 22 px and title ≥ 26 px, none clipped or overprinted', async () => {
    const page = await open('?v=1&plane=1&map=0&play=0&plres=32&plfres=4&plic=8&mapT=60&pres=1&theme=projector#planes', { width: 1920, height: 1080 });
    const read = await legibility(page);
    expect(read.smallestTick).toBeGreaterThanOrEqual(22);
    expect(read.smallestTitle).toBeGreaterThanOrEqual(26);
    expect(read.clipped).toEqual([]);
    expect(read.overprinted).toEqual([]);
    // both planes side by side on the screen
    const a = (await page.locator('#stability-plane').boundingBox())!;
    const b = (await page.locator('#fraction-plane').boundingBox())!;
    expect(b.x).toBeGreaterThanOrEqual(a.x + a.width);
    expect(a.width).toBeGreaterThan(600);
    await page.screenshot({ path: 'test-results/presentation-planes.png' });
    await page.close();
  });

  // the paper's claims put to the test: the noise ensemble, its D_r sweep, the probability map.
  // Their labels and layout do not depend on how many swimmers or realisations are run, so the
  // legibility is read at a quarter of them (a minute less of CI); ensemble.test.ts and
  // probability.test.ts check the numbers at the sizes the captions state.
  const lighter = (query: string) => query.replace('ensN=512', 'ensN=128').replace('pK=16', 'pK=4');
  for (const claim of CLAIMS) {
    it(`${claim.id}: every label ≥ 22 px and title ≥ 26 px, none clipped or overprinted`, async () => {
      const page = await open(`${lighter(claim.query)}&pres=1&theme=projector#${claim.view}`, { width: 1920, height: 1080 });
      const read = await legibility(page);
      expect(read.smallestTick).toBeGreaterThanOrEqual(22);
      expect(read.smallestTitle).toBeGreaterThanOrEqual(26);
      expect(read.clipped).toEqual([]);
      expect(read.overprinted).toEqual([]);
      await page.screenshot({ path: `test-results/presentation-${claim.id}.png` });
      await page.close();
    });
  }

  it('shows the six Fig. 4 panels on one screen', async () => {
    const fig4 = PRESETS.find((p) => p.id === 'fig4')!;
    const page = await open(`${fig4.query}&pres=1&theme=projector#phase`, { width: 1920, height: 1080 });
    const panels = await page.$$eval('.tomography .phasemap', (els) =>
      els.map((e) => e.getBoundingClientRect()).map((r) => ({ top: r.top, bottom: r.bottom })),
    );
    expect(panels).toHaveLength(6);
    const span = Math.max(...panels.map((p) => p.bottom)) - Math.min(...panels.map((p) => p.top));
    expect(span).toBeLessThanOrEqual(1080);
    await page.close();
  });
});

describe('equations are cited by their numbers', () => {
  it('no LaTeX label of the source appears in the page text, its tooltips or its labels', async () => {
    const page = await open('?v=1&play=0&stab=1&acc=1', { width: 1366, height: 768 });
    const text = await page.evaluate(() => {
      const parts = [document.body.textContent ?? ''];
      for (const e of document.querySelectorAll('[title], [aria-label]')) parts.push(e.getAttribute('title') ?? '', e.getAttribute('aria-label') ?? '');
      for (const e of document.querySelectorAll('svg text')) parts.push(e.textContent ?? '');
      return parts.join('\n');
    });
    await page.keyboard.press('?');
    const help = (await page.textContent('#help')) ?? '';
    for (const label of ['eom', 'transcedental', 'radius_limit', 'linearized', 'eq:']) {
      expect(text.includes(label) || help.includes(label), label).toBe(false);
    }
    expect(text).not.toMatch(/Sec\. Overdamped(?! Dynamics)/);
    expect(text).toContain('eq. (12)');
    await page.close();
  });
});
