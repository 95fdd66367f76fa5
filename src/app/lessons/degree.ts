import {
  axes,
  barycentricDerivative,
  barycentricEval,
  barycentricWeights,
  basisMatrix,
  defaultNodes,
  derivativeAt,
  evalPoly,
  lagrangeCoefficients,
  lebesgueConstant,
  rescalePoly,
  torsionAt,
  uniformParams,
} from '../../core';
import { AXIS_NAMES, formatNumber, formatPoint } from '../format';
import { defineLesson, withPoint, type LessonState } from '../lesson';
import { plotReadings } from '../model/readings';
import { lazy, once } from '../model/lazy';
import { curveSamples, withWindowAround } from '../model/scene';
import { windowedSegments } from '../model/spline';
import type { CurveShape, Handle, PerAxisModel } from '../model/types';

const MIN_POINTS = 2;
const MAX_POINTS = 25;
/**
 * Up to this many points the polynomial is drawn from its own power coefficients. Beyond it
 * those coefficients need more digits than a double holds, and expanding them exactly costs
 * tens of milliseconds per drag frame; the barycentric form needs neither.
 */
const COEFFICIENT_LIMIT = 12;
/** Λ above this earns the ill-conditioning warning. */
const ILL_CONDITIONED = 100;
const SAMPLES_PER_GAP = 24;
/** One arrow-key step in the curve view: the size of nudge the warning talks about. */
const NUDGE = 0.1;
/** The window follows the polynomial at most this many point-spans beyond the points, so the points stay in view. */
const WINDOW_REACH = 0.25;
/** Heights that lift P1 and P3 off the page for the quadratic-versus-cubic comparison. */
const LIFT = [0, 1, 0, 1];

/**
 * Point i of the default spiral r = θ/2, spaced about one unit apart along it (θ² = 4 + 4i).
 * Each new point continues the spiral outward, so adding points never moves the old ones.
 */
function spiralPoint(i: number): number[] {
  const angle = Math.sqrt(4 + 4 * i);
  const radius = angle / 2;
  return [radius * Math.cos(angle), radius * Math.sin(angle)].map((x) => Math.round(x * 10) / 10 || 0);
}

/** Keeps the first points, adds spiral points or drops points from the end to reach `count`. */
function withPointCount(state: LessonState, count: number): LessonState {
  const n = Math.min(MAX_POINTS, Math.max(MIN_POINTS, Math.round(count)));
  const points = Array.from({ length: n }, (_, i) => state.points[i] ?? spiralPoint(i));
  return { ...state, points, t: Math.min(state.t, n - 1), options: { ...state.options, pointCount: n } };
}

/** The one polynomial through the points at t = 0, 1, …, n − 1 (the lecture's nodes), per axis, highest power first. */
export function polynomialThrough(points: readonly (readonly number[])[]): number[][] {
  const nodes = defaultNodes(points.length);
  return axes(points).map((values) => lagrangeCoefficients(values, nodes));
}

/**
 * Catmull-Rom's Lebesgue constant, max over t of Σ|bⱼ(t)| for its blending functions: the most a
 * nudge can grow. Found when first read, not when the bundle loads: every page paid 8 ms for it.
 */
const catmullRomLebesgue = once(() => {
  const m = basisMatrix('catmull-rom');
  const blending = [0, 1, 2, 3].map((j) => m.map((row) => row[j]!));
  return Math.max(...uniformParams(0, 1, 101).map((t) => blending.reduce((sum, b) => sum + Math.abs(evalPoly(b, t)), 0)));
});

/** What depends on the number of points alone, found once per count: a drag keeps the count. */
interface CountParts {
  nodes: number[];
  weights: number[];
  /** The Lebesgue constant of the nodes. */
  lebesgue: number;
  /** Where the polynomial is sampled. */
  params: number[];
}
const byCount = new Map<number, CountParts>();
function countParts(n: number): CountParts {
  let parts = byCount.get(n);
  if (!parts) {
    const nodes = defaultNodes(n);
    parts = { nodes, weights: barycentricWeights(nodes), lebesgue: lebesgueConstant(nodes), params: uniformParams(0, n - 1, (n - 1) * SAMPLES_PER_GAP + 1) };
    byCount.set(n, parts);
  }
  return parts;
}

/** The bounding box of the points: its lowest and highest x and y. */
function boxOf(points: readonly (readonly number[])[]): { lo: number[]; hi: number[] } {
  return { lo: [0, 1].map((k) => Math.min(...points.map((p) => p[k]!))), hi: [0, 1].map((k) => Math.max(...points.map((p) => p[k]!))) };
}

