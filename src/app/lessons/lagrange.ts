import {
  barycentricDerivative,
  barycentricEval,
  barycentricWeights,
  defaultNodes,
  evalPoly,
  evalPolyExact,
  lagrangeBasisExact,
  lagrangeExact,
  lebesgueConstant,
  polyTermsTeX,
  polyToTeX,
  polyToText,
  rescalePoly,
  derivativeAt,
  pointAt,
  rational,
  type Rational,
} from '../../core';
import { AXIS_NAMES, formatNumber } from '../format';
import { defineLesson, withPoint, type LessonState } from '../lesson';
import { exactValue } from '../model/cubic';
import { plotReadings } from '../model/readings';
import { curveSamples, fitBounds, perAxisModel } from '../model/scene';
import type { BlendingModel, CurveShape, Handle, PerAxisModel } from '../model/types';
import { breakableList, fractionTeX, geometryTeX } from '../tex';

const MIN_POINTS = 2;
const MAX_POINTS = 25;
/** Above this many points the step-by-step TeX gets too long to read; the sum is still shown. */
const MAX_STEPS_SHOWN = 6;
const ILL_CONDITIONED = 100;

const PROJECTIONS: Record<string, [number, number]> = { xy: [0, 1], xz: [0, 2], yz: [1, 2] };

const lebesgueByCount = new Map<number, number>();
/** Depends only on the number of (equally spaced) nodes, so it is computed once per count. */
function lebesgueFor(n: number): number {
  let value = lebesgueByCount.get(n);
  if (value === undefined) lebesgueByCount.set(n, (value = lebesgueConstant(defaultNodes(n))));
  return value;
}

function axisIndex(state: LessonState): number {
  return Math.max(0, AXIS_NAMES.indexOf(String(state.options.axis) as (typeof AXIS_NAMES)[number]));
}

function addPoint(state: LessonState): LessonState {
  if (state.points.length >= MAX_POINTS) return state;
  const last = state.points[state.points.length - 1]!;
  return { ...state, points: [...state.points, last.map((x, k) => (k === 0 ? x + 1 : x))] };
}

function removePoint(state: LessonState): LessonState {
  if (state.points.length <= MIN_POINTS) return state;
  const points = state.points.slice(0, -1);
  return { ...state, points, t: Math.min(state.t, points.length - 1) };
}

/** Π_{j≠i}(t − j) / Π_{j≠i}(i − j) with the node numbers written in. */
function basisFormulaTeX(nodes: readonly number[], i: number): string {
  const others = nodes.filter((_, j) => j !== i);
  const num = others.map((j) => (j === 0 ? 't' : `(t - ${j})`)).join('');
  const den = others.map((j) => `(${nodes[i]} - ${j})`).join('');
  return `\\frac{${num}}{${den}}`;
}

function stepsTeX(values: readonly Rational[], nodes: readonly number[], basis: readonly Rational[][], axis: string): { label: string; tex: string }[] {
  const steps = basis.map((li, i) => {
    // Exact: in doubles L₀(3) of six nodes is a rounding error away from 0, and read as 1.
    const checks = breakableList(nodes.map((n) => `L_{${i}}(${n}) = ${evalPolyExact(li, rational(n))}`).join(',\\;'));
    return {
      label: `Step ${i + 1}`,
      // On a phone a line may break after the label and between the quotient and the polynomial; the checks go below.
      tex: `\\text{Step ${i + 1}: }\\allowbreak ${geometryTeX(i % 4, `L_{${i}}(t) = ${basisFormulaTeX(nodes, i)}`)}\\allowbreak ${geometryTeX(i % 4, `{} = ${polyToTeX(li)}`)} \\\\ ${checks}`,
    };
  });
  const sum = values.map((v, i) => `${fractionTeX(v.toString())}\\,${geometryTeX(i % 4, `L_{${i}}(t)`)}`).join(' + ').replace(/\+ -/g, '- ');
  steps.push({ label: `Step ${basis.length + 1}`, tex: `\\text{Step ${basis.length + 1}: }\\allowbreak ${axis}(t) = ${sum} = {${polyToTeX(lagrangeExact(values, nodes))}}` });
  return steps;
}

/** Terms on one row of "All coordinates": the six of a quintic with fractions are wider than a phone. */
const TERMS_PER_ROW = 4;

