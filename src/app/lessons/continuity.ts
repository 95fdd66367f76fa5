import { continuityAtJoin, curvatureAt, derivativeAt, matVec, norm, pointAt, solveConstraints, type Constraint } from '../../core';
import { formatNumber } from '../format';
import { defineLesson, type LessonState } from '../lesson';
import { exactValue, markerAt, segmentCoefficients, systemModel } from '../model/cubic';
import { curveSamples, withWindowAround } from '../model/scene';
import type { Badge, Overlay, SystemModel } from '../model/types';
import { hermiteHandles, moveHermiteHandle } from './hermite';

// Rows 0–3: segment a as [a(0), a(1), a′(0), a′(1)]; rows 4–7: segment b likewise.
const A = 0;
const B = 4;
const COMB_SAMPLES = 24;

const segments = (state: LessonState) => [
  segmentCoefficients('hermite', state.points.slice(A, A + 4)),
  segmentCoefficients('hermite', state.points.slice(B, B + 4)),
];

const setRows = (state: LessonState, rows: Record<number, number[]>): LessonState => ({
  ...state,
  points: state.points.map((p, i) => (rows[i] ? rows[i]!.map((x) => Number(x.toFixed(6))) : p)),
});

const snapC0 = (s: LessonState) => setRows(s, { [B]: s.points[A + 1]! });
const snapC1 = (s: LessonState) => setRows(s, { [B]: s.points[A + 1]!, [B + 2]: s.points[A + 3]! });

/** G¹: keep b′(0)'s length, turn it to a′(1)'s direction (α = |b′(0)| / |a′(1)| > 0). */
function snapG1(s: LessonState): LessonState {
  const a1 = s.points[A + 3]!;
  const length = norm(a1);
  if (length === 0) return snapC1(s);
  const alpha = norm(s.points[B + 2]!) / length || 1;
  return setRows(s, { [B]: s.points[A + 1]!, [B + 2]: a1.map((x) => alpha * x) });
}

/**
 * C²: b keeps its end point b(1) and takes position, velocity and acceleration from a at
 * the join. Those are four constraints of the general solver (values at 0 and 1, first and
 * second derivative at 0); b′(1) is then read off the solved cubic.
 */
function snapC2(s: LessonState): LessonState {
  const [a] = segments(s);
  const join = pointAt(a!, 1);
  const velocity = derivativeAt(a!, 1, 1);
  const acceleration = derivativeAt(a!, 1, 2);
  const end = s.points[B + 1]!;
  const constraints: Constraint[] = [
    { t: 0, derivative: 0 },
    { t: 1, derivative: 0 },
    { t: 0, derivative: 1 },
    { t: 0, derivative: 2 },
  ];
  const { basis } = solveConstraints(constraints);
  const b = join.map((_, k) => matVec(basis, [join[k]!, end[k]!, velocity[k]!, acceleration[k]!].map(exactValue)).map((x) => x.toNumber()));
  const endVelocity = derivativeAt(b, 1, 1);
  return setRows(s, { [B]: join, [B + 2]: velocity, [B + 3]: endVelocity });
}

function comb(segment: number[][], sign = 1): Overlay[] {
  const teeth: Overlay[] = [];
  for (let i = 0; i <= COMB_SAMPLES; i++) {
    const t = i / COMB_SAMPLES;
    const p = pointAt(segment, t);
    const v = derivativeAt(segment, t);
    const speed = norm(v);
    if (speed === 0) continue;
    const k = curvatureAt(segment, t) * sign;
    // Teeth point along the normal, length proportional to curvature.
    const normal = [-v[1]! / speed, v[0]! / speed];
    teeth.push({ kind: 'comb', points: [p, p.map((x, j) => x - normal[j]! * k * 0.6)] });
  }
  return teeth;
}

const LEVELS = ['C⁰', 'C¹', 'G¹', 'C²', 'G²'] as const;

