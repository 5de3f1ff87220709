// The controls, built from the schema: a slider and a numeric input for every number (the input
// accepts the whole allowed range and "pi/4"), a select for every choice, a checkbox per switch.

import { BASIC_KEYS, DEFAULTS, FIELDS, SECTIONS, describeRange, inRange, type Field, type NumberField, type State } from '../state/schema';
import type { Store } from '../state/store';
import { formatNumber, linkPrecision, parseNumber, sameValue } from '../state/url';

export interface Group {
  title: string;
  keys: (keyof State)[];
  /** open on a first visit: the paper's parameters and the most used controls */
  open?: boolean;
}

/** The control panel, in the schema's sections (state/schema.ts): what the paper varies first
 *  and open, the rest in collapsed groups; a section set elsewhere on the page has none. */
export const GROUPS: readonly Group[] = SECTIONS.filter((s) => !('controls' in s)).map((s) => ({
  title: s.title,
  keys: s.fields.map((f) => f.key),
  ...('open' in s ? { open: s.open } : {}),
}));

/** The phone's sticky strip: the three the paper varies, beside the views. */
export const QUICK: readonly Group[] = [{ title: 'Quick', keys: ['m', 'g', 'gr'], open: true }];

/** The controls `ui=basic` keeps: the three the paper varies and the initial condition. */

const SLIDER_STEPS = 1000;

function toSlider(f: NumberField, v: number): number {
  const { min, max, log } = f.slider;
  const c = Math.min(max, Math.max(min, v));
  const u = log ? Math.log(c / min) / Math.log(max / min) : (c - min) / (max - min);
  return Math.round(u * SLIDER_STEPS);
}

function fromSlider(f: NumberField, s: number): number {
  const { min, max, log } = f.slider;
  const u = s / SLIDER_STEPS;
  const v = log ? min * (max / min) ** u : min + u * (max - min);
  if (f.integer) return Math.round(v);
  // a readable value, as the link writes it
  return linkPrecision(v);
}

/** Fields whose value paper units fix. */
const DERIVED = new Set<keyof State>(['v0', 'l', 'w']);

export class Controls {
  private inputs = new Map<
    keyof State,
    { field: Field; slider?: HTMLInputElement; input: HTMLInputElement | HTMLSelectElement; note: HTMLElement; error: HTMLElement }
  >();

  /** `groups`: which controls, in which groups; `idPrefix` keeps ids unique when a second set
   *  (the phone's strip) shows some of them again. */
  constructor(
    container: HTMLElement,
    private readonly store: Store,
    groups: readonly Group[] = GROUPS,
    private readonly idPrefix = 'ctl-',
  ) {
    for (const g of groups) {
      // a group is a <details>: the summary opens and closes it, with the keyboard too
      const group = document.createElement('details');
      group.className = 'group';
      // open on a first visit, or when the link sets one of its values
      const s = store.get();
      group.open = g.open === true || g.keys.some((k) => !sameValue(s[k], DEFAULTS[k]));
      group.dataset.group = g.title;
      const summary = document.createElement('summary');
      summary.textContent = g.title;
      group.appendChild(summary);
      for (const key of g.keys) {
        const f = FIELDS.find((x) => x.key === key);
        if (f) group.appendChild(this.build(f));
      }
      container.appendChild(group);
      // the basic interface hides a group of advanced controls only (a class, not a :has() the
      // style sheet would evaluate again on every change inside the controls)
      group.classList.toggle('all-advanced', ![...group.querySelectorAll<HTMLElement>('.control')].some((c) => BASIC_KEYS.has(c.dataset.key as keyof State)));
    }
    store.subscribe((s) => this.render(s));
    this.render(store.get());
  }

