import { defineLesson, withPoint, type LessonState } from '../lesson';
import { blendingModel, markerAt, segmentCoefficients, systemModel } from '../model/cubic';
import { lazy } from '../model/lazy';
import { curveSamples, perAxisModel, withWindowAround } from '../model/scene';
import type { Handle } from '../model/types';

const sub = (a: readonly number[], b: readonly number[]) => a.map((x, k) => x - b[k]!);
const add = (a: readonly number[], b: readonly number[]) => a.map((x, k) => x + b[k]!);

/** Hermite geometry [P(0), P(1), P'(0), P'(1)] as handles: tangents drawn from their end points. */
export function hermiteHandles(points: readonly number[][], prefix = '', labels = ['P(0)', 'P(1)', "P'(0)", "P'(1)"], firstRow = 0): Handle[] {
  const [p0, p1, d0, d1] = points as [number[], number[], number[], number[]];
  return [
    { id: `${prefix}p0`, label: labels[0]!, position: p0, color: 0, kind: 'point', row: firstRow },
    { id: `${prefix}p1`, label: labels[1]!, position: p1, color: 1, kind: 'point', row: firstRow + 1 },
    { id: `${prefix}d0`, label: labels[2]!, position: add(p0, d0), anchor: p0, color: 2, kind: 'tangent', row: firstRow + 2 },
    { id: `${prefix}d1`, label: labels[3]!, position: add(p1, d1), anchor: p1, color: 3, kind: 'tangent', row: firstRow + 3 },
  ];
}

/** Moving an end point carries its tangent along; moving a tangent tip changes the derivative. */
export function moveHermiteHandle(state: LessonState, id: string, position: number[], prefix = '', firstRow = 0): LessonState | null {
  const local = id.startsWith(prefix) ? id.slice(prefix.length) : null;
  const p = state.points;
  switch (local) {
    case 'p0': return withPoint(state, firstRow, position);
    case 'p1': return withPoint(state, firstRow + 1, position);
    case 'd0': return withPoint(state, firstRow + 2, sub(position, p[firstRow]!));
    case 'd1': return withPoint(state, firstRow + 3, sub(position, p[firstRow + 1]!));
    default: return null;
  }
}

export const hermite = defineLesson({
  id: 'hermite',
  title: 'Hermite curves',
  order: 5,
  intro:
    '<p>Pin down a cubic by what happens at its two ends: where it starts and stops, and which way (and how fast) it leaves and arrives. ' +
    'Those four facts are four linear equations in <em>a, b, c, d</em>. Solving them once, for symbols instead of numbers, gives the <strong>basis matrix</strong>; ' +
    'its columns, read as polynomials in t, are the <strong>blending functions</strong> that weight each end condition.</p>' +
    '<p>Drag the end points and the tangent tips, or type exact values in the table. The defaults are the lecture’s example: X(0)=3, X(1)=2, X′(0)=1, X′(1)=0 and Y(0)=2, Y(1)=2, Y′(0)=0, Y′(1)=1.</p>',
  commonMistake:
    'the lecture’s exercise slide lists the Y conditions as “X′(0) = 0, X′(1) = 1”; they are Y′(0) and Y′(1). With them, Y(t) = t³ − t² + 2.',
  initial: () => ({ points: [[3, 2], [2, 2], [1, 0], [0, 1]], t: 0.5, options: {} }),
  views: ['curve', 'equations', 'constraint-matrix', 'basis-matrix', 'coefficients', 'blending', 'per-axis'],
  steps: [
    { title: 'Four conditions at the ends', views: ['curve'], idea: true, notes: 'Ask the room: how many numbers does a cubic coordinate need? Four. So four conditions, two at each end: position and velocity.' },
    { title: 'The constraint equations', views: ['curve', 'equations'], notes: 'Differentiate at³ + bt² + ct + d once, then substitute t = 0 and t = 1. Each condition is one linear equation in a, b, c, d.' },
    { title: 'Matrix form', views: ['curve', 'constraint-matrix'], notes: 'Stack the four rows: C·[a b c d]ᵀ equals the geometry vector. C does not depend on the numbers, only on which conditions we chose.' },
    { title: 'The inverse: the basis matrix', views: ['basis-matrix'], notes: 'Invert C once and for all. M = C⁻¹ turns any geometry vector straight into coefficients. Open the derivation to row-reduce it live.' },
    { title: 'The coefficients', views: ['coefficients', 'per-axis'], notes: 'With the lecture numbers: X(t) = 3t³ − 5t² + t + 3 and Y(t) = t³ − t² + 2. Check X(0) = 3 and X′(1) = 0 on the plot.' },
    { title: 'Blending functions', views: ['blending'], notes: 'Read M by columns: each column is the polynomial that weights one geometry entry. Note P1 + P2 = 1: the end points alone always average correctly.' },
    { title: 'The curve', views: ['curve', 'blending'], notes: 'Drag a tangent tip and watch its blending function’s weight; play t to follow the point along the curve.' },
  ],
  pointLabels: () => ['P(0)', 'P(1)', "P'(0)", "P'(1)"],
  moveHandle: (state, id, position) => moveHermiteHandle(state, id, position) ?? state,
  derive(state) {
    const segment = segmentCoefficients('hermite', state.points);
    const handles = hermiteHandles(state.points);
    const marker = markerAt(segment, state.t);
    const scene = withWindowAround(
      { shapes: [{ id: 'curve', segments: [segment], role: 'main' }], handles, overlays: [], marker: { ...marker, label: 'P(t)' } },
      () => [...handles.map((h) => h.position), ...curveSamples([segment])],
    );
    return lazy(
      { scene, system: systemModel('hermite', state.points) },
      {
        blending: () => blendingModel('hermite', state.t, undefined, ['P_1', 'P_2', 'P_3', 'P_4']),
        perAxis: () => perAxisModel([segment], state.t),
      },
    );
  },
});
