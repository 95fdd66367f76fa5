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

/**
 * Torsion at t: how fast the curve twists out of the plane of x′ and x″,
 * τ = (x′ × x″) · x‴ / |x′ × x″|². A curve lies in one plane exactly when τ is 0 wherever it
 * bends; 2D data counts as z = 0. Returns 0 where x′ × x″ vanishes (a straight stretch, or a
 * stop), where torsion is undefined.
 */
export function torsionAt(coefficients: AxisCoefficients, t: number): number {
  const in3D = (d: number[]) => [d[0] ?? 0, d[1] ?? 0, d[2] ?? 0];
  const [v, a, j] = [1, 2, 3].map((k) => in3D(derivativeAt(coefficients, t, k))) as [number[], number[], number[]];
  const dot = (u: number[], w: number[]) => u[0]! * w[0]! + u[1]! * w[1]! + u[2]! * w[2]!;
  const cross = [v[1]! * a[2]! - v[2]! * a[1]!, v[2]! * a[0]! - v[0]! * a[2]!, v[0]! * a[1]! - v[1]! * a[0]!];
  const crossSquared = dot(cross, cross);
  // Relative test: rounding leaves a tiny cross product on a straight line, and dividing by it is noise.
  if (crossSquared === 0 || crossSquared <= 1e-24 * dot(v, v) * dot(a, a)) return 0;
  return dot(cross, j) / crossSquared;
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
