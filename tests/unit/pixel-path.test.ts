// The portrait's trajectory path at the screen's resolution (web/src/views/pixel-path.ts).
import { describe, expect, it } from 'vitest';
import { PixelPath, pixelPath } from '../../web/src/views/pixel-path';

const segments = (d: string) => (d.match(/L/g) ?? []).length;
const moves = (d: string) => (d.match(/M/g) ?? []).length;

describe('pixelPath', () => {
  it('writes a circle run a hundred times as one circle', () => {
    const per = 2000;
    const circle = (turns: number) =>
      pixelPath(
        turns * per,
        (i) => 200 + 100 * Math.cos((2 * Math.PI * i) / per),
        (i) => 200 + 100 * Math.sin((2 * Math.PI * i) / per),
        () => false,
      );
    const once = circle(1);
    const hundred = circle(100);
    // a circle of 628 px at half-pixel steps: about 1,300 segments, not 2,000 per turn
    expect(segments(once)).toBeGreaterThan(800);
    expect(segments(once)).toBeLessThan(1400);
    expect(segments(hundred)).toBeLessThan(segments(once) * 1.02 + 2);
    // every point written lies on the circle, to the half pixel it was snapped to
    for (const m of hundred.matchAll(/[ML]([-\d.]+),([-\d.]+)/g)) expect(Math.abs(Math.hypot(Number(m[1]) - 200, Number(m[2]) - 200) - 100)).toBeLessThan(0.36);
  });

  it('keeps every turn of a spiral, whose turns never meet', () => {
    const n = 20_000;
    const d = pixelPath(
      n,
      (i) => 300 + (20 + i / 100) * Math.cos(i / 200),
      (i) => 300 + (20 + i / 100) * Math.sin(i / 200),
      () => false,
    );
    expect(moves(d)).toBe(1);
    // one segment per half-pixel step along the spiral: 0.5 to 0.71 px long (straight, diagonal)
    let length = 0;
    for (let i = 1; i < n; i++) {
      const r0 = 20 + (i - 1) / 100;
      const r1 = 20 + i / 100;
      length += Math.hypot(r1 * Math.cos(i / 200) - r0 * Math.cos((i - 1) / 200), r1 * Math.sin(i / 200) - r0 * Math.sin((i - 1) / 200));
    }
    expect(segments(d)).toBeGreaterThan(length / 0.75);
    expect(segments(d)).toBeLessThan(length / 0.5);
  });

  it('lifts the pen at a break and where a value is not finite, and draws nothing from a single point', () => {
    const xs = [0, 10, 20, 30, Number.NaN, 50, 60];
    const d = pixelPath(
      xs.length,
      (i) => xs[i],
      () => 5,
      (i) => i === 2,
    );
    expect(d).toBe('M0,5L10,5M20,5L30,5M50,5L60,5');
    // one point, or the same point again and again: no segment
    const still = (n: number) =>
      pixelPath(
        n,
        () => 3,
        () => 4,
        () => false,
      );
    expect([still(1), still(5)]).toEqual(['', '']);
  });

  it('grows by the new points only, to the path it would have had from all of them at once', () => {
    const n = 30_000;
    const x = (i: number) => 200 + (50 + i / 300) * Math.cos(i / 150);
    const y = (i: number) => 200 + 80 * Math.sin(i / 97);
    const breakBefore = (i: number) => i % 7001 === 0;
    const grown = new PixelPath();
    // streamed in chunks of uneven sizes, some empty
    for (let k = 0; k <= n; k += 1 + ((k * 7919) % 2500)) grown.add(k, { x, y, breakBefore });
    grown.add(n, { x, y, breakBefore });
    expect(grown.length).toBe(n);
    expect(grown.d).toBe(pixelPath(n, x, y, breakBefore));
  });
});
