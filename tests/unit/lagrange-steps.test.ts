/** The Lagrange lesson's step-by-step checks: each basis polynomial is 1 at its own node and 0 at the others. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { lagrange } from '../../src/app/lessons/lagrange';

// Beyond six points the lesson evaluates in barycentric form and writes no steps.

/** The "L_{i}(n) = v" checks written in each step, as [i, n, v]. */
function checksOf(count: number, coordinates: number[]): [number, number, string][] {
  const points = Array.from({ length: count }, (_, i) => [coordinates[i % coordinates.length]!, i, -i]);
  const model = lagrange.derive({ ...lagrange.initial(), points });
  const steps = (model.equations ?? []).filter((e) => e.label.startsWith('Step')).map((e) => e.tex);
  return steps.flatMap((tex) => [...tex.matchAll(/L_\{(\d+)\}\((\d+)\) = (-?[\d/]+)/g)].map((m) => [Number(m[1]), Number(m[2]), m[3]!] as [number, number, string]));
}

describe('Lagrange steps', () => {
  it('read 1 at the own node and 0 at every other, for 2 to 6 points (all the lesson writes out)', () => {
    fc.assert(
      fc.property(fc.integer({ min: 2, max: 6 }), fc.array(fc.integer({ min: -9, max: 9 }), { minLength: 1, maxLength: 6 }), (count, coordinates) => {
        const checks = checksOf(count, coordinates);
        expect(checks).toHaveLength(count * count);
        for (const [i, n, v] of checks) expect(v, `L_${i}(${n})`).toBe(i === n ? '1' : '0');
      }),
      { numRuns: 40 },
    );
  });

  it('six points: L₀(3) is exactly 0 (in doubles it is a rounding error, which once read as 1)', () => {
    expect(checksOf(6, [1]).find(([i, n]) => i === 0 && n === 3)?.[2]).toBe('0');
  });
});
