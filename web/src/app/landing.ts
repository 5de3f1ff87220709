// A link that names a view (`#view-stability`, `#phase` …) lands on it: the view's top is placed
// near the top of the screen once the page has laid out, and again whenever the layout above it
// moves (plots growing to their size, tiles arriving, fonts loading), until the person scrolls.

import { startAllDeferred } from './deferral';

/** Where the view's top goes, in px from the top of the screen. */
const OFFSET = 8;
/** Keys that scroll the page: pressing one means the person has taken over. */
const SCROLL_KEYS = new Set(['PageDown', 'PageUp', 'ArrowDown', 'ArrowUp', 'Home', 'End', ' ']);

export function landOnView(id: string): void {
  const target = document.getElementById(id);
  if (!target) return;
  // the sections above the view move it as they fill in: start them all now, not as they pass
  startAllDeferred();
  let done = false;
  const place = () => {
    if (done) return;
    // below the phone's sticky strip, when there is one
    const offset = OFFSET + (parseFloat(getComputedStyle(document.documentElement).getPropertyValue('--strip')) || 0);
    const top = target.getBoundingClientRect().top;
    if (Math.abs(top - offset) > 1) window.scrollTo({ top: window.scrollY + top - offset, behavior: 'instant' });
  };
  const layout = new ResizeObserver(place);
  layout.observe(document.body);
  layout.observe(target);
  // and when everything shown is complete (the last tiles, the last plot)
  const state = new MutationObserver(() => {
    if (document.documentElement.dataset.state === 'idle') place();
  });
  state.observe(document.documentElement, { attributes: true, attributeFilter: ['data-state'] });
  const stop = () => {
    done = true;
    layout.disconnect();
    state.disconnect();
    for (const [type, f] of listeners) removeEventListener(type, f);
  };
  const listeners: [string, (e: Event) => void][] = [
    ['wheel', stop],
    ['touchmove', stop],
    ['keydown', (e) => SCROLL_KEYS.has((e as KeyboardEvent).key) && stop()],
    // a drag of the scroll bar, or a click that moves the focus elsewhere
    ['pointerdown', stop],
  ];
  for (const [type, f] of listeners) addEventListener(type, f, { passive: true });
  place();
}
