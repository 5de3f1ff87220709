// Figure bundles (issue #16), as a researcher takes a figure home: from the gallery, one click
// per figure opens it, waits for its views and downloads a zip. The test unzips each one: every
// file is there, the parameters parse, and the command lines of its README, run with the CLI,
// print its CSV files' rows byte for byte (and its check.sh says so too).
import { execFileSync, execSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync, mkdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { unzipSync, strFromU8 } from 'fflate';
import { describe, expect, it } from 'vitest';
import { useEnvironment, waitIdle, watch } from './browser';

const env = useEnvironment();
const CLI = resolve('wasm-core/target/release/rototaxis');

/** The README's command of each CSV file: the line after "<file>.csv:". */
function commands(readme: string): Map<string, string> {
  const out = new Map<string, string>();
  const lines = readme.split('\n');
  lines.forEach((line, i) => {
    const m = /^(fig\d-[\w-]+\.csv):$/.exec(line);
    if (m) out.set(m[1], lines[i + 1].trim());
  });
  return out;
}

/** The rows of a CSV file below its '#' lines. */
const rows = (csv: string) =>
  csv
    .split('\n')
    .filter((l) => !l.startsWith('#'))
    .join('\n');

const PANELS: Record<number, string[]> = {
  2: ['fig2-portrait'],
  3: ['fig3-trajectory'],
  4: ['fig4-a', 'fig4-b', 'fig4-c', 'fig4-d', 'fig4-e', 'fig4-f'],
  5: ['fig5-left', 'fig5-right'],
  6: ['fig6-stability'],
  7: ['fig7-accuracy'],
};
const SHEET_PANELS: Record<number, number> = { 2: 1, 3: 6, 4: 6, 5: 6, 6: 3, 7: 1 };

describe('figure bundles', () => {
  it('one click per figure: the zip holds every panel, its parameters, and commands that reproduce its CSV bit for bit', async () => {
    const page = await env.browser.newPage({ viewport: { width: 1366, height: 900 }, acceptDownloads: true });
    const seen = watch(page);
    // the Fig. 4 map's resolution: lower in the test, the same code path
    await page.goto(`${env.url}?v=1&play=0`);
    await waitIdle(page, 120_000);
    const out = mkdtempSync(join(tmpdir(), 'bundles-'));
    for (const figure of [5, 3, 2, 6, 7, 4]) {
      const button = page.locator(`[data-bundle="${figure}"]`);
      await button.scrollIntoViewIfNeeded();
      const [download] = await Promise.all([page.waitForEvent('download', { timeout: 240_000 }), button.click()]);
      expect(download.suggestedFilename()).toBe(`rototaxis-fig${figure}.zip`);
      const zip = unzipSync(readFileSync((await download.path())!));
      const folder = `rototaxis-fig${figure}/`;
      const names = Object.keys(zip).map((n) => n.slice(folder.length));
      const expected = ['README.txt', 'check.sh', `fig${figure}.svg`, `fig${figure}.png`, ...PANELS[figure].flatMap((p) => [`${p}.csv`, `${p}.json`])];
      expect(names.sort()).toEqual(expected.sort());
      // the status line says it, and where the user looks: beside the buttons
      await waitIdle(page, 60_000);
      expect(await page.locator('.bundle-status').textContent()).toMatch(
        new RegExp(`Fig. ${figure} bundle saved: rototaxis-fig${figure}.zip, ${expected.length} files`),
      );
      const text = (n: string) => strFromU8(zip[folder + n]);
      // a PNG, and an SVG laid out in panels with the parameters under them
      expect(Array.from(zip[`${folder}fig${figure}.png`].slice(1, 4))).toEqual([80, 78, 71]);
      const svg = text(`fig${figure}.svg`);
      expect(svg.match(/class="panel"/g)?.length).toBe(SHEET_PANELS[figure]);
      expect(svg).toContain('Zheng and H. Löwen');
      expect(svg).toMatch(/γ_R = [\d.]+/);
      const readme = text('README.txt');
      expect(readme).toContain('Phys. Rev. Research 2, 023079 (2020)');
      expect(readme).toMatch(/Link: +http:\/\/127\.0\.0\.1:\d+\/\?v=1/);
      const cmds = commands(readme);
      expect([...cmds.keys()].sort()).toEqual(PANELS[figure].map((p) => `${p}.csv`).sort());
      for (const panel of PANELS[figure]) {
        const csv = text(`${panel}.csv`);
        // the header's parameters parse, and the JSON's are the same
        const params = JSON.parse(/^# params: (.*)$/m.exec(csv)![1]);
        expect(params.gamma).toBeGreaterThan(0);
        expect(Number.isFinite(params.m)).toBe(true);
        expect(JSON.parse(text(`${panel}.json`)).params).toEqual(params);
        expect(csv).toMatch(/^# engine: /m);
        expect(csv).toMatch(/^# link: http/m);
        // the README's command prints the CSV's rows, byte for byte
        const command = cmds.get(`${panel}.csv`)!;
        expect(command.startsWith('rototaxis ')).toBe(true);
        const printed = execSync(command.replace(/^rototaxis /, `${CLI} `), { encoding: 'utf8', maxBuffer: 1 << 28, shell: '/bin/bash' });
        const want = rows(csv);
        expect(printed.length, `${panel}.csv: the length of the command's output`).toBe(want.length);
        expect(printed === want, `${panel}.csv: the command's output differs`).toBe(true);
      }
      // check.sh, as a person runs it, with the CLI on the PATH
      const dir = join(out, `fig${figure}`);
      for (const [n, data] of Object.entries(zip)) {
        mkdirSync(dirname(join(dir, n)), { recursive: true });
        writeFileSync(join(dir, n), data);
      }
      // with --shards, every sharded form of the README too: a map's or a sweep's JSON in parts,
      // merged, is the plain command's JSON
      const check = execFileSync('bash', [join(dir, folder, 'check.sh'), '--shards'], {
        encoding: 'utf8',
        env: { ...process.env, PATH: `${dirname(CLI)}:${process.env.PATH}` },
      });
      const sharded = (p: string) => readme.includes(`--shard $k/4 > ${p}.part$k.json`);
      // Fig. 4's maps and Fig. 6's sweep shard; a trajectory, Fig. 2 and Fig. 7 do not
      expect(PANELS[figure].map(sharded)).toEqual(PANELS[figure].map(() => figure === 4 || figure === 6));
      expect(check.trim().split('\n')).toEqual(
        PANELS[figure].flatMap((p) => [`${p}.csv: the same bytes`, ...(sharded(p) ? [`${p}: its 4 shards merge to the same bytes`] : [])]),
      );
    }
    expect(seen.consoleErrors).toEqual([]);
    await page.close();
  }, 900_000);
});
