/**
 * B-splines: local control (which segments of a uniform cubic B-spline move when one control
 * point moves), and one basis function N(i,p) evaluated at a t by the Cox–de Boor recursion,
 * step by step (core bsplineBasis).
 */
import { bsplineBasis, findSpan, rational, type Rational } from '../../core';
import { listWords, plain, subscript, texFactor, texNumber, texSignedSum } from './grade';
import { gridPart, labels } from './parts';
import { Random } from './random';
import { defineExercise, type ChoicePart, type ExercisePart, type Grade } from './registry';

export interface BsplineGiven {
  /** Control points p₀…p₍count−1₎ of a uniform cubic B-spline. */
  count: number;
  /** The point that moves. */
  moved: number;
  knots: number[];
  degree: number;
  /** N(index, degree) is evaluated. */
  index: number;
  t: number;
}

const LECTURE: BsplineGiven = { count: 8, moved: 4, knots: [0, 1, 2, 3, 4, 5, 6, 7], degree: 2, index: 1, t: 2.5 };

export function bsplineGiven(seed: number): BsplineGiven {
  if (seed === 0) return { ...LECTURE, knots: [...LECTURE.knots] };
  const random = new Random(seed);
  const count = random.int(6, 9);
  const degree = random.int(2, 3);
  const knots = Array.from({ length: 11 }, (_, k) => k);
  const last = knots.length - 1;
  // t inside the domain of both degrees used (the core evaluates on [t_p, t_{m−p}]), a half-integer
  // so the values stay in 8ths and 48ths; then an N(i,p) whose support [t_i, t_{i+p+1}) holds t.
  const t = random.int(degree, last - degree - 1) + 0.5;
  const index = random.int(Math.max(0, Math.floor(t) - degree), Math.min(Math.floor(t), last - degree - 1));
  return { count, moved: random.int(0, count - 1), knots, degree, index, t };
}

/** Segment s (1-based) of a uniform cubic B-spline uses p_{s−1} … p_{s+2}. */
const pointsOfSegment = (s: number) => [s - 1, s, s + 1, s + 2];
const pointName = (k: number) => subscript('p', k);

export function segmentsMoved(count: number, moved: number): number[] {
  return Array.from({ length: count - 3 }, (_, k) => k + 1).filter((s) => pointsOfSegment(s).includes(moved));
}

function localControlPart(given: BsplineGiven): ChoicePart {
  const segments = Array.from({ length: given.count - 3 }, (_, k) => k + 1);
  const moving = segmentsMoved(given.count, given.moved);
  const p = pointName(given.moved);
  const uses = (s: number) => `${pointName(s - 1)}…${pointName(s + 2)}`;
  return {
    kind: 'choice',
    id: 'local',
    title: `Which segments move with ${p}?`,
    prompt: `A uniform cubic B-spline has the ${given.count} control points $p_0, \\dots, p_{${given.count - 1}}$, so ${segments.length} segments. Segment $s$ is shaped by the four points $p_{s-1}, p_s, p_{s+1}, p_{s+2}$. Tick every segment that changes when $p_{${given.moved}}$ is dragged.`,
    options: segments.map((s) => `Segment ${s} ($p_{${s - 1}}$ to $p_{${s + 2}}$)`),
    answer: moving.map((s) => s - 1),
    hints: [
      'Each segment is a weighted sum of its own four control points and nothing else.',
      `So a segment moves exactly when $p_{${given.moved}}$ is one of its four points.`,
      `Segment $s$ uses $p_{s-1}$ to $p_{s+2}$: it contains $p_{${given.moved}}$ when $s - 1 \\le ${given.moved} \\le s + 2$.`,
    ],
    solution: [
      { note: `Segment $s$ contains $p_{${given.moved}}$ when $${given.moved} - 2 \\le s \\le ${given.moved} + 1$, and $1 \\le s \\le ${segments.length}$.` },
      { note: `So ${moving.length === 1 ? 'segment' : 'segments'} ${listWords(moving.map(String))} ${moving.length === 1 ? 'moves' : 'move'}; ${segments.length - moving.length === 0 ? 'no segment stays' : `the other ${segments.length - moving.length === 1 ? 'one stays' : `${segments.length - moving.length} stay`}`}. A point moves at most four segments: that is local control.` },
    ],
    grade(selected): Grade {
      const chosen = new Set(Array.isArray(selected) ? selected : []);
      const options = segments.map((s, k) => chosen.has(k) === moving.includes(s));
      const right = options.filter(Boolean).length;
      if (right === options.length) {
        return { correct: true, score: 1, options, message: `Correct: ${p} is one of the four points of ${moving.length === 1 ? 'segment' : 'segments'} ${listWords(moving.map(String))} only.` };
      }
      const missed = segments.filter((s, k) => moving.includes(s) && !chosen.has(k));
      const extra = segments.filter((s, k) => !moving.includes(s) && chosen.has(k));
      const sentences = [
        ...missed.slice(0, 2).map((s) => `Segment ${s} uses ${uses(s)}, which includes ${p}: it moves too.`),
        ...extra.slice(0, 2).map((s) => `Segment ${s} uses ${uses(s)}; ${p} is not among them, so it stays.`),
      ];
      return { correct: false, score: right / options.length, options, message: sentences.join(' ') };
    },
  };
}

