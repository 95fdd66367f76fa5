/** Reading what a student types into a number field. */
import { SplineError, rational } from '../core';

/** Largest coordinate a student may type; stored and linked states use the same bound. */
export const MAX_COORDINATE = 1e9;

export function parseNumberField(text: string): number {
  // Fractions like -1/2 are welcome; the core reads them exactly.
  const value = rational(text).toNumber();
  if (!Number.isFinite(value) || Math.abs(value) > MAX_COORDINATE) {
    throw new SplineError('non-finite', `“${text.trim().slice(0, 24)}” is too large: use values between −1e9 and 1e9.`);
  }
  return value;
}
