// Self-study exercises: seeded variants, marking in terms of the constraints, named mistakes,
// and the progress record (validation, reset, export and import). No DOM: all of it is pure.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  basisMatrixExact,
  bezierToHermite,
  bsplineBasis,
  continuityAtJoin,
  cubicCoefficientsExact,
  deCasteljau,
  evalPolyExact,
  lagrangeExact,
  POLYNOMIAL_EXAMPLES,
  Rational,
  readNumber,
  readPolynomial,
  trimPoly,
} from '../../src/core';
import '../../src/app/exercises';
import { gradeJoin, continuityGiven, joinFigure, joinStart, stepHalf, toHalf } from '../../src/app/exercises/continuity';
import { hermiteGiven } from '../../src/app/exercises/hermite';
import { lagrangePoints } from '../../src/app/exercises/lagrange';
import { bsplineGiven, segmentsMoved } from '../../src/app/exercises/bspline';
import { Random } from '../../src/app/exercises/random';
import { texFactor, texSignedSum } from '../../src/app/exercises/grade';
import { describeOperation, segmentCoefficients } from '../../src/app/model/cubic';
import {
  PROGRESS_VERSION,
  RESET_NOTICE_CORRUPT,
  RESET_NOTICE_OLD,
  emptyProgress,
  exerciseRecord,
  mergeProgress,
  parseStoredProgress,
  progressFile,
  readProgressFile,
  recordCheck,
  recordHint,
  recordSolution,
} from '../../src/app/exercises/progress';
import {
  allExercises,
  exercisesFor,
  formatExerciseRoute,
  getExercise,
  parseExerciseRoute,
  type AnswerValue,
  type ExercisePart,
  type Grade,
  type GridPart,
  type PolynomialPart,
} from '../../src/app/exercises/registry';

fc.configureGlobal({ seed: 4208, numRuns: 60 });

const SEEDS = [0, 1, 2, 3, 7, 42, 99, 1234, 54321, 99999];
const grade = (part: ExercisePart, answer: AnswerValue): Grade => (part.grade as (a: AnswerValue) => Grade)(answer);
const partOf = (exercise: string, id: string, seed = 0) => {
  const part = getExercise(exercise)!.generate(seed).parts.find((p) => p.id === id);
  if (!part) throw new Error(`no part ${id} in ${exercise}`);
  return part;
};
const poly = (exercise: string, id: string, seed = 0) => partOf(exercise, id, seed) as PolynomialPart;
const grid = (exercise: string, id: string, seed = 0) => partOf(exercise, id, seed) as GridPart;
/** Everything of a variant that a student sees or is marked against, as plain data. */
const snapshot = (exercise: string, seed: number) => {
  const v = getExercise(exercise)!.generate(seed);
  return { statement: v.statement, given: v.given, parts: v.parts.map(({ id, prompt, hints, solution, answer }) => ({ id, prompt, hints, solution, answer })) };
};
/** The exact numbers in a part's answer. */
const answerNumbers = (part: ExercisePart) =>
  part.kind === 'polynomial' ? readPolynomial(part.answer).coefficients : part.kind === 'grid' ? part.answer.flat().map((x) => readNumber(x).value) : [];

describe('routes', () => {
  it('reads the exercise and the seed from the hash, and never throws', () => {
    expect(parseExerciseRoute('#/exercises')).toEqual({ seed: 0 });
    expect(parseExerciseRoute('#/exercises/hermite')).toEqual({ id: 'hermite', seed: 0 });
    expect(parseExerciseRoute('#/exercises/hermite?seed=42')).toEqual({ id: 'hermite', seed: 42 });
    expect(parseExerciseRoute('#/exercises/hermite?seed=-3')).toEqual({ id: 'hermite', seed: 0, badSeed: true });
    expect(parseExerciseRoute('#/exercises/hermite?seed=1e3')).toEqual({ id: 'hermite', seed: 0, badSeed: true });
    expect(parseExerciseRoute('#/exercises/hermite?seed=100000')).toEqual({ id: 'hermite', seed: 0, badSeed: true });
    expect(parseExerciseRoute('#/exercises/<script>')).toEqual({ seed: 0 });
    expect(formatExerciseRoute('lagrange', 0)).toBe('#/exercises/lagrange');
    expect(parseExerciseRoute(formatExerciseRoute('lagrange', 17))).toEqual({ id: 'lagrange', seed: 17 });
    fc.assert(fc.property(fc.string(), (hash) => {
      const r = parseExerciseRoute(hash);
      expect(Number.isInteger(r.seed)).toBe(true);
    }));
  });

  it('every lesson the exercises practise links back to them', () => {
    expect(exercisesFor('hermite').map((e) => e.id)).toEqual(['hermite', 'basis-hermite', 'blending']);
    expect(exercisesFor('lagrange').map((e) => e.id)).toEqual(['lagrange']);
    expect(allExercises().map((e) => e.id)).toEqual([
      'lagrange', 'hermite', 'basis-hermite', 'basis-catmull-rom', 'basis-bezier', 'basis-bspline', 'blending', 'continuity', 'bezier', 'bspline',
    ]);
  });
});

