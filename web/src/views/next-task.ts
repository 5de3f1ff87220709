// Yielding the main thread: the next task, and the task after the next paint.
//
// The delay is 1 ms, not 0. Chromium queues a setTimeout(0) apart from the delayed timers and
// runs it before a timer that fell due during the long task just ended: a 200 ms task, then a
// setTimeout(0) of 100 ms, ran back to back ahead of a 50 ms interval due in between (measured
// in Debian's Chromium); with 1 ms the interval ran between them. A yield at 0 ms would not
// yield to the page's own timers (the animation's, the status line's, a probe's).

/** Resolves in a task of its own, after whatever is already queued or due. */
export const nextTask = (): Promise<void> => new Promise<void>((resolve) => setTimeout(resolve, 1));

/** Resolves in the first task after the next paint (never while the page is hidden: no frame). */
export const afterNextPaint = (): Promise<void> => new Promise<void>((resolve) => requestAnimationFrame(() => setTimeout(resolve, 1)));
