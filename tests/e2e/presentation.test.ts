// Presentation mode as a lecturer meets it: toggled live it lays the page out exactly as a link
// with pres=1 does, at any size and in either direction; the figure keys keep presentation mode
// and the theme; the theme can be changed from the keyboard.
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { PRESETS } from '../../web/src/state/presets';
import { decodeUrl } from '../../web/src/state/url';
import { useEnvironment, waitIdle, watch } from './browser';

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
  await waitIdle(page);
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
    // Plotly follows a resize on its own timer: wait until the plots have the new width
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
    expect(await page.getAttribute('html', 'data-theme')).toBe('default');
    await page.keyboard.press('t');
    expect(await page.getAttribute('html', 'data-theme')).toBe('projector');
    await page.keyboard.press('?');
    const help = await page.textContent('#help');
    expect(help).toContain('theme');
    expect(help).toContain('Fig. 5 left');
    expect(help).toContain('5: Fig. 5 right');
    await page.close();
  });
});
