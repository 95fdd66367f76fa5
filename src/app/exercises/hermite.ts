/**
 * The lecture's Hermite exercise: from X(0), X(1), X′(0), X′(1) to the four constraint
 * equations, the constraint matrix, the coefficients a, b, c, d and X(t); then Y(t) for the
 * 2D version. Marked in terms of the constraints: "your X(1) = 4, it must be 2".
 */
import {
  ENDPOINT_CONSTRAINTS,
  basisMatrixExact,
  constraintRow,
  exactMatrix,
  matVec,
  polyToTeX,
  rational,
  type Rational,
} from '../../core';
import { combinationText, conditionName, explainConstraintRows, plain, texNumber, valuesOfCoefficients, listWords } from './grade';
import { COEFFICIENT_COLUMNS, VALUE_COLUMN, gridPart, labels, polynomialPart } from './parts';
import { Random } from './random';
import { defineExercise, type ExercisePart } from './registry';
import { columnOf, matrixOf, rowReduction } from './solutions';

/** X(0), X(1), X′(0), X′(1) and the same for Y. */
export interface HermiteGiven {
  x: number[];
  y: number[];
}

const LECTURE: HermiteGiven = { x: [3, 2, 1, 0], y: [2, 2, 0, 1] };

const coefficientsOf = (values: readonly number[]) => matVec(exactMatrix(basisMatrixExact('hermite')), values.map(rational));

export function hermiteGiven(seed: number): HermiteGiven {
  if (seed === 0) return { x: [...LECTURE.x], y: [...LECTURE.y] };
  const random = new Random(seed);
  // Positions and tangents small and whole; X a true cubic (a ≠ 0), so no part is trivial.
  const draw = () => [random.int(-3, 4), random.int(-3, 4), random.int(-3, 3), random.int(-3, 3)];
  let x = draw();
  while (coefficientsOf(x)[0]!.isZero()) x = draw();
  return { x, y: draw() };
}

const CONDITIONS_TEX = ['X(0)', 'X(1)', "X'(0)", "X'(1)"];
const rowLabels = (axis: string) => labels(CONDITIONS_TEX.map((c) => [c.replace('X', axis), conditionName(axis, ENDPOINT_CONSTRAINTS[CONDITIONS_TEX.indexOf(c)]!)] as const));
const givenTeX = (axis: string, values: readonly number[]) => CONDITIONS_TEX.map((c, i) => `${c.replace('X', axis)} = ${texNumber(values[i]!)}`).join(',\\; ');
const conditionsOf = (values: readonly number[]) => ENDPOINT_CONSTRAINTS.map((c, i) => ({ ...c, value: values[i]! }));
const CONSTRAINT_ROWS = ENDPOINT_CONSTRAINTS.map((c) => constraintRow(c));
const UNKNOWN_ROWS = labels([['a', 'a'], ['b', 'b'], ['c', 'c'], ['d', 'd']]);

/** The four equations, as the lecture writes them: `X(1)\colon a + b + c + d = 2`. */
function equationsTeX(axis: string, values: readonly number[]): string {
  const lines = CONSTRAINT_ROWS.map((row, i) => `${CONDITIONS_TEX[i]!.replace('X', axis)}\\colon & ${combinationText(row).replace(/−/g, '-')} = ${texNumber(values[i]!)}`);
  return `\\begin{aligned} ${lines.join(' \\\\ ')} \\end{aligned}`;
}

