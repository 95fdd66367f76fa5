import { SingularConstraintsError, SplineError } from './errors';
import { ONE, Rational, ZERO, rational, type RationalLike } from './rational';

/** Matrices are arrays of rows. */
export type ExactMatrix = readonly (readonly Rational[])[];

export function exactMatrix(rows: readonly (readonly RationalLike[])[]): Rational[][] {
  return rows.map((row) => row.map(rational));
}

export function identity(n: number): Rational[][] {
  return Array.from({ length: n }, (_, i) => Array.from({ length: n }, (_, j) => (i === j ? ONE : ZERO)));
}

export function transpose(a: ExactMatrix): Rational[][] {
  return (a[0] ?? []).map((_, j) => a.map((row) => row[j]!));
}

export function matMul(a: ExactMatrix, b: ExactMatrix): Rational[][] {
  const inner = b.length;
  if ((a[0]?.length ?? 0) !== inner) {
    throw new SplineError('wrong-length', `Cannot multiply a ${a.length}×${a[0]?.length ?? 0} matrix by a ${inner}×${b[0]?.length ?? 0} one.`);
  }
  return a.map((row) =>
    (b[0] ?? []).map((_, j) => row.reduce((acc, x, k) => acc.add(x.mul(b[k]![j]!)), ZERO)),
  );
}

export function matVec(a: ExactMatrix, v: readonly Rational[]): Rational[] {
  return matMul(a, v.map((x) => [x])).map((row) => row[0]!);
}

export function scaleMatrix(a: ExactMatrix, k: Rational): Rational[][] {
  return a.map((row) => row.map((x) => x.mul(k)));
}

export function matrixToStrings(a: ExactMatrix): string[][] {
  return a.map((row) => row.map((x) => x.toString()));
}

export function matrixToNumbers(a: ExactMatrix): number[][] {
  return a.map((row) => row.map((x) => x.toNumber()));
}

/** One step of Gauss–Jordan elimination, with the augmented matrix as it stands after it. */
export type RowOperation =
  | { kind: 'swap'; rows: [number, number] }
  | { kind: 'scale'; row: number; factor: Rational }
  | { kind: 'add'; target: number; source: number; factor: Rational };

export interface EliminationStep {
  operation: RowOperation;
  /** [left | right] after the operation. */
  left: Rational[][];
  right: Rational[][];
}

export interface Elimination {
  /** The solution X of A·X = B. */
  solution: Rational[][];
  steps: EliminationStep[];
}

/**
 * Solves A·X = B by Gauss–Jordan elimination, recording every row operation so a lesson can
 * show the derivation. With B = I the solution is A⁻¹ (the basis matrix for constraints A).
 */
export function gaussJordan(a: ExactMatrix, b: ExactMatrix, rowName = 'constraint'): Elimination {
  const n = a.length;
  if (a.some((row) => row.length !== n) || b.length !== n) {
    throw new SplineError('wrong-length', `Elimination needs a square system; got ${n} rows of ${a[0]?.length ?? 0}.`);
  }
  const left = a.map((row) => [...row]);
  const right = b.map((row) => [...row]);
  const steps: EliminationStep[] = [];
  const record = (operation: RowOperation) =>
    steps.push({ operation, left: left.map((r) => [...r]), right: right.map((r) => [...r]) });

  for (let col = 0; col < n; col++) {
    const pivot = left.findIndex((row, r) => r >= col && !row[col]!.isZero());
    if (pivot < 0) throw singularError(a, rowName);
    if (pivot !== col) {
      [left[col], left[pivot]] = [left[pivot]!, left[col]!];
      [right[col], right[pivot]] = [right[pivot]!, right[col]!];
      record({ kind: 'swap', rows: [col, pivot] });
    }
    const p = left[col]![col]!;
    if (!p.equals(ONE)) {
      const factor = ONE.div(p);
      left[col] = left[col]!.map((x) => x.mul(factor));
      right[col] = right[col]!.map((x) => x.mul(factor));
      record({ kind: 'scale', row: col, factor });
    }
    for (let r = 0; r < n; r++) {
      const f = left[r]![col]!;
      if (r === col || f.isZero()) continue;
      const factor = f.neg();
      left[r] = left[r]!.map((x, j) => x.add(factor.mul(left[col]![j]!)));
      right[r] = right[r]!.map((x, j) => x.add(factor.mul(right[col]![j]!)));
      record({ kind: 'add', target: r, source: col, factor });
    }
  }
  return { solution: right, steps };
}

export function inverse(a: ExactMatrix, rowName?: string): Rational[][] {
  return gaussJordan(a, identity(a.length), rowName).solution;
}

export function determinant(a: ExactMatrix): Rational {
  const m = a.map((row) => [...row]);
  let det = ONE;
  for (let col = 0; col < m.length; col++) {
    const pivot = m.findIndex((row, r) => r >= col && !row[col]!.isZero());
    if (pivot < 0) return ZERO;
    if (pivot !== col) {
      [m[col], m[pivot]] = [m[pivot]!, m[col]!];
      det = det.neg();
    }
    const p = m[col]![col]!;
    det = det.mul(p);
    for (let r = col + 1; r < m.length; r++) {
      const f = m[r]![col]!.div(p);
      m[r] = m[r]!.map((x, j) => x.sub(f.mul(m[col]![j]!)));
    }
  }
  return det;
}

/**
 * Linear relations among the rows of a singular matrix: each is a list of coefficients c
 * with Σ cᵢ·rowᵢ = 0. Found by eliminating [A | I]: a row whose left part vanishes carries
 * the combination of original rows that produced it.
 */
export function rowDependencies(a: ExactMatrix): Rational[][] {
  const n = a.length;
  const left = a.map((row) => [...row]);
  const track = identity(n);
  let rank = 0;
  for (let col = 0; col < (a[0]?.length ?? 0) && rank < n; col++) {
    const pivot = left.findIndex((row, r) => r >= rank && !row[col]!.isZero());
    if (pivot < 0) continue;
    [left[rank], left[pivot]] = [left[pivot]!, left[rank]!];
    [track[rank], track[pivot]] = [track[pivot]!, track[rank]!];
    for (let r = rank + 1; r < n; r++) {
      const f = left[r]![col]!.div(left[rank]![col]!);
      left[r] = left[r]!.map((x, j) => x.sub(f.mul(left[rank]![j]!)));
      track[r] = track[r]!.map((x, j) => x.sub(f.mul(track[rank]![j]!)));
    }
    rank++;
  }
  return track.slice(rank);
}

function singularError(a: ExactMatrix, rowName: string): SingularConstraintsError {
  const relations = rowDependencies(a);
  const dependent = [...new Set(relations.flatMap((c) => c.flatMap((x, i) => (x.isZero() ? [] : [i]))))].sort((x, y) => x - y);
  const first = relations[0] ?? [];
  const relation = first
    .flatMap((c, i) => (c.isZero() ? [] : [`${c.equals(ONE) ? '' : c.equals(ONE.neg()) ? '−' : `${c.toString()}·`}(${rowName} ${i + 1})`]))
    .join(' + ')
    .replace(/\+ −/g, '− ');
  const names = dependent.map((i) => `${rowName} ${i + 1}`).join(', ');
  return new SingularConstraintsError(
    dependent,
    `These constraints do not fix one curve: ${names} are dependent (${relation} = 0). ` +
      `Replace one of them with a condition at another t or on another derivative.`,
  );
}
