// Lecture and sharing: keys, presentation mode, ui= levels, embeds, the share sheet.
import { readFileSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { seeView, useEnvironment, waitIdle, watch } from './browser';

const env = useEnvironment();

async function open(query: string, viewport = { width: 1280, height: 800 }): Promise<Page> {
  const page = await env.browser.newPage({ viewport });
  await page.goto(`${env.url}${query}`);
  await waitIdle(page);
  return page;
}

describe('the keyboard', () => {
  it('plays, steps, resets, toggles presentation mode and shows the help', async () => {
    const page = await open('?v=1&map=0&play=0&portrait=0');
    const seen = watch(page);
    await page.locator('body').click({ position: { x: 5, y: 5 } });
    await page.keyboard.press(' ');
    expect(await page.getAttribute('#play', 'aria-pressed')).toBe('true');
    await page.keyboard.press(' ');
    expect(await page.getAttribute('#play', 'aria-pressed')).toBe('false');
    await page.keyboard.press('r');
    expect(await page.textContent('#clock')).toMatch(/^t = 0\.0 /);
    await page.keyboard.press('.');
    expect(await page.textContent('#clock')).toMatch(/^t = 0\.5 /);
    await page.keyboard.press('ArrowRight');
    expect(await page.textContent('#clock')).toMatch(/^t = 2\.5 /);
    await page.keyboard.press('?');
    expect(await page.locator('#help').isVisible()).toBe(true);
    expect(await page.textContent('#help')).toContain('presentation mode');
    await page.keyboard.press('Escape');
    expect(await page.locator('#help').isVisible()).toBe(false);
    await page.keyboard.press('h');
    await waitIdle(page);
    expect(await page.getAttribute('html', 'data-pres')).toBe('1');
    expect(await page.locator('#controls').isVisible()).toBe(false);
    expect(await page.locator('#play').isVisible()).toBe(true);
    expect(await page.locator('#reset').isVisible()).toBe(false);
    expect(new URL(page.url()).searchParams.get('pres')).toBe('1');
    await page.keyboard.press('h');
    await waitIdle(page);
    expect(await page.locator('#controls').isVisible()).toBe(true);
    expect(seen.consoleErrors).toEqual([]);
    await page.close();
  });

  it('reaches every control with Tab, with a visible focus ring', async () => {
    const page = await open('?v=1&map=0&play=0&portrait=0');
    const seen = new Set<string>();
    const wanted = ['play', 'step', 'reset', 'ctl-m', 'ctl-g', 'ctl-gr', 'ctl-model', 'share-button', 'help-button'];
    for (let i = 0; i < 400 && !wanted.every((w) => seen.has(w)); i++) {
      await page.keyboard.press('Tab');
      const info = await page.evaluate(() => {
        const el = document.activeElement as HTMLElement;
        return { id: el.id, outline: getComputedStyle(el).outlineStyle };
      });
      if (info.id) seen.add(info.id);
      expect(info.outline).not.toBe('none');
    }
    for (const id of wanted) expect(seen.has(id), id).toBe(true);
    await page.close();
  });
});

describe('?ui= levels and embeds', () => {
  it('basic keeps the paper parameters, none only the views and play', async () => {
    const basic = await open('?v=1&ui=basic&map=0&play=0');
    expect(await basic.locator('#ctl-m').isVisible()).toBe(true);
    expect(await basic.locator('#ctl-gr').isVisible()).toBe(true);
    expect(await basic.locator('#ctl-Dt').isVisible()).toBe(false);
    expect(await basic.locator('#ctl-res').isVisible()).toBe(false);
    // basic can be left from the page: the interface control is there, and full brings every control back
    expect(await basic.locator('#ctl-ui').isVisible()).toBe(true);
    await basic.selectOption('#ctl-ui', 'full');
    // every group is back; the noise group, collapsed on a first visit, opens with a click
    expect(await basic.locator('details[data-group="Noise"]').getAttribute('open')).toBeNull();
    await basic.click('details[data-group="Noise"] > summary');
    expect(await basic.locator('#ctl-Dt').isVisible()).toBe(true);
    // the link follows (written shortly after the change)
    await basic.waitForURL((u) => u.searchParams.get('ui') === null);
    await basic.close();
    const none = await open('?v=1&ui=none&embed=1&map=0&play=0');
    expect(await none.locator('#controls').isVisible()).toBe(false);
    expect(await none.locator('header.top').isVisible()).toBe(false);
    expect(await none.locator('#play').isVisible()).toBe(true);
    expect(Number(await none.getAttribute('.frame-rest', 'data-points'))).toBeGreaterThan(100);
    await none.close();
  });
});

describe('the share sheet', () => {
  it('gives the link of the current state and view, says it is local, and an iframe snippet for the chosen ui level', async () => {
    const page = await open('?v=1&m=0.05&map=0&play=0&stab=1#view-stability');
    await page.click('#share-button');
    const link = await page.inputValue('#share-link');
    expect(link).toMatch(/^http:\/\/127\.0\.0\.1:\d+\/\?v=1&m=0\.05.*#view-stability$/);
    // served from this computer: the sheet says the link opens only here
    expect(await page.locator('#share .share-local').isVisible()).toBe(true);
    expect(await page.locator('#share .share-local').textContent()).toContain('opens only here');
    const snippet = await page.inputValue('#share-snippet');
    expect(snippet).toContain('<iframe src="');
    expect(snippet).toContain('ui=basic');
    expect(snippet).toContain('embed=1');
    await page.selectOption('#share select', 'none');
    expect(await page.inputValue('#share-snippet')).toContain('ui=none');
    // the embedded link opens as an embed
    const src = /src="([^"]+)"/.exec(await page.inputValue('#share-snippet'))![1];
    await page.goto(src.replaceAll('&amp;', '&'));
    await waitIdle(page);
    expect(await page.locator('header.top').isVisible()).toBe(false);
    await page.close();
  });
});

