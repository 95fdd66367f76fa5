import { SplineError } from '../errors';
import { mulPoly, trimPoly } from '../polynomial';
import { ONE, Rational, ZERO } from '../rational';

/**
 * A small recursive-descent reader for what a student types into an exercise field:
 * polynomials in one variable (`3t^3 - 5t^2 + t + 3`, `(t-1)(t-2)/2`, `1/2 t²`, `½t³`)
 * and plain numbers (`-1/2`, `.5`). Everything is exact (BigInt rationals); nothing is
 * evaluated by JavaScript (no eval, no Function, no regular expression does the arithmetic).
 *
 * Grammar (whitespace anywhere between tokens):
 *   expr     := term (("+" | "-") term)*
 *   term     := unary (("*" | "/") unary | power)*        -- juxtaposition multiplies: 2t, 2(t+1), t t
 *   unary    := ("+" | "-")* power
 *   power    := atom superscript* ("^" unary)?             -- "**" is "^"; t^2^3 = t^(2^3)
 *   atom     := number | variable | "(" expr ")"
 * Division is by a non-zero constant only; powers are whole numbers 0…MAX_POLYNOMIAL_DEGREE.
 */

/** Highest degree a typed polynomial may reach (anything above is surely a typo). */
export const MAX_POLYNOMIAL_DEGREE = 30;
/** Deepest nesting of parentheses and powers accepted (keeps the recursion bounded). */
const MAX_DEPTH = 100;
/** Numerators and denominators must stay below 2^MAX_BITS (about 1,200 digits). */
/** How a typed polynomial may look, for the help beside a field: no exercise's answer (tests/unit/exercises.test.ts). */
export const POLYNOMIAL_EXAMPLES = ['2t^3 - t + 4', '(t+1)(t-3)/4'] as const;

const MAX_BITS = 4096n;
const LIMIT = 1n << MAX_BITS;

/**
 * A syntax error in a typed answer. `column` is 1-based and counts characters as the
 * student sees them (a superscript or "−" is one column); `detail` is the message
 * without the position, for views that point at the column themselves.
 */
export class ParseError extends SplineError {
  readonly column: number;
  readonly detail: string;
  constructor(detail: string, column: number, withColumn = true) {
    super('bad-argument', withColumn ? `${detail} at character ${column}` : detail);
    this.name = 'ParseError';
    this.column = column;
    this.detail = detail;
  }
}

type Op = '+' | '-' | '*' | '/' | '^' | '(' | ')';

type Token =
  | { kind: 'num'; value: Rational; text: string; col: number; end: number }
  | { kind: 'var'; text: string; col: number; end: number }
  | { kind: 'sup'; value: number; negative: boolean; text: string; col: number; end: number }
  | { kind: 'op'; op: Op; text: string; col: number; end: number }
  | { kind: 'end'; text: string; col: number; end: number };

const SUPERSCRIPT_DIGITS: Readonly<Record<string, number>> = {
  '⁰': 0, '¹': 1, '²': 2, '³': 3, '⁴': 4, '⁵': 5, '⁶': 6, '⁷': 7, '⁸': 8, '⁹': 9,
};
const VULGAR_FRACTIONS: Readonly<Record<string, readonly [bigint, bigint]>> = {
  '½': [1n, 2n], '⅓': [1n, 3n], '⅔': [2n, 3n], '¼': [1n, 4n], '¾': [3n, 4n], '⅕': [1n, 5n], '⅖': [2n, 5n],
  '⅗': [3n, 5n], '⅘': [4n, 5n], '⅙': [1n, 6n], '⅚': [5n, 6n], '⅛': [1n, 8n], '⅜': [3n, 8n], '⅝': [5n, 8n], '⅞': [7n, 8n],
};
const MINUS_SIGNS = new Set(['-', '\u2212', '\u2013', '\u2012', '\uFE63', '\uFF0D']);
const TIMES_SIGNS = new Set(['*', '\u00B7', '\u00D7', '\u22C5', '\u2217', '\u2022']);
const DIVIDE_SIGNS = new Set(['/', '\u00F7', '\u2215', '\u2044']);