describe('variants', () => {
  it('the generator is deterministic, and nearby seeds start differently', () => {
    const draw = (seed: number) => {
      const r = new Random(seed);
      return Array.from({ length: 8 }, () => r.int(-3, 4));
    };
    expect(draw(5)).toEqual(draw(5));
    const firsts = new Set([1, 2, 3, 4, 5, 6, 7, 8].map((s) => draw(s).join()));
    expect(firsts.size).toBe(8);
    fc.assert(fc.property(fc.integer({ min: 0, max: 99_999 }), fc.integer({ min: -5, max: 0 }), fc.integer({ min: 0, max: 5 }), (seed, lo, hi) => {
      const r = new Random(seed);
      for (let k = 0; k < 20; k++) {
        const n = r.int(lo, hi);
        expect(Number.isInteger(n) && n >= lo && n <= hi).toBe(true);
      }
    }));
  });

  it('the same seed gives the same numbers, hints and solutions for every exercise', () => {
    for (const e of allExercises()) {
      for (const seed of SEEDS) expect(snapshot(e.id, seed)).toEqual(snapshot(e.id, seed));
      if (e.varies !== false) expect(snapshot(e.id, 1)).not.toEqual(snapshot(e.id, 0));
    }
  });

  it('every part of every variant accepts its own answer, with at most three hints and a worked solution', () => {
    for (const e of allExercises()) {
      for (const seed of SEEDS) {
        for (const part of e.generate(seed).parts) {
          const g = grade(part, part.answer);
          expect(g, `${e.id} seed ${seed} part ${part.id}: ${g.message}`).toMatchObject({ correct: true, score: 1 });
          expect(part.hints.length).toBeGreaterThanOrEqual(1);
          expect(part.hints.length).toBeLessThanOrEqual(3);
          expect(part.solution.length).toBeGreaterThan(0);
        }
      }
    }
  });

  it('worked sums write a negative term with a minus and a negative factor in parentheses', () => {
    expect(texSignedSum([{ coefficient: '1/2', times: '3' }, { coefficient: '-1/8', times: '0' }, { coefficient: 2, times: '(-1)' }])).toBe('\\tfrac{1}{2}\\cdot 3 - \\tfrac{1}{8}\\cdot 0 + 2\\cdot (-1)');
    expect(texSignedSum([{ coefficient: -3, times: 'x' }])).toBe('-3\\cdot x');
    expect([texFactor(-1), texFactor('-1/2'), texFactor(4)]).toEqual(['(-1)', '(-\\tfrac{1}{2})', '4']);
    // No variant's hints or solutions add a negative term with a plus, or multiply straight into a minus.
    for (const e of allExercises()) {
      for (let seed = 0; seed < 20; seed++) {
        for (const part of e.generate(seed).parts) {
          const texts = JSON.stringify([part.hints, part.solution]);
          expect(texts, `${e.id} seed ${seed} ${part.id}`).not.toMatch(/\+ -|\\\\cdot -/);
        }
      }
    }
  });

  it('a row operation reads as written by hand: a change of sign is "−R", a factor of 1 is left out', () => {
    const step = (operation: Parameters<typeof describeOperation>[0]['operation']) => describeOperation({ operation, left: [], right: [] });
    expect(step({ kind: 'scale', row: 1, factor: Rational.of(-1n) })).toBe('R_{2} \\leftarrow -R_{2}');
    expect(step({ kind: 'scale', row: 0, factor: Rational.of(1n, 2n) })).toBe(`R_{1} \\leftarrow ${Rational.of(1n, 2n).toTeX()}\\,R_{1}`);
    expect(step({ kind: 'add', target: 3, source: 0, factor: Rational.of(-1n) })).toBe('R_{4} \\leftarrow R_{4} - R_{1}');
  });

  it('the examples beside a polynomial field answer no part of any variant', () => {
    for (const e of allExercises()) {
      for (let seed = 0; seed < 60; seed++) {
        for (const part of e.generate(seed).parts) {
          if (part.kind !== 'polynomial') continue;
          for (const example of POLYNOMIAL_EXAMPLES) expect(grade(part, example).correct, `${e.id} seed ${seed} ${part.id}: ${example}`).toBe(false);
        }
      }
    }
  });

  it('answers stay readable: small numbers with denominators of at most 48', () => {
    for (const e of allExercises()) {
      for (let seed = 0; seed < 60; seed++) {
        for (const part of e.generate(seed).parts) {
          for (const r of answerNumbers(part)) {
            expect(48n % r.den === 0n, `${e.id} seed ${seed} ${part.id}: ${r}`).toBe(true);
            expect(Math.abs(r.toNumber())).toBeLessThanOrEqual(40);
          }
        }
      }
    }
  }, 60_000);

  it('changing one entry of a right answer makes it wrong (with partial credit below 1)', () => {
    for (const e of allExercises()) {
      for (const seed of [0, 3, 42]) {
        for (const part of e.generate(seed).parts) {
          if (part.kind !== 'grid') continue;
          // The "G¹ and not C¹" and "corner" parts accept many answers: only the start point is unique there.
          const rows = e.id === 'continuity' ? [0] : part.answer.map((_, i) => i);
          for (const i of rows) {
            const wrong = part.answer.map((row) => [...row]);
            wrong[i]![0] = `${wrong[i]![0]} + 1`;
            const g = grade(part, wrong);
            expect(g.correct, `${e.id} ${part.id} row ${i}`).toBe(false);
            expect(g.score).toBeLessThan(1);
          }
        }
      }
    }
  });
});

