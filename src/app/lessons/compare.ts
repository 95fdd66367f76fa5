import { continuityAtJoin, derivativeFloat, evalPoly, rescalePoly, type JoinContinuity } from '../../core';
import { defineLesson, withPoint } from '../lesson';
import { segmentCoefficients } from '../model/cubic';
import { lazy, once } from '../model/lazy';
import { curveSamples, withWindowAround } from '../model/scene';
import { windowedSegments } from '../model/spline';
import type { Badge, CurveShape, Handle } from '../model/types';
import { polynomialThrough } from './degree';

type Points = readonly (readonly number[])[];

/** A piece of a curve and the indices of the points it reads. */
interface Piece {
  window: number[];
  coefficients: number[][];
  /** Parameters where the piece is built to pass through one of its points. */
  nodes: number[];
}

interface Family {
  id: string;
  name: string;
  /** The toggle that shows it. */
  option: string;
  color: number;
  legend: string;
  pieces: (points: Points) => Piece[];
}

const range = (from: number, count: number) => Array.from({ length: count }, (_, i) => from + i);

const FAMILIES: Family[] = [
  {
    id: 'lagrange', name: 'Lagrange', option: 'showLagrange', color: 3, legend: 'Lagrange: one polynomial of degree 6',
    // Drawn as one segment: the parameter rescaled from t ∈ [0, n − 1] to [0, 1].
    pieces: (points) => [{
      window: range(0, points.length),
      coefficients: polynomialThrough(points).map((c) => rescalePoly(c, 0, points.length - 1)),
      nodes: range(0, points.length).map((i) => i / (points.length - 1)),
    }],
  },
  {
    id: 'catmull-rom', name: 'Catmull-Rom', option: 'showCatmullRom', color: 0, legend: 'Catmull-Rom cubics',
    pieces: (points) => windowedSegments('catmull-rom', points).map(({ window, coefficients }) => ({ window, coefficients, nodes: [0, 1] })),
  },
  {
    id: 'bezier', name: 'Bézier', option: 'showBezier', color: 1, legend: 'Bézier cubics P0–P3, P3–P6',
    // Fours of points that share their ends: P0…P3, P3…P6, …
    pieces: (points) => range(0, Math.floor((points.length - 1) / 3)).map((j) => {
      const window = range(3 * j, 4);
      return { window, coefficients: segmentCoefficients('bezier', window.map((i) => points[i]!)), nodes: [0, 1] };
    }),
  },
  {
    id: 'bspline', name: 'B-spline', option: 'showBspline', color: 2, legend: 'uniform cubic B-spline',
    pieces: (points) => range(0, points.length - 3).map((j) => {
      const window = range(j, 4);
      return { window, coefficients: segmentCoefficients('bspline', window.map((i) => points[i]!)), nodes: [] };
    }),
  },
];

const SAMPLES_PER_PIECE = 64;
/** A curve "passes through" a point when it comes this close, relative to the size of the picture. */
const THROUGH_TOLERANCE = 1e-7;

/** |c(t) − p|² for a piece's per-axis polynomials, without an array per call. */
function squaredDistance(coefficients: readonly (readonly number[])[], p: readonly number[], t: number): number {
  let sum = 0;
  for (let k = 0; k < coefficients.length; k++) sum += (evalPoly(coefficients[k]!, t) - p[k]!) ** 2;
  return sum;
}

/** A bound on the piece's speed |c′(t)| over t ∈ [0, 1]: per axis, the sum of |coefficients| of x′(t). */
function speedBound(coefficients: readonly (readonly number[])[]): number {
  return Math.hypot(...coefficients.map((axis) => derivativeFloat(axis).reduce((sum, c) => sum + Math.abs(c), 0)));
}

/** Ternary search for the nearest t in [a, b] (the squared distance is taken as unimodal on so short a span). */
function nearestOn(coefficients: readonly (readonly number[])[], p: readonly number[], a: number, b: number): number {
  for (let i = 0; i < 40; i++) {
    const m1 = a + (b - a) / 3;
    const m2 = b - (b - a) / 3;
    if (squaredDistance(coefficients, p, m1) < squaredDistance(coefficients, p, m2)) b = m2;
    else a = m1;
  }
  return squaredDistance(coefficients, p, (a + b) / 2);
}

/**
 * Whether some t in [a, b] brings the piece within `tolerance` of p, given the distances dₐ, d_b
 * at the span's ends. With speed at most L, the curve on the span is at least
 * (dₐ + d_b)/2 − L·(b − a)/2 from p (`halfSpeed` is L/2), so a span that bound keeps off is
 * ruled out whole; any other is halved, down to SAMPLES_PER_PIECE spans per piece, where the
 * nearest t is searched for. Far from p one test rules out a whole piece; near it the halving
 * visits the few spans that matter: a fraction of testing every span, with the same answer.
 */
