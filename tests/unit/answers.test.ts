// Self-study exercises: reading typed answers exactly, and marking them the way a tutor would.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  ParseError,
  Rational,
  SplineError,
  basisMatrixExact,
  checkMatrix,
  checkPolynomial,
  checkVector,
  cubicFamily,
  mulPoly,
  parseNumber,
  parsePolynomial,
  parsePolynomialExact,
  rational,
  score,
  trimPoly,
  CUBIC_KINDS,
  type MatrixCheck,
} from '../../src/core';

fc.configureGlobal({ seed: 20261214, numRuns: 200 });
/** Timeout for the heavier properties: BigInt arithmetic is slow on a loaded CI machine. */
const SLOW = 60_000;

/** The ParseError a call throws (fails the test if it throws anything else, or nothing). */
const parseErrorOf = (f: () => unknown): ParseError => {
  try {
    f();
  } catch (e) {
    expect(e).toBeInstanceOf(ParseError);
    return e as ParseError;
  }
  throw new Error('expected a ParseError');
};

describe('parsePolynomial reads what students type', () => {
  const cases: [string, string[]][] = [
    ['3t^3 - 5t^2 + t + 3', ['3', '-5', '1', '3']],
    ['3*t^3-5 t^2+t+3', ['3', '-5', '1', '3']],
    ['  3 t ^ 3 - 5 t ^ 2 + t + 3  ', ['3', '-5', '1', '3']],
    ['1/2 t^2 - t/2 + 1', ['1/2', '-1/2', '1']],
    ['(t-1)(t-2)/2', ['1/2', '-3/2', '1']],
    ['0.5t', ['1/2', '0']],
    ['.25t^2', ['1/4', '0', '0']],
    ['2t', ['2', '0']],
    ['2(t+1)', ['2', '2']],
    ['(t+1)(t-1)', ['1', '0', '-1']],
    ['t t', ['1', '0', '0']],
    ['tt', ['1', '0', '0']],
    ['3t³ − 5t² + t + 3', ['3', '-5', '1', '3']],
    ['t³−t²+2', ['1', '-1', '0', '2']],
    ['−t', ['-1', '0']],
    ['t**3 - t**2', ['1', '-1', '0', '0']],
    ['-(-t)', ['1', '0']],
    ['+t - -1', ['1', '1']],
    ['((t + 1))^2', ['1', '2', '1']],
    ['(t+1)²(t-1)', ['1', '1', '-1', '-1']],
    ['2^3 t', ['8', '0']],
    ['t^2^2', ['1', '0', '0', '0', '0']],
    ['t^(1+1)', ['1', '0', '0']],
    ['(1/2)t^2', ['1/2', '0', '0']],
    ['t/2/3', ['1/6', '0']],
    ['3 · t × t', ['3', '0', '0']],
    ['1e-3t', ['1/1000', '0']],
    ['0', ['0']],
    ['t - t', ['0']],
    ['0t^3 + 2', ['2']],
    ['½t³ − ¾', ['1/2', '0', '0', '-3/4']],
  ];
  it.each(cases)('%s', (input, expected) => {
    expect(parsePolynomial(input)).toEqual(expected);
  });

  it('reads another variable when asked', () => {
    expect(parsePolynomial('s^2 - 2s', 's')).toEqual(['1', '-2', '0']);
    expect(parseErrorOf(() => parsePolynomial('t^2', 's')).message).toBe('"t" is not the variable; use s at character 1');
  });

  it('returns exact Rationals from parsePolynomialExact', () => {
    const p = parsePolynomialExact('t/3 + 0.1');
    expect(p.map((c) => c.toString())).toEqual(['1/3', '1/10']);
    expect(p[0]).toBeInstanceOf(Rational);
  });
});

