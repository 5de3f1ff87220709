// How one section tells others that something happened, without knowing them: each listener
// connects once, and none replaces another (main.ts wires them).

export class Signal<A extends unknown[]> {
  private readonly listeners: ((...args: A) => void)[] = [];

  connect(listener: (...args: A) => void): void {
    this.listeners.push(listener);
  }

  emit(...args: A): void {
    for (const l of this.listeners) l(...args);
  }
}

/** What holds heavy redraws back until the phase diagram's coarse level is drawn (PhaseSection). */
export interface CoarseGate {
  afterCoarse(f: () => void): void;
  /** as afterCoarse, the newest request under a key only */
  afterCoarseLatest(key: string, f: () => void): void;
}

/** No gate: run at once (before the phase diagram exists). */
export const OPEN_GATE: CoarseGate = { afterCoarse: (f) => f(), afterCoarseLatest: (_key, f) => f() };
