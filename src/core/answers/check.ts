import { SplineError } from '../errors';
import { Rational, ZERO, rational } from '../rational';
import { ParseError, readNumber, readPolynomial, type NumberReading } from './parse';

/**
 * Marking for the self-study exercises: is the typed answer right, and if not, what would a
 * tutor say about it? Comparison is exact; a student who typed decimals is given the benefit of
 * rounding (relative 1e-9) so that 0.333333333333 counts as 1/3 but 0.33 does not.
 */

/** Relative tolerance for answers typed with decimals. */
export const DECIMAL_TOLERANCE = 1e-9;
const TOLERANCE = Rational.of(1n, 1_000_000_000n);
/** "Close, but rounded too far" threshold for the hint. */
const NEARLY = Rational.of(1n, 1000n);

export type PolynomialMistake = 'reversed-order' | 'sign';

export interface PolynomialCheck {
  correct: boolean;
  message: string;
  mistake?: PolynomialMistake;
  /** Powers of the variable whose coefficients are wrong, highest first. */
  wrongPowers?: number[];
  /** Set only for a syntax error: the 1-based column the message points at. */
  column?: number;
}

export type MatrixMistake =
  | 'transposed'
  | 'row-swap'
  | 'column-swap'
  | 'missing-half'
  | 'missing-three'
  | 'sign'
  | 'reversed-order';

/** An entry that could not be read; `row` and `column` are 1-based, `at` is the column inside the entry's text. */
export interface EntryError {
  row: number;
  column: number;
  at: number;
  message: string;
}

export interface MatrixCheck {
  correct: boolean;
  /** entries[i][j]: whether that entry is right (false when it cannot be read or the shape is wrong). */
  entries: boolean[][];
  message: string;
  mistake?: MatrixMistake;
  /** 1-based rows the mistake is about (the swapped pair, the rows missing a factor 3, the entry with the wrong sign). */
  rows?: number[];
  /** 1-based columns the mistake is about. */
  columns?: number[];
  /** Entries that could not be read. */
  invalid?: EntryError[];
}

export type VectorMistake = Exclude<MatrixMistake, 'transposed' | 'column-swap'>;

export interface VectorCheck {
  correct: boolean;
  entries: boolean[];
  message: string;
  mistake?: VectorMistake;
  /** 1-based entries the mistake is about. */
  indices?: number[];
  /** Entries that could not be read (`row` is the 1-based index, `column` is always 1). */
  invalid?: EntryError[];
}

// ---------------------------------------------------------------------------------------------
// Numbers

const abs = (r: Rational): Rational => (r.sign() < 0 ? r.neg() : r);

/** |a − b| ≤ tol · max(|a|, |b|), exactly. */
function within(a: Rational, b: Rational, tol: Rational): boolean {
  const big = abs(a).compare(abs(b)) >= 0 ? abs(a) : abs(b);
  return abs(a.sub(b)).compare(big.mul(tol)) <= 0;
}

interface Entry {
  value: Rational;
  decimal: boolean;
}

/** The rule for one typed value against its target: exact, or within rounding if typed as a decimal. */
function matches(entry: Entry, target: Rational): boolean {
  return entry.value.equals(target) || (entry.decimal && within(entry.value, target, TOLERANCE));
}

function roundedTooFar(entry: Entry, target: Rational): boolean {
  return entry.decimal && !target.isZero() && within(entry.value, target, NEARLY);
}

/** The decimal spelling of r if it terminates within `maxPlaces` places, else null. */
function decimalString(r: Rational, maxPlaces: number): string | null {
  let d = r.den;
  let twos = 0;
  let fives = 0;
  while (d % 2n === 0n) (d /= 2n), twos++;
  while (d % 5n === 0n) (d /= 5n), fives++;
  const places = Math.max(twos, fives);
  if (d !== 1n || places > maxPlaces) return null;
  const n = r.num < 0n ? -r.num : r.num;
  const scaled = ((n * 10n ** BigInt(places)) / r.den).toString().padStart(places + 1, '0');
  const body = places === 0 ? scaled : `${scaled.slice(0, -places)}.${scaled.slice(-places)}`;
  return (r.num < 0n ? '−' : '') + body;
}

/** How a number reads in a message: `−5`, `−1/2`, or `0.25` when the student is using decimals. */
function formatValue(r: Rational, decimal: boolean): string {
  if (decimal) {
    const s = decimalString(r, 12);
    if (s !== null) return s;
  }
  return r.toString().replace('-', '−');
}

