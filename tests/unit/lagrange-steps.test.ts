/** The Lagrange lesson's step-by-step checks: each basis polynomial is 1 at its own node and 0 at the others. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { lagrange } from '../../src/app/lessons/lagrange';
import { defaultNodes, lagrangeExact, polyToTeX, rational } from '../../src/core';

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

  it('"All coordinates" sets each polynomial in rows of at most four terms that read, joined, as the polynomial', () => {
    fc.assert(
      fc.property(fc.array(fc.array(fc.integer({ min: -40, max: 40 }), { minLength: 3, maxLength: 3 }), { minLength: 2, maxLength: 6 }), (raw) => {
        const points = raw.map((p) => p.map((v) => v / 4));
        const tex = lagrange.derive({ ...lagrange.initial(), points }).equations!.find((e) => e.label === 'All coordinates')!.tex;
        const rows = tex.replace(/^\\begin\{aligned\} | \\end\{aligned\}$/g, '').split(' \\\\ ');
        const axes: string[][] = [];
        for (const row of rows) {
          const start = /^([xyz])\(t\) &= (.*)$/.exec(row);
          if (start) axes.push([start[2]!]);
          else axes.at(-1)!.push(/^&\\quad \{\} (.*)$/.exec(row)![1]!);
        }
        expect(axes).toHaveLength(3);
        axes.forEach((axisRows, k) => {
          const polynomial = polyToTeX(lagrangeExact(points.map((p) => rational(p[k]!)), defaultNodes(points.length)));
          expect(axisRows.join(' ')).toBe(polynomial);
          const terms = axisRows.map((row) => row.replace(/^[+-] /, '').split(/ [+-] /).length);
          expect(Math.max(...terms)).toBeLessThanOrEqual(4);
          // Rows of about equal length: no row holds two terms more than another.
          expect(Math.max(...terms) - Math.min(...terms)).toBeLessThanOrEqual(1);
        });
      }),
      { numRuns: 60 },
    );
  });

  it('six points: L₀(3) is exactly 0 (in doubles it is a rounding error, which once read as 1)', () => {
    expect(checksOf(6, [1]).find(([i, n]) => i === 0 && n === 3)?.[2]).toBe('0');
  });
});
