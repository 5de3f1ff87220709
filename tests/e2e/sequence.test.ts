// The lecture sequence as a lecturer drives it at 1920×1080 in presentation mode and the
// projector theme: every scene reaches idle with its views on screen, PageDown / PageUp and the
// buttons move through it, presentation mode and the theme stay, the card's numbers are the
// core's, `scene=` and a lecturer's own `seq=` round-trip, and a bad `seq=` is named.
import { execFileSync } from 'node:child_process';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { SCENES } from '../../web/src/state/scenes';
import { decodeUrl } from '../../web/src/state/url';
import { useEnvironment, waitIdle, watch } from './browser';
import { legibility } from './legibility';
import { slideBoxes } from './slide';

const env = useEnvironment();

/** The element of each view a scene may show, and what it shows once it is complete. */
const VIEW_OF: Record<string, string> = {
  frames: '.frame-rest[data-points]:not([data-points="0"])',
  series: '#series',
  theory: '#theory',
  map: '#phasemap[data-state="idle"][data-tiles-done]',
  portrait: '.portrait[data-state="idle"][data-levels]',
  stab: '.stability[data-state="idle"][data-m-star]',
  acc: '.accuracy[data-state="idle"][data-max]',
};

/** The views scene n shows: its blocks, and the views its state switches on. */
function viewsOf(n: number): { shown: string[]; hidden: string[] } {
  const scene = SCENES[n - 1];
  const s = decodeUrl(`?${scene.query}`).state;
  const on: Record<string, boolean> = {
    frames: scene.show.includes('frames'),
    series: scene.show.includes('series'),
    theory: scene.show.includes('theory'),
    map: s.map,
    portrait: s.portrait,
    stab: s.stab,
    acc: s.acc,
  };
  const keys = Object.keys(VIEW_OF);
  return { shown: keys.filter((k) => on[k]), hidden: keys.filter((k) => !on[k]) };
}

async function card(page: Page): Promise<{ count: string; title: string; text: string; all: string }> {
  return page.evaluate(() => {
    const c = document.getElementById('scene')!;
    const t = (sel: string) => c.querySelector(sel)?.textContent ?? '';
    // what the card says, its buttons left out
    const all = ['.scene-title', '.scene-text', '.scene-equation', '.scene-try-text'].map(t).join(' ');
    return { count: t('.scene-count'), title: t('.scene-title'), text: t('.scene-text'), all };
  });
}

/** Where a view is on screen: displayed, and its top inside the window. */
async function placed(page: Page, sel: string): Promise<{ displayed: boolean; top: number; height: number }> {
  return page.evaluate((s) => {
    const e = document.querySelector(s) as HTMLElement | null;
    if (!e) return { displayed: false, top: NaN, height: 0 };
    const r = e.getBoundingClientRect();
    return { displayed: e.offsetParent !== null && r.height > 0, top: r.top, height: r.height };
  }, sel);
}

const sig4 = (v: number) => String(Number(v.toPrecision(4)));

describe('the lecture sequence', () => {
  // a slide at a projector's three sizes; the type scales with the height (22 px at 1080p)
  for (const [width, height] of [
    [1920, 1080],
    [1366, 768],
    [1280, 720],
  ] as const) {
    it(`at ${width}×${height}: moves through the seven scenes with PageDown, each a slide with its views, pres and theme kept`, async () => {
      await walk(width, height);
    });
  }
});