const SUPERSCRIPTS = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
const superscript = (n: number): string => [...String(n)].map((d) => SUPERSCRIPTS[Number(d)]).join('');

/** `the t² coefficient`, `the t coefficient`, `the constant term`. */
function coefficientName(power: number, variable: string): string {
  if (power === 0) return 'the constant term';
  return `the ${variable}${power === 1 ? '' : superscript(power)} coefficient`;
}

function listWords(items: readonly string[]): string {
  if (items.length <= 1) return items.join('');
  return `${items.slice(0, -1).join(', ')} and ${items[items.length - 1]}`;
}

/** Array.isArray without narrowing readonly arrays to any[] (inputs come from untyped UI code). */
const isArray = (x: unknown): boolean => Array.isArray(x);

function expectedValues(expected: readonly (number | string)[], what: string): Rational[] {
  if (!isArray(expected) || expected.length === 0) {
    throw new SplineError('bad-argument', `${what} needs at least one value.`);
  }
  return expected.map((v) => rational(v));
}

// ---------------------------------------------------------------------------------------------
// Polynomials

/**
 * Marks a typed polynomial against the expected coefficients (highest degree first, e.g.
 * `[3, -5, 1, 3]` for 3t³ − 5t² + t + 3; leading zeros allowed). Never throws for bad input:
 * a syntax error comes back as `correct: false` with the parser's message and `column`.
 */
export function checkPolynomial(
  input: string,
  expected: readonly (number | string)[],
  options: { variable?: string } = {},
): PolynomialCheck {
  const variable = options.variable ?? 't';
  const want = expectedValues(expected, 'The expected polynomial');
  let got: Rational[];
  let decimal: boolean;
  try {
    ({ coefficients: got, decimal } = readPolynomial(input, variable));
  } catch (e) {
    if (e instanceof ParseError) return { correct: false, message: e.message, column: e.column };
    throw e;
  }
  const n = Math.max(want.length, got.length);
  const pad = (p: readonly Rational[]) => [...Array<Rational>(n - p.length).fill(ZERO), ...p];
  const e = pad(want);
  const s: Entry[] = pad(got).map((value) => ({ value, decimal }));
  const power = (i: number) => n - 1 - i;
  const ok = s.map((x, i) => matches(x, e[i]!));

  if (ok.every(Boolean)) {
    const rounded = s.flatMap((x, i) => (x.value.equals(e[i]!) ? [] : [i]));
    if (rounded.length === 0) return { correct: true, message: 'Correct.' };
    const exact = rounded.map((i) => `${coefficientName(power(i), variable)} is ${formatValue(e[i]!, false)}`);
    return { correct: true, message: `Correct to rounding; exactly, ${listWords(exact)}.` };
  }

  const wrong = ok.flatMap((good, i) => (good ? [] : [i]));
  const wrongPowers = wrong.map(power);
  const describe = (i: number) =>
    `${coefficientName(power(i), variable)} is ${formatValue(s[i]!.value, decimal)}; it should be ${formatValue(e[i]!, decimal && decimalString(e[i]!, 6) !== null)}`;

  // d, c, b, a instead of a, b, c, d: only within the expected length, and only if that differs.
  if (got.length <= want.length) {
    const L = want.length;
    const reversed = [...want].reverse();
    const tail = s.slice(n - L);
    const isPalindrome = want.every((c, i) => c.equals(reversed[i]!));
    if (!isPalindrome && tail.every((x, i) => matches(x, reversed[i]!))) {
      const top = `${variable}${L - 1 === 1 ? '' : superscript(L - 1)}`;
      return {
        correct: false,
        mistake: 'reversed-order',
        wrongPowers,
        message:
          `Not quite: your coefficients are in reverse order. The first coefficient goes with the highest power ` +
          `(${top}) and the last one is the constant term.`,
      };
    }
  }

  if (wrong.length === 1) {
    const i = wrong[0]!;
    if (!e[i]!.isZero() && matches(s[i]!, e[i]!.neg())) {
      return { correct: false, mistake: 'sign', wrongPowers, message: `Not quite: ${describe(i)} (check its sign).` };
    }
  }

  const parts = wrong.map(describe);
  let message =
    wrong.length === 1
      ? `Not quite: ${parts[0]}.`
      : `Not quite (${wrong.length} coefficients are wrong): ${parts[0]}.${parts.slice(1).map((p) => ` Also, ${p}.`).join('')}`;
  if (wrong.every((i) => roundedTooFar(s[i]!, e[i]!))) {
    message += ' Your decimals are rounded too far: write fractions such as 1/3, or keep more digits.';
  }
  return { correct: false, message, wrongPowers };
}

