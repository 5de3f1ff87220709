// The lecture sequence on the page: the scene card (title, sentences, equation, "try this" with
// its "Do it" button, previous / next), the views each scene shows, the numbers of its text
// filled from the core, and the editor that builds a lecturer's own sequence (`seq=`).
// PageDown / PageUp (what clickers send) and `s` come through app/lecture.ts.

import { startAllDeferred } from './deferral';
import { Signal } from './signal';
import type { EngineClient } from '../engine/client';
import { pageAddress } from './links';
import type { AnalysisResult, Transition } from '../shared/protocol';
import { DEFAULT_SCENE_SERIES, SCENE_BLOCKS, type Scene, type SceneBlock } from '../state/scenes';
import { affects, DEFAULTS, FIELDS, keysOf, type State } from '../state/schema';
import { decodeSequence, encodeSequence } from '../state/sequence';
import type { Store } from '../state/store';
import { decodeUrl, encodeUrl, formatNumber, sceneBase } from '../state/url';
import { button } from '../views/button';
import type { Status } from './status';

/** The masses searched for m* (the Fig. 6 range and beyond). */
const M_RANGE = [0.005, 2] as const;

/** The numbers a scene's text may name, from the core: `{R*}` … */
interface CoreNumbers {
  'R*': number | null;
  kappa0: number | null;
  b: number | null;
  'm*': number | null;
  'm*hi': number | null;
}

const CORE_TOKENS = new Set(['R*', 'kappa0', 'b', 'm*', 'm*hi']);
const TOKEN = /\{([^{}]+)\}/g;

/** The tokens a text names. */
function tokensOf(text: string): string[] {
  return [...text.matchAll(TOKEN)].map((m) => m[1]);
}

function show(v: number | null | undefined): string {
  if (v === null || v === undefined || !Number.isFinite(v)) return '—';
  return String(Number(v.toPrecision(4)));
}

/** The element(s) of each block a scene may show or hide. */
const BLOCK_ELEMENTS: Readonly<Record<SceneBlock, string>> = { frames: '#frames', series: '#series', theory: '#theory' };

export class SequenceSection {
  readonly root: HTMLElement;
  private scenes: Scene[] = [];
  private numbers: Partial<CoreNumbers> = {};
  /** a circle is stable at the analysed parameters (null: not analysed yet) */
  private locked: boolean | null = null;
  private pendingTransitions = false;
  private editor: HTMLDialogElement | null = null;
  /** the views moved (shown or hidden): the plots refit */
  readonly layoutChanged = new Signal<[]>();
  /** a scene was opened: its state (a scene that plays on load plays) */
  readonly sceneOpened = new Signal<[scene: State]>();

  constructor(
    private readonly store: Store,
    private readonly engine: EngineClient,
    private readonly status: Status,
  ) {
    this.root = document.getElementById('scene') as HTMLElement;
    this.read(store.get().seq);
    store.subscribe((s, changed) => {
      if (changed.has('seq')) this.read(s.seq);
      if (changed.has('scene') || changed.has('seq')) this.render();
      else if (s.scene > 0) this.fill();
      if (s.scene > 0 && (changed.has('scene') || changed.has('seq') || affects('theory', changed))) this.requestTransitions();
    });
    document.getElementById('lecture-button')?.addEventListener('click', () => this.go(1));
    this.render();
    if (store.get().scene > 0) this.requestTransitions();
  }

  get active(): boolean {
    return this.store.get().scene > 0;
  }

  get length(): number {
    return this.scenes.length;
  }

  private read(seq: string): void {
    const d = decodeSequence(seq);
    // a bad sequence never reaches the state: the link and the store refuse it
    this.scenes = d.ok ? d.scenes : (decodeSequence('') as { ok: true; scenes: Scene[] }).scenes;
  }

  /** Open scene n (from 1): its physics and views, the display fields kept. */
  go(n: number): void {
    const s = this.store.get();
    const target = Math.min(Math.max(1, n), this.scenes.length);
    const base = sceneBase(s.seq, target);
    const patch: Partial<Record<keyof State, unknown>> = { scene: target };
    for (const f of FIELDS) if (f.category === 'physics' || f.category === 'view') patch[f.key] = base[f.key];
    this.store.set(patch as Partial<State>);
    window.scrollTo({ top: 0, behavior: 'instant' });
    // a scene shows what it shows at once, whatever was below the screen before
    startAllDeferred();
    // a scene plays as its link does, however it was reached (from scene 1 or a link to scene 6)
    this.sceneOpened.emit(base);
  }