describe('exports of the views', () => {
  it('give a PNG and an SVG of a frame, and CSV and JSON of the stability curves, each parsed back', async () => {
    const page = await open('?v=1&stab=1&sn=8&map=0&play=0');
    const get = async (selector: string) => {
      const [d] = await Promise.all([page.waitForEvent('download'), page.click(selector)]);
      return readFileSync((await d.path())!);
    };
    const png = await get('.frame-rest .figure-exports button:text("PNG")');
    expect(png.subarray(1, 4).toString()).toBe('PNG');
    const svg = (await get('.frame-rest .figure-exports button:text("SVG")')).toString();
    expect(svg).toMatch(/^<svg xmlns="http:\/\/www.w3.org\/2000\/svg"/);
    expect(svg).toContain('<image href="data:image/png;base64,');
    expect(svg).toContain('rest frame');
    await seeView(page, '#view-stability');
    const csv = (await get('.stability .view-bar button:text("CSV")')).toString().trim().split('\n');
    expect(csv[0]).toContain('Zheng and H. Löwen');
    const header = csv.findIndex((l) => l.startsWith('m,R_T'));
    expect(csv.length - header - 1).toBeGreaterThanOrEqual(8);
    const json = JSON.parse((await get('.stability .view-bar button:text("JSON")')).toString());
    expect(json.rows).toHaveLength(8);
    expect(json.transitions.length).toBeGreaterThan(0);
    expect(json.link).toContain('stab=1');
    await page.close();
  });

  it("says the video's limit before recording a run longer than it", async () => {
    const page = await open('?v=1&T=1000&speed=2&map=0&portrait=0&play=0');
    await page.click('#export-video');
    const said = page.locator('#messages li', { hasText: 'the video records its first 120 s' });
    expect(await said.textContent()).toContain('The run plays for 500 s at speed 2');
    expect(await page.locator('#export-video').textContent()).toBe('Recording…');
    await page.close();
  });

  it('records the animation as a WebM video', async () => {
    const page = await open('?v=1&T=4&speed=8&map=0&portrait=0&play=0');
    const [d] = await Promise.all([page.waitForEvent('download', { timeout: 30_000 }), page.click('#export-video')]);
    expect(d.suggestedFilename()).toBe('rototaxis.webm');
    const bytes = readFileSync((await d.path())!);
    // an EBML (Matroska/WebM) header
    expect(bytes.subarray(0, 4).toString('hex')).toBe('1a45dfa3');
    expect(bytes.length).toBeGreaterThan(1000);
    await page.close();
  });
});