describe('parse errors say what is wrong and where', () => {
  const cases: [string, string, number][] = [
    ['(t+1))', 'unexpected ")" at character 6', 6],
    ['3t^3 + t)', 'unexpected ")" at character 9', 9],
    ['2+', 'expected a number, t or "(" at character 3', 3],
    ['2+*3', 'unexpected "*" at character 3', 3],
    ['(t+1', 'missing ")" for "(" at character 1', 1],
    ['2((t+1)', 'missing ")" for "(" at character 2', 2],
    ['3t+x', '"x" is not the variable; use t at character 4', 4],
    ['sin t', '"sin" is not the variable; use t at character 1', 1],
    ['1/(t-1)', 'you can divide only by a number, not by an expression in t at character 2', 2],
    ['t/0', 'division by zero at character 3', 3],
    ['t^31', 'a power must be a whole number from 0 to 30 at character 3', 3],
    ['t^-1', 'a power must be a whole number from 0 to 30 at character 3', 3],
    ['t^(1/2)', 'a power must be a whole number from 0 to 30 at character 3', 3],
    ['t⁻¹', 'a power must be a whole number from 0 to 30 at character 2', 2],
    ['2^t', 'a power must be a whole number from 0 to 30 at character 3', 3],
    ['(t^10)^4', 'the degree would be over 30 at character 8', 8],
    ['t^20 t^20', 'the degree would be over 30 at character 6', 6],
    ['2 3', 'missing an operator between "2" and "3" at character 3', 3],
    ['t2', 'write the number before t (2t), or use ^ for a power (t^2) at character 2', 2],
    ['0,5t', '"," is not allowed; write decimals with a point, as in 0.5 at character 2', 2],
    ['1.2.3', 'a number has a second "." at character 4', 4],
    ['.', '"." must be part of a number, such as 0.5 or .5 at character 1', 1],
    ['y = t', '"y" is not the variable; use t at character 1', 1],
    ['t = 1', '"=" is not needed; type only the right-hand side at character 3', 3],
    ['[t+1]', '"[" is not allowed; use ( and ) for brackets at character 1', 1],
    ['t $ 1', '"$" is not allowed at character 3', 3],
    ['−−²', 'unexpected "²" at character 3', 3],
  ];
  it.each(cases)('%s', (input, message, column) => {
    const e = parseErrorOf(() => parsePolynomial(input));
    expect(e.message).toBe(message);
    expect(e.column).toBe(column);
    expect(e.detail).toBe(message.replace(/ at character \d+$/, ''));
  });

  it('is a typed SplineError', () => {
    const e = parseErrorOf(() => parsePolynomial('t +'));
    expect(e).toBeInstanceOf(SplineError);
    expect(e.code).toBe('bad-argument');
    expect(e.name).toBe('ParseError');
  });

  it('says so when the answer is empty', () => {
    for (const input of ['', '   ', '\t\n']) {
      const e = parseErrorOf(() => parsePolynomial(input));
      expect(e.message).toMatch(/^the answer is empty; enter a polynomial in t/);
      expect(e.column).toBe(1);
    }
  });

  it('counts the position in characters as the student sees them', () => {
    expect(parseErrorOf(() => parsePolynomial('t³ − x')).column).toBe(6);
  });
});

describe('parseNumber reads matrix and vector fields exactly', () => {
  it.each([
    ['-1/2', '-1/2'],
    ['0.5', '1/2'],
    ['.5', '1/2'],
    ['−3', '-3'],
    [' 3 / 6 ', '1/2'],
    ['1e-3', '1/1000'],
    ['(−1/2)', '-1/2'],
    ['3/2 - 1', '1/2'],
    ['+2', '2'],
  ])('%s', (input, value) => {
    expect(parseNumber(input).toString()).toBe(value);
  });

  it('rejects what is not a number, with its position', () => {
    expect(parseErrorOf(() => parseNumber('1//2')).message).toBe('unexpected "/" at character 3');
    expect(parseErrorOf(() => parseNumber('/2')).message).toBe('unexpected "/" at character 1');
    expect(parseErrorOf(() => parseNumber('1/')).message).toBe('expected a number at character 3');
    expect(parseErrorOf(() => parseNumber('t')).message).toBe(
      '"t" is not a number; enter a number such as 3, −1/2 or 0.5 at character 1',
    );
    expect(parseErrorOf(() => parseNumber('1/0')).message).toBe('division by zero at character 3');
    expect(parseErrorOf(() => parseNumber('')).message).toMatch(/^the entry is empty/);
  });
});

// ---------------------------------------------------------------------------------------------
// Random but equivalent spellings of a polynomial

const SUP = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
const sup = (n: number) => [...String(n)].map((d) => SUP[Number(d)]).join('');

/** Deterministic choices from a random tape, so one arbitrary drives a whole printer. */
class Chooser {
  private k = 0;
  constructor(private readonly tape: readonly number[]) {}
  pick<T>(xs: readonly T[]): T {
    const x = this.tape[this.k++ % this.tape.length]!;
    return xs[x % xs.length]!;
  }
  chance(): boolean {
    return this.pick([true, false]);
  }
}
const tape = fc.array(fc.nat(10_000), { minLength: 1, maxLength: 120 });

const decimalOf = (r: Rational): string | null => {
  // Only for denominators 1, 2, 4, 5, 8, 10, ... (n/d with d | 10^k for small k).
  for (let k = 0; k <= 3; k++) {
    const scaled = r.mul(Rational.of(10n ** BigInt(k)));
    if (scaled.isInteger()) {
      const n = scaled.num < 0n ? -scaled.num : scaled.num;
      const s = n.toString().padStart(k + 1, '0');
      return k === 0 ? s : `${s.slice(0, -k)}.${s.slice(-k)}`;
    }
  }
  return null;
};

function monomial(p: number, c: Chooser): string {
  if (p === 0) return '';
  if (p === 1) return 't';
  return c.pick([
    `t^${p}`,
    `t**${p}`,
    `t${sup(p)}`,
    `t^(${p})`,
    `t ^ ${p}`,
    Array<string>(p).fill('t').join(c.pick(['*', ' ', '', ' * ', '·'])),
  ]);
}

