// The control panel as a drawer on a narrow screen: a button in the sticky strip opens it over
// the bottom of the page, Close or Esc shuts it, and while shut it is out of the tab order. On a
// wide screen it is the panel beside the views, and the button is hidden.

import { button } from './button';

/** Narrower than this, the panel is a drawer (the layout's one-column breakpoint). */
export const DRAWER_BELOW = '(max-width: 900px)';

export class Drawer {
  private readonly narrow = matchMedia(DRAWER_BELOW);

  constructor(
    private readonly panel: HTMLElement,
    private readonly toggle: HTMLElement,
  ) {
    const close = button('Close', () => this.set(false), { className: 'drawer-close', aria: 'close the controls' });
    panel.prepend(close);
    toggle.addEventListener('click', () => this.set(!this.isOpen));
    panel.addEventListener('keydown', (e) => {
      if (e.key === 'Escape' && this.isOpen) {
        this.set(false);
        toggle.focus();
      }
    });
    this.narrow.addEventListener('change', () => this.set(false));
    this.set(false);
  }

  get isOpen(): boolean {
    return document.documentElement.dataset.drawer === 'open';
  }

  set(open: boolean): void {
    document.documentElement.dataset.drawer = open ? 'open' : 'closed';
    this.toggle.setAttribute('aria-expanded', String(open));
    // shut on a phone: not reachable with Tab or a screen reader; on a wide screen always there
    this.panel.inert = this.narrow.matches && !open;
    if (open) this.panel.querySelector<HTMLElement>('.drawer-close')?.focus();
  }
}

/** Keep `--strip` at the sticky strip's height, so a view scrolled to the top (a link, a key)
 *  lands below the strip rather than under it. */
export function trackStrip(strip: HTMLElement): void {
  const set = () => {
    const sticky = getComputedStyle(strip).position === 'sticky';
    document.documentElement.style.setProperty('--strip', `${sticky ? strip.getBoundingClientRect().height : 0}px`);
  };
  // the observer's first report comes after the first layout, before the first paint: a measure
  // here would lay out the page while it is still being built (35 ms of a phone's load at 4×)
  new ResizeObserver(set).observe(strip);
}
