/**
 * Shared pieces of curve scenes: a stable world window and per-axis plots.
 */
import { interleavedToPoints, pointAt, sampleCubic } from '../../core';
import { AXIS_NAMES } from '../format';
import { lazy } from './lazy';
import { plotReadings } from './readings';
import { locate } from './spline';
import type { CurveScene, PerAxisModel } from './types';

/**
 * A window around the points, padded and rounded outward to a coarse grid so that small
 * drags do not rescale the plot under the student's pointer.
 */
export function fitBounds(points: readonly (readonly number[])[], projection: [number, number] = [0, 1], minSpan = 2): [number, number, number, number] {
  const xs = points.map((p) => p[projection[0]]!).filter(Number.isFinite);
  const ys = points.map((p) => p[projection[1]]!).filter(Number.isFinite);
  if (xs.length === 0) return [-1, 1, -1, 1];
  let [x0, x1, y0, y1] = [Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)];
  const span = Math.max(x1 - x0, y1 - y0, minSpan);
  const pad = span * 0.2;
  const grain = 10 ** Math.floor(Math.log10(span)) / 2;
  const down = (v: number) => Math.floor(v / grain) * grain;
  const up = (v: number) => Math.ceil(v / grain) * grain;
  [x0, x1, y0, y1] = [down(x0 - pad), up(x1 + pad), down(y0 - pad), up(y1 + pad)];
  return [x0, x1, y0, y1];
}

/**
 * A scene whose window (fitBounds around what `around` gives) is found only when read: the plot
 * keeps its window while a point is dragged, so a drag frame does not sample the curve for it.
 */
export function withWindowAround(scene: Omit<CurveScene, 'bounds'>, around: () => readonly (readonly number[])[]): CurveScene {
  return lazy(scene, { bounds: () => fitBounds(around()) });
}

/** Samples of a segment list, to include the curve itself in the window. */
export function curveSamples(segments: readonly (readonly (readonly number[])[])[], perSegment = 9): number[][] {
  return segments.flatMap((seg) => interleavedToPoints(sampleCubic(seg, perSegment), seg.length));
}

/**
 * x(t), y(t), (z(t)) of a piecewise curve for the per-axis view. Segment s is a polynomial
 * in its local parameter on [0, 1], plotted over its share of `range` (default [0, n]).
 */
export function perAxisModel(
  segments: readonly (readonly (readonly number[])[])[],
  t: number,
  range: [number, number] = [0, segments.length],
  perSegment = 48,
): PerAxisModel {
  const dim = segments[0]?.length ?? 0;
  const h = (range[1] - range[0]) / segments.length;
  const axes = Array.from({ length: dim }, (_, k) => ({
    name: AXIS_NAMES[k]!,
    color: k,
    polyline: segments.flatMap((seg, s) => interleavedToPoints(sampleCubic([[h, range[0] + h * s], [...seg[k]!]], perSegment), 2)),
  }));
  const readings = plotReadings(range, (u) => {
    const at = locate((u - range[0]) / h, segments.length);
    return pointAt(segments[at.index]!, at.t);
  });
  return { axes, range, t, readings };
}