/** A positive coefficient times t^p, in one of many equivalent spellings. */
function termBody(abs: Rational, p: number, c: Chooser): string {
  const n = abs.num.toString();
  const d = abs.den.toString();
  const mono = monomial(p, c);
  const dec = decimalOf(abs);
  if (p === 0) {
    const forms = [abs.isInteger() ? n : `${n}/${d}`, `(${n}/${d})`, `${n}/${d}`, `${n} / ${d}`];
    if (dec !== null) forms.push(dec);
    return c.pick(forms);
  }
  const join = () => c.pick(['', ' ', '*', ' * ']);
  const forms: string[] = [];
  if (abs.isInteger()) forms.push(n === '1' ? c.pick(['', '1' + join()]) + mono : n + join() + mono);
  forms.push(`${n}/${d}${join()}${mono}`, `(${n}/${d})${join()}${mono}`);
  forms.push(`${n === '1' ? '' : n + join()}${mono}/${d}`);
  if (dec !== null) forms.push(dec + join() + mono);
  return c.pick(forms);
}

/** Prints coefficients (highest first) as a sum of terms in shuffled order with random spellings. */
function printSum(coeffs: readonly Rational[], c: Chooser): string {
  const n = coeffs.length - 1;
  const terms: { value: Rational; p: number }[] = [];
  coeffs.forEach((v, i) => {
    if (v.isZero()) return;
    const p = n - i;
    // Sometimes write one term as two: c t^p = (c - 1) t^p + t^p.
    const one = Rational.of(1n);
    if (c.pick([false, false, false, true]) && !v.equals(one)) {
      terms.push({ value: v.sub(one), p }, { value: one, p });
    } else terms.push({ value: v, p });
  });
  if (terms.length === 0) return c.pick(['0', 't - t', '0t^2', ' 0 ']);
  // Fisher–Yates from the tape.
  for (let i = terms.length - 1; i > 0; i--) {
    const j = c.pick([...Array(i + 1).keys()]);
    [terms[i], terms[j]] = [terms[j]!, terms[i]!];
  }
  let out = c.pick(['', ' ']);
  terms.forEach(({ value, p }, k) => {
    const negative = value.sign() < 0;
    const body = termBody(negative ? value.neg() : value, p, c);
    if (k === 0) out += negative ? c.pick(['-', '−', '- ']) : c.pick(['', '+', '+ ']);
    else out += negative ? c.pick([' - ', '-', ' − ', '−', ' + -', '+−']) : c.pick([' + ', '+', ' +', '+ ']);
    out += body;
  });
  return out + c.pick(['', ' ']);
}

/** k (t − r1)(t − r2)…, with k in front, or as a division at the end. */
function printFactored(k: Rational, roots: readonly number[], c: Chooser): string {
  const factors = roots.map((r) =>
    c.pick([
      `(t ${r < 0 ? '+' : '-'} ${Math.abs(r)})`,
      `(t-${r})`,
      `(${-r} + t)`,
      `(t${r < 0 ? '+' : '−'}${Math.abs(r)})`,
    ]),
  );
  const product = factors.join(c.pick(['', ' ', '*', ' * ']));
  const sign = k.sign() < 0 ? c.pick(['-', '−', '- ']) : '';
  const abs = k.sign() < 0 ? k.neg() : k;
  const n = abs.num.toString();
  const d = abs.den.toString();
  return (
    sign +
    c.pick([
      `${n}/${d}${c.pick(['', ' ', '*'])}${product}`,
      `(${n}/${d})${product}`,
      `${n === '1' ? '' : n}${product}/${d}`,
      `${n}${c.pick(['', '*'])}${product}${c.pick(['/', ' / '])}${d}`,
    ])
  );
}

const smallQ = fc
  .tuple(fc.integer({ min: -9, max: 9 }), fc.constantFrom(1, 1, 1, 2, 3, 4, 5, 6))
  .map(([n, d]) => Rational.of(BigInt(n), BigInt(d)));
const cubic = fc.array(smallQ, { minLength: 4, maxLength: 4 });
const strings = (p: readonly Rational[]) => p.map((x) => x.toString());

describe('checkPolynomial accepts every equivalent spelling', () => {
  it('sums of terms in any order and style', () => {
    fc.assert(
      fc.property(fc.array(smallQ, { minLength: 1, maxLength: 6 }), tape, (coeffs, t) => {
        const input = printSum(coeffs, new Chooser(t));
        const result = checkPolynomial(input, strings(coeffs));
        expect(result, input).toMatchObject({ correct: true });
        expect(parsePolynomial(input)).toEqual(strings(trimPoly(coeffs)));
      }),
      { numRuns: 300 },
    );
  }, SLOW);

  it('products of linear factors', () => {
    fc.assert(
      fc.property(
        smallQ.filter((k) => !k.isZero()),
        fc.array(fc.integer({ min: -5, max: 5 }), { minLength: 1, maxLength: 3 }),
        tape,
        (k, roots, t) => {
          const input = printFactored(k, roots, new Chooser(t));
          const expected = roots.reduce<Rational[]>((p, r) => mulPoly(p, [Rational.of(1n), Rational.of(BigInt(-r))]), [k]);
          expect(checkPolynomial(input, strings(expected)), input).toMatchObject({ correct: true });
        },
      ),
    );
  }, SLOW);

  it('the lecture’s answers', () => {
    expect(checkPolynomial('3t^3 - 5t^2 + t + 3', [3, -5, 1, 3])).toEqual({ correct: true, message: 'Correct.' });
    expect(checkPolynomial('t³ − t² + 2', [1, -1, 0, 2]).correct).toBe(true);
    // Leading zeros in the expected answer are fine.
    expect(checkPolynomial('t^2 + 1', [0, 1, 0, 1]).correct).toBe(true);
    expect(checkPolynomial('(t-1)(t-2)/2', ['1/2', '-3/2', 1]).correct).toBe(true);
  });
});

