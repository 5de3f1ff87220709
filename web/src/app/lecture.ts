// Lecture and sharing: presentation mode (h), themes, fullscreen (f), the keyboard, the help
// overlay (?), `ui=` levels for embeds and the share sheet.

import type { Player } from './player';
import type { SequenceSection } from './sequence';
import { PRESETS, presetHref } from '../state/presets';
import { keyName } from './gallery';
import type { State } from '../state/schema';
import type { Store } from '../state/store';
import { encodeUrl } from '../state/url';
import { button } from '../views/button';
import { Toast } from '../views/toast';
import { afterNextPaint } from '../views/next-task';
import { symbolLegend } from './welcome';
import { LOCAL_NOTE, isLocal, linkFor } from './links';

export const KEYS: readonly [string, string][] = [
  ['space', 'play / pause'],
  ['r', 'reset to t = 0'],
  ['.', 'step'],
  ['← →', 'scrub back / forward'],
  ['h', 'presentation mode: only play/pause, large type'],
  ['t', 'theme: default or projector (light, high contrast)'],
  ['f', 'fullscreen'],
  ['2 – 7', 'open Fig. 2 … Fig. 7 of the paper (5: Fig. 5 right, the limit cycle)'],
  ['l', 'open Fig. 5 left (epicycles)'],
  ['s', 'lecture sequence: start at scene 1, or leave it'],
  ['PageDown PageUp', 'next / previous scene (what a presentation clicker sends)'],
  ['?', 'this help'],
  ['Esc', 'close a dialog'],
];

/** Reflect the display settings on <html> for the style sheet. */
export function applyDisplay(s: State): void {
  const html = document.documentElement;
  html.dataset.pres = s.pres ? '1' : '0';
  html.dataset.theme = s.theme;
  html.dataset.ui = s.pres ? 'none' : s.ui;
  html.dataset.embed = s.embed ? '1' : '0';
}

function dialog(id: string, title: string): { root: HTMLDialogElement; body: HTMLElement } {
  const root = document.createElement('dialog');
  root.id = id;
  root.setAttribute('aria-labelledby', `${id}-title`);
  const h = document.createElement('h2');
  h.id = `${id}-title`;
  h.textContent = title;
  const body = document.createElement('div');
  const close = button('Close', () => root.close(), { className: 'dialog-close' });
  root.append(h, body, close);
  // a closed dialog must not keep the focus: the page's keys would be ignored after it
  root.addEventListener('close', () => {
    if (root.contains(document.activeElement)) (document.activeElement as HTMLElement).blur();
  });
  document.body.appendChild(root);
  return { root, body };
}

export class Lecture {
  private help: HTMLDialogElement;
  private share: HTMLDialogElement;
  private shareLink!: HTMLInputElement;
  private shareLocal!: HTMLElement;
  private shareSnippet!: HTMLTextAreaElement;
  private shareUi!: HTMLSelectElement;

  constructor(
    private readonly store: Store,
    private readonly player: Player,
    private readonly stepSize: () => number,
    private readonly sequence: SequenceSection,
    /** told while a key's change waits for the paint of its notice (the page's busy state) */
    private readonly busy: (busy: boolean) => void = () => {},
  ) {
    this.help = this.buildHelp();
    this.share = this.buildShare();
    applyDisplay(store.get());
    store.subscribe((s, changed) => {
      if (changed.has('pres') || changed.has('theme') || changed.has('ui') || changed.has('embed')) {
        applyDisplay(s);
        // plots read sizes and fonts from the style sheet
        window.dispatchEvent(new Event('resize'));
      }
    });
    document.addEventListener('keydown', (e) => this.key(e));
    document.getElementById('share-button')?.addEventListener('click', () => this.openShare());
    document.getElementById('help-button')?.addEventListener('click', () => this.help.showModal());
  }

  private buildHelp(): HTMLDialogElement {
    const { root, body } = dialog('help', 'Keyboard');
    const dl = document.createElement('dl');
    dl.className = 'keys';
    for (const [k, what] of KEYS) {
      const dt = document.createElement('dt');
      const kbd = document.createElement('kbd');
      kbd.textContent = k;
      dt.appendChild(kbd);
      const dd = document.createElement('dd');
      dd.textContent = what;
      dl.append(dt, dd);
    }
    body.appendChild(dl);
    const legend = document.createElement('h3');
    legend.textContent = 'What the frames show';
    body.append(legend, symbolLegend());
    const p = document.createElement('p');
    p.textContent = `Figures (presentation mode and the theme are kept): ${PRESETS.map((x) => `${keyName(x.hotkey)} ${x.title}`).join(' · ')}`;
    body.appendChild(p);
    return root;
  }

