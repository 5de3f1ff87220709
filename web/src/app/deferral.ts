// A section below the screen starts its work when it first comes near it (within a quarter of the
// screen's height): a phone's load then computes and paints only what its first screen shows, and the
// tile workers, the engine worker and the main thread are not shared with maps nobody sees yet
// (docs/performance.md).
//
// Until then the section carries `data-deferred`, its work waits (the newest request under each
// key) and none of its views counts as busy: `<html data-state>` says what is shown. Its boxes are
// built at their final size, so nothing moves when it starts. Once started it stays started. A
// lecture scene, a figure bundle and a link to a view start every section at once
// (`startAllDeferred`).

const waiting = new Set<Deferral>();
/** How near the screen a section starts: a quarter of the screen's height below (or above) it. */
const NEAR = '25% 0px';

export class Deferral {
  private started = false;
  private queued = new Map<string, () => void>();
  private busyViews = new Map<string, boolean>();
  private observer: IntersectionObserver | null = null;

  /**
   * `report` is the page's busy state (Status.set). Until the observer's first answer the page
   * counts as busy under `near-<name>`: the section may be on the screen.
   */
  constructor(
    readonly root: HTMLElement,
    private readonly name: string,
    private readonly report: (view: string, busy: boolean) => void,
  ) {
    if (typeof IntersectionObserver === 'undefined') {
      this.started = true;
      return;
    }
    root.dataset.deferred = 'true';
    waiting.add(this);
    report(`near-${name}`, true);
    this.observer = new IntersectionObserver((entries) => (entries.some((e) => e.isIntersecting) ? this.start() : report(`near-${name}`, false)), {
      rootMargin: NEAR,
    });
    this.observer.observe(root);
  }

  /** Run `f` now if the section has started, else when it starts (only the newest `f` per key). */
  run(key: string, f: () => void): void {
    if (this.started) f();
    else this.queued.set(key, f);
  }

  get waiting(): boolean {
    return !this.started;
  }

  /** A view's busy state: told to the page now, or when the section starts. */
  busy = (view: string, busy: boolean): void => {
    if (this.started) this.report(view, busy);
    else this.busyViews.set(view, busy);
  };

  /** Start the section's work now (it came near the screen, or something needs it complete). */
  start(): void {
    if (this.started) return;
    this.started = true;
    waiting.delete(this);
    this.observer?.disconnect();
    delete this.root.dataset.deferred;
    for (const [view, busy] of this.busyViews) this.report(view, busy);
    this.busyViews.clear();
    const queued = [...this.queued.values()];
    this.queued.clear();
    for (const f of queued) f();
    this.report(`near-${this.name}`, false);
  }
}

/** Start every section still waiting: a scene, a figure bundle or a link needs them all. */
export function startAllDeferred(): void {
  for (const d of [...waiting]) d.start();
}