describe('checkPolynomial explains wrong answers', () => {
  const name = (p: number) => (p === 0 ? 'the constant term' : p === 1 ? 'the t coefficient' : `the t${sup(p)} coefficient`);

  it('changing one coefficient is caught, and the message names it', () => {
    fc.assert(
      fc.property(cubic, fc.nat(3), smallQ.filter((x) => !x.isZero()), tape, (coeffs, i, delta, t) => {
        const wrong = coeffs.map((x, k) => (k === i ? x.add(delta) : x));
        const input = printSum(wrong, new Chooser(t));
        const result = checkPolynomial(input, strings(coeffs));
        expect(result.correct, input).toBe(false);
        expect(result.message).toContain(name(3 - i));
        expect(result.wrongPowers).toEqual([3 - i]);
      }),
    );
  }, SLOW);

  it('says what the coefficient is and what it should be', () => {
    expect(checkPolynomial('3t^3 - 3t^2 + t + 3', [3, -5, 1, 3]).message).toBe(
      'Not quite: the t² coefficient is −3; it should be −5.',
    );
    const two = checkPolynomial('2t^3 - 5t^2 + t + 1', [3, -5, 1, 3]);
    expect(two.message).toContain('the t³ coefficient is 2; it should be 3');
    expect(two.message).toContain('the constant term is 1; it should be 3');
    expect(two.wrongPowers).toEqual([3, 0]);
    expect(checkPolynomial('t^4 + 3t^3 - 5t^2 + t + 3', [3, -5, 1, 3]).message).toContain(
      'the t⁴ coefficient is 1; it should be 0',
    );
  });

  it('recognises one wrong sign', () => {
    const r = checkPolynomial('3t^3 + 5t^2 + t + 3', [3, -5, 1, 3]);
    expect(r).toMatchObject({ correct: false, mistake: 'sign', wrongPowers: [2] });
    expect(r.message).toContain('the t² coefficient is 5; it should be −5');
  });

  it('recognises coefficients in reverse order (d, c, b, a)', () => {
    expect(checkPolynomial('3t^3 + t^2 - 5t + 3', [3, -5, 1, 3]).mistake).toBe('reversed-order');
    expect(checkPolynomial('2t^3 + t^2 + 3', [3, 0, 1, 2]).mistake).toBe('reversed-order');
    // A palindrome reversed is itself: nothing to report.
    expect(checkPolynomial('t^3 + 2t^2 + 2t + 1', [1, 2, 2, 1]).correct).toBe(true);
    fc.assert(
      fc.property(cubic, tape, (coeffs, t) => {
        const reversed = [...coeffs].reverse();
        fc.pre(!reversed.every((x, i) => x.equals(coeffs[i]!)));
        expect(checkPolynomial(printSum(reversed, new Chooser(t)), strings(coeffs)).mistake).toBe('reversed-order');
      }),
    );
  }, SLOW);

  it('returns syntax errors instead of throwing', () => {
    expect(checkPolynomial('3t^3 - 5t^2 + t +', [3, -5, 1, 3])).toEqual({
      correct: false,
      message: 'expected a number, t or "(" at character 18',
      column: 18,
    });
    expect(checkPolynomial('', [1]).correct).toBe(false);
  });

  it('accepts decimals that agree to rounding, and only those', () => {
    const close = checkPolynomial('0.333333333333t + 1', ['1/3', 1]);
    expect(close.correct).toBe(true);
    expect(close.message).toContain('exactly, the t coefficient is 1/3');
    const rough = checkPolynomial('0.3333t + 1', ['1/3', 1]);
    expect(rough.correct).toBe(false);
    expect(rough.message).toContain('rounded too far');
    // Exact input is compared exactly: 333333333333/10^12 typed as a fraction is not 1/3.
    expect(checkPolynomial('333333333333/1000000000000 t + 1', ['1/3', 1]).correct).toBe(false);
    expect(checkPolynomial('0.25t', ['1/2', 0]).message).toBe('Not quite: the t coefficient is 0.25; it should be 0.5.');
  });
});