describe('the lecture’s own numbers at seed 0', () => {
  it('Lagrange: the points (1,0,2), (1,1,1), (2,−1,3) and their quadratics', () => {
    expect(lagrangePoints(0)).toEqual([[1, 0, 2], [1, 1, 1], [2, -1, 3]]);
    expect(readPolynomial(poly('lagrange', 'x').answer).coefficients.map(String)).toEqual(['1/2', '-1/2', '1']);
    expect(readPolynomial(poly('lagrange', 'L0').answer).coefficients.map(String)).toEqual(['1/2', '-3/2', '1']);
    for (const [axis, k] of [['y', 1], ['z', 2]] as const) {
      const values = lagrangePoints(0).map((p) => p[k]!);
      expect(readPolynomial(poly('lagrange', axis).answer).coefficients).toEqual(trimPoly(lagrangeExact(values)));
    }
    expect(grade(poly('lagrange', 'L0'), '(t-1)(t-2)/2').correct).toBe(true);
    expect(grade(poly('lagrange', 'x'), '1/2 t^2 - t/2 + 1').correct).toBe(true);
  });

  it('Hermite: X(0)=3, X(1)=2, X′(0)=1, X′(1)=0 gives 3t³ − 5t² + t + 3; Y gives t³ − t² + 2', () => {
    expect(hermiteGiven(0)).toEqual({ x: [3, 2, 1, 0], y: [2, 2, 0, 1] });
    expect(grid('hermite', 'equations').answer).toEqual([['0', '0', '0', '1', '3'], ['1', '1', '1', '1', '2'], ['0', '0', '1', '0', '1'], ['3', '2', '1', '0', '0']]);
    expect(grid('hermite', 'matrix').answer).toEqual([['0', '0', '0', '1'], ['1', '1', '1', '1'], ['0', '0', '1', '0'], ['3', '2', '1', '0']]);
    expect(grid('hermite', 'coefficients').answer).toEqual([['3'], ['-5'], ['1'], ['3']]);
    expect(grade(poly('hermite', 'X'), '3t^3 - 5t^2 + t + 3').correct).toBe(true);
    expect(grade(poly('hermite', 'Y'), 't³ − t² + 2').correct).toBe(true);
  });

  it('basis matrices: the lecture’s Hermite matrix and Catmull-Rom’s ½[…]', () => {
    expect(grid('basis-hermite', 'basis').answer).toEqual([['2', '-2', '1', '1'], ['-3', '3', '-2', '-1'], ['0', '0', '1', '0'], ['1', '0', '0', '0']]);
    const half = [[-1, 3, -3, 1], [2, -5, 4, -1], [-1, 0, 1, 0], [0, 2, 0, 0]].map((row) => row.map((x) => `${x}/2`));
    expect(grade(grid('basis-catmull-rom', 'basis'), half).correct).toBe(true);
    expect(grade(grid('basis-catmull-rom', 'geometry-map'), [['0', '1', '0', '0'], ['0', '0', '1', '0'], ['-.5', '0', '.5', '0'], ['0', '-.5', '0', '.5']]).correct).toBe(true);
    for (const kind of ['hermite', 'catmull-rom', 'bezier', 'bspline'] as const) {
      expect(grid(`basis-${kind}`, 'basis').answer).toEqual(basisMatrixExact(kind));
    }
  });

  it('blending functions: the lecture’s 2t³ − 3t² + 1, −2t³ + 3t², t³ − 2t² + t, t³ − t²', () => {
    const expected = ['2t^3 - 3t^2 + 1', '-2t^3 + 3t^2', 't^3 - 2t^2 + t', 't^3 - t^2'];
    expected.forEach((text, j) => expect(grade(poly('blending', `blend${j + 1}`), text).correct).toBe(true));
    const half = readNumber('1/2').value;
    const at = (geometry: number[]) => String(evalPolyExact(cubicCoefficientsExact('hermite', geometry), half));
    expect(grid('blending', 'point').answer).toEqual([[at([3, 2, 1, 0]), at([2, 2, 0, 1])]]);
    expect(grid('blending', 'point').answer).toEqual([['21/8', '15/8']]);
  });
});

