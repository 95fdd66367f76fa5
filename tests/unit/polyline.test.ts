// The polyline a view draws a polynomial curve with: on the curve, within the tolerance, no more chords than the limit.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { SplineError, evalPoly, polylineSamples } from '../../src/core';

fc.configureGlobal({ seed: 20261214, numRuns: 200 });

const coefficient = fc.double({ min: -400, max: 400, noNaN: true, noDefaultInfinity: true });
/** A 2D polynomial curve of the given degrees, highest coefficient first. */
const curve = (minDegree: number, maxDegree: number) =>
  fc.integer({ min: minDegree, max: maxDegree }).chain((degree) => fc.array(fc.array(coefficient, { minLength: degree + 1, maxLength: degree + 1 }), { minLength: 2, maxLength: 2 }));
const at = (axes: readonly (readonly number[])[], t: number) => axes.map((axis) => evalPoly(axis, t));
const chordsOf = (samples: Float64Array) => samples.length / 2 - 1;

describe('the polyline of a polynomial curve', () => {
  it('stays within the tolerance of a curve of degree 0 to 9 at every parameter probed', () => {
    fc.assert(
      fc.property(curve(0, 9), fc.double({ min: 0.05, max: 2, noNaN: true }), (axes, tolerance) => {
        const samples = polylineSamples(axes, tolerance, 100_000);
        const chords = chordsOf(samples);
        for (let i = 0; i < chords; i++) {
          const [x0, y0, x1, y1] = samples.subarray(2 * i, 2 * i + 4);
          for (let s = 0; s <= 1; s += 1 / 16) {
            const truth = at(axes, (i + s) / chords);
            const drawn = [x0! + s * (x1! - x0!), y0! + s * (y1! - y0!)];
            expect(Math.hypot(drawn[0]! - truth[0]!, drawn[1]! - truth[1]!)).toBeLessThanOrEqual(tolerance * (1 + 1e-9) + 1e-9 * Math.hypot(...truth));
          }
        }
      }),
    );
  });

  it('has its vertices on the curve at equal steps of t, from t = 0 to t = 1', () => {
    fc.assert(
      fc.property(curve(0, 9), (axes) => {
        const samples = polylineSamples(axes, 0.1);
        const chords = chordsOf(samples);
        for (let i = 0; i <= chords; i++) {
          const truth = at(axes, i / chords);
          truth.forEach((x, k) => expect(Math.abs(samples[2 * i + k]! - x)).toBeLessThanOrEqual(1e-12 * axes[k]!.reduce((s, c) => s + Math.abs(c), 1)));
        }
      }),
    );
  });

  it('draws a straight line as one chord, and a cubic on a 640-unit plot in a few dozen', () => {
    expect(chordsOf(polylineSamples([[0, 0, 3, 1], [0, 0, -2, 5]], 0.1))).toBe(1);
    // The Bézier lesson's curve as the plot draws it: about 154 view-box units per unit.
    const screen = [[-154, 462, 462, 154], [154 * 4.5, -154 * 9, 154 * 4.5, -154]];
    const chords = chordsOf(polylineSamples(screen, 0.1));
    expect(chords).toBeGreaterThan(8);
    expect(chords).toBeLessThan(100);
  });

  it('needs more chords for a tighter tolerance, and never more than the limit', () => {
    const wild = [[300, -900, 800, -100, -150, 60, 0], [-200, 700, -850, 400, -30, 0, 10]];
    const chords = (tolerance: number, limit?: number) => chordsOf(polylineSamples(wild, tolerance, limit));
    expect(chords(0.01)).toBeGreaterThan(chords(1));
    expect(chords(1e-9, 20)).toBe(20);
  });

  it('refuses a tolerance that is not above 0, a limit that is not a whole number from 1, and a curve with no coordinate', () => {
    for (const tolerance of [0, -1, Number.NaN, Number.POSITIVE_INFINITY]) expect(() => polylineSamples([[1, 2, 3, 4, 5]], tolerance)).toThrow(SplineError);
    expect(() => polylineSamples([], 0.1)).toThrow(SplineError);
    for (const limit of [0, 2.5, -3]) expect(() => polylineSamples([[1, 2, 3, 4, 5]], 0.1, limit)).toThrow(SplineError);
  });
});
