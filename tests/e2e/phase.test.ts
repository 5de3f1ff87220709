// Phase diagrams in the browser: colours of known cells, the worker (WASM) against the native CLI
// bit for bit, cancellation when m changes mid-map, the cache, a click that opens a cell.
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { PRESETS } from '../../web/src/state/presets';
import { useEnvironment, waitIdle, watch } from './browser';

const env = useEnvironment();
const fig4 = PRESETS.find((p) => p.id === 'fig4')!;

async function open(query: string): Promise<Page> {
  const page = await env.browser.newPage({ viewport: { width: 1280, height: 900 } });
  await page.goto(`${env.url}${query}`);
  await waitIdle(page, 60_000);
  return page;
}

/** The colour of the main map's cell containing (φ, R). */
function colourAt(page: Page, phi: number, r: number): Promise<number[]> {
  return page.evaluate(
    ([phi, r]) => {
      const canvas = document.querySelector<HTMLCanvasElement>('#phasemap canvas')!;
      const n = canvas.width;
      const col = Math.floor(((phi + Math.PI) / (2 * Math.PI)) * n);
      const row = Math.floor((r / 10) * n);
      return Array.from(
        canvas
          .getContext('2d')!
          .getImageData(col, n - 1 - row, 1, 1)
          .data.slice(0, 3),
      );
    },
    [phi, r],
  );
}

const BLUE = [33, 102, 172];
const YELLOW = [250, 210, 40];

describe('the Fig. 4 preset at a small resolution', () => {
  it('paints a known confined cell blue and a known escaping one yellow, in every panel', async () => {
    const page = await open(`${fig4.query}&res=32&play=0`);
    const seen = watch(page);
    expect(await colourAt(page, -2.5, 2.5)).toEqual(BLUE);
    expect(await colourAt(page, 0.05, 9.2)).toEqual(YELLOW);
    const panels = await page.$$eval('.tomography .phasemap', (els) =>
      els.map((e) => [(e as HTMLElement).dataset.m, (e as HTMLElement).dataset.state, Number((e as HTMLElement).dataset.confined)]),
    );
    expect(panels.map((p) => p[0])).toEqual(['0.08', '0.1', '0.15', '0.2', '0.25', '0.4']);
    expect(panels.every((p) => p[1] === 'idle')).toBe(true);
    // the confined domain grows as m falls (Fig. 4)
    const fractions = panels.map((p) => p[2] as number);
    for (let i = 1; i < fractions.length; i++) expect(fractions[i]).toBeLessThan(fractions[i - 1]);
    await page.screenshot({ path: 'test-results/fig4.png', fullPage: true });
    expect(seen.consoleErrors).toEqual([]);
    await page.close();
  });
});

describe("Fig. 4's link, with its seven maps", () => {
  it('paints the main map first, then all six panels whole (at 32²), before any map refines', async () => {
    const page = await env.browser.newPage({ viewport: { width: 1366, height: 768 } });
    // every whole picture as it lands on screen: the map and the side it is whole at
    await page.addInitScript(() => {
      const order: string[] = [];
      (window as unknown as { __wholes: string[] }).__wholes = order;
      new MutationObserver((records) => {
        for (const r of records) {
          const el = r.target as HTMLElement;
          if (el.dataset.whole) order.push(`${el.dataset.panel ?? 'main'} ${el.dataset.whole}`);
        }
      }).observe(document, { subtree: true, attributes: true, attributeFilter: ['data-whole'] });
    });
    await page.goto(`${env.url}${fig4.query}&play=0`);
    await waitIdle(page, 120_000);
    const order = await page.evaluate(() => (window as unknown as { __wholes: string[] }).__wholes);
    expect(order[0]).toBe('main 64');
    expect(order.slice(1, 7).sort()).toEqual(['a 32', 'b 32', 'c 32', 'd 32', 'e 32', 'f 32']);
    expect(order.slice(7).sort()).toEqual(['a 128', 'b 128', 'c 128', 'd 128', 'e 128', 'f 128', 'main 128']);
    await page.close();
  });
});

