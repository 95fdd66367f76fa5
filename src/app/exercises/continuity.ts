/**
 * Continuity at a join of two Hermite segments: given the first segment, the student chooses
 * the second one's start point and start tangent for a G⁰ join, a C¹ join, a G¹ join with a
 * given α, a G¹ join that is not C¹, and a C⁰ corner, by typing them or by dragging them in a
 * small curve view (join-view.ts draws the figure described here). The answer is graded from
 * the two curves with the core's continuityAtJoin; "G⁰ confused with matching tangents",
 * "C¹ confused with G¹" and "G¹ with α < 0" are named.
 */
import { Rational, continuityAtJoin, interleavedToPoints, rational, sampleCubic } from '../../core';
import { formatNumber } from '../format';
import { segmentCoefficients } from '../model/cubic';
import { fitBounds } from '../model/scene';
import { boxSpan, clampToBox, fitAlong, growBox, inBox, keepToBox, scaleBox, toFigureShape, type Box } from './figure-window';
import { plain, readGrid, texNumber } from './grade';
import { XY_COLUMNS, labels } from './parts';
import { Random } from './random';
import { defineExercise, type FigureHandle, type FigureMark, type FigureScene, type Grade, type GridFigure, type GridPart, type Label } from './registry';

export interface ContinuityGiven {
  /** First segment: P₁(0), P₁(1), P₁′(0), P₁′(1). */
  first: number[][];
  /** The second segment's far end: P₂(1), P₂′(1). */
  end: number[][];
  /** The α asked for in the G¹ part. */
  alpha: string;
}

const LECTURE: ContinuityGiven = { first: [[3, 2], [2, 2], [1, 0], [0, 1]], end: [[4, 1], [1, 0]], alpha: '2' };

export function continuityGiven(seed: number): ContinuityGiven {
  if (seed === 0) return { first: LECTURE.first.map((p) => [...p]), end: LECTURE.end.map((p) => [...p]), alpha: LECTURE.alpha };
  const random = new Random(seed);
  const tangent = () => {
    for (;;) {
      const v = random.point(-2, 2);
      if (v[0] !== 0 || v[1] !== 0) return v;
    }
  };
  return {
    first: [random.point(-2, 3), random.point(-2, 3), tangent(), tangent()],
    end: [random.point(-2, 4), tangent()],
    alpha: random.pick(['2', '3', '1/2']),
  };
}

export type JoinTarget = 'g0' | 'corner' | 'c1' | 'g1-alpha' | 'g1-not-c1';

const ROWS: Label[] = labels([['P_2(0)', 'P₂(0)'], ["P_2'(0)", 'P₂′(0)']]);
const pointText = (p: readonly Rational[]) => `(${p.map(plain).join(', ')})`;
const pointTeX = (p: readonly (number | Rational)[]) => `(${p.map((x) => texNumber(x)).join(', ')})`;

/** b = α·a for some α (a ≠ 0), or null if b is not a multiple of a. */
function multipleOf(b: readonly Rational[], a: readonly Rational[]): Rational | null {
  const k = a.findIndex((x) => !x.isZero());
  if (k < 0) return null;
  const alpha = b[k]!.div(a[k]!);
  return b.every((x, i) => x.equals(a[i]!.mul(alpha))) ? alpha : null;
}

/** Reads a grid, allowing the tangent row to be left empty (G⁰ does not ask for it). */
function readJoin(input: string[][], tangentOptional: boolean): [Rational[], Rational[] | null] | null {
  const emptyTangent = tangentOptional && (input[1] ?? []).every((text) => text.trim() === '');
  const typed = readGrid(emptyTangent ? input.slice(0, 1) : input);
  if (!typed) return null;
  return [typed[0]!, emptyTangent ? null : typed[1]!];
}

const G0_SAME = 'For a join of two segments G⁰ and C⁰ are the same condition: the end point of the first equals the start point of the second.';

