import { SplineError, requireFiniteAll } from './errors';

/** A point in 2D or 3D as [x, y] or [x, y, z]. */
export type Point = readonly number[];

export function lerpPoint(a: Point, b: Point, t: number): number[] {
  return a.map((x, k) => x + (b[k]! - x) * t);
}

export function subPoint(a: Point, b: Point): number[] {
  return a.map((x, k) => x - b[k]!);
}

export function scalePoint(a: Point, s: number): number[] {
  return a.map((x) => x * s);
}

export function norm(a: Point): number {
  return Math.hypot(...a);
}

/** Validates a list of control points: finite, all of one dimension, at least `min` of them. */
export function checkPoints(points: readonly Point[], min: number, what = 'control points'): number {
  if (points.length < min) {
    throw new SplineError('wrong-length', `This needs at least ${min} ${what}; it has ${points.length}.`);
  }
  const dim = points[0]!.length;
  points.forEach((p, i) => {
    if (p.length !== dim) {
      throw new SplineError('wrong-length', `Point ${i + 1} has ${p.length} coordinates but point 1 has ${dim}.`);
    }
    requireFiniteAll(p, `point ${i + 1}`);
  });
  return dim;
}

/** Per-axis view of a point list: axis k is [p0[k], p1[k], …]. */
export function axes(points: readonly Point[]): number[][] {
  const dim = points[0]?.length ?? 0;
  return Array.from({ length: dim }, (_, k) => points.map((p) => p[k]!));
}

/** A 2D/3D affine map x ↦ A·x + b, A given as rows. */
export interface AffineMap {
  linear: readonly (readonly number[])[];
  translation: readonly number[];
}

export function applyAffine(map: AffineMap, p: Point): number[] {
  return map.linear.map((row, i) => row.reduce((acc, a, j) => acc + a * p[j]!, map.translation[i]!));
}

/** Convex hull of 2D points (Andrew's monotone chain), counter-clockwise, no repeated ends. */
export function convexHull(points: readonly Point[]): number[][] {
  const ps = [...points].map((p) => [p[0]!, p[1]!]).sort((a, b) => a[0]! - b[0]! || a[1]! - b[1]!);
  if (ps.length <= 2) return ps;
  const cross = (o: number[], a: number[], b: number[]) =>
    (a[0]! - o[0]!) * (b[1]! - o[1]!) - (a[1]! - o[1]!) * (b[0]! - o[0]!);
  const chain = (list: number[][]) => {
    const out: number[][] = [];
    for (const p of list) {
      while (out.length >= 2 && cross(out[out.length - 2]!, out[out.length - 1]!, p) <= 0) out.pop();
      out.push(p);
    }
    out.pop();
    return out;
  };
  return [...chain(ps), ...chain([...ps].reverse())];
}

/** Whether a 2D point lies in a counter-clockwise convex polygon, within tolerance. */
export function insideConvex(hull: readonly Point[], p: Point, tolerance = 1e-9): boolean {
  if (hull.length < 3) return true;
  return hull.every((a, i) => {
    const b = hull[(i + 1) % hull.length]!;
    const cross = (b[0]! - a[0]!) * (p[1]! - a[1]!) - (b[1]! - a[1]!) * (p[0]! - a[0]!);
    const scale = Math.max(1, Math.hypot(b[0]! - a[0]!, b[1]! - a[1]!) * Math.hypot(...p));
    return cross >= -tolerance * scale;
  });
}