/** `x(t) &= …` for an aligned block, a long polynomial going on in rows of about equal length. */
function coordinateRowsTeX(axis: string, p: readonly Rational[]): string {
  const terms = polyTermsTeX(p);
  const rows = Math.ceil(terms.length / TERMS_PER_ROW);
  const perRow = Math.ceil(terms.length / rows);
  return Array.from({ length: rows }, (_, r) => {
    const row = terms.slice(r * perRow, (r + 1) * perRow).join(' ');
    // A row that goes on is set in from the sign of equality, its leading sign a binary one.
    return r === 0 ? `${axis}(t) &= ${row}` : `&\\quad {} ${row}`;
  }).join(' \\\\ ');
}

function basisBlending(basis: readonly Rational[][], nodes: readonly number[], t: number): BlendingModel {
  const functions = basis.map((li, i) => {
    const coefficients = li.map((c) => c.toNumber());
    return { label: `L_{${i}}`, color: i % 4, coefficients, tex: polyToTeX(li), text: polyToText(li) };
  });
  return {
    title: 'Lagrange basis polynomials',
    functions,
    range: [nodes[0]!, nodes[nodes.length - 1]!],
    t,
    weights: functions.map((f) => evalPoly(f.coefficients, t)),
    marks: [...nodes],
    readings: plotReadings([nodes[0]!, nodes[nodes.length - 1]!], (u) => functions.map((f) => evalPoly(f.coefficients, u))),
  };
}

export const lagrange = defineLesson({
  id: 'lagrange',
  title: 'Lagrange interpolation',
  order: 4,
  intro:
    '<p>The lowest-degree polynomial through n points has degree n − 1. Lagrange’s trick builds it from pieces that each do one job: L<sub>i</sub>(t) is 1 at its own node t = i and 0 at every other node, ' +
    'so Σ x<sub>i</sub>·L<sub>i</sub>(t) hits every x<sub>i</sub> at once. Each coordinate gets its own polynomial with the same L<sub>i</sub>.</p>' +
    '<p>The defaults are the lecture’s exercise: the quadratic through (1, 0, 2), (1, 1, 1), (2, −1, 3) at t = 0, 1, 2. Pick the coordinate to build step by step; add points and watch the degree — and the wiggle — grow.</p>',
  initial: () => ({ points: [[1, 0, 2], [1, 1, 1], [2, -1, 3]], t: 1, options: { axis: 'x', projection: 'xy' } }),
  views: ['curve', 'equations', 'blending', 'per-axis', 'notes'],
  viewTitles: { equations: 'Building it step by step', blending: 'Basis polynomials Lᵢ(t)' },
  controls: [
    { type: 'select', key: 'axis', label: 'Build', views: ['equations'], choices: AXIS_NAMES.map((a) => ({ value: a, label: `${a}(t)` })) },
    { type: 'select', key: 'projection', label: 'Projection', views: ['curve'], choices: Object.keys(PROJECTIONS).map((p) => ({ value: p, label: p })) },
    { type: 'button', label: 'Add a point', action: addPoint },
    { type: 'button', label: 'Remove the last point', action: removePoint },
  ],
  pointLabels: (state) => state.points.map((_, i) => `P${i} (t = ${i})`),
  moveHandle: (state, id, position) => withPoint(state, Number(id.slice(1)), position),
  pointRange: [MIN_POINTS, MAX_POINTS],
  derive(state) {
    const n = state.points.length;
    const last = n - 1;
    const projection = PROJECTIONS[String(state.options.projection)] ?? PROJECTIONS.xy!;
    const handles: Handle[] = state.points.map((p, i) => ({ id: `p${i}`, label: `P${i}`, position: p, color: i % 4, kind: 'point', row: i }));
    const axis = AXIS_NAMES[axisIndex(state)]!;
    const lebesgue = lebesgueFor(n);
    const curve = n <= MAX_STEPS_SHOWN ? exactCurve(state) : numericCurve(state);
    const general = `${axis}(t) = \\sum_{i=0}^{${last}} ${axis}_i \\frac{\\prod_{j \\ne i} (t - j)}{\\prod_{j \\ne i} (i - j)}`;
    return {
      scene: {
        shapes: [curve.shape],
        handles,
        overlays: [],
        marker: { ...curve.marker, label: 'P(t)' },
        bounds: fitBounds([...state.points, ...curve.extent], projection),
        projection,
        tRange: [0, last],
        readouts: [`degree ${last} through ${n} points`, `projection ${state.options.projection}`],
      },
      equations: [{ label: 'General form', tex: general }, ...curve.equations],
      blending: curve.blending,
      perAxis: curve.perAxis,
      notes: [
        `At t = ${formatNumber(state.t)} the basis weights add up to 1, as they must: interpolating the constant 1 gives 1.`,
        `Largest Σ|Lᵢ(t)| between the nodes (Lebesgue constant): ${formatNumber(lebesgue, 3)}. It says how much a small nudge of one point can swing the curve.`,
        ...(n > MAX_STEPS_SHOWN ? [`With ${n} points the curve is evaluated in barycentric form: expanded coefficients of degree ${last} would lose most of their digits to cancellation.`] : []),
      ],
      ...(lebesgue > ILL_CONDITIONED
        ? { warning: `Ill-conditioned: with ${n} equally spaced nodes a change of 1 in one point can move the curve by up to ${formatNumber(lebesgue, 3)}. This is the wiggle of high degree; piecewise cubics avoid it.` }
        : {}),
    };
  },
});

