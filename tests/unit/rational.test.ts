import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { Rational, greatestCommonFactor, nearestSimpleFraction, rescalePoly, evalPoly, addPoly, derivativePoly, evalPolyExact, mulPoly, polyToTeX, polyToText, rational, exactPoly, determinant, exactMatrix, inverse, matMul, identity, gaussJordan } from '../../src/core';

fc.configureGlobal({ seed: 20261214, numRuns: 200 });

const small = fc.integer({ min: -1000, max: 1000 });
const q = fc.tuple(small, fc.integer({ min: 1, max: 1000 })).map(([n, d]) => Rational.of(BigInt(n), BigInt(d)));
const poly = fc.array(q, { minLength: 1, maxLength: 5 });

describe('rationals', () => {
  it('toNumber is the nearest double, even for huge parts', () => {
    fc.assert(
      fc.property(fc.double({ noNaN: true, noDefaultInfinity: true }), (x) => {
        expect(rational(x).toNumber()).toBe(x === 0 ? 0 : x);
      }),
    );
  });
  it('field laws hold exactly', () => {
    fc.assert(
      fc.property(q, q, q, (a, b, c) => {
        expect(a.add(b).mul(c).equals(a.mul(c).add(b.mul(c)))).toBe(true);
        if (!b.isZero()) expect(a.div(b).mul(b).equals(a)).toBe(true);
        expect(a.sub(a).isZero()).toBe(true);
      }),
    );
  });
  it('a double that is a simple fraction reads back as that fraction', () => {
    fc.assert(
      fc.property(fc.integer({ min: -5000, max: 5000 }), fc.integer({ min: 1, max: 1000 }), (n, d) => {
        expect(nearestSimpleFraction(n / d)?.equals(Rational.of(BigInt(n), BigInt(d)))).toBe(true);
      }),
    );
    expect(nearestSimpleFraction(Math.PI)).toBeNull();
    expect(nearestSimpleFraction(0.1 + 0.2)?.toString()).toBe('3/10');
  });

  it('the greatest common factor leaves whole numbers with no common divisor', () => {
    fc.assert(
      fc.property(fc.array(q, { minLength: 1, maxLength: 6 }), (values) => {
        const f = greatestCommonFactor(values);
        expect(f.num > 0n).toBe(true);
        const scaled = values.map((v) => v.div(f));
        for (const x of scaled) expect(x.den).toBe(1n);
        const whole = scaled.map((x) => (x.num < 0n ? -x.num : x.num)).filter((n) => n !== 0n);
        // Largest: no prime of the whole numbers' gcd is left over (gcd of the scaled values is 1).
        const g = whole.reduce((a, b) => { while (b) [a, b] = [b, a % b]; return a; }, 0n);
        expect(whole.length === 0 ? f.equals(Rational.of(1n)) : g === 1n).toBe(true);
      }),
    );
    expect(greatestCommonFactor(['1/6', '2/3', '1/6', '0'].map(rational)).toString()).toBe('1/6');
    expect(greatestCommonFactor(['-1/2', '0', '1/2', '0'].map(rational)).toString()).toBe('1/2');
    expect(greatestCommonFactor(['-3', '3'].map(rational)).toString()).toBe('3');
    expect(greatestCommonFactor(['0', '0'].map(rational)).toString()).toBe('1');
  });

  it('round-trips through its string', () => {
    fc.assert(fc.property(q, (a) => rational(a.toString()).equals(a)));
  });

  it('writes its decimal exactly when it ends, and only then', () => {
    const ending = fc.tuple(fc.bigInt({ min: -(10n ** 12n), max: 10n ** 12n }), fc.nat(12), fc.nat(12)).map(([n, twos, fives]) => Rational.of(n, 2n ** BigInt(twos) * 5n ** BigInt(fives)));
    fc.assert(
      fc.property(ending, (a) => {
        const decimal = a.toDecimal()!;
        expect(decimal).toMatch(/^-?\d+(\.\d*[1-9])?$/);
        expect(rational(decimal).equals(a)).toBe(true);
      }),
    );
    // Adding 1/p for a prime p other than 2 and 5 leaves p in the denominator: no decimal ends.
    fc.assert(fc.property(ending, fc.constantFrom(3n, 7n, 11n, 13n), (a, p) => a.add(Rational.of(1n, p)).toDecimal() === null));
    expect(rational('2.15').mul(rational('2.15')).toDecimal()).toBe('4.6225');
    expect(Rational.of(-1n, 40n).toDecimal()).toBe('-0.025');
    expect(Rational.of(1n, 3n).toDecimal()).toBeNull();
  });
});

describe('polynomials', () => {
  it('sum and product evaluate pointwise; derivative obeys the product rule', () => {
    fc.assert(
      fc.property(poly, poly, q, (p, r, t) => {
        expect(evalPolyExact(addPoly(p, r), t).equals(evalPolyExact(p, t).add(evalPolyExact(r, t)))).toBe(true);
        expect(evalPolyExact(mulPoly(p, r), t).equals(evalPolyExact(p, t).mul(evalPolyExact(r, t)))).toBe(true);
        const lhs = derivativePoly(mulPoly(p, r));
        const rhs = addPoly(mulPoly(derivativePoly(p), r), mulPoly(p, derivativePoly(r)));
        expect(evalPolyExact(lhs, t).equals(evalPolyExact(rhs, t))).toBe(true);
      }),
    );
  });
  it('rescaling the parameter keeps the values: q(s) = p(t0 + (t1 − t0)s)', () => {
    fc.assert(
      fc.property(fc.array(fc.integer({ min: -9, max: 9 }), { minLength: 1, maxLength: 7 }), fc.integer({ min: -3, max: 3 }), fc.integer({ min: 1, max: 5 }), fc.integer({ min: 0, max: 8 }), (p, t0, span, k) => {
        const s = k / 8;
        const q = rescalePoly(p, t0, t0 + span);
        expect(q.length).toBe(p.length);
        expect(evalPoly(q, s)).toBeCloseTo(evalPoly(p, t0 + span * s), 6);
      }),
    );
  });

  it('typesets with exact fractions', () => {
    expect(polyToTeX(exactPoly(['1/2', '-1/2', 1]))).toBe('\\frac{1}{2}t^{2} - \\frac{1}{2}t + 1');
    expect(polyToText(exactPoly(['1/2', '-1/2', 1]))).toBe('1/2 t^2 - 1/2 t + 1');
    expect(polyToTeX(exactPoly([0, 0, 0]))).toBe('0');
    expect(polyToTeX(exactPoly([-1, 0, 0, 0]))).toBe('-t^{3}');
    expect(polyToTeX(exactPoly(['1/2', '-1/3', 1]), 't', 'decimals')).toBe('0.5t^{2} - \\frac{1}{3}t + 1');
    expect(polyToText(exactPoly(['9/4', 0]), 't', 'decimals')).toBe('2.25t');
  });
});

describe('matrices', () => {
  const m4 = fc.array(fc.array(fc.integer({ min: -5, max: 5 }), { minLength: 4, maxLength: 4 }), { minLength: 4, maxLength: 4 });
  it('A·A⁻¹ = I whenever det A ≠ 0, and the recorded steps end at the inverse', () => {
    fc.assert(
      fc.property(m4, (rows) => {
        const a = exactMatrix(rows);
        fc.pre(!determinant(a).isZero());
        expect(matMul(a, inverse(a))).toEqual(identity(4));
        const { steps, solution } = gaussJordan(a, identity(4));
        const last = steps[steps.length - 1]!;
        expect(last.left).toEqual(identity(4));
        expect(last.right).toEqual(solution);
      }),
    );
  });
});