function partsFor(given: HermiteGiven): ExercisePart[] {
  const x = given.x.map(rational);
  const coefficients = coefficientsOf(given.x);
  const yCoefficients = coefficientsOf(given.y);
  const M = basisMatrixExact('hermite');
  const [a, b, c, d] = coefficients as [Rational, Rational, Rational, Rational];
  return [
    gridPart(
      {
        id: 'equations',
        title: 'The four constraint equations',
        prompt: 'Each condition is one linear equation in $a, b, c, d$. Enter each as a row: the numbers in front of $a$, $b$, $c$, $d$, and the right side.',
        rows: rowLabels('X'),
        columns: [...COEFFICIENT_COLUMNS, { tex: '=', text: 'right side' }],
        brackets: false,
        hints: [
          "Write $X(t) = at^3 + bt^2 + ct + d$ and its derivative $X'(t) = 3at^2 + 2bt + c$.",
          'Substitute $t = 0$ and $t = 1$ into them. A term that vanishes gets a 0 in its column; the given value goes on the right.',
          `For instance $X(1) = a + b + c + d$, so row 2 is $1, 1, 1, 1$ with $${texNumber(x[1]!)}$ on the right.`,
        ],
        solution: [
          { tex: "X(t) = at^3 + bt^2 + ct + d, \\qquad X'(t) = 3at^2 + 2bt + c", note: 'The cubic and its derivative.' },
          { tex: equationsTeX('X', given.x), note: 'Substitute t = 0 and t = 1; the given values are the right sides.' },
        ],
      },
      {
        expected: CONSTRAINT_ROWS.map((row, i) => [...row, x[i]!]),
        credit: 'rows',
        explain: explainConstraintRows(ENDPOINT_CONSTRAINTS, 'X', x),
      },
    ),
    gridPart(
      {
        id: 'matrix',
        title: 'The constraint matrix',
        prompt: 'Stack the four rows into the constraint matrix $C$, with $C\\,(a, b, c, d)^{\\mathsf T}$ equal to the given values. $C$ depends only on which conditions were chosen, not on their values.',
        rows: rowLabels('X'),
        columns: COEFFICIENT_COLUMNS,
        lhs: 'C =',
        hints: [
          'Row $i$ of $C$ is the left side of equation $i$: its coefficients of $a, b, c, d$.',
          'The rows for $X(0)$ and $X(1)$ come from $[t^3\\; t^2\\; t\\; 1]$ at $t = 0$ and $t = 1$.',
          "The rows for $X'(0)$ and $X'(1)$ come from the derivative $[3t^2\\; 2t\\; 1\\; 0]$ at $t = 0$ and $t = 1$.",
        ],
        solution: [
          { tex: `${matrixOf(CONSTRAINT_ROWS)}\\begin{bmatrix} a \\\\ b \\\\ c \\\\ d \\end{bmatrix} = ${columnOf(given.x)}`, note: 'The equations in matrix form.' },
        ],
      },
      { expected: CONSTRAINT_ROWS, explain: explainConstraintRows(ENDPOINT_CONSTRAINTS, 'X') },
    ),
    gridPart(
      {
        id: 'coefficients',
        title: 'Solve for a, b, c, d',
        prompt: 'Solve the system for the coefficients of $X(t)$.',
        rows: UNKNOWN_ROWS,
        columns: VALUE_COLUMN,
        hints: [
          `Two equations give a coefficient at once: $X(0) = d$ and $X'(0) = c$, so $d = ${texNumber(d)}$ and $c = ${texNumber(c)}$.`,
          `Two equations remain: $a + b = ${texNumber(x[1]!)} - c - d$ and $3a + 2b = ${texNumber(x[3]!)} - c$.`,
          `Subtract twice the first from the second: $a = ${texNumber(x[3]!.sub(c).sub(x[1]!.sub(c).sub(d).mul(rational(2))))}$.`,
        ],
        solution: [...rowReduction(ENDPOINT_CONSTRAINTS, exactMatrix(given.x.map((v) => [v])), '\\begin{bmatrix} a \\\\ b \\\\ c \\\\ d \\end{bmatrix}')],
      },
      {
        expected: coefficients.map((v) => [v]),
        vector: true,
        explain: (values) => {
          const got = values.map((row) => row[0]!);
          const reached = valuesOfCoefficients(ENDPOINT_CONSTRAINTS, got);
          const broken = reached.flatMap((v, i) => (v.equals(x[i]!) ? [] : [`${conditionName('X', ENDPOINT_CONSTRAINTS[i]!)} = ${combinationText(CONSTRAINT_ROWS[i]!)} = ${plain(v)}, but it must be ${plain(x[i]!)}`]));
          return broken.length ? `With your a, b, c, d: ${listWords(broken.slice(0, 2))}.${broken.length > 2 ? ` ${broken.length - 2 === 1 ? 'One more condition fails' : `${broken.length - 2} more conditions fail`}.` : ''}` : null;
        },
      },
    ),
    polynomialPart(
      {
        id: 'X',
        title: 'The polynomial X(t)',
        prompt: 'Write $X(t)$ with your coefficients.',
        lhs: 'X(t) =',
        label: 'X(t)',
        hints: [
          '$X(t) = at^3 + bt^2 + ct + d$ with the coefficients you solved for.',
          `The coefficients are $a = ${texNumber(a)}$, $b = ${texNumber(b)}$, $c = ${texNumber(c)}$, $d = ${texNumber(d)}$.`,
          `Check your answer against the conditions: $${givenTeX('X', given.x)}$.`,
        ],
        solution: [
          { tex: `X(t) = ${polyToTeX(coefficients)}`, note: 'The coefficients, highest power first.' },
          { tex: givenTeX('X', given.x), note: 'Check: it meets all four conditions.' },
        ],
      },
      { name: 'X', expected: coefficients, conditions: conditionsOf(given.x), degree: 3 },
    ),
    polynomialPart(
      {
        id: 'Y',
        title: 'The 2D version: Y(t)',
        prompt: `For the curve in the plane, $Y$ has its own conditions: $${givenTeX('Y', given.y)}$. Give $Y(t)$.`,
        lhs: 'Y(t) =',
        label: 'Y(t)',
        hints: [
          'The constraint matrix is the same; only the right side changes.',
          "As for X: $d = Y(0)$, $c = Y'(0)$, then $a + b$ and $3a + 2b$ from the other two.",
          `Or multiply by the basis matrix: $(a, b, c, d)^{\\mathsf T} = M\\,(Y(0), Y(1), Y'(0), Y'(1))^{\\mathsf T}$ with $M = C^{-1} = ${matrixOf(M)}$.`,
        ],
        solution: [
          { tex: `\\begin{bmatrix} a \\\\ b \\\\ c \\\\ d \\end{bmatrix} = ${matrixOf(M)}${columnOf(given.y)} = ${columnOf(yCoefficients)}`, note: 'The basis matrix M = C⁻¹ turns the given values into coefficients.' },
          { tex: `Y(t) = ${polyToTeX(yCoefficients)}` },
          { tex: givenTeX('Y', given.y), note: 'Check: it meets all four conditions.' },
        ],
      },
      { name: 'Y', expected: yCoefficients, conditions: conditionsOf(given.y), degree: 3 },
    ),
  ];
}

defineExercise({
  id: 'hermite',
  title: 'Hermite constraints',
  order: 5,
  lesson: 'hermite',
  summary: 'From X(0), X(1), X′(0), X′(1) to the constraint equations, the matrix, a, b, c, d and X(t); then Y(t).',
  generate(seed) {
    const given = hermiteGiven(seed);
    return {
      statement: 'A cubic $X(t) = at^3 + bt^2 + ct + d$ is fixed by its value and its slope at both ends. Find it from these four conditions, then do the same for $Y$.',
      given: [givenTeX('X', given.x)],
      parts: partsFor(given),
    };
  },
});