interface CurveParts {
  shape: CurveShape;
  marker: { point: number[]; tangent: number[] };
  extent: number[][];
  equations: { label: string; tex: string }[];
  blending: BlendingModel;
  perAxis: PerAxisModel;
}

/** Few points: exact polynomials, shown step by step, drawn from their coefficients. */
function exactCurve(state: LessonState): CurveParts {
  const n = state.points.length;
  const last = n - 1;
  const nodes = defaultNodes(n);
  const exact = AXIS_NAMES.map((_, k) => lagrangeExact(state.points.map((p) => exactValue(p[k]!)), nodes));
  const coefficients = exact.map((p) => p.map((c) => c.toNumber()));
  // One segment on [0, 1] for drawing: the polynomial with its parameter rescaled from [0, n − 1].
  const segment = coefficients.map((p) => rescalePoly(p, 0, last));
  const k = axisIndex(state);
  const basis = lagrangeBasisExact(nodes);
  const all = AXIS_NAMES.map((a, j) => coordinateRowsTeX(a, exact[j]!)).join(' \\\\ ');
  return {
    shape: { id: 'curve', segments: [segment], role: 'main' },
    marker: { point: pointAt(coefficients, state.t), tangent: derivativeAt(coefficients, state.t) },
    extent: curveSamples([segment], 33),
    equations: [
      ...stepsTeX(state.points.map((p) => exactValue(p[k]!)), nodes, basis, AXIS_NAMES[k]!),
      { label: 'All coordinates', tex: `\\begin{aligned} ${all} \\end{aligned}` },
    ],
    blending: basisBlending(basis, nodes, state.t),
    perAxis: perAxisModel([segment], state.t, [0, last]),
  };
}

const NUMERIC_SAMPLES = 241;

/** Many points: barycentric evaluation, which stays accurate where coefficients do not. */
function numericCurve(state: LessonState): CurveParts {
  const n = state.points.length;
  const last = n - 1;
  const nodes = defaultNodes(n);
  const weights = barycentricWeights(nodes);
  const axisValues = AXIS_NAMES.map((_, k) => state.points.map((p) => p[k]!));
  const at = (t: number) => axisValues.map((values) => barycentricEval(nodes, values, weights, t));
  const ts = Array.from({ length: NUMERIC_SAMPLES }, (_, i) => (last * i) / (NUMERIC_SAMPLES - 1));
  const polyline = ts.map(at);
  const unit = (i: number) => nodes.map((_, j) => (j === i ? 1 : 0));
  return {
    shape: { id: 'curve', polyline, role: 'main' },
    marker: { point: at(state.t), tangent: axisValues.map((values) => barycentricDerivative(nodes, values, weights, state.t)) },
    extent: polyline,
    equations: [{ label: 'Sum', tex: `${AXIS_NAMES[axisIndex(state)]}(t) = \\sum_{i=0}^{${last}} ${AXIS_NAMES[axisIndex(state)]}_i L_i(t) \\quad\\text{(degree ${last}: too long to write out)}` }],
    blending: {
      title: 'Lagrange basis polynomials',
      functions: [],
      sampled: nodes.map((_, i) => ({ label: `L_{${i}}`, color: i % 4, points: ts.map((t) => [t, barycentricEval(nodes, unit(i), weights, t)]) })),
      range: [0, last],
      t: state.t,
      weights: nodes.map((_, i) => barycentricEval(nodes, unit(i), weights, state.t)),
      marks: [...nodes],
      readings: plotReadings([0, last], (u) => nodes.map((_, i) => barycentricEval(nodes, unit(i), weights, u))),
    },
    perAxis: {
      axes: AXIS_NAMES.map((name, k) => ({ name, color: k, polyline: ts.map((t, i) => [t, polyline[i]![k]!]) })),
      range: [0, last],
      t: state.t,
      readings: plotReadings([0, last], at),
    },
  };
}
