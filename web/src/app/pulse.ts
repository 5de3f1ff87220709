// The main thread's pulse (the workers' side: worker/pulse.ts): while the page is busy and on
// screen, a beat every PULSE_MS to the tile workers and the engine. A worker that misses beats
// pauses between chunks, so the main thread gets the cores back when it has work (or waits
// for a core). Idle or hidden, the pulse ends and the workers run as fast as they can.

/** The time between two beats. */
export const PULSE_MS = 25;

/** What hears the pulse: the tile scheduler's workers, the engine's. */
export interface PulseTarget {
  pulse(on: boolean): void;
}

export class Pulse {
  private timer: ReturnType<typeof setInterval> | undefined;
  private busy = false;

  constructor(private readonly targets: readonly PulseTarget[]) {
    document.addEventListener('visibilitychange', () => this.update());
  }

  /** The page's state changed (app/status.ts). */
  setBusy(busy: boolean): void {
    this.busy = busy;
    this.update();
  }

  private update(): void {
    const on = this.busy && document.visibilityState === 'visible';
    if (on === (this.timer !== undefined)) return;
    if (on) {
      this.beat(true);
      this.timer = setInterval(() => this.beat(true), PULSE_MS);
    } else {
      clearInterval(this.timer);
      this.timer = undefined;
      this.beat(false);
    }
  }

  private beat(on: boolean): void {
    for (const t of this.targets) t.pulse(on);
  }
}