// ---------------------------------------------------------------------------------------------
// Matrices and vectors

/** How the messages name an entry (in a sentence and at its start), a set of rows and one of columns. */
interface Labels {
  entry(i: number, j: number): string;
  entryCap(i: number, j: number): string;
  rows(ks: readonly number[]): string;
  columns(ks: readonly number[]): string;
}

const counted = (one: string, many: string) => (ks: readonly number[]) => `${ks.length === 1 ? one : many} ${listWords(ks.map((k) => String(k + 1)))}`;

const MATRIX_LABELS: Labels = {
  entry: (i, j) => `row ${i + 1}, column ${j + 1}`,
  entryCap: (i, j) => `Row ${i + 1}, column ${j + 1}`,
  rows: counted('Row', 'Rows'),
  columns: counted('Column', 'Columns'),
};

const VECTOR_LABELS: Labels = {
  entry: (i) => `entry ${i + 1}`,
  entryCap: (i) => `Entry ${i + 1}`,
  rows: counted('Entry', 'Entries'),
  columns: counted('Column', 'Columns'),
};

/**
 * Names for a grid whose rows are named things, not positions (a list of points p₀₁, p₁₂, …
 * with columns x, y): the messages then say "the y of p₁₂", where "row 2, column 2" would
 * leave the student to count. Without `columns`, each row is one entry.
 */
export interface GridNames {
  rows: readonly string[];
  columns?: readonly string[];
}

function namedLabels({ rows, columns }: GridNames): Labels {
  const name = (i: number, j: number, the: string) => (columns ? `${the} ${columns[j]} of ${rows[i]}` : rows[i]!);
  const named = (names: readonly string[]) => (ks: readonly number[]) => listWords(ks.map((k) => names[k]!));
  return { entry: (i, j) => name(i, j, 'the'), entryCap: (i, j) => name(i, j, 'The'), rows: named(rows), columns: columns ? named(columns) : counted('Column', 'Columns') };
}

interface Diagnosis {
  correct: boolean;
  entries: boolean[][];
  message: string;
  mistake?: MatrixMistake;
  rows?: number[];
  columns?: number[];
  invalid?: EntryError[];
}

function expectedMatrix(expected: readonly (readonly (number | string)[])[]): Rational[][] {
  if (!isArray(expected) || expected.length === 0) {
    throw new SplineError('bad-argument', 'The expected matrix needs at least one row.');
  }
  const width = expected[0]!.length;
  if (width === 0 || expected.some((row) => !isArray(row) || row.length !== width)) {
    throw new SplineError('bad-argument', 'The expected matrix must have rows of one non-zero length.');
  }
  return expected.map((row) => row.map((v) => rational(v)));
}

function plural(n: number, one: string, many: string): string {
  return `${n} ${n === 1 ? one : many}`;
}

