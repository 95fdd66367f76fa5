/**
 * Marking shared by the exercise types, in terms a tutor would use: a typed polynomial is
 * judged by the conditions it must meet ("your X(1) = 4, it must be 2"), a constraint row by
 * what it encodes ("row 2 encodes X(1) = a + b + c + d: you left out d"). The core's checkers
 * (checkPolynomial, checkMatrix, checkVector) decide right or wrong and name the classic
 * mistakes; this adds the why. Pure functions, no DOM.
 */
import {
  ParseError,
  Rational,
  ZERO,
  checkMatrix,
  checkPolynomial,
  checkVector,
  constraintRow,
  derivativePoly,
  evalPolyExact,
  rational,
  readNumber,
  readPolynomial,
  score,
  type Constraint,
  type RationalLike,
  type GridNames,
} from '../../core';
import type { Grade } from './registry';

export const UNKNOWNS = ['a', 'b', 'c', 'd'] as const;

const SUPERSCRIPTS = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
const superscript = (n: number) => [...String(n)].map((d) => SUPERSCRIPTS[Number(d)]).join('');
const SUBSCRIPTS = ['₀', '₁', '₂', '₃', '₄', '₅', '₆', '₇', '₈', '₉'];
/** `L` + 0 → `L₀`, for names in plain-text messages. */
export const subscript = (name: string, n: number) => name + [...String(n)].map((d) => SUBSCRIPTS[Number(d)]).join('');

/** A number for a message: `−1/2`, `3`. */
export function plain(value: RationalLike): string {
  return rational(value).toString().replace('-', '−');
}

/** A number for TeX: `-\tfrac{1}{2}`. */
export function texNumber(value: RationalLike): string {
  const r = rational(value);
  if (r.isInteger()) return r.toString();
  const sign = r.sign() < 0 ? '-' : '';
  return `${sign}\\tfrac{${r.num < 0n ? -r.num : r.num}}{${r.den}}`;
}

/** A number written as a factor after another: in parentheses when negative, "1·(−1)" not "1·−1". */
export const texFactor = (value: RationalLike): string => (rational(value).sign() < 0 ? `(${texNumber(value)})` : texNumber(value));

/** Terms "c·x" added up with their signs: "½·3 − ⅛·0", not "½·3 + −⅛·0". */
export function texSignedSum(terms: readonly { coefficient: RationalLike; times: string }[]): string {
  return terms
    .map(({ coefficient, times }, i) => {
      const c = rational(coefficient);
      const negative = c.sign() < 0;
      const term = `${texNumber(negative ? c.neg() : c)}\\cdot ${times}`;
      return i === 0 ? `${negative ? '-' : ''}${term}` : `${negative ? ' - ' : ' + '}${term}`;
    })
    .join('');
}

/** `t³` (plain) for power 3; `t` for 1; `1` for 0. */
function monomial(power: number): string {
  return power === 0 ? '1' : power === 1 ? 't' : `t${superscript(power)}`;
}

/** `X(1)`, `X′(0)`, `X″(0)`: the name of a condition on function `name`. */
export function conditionName(name: string, constraint: Constraint): string {
  const primes = ['', '′', '″', '‴'][constraint.derivative] ?? `⁽${superscript(constraint.derivative)}⁾`;
  return `${name}${primes}(${plain(constraint.t)})`;
}

/** `3a + 2b + c` from a row of coefficients of the unknowns (plain text). */
export function combinationText(row: readonly RationalLike[], names: readonly string[] = UNKNOWNS): string {
  const terms: string[] = [];
  row.forEach((value, j) => {
    const r = rational(value);
    if (r.isZero()) return;
    const abs = r.sign() < 0 ? r.neg() : r;
    const body = `${abs.equals(Rational.of(1n)) ? '' : plain(abs)}${names[j]}`;
    terms.push(terms.length === 0 ? `${r.sign() < 0 ? '−' : ''}${body}` : `${r.sign() < 0 ? '−' : '+'} ${body}`);
  });
  return terms.length ? terms.join(' ') : '0';
}

/** Why the coefficient of unknown k in a constraint row is what it is. */
function coefficientReason(constraint: Constraint, k: number, value: Rational): string {
  const power = 3 - k;
  const at = `t = ${plain(constraint.t)}`;
  if (constraint.derivative === 0) return power === 0 ? 'd is the constant term' : `${monomial(power)} is ${plain(value)} at ${at}`;
  if (constraint.derivative === 1) {
    if (power === 0) return 'the constant d has derivative 0';
    if (power === 1) return 'the derivative of t is 1';
    const derivative = `${power}${monomial(power - 1)}`;
    return `the derivative of ${monomial(power)} is ${derivative}, which is ${plain(value)} at ${at}`;
  }
  return `the ${constraint.derivative}th derivative of ${monomial(power)} is ${plain(value)} at ${at}`;
}

