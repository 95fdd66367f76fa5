import { SplineError, requireFinite } from './errors';
import { binomial } from './bezier';
import { derivativeFloat } from './polynomial';
import { sampleCubic, type AxisCoefficients } from './sampling';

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

/** A bound on the size of the curve's second derivative (its acceleration) over [0, 1]. */
function accelerationBound(coefficients: AxisCoefficients): number {
  return Math.hypot(...coefficients.map((axis) => boundOnUnit(derivativeFloat(derivativeFloat(axis)))));
}

/**
 * Uniform samples, t = 0 … 1, of a polynomial curve of any degree, interleaved as sampleCubic
 * gives them, few enough to write out and enough that the polyline through them strays from
 * the curve by at most `tolerance`: a chord over a parameter share h strays by at most
 * max|p″|·h²/8, so the share is chosen from that bound. A straight line takes one chord. At
 * most `maxChords` (then the bound may exceed the tolerance: only for curves too wild to draw).
 *
 * A renderer could draw a cubic natively from its Bézier points, but in a browser that path
 * data is a style property: writing it restyles the page, where a polyline's points do not.
 */
export function polylineSamples(coefficients: AxisCoefficients, tolerance: number, maxChords = 1024): Float64Array {
  requireFinite(tolerance, 'tolerance');
  if (tolerance <= 0) throw new SplineError('bad-argument', `The tolerance must be above 0; got ${tolerance}.`);
  if (!Number.isInteger(maxChords) || maxChords < 1) throw new SplineError('bad-argument', `The most chords allowed must be a whole number of at least 1; got ${maxChords}.`);
  if (coefficients.length === 0) throw new SplineError('wrong-length', 'A curve needs at least one coordinate.');
  const needed = Math.ceil(Math.sqrt(accelerationBound(coefficients) / (8 * tolerance)));
  const chords = Math.min(Math.max(1, Number.isFinite(needed) ? needed : maxChords), maxChords);
  return sampleCubic(coefficients, chords + 1);
}
