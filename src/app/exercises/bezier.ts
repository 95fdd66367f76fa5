/**
 * Bézier by hand: de Casteljau's table of intermediate points at a t (core deCasteljau), then
 * the conversions between a cubic Bézier and its Hermite form (core bezierToHermite and
 * hermiteToBezier), where forgetting the 3 of the tangents is the classic slip.
 */
import { bezierToHermite, deCasteljau, hermiteToBezier, rational, type Rational } from '../../core';
import { plain, texNumber } from './grade';
import { XY_COLUMNS, gridPart, labels } from './parts';
import { Random } from './random';
import { defineExercise, type ExercisePart, type Label } from './registry';

export interface BezierGiven {
  /** Control points p₀…p₃ (2D). */
  points: number[][];
  t: number;
  /** A Hermite geometry P(0), P(1), P′(0), P′(1) to convert the other way. */
  hermite: number[][];
}

const LECTURE: BezierGiven = { points: [[0, 0], [2, 4], [6, 4], [8, 0]], t: 0.5, hermite: [[0, 0], [6, 0], [3, 6], [3, -6]] };

export function bezierGiven(seed: number): BezierGiven {
  if (seed === 0) return { points: LECTURE.points.map((p) => [...p]), t: LECTURE.t, hermite: LECTURE.hermite.map((p) => [...p]) };
  const random = new Random(seed);
  // Multiples of 4 at t = ½ keep every level of the table in whole numbers and halves; tangents
  // that are multiples of 3 keep the converted control points whole.
  const four = () => [random.int(-1, 2) * 4, random.int(-1, 2) * 4];
  const three = () => [random.int(-2, 2) * 3, random.int(-2, 2) * 3];
  return { points: [four(), four(), four(), four()], t: 0.5, hermite: [random.point(-3, 4), random.point(-3, 4), three(), three()] };
}

const pointTeX = (p: readonly (number | Rational)[]) => `(${p.map((x) => texNumber(x)).join(', ')})`;
const pointText = (p: readonly (number | Rational)[]) => `(${p.map((x) => plain(x)).join(', ')})`;
const exact = (points: readonly (readonly number[])[]) => points.map((p) => p.map((x) => rational(x)));

/** Rows of the de Casteljau table below the control points: p₀₁, p₁₂, p₂₃, p₀₁₂, p₁₂₃, p₀₁₂₃. */
function tableRows(): { level: number; index: number; tex: string; text: string }[] {
  const rows: { level: number; index: number; tex: string; text: string }[] = [];
  const SUB = '₀₁₂₃';
  for (let level = 1; level <= 3; level++) {
    for (let index = 0; index + level <= 3; index++) {
      const digits = Array.from({ length: level + 1 }, (_, k) => index + k);
      rows.push({ level, index, tex: `p_{${digits.join('')}}`, text: `p${digits.map((d) => SUB[d]).join('')}` });
    }
  }
  return rows;
}

const CONTROL_ROWS: Label[] = labels([['p_0', 'p₀'], ['p_1', 'p₁'], ['p_2', 'p₂'], ['p_3', 'p₃']]);

const lerp = (a: readonly Rational[], b: readonly Rational[], t: Rational) => a.map((x, k) => x.add(b[k]!.sub(x).mul(t)));

