import {
  SplineError,
  bsplineBasis,
  bsplineJoins,
  bsplinePieces,
  checkKnots,
  clampedKnots,
  continuityAtJoin,
  convexHull,
  deBoor,
  findSpan,
  knotDomain,
  pointAt,
  rational,
  uniformKnots,
  uniformParams,
  type BsplinePiece,
} from '../../core';
import { AXIS_NAMES, formatNumber, formatPoint } from '../format';
import { defineLesson, withPoint, type LessonState } from '../lesson';
import { blendingModel, markerAt, segmentCoefficients, systemModel } from '../model/cubic';
import { lazy } from '../model/lazy';
import { curveSamples, fitBounds, perAxisModel, withWindowAround } from '../model/scene';
import { locate } from '../model/spline';
import type { Badge, BlendingModel, CurveShape, Handle, LessonModel, PerAxisModel } from '../model/types';

const POINT_COUNT = 7;
const SEGMENT_COUNT = POINT_COUNT - 3;
/** Handle colour for a point outside the selected segment's geometry vector (drawn neutral). */
const NEUTRAL = 4;
const SAMPLES = 161;
const MIN_DEGREE = 1;
const MAX_DEGREE = 5;

type KnotPreset = 'uniform' | 'clamped' | 'custom';

const initial = (): LessonState => ({
  points: [[0, 0], [1, 3], [3, 4], [4, 1], [6, 0], [8, 3], [9, 5]],
  t: 1.5,
  options: {
    general: false,
    segment: '2',
    influence: 'none',
    degree: 3,
    knotPreset: 'uniform',
    // What "typed" starts from: a doubled knot at 2, to see a join lose one derivative.
    knots: '0, 0, 0, 0, 1, 2, 2, 4, 4, 4, 4',
  },
});

const isGeneral = (state: LessonState) => state.options.general === true;
const degreeOf = (state: LessonState) => Number(state.options.degree);

/** The selected segment i (1 … n−3), whose geometry vector is [p(i−1), p(i), p(i+1), p(i+2)]. */
function selectedSegment(state: LessonState): number {
  return Math.min(SEGMENT_COUNT, Math.max(1, Math.round(Number(state.options.segment)) || 1));
}

/** The point whose reach is shown, or null. */
function influencePoint(state: LessonState): number | null {
  const k = Number.parseInt(String(state.options.influence), 10);
  return Number.isInteger(k) && k >= 0 && k < state.points.length ? k : null;
}

function knotTokens(text: string): string[] {
  const tokens = text.split(/[\s,;]+/).filter(Boolean);
  if (tokens.length === 0) throw new SplineError('wrong-length', 'Type the knots as numbers separated by commas, such as 0, 0, 0, 0, 1, 2, 3, 4, 4, 4, 4.');
  return tokens;
}

const parseKnots = (text: string) => knotTokens(text).map((token) => rational(token).toNumber());

function knotsOf(state: LessonState): number[] {
  const n = state.points.length;
  const p = degreeOf(state);
  switch (state.options.knotPreset as KnotPreset) {
    case 'clamped': return clampedKnots(n, p);
    case 'custom': return parseKnots(String(state.options.knots));
    default: return uniformKnots(n, p);
  }
}

function shownKnots(state: LessonState): string {
  return state.options.knotPreset === 'custom' ? String(state.options.knots) : knotsOf(state).map((k) => formatNumber(k)).join(', ');
}

/** A typed knot vector becomes the "typed" preset; validate (checkKnots) then judges it. */
function commitKnots(state: LessonState, text: string): LessonState {
  return { ...state, options: { ...state.options, knotPreset: 'custom', knots: knotTokens(text).join(', ') } };
}

function validate(state: LessonState): string | null {
  if (!isGeneral(state)) return null;
  const p = degreeOf(state);
  if (!Number.isInteger(p) || p < MIN_DEGREE || p > MAX_DEGREE) return `Pick a degree from ${MIN_DEGREE} to ${MAX_DEGREE}.`;
  try {
    checkKnots(knotsOf(state), p, state.points.length);
    return null;
  } catch (err) {
    if (err instanceof SplineError) return err.message;
    throw err;
  }
}

const pointLabel = (k: number) => `p${k}`;

function handlesFor(state: LessonState, color: (k: number) => number): Handle[] {
  return state.points.map((p, k) => ({ id: pointLabel(k), label: pointLabel(k), position: p, color: color(k), kind: 'point', row: k }));
}