  /** The scenes of the sequence on screen. */
  get count(): number {
    return this.scenes.length;
  }

  next(): void {
    const n = this.store.get().scene;
    if (n < this.scenes.length) this.go(n + 1);
  }

  previous(): void {
    const n = this.store.get().scene;
    if (n > 1) this.go(n - 1);
  }

  /** Leave the sequence: the state stays as it is, the views all come back. */
  leave(): void {
    this.store.set({ scene: 0 });
  }

  /** The theory panel's numbers, from the engine (the trajectory section asks for them). */
  setAnalysis(r: AnalysisResult): void {
    const stable = r.circles.find((c) => c.stable === true) ?? r.circles.find((c) => c.branch === 'B+') ?? null;
    this.numbers = { ...this.numbers, 'R*': r.overdamped.r_star, kappa0: r.overdamped.kappa0, b: stable?.b ?? null };
    this.locked = r.circles.some((c) => c.stable === true);
    if (this.active) this.fill();
  }

  private scene(): Scene | null {
    const n = this.store.get().scene;
    return n > 0 ? (this.scenes[n - 1] ?? null) : null;
  }

  private needsTransitions(scene: Scene | null): boolean {
    return scene !== null && [scene.text, scene.equation, scene.tryThis].some((t) => tokensOf(t).some((k) => k.startsWith('m*')));
  }

  private requestTransitions(): void {
    const scene = this.scene();
    if (!this.needsTransitions(scene) || this.store.get().model !== 'inertial') {
      this.pendingTransitions = false;
      this.status.set('scene', false);
      return;
    }
    this.pendingTransitions = true;
    this.status.set('scene', true);
    const done = (ts: Transition[]) => {
      const plus = ts.filter((t) => t.branch === 'B+');
      this.numbers = {
        ...this.numbers,
        'm*': plus.find((t) => t.direction === 'stabilizes')?.m ?? null,
        'm*hi': plus.find((t) => t.direction === 'destabilizes')?.m ?? null,
      };
      this.pendingTransitions = false;
      this.fill();
      this.status.set('scene', false);
    };
    this.engine.transitions(this.store.get(), M_RANGE[0], M_RANGE[1], done, () => done([]));
  }

  /** A text with its numbers: core numbers ("…" until they arrive), state values by key. */
  private filled(text: string): string {
    const s = this.store.get();
    return text.replace(TOKEN, (whole, key: string) => {
      if (CORE_TOKENS.has(key)) {
        const v = this.numbers[key as keyof CoreNumbers];
        return v === undefined || (key.startsWith('m*') && this.pendingTransitions) ? '…' : show(v);
      }
      // {try:m}: the value the scene's "Do it" sets; {m}: the current one
      const [from, name] = key.startsWith('try:') ? [this.tryState(), key.slice(4)] : [s, key];
      const f = FIELDS.find((x) => x.key === name);
      if (f?.kind === 'number') return formatNumber(from[f.key], f.angle).replace('pi', 'π');
      return whole;
    });
  }

  /** The card and the views of the current scene (or none: every view back). */
  private render(): void {
    const scene = this.scene();
    const html = document.documentElement;
    html.dataset.scene = scene ? '1' : '0';
    this.root.hidden = !scene;
    for (const block of SCENE_BLOCKS) {
      for (const el of document.querySelectorAll<HTMLElement>(BLOCK_ELEMENTS[block])) el.hidden = scene !== null && !scene.show.includes(block);
    }
    // a scene shows its time-series panels only (two side by side fill a slide's lower part)
    const panels: readonly string[] = scene?.series ?? DEFAULT_SCENE_SERIES;
    for (const fig of document.querySelectorAll<HTMLElement>('#series > .series')) {
      fig.hidden = scene !== null && !panels.includes(fig.querySelector<HTMLElement>('.series-plot')?.dataset.panel ?? '');
    }
    const playbar = document.querySelector<HTMLElement>('.playbar');
    if (playbar) playbar.dataset.frames = scene === null || scene.show.includes('frames') ? '1' : '0';
    this.root.replaceChildren();
    if (scene) this.build(scene);
    this.layoutChanged.emit();
  }

