import { requireFinite } from './errors';
import { derivativeFloat, evalPoly } from './polynomial';
import type { AffineMap } from './points';
import type { AxisCoefficients } from './sampling';

export function pointAt(coefficients: AxisCoefficients, t: number): number[] {
  requireFinite(t, 't');
  return coefficients.map((p) => evalPoly(p, t));
}

/** k-th derivative vector at t. */
export function derivativeAt(coefficients: AxisCoefficients, t: number, k = 1): number[] {
  requireFinite(t, 't');
  return coefficients.map((p) => {
    let q = [...p];
    for (let j = 0; j < k; j++) q = derivativeFloat(q);
    return evalPoly(q, t);
  });
}

/**
 * Curvature at t: signed in 2D ((x′y″ − y′x″)/|v|³, positive turning left), unsigned in 3D
 * (|v × a|/|v|³). Zero where the velocity vanishes, where curvature is undefined.
 */
export function curvatureAt(coefficients: AxisCoefficients, t: number): number {
  const v = derivativeAt(coefficients, t, 1);
  const a = derivativeAt(coefficients, t, 2);
  const speed = Math.hypot(...v);
  if (speed === 0) return 0;
  if (v.length === 2) return (v[0]! * a[1]! - v[1]! * a[0]!) / speed ** 3;
  const [vx = 0, vy = 0, vz = 0] = v;
  const [ax = 0, ay = 0, az = 0] = a;
  return Math.hypot(vy * az - vz * ay, vz * ax - vx * az, vx * ay - vy * ax) / speed ** 3;
}

// Five-point Gauss–Legendre nodes and weights on [−1, 1].
const GL_NODES = [0, -0.5384693101056831, 0.5384693101056831, -0.906179845938664, 0.906179845938664];
const GL_WEIGHTS = [0.5688888888888889, 0.47862867049936647, 0.47862867049936647, 0.23692688505618908, 0.23692688505618908];

/** Arc length ∫|X′(t)| dt by composite Gauss–Legendre (exact for speed of degree ≤ 9 per piece). */
export function arcLength(coefficients: AxisCoefficients, t0 = 0, t1 = 1, pieces = 8): number {
  const derivs = coefficients.map((p) => derivativeFloat([...p]));
  let total = 0;
  const h = (t1 - t0) / pieces;
  for (let s = 0; s < pieces; s++) {
    const mid = t0 + h * (s + 0.5);
    for (let i = 0; i < GL_NODES.length; i++) {
      const t = mid + (h / 2) * GL_NODES[i]!;
      total += GL_WEIGHTS[i]! * (h / 2) * Math.hypot(...derivs.map((d) => evalPoly(d, t)));
    }
  }
  return total;
}

/**
 * Applies x ↦ A·x + b to a polynomial curve's coefficients: the linear part acts on every
 * power of t, the translation only on the constant term. Same curve as transforming each point.
 */
export function transformCoefficients(coefficients: AxisCoefficients, map: AffineMap): number[][] {
  const degree = coefficients[0]!.length - 1;
  return map.linear.map((row, i) =>
    Array.from({ length: degree + 1 }, (_, j) =>
      row.reduce((acc, a, k) => acc + a * coefficients[k]![j]!, j === degree ? map.translation[i]! : 0),
    ),
  );
}