describe('feedback names the constraint and the mistake', () => {
  it('a polynomial is judged by its conditions: “your X(1) = 4; it must be 2”', () => {
    const g = grade(poly('hermite', 'X'), '3t^3 - 5t^2 + t + 5');
    expect(g).toMatchObject({ correct: false, score: 3 / 5 });
    expect(g.message).toContain('Your X(0) = 5; it must be 3.');
    expect(g.message).toContain('Your X(1) = 4; it must be 2.');
    expect(grade(poly('lagrange', 'L0'), 't^2 - 3t + 2').message).toBe('Your L₀(0) = 2; it must be 1.');
    expect(grade(poly('lagrange', 'L0'), '(t-1)(t-2)(t-3)/-6').message).toContain('it has degree 3');
    expect(grade(poly('hermite', 'X'), '3 + t - 5t^2 + 3t^3 + 0t^4').correct).toBe(true);
  });

  it('coefficients typed backwards or with one sign flipped are named', () => {
    expect(grade(poly('hermite', 'X'), '3t^3 + t^2 - 5t + 3').mistake).toBe('reversed-order');
    const sign = grade(poly('hermite', 'X'), '3t^3 - 5t^2 - t + 3');
    expect(sign.mistake).toBe('sign');
    expect(sign.message).toContain('check its sign');
    expect(grade(grid('hermite', 'coefficients'), [['3'], ['1'], ['-5'], ['3']]).mistake).toBe('reversed-order');
  });

  it('a syntax error is not an attempt: the message names the column', () => {
    const g = grade(poly('hermite', 'X'), '3t^3 - 5t^2 + t + (3');
    expect(g).toMatchObject({ correct: false, unreadable: true, column: 19 });
    expect(g.message).toBe('missing ")" for "(" at character 19');
    expect(grade(grid('hermite', 'coefficients'), [['3'], ['-5'], ['1'], ['']])).toMatchObject({ unreadable: true, message: 'Fill in entry 4.' });
  });

  it('a constraint row says what it encodes: “row 2 encodes X(1) = a + b + c + d: you left out d”', () => {
    const rows = [['0', '0', '0', '1', '3'], ['1', '1', '1', '0', '2'], ['0', '0', '1', '0', '1'], ['3', '2', '1', '0', '0']];
    const g = grade(grid('hermite', 'equations'), rows);
    expect(g.message).toBe('Row 2 encodes X(1) = a + b + c + d: you left out d.');
    expect(g.score).toBe(3 / 4);
    expect(g.entries![1]).toEqual([true, true, true, false, true]);
    rows[1] = ['1', '1', '1', '1', '3'];
    rows[3] = ['1', '1', '1', '0', '0'];
    const two = grade(grid('hermite', 'equations'), rows).message;
    expect(two).toContain('its right side is the given X(1) = 2, not 3');
    expect(two).toContain('Row 4 encodes X′(1) = 3a + 2b + c: the coefficient of a is 3, not 1 (the derivative of t³ is 3t², which is 3 at t = 1)');
  });

  it('the solved coefficients are checked against each condition', () => {
    const g = grade(grid('hermite', 'coefficients'), [['3'], ['-5'], ['2'], ['3']]);
    expect(g.message).toContain('With your a, b, c, d: X(1) = a + b + c + d = 3, but it must be 2');
    expect(g.score).toBe(3 / 4);
  });

  it('matrices: transposed, rows swapped, the ½ of Catmull-Rom and the 3 of Bézier', () => {
    const M = basisMatrixExact('hermite');
    const transposed = M.map((row, i) => row.map((_, j) => M[j]![i]!));
    expect(grade(grid('basis-hermite', 'basis'), transposed).mistake).toBe('transposed');
    const C = grid('hermite', 'matrix').answer;
    expect(grade(grid('hermite', 'matrix'), [C[0]!, C[2]!, C[1]!, C[3]!])).toMatchObject({ mistake: 'row-swap', message: 'Rows 2 and 3 are swapped.' });
    const doubled = basisMatrixExact('catmull-rom').map((row) => row.map((x) => String(readNumber(x).value.toNumber() * 2)));
    expect(grade(grid('basis-catmull-rom', 'basis'), doubled).mistake).toBe('missing-half');
    const tangentsWithoutHalf = [['0', '1', '0', '0'], ['0', '0', '1', '0'], ['-1', '0', '1', '0'], ['0', '-1', '0', '1']];
    expect(grade(grid('basis-catmull-rom', 'geometry-map'), tangentsWithoutHalf)).toMatchObject({ mistake: 'missing-half', score: 0.75 });
    const bezierWithoutThree = [['1', '0', '0', '0'], ['0', '0', '0', '1'], ['-1', '1', '0', '0'], ['0', '0', '-1', '1']];
    expect(grade(grid('basis-bezier', 'geometry-map'), bezierWithoutThree).mistake).toBe('missing-three');
    // M computed from that R: the same slip, recognised in M.
    const mWithoutThree = [['1', '1', '-1', '-1'], ['-1', '-2', '1', '2'], ['-1', '1', '0', '0'], ['1', '0', '0', '0']];
    expect(grade(grid('basis-bezier', 'basis'), mWithoutThree)).toMatchObject({ mistake: 'missing-three' });
    const oneSign = basisMatrixExact('bezier').map((row) => [...row]);
    oneSign[0]![0] = '1';
    expect(grade(grid('basis-bezier', 'basis'), oneSign)).toMatchObject({ mistake: 'sign', score: 15 / 16 });
  });

  it('a wrong basis matrix is checked against C·M = R', () => {
    const M = basisMatrixExact('hermite').map((row) => [...row]);
    M[3]![3] = '1';
    expect(grade(grid('basis-hermite', 'basis'), M).message).toBe('1 of 16 entries is wrong: row 4, column 4. Check it: C times your M must give R, but it differs in rows 1 and 2 (P(0) and P(1)).');
  });
});