/** G⁰: only the start point is marked; the tangent row may be anything, or empty. */
function gradeG0(start: Rational[], tangent: Rational[] | null, given: ContinuityGiven, G: number): Grade {
  const joinPoint = given.first[1]!.map(rational);
  const incoming = given.first[3]!.map(rational);
  const entries = [start.map((x, i) => x.equals(joinPoint[i]!))];
  if (G >= 0) {
    const also = tangent && tangent.every((x, i) => x.equals(incoming[i]!)) ? ' Your tangents match as well, so this join happens to be C¹ too; G⁰ does not ask for that.' : '';
    return { correct: true, score: 1, entries, message: `Correct: the join is G⁰, P₂(0) = P₁(1) = ${pointText(joinPoint)}. ${G0_SAME}${also}` };
  }
  const wrong = (message: string, mistake?: string): Grade => ({ correct: false, score: 0, entries, message, ...(mistake ? { mistake } : {}) });
  const tangentLike = start.every((x, i) => x.equals(incoming[i]!));
  if (tangentLike) {
    return wrong(`Your P₂(0) = ${pointText(start)} is P₁′(1), the tangent at the end of the first segment. G⁰ is about positions, not tangents: the second segment must start where the first ends, P₂(0) = P₁(1) = ${pointText(joinPoint)}.`, 'g0-confused-with-tangents');
  }
  const alpha = tangent ? multipleOf(tangent, incoming) : null;
  if (alpha !== null && alpha.sign() > 0) {
    const matched = alpha.equals(rational(1)) ? 'P₂′(0) = P₁′(1)' : `P₂′(0) = ${plain(alpha)} × P₁′(1)`;
    return wrong(`You matched the tangents (${matched}), but the positions do not meet: P₂(0) = ${pointText(start)}, P₁(1) = ${pointText(joinPoint)}. G⁰ is not about tangents (that is what G¹ and C¹ add); it asks only that the second segment start where the first ends. ${G0_SAME}`, 'g0-confused-with-tangents');
  }
  return wrong(`Your P₂(0) = ${pointText(start)}, but for G⁰ the second segment must start where the first ends, at P₁(1) = ${pointText(joinPoint)}. ${G0_SAME}`);
}

/**
 * Marks a start point and tangent (rows P₂(0), P₂′(0); columns x, y), typed or dragged, for
 * one target. Credit: one half for the position (C⁰), one half for the tangent condition; for
 * G⁰ the position is all there is.
 */
