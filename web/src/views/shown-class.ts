// A class that says whether some elements are shown, kept in step with their `hidden`
// attributes, for the style sheet to lay the page out by (`.views.shows-phase`, …).
//
// The style sheet could ask with :has(), but a :has() over a large subtree is evaluated again
// on every change inside it: `.views:has(#view-portrait:not([hidden]))` restyled all 880
// elements of the views on each sample of a slider move (25 ms of a 130 ms tick). A class
// changes only when the elements it watches are shown or hidden. index.html starts the views
// with the classes of its first layout (`shows-phase`), so the first paint is already laid out
// as the page will be, with no shift when the script arrives.

/** Keep `className` on `target` while any of `watched` is shown (`when: 'any'`) or while none
 *  is (`when: 'none'`). */
export function reflectShown(target: Element, className: string, watched: readonly HTMLElement[], when: 'any' | 'none' = 'any'): void {
  const update = () => {
    const any = watched.some((el) => !el.hidden);
    target.classList.toggle(className, when === 'any' ? any : !any);
  };
  // the observer's callback runs before the next rendering: no frame shows the old layout
  const observer = new MutationObserver(update);
  for (const el of watched) observer.observe(el, { attributes: true, attributeFilter: ['hidden'] });
  update();
}
