// What a person sees of a figure's canvases: a frame stacks three layers (the path, the trail,
// and B with the cloud), so a test composites them in their order, as the screen does, before
// it counts pixels of a colour.
import type { Page } from 'playwright-core';

/** The colours counted: any ink (alpha > 0), B's purple, the cloud's red. */
export type Ink = 'any' | 'purple' | 'red';

/** Per figure matched by `selector`, the pixels of its composited canvases in colour `ink`. */
export function seenPixels(page: Page, selector: string, ink: Ink): Promise<number[]> {
  return page.evaluate(
    ({ selector, ink }) => {
      const tests: Record<string, (r: number, g: number, b: number, a: number) => boolean> = {
        any: (_r, _g, _b, a) => a > 0,
        purple: (r, g, b, a) => r > 120 && r < 190 && g < 80 && b > 120 && b < 190 && a > 100,
        red: (r, g, b, a) => r > 150 && g < 110 && b < 110 && a > 60,
      };
      const test = tests[ink];
      return [...document.querySelectorAll(selector)].map((figure) => {
        const layers = [...figure.querySelectorAll('canvas')];
        const out = document.createElement('canvas');
        out.width = layers[0].width;
        out.height = layers[0].height;
        const ctx = out.getContext('2d')!;
        for (const c of layers) ctx.drawImage(c, 0, 0);
        const d = ctx.getImageData(0, 0, out.width, out.height).data;
        let n = 0;
        for (let i = 0; i < d.length; i += 4) if (test(d[i], d[i + 1], d[i + 2], d[i + 3])) n++;
        return n;
      });
    },
    { selector, ink },
  );
}
