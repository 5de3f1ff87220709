// The noise ensemble in the page (issue #15): a link opens it, the statistics stream in from the
// engine worker and equal the native CLI's bit for bit, the four plots and the summary line are on
// screen, a slider move starts a new ensemble, and a run too long for the page says so.
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { type Watched, useEnvironment, waitIdle, watch } from './browser';
import { seenPixels } from './frame-pixels';

const env = useEnvironment();

async function open(query: string): Promise<{ page: Page; seen: Watched }> {
  const page = await env.browser.newPage({ viewport: { width: 1366, height: 900 } });
  const seen = watch(page);
  await page.goto(`${env.url}${query}`);
  await waitIdle(page, 90_000);
  return { page, seen };
}

/** `rototaxis ensemble` for QUERY's ensemble, as the page runs it (client.ts ensembleSettings). */
const ENSEMBLE_FLAGS = [
  'ensemble',
  '--m',
  '0.2',
  '--gamma-r',
  '0.2',
  '--noise-t',
  '0.001',
  '--noise-r',
  '0.02',
  '--seed',
  '7',
  '--t',
  '40',
  '--r0',
  '2',
  '--n',
  '64',
  '--ic-spread-r',
  '0.5',
  '--ic-spread-phi',
  '0.3',
  '--samples',
  '201',
  '--dt',
  '0.01',
  '--cutoff',
  '50',
  '--bins',
  '40',
];

const QUERY = '?v=1&m=0.2&gr=0.2&Dt=0.001&Dr=0.02&seed=7&T=40&R0=2&ens=1&ensN=64&ensdr=0.5&ensdp=0.3&map=0&portrait=0&play=0';

describe('the noise ensemble', () => {
  it('shows the statistics of N swimmers, the same bits as rototaxis ensemble', async () => {
    const { page, seen } = await open(QUERY);
    const view = page.locator('#view-ensemble');
    await view.scrollIntoViewIfNeeded();
    expect(await view.isVisible()).toBe(true);
    expect(await view.locator('figure.ensemble').getAttribute('data-state')).toBe('idle');
    expect(await view.locator('figure.ensemble').getAttribute('data-swimmers')).toBe('64');
    // four plots, each with a drawn line or bars, all within the view
    const box = (await view.boundingBox())!;
    const svgs = view.locator('.ensemble-grid svg:not(.ensemble-sweep)');
    // the D_r sweep only with enssw=1
    expect(await view.locator('svg.ensemble-sweep').isVisible()).toBe(false);
    expect(await svgs.count()).toBe(4);
    for (let i = 0; i < 4; i++) {
      const b = (await svgs.nth(i).boundingBox())!;
      expect(b.width).toBeGreaterThan(200);
      expect(b.x + b.width).toBeLessThanOrEqual(box.x + box.width + 1);
    }
    expect(await view.locator('.ensemble-line').count()).toBe(3);
    expect(await view.locator('.ensemble-bar').count()).toBe(40);
    const summary = await view.locator('.ensemble-summary').textContent();
    expect(summary).toMatch(/^64 \/ 64 swimmers · confined at T: \d+\.\d %/);
    // the page's numbers are the CLI's
    const stats = await page.evaluate(() => {
      const m = (window as unknown as { __rototaxis: { analysis: { ensemble: { last: unknown } } } }).__rototaxis;
      return m.analysis.ensemble.last as Record<string, unknown>;
    });
    const cli = JSON.parse(execFileSync('wasm-core/target/release/rototaxis', ENSEMBLE_FLAGS, { encoding: 'utf8', maxBuffer: 1 << 26 }));
    for (const key of ['times', 'msd', 'orientation_correlation', 'confined_fraction', 'r_histogram', 'mfpt']) expect(stats[key], key).toEqual(cli[key]);
    // the cloud the frames animate: the first 64 swimmers' positions, the CLI's bits
    const cloud = await page.evaluate(() => {
      const c = (window as unknown as { __rototaxis: { cloud: { xy: Float64Array; swimmers: number } | null } }).__rototaxis.cloud;
      return c && { xy: Array.from(c.xy), swimmers: c.swimmers };
    });
    expect(cloud?.swimmers).toBe(64);
    const withCloud = JSON.parse(
      execFileSync('wasm-core/target/release/rototaxis', [...ENSEMBLE_FLAGS, '--cloud', '64'], { encoding: 'utf8', maxBuffer: 1 << 26 }),
    );
    // a swimmer is followed no further once it has escaped: null in the CLI's JSON, NaN in the page's
    expect(cloud?.xy).toEqual((withCloud.cloud as (number | null)[]).map((v) => v ?? Number.NaN));
    // ± 2 standard errors around the MSD and the orientation correlation
    expect(await view.locator('.ensemble-band').count()).toBe(2);
    await page.screenshot({ path: 'test-results/ensemble.png', fullPage: false, clip: box });
    // the cloud moves in both frames: red points on the canvas at t > 0, none with enscl=off
    await page.locator('#frames').scrollIntoViewIfNeeded();
    for (let i = 0; i < 40; i++) await page.click('#step');
    const red = () => seenPixels(page, '#frames figure', 'red');
    const shown = await red();
    expect(shown.length).toBe(2);
    // the swimmers still inside the cut-off (an escaped one is followed no further, and leaves
    // the cloud where it crossed): some red in both frames, none once the cloud is off
    for (const n of shown) expect(n).toBeGreaterThan(20);
    expect(await page.locator('#frames figure.frame-rest').getAttribute('data-cloud')).toBe('64');
    await page.locator('#frames').screenshot({ path: 'test-results/ensemble-cloud.png' });
    await page.evaluate(() => {
      const select = document.querySelector<HTMLSelectElement>('#ctl-enscl')!;
      select.value = 'off';
      select.dispatchEvent(new Event('change'));
    });
    await waitIdle(page);
    expect(await red()).toEqual([0, 0]);
    // the exports carry their provenance and the same numbers
    const [csv] = await Promise.all([page.waitForEvent('download'), view.getByRole('button', { name: 'CSV of the ensemble statistics' }).click()]);
    const lines = readFileSync((await csv.path())!, 'utf8')
      .trim()
      .split('\n');
    expect(lines[0]).toContain('Zheng and H. Löwen');
    expect(lines.find((l) => l.startsWith('# link: '))).toContain('ens=1');
    const header = lines.findIndex((l) => !l.startsWith('#'));
    expect(lines[header]).toBe('t,msd,msd_se,orientation_correlation,orientation_se,confined_fraction');
    expect(lines.length - header - 1).toBe(201);
    const [json] = await Promise.all([page.waitForEvent('download'), view.getByRole('button', { name: 'JSON of the ensemble statistics' }).click()]);
    const data = JSON.parse(readFileSync((await json.path())!, 'utf8'));
    expect(data.msd).toEqual(cli.msd);
    expect(data.settings.n).toBe(64);
    expect(seen.consoleErrors).toEqual([]);
    await page.close();
  });

  it('starts a new ensemble when a slider moves, and says when a run is too long for the page', async () => {
    const { page, seen } = await open(QUERY);
    const before = await page.locator('.ensemble-summary').textContent();
    await page.locator('details[data-group="Noise"]').evaluate((d) => ((d as HTMLDetailsElement).open = true));
    const set = (id: string, value: string) =>
      page.evaluate(
        ([id, value]) => {
          const input = document.querySelector<HTMLInputElement>(`#${id}`)!;
          input.value = value;
          input.dispatchEvent(new Event('change'));
        },
        [id, value],
      );
    await set('ctl-ensN', '32');
    await waitIdle(page, 60_000);
    expect(await page.locator('figure.ensemble').getAttribute('data-swimmers')).toBe('32');
    expect(await page.locator('.ensemble-summary').textContent()).not.toEqual(before);
    await set('ctl-ensN', '10000');
    await set('ctl-T', '100000');
    await waitIdle(page, 60_000);
    expect(await page.locator('.ensemble-summary').textContent()).toContain('lower N or T');
    expect(seen.consoleErrors).toEqual([]);
    await page.close();
  });
});