describe('the map computed in the workers', () => {
  const native = () =>
    JSON.parse(
      execFileSync(
        'wasm-core/target/release/rototaxis',
        ['phase-diagram', '--m', '0.15', '--gamma-r', '0.2', '--nx', '24', '--ny', '24', '--t', '120', '--cutoff', '50', '--theta0', '0'],
        { encoding: 'utf8', maxBuffer: 1 << 26 },
      ),
    );
  for (const kernel of ['auto', 'scalar'] as const) {
    it(`is bit-identical to the native CLI (kernel=${kernel}), and says which build computed it`, async () => {
      const page = await open(`?v=1&m=0.15&gr=0.2&res=24&mapT=120&play=0&kernel=${kernel}`);
      const data = await page.evaluate(() =>
        (window as unknown as { __rototaxis: { mapData: () => { codes: number[]; values: number[] } } }).__rototaxis.mapData(),
      );
      const ref = native();
      expect(data.codes).toEqual(ref.codes);
      for (const [k, v] of data.values.entries()) expect(v, `cell ${k}`).toBe(ref.values[k]);
      // Chromium has SIMD: auto picks the simd128 build
      expect(await page.textContent('#phasemap .map-progress')).toContain(kernel === 'auto' ? 'WASM simd128' : 'WASM scalar');
      await page.close();
    });
  }
});

describe('a light, stiff swimmer (issue #29)', () => {
  const native = (flags: string[]) =>
    JSON.parse(execFileSync('wasm-core/target/release/rototaxis', ['phase-diagram', ...flags], { encoding: 'utf8', maxBuffer: 1 << 26 }));

  it('gets the converged map, not a blow-up counted as escapes, and the caption says the step', async () => {
    // m = 0.02, γ_R = 0.557: γ_R/J = 111, where RK4 at the old dt = 0.09 painted every cell
    // escaped by t = 0.1 while the swimmer stays at R ≈ 16
    const page = await open('?v=1&m=0.02&gr=0.557&res=24&play=0');
    const ref = native(['--m', '0.02', '--gamma-r', '0.557', '--nx', '24', '--ny', '24']);
    const data = await page.evaluate(() => (window as unknown as { __rototaxis: { mapData: () => { codes: number[] } } }).__rototaxis.mapData());
    expect(data.codes).toEqual(ref.codes);
    const confined = Number(await page.getAttribute('#phasemap', 'data-confined'));
    expect(confined).toBeCloseTo(ref.confined_fraction, 12);
    expect(confined).toBeGreaterThan(0.9);
    // the caption under the map states, one tap away, the step the core took; the default view
    // shows no engine jargon
    const caption = page.locator('#phasemap .map-integration');
    expect(await caption.isVisible()).toBe(false);
    expect(await page.locator('#phasemap .map-status').textContent()).toBe('how this map was computed');
    await page.click('#phasemap .map-status');
    expect(await caption.isVisible()).toBe(true);
    const used = ref.integration.used as number;
    expect(await caption.textContent()).toBe(`ETDRK4, dt = ${Number(used.toPrecision(3))} (0.09 in units of the fastest turning rate)`);
    const [mapBox, captionBox] = [await page.locator('#phasemap canvas').boundingBox(), await caption.boundingBox()];
    expect(captionBox!.y).toBeGreaterThan(mapBox!.y + mapBox!.height - 1);
    expect(await page.locator('#phasemap .map-failed').isVisible()).toBe(false);
    await page.close();
  });

  it('says when the stability limit, not the accuracy step, set the step', async () => {
    // a heavy swimmer with a weak rotational friction at ω = 3 and a cut-off of 500: the
    // torque's frequency at the cut-off limits ETDRK4 below the accuracy step
    const page = await open('?v=1&pu=0&m=2&g=0.5&v0=2&gr=0.01&l=3&w=3&cut=500&mapT=20&res=16&play=0');
    const ref = native('--m 2 --gamma 0.5 --v0 2 --gamma-r 0.01 --l 3 --omega 3 --cutoff 500 --t 20 --nx 16 --ny 16'.split(' '));
    const { used, limit, accuracy } = ref.integration;
    expect(used).toBe(limit);
    expect(limit).toBeLessThan(accuracy);
    expect(await page.getAttribute('#phasemap', 'data-dt-limited')).toBe('true');
    expect(Number(await page.getAttribute('#phasemap', 'data-dt'))).toBe(used);
    expect(await page.textContent('#phasemap .map-integration')).toContain('the stability limit at these parameters');
    const data = await page.evaluate(() => (window as unknown as { __rototaxis: { mapData: () => { codes: number[] } } }).__rototaxis.mapData());
    expect(data.codes).toEqual(ref.codes);
    await page.screenshot({ path: 'test-results/map-step-limited.png' });
    await page.close();
  });
});

