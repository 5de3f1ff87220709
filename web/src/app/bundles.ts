// One-click figure bundles: a zip per paper figure with every panel's data (CSV and
// JSON with provenance), the figure laid out like the paper's (SVG and PNG, with a caption of
// the parameters), a README.txt with the command lines that regenerate each CSV byte for byte,
// and check.sh that runs them. A button opens the figure's state when the page shows another,
// waits until every view is complete, then builds and downloads the zip.

import { startAllDeferred } from './deferral';
import type { Zippable } from 'fflate';
import { createZipWorker } from './workers';
import { COMPARISONS, PRESETS } from '../state/presets';
import { keysOf, type State } from '../state/schema';
import type { Store } from '../state/store';
import { decodeUrl, sameValue } from '../state/url';
import { button } from '../views/button';
import { sheetPng, sheetSvg } from '../views/figure-sheet';
import { BUNDLED_FIGURES, BundleError, type BundleSources, type FigureContents, figureContents, panelCsv, panelJson } from './bundle/contents';
import { CITATION } from './export';
import { isLocal, LOCAL_NOTE } from './links';
import { jsonCommand, SHARDS, shardedCommand } from './bundle/commands';

/** A text file's bytes (fflate's strToU8 is the same UTF-8; importing it would evaluate fflate's
 *  tables in the page's first task, where the zip itself runs in a worker). */
const encoder = new TextEncoder();
const utf8 = (text: string): Uint8Array => encoder.encode(text);

/** The link each figure's bundle is made from: its preset (Fig. 5: left against right). */
function figureLink(figure: number): { query: string; view: string } {
  if (figure === 5) return COMPARISONS.find((c) => c.id === 'fig5-left-right')!;
  return PRESETS.find((p) => p.figure === figure)!;
}

/** Resolves once no view but the bundle itself is computing. */
function whenViewsIdle(): Promise<void> {
  const idle = () => (document.documentElement.dataset.busy ?? '').split(' ').every((v) => v === '' || v === 'bundle' || v === 'url');
  return new Promise((resolve) => {
    const check = () => {
      if (!idle()) return;
      observer.disconnect();
      resolve();
    };
    const observer = new MutationObserver(check);
    observer.observe(document.documentElement, { attributes: true, attributeFilter: ['data-busy'] });
    // the views a state change starts mark themselves busy at once; look after two frames
    requestAnimationFrame(() => requestAnimationFrame(check));
  });
}

/** The README.txt of a bundle. */
export function bundleReadme(c: FigureContents, link: string, engine: string): string {
  const name = `fig${c.figure}`;
  const out = [
    `Rototaxis Explorer: figure bundle of ${c.title}`,
    '',
    `Paper:  ${CITATION}`,
    `Link:   ${link}`,
    ...(isLocal() ? [`        ${LOCAL_NOTE}`] : []),
    `Engine: rototaxis-core ${engine}`,
    '',
    ...c.caption,
    '',
    'Files',
    `  ${name}.svg, ${name}.png   the figure laid out like the paper's: panels (a), (b), ... with their axes, and the parameters under them`,
    ...c.panels.flatMap((p) => [`  ${p.file}.csv, ${p.file}.json   ${p.title}`]),
    '  README.txt                 this file',
    '  check.sh                   runs every command below and compares its output with the CSV, byte for byte',
    '',
    "Each CSV starts with '# key: value' lines: the paper, the link, the engine and every input.",
    'The JSON holds the same inputs and the data.',
    '',
    'Regenerate',
    '  The command-line core of the same engine version prints the same bits (native or WASM).',
    '  In the repository: cd wasm-core && cargo build --release --bin rototaxis, and put',
    "  wasm-core/target/release on your PATH. The lines of each CSV below its '#' lines are what",
    '  its command prints:',
    '',
    ...c.panels.flatMap((p) => {
      const sharded = shardedCommand(p.command, p.file);
      const parts = sharded ? [`  or its JSON in ${SHARDS} shards (a cluster's array job), merged into the same bytes:`, `  ${sharded}`] : [];
      return [`${p.file}.csv:`, `  ${p.command}`, ...parts, ''];
    }),
    'Check them all: bash check.sh (and bash check.sh --shards: the sharded forms too)',
    '',
  ];
  return out.join('\n');
}

export function bundleCheck(c: FigureContents): string {
  const lines = [
    '#!/usr/bin/env bash',
    '# Regenerates every CSV of this bundle with the CLI (rototaxis on the PATH) and compares it',
    "# with the file's rows below its '#' lines, byte for byte.",
    '# With --shards: also runs each sharded form and compares the merged JSON with the plain one.',
    'cd "$(dirname "$0")" || exit 2',
    'status=0',
    'shards=0; [ "$1" = --shards ] && shards=1',
    'parts=$(mktemp -d) || exit 2',
  ];
  for (const p of c.panels) {
    lines.push(
      `if diff <(grep -v '^#' ${p.file}.csv) <(${p.command}) > /dev/null; then echo "${p.file}.csv: the same bytes"; else echo "${p.file}.csv: DIFFERS"; status=1; fi`,
    );
    const sharded = shardedCommand(p.command, `"$parts"/${p.file}`);
    if (sharded)
      lines.push(
        `if [ $shards = 1 ]; then if diff <(${jsonCommand(p.command)}) <(${sharded}) > /dev/null; then echo "${p.file}: its ${SHARDS} shards merge to the same bytes"; else echo "${p.file}: the shards DIFFER"; status=1; fi; fi`,
      );
  }
  lines.push('rm -rf "$parts"');
  lines.push('exit $status', '');
  return lines.join('\n');
}

