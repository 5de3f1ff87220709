// Plotly is large (≈4.6 MB): it loads once, after the first frames are drawn, not before.

import type PlotlyType from 'plotly.js-dist-min';

export type PlotlyLib = typeof PlotlyType;

let plotly: Promise<PlotlyLib> | null = null;

export function loadPlotly(): Promise<PlotlyLib> {
  plotly ??= import('plotly.js-dist-min').then((m) => m.default);
  return plotly;
}
