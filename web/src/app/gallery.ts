// The paper's figures as links: in the header (short) and in the gallery (with captions).

import { PRESETS, presetLink } from '../state/presets';

export function buildGallery(header: HTMLElement, gallery: HTMLElement): void {
  const list = gallery.querySelector('ul');
  for (const p of PRESETS) {
    const a = document.createElement('a');
    a.href = presetLink(p);
    a.textContent = `Fig. ${p.figure}${p.id.endsWith('left') ? ' L' : p.id.endsWith('right') ? ' R' : ''}`;
    a.title = `${p.title}: ${p.caption} (key ${p.hotkey})`;
    a.dataset.preset = p.id;
    header.appendChild(a);
    const item = document.createElement('li');
    const link = document.createElement('a');
    link.href = presetLink(p);
    link.textContent = p.title;
    link.dataset.preset = p.id;
    const cap = document.createElement('span');
    cap.className = 'caption';
    cap.textContent = ` ${p.caption} Tests ${p.equation}. (key ${p.hotkey})`;
    item.append(link, cap);
    list?.appendChild(item);
  }
}
