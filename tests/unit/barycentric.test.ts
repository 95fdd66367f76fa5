// The derivative of the barycentric interpolant equals the derivative of the expanded polynomial.
import { describe, expect, it } from 'vitest';
import { barycentricDerivative, barycentricWeights, defaultNodes, derivativeFloat, evalPoly, lagrangeCoefficients } from '../../src/core';

describe('barycentricDerivative', () => {
  it('agrees with the expanded polynomial between the nodes and at them', () => {
    const values = [0.3, -1.2, 2.5, 0.8, -0.4, 1.1];
    const nodes = defaultNodes(values.length);
    const weights = barycentricWeights(nodes);
    const slope = derivativeFloat(lagrangeCoefficients(values, nodes));
    for (const t of [0, 0.25, 1, 1.5, 2.999, 3, 4.2, 5]) {
      expect(barycentricDerivative(nodes, values, weights, t)).toBeCloseTo(evalPoly(slope, t), 9);
    }
  });

  it('is exact for a straight line on uneven nodes', () => {
    const nodes = [-1, 0.5, 2, 7];
    const values = nodes.map((t) => 3 * t - 2);
    const weights = barycentricWeights(nodes);
    for (const t of [-1, 0, 0.5, 1e-10 + 2, 6]) expect(barycentricDerivative(nodes, values, weights, t)).toBeCloseTo(3, 10);
  });
});
