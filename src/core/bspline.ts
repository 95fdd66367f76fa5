import { continuityAtJoin, type JoinContinuity } from './continuity';
import { SplineError, requireFinite, requireFiniteAll } from './errors';
import { checkPoints, lerpPoint, type Point } from './points';

/** Knot vectors must not decrease; n control points of degree p need n + p + 1 knots. */
export function checkKnots(knots: readonly number[], degree: number, controlCount?: number): void {
  requireFiniteAll(knots, 'knots');
  if (!Number.isInteger(degree) || degree < 0) {
    throw new SplineError('bad-degree', `The degree must be a whole number ≥ 0; got ${degree}.`);
  }
  knots.forEach((k, i) => {
    if (i > 0 && k < knots[i - 1]!) {
      throw new SplineError('bad-knots', `Knots must not decrease, but knot ${i + 1} (${k}) is below knot ${i} (${knots[i - 1]}).`);
    }
  });
  if (knots.length < 2 * degree + 2) {
    throw new SplineError('bad-degree', `Degree ${degree} needs at least ${2 * degree + 2} knots; there are ${knots.length}.`);
  }
  if (controlCount !== undefined && knots.length !== controlCount + degree + 1) {
    throw new SplineError(
      'bad-knots',
      `${controlCount} control points of degree ${degree} need ${controlCount + degree + 1} knots; there are ${knots.length}.`,
    );
  }
  const lo = knots[degree]!;
  const hi = knots[knots.length - degree - 1]!;
  if (!(hi > lo)) throw new SplineError('bad-knots', `The curve's parameter range [${lo}, ${hi}] is empty: spread the knots.`);
}

/** The parameter range [t_p, t_{m−p}] on which the basis functions sum to one. */
export function knotDomain(knots: readonly number[], degree: number): [number, number] {
  return [knots[degree]!, knots[knots.length - degree - 1]!];
}

/** Span index s with knots[s] ≤ t < knots[s+1], closed at the domain's right end. */
export function findSpan(knots: readonly number[], degree: number, t: number): number {
  const [, hi] = knotDomain(knots, degree);
  const last = knots.length - degree - 2;
  if (t >= hi) {
    let s = last;
    while (s > degree && knots[s]! >= hi) s--;
    return s;
  }
  let s = degree;
  while (s < last && knots[s + 1]! <= t) s++;
  return s;
}

/**
 * Cox–de Boor: N(i, 0) is 1 on [tᵢ, tᵢ₊₁), and N(i, p) blends N(i, p−1) and N(i+1, p−1)
 * with weights that ramp across their knot spans (0/0 counts as 0 for repeated knots).
 */
export function bsplineBasis(knots: readonly number[], degree: number, i: number, t: number): number {
  checkKnots(knots, degree);
  requireFinite(t, 't');
  if (!Number.isInteger(i) || i < 0 || i > knots.length - degree - 2) {
    throw new SplineError('bad-argument', `Basis index ${i} is out of range 0…${knots.length - degree - 2}.`);
  }
  const span = findSpan(knots, degree, t);
  return coxDeBoor(knots, i, degree, t, span);
}

function coxDeBoor(knots: readonly number[], i: number, p: number, t: number, span: number): number {
  if (p === 0) return i === span ? 1 : 0;
  const ramp = (a: number, b: number) => (knots[b]! === knots[a]! ? 0 : (t - knots[a]!) / (knots[b]! - knots[a]!));
  const left = ramp(i, i + p) * coxDeBoor(knots, i, p - 1, t, span);
  const right = (1 - ramp(i + 1, i + p + 1)) * coxDeBoor(knots, i + 1, p - 1, t, span);
  return left + right;
}

/** de Boor's algorithm: the curve point at t for control points on a knot vector. */
export function deBoor(points: readonly Point[], knots: readonly number[], degree: number, t: number): number[] {
  checkPoints(points, degree + 1);
  checkKnots(knots, degree, points.length);
  requireFinite(t, 't');
  const s = findSpan(knots, degree, t);
  const d = Array.from({ length: degree + 1 }, (_, j) => [...points[j + s - degree]!]);
  for (let r = 1; r <= degree; r++) {
    for (let j = degree; j >= r; j--) {
      const i = j + s - degree;
      const denom = knots[i + degree - r + 1]! - knots[i]!;
      const alpha = denom === 0 ? 0 : (t - knots[i]!) / denom;
      d[j] = lerpPoint(d[j - 1]!, d[j]!, alpha);
    }
  }
  return d[degree]!;
}

/** Uniform knots 0, 1, 2, …: the curve runs over [p, n] and ends short of the end points. */
export function uniformKnots(controlCount: number, degree: number): number[] {
  return Array.from({ length: controlCount + degree + 1 }, (_, i) => i);
}