describe('the WASM kernel control', () => {
  it('reloads the page with the new build, every other setting kept', async () => {
    const page = await open('?v=1&m=0.17&res=16&play=0');
    expect(await page.textContent('#phasemap .map-progress')).toContain('WASM simd128');
    // its group opens when the link sets one of its values (res here); open it either way
    await page.locator('details[data-group="Phase diagram"]').evaluate((d) => ((d as HTMLDetailsElement).open = true));
    await Promise.all([page.waitForEvent('load'), page.selectOption('#ctl-kernel', 'scalar')]);
    await waitIdle(page, 60_000);
    const url = new URL(page.url());
    expect([url.searchParams.get('kernel'), url.searchParams.get('m'), url.searchParams.get('res')]).toEqual(['scalar', '0.17', '16']);
    expect(await page.textContent('#phasemap .map-progress')).toContain('WASM scalar');
    await page.close();
  });
});

describe('boundary refinement (opt-in)', () => {
  it('is labelled approximate, and equals the native CLI with the same tiles', async () => {
    const page = await open('?v=1&m=0.1&gr=0.2&res=32&mapT=120&play=0&refine=4');
    const data = await page.evaluate(() =>
      (window as unknown as { __rototaxis: { mapData: () => { codes: number[]; values: number[] } } }).__rototaxis.mapData(),
    );
    // the page tiles a 32×32 map in 16×16 tiles
    const ref = JSON.parse(
      execFileSync(
        'wasm-core/target/release/rototaxis',
        [
          'phase-diagram',
          '--m',
          '0.1',
          '--gamma-r',
          '0.2',
          '--nx',
          '32',
          '--ny',
          '32',
          '--t',
          '120',
          '--cutoff',
          '50',
          '--theta0',
          '0',
          '--refine',
          '4',
          '--tile',
          '16',
        ],
        { encoding: 'utf8', maxBuffer: 1 << 26 },
      ),
    );
    expect(data.codes).toEqual(ref.codes);
    const filled = data.values.filter((v) => Number.isNaN(v)).length;
    expect(filled).toBe(ref.values.filter((v: number | null) => v === null).length);
    expect(filled).toBeGreaterThan(100);
    expect(await page.textContent('#phasemap .map-progress')).toContain('APPROXIMATE: boundary refinement');
    await page.close();
  });
});

describe('changing m while the map computes', () => {
  it('never paints a tile of the old m afterwards, and going back is served from the cache', async () => {
    const page = await env.browser.newPage({ viewport: { width: 1280, height: 900 } });
    await page.goto(`${env.url}?v=1&m=0.2&gr=0.2&res=256&play=0`);
    await page.waitForFunction(() => (window as unknown as { __rototaxis: { paints: unknown[] } }).__rototaxis.paints?.length > 3);
    const before = await page.evaluate(() => {
      const paints = (window as unknown as { __rototaxis: { paints: unknown[] } }).__rototaxis.paints;
      const n = paints.length;
      const input = document.querySelector<HTMLInputElement>('#ctl-m')!;
      input.value = '0.25';
      input.dispatchEvent(new Event('change'));
      return n;
    });
    await waitIdle(page, 90_000);
    const after = await page.evaluate(() => (window as unknown as { __rototaxis: { paints: { m: number }[] } }).__rototaxis.paints.map((p) => p.m));
    expect(after.length).toBeGreaterThan(before);
    expect(after.slice(before).every((m) => m === 0.25)).toBe(true);
    // back to m = 0.25 → 0.2 → 0.25: the second visit is complete at once, from the cache
    const again = await page.evaluate(() => {
      const input = document.querySelector<HTMLInputElement>('#ctl-m')!;
      input.value = '0.2';
      input.dispatchEvent(new Event('change'));
      input.value = '0.25';
      input.dispatchEvent(new Event('change'));
      const map = document.getElementById('phasemap')!;
      return [map.dataset.state, map.dataset.tilesDone, map.dataset.tilesTotal];
    });
    expect(again[0]).toBe('idle');
    expect(again[1]).toBe(again[2]);
    await page.close();
  });
});

