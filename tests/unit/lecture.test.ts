// Every number the lecture states, checked against the core.
import { describe, expect, it } from 'vitest';
import {
  ENDPOINT_CONSTRAINTS,
  basisMatrix,
  basisMatrixExact,
  basisFromConstraints,
  checkBasis,
  constraintMatrix,
  cubicCoefficients,
  cubicCoefficientsExact,
  exactMatrix,
  familySystem,
  identity,
  lagrangeBasisExact,
  lagrangeCoefficients,
  lagrangeExact,
  matMul,
  matrixToStrings,
  polyToTeX,
  rational,
} from '../../src/core';

const strings = (row: readonly { toString(): string }[]) => row.map(String);
const HERMITE_C = [[0, 0, 0, 1], [1, 1, 1, 1], [0, 0, 1, 0], [3, 2, 1, 0]];
const HERMITE_M = [[2, -2, 1, 1], [-3, 3, -2, -1], [0, 0, 1, 0], [1, 0, 0, 0]];

describe('Hermite (slides 34–52)', () => {
  it('builds the constraint matrix of slide 38', () => {
    expect(matrixToStrings(constraintMatrix(ENDPOINT_CONSTRAINTS))).toEqual(HERMITE_C.map(strings));
  });

  it('inverts it into the basis matrix of slide 45', () => {
    expect(basisMatrix('hermite')).toEqual(HERMITE_M);
    expect(basisFromConstraints(ENDPOINT_CONSTRAINTS)).toEqual(HERMITE_M.map(strings));
  });

  it('the hint product of slide 39 is the identity', () => {
    expect(matMul(exactMatrix(HERMITE_M), exactMatrix(HERMITE_C))).toEqual(identity(4));
    expect(checkBasis(exactMatrix(HERMITE_M), ENDPOINT_CONSTRAINTS)).toEqual(identity(4));
  });

  it('gives X(t) = 3t³ − 5t² + t + 3 for X(0)=3, X(1)=2, X′(0)=1, X′(1)=0 (slide 40)', () => {
    expect(cubicCoefficients('hermite', [3, 2, 1, 0])).toEqual([3, -5, 1, 3]);
    expect(polyToTeX(cubicCoefficientsExact('hermite', [3, 2, 1, 0]))).toBe('3t^{3} - 5t^{2} + t + 3');
  });

  it('gives Y(t) = t³ − t² + 2 for Y(0)=2, Y(1)=2, Y′(0)=0, Y′(1)=1 (slide 47)', () => {
    expect(cubicCoefficients('hermite', [2, 2, 0, 1])).toEqual([1, -1, 0, 2]);
  });

  it('has the blending functions P1…P4 of slide 52', () => {
    const columns = matrixToStrings(familySystem('hermite').basis);
    const blending = [0, 1, 2, 3].map((j) => polyToTeX(columns.map((row) => rational(row[j]!))));
    expect(blending).toEqual(['2t^{3} - 3t^{2} + 1', '-2t^{3} + 3t^{2}', 't^{3} - 2t^{2} + t', 't^{3} - t^{2}']);
  });
});

describe('Catmull-Rom (slides 62–66)', () => {
  it('has the basis matrix ½[[-1,3,-3,1],[2,-5,4,-1],[-1,0,1,0],[0,2,0,0]]', () => {
    const half = [[-1, 3, -3, 1], [2, -5, 4, -1], [-1, 0, 1, 0], [0, 2, 0, 0]].map((row) =>
      row.map((x) => rational(x).mul(rational('1/2')).toString()),
    );
    expect(basisMatrixExact('catmull-rom')).toEqual(half);
  });

  it('uses the full X(1) = a + b + c + d row (the slide drops d)', () => {
    expect(matrixToStrings(familySystem('catmull-rom').constraintMatrix)[1]).toEqual(['1', '1', '1', '1']);
  });

  it('scales the tangents with the tension', () => {
    expect(basisMatrixExact('catmull-rom', 1)[2]).toEqual(['-1', '0', '1', '0']);
  });
});

describe('Bézier and B-spline basis matrices', () => {
  it('Bézier', () => {
    expect(basisMatrix('bezier')).toEqual([[-1, 3, -3, 1], [3, -6, 3, 0], [-3, 3, 0, 0], [1, 0, 0, 0]]);
  });
  it('uniform cubic B-spline is 1/6[[-1,3,-3,1],[3,-6,3,0],[-3,0,3,0],[1,4,1,0]]', () => {
    const sixth = [[-1, 3, -3, 1], [3, -6, 3, 0], [-3, 0, 3, 0], [1, 4, 1, 0]].map((row) =>
      row.map((x) => rational(x).div(rational(6)).toString()),
    );
    expect(basisMatrixExact('bspline')).toEqual(sixth);
  });
});

describe('Lagrange (slides 23–30)', () => {
  it('builds x(t) through x(0)=1, x(1)=1, x(2)=2 in the four steps', () => {
    const [l0, l1, l2] = lagrangeBasisExact([0, 1, 2]).map((p) => p.map(String));
    expect(l0).toEqual(['1/2', '-3/2', '1']); // step 1: (t−1)(t−2)/2
    expect(l1).toEqual(['-1', '2', '0']); // step 2: −t(t−2)
    expect(l2).toEqual(['1/2', '-1/2', '0']); // t(t−1)/2, scaled by 2 in step 3
    expect(lagrangeExact([0, 0, 2]).map(String)).toEqual(['1', '-1', '0']); // step 3
    expect(lagrangeExact([1, 1, 2]).map(String)).toEqual(['1/2', '-1/2', '1']); // step 4
  });

  it('passes through (1,0,2), (1,1,1), (2,−1,3)', () => {
    expect(lagrangeCoefficients([1, 1, 2])).toEqual([0.5, -0.5, 1]);
    expect(lagrangeExact([0, 1, -1]).map(String)).toEqual(['-3/2', '5/2', '0']);
    expect(lagrangeExact([2, 1, 3]).map(String)).toEqual(['3/2', '-5/2', '2']);
  });
});
