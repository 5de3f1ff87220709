// Plotly's basic bundle (scatter, bar, pie; 1.2 MB, 0.37 MB gzipped, against 4.6 MB for the full
// one), for Fig. 6's stability plot only: it loads once, when that view first sweeps.

import type PlotlyType from 'plotly.js-basic-dist-min';
import { nextTask } from './next-task';

export type PlotlyLib = typeof PlotlyType;

let plotly: Promise<PlotlyLib> | null = null;

/**
 * A small plot off the screen with what Fig. 6 uses (markers, three y axes, a shape, an
 * annotation, a legend), then gone: a first plot compiles most of Plotly's drawing code, and
 * the real first plot took 155–193 ms in one task (measured under random use). Apart, each is
 * about half of that.
 */
async function warmUp(Plotly: PlotlyLib): Promise<void> {
  const div = document.createElement('div');
  div.setAttribute('aria-hidden', 'true');
  div.style.cssText = 'position:absolute;left:-10000px;top:0;width:240px;height:180px;';
  document.body.appendChild(div);
  try {
    await Plotly.newPlot(
      div,
      [
        { x: [0, 1], y: [0, 1], mode: 'lines+markers', yaxis: 'y' },
        { x: [0, 1], y: [1, 0], mode: 'lines', line: { dash: 'dot' }, yaxis: 'y2' },
      ],
      {
        width: 240,
        height: 180,
        xaxis: { title: { text: 'm' } },
        yaxis: { domain: [0.5, 1] },
        yaxis2: { domain: [0, 0.45], zeroline: true },
        shapes: [{ type: 'line', x0: 0.5, x1: 0.5, y0: 0, y1: 1, yref: 'paper' }],
        annotations: [{ x: 0.5, y: 1, yref: 'paper', text: 'm*', showarrow: false }],
        legend: { orientation: 'h' },
      },
      { displaylogo: false, staticPlot: true },
    );
  } finally {
    Plotly.purge(div);
    div.remove();
  }
}

/** Plotly, once: its module's evaluation, the warm-up plot and the first real plot are each a
 *  task of their own. The evaluation was 100–160 ms, most of it compiling Plotly's functions as
 *  they were first called; its chunk now asks V8 to compile them all on a background thread
 *  while it loads (vite.config.ts, eagerCompileHint). */
export function loadPlotly(): Promise<PlotlyLib> {
  plotly ??= import('plotly.js-basic-dist-min').then(async (m) => {
    await nextTask();
    await warmUp(m.default).catch(() => {});
    await nextTask();
    return m.default;
  });
  return plotly;
}

/** Toolbar buttons that do nothing here: "Share chart..." uploads to Plotly's cloud, which this
 *  static page has no account on; selections have no use in these plots. */
export const REMOVED_BUTTONS = ['sendChartToCloud', 'select2d', 'lasso2d'] as const;

/** How every plot is configured (`responsive`: Plotly resizes it with the window, at once; the
 *  time series resize themselves one per frame instead): no logo, only the toolbar buttons that work. On touch a static
 *  plot: no toolbar over the title and legend (the data go out through the page's own exports),
 *  and no drag handlers that would hold a swipe meant to scroll the page. */
export function plotConfig(responsive = true): Partial<PlotlyType.Config> {
  // the touch keys only on touch: naming Plotly's defaults with a mouse too held about 7 MB more
  // at the end of a T = 10⁶ run (measured by tests/e2e/load.test.ts)
  const touch = matchMedia('(pointer: coarse)').matches;
  return touch
    ? { displaylogo: false, responsive, displayModeBar: false, staticPlot: true }
    : { displaylogo: false, responsive, modeBarButtonsToRemove: [...REMOVED_BUTTONS] };
}
