// How long the main thread keeps a person waiting, measured in the page: long tasks
// (over 50 ms, the Long Tasks API) with their total blocking time, and the latency of each
// interaction (Event Timing: from the input to the next paint) with the page's interaction to
// next paint, INP, as Core Web Vitals define it (the worst interaction, or the 98th percentile
// once there are 50 or more). `npm run bench` and the browser tests read it.

export interface Responsiveness {
  /** long tasks so far, and the longest (ms) */
  longTasks: number;
  longestTask: number;
  /** Σ (duration − 50 ms) over the long tasks */
  totalBlocking: number;
  /** interactions counted (clicks, taps, key presses) */
  interactions: number;
  /** interaction to next paint (ms): 0 until the first interaction */
  inp: number;
  /** the worst interaction: its event type and latency */
  worst: { type: string; duration: number } | null;
  /** forget everything so far (a bench flow starts from here) */
  reset(): void;
}

interface EventTiming extends PerformanceEntry {
  interactionId?: number;
}

export function observeResponsiveness(): Responsiveness {
  const byInteraction = new Map<number, { type: string; duration: number }>();
  const r: Responsiveness = {
    longTasks: 0,
    longestTask: 0,
    totalBlocking: 0,
    interactions: 0,
    inp: 0,
    worst: null,
    reset() {
      r.longTasks = 0;
      r.longestTask = 0;
      r.totalBlocking = 0;
      r.interactions = 0;
      r.inp = 0;
      r.worst = null;
      byInteraction.clear();
    },
  };
  const supported = typeof PerformanceObserver !== 'undefined' ? PerformanceObserver.supportedEntryTypes : [];
  if (supported.includes('longtask')) {
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) {
        r.longTasks++;
        r.longestTask = Math.max(r.longestTask, e.duration);
        r.totalBlocking += Math.max(0, e.duration - 50);
      }
    }).observe({ type: 'longtask', buffered: true });
  }
  if (supported.includes('event')) {
    new PerformanceObserver((list) => {
      for (const e of list.getEntries() as EventTiming[]) {
        const id = e.interactionId ?? 0;
        if (id === 0) continue;
        const seen = byInteraction.get(id);
        if (!seen || e.duration > seen.duration) byInteraction.set(id, { type: e.name, duration: e.duration });
      }
      const all = [...byInteraction.values()].sort((a, b) => b.duration - a.duration);
      r.interactions = all.length;
      // one in every 50 interactions is forgiven (web-vitals' estimate of the 98th percentile)
      const at = Math.min(all.length - 1, Math.floor(all.length / 50));
      r.inp = all.length > 0 ? all[at].duration : 0;
      r.worst = all[0] ?? null;
      // durationThreshold: the smallest the API allows, so that short interactions count too
    }).observe({ type: 'event', buffered: true, durationThreshold: 16 } as PerformanceObserverInit);
  }
  return r;
}