/** Euclidean distance of the farthest sample outside the bounding box of the points (0 when all are inside). */
function farthestOutside(samples: readonly (readonly number[])[], points: readonly (readonly number[])[]): number {
  const { lo, hi } = boxOf(points);
  return samples.reduce((far, s) => Math.max(far, Math.hypot(...[0, 1].map((k) => Math.max(0, lo[k]! - s[k]!, s[k]! - hi[k]!)))), 0);
}

function nodeList(n: number): string {
  return n <= 4 ? defaultNodes(n).join(', ') : `0, 1, …, ${n - 1}`;
}

/** Three significant digits: Λ runs from 1 to 10⁵, and its decimals mean nothing. */
function rounded(x: number): string {
  return formatNumber(Number.isFinite(x) ? Number(x.toPrecision(3)) : x);
}

function scientific(x: number): string {
  return x === 0 ? '0' : Number.isFinite(x) ? x.toExponential(1) : '—';
}

/** Why cubics and not quadratics, computed on the student's own first four points lifted into 3D. */
function twistNotes(points: readonly (readonly number[])[]): string[] {
  if (points.length < 4) return ['Why cubics: with at least 4 points, the notes compare a quadratic and a cubic in 3D here.'];
  const lifted = points.slice(0, 4).map((p, i) => [p[0]!, p[1]!, LIFT[i]!]);
  const quadratic = polynomialThrough(lifted.slice(0, 3));
  const cubic = polynomialThrough(lifted);
  const quadraticJerk = derivativeAt(quadratic, 1, 3);
  const twist = torsionAt(cubic, 1.5);
  const flat = Math.abs(twist) < 1e-9;
  return [
    `Why cubics, in 3D: lift P1 and P3 to z = 1 (P0 and P2 stay at z = 0). The quadratic through P0, P1, P2 has x‴(t) = ${formatPoint(quadraticJerk)} at every t, ` +
      `so x′ · (x″ × x‴) = 0 and its torsion is ${formatNumber(torsionAt(quadratic, 1))}: three points always span a plane, and a quadratic can never leave it.`,
    flat
      ? 'The cubic through P0…P3 has torsion 0 here: these four lifted points happen to lie in one plane. Move one of them and the cubic twists.'
      : `The cubic through P0…P3 has torsion τ(1.5) = ${rounded(twist)} ≠ 0: it twists out of every plane. ` +
        'Cubic is the lowest degree that can do that; every degree above it adds only wiggle and cost.',
  ];
}