const isDigit = (c: string | undefined): c is string => c !== undefined && c >= '0' && c <= '9';
const isSpace = (c: string): boolean => c.trim() === '' || c === '\u200B' || c === '\uFEFF';
const isLetter = (c: string | undefined): c is string => c !== undefined && /\p{L}/u.test(c);
const show = (c: string): string => JSON.stringify(c);

interface Reading {
  /** The variable, or null when only numbers are allowed. */
  variable: string | null;
  /** How to describe an atom in "expected …" messages. */
  atomWords: string;
}

function tokenize(input: string, reading: Reading): { tokens: Token[]; decimal: boolean } {
  const chars = Array.from(input);
  const tokens: Token[] = [];
  let decimal = false;
  let i = 0;
  const col = (k: number) => k + 1;
  const push = (t: Token) => tokens.push(t);
  while (i < chars.length) {
    const c = chars[i]!;
    const start = i;
    if (isSpace(c)) {
      i++;
    } else if (isDigit(c) || (c === '.' && isDigit(chars[i + 1]))) {
      let whole = '';
      let frac = '';
      while (isDigit(chars[i])) whole += chars[i++];
      if (chars[i] === '.') {
        decimal = true;
        i++;
        while (isDigit(chars[i])) frac += chars[i++];
      }
      if (chars[i] === '.') {
        throw new ParseError(`a number has a second "."`, col(i));
      }
      let exp = 0;
      const e = chars[i];
      if ((e === 'e' || e === 'E') && reading.variable !== e) {
        let k = i + 1;
        let sign = 1;
        if (chars[k] === '+' || MINUS_SIGNS.has(chars[k] ?? '')) {
          sign = chars[k] === '+' ? 1 : -1;
          k++;
        }
        if (isDigit(chars[k])) {
          let digits = '';
          while (isDigit(chars[k])) digits += chars[k++];
          if (digits.length > 4 || Number(digits) > 400) {
            throw new ParseError('that number is too large or too small to work with', col(start));
          }
          exp = sign * Number(digits);
          decimal = true;
          i = k;
        }
      }
      const digits = BigInt((whole + frac) || '0');
      const scale = exp - frac.length;
      const value =
        scale >= 0 ? Rational.of(digits * 10n ** BigInt(scale)) : Rational.of(digits, 10n ** BigInt(-scale));
      if (value.num >= LIMIT || value.den >= LIMIT) {
        throw new ParseError('that number is too long to work with', col(start));
      }
      push({ kind: 'num', value, text: chars.slice(start, i).join(''), col: col(start), end: col(i) });
    } else if (c in VULGAR_FRACTIONS) {
      const [n, d] = VULGAR_FRACTIONS[c]!;
      push({ kind: 'num', value: Rational.of(n, d), text: c, col: col(i), end: col(i + 1) });
      i++;
    } else if (c === '.') {
      throw new ParseError('"." must be part of a number, such as 0.5 or .5', col(i));
    } else if (c in SUPERSCRIPT_DIGITS || c === '⁻' || c === '⁺') {
      let negative = false;
      if (c === '⁻' || c === '⁺') {
        negative = c === '⁻';
        i++;
      }
      let text = '';
      while (chars[i] !== undefined && chars[i]! in SUPERSCRIPT_DIGITS) text += chars[i++];
      if (text === '') throw new ParseError(`${show(c)} must be followed by a superscript digit, as in t⁻¹ or t²`, col(start));
      // Cap the length before converting: the value only has to be compared with a small bound.
      const value = text.length > 4 ? Number.MAX_SAFE_INTEGER : [...text].reduce((acc, d) => acc * 10 + SUPERSCRIPT_DIGITS[d]!, 0);
      push({ kind: 'sup', value, negative, text: chars.slice(start, i).join(''), col: col(start), end: col(i) });
    } else if (isLetter(c)) {
      let word = '';
      while (isLetter(chars[i])) word += chars[i++];
      const v = reading.variable;
      if (v !== null && v.length > 0 && word.length % v.length === 0 && word === v.repeat(word.length / v.length)) {
        // `tt` is t·t, as `t t` is.
        for (let k = 0; k < word.length; k += v.length) {
          push({ kind: 'var', text: v, col: col(start + k), end: col(start + k + v.length) });
        }
      } else if (v === null) {
        throw new ParseError(`${show(word)} is not a number; enter a number such as 3, −1/2 or 0.5`, col(start));
      } else {
        throw new ParseError(`${show(word)} is not the variable; use ${v}`, col(start));
      }
    } else if (c === '*' && chars[i + 1] === '*') {
      push({ kind: 'op', op: '^', text: '**', col: col(i), end: col(i + 2) });
      i += 2;
    } else if (c === '+' || MINUS_SIGNS.has(c)) {
      push({ kind: 'op', op: c === '+' ? '+' : '-', text: c, col: col(i), end: col(i + 1) });
      i++;
    } else if (TIMES_SIGNS.has(c)) {
      push({ kind: 'op', op: '*', text: c, col: col(i), end: col(i + 1) });
      i++;
    } else if (DIVIDE_SIGNS.has(c)) {
      push({ kind: 'op', op: '/', text: c, col: col(i), end: col(i + 1) });
      i++;
    } else if (c === '^' || c === '(' || c === ')') {
      push({ kind: 'op', op: c, text: c, col: col(i), end: col(i + 1) });
      i++;
    } else if (c === ',') {
      throw new ParseError('"," is not allowed; write decimals with a point, as in 0.5', col(i));
    } else if (c === '=') {
      throw new ParseError('"=" is not needed; type only the right-hand side', col(i));
    } else if (c === '[' || c === ']' || c === '{' || c === '}') {
      throw new ParseError(`${show(c)} is not allowed; use ( and ) for brackets`, col(i));
    } else {
      throw new ParseError(`${show(c)} is not allowed`, col(i));
    }
  }
  push({ kind: 'end', text: '', col: col(chars.length), end: col(chars.length) });
  return { tokens, decimal };
}