/** The exact value of a float that is a fraction with a small denominator (Cox–de Boor on integer knots at half-integers). */
function exactSmall(x: number): Rational {
  for (let d = 1; d <= 4096; d++) {
    const n = Math.round(x * d);
    if (Math.abs(x * d - n) < 1e-9) return rational(`${n}/${d}`);
  }
  return rational(x);
}

function basisParts(given: BsplineGiven): ExercisePart[] {
  const { knots, degree: p, index: i, t } = given;
  const N = (j: number, q: number) => exactSmall(bsplineBasis(knots, q, j, t));
  const T = (k: number) => rational(knots[k]!);
  const tt = rational(t);
  const ramp = (a: number, b: number) => (T(b).equals(T(a)) ? rational(0) : tt.sub(T(a)).div(T(b).sub(T(a))));
  // Knots are read as decimals: t = 2.5 rather than 5/2.
  const tShown = String(t);
  const name = (j: number, q: number) => `N_{${j},${q}}(${tShown})`;
  const nameText = (j: number, q: number) => `N(${j},${q}) at t = ${tShown}`;
  /** One Cox–de Boor step for N(j,q): the formula, its two weights with the knots, and the result. */
  const recursion = (j: number, q: number) => {
    const left = ramp(j, j + q);
    const right = rational(1).sub(ramp(j + 1, j + q + 1));
    const formula = `N_{${j},${q}}(t) = \\frac{t - t_{${j}}}{t_{${j + q}} - t_{${j}}}\\,N_{${j},${q - 1}}(t) + \\frac{t_{${j + q + 1}} - t}{t_{${j + q + 1}} - t_{${j + 1}}}\\,N_{${j + 1},${q - 1}}(t)`;
    const weights = `\\frac{${tShown} - ${knots[j]}}{${knots[j + q]} - ${knots[j]}} = ${texNumber(left)}$ and $\\frac{${knots[j + q + 1]} - ${tShown}}{${knots[j + q + 1]} - ${knots[j + 1]}} = ${texNumber(right)}`;
    const sum = `${name(j, q)} = ${texSignedSum([{ coefficient: left, times: texFactor(N(j, q - 1)) }, { coefficient: right, times: texFactor(N(j + 1, q - 1)) }])} = ${texNumber(N(j, q))}`;
    const lines = [
      { tex: formula, note: 'The Cox–de Boor recursion.' },
      { note: `The weights with these knots: $${weights}$.` },
      { tex: sum, note: `With $${name(j, q - 1)} = ${texNumber(N(j, q - 1))}$ and $${name(j + 1, q - 1)} = ${texNumber(N(j + 1, q - 1))}$ from one degree lower.` },
    ];
    return { formula, weights, sum, lines };
  };
  const span = findSpan(knots, 0, t);
  const valuePart = (id: string, j: number, q: number, hints: string[]) =>
    gridPart(
      {
        id,
        title: `N(${j}, ${q}) at t = ${tShown}`,
        prompt: q === p
          ? `Now combine them: the value of $${name(j, q)}$.`
          : `${j === i ? 'First, one' : 'Then the other one'} of the two functions of degree ${q} that $N_{${i},${p}}$ is built from: $${name(j, q)}$.`,
        rows: labels([[name(j, q), nameText(j, q)]]),
        columns: labels([['', 'value']]),
        brackets: false,
        hints,
        solution: recursion(j, q).lines,
      },
      {
        expected: [[N(j, q)]],
        explain: (values) => {
          const got = values[0]![0]!;
          if (got.sign() < 0) return `A B-spline basis function is never negative; ${nameText(j, q)} is ${plain(N(j, q))}.`;
          if (got.compare(rational(1)) > 0) return `A B-spline basis function is at most 1; ${nameText(j, q)} is ${plain(N(j, q))}.`;
          return `${nameText(j, q)} is ${plain(N(j, q))}, not ${plain(got)}.`;
        },
      },
    );
  const lower = (j: number) =>
    valuePart(`N${j}`, j, p - 1, [
      `$N_{${j},${p - 1}}$ is non-zero only on $[t_{${j}}, t_{${j + p}}) = [${knots[j]}, ${knots[j + p]})$.`,
      `Use the recursion $${recursion(j, p - 1).formula}$, down to $N_{k,0}(t)$: 1 on $[t_k, t_{k+1})$ and 0 elsewhere.`,
      `$${tShown}$ lies in $[t_{${span}}, t_{${span + 1}})$, so $N_{${span},0}(${tShown}) = 1$ and every other $N_{k,0}$ is 0 there.`,
    ]);
  const top = recursion(i, p);
  return [
    lower(i),
    lower(i + 1),
    valuePart('N', i, p, [
      `Cox–de Boor: $${top.formula}$.`,
      `With the knots, the two weights are $${top.weights}$.`,
      `So $${top.sum.replace(/ = [^=]*$/, '')}$.`,
    ]),
  ];
}

defineExercise({
  id: 'bspline',
  title: 'B-splines: local control and basis functions',
  order: 13,
  lesson: 'bspline',
  summary: 'Which segments move when one control point moves; then N(i,p) at a t on given knots, by Cox–de Boor.',
  origin: 'the default numbers',
  generate(seed) {
    const given = bsplineGiven(seed);
    return {
      statement: `Local control first, then one basis function of degree ${given.degree} on the knots below, evaluated at $t = ${given.t}$.`,
      given: [`\\text{knots } t_0, \\dots, t_{${given.knots.length - 1}} = ${given.knots.join(',\\; ')}`],
      parts: [localControlPart(given), ...basisParts(given)],
    };
  },
});
