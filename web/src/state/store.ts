// One store; views subscribe and render from it. Every change is written to the URL with
// history.replaceState (no history entries), after a short pause so a drag writes it once.

import type { State } from './schema';
import { encodeUrl } from './url';

export type Listener = (state: State, changed: ReadonlySet<keyof State>) => void;

export class Store {
  private state: State;
  private listeners = new Set<Listener>();
  private urlTimer: ReturnType<typeof setTimeout> | undefined;
  /** told when a URL write is pending and when it is done (the page is not idle before) */
  onUrlPending: ((pending: boolean) => void) | null = null;

  constructor(
    initial: State,
    private readonly writeUrl: (query: string) => void = defaultWriteUrl,
  ) {
    this.state = { ...initial };
  }

  get(): Readonly<State> {
    return this.state;
  }

  set(patch: Partial<State>): void {
    const changed = new Set<keyof State>();
    for (const [k, v] of Object.entries(patch) as [keyof State, State[keyof State]][]) {
      if (this.state[k] !== v) changed.add(k);
    }
    if (changed.size === 0) return;
    this.state = { ...this.state, ...patch };
    clearTimeout(this.urlTimer);
    this.onUrlPending?.(true);
    this.urlTimer = setTimeout(() => this.flushUrl(), 120);
    for (const l of this.listeners) l(this.state, changed);
  }

  /** Write the URL now (tests and the share sheet want it at once). */
  flushUrl(): void {
    clearTimeout(this.urlTimer);
    this.writeUrl(encodeUrl(this.state));
    this.onUrlPending?.(false);
  }

  subscribe(l: Listener): () => void {
    this.listeners.add(l);
    return () => this.listeners.delete(l);
  }
}

function defaultWriteUrl(query: string): void {
  if (location.search !== query) history.replaceState(history.state, '', `${location.pathname}${query}${location.hash}`);
}