  private buildShare(): HTMLDialogElement {
    const { root, body } = dialog('share', 'Share this view');
    const label = (text: string, el: HTMLElement) => {
      const l = document.createElement('label');
      l.textContent = text;
      l.appendChild(el);
      body.appendChild(l);
    };
    this.shareLink = document.createElement('input');
    this.shareLink.readOnly = true;
    this.shareLink.id = 'share-link';
    label('Link', this.shareLink);
    this.shareLocal = document.createElement('p');
    this.shareLocal.className = 'share-local';
    this.shareLocal.setAttribute('role', 'note');
    this.shareLocal.textContent = LOCAL_NOTE;
    body.appendChild(this.shareLocal);
    this.shareUi = document.createElement('select');
    for (const o of ['basic', 'full', 'none']) {
      const opt = document.createElement('option');
      opt.value = o;
      opt.textContent = `ui=${o}`;
      this.shareUi.appendChild(opt);
    }
    this.shareUi.addEventListener('change', () => this.fillShare());
    label('Embed with', this.shareUi);
    this.shareSnippet = document.createElement('textarea');
    this.shareSnippet.readOnly = true;
    this.shareSnippet.rows = 3;
    this.shareSnippet.id = 'share-snippet';
    label('iframe', this.shareSnippet);
    const row = document.createElement('div');
    row.className = 'share-buttons';
    const copy = (text: string, what: () => string) =>
      row.appendChild(
        button(text, (b) => {
          void navigator.clipboard?.writeText(what()).then(
            () => (b.textContent = 'Copied'),
            () => (b.textContent = 'Select and copy by hand'),
          );
        }),
      );
    copy('Copy link', () => this.shareLink.value);
    copy('Copy iframe', () => this.shareSnippet.value);
    body.appendChild(row);
    return root;
  }

  private fillShare(): void {
    const s = this.store.get();
    // the view in the hash is kept: the link opens where the person is looking
    this.shareLink.value = linkFor(encodeUrl(s));
    const embed = encodeUrl({ ...s, embed: true, ui: this.shareUi.value as State['ui'], pres: false });
    this.shareSnippet.value = `<iframe src="${linkFor(embed)}" width="960" height="720" style="border:0" title="Rototaxis Explorer" loading="lazy"></iframe>`;
    this.shareLocal.hidden = !isLocal();
  }

  openShare(): void {
    this.store.flushUrl();
    this.fillShare();
    this.share.showModal();
  }

  private readonly toast = new Toast();

  /**
   * A key that changes the whole page (presentation mode, the theme, a scene): its notice is
   * painted first, and the change runs in the task after that paint. The page answers the key
   * within a frame (the interaction's latency), however long the new layout then takes; the page
   * is busy until the change has run. The change reads the state when it runs, so two quick
   * presses toggle twice.
   */
  private afterPaint(notice: string, change: () => void): void {
    this.toast.show(notice);
    if (this.pending++ === 0) this.busy(true);
    void afterNextPaint().then(() => {
      try {
        change();
      } finally {
        if (--this.pending === 0) this.busy(false);
      }
    });
  }

  /** key changes waiting for their notice's paint */
  private pending = 0;

  private key(e: KeyboardEvent): void {
    const target = e.target as HTMLElement;
    if (target.closest('input, select, textarea, dialog[open]') || e.ctrlKey || e.metaKey || e.altKey) return;
    const s = this.store.get();
    switch (e.key) {
      case ' ':
        if (target.closest('button, a')) return;
        this.player.toggle();
        e.preventDefault();
        return;
      case 'r':
        this.player.reset();
        return;
      case '.':
        this.player.step(this.stepSize());
        return;
      case 'ArrowRight':
        this.player.seek(this.player.time + this.stepSize() * 4);
        return;
      case 'ArrowLeft':
        this.player.seek(this.player.time - this.stepSize() * 4);
        return;
      case 'h':
        this.afterPaint(s.pres ? 'Presentation mode off' : 'Presentation mode on · h leaves it', () => this.store.set({ pres: !this.store.get().pres }));
        return;
      case 't':
        this.afterPaint(s.theme === 'projector' ? 'Default theme' : 'Projector theme · t goes back', () =>
          this.store.set({ theme: this.store.get().theme === 'projector' ? 'default' : 'projector' }),
        );
        return;
      case 'f':
        if (document.fullscreenElement) void document.exitFullscreen();
        else void document.documentElement.requestFullscreen?.().catch(() => {});
        return;
      case '?':
        this.help.showModal();
        return;
      case 's':
        this.afterPaint(this.sequence.active ? 'Leaving the lecture sequence' : 'Lecture sequence · PageDown: next scene', () => {
          if (this.sequence.active) this.sequence.leave();
          else this.sequence.go(1);
        });
        return;
      case 'PageDown':
      case 'PageUp': {
        // outside a sequence the keys scroll the page, as everywhere
        if (!this.sequence.active) return;
        const next = e.key === 'PageDown';
        // at either end the notice says so, and nothing changes
        const n = this.store.get().scene;
        const notice = next
          ? n >= this.sequence.count
            ? `The last scene (${n} of ${this.sequence.count}) · PageUp goes back`
            : 'Next scene'
          : n <= 1
            ? `The first scene (1 of ${this.sequence.count}) · PageDown goes on`
            : 'Previous scene';
        this.afterPaint(notice, () => {
          if (!this.sequence.active) return;
          if (next) this.sequence.next();
          else this.sequence.previous();
        });
        e.preventDefault();
        return;
      }
    }
    const p = PRESETS.find((x) => x.hotkey === e.key.toLowerCase());
    if (p) {
      this.store.flushUrl();
      location.href = presetHref(p, this.store.get());
    }
  }
}
