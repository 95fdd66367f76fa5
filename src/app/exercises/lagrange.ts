/**
 * The lecture's first exercise: the quadratic curve through three points at t = 0, 1, 2,
 * built the way the lecture does it, one basis polynomial at a time, then one sum per axis.
 */
import { lagrangeBasisExact, lagrangeExact, polyToTeX, rational, type Rational } from '../../core';
import { AXIS_NAMES } from '../format';
import { subscript, texFactor, texNumber } from './grade';
import { polynomialPart } from './parts';
import { Random } from './random';
import { defineExercise, type PolynomialPart } from './registry';

const NODES = [0, 1, 2];
const LECTURE_POINTS = [[1, 0, 2], [1, 1, 1], [2, -1, 3]];

/** Three different points with small whole coordinates, no coordinate constant (that axis would be trivial). */
export function lagrangePoints(seed: number): number[][] {
  if (seed === 0) return LECTURE_POINTS.map((p) => [...p]);
  const random = new Random(seed);
  for (;;) {
    const points = NODES.map(() => [random.int(-3, 4), random.int(-3, 4), random.int(-3, 4)]);
    const constantAxis = [0, 1, 2].some((k) => points.every((p) => p[k] === points[0]![k]));
    if (!constantAxis) return points;
  }
}

/** How a student can type factors/divisor: `(t-1)(t-2)/2`, `-t(t-2)`. */
const typedProduct = (factors: string, divisor: number) => (divisor === 1 ? factors : divisor === -1 ? `-${factors}` : `${factors}/${divisor}`);

const pointTeX = (p: readonly number[]) => `(${p.map(texNumber).join(', ')})`;

function basisPart(i: number, basis: Rational[]): PolynomialPart {
  const others = NODES.filter((j) => j !== i);
  const name = subscript('L', i);
  const factors = others.map((j) => (j === 0 ? 't' : `(t-${j})`)).join('');
  const atNode = others.reduce((acc, j) => acc * (i - j), 1);
  const conditions = NODES.map((j) => ({ t: j, derivative: 0, value: j === i ? 1 : 0 }));
  const conditionsTeX = conditions.map((c) => `L_${i}(${c.t}) = ${c.value}`).join(',\\; ');
  return polynomialPart(
    {
      id: `L${i}`,
      title: `The basis polynomial ${name}`,
      prompt: `Give the quadratic $L_${i}(t)$ with $${conditionsTeX}$.`,
      lhs: `L_${i}(t) =`,
      label: `L${i}(t)`,
      hints: [
        `$L_${i}$ must be zero at $t = ${others[0]}$ and at $t = ${others[1]}$. A quadratic with those two zeros is a multiple of one product of two factors: which?`,
        `$L_${i}(t) = k\\,${factors}$ for some number $k$. What is $${factors}$ at $t = ${i}$?`,
        `At $t = ${i}$ the product is $${atNode}$, and $L_${i}(${i})$ must be $1$: so $k = ${texNumber(rational(`1/${atNode}`))}$. You may type it as it stands: ${typedProduct(factors, atNode)}.`,
      ],
      solution: [
        {
          tex: `L_${i}(t) = \\frac{${others.map((j) => `(t-${j})`).join('')}}{${others.map((j) => `(${i}-${j})`).join('')}}`,
          note: `The factors make it zero at the other nodes; dividing by their value at $t = ${i}$ makes it one there.`,
        },
        { tex: `= \\frac{${others.map((j) => `(t-${j})`).join('')}}{${atNode}} = ${polyToTeX(basis)}` },
        { tex: conditionsTeX, note: 'Check: it meets all three conditions.' },
      ],
    },
    { name, expected: basis, conditions, degree: 2 },
  );
}

function axisPart(axis: number, values: readonly number[], basis: readonly Rational[][]): PolynomialPart {
  const name = AXIS_NAMES[axis]!;
  const sum = lagrangeExact(values, NODES);
  const conditions = NODES.map((j) => ({ t: j, derivative: 0, value: values[j]! }));
  const conditionsTeX = conditions.map((c) => `${name}(${c.t}) = ${texNumber(c.value)}`).join(',\\; ');
  const combination = values.map((v, i) => `${i === 0 ? (v < 0 ? '-' : '') : v < 0 ? ' - ' : ' + '}${Math.abs(v)}\\,L_${i}(t)`).join('');
  const substituted = values
    .flatMap((v, i) => (v === 0 ? [] : [`${v < 0 ? '-' : '+'} ${Math.abs(v) === 1 ? '' : Math.abs(v)}\\left(${polyToTeX(basis[i]!)}\\right)`]))
    .join(' ')
    .replace(/^\+ /, '');
  const power2 = values.map((v, i) => `${texFactor(v)}\\cdot ${texFactor(basis[i]![0]!)}`).join(' + ');
  return polynomialPart(
    {
      id: name,
      title: `The coordinate ${name}(t)`,
      prompt: `Now the quadratic $${name}(t)$ with $${conditionsTeX}$, from the basis polynomials.`,
      lhs: `${name}(t) =`,
      label: `${name}(t)`,
      hints: [
        `At $t = i$ every basis polynomial is zero except $L_i$, which is one. So $${name}_i\\,L_i(t)$ takes care of node $i$ and leaves the others alone.`,
        `$${name}(t) = ${combination}$.`,
        `Collect the $t^2$ terms first: $${power2} = ${texNumber(sum[0]!)}$. Then do the same for $t$ and for the constant.`,
      ],
      solution: [
        { tex: `${name}(t) = ${combination}`, note: `Each value ${name}ᵢ weights its basis polynomial.` },
        ...(substituted ? [{ tex: `= ${substituted}`, note: 'Substitute the basis polynomials.' }] : []),
        { tex: `= ${polyToTeX(sum)}`, note: 'Collect equal powers of t.' },
        { tex: conditionsTeX, note: 'Check: it passes through the three given values.' },
      ],
    },
    { name, expected: sum, conditions, degree: 2 },
  );
}

defineExercise({
  id: 'lagrange',
  title: 'A quadratic through three points',
  order: 4,
  lesson: 'lagrange',
  summary: 'Build the Lagrange basis polynomials L₀, L₁, L₂, then x(t), y(t) and z(t) through three points.',
  generate(seed) {
    const points = lagrangePoints(seed);
    const basis = lagrangeBasisExact(NODES);
    return {
      statement:
        `Find the quadratic curve $(x(t), y(t), z(t))$ that is at $P_0$ when $t = 0$, at $P_1$ when $t = 1$ and at $P_2$ when $t = 2$. ` +
        'First the three basis polynomials (each one at its own node and zero at the other two), then one sum per coordinate.',
      given: [points.map((p, i) => `P_${i} = ${pointTeX(p)}`).join(',\\qquad ')],
      parts: [
        ...NODES.map((i) => basisPart(i, basis[i]!)),
        ...[0, 1, 2].map((axis) => axisPart(axis, points.map((p) => p[axis]!), basis)),
      ],
    };
  },
});

