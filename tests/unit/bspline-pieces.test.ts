// The B-spline in power form, span by span, and the continuity at its knots.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bsplineJoins, bsplinePieces, clampedKnots, cubicCoefficients, deBoor, pointAt, uniformKnots } from '../../src/core';

const near = (a: number, b: number, tol: number) => Math.abs(a - b) <= tol * Math.max(1, Math.abs(a), Math.abs(b));
const point2 = fc.tuple(fc.double({ min: -50, max: 50, noNaN: true }), fc.double({ min: -50, max: 50, noNaN: true }));
const degree = fc.integer({ min: 1, max: 5 });

/** A non-decreasing knot vector for n points of degree p whose ends are free (not clamped). */
const knotVector = (n: number, p: number) =>
  fc.array(fc.integer({ min: 0, max: 3 }), { minLength: n + p + 1, maxLength: n + p + 1 }).map((steps) => {
    let sum = 0;
    return steps.map((s, i) => (i === 0 ? 0 : (sum += s)));
  });

describe('bsplinePieces', () => {
  it('every piece traces what de Boor computes inside its span', () => {
    fc.assert(
      fc.property(degree, fc.integer({ min: 0, max: 4 }), fc.double({ min: 0.01, max: 0.99, noNaN: true }), (p, extra, u) => {
        const n = p + 1 + extra;
        const pts = Array.from({ length: n }, (_, i) => [Math.cos(i * 1.7) * 9 + i, Math.sin(i * 2.3) * 7]);
        for (const knots of [uniformKnots(n, p), clampedKnots(n, p)]) {
          for (const piece of bsplinePieces(pts, knots, p)) {
            const t = piece.start + u * (piece.end - piece.start);
            const want = deBoor(pts, knots, p, t);
            pointAt(piece.coefficients, u).forEach((x, k) => expect(near(x, want[k]!, 1e-9)).toBe(true));
          }
        }
      }),
    );
  });

  it('works on any valid knot vector, skipping empty spans', () => {
    const curve = fc
      .tuple(degree, fc.array(point2, { minLength: 6, maxLength: 8 }))
      .chain(([p, pts]) => fc.tuple(fc.constant(p), fc.constant(pts), knotVector(pts.length, p)));
    fc.assert(
      fc.property(curve, fc.double({ min: 0.01, max: 0.99, noNaN: true }), ([p, pts, knots], u) => {
        fc.pre(knots[knots.length - p - 1]! > knots[p]!);
        for (const piece of bsplinePieces(pts, knots, p)) {
          expect(piece.end).toBeGreaterThan(piece.start);
          const want = deBoor(pts, knots, p, piece.start + u * (piece.end - piece.start));
          pointAt(piece.coefficients, u).forEach((x, k) => expect(near(x, want[k]!, 1e-8)).toBe(true));
        }
      }),
    );
  });

  it('uniform cubic pieces are the 1/6 matrix form of four neighbours', () => {
    const pts = [[0, 0], [1, 3], [3, 4], [5, 1], [7, 0]];
    const pieces = bsplinePieces(pts, uniformKnots(pts.length, 3), 3);
    expect(pieces.map((p) => p.span)).toEqual([3, 4]);
    pieces.forEach((piece, s) => {
      const want = [0, 1].map((k) => cubicCoefficients('bspline', pts.slice(s, s + 4).map((q) => q[k]!)));
      piece.coefficients.forEach((axis, k) => axis.forEach((c, m) => expect(c).toBeCloseTo(want[k]![m]!, 12)));
    });
  });
});

describe('bsplineJoins', () => {
  const pts = [[0, 0], [1, 3], [3, 4], [5, 1], [7, 0], [9, 3], [10, 5]];

  it('a cubic is C² at simple knots, uniform or not', () => {
    for (const knots of [uniformKnots(7, 3), [0, 0, 0, 0, 1, 3, 3.5, 6, 6, 6, 6]]) {
      const joins = bsplineJoins(pts, knots, 3);
      expect(joins.length).toBeGreaterThan(0);
      joins.forEach((j) => {
        expect(j.multiplicity).toBe(1);
        expect(j.continuity.C).toBe(2);
      });
    }
  });

  it('each repeat of a knot costs one derivative: Cᵖ⁻ᵐ', () => {
    const joins = bsplineJoins(pts, [0, 0, 0, 0, 1, 2, 2, 4, 4, 4, 4], 3);
    expect(joins.map((j) => [j.t, j.multiplicity, j.continuity.C])).toEqual([[1, 1, 2], [2, 2, 1]]);
    const triple = bsplineJoins(pts, [0, 0, 0, 0, 2, 2, 2, 4, 4, 4, 4], 3);
    expect(triple.map((j) => [j.t, j.multiplicity, j.continuity.C])).toEqual([[2, 3, 0]]);
    const quintic = bsplineJoins(pts, clampedKnots(7, 5), 5);
    quintic.forEach((j) => expect(j.continuity.C).toBe(3)); // C⁴ in fact; continuityAtJoin looks up to C³
  });
});