/** The four-point uniform cubic: the lecture's matrix form, segment by segment. */
function deriveUniform(state: LessonState): LessonModel {
  const pts = state.points;
  const segments = Array.from({ length: SEGMENT_COUNT }, (_, j) => segmentCoefficients('bspline', pts.slice(j, j + 4)));
  const i = selectedSegment(state);
  const first = i - 1;
  const geometry = pts.slice(first, first + 4);
  const { index, t } = locate(state.t, SEGMENT_COUNT);
  const marker = markerAt(segments[index]!, t);
  const k = influencePoint(state);
  // Segment j (0-based) reads points j … j+3, so point k reaches segments k−3 … k.
  const reached = k === null ? [] : segments.map((_, j) => j).filter((j) => j >= k - 3 && j <= k);
  const shapes: CurveShape[] = [
    { id: 'curve', segments, role: 'main' },
    ...reached.map((j): CurveShape => ({ id: `reach-${j}`, segments: [segments[j]!], role: 'highlight', label: `segment ${j + 1}` })),
  ];
  const badges: Badge[] = segments.slice(1).map((b, j) => {
    const join = continuityAtJoin(segments[j]!, b);
    return {
      label: `C² where segments ${j + 1} and ${j + 2} meet`,
      on: join.C >= 2,
      detail: join.C >= 3
        ? 'C³ here: these points happen to match the third derivative too'
        : `C${join.C < 0 ? '—' : join.C}; the third derivative jumps by ${formatPoint(join.differences[3]!)}`,
    };
  });
  const selected = segments[first]!;
  const scene = withWindowAround(
    {
      shapes,
      handles: handlesFor(state, (p) => (p >= first && p < first + 4 ? p - first : NEUTRAL)),
      overlays: [
        { kind: 'control', points: pts },
        { kind: 'hull', points: convexHull(geometry), closed: true },
      ],
      marker: { ...marker, label: 'P(t)' },
      tRange: [0, SEGMENT_COUNT],
      readouts: [
        `t = ${formatNumber(state.t, 2)} is segment ${index + 1} at local t = ${formatNumber(t, 2)}`,
        `Segment ${i} reads ${geometry.map((_, j) => pointLabel(first + j)).join(', ')}; it starts at ${formatPoint(pointAt(selected, 0))}, not at ${pointLabel(i)} ${formatPoint(pts[i]!)}`,
      ],
    },
    () => [...pts, ...curveSamples(segments)],
  );
  const model = {
    scene,
    system: systemModel('bspline', geometry, undefined, geometry.map((_, j) => `p_{${first + j}}`)),
    badges,
    notes: [
      `The joint equations are averages: segment ${i} starts at (p${first} + 4p${i} + p${i + 1})/6 and leaves it with velocity (p${i + 1} − p${first})/2. Its neighbour ends with exactly these numbers, since it reads three of the same four points.`,
      k === null
        ? 'Pick a point under “Show what a point moves”, or drag one, to see the segments it reaches.'
        : `${pointLabel(k)} enters the geometry vectors of ${reached.length} of the ${SEGMENT_COUNT} segments (${reached.map((j) => j + 1).join(', ')}); the others do not move when it does.`,
      'The blending weights at t are never negative and add up to 1, so each segment lies inside the shaded hull of its four points.',
    ],
  };
  return lazy(model, {
    blending: () => blendingModel('bspline', t, undefined, ['B_0', 'B_1', 'B_2', 'B_3']),
    perAxis: () => perAxisModel(segments, state.t),
  });
}

/** Parameters for sampling: evenly spread, plus every knot so corners land on a vertex. */
function sampleParams(knots: readonly number[], lo: number, hi: number): number[] {
  const inside = knots.filter((x) => x > lo && x < hi);
  return [...new Set([...uniformParams(lo, hi, SAMPLES), ...inside])].sort((a, b) => a - b);
}

/** The distinct knots of the domain: the marks on the basis-function plot. */
function knotMarks(knots: readonly number[], [lo, hi]: [number, number]): number[] {
  return [...new Set(knots.filter((x) => x >= lo && x <= hi))];
}

/**
 * Dragging mark `mark` moves every knot at that value (a repeated knot stays repeated),
 * snapped to a grid (0.05 on a domain of 1 to 9) and kept between its neighbours, so the
 * vector never decreases; dropping it on an inner neighbour repeats that knot.
 */
