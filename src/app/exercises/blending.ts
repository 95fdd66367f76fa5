/**
 * Blending functions: the row [t³ t² t 1] times a basis matrix gives one polynomial per
 * geometry entry (column j of M read as coefficients). Each is checked against the family's
 * own conditions with column j of R as values ("your P₁(1) = 1, it must be 0"); then the curve
 * is evaluated at a t as the weighted sum of its geometry.
 */
import {
  CUBIC_KINDS,
  ENDPOINT_CONSTRAINTS,
  cubicFamily,
  evalPolyExact,
  familySystem,
  polyToTeX,
  rational,
  type CubicKind,
  type Rational,
} from '../../core';
import { texLabelText } from '../tex';
import { conditionName, plain, subscript, texFactor, texNumber, texSignedSum } from './grade';
import { XY_COLUMNS, gridPart, labels, polynomialPart } from './parts';
import { Random } from './random';
import { defineExercise, type ExercisePart } from './registry';
import { matrixOf } from './solutions';

export interface BlendingGiven {
  kind: CubicKind;
  /** Four 2D geometry entries in the family's order. */
  geometry: number[][];
  t: string;
}

/** The lecture's slide: Hermite, with the Hermite exercise's geometry, at t = ½. */
const LECTURE: BlendingGiven = { kind: 'hermite', geometry: [[3, 2], [2, 2], [1, 0], [0, 1]], t: '1/2' };

export function blendingGiven(seed: number): BlendingGiven {
  if (seed === 0) return { ...LECTURE, geometry: LECTURE.geometry.map((p) => [...p]) };
  const random = new Random(seed);
  const kind = random.pick(CUBIC_KINDS);
  const geometry = [0, 1, 2, 3].map(() => random.point(-3, 4));
  // t = ½ keeps the weights in 8ths (16ths for Catmull-Rom); the B-spline's would be 48ths
  // there, so it is evaluated where its segment starts, in 6ths.
  const t = kind === 'bspline' ? '0' : '1/2';
  return { kind, geometry, t };
}

/** The lecture calls Hermite's blending functions P₁…P₄; Bézier's are the Bernstein B₀…B₃. */
function blendingName(kind: CubicKind, j: number): { tex: string; text: string } {
  if (kind === 'hermite') return { tex: `P_${j + 1}`, text: subscript('P', j + 1) };
  if (kind === 'bezier') return { tex: `B_${j}`, text: subscript('B', j) };
  return { tex: `b_${j + 1}`, text: subscript('b', j + 1) };
}

