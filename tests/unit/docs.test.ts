// The generated docs are what the code says today: docs/links.md from the field table,
// docs/cli.md from the CLI's help. `npm run docs` writes them.
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { cliMarkdown } from '../../scripts/cli-doc.mjs';
import { FIELDS } from '../../web/src/state/schema';
import { linksMarkdown } from '../../web/src/state/links-doc';

const root = join(__dirname, '..', '..');
const update = process.env.UPDATE_DOCS === '1';

function compare(file: string, text: string) {
  const path = join(root, file);
  if (update) writeFileSync(path, text);
  expect(readFileSync(path, 'utf8'), `${file} is out of date: run \`npm run docs\``).toBe(text);
}

describe('generated docs', () => {
  it('docs/links.md is the field table', () => {
    const text = linksMarkdown();
    // every key is there, once, as a row
    for (const f of FIELDS) expect(text.match(new RegExp(`^\\| \`${f.key}\` \\|`, 'gm'))?.length, f.key).toBe(1);
    compare('docs/links.md', text);
  });

  it("docs/cli.md is the CLI's help", () => {
    const text = cliMarkdown();
    expect(text).toContain('## `rototaxis phase-diagram`');
    compare('docs/cli.md', text);
  });
});
