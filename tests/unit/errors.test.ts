import { describe, expect, it } from 'vitest';
import {
  SingularConstraintsError,
  SplineError,
  basisFromConstraints,
  bsplineBasis,
  cubicCoefficients,
  deBoor,
  lagrangeCoefficients,
  rational,
} from '../../src/core';

const codeOf = (f: () => unknown) => {
  try {
    f();
  } catch (e) {
    expect(e).toBeInstanceOf(SplineError);
    return (e as SplineError).code;
  }
  throw new Error('expected a SplineError');
};

describe('bad input raises typed errors a student can act on', () => {
  it('non-finite geometry', () => {
    expect(codeOf(() => cubicCoefficients('hermite', [1, NaN, 0, 0]))).toBe('non-finite');
    expect(codeOf(() => cubicCoefficients('bezier', [1, Infinity, 0, 0]))).toBe('non-finite');
  });
  it('wrong length', () => {
    expect(codeOf(() => cubicCoefficients('hermite', [1, 2, 3]))).toBe('wrong-length');
    expect(codeOf(() => lagrangeCoefficients([1, 2], [0, 1, 2]))).toBe('wrong-length');
  });
  it('repeated Lagrange nodes', () => {
    expect(codeOf(() => lagrangeCoefficients([1, 2, 3], [0, 1, 1]))).toBe('repeated-node');
  });
  it('singular constraints name the dependent ones', () => {
    try {
      basisFromConstraints([
        { t: 0, derivative: 0 },
        { t: 1, derivative: 0 },
        { t: 0, derivative: 0 },
        { t: 1, derivative: 1 },
      ]);
      throw new Error('no error');
    } catch (e) {
      expect(e).toBeInstanceOf(SingularConstraintsError);
      expect((e as SingularConstraintsError).dependent).toEqual([0, 2]);
      expect((e as Error).message).toMatch(/constraint 1, constraint 3 are dependent/);
    }
  });
  it('decreasing knots and a degree the knots cannot carry', () => {
    expect(codeOf(() => bsplineBasis([0, 1, 0.5, 2, 3, 4, 5, 6], 3, 0, 3.5))).toBe('bad-knots');
    expect(codeOf(() => bsplineBasis([0, 1, 2, 3], 3, 0, 1))).toBe('bad-degree');
    expect(codeOf(() => deBoor([[0, 0], [1, 1], [2, 0], [3, 1]], [0, 1, 2, 3, 4, 5, 6, 7, 8], 3, 3))).toBe('bad-knots');
  });
  it('numbers that are not numbers', () => {
    expect(codeOf(() => rational('1/0'))).toBe('bad-argument');
    expect(codeOf(() => rational('abc'))).toBe('bad-argument');
  });
  it('reads decimals as the student typed them', () => {
    expect(rational(0.1).toString()).toBe('1/10');
    expect(rational('-.5').toString()).toBe('-1/2');
    expect(rational('−3/6').toString()).toBe('-1/2');
    expect(rational('1e-3').toString()).toBe('1/1000');
  });
});