describe('the parser is total: ParseError or an answer, never anything else', () => {
  const alphabet = [...'t0123456789+-*/^()., ³²−', 'x', 'e', '⁻', '**', '='];
  const parserish = fc.array(fc.constantFrom(...alphabet), { maxLength: 40 }).map((xs) => xs.join(''));
  const total = (input: string) => {
    for (const f of [() => parsePolynomial(input), () => parseNumber(input)]) {
      try {
        const out = f();
        if (Array.isArray(out)) out.forEach((c) => expect(() => rational(c)).not.toThrow());
      } catch (e) {
        expect(e).toBeInstanceOf(ParseError);
        const pe = e as ParseError;
        expect(pe.column).toBeGreaterThanOrEqual(1);
        expect(pe.column).toBeLessThanOrEqual(Array.from(input).length + 1);
      }
    }
    expect(() => checkPolynomial(input, [1, 0])).not.toThrow();
    expect(() => checkMatrix([[input]], [[1]])).not.toThrow();
  };
  it('on strings of parser characters', () => {
    fc.assert(fc.property(parserish, total), { numRuns: 1000 });
  }, SLOW);
  it('on arbitrary strings', () => {
    fc.assert(fc.property(fc.string({ maxLength: 60 }), total), { numRuns: 500 });
    fc.assert(fc.property(fc.string({ unit: 'binary', maxLength: 60 }), total), { numRuns: 500 });
  }, SLOW);
  it('on inputs built to be slow or deep, promptly', () => {
    const nasty = [
      '('.repeat(10_000) + 't' + ')'.repeat(10_000),
      '-'.repeat(20_000) + 't',
      't^'.repeat(5_000) + '2',
      '((((9^30)^30)^30)^30)^30',
      '(t+99999999)^30',
      '9'.repeat(5_000),
      '9'.repeat(1_000) + '*' + '9'.repeat(1_000) + '*' + '9'.repeat(1_000),
      't'.repeat(50),
      '1e99999t',
      't' + '²'.repeat(1_000),
      '(t+1)'.repeat(40),
    ];
    for (const input of nasty) {
      const start = performance.now();
      try {
        parsePolynomial(input);
      } catch (e) {
        expect(e).toBeInstanceOf(ParseError);
      }
      // Generous: a hang is what this guards against, not a slow machine.
      expect(performance.now() - start, input.slice(0, 20)).toBeLessThan(5_000);
    }
  }, SLOW);
});

// ---------------------------------------------------------------------------------------------
// Matrices

type M = string[][];
const R = (m: M) => m.map((row) => row.map((x) => rational(x)));
const S = (m: Rational[][]) => m.map((row) => row.map((x) => x.toString()));
const transpose = (m: M): M => m[0]!.map((_, j) => m.map((row) => row[j]!));
const swapRows = (m: M, p: number, q: number): M => m.map((_, i) => [...m[i === p ? q : i === q ? p : i]!]);
const swapCols = (m: M, p: number, q: number): M => m.map((row) => row.map((_, j) => row[j === p ? q : j === q ? p : j]!));
const scaleEntries = (m: M, k: Rational, rows?: number[], cols?: number[]): M =>
  S(R(m).map((row, i) => row.map((x, j) => ((rows ?? [i]).includes(i) && (cols ?? [j]).includes(j) ? x.mul(k) : x))));
const negateAt = (m: M, i: number, j: number): M => S(R(m).map((row, a) => row.map((x, b) => (a === i && b === j ? x.neg() : x))));
const reverseRows = (m: M): M => [...m].reverse().map((row) => [...row]);
const TWO = Rational.of(2n);
const THIRD = Rational.of(1n, 3n);
const subsets = (n: number) => [...Array(2 ** n - 2).keys()].map((k) => [...Array(n).keys()].filter((i) => ((k + 1) >> i) & 1));
const allTrue = (check: MatrixCheck) => check.entries.every((row) => row.every(Boolean));

