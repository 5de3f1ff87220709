// The time series of Figs. 3c–f and 5e–f (Plotly): φ and θ; φ̇ and θ̇; the torque τ; R, Ṙ and v².
// A vertical cursor follows the animation.

import type PlotlyType from 'plotly.js-basic-dist-min';
import { loadPlotly, type PlotlyLib, plotConfig } from './plotly';
import type { SeriesName } from '../shared/protocol';
import type { TrajectoryBuffer } from '../trajectory/buffer';

interface Trace {
  series: SeriesName;
  name: string;
  colour: string;
  dash?: 'dash' | 'solid';
}

interface Panel {
  id: string;
  title: string;
  yTitle: string;
  traces: Trace[];
}

const BLUE = '#1f5fbf';
const RED = '#c8321e';
const BLACK = '#222';
/** The comparison B's colour, in the frames (--comparison) and here. */
const COMPARISON_COLOUR = '#9b2d9b';

export const PANELS: readonly Panel[] = [
  {
    id: 'angles',
    title: 'phases (Fig. 3c, 5e)',
    yTitle: 'angle / rad',
    traces: [
      { series: 'phi', name: 'φ (orientation)', colour: BLUE },
      { series: 'theta', name: 'θ (position)', colour: RED },
    ],
  },
  {
    id: 'rates',
    title: 'phase velocities (Fig. 3d)',
    yTitle: 'rate · ω⁻¹',
    traces: [
      { series: 'phi_dot', name: 'φ̇', colour: BLUE },
      { series: 'theta_dot', name: 'θ̇', colour: RED },
    ],
  },
  { id: 'torque', title: 'rototactic torque τ, eq. (4) (Fig. 3e, 5f)', yTitle: 'τ', traces: [{ series: 'torque', name: 'τ', colour: BLACK }] },
  {
    id: 'radial',
    title: 'R, Ṙ and v² (Fig. 3f)',
    yTitle: '',
    traces: [
      { series: 'r_dot', name: 'Ṙ', colour: BLACK },
      { series: 'v2', name: 'v²', colour: BLACK, dash: 'dash' },
      { series: 'r', name: 'R', colour: BLUE },
    ],
  },
];

/** The plot's margins for tick labels of `font` px and titles of `title` px: room for both, so an
 *  axis title never sits on the tick labels whatever the type size. */
function margins(font: number, title: number): { l: number; r: number; t: number; b: number } {
  return { l: Math.round(2.6 * font + 1.3 * title), r: 10, t: Math.round(1.6 * title + 8), b: Math.round(1.4 * font + 1.4 * title) };
}

/** Plotly draws at most this many points per trace; the buffer is strided down to it. */
const MAX_POINTS = 4000;

export class TimeSeriesView {
  private divs: HTMLDivElement[] = [];
  private cursors: HTMLDivElement[] = [];
  private pending: Promise<unknown> = Promise.resolve();
  private cursor = 0;
  private tMax = 1;
  private margin = margins(13, 14);
  /** each plot's size, measured when it is drawn or resized, never in the animation's frames */
  private sizes: { w: number; h: number }[] = [];
  /** the newest draw: an older one still yielding between its panels stops */
  private generation = 0;

  constructor(container: HTMLElement) {
    for (const p of PANELS) {
      const fig = document.createElement('figure');
      fig.className = 'series';
      fig.setAttribute('role', 'group');
      const div = document.createElement('div');
      div.className = 'series-plot';
      div.dataset.panel = p.id;
      // the animation cursor is a plain element over the plot: moving it costs no Plotly redraw
      const cursor = document.createElement('div');
      cursor.className = 'series-cursor';
      cursor.setAttribute('aria-hidden', 'true');
      fig.append(div, cursor);
      container.appendChild(fig);
      this.divs.push(div);
      this.cursors.push(cursor);
      this.sizes.push({ w: 0, h: 0 });
    }
    // a new width (the window, presentation mode, a scene) refits the plots one per frame; Plotly's
    // own handler would resize all four in the task of the key or drag that changed it
    let width = -1;
    new ResizeObserver(() => {
      if (container.clientWidth === width || this.divs[0].childElementCount === 0) return this.measure();
      width = container.clientWidth;
      if (this.fitting++ === 0) this.onBusy(true);
      void this.fit().finally(() => {
        if (--this.fitting === 0) this.onBusy(false);
      });
    }).observe(container);
  }

  private fitting = 0;
  /** Told when a refit after a resize starts and ends (the page's busy state). */
  onBusy: (busy: boolean) => void = () => {};

  /** Read each plot's size (a layout read), then place the cursors from it. */
  private measure(): void {
    this.divs.forEach((d, k) => {
      this.sizes[k] = { w: d.clientWidth, h: d.clientHeight };
    });
    this.placeCursors();
  }