export function gradeJoin(input: string[][], given: ContinuityGiven, target: JoinTarget): Grade {
  const read = readJoin(input, target === 'g0');
  if (!read) {
    const what = target === 'g0' ? 'both coordinates of the start point' : 'both coordinates of the start point and of the start tangent';
    return { correct: false, score: 0, message: `Fill in ${what}, as numbers such as 2, −1/2 or 0.5.`, unreadable: true, entries: input.map((row) => row.map(() => false)) };
  }
  const [start, typedTangent] = read;
  const first = given.first.map((p) => p.map(rational));
  const joinPoint = first[1]!;
  const incoming = first[3]!;
  const alphaAsked = rational(given.alpha);
  // G⁰ with no tangent typed: any tangent gives the same answer; the incoming one keeps the curve tidy.
  const tangent = typedTangent ?? incoming;
  const second = [start, given.end[0]!.map(rational), tangent, given.end[1]!.map(rational)];
  const join = continuityAtJoin(
    segmentCoefficients('hermite', given.first),
    segmentCoefficients('hermite', second.map((p) => p.map((x) => x.toNumber()))),
  );
  if (target === 'g0') return gradeG0(start, typedTangent, given, join.G);
  const positionOk = join.C >= 0;
  const alpha = multipleOf(tangent, incoming);
  const tangentOk =
    target === 'corner' ? join.G < 1
    : target === 'c1' ? join.C >= 1
    : target === 'g1-alpha' ? join.G >= 1 && alpha !== null && alpha.equals(alphaAsked)
    : join.G >= 1 && join.C < 1;
  const entries = [start.map((x, i) => x.equals(joinPoint[i]!)), tangent.map(() => tangentOk)];
  const score = ((positionOk ? 1 : 0) + (positionOk && tangentOk ? 1 : 0)) / 2;
  if (!positionOk) {
    return { correct: false, score, entries, message: `Your P₂(0) = ${pointText(start)}, but the second segment must start where the first ends, at P₁(1) = ${pointText(joinPoint)}: without that the join is not even C⁰.` };
  }
  if (tangentOk) {
    const what = target === 'corner' ? 'C⁰ and not G¹: the curve turns a corner there' : target === 'c1' ? 'C¹: same point, same tangent' : `G¹ with α = ${plain(alpha!)}`;
    return { correct: true, score: 1, entries, message: `Correct: the join is ${what}.` };
  }
  const scaled = (k: Rational) => pointText(incoming.map((x) => x.mul(k)));
  const fail = (message: string, mistake?: string): Grade => ({ correct: false, score, entries, message, ...(mistake ? { mistake } : {}) });
  const backwards = alpha !== null && alpha.sign() < 0;
  const backwardsMessage = `Your tangent is ${plain(alpha ?? 0)} × P₁′(1): it points backwards. G¹ needs α > 0; with α < 0 the curve doubles back on itself at the join.`;
  switch (target) {
    case 'corner':
      return fail(`Your tangent is ${alpha ? `${plain(alpha)} × P₁′(1)` : 'along P₁′(1)'}, so the join is G¹ (smooth). For a corner, choose a start tangent that is not a positive multiple of P₁′(1) = ${pointText(incoming)}.`);
    case 'c1':
      if (backwards) return fail(`${backwardsMessage} C¹ needs P₂′(0) = P₁′(1) = ${pointText(incoming)}.`, 'g1-negative-alpha');
      if (alpha !== null) return fail(`Your tangent is ${plain(alpha)} × P₁′(1): that join is G¹ (same direction), but C¹ needs the very same tangent, P₂′(0) = P₁′(1) = ${pointText(incoming)}.`, 'c1-confused-with-g1');
      return fail(`Your P₂′(0) = ${pointText(tangent)}; for C¹ it must equal P₁′(1) = ${pointText(incoming)}.`);
    case 'g1-alpha':
      if (backwards) return fail(backwardsMessage, 'g1-negative-alpha');
      if (alpha !== null && alpha.equals(rational(1))) return fail(`That is P₁′(1) itself (α = 1), which makes the join C¹. Here α = ${plain(alphaAsked)}: P₂′(0) = ${plain(alphaAsked)} × P₁′(1) = ${scaled(alphaAsked)}.`, 'c1-confused-with-g1');
      if (alpha !== null) return fail(`Your tangent is ${plain(alpha)} × P₁′(1): G¹, but α = ${plain(alphaAsked)} is asked for.`);
      return fail(`Your P₂′(0) = ${pointText(tangent)} is not a multiple of P₁′(1) = ${pointText(incoming)}, so the curve has a corner. G¹ with α = ${plain(alphaAsked)} needs ${scaled(alphaAsked)}.`);
    case 'g1-not-c1':
      if (backwards) return fail(backwardsMessage, 'g1-negative-alpha');
      if (alpha !== null) return fail('That is P₁′(1) itself (α = 1): the join is C¹. It is G¹ too, but the part asks for a join that is G¹ and not C¹: scale the tangent by a positive α other than 1.', 'c1-confused-with-g1');
      return fail(`Your P₂′(0) = ${pointText(tangent)} is not a multiple of P₁′(1) = ${pointText(incoming)}, so the curve has a corner. G¹ needs P₂′(0) = α P₁′(1) with α > 0.`);
  }
}

// ---------------------------------------------------------------------------------------------
// The figure: the first segment fixed, the second segment's P₂(0) and the tip of P₂′(0) draggable.

/** Dragging and the arrow keys move in halves, so a dragged answer stays readable. */
const HALF = Rational.of(1n, 2n);
const BIG_STEP = rational(2);
const CURVE_SAMPLES = 64;

const floorDiv = (a: bigint, b: bigint) => (a >= 0n ? a / b : -((-a + b - 1n) / b));
/** The nearest half. */
export const toHalf = (x: number): Rational => Rational.of(BigInt(Math.round(x * 2)), 2n);
/** The next half above (direction 1) or below (−1) x, or x ± 2 on the half grid with `big`. */
export function stepHalf(x: Rational, direction: number, big = false): Rational {
  if (direction === 0) return x;
  const twice = x.mul(rational(2));
  if (big) return toHalf(twice.toNumber() / 2).add(direction > 0 ? BIG_STEP : BIG_STEP.neg());
  const k = direction > 0 ? floorDiv(twice.num, twice.den) + 1n : -floorDiv(-twice.num, twice.den) - 1n;
  return Rational.of(k, 2n);
}

