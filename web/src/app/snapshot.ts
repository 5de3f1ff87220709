// PNG and SVG of a view: its SVG layer with the computed styles written inline and its canvas
// layers embedded as images, so the file looks like the screen without the page's style sheet.

import { button } from '../views/button';
import { BEFORE_SNAPSHOT, sheetPng } from '../views/figure-sheet';

const STYLE_PROPS = [
  'fill',
  'fill-opacity',
  'stroke',
  'stroke-width',
  'stroke-dasharray',
  'stroke-opacity',
  'opacity',
  'font-size',
  'font-family',
  'font-weight',
  'visibility',
  'text-anchor',
] as const;

function inlineStyles(source: Element, target: Element): void {
  const cs = getComputedStyle(source);
  const style = STYLE_PROPS.map((p) => `${p}:${cs.getPropertyValue(p)}`).join(';');
  target.setAttribute('style', style);
  for (let i = 0; i < source.children.length; i++) inlineStyles(source.children[i], target.children[i]);
}

/** Height of a caption line under a figure, in px. */
const CAPTION_LINE = 16;

/** A standalone SVG document of a figure (its first <svg> plus every <canvas> in it), with a
 *  caption under it when given (its parameters, the engine, the paper). */
export function figureSvg(figure: HTMLElement, caption: string[] = []): string {
  // a view that draws only near the screen draws now
  figure.dispatchEvent(new Event(BEFORE_SNAPSHOT));
  const svg = figure.querySelector('svg');
  const box = figure.getBoundingClientRect();
  const w = Math.round(svg?.clientWidth || box.width);
  const plotH = Math.round(svg?.clientHeight || box.height);
  const h = plotH + (caption.length > 0 ? caption.length * CAPTION_LINE + 8 : 0);
  const ns = 'http://www.w3.org/2000/svg';
  const out = document.createElementNS(ns, 'svg');
  out.setAttribute('xmlns', ns);
  out.setAttribute('width', String(w));
  out.setAttribute('height', String(h));
  out.setAttribute('viewBox', `0 0 ${w} ${h}`);
  const bg = document.createElementNS(ns, 'rect');
  bg.setAttribute('width', String(w));
  bg.setAttribute('height', String(h));
  bg.setAttribute('fill', getComputedStyle(document.documentElement).getPropertyValue('--panel').trim() || '#fff');
  out.appendChild(bg);
  const origin = (svg ?? figure).getBoundingClientRect();
  for (const canvas of figure.querySelectorAll('canvas')) {
    const r = canvas.getBoundingClientRect();
    const img = document.createElementNS(ns, 'image');
    img.setAttribute('href', canvas.toDataURL('image/png'));
    img.setAttribute('x', String(r.left - origin.left));
    img.setAttribute('y', String(r.top - origin.top));
    img.setAttribute('width', String(r.width));
    img.setAttribute('height', String(r.height));
    img.setAttribute('preserveAspectRatio', 'none');
    img.setAttribute('style', 'image-rendering:pixelated');
    out.appendChild(img);
  }
  if (svg) {
    const copy = svg.cloneNode(true) as SVGSVGElement;
    inlineStyles(svg, copy);
    copy.removeAttribute('width');
    copy.removeAttribute('height');
    const g = document.createElementNS(ns, 'g');
    while (copy.firstChild) g.appendChild(copy.firstChild);
    out.appendChild(g);
  }
  caption.forEach((line, i) => {
    const t = document.createElementNS(ns, 'text');
    t.setAttribute('x', '8');
    t.setAttribute('y', String(plotH + 4 + (i + 1) * CAPTION_LINE - 4));
    t.setAttribute('style', `font-size:12px;font-family:${getComputedStyle(figure).fontFamily};fill:${getComputedStyle(figure).color}`);
    t.textContent = line;
    out.appendChild(t);
  });
  return new XMLSerializer().serializeToString(out);
}

/** The same picture as a PNG at twice the screen size (null if it cannot be drawn). */
export function figurePng(figure: HTMLElement, scale = 2, caption: string[] = []): Promise<Blob | null> {
  return sheetPng(figureSvg(figure, caption), scale).catch(() => null);
}

/**
 * A small PNG/SVG toolbar in the corner of a figure, for a mouse. On touch it would cover the
 * figure's title and legend: the same two exports go into `menu` (see `exportMenu`) instead, and
 * the style sheet shows one or the other by the kind of pointer.
 */
export function addFigureExports(
  figure: HTMLElement,
  name: string,
  download: (blob: Blob, file: string) => void,
  menu?: HTMLElement,
  data?: { csv: () => Blob | null; json: () => Blob | null },
): void {
  const bar = document.createElement('div');
  bar.className = 'figure-exports';
  bar.setAttribute('role', 'group');
  bar.setAttribute('aria-label', `export ${name}`);
  const png = () => void figurePng(figure).then((blob) => blob && download(blob, `${name}.png`));
  const svg = () => download(new Blob([figureSvg(figure)], { type: 'image/svg+xml' }), `${name}.svg`);
  bar.append(button('PNG', png, { aria: `PNG of ${name}` }), button('SVG', svg, { aria: `SVG of ${name}` }));
  const words = name.replace(/-/g, ' ');
  menu?.append(button(`${words} PNG`, png), button(`${words} SVG`, svg));
  // a map's numbers too (a tomography panel): CSV and JSON with their provenance
  if (data) {
    const save = (make: () => Blob | null, ext: string) => () => {
      const blob = make();
      if (blob) download(blob, `${name}.${ext}`);
    };
    bar.append(button('CSV', save(data.csv, 'csv'), { aria: `CSV of ${name}` }), button('JSON', save(data.json, 'json'), { aria: `JSON of ${name}` }));
    menu?.append(button(`${words} CSV`, save(data.csv, 'csv')), button(`${words} JSON`, save(data.json, 'json')));
  }
  figure.appendChild(bar);
}

/** An "Export" menu for touch, right after `anchor` (a view's heading); returns the box its
 *  buttons go in. */
export function exportMenu(anchor: Element): HTMLElement {
  const details = document.createElement('details');
  details.className = 'export-menu';
  const summary = document.createElement('summary');
  summary.textContent = 'Export';
  const box = document.createElement('div');
  box.className = 'export-menu-items';
  box.setAttribute('role', 'group');
  details.append(summary, box);
  anchor.after(details);
  return box;
}