function moveKnot(state: LessonState, mark: number, t: number): LessonState {
  const knots = knotsOf(state);
  const p = degreeOf(state);
  const [lo, hi] = knotDomain(knots, p);
  const marks = knotMarks(knots, [lo, hi]);
  const value = marks[mark];
  const [below, above] = [marks[mark - 1], marks[mark + 1]];
  if (value === undefined || below === undefined || above === undefined) return state;
  const step = 10 ** Math.floor(Math.log10(hi - lo)) / 20;
  // The domain's ends stay put: a knot dropped on one would switch a control point off.
  const min = below === lo ? lo + step : below;
  const max = above === hi ? hi - step : above;
  const moved = Number(Math.min(max, Math.max(min, Math.round(t / step) * step)).toFixed(6));
  const tokens = shownKnots(state).split(', ');
  const text = knots.map((k, i) => (k === value ? formatNumber(moved, 6) : tokens[i]!)).join(', ');
  return { ...state, options: { ...state.options, knotPreset: 'custom', knots: text } };
}

function generalBlending(knots: readonly number[], p: number, n: number, params: readonly number[], t: number, domain: [number, number]): BlendingModel {
  const sampled = Array.from({ length: n }, (_, i) => ({
    label: `N_{${i},${p}}`,
    color: i % 4,
    points: params.map((u) => [u, bsplineBasis(knots, p, i, u)]),
  }));
  return {
    title: `B-spline basis functions of degree ${p}`,
    functions: [],
    sampled,
    range: domain,
    t,
    weights: sampled.map((_, i) => bsplineBasis(knots, p, i, t)),
    marks: knotMarks(knots, domain),
  };
}

function joinBadge(join: ReturnType<typeof bsplineJoins>[number], p: number): Badge {
  const c = join.continuity.C;
  const expected = p - join.multiplicity;
  // continuityAtJoin compares derivatives up to the third.
  const measured = c < 0 ? 'not even C⁰: the curve breaks here' : `C${c}${c === 3 && expected > 3 ? ' or more' : ''}`;
  return {
    label: `C² at knot t = ${formatNumber(join.t)}${join.multiplicity > 1 ? ` (×${join.multiplicity})` : ''}`,
    on: c >= 2,
    detail: `${measured}${c === expected ? ', as' : '; generic points give'} degree ${p} − multiplicity ${join.multiplicity} = ${expected}${c === expected ? ' predicts' : ''}`,
  };
}

/** Any degree on any knot vector: de Boor's algorithm and the Cox–de Boor basis functions. */
function deriveGeneral(state: LessonState): LessonModel {
  const pts = state.points;
  const n = pts.length;
  const p = degreeOf(state);
  const knots = knotsOf(state);
  const domain = knotDomain(knots, p);
  const [lo, hi] = domain;
  const t = Math.min(hi, Math.max(lo, state.t));
  const params = sampleParams(knots, lo, hi);
  const polyline = params.map((u) => deBoor(pts, knots, p, u));
  const pieces = bsplinePieces(pts, knots, p);
  const span = findSpan(knots, p, t);
  const piece = pieces.find((q) => q.span === span)!;
  const marker = markerAt(piece.coefficients, (t - piece.start) / (piece.end - piece.start));
  const k = influencePoint(state);
  // N(k, p) is non-zero on spans k … k+p: those pieces are the ones point k moves.
  const reached: BsplinePiece[] = k === null ? [] : pieces.filter((q) => q.span - p <= k && k <= q.span);
  const start = deBoor(pts, knots, p, lo);
  const end = deBoor(pts, knots, p, hi);
  const perAxis: PerAxisModel = {
    axes: pts[0]!.map((_, a) => ({ name: AXIS_NAMES[a]!, color: a, polyline: params.map((u, j) => [u, polyline[j]![a]!]) })),
    range: domain,
    t,
  };
  return {
    scene: {
      shapes: [
        { id: 'curve', polyline, role: 'main' },
        ...reached.map((q): CurveShape => ({ id: `reach-${q.span}`, segments: [q.coefficients], role: 'highlight', label: `span [${formatNumber(q.start)}, ${formatNumber(q.end)}]` })),
      ],
      handles: handlesFor(state, (i) => i % 4),
      overlays: [{ kind: 'control', points: pts }],
      marker: { ...marker, label: 'P(t)' },
      bounds: fitBounds([...pts, ...polyline]),
      tRange: domain,
      readouts: [
        `Degree ${p}, ${knots.length} knots, t from ${formatNumber(lo)} to ${formatNumber(hi)}`,
        `Starts at ${formatPoint(start)}, ends at ${formatPoint(end)}`,
      ],
    },
    blending: generalBlending(knots, p, n, params, t, domain),
    perAxis,
    badges: bsplineJoins(pts, knots, p).map((join) => joinBadge(join, p)),
    notes: [
      `${n} control points of degree ${p} need ${n} + ${p} + 1 = ${n + p + 1} knots. The curve runs from knot ${p + 1} to knot ${knots.length - p}, where exactly ${p + 1} basis functions overlap and they add up to 1.`,
      start.every((x, a) => Math.abs(x - pts[0]![a]!) < 1e-9)
        ? `The end knots are repeated ${p + 1} times, so the first basis function is 1 at the start: the curve begins exactly at p0.`
        : `The curve begins short of p0. Repeat the first and last knots ${p + 1} times (the clamped preset) to pin it to p0 and p${n - 1}.`,
      k === null
        ? 'Pick a point under “Show what a point moves”, or drag one, to see the knot spans it reaches.'
        : `${pointLabel(k)} weighs in through N(${k}, ${p}), which is non-zero on at most ${p + 1} knot spans: here ${reached.length}.`,
      p === 3 && state.options.knotPreset === 'uniform'
        ? 'Degree 3 on uniform knots is the matrix-form spline again, the same curve: untick “Any degree” to see its 1/6 basis matrix.'
        : 'Drag the triangles under the basis-function plot to move knots; drop one on its neighbour to repeat it.',
    ],
  };
}

