/**
 * Continuity at a join of two Hermite segments: given the first segment, the student types the
 * second one's start point and start tangent for a C⁰ corner, a C¹ join, a G¹ join with a given
 * α, and a G¹ join that is not C¹. The answer is graded from the two curves with the core's
 * continuityAtJoin; "C¹ confused with G¹" and "G¹ with α < 0" are named.
 */
import { continuityAtJoin, rational, type Rational } from '../../core';
import { segmentCoefficients } from '../model/cubic';
import { plain, readGrid, texNumber } from './grade';
import { XY_COLUMNS, labels } from './parts';
import { Random } from './random';
import { defineExercise, type Grade, type GridPart, type Label } from './registry';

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

export type JoinTarget = 'corner' | 'c1' | 'g1-alpha' | 'g1-not-c1';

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

/**
 * Marks a typed start point and tangent (rows P₂(0), P₂′(0); columns x, y) for one target.
 * Credit: one half for the position (C⁰), one half for the tangent condition.
 */
export function gradeJoin(input: string[][], given: ContinuityGiven, target: JoinTarget): Grade {
  const typed = readGrid(input);
  if (!typed) return { correct: false, score: 0, message: 'Fill in both coordinates of the start point and of the start tangent, as numbers such as 2, −1/2 or 0.5.', unreadable: true, entries: input.map((row) => row.map(() => false)) };
  const [start, tangent] = typed as [Rational[], Rational[]];
  const first = given.first.map((p) => p.map(rational));
  const joinPoint = first[1]!;
  const incoming = first[3]!;
  const alphaAsked = rational(given.alpha);
  const second = [start, given.end[0]!.map(rational), tangent, given.end[1]!.map(rational)];
  const join = continuityAtJoin(
    segmentCoefficients('hermite', given.first),
    segmentCoefficients('hermite', second.map((p) => p.map((x) => x.toNumber()))),
  );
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
  };
}

defineExercise({
  id: 'continuity',
  title: 'Continuity at a join',
  order: 11,
  lesson: 'continuity',
  summary: 'Choose the second Hermite segment’s start point and tangent for a C¹ join, a G¹ join (α given or free) and a corner.',
  origin: 'the lecture’s curve as the first segment',
  generate(seed) {
    const given = continuityGiven(seed);
    const [p0, p1, d0, d1] = given.first as [number[], number[], number[], number[]];
    const [q1, e1] = given.end as [number[], number[]];
    return {
      statement: 'Two Hermite segments meet where the first ends and the second starts. The first is fixed, and so is the far end of the second; you choose the second segment’s start point $P_2(0)$ and start tangent $P_2\'(0)$.',
      given: [
        `P_1(0) = ${pointTeX(p0)},\\; P_1(1) = ${pointTeX(p1)},\\; P_1'(0) = ${pointTeX(d0)},\\; P_1'(1) = ${pointTeX(d1)}`,
        `P_2(1) = ${pointTeX(q1)},\\; P_2'(1) = ${pointTeX(e1)},\\qquad \\alpha = ${texNumber(given.alpha)}`,
      ],
      parts: TARGETS.map((t) => partFor(t, given)),
    };
  },
});
