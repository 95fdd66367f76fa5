import {
  applyAffine,
  bernstein,
  bernsteinPolynomial,
  bezierDerivative,
  bezierPoint,
  convexHull,
  deCasteljau,
  elevateDegree,
  insideConvex,
  norm,
  polyToTeX,
  polyToText,
  subPoint,
  type AffineMap,
} from '../../core';
import { formatNumber } from '../format';
import { defineLesson, withPoint, type LessonState } from '../lesson';
import { markerAt, segmentCoefficients, systemModel } from '../model/cubic';
import { plotReadings } from '../model/readings';
import { lazy, once } from '../model/lazy';
import { withWindowAround } from '../model/scene';
import type { Badge, BlendingModel, CurveShape, Handle, Overlay } from '../model/types';

const MAX_POINTS = 12;
const SAMPLES = 64;

const TRANSFORMS: Record<string, { label: string; map: AffineMap }> = {
  none: { label: 'none', map: { linear: [[1, 0], [0, 1]], translation: [0, 0] } },
  rotate: { label: 'rotate 30° about the origin and shift', map: { linear: [[Math.cos(Math.PI / 6), -Math.sin(Math.PI / 6)], [Math.sin(Math.PI / 6), Math.cos(Math.PI / 6)]], translation: [1, -2] } },
  shear: { label: 'shear x by ½y', map: { linear: [[1, 0.5], [0, 1]], translation: [0, -3] } },
  scale: { label: 'stretch x by 1.5, squash y by ½', map: { linear: [[1.5, 0], [0, 0.5]], translation: [0, -2.5] } },
};

function curvePoints(points: readonly number[][], count = SAMPLES): number[][] {
  return Array.from({ length: count }, (_, i) => bezierPoint(points, i / (count - 1)));
}

/** Bernstein blending functions B(i, n), exact, for any degree. The exact polynomials depend on the degree alone: built once per degree, not on every drag frame. */
const bernsteinFunctions = new Map<number, BlendingModel['functions']>();

function bernsteinBlending(n: number, t: number): BlendingModel {
  let functions = bernsteinFunctions.get(n);
  if (!functions) {
    functions = Array.from({ length: n + 1 }, (_, i) => {
      const p = bernsteinPolynomial(n, i);
      return { label: `B_{${i},${n}}`, color: i, coefficients: p.map((x) => x.toNumber()), tex: polyToTeX(p), text: polyToText(p) };
    });
    bernsteinFunctions.set(n, functions);
  }
  return {
    title: `Bernstein polynomials of degree ${n}`,
    functions,
    range: [0, 1],
    t,
    weights: functions.map((_, i) => bernstein(n, i, t)),
    readings: plotReadings([0, 1], (u) => functions.map((_, i) => bernstein(n, i, u))),
  };
}