  private build(scene: Scene): void {
    const n = this.store.get().scene;
    const el = (tag: string, className: string, text = '') => {
      const e = document.createElement(tag);
      e.className = className;
      e.textContent = text;
      return e;
    };
    const count = el('p', 'scene-count', `Scene ${n} of ${this.scenes.length}`);
    const title = el('h2', 'scene-title');
    title.id = 'scene-title';
    const text = el('p', 'scene-text');
    const equation = el('p', 'scene-equation');
    const tryThis = el('p', 'scene-try');
    const tryLabel = el('b', '', 'Try this: ');
    const tryText = el('span', 'scene-try-text');
    tryThis.append(tryLabel, tryText);
    if (scene.tryQuery)
      tryThis.append(
        ' ',
        button('Do it', () => this.tryIt(scene), { className: 'scene-do' }),
      );
    const nav = el('nav', 'scene-nav');
    nav.setAttribute('aria-label', 'Lecture sequence');
    const prev = button('◀ Previous', () => this.previous(), { className: 'scene-prev', aria: 'previous scene (PageUp)' });
    const next = button('Next ▶', () => this.next(), { className: 'scene-next', aria: 'next scene (PageDown)' });
    prev.disabled = n <= 1;
    next.disabled = n >= this.scenes.length;
    nav.append(
      prev,
      next,
      button('Edit…', () => this.openEditor(), { className: 'scene-edit' }),
      button('Leave', () => this.leave(), { className: 'scene-leave', aria: 'leave the sequence (s)' }),
    );
    this.root.setAttribute('aria-labelledby', 'scene-title');
    this.root.append(count, title, text, equation, tryThis, nav);
    this.fill();
  }

  /** Write the card's texts with the current numbers. */
  private fill(): void {
    const scene = this.scene();
    if (!scene) return;
    const set = (sel: string, text: string) => {
      const e = this.root.querySelector(sel);
      if (e) e.textContent = this.filled(text);
    };
    set('.scene-title', scene.title);
    // a card that names the circle says so only while one is stable
    set('.scene-text', scene.unlocked && this.locked === false ? scene.unlocked : scene.text);
    set('.scene-equation', scene.equation);
    set('.scene-try-text', scene.tryThis);
    this.root.querySelector('.scene-equation')?.toggleAttribute('hidden', scene.equation === '');
    this.root.querySelector('.scene-try')?.toggleAttribute('hidden', scene.tryThis === '');
  }

  /** The current state with the scene's try-this applied (what "Do it" would make it). */
  private tryState(): State {
    const scene = this.scene();
    return { ...this.store.get(), ...(scene ? this.tryPatch(scene) : {}) } as State;
  }

  /** The fields of a scene's try-this, read as a link's would be. */
  private tryPatch(scene: Scene): Partial<State> {
    const given = new Set(new URLSearchParams(scene.tryQuery).keys());
    const decoded = decodeUrl(`?${scene.tryQuery}`).state;
    const patch: Partial<Record<keyof State, unknown>> = {};
    for (const k of given) if (k in decoded) patch[k as keyof State] = decoded[k as keyof State];
    return patch as Partial<State>;
  }

  /** The "Do it" of a scene: its try-this, admitted as a link's would be. */
  private tryIt(scene: Scene): void {
    this.store.set(this.tryPatch(scene));
  }

  // ---- the editor: add this view as a scene, reorder, share ----

  /** The current view as a scene: its physics and view fields, the blocks now shown. */
  sceneOfView(): Scene {
    const s = this.store.get();
    const plain: Record<string, unknown> = { ...s };
    for (const k of [...keysOf('display'), ...keysOf('lecture')]) plain[k] = DEFAULTS[k];
    const current = this.scene();
    return {
      title: `Scene ${this.scenes.length + 1}`,
      text: '',
      equation: '',
      tryThis: '',
      tryQuery: '',
      query: encodeUrl(plain as unknown as State).replace(/^\?v=1&?/, ''),
      show: current ? [...current.show] : [...SCENE_BLOCKS],
    };
  }

  private write(scenes: Scene[]): void {
    this.store.set({ seq: encodeSequence(scenes) });
  }

  openEditor(): void {
    this.editor ??= this.buildEditor();
    this.renderEditor();
    this.editor.showModal();
  }

