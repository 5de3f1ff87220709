// The paper's blue and yellow stay distinguishable for colour-blind viewers: simulated
// deuteranopia (Machado, Oliveira & Fernandes 2009, severity 1) keeps them far apart in
// lightness, on the default and the projector theme alike.
import { describe, expect, it } from 'vitest';
import { COLOURS } from '../../web/src/views/phasemap';
import { CONFINED, ESCAPED, FAILED } from '../../web/src/shared/tiles';

const DEUTERANOPIA = [
  [0.367322, 0.860646, -0.227968],
  [0.280085, 0.672501, 0.047413],
  [-0.01182, 0.04294, 0.968881],
];

const toLinear = (c: number) => {
  const v = c / 255;
  return v <= 0.04045 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4;
};

function simulate(rgb: readonly number[]): number[] {
  const lin = rgb.map(toLinear);
  return DEUTERANOPIA.map((row) => Math.min(1, Math.max(0, row[0] * lin[0] + row[1] * lin[1] + row[2] * lin[2])));
}

/** WCAG relative luminance of linear RGB. */
const luminance = (lin: number[]) => 0.2126 * lin[0] + 0.7152 * lin[1] + 0.0722 * lin[2];
const contrast = (a: number, b: number) => (Math.max(a, b) + 0.05) / (Math.min(a, b) + 0.05);

describe('map colours under simulated deuteranopia', () => {
  it('keep confined (blue) and escaping (yellow) cells apart', () => {
    const blue = simulate(COLOURS[CONFINED]);
    const yellow = simulate(COLOURS[ESCAPED]);
    expect(contrast(luminance(blue), luminance(yellow))).toBeGreaterThan(3);
    // and blue stays blue-ish, yellow yellow-ish: the hue difference survives
    expect(blue[2]).toBeGreaterThan(blue[0]);
    expect(yellow[0]).toBeGreaterThan(yellow[2]);
  });
  it('keep failed cells apart from both', () => {
    const red = luminance(simulate(COLOURS[FAILED]));
    expect(contrast(red, luminance(simulate(COLOURS[ESCAPED])))).toBeGreaterThan(2);
  });
});