  /** One control row for a field. long: one branch per field kind (number, enum,
   *  bool, list), so that a new kind of field is added in this one place. */
  private build(f: Field): HTMLElement {
    const row = document.createElement('div');
    row.className = `control control-${f.kind}`;
    row.dataset.key = f.key;
    const id = `${this.idPrefix}${f.key}`;
    const label = document.createElement('label');
    label.htmlFor = id;
    label.title = f.help;
    const note = document.createElement('span');
    note.className = 'control-note';
    const error = document.createElement('span');
    error.className = 'control-error';
    error.setAttribute('role', 'alert');
    if (f.kind === 'number') {
      const sym = document.createElement('span');
      sym.className = 'symbol';
      sym.textContent = f.symbol;
      label.append(sym, ` ${f.label}`);
      const slider = document.createElement('input');
      slider.type = 'range';
      slider.min = '0';
      slider.max = String(SLIDER_STEPS);
      slider.step = '1';
      slider.setAttribute('aria-label', `${f.label} (${f.symbol}) slider`);
      slider.addEventListener('input', () => {
        error.textContent = '';
        this.store.set({ [f.key]: fromSlider(f, Number(slider.value)) } as Partial<State>);
      });
      const input = document.createElement('input');
      input.type = 'text';
      input.inputMode = 'decimal';
      input.id = id;
      input.className = 'number';
      input.autocomplete = 'off';
      input.spellcheck = false;
      input.addEventListener('change', () => {
        const v = parseNumber(input.value);
        if (!inRange(f, v)) {
          error.textContent = `${f.symbol} = ${input.value.slice(0, 40)} is not allowed: ${describeRange(f)}`;
          input.setAttribute('aria-invalid', 'true');
          return;
        }
        error.textContent = '';
        input.removeAttribute('aria-invalid');
        this.store.set({ [f.key]: v } as Partial<State>);
      });
      row.append(label, slider, input, note, error);
      this.inputs.set(f.key, { field: f, slider, input, note, error });
    } else if (f.kind === 'enum') {
      label.textContent = f.label;
      const select = document.createElement('select');
      select.id = id;
      for (const o of f.options) {
        const opt = document.createElement('option');
        opt.value = o;
        opt.textContent = f.optionLabels?.[o] ?? o;
        select.appendChild(opt);
      }
      select.addEventListener('change', () => this.store.set({ [f.key]: select.value } as Partial<State>));
      row.append(label, select, note, error);
      this.inputs.set(f.key, { field: f, input: select, note, error });
    } else if (f.kind === 'list') {
      label.textContent = f.label;
      const input = document.createElement('input');
      input.type = 'text';
      input.id = id;
      input.className = 'list';
      input.placeholder = '0.08,0.1,0.15,0.2,0.25,0.4';
      input.addEventListener('change', () => {
        const text = input.value.trim();
        const items = text === '' ? [] : text.split(',').map(parseNumber);
        if (items.length > f.maxItems || !items.every((v) => inRange(f, v))) {
          error.textContent = `${f.label}: "${text.slice(0, 40)}" is not allowed: up to ${f.maxItems} numbers, each ${describeRange(f)}`;
          return;
        }
        error.textContent = '';
        this.store.set({ [f.key]: items } as Partial<State>);
      });
      row.append(label, input, note, error);
      this.inputs.set(f.key, { field: f, input, note, error });
    } else {
      const box = document.createElement('input');
      box.type = 'checkbox';
      box.id = id;
      box.addEventListener('change', () => this.store.set({ [f.key]: box.checked } as Partial<State>));
      label.append(box, ` ${f.label}`);
      row.append(label, note, error);
      this.inputs.set(f.key, { field: f, input: box, note, error });
    }
    return row;
  }

  private render(s: State): void {
    for (const [key, c] of this.inputs) {
      const f = c.field;
      const derived = s.pu && DERIVED.has(key);
      if (f.kind === 'number') {
        const value = derived ? (key === 'v0' ? 1 / s.g : 1) : (s[key] as number);
        const text = formatNumber(value, f.angle);
        if (document.activeElement !== c.input && c.input.value !== text) c.input.value = derived && key === 'v0' ? value.toPrecision(4) : text;
        const sv = String(toSlider(f, value));
        if (c.slider && c.slider.value !== sv) c.slider.value = sv;
        c.input.disabled = derived;
        if (c.slider) c.slider.disabled = derived;
        const note = derived ? (key === 'v0' ? 'paper units: v0 = 1/γ' : 'paper units: 1') : '';
        if (c.note.textContent !== note) c.note.textContent = note;
      } else if (f.kind === 'enum') {
        (c.input as HTMLSelectElement).value = s[key] as string;
      } else if (f.kind === 'list') {
        const text = (s[key] as number[]).join(',');
        if (document.activeElement !== c.input && c.input.value !== text) c.input.value = text;
      } else {
        (c.input as HTMLInputElement).checked = Boolean(s[key]);
      }
      c.input.closest('.control')?.classList.toggle('derived', derived);
      c.input.closest('.control')?.classList.toggle('advanced', !BASIC_KEYS.has(key));
      const irrelevant = s.model === 'overdamped' && (key === 'iv' || key === 'g');
      c.input.closest('.control')?.classList.toggle('irrelevant', irrelevant && !(key === 'g' && s.pu));
    }
  }
}