describe('checkMatrix recognises the classic mistakes', () => {
  for (const kind of ['hermite', 'catmull-rom'] as const) {
    const E = basisMatrixExact(kind);
    describe(kind, () => {
      it('accepts the matrix itself', () => {
        const r = checkMatrix(E, E);
        expect(r).toMatchObject({ correct: true, message: 'Correct.' });
        expect(r.mistake).toBeUndefined();
        expect(allTrue(r)).toBe(true);
      });
      it('transposed', () => {
        expect(checkMatrix(transpose(E), E).mistake).toBe('transposed');
      });
      it('reversed-order', () => {
        expect(checkMatrix(reverseRows(E), E).mistake).toBe('reversed-order');
      });
      it('row-swap, for every pair of rows', () => {
        for (let p = 0; p < 4; p++)
          for (let q = p + 1; q < 4; q++) {
            const r = checkMatrix(swapRows(E, p, q), E);
            expect(r).toMatchObject({ correct: false, mistake: 'row-swap', rows: [p + 1, q + 1] });
            expect(r.message).toBe(`Rows ${p + 1} and ${q + 1} are swapped.`);
          }
      });
      it('column-swap, for every pair of columns', () => {
        for (let p = 0; p < 4; p++)
          for (let q = p + 1; q < 4; q++) {
            expect(checkMatrix(swapCols(E, p, q), E)).toMatchObject({ mistake: 'column-swap', columns: [p + 1, q + 1] });
          }
      });
      it('missing-half', () => {
        expect(checkMatrix(scaleEntries(E, TWO), E).mistake).toBe('missing-half');
      });
      it('no forgotten factor for a lone number: it has no matrix in front of it', () => {
        for (const [typed, expected] of [['1', '1/2'], ['1', '3'], ['3/2', '1/2']] as const) {
          const r = checkMatrix([[typed]], [[expected]]);
          expect(r.correct).toBe(false);
          expect(r.mistake).toBeUndefined();
          expect(r.message).not.toMatch(/factor|matrix|vector/);
        }
      });
      it('missing-three, whole matrix and any set of rows or columns', () => {
        expect(checkMatrix(scaleEntries(E, THIRD), E)).toMatchObject({ mistake: 'missing-three' });
        for (const rows of subsets(4)) {
          const input = scaleEntries(E, THIRD, rows);
          const changed = rows.filter((i) => E[i]!.some((x) => !rational(x).isZero()));
          if (changed.length === 0 || changed.length === 4) continue;
          expect(checkMatrix(input, E), JSON.stringify(rows)).toMatchObject({
            mistake: 'missing-three',
            rows: changed.map((i) => i + 1),
          });
        }
        for (const cols of subsets(4)) {
          const input = scaleEntries(E, THIRD, undefined, cols);
          const changed = cols.filter((j) => E.some((row) => !rational(row[j]!).isZero()));
          if (changed.length === 0 || changed.length === 4) continue;
          const rowsTouched = E.flatMap((row, i) => (changed.some((j) => !rational(row[j]!).isZero()) ? [i] : []));
          const r = checkMatrix(input, E);
          expect(r.mistake).toBe('missing-three');
          // When the changed columns happen to cover whole rows, either description is true.
          if (r.columns) expect(r.columns).toEqual(changed.map((j) => j + 1));
          else expect(r.rows).toEqual(rowsTouched.map((i) => i + 1));
        }
      });
      it('sign, for every non-zero entry', () => {
        E.forEach((row, i) =>
          row.forEach((x, j) => {
            if (rational(x).isZero()) return;
            const r = checkMatrix(negateAt(E, i, j), E);
            expect(r).toMatchObject({ correct: false, mistake: 'sign', rows: [i + 1], columns: [j + 1] });
            expect(r.message).toMatch(new RegExp(`^Row ${i + 1}, column ${j + 1} has the wrong sign`));
            expect(score(r.entries)).toBe(15 / 16);
          }),
        );
      });
    });
  }

  it('the Bézier tangent rows without their 3', () => {
    const G = S(cubicFamily('bezier').geometryMap);
    const forgot = G.map((row, i) => (i >= 2 ? row.map((x) => rational(x).div(Rational.of(3n)).toString()) : row));
    expect(forgot[2]).toEqual(['-1', '1', '0', '0']);
    expect(checkMatrix(forgot, G)).toMatchObject({ mistake: 'missing-three', rows: [3, 4] });
    expect(checkMatrix(forgot, G).message).toBe('Rows 3 and 4 should be 3 times yours: a factor 3 is missing there.');
  });

  it('Catmull-Rom written with decimals is right; without its ½ it is missing-half', () => {
    const E = basisMatrixExact('catmull-rom');
    const decimals = R(E).map((row) => row.map((x) => String(x.toNumber()).replace('-', '−')));
    expect(checkMatrix(decimals, E).correct).toBe(true);
    const doubled = [
      ['-1', '3', '-3', '1'],
      ['2', '-5', '4', '-1'],
      ['-1', '0', '1', '0'],
      ['0', '2', '0', '0'],
    ];
    expect(checkMatrix(doubled, E).mistake).toBe('missing-half');
  });

  it('names unreadable entries and marks only them', () => {
    const E = basisMatrixExact('hermite');
    const input = E.map((row) => [...row]);
    input[1]![2] = '-2/';
    input[0]![0] = '';
    const r = checkMatrix(input, E);
    expect(r.correct).toBe(false);
    expect(r.message).toContain('row 2, column 3: expected a number at character 4');
    expect(r.message).toContain('Fill in row 1, column 1');
    expect(r.entries[1]![2]).toBe(false);
    expect(r.entries[0]![0]).toBe(false);
    expect(score(r.entries)).toBe(14 / 16);
    expect(r.invalid).toEqual([
      { row: 1, column: 1, at: 1, message: expect.stringMatching(/^the entry is empty/) },
      { row: 2, column: 3, at: 4, message: 'expected a number at character 4' },
    ]);
    input[1]![2] = '*/2';
    expect(checkMatrix(input, E).message).toContain('row 2, column 3: unexpected "*" at character 1');
  });

  it('reports a wrong shape clearly', () => {
    const E = basisMatrixExact('hermite');
    expect(checkMatrix(E.slice(1), E).message).toBe('The matrix should be 4 × 4 (4 rows of 4 entries); yours has 3 rows.');
    const short = E.map((row, i) => (i === 2 ? row.slice(1) : row));
    const r = checkMatrix(short, E);
    expect(r.message).toBe('Row 3 has 3 entries; it should have 4.');
    expect(r.correct).toBe(false);
    expect(score(r.entries)).toBe(0);
  });

  it('lists wrong entries it cannot explain', () => {
    const E = basisMatrixExact('hermite');
    const input = E.map((row) => [...row]);
    input[0]![1] = '7';
    input[3]![3] = '5';
    const r = checkMatrix(input, E);
    expect(r.mistake).toBeUndefined();
    expect(r.message).toBe('2 of 16 entries are wrong: row 1, column 2; row 4, column 4.');
  });
});

