/** The comparison lesson's "passes through" badges, checked on the curves as drawn. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { compare } from '../../src/app/lessons/compare';

const detail = (points: number[][], label: string) => {
  const model = compare.derive({ ...compare.initial(), points });
  return model.badges!.find((b) => b.label === label)!.detail;
};

describe('which curves pass through which points', () => {
  it('the lecture’s seven points: the interpolating families reach all, Bézier its piece ends, the B-spline none', () => {
    const points = compare.initial().points;
    expect(detail(points, 'Lagrange interpolates')).toContain('(7 of 7)');
    expect(detail(points, 'Catmull-Rom interpolates')).toContain('(7 of 7)');
    expect(detail(points, 'Bézier approximates')).toBe('passes through P0, P3, P6 (3 of 7)');
    expect(detail(points, 'B-spline approximates')).toBe('passes through none of the points');
  });

  it('points in a row on a line: every curve lies on it, so Bézier reaches all and the B-spline all but the ends', () => {
    fc.assert(
      fc.property(fc.double({ min: -3, max: 3, noNaN: true }), fc.double({ min: -5, max: 5, noNaN: true }), fc.double({ min: 0.25, max: 2, noNaN: true }), (slope, offset, step) => {
        const points = Array.from({ length: 7 }, (_, i) => [i * step, offset + slope * i * step]);
        expect(detail(points, 'Bézier approximates')).toContain('(7 of 7)');
        expect(detail(points, 'B-spline approximates')).toBe('passes through P1, P2, P3, P4, P5 (5 of 7)');
      }),
      { numRuns: 200 },
    );
  });

  it('any seven distinct points: Lagrange and Catmull-Rom reach every one, Bézier at least its piece ends', () => {
    const coordinate = fc.integer({ min: -20, max: 20 }).map((n) => n / 2);
    fc.assert(
      fc.property(fc.uniqueArray(fc.tuple(coordinate, coordinate), { minLength: 7, maxLength: 7, selector: ([x]) => x }), (pairs) => {
        const points = pairs.map(([x, y]) => [x, y]).sort((a, b) => a[0]! - b[0]!);
        expect(detail(points, 'Lagrange interpolates')).toContain('(7 of 7)');
        expect(detail(points, 'Catmull-Rom interpolates')).toContain('(7 of 7)');
        expect(detail(points, 'Bézier approximates')).toMatch(/P0, .*P3, .*P6/);
      }),
      { numRuns: 200 },
    );
  });
});
