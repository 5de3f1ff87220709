// Visible messages: a bad link value, an engine error. Text only, never HTML.

import { button } from './button';

export class Messages {
  private list: HTMLUListElement;
  private sticky = new Map<string, HTMLLIElement>();

  constructor(private readonly root: HTMLElement) {
    root.setAttribute('role', 'status');
    root.setAttribute('aria-live', 'polite');
    this.list = document.createElement('ul');
    root.appendChild(this.list);
    this.sync();
  }

  /** Show (or replace) the message under `id`; an empty text removes it. */
  set(id: string, text: string, kind: 'warning' | 'error' = 'warning'): void {
    let li = this.sticky.get(id);
    if (!text) {
      li?.remove();
      this.sticky.delete(id);
      this.sync();
      return;
    }
    if (!li) {
      li = document.createElement('li');
      li.dataset.id = id;
      const span = document.createElement('span');
      span.className = 'text';
      const close = button('×', () => this.set(id, ''), { aria: 'dismiss message', className: 'dismiss' });
      li.append(span, close);
      this.list.appendChild(li);
      this.sticky.set(id, li);
    }
    li.className = kind;
    li.querySelector('.text')!.textContent = text;
    this.sync();
  }

  ids(): string[] {
    return [...this.sticky.keys()];
  }

  private sync(): void {
    this.root.hidden = this.sticky.size === 0;
  }
}