describe('clicking a cell', () => {
  it('opens that initial condition in the trajectory view', async () => {
    const page = await open('?v=1&m=0.2&gr=0.2&res=32&play=0');
    await page.locator('#phasemap canvas').scrollIntoViewIfNeeded();
    const box = (await page.locator('#phasemap canvas').boundingBox())!;
    // the cell at 30 % across and 40 % up
    await page.mouse.move(box.x + 0.3 * box.width, box.y + 0.6 * box.height);
    const readout = await page.textContent('#phasemap .map-readout');
    expect(readout).toMatch(/^φ_int = -?\d+\.\d+, R_int = \d+\.\d+: (confined|escapes)/);
    await page.mouse.click(box.x + 0.3 * box.width, box.y + 0.6 * box.height);
    await waitIdle(page);
    const col = Math.floor(0.3 * 32);
    const row = Math.floor(0.4 * 32);
    const phi = -Math.PI + ((col + 0.5) * 2 * Math.PI) / 32;
    const r = ((row + 0.5) * 10) / 32;
    expect(Number(await page.inputValue('#ctl-ph0'))).toBeCloseTo(phi, 3);
    expect(Number(await page.inputValue('#ctl-R0'))).toBeCloseTo(r, 3);
    const url = new URL(page.url());
    expect(Number(url.searchParams.get('R0'))).toBeCloseTo(r, 3);
    // the trajectory starts there
    const start = await page.evaluate(() => {
      const m = document.querySelector('.frame-rest .marker-initial')!;
      return [Number(m.getAttribute('cx')), Number(m.getAttribute('cy'))];
    });
    expect(start.every(Number.isFinite)).toBe(true);
    // and the map marks it
    expect(await page.getAttribute('#phasemap .ic-marker', 'visibility')).toBe('visible');
    // exports carry the parameters, the link and the engine version
    const [download] = await Promise.all([page.waitForEvent('download'), page.click('#phase .exports button:text("JSON")')]);
    const json = JSON.parse(readFileSync((await download.path())!, 'utf8'));
    expect(json.params.m).toBe(0.2);
    expect(json.link).toContain('R0=');
    expect(json.engine).toMatch(/^\d+\.\d+\.\d+$/);
    expect(json.codes).toHaveLength(32 * 32);
    // under the CLI's keys, with the CLI's values for the same map (docs/cli.md, "The contract")
    const cli = JSON.parse(
      execFileSync('wasm-core/target/release/rototaxis', ['phase-diagram', ...'--m 0.2 --gamma-r 0.2 --nx 32 --ny 32'.split(' ')], {
        encoding: 'utf8',
        maxBuffer: 1 << 26,
      }),
    );
    for (const key of ['model', 'params', 'unused', 'grid', 'settings', 'integration', 'axes', 'codes']) expect(json[key], key).toEqual(cli[key]);
    const [csv] = await Promise.all([page.waitForEvent('download'), page.click('#phase .exports button:text("CSV")')]);
    const lines = readFileSync((await csv.path())!, 'utf8')
      .trim()
      .split('\n');
    expect(lines[0]).toContain('Zheng and H. Löwen');
    expect(lines.filter((l) => !l.startsWith('#'))).toHaveLength(1 + 32 * 32);
    // the section's PNG: the map with its axes and a caption of its parameters, at twice the
    // figure's size, not a bare raster of 32 × 32 cells
    const [png] = await Promise.all([page.waitForEvent('download'), page.click('#phase .exports button:text("PNG")')]);
    const bytes = readFileSync((await png.path())!);
    const width = bytes.readUInt32BE(16);
    const height = bytes.readUInt32BE(20);
    const figure = (await page.locator('#phasemap').boundingBox())!;
    expect(width).toBeGreaterThanOrEqual(2 * Math.floor(figure.width) - 4);
    expect(height).toBeGreaterThan(width * 0.9);
    await page.close();
  });
});