/** Move through the sequence as a lecturer does, and measure each scene as the hall sees it. */
async function walk(width: number, height: number): Promise<void> {
  const scale = height / 1080;
  const page = await env.browser.newPage({ viewport: { width, height } });
  const seen = watch(page);
  await page.goto(`${env.url}?scene=1&pres=1&theme=projector`);
  for (let n = 1; n <= SCENES.length; n++) {
    if (n > 1) await page.keyboard.press('PageDown');
    await page.waitForFunction((k) => document.querySelector('.scene-count')?.textContent === `Scene ${k} of 7`, n);
    await waitIdle(page, 60_000);
    const c = await card(page);
    expect(c.title).toBe(SCENES[n - 1].title);
    // every number is filled in: nothing pending, no token left
    expect(c.all).not.toMatch(/[{}]|…/);
    const { shown, hidden } = viewsOf(n);
    for (const v of shown) {
      await page.waitForSelector(VIEW_OF[v], { state: 'attached' });
      const p = await placed(page, VIEW_OF[v]);
      expect(p.displayed, `scene ${n}: ${v}`).toBe(true);
      // on the one screen: its top is inside the window
      expect(p.top, `scene ${n}: ${v} top`).toBeGreaterThanOrEqual(0);
      expect(p.top, `scene ${n}: ${v} top`).toBeLessThan(height * 0.75);
    }
    for (const v of hidden) expect((await placed(page, VIEW_OF[v].split('[')[0])).displayed, `scene ${n}: ${v} hidden`).toBe(false);
    // the card is on screen, beside the views, and in large type
    const box = (await page.locator('#scene').boundingBox())!;
    expect(box.x + box.width).toBeLessThan(width * 0.3);
    expect(box.y + box.height).toBeLessThanOrEqual(height);
    const sizes = await page.evaluate(() => ({
      title: parseFloat(getComputedStyle(document.querySelector('.scene-title')!).fontSize),
      text: parseFloat(getComputedStyle(document.querySelector('.scene-text')!).fontSize),
    }));
    expect(sizes.title).toBeGreaterThanOrEqual(26 * scale - 0.01);
    expect(sizes.text).toBeGreaterThanOrEqual(22 * scale - 0.01);
    const q = new URL(page.url()).searchParams;
    expect([q.get('scene'), q.get('pres'), q.get('theme')]).toEqual([String(n), '1', 'projector']);
    // read from the back row: every tick and title large, nothing clipped or overprinted
    const read = await legibility(page);
    expect(read.smallestTick, `scene ${n}: ticks`).toBeGreaterThanOrEqual(22 * scale - 0.01);
    expect(read.smallestTitle, `scene ${n}: titles`).toBeGreaterThanOrEqual(26 * scale - 0.01);
    expect(read.clipped, `scene ${n}: clipped`).toEqual([]);
    expect(read.overprinted, `scene ${n}: overprinted`).toEqual([]);
    // a slide: all of it on the screen, nothing to scroll, the figures large
    const slide = await slideBoxes(page);
    expect(slide.outside, `scene ${n}: blocks outside the screen`).toEqual([]);
    expect(slide.scroll, `scene ${n}: scrolls`).toEqual({ width, height });
    expect(slide.mainFigure, `scene ${n}: the main figure`).toBeGreaterThanOrEqual(height / 2);
    for (const plot of slide.seriesPlots) expect(plot, `scene ${n}: a time-series plot area`).toBeGreaterThanOrEqual(height / 4);
    if (SCENES[n - 1].show.includes('series')) expect(slide.seriesPlots, `scene ${n}: its two panels`).toHaveLength(2);
    await page.screenshot({ path: `test-results/scene-${n}-${width}.png` });
  }
  // past the end nothing moves; PageUp goes back
  expect(await page.locator('.scene-next').isDisabled()).toBe(true);
  await page.keyboard.press('PageDown');
  expect((await card(page)).count).toBe('Scene 7 of 7');
  // and the notice says it is the end, not "Next scene"
  await page.waitForFunction(() => document.querySelector('.toast')?.textContent?.includes('The last scene (7 of 7)'));
  await page.keyboard.press('PageUp');
  await page.waitForFunction(() => document.querySelector('.scene-count')?.textContent === 'Scene 6 of 7');
  await page.click('.scene-prev');
  await page.waitForFunction(() => document.querySelector('.scene-count')?.textContent === 'Scene 5 of 7');
  await page.click('.scene-next');
  await page.waitForFunction(() => document.querySelector('.scene-count')?.textContent === 'Scene 6 of 7');
  await waitIdle(page, 60_000);
  expect(seen.consoleErrors).toEqual([]);
  await page.close();
}