/** Polynomials inside the parser: exact, highest degree first, trimmed. */
type Poly = Rational[];

class Parser {
  private pos = 0;
  private depth = 0;
  constructor(
    private readonly tokens: Token[],
    private readonly reading: Reading,
  ) {}

  private peek(): Token {
    return this.tokens[this.pos]!;
  }
  private next(): Token {
    const t = this.tokens[this.pos]!;
    if (t.kind !== 'end') this.pos++;
    return t;
  }
  private isOp(t: Token, op: Op): boolean {
    return t.kind === 'op' && t.op === op;
  }

  parseAll(): Poly {
    const value = this.expr();
    const t = this.peek();
    if (t.kind !== 'end') throw this.unexpected(t);
    return value;
  }

  private unexpected(t: Token): ParseError {
    if (t.kind === 'end') return new ParseError(`expected ${this.reading.atomWords}`, t.col);
    return new ParseError(`unexpected ${show(t.text)}`, t.col);
  }

  private enter(t: Token): void {
    if (++this.depth > MAX_DEPTH) throw new ParseError('too many nested brackets or powers', t.col);
  }

  private expr(): Poly {
    let left = this.term();
    for (;;) {
      const t = this.peek();
      if (this.isOp(t, '+')) {
        this.next();
        left = add(left, this.term());
      } else if (this.isOp(t, '-')) {
        this.next();
        left = add(left, negate(this.term()));
      } else {
        return left;
      }
    }
  }