describe('the tomography panels (the six of Fig. 4)', () => {
  it("each export CSV and JSON of their map, with the panel's mass", async () => {
    const page = await env.browser.newPage({ viewport: { width: 1366, height: 900 } });
    await page.goto(`${env.url}?v=1&tomo=0.1,0.2&res=32&play=0&portrait=0`);
    await waitIdle(page, 60_000);
    const panel = page.locator('.tomography .phasemap[data-panel="b"]');
    await panel.hover();
    const [json] = await Promise.all([page.waitForEvent('download'), panel.getByRole('button', { name: 'JSON of phase-diagram-b' }).click()]);
    expect(json.suggestedFilename()).toBe('phase-diagram-b.json');
    const data = JSON.parse(readFileSync((await json.path())!, 'utf8'));
    expect(data.params.m).toBe(0.2);
    expect(data.codes).toHaveLength(data.nx * data.ny);
    const [csv] = await Promise.all([page.waitForEvent('download'), panel.getByRole('button', { name: 'CSV of phase-diagram-b' }).click()]);
    const lines = readFileSync((await csv.path())!, 'utf8')
      .trim()
      .split('\n');
    expect(lines.find((l) => l.startsWith('# params: '))).toContain('"m":0.2');
    expect(lines.filter((l) => !l.startsWith('#'))).toHaveLength(1 + data.nx * data.ny);
    await page.close();
  });
});

describe('a tile worker that dies mid-tile', () => {
  it('is replaced, its tiles are computed again, and the map completes with no gap and no duplicate', async () => {
    const page = await env.browser.newPage({ viewport: { width: 1280, height: 900 } });
    await page.goto(`${env.url}?v=1&m=0.2&gr=0.2&res=128&play=0&portrait=0`);
    await page.waitForFunction(() => (window as unknown as { __rototaxis: { paints: unknown[] } }).__rototaxis.paints?.length > 4);
    const crashedAt = await page.evaluate(() => {
      const w = window as unknown as { __rototaxis: { crashTileWorker: (i: number) => void } };
      w.__rototaxis.crashTileWorker(0);
      return performance.now();
    });
    await waitIdle(page, 90_000);
    const result = await page.evaluate(() => {
      const r = (window as unknown as { __rototaxis: { phase: { scheduler: { restarts: number } }; paints: { gen: number; level: number }[] } }).__rototaxis;
      const map = document.getElementById('phasemap')!;
      return {
        restarts: r.phase.scheduler.restarts,
        paints: r.paints.length,
        done: map.dataset.tilesDone,
        total: map.dataset.tilesTotal,
        now: performance.now(),
      };
    });
    expect(result.restarts).toBe(1);
    expect(result.done).toBe(result.total);
    // every tile painted exactly once: coarse 16 + full 64
    expect(result.paints).toBe(Number(result.total));
    const text = (await page.$$eval('#messages li .text', (els) => els.map((e) => e.textContent))).join(' ');
    expect(text).toContain('A tile worker crashed and was replaced');
    console.log(`recovered and completed ${(result.now - crashedAt).toFixed(0)} ms after the crash`);
    await page.close();
  });
});

describe('a WASM trap inside a tile worker', () => {
  it('is reported, the worker replaced, and the map completes', async () => {
    const page = await env.browser.newPage({ viewport: { width: 1280, height: 900 } });
    // the map off, the workers idle: worker 1 is told to trap at its next chunk, then the map is
    // switched on, so that chunk is one of the map's first tiles (deterministic, not a race)
    await page.goto(`${env.url}?v=1&m=0.2&gr=0.2&res=128&play=0&portrait=0&map=0`);
    await waitIdle(page, 60_000);
    await page.evaluate(() =>
      (window as unknown as { __rototaxis: { crashTileWorker: (i: number, r: string) => void } }).__rototaxis.crashTileWorker(1, 'trap'),
    );
    await page.check('#ctl-map');
    // the trap reaches the page as an event: wait for the restart it causes, then for the map
    await page.waitForFunction(
      () => (window as unknown as { __rototaxis: { phase: { scheduler: { restarts: number } } } }).__rototaxis.phase.scheduler.restarts >= 1,
      undefined,
      { timeout: 60_000 },
    );
    await waitIdle(page, 90_000);
    const map = await page.evaluate(() => {
      const m = document.getElementById('phasemap')!;
      const r = (window as unknown as { __rototaxis: { phase: { scheduler: { restarts: number } } } }).__rototaxis;
      return { done: m.dataset.tilesDone, total: m.dataset.tilesTotal, restarts: r.phase.scheduler.restarts };
    });
    expect(map.done).toBe(map.total);
    expect(map.restarts).toBeGreaterThanOrEqual(1);
    const text = (await page.$$eval('#messages li .text', (els) => els.map((e) => e.textContent))).join(' ');
    expect(text).toContain('trapped and was replaced');
    expect(text).toContain('Phase diagram: ');
    await page.close();
  });
});