const spell = (x: Rational, c: Chooser): string => {
  const n = x.num;
  const d = x.den;
  const neg = n < 0n;
  const a = neg ? -n : n;
  const minus = c.pick(['-', '−']);
  const forms = [
    x.toString(),
    x.toString().replace('-', '−'),
    `${neg ? minus : ''}${a * 2n}/${d * 2n}`,
    ` ${neg ? minus : c.pick(['', '+'])}${a}/${d} `,
    `(${x.toString()})`,
    `${neg ? minus + ' ' : ''}${a} / ${d}`,
  ];
  const dec = decimalOf(x);
  if (dec !== null) forms.push(`${neg ? minus : ''}${dec}`, `${neg ? minus : ''}${dec.replace(/^0\./, '.')}`);
  return c.pick(forms);
};

describe('a grid of named points is spoken of by its names', () => {
  // de Casteljau's first level at t = 1/2, for p = (0,0), (2,4), (6,4), (8,0).
  const expected = [['1', '2'], ['4', '4'], ['7', '2']];
  const names = { rows: ['p₀₁', 'p₁₂', 'p₂₃'], columns: ['x', 'y'] };
  it('names the entry that cannot be read, or is empty', () => {
    const r = checkMatrix([['1', '2'], ['4', '4/'], ['', '2']], expected, names);
    expect(r.message).toMatch(/^Fill in the x of p₂₃\. Cannot read the y of p₁₂: /);
    expect(r.entries).toEqual([[true, true], [true, false], [false, true]]);
  });
  it('names wrong entries, a wrong sign and swapped rows or columns', () => {
    expect(checkMatrix([['1', '2'], ['4', '4'], ['7', '-2']], expected, names).message).toBe('The y of p₂₃ has the wrong sign: it should be 2, not −2.');
    expect(checkMatrix([['1', '2'], ['5', '4'], ['7', '3']], expected, names).message).toBe('2 of 6 entries are wrong: the x of p₁₂; the y of p₂₃.');
    expect(checkMatrix([['4', '4'], ['1', '2'], ['7', '2']], expected, names).message).toBe('p₀₁ and p₁₂ are swapped.');
    expect(checkMatrix([['2', '1'], ['4', '4'], ['2', '7']], expected, names).message).toBe('x and y are swapped.');
  });
  it('a list of one value per row says the row alone, and a matrix keeps its positions', () => {
    expect(checkVector(['1', 'x'], ['1', '2'], { rows: ['P(0)', 'P(1)'] }).message).toMatch(/^Cannot read P\(1\): /);
    expect(checkMatrix([['1', '2'], ['4', '4/'], ['7', '2']], expected).message).toMatch(/^Cannot read row 2, column 2: /);
  });
});

describe('checkMatrix never misreports a correct matrix', () => {
  it('every family’s basis matrix, spelled any way', () => {
    fc.assert(
      fc.property(fc.constantFrom(...CUBIC_KINDS), tape, (kind, t) => {
        const E = basisMatrixExact(kind);
        const c = new Chooser(t);
        const input = R(E).map((row) => row.map((x) => spell(x, c)));
        const r = checkMatrix(input, E);
        expect(r, JSON.stringify(input)).toMatchObject({ correct: true });
        expect(r.mistake).toBeUndefined();
        expect(score(r.entries)).toBe(1);
      }),
    );
  }, SLOW);
  it('random rational matrices of any shape', () => {
    const matrix = fc
      .tuple(fc.integer({ min: 1, max: 5 }), fc.integer({ min: 1, max: 5 }))
      .chain(([r, c]) => fc.array(fc.array(smallQ, { minLength: c, maxLength: c }), { minLength: r, maxLength: r }));
    fc.assert(
      fc.property(matrix, tape, (E, t) => {
        const c = new Chooser(t);
        const r = checkMatrix(E.map((row) => row.map((x) => spell(x, c))), S(E));
        expect(r.correct).toBe(true);
        expect(r.mistake).toBeUndefined();
      }),
    );
  }, SLOW);
});