describe("the paper's claims as gallery links", () => {
  it('open the ensemble with the numbers their captions state', async () => {
    const { page, seen } = await open('?v=1');
    const links = page.locator('ul.claims a');
    expect(await links.count()).toBe(2);
    // claim 1: noise localizes the swimmer started on α = 0 (44 % of 512 within the cut-off at T)
    await Promise.all([page.waitForURL(/ens=1/), links.nth(0).click()]);
    await waitIdle(page, 120_000);
    const summary = await page.locator('.ensemble-summary').textContent();
    expect(summary).toContain('512 / 512 swimmers · confined at T: 44.3 %');
    expect(await page.locator('#view-ensemble').isVisible()).toBe(true);
    // and the fraction against D_r: none localise without noise, more and more with it
    const sweep = page.locator('svg.ensemble-sweep');
    expect(await sweep.getAttribute('data-points')).toBe('8');
    const points = await page.evaluate(
      () =>
        (window as unknown as { __rototaxis: { analysis: { ensemble: { sweepPoints: { noiseR: number; confined: number }[] } } } }).__rototaxis.analysis
          .ensemble.sweepPoints,
    );
    expect(points[0]).toMatchObject({ noiseR: 0, confined: 0 });
    expect(points[points.length - 1].confined).toBeGreaterThan(0.8);
    expect(await sweep.locator('.ensemble-point').count()).toBe(7);
    expect(await sweep.locator('.ensemble-title').textContent()).toContain('vs D_r (0: 0 %)');
    await page.locator('#view-ensemble').screenshot({ path: 'test-results/ensemble-claim1.png' });
    // claim 2: the escaping domain survives the noise
    await page.goBack();
    await waitIdle(page, 60_000);
    await Promise.all([page.waitForURL(/ens=1/), page.locator('ul.claims a').nth(1).click()]);
    await waitIdle(page, 120_000);
    expect(await page.locator('.ensemble-summary').textContent()).toContain('confined at T: 0.0 % · mean first-passage time 9.39');
    // and beside the noise-free map, the probability over 16 realisations: what the caption says
    expect(await page.locator('#probabilitymap').isVisible()).toBe(true);
    expect(await page.locator('.probability-summary').textContent()).toBe(
      'K = 16: 2.7 % of the cells undecided (0 < P < 1), 100.0 % of those on a noise-free wall; 0.3 % change fate',
    );
    expect(seen.consoleErrors).toEqual([]);
    await page.close();
    // two ensembles of 512 and a 64² map of 16 noisy realisations: longer than the default guard
  }, 240_000);
});