/** Clamped knots: the end knots repeated p + 1 times, so the curve starts and ends at the end points. */
export function clampedKnots(controlCount: number, degree: number): number[] {
  if (controlCount < degree + 1) {
    throw new SplineError('bad-degree', `Degree ${degree} needs at least ${degree + 1} control points; there are ${controlCount}.`);
  }
  const inner = controlCount - degree;
  return [
    ...Array<number>(degree).fill(0),
    ...Array.from({ length: inner + 1 }, (_, i) => i / inner),
    ...Array<number>(degree).fill(1),
  ];
}

/** Boehm's knot insertion: same curve, one more knot and one more control point. */
export function insertKnot(
  points: readonly Point[],
  knots: readonly number[],
  degree: number,
  t: number,
): { points: number[][]; knots: number[] } {
  checkKnots(knots, degree, points.length);
  const [lo, hi] = knotDomain(knots, degree);
  if (!(t >= lo && t <= hi)) throw new SplineError('bad-argument', `A new knot must lie in [${lo}, ${hi}]; got ${t}.`);
  const s = findSpan(knots, degree, t);
  const out = points.flatMap((p, i) => {
    if (i <= s - degree) return [[...p]];
    if (i > s) return [[...p]];
    const alpha = (t - knots[i]!) / (knots[i + degree]! - knots[i]!);
    return [lerpPoint(points[i - 1]!, p, alpha)];
  });
  out.splice(s + 1, 0, [...points[s]!]);
  // Points s−p+1 … s were blended above; the old point s and all after it shift one slot on.
  const newKnots = [...knots.slice(0, s + 1), t, ...knots.slice(s + 1)];
  return { points: out, knots: newKnots };
}

/** One non-empty knot span of the domain as a polynomial piece. */
export interface BsplinePiece {
  /** Span index s: knots[s] ≤ t < knots[s+1]; control points s−p … s shape this piece. */
  span: number;
  start: number;
  end: number;
  /** Per-axis power coefficients, highest first, in u = (t − start)/(end − start) ∈ [0, 1]. */
  coefficients: number[][];
}

/** p(u)·(c0 + c1·u), polynomials lowest power first. */
function mulLinear(p: readonly number[], c0: number, c1: number): number[] {
  return Array.from({ length: p.length + 1 }, (_, k) => c0 * (p[k] ?? 0) + c1 * (p[k - 1] ?? 0));
}

/**
 * The curve span by span in power form: de Boor's recursion run on polynomials instead of
 * numbers (each blend weight is linear in u), so every piece is exact, not a fit.
 */
export function bsplinePieces(points: readonly Point[], knots: readonly number[], degree: number): BsplinePiece[] {
  checkPoints(points, degree + 1);
  checkKnots(knots, degree, points.length);
  const pieces: BsplinePiece[] = [];
  for (let s = degree; s < knots.length - degree - 1; s++) {
    const start = knots[s]!;
    const end = knots[s + 1]!;
    if (!(end > start)) continue;
    const h = end - start;
    const d = Array.from({ length: degree + 1 }, (_, j) => points[j + s - degree]!.map((x) => [x]));
    for (let r = 1; r <= degree; r++) {
      for (let j = degree; j >= r; j--) {
        const i = j + s - degree;
        const denom = knots[i + degree - r + 1]! - knots[i]!;
        // alpha(u) = (start + u·h − knots[i]) / denom, linear in u.
        const a0 = denom === 0 ? 0 : (start - knots[i]!) / denom;
        const a1 = denom === 0 ? 0 : h / denom;
        d[j] = d[j]!.map((axis, k) => {
          const left = mulLinear(d[j - 1]![k]!, 1 - a0, -a1);
          const right = mulLinear(axis, a0, a1);
          return left.map((x, m) => x + right[m]!);
        });
      }
    }
    const coefficients = d[degree]!.map((poly) => [...poly].reverse());
    pieces.push({ span: s, start, end, coefficients });
  }
  return pieces;
}

/** Continuity of the curve where two consecutive pieces meet. */
export interface KnotJoin {
  t: number;
  /** How many knots sit at t. */
  multiplicity: number;
  continuity: JoinContinuity;
}

/**
 * Continuity at every interior knot of the domain. Both pieces are written in the left span's
 * unit before comparing, so equal derivatives in u mean equal derivatives in t: generically
 * Cᵖ⁻ᵐ at a knot of multiplicity m.
 */
export function bsplineJoins(points: readonly Point[], knots: readonly number[], degree: number): KnotJoin[] {
  const pieces = bsplinePieces(points, knots, degree);
  return pieces.slice(1).map((b, k) => {
    const a = pieces[k]!;
    const ratio = (a.end - a.start) / (b.end - b.start);
    const rescaled = b.coefficients.map((axis) => axis.map((c, m) => c * ratio ** (axis.length - 1 - m)));
    return {
      t: b.start,
      multiplicity: knots.filter((x) => x === b.start).length,
      continuity: continuityAtJoin(a.coefficients, rescaled),
    };
  });
}