describe('continuity at a join', () => {
  const given = continuityGiven(0);
  const join = given.first[1]!.map(String);
  const tangent = given.first[3]!;
  const times = (k: number) => tangent.map((x) => String(x * k));

  it('C¹, G¹ with the given α, G¹ not C¹, and a corner are graded from the curves', () => {
    expect(gradeJoin([join, times(1)], given, 'c1').correct).toBe(true);
    expect(gradeJoin([join, times(2)], given, 'g1-alpha').correct).toBe(true);
    expect(gradeJoin([join, times(3)], given, 'g1-not-c1').correct).toBe(true);
    expect(gradeJoin([join, ['1', '1']], given, 'corner').correct).toBe(true);
    // The marks agree with the core.
    const second = [given.first[1]!, given.end[0]!, tangent.map((x) => 3 * x), given.end[1]!];
    const core = continuityAtJoin(segmentCoefficients('hermite', given.first), segmentCoefficients('hermite', second));
    expect(core).toMatchObject({ C: 0, G: 1 });
    expect(core.alpha).toBeCloseTo(3);
  });

  it('names C¹ confused with G¹, and G¹ with α < 0', () => {
    expect(gradeJoin([join, times(2)], given, 'c1')).toMatchObject({ correct: false, mistake: 'c1-confused-with-g1', score: 0.5 });
    expect(gradeJoin([join, times(1)], given, 'g1-alpha')).toMatchObject({ correct: false, mistake: 'c1-confused-with-g1' });
    expect(gradeJoin([join, times(1)], given, 'g1-not-c1').mistake).toBe('c1-confused-with-g1');
    const backwards = gradeJoin([join, times(-2)], given, 'g1-alpha');
    expect(backwards).toMatchObject({ correct: false, mistake: 'g1-negative-alpha' });
    expect(backwards.message).toContain('G¹ needs α > 0');
    expect(gradeJoin([join, times(2)], given, 'corner').correct).toBe(false);
  });

  it('G⁰: the start point is all that is marked, and G⁰ is said to be the same condition as C⁰', () => {
    for (const tangent of [times(1), times(-1), ['5', '-3'], ['', '']]) {
      const g = gradeJoin([join, tangent], given, 'g0');
      expect(g, tangent.join()).toMatchObject({ correct: true, score: 1, entries: [[true, true]] });
      expect(g.message).toContain('G⁰ and C⁰ are the same condition: the end point of the first equals the start point of the second');
    }
    // The core agrees: the join is G⁰ (and C⁰) whatever the tangent.
    const second = [given.first[1]!, given.end[0]!, [5, -3], given.end[1]!];
    expect(continuityAtJoin(segmentCoefficients('hermite', given.first), segmentCoefficients('hermite', second))).toMatchObject({ C: 0, G: 0 });
    expect(gradeJoin([join, times(1)], given, 'g0').message).toContain('happens to be C¹ too');
    expect(gradeJoin([join, ['5', '-3']], given, 'g0').message).not.toContain('C¹ too');
    const off = gradeJoin([['2', '5/2'], ['1', '1']], given, 'g0');
    expect(off).toMatchObject({ correct: false, score: 0, entries: [[true, false]] });
    expect(off.mistake).toBeUndefined();
    expect(off.message).toBe('Your P₂(0) = (2, 5/2), but for G⁰ the second segment must start where the first ends, at P₁(1) = (2, 2). For a join of two segments G⁰ and C⁰ are the same condition: the end point of the first equals the start point of the second.');
    // A half-filled start point cannot be checked; a half-filled tangent neither (only an empty one is ignored).
    expect(gradeJoin([['2', ''], ['', '']], given, 'g0')).toMatchObject({ correct: false, unreadable: true });
    expect(gradeJoin([join, ['1', '']], given, 'g0')).toMatchObject({ correct: false, unreadable: true });
    // Other parts still need the tangent.
    expect(gradeJoin([join, ['', '']], given, 'c1')).toMatchObject({ unreadable: true });
  });

  it('G⁰ confused with matching tangents is named', () => {
    // The tangents matched (exactly or in direction), the positions not.
    for (const k of [1, 2]) {
      const g = gradeJoin([['3', '1'], times(k)], given, 'g0');
      expect(g, `α = ${k}`).toMatchObject({ correct: false, score: 0, mistake: 'g0-confused-with-tangents' });
      expect(g.message).toContain('You matched the tangents');
      expect(g.message).toContain('G⁰ is not about tangents');
    }
    // P₁′(1) typed as the start point.
    const asPoint = gradeJoin([tangent.map(String), ['1', '0']], given, 'g0');
    expect(asPoint).toMatchObject({ correct: false, mistake: 'g0-confused-with-tangents' });
    expect(asPoint.message).toContain('is P₁′(1), the tangent at the end of the first segment');
    // A backwards tangent is not "matching".
    expect(gradeJoin([['3', '1'], times(-1)], given, 'g0').mistake).toBeUndefined();
  });

  it('the parts keep their ids, with G⁰ first', () => {
    expect(getExercise('continuity')!.generate(0).parts.map((p) => p.id)).toEqual(['g0', 'c1', 'g1-alpha', 'g1-not-c1', 'corner']);
  });

  it('a second segment that starts elsewhere is not even C⁰', () => {
    const g = gradeJoin([['0', '0'], times(1)], given, 'c1');
    expect(g).toMatchObject({ correct: false, score: 0 });
    expect(g.message).toContain('must start where the first ends, at P₁(1) = (2, 2)');
  });
});

