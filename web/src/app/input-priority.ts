// Input first: on this machine kind (two cores) the two tile workers and the engine leave the
// main thread half a core while a map computes, and the handlers and the frame of an input ran
// at half speed (a Chromium trace of random use: long tasks had 0.46–0.61 of their wall time on
// the CPU). From a person's input to the end of its next frame the tile workers pause between
// two chunks (about a millisecond); a submission of tiles (a slider moved: new tiles, or a cancel)
// ends the pause at once (Scheduler.submit).

import type { Scheduler } from '../phase/scheduler';

/** The longest pause: a frame that takes longer does not hold the maps any further. */
export const HOLD_MS = 200;

const INPUTS = ['pointerdown', 'keydown', 'wheel', 'input'] as const;

export function inputFirst(tiles: Scheduler, target: EventTarget = window): void {
  let pending = false;
  const hold = (e: Event) => {
    // a person's input, not a script's (the benchmarks' synthetic changes run as before)
    if (!e.isTrusted) return;
    tiles.hold(HOLD_MS);
    if (pending) return;
    pending = true;
    // after the frame that draws the input's result: a task queued from its animation callback
    requestAnimationFrame(() =>
      setTimeout(() => {
        pending = false;
        tiles.release();
      }, 0),
    );
  };
  for (const type of INPUTS) target.addEventListener(type, hold, { capture: true, passive: true });
  // a drag: every move with a button down
  target.addEventListener('pointermove', (e) => (e as PointerEvent).buttons !== 0 && hold(e), { capture: true, passive: true });
}
