import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { hundredths } from '../../src/app/views/frame';

describe('hundredths (coordinates written into points)', () => {
  it('writes two decimals within half a hundredth of the value, never "-0.00"', () => {
    fc.assert(
      fc.property(fc.double({ min: -1e9, max: 1e9, noNaN: true }), (x) => {
        const text = hundredths(x);
        expect(text).toMatch(/^-?\d+\.\d\d$/);
        expect(text).not.toBe('-0.00');
        expect(Math.abs(Number(text) - x)).toBeLessThanOrEqual(0.005 + Math.abs(x) * 1e-15);
      }),
      { numRuns: 5000, seed: 20261225 },
    );
  });

  it('agrees with toFixed(2) away from halfway cases', () => {
    fc.assert(
      fc.property(fc.integer({ min: -10_000_000, max: 10_000_000 }), fc.double({ min: 0.1, max: 0.4, noNaN: true }), (hundreds, offset) => {
        const x = (hundreds + offset) / 100;
        expect(hundredths(x)).toBe(x.toFixed(2).replace(/^-0\.00$/, '0.00'));
      }),
      { numRuns: 5000, seed: 20261225 },
    );
  });

  it('rounds small negatives to 0.00 and leaves what no whole number holds to toFixed', () => {
    expect(hundredths(-0.004)).toBe('0.00');
    expect(hundredths(-0.006)).toBe('-0.01');
    expect(hundredths(639.999)).toBe('640.00');
    expect(hundredths(-12.3)).toBe('-12.30');
    expect(hundredths(1e300)).toBe((1e300).toFixed(2));
    expect(hundredths(NaN)).toBe('NaN');
  });
});
