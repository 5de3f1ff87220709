// A short notice at the foot of the screen that answers a key at once ("Presentation mode on"),
// painted before the page's larger change that the key starts; it fades after a moment. A live
// region, so a screen reader hears it too.

const SHOWN_MS = 1600;

export class Toast {
  private readonly root: HTMLElement;
  private timer: ReturnType<typeof setTimeout> | undefined;

  constructor() {
    this.root = document.createElement('div');
    this.root.className = 'toast';
    this.root.setAttribute('role', 'status');
    this.root.setAttribute('aria-live', 'polite');
    this.root.hidden = true;
    document.body.appendChild(this.root);
  }

  show(text: string): void {
    this.root.textContent = text;
    this.root.hidden = false;
    clearTimeout(this.timer);
    this.timer = setTimeout(() => {
      this.root.hidden = true;
    }, SHOWN_MS);
  }
}
