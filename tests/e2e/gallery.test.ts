// Every "Paper figures" link opens, reaches idle with no console error and shows its plot.
import { execFileSync } from 'node:child_process';
import { describe, expect, it } from 'vitest';
import { CLAIMS, PRESETS, presetLink } from '../../web/src/state/presets';
import { decodeUrl } from '../../web/src/state/url';
import { useEnvironment, waitIdle, watch } from './browser';

const env = useEnvironment();

/** What each view shows once it is complete. */
const shows: Record<string, string> = {
  frames: '.frame-rest[data-points]:not([data-points="0"])',
  phase: '#phasemap[data-state="idle"][data-tiles-done]',
  'view-portrait': '.portrait[data-state="idle"][data-levels]',
  'view-stability': '.stability[data-state="idle"][data-m-star]',
  'view-accuracy': '.accuracy[data-state="idle"][data-max]',
};

describe('the paper-figures gallery', () => {
  it('lists figures 2 to 7, each a link', async () => {
    const page = await env.browser.newPage();
    await page.goto(`${env.url}?v=1&map=0&play=0`);
    await waitIdle(page);
    const links = await page.$$eval('#gallery a[data-preset]', (as) => as.map((a) => a.getAttribute('href')!));
    // each opens its view with the preset's state (the display fields are the page's own)
    expect(links.map((l) => l.split('#')[1])).toEqual(PRESETS.map((p) => p.view));
    for (const [i, l] of links.entries()) expect(decodeUrl(l.split('#')[0]).state).toEqual(decodeUrl(PRESETS[i].query).state);
    expect(new Set(PRESETS.map((p) => p.figure))).toEqual(new Set([2, 3, 4, 5, 6, 7]));
    // and the paper's claims under noise, after the figures
    const claims = await page.$$eval('#gallery a[data-claim]', (as) => as.map((a) => a.getAttribute('href')!));
    expect(claims.map((l) => l.split('#')[1])).toEqual(CLAIMS.map((c) => c.view));
    for (const [i, l] of claims.entries()) expect(decodeUrl(l.split('#')[0]).state).toEqual(decodeUrl(CLAIMS[i].query).state);
    await page.close();
  });

  for (const preset of PRESETS) {
    it(`opens ${preset.title}`, async () => {
      const page = await env.browser.newPage({ viewport: { width: 1280, height: 900 } });
      const seen = watch(page);
      await page.goto(`${env.url}${presetLink(preset)}`);
      await waitIdle(page, 90_000);
      const view = page.locator(shows[preset.view]);
      expect(await view.count()).toBeGreaterThan(0);
      await page.locator(`#${preset.view}`).screenshot({ path: `test-results/gallery-${preset.id}.png` });
      if (preset.id === 'fig6') {
        const s = decodeUrl(preset.query).state;
        const mStar = (await page.getAttribute('.stability', 'data-m-star'))!.split(',').map((t) => Number(t.split(':')[1]));
        const cli = JSON.parse(
          execFileSync(
            'wasm-core/target/release/rototaxis',
            ['transition', '--m', String(s.m), '--gamma', String(s.g), '--gamma-r', String(s.gr), '--m-min', String(s.smin), '--m-max', String(s.smax)],
            { encoding: 'utf8' },
          ),
        );
        expect(mStar).toEqual(cli.m_star.map((t: { m: number }) => t.m));
      }
      if (preset.id === 'fig7') {
        // the paper: within 5 % inside ±10 %
        expect(Number(await page.getAttribute('.accuracy', 'data-max'))).toBeLessThan(0.05);
      }
      expect(seen.consoleErrors).toEqual([]);
      expect(seen.failedRequests).toEqual([]);
      await page.close();
    });
  }
});

describe('a figure link lands on its view', () => {
  for (const viewport of [
    { width: 1280, height: 720 },
    { width: 1920, height: 1080 },
  ]) {
    it(`at ${viewport.width}×${viewport.height}: each view's top in the top third of the screen`, async () => {
      const page = await env.browser.newPage({ viewport });
      const missed: string[] = [];
      for (const preset of PRESETS) {
        await page.goto(`${env.url}${presetLink(preset)}`);
        await waitIdle(page, 90_000);
        // the layout settles (plots take their size) after idle too: what a person sees a moment later
        await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
        const top = await page.evaluate((id) => document.getElementById(id)!.getBoundingClientRect().top, preset.view);
        if (!(top >= -2 && top <= viewport.height / 3)) missed.push(`${preset.id}: #${preset.view} at ${top.toFixed(0)} px`);
        if (viewport.width === 1280) await page.screenshot({ path: `test-results/landing-${preset.id}-1280.png` });
      }
      expect(missed).toEqual([]);
      await page.close();
    }, 240_000);
  }
});
