// A scene in presentation mode is a slide: what a lecturer's screen shows of it, measured in the
// page. Every block of the scene lies wholly inside the viewport and nothing scrolls; the main
// figure is at least half the viewport's height; every time-series plot area at least a quarter.
import type { Page } from 'playwright-core';

export interface SlideBoxes {
  /** the document's size: a slide never scrolls */
  scroll: { width: number; height: number };
  /** the blocks (the card, the playbar, each view) that leave the viewport, with their boxes */
  outside: string[];
  /** the tallest figure on the slide (frames, a map, the portrait, Fig. 6 or Fig. 7), in px */
  mainFigure: number;
  /** the heights of the visible time-series plot areas (inside the axes), in px */
  seriesPlots: number[];
}

export function slideBoxes(page: Page): Promise<SlideBoxes> {
  return page.evaluate(() => {
    const w = innerWidth;
    const h = innerHeight;
    const shown = (e: Element) => e.getClientRects().length > 0 && e.getBoundingClientRect().height > 0;
    const outside: string[] = [];
    const blocks = [...document.querySelectorAll('.views > *, .views > .playbar > *, .views .analysis-view, .views .phase > *')].filter(shown);
    for (const e of blocks) {
      const r = e.getBoundingClientRect();
      // the playbar's buttons and parameter strip inside the playbar, every block inside the screen
      const bar = e.parentElement?.classList.contains('playbar') ? e.parentElement.getBoundingClientRect() : null;
      const [x0, y0, x1, y1] = bar ? [bar.left, bar.top, bar.right, bar.bottom] : [0, 0, w, h];
      if (r.left < x0 - 0.5 || r.top < y0 - 0.5 || r.right > x1 + 0.5 || r.bottom > y1 + 0.5) {
        outside.push(`${e.id || e.className}: ${Math.round(r.left)},${Math.round(r.top)} ${Math.round(r.width)}×${Math.round(r.height)}`);
      }
    }
    const figures = [...document.querySelectorAll('.frame, .phase-main .phasemap-plot, .portrait-plot, .stability-plot, .accuracy-plot')].filter(shown);
    const seriesPlots = [...document.querySelectorAll('#series .series-plot')]
      .filter(shown)
      .map((e) => Number(e.querySelector('clipPath rect')?.getAttribute('height') ?? 0));
    return {
      scroll: { width: document.documentElement.scrollWidth, height: document.documentElement.scrollHeight },
      outside,
      mainFigure: Math.max(0, ...figures.map((e) => e.getBoundingClientRect().height)),
      seriesPlots,
    };
  });
}
