// <html data-state="busy|idle">: busy while any visible view is still computing; an ARIA live
// region says the same in words ("phase diagram 12 of 80 tiles").

export class Status {
  private busy = new Set<string>();
  private live: HTMLElement;
  private timer: ReturnType<typeof setTimeout> | undefined;
  private lastSaid = '';
  /** words for the views still computing (e.g. a tile count); set by the page */
  describe: (view: string) => string = (view) => view;
  /** the page turned busy or idle (the main thread's pulse follows it) */
  onChange: (busy: boolean) => void = () => {};

  constructor() {
    this.live = document.createElement('div');
    this.live.id = 'status-live';
    this.live.className = 'visually-hidden';
    this.live.setAttribute('role', 'status');
    this.live.setAttribute('aria-live', 'polite');
    document.body.appendChild(this.live);
  }

  set(view: string, busy: boolean): void {
    const was = this.busy.size > 0;
    if (busy) this.busy.add(view);
    else this.busy.delete(view);
    document.documentElement.dataset.state = this.busy.size > 0 ? 'busy' : 'idle';
    if (was !== this.busy.size > 0) this.onChange(!was);
    document.documentElement.dataset.busy = [...this.busy].join(' ');
    // announce at most every 1.5 s, and the end at once
    if (this.busy.size === 0) this.say();
    else this.timer ??= setTimeout(() => this.say(), 1500);
  }

  private say(): void {
    clearTimeout(this.timer);
    this.timer = undefined;
    const views = [...this.busy].filter((v) => v !== 'url');
    const text = views.length === 0 ? 'all views complete' : `computing: ${views.map((v) => this.describe(v)).join('; ')}`;
    if (text !== this.lastSaid) {
      this.live.textContent = text;
      this.lastSaid = text;
    }
    if (views.length > 0) this.timer = setTimeout(() => this.say(), 1500);
  }
}