function spanComesWithin(coefficients: Piece['coefficients'], p: readonly number[], halfSpeed: number, tolerance: number, a: number, da: number, b: number, db: number): boolean {
  if ((da + db) / 2 - halfSpeed * (b - a) > tolerance) return false;
  if (b - a <= 1 / SAMPLES_PER_PIECE) return nearestOn(coefficients, p, a, b) <= tolerance ** 2;
  const m = (a + b) / 2;
  const dm = Math.sqrt(squaredDistance(coefficients, p, m));
  if (dm <= tolerance) return true;
  return spanComesWithin(coefficients, p, halfSpeed, tolerance, a, da, m, dm) || spanComesWithin(coefficients, p, halfSpeed, tolerance, m, dm, b, db);
}

/**
 * Whether the curve as drawn comes within `tolerance` of p: first at the parameters where a
 * piece is built to pass (its nodes), then anywhere else on it (`halfSpeeds` holds each piece's
 * speed bound L/2). This runs for every point and piece on every frame of a drag.
 */
function comesWithin(pieces: readonly Piece[], halfSpeeds: readonly number[], p: readonly number[], tolerance: number): boolean {
  const within = (coefficients: Piece['coefficients'], t: number) => squaredDistance(coefficients, p, t) <= tolerance ** 2;
  if (pieces.some(({ coefficients, nodes }) => nodes.some((t) => within(coefficients, t)))) return true;
  return pieces.some(({ coefficients }, j) => {
    const [d0, d1] = [0, 1].map((t) => Math.sqrt(squaredDistance(coefficients, p, t))) as [number, number];
    return d0 <= tolerance || d1 <= tolerance || spanComesWithin(coefficients, p, halfSpeeds[j]!, tolerance, 0, d0, 1, d1);
  });
}

const SUPERSCRIPTS = '⁰¹²³⁴⁵⁶⁷⁸⁹';
const level = (letter: string, k: number) => (k < 0 ? `not ${letter}⁰` : `${letter}${SUPERSCRIPTS[k] ?? k}`);
const pointNames = (indices: readonly number[]) => indices.map((i) => `P${i}`).join(', ');

/** A family's curve as drawn: its pieces. */
interface Drawn {
  family: Family;
  pieces: Piece[];
}

interface Measured extends Drawn {
  /** Indices of the points the curve passes through. */
  through: number[];
  joins: JoinContinuity[];
  weakestC: number;
  weakestG: number;
}

/** What the notes say of a family's pieces: the points they pass through and how smooth their joins are. */
function measure({ family, pieces }: Drawn, points: Points, tolerance: number): Measured {
  // The speed bound belongs to the piece: found once, not once per point.
  const halfSpeeds = pieces.map(({ coefficients }) => speedBound(coefficients) / 2);
  const through = range(0, points.length).filter((i) => comesWithin(pieces, halfSpeeds, points[i]!, tolerance));
  const joins = pieces.slice(1).map((b, j) => continuityAtJoin(pieces[j]!.coefficients, b.coefficients));
  return {
    family, pieces, through, joins,
    weakestC: Math.min(...joins.map((j) => j.C)),
    weakestG: Math.min(...joins.map((j) => j.G)),
  };
}

function interpolationBadge(m: Measured, n: number, claim: 'interpolates' | 'approximates'): Badge {
  const all = m.through.length === n;
  const reached = m.through.length === 0 ? 'passes through none of the points' : `passes through ${all ? 'every point' : pointNames(m.through)} (${m.through.length} of ${n})`;
  return { label: `${m.family.name} ${claim}`, on: claim === 'interpolates' ? all : !all, detail: reached };
}

function continuityBadge(m: Measured, wanted: number, where: string): Badge {
  const levels = `${level('C', m.weakestC)}, ${level('G', m.weakestG)}`;
  return {
    label: `${m.family.name} is ${level('C', wanted)}${where}`,
    on: m.weakestC >= wanted,
    detail: m.joins.length === 1 ? levels : `weakest of ${m.joins.length} joins: ${levels}`,
  };
}

function piecesList(indices: readonly number[]): string {
  return indices.length === 0 ? 'none' : indices.map((j) => j + 1).join(', ');
}

/** What stays true whatever the points: written once. */
const NOTES = [
  'Bézier pieces take the points in fours that share their ends: P0, P1, P2, P3 make the first piece and P3, P4, P5, P6 the second. ' +
    'The curve reaches P0, P3 and P6; the points between only pull on it.',
  'Interpolating curves (Lagrange, Catmull-Rom) pass through every point. Approximating ones (Bézier, B-spline) are pulled toward points they need not touch, and pay for it with control: ' +
    'the B-spline gets C² joins, and Bézier handles set the tangents directly.',
  'Catmull-Rom neighbours share a tangent, so their joins are C¹; B-spline neighbours also share the second derivative. Two Bézier pieces share only P3, ' +
    'unless P2, P3, P4 line up (G¹) with P3 exactly halfway (C¹).',
  'Local control: a Catmull-Rom or B-spline piece reads four neighbouring points, so one point reaches at most 4 pieces; a Bézier point belongs to one piece, or two where pieces meet. ' +
    'The Lagrange polynomial depends on every point everywhere.',
  'The lecture’s whole story in one picture: complicated curves are simple ones joined end to end. Three of these curves are chains of cubics, and a family decides only what neighbouring pieces share where they meet.',
];

