import { SplineError, requireFinite } from './errors';
import { checkPoints, lerpPoint, scalePoint, subPoint, type Point } from './points';
import { mulPoly, padPoly } from './polynomial';
import { ONE, Rational } from './rational';

/** Binomial coefficient C(n, k) as a float (exact for the degrees used here). */
export function binomial(n: number, k: number): number {
  if (k < 0 || k > n) return 0;
  let r = 1;
  for (let i = 1; i <= k; i++) r = (r * (n - k + i)) / i;
  return Math.round(r);
}

/** Bernstein polynomial B(i, n)(t) = C(n, i) tⁱ (1 − t)ⁿ⁻ⁱ, a Bézier blending function. */
export function bernstein(n: number, i: number, t: number): number {
  return binomial(n, i) * t ** i * (1 - t) ** (n - i);
}

/** B(i, n) expanded in powers of t, exactly, highest first (n + 1 coefficients). */
export function bernsteinPolynomial(n: number, i: number): Rational[] {
  if (!Number.isInteger(n) || n < 0 || !Number.isInteger(i) || i < 0 || i > n) {
    throw new SplineError('bad-argument', `Bernstein B(${i}, ${n}) needs whole numbers with 0 ≤ i ≤ n.`);
  }
  let p: Rational[] = [Rational.of(BigInt(binomial(n, i)))];
  for (let k = 0; k < i; k++) p = mulPoly(p, [ONE, Rational.of(0n)]);
  for (let k = 0; k < n - i; k++) p = mulPoly(p, [ONE.neg(), ONE]);
  return padPoly(p, n + 1);
}

/**
 * de Casteljau's construction: level 0 is the control polygon, each next level linearly
 * interpolates the previous one at t, and the last level holds the single curve point.
 */
export function deCasteljau(points: readonly Point[], t: number): number[][][] {
  checkPoints(points, 1);
  requireFinite(t, 't');
  const levels: number[][][] = [points.map((p) => [...p])];
  while (levels[levels.length - 1]!.length > 1) {
    const prev = levels[levels.length - 1]!;
    levels.push(prev.slice(1).map((p, i) => lerpPoint(prev[i]!, p, t)));
  }
  return levels;
}

/** The curve point at t: de Casteljau's levels computed in place, one row at a time (curves are sampled per frame). */
export function bezierPoint(points: readonly Point[], t: number): number[] {
  checkPoints(points, 1);
  requireFinite(t, 't');
  const dim = points[0]!.length;
  // A plain array: a small typed array costs more to make than this whole loop (measured, V8).
  const row: number[] = [];
  for (const p of points) for (let k = 0; k < dim; k++) row.push(p[k]!);
  for (let size = points.length - 1; size > 0; size--) {
    for (let j = 0; j < size * dim; j++) row[j] = row[j]! + (row[j + dim]! - row[j]!) * t;
  }
  return row.slice(0, dim);
}

/** The Bernstein form Σ B(i, n)(t)·pᵢ; equal to de Casteljau, used to check it. */
export function bezierPointBernstein(points: readonly Point[], t: number): number[] {
  const n = points.length - 1;
  return points.reduce<number[]>(
    (acc, p, i) => acc.map((x, k) => x + bernstein(n, i, t) * p[k]!),
    points[0]!.map(() => 0),
  );
}

/** Control points of the derivative curve: n·(pᵢ₊₁ − pᵢ), one degree lower. */
export function bezierDerivative(points: readonly Point[]): number[][] {
  checkPoints(points, 2);
  const n = points.length - 1;
  return points.slice(1).map((p, i) => scalePoint(subPoint(p, points[i]!), n));
}

/** Splits at t into two Bézier curves that together trace the original. */
export function splitBezier(points: readonly Point[], t: number): [number[][], number[][]] {
  const levels = deCasteljau(points, t);
  return [levels.map((l) => l[0]!), levels.map((l) => l[l.length - 1]!).reverse()];
}

/** Same curve, one more control point. */
export function elevateDegree(points: readonly Point[]): number[][] {
  checkPoints(points, 1);
  const n = points.length;
  return Array.from({ length: n + 1 }, (_, i) => {
    if (i === 0) return [...points[0]!];
    if (i === n) return [...points[n - 1]!];
    const a = i / n;
    return lerpPoint(points[i]!, points[i - 1]!, a);
  });
}

/** Cubic Bézier → Hermite [P(0), P(1), P'(0), P'(1)]. */
export function bezierToHermite(points: readonly Point[]): number[][] {
  checkCubic(points);
  const [p0, p1, p2, p3] = points as [Point, Point, Point, Point];
  return [[...p0], [...p3], scalePoint(subPoint(p1, p0), 3), scalePoint(subPoint(p3, p2), 3)];
}

/** Hermite [P(0), P(1), P'(0), P'(1)] → cubic Bézier control points. */
export function hermiteToBezier(hermite: readonly Point[]): number[][] {
  checkCubic(hermite);
  const [a, b, da, db] = hermite as [Point, Point, Point, Point];
  return [[...a], a.map((x, k) => x + da[k]! / 3), b.map((x, k) => x - db[k]! / 3), [...b]];
}

function checkCubic(points: readonly Point[]): void {
  checkPoints(points, 4);
  if (points.length !== 4) throw new SplineError('wrong-length', `A cubic needs 4 points; got ${points.length}.`);
}
