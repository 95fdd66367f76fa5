import { SplineError, requireFinite } from './errors';
import { binomial } from './bezier';
import { derivativeFloat, evalPoly } from './polynomial';
import { powerToBezier, type AxisCoefficients } from './sampling';

/**
 * A bound on |p(t)| over [0, 1]: the largest Bernstein coefficient (a Bézier curve stays in the
 * hull of its control points). Far tighter than the sum of |coefficients| when they alternate.
 */
function boundOnUnit(p: readonly number[]): number {
  const n = p.length - 1;
  const ascending = [...p].reverse();
  let bound = 0;
  // bₖ = Σⱼ≤ₖ C(k, j) / C(n, j) · aⱼ, with aⱼ the coefficient of tʲ.
  for (let k = 0; k <= n; k++) {
    let b = 0;
    for (let j = 0; j <= k; j++) b += (binomial(k, j) / binomial(n, j)) * ascending[j]!;
    bound = Math.max(bound, Math.abs(b));
  }
  return bound;
}

/** A bound on the size of the curve's fourth derivative over [0, 1]. */
function fourthDerivativeBound(coefficients: AxisCoefficients): number {
  return Math.hypot(
    ...coefficients.map((axis) => {
      let p: readonly number[] = axis;
      for (let k = 0; k < 4; k++) p = derivativeFloat(p);
      return boundOnUnit(p);
    }),
  );
}

/**
 * Cubic Bézier pieces that draw a polynomial curve of any degree, t ∈ [0, 1], within
 * `tolerance`: [P0, P1, P2, P3, P4, P5, P6, …], every third point on the curve. A renderer
 * draws each piece natively from four points, where a polyline needs dozens written out.
 *
 * Each piece is the cubic Hermite interpolant over an equal share h of [0, 1]: it keeps the
 * curve's points and velocities at both ends, so the pieces join with C¹ continuity, and it
 * strays from the curve by at most max|p⁗|·h⁴/384. The share is chosen from that bound, so a
 * cubic (p⁗ = 0) comes out as itself, in one piece. At most `maxPieces` (then the bound may
 * exceed the tolerance: only for polynomials too wild to draw in any case).
 */
export function cubicPieces(coefficients: AxisCoefficients, tolerance: number, maxPieces = 64): number[][] {
  requireFinite(tolerance, 'tolerance');
  if (tolerance <= 0) throw new SplineError('bad-argument', `The tolerance must be above 0; got ${tolerance}.`);
  if (!Number.isInteger(maxPieces) || maxPieces < 1) throw new SplineError('bad-argument', `The most pieces allowed must be a whole number of at least 1; got ${maxPieces}.`);
  if (coefficients.length === 0) throw new SplineError('wrong-length', 'A curve needs at least one coordinate.');
  if (coefficients.every((axis) => axis.length <= 4)) {
    // Up to degree 3, p⁗ = 0: one piece, the curve's own Bézier points (the case every spline segment is in).
    const axes = coefficients.map(powerToBezier);
    return [0, 1, 2, 3].map((i) => axes.map((axis) => axis[i]!));
  }
  const needed = Math.ceil((fourthDerivativeBound(coefficients) / (384 * tolerance)) ** 0.25);
  const count = Math.min(Math.max(1, Number.isFinite(needed) ? needed : maxPieces), maxPieces);
  const velocities = coefficients.map(derivativeFloat);
  const third = 1 / (3 * count);
  const points: number[][] = [coefficients.map((axis) => evalPoly(axis, 0))];
  for (let i = 1; i <= count; i++) {
    const [a, b] = [(i - 1) / count, i / count];
    const start = points[points.length - 1]!;
    const end = coefficients.map((axis) => evalPoly(axis, b));
    points.push(
      start.map((x, k) => x + third * evalPoly(velocities[k]!, a)),
      end.map((x, k) => x - third * evalPoly(velocities[k]!, b)),
      end,
    );
  }
  return points;
}