function diagnose(input: readonly (readonly string[])[], E: Rational[][], labels: Labels, vector: boolean): Diagnosis {
  const R = E.length;
  const C = E[0]!.length;
  const allFalse = () => E.map((row) => row.map(() => false));

  // Shape first: a wrong shape makes per-entry marking meaningless.
  const rowsOk = isArray(input) && input.length === R;
  if (!rowsOk) {
    const have = isArray(input) ? input.length : 0;
    const message = vector
      ? `The vector should have ${plural(R, 'entry', 'entries')}; yours has ${have}.`
      : `The matrix should be ${R} × ${C} (${plural(R, 'row', 'rows')} of ${plural(C, 'entry', 'entries')}); yours has ${plural(have, 'row', 'rows')}.`;
    return { correct: false, entries: allFalse(), message };
  }
  const shortRow = input.findIndex((row) => !isArray(row) || row.length !== C);
  if (shortRow >= 0) {
    const row = input[shortRow];
    const have = isArray(row) ? row!.length : 0;
    return {
      correct: false,
      entries: allFalse(),
      message: `Row ${shortRow + 1} has ${plural(have, 'entry', 'entries')}; it should have ${C}.`,
    };
  }

  // Read every entry.
  const S: (Entry | null)[][] = [];
  const invalid: EntryError[] = [];
  const empty: string[] = [];
  const unreadable: string[] = [];
  input.forEach((row, i) => {
    S.push(
      row.map((text, j) => {
        try {
          const r: NumberReading = readNumber(text);
          return { value: r.value, decimal: r.decimal };
        } catch (err) {
          if (!(err instanceof ParseError)) throw err;
          invalid.push({ row: i + 1, column: j + 1, at: err.column, message: err.message });
          if (typeof text !== 'string' || text.trim() === '') empty.push(labels.entry(i, j));
          else unreadable.push(`${labels.entry(i, j)}: ${err.message}`);
          return null;
        }
      }),
    );
  });
  const entries = E.map((row, i) => row.map((target, j) => {
    const s = S[i]![j];
    return s != null && matches(s, target);
  }));

  if (invalid.length > 0) {
    const sentences: string[] = [];
    if (empty.length > 0) {
      if (empty.length === R * C) sentences.push('Fill in every entry.');
      else if (empty.length > 3) sentences.push(`Fill in the ${empty.length} empty entries.`);
      else sentences.push(`Fill in ${listWords(empty)}.`);
    }
    unreadable.slice(0, 3).forEach((u) => sentences.push(`Cannot read ${u}.`));
    if (unreadable.length > 3) sentences.push(unreadable.length === 4 ? 'One more entry cannot be read.' : `${unreadable.length - 3} more entries cannot be read.`);
    return { correct: false, entries, message: sentences.join(' '), invalid };
  }

  const T = S as Entry[][];
  if (entries.every((row) => row.every(Boolean))) {
    const rounded: string[] = [];
    T.forEach((row, i) => row.forEach((s, j) => {
      if (!s.value.equals(E[i]![j]!)) rounded.push(`${labels.entry(i, j)} is ${formatValue(E[i]![j]!, false)}`);
    }));
    return {
      correct: true,
      entries,
      message: rounded.length === 0 ? 'Correct.' : `Correct to rounding; exactly, ${listWords(rounded.slice(0, 4))}${rounded.length > 4 ? ' (and so on)' : ''}.`,
    };
  }

  const all = (target: (i: number, j: number) => Rational) => T.every((row, i) => row.every((s, j) => matches(s, target(i, j))));
  const rowEqual = (p: number, q: number) => E[p]!.every((x, j) => x.equals(E[q]![j]!));
  const colEqual = (p: number, q: number) => E.every((row) => row[p]!.equals(row[q]!));
  const wrongRows = entries.flatMap((row, i) => (row.every(Boolean) ? [] : [i]));
  const wrongCols = E[0]!.flatMap((_, j) => (entries.every((row) => row[j]) ? [] : [j]));
  const fail = (mistake: MatrixMistake, message: string, extra: Partial<Diagnosis> = {}): Diagnosis => ({
    correct: false, entries, message, mistake, ...extra,
  });
  const one = (ks: number[]) => ks.map((k) => k + 1);

  // Transposed (only meaningful when the answer is not symmetric).
  if (R === C && R > 1 && !E.every((row, i) => row.every((x, j) => x.equals(E[j]![i]!))) && all((i, j) => E[j]![i]!)) {
    return fail('transposed', 'This is the transpose of the answer: your rows are its columns. Swap rows and columns.');
  }
  // Rows (or vector entries) in reverse order: d, c, b, a.
  if (R > 1 && !E.every((_, i) => rowEqual(i, R - 1 - i)) && all((i, j) => E[R - 1 - i]![j]!)) {
    return fail(
      'reversed-order',
      vector
        ? 'Your entries are in reverse order: the first entry should be your last one.'
        : 'Your rows are in reverse order: the first row should be your last one.',
    );
  }
  // Two rows (entries) swapped.
  if (wrongRows.length === 2) {
    const [p, q] = wrongRows as [number, number];
    if (!rowEqual(p, q) && all((i, j) => E[i === p ? q : i === q ? p : i]![j]!)) {
      return fail('row-swap', `${labels.rows([p, q])} are swapped.`, { rows: one([p, q]) });
    }
  }
  // Two columns swapped.
  if (!vector && wrongCols.length === 2) {
    const [p, q] = wrongCols as [number, number];
    if (!colEqual(p, q) && all((i, j) => E[i]![j === p ? q : j === q ? p : j]!)) {
      return fail('column-swap', `${labels.columns([p, q])} are swapped.`, { columns: one([p, q]) });
    }
  }
  // A factor forgotten in front of a matrix or a vector: a lone number has no factor in front to forget.
  const several = R * C > 1;
  // The ½ in front of the matrix forgotten: every entry doubled.
  const TWO = Rational.of(2n);
  const THREE = Rational.of(3n);
  if (several && all((i, j) => E[i]![j]!.mul(TWO))) {
    return fail(
      'missing-half',
      `Each entry should be half of yours: is the factor 1/2 in front of the ${vector ? 'vector' : 'matrix'} missing?`,
    );
  }
  // A factor 3 forgotten: everywhere, or in whole rows, or in whole columns.
  const third = (i: number, j: number) => E[i]![j]!.div(THREE);
  if (several && all(third)) {
    return fail('missing-three', 'Each entry should be 3 times yours: a factor 3 is missing.');
  }
  const rowThird = (i: number) => T[i]!.every((s, j) => matches(s, third(i, j)));
  if (several && wrongRows.every(rowThird)) {
    return fail('missing-three', `${labels.rows(wrongRows)} should be 3 times yours: a factor 3 is missing there.`, { rows: one(wrongRows) });
  }
  const colThird = (j: number) => T.every((row, i) => matches(row[j]!, third(i, j)));
  if (several && !vector && wrongCols.every(colThird)) {
    return fail('missing-three', `${labels.columns(wrongCols)} should be 3 times yours: a factor 3 is missing there.`, { columns: one(wrongCols) });
  }
  // Exactly one entry with the wrong sign.
  const wrongAt: [number, number][] = [];
  entries.forEach((row, i) => row.forEach((good, j) => good || wrongAt.push([i, j])));
  if (wrongAt.length === 1) {
    const [i, j] = wrongAt[0]!;
    const target = E[i]![j]!;
    const s = T[i]![j]!;
    if (!target.isZero() && matches(s, target.neg())) {
      return fail(
        'sign',
        `${labels.entryCap(i, j)} has the wrong sign: it should be ${formatValue(target, s.decimal && decimalString(target, 6) !== null)}, not ${formatValue(s.value, s.decimal)}.`,
        { rows: [i + 1], columns: [j + 1] },
      );
    }
  }

  const names = wrongAt.map(([i, j]) => labels.entry(i, j));
  const total = R * C;
  const verb = names.length === 1 ? 'is' : 'are';
  let message =
    names.length <= 6
      ? `${names.length} of ${total} ${total === 1 ? 'entry' : 'entries'} ${verb} wrong: ${names.join('; ')}.`
      : `${names.length} of ${total} entries are wrong.`;
  if (wrongAt.every(([i, j]) => roundedTooFar(T[i]![j]!, E[i]![j]!))) {
    message += ' Your decimals are rounded too far: write fractions such as 1/3, or keep more digits.';
  }
  return { correct: false, entries, message };
}

