import { SplineError, requireFinite } from './errors';

/** Per-axis cubic (or any degree) coefficients, highest first: [[aₓ,bₓ,cₓ,dₓ], [a_y,…], …]. */
export type AxisCoefficients = readonly (readonly number[])[];

function checkCount(count: number): void {
  if (!Number.isInteger(count) || count < 2) {
    throw new SplineError('bad-argument', `A curve needs at least 2 samples; got ${count}.`);
  }
}

/**
 * Samples t = 0 … 1 uniformly into an interleaved typed array [x0, y0, (z0), x1, …].
 * Horner's rule per axis; one allocation, so a drag handler can reuse `out`.
 */
export function sampleCubic(coefficients: AxisCoefficients, count: number, out?: Float64Array): Float64Array {
  checkCount(count);
  const dim = coefficients.length;
  const result = out && out.length >= count * dim ? out : new Float64Array(count * dim);
  const step = 1 / (count - 1);
  for (let k = 0; k < dim; k++) {
    const p = coefficients[k]!;
    const degree = p.length - 1;
    if (degree === 3) {
      const a = p[0]!, b = p[1]!, c = p[2]!, d = p[3]!;
      for (let s = 0; s < count; s++) {
        const t = s * step;
        result[s * dim + k] = ((a * t + b) * t + c) * t + d;
      }
    } else {
      for (let s = 0; s < count; s++) {
        const t = s * step;
        let acc = 0;
        for (let i = 0; i <= degree; i++) acc = acc * t + p[i]!;
        result[s * dim + k] = acc;
      }
    }
  }
  return result;
}

/** Interleaved samples [x0, y0, x1, y1, …] as points [[x0, y0], …] of `dim` coordinates. */
export function interleavedToPoints(flat: ArrayLike<number>, dim: number, count = Math.floor(flat.length / dim)): number[][] {
  // Pushes in a loop: Array.from (of a subarray, or by length) per point costs ten times more (measured, V8).
  const points: number[][] = [];
  for (let i = 0; i < count; i++) {
    const point: number[] = [];
    for (let k = 0; k < dim; k++) point.push(flat[i * dim + k]!);
    points.push(point);
  }
  return points;
}

/**
 * Samples a curve made of segments (each per-axis coefficients on t ∈ [0, 1]) with `count`
 * points spread uniformly over the whole parameter range, as a spline library's getPoints does.
 */
export function samplePiecewise(segments: readonly AxisCoefficients[], count: number, out?: Float64Array): Float64Array {
  checkCount(count);
  if (segments.length === 0) throw new SplineError('wrong-length', 'A piecewise curve needs at least one segment.');
  const dim = segments[0]!.length;
  const result = out && out.length >= count * dim ? out : new Float64Array(count * dim);
  const n = segments.length;
  const step = n / (count - 1);
  // Segment by segment: each owns the samples whose global parameter u = s·step falls in
  // [index, index + 1); the last one also takes u = n.
  let s = 0;
  for (let index = 0; index < n; index++) {
    const seg = segments[index]!;
    const end = index === n - 1 ? count : Math.min(count, Math.ceil((index + 1) / step - 1e-9));
    const first = s;
    for (let k = 0; k < dim; k++) {
      const p = seg[k]!;
      if (p.length === 4) {
        const a = p[0]!, b = p[1]!, c = p[2]!, d = p[3]!;
        for (let j = first; j < end; j++) {
          const t = j * step - index;
          result[j * dim + k] = ((a * t + b) * t + c) * t + d;
        }
      } else {
        for (let j = first; j < end; j++) {
          const t = j * step - index;
          let acc = 0;
          for (let i = 0; i < p.length; i++) acc = acc * t + p[i]!;
          result[j * dim + k] = acc;
        }
      }
    }
    s = Math.max(s, end);
  }
  return result;
}

/** Power-basis cubic → its Bézier control values (an exact identity: a cubic is drawn as the Bézier it is). */
export function powerToBezier(p: readonly number[]): [number, number, number, number] {
  const [a = 0, b = 0, c = 0, d = 0] = p.length === 4 ? p : [...Array<number>(4 - p.length).fill(0), ...p];
  return [d, d + c / 3, d + (2 * c) / 3 + b / 3, a + b + c + d];
}

const MAX_DEPTH = 16;

export interface Flattening {
  /** [x0, y0, x1, y1, …] */
  points: number[];
  /** The parameter of each vertex. */
  params: number[];
}

/**
 * Adaptive flattening of any smooth parametric curve: split where the midpoint strays from
 * the chord by more than `tolerance`; a few forced levels keep it from missing a loop.
 */
export function flattenFunction(
  f: (t: number) => readonly [number, number],
  t0: number,
  t1: number,
  tolerance: number,
  minDepth = 3,
): Flattening {
  const start = f(t0);
  const result: Flattening = { points: [start[0], start[1]], params: [t0] };
  const walk = (a: number, pa: readonly [number, number], b: number, pb: readonly [number, number], depth: number) => {
    const m = (a + b) / 2;
    const pm = f(m);
    const dev = Math.hypot(pm[0] - (pa[0] + pb[0]) / 2, pm[1] - (pa[1] + pb[1]) / 2);
    if (depth >= minDepth && (dev <= tolerance || depth >= MAX_DEPTH)) {
      result.points.push(pb[0], pb[1]);
      result.params.push(b);
      return;
    }
    walk(a, pa, m, pm, depth + 1);
    walk(m, pm, b, pb, depth + 1);
  };
  walk(t0, start, t1, f(t1), 0);
  return result;
}

/** Uniform parameters t0 … t1 for `count` samples. */
export function uniformParams(t0: number, t1: number, count: number): number[] {
  checkCount(count);
  // A loop, not Array.from with a map function: that is ten times slower, and drags sample every frame.
  const params = new Array<number>(count);
  for (let i = 0; i < count; i++) params[i] = t0 + ((t1 - t0) * i) / (count - 1);
  return params;
}

/**
 * Largest distance from the true curve to the polyline through f(params), probing the
 * curve between consecutive vertices.
 */
export function maxDeviation(
  f: (t: number) => readonly [number, number],
  params: readonly number[],
  probesPerSegment = 16,
): number {
  let max = 0;
  for (let s = 0; s + 1 < params.length; s++) {
    const a = f(params[s]!);
    const b = f(params[s + 1]!);
    for (let j = 1; j < probesPerSegment; j++) {
      const p = f(params[s]! + ((params[s + 1]! - params[s]!) * j) / probesPerSegment);
      max = Math.max(max, distanceToSegment(p[0], p[1], a[0], a[1], b[0], b[1]));
    }
  }
  return max;
}

export function distanceToSegment(px: number, py: number, ax: number, ay: number, bx: number, by: number): number {
  const dx = bx - ax, dy = by - ay;
  const len2 = dx * dx + dy * dy;
  const u = len2 === 0 ? 0 : Math.max(0, Math.min(1, ((px - ax) * dx + (py - ay) * dy) / len2));
  return Math.hypot(px - (ax + u * dx), py - (ay + u * dy));
}