const add = (a: readonly Rational[], b: readonly Rational[]) => a.map((x, i) => x.add(b[i]!));
const sub = (a: readonly Rational[], b: readonly Rational[]) => a.map((x, i) => x.sub(b[i]!));
const numbers = (p: readonly Rational[]) => p.map((x) => x.toNumber());

/**
 * Where the figure starts while nothing is typed: P₂(0) halfway between the join and P₂(1), or
 * near the join, clear of the given points and the first curve; P₂′(0) the far end's tangent or
 * another short one, never along P₁′(1) and with its tip clear of everything. So the start
 * answers nothing but the corner, and no handle starts on top of a given point or label.
 */
export function joinStart(g: ContinuityGiven): [Rational[], Rational[]] {
  const join = joinOf(g);
  const far = g.end[0]!.map(rational);
  const incoming = incomingOf(g);
  const curve = sampleCubic(segmentCoefficients('hermite', g.first), 17);
  const obstacles: number[][] = [
    g.first[0]!, g.first[1]!, g.end[0]!,
    ...[0.25, 0.5, 0.75, 1].map((s) => g.first[1]!.map((x, k) => x + s * g.first[3]![k]!)),
    ...Array.from({ length: 17 }, (_, i) => [curve[2 * i]!, curve[2 * i + 1]!]),
  ];
  const clearance = (p: readonly Rational[], also: readonly number[][] = []) =>
    Math.min(...[...obstacles, ...also].map((q) => Math.hypot(p[0]!.toNumber() - q[0]!, p[1]!.toNumber() - q[1]!)));
  /** The first candidate with room enough, else the roomiest (the first of equals). */
  const roomiest = (candidates: Rational[][], room: (p: Rational[]) => number, enough: number) => {
    const first = candidates.find((p) => room(p) >= enough);
    if (first) return first;
    return candidates.reduce((best, p) => (room(p) > room(best) ? p : best));
  };
  const r = (v: readonly number[]) => v.map((x) => toHalf(x));
  const directions = [[1, -1], [-1, -1], [1, 1], [-1, 1], [2, 0], [0, -2], [-2, 0], [0, 2]];
  const halfway = add(join, far).map((x) => toHalf(x.toNumber() / 2));
  const starts = [halfway, ...[1, 1.5].flatMap((k) => directions.map((d) => add(join, r(d.map((x) => x * k)))))];
  const start = roomiest(starts, (p) => clearance(p), 1.25);
  const along = (v: readonly Rational[]) => v.every((x) => x.isZero()) || (multipleOf(v, incoming)?.sign() ?? 0) > 0;
  const units = [[1, 0], [0, -1], [-1, 0], [0, 1], [1, -1], [-1, -1], [1, 1], [-1, 1]];
  const tangents = [g.end[1]!.map(rational), ...units.map(r)].filter((v) => !along(v));
  const tangent = roomiest(tangents, (v) => clearance(add(start, v), [numbers(start)]), 1);
  return [start, tangent];
}

const unit = (v: readonly number[]): [number, number] => {
  const n = Math.hypot(v[0]!, v[1]!);
  return n < 1e-9 ? [0, -1] : [v[0]! / n, v[1]! / n];
};

/** A direction for a point's label: away from the middle of its curve and from the vector `leaving` it. */
function awayFrom(p: readonly number[], curve: readonly (readonly number[])[], leaving: readonly number[]): [number, number] {
  const middle = [0, 1].map((k) => curve.reduce((sum, q) => sum + q[k]!, 0) / curve.length);
  const away = unit(p.map((x, k) => x - middle[k]!));
  const along = unit(leaving);
  const v = [away[0] - along[0], away[1] - along[1]];
  // Away from the curve is where the tangent goes: take the side of the tangent, above it.
  if (Math.hypot(v[0]!, v[1]!) < 0.3) return along[0] >= 0 ? [-along[1], along[0]] : [along[1], -along[0]];
  return unit(v);
}