  private term(): Poly {
    let left = this.unary();
    let prev = this.tokens[this.pos - 1]!;
    for (;;) {
      const t = this.peek();
      if (this.isOp(t, '*')) {
        this.next();
        left = multiply(left, this.unary(), t.col);
      } else if (this.isOp(t, '/')) {
        this.next();
        const divisorStart = this.peek();
        const divisor = this.unary();
        if (divisor.length > 1) {
          throw new ParseError(
            `you can divide only by a number, not by an expression in ${this.reading.variable ?? 't'}`,
            t.col,
          );
        }
        if (divisor[0]!.isZero()) throw new ParseError('division by zero', divisorStart.col);
        left = scale(left, ONE.div(divisor[0]!), t.col);
      } else if (startsAtom(t)) {
        // Juxtaposition: 2t, 2(t+1), (t+1)(t-1), t t.
        if (t.kind === 'num' && prev.kind === 'num') {
          throw new ParseError(`missing an operator between ${show(prev.text)} and ${show(t.text)}`, t.col);
        }
        if (t.kind === 'num' && prev.kind === 'var') {
          throw new ParseError(
            `write the number before ${prev.text} (${t.text}${prev.text}), or use ^ for a power (${prev.text}^${t.text})`,
            t.col,
          );
        }
        left = multiply(left, this.power(), t.col);
      } else {
        return left;
      }
      prev = this.tokens[this.pos - 1]!;
    }
  }

  private unary(): Poly {
    let negative = false;
    for (;;) {
      const t = this.peek();
      if (this.isOp(t, '-')) negative = !negative;
      else if (!this.isOp(t, '+')) break;
      this.next();
    }
    const value = this.power();
    return negative ? negate(value) : value;
  }

  private power(): Poly {
    let base = this.atom();
    for (;;) {
      const t = this.peek();
      if (t.kind === 'sup') {
        this.next();
        if (t.negative) throw powerError(t.col);
        base = raise(base, t.value, t.col);
      } else if (this.isOp(t, '^')) {
        this.next();
        const start = this.peek();
        this.enter(start);
        const exponent = this.unary();
        this.depth--;
        if (exponent.length > 1 || !exponent[0]!.isInteger()) throw powerError(start.col);
        const n = exponent[0]!.num;
        if (n < 0n || n > BigInt(MAX_POLYNOMIAL_DEGREE)) throw powerError(start.col);
        return raise(base, Number(n), start.col);
      } else {
        return base;
      }
    }
  }

  private atom(): Poly {
    const t = this.peek();
    if (t.kind === 'num') {
      this.next();
      return [t.value];
    }
    if (t.kind === 'var') {
      this.next();
      return [ONE, ZERO];
    }
    if (this.isOp(t, '(')) {
      this.next();
      this.enter(t);
      const inner = this.expr();
      this.depth--;
      const close = this.peek();
      if (!this.isOp(close, ')')) {
        if (close.kind === 'end') throw new ParseError(`missing ")" for "("`, t.col);
        throw this.unexpected(close);
      }
      this.next();
      return inner;
    }
    throw this.unexpected(t);
  }
}

function startsAtom(t: Token): boolean {
  return t.kind === 'num' || t.kind === 'var' || (t.kind === 'op' && t.op === '(');
}

function powerError(column: number): ParseError {
  return new ParseError(`a power must be a whole number from 0 to ${MAX_POLYNOMIAL_DEGREE}`, column);
}

function add(p: Poly, q: Poly): Poly {
  const n = Math.max(p.length, q.length);
  const out: Rational[] = [];
  for (let i = 0; i < n; i++) {
    const a = p[i - (n - p.length)] ?? ZERO;
    const b = q[i - (n - q.length)] ?? ZERO;
    out.push(a.add(b));
  }
  return trimPoly(out);
}

function negate(p: Poly): Poly {
  return p.map((c) => c.neg());
}

function guard(p: Poly, column: number): Poly {
  for (const c of p) {
    if (c.num >= LIMIT || -c.num >= LIMIT || c.den >= LIMIT) {
      throw new ParseError('the numbers get too large to work with', column);
    }
  }
  return p;
}