/** Every file of a bundle, under one folder, zipped. */
export async function bundleZip(c: FigureContents, link: string, engine: string): Promise<{ zip: Uint8Array; files: string[] }> {
  const name = `fig${c.figure}`;
  const svg = sheetSvg(c.title, c.sheet.panels, c.sheet.columns, [...c.caption, `rototaxis-core ${engine} · ${CITATION}`]);
  const png = new Uint8Array(await (await sheetPng(svg, 2)).arrayBuffer());
  const files: Record<string, Uint8Array> = {
    'README.txt': utf8(bundleReadme(c, link, engine)),
    'check.sh': utf8(bundleCheck(c)),
    [`${name}.svg`]: utf8(svg),
    [`${name}.png`]: png,
  };
  for (const p of c.panels) {
    files[`${p.file}.csv`] = utf8(panelCsv(p));
    files[`${p.file}.json`] = utf8(panelJson(p));
  }
  const folder = `rototaxis-${name}`;
  const tree = Object.fromEntries(Object.entries(files).map(([f, data]) => [`${folder}/${f}`, data]));
  // a fixed date: the same inputs give the same zip (compressed in a worker: web/src/worker/zip.worker.ts)
  return { zip: await zipped(tree, Date.parse('2020-05-01T00:00:00Z')), files: Object.keys(files) };
}

/** fflate's zipSync in a worker of its own, so that the main thread does not compress. */
function zipped(tree: Zippable, mtime: number): Promise<Uint8Array> {
  const worker = createZipWorker();
  return new Promise<Uint8Array>((resolve, reject) => {
    worker.onmessage = (e: MessageEvent<{ zip?: Uint8Array; error?: string }>) =>
      e.data.zip ? resolve(e.data.zip) : reject(new Error(e.data.error ?? 'the zip worker failed'));
    worker.onerror = (e) => reject(new Error(`the zip worker failed: ${e.message}`));
    worker.postMessage({ tree, mtime });
  }).finally(() => worker.terminate());
}

/** The bundle buttons in the gallery and what they do. */
export class FigureBundles {
  private status: HTMLElement;
  private running = false;

  constructor(
    gallery: HTMLElement,
    private readonly store: Store,
    private readonly sources: BundleSources,
    private readonly engine: () => string,
    private readonly busy: (busy: boolean) => void,
    private readonly download: (blob: Blob, name: string) => void,
  ) {
    const box = document.createElement('div');
    box.className = 'bundles';
    const heading = document.createElement('h3');
    heading.textContent = 'Figure bundles';
    const what = document.createElement('p');
    what.className = 'caption';
    what.textContent =
      "One zip per figure: every panel's data as CSV and JSON with its parameters, the figure laid out like the paper's (SVG, PNG), and the command lines that regenerate each CSV byte for byte.";
    const row = document.createElement('div');
    row.className = 'bundle-buttons';
    row.setAttribute('role', 'group');
    row.setAttribute('aria-label', 'figure bundles');
    for (const f of BUNDLED_FIGURES) {
      const b = button(`Fig. ${f}`, () => void this.make(f), { aria: `Fig. ${f} bundle (zip)` });
      b.dataset.bundle = String(f);
      row.appendChild(b);
    }
    this.status = document.createElement('p');
    this.status.className = 'bundle-status';
    this.status.setAttribute('role', 'status');
    box.append(heading, what, row, this.status);
    gallery.appendChild(box);
  }

  /** Open the figure's state unless the page shows it, wait for the views, build, download. */
  async make(figure: number): Promise<void> {
    if (this.running) return;
    this.running = true;
    this.busy(true);
    this.status.dataset.result = '';
    // a bundle holds every panel of its figure, on the screen or not
    startAllDeferred();
    try {
      const link = figureLink(figure);
      const target = decodeUrl(link.query).state;
      const display = keysOf('display');
      const patch: Partial<Record<keyof State, unknown>> = {};
      const current = this.store.get();
      for (const k of Object.keys(target) as (keyof State)[]) if (!display.has(k) && !sameValue(current[k], target[k])) patch[k] = target[k];
      if (Object.keys(patch).length > 0) {
        this.say(`Fig. ${figure} bundle: opening the figure…`);
        this.store.set(patch as Partial<State>);
        if (location.hash !== `#${link.view}`) location.hash = link.view;
      }
      this.say(`Fig. ${figure} bundle: waiting for the views to finish…`);
      let contents: FigureContents | null = null;
      for (let attempt = 0; attempt < 2 && !contents; attempt++) {
        await whenViewsIdle();
        try {
          contents = figureContents(figure, this.sources);
        } catch (e) {
          if (!(e instanceof BundleError) || attempt === 1) throw e;
        }
      }
      this.store.flushUrl();
      const { link: address, engine } = { link: this.sources.provenance().link, engine: this.engine() };
      const { zip, files } = await bundleZip(contents!, address, engine);
      const name = `rototaxis-fig${figure}.zip`;
      this.download(new Blob([zip as BlobPart], { type: 'application/zip' }), name);
      this.say(`Fig. ${figure} bundle saved: ${name}, ${files.length} files, ${(zip.length / 1024).toFixed(0)} kB.`);
      this.status.dataset.result = 'saved';
    } catch (e) {
      this.say(`Fig. ${figure} bundle not made: ${e instanceof Error ? e.message : String(e)}`);
      this.status.dataset.result = 'failed';
    } finally {
      this.running = false;
      this.busy(false);
    }
  }

  private say(text: string): void {
    this.status.textContent = text;
  }
}
