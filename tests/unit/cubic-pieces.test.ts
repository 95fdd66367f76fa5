// The cubic Bézier pieces a view draws a polynomial curve with: within the tolerance, joined, exact for cubics.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { SplineError, bezierPoint, cubicPieces, evalPoly, powerToBezier } from '../../src/core';

fc.configureGlobal({ seed: 20261214, numRuns: 200 });

const coefficient = fc.double({ min: -400, max: 400, noNaN: true, noDefaultInfinity: true });
/** A 2D polynomial curve of the given degrees, highest coefficient first. */
const curve = (minDegree: number, maxDegree: number) =>
  fc.integer({ min: minDegree, max: maxDegree }).chain((degree) => fc.array(fc.array(coefficient, { minLength: degree + 1, maxLength: degree + 1 }), { minLength: 2, maxLength: 2 }));
const at = (axes: readonly (readonly number[])[], t: number) => axes.map((axis) => evalPoly(axis, t));

describe('cubic pieces of a polynomial curve', () => {
  it('stay within the tolerance of a curve of degree 4 to 9 at every parameter probed', () => {
    fc.assert(
      fc.property(curve(4, 9), fc.double({ min: 0.05, max: 2, noNaN: true }), (axes, tolerance) => {
        const points = cubicPieces(axes, tolerance, 1000);
        const count = (points.length - 1) / 3;
        expect(Number.isInteger(count)).toBe(true);
        for (let i = 0; i < count; i++) {
          const piece = points.slice(3 * i, 3 * i + 4);
          for (let s = 0; s <= 1; s += 1 / 16) {
            const drawn = bezierPoint(piece, s);
            const truth = at(axes, (i + s) / count);
            expect(Math.hypot(drawn[0]! - truth[0]!, drawn[1]! - truth[1]!)).toBeLessThanOrEqual(tolerance * (1 + 1e-9) + 1e-9 * Math.hypot(...truth));
          }
        }
      }),
    );
  });

  it('start and end each piece on the curve, and join where the next piece starts', () => {
    fc.assert(
      fc.property(curve(0, 9), (axes) => {
        const points = cubicPieces(axes, 0.1);
        const count = (points.length - 1) / 3;
        for (let i = 0; i <= count; i++) {
          const truth = at(axes, i / count);
          points[3 * i]!.forEach((x, k) => expect(Math.abs(x - truth[k]!)).toBeLessThanOrEqual(1e-12 * axes[k]!.reduce((s, c) => s + Math.abs(c), 1)));
        }
      }),
    );
  });

  it('draw a curve of degree 3 or less as itself: one piece, its Bézier points', () => {
    fc.assert(
      fc.property(curve(0, 3), (axes) => {
        const points = cubicPieces(axes, 0.1);
        expect(points).toHaveLength(4);
        const bezier = axes.map(powerToBezier);
        points.forEach((p, i) => p.forEach((x, k) => expect(x).toBe(bezier[k]![i])));
      }),
    );
  });

  it('need more pieces for a tighter tolerance, and never more than the limit', () => {
    const wild = [[300, -900, 800, -100, -150, 60, 0], [-200, 700, -850, 400, -30, 0, 10]];
    const pieces = (tolerance: number, limit?: number) => (cubicPieces(wild, tolerance, limit).length - 1) / 3;
    expect(pieces(0.01)).toBeGreaterThan(pieces(1));
    expect(pieces(1e-9, 20)).toBe(20);
  });

  it('refuse a tolerance that is not above 0, a limit that is not a whole number from 1, and a curve with no coordinate', () => {
    for (const tolerance of [0, -1, Number.NaN, Number.POSITIVE_INFINITY]) expect(() => cubicPieces([[1, 2, 3, 4, 5]], tolerance)).toThrow(SplineError);
    expect(() => cubicPieces([], 0.1)).toThrow(SplineError);
    for (const limit of [0, 2.5, -3]) expect(() => cubicPieces([[1, 2, 3, 4, 5]], 0.1, limit)).toThrow(SplineError);
  });
});