function casteljauPart(given: BezierGiven): ExercisePart {
  const t = rational(given.t);
  const levels = deCasteljau(given.points, given.t).map(exact);
  const rows = tableRows();
  const expected = rows.map((r) => levels[r.level]![r.index]!);
  const rowOf = (level: number, index: number) => rows.findIndex((r) => r.level === level && r.index === index);
  const parentName = (level: number, index: number) => (level === 0 ? `p${'₀₁₂₃'[index]}` : rows[rowOf(level, index)]!.text);
  return gridPart(
    {
      id: 'casteljau',
      title: `de Casteljau at t = ${plain(t)}`,
      prompt: `Fill in de Casteljau's table at $t = ${texNumber(t)}$: each point is $(1-t)$ times the point above-left plus $t$ times the point above-right. The last one is the curve point $P(${texNumber(t)})$.`,
      rows: labels(rows.map((r) => [r.tex, r.text] as const)),
      columns: XY_COLUMNS,
      brackets: false,
      triangle: { top: given.points.map((p, i) => ({ label: CONTROL_ROWS[i]!, value: { tex: pointTeX(p), text: pointText(p) } })) },
      hints: [
        `The first level interpolates neighbouring control points: $p_{01} = (1-t)\\,p_0 + t\\,p_1$, and so on. At $t = \\tfrac{1}{2}$ that is the midpoint.`,
        `$p_{01} = ${pointTeX(expected[0]!)}$. The second level does the same with the first level's points: $p_{012} = (1-t)\\,p_{01} + t\\,p_{12}$.`,
        `The last level is one point, $p_{0123} = (1-t)\\,p_{012} + t\\,p_{123}$: the point of the curve.`,
      ],
      solution: rows.map((r) => {
        const [a, b] = r.level === 1 ? [`p_${r.index}`, `p_${r.index + 1}`] : [rows[rowOf(r.level - 1, r.index)]!.tex, rows[rowOf(r.level - 1, r.index + 1)]!.tex];
        return { tex: `${r.tex} = ${texNumber(rational(1).sub(t))}\\,${a} + ${texNumber(t)}\\,${b} = ${pointTeX(levels[r.level]![r.index]!)}` };
      }),
    },
    {
      expected,
      explain: (values, entries) => {
        const typed = (level: number, index: number) => (level === 0 ? levels[0]![index]! : values[rowOf(level, index)]!);
        const stories = rows.flatMap((r, i) => {
          if (entries[i]!.every(Boolean)) return [];
          const fromTyped = lerp(typed(r.level - 1, r.index), typed(r.level - 1, r.index + 1), t);
          const [a, b] = [parentName(r.level - 1, r.index), parentName(r.level - 1, r.index + 1)];
          if (r.level > 1 && fromTyped.every((x, k) => x.equals(values[i]![k]!))) {
            return [`${r.text} is right for your ${a} and ${b}, but one of those is wrong: fix the level above first.`];
          }
          return [`${r.text} = ${plain(rational(1).sub(t))}·${a} + ${plain(t)}·${b} = ${pointText(expected[i]!)}, not ${pointText(values[i]!)}.`];
        });
        return stories.length ? stories.slice(0, 2).join(' ') : null;
      },
    },
  );
}

const HERMITE_ROWS: Label[] = labels([['P(0)', 'P(0)'], ['P(1)', 'P(1)'], ["P'(0)", 'P′(0)'], ["P'(1)", 'P′(1)']]);

function toHermitePart(given: BezierGiven): ExercisePart {
  const hermite = exact(bezierToHermite(given.points));
  return gridPart(
    {
      id: 'to-hermite',
      title: 'From Bézier to Hermite',
      prompt: 'The same control points as a Hermite segment: its end points and end tangents.',
      rows: HERMITE_ROWS,
      columns: XY_COLUMNS,
      brackets: false,
      hints: [
        'A cubic Bézier curve starts at $p_0$ and ends at $p_3$.',
        'Its tangents at the ends point along the first and last edges of the control polygon.',
        "They are three times those edges: $P'(0) = 3(p_1 - p_0)$ and $P'(1) = 3(p_3 - p_2)$.",
      ],
      solution: [
        { tex: `P(0) = p_0 = ${pointTeX(hermite[0]!)},\\quad P(1) = p_3 = ${pointTeX(hermite[1]!)}`, note: 'The curve passes through its first and last control points.' },
        { tex: `P'(0) = 3(p_1 - p_0) = ${pointTeX(hermite[2]!)},\\quad P'(1) = 3(p_3 - p_2) = ${pointTeX(hermite[3]!)}`, note: 'The end tangents are 3 times the end edges (the 3 is the degree).' },
      ],
    },
    {
      expected: hermite,
      explain: (_values, entries) => {
        const wrong = entries.flatMap((row, i) => (row.every(Boolean) ? [] : [i]));
        const story = ['P(0) is the first control point p₀.', 'P(1) is the last control point p₃.', 'P′(0) = 3(p₁ − p₀).', 'P′(1) = 3(p₃ − p₂).'];
        return wrong.length ? wrong.map((i) => `Row ${i + 1}: ${story[i]}`).join(' ') : null;
      },
    },
  );
}

