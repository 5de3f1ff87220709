// One store; views subscribe and render from it. Every change is written to the URL with
// history.replaceState (no history entries), after a short pause so a drag writes it once.

import { admit, type State } from './schema';
import { admitLecture } from './sequence';
import { encodeUrl, sameValue } from './url';

export type Listener = (state: State, changed: ReadonlySet<keyof State>) => void;

export class Store {
  private state: State;
  private listeners = new Set<Listener>();
  private urlTimer: ReturnType<typeof setTimeout> | undefined;
  /** told when a URL write is pending and when it is done (the page is not idle before) */
  onUrlPending: ((pending: boolean) => void) | null = null;
  /** told when a written value was clamped or refused: it names the field and the range */
  onAdjusted: ((key: keyof State, message: string) => void) | null = null;

  constructor(
    initial: State,
    private readonly writeUrl: (query: string) => void = defaultWriteUrl,
  ) {
    this.state = { ...initial };
  }

  get(): Readonly<State> {
    return this.state;
  }

  /** Change some fields. Every value is admitted as a link would be (clamped into its range or
   *  refused, with a message), whatever wrote it: so the state is always one a link may hold. */
  set(patch: Partial<State>): void {
    const changed = new Set<keyof State>();
    const next = { ...this.state };
    for (const [k, v] of Object.entries(patch) as [keyof State, State[keyof State]][]) {
      const a = admit(k, v);
      if (a.message) this.onAdjusted?.(k, a.message);
      if (a.value === undefined) continue;
      if (!sameValue(this.state[k], a.value)) {
        changed.add(k);
        (next as Record<keyof State, unknown>)[k] = a.value;
      }
    }
    // the one rule across fields: a scene lies within its sequence (checking it on every write
    // would give the same state: the condition only saves the work)
    // Stryker disable next-line ConditionalExpression: equivalent, see above
    if (changed.has('scene') || changed.has('seq')) {
      const lecture = admitLecture(next, this.state.seq);
      if (lecture.message) this.onAdjusted?.(changed.has('seq') ? 'seq' : 'scene', lecture.message);
      next.scene = lecture.scene;
      next.seq = lecture.seq;
      for (const k of ['scene', 'seq'] as const) if (next[k] === this.state[k]) changed.delete(k);
    }
    if (changed.size === 0) return;
    this.state = next;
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

// Stryker disable all: the browser's history, not reachable from the unit tests; the browser
// tests read every link it writes
function defaultWriteUrl(query: string): void {
  if (location.search !== query) history.replaceState(history.state, '', `${location.pathname}${query}${location.hash}`);
}
// Stryker restore all