export const bspline = defineLesson({
  id: 'bspline',
  title: 'B-splines',
  order: 9,
  intro:
    '<p>A B-spline is steered by its control points, not threaded through them. Each cubic segment is a weighted average of four neighbouring points, ' +
    'p<sub>i−1</sub>, p<sub>i</sub>, p<sub>i+1</sub>, p<sub>i+2</sub>, with weights that are never negative and always add up to 1: the segment stays inside the hull of its four points, ' +
    'and a point can only move the four segments that read it. That is <strong>local control</strong>.</p>' +
    '<p>Giving up interpolation buys smoothness. Neighbouring segments share three of their four points, and the weights 1/6, 2/3, 1/6 are exactly the ones that make position, ' +
    'velocity and acceleration agree where they meet, so every join is C², however you drag. (Catmull-Rom goes through its points and is only C¹.)</p>' +
    '<p>Tick <em>any degree</em> for the general form. A <strong>knot vector</strong> says where each basis function N<sub>i,p</sub> switches on and off; equally spaced knots give the uniform spline back. ' +
    'Repeating a knot costs one derivative of smoothness there, and repeating each end knot p + 1 times (<strong>clamping</strong>) makes the curve start at the first control point and stop at the last.</p>',
  initial,
  views: ['curve', 'notes', 'basis-matrix', 'coefficients', 'blending', 'equations', 'constraint-matrix', 'per-axis'],
  controls: [
    { type: 'toggle', key: 'general', label: 'Any degree, editable knots' },
    {
      type: 'select', key: 'segment', label: 'Segment i', views: ['curve', 'equations', 'constraint-matrix', 'basis-matrix', 'coefficients', 'notes'], shownWhen: (s) => !isGeneral(s),
      choices: Array.from({ length: SEGMENT_COUNT }, (_, j) => ({ value: String(j + 1), label: `${j + 1}: p${j} … p${j + 3}` })),
    },
    {
      type: 'select', key: 'influence', label: 'Show what a point moves', views: ['curve', 'blending', 'notes'],
      choices: [{ value: 'none', label: 'none' }, ...Array.from({ length: POINT_COUNT }, (_, k) => ({ value: String(k), label: pointLabel(k) }))],
    },
    { type: 'range', key: 'degree', label: 'Degree p', min: MIN_DEGREE, max: MAX_DEGREE, step: 1, shownWhen: isGeneral },
    {
      type: 'select', key: 'knotPreset', label: 'Knots', shownWhen: isGeneral,
      choices: [
        { value: 'uniform', label: 'uniform 0, 1, 2, …' },
        { value: 'clamped', label: 'clamped (ends repeated p + 1 times)' },
        { value: 'custom', label: 'as typed' },
      ],
    },
    { type: 'text', key: 'knots', label: 'Knot vector', shownWhen: isGeneral, value: shownKnots, commit: commitKnots },
  ],
  pointLabels: (state) => state.points.map((_, k) => pointLabel(k)),
  // Dragging a point also shows what it reaches: the point of local control.
  moveHandle: (state, id, position) => {
    const k = Number(id.slice(1));
    const moved = withPoint(state, k, position);
    return { ...moved, options: { ...moved.options, influence: String(k) } };
  },
  moveMark: (state, mark, t) => (isGeneral(state) ? moveKnot(state, mark, t) : state),
  validate,
  derive: (state) => (isGeneral(state) ? deriveGeneral(state) : deriveUniform(state)),
});
