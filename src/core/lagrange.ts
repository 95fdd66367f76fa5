import { SplineError, requireFiniteAll } from './errors';
import { linearFactor, mulPoly, padPoly, scalePoly } from './polynomial';
import { ONE, Rational, commonDenominator, rational, type RationalLike } from './rational';

/**
 * Lagrange interpolation: the lowest-degree polynomial through n values at n distinct nodes.
 * The lecture's nodes are 0, 1, …, n−1; any distinct nodes work.
 */
export function defaultNodes(n: number): number[] {
  return Array.from({ length: n }, (_, i) => i);
}

function checkNodes(nodes: readonly Rational[]): void {
  nodes.forEach((a, i) =>
    nodes.forEach((b, j) => {
      if (j > i && a.equals(b)) {
        throw new SplineError('repeated-node', `Nodes ${i + 1} and ${j + 1} are both t = ${a}; each point needs its own t.`);
      }
    }),
  );
}

/** A basis over one whole denominator: Lᵢ(t) = Σₖ numerators[i][k] · tⁿ⁻¹⁻ᵏ / denominator. */
interface WholeBasis {
  numerators: bigint[][];
  denominator: bigint;
}

const basisCache = new Map<string, { basis: Rational[][]; whole: WholeBasis }>();
const BASIS_CACHE_SIZE = 32;

/** The basis for a node set, exact and over one denominator, memoised: a drag changes values, never nodes, and 25 nodes cost tens of ms. */
function cachedBasis(nodes: readonly RationalLike[]): { basis: Rational[][]; whole: WholeBasis } {
  const ts = nodes.map(rational);
  const key = ts.join(',');
  const cached = basisCache.get(key);
  if (cached) return cached;
  const basis = buildBasis(ts);
  const denominator = commonDenominator(basis.flat());
  const entry = { basis, whole: { numerators: basis.map((p) => p.map((c) => c.num * (denominator / c.den))), denominator } };
  if (basisCache.size >= BASIS_CACHE_SIZE) basisCache.delete(basisCache.keys().next().value!);
  basisCache.set(key, entry);
  return entry;
}

/**
 * Lᵢ(t) = Πⱼ≠ᵢ (t − tⱼ)/(tᵢ − tⱼ): 1 at node i, 0 at every other node (the lecture's steps).
 */
export function lagrangeBasisExact(nodes: readonly RationalLike[]): Rational[][] {
  return cachedBasis(nodes).basis.map((p) => [...p]);
}

function buildBasis(ts: Rational[]): Rational[][] {
  if (ts.length === 0) throw new SplineError('wrong-length', 'Interpolation needs at least one point.');
  checkNodes(ts);
  return ts.map((ti, i) => {
    let numerator: Rational[] = [ONE];
    let denominator = ONE;
    ts.forEach((tj, j) => {
      if (j === i) return;
      numerator = mulPoly(numerator, linearFactor(tj));
      denominator = denominator.mul(ti.sub(tj));
    });
    return padPoly(scalePoly(numerator, ONE.div(denominator)), ts.length);
  });
}

/** Σ valueᵢ·Lᵢ(t), exactly; coefficients highest first, n of them for n points. */
export function lagrangeExact(values: readonly RationalLike[], nodes?: readonly RationalLike[]): Rational[] {
  const ns = nodes ?? defaultNodes(values.length);
  if (ns.length !== values.length) {
    throw new SplineError('wrong-length', `There are ${values.length} values but ${ns.length} nodes; give one t per value.`);
  }
  // Σ vᵢ·Lᵢ in whole numbers over one denominator: one reduction per coefficient, not one per product and sum.
  const { numerators, denominator } = cachedBasis(ns).whole;
  const vs = values.map(rational);
  const scale = commonDenominator(vs);
  const weights = vs.map((v) => v.num * (scale / v.den));
  return numerators[0]!.map((_, k) => Rational.of(weights.reduce((sum, w, i) => sum + w * numerators[i]![k]!, 0n), scale * denominator));
}

export function lagrangeCoefficients(values: readonly number[], nodes?: readonly number[]): number[] {
  requireFiniteAll(values, 'values');
  if (nodes) requireFiniteAll(nodes, 'nodes');
  return lagrangeExact(values, nodes).map((c) => c.toNumber());
}

/**
 * Barycentric weights wᵢ = 1/Πⱼ≠ᵢ(tᵢ − tⱼ), for evaluation that stays accurate with many
 * nodes where expanded coefficients lose every digit.
 */
export function barycentricWeights(nodes: readonly number[]): number[] {
  requireFiniteAll(nodes, 'nodes');
  checkNodes(nodes.map(rational));
  return nodes.map((ti, i) => 1 / nodes.reduce((acc, tj, j) => (j === i ? acc : acc * (ti - tj)), 1));
}

export function barycentricEval(nodes: readonly number[], values: readonly number[], weights: readonly number[], t: number): number {
  let num = 0;
  let den = 0;
  for (let i = 0; i < nodes.length; i++) {
    const d = t - nodes[i]!;
    // At (or within rounding of) a node the formula is 0/0; the value there is the answer.
    if (Math.abs(d) <= 1e-14 * (1 + Math.abs(t))) return values[i]!;
    const w = weights[i]! / d;
    num += w * values[i]!;
    den += w;
  }
  return num / den;
}

/**
 * p′(t) of the barycentric interpolant, as stable as the value itself:
 * p′(t) = Σ rᵢ (p(t) − vᵢ)/(t − tᵢ) / Σ rᵢ with rᵢ = wᵢ/(t − tᵢ). At (or very near) node j,
 * where that is 0/0, it is Σᵢ≠ⱼ (wᵢ/wⱼ)(vᵢ − vⱼ)/(tⱼ − tᵢ).
 */
export function barycentricDerivative(nodes: readonly number[], values: readonly number[], weights: readonly number[], t: number): number {
  for (let j = 0; j < nodes.length; j++) {
    if (Math.abs(t - nodes[j]!) > 1e-9 * (1 + Math.abs(t))) continue;
    let slope = 0;
    for (let i = 0; i < nodes.length; i++) {
      if (i !== j) slope += ((weights[i]! / weights[j]!) * (values[i]! - values[j]!)) / (nodes[j]! - nodes[i]!);
    }
    return slope;
  }
  const p = barycentricEval(nodes, values, weights, t);
  let num = 0;
  let den = 0;
  for (let i = 0; i < nodes.length; i++) {
    const d = t - nodes[i]!;
    const r = weights[i]! / d;
    num += (r * (p - values[i]!)) / d;
    den += r;
  }
  return num / den;
}

/**
 * Lebesgue-style growth measure: max over t in the node range of Σ|Lᵢ(t)|. Large values
 * mean small changes in the points make large wiggles (ill-conditioned interpolation).
 */
export function lebesgueConstant(nodes: readonly number[], samples = 200): number {
  const weights = barycentricWeights(nodes);
  const lo = Math.min(...nodes);
  const hi = Math.max(...nodes);
  let max = 1;
  for (let s = 0; s <= samples; s++) {
    const t = lo + ((hi - lo) * s) / samples;
    let num = 0;
    let den = 0;
    let hit = false;
    for (let i = 0; i < nodes.length; i++) {
      const d = t - nodes[i]!;
      if (d === 0) { hit = true; break; }
      num += Math.abs(weights[i]! / d);
      den += weights[i]! / d;
    }
    if (!hit) max = Math.max(max, num / Math.abs(den));
  }
  return max;
}
