/**
 * Every error the maths core raises. `code` lets a view pick its wording; `message` is
 * already written for a student (what is wrong, and what to change).
 */
export type SplineErrorCode =
  | 'non-finite'
  | 'wrong-length'
  | 'repeated-node'
  | 'singular'
  | 'bad-knots'
  | 'bad-degree'
  | 'bad-argument';

export class SplineError extends Error {
  readonly code: SplineErrorCode;
  constructor(code: SplineErrorCode, message: string) {
    super(message);
    this.name = 'SplineError';
    this.code = code;
  }
}

/** Raised when four (or n) constraints do not pin down a unique curve. */
export class SingularConstraintsError extends SplineError {
  /** Zero-based indices of constraints that are linear combinations of one another. */
  readonly dependent: number[];
  constructor(dependent: number[], message: string) {
    super('singular', message);
    this.name = 'SingularConstraintsError';
    this.dependent = dependent;
  }
}

export function requireFinite(value: number, what: string): number {
  if (!Number.isFinite(value)) {
    throw new SplineError('non-finite', `${what} must be a finite number, not ${String(value)}.`);
  }
  return value;
}

export function requireFiniteAll(values: readonly number[], what: string): void {
  // A plain loop: this runs on every drag frame, and the message is only built on failure.
  for (let i = 0; i < values.length; i++) {
    if (!Number.isFinite(values[i])) requireFinite(values[i]!, `${what}[${i}]`);
  }
}

export function requireLength<T>(values: readonly T[], length: number, what: string): void {
  if (values.length !== length) {
    throw new SplineError(
      'wrong-length',
      `${what} needs exactly ${length} entries; it has ${values.length}.`,
    );
  }
}