describe('the continuity figure (drag and arrow keys)', () => {
  const R = (x: string) => readNumber(x).value;
  const text = (values: readonly (readonly { toString(): string }[])[]) => values.map((row) => row.map(String));

  it('snaps to halves and steps to the next half; Shift steps by 2', () => {
    expect(String(toHalf(1.26))).toBe('3/2');
    expect(String(toHalf(-0.24))).toBe('0');
    expect(String(toHalf(-0.26))).toBe('-1/2');
    expect(String(stepHalf(R('1'), 1))).toBe('3/2');
    expect(String(stepHalf(R('1'), -1))).toBe('1/2');
    expect(String(stepHalf(R('1/3'), 1))).toBe('1/2');
    expect(String(stepHalf(R('1/3'), -1))).toBe('0');
    expect(String(stepHalf(R('-1/3'), -1))).toBe('-1/2');
    expect(String(stepHalf(R('-1/2'), 1))).toBe('0');
    expect(String(stepHalf(R('1/2'), 1, true))).toBe('5/2');
    expect(String(stepHalf(R('1/3'), -1, true))).toBe('-3/2');
    expect(String(stepHalf(R('7'), 0))).toBe('7');
  });

  it('dragging P₂(0) carries the tangent along; dragging the tip changes the tangent', () => {
    const given = continuityGiven(0);
    const figure = joinFigure(given);
    const start = figure.start;
    // Halfway to P₂(1) = (4, 1) is (3, 3/2), half a unit under P₁(0): too close; beside the join there is room.
    expect(text(start)).toEqual([['1', '1'], ['0', '-1']]);
    const moved = figure.drag(start, 'start', [2.1, 1.9], figure.scene(start));
    expect(text(moved)).toEqual([['2', '2'], ['0', '-1']]);
    const scene = figure.scene(moved);
    expect(scene.handles.map((h) => [h.id, h.position, h.value])).toEqual([['start', [2, 2], [2, 2]], ['tangent', [2, 1], [0, -1]]]);
    // The handle now stands on P₁(1): that label gives way to its own.
    expect(scene.marks.filter((m) => m.covered).map((m) => m.id)).toEqual(['p1-1']);
    expect(figure.scene(start).marks.some((m) => m.covered)).toBe(false);
    expect(text(figure.drag(moved, 'tangent', [2.2, 3.1], figure.scene(moved)))).toEqual([['2', '2'], ['0', '1']]);
    // Arrow keys on the tangent: four up make it P₁′(1), a C¹ join; so does one up with Shift.
    let keyed = moved;
    for (const d of [[0, 1], [0, 1], [0, 1], [0, 1]] as const) keyed = figure.step(keyed, 'tangent', d, false);
    expect(text(figure.step(moved, 'tangent', [0, 1], true))).toEqual(text(keyed));
    expect(text(keyed)).toEqual([['2', '2'], ['0', '1']]);
    const fields = keyed.map((row) => row.map(figure.format));
    expect(fields).toEqual([['2', '2'], ['0', '1']]);
    expect(gradeJoin(fields, given, 'c1').correct).toBe(true);
    expect(gradeJoin(moved.map((row) => row.map(figure.format)), given, 'g0').correct).toBe(true);
    expect(figure.format(R('-1/2'))).toBe('-0.5');
    expect(figure.format(R('1/3'))).toBe('1/3');
  });

  it('the start answers no part but the corner, in every variant; the curves are the core’s samples', () => {
    for (let seed = 0; seed < 200; seed++) {
      const given = continuityGiven(seed);
      const figure = joinFigure(given);
      const fields = figure.start.map((row) => row.map(figure.format));
      // Neither handle starts on a given point.
      const given2 = [given.first[0]!, given.first[1]!, given.end[0]!, given.first[1]!.map((x, k) => x + given.first[3]![k]!)];
      for (const h of figure.scene(figure.start).handles) expect(given2.some((p) => p[0] === h.position[0] && p[1] === h.position[1]), `seed ${seed} ${h.id}`).toBe(false);
      expect(joinStart(given).map((row) => row.map(String))).toEqual(figure.start.map((row) => row.map(String)));
      for (const target of ['g0', 'c1', 'g1-alpha', 'g1-not-c1', 'corner'] as const) expect(gradeJoin(fields, given, target).correct, `seed ${seed} ${target}`).toBe(false);
      // With the start point moved onto the join, the start tangent makes a corner.
      const onJoin = figure.drag(figure.start, 'start', given.first[1]!, figure.scene(figure.start));
      expect(gradeJoin(onJoin.map((row) => row.map(figure.format)), given, 'corner').correct, `seed ${seed}`).toBe(true);
      const scene = figure.scene(figure.start);
      const [first, second] = scene.curves;
      expect(first!.points[0]).toEqual(given.first[0]);
      expect(first!.points.at(-1)![0]).toBeCloseTo(given.first[1]![0]!);
      expect(second!.points[0]).toEqual(figure.start[0]!.map((x) => x.toNumber()));
      expect(second!.points.at(-1)![1]).toBeCloseTo(given.end[0]![1]!);
      // Everything shown at the start fits the window.
      const [x0, x1, y0, y1] = scene.bounds;
      for (const p of [...scene.handles.map((h) => h.position), ...scene.marks.map((m) => m.position), ...first!.points, ...second!.points]) {
        expect(p[0]! >= x0 && p[0]! <= x1 && p[1]! >= y0 && p[1]! <= y1, `seed ${seed}: ${p}`).toBe(true);
      }
    }
  });

  it('the window stays put for moves inside it and grows for a typed value outside it', () => {
    const figure = joinFigure(continuityGiven(0));
    const bounds = figure.scene(figure.start).bounds;
    expect(figure.scene(figure.drag(figure.start, 'start', [2, 2], figure.scene(figure.start))).bounds).toEqual(bounds);
    const far = figure.scene([[R('8'), R('2')], [R('1'), R('0')]]).bounds;
    expect(far[1]).toBeGreaterThanOrEqual(9);
    // Much further out (40), it would squeeze the given segment: that value goes on the rim instead (join-figure.test.ts).
    expect(figure.scene([[R('40'), R('2')], [R('1'), R('0')]]).bounds).toEqual(bounds);
  });
});

