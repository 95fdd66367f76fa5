import { SplineError } from './errors';

/**
 * Exact rational numbers on BigInt. Everything a student reads in a matrix or an equation
 * goes through this type, so `-1/2` never turns into `-0.49999999`. BigInt keeps repeated
 * products (Gaussian elimination, Lagrange products over many nodes) from overflowing, which
 * a fixed-width numerator/denominator pair would not; the type is small enough to own.
 */
export class Rational {
  readonly num: bigint;
  readonly den: bigint;

  private constructor(num: bigint, den: bigint) {
    this.num = num;
    this.den = den;
  }

  static of(num: bigint, den: bigint = 1n): Rational {
    if (den === 0n) throw new SplineError('bad-argument', 'Division by zero.');
    if (den < 0n) {
      num = -num;
      den = -den;
    }
    const g = gcd(num < 0n ? -num : num, den);
    return new Rational(num / g, den / g);
  }

  add(o: Rational): Rational {
    return Rational.of(this.num * o.den + o.num * this.den, this.den * o.den);
  }
  sub(o: Rational): Rational {
    return Rational.of(this.num * o.den - o.num * this.den, this.den * o.den);
  }
  mul(o: Rational): Rational {
    return Rational.of(this.num * o.num, this.den * o.den);
  }
  div(o: Rational): Rational {
    if (o.num === 0n) throw new SplineError('bad-argument', 'Division by zero.');
    return Rational.of(this.num * o.den, this.den * o.num);
  }
  neg(): Rational {
    return new Rational(-this.num, this.den);
  }
  isZero(): boolean {
    return this.num === 0n;
  }
  isInteger(): boolean {
    return this.den === 1n;
  }
  sign(): -1 | 0 | 1 {
    return this.num === 0n ? 0 : this.num < 0n ? -1 : 1;
  }
  equals(o: Rational): boolean {
    return this.num === o.num && this.den === o.den;
  }
  compare(o: Rational): number {
    const d = this.num * o.den - o.num * this.den;
    return d === 0n ? 0 : d < 0n ? -1 : 1;
  }
  toNumber(): number {
    const n = Number(this.num);
    const d = Number(this.den);
    if (Math.abs(n) < 2 ** 53 && d < 2 ** 53) return n / d;
    // Big parts would overflow to Infinity or lose the quotient: divide with 64 bits to spare.
    const shift = bitLength(this.den) - bitLength(this.num < 0n ? -this.num : this.num) + 64;
    const q = shift >= 0 ? (this.num << BigInt(shift)) / this.den : this.num / this.den;
    const exponent = shift >= 0 ? -shift : 0;
    return Number(q) * 2 ** Math.ceil(exponent / 2) * 2 ** Math.floor(exponent / 2);
  }
  /** `"3"`, `"-1/2"`. */
  toString(): string {
    return this.den === 1n ? this.num.toString() : `${this.num}/${this.den}`;
  }
  /**
   * The exact decimal, `"-0.25"`, `"4.6225"`; null when it never ends (a denominator with a
   * prime other than 2 or 5, as for 1/3).
   */
  toDecimal(): string | null {
    let twos = 0;
    let fives = 0;
    let rest = this.den;
    while (rest % 2n === 0n) [rest, twos] = [rest / 2n, twos + 1];
    while (rest % 5n === 0n) [rest, fives] = [rest / 5n, fives + 1];
    if (rest !== 1n) return null;
    const places = Math.max(twos, fives);
    const abs = this.num < 0n ? -this.num : this.num;
    const digits = ((abs * 10n ** BigInt(places)) / this.den).toString().padStart(places + 1, '0');
    const whole = digits.slice(0, digits.length - places);
    const fraction = places ? `.${digits.slice(digits.length - places)}` : '';
    return `${this.num < 0n ? '-' : ''}${whole}${fraction}`;
  }
  /** `"3"`, `"-\frac{1}{2}"`. */
  toTeX(): string {
    if (this.den === 1n) return this.num.toString();
    const sign = this.num < 0n ? '-' : '';
    const n = this.num < 0n ? -this.num : this.num;
    return `${sign}\\frac{${n}}{${this.den}}`;
  }
}

