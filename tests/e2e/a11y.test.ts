// An automated accessibility check (axe-core in the page): no serious or critical violations.
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { describe, expect, it } from 'vitest';
import { useEnvironment, waitIdle } from './browser';

const axeSource = readFileSync(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');
const env = useEnvironment();

interface Violation {
  id: string;
  impact: string;
  help: string;
  nodes: { target: string[] }[];
}

for (const [name, query] of [
  ['the default page', '?v=1&res=32&play=0'],
  ['presentation mode with the projector theme', '?v=1&pres=1&theme=projector&res=32&play=0'],
  ['the analysis views', '?v=1&stab=1&sn=12&acc=1&accn=8&map=0&play=0'],
]) {
  describe(`accessibility of ${name}`, () => {
    it('has no serious or critical axe violations', async () => {
      // axe is injected as an inline script: the test context lets it past the page's CSP
      const context = await env.browser.newContext({ viewport: { width: 1280, height: 900 }, bypassCSP: true });
      const page = await context.newPage();
      await page.goto(`${env.url}${query}`);
      await waitIdle(page, 60_000);
      await page.addScriptTag({ content: axeSource });
      const violations = await page.evaluate(async () => {
        const axe = (window as unknown as { axe: { run: (ctx: unknown, opts: unknown) => Promise<{ violations: Violation[] }> } }).axe;
        const r = await axe.run(document, { resultTypes: ['violations'] });
        return r.violations.map((v) => ({ id: v.id, impact: v.impact, help: v.help, nodes: v.nodes.slice(0, 3).map((n) => ({ target: n.target })) }));
      });
      const bad = violations.filter((v) => v.impact === 'serious' || v.impact === 'critical');
      expect(bad, JSON.stringify(bad, null, 1)).toEqual([]);
      await context.close();
    });
  });
}
