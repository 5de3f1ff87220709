// The paper's figures as links: in the header (short) and in the gallery (with captions). The
// links carry the current display fields, so a lecturer in presentation mode and the projector
// theme stays in them: they are rewritten whenever one changes.

import { CLAIMS, COMPARISONS, keyName, PRESETS, presetChip, presetHref } from '../state/presets';
import { keysOf } from '../state/schema';
import type { Store } from '../state/store';

/** The key that opens a preset, as the help and the captions name it. */
export { keyName };

/** A gallery entry: its link (returned, for the caller to mark and point) and its caption. */
function item(list: Element | null, title: string, caption: string): HTMLAnchorElement {
  const li = document.createElement('li');
  const link = document.createElement('a');
  link.textContent = title;
  const cap = document.createElement('span');
  cap.className = 'caption';
  cap.textContent = caption;
  li.append(link, cap);
  list?.appendChild(li);
  return link;
}

/** On a phone the header's figure links are behind one button (style.css): it opens and closes
 *  them, Esc and a chosen link close them. */
function figuresMenu(nav: HTMLElement): void {
  const button = document.getElementById('figures-button');
  const top = nav.closest<HTMLElement>('.top');
  if (!button || !top) return;
  const set = (open: boolean) => {
    top.classList.toggle('figures-open', open);
    button.setAttribute('aria-expanded', String(open));
  };
  button.addEventListener('click', () => set(!top.classList.contains('figures-open')));
  nav.addEventListener('click', (e) => {
    if ((e.target as HTMLElement).closest('a')) set(false);
  });
  top.addEventListener('keydown', (e) => {
    if (e.key === 'Escape' && top.classList.contains('figures-open')) {
      set(false);
      button.focus();
    }
  });
}

export function buildGallery(header: HTMLElement, gallery: HTMLElement, store: Store): void {
  figuresMenu(header);
  const list = gallery.querySelector('ul');
  const links: { a: HTMLAnchorElement; preset: { query: string; view: string } }[] = [];
  for (const p of PRESETS) {
    // the build wrote the chip into index.html (its size is there at the first paint); a page
    // served without the build (vite dev) gets it here
    let a = header.querySelector<HTMLAnchorElement>(`a[data-preset="${p.id}"]`);
    if (!a) {
      a = document.createElement('a');
      const chip = presetChip(p);
      a.textContent = chip.label;
      a.title = chip.title;
      a.dataset.preset = p.id;
      header.appendChild(a);
    }
    const link = item(list, p.title, ` ${p.caption} Tests ${p.equation}. (key ${keyName(p.hotkey)})`);
    link.dataset.preset = p.id;
    links.push({ a, preset: p }, { a: link, preset: p });
  }
  // beyond the paper: its claims put to the test by noise ensembles
  const claims = document.createElement('ul');
  claims.className = 'claims';
  const heading = document.createElement('h3');
  heading.textContent = "Beyond the figures: the paper's claims under noise";
  for (const c of CLAIMS) {
    const link = item(claims, c.title, ` ${c.caption}`);
    link.dataset.claim = c.id;
    links.push({ a: link, preset: c });
  }
  gallery.append(heading, claims);
  // two parameter sets side by side
  const pairs = document.createElement('ul');
  pairs.className = 'comparisons';
  const pairsHeading = document.createElement('h3');
  pairsHeading.textContent = 'Side by side';
  for (const c of COMPARISONS) {
    const link = item(pairs, c.title, ` ${c.caption}`);
    link.dataset.comparison = c.id;
    links.push({ a: link, preset: c });
  }
  gallery.append(pairsHeading, pairs);
  const display = keysOf('display');
  const update = () => {
    const s = store.get();
    for (const { a, preset } of links) a.href = presetHref(preset, s);
  };
  update();
  store.subscribe((_s, changed) => {
    if ([...changed].some((k) => display.has(k))) update();
  });
}
