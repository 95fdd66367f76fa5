import { requireFiniteAll } from './errors';

/** Per-axis coefficient vectors [a, b, c, d] (any degree, highest first) of one segment. */
export type Segment = readonly (readonly number[])[];

export interface JoinContinuity {
  /** Highest k with Cᵏ (value and first k derivatives equal); −1: the ends do not meet. */
  C: number;
  /** Highest k with Gᵏ (equal after a positive reparametrisation); −1: not even G⁰. */
  G: number;
  /** G¹ factor: b′(0) = α·a′(1) with α > 0. */
  alpha?: number;
  /** For each derivative order 0…3, the per-axis difference b⁽ᵏ⁾(0) − a⁽ᵏ⁾(1). */
  differences: number[][];
}

export const CONTINUITY_TOLERANCE = 1e-9;

/**
 * Value and derivatives up to `order` of each axis at t, by repeated synthetic division
 * (Taylor shift): the k-th remainder is p⁽ᵏ⁾(t)/k!. One copy per axis, since every join of
 * a spline is checked on every drag frame.
 */
function derivativesAt(segment: Segment, t: number, order: number): number[][] {
  const out = Array.from({ length: order + 1 }, () => Array<number>(segment.length).fill(0));
  segment.forEach((axis, k) => {
    const c = [...axis];
    const n = c.length - 1;
    let factorial = 1;
    for (let j = 0; j <= Math.min(order, n); j++) {
      for (let i = 1; i <= n - j; i++) c[i]! += c[i - 1]! * t;
      out[j]![k] = c[n - j]! * factorial;
      factorial *= j + 1;
    }
  });
  return out;
}

function close(u: readonly number[], v: readonly number[], tol: number, scale: number): boolean {
  return u.every((x, i) => Math.abs(x - v[i]!) <= tol * scale);
}

/**
 * Least-squares fit of target ≈ Σ cⱼ·basisⱼ over the axes; returns the coefficients and
 * whether the fit is exact within tolerance. Used for the chain-rule terms of Gᵏ.
 */
function fit(target: readonly number[], basis: readonly (readonly number[])[], tol: number, scale: number) {
  const n = basis.length;
  const gram = basis.map((u) => basis.map((v) => u.reduce((s, x, i) => s + x * v[i]!, 0)));
  const rhs = basis.map((u) => u.reduce((s, x, i) => s + x * target[i]!, 0));
  const c = solveSmall(gram, rhs) ?? Array<number>(n).fill(0);
  const residual = target.map((x, i) => x - basis.reduce((s, u, j) => s + c[j]! * u[i]!, 0));
  return { coefficients: c, exact: residual.every((r) => Math.abs(r) <= tol * scale) };
}

function solveSmall(a: number[][], b: number[]): number[] | null {
  const n = b.length;
  const m = a.map((row, i) => [...row, b[i]!]);
  for (let col = 0; col < n; col++) {
    let pivot = col;
    for (let r = col + 1; r < n; r++) if (Math.abs(m[r]![col]!) > Math.abs(m[pivot]![col]!)) pivot = r;
    if (Math.abs(m[pivot]![col]!) < 1e-300) return null;
    [m[col], m[pivot]] = [m[pivot]!, m[col]!];
    for (let r = 0; r < n; r++) {
      if (r === col) continue;
      const f = m[r]![col]! / m[col]![col]!;
      for (let j = col; j <= n; j++) m[r]![j]! -= f * m[col]![j]!;
    }
  }
  return m.map((row, i) => row[n]! / row[i]!);
}

/**
 * Continuity where segment a ends (t = 1) and segment b starts (t = 0).
 * Gᵏ uses the chain rule for a reparametrisation s(t) with s′ = α > 0:
 *   b′ = α a′,  b″ = α² a″ + β a′,  b‴ = α³ a‴ + 3αβ a″ + γ a′  (β, γ free).
 * The lecture's "derivatives proportional" is the first of these; for G² and up the extra
 * terms matter, or a join with matching curvature would be reported as broken.
 */
export function continuityAtJoin(a: Segment, b: Segment, tolerance = CONTINUITY_TOLERANCE): JoinContinuity {
  a.forEach((axis) => requireFiniteAll(axis, 'segment a'));
  b.forEach((axis) => requireFiniteAll(axis, 'segment b'));
  const da = derivativesAt(a, 1, 3);
  const db = derivativesAt(b, 0, 3);
  const scale = Math.max(1, ...da.flat().map(Math.abs), ...db.flat().map(Math.abs));
  const differences = db.map((v, k) => v.map((x, i) => x - da[k]![i]!));

  let C = -1;
  while (C < 3 && close(db[C + 1]!, da[C + 1]!, tolerance, scale)) C++;
  if (C < 0) return { C: -1, G: -1, differences };

  const [, a1, a2, a3] = da as [number[], number[], number[], number[]];
  const [, b1, b2, b3] = db as [number[], number[], number[], number[]];
  const isZero = (v: number[]) => v.every((x) => Math.abs(x) <= tolerance * scale);
  // A zero tangent has no direction: only equal derivatives (Cᵏ) count there.
  if (isZero(a1) || isZero(b1)) return { C, G: C, differences };

  let G = 0;
  let alpha: number | undefined;
  const f1 = fit(b1, [a1], tolerance, scale);
  const al = f1.coefficients[0]!;
  if (f1.exact && al > 0) {
    G = 1;
    alpha = al;
    const f2 = fit(b2.map((x, i) => x - al * al * a2[i]!), [a1], tolerance, scale);
    if (f2.exact) {
      G = 2;
      const beta = f2.coefficients[0]!;
      const target = b3.map((x, i) => x - al ** 3 * a3[i]! - 3 * al * beta * a2[i]!);
      if (fit(target, [a1], tolerance, scale).exact) G = 3;
    }
  }
  return { C, G: Math.max(G, C), differences, ...(alpha !== undefined ? { alpha } : {}) };
}