describe('Bézier and B-splines', () => {
  it('de Casteljau: the table is the core’s, and a point built from a wrong parent is traced back', () => {
    const part = grid('bezier', 'casteljau');
    const levels = deCasteljau([[0, 0], [2, 4], [6, 4], [8, 0]], 0.5);
    expect(part.answer.map((row) => row.map((x) => readNumber(x).value.toNumber()))).toEqual([...levels[1]!, ...levels[2]!, ...levels[3]!]);
    const wrong = part.answer.map((row) => [...row]);
    wrong[0] = ['2', '2'];
    wrong[3] = ['3', '3']; // right for the wrong p₀₁
    const g = grade(part, wrong);
    expect(g.message).toContain('p₀₁ = 1/2·p₀ + 1/2·p₁ = (1, 2), not (2, 2).');
    expect(g.message).toContain('p₀₁₂ is right for your p₀₁ and p₁₂, but one of those is wrong');
  });

  it('Bézier ↔ Hermite: the forgotten 3 is named both ways', () => {
    const toHermite = grid('bezier', 'to-hermite');
    expect(toHermite.answer).toEqual(bezierToHermite([[0, 0], [2, 4], [6, 4], [8, 0]]).map((p) => p.map(String)));
    expect(grade(toHermite, [['0', '0'], ['8', '0'], ['2', '4'], ['2', '-4']]).mistake).toBe('missing-three');
    const toBezier = grid('bezier', 'to-bezier');
    expect(grade(toBezier, [['0', '0'], ['3', '6'], ['3', '6'], ['6', '0']]).mistake).toBe('missing-three');
    expect(grade(toBezier, [['0', '0'], ['1', '2'], ['7', '-2'], ['6', '0']]).mistake).toBe('sign');
  });

  it('local control: a point moves at most four segments, named one by one', () => {
    expect(segmentsMoved(8, 4)).toEqual([2, 3, 4, 5]);
    expect(segmentsMoved(8, 0)).toEqual([1]);
    const part = partOf('bspline', 'local');
    expect(grade(part, [1, 2, 3, 4]).correct).toBe(true);
    const g = grade(part, [0, 1, 2]);
    expect(g.correct).toBe(false);
    expect(g.score).toBe(2 / 5);
    expect(g.message).toContain('Segment 1 uses p₀…p₃; p₄ is not among them, so it stays.');
    expect(g.message).toContain('Segment 4 uses p₃…p₆, which includes p₄: it moves too.');
  });

  it('N(i,p) at t is the core’s bsplineBasis, exactly', () => {
    for (const seed of SEEDS) {
      const { knots, degree, index, t } = bsplineGiven(seed);
      const value = (id: string) => readNumber(grid('bspline', id, seed).answer[0]![0]!).value.toNumber();
      expect(value('N')).toBeCloseTo(bsplineBasis(knots, degree, index, t), 12);
      expect(value(`N${index}`)).toBeCloseTo(bsplineBasis(knots, degree - 1, index, t), 12);
      expect(value(`N${index + 1}`)).toBeCloseTo(bsplineBasis(knots, degree - 1, index + 1, t), 12);
      expect(value('N')).toBeGreaterThan(0);
    }
    expect(grid('bspline', 'N').answer).toEqual([['3/4']]);
    expect(bsplineBasis([0, 1, 2, 3, 4, 5, 6, 7], 2, 1, 2.5)).toBe(0.75);
    expect(grade(grid('bspline', 'N'), [['5/4']]).message).toContain('at most 1');
  });
});