describe('the lecture sequence, opened and edited', () => {
  it('plays a scene opened in the middle as it plays when reached from scene 1, and says where the sequence ends', async () => {
    const page = await env.browser.newPage({ viewport: { width: 1366, height: 768 } });
    const seen = watch(page);
    // scene 6 holds play=0 (the stability sweep); scene 5 and the ones before play
    await page.goto(`${env.url}?scene=6&pres=1`);
    await waitIdle(page, 60_000);
    for (const n of [5, 4]) {
      await page.keyboard.press('PageUp');
      await page.waitForFunction((k) => document.querySelector('.scene-count')?.textContent === `Scene ${k} of 7`, n);
      await waitIdle(page, 60_000);
      const playing = SCENES[n - 1].show.includes('frames');
      if (playing) await page.waitForSelector('#play[aria-pressed="true"]');
    }
    await page.goto(`${env.url}?scene=1&pres=1`);
    await waitIdle(page, 60_000);
    await page.keyboard.press('PageUp');
    await page.waitForFunction(() => document.querySelector('.toast')?.textContent?.includes('The first scene (1 of 7)'));
    expect((await card(page)).count).toBe('Scene 1 of 7');
    // opening the scenes without frames directly logs no error
    for (const n of [5, 6]) {
      await page.goto(`${env.url}?scene=${n}&pres=1`);
      await waitIdle(page, 60_000);
    }
    expect(seen.consoleErrors).toEqual([]);
    await page.close();
  });

  it("names the core's numbers: m* and b of scene 4 are those of the CLI", async () => {
    const page = await env.browser.newPage({ viewport: { width: 1366, height: 768 } });
    await page.goto(`${env.url}?scene=4`);
    await waitIdle(page, 60_000);
    const s = decodeUrl(`?${SCENES[3].query}`).state;
    const flags = ['--m', String(s.m), '--gamma', String(s.g), '--gamma-r', String(s.gr)];
    const cli = (args: string[]) => JSON.parse(execFileSync('wasm-core/target/release/rototaxis', [...args, ...flags], { encoding: 'utf8' }));
    const mStar = cli(['transition', '--m-min', '0.005', '--m-max', '2']).m_star.find(
      (t: { branch: string; direction: string }) => t.branch === 'B+' && t.direction === 'stabilizes',
    ).m;
    const b = cli(['limit-cycles']).solutions.find((c: { stable: boolean }) => c.stable).b;
    const text = (await card(page)).text;
    expect(text).toContain(`m* = ${sig4(mStar)}`);
    expect(text).toContain(`b = ${sig4(b)}`);
    // and they follow the state: a heavier rotational friction moves m*
    await page.evaluate(() => {
      const input = document.querySelector('#ctl-gr') as HTMLInputElement;
      input.value = '0.5';
      input.dispatchEvent(new Event('change', { bubbles: true }));
    });
    await waitIdle(page, 60_000);
    const moved = JSON.parse(
      execFileSync(
        'wasm-core/target/release/rototaxis',
        ['transition', '--m-min', '0.005', '--m-max', '2', '--m', '0.15', '--gamma', '0.5', '--gamma-r', '0.5'],
        {
          encoding: 'utf8',
        },
      ),
    ).m_star.find((t: { branch: string; direction: string }) => t.branch === 'B+' && t.direction === 'stabilizes').m;
    expect((await card(page)).text).toContain(`m* = ${sig4(moved)}`);
    await page.close();
  });

  it('round-trips scene= with a change, and "Do it" sets the try-this', async () => {
    const page = await env.browser.newPage({ viewport: { width: 1366, height: 768 } });
    await page.goto(`${env.url}?scene=4&pres=1`);
    await waitIdle(page, 60_000);
    expect((await card(page)).text).toMatch(/locks onto a circle of radius b = /);
    await page.click('.scene-do');
    await waitIdle(page, 60_000);
    await page.waitForFunction(() => new URL(location.href).searchParams.get('m') === '0.05');
    // below m* the card says what the frames show: no circle is stable, no radius b is named
    const below = (await card(page)).text;
    expect(below).toContain('At m = 0.05 no circle is stable');
    expect(below).not.toMatch(/locks onto a circle of radius/);
    const link = page.url();
    expect(new URL(link).search).toBe('?v=1&scene=4&m=0.05&pres=1');
    const again = await env.browser.newPage({ viewport: { width: 1366, height: 768 } });
    await again.goto(link);
    await waitIdle(again, 60_000);
    expect((await card(again)).count).toBe('Scene 4 of 7');
    expect(await again.locator('#param-strip').textContent()).toContain('m = 0.05');
    // s leaves the sequence: every view comes back, the state stays
    await again.keyboard.press('s');
    await again.waitForFunction(() => document.getElementById('scene')!.hidden);
    // the link is written a moment later (the page is busy until then)
    await waitIdle(again, 60_000);
    expect((await placed(again, '#theory')).displayed).toBe(true);
    expect(new URL(again.url()).searchParams.get('scene')).toBeNull();
    expect(await again.locator('#param-strip').textContent()).toContain('m = 0.05');
    // and s, or the header's Lecture button, starts it at scene 1
    await again.keyboard.press('s');
    await again.waitForFunction(() => document.querySelector('.scene-count')?.textContent === 'Scene 1 of 7');
    await page.close();
    await again.close();
  });

  it("builds a lecturer's own sequence: add this view, reorder, rename, share as one link", async () => {
    const page = await env.browser.newPage({ viewport: { width: 1366, height: 768 } });
    await page.goto(`${env.url}?v=1&m=0.3&gr=0.2&scene=0`);
    await waitIdle(page, 60_000);
    await page.click('#lecture-button');
    await page.waitForFunction(() => document.querySelector('.scene-count')?.textContent === 'Scene 1 of 7');
    await waitIdle(page, 60_000);
    await page.click('.scene-edit');
    // add the current view (scene 1's state, changed to m = 0.3) as an eighth scene
    await page.evaluate(() => {
      const input = document.querySelector('#ctl-m') as HTMLInputElement;
      input.value = '0.3';
      input.dispatchEvent(new Event('change', { bubbles: true }));
    });
    await page.click('.scene-add');
    expect(await page.locator('.scene-list li').count()).toBe(8);
    await page.locator('.scene-list li').nth(7).locator('.scene-up').click();
    const item = page.locator('.scene-list li').nth(6);
    for (const [field, text] of [
      ['title', 'Heavy swimmer'],
      ['equation', 'eq. (22)'],
      ['text', 'Past m* = {m*hi} the circle is lost again; here m = {m}.'],
    ]) {
      const input = item.locator(`[data-field="${field}-6"]`);
      await input.fill(text);
      await input.dispatchEvent('change');
    }
    await page.waitForFunction(() => (document.querySelector('#sequence-link') as HTMLInputElement).value.includes('seq='));
    const link = await page.locator('#sequence-link').inputValue();
    const seq = new URL(link).searchParams.get('seq')!;
    expect(seq.startsWith('z')).toBe(true);
    // someone else opens the link: scene 1 of 8, and the seventh is the added view
    const other = await env.browser.newPage({ viewport: { width: 1366, height: 768 } });
    await other.goto(link);
    await waitIdle(other, 60_000);
    expect((await card(other)).count).toBe('Scene 1 of 8');
    for (let i = 0; i < 6; i++) await other.keyboard.press('PageDown');
    await other.waitForFunction(() => document.querySelector('.scene-count')?.textContent === 'Scene 7 of 8');
    await waitIdle(other, 60_000);
    expect((await card(other)).title).toBe('Heavy swimmer');
    // the lecturer's own text gets its numbers from the core and the state too
    expect((await card(other)).text).toMatch(/^Past m\* = 0\.\d{3,4} the circle is lost again; here m = 0\.3\.$/);
    expect(await other.locator('.scene-equation').textContent()).toBe('eq. (22)');
    expect(await other.locator('#param-strip').textContent()).toContain('m = 0.3');
    expect(new URL(other.url()).searchParams.get('seq')).toBe(seq);
    await page.close();
    await other.close();
  });

  it('names a bad seq= and falls back to the built-in sequence', async () => {
    const page = await env.browser.newPage({ viewport: { width: 1366, height: 768 } });
    await page.goto(`${env.url}?scene=2&seq=%5B%7B%22oops`);
    await waitIdle(page, 60_000);
    expect(await page.locator('#messages').textContent()).toContain(
      'seq = "[{\\"oops" is not a lecture sequence (it is neither JSON nor a compressed sequence): the built-in sequence is used',
    );
    expect((await card(page)).count).toBe('Scene 2 of 7');
    expect((await card(page)).title).toBe(SCENES[1].title);
    await page.close();
  });
});
