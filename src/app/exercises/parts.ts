/**
 * Builders for the kinds of exercise part, so each exercise file states only its maths:
 * the expected answer, the conditions that define it, the hints and the worked solution.
 */
import { polyToText, rational } from '../../core';
import { gradeGrid, gradePolynomial, type GridSpec, type PolynomialSpec } from './grade';
import type { GridPart, Label, PolynomialPart, Rich, SolutionLine, TriangleLayout } from './registry';

interface PartText {
  id: string;
  title: string;
  prompt: Rich;
  hints: Rich[];
  solution: SolutionLine[];
}

export function polynomialPart(text: PartText & { lhs: string; label: string }, spec: PolynomialSpec): PolynomialPart {
  return {
    kind: 'polynomial',
    ...text,
    answer: polyToText(spec.expected.map(rational)),
    grade: (input) => gradePolynomial(input, spec),
  };
}

export function gridPart(
  text: PartText & { rows: Label[]; columns: Label[]; lhs?: string; brackets?: boolean; triangle?: TriangleLayout },
  spec: GridSpec,
): GridPart {
  if (text.triangle) {
    // Under n given entries each level has one entry fewer, down to one: n(n − 1)/2 rows in all.
    const n = text.triangle.top.length;
    const rows = (n * (n - 1)) / 2;
    if (text.rows.length !== rows) throw new Error(`Part "${text.id}": a triangle under ${n} given entries has ${rows} rows, not ${text.rows.length}.`);
  }
  // A list of named points (no brackets: not a matrix) is spoken of by its names, a matrix by its positions.
  const names = text.brackets === false ? { rows: text.rows.map((r) => r.text), ...(headedColumns(text.columns) ? { columns: text.columns.map((c) => c.text) } : {}) } : undefined;
  return {
    kind: 'grid',
    brackets: true,
    ...text,
    answer: spec.expected.map((row) => row.map((x) => rational(x).toString())),
    grade: (input) => gradeGrid(input, spec, names),
  };
}

/** A column vector's single column has no heading; a matrix's or a list of points' columns do. */
export const headedColumns = (columns: readonly Label[]) => columns.some((c) => c.tex !== '');

/** Labels from TeX that reads well as it is (`a`, `X(0)`), with a spoken form. */
export function labels(items: readonly (readonly [tex: string, text: string])[]): Label[] {
  return items.map(([tex, text]) => ({ tex, text }));
}

export const COEFFICIENT_COLUMNS = labels([['a', 'a'], ['b', 'b'], ['c', 'c'], ['d', 'd']]);
export const XY_COLUMNS = labels([['x', 'x'], ['y', 'y']]);

/** A column vector's single column. */
export const VALUE_COLUMN = labels([['', 'value']]);
