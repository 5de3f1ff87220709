// The next task: a timer, so that input, other timers and a frame can run in between.

/** Resolves in a task of its own, after whatever is already queued. */
export const nextTask = (): Promise<void> => new Promise<void>((resolve) => setTimeout(resolve, 0));
