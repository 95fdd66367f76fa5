/**
 * Worked-solution lines shared by exercise types: a row reduction as the core recorded it, and
 * matrices and vectors as TeX.
 */
import { solveConstraints, type Constraint, type ExactMatrix, type RationalLike } from '../../core';
import { describeOperation } from '../model/cubic';
import { matrixTeX } from '../tex';
import { texNumber } from './grade';
import type { SolutionLine } from './registry';

export const matrixOf = (m: readonly (readonly RationalLike[])[], env = 'bmatrix') => matrixTeX(m.map((row) => row.map(texNumber)), env);
export const columnOf = (v: readonly RationalLike[]) => matrixOf(v.map((x) => [x]));

const augmented = (left: ExactMatrix, right: ExactMatrix) =>
  `\\left[\\,${matrixOf(left, 'matrix')} \\;\\middle|\\; ${matrixOf(right, 'matrix')}\\,\\right]`;

/**
 * Gauss–Jordan on [C | R] for the given constraints, one line per row operation, from the
 * core's recorded steps (solveConstraints(...).derivation).
 */
export function rowReduction(constraints: readonly Constraint[], right: ExactMatrix, result: string): SolutionLine[] {
  const system = solveConstraints(constraints, right);
  return [
    { tex: augmented(system.constraintMatrix, right), note: 'Write the constraint matrix beside the right side, then row-reduce until the left is the identity.' },
    // The operation above its result, so a phone shows the whole matrix.
    ...system.derivation.steps.map((step) => ({ note: `$${describeOperation(step)}$`, tex: augmented(step.left, step.right) })),
    { tex: `${result} = ${matrixOf(system.basis)}`, note: 'The right half is now the answer.' },
  ];
}