/**
 * Marks a typed matrix (each entry a string as typed) against the expected one. Never throws
 * for bad input: unreadable entries are marked false and named in the message.
 */
export function checkMatrix(
  input: readonly (readonly string[])[],
  expected: readonly (readonly (number | string)[])[],
  names?: GridNames,
): MatrixCheck {
  const d = diagnose(input, expectedMatrix(expected), names ? namedLabels(names) : MATRIX_LABELS, false);
  const out: MatrixCheck = { correct: d.correct, entries: d.entries, message: d.message };
  if (d.mistake) out.mistake = d.mistake;
  if (d.rows) out.rows = d.rows;
  if (d.columns) out.columns = d.columns;
  if (d.invalid) out.invalid = d.invalid;
  return out;
}

/** Marks a typed vector; the same rules as a one-column matrix, with messages about entries. */
export function checkVector(input: readonly string[], expected: readonly (number | string)[], names?: GridNames): VectorCheck {
  const want = expectedValues(expected, 'The expected vector');
  const rows = isArray(input) ? input.map((x) => [x]) : (input as unknown as string[][]);
  const d = diagnose(rows, want.map((v) => [v]), names ? namedLabels({ rows: names.rows }) : VECTOR_LABELS, true);
  const out: VectorCheck = { correct: d.correct, entries: d.entries.map((row) => row[0]!), message: d.message };
  if (d.mistake) out.mistake = d.mistake as VectorMistake;
  if (d.rows) out.indices = d.rows;
  if (d.invalid) out.invalid = d.invalid;
  return out;
}

/** Fraction of entries marked correct, for partial credit (0 for no entries). */
export function score(entries: readonly (boolean | readonly boolean[])[]): number {
  let right = 0;
  let total = 0;
  for (const e of entries) {
    for (const x of typeof e === 'boolean' ? [e] : e) {
      total++;
      if (x === true) right++;
    }
  }
  return total === 0 ? 0 : right / total;
}
