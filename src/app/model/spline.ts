/**
 * Splines made of cubic segments that each read a window of four neighbouring points
 * (Catmull-Rom, uniform B-spline): segment i runs from point i to point i+1 using
 * p(i−1), p(i), p(i+1), p(i+2).
 */
import type { CubicKind, RationalLike } from '../../core';
import { segmentCoefficients } from './cubic';

/** Open curve through every point: the missing neighbours at the ends repeat the end points. */
export function neighbourWindow(points: readonly (readonly number[])[], i: number): number[][] {
  const at = (j: number) => [...points[Math.min(points.length - 1, Math.max(0, j))]!];
  return [at(i - 1), at(i), at(i + 1), at(i + 2)];
}

export interface SplineSegment {
  /** Indices of the four points this segment reads. */
  window: number[];
  geometry: number[][];
  coefficients: number[][];
}

/** Segments p(i) → p(i+1) for i = 0 … n−2, ends padded by repeating the end points. */
export function windowedSegments(kind: CubicKind, points: readonly (readonly number[])[], tension?: RationalLike): SplineSegment[] {
  return Array.from({ length: points.length - 1 }, (_, i) => {
    const geometry = neighbourWindow(points, i);
    const window = [i - 1, i, i + 1, i + 2].map((j) => Math.min(points.length - 1, Math.max(0, j)));
    return { window, geometry, coefficients: segmentCoefficients(kind, geometry, tension) };
  });
}

/** Which segment a global parameter u ∈ [0, n] falls in, and the local t there. */
export function locate(u: number, segmentCount: number): { index: number; t: number } {
  const index = Math.min(segmentCount - 1, Math.max(0, Math.floor(u)));
  return { index, t: Math.min(1, Math.max(0, u - index)) };
}
