import { SplineError, requireLength } from './errors';
import { gaussJordan, identity, matMul, type Elimination, type ExactMatrix } from './matrix';
import { ONE, Rational, ZERO, rational, type RationalLike } from './rational';

/**
 * "The k-th derivative of X at parameter t equals constraint value j." Four of these fix a
 * cubic X(t) = a t³ + b t² + c t + d; every cubic family in the lecture is four constraints
 * plus a matrix R saying how the constraint values come from the geometry vector.
 */
export interface Constraint {
  t: RationalLike;
  derivative: number;
}

/** d^k/dt^k of [t³, t², t, 1] at t: the row of the constraint matrix for one constraint. */
export function constraintRow(constraint: Constraint, degree = 3): Rational[] {
  const { derivative: k } = constraint;
  if (!Number.isInteger(k) || k < 0 || k > degree) {
    throw new SplineError('bad-argument', `A constraint's derivative must be a whole number from 0 to ${degree}; got ${k}.`);
  }
  const t = rational(constraint.t);
  return Array.from({ length: degree + 1 }, (_, i) => {
    const power = degree - i;
    if (power < k) return ZERO;
    let factor = ONE;
    for (let j = 0; j < k; j++) factor = factor.mul(Rational.of(BigInt(power - j)));
    let value = factor;
    for (let j = 0; j < power - k; j++) value = value.mul(t);
    return value;
  });
}

export function constraintMatrix(constraints: readonly Constraint[]): Rational[][] {
  requireLength(constraints, 4, 'A cubic');
  return constraints.map((c) => constraintRow(c));
}

export interface ConstraintSystem {
  /** C: row j is constraint j applied to [a, b, c, d]. */
  constraintMatrix: Rational[][];
  /** R: constraint values = R · geometry. */
  geometryMap: Rational[][];
  /** M = C⁻¹ · R: [a, b, c, d] = M · geometry. */
  basis: Rational[][];
  /** The row reduction of [C | R] into [I | M], step by step. */
  derivation: Elimination;
}

/** The single solver behind Hermite, Catmull-Rom, Bézier, B-spline and user-made cubics. */
export function solveConstraints(
  constraints: readonly Constraint[],
  geometryMap: ExactMatrix = identity(4),
): ConstraintSystem {
  const c = constraintMatrix(constraints);
  requireLength(geometryMap, 4, 'The geometry map R');
  const derivation = gaussJordan(c, geometryMap);
  return {
    constraintMatrix: c,
    geometryMap: geometryMap.map((row) => [...row]),
    basis: derivation.solution,
    derivation,
  };
}

/** Exact inverse of the constraint matrix, as strings such as "-1/2". */
export function basisFromConstraints(constraints: readonly Constraint[]): string[][] {
  return solveConstraints(constraints).basis.map((row) => row.map(String));
}

/** M · C, which is the identity when M is the basis matrix of the constraints C. */
export function checkBasis(basis: ExactMatrix, constraints: readonly Constraint[]): Rational[][] {
  return matMul(basis, constraintMatrix(constraints));
}
