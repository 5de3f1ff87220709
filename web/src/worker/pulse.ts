// The main thread's pulse, as a worker hears it (app/pulse.ts beats it): while the page computes,
// the main thread posts a beat every PULSE_MS. A beat that is late says the main thread is busy,
// or waits for a core: on this machine kind (two cores) two tile workers and the engine leave it
// a quarter of one, and a frame of 70 ms of work took 280–400 ms (a Chromium trace of random use,
// 2026-12-25). So a worker that has missed beats waits between two chunks until the next beat
// comes, and gives the cores to the main thread; never longer than GIVE_UP_MS after the last
// beat (a main thread stuck in a long task does not stop the maps).

/** How late a beat may be (after the last one) before the main thread counts as busy: two missed. */
export const LATE_MS = 60;
/** After this long without a beat a worker goes on (the main thread is in one long task). */
export const GIVE_UP_MS = 300;

/** When the last beat came (this worker's clock); −∞: no pulse is expected (the page is idle or hidden). */
let last = Number.NEGATIVE_INFINITY;
const waiting: (() => void)[] = [];

/** A `pulse` message: a beat (`on`), or the end of the pulse. */
export function heard(on: boolean): void {
  last = on ? performance.now() : Number.NEGATIVE_INFINITY;
  for (const resume of waiting.splice(0)) resume();
}

/** Between two chunks: wait while the main thread misses its beats (null: it does not). */
export function mainThreadBusy(): Promise<void> | null {
  const since = performance.now() - last;
  if (!(since > LATE_MS && since < GIVE_UP_MS)) return null;
  return new Promise((resolve) => {
    const timer = setTimeout(done, GIVE_UP_MS - since);
    function done(): void {
      clearTimeout(timer);
      const i = waiting.indexOf(done);
      if (i >= 0) waiting.splice(i, 1);
      resolve();
    }
    waiting.push(done);
  });
}