describe('checkMatrix only reports mistakes that are true', () => {
  const intMatrix = fc
    .tuple(fc.integer({ min: 1, max: 4 }), fc.integer({ min: 1, max: 4 }))
    .chain(([r, c]) =>
      fc.array(fc.array(fc.integer({ min: -3, max: 3 }).map(String), { minLength: c, maxLength: c }), {
        minLength: r,
        maxLength: r,
      }),
    );
  const same = (a: M, b: M) => JSON.stringify(S(R(a))) === JSON.stringify(S(R(b)));

  it('whatever was done to the matrix', () => {
    fc.assert(
      fc.property(intMatrix, tape, (E, t) => {
        const c = new Chooser(t);
        const rows = E.length;
        const cols = E[0]!.length;
        const i = c.pick([...Array(rows).keys()]);
        const j = c.pick([...Array(cols).keys()]);
        const i2 = c.pick([...Array(rows).keys()]);
        const j2 = c.pick([...Array(cols).keys()]);
        const transforms: (() => M)[] = [
          () => E,
          () => swapRows(E, i, i2),
          () => swapCols(E, j, j2),
          () => scaleEntries(E, TWO),
          () => scaleEntries(E, THIRD),
          () => scaleEntries(E, THIRD, [i]),
          () => scaleEntries(E, THIRD, undefined, [j]),
          () => negateAt(E, i, j),
          () => reverseRows(E),
          () => S(R(E).map((row, a) => row.map((x, b) => (a === i && b === j ? x.add(Rational.of(1n)) : x)))),
        ];
        if (rows === cols) transforms.push(() => transpose(E));
        const input = c.pick(transforms)();
        const r = checkMatrix(input, E);
        const X = R(input);
        const Y = R(E);
        expect(r.entries).toEqual(X.map((row, a) => row.map((x, b) => x.equals(Y[a]![b]!))));
        if (same(input, E)) {
          expect(r.correct).toBe(true);
          return;
        }
        expect(r.correct).toBe(false);
        switch (r.mistake) {
          case undefined:
            break;
          case 'transposed':
            expect(same(input, transpose(E))).toBe(true);
            break;
          case 'reversed-order':
            expect(same(input, reverseRows(E))).toBe(true);
            break;
          case 'row-swap':
            expect(same(input, swapRows(E, r.rows![0]! - 1, r.rows![1]! - 1))).toBe(true);
            break;
          case 'column-swap':
            expect(same(input, swapCols(E, r.columns![0]! - 1, r.columns![1]! - 1))).toBe(true);
            break;
          case 'missing-half':
            expect(same(scaleEntries(input, Rational.of(1n, 2n)), E)).toBe(true);
            break;
          case 'missing-three':
            expect(
              same(
                scaleEntries(input, Rational.of(3n), r.rows?.map((k) => k - 1), r.columns?.map((k) => k - 1)),
                E,
              ),
            ).toBe(true);
            break;
          case 'sign':
            expect(same(negateAt(input, r.rows![0]! - 1, r.columns![0]! - 1), E)).toBe(true);
            break;
        }
      }),
      { numRuns: 500 },
    );
  }, SLOW);
});

describe('checkVector and score', () => {
  const abcd = ['3', '-5', '1', '3'];
  it('marks a vector entry by entry', () => {
    expect(checkVector(['3', '−5', '1.0', '3/1'], abcd)).toMatchObject({ correct: true, entries: [true, true, true, true] });
    const wrong = checkVector(['3', '-5', '2', '3'], abcd);
    expect(wrong).toMatchObject({ correct: false, entries: [true, true, false, true] });
    expect(wrong.message).toBe('1 of 4 entries is wrong: entry 3.');
  });
  it('recognises the vector mistakes', () => {
    expect(checkVector(['3', '1', '-5', '3'], abcd)).toMatchObject({ mistake: 'reversed-order' });
    expect(checkVector(['3', '-5', '3', '1'], abcd)).toMatchObject({ mistake: 'row-swap', indices: [3, 4] });
    expect(checkVector(['3', '5', '1', '3'], abcd)).toMatchObject({ mistake: 'sign', indices: [2] });
    expect(checkVector(['6', '-10', '2', '6'], abcd)).toMatchObject({ mistake: 'missing-half' });
    expect(checkVector(['1', '-5', '1', '3'], abcd)).toMatchObject({ mistake: 'missing-three', indices: [1] });
    expect(checkVector(['3', '5', '1', '3'], abcd).message).toBe('Entry 2 has the wrong sign: it should be −5, not 5.');
  });
  it('reports a wrong length and unreadable entries', () => {
    expect(checkVector(['1', '2'], abcd).message).toBe('The vector should have 4 entries; yours has 2.');
    const r = checkVector(['3', '-5', '1', 'x'], abcd);
    expect(r.message).toBe('Cannot read entry 4: "x" is not a number; enter a number such as 3, −1/2 or 0.5 at character 1.');
    expect(r.entries).toEqual([true, true, true, false]);
  });
  it('score is the fraction of entries right', () => {
    expect(score([[true, false], [true, true]])).toBe(3 / 4);
    expect(score([true, false, false, false])).toBe(1 / 4);
    expect(score([])).toBe(0);
  });
});