describe('progress', () => {
  const ids = ['a', 'b'];
  const right: Grade = { correct: true, score: 1, message: 'Correct.' };
  const half: Grade = { correct: false, score: 0.5, message: 'Half.' };
  const unreadable: Grade = { correct: false, score: 0, message: 'x', unreadable: true };

  it('checks count attempts and keep the best score; a syntax error is not an attempt', () => {
    let p = recordCheck(emptyProgress(), 'hermite', 0, ids, 'a', 'x', half);
    p = recordCheck(p, 'hermite', 0, ids, 'a', 'y', unreadable);
    expect(exerciseRecord(p, 'hermite', 0)).toMatchObject({ attempts: 1, score: 0.25, best: 0.25, parts: { a: { attempts: 1, score: 0.5, answer: 'y', solved: false } } });
    p = recordCheck(p, 'hermite', 0, ids, 'b', [['1']], right);
    p = recordHint(recordHint(recordHint(recordHint(p, 'hermite', 0, ids, 'a', 3), 'hermite', 0, ids, 'a', 3), 'hermite', 0, ids, 'a', 3), 'hermite', 0, ids, 'a', 3);
    p = recordSolution(p, 'hermite', 0, ids, 'a');
    expect(exerciseRecord(p, 'hermite', 0)).toMatchObject({ attempts: 2, score: 0.75, parts: { a: { hints: 3, solution: true }, b: { solved: true } } });
    // Another variant starts its parts afresh but keeps the attempts and the best score.
    expect(exerciseRecord(p, 'hermite', 5)).toMatchObject({ seed: 5, attempts: 2, score: 0, best: 0.75, parts: {} });
  });

  it('a stored record that cannot be read, or an old one, is reset with a notice', () => {
    expect(parseStoredProgress(null)).toEqual({ progress: emptyProgress() });
    expect(parseStoredProgress('{not json')).toEqual({ progress: emptyProgress(), notice: RESET_NOTICE_CORRUPT });
    expect(parseStoredProgress(JSON.stringify({ version: 0, exercises: {} }))).toEqual({ progress: emptyProgress(), notice: RESET_NOTICE_OLD });
    expect(parseStoredProgress(JSON.stringify({ version: 1, exercises: { hermite: { seed: 0, attempts: -1, score: 0, best: 0, parts: {} } } })).notice).toBe(RESET_NOTICE_CORRUPT);
    expect(parseStoredProgress(JSON.stringify({ version: 1, exercises: { hermite: { seed: 0, attempts: 1, score: 2, best: 0, parts: {} } } })).notice).toBe(RESET_NOTICE_CORRUPT);
    const good = recordCheck(emptyProgress(), 'hermite', 3, ids, 'a', [['1', '2']], half);
    expect(parseStoredProgress(JSON.stringify(good))).toEqual({ progress: good });
    fc.assert(fc.property(fc.jsonValue(), (value) => {
      const { progress } = parseStoredProgress(JSON.stringify(value));
      expect(progress.version).toBe(PROGRESS_VERSION);
    }));
  });

  it('export and import round-trip; a bad file is refused with a reason', () => {
    const p = recordCheck(emptyProgress(), 'lagrange', 0, ids, 'a', '(t-1)(t-2)/2', right);
    expect(readProgressFile(progressFile(p))).toEqual(p);
    expect(readProgressFile('nope')).toBe('This file is not valid JSON, so nothing was imported.');
    expect(readProgressFile('{"app":"other"}')).toBe('This is not a Spline Lab progress file, so nothing was imported.');
    expect(readProgressFile(JSON.stringify({ app: 'spline-lab', kind: 'exercise-progress', version: 2, exercises: {} }))).toContain('another version');
    expect(readProgressFile(JSON.stringify({ app: 'spline-lab', kind: 'exercise-progress', version: 1, exercises: { x: 3 } }))).toContain('damaged');
    const other = recordCheck(emptyProgress(), 'hermite', 0, ids, 'a', 'x', half);
    expect(Object.keys(mergeProgress(other, p).exercises).sort()).toEqual(['hermite', 'lagrange']);
  });
});