  private layout(p: Panel, tMax: number): Partial<PlotlyType.Layout> {
    const css = getComputedStyle(document.documentElement);
    const font = parseFloat(css.getPropertyValue('--plot-font')) || 13;
    const title = parseFloat(css.getPropertyValue('--plot-title-font')) || font + 1;
    this.margin = margins(font, title);
    const height = parseFloat(css.getPropertyValue('--plot-height')) || 220;
    // as many y ticks as fit apart, and the y labels clear of the x axis's first label
    const yTicks = Math.max(2, Math.floor((height - this.margin.t - this.margin.b) / (font * 1.9)));
    return {
      title: { text: p.title, font: { size: title }, x: 0.02, xanchor: 'left' },
      margin: this.margin,
      height,
      font: { size: font, color: css.getPropertyValue('--fg').trim() || '#222' },
      paper_bgcolor: 'rgba(0,0,0,0)',
      plot_bgcolor: 'rgba(0,0,0,0)',
      xaxis: {
        title: { text: 't  (1/ω)', font: { size: title } },
        range: [0, tMax],
        zeroline: false,
        gridcolor: css.getPropertyValue('--grid').trim() || '#ddd',
      },
      yaxis: {
        title: { text: p.yTitle, font: { size: title } },
        zeroline: false,
        gridcolor: css.getPropertyValue('--grid').trim() || '#ddd',
        nticks: yTicks,
        // Plotly ≥ 2.29 (the bundled typings predate it)
        ...({ ticklabelstandoff: Math.round(font * 0.4) } as object),
      },
      showlegend: true,
      legend: { orientation: 'h', x: 1, xanchor: 'right', y: 1.02, yanchor: 'bottom', bgcolor: 'rgba(0,0,0,0)' },
    };
  }

  /** Redraw every panel from the buffer; resolves when Plotly has drawn. */
  update(buffer: TrajectoryBuffer, tMax: number, comparison: TrajectoryBuffer | null = null): Promise<unknown> {
    this.pending = loadPlotly().then((Plotly) => this.draw(Plotly, buffer, tMax, comparison));
    return this.pending;
  }

  private draw(Plotly: PlotlyLib, buffer: TrajectoryBuffer, tMax: number, comparison: TrajectoryBuffer | null): Promise<unknown> {
    const n = buffer.length;
    const thin = (b: TrajectoryBuffer) => {
      const stride = Math.max(1, Math.ceil(b.length / MAX_POINTS));
      return (col: Float64Array) => {
        const out = new Float64Array(Math.ceil(b.length / stride));
        for (let i = 0, j = 0; i < b.length; i += stride, j++) out[j] = col[i];
        return out;
      };
    };
    const pick = thin(buffer);
    const t = pick(buffer.column('t'));
    const pickB = comparison && thin(comparison);
    const tB = comparison && pickB ? pickB(comparison.column('t')) : null;
    const generation = ++this.generation;
    this.tMax = tMax;
    // one panel per frame: four Plotly renders in one task would hold the page for their sum
    const drawPanel = (p: Panel, k: number) => {
      const data: Partial<PlotlyType.PlotData>[] = p.traces.map(
        (tr) =>
          ({
            x: t,
            y: pick(buffer.column(tr.series)),
            type: 'scatter',
            mode: 'lines',
            name: tr.name,
            line: { color: tr.colour, width: 1.6, dash: tr.dash ?? 'solid' },
            hoverinfo: 'x+y+name',
          }) as Partial<PlotlyType.PlotData>,
      );
      // the comparison B over it: the same series, dashed in B's colour
      if (comparison && pickB && tB) {
        for (const tr of p.traces) {
          data.push({
            x: tB,
            y: pickB(comparison.column(tr.series)),
            type: 'scatter',
            mode: 'lines',
            name: `${tr.name} (B)`,
            line: { color: COMPARISON_COLOUR, width: 1.4, dash: 'dash' },
            hoverinfo: 'x+y+name',
          } as Partial<PlotlyType.PlotData>);
        }
      }
      this.divs[k].dataset.points = String(n);
      const fig = this.divs[k].parentElement!;
      fig.setAttribute('aria-label', `${p.title}: ${p.traces.map((tr) => tr.name).join(', ')} against t from 0 to ${tMax}, ${n} samples`);
      return Plotly.react(this.divs[k], data as PlotlyType.Data[], this.layout(p, tMax), plotConfig(false));
    };
    const run = async () => {
      for (let k = 0; k < PANELS.length; k++) {
        // after the next paint: what the person changed shows first, then one plot per frame
        await new Promise((r) => requestAnimationFrame(() => setTimeout(r, 0)));
        if (generation !== this.generation) return;
        await drawPanel(PANELS[k], k);
      }
      this.measure();
    };
    return run();
  }

  /** Move the cursor to time t. */
  setCursor(t: number): void {
    this.cursor = t;
    this.placeCursors();
  }

  private placeCursors(): void {
    for (let k = 0; k < this.divs.length; k++) {
      const size = this.sizes[k];
      const m = this.margin;
      const width = size.w - m.l - m.r;
      const u = Math.min(1, Math.max(0, this.cursor / this.tMax));
      const c = this.cursors[k];
      c.style.left = `${m.l + u * width}px`;
      c.style.top = `${m.t}px`;
      c.style.height = `${Math.max(0, size.h - m.t - m.b)}px`;
    }
  }

  /** Fit every plot to its container's current size (after presentation mode, a theme, the
   *  interface level): Plotly's own resize follows the window on a timer, too late for a page
   *  that says it is idle. */
  fit(): Promise<unknown> {
    return loadPlotly().then(async (Plotly) => {
      for (const d of this.divs) {
        await new Promise((r) => requestAnimationFrame(() => setTimeout(r, 0)));
        await Plotly.Plots.resize(d);
      }
      this.measure();
    });
  }

  /** Re-read the theme (fonts, colours) and redraw. */
  restyle(buffer: TrajectoryBuffer, tMax: number): Promise<unknown> {
    return this.update(buffer, tMax);
  }
}
