// The page's one way to make a button: type="button", a label, a click handler, an optional
// accessible name and class.

export function button(label: string, onClick: (b: HTMLButtonElement) => void, opts: { aria?: string; className?: string } = {}): HTMLButtonElement {
  const b = document.createElement('button');
  b.type = 'button';
  b.textContent = label;
  if (opts.aria) b.setAttribute('aria-label', opts.aria);
  if (opts.className) b.className = opts.className;
  b.addEventListener('click', () => onClick(b));
  return b;
}