/**
 * What is wrong with one typed constraint row, e.g. "Row 2 encodes X(1) = a + b + c + d: you
 * left out d." `got` holds the typed coefficients of a, b, c, d (null where unreadable) and,
 * optionally, the typed right side; null when the row is right.
 */
export function explainConstraintRow(
  row: number,
  constraint: Constraint,
  name: string,
  got: readonly (Rational | null)[],
  rightSide?: { expected: Rational; got: Rational | null },
): string | null {
  const want = constraintRow(constraint);
  const leftOut: string[] = [];
  const extra: string[] = [];
  const wrong: string[] = [];
  want.forEach((w, k) => {
    const g = got[k];
    if (g == null || g.equals(w)) return;
    const n = UNKNOWNS[k]!;
    if (g.isZero()) leftOut.push(n);
    else if (w.isZero()) extra.push(`there is no ${n} in it (${coefficientReason(constraint, k, w)})`);
    else wrong.push(`the coefficient of ${n} is ${plain(w)}, not ${plain(g)} (${coefficientReason(constraint, k, w)})`);
  });
  const sentences: string[] = [];
  if (leftOut.length) sentences.push(`you left out ${listWords(leftOut)}`);
  sentences.push(...extra, ...wrong);
  if (rightSide && rightSide.got && !rightSide.got.equals(rightSide.expected)) {
    sentences.push(`its right side is the given ${conditionName(name, constraint)} = ${plain(rightSide.expected)}, not ${plain(rightSide.got)}`);
  }
  if (sentences.length === 0) return null;
  return `Row ${row + 1} encodes ${conditionName(name, constraint)} = ${combinationText(want)}: ${sentences.join('; ')}.`;
}

const capitalize = (text: string) => text.charAt(0).toUpperCase() + text.slice(1);

export function listWords(items: readonly string[]): string {
  if (items.length <= 1) return items.join('');
  return `${items.slice(0, -1).join(', ')} and ${items[items.length - 1]}`;
}

/** A condition a polynomial must meet: its `derivative`-th derivative at t equals value. */
export interface Condition extends Constraint {
  value: RationalLike;
}

export interface PolynomialSpec {
  /** The function's name in messages: `X`, `L₀`. */
  name: string;
  expected: readonly RationalLike[];
  /** Conditions that determine the answer (with `degree`). */
  conditions: readonly Condition[];
  /** The highest degree asked for. */
  degree: number;
}

function nthDerivative(p: readonly Rational[], k: number): Rational[] {
  let q = [...p];
  for (let i = 0; i < k; i++) q = derivativePoly(q);
  return q;
}

/** Equal, or (for decimal input) equal to rounding. */
function near(a: Rational, b: Rational, decimal: boolean): boolean {
  if (a.equals(b)) return true;
  if (!decimal) return false;
  const scale = Math.max(1, Math.abs(a.toNumber()), Math.abs(b.toNumber()));
  return Math.abs(a.sub(b).toNumber()) <= 1e-9 * scale;
}

const DEGREE_WORDS = ['a constant', 'a straight line (degree 1)', 'a quadratic (degree 2)', 'a cubic (degree 3)'];

/**
 * A typed polynomial against the conditions that define it. Credit is per condition (and one
 * for the degree); the message names each condition that fails, with the student's value.
 */
export function gradePolynomial(input: string, spec: PolynomialSpec): Grade {
  let reading;
  try {
    reading = readPolynomial(input);
  } catch (e) {
    if (e instanceof ParseError) return { correct: false, score: 0, message: e.message, unreadable: true, column: e.column };
    throw e;
  }
  const check = checkPolynomial(input, spec.expected.map(String));
  if (check.correct) {
    const met = spec.conditions.map((c) => `${conditionName(spec.name, c)} = ${plain(c.value)}`);
    const suffix = check.message === 'Correct.' ? ` It meets every condition: ${listWords(met)}.` : ` ${check.message.replace(/^Correct/, 'It is correct')}`;
    return { correct: true, score: 1, message: `Correct.${suffix}` };
  }
  const p = reading.coefficients;
  const failed = spec.conditions.flatMap((c) => {
    const value = evalPolyExact(nthDerivative(p, c.derivative), rational(c.t));
    return near(value, rational(c.value), reading.decimal) ? [] : [{ c, value }];
  });
  const degree = p.length === 1 && p[0]!.isZero() ? 0 : p.length - 1;
  const degreeOk = degree <= spec.degree;
  const sentences = failed.slice(0, 3).map(({ c, value }) => `Your ${conditionName(spec.name, c)} = ${plain(value)}; it must be ${plain(c.value)}.`);
  if (failed.length > 3) sentences.push(failed.length === 4 ? 'One more condition fails.' : `${failed.length - 3} more conditions fail.`);
  if (!degreeOk) {
    sentences.push(
      failed.length === 0
        ? `It meets every condition, but it has degree ${degree}; ${DEGREE_WORDS[spec.degree] ?? `degree ${spec.degree}`} is asked for, and only one of those meets them.`
        : `It also has degree ${degree}; ${DEGREE_WORDS[spec.degree] ?? `degree ${spec.degree}`} is asked for.`,
    );
  }
  if (check.mistake) sentences.push(capitalize(check.message.replace(/^Not quite: /, '')));
  if (sentences.length === 0) sentences.push(check.message);
  const total = spec.conditions.length + 1;
  const met = spec.conditions.length - failed.length + (degreeOk ? 1 : 0);
  return { correct: false, score: met / total, message: sentences.join(' '), ...(check.mistake ? { mistake: check.mistake } : {}) };
}