function bitLength(n: bigint): number {
  return n === 0n ? 0 : n.toString(2).length;
}

function gcd(a: bigint, b: bigint): bigint {
  while (b !== 0n) [a, b] = [b, a % b];
  return a === 0n ? 1n : a;
}

/** The least common denominator of some rationals: each of them times it is a whole number. */
export function commonDenominator(values: readonly Rational[]): bigint {
  return values.reduce((l, v) => (l / gcd(l, v.den)) * v.den, 1n);
}

/**
 * The largest positive rational that divides each value a whole number of times: 1/6 for
 * (1/6, 2/3, 1/6), 1/2 for (−1/2, 0, 1/2), 3 for (−3, 3); 1 when every value is zero.
 */
export function greatestCommonFactor(values: readonly Rational[]): Rational {
  const nonzero = values.filter((v) => v.num !== 0n);
  if (nonzero.length === 0) return ONE;
  const den = commonDenominator(nonzero);
  const num = nonzero.reduce((g, v) => gcd(g, (v.num < 0n ? -v.num : v.num) * (den / v.den)), 0n);
  return Rational.of(num, den);
}

export const ZERO = Rational.of(0n);
export const ONE = Rational.of(1n);

export type RationalLike = Rational | number | string | bigint;

const DECIMAL = /^([+-]?)(\d*)(?:\.(\d*))?(?:[eE]([+-]?\d+))?$/;
const FRACTION = /^([+-]?\d+)\s*\/\s*([+-]?\d+)$/;

/**
 * Reads a number the way a student means it: `0.1` is 1/10 (from its shortest decimal
 * spelling, not its binary value), `"-1/2"`, `".5"`, `"1e-3"`.
 */
export function rational(value: RationalLike): Rational {
  if (value instanceof Rational) return value;
  if (typeof value === 'bigint') return Rational.of(value);
  if (typeof value === 'number') {
    if (!Number.isFinite(value)) {
      throw new SplineError('non-finite', `Expected a finite number, got ${String(value)}.`);
    }
    return parseDecimal(String(value)) ?? fail(String(value));
  }
  const text = value.trim().replace(/\u2212/g, '-');
  const frac = FRACTION.exec(text);
  if (frac) {
    const den = BigInt(frac[2]!);
    if (den === 0n) throw new SplineError('bad-argument', `"${value}" divides by zero.`);
    return Rational.of(BigInt(frac[1]!), den);
  }
  return parseDecimal(text) ?? fail(value);
}

function fail(text: string): never {
  throw new SplineError('bad-argument', `"${text}" is not a number (try 3, -1/2 or 0.5).`);
}

function parseDecimal(text: string): Rational | null {
  const m = DECIMAL.exec(text);
  if (!m) return null;
  const [, sign, whole = '', fracPart = '', exp = '0'] = m;
  if (whole === '' && fracPart === '') return null;
  const digits = BigInt((whole + fracPart) || '0');
  const scale = Number(exp) - fracPart.length;
  if (Math.abs(scale) > 400) return null;
  const magnitude =
    scale >= 0 ? Rational.of(digits * 10n ** BigInt(scale)) : Rational.of(digits, 10n ** BigInt(-scale));
  return sign === '-' ? magnitude.neg() : magnitude;
}

/**
 * The simplest fraction within `relativeTolerance` of x (continued fractions, denominators up
 * to `maxDenominator`), or null. Lets a typed 1/3, stored as a double, read back as 1/3.
 */
export function nearestSimpleFraction(x: number, maxDenominator = 1000, relativeTolerance = 1e-12): Rational | null {
  if (!Number.isFinite(x)) return null;
  const tol = relativeTolerance * Math.max(1, Math.abs(x));
  let [h0, h1, k0, k1] = [0, 1, 1, 0];
  let rest = x;
  for (let i = 0; i < 40; i++) {
    const a = Math.floor(rest);
    [h0, h1] = [h1, a * h1 + h0];
    [k0, k1] = [k1, a * k1 + k0];
    if (k1 > maxDenominator) return null;
    if (Math.abs(x - h1 / k1) <= tol) return Rational.of(BigInt(h1), BigInt(k1));
    const frac = rest - a;
    if (frac === 0) return null;
    rest = 1 / frac;
  }
  return null;
}