export const continuity = defineLesson({
  id: 'continuity',
  title: 'Continuity at a join',
  order: 6,
  intro:
    '<p>Long curves are short ones joined end to end, and the eye judges the joins. <strong>Cᵏ</strong> asks that position and the first k derivatives agree exactly where segment a ends and segment b starts. ' +
    '<strong>Gᵏ</strong> asks only that the shape agrees: for G¹ the two tangents must point the same way, b′(0) = α·a′(1) with some α > 0, but may differ in length.</p>' +
    '<p>Move b’s start point and tangent tip (or a’s). The badges follow the join; the buttons snap b into each kind of continuity. The curvature comb shows C² and G² to the eye: its teeth jump where curvature does.</p>',
  commonMistake:
    'the lecture’s G¹ slide says “for some α”. α must be positive: with α < 0 the tangents are parallel but opposite, and the curve doubles back in a cusp. G¹ also does not imply C¹: a scaled tangent is G¹ but not C¹.',
  initial: () => ({
    points: [[3, 2], [2, 2], [1, 0], [0, 1], [2.3, 2.2], [4, 3.5], [1, 1], [1, 0]],
    t: 0.5,
    options: { showComb: false, showAcceleration: false },
  }),
  views: ['curve', 'notes', 'coefficients'],
  controls: [
    { type: 'toggle', key: 'showComb', label: 'Curvature comb', views: ['curve'] },
    { type: 'toggle', key: 'showAcceleration', label: 'Second derivatives at the join (÷ 6)', views: ['curve'] },
    { type: 'button', label: 'Snap to C⁰', action: snapC0 },
    { type: 'button', label: 'Snap to G¹', action: snapG1 },
    { type: 'button', label: 'Snap to C¹', action: snapC1 },
    { type: 'button', label: 'Snap to C²', action: snapC2 },
  ],
  pointLabels: () => ['a(0)', 'a(1)', "a'(0)", "a'(1)", 'b(0)', 'b(1)', "b'(0)", "b'(1)"],
  moveHandle: (state, id, position) => moveHermiteHandle(state, id, position, 'a', A) ?? moveHermiteHandle(state, id, position, 'b', B) ?? state,
  derive(state) {
    const [a, b] = segments(state) as [number[][], number[][]];
    const join = continuityAtJoin(a, b);
    const handles = [
      ...hermiteHandles(state.points.slice(A, A + 4), 'a', ['a(0)', 'a(1)', "a'(0)", "a'(1)"], A),
      ...hermiteHandles(state.points.slice(B, B + 4), 'b', ['b(0)', 'b(1)', "b'(0)", "b'(1)"], B),
    ];
    const overlays: Overlay[] = [];
    if (state.options.showComb) overlays.push(...comb(a), ...comb(b));
    if (state.options.showAcceleration) {
      const end = pointAt(a, 1);
      const start = pointAt(b, 0);
      overlays.push(
        { kind: 'vector', points: [end, end.map((x, k) => x + derivativeAt(a, 1, 2)[k]! / 6)], color: 1, label: 'a″(1)/6' },
        { kind: 'vector', points: [start, start.map((x, k) => x + derivativeAt(b, 0, 2)[k]! / 6)], color: 3, label: 'b″(0)/6' },
      );
    }
    const diff = (k: number) => join.differences[k]!.map((d) => formatNumber(d)).join(', ');
    const holds: Record<(typeof LEVELS)[number], boolean> = { 'C⁰': join.C >= 0, 'C¹': join.C >= 1, 'C²': join.C >= 2, 'G¹': join.G >= 1, 'G²': join.G >= 2 };
    const details: Record<(typeof LEVELS)[number], string> = {
      'C⁰': holds['C⁰'] ? 'b(0) = a(1)' : `b(0) − a(1) = (${diff(0)})`,
      'C¹': holds['C¹'] ? "b′(0) = a′(1)" : `b′(0) − a′(1) = (${diff(1)})`,
      'C²': holds['C²'] ? 'b″(0) = a″(1)' : `b″(0) − a″(1) = (${diff(2)})`,
      'G¹': join.alpha !== undefined ? `b′(0) = α·a′(1), α = ${formatNumber(join.alpha)}` : holds['G¹'] ? 'tangents equal' : 'tangent directions differ (or α ≤ 0)',
      'G²': holds['G²'] ? 'curvature matches at the join' : 'curvature jumps at the join',
    };
    const badges: Badge[] = LEVELS.flatMap((l) => {
      const badge = { label: l, on: holds[l], detail: details[l] };
      return l === 'C⁰' ? [badge, { label: 'G⁰', on: holds['C⁰'], detail: 'same as C⁰' }] : [badge];
    });
    const marker = markerAt(state.t <= 1 ? a : b, state.t <= 1 ? state.t : state.t - 1);
    return {
      scene: withWindowAround({
        shapes: [
          { id: 'a', segments: [a], role: 'main' },
          { id: 'b', segments: [b], role: 'alt' },
        ],
        handles,
        overlays,
        marker: { ...marker, label: state.t <= 1 ? 'a(t)' : 'b(t − 1)' },
        tRange: [0, 2],
        readouts: [`Highest: C${join.C < 0 ? ' none' : join.C}, G${join.G < 0 ? ' none' : join.G}`, ...(join.alpha !== undefined ? [`α = ${formatNumber(join.alpha)}`] : [])],
      }, () => [...handles.map((h) => h.position), ...curveSamples([a, b])]),
      badges,
      notes: [
        'Cᵏ implies Gᵏ (take α = 1), but not the other way round.',
        `Curvature at the join: a ends at ${formatNumber(curvatureAt(a, 1))}, b starts at ${formatNumber(curvatureAt(b, 0))}.`,
        'G² allows b″(0) = α²·a″(1) + β·a′(1) for some β: the extra term only changes speed along the tangent, not the bend.',
      ],
      system: bothSegments(state),
      summary: { C: join.C, G: join.G, ...(join.alpha !== undefined ? { alpha: join.alpha } : {}) },
    };
  },
});

/** Both segments' cubics side by side in the coefficients view: X_a, Y_a, X_b, Y_b. */
function bothSegments(state: LessonState): SystemModel {
  const [sa, sb] = [A, B].map((row) => systemModel('hermite', state.points.slice(row, row + 4))) as [SystemModel, SystemModel];
  const rename = (axes: SystemModel['axes'], segment: string) => axes.map((axis) => ({ ...axis, name: `${axis.name}_${segment}` }));
  return { ...sa, axes: [...rename(sa.axes, 'a'), ...rename(sb.axes, 'b')] };
}
