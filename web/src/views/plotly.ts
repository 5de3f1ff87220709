// Plotly's basic bundle (scatter, bar, pie; 1.2 MB, 0.37 MB gzipped, against 4.6 MB for the full
// one), for Fig. 6's stability plot only: it loads once, when that view first sweeps.

import type PlotlyType from 'plotly.js-basic-dist-min';

export type PlotlyLib = typeof PlotlyType;

let plotly: Promise<PlotlyLib> | null = null;

/** Plotly, once; its module's evaluation (about 100 ms) is a task of its own, apart from the
 *  first plot's. */
export function loadPlotly(): Promise<PlotlyLib> {
  plotly ??= import('plotly.js-basic-dist-min').then((m) => new Promise<PlotlyLib>((resolve) => setTimeout(() => resolve(m.default), 0)));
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