export const degree = defineLesson({
  id: 'degree',
  title: 'Why cubics',
  order: 3,
  intro:
    '<p>Through any n points there is exactly one polynomial of degree n − 1: give point i the parameter t = i and solve. So why not draw every curve as one polynomial? ' +
    'Slide n up and watch three things grow together: the degree, the work for every sample, and the <strong>wiggle</strong> between the points, where a small move of any one point now shakes the whole curve.</p>' +
    '<p>The dashed curve passes through the same points with Catmull-Rom cubics: however many points there are, every piece stays degree 3. ' +
    'Why three and not two? A quadratic never leaves a plane; the notes show it with torsion.</p>',
  initial: () => ({ points: defaultNodes(6).map(spiralPoint), t: 2.5, options: { pointCount: 6, showPiecewise: true } }),
  views: ['curve', 'per-axis', 'notes'],
  viewTitles: { 'per-axis': 'The one polynomial, coordinate by coordinate', notes: 'Degree, cost and wiggle' },
  controls: [
    { type: 'range', key: 'pointCount', label: 'Points n', min: MIN_POINTS, max: MAX_POINTS, step: 1 },
    { type: 'toggle', key: 'showPiecewise', label: 'Catmull-Rom cubics through the same points', views: ['curve', 'notes'] },
  ],
  pointRange: [MIN_POINTS, MAX_POINTS],
  onOptionChange: (state, key) => (key === 'pointCount' ? withPointCount(state, Number(state.options.pointCount)) : state),
  pointLabels: (state) => state.points.map((_, i) => `P${i} (t = ${i})`),
  moveHandle: (state, id, position) => withPoint(state, Number(id.slice(1)), position),
  validate(state) {
    const n = state.options.pointCount;
    if (typeof n !== 'number' || !Number.isInteger(n) || n < MIN_POINTS || n > MAX_POINTS) return `Choose ${MIN_POINTS} to ${MAX_POINTS} points.`;
    return state.points.length === n ? null : `There are ${state.points.length} points but n is ${n}.`;
  },
  derive(state) {
    const points = state.points;
    const n = points.length;
    const last = n - 1;
    const t = Math.min(Math.max(state.t, 0), last);
    const { nodes, weights, lebesgue, params } = countParts(n);
    const values = axes(points);
    const at = (u: number) => values.map((v) => barycentricEval(nodes, v, weights, u));
    const samples = params.map(at);

    const label = `one polynomial of degree ${last}`;
    let polynomial: CurveShape;
    let drawnWith: string;
    if (n <= COEFFICIENT_LIMIT) {
      const segment = polynomialThrough(points).map((c) => rescalePoly(c, 0, last));
      const gap = Math.max(...params.map((u, s) => Math.max(...segment.map((c, k) => Math.abs(evalPoly(c, u / last) - samples[s]![k]!)))));
      polynomial = { id: 'polynomial', segments: [segment], role: 'main', label };
      drawnWith = `Drawn from its ${n} coefficients with Horner (largest gap to the barycentric form: ${scientific(gap)})`;
    } else {
      polynomial = { id: 'polynomial', polyline: samples, role: 'main', label };
      drawnWith = `Drawn by barycentric evaluation: above ${COEFFICIENT_LIMIT} points the expanded coefficients lose digits`;
    }

    const pieces = windowedSegments('catmull-rom', points).map((s) => s.coefficients);
    const pieceSamples = once(() => curveSamples(pieces, 17));
    const shapes: CurveShape[] = [polynomial];
    if (state.options.showPiecewise) shapes.push({ id: 'catmull-rom', segments: pieces, role: 'alt', label: `${pieces.length} Catmull-Rom cubic${pieces.length === 1 ? '' : 's'}` });

    // The window follows the wiggle only a little way, so a wild polynomial cannot shrink the points to a dot.
    const reined = () => {
      const { lo, hi } = boxOf(points);
      const reach = WINDOW_REACH * Math.max(hi[0]! - lo[0]!, hi[1]! - lo[1]!, 1);
      return samples.map((s) => s.map((x, k) => Math.min(hi[k]! + reach, Math.max(lo[k]! - reach, x))));
    };
    const handles: Handle[] = points.map((p, i) => ({ id: `p${i}`, label: `P${i}`, position: p, color: i % 4, kind: 'point', row: i }));

    const perAxis = (): PerAxisModel => ({
      axes: values.map((_, k) => ({ name: AXIS_NAMES[k]!, color: k, polyline: params.map((u, s) => [u, samples[s]![k]!]) })),
      range: [0, last],
      t,
      readings: plotReadings([0, last], at),
    });
    const scene = withWindowAround(
      {
        shapes,
        handles,
        overlays: [],
        marker: { point: at(t), tangent: values.map((v) => barycentricDerivative(nodes, v, weights, t)), label: 'P(t)' },
        tRange: [0, last],
        legend: true,
        readouts: [
          `${n} points at t = ${nodeList(n)}: one polynomial of degree ${last}`,
          `Horner, per sample and coordinate: ${last} multiply-add${last === 1 ? '' : 's'} for it, 3 for any cubic piece`,
          drawnWith,
          `Lebesgue constant Λ ≈ ${rounded(lebesgue)}`,
        ],
      },
      () => [...points, ...pieceSamples(), ...reined()],
    );
    const table = () => ({
      head: ['', 'one polynomial', 'Catmull-Rom cubics'],
      rows: [
        ['degree', String(last), '3'],
        ['pieces', '1', String(pieces.length)],
        ['multiply-adds per sample and axis', String(last), '3'],
        ['Lebesgue constant Λ', rounded(lebesgue), rounded(catmullRomLebesgue())],
        ['overshoot past the points’ box', rounded(farthestOutside(samples, points)), rounded(farthestOutside(pieceSamples(), points))],
        ['moving one point changes', 'the whole curve', `at most ${Math.min(4, pieces.length)} piece${pieces.length === 1 ? '' : 's'}`],
      ],
    });
    const notes = () => [
      `Each extra point raises the degree by one, so every sample costs one more multiply-add per coordinate, and for equally spaced t the Lebesgue constant Λ roughly doubles. ` +
        `The Catmull-Rom pieces stay cubic: 3 multiply-adds, and a nudge grows by at most ${rounded(catmullRomLebesgue())}, however many points there are.`,
      'The one polynomial answers to every point at once, so dragging any point moves all of it; a Catmull-Rom piece listens only to the four points around it.',
      ...twistNotes(points),
    ];
    const warning =
      lebesgue > ILL_CONDITIONED
        ? `Ill-conditioned: Λ ≈ ${rounded(lebesgue)} for ${n} equally spaced nodes. Nudging the points by ${NUDGE} (one arrow-key step) can move the polynomial by up to ` +
          `${rounded(lebesgue * NUDGE)} between the nodes; the Catmull-Rom pieces move by at most ${rounded(catmullRomLebesgue() * NUDGE)}.`
        : null;
    // The notes and their table sit below the first screen: a drag computes them only once they are read.
    return lazy({ scene, ...(warning ? { warning } : {}) }, { perAxis, table, notes });
  },
});
