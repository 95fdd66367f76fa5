// Torsion: zero exactly for planar curves (every quadratic), nonzero for a twisted cubic.
import { describe, expect, it } from 'vitest';
import { lagrangeCoefficients, torsionAt, transformCoefficients } from '../../src/core';

/** The twisted cubic (t, t², t³): x′ × x″ = (6t², −6t, 2), x‴ = (0, 0, 6), so τ = 12/(36t⁴ + 36t² + 4). */
const TWISTED_CUBIC = [[0, 0, 1, 0], [0, 1, 0, 0], [1, 0, 0, 0]];

describe('torsionAt', () => {
  it('matches the closed form on the twisted cubic', () => {
    expect(torsionAt(TWISTED_CUBIC, 0)).toBeCloseTo(3, 12);
    expect(torsionAt(TWISTED_CUBIC, 1)).toBeCloseTo(3 / 19, 12);
    expect(torsionAt(TWISTED_CUBIC, -0.5)).toBeCloseTo(12 / (36 / 16 + 9 + 4), 12);
  });

  it('is 0 for the lecture’s quadratic through (1,0,2), (1,1,1), (2,−1,3): three points span a plane', () => {
    const points = [[1, 0, 2], [1, 1, 1], [2, -1, 3]];
    const quadratic = [0, 1, 2].map((k) => lagrangeCoefficients(points.map((p) => p[k]!)));
    for (const t of [-1, 0, 0.5, 1, 2, 3]) expect(torsionAt(quadratic, t)).toBe(0);
  });

  it('is 0 for a cubic whose four points lie in one plane, and for 2D curves', () => {
    // z = x + y: coplanar points, so the cubic through them is planar.
    const planar = [[0, 0], [1, 2], [3, 1], [4, 4]].map(([x, y]) => [x!, y!, x! + y!]);
    const cubic = [0, 1, 2].map((k) => lagrangeCoefficients(planar.map((p) => p[k]!)));
    for (const t of [0, 1.5, 3]) expect(Math.abs(torsionAt(cubic, t))).toBeLessThan(1e-12);
    expect(torsionAt([[1, -2, 0, 1], [2, 0, 1, 0]], 0.3)).toBe(0);
  });

  it('is 0, not NaN, on a straight line and where the curve stops', () => {
    expect(torsionAt([[0, 1, 0], [0, 2, 1], [0, 3, 2]], 0.7)).toBe(0);
    expect(torsionAt([[1, 0, 0, 0], [0, 0, 0, 1], [0, 0, 0, 2]], 0)).toBe(0);
  });

  it('keeps its size under a rigid motion and flips sign in a mirror', () => {
    const c = Math.cos(0.7);
    const s = Math.sin(0.7);
    const rotated = transformCoefficients(TWISTED_CUBIC, { linear: [[c, -s, 0], [s, c, 0], [0, 0, 1]], translation: [2, -1, 5] });
    const mirrored = transformCoefficients(TWISTED_CUBIC, { linear: [[1, 0, 0], [0, 1, 0], [0, 0, -1]], translation: [0, 0, 0] });
    for (const t of [0, 0.4, 1]) {
      expect(torsionAt(rotated, t)).toBeCloseTo(torsionAt(TWISTED_CUBIC, t), 12);
      expect(torsionAt(mirrored, t)).toBeCloseTo(-torsionAt(TWISTED_CUBIC, t), 12);
    }
  });
});