/**
 * The window's rule. It is the variant's own (what it shows before anything is moved), so a drag
 * never rescales it; a typed answer that leaves it grows it, but only while everything the answer
 * draws stays within REACH of it (as much again beyond it on every side): further out the given
 * segment and its labels would shrink to a few pixels, and the join, where the exercise is, would
 * be lost. So a P₂(0) beyond that is drawn on a rim just inside the window, at its true x or y
 * where that is in view, with an arrow toward the true point and its value on its label; the
 * tangent is drawn from where P₂(0) is drawn, at its true length or, if its tip would leave the
 * window, up to a rim nearer the edge (so it has room even pointing straight out), with an arrow
 * and its value. The curves are the true ones, cut off by the window.
 */
const REACH = 1;
/** The rims, as parts of the window's larger span: a point's, and a tangent tip's nearer the edge. */
const POINT_RIM = 0.08;
const TIP_RIM = 0.03;
/** Typed values beyond what a double holds (10⁴⁰⁰) are drawn as this: off the scale anyway. */
const FAR = 1e300;

const drawable = (p: readonly Rational[]) => p.map((x) => Math.max(-FAR, Math.min(FAR, x.toNumber())));
/** A coordinate for a label, compact (`1.00e6`), and written out from the exact value where a double overflows. */
function coordinateText(x: Rational): string {
  const n = x.toNumber();
  if (Number.isFinite(n)) return formatNumber(n);
  const digits = ((x.num < 0n ? -x.num : x.num) / x.den).toString();
  const lead = Math.round(Number(digits.slice(0, 4)) / 10);
  const [mantissa, exponent] = lead >= 1000 ? [lead / 1000, digits.length] : [lead / 100, digits.length - 1];
  return `${x.sign() < 0 ? '-' : ''}${mantissa.toFixed(2)}e${exponent}`;
}
const valueText = (p: readonly Rational[]) => `(${p.map(coordinateText).join(', ')})`;

/** Which of the two ways across v points more toward `to`. */
const acrossToward = (v: readonly number[], to: readonly number[]): [number, number] => {
  const [x, y] = unit(v);
  return -y * to[0]! + x * to[1]! >= 0 ? [-y, x] : [y, -x];
};

const samples = (geometry: readonly (readonly number[])[]) => interleavedToPoints(sampleCubic(segmentCoefficients('hermite', geometry), CURVE_SAMPLES), 2);

/**
 * The core's samples of the first segment, and of the second for start point p and start
 * tangent v. The second's later half is sampled from its far end (the segment run backwards):
 * in power form a point near one end is what is left of huge coefficients cancelling out, and
 * with a typed tangent of 10¹⁵ the half near P₂(1) came out as noise.
 */
function joinCurves(g: ContinuityGiven, p: readonly number[], v: readonly number[]): [number[][], number[][]] {
  const forward = samples([p, g.end[0]!, v, g.end[1]!]);
  const backward = samples([g.end[0]!, p, g.end[1]!.map((x) => -x), v.map((x) => -x)]).reverse();
  const half = Math.ceil(CURVE_SAMPLES / 2);
  return [samples(g.first), [...forward.slice(0, half), ...backward.slice(half)]];
}

