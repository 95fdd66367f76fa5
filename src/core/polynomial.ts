import { ONE, Rational, ZERO, rational, type RationalLike } from './rational';

/**
 * Polynomials as coefficient arrays, highest degree first, as the lecture writes
 * X(t) = a t³ + b t² + c t + d  ↔  [a, b, c, d].
 * `ExactPoly` (Rational) is what students read; `number[]` is for sampling and plotting.
 */
export type ExactPoly = readonly Rational[];

export function exactPoly(coeffs: readonly RationalLike[]): Rational[] {
  return coeffs.map(rational);
}

/** Pads (or strips leading zeros) to exactly `length` entries; used for fixed-size cubics. */
export function padPoly(p: ExactPoly, length: number): Rational[] {
  const trimmed = trimPoly(p);
  if (trimmed.length > length) throw new RangeError(`degree ${trimmed.length - 1} exceeds ${length - 1}`);
  return [...Array<Rational>(length - trimmed.length).fill(ZERO), ...trimmed];
}

export function trimPoly(p: ExactPoly): Rational[] {
  const first = p.findIndex((c) => !c.isZero());
  return first < 0 ? [ZERO] : p.slice(first);
}

export function degree(p: ExactPoly): number {
  return trimPoly(p).length - 1;
}

export function addPoly(p: ExactPoly, q: ExactPoly): Rational[] {
  const n = Math.max(p.length, q.length);
  const pp = padTo(p, n);
  const qq = padTo(q, n);
  return trimPoly(pp.map((c, i) => c.add(qq[i]!)));
}

function padTo(p: ExactPoly, n: number): Rational[] {
  return [...Array<Rational>(n - p.length).fill(ZERO), ...p];
}

export function scalePoly(p: ExactPoly, k: Rational): Rational[] {
  return trimPoly(p.map((c) => c.mul(k)));
}

export function mulPoly(p: ExactPoly, q: ExactPoly): Rational[] {
  const out = Array<Rational>(p.length + q.length - 1).fill(ZERO);
  p.forEach((a, i) => q.forEach((b, j) => (out[i + j] = out[i + j]!.add(a.mul(b)))));
  return trimPoly(out);
}

export function derivativePoly(p: ExactPoly): Rational[] {
  const n = p.length - 1;
  if (n <= 0) return [ZERO];
  return trimPoly(p.slice(0, n).map((c, i) => c.mul(Rational.of(BigInt(n - i)))));
}

export function evalPolyExact(p: ExactPoly, t: Rational): Rational {
  return p.reduce((acc, c) => acc.mul(t).add(c), ZERO);
}

/** Horner's rule in floating point, for sampling. */
export function evalPoly(p: ArrayLike<number>, t: number): number {
  let acc = 0;
  for (let i = 0; i < p.length; i++) acc = acc * t + p[i]!;
  return acc;
}

export function derivativeFloat(p: readonly number[]): number[] {
  const n = p.length - 1;
  return n <= 0 ? [0] : p.slice(0, n).map((c, i) => c * (n - i));
}

/** Coefficients of q(s) = p(t0 + (t1 − t0)·s): the same polynomial on a parameter rescaled to [0, 1]. */
export function rescalePoly(p: readonly number[], t0: number, t1: number): number[] {
  const h = t1 - t0;
  let q = [0];
  for (const c of p) {
    // q ← q·(t0 + h·s) + c
    const next = [...q.map((x) => x * h), 0];
    q.forEach((x, i) => (next[i + 1]! += x * t0));
    next[next.length - 1]! += c;
    q = next;
  }
  return q.slice(q.length - p.length);
}

export function toFloatPoly(p: ExactPoly): number[] {
  return p.map((c) => c.toNumber());
}

/** (t − r) as an exact polynomial. */
export function linearFactor(r: Rational): Rational[] {
  return [ONE, r.neg()];
}

interface TermStyle {
  coefficient(abs: Rational): string;
  monomial(variable: string, power: number): string;
}

/** How a coefficient that is not whole is written: `\frac{9}{4}`, or `2.25` when its decimal ends (a fraction otherwise). */
export type NumberStyle = 'fractions' | 'decimals';

/** Its decimal when the style asks for decimals and the decimal ends; null otherwise. */
const decimalIn = (r: Rational, numbers: NumberStyle): string | null => (numbers === 'decimals' ? r.toDecimal() : null);

/** A rational in TeX: `\frac{9}{4}`, or `2.25` with decimals when its decimal ends. */
export function numberTeX(r: Rational, numbers: NumberStyle = 'fractions'): string {
  return decimalIn(r, numbers) ?? r.toTeX();
}

const texStyle = (numbers: NumberStyle): TermStyle => ({
  coefficient: (abs) => numberTeX(abs, numbers),
  monomial: (v, p) => (p === 1 ? v : `${v}^{${p}}`),
});

const textStyle = (numbers: NumberStyle): TermStyle => ({
  coefficient: (abs) => (abs.isInteger() ? abs.toString() : (decimalIn(abs, numbers) ?? `${abs} `)),
  monomial: (v, p) => (p === 1 ? v : `${v}^${p}`),
});

/** The polynomial's nonzero terms, highest power first, each after the first with its sign. */
function polyTerms(p: ExactPoly, variable: string, style: TermStyle): string[] {
  const n = p.length - 1;
  const terms: string[] = [];
  p.forEach((c, i) => {
    if (c.isZero()) return;
    const power = n - i;
    const abs = c.sign() < 0 ? c.neg() : c;
    const monomial = power === 0 ? '' : style.monomial(variable, power);
    const coefficient =
      monomial === '' ? style.coefficient(abs).trim() : abs.equals(ONE) ? '' : style.coefficient(abs);
    const body = coefficient + monomial;
    const sign = c.sign() < 0 ? '-' : '+';
    terms.push(terms.length === 0 ? (sign === '-' ? `-${body}` : body) : `${sign} ${body}`);
  });
  return terms.length === 0 ? ['0'] : terms;
}

function formatPoly(p: ExactPoly, variable: string, style: TermStyle): string {
  return polyTerms(p, variable, style).join(' ');
}

/**
 * TeX such as `3t^{3} - 5t^{2} + t + 3` or `\frac{1}{2}t^{2} - \frac{1}{2}t + 1`
 * (`0.5t^{2} - 0.5t + 1` with decimals); zero terms are left out and unit coefficients are not written.
 */
export function polyToTeX(p: ExactPoly, variable = 't', numbers: NumberStyle = 'fractions'): string {
  return formatPoly(p, variable, texStyle(numbers));
}

/**
 * polyToTeX's terms, for setting a long polynomial on more than one line: `['3t^{3}', '- 5t^{2}',
 * '+ t', '+ 3']`, each after the first with its sign (`['0']` for the zero polynomial).
 */
export function polyTermsTeX(p: ExactPoly, variable = 't', numbers: NumberStyle = 'fractions'): string[] {
  return polyTerms(p, variable, texStyle(numbers));
}

/** Plain-text form for screen readers and text alternatives: `3t^3 - 5t^2 + t + 3`. */
export function polyToText(p: ExactPoly, variable = 't', numbers: NumberStyle = 'fractions'): string {
  return formatPoly(p, variable, textStyle(numbers));
}