export const bezier = defineLesson({
  id: 'bezier',
  title: 'Bézier curves',
  order: 8,
  intro:
    '<p>A Bézier curve is steered by control points that it mostly does not touch. It starts at p<sub>0</sub> heading towards p<sub>1</sub>, and arrives at p<sub>3</sub> coming from the direction of p<sub>2</sub>; ' +
    'in between, every point of the curve is a weighted average of the control points with weights (the Bernstein polynomials) that are never negative and always add up to 1.</p>' +
    '<p>Those two facts explain the properties below: averages with such weights stay inside the convex hull, and moving every control point by the same affine map moves the whole curve by that map. ' +
    'De Casteljau’s construction finds the point at t by nothing but repeated linear interpolation.</p>',
  initial: () => ({ points: [[0, 0], [1, 3], [4, 3.5], [5, 0.5]], t: 0.4, options: { showHull: true, showConstruction: true, transform: 'none' } }),
  views: ['curve', 'notes', 'basis-matrix', 'coefficients', 'blending'],
  controls: [
    { type: 'toggle', key: 'showHull', label: 'Convex hull', views: ['curve'] },
    { type: 'toggle', key: 'showConstruction', label: 'de Casteljau at t', views: ['curve'] },
    { type: 'select', key: 'transform', label: 'Affine map', views: ['curve', 'notes'], choices: Object.entries(TRANSFORMS).map(([value, { label }]) => ({ value, label })) },
    { type: 'button', label: 'Raise the degree (same curve)', action: (s) => (s.points.length >= MAX_POINTS ? s : { ...s, points: elevateDegree(s.points).map((p) => p.map((x) => Number(x.toFixed(6)))) }) },
  ],
  pointLabels: (state) => state.points.map((_, i) => `p${i}`),
  moveHandle: (state, id, position) => withPoint(state, Number(id.slice(1)), position),
  pointRange: [2, MAX_POINTS],
  derive(state) {
    const pts = state.points;
    const n = pts.length - 1;
    const isCubic = n === 3;
    const handles: Handle[] = pts.map((p, i) => ({ id: `p${i}`, label: `p${i}`, position: p, color: n === 3 ? i : i % 4, kind: 'point', row: i }));
    // A cubic is drawn from its coefficients: its samples serve only the window and the badges, which may go unread.
    const samples = once(() => curvePoints(pts));
    const levels = deCasteljau(pts, state.t);
    const overlays: Overlay[] = [
      { kind: 'control', points: pts },
    ];
    if (state.options.showHull) overlays.push({ kind: 'hull', points: convexHull(pts), closed: true });
    if (state.options.showConstruction) levels.slice(1, -1).forEach((level) => overlays.push({ kind: 'construction', points: level }));

    const segment = isCubic ? segmentCoefficients('bezier', pts) : null;
    const shapes: CurveShape[] = [
      segment ? { id: 'curve', segments: [segment], role: 'main' } : { id: 'curve', polyline: samples(), role: 'main' },
    ];
    const transform = TRANSFORMS[String(state.options.transform)] ?? TRANSFORMS.none!;
    let affineGap = 0;
    const mappedPoints: number[][] = [];
    if (state.options.transform !== 'none') {
      const mapped = pts.map((p) => applyAffine(transform.map, p));
      const ofMapped = curvePoints(mapped);
      const mappedCurve = samples().map((p) => applyAffine(transform.map, p));
      affineGap = Math.max(...ofMapped.map((p, i) => norm(subPoint(p, mappedCurve[i]!))));
      shapes.push({ id: 'mapped-curve', polyline: mappedCurve, role: 'ghost' }, { id: 'curve-of-mapped', polyline: ofMapped, role: 'alt' });
      overlays.push({ kind: 'control', points: mapped, color: 3 });
      mappedPoints.push(...mapped);
    }

    const badges = (): Badge[] => {
      const hull = convexHull(pts);
      const velocity0 = bezierDerivative(pts)[0]!;
      const chord0 = subPoint(pts[1]!, pts[0]!);
      const cross = velocity0[0]! * chord0[1]! - velocity0[1]! * chord0[0]!;
      const outside = samples().filter((p) => !insideConvex(hull, p, 1e-9)).length;
      const start = samples()[0]!;
      const end = samples()[samples().length - 1]!;
      return [
        { label: 'Starts at p0', on: norm(subPoint(start, pts[0]!)) < 1e-9, detail: `B(0) = (${start.map((x) => formatNumber(x)).join(', ')})` },
        { label: `Ends at p${n}`, on: norm(subPoint(end, pts[n]!)) < 1e-9, detail: `B(1) = (${end.map((x) => formatNumber(x)).join(', ')})` },
        { label: 'Tangent along p0p1', on: Math.abs(cross) < 1e-9, detail: `B′(0) = ${n}(p1 − p0) = (${velocity0.map((x) => formatNumber(x)).join(', ')})` },
        { label: 'Inside the convex hull', on: outside === 0, detail: `${SAMPLES - outside} of ${SAMPLES} samples inside` },
        ...(state.options.transform !== 'none' ? [{ label: 'Affine invariance', on: affineGap < 1e-9, detail: `curve of mapped points vs mapped curve: largest gap ${formatNumber(affineGap, 12)}` }] : []),
      ];
    };
    const point = levels[levels.length - 1]![0]!;
    const marker = segment ? markerAt(segment, state.t) : { point, tangent: bernsteinTangent(pts, state.t) };

    const scene = withWindowAround(
      {
        shapes,
        handles,
        overlays,
        marker: { ...marker, label: 'B(t)' },
        readouts: [`degree ${n} (${n + 1} control points)`, ...(state.options.showConstruction ? [`de Casteljau: ${levels.length - 1} rounds of interpolation at t = ${formatNumber(state.t)}`] : [])],
      },
      () => [...pts, ...samples(), ...mappedPoints],
    );
    return lazy(
      {
        scene,
        notes: [
          'Raising the degree adds a control point without changing the curve: each new point is a blend of two old ones.',
          isCubic ? 'The basis matrix is the Hermite one fed with P(0) = p0, P(1) = p3, P′(0) = 3(p1 − p0), P′(1) = 3(p3 − p2).' : 'The matrix views apply to the cubic (4 points); press Reset to return to it.',
          state.options.transform === 'none' ? 'Choose an affine map to compare the curve of the mapped points with the mapped curve.' : `Dashed grey: the original curve mapped point by point. Purple: the curve of the mapped control points. They coincide (${transform.label}).`,
        ],
      },
      // The system too is worked out when read: the curve-only embed never reads it.
      { blending: () => bernsteinBlending(n, state.t), badges, ...(isCubic ? { system: () => systemModel('bezier', pts) } : {}) },
    );
  },
});

/** B′(t) from the derivative's control points. */
function bernsteinTangent(points: readonly number[][], t: number): number[] {
  return bezierPoint(bezierDerivative(points), t);
}