  private buildEditor(): HTMLDialogElement {
    const root = document.createElement('dialog');
    root.id = 'sequence-editor';
    root.setAttribute('aria-labelledby', 'sequence-editor-title');
    const h = document.createElement('h2');
    h.id = 'sequence-editor-title';
    h.textContent = 'Lecture sequence';
    const help = document.createElement('p');
    help.className = 'editor-help';
    help.textContent =
      'Each scene is a view of the page with its card. In the texts, {R*}, {kappa0}, {b}, {m*} and {m*hi} are numbers from the core, {m}, {gr}, … the current value of that field, and {try:m} … the value its "Do it" sets.';
    const list = document.createElement('ol');
    list.className = 'scene-list';
    const row = document.createElement('div');
    row.className = 'editor-buttons';
    row.append(
      button('Add this view as a scene', () => this.write([...this.scenes, this.sceneOfView()]), { className: 'scene-add' }),
      button('Built-in sequence', () => this.store.set({ seq: '' }), { className: 'scene-builtin' }),
    );
    const link = document.createElement('input');
    link.readOnly = true;
    link.id = 'sequence-link';
    link.setAttribute('aria-label', 'link to this sequence');
    const copy = button('Copy link', (b) => {
      void navigator.clipboard?.writeText(link.value).then(
        () => (b.textContent = 'Copied'),
        () => (b.textContent = 'Select and copy by hand'),
      );
    });
    const close = button('Close', () => root.close(), { className: 'dialog-close' });
    // the actions first: a long list scrolls below them
    root.append(h, help, row, link, copy, list, close);
    root.addEventListener('close', () => {
      if (root.contains(document.activeElement)) (document.activeElement as HTMLElement).blur();
    });
    document.body.appendChild(root);
    this.store.subscribe((_s, changed) => {
      if (root.open && changed.has('seq')) this.renderEditor();
    });
    return root;
  }

  private renderEditor(): void {
    const root = this.editor;
    if (!root) return;
    const list = root.querySelector('.scene-list') as HTMLOListElement;
    const focused = document.activeElement instanceof HTMLElement ? document.activeElement.dataset.field : undefined;
    list.replaceChildren(
      ...this.scenes.map((scene, i) => {
        const li = document.createElement('li');
        const title = document.createElement('input');
        title.value = scene.title;
        title.dataset.field = `title-${i}`;
        title.setAttribute('aria-label', `title of scene ${i + 1}`);
        title.addEventListener('change', () => this.edit(i, { title: title.value.trim() || `Scene ${i + 1}` }));
        const field = (key: 'text' | 'equation' | 'tryThis', label: string, multiline: boolean) => {
          const e = document.createElement(multiline ? 'textarea' : 'input');
          e.value = scene[key];
          if (e instanceof HTMLTextAreaElement) e.rows = 2;
          e.placeholder = label;
          e.dataset.field = `${key}-${i}`;
          e.className = `scene-field-${key}`;
          e.setAttribute('aria-label', `${label} of scene ${i + 1}`);
          e.addEventListener('change', () => this.edit(i, { [key]: e.value }));
          return e;
        };
        const text = field('text', 'text', true);
        const equation = field('equation', 'equation, cited by its number', false);
        const tryThis = field('tryThis', 'try this', false);
        const move = (d: number) => () => {
          const scenes = [...this.scenes];
          const [s] = scenes.splice(i, 1);
          scenes.splice(i + d, 0, s);
          this.write(scenes);
        };
        const up = button('↑', move(-1), { aria: `move scene ${i + 1} up`, className: 'scene-up' });
        const down = button('↓', move(1), { aria: `move scene ${i + 1} down`, className: 'scene-down' });
        up.disabled = i === 0;
        down.disabled = i === this.scenes.length - 1;
        const remove = button('✕', () => this.write(this.scenes.filter((_, k) => k !== i)), { aria: `remove scene ${i + 1}`, className: 'scene-remove' });
        remove.disabled = this.scenes.length === 1;
        const open = button('Open', () => this.go(i + 1), { aria: `open scene ${i + 1}`, className: 'scene-open' });
        li.append(title, up, down, remove, open, text, equation, tryThis);
        return li;
      }),
    );
    if (focused) list.querySelector<HTMLElement>(`[data-field="${focused}"]`)?.focus();
    this.store.flushUrl();
    // the sequence from its first scene, in the current display (presentation mode, theme)
    const s = this.store.get();
    const first: Record<string, unknown> = { ...sceneBase(s.seq, 1), scene: 1, seq: s.seq };
    for (const k of keysOf('display')) first[k] = s[k];
    const page = pageAddress();
    (root.querySelector('#sequence-link') as HTMLInputElement).value = `${page}${encodeUrl(first as unknown as State)}`;
  }

  private edit(i: number, patch: Partial<Scene>): void {
    this.write(this.scenes.map((s, k) => (k === i ? { ...s, ...patch } : s)));
  }
}