const POINTS = [[0, 0], [1, 2], [3, 2.5], [4, 0.5], [5, -1], [7, -0.5], [8, 1.5]];

export const compare = defineLesson({
  id: 'compare',
  title: 'Four curves, one set of points',
  order: 10,
  intro:
    '<p>Seven points, four ways to draw a curve through them or near them. Lagrange fits one polynomial of degree 6. Catmull-Rom, Bézier and the uniform B-spline chain cubic pieces instead; ' +
    'each family has its own rule for which points a piece reads and what neighbouring pieces share where they meet.</p>' +
    '<p>Drag a point: the pieces that depend on it light up, and the badges check again, on the curves as drawn, which curves pass through the points and how smooth each join is. Switch families off to compare two at a time.</p>',
  initial: () => ({
    points: POINTS.map((p) => [...p]),
    t: 0,
    options: { showLagrange: true, showCatmullRom: true, showBezier: true, showBspline: true, lastMoved: -1 },
  }),
  views: ['curve', 'notes'],
  viewTitles: { notes: 'Who interpolates, how smooth, how local' },
  controls: FAMILIES.map((f) => ({ type: 'toggle' as const, key: f.option, label: f.name })),
  pointLabels: (state) => state.points.map((_, i) => `P${i}`),
  moveHandle: (state, id, position) => {
    const index = Number(id.slice(1));
    const moved = withPoint(state, index, position);
    return { ...moved, options: { ...moved.options, lastMoved: index } };
  },
  derive(state) {
    const points = state.points;
    const n = points.length;
    const size = Math.max(1, ...[0, 1].map((k) => Math.max(...points.map((p) => p[k]!)) - Math.min(...points.map((p) => p[k]!))));
    const drawn: Drawn[] = FAMILIES.map((family) => ({ family, pieces: family.pieces(points) }));
    // What the notes say is found when they are drawn: during a drag at a reader's pace, not every frame.
    const measured = once(() => drawn.map((d) => measure(d, points, THROUGH_TOLERANCE * size)) as [Measured, Measured, Measured, Measured]);
    const moved = Number(state.options.lastMoved);
    const dependents = (m: Drawn) => (moved >= 0 ? range(0, m.pieces.length).filter((j) => m.pieces[j]!.window.includes(moved)) : []);
    const visible = drawn.filter((m) => state.options[m.family.option]);

    const highlights: CurveShape[] = visible.flatMap((m) =>
      dependents(m).map((j) => ({ id: `hl-${m.family.id}-${j}`, segments: [m.pieces[j]!.coefficients], role: 'highlight' as const, color: m.family.color })),
    );
    const curves: CurveShape[] = visible.map((m) => ({
      id: m.family.id, segments: m.pieces.map((p) => p.coefficients), role: 'alt', color: m.family.color, label: m.family.legend,
    }));
    const handles: Handle[] = points.map((p, i) => ({ id: `p${i}`, label: `P${i}`, position: p, color: 4, kind: 'point', row: i }));
    const movedSummary = drawn.map((m) => `${m.family.name} ${dependents(m).length} of ${m.pieces.length}`).join(', ');

    const scene = withWindowAround(
      {
        shapes: [...highlights, ...curves],
        handles,
        overlays: [{ kind: 'control', points: points.map((p) => [...p]) }],
        legend: true,
        readouts: [
          moved >= 0
            ? `Pieces that depend on P${moved} are highlighted: ${movedSummary}`
            : 'Drag a point: the pieces of each curve that depend on it light up',
          'Dashed grey: the control polygon P0 → P6',
        ],
      },
      () => [...points, ...drawn.flatMap((m) => curveSamples(m.pieces.map((p) => p.coefficients), 17))],
    );
    return lazy(
      { scene, notes: NOTES },
      {
        badges: () => {
          const [lagrange, catmullRom, bezier, bspline] = measured();
          return [
            interpolationBadge(lagrange, n, 'interpolates'),
            interpolationBadge(catmullRom, n, 'interpolates'),
            interpolationBadge(bezier, n, 'approximates'),
            interpolationBadge(bspline, n, 'approximates'),
            continuityBadge(catmullRom, 1, ''),
            continuityBadge(bezier, 1, ` at P${bezier.pieces[1]?.window[0] ?? 3}`),
            continuityBadge(bspline, 2, ''),
          ];
        },
        table: () => ({
          head: ['curve', 'pieces', 'passes through', 'weakest join', moved >= 0 ? `pieces that depend on P${moved}` : 'pieces that depend on a moved point'],
          rows: measured().map((m) => [
            m.family.name,
            m.pieces.length === 1 ? '1, degree 6' : `${m.pieces.length} cubics`,
            m.through.length === n ? 'every point' : m.through.length === 0 ? 'none of the points' : pointNames(m.through),
            m.joins.length === 0 ? 'no joins: one piece' : `${level('C', m.weakestC)}, ${level('G', m.weakestG)}`,
            moved >= 0 ? `${piecesList(dependents(m))} (of ${m.pieces.length})` : 'drag a point',
          ]),
        }),
      },
    );
  },
});