function multiply(p: Poly, q: Poly, column: number): Poly {
  if (p.length - 1 + (q.length - 1) > MAX_POLYNOMIAL_DEGREE) {
    throw new ParseError(`the degree would be over ${MAX_POLYNOMIAL_DEGREE}`, column);
  }
  return guard(mulPoly(p, q), column);
}

function scale(p: Poly, k: Rational, column: number): Poly {
  return guard(trimPoly(p.map((c) => c.mul(k))), column);
}

function raise(base: Poly, n: number, column: number): Poly {
  if (!Number.isFinite(n) || n > MAX_POLYNOMIAL_DEGREE) throw powerError(column);
  const isZero = base.length === 1 && base[0]!.isZero();
  if (!isZero && (base.length - 1) * n > MAX_POLYNOMIAL_DEGREE) {
    throw new ParseError(`the degree would be over ${MAX_POLYNOMIAL_DEGREE}`, column);
  }
  let out: Poly = [ONE];
  for (let k = 0; k < n; k++) out = multiply(out, base, column);
  return out;
}

/** Result of reading a typed polynomial, with what the checker needs to know about it. */
export interface PolynomialReading {
  /** Exact coefficients, highest degree first, without leading zeros (`[0]` for zero). */
  coefficients: Rational[];
  /** Whether the student wrote a decimal point (or an exponent such as 1e-3). */
  decimal: boolean;
}

function read(input: string, reading: Reading, emptyMessage: string): PolynomialReading {
  // Forgiving of untyped callers that hand over a number instead of the field's text.
  if (typeof input === 'number' && Number.isFinite(input)) input = String(input);
  if (typeof input !== 'string') {
    throw new ParseError(emptyMessage, 1, false);
  }
  const { tokens, decimal } = tokenize(input, reading);
  if (tokens.length === 1) throw new ParseError(emptyMessage, 1, false);
  const coefficients = new Parser(tokens, reading).parseAll();
  return { coefficients, decimal };
}

/** Reads a polynomial and reports whether it was written with decimals. Throws ParseError. */
export function readPolynomial(input: string, variable = 't'): PolynomialReading {
  if (!/^\p{L}+$/u.test(variable)) {
    throw new SplineError('bad-argument', `The variable must be a letter such as t, not ${show(variable)}.`);
  }
  return read(input, { variable, atomWords: `a number, ${variable} or "("` }, `the answer is empty; enter a polynomial in ${variable}, such as ${POLYNOMIAL_EXAMPLES[0].replaceAll('t', variable)}`);
}

/** Exact coefficients of a typed polynomial, highest degree first; throws ParseError. */
export function parsePolynomialExact(input: string, variable = 't'): Rational[] {
  return readPolynomial(input, variable).coefficients;
}

/**
 * `"3t^3 - 5t^2 + t + 3"` → `["3", "-5", "1", "3"]`; `"(t-1)(t-2)/2"` → `["1/2", "-3/2", "1"]`.
 * Leading zeros are dropped (the zero polynomial is `["0"]`). Throws ParseError with a column.
 */
export function parsePolynomial(input: string, variable = 't'): string[] {
  return parsePolynomialExact(input, variable).map((c) => c.toString());
}

/** A number read from a matrix or vector field, and whether it was written as a decimal. */
export interface NumberReading {
  value: Rational;
  decimal: boolean;
}

export function readNumber(input: string): NumberReading {
  const { coefficients, decimal } = read(
    input,
    { variable: null, atomWords: 'a number' },
    'the entry is empty; enter a number such as 3, −1/2 or 0.5',
  );
  return { value: coefficients[0]!, decimal };
}

/**
 * An exact number from a matrix or vector field: `"-1/2"`, `"0.5"`, `".5"`, `"−3"`, also
 * `"3/2 - 1"` or `"(1/2)"`. Throws ParseError with a column.
 */
export function parseNumber(input: string): Rational {
  return readNumber(input).value;
}