function partsFor(given: BlendingGiven): ExercisePart[] {
  const { kind } = given;
  const family = cubicFamily(kind);
  const { basis: M, geometryMap: R } = familySystem(kind);
  const t = rational(given.t);
  const column = (j: number) => M.map((row) => row[j]!);
  const weights = family.geometry.map((_, j) => evalPolyExact(column(j), t));
  const point = [0, 1].map((k) => given.geometry.reduce((acc, p, j) => acc.add(weights[j]!.mul(rational(p[k]!))), rational(0)));
  const blending = family.geometry.map((g, j): ExercisePart => {
    const name = blendingName(kind, j);
    const coefficients = column(j);
    const conditions = ENDPOINT_CONSTRAINTS.map((c, i) => ({ ...c, value: R[i]![j]! }));
    const conditionsTeX = conditions.map((c) => `${conditionName(name.tex, c).replace('′', "'")} = ${texNumber(c.value)}`).join(',\\; ');
    return polynomialPart(
      {
        id: `blend${j + 1}`,
        title: `The weight of ${texLabelText(g)}`,
        prompt: `The blending function $${name.tex}(t)$ multiplies $${g}$ in $P(t) = [t^3\\; t^2\\; t\\; 1]\\,M\\,G$. Give it.`,
        lhs: `${name.tex}(t) =`,
        label: `${name.text}(t), the weight of ${texLabelText(g)}`,
        hints: [
          `$${name.tex}(t)$ is the row $[t^3\\; t^2\\; t\\; 1]$ times column ${j + 1} of $M$.`,
          `Column ${j + 1} of $M$ is $(${coefficients.map(texNumber).join(', ')})$: the coefficients of $t^3$, $t^2$, $t$ and $1$.`,
          `Check it against the conditions of the family: $${conditionsTeX}$ (column ${j + 1} of $R$).`,
        ],
        solution: [
          { tex: `${name.tex}(t) = [t^3\\; t^2\\; t\\; 1]\\,${matrixOf(coefficients.map((x) => [x]))} = ${polyToTeX(coefficients)}`, note: `Column ${j + 1} of M, read as coefficients.` },
          { tex: conditionsTeX, note: 'Check: its end values and slopes are what the family asks of the weight of this entry.' },
        ],
      },
      { name: name.text, expected: coefficients, conditions, degree: 3 },
    );
  });
  const names = family.geometry.map((_, j) => blendingName(kind, j).tex);
  const sumTeX = (k: number) => texSignedSum(given.geometry.map((p, j) => ({ coefficient: weights[j]!, times: texFactor(p[k]!) })));
  const evaluate = gridPart(
    {
      id: 'point',
      title: `The curve at t = ${plain(t)}`,
      prompt: `With the geometry above, where is the curve at $t = ${texNumber(t)}$?`,
      rows: labels([[`P(${texNumber(t)})`, `P(${plain(t)})`]]),
      columns: XY_COLUMNS,
      hints: [
        `Evaluate the four blending functions at $t = ${texNumber(t)}$: they are the weights of the geometry entries.`,
        `The weights are $${names.map((n, j) => `${n} = ${texNumber(weights[j]!)}`).join(',\\; ')}$.`,
        `$x = ${sumTeX(0)}$; the same weights give $y$.`,
      ],
      solution: [
        { tex: names.map((n, j) => `${n}(${texNumber(t)}) = ${texNumber(weights[j]!)}`).join(',\\quad '), note: 'The weights at this t.' },
        { tex: `x = ${sumTeX(0)} = ${texNumber(point[0]!)}`, note: 'Each x of the geometry times its weight.' },
        { tex: `y = ${sumTeX(1)} = ${texNumber(point[1]!)}` },
      ],
    },
    { expected: [point], explain: (values) => pointExplanation(values[0]!, point, weights) },
  );
  return [...blending, evaluate];
}

function pointExplanation(got: readonly Rational[], want: readonly Rational[], weights: readonly Rational[]): string | null {
  const sum = weights.reduce((acc, w) => acc.add(w), rational(0));
  const wrong = ['x', 'y'].filter((_, k) => !got[k]!.equals(want[k]!));
  if (wrong.length === 0) return null;
  const tip = sum.equals(rational(1)) ? ' The four weights add up to 1: a good check on them.' : '';
  return `Your ${wrong.join(' and ')} ${wrong.length === 1 ? 'is' : 'are'} off: ${wrong.map((axis) => `${axis} should be the weighted sum of the geometry's ${axis} values`).join('; ')}.${tip}`;
}

defineExercise({
  id: 'blending',
  title: 'Blending functions',
  order: 10,
  lesson: 'hermite',
  summary: 'Multiply [t³ t² t 1] by a basis matrix to get the blending functions, then evaluate the curve at a t.',
  generate(seed) {
    const given = blendingGiven(seed);
    const family = cubicFamily(given.kind);
    const M = familySystem(given.kind).basis;
    return {
      statement: `A ${family.name} segment: $P(t) = [t^3\\; t^2\\; t\\; 1]\\,M\\,G$ with the basis matrix $M$ and the geometry $G = (${family.geometry.join(', ')})$ below. The row times $M$ gives four polynomials, the blending functions.`,
      given: [
        `M = ${matrixOf(M)}`,
        family.geometry.map((g, j) => `${g} = (${given.geometry[j]!.map(texNumber).join(', ')})`).join(',\\quad '),
      ],
      parts: partsFor(given),
    };
  },
});

