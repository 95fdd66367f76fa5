/**
 * Deriving a basis matrix from constraints, entry by entry: the constraint matrix C (the same
 * four end conditions for every family), the family's map R from geometry to those conditions,
 * and M = C⁻¹R. One exercise per family; the classic slips (the ½ of Catmull-Rom, the 3 of
 * Bézier tangents, a transposed or reordered M) are named.
 */
import {
  ENDPOINT_CONSTRAINTS,
  constraintRow,
  cubicFamily,
  familySystem,
  matMul,
  rational,
  type CubicKind,
  type Rational,
} from '../../core';
import { commonFactor } from '../model/cubic';
import { once } from '../model/lazy';
import { texLabelText } from '../tex';
import { conditionName, explainConstraintRows, listWords, texNumber, type Pitfall } from './grade';
import { COEFFICIENT_COLUMNS, gridPart, labels } from './parts';
import { defineExercise, type ExercisePart, type Label } from './registry';
import { matrixOf, rowReduction } from './solutions';

interface FamilyText {
  order: number;
  title: string;
  /** The four conditions in words, one per row of R (plain text). */
  conditions: [string, string, string, string];
  /** The same as TeX, for the statement and the solution. */
  conditionsTeX: [string, string, string, string];
  /** Tangent rows of R with this factor left out, when forgetting it is the classic slip. */
  tangentFactor?: { factor: string; mistake: 'missing-half' | 'missing-three'; words: string };
}

const FAMILIES: Record<CubicKind, FamilyText> = {
  hermite: {
    order: 6,
    title: 'Hermite',
    // The geometry is the four conditions themselves (R = I): no R part.
    conditions: ['P(0) is given', 'P(1) is given', 'P′(0) is given', 'P′(1) is given'],
    conditionsTeX: ['P(0)', 'P(1)', "P'(0)", "P'(1)"],
  },
  'catmull-rom': {
    order: 7,
    title: 'Catmull-Rom',
    conditions: ['P(0) = pᵢ', 'P(1) = pᵢ₊₁', 'P′(0) = ½(pᵢ₊₁ − pᵢ₋₁)', 'P′(1) = ½(pᵢ₊₂ − pᵢ)'],
    conditionsTeX: ['P(0) = p_{i}', 'P(1) = p_{i+1}', "P'(0) = \\tfrac{1}{2}(p_{i+1} - p_{i-1})", "P'(1) = \\tfrac{1}{2}(p_{i+2} - p_{i})"],
    tangentFactor: { factor: '1/2', mistake: 'missing-half', words: 'the ½ in the tangents ½(pᵢ₊₁ − pᵢ₋₁) and ½(pᵢ₊₂ − pᵢ)' },
  },
  bezier: {
    order: 8,
    title: 'Bézier',
    conditions: ['P(0) = p₀', 'P(1) = p₃', 'P′(0) = 3(p₁ − p₀)', 'P′(1) = 3(p₃ − p₂)'],
    conditionsTeX: ['P(0) = p_0', 'P(1) = p_3', "P'(0) = 3(p_1 - p_0)", "P'(1) = 3(p_3 - p_2)"],
    tangentFactor: { factor: '3', mistake: 'missing-three', words: 'the 3 in the tangents 3(p₁ − p₀) and 3(p₃ − p₂)' },
  },
  bspline: {
    order: 9,
    title: 'B-spline',
    conditions: ['P(0) = (pᵢ₋₁ + 4pᵢ + pᵢ₊₁)/6', 'P(1) = (pᵢ + 4pᵢ₊₁ + pᵢ₊₂)/6', 'P′(0) = (pᵢ₊₁ − pᵢ₋₁)/2', 'P′(1) = (pᵢ₊₂ − pᵢ)/2'],
    conditionsTeX: [
      'P(0) = \\tfrac{1}{6}(p_{i-1} + 4p_{i} + p_{i+1})',
      'P(1) = \\tfrac{1}{6}(p_{i} + 4p_{i+1} + p_{i+2})',
      "P'(0) = \\tfrac{1}{2}(p_{i+1} - p_{i-1})",
      "P'(1) = \\tfrac{1}{2}(p_{i+2} - p_{i})",
    ],
  },
};