function toBezierPart(given: BezierGiven): ExercisePart {
  const H = exact(given.hermite);
  const control = exact(hermiteToBezier(given.hermite));
  const [p0, p1, d0, d1] = H as [Rational[], Rational[], Rational[], Rational[]];
  const add = (a: Rational[], b: Rational[]) => a.map((x, k) => x.add(b[k]!));
  const sub = (a: Rational[], b: Rational[]) => a.map((x, k) => x.sub(b[k]!));
  const third = (a: Rational[]) => a.map((x) => x.div(rational(3)));
  return gridPart(
    {
      id: 'to-bezier',
      title: 'From Hermite to Bézier',
      prompt: `Now the other way: the Bézier control points of the Hermite segment with $P(0) = ${pointTeX(p0)}$, $P(1) = ${pointTeX(p1)}$, $P'(0) = ${pointTeX(d0)}$, $P'(1) = ${pointTeX(d1)}$.`,
      rows: CONTROL_ROWS,
      columns: XY_COLUMNS,
      brackets: false,
      hints: [
        'The first and last control points are the end points: $p_0 = P(0)$, $p_3 = P(1)$.',
        "Turn the tangent rule around: $P'(0) = 3(p_1 - p_0)$ gives $p_1 = p_0 + \\tfrac{1}{3}P'(0)$.",
        "At the other end $P'(1) = 3(p_3 - p_2)$ gives $p_2 = p_3 - \\tfrac{1}{3}P'(1)$: behind the end point.",
      ],
      solution: [
        { tex: `p_0 = P(0) = ${pointTeX(control[0]!)},\\quad p_3 = P(1) = ${pointTeX(control[3]!)}` },
        { tex: `p_1 = P(0) + \\tfrac{1}{3}P'(0) = ${pointTeX(control[1]!)}`, note: 'A third of the start tangent, from the start.' },
        { tex: `p_2 = P(1) - \\tfrac{1}{3}P'(1) = ${pointTeX(control[2]!)}`, note: 'A third of the end tangent, back from the end.' },
      ],
    },
    {
      expected: control,
      pitfalls: [
        { matrix: [p0, add(p0, d0), sub(p1, d1), p1], mistake: 'missing-three', message: 'p₁ and p₂ are three times too far from the ends: the tangent is 3 times the edge, so p₁ = P(0) + P′(0)/3 and p₂ = P(1) − P′(1)/3.' },
        { matrix: [p0, control[1]!, add(p1, third(d1)), p1], mistake: 'sign', message: 'p₂ is on the wrong side of P(1): the curve arrives along P′(1), so p₂ lies behind the end, p₂ = P(1) − P′(1)/3.' },
      ],
    },
  );
}

defineExercise({
  id: 'bezier',
  title: 'Bézier by hand',
  order: 12,
  lesson: 'bezier',
  summary: 'De Casteljau’s table of intermediate points at a t, then Bézier ↔ Hermite conversion.',
  origin: 'the default numbers',
  generate(seed) {
    const given = bezierGiven(seed);
    return {
      statement: 'A cubic Bézier segment with these four control points.',
      given: [given.points.map((p, i) => `p_${i} = ${pointTeX(p)}`).join(',\\quad ')],
      parts: [casteljauPart(given), toHermitePart(given), toBezierPart(given)],
    };
  },
});