function joinScene(g: ContinuityGiven, values: readonly (readonly Rational[])[], base: readonly (readonly number[])[]): FigureScene {
  const [start, tangent] = values as [Rational[], Rational[]];
  const [p, v] = [drawable(start), drawable(tangent)];
  const tip = [p[0]! + v[0]!, p[1]! + v[1]!];
  const [firstPoints, secondPoints] = joinCurves(g, p, v);
  // The window: see REACH above.
  const own = toFigureShape(fitBounds(base));
  const reach = scaleBox(own, 1 + 2 * REACH);
  const shown = [p, tip, ...secondPoints];
  // An answer reaching further is taken in only by those of its two points that are within reach.
  const taken = shown.every((q) => inBox(q, reach)) ? shown : [p, tip].filter((q) => inBox(q, reach));
  const bounds: Box = taken.every((q) => inBox(q, own)) ? own : toFigureShape(fitBounds([...base, ...taken]));
  const span = boxSpan(bounds);
  const centre = [(bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2];
  const startOff = !inBox(p, bounds);
  const at = startOff ? clampToBox(p, growBox(bounds, -POINT_RIM * span)) : p;
  const tipRim = growBox(bounds, -TIP_RIM * span);
  const tipBox = inBox(at, tipRim) ? tipRim : bounds;
  const reachOfTip = !startOff && inBox(tip, bounds) ? 1 : fitAlong(at, v, tipBox);
  // Held to the box: with a tangent of 10³⁰⁰ the step to the rim is a hair off by rounding.
  const tipAt = reachOfTip === 1 ? [at[0]! + v[0]!, at[1]! + v[1]!] : clampToBox([at[0]! + reachOfTip * v[0]!, at[1]! + reachOfTip * v[1]!], tipBox);
  // Far off the window the curve runs along a box it never shows, so its numbers stay drawable.
  const keep = (points: number[][]) => keepToBox(points, growBox(bounds, span));
  const curves = [
    { id: 'first', label: 'First segment', role: 'given' as const, points: keep(firstPoints) },
    { id: 'second', label: 'Second segment', role: 'answer' as const, points: keep(secondPoints) },
  ];
  const inward = [centre[0]! - at[0]!, centre[1]! - at[1]!];
  const handles: FigureHandle[] = [
    {
      id: 'start', label: 'P₂(0)', kind: 'point', row: 0, position: at, value: numbers(start), color: 0,
      side: startOff ? unit(inward) : awayFrom(p, secondPoints, v),
      ...(startOff ? { offScale: { toward: unit([p[0]! - at[0]!, p[1]! - at[1]!]), text: valueText(start) } } : {}),
    },
    {
      id: 'tangent', label: 'P₂′(0)', kind: 'tangent', row: 1, position: tipAt, anchor: at, value: numbers(tangent), color: 2,
      // Cut short at the rim, its label goes beside the tangent's end, toward the middle of the window.
      side: reachOfTip < 1 ? unit(acrossToward(v, [centre[0]! - tipAt[0]!, centre[1]! - tipAt[1]!]).map((x, k) => x - 0.6 * unit(v)[k]!)) : unit(v),
      ...(reachOfTip < 1 ? { offScale: { toward: unit(v), text: valueText(tangent) } } : {}),
    },
  ];
  const join = g.first[1]!;
  return {
    bounds,
    curves,
    // Each label on the side away from its curve and from the tangent at the point (the given
    // points' sides depend on the given numbers only: they are drawn once).
    marks: ([
      { id: 'p1-0', label: 'P₁(0)', position: g.first[0]!, color: 0, side: awayFrom(g.first[0]!, firstPoints, g.first[2]!) },
      { id: 'p1-1', label: 'P₁(1)', position: join, color: 1, side: awayFrom(join, firstPoints, g.first[3]!) },
      { id: 'd1-1', label: 'P₁′(1)', position: join.map((x, k) => x + g.first[3]![k]!), from: join, color: 3, side: unit(g.first[3]!) },
      { id: 'p2-1', label: 'P₂(1)', position: g.end[0]!, color: 1, side: unit(g.end[1]!) },
    ] as FigureMark[]).map((m) => (handles.some((h) => h.position.every((x, k) => Math.abs(x - m.position[k]!) < 1e-9)) ? { ...m, covered: true } : m)),
    handles,
  };
}

/** A value as a dragged field shows it: halves as decimals (`1.5`), anything else as a fraction. */
const fieldText = (x: Rational) => (x.den <= 2n ? String(x.toNumber()) : x.toString());

export function joinFigure(g: ContinuityGiven): GridFigure {
  const start = joinStart(g);
  // Everything the variant shows before the student moves anything: the points, the incoming
  // tangent's tip and both curves.
  const join = g.first[1]!;
  const base: number[][] = [
    [...g.first[0]!],
    [...join],
    [...g.end[0]!],
    join.map((x, k) => x + g.first[3]![k]!),
    ...[start[0], add(start[0], start[1])].map(numbers),
    ...joinCurves(g, numbers(start[0]), numbers(start[1])).flat(),
  ];
  return {
    label: 'The two segments at the join: drag P₂(0) and the tip of P₂′(0)',
    start,
    scene: (values) => joinScene(g, values, base),
    drag(values, id, to, drawn) {
      const [p, v] = values as [Rational[], Rational[]];
      if (id === 'start') return [to.map(toHalf), [...v]];
      if (id !== 'tangent') return values.map((row) => [...row]);
      // The tip is dragged as it is drawn: from where P₂(0) is drawn (on the rim, if it is off the window).
      const from = drawn.handles.find((h) => h.id === 'tangent')!.anchor!;
      return [[...p], to.map((x, k) => toHalf(x - from[k]!))];
    },
    step(values, id, direction, big) {
      const [p, v] = values as [Rational[], Rational[]];
      const moved = (q: readonly Rational[]) => q.map((x, k) => stepHalf(x, direction[k]!, big));
      if (id === 'start') return [moved(p), [...v]];
      if (id === 'tangent') return [[...p], moved(v)];
      return values.map((row) => [...row]);
    },
    format: fieldText,
  };
}

interface TargetText {
  id: JoinTarget;
  title: string;
  prompt: string;
  hints: string[];
  answer(given: ContinuityGiven): Rational[][];
  solution(given: ContinuityGiven): { tex: string; note?: string }[];
}

const joinOf = (g: ContinuityGiven) => g.first[1]!.map(rational);
const incomingOf = (g: ContinuityGiven) => g.first[3]!.map(rational);
/** A direction surely not along v: v turned a quarter. */
const quarterTurn = (v: readonly Rational[]) => [v[1]!.neg(), v[0]!];

const TARGETS: TargetText[] = [
  {
    id: 'g0',
    title: 'A G⁰ join',
    prompt: 'First a join that is $G^0$: the two segments meet. The tangent may stay as it is.',
    hints: [
      '$G^0$ is about positions only: where the first segment ends, the second must start.',
      'For a join of two segments $G^0$ and $C^0$ are the same condition: $P_2(0) = P_1(1)$.',
      "The tangent $P_2'(0)$ plays no part in $G^0$: matching the tangents is what $G^1$ and $C^1$ add.",
    ],
    answer: (g) => [joinOf(g), joinStart(g)[1]!],
    solution: (g) => [
      { tex: `P_2(0) = P_1(1) = ${pointTeX(joinOf(g))}`, note: 'G⁰: the segments meet. At a join of two segments this is the same condition as C⁰.' },
      { tex: `P_2'(0) = \\text{anything, e.g. } ${pointTeX(joinStart(g)[1]!)}`, note: 'The tangent does not enter into G⁰.' },
    ],
  },
  {
    id: 'c1',
    title: 'A C¹ join',
    prompt: 'Choose the start of the second segment so that the join is $C^1$.',
    hints: [
      '$C^0$: the second segment starts where the first ends, $P_2(0) = P_1(1)$.',
      '$C^1$: on top of that, the first derivatives agree at the join.',
      "So $P_2'(0) = P_1'(1)$, the very same vector.",
    ],
    answer: (g) => [joinOf(g), incomingOf(g)],
    solution: (g) => [
      { tex: `P_2(0) = P_1(1) = ${pointTeX(joinOf(g))}`, note: 'C⁰: the segments meet.' },
      { tex: `P_2'(0) = P_1'(1) = ${pointTeX(incomingOf(g))}`, note: 'C¹: and their velocities agree.' },
    ],
  },
  {
    id: 'g1-alpha',
    title: 'A G¹ join with a given α',
    prompt: 'Now a $G^1$ join whose start tangent is $\\alpha$ times the incoming one, with the $\\alpha$ given above.',
    hints: [
      "$G^1$: the segments meet, and the tangents point the same way: $P_2'(0) = \\alpha\\,P_1'(1)$ with $\\alpha > 0$.",
      'The same $\\alpha$ applies to every coordinate, or the direction would change.',
      "Multiply each coordinate of $P_1'(1)$ by $\\alpha$.",
    ],
    answer: (g) => [joinOf(g), incomingOf(g).map((x) => x.mul(rational(g.alpha)))],
    solution: (g) => [
      { tex: `P_2(0) = P_1(1) = ${pointTeX(joinOf(g))}` },
      { tex: `P_2'(0) = ${texNumber(g.alpha)}\\,P_1'(1) = ${pointTeX(incomingOf(g).map((x) => x.mul(rational(g.alpha))))}`, note: 'Same direction, α times as fast.' },
    ],
  },
  {
    id: 'g1-not-c1',
    title: 'G¹ but not C¹',
    prompt: 'A join that is $G^1$ but not $C^1$: choose any $\\alpha$ that does that.',
    hints: [
      "$G^1$ allows $P_2'(0) = \\alpha\\,P_1'(1)$ for any $\\alpha > 0$.",
      '$\\alpha = 1$ would make the tangents equal: that is $C^1$.',
      'Any other positive $\\alpha$ works, for example $\\alpha = 2$.',
    ],
    answer: (g) => [joinOf(g), incomingOf(g).map((x) => x.mul(rational(2)))],
    solution: (g) => [
      { tex: `P_2(0) = P_1(1) = ${pointTeX(joinOf(g))}` },
      { tex: `P_2'(0) = 2\\,P_1'(1) = ${pointTeX(incomingOf(g).map((x) => x.mul(rational(2))))}`, note: 'For example α = 2: same direction, different speed. Any α > 0 other than 1 is right.' },
    ],
  },
  {
    id: 'corner',
    title: 'A corner: C⁰, not G¹',
    prompt: 'Finally a join that is $C^0$ but not $G^1$: the curve is connected but turns a corner.',
    hints: [
      'Keep $P_2(0) = P_1(1)$, so the curve stays connected.',
      "The join is $G^1$ exactly when $P_2'(0)$ is a positive multiple of $P_1'(1)$.",
      "Choose a tangent in another direction, for example $P_1'(1)$ turned a quarter.",
    ],
    answer: (g) => [joinOf(g), quarterTurn(incomingOf(g))],
    solution: (g) => [
      { tex: `P_2(0) = P_1(1) = ${pointTeX(joinOf(g))}` },
      { tex: `P_2'(0) = ${pointTeX(quarterTurn(incomingOf(g)))}`, note: 'For example P₁′(1) turned a quarter: any direction but that of P₁′(1) gives a corner.' },
    ],
  },
];

function partFor(text: TargetText, given: ContinuityGiven): GridPart {
  return {
    kind: 'grid',
    id: text.id,
    title: text.title,
    prompt: text.prompt,
    rows: ROWS,
    columns: XY_COLUMNS,
    brackets: false,
    hints: text.hints,
    solution: text.solution(given),
    answer: text.answer(given).map((row) => row.map(String)),
    grade: (input) => gradeJoin(input, given, text.id),
    figure: joinFigure(given),
  };
}

defineExercise({
  id: 'continuity',
  title: 'Continuity at a join',
  order: 11,
  lesson: 'continuity',
  summary: 'Choose the second Hermite segment’s start point and tangent, typed or dragged, for a G⁰ join, a C¹ join, a G¹ join (α given or free) and a corner.',
  origin: 'the lecture’s curve as the first segment',
  generate(seed) {
    const given = continuityGiven(seed);
    const [p0, p1, d0, d1] = given.first as [number[], number[], number[], number[]];
    const [q1, e1] = given.end as [number[], number[]];
    return {
      statement: 'Two Hermite segments meet where the first ends and the second starts. The first is fixed, and so is the far end of the second; you choose the second segment’s start point $P_2(0)$ and start tangent $P_2\'(0)$, by typing them or by dragging them in each part’s figure.',
      given: [
        `P_1(0) = ${pointTeX(p0)},\\; P_1(1) = ${pointTeX(p1)},\\; P_1'(0) = ${pointTeX(d0)},\\; P_1'(1) = ${pointTeX(d1)}`,
        `P_2(1) = ${pointTeX(q1)},\\; P_2'(1) = ${pointTeX(e1)},\\qquad \\alpha = ${texNumber(given.alpha)}`,
      ],
      parts: TARGETS.map((t) => partFor(t, given)),
    };
  },
});