const CONDITION_ROWS: Label[] = labels([['P(0)', 'P(0)'], ['P(1)', 'P(1)'], ["P'(0)", 'P′(0)'], ["P'(1)", 'P′(1)']]);
const C = ENDPOINT_CONSTRAINTS.map((c) => constraintRow(c));
/** Solved when an exercise first needs it, not as the bundle loads. */
const hermiteBasis = once(() => familySystem('hermite').basis);

/** R with its tangent rows (3 and 4) divided by `factor`: what forgetting the factor gives. */
function withoutTangentFactor(R: readonly (readonly Rational[])[], factor: string): Rational[][] {
  const k = rational(factor);
  return R.map((row, i) => (i >= 2 ? row.map((x) => x.div(k)) : [...row]));
}

/** "C times your M should be R": which conditions the typed M breaks. */
function explainBasis(R: readonly (readonly Rational[])[]) {
  return (values: Rational[][], _entries: boolean[][], generic: string): string | null => {
    const product = matMul(C, values);
    const broken = product.flatMap((row, i) => (row.every((x, j) => x.equals(R[i]![j]!)) ? [] : [conditionName('P', ENDPOINT_CONSTRAINTS[i]!)]));
    if (broken.length === 0) return null;
    return `${generic} Check it: C times your M must give R, but it differs in ${broken.length === 1 ? 'row' : 'rows'} ${listWords(broken.map((b) => CONDITION_ROWS.findIndex((l) => l.text === b) + 1).map(String))} (${listWords(broken)}).`;
  };
}

