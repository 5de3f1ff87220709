// Fitting a measured track in the page (docs/fit.md): a researcher loads the synthetic example
// track, fits m, γ_R and v0, reads the estimates (the native CLI's numbers), the residuals and
// what the swimmer does, and opens the fit: the sliders take the fitted values and the track's
// samples are drawn over both frames. A bad file gets the CLI's one-line message on screen; a
// running fit can be cancelled.
import { execFileSync } from 'node:child_process';
import { writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { tmpdir } from 'node:os';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { type Watched, seeView, useEnvironment, waitIdle, watch } from './browser';

const env = useEnvironment();
const CLI = 'wasm-core/target/release/rototaxis';

async function open(query = '?v=1&map=0&play=0'): Promise<{ page: Page; seen: Watched }> {
  const page = await env.browser.newPage({ viewport: { width: 1366, height: 900 } });
  // a returning visitor: the first visit's welcome would cover the rest frame
  await page.addInitScript(() => localStorage.setItem('rototaxis.welcomed', '1'));
  const seen = watch(page);
  await page.goto(`${env.url}${query}`);
  await waitIdle(page, 90_000);
  await seeView(page, '#fit');
  return { page, seen };
}

describe('fitting a track', () => {
  it('fits the example track, shows the estimates the CLI gives, and opens the fit over both frames', async () => {
    // the page's sliders at Fig. 5 right (m = 0.15, γ_R = 0.25): the first guesses
    const { page, seen } = await open('?v=1&m=0.15&gr=0.25&map=0&play=0');
    const fit = page.locator('#fit');
    await fit.getByRole('button', { name: 'Use the example track (synthetic)' }).click();
    await expect.poll(() => fit.locator('.fit-status').textContent()).toContain('fit-example.csv: 301 rows read');
    await fit.getByRole('button', { name: 'Fit', exact: true }).click();
    await waitIdle(page, 120_000);
    const status = (await fit.locator('.fit-status').textContent()) ?? '';
    expect(status).toMatch(/^fit-example\.csv: 301 samples with φ, fitted in \d+\.\d s\.$/);
    // the table: the truth of the example's header within the stated errors, and the CLI's numbers
    const report = await page.evaluate(() => (window as unknown as { __rototaxis: { fit: { shown: unknown } } }).__rototaxis.fit.shown);
    const f = (report as { fits: { estimates: Record<string, number>; standard_errors: Record<string, number> }[] }).fits[0];
    for (const [k, truth] of [
      ['m', 0.15],
      ['gamma_r', 0.2],
      ['v0', 2],
    ] as const) {
      expect(Math.abs(f.estimates[k] - truth)).toBeLessThan(4 * f.standard_errors[k]);
    }
    const cli = JSON.parse(
      execFileSync(CLI, ['fit', '--data', 'public/fit-example.csv', '--free', 'm,gamma_r,v0', '--m', '0.15', '--gamma-r', '0.25'], { encoding: 'utf8' }),
    );
    // the same core, native and WASM: the same bits
    expect(f.estimates).toEqual(cli.fits[0].estimates);
    const table = fit.locator('.fit-table').first();
    expect(await table.isVisible()).toBe(true);
    const text = (await table.textContent()) ?? '';
    expect(text).toContain('γ_R');
    expect(text).toContain('confined, on circle B+');
    expect(text).toContain('stable');
    // the residual plot: a dot per sample and coordinate, inside the section
    expect(await fit.locator('.fit-residual-x circle').count()).toBe(301);
    expect(await fit.locator('.fit-residual-phi circle').count()).toBe(301);
    const plot = (await fit.locator('svg.fit-residuals').boundingBox())!;
    const section = (await fit.boundingBox())!;
    expect(plot.width).toBeGreaterThan(280);
    expect(plot.x + plot.width).toBeLessThanOrEqual(section.x + section.width + 1);
    await page.screenshot({ path: join(tmpdir(), 'fit-report.png') });
    // open it: the sliders take the fit, the frames show the track's samples, the page is on them
    await fit.getByRole('button', { name: 'Open the inertial fit' }).click();
    await waitIdle(page, 90_000);
    const m = await page.locator('#ctl-m').inputValue();
    expect(Number(m)).toBeCloseTo(f.estimates.m, 6);
    expect(page.url()).toContain('pu=0');
    for (const frame of await page.locator('.frame').all()) expect(await frame.getAttribute('data-track')).toBe('301');
    const frames = (await page.locator('#frames').boundingBox())!;
    expect(frames.y).toBeGreaterThanOrEqual(-1);
    expect(frames.y).toBeLessThan(900 / 2);
    await page.screenshot({ path: join(tmpdir(), 'fit-open.png') });
    expect(seen.consoleErrors).toEqual([]);
    await page.close();
  });

  it('says what is wrong with a bad file, in the CLI words, on screen', async () => {
    const { page } = await open();
    const fit = page.locator('#fit');
    const bad = join(tmpdir(), 'bad-track.csv');
    writeFileSync(bad, 't,x,y\n0,1,2\n0.1,abc,2\n');
    await fit.locator('input[type="file"]').setInputFiles(bad);
    await expect.poll(() => fit.locator('.fit-status').textContent()).toContain('rows read');
    await fit.getByRole('button', { name: 'Fit', exact: true }).click();
    await waitIdle(page, 60_000);
    const status = fit.locator('.fit-status');
    expect(await status.textContent()).toBe("bad-track.csv: row 3: x is not a number: 'abc'");
    expect(await status.evaluate((e) => e.classList.contains('fit-error'))).toBe(true);
    expect(await status.isVisible()).toBe(true);
    expect(parseFloat(await status.evaluate((e) => getComputedStyle(e).fontSize))).toBeGreaterThanOrEqual(16);
    await page.close();
  });

  it('cancels a running fit', async () => {
    const { page } = await open();
    const fit = page.locator('#fit');
    await fit.getByRole('button', { name: 'Use the example track (synthetic)' }).click();
    await expect.poll(() => fit.locator('.fit-status').textContent()).toContain('rows read');
    await fit.getByRole('button', { name: 'Fit', exact: true }).click();
    await fit.getByRole('button', { name: 'Cancel' }).click();
    await waitIdle(page, 10_000);
    expect(await fit.locator('.fit-status').textContent()).toBe('The fit was cancelled.');
    expect(await fit.locator('.fit-results').isVisible()).toBe(false);
    expect(await fit.getByRole('button', { name: 'Cancel' }).isVisible()).toBe(false);
    await page.close();
  });
});