/** A wrong answer common enough to name: if the grid equals `matrix`, say `message`. */
export interface Pitfall {
  matrix: readonly (readonly RationalLike[])[];
  mistake: string;
  message: string;
}

export interface GridSpec {
  expected: readonly (readonly RationalLike[])[];
  /** A column vector: messages speak of entries, not rows. */
  vector?: boolean;
  pitfalls?: readonly Pitfall[];
  /**
   * The message for a wrong grid with no named mistake, once every entry is read: `generic` is
   * the checker's own ("2 of 16 entries are wrong: …"); null keeps it.
   */
  explain?: (values: Rational[][], entries: boolean[][], generic: string) => string | null;
  /** Partial credit per entry (default) or per row (one row = one constraint). */
  credit?: 'entries' | 'rows';
}

/** Reads every entry of a grid, or returns null if one cannot be read. */
export function readGrid(input: readonly (readonly string[])[]): Rational[][] | null {
  try {
    return input.map((row) => row.map((text) => readNumber(text).value));
  } catch (e) {
    if (e instanceof ParseError) return null;
    throw e;
  }
}

const strings = (m: readonly (readonly RationalLike[])[]) => m.map((row) => row.map((x) => rational(x).toString()));

/** A grid of typed numbers against the expected matrix, with named mistakes and reasons; `names` for a grid of named rows (GridNames). */
export function gradeGrid(input: string[][], spec: GridSpec, names?: GridNames): Grade {
  const expected = strings(spec.expected);
  const check = spec.vector
    ? (() => {
        const v = checkVector(input.map((row) => row[0] ?? ''), expected.map((row) => row[0]!), names);
        return { ...v, entries: v.entries.map((x) => [x]) };
      })()
    : checkMatrix(input, expected, names);
  const entries = check.entries;
  if (check.invalid?.length) return { correct: false, score: 0, message: check.message, entries, unreadable: true };
  if (check.correct) return { correct: true, score: 1, message: check.message, entries };
  const credit = spec.credit === 'rows' ? entries.filter((row) => row.every(Boolean)).length / entries.length : score(entries);
  const pitfall = spec.pitfalls?.find((p) => checkMatrix(input, strings(p.matrix)).correct);
  if (pitfall) return { correct: false, score: credit, message: pitfall.message, entries, mistake: pitfall.mistake };
  // A named mistake says it all; otherwise the exercise's own reasons, entry by entry.
  if (check.mistake) return { correct: false, score: credit, message: check.message, entries, mistake: check.mistake };
  const message = spec.explain?.(readGrid(input)!, entries, check.message) ?? check.message;
  return { correct: false, score: credit, message, entries };
}

/** Explanations for the wrong rows of a typed constraint matrix (optionally with a right-side column). */
export function explainConstraintRows(
  constraints: readonly Constraint[],
  name: string,
  rightSides?: readonly Rational[],
): (values: Rational[][], entries: boolean[][]) => string | null {
  return (values, entries) => {
    const stories = values.flatMap((row, i) => {
      if (entries[i]!.every(Boolean)) return [];
      const rhs = rightSides ? { expected: rightSides[i]!, got: row[4] ?? null } : undefined;
      const story = explainConstraintRow(i, constraints[i]!, name, row.slice(0, 4), rhs);
      return story ? [story] : [];
    });
    if (stories.length === 0) return null;
    const more = values.map((_, i) => i).filter((i) => !entries[i]!.every(Boolean)).slice(2).map((i) => String(i + 1));
    const tail = more.length === 1 ? ` Row ${more[0]} is wrong too.` : more.length > 1 ? ` Rows ${listWords(more)} are wrong too.` : '';
    return stories.slice(0, 2).join(' ') + (stories.length > 2 ? tail : '');
  };
}

/** Σ row·v for each constraint row: what the student's coefficients make of each condition. */
export function valuesOfCoefficients(constraints: readonly Constraint[], coefficients: readonly Rational[]): Rational[] {
  return constraints.map((c) => constraintRow(c).reduce((acc, x, k) => acc.add(x.mul(coefficients[k]!)), ZERO));
}