function partsFor(kind: CubicKind): ExercisePart[] {
  const text = FAMILIES[kind];
  const family = cubicFamily(kind);
  const system = familySystem(kind);
  const R = system.geometryMap;
  const M = system.basis;
  const geometry = labels(family.geometry.map((g) => [g, texLabelText(g)] as const));
  const parts: ExercisePart[] = [
    gridPart(
      {
        id: 'constraints',
        title: 'The constraint matrix C',
        prompt: 'Every family here fixes the same four things about $P(t) = at^3 + bt^2 + ct + d$: its value and its derivative at both ends. Row $i$ of $C$ holds the coefficients of $a, b, c, d$ in condition $i$.',
        rows: CONDITION_ROWS,
        columns: COEFFICIENT_COLUMNS,
        lhs: 'C =',
        hints: [
          '$P(t) = [t^3\\; t^2\\; t\\; 1]\\,(a, b, c, d)^{\\mathsf T}$ and $P\'(t) = [3t^2\\; 2t\\; 1\\; 0]\\,(a, b, c, d)^{\\mathsf T}$.',
          'Rows 1 and 2 are $[t^3\\; t^2\\; t\\; 1]$ at $t = 0$ and at $t = 1$.',
          'Rows 3 and 4 are $[3t^2\\; 2t\\; 1\\; 0]$ at $t = 0$ and at $t = 1$.',
        ],
        solution: [{ tex: `C = ${matrixOf(C)}`, note: 'The rows [t³ t² t 1] and [3t² 2t 1 0] at t = 0 and t = 1.' }],
      },
      { expected: C, explain: explainConstraintRows(ENDPOINT_CONSTRAINTS, 'P') },
    ),
  ];
  const tangent = text.tangentFactor;
  if (kind !== 'hermite') {
    const pitfalls: Pitfall[] = tangent && tangent.mistake === 'missing-half'
      ? [{ matrix: withoutTangentFactor(R, tangent.factor), mistake: tangent.mistake, message: `Rows 3 and 4 are twice what they should be: ${tangent.words} is missing.` }]
      : [];
    parts.push(
      gridPart(
        {
          id: 'geometry-map',
          title: 'The geometry map R',
          prompt: `The ${text.title} conditions say how the four values come from the geometry: $${text.conditionsTeX.join(',\\quad ')}$. Row $i$ of $R$ holds the weight of each geometry entry in condition $i$.`,
          rows: CONDITION_ROWS,
          columns: geometry,
          lhs: 'R =',
          hints: [
            'Each condition is a combination of the geometry entries; write its weights in the columns of the entries.',
            `Row 1 is ${text.conditions[0]}; an entry that does not appear gets 0.`,
            `Rows 3 and 4: ${text.conditions[2]} and ${text.conditions[3]}. Multiply out the factor in front.`,
          ],
          solution: [
            { tex: `\\begin{aligned} ${text.conditionsTeX.map((c) => c.replace('=', '&=')).join(' \\\\ ')} \\end{aligned}`, note: 'The four conditions.' },
            { tex: `R = ${matrixOf(R)}`, note: 'Their weights, row by row.' },
          ],
        },
        {
          expected: R,
          pitfalls,
          explain: (values, entries) => {
            const wrong = entries.flatMap((row, i) => (row.every(Boolean) ? [] : [i]));
            return wrong.length ? wrong.slice(0, 2).map((i) => `Row ${i + 1} encodes ${text.conditions[i]}.`).join(' ') : null;
          },
        },
      ),
    );
  }
  const factor = commonFactor(M);
  const scaled = M.map((row) => row.map((x) => x.div(factor)));
  const basisPitfalls: Pitfall[] = tangent
    ? [{
        matrix: matMul(hermiteBasis(), withoutTangentFactor(R, tangent.factor)),
        mistake: tangent.mistake,
        message: `This is the matrix you get without ${tangent.words}: put the factor back into R and solve again.`,
      }]
    : [];
  parts.push(
    gridPart(
      {
        id: 'basis',
        title: 'The basis matrix M',
        prompt: `Solve $C\\,(a, b, c, d)^{\\mathsf T} = R\\,G$ for the coefficients: $(a, b, c, d)^{\\mathsf T} = M\\,G$ with $M = C^{-1}R$. Enter $M$ entry by entry${factor.equals(rational(1)) ? '' : ' (fractions such as −1/2 and decimals such as .5 are fine)'}.`,
        rows: labels([['a', 'a'], ['b', 'b'], ['c', 'c'], ['d', 'd']]),
        columns: geometry,
        lhs: 'M =',
        hints: [
          '$M = C^{-1}R$: row-reduce $[\\,C \\mid R\\,]$ until the left half is the identity; the right half is then $M$.',
          'Two rows come at once: the $P(0)$ condition is $d$ alone and the $P\'(0)$ condition is $c$ alone, so row $d$ of $M$ is row 1 of $R$, and row $c$ is row 3 of $R$.',
          kind === 'hermite'
            ? 'For Hermite $R = I$, so $M = C^{-1}$. Check your answer the way the lecture does: $M\\,C$ must be the identity.'
            : `Every family's $M$ is the Hermite basis matrix times its $R$: $M = ${matrixOf(hermiteBasis())}\\,R$.`,
        ],
        solution: [
          ...rowReduction(ENDPOINT_CONSTRAINTS, R, 'M'),
          ...(factor.equals(rational(1)) ? [] : [{ tex: `M = ${texNumber(factor)}${matrixOf(scaled)}`, note: 'With the common factor taken out, as it is usually written.' }]),
        ],
      },
      { expected: M, pitfalls: basisPitfalls, explain: explainBasis(R) },
    ),
  );
  return parts;
}

for (const kind of Object.keys(FAMILIES) as CubicKind[]) {
  const text = FAMILIES[kind];
  defineExercise({
    id: `basis-${kind}`,
    title: `The ${text.title} basis matrix`,
    order: text.order,
    lesson: kind,
    summary: kind === 'hermite'
      ? 'Derive the Hermite basis matrix from the four end conditions, entry by entry.'
      : `Derive the ${text.title} basis matrix: the conditions, the map R, then M = C⁻¹R.`,
    varies: false,
    generate: () => ({
      statement: kind === 'hermite'
        ? 'Derive the Hermite basis matrix $M$, which turns the geometry $G = (P(0), P(1), P\'(0), P\'(1))$ into the coefficients $a, b, c, d$ of one coordinate.'
        : `Derive the ${text.title} basis matrix $M$, which turns the geometry $G = (${cubicFamily(kind).geometry.join(', ')})$ into the coefficients $a, b, c, d$ of one coordinate.`,
      given: [kind === 'hermite' ? "G = (P(0),\\; P(1),\\; P'(0),\\; P'(1))" : `\\begin{aligned} ${text.conditionsTeX.map((c) => c.replace('=', '&=')).join(' \\\\ ')} \\end{aligned}`],
      parts: partsFor(kind),
    }),
  });
}

