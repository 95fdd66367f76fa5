import { derivativeAt, marchingSquares, maxDeviation, numberTeX, pointAt, polyToTeX, polyToText, uniformParams, ZERO, type Bounds, type NumberStyle, type Rational } from '../../core';
import { formatNumber } from '../format';
import { defineLesson, withPoint, type LessonState } from '../lesson';
import { exactValue } from '../model/cubic';
import { fitBounds } from '../model/scene';
import type { CurveShape, Handle, Overlay } from '../model/types';

type Form = 'explicit' | 'implicit' | 'parametric';
type ShapeName = 'parabola' | 'circle';
type Criterion = 'Flexibility' | 'Efficiency' | 'Usability' | 'Boundary constraints';
type Plane = (s: number) => readonly [number, number];

const FORMS: { value: Form; label: string; head: string }[] = [
  { value: 'explicit', label: 'explicit y = f(x)', head: 'Explicit' },
  { value: 'implicit', label: 'implicit f(x, y) = 0', head: 'Implicit' },
  { value: 'parametric', label: 'parametric (x(t), y(t))', head: 'Parametric' },
];
const SHAPES: { value: ShapeName; label: string }[] = [
  { value: 'parabola', label: 'parabola' },
  { value: 'circle', label: 'circle' },
];
/** Points computed by the explicit and parametric forms: one evaluation each. */
const SAMPLES = 25;
/** Enough to draw the whole shape smoothly as the dashed reference. */
const REFERENCE_SAMPLES = 121;
const MIN_GRID = 2;
const MAX_GRID = 64;
const MIN_SHARE = 0.05;

/** The trade-offs, in our words; each demo below illustrates one cell. */
const TRADE_OFFS: Record<Criterion, Record<Form, string>> = {
  Flexibility: {
    explicit: 'One y per x: no closed curves, no vertical tangents.',
    implicit: 'Closed curves are fine, but a piece (half a circle) needs an extra inequality.',
    parametric: 'Any curve a moving point traces, in 2D or 3D; a piece is a shorter t-range.',
  },
  Efficiency: {
    explicit: 'Cheap: every evaluation is a point on the curve.',
    implicit: 'Costly to draw: a whole grid of evaluations, most far from the curve.',
    parametric: 'Cheap: every evaluation is a point on the curve.',
  },
  Usability: {
    explicit: 'Easy to read: the graph of a function.',
    implicit: 'Inside or outside is one sign test, but the shape is hard to see.',
    parametric: 'The formulas hide the shape; handles to drag fix that.',
  },
  'Boundary constraints': {
    explicit: 'End slopes dy/dx can be set, but never vertical ones.',
    implicit: 'Hard: the zero set has no natural ends.',
    parametric: 'Easy: end points and end velocities are plain numbers.',
  },
};

/** The same shape in all three forms. */
interface Shape {
  /** World box the shape is shown in; the implicit grid covers it with a margin. */
  region: Bounds;
  /** y as a function of x over a domain. */
  explicit: { y: (x: number) => number; domain: [number, number]; tex: string };
  implicit: { f: (x: number, y: number) => number; tex: string };
  /** Full t-range; the lesson draws the first `share` of it. */
  parametric: { point: Plane; velocity: Plane; range: [number, number]; tex: (t1: number) => string };
  handle: Handle;
  /** Which table cell each form's demo illustrates, and what to look at. */
  demos: Record<Form, { criterion: Criterion; note: string }>;
}

/** "π", "0.5π": the end of a circle's t-range. */
const piText = (t: number) => (Math.abs(t / Math.PI - 1) < 1e-9 ? 'π' : `${formatNumber(t / Math.PI)}π`);
const piTeX = (t: number) => piText(t).replace('π', '\\pi');
/** "4y − x²" from the two terms: a + b written with the sign of b. */
const sumTeX = (a: string, b: string) => (b.startsWith('-') ? `${a} - ${b.slice(1)}` : `${a} + ${b}`);
/**
 * How coefficients made from P's or Q's coordinates are written. They end as decimals
 * (2.15² = 4.6225): written so, they read like the coordinates a student typed, and keep their
 * form while a point is dragged.
 */
const FROM_COORDINATES: NumberStyle = 'decimals';

function parabola(p: readonly number[]): Shape {
  const [px, py] = p as [number, number];
  const [ex, ey] = [exactValue(px), exactValue(py)];
  const k: Rational = ey.div(ex.mul(ex));
  const half = 2 * Math.abs(px);
  const tip = 4 * py;
  // x = px·t, y = py·t²: the lecture's x = 2t, y = t² for P = (2, 1); t = 1 is P itself.
  const coefficients = [[px, 0], [py, 0, 0]];
  return {
    region: { xmin: -half, xmax: half, ymin: Math.min(0, tip), ymax: Math.max(0, tip) },
    explicit: { y: (x) => (py / (px * px)) * x * x, domain: [-half, half], tex: `y = ${polyToTeX([k, ZERO, ZERO], 'x')}` },
    // Through P = (px, py): px²·y − py·x² = 0, the lecture's 4y − x² = 0 for P = (2, 1).
    implicit: { f: (x, y) => px * px * y - py * x * x, tex: `${sumTeX(polyToTeX([ex.mul(ex), ZERO], 'y', FROM_COORDINATES), polyToTeX([ey.neg(), ZERO, ZERO], 'x', FROM_COORDINATES))} = 0` },
    parametric: {
      point: (t) => pointAt(coefficients, t) as [number, number],
      velocity: (t) => derivativeAt(coefficients, t) as [number, number],
      range: [-2, 2],
      tex: (t1) => `x = ${polyToTeX([ex, ZERO], 't', FROM_COORDINATES)},\\; y = ${polyToTeX([ey, ZERO, ZERO], 't', FROM_COORDINATES)},\\quad t \\in [-2,\\, ${formatNumber(t1)}]`,
    },
    handle: { id: 'P', label: 'P', position: [px, py], color: 0, kind: 'point', row: 0 },
    demos: {
      explicit: { criterion: 'Efficiency', note: `Step x, compute y: each of the ${SAMPLES} evaluations is a point on the parabola, nothing is wasted. Switch to implicit to see what the same parabola costs on a grid.` },
      implicit: { criterion: 'Efficiency', note: 'f is evaluated at every corner of the grid, (n + 1)² times, though only the cells the parabola crosses give segments; and the curve is found only inside the grid. Move the grid slider and compare the count with the explicit form’s.' },
      parametric: { criterion: 'Boundary constraints', note: `The arrows at the two ends of the drawn piece are the velocity (x′(t), y′(t)) = (${formatNumber(px)}, ${polyToText([ey.add(ey), ZERO], 't', FROM_COORDINATES)}): the very numbers a join with the next piece has to match, with no extra work.` },
    },
  };
}

function circle(q: readonly number[]): Shape {
  const [qx, qy] = q as [number, number];
  const [ex, ey] = [exactValue(qx), exactValue(qy)];
  const r2 = ex.mul(ex).add(ey.mul(ey));
  const r = Math.hypot(qx, qy);
  return {
    region: { xmin: -r, xmax: r, ymin: -r, ymax: r },
    // max(0, …) keeps rounding at x = ±r from asking for the root of a tiny negative number.
    explicit: { y: (x) => Math.sqrt(Math.max(0, r * r - x * x)), domain: [-r, r], tex: `y = \\sqrt{${numberTeX(r2, FROM_COORDINATES)} - x^{2}}\\quad\\text{(top half only)}` },
    implicit: { f: (x, y) => x * x + y * y - r * r, tex: `x^{2} + y^{2} - ${numberTeX(r2, FROM_COORDINATES)} = 0` },
    parametric: {
      point: (t) => [r * Math.cos(t), r * Math.sin(t)],
      velocity: (t) => [-r * Math.sin(t), r * Math.cos(t)],
      range: [0, 2 * Math.PI],
      tex: (t1) => `x = ${formatNumber(r)}\\cos t,\\; y = ${formatNumber(r)}\\sin t,\\quad t \\in [0,\\, ${piTeX(t1)}]`,
    },
    handle: { id: 'Q', label: 'Q', position: [qx, qy], color: 1, kind: 'point', row: 1 },
    demos: {
      explicit: { criterion: 'Flexibility', note: 'A circle is not the graph of a function: y = √(r² − x²) is only the top half (the dashed bottom needs a second function), and near x = ±r the circle turns vertical, so equal steps in x leave long chords there. Compare the deviation with the parametric form’s.' },
      implicit: { criterion: 'Flexibility', note: 'One equation gives the whole closed circle, which the explicit form could not. But f alone cannot say “only the top half”: that needs a second condition such as y ≥ 0.' },
      parametric: { criterion: 'Flexibility', note: 'A piece of the circle is just a shorter t-range: t from 0 to π is exactly the half circle the other two forms struggle with. Move the “share of t” slider.' },
    },
  };
}

function shapeOf(state: LessonState): Shape {
  return state.options.shape === 'circle' ? circle(state.points[1]!) : parabola(state.points[0]!);
}

function problemWith(state: LessonState): string | null {
  const { form, shape, grid, share } = state.options;
  if (!FORMS.some((f) => f.value === form)) return 'Pick an explicit, implicit or parametric form.';
  if (!SHAPES.some((s) => s.value === shape)) return 'Pick the parabola or the circle.';
  if (typeof grid !== 'number' || !Number.isInteger(grid) || grid < MIN_GRID || grid > MAX_GRID) {
    return `The grid needs a whole number of cells per side from ${MIN_GRID} to ${MAX_GRID}.`;
  }
  if (typeof share !== 'number' || !(share >= MIN_SHARE && share <= 1)) return `The share of the t-range must be between ${MIN_SHARE} and 1.`;
  const [px, py] = state.points[0]!;
  if (px === 0 || py === 0) return 'P must be off both axes (x ≠ 0 and y ≠ 0): only then is there a parabola y = kx² through it.';
  const [qx, qy] = state.points[1]!;
  if (qx === 0 && qy === 0) return 'Q must not be the origin: the circle through it would have radius 0.';
  return null;
}

/** The grid as one polyline: back and forth along the rows, then along the columns from where the rows ended. */
function gridPolyline(b: Bounds, n: number): number[][] {
  const xs = uniformParams(b.xmin, b.xmax, n + 1);
  const ys = uniformParams(b.ymin, b.ymax, n + 1);
  const rows = ys.flatMap((y, j) => (j % 2 === 0 ? [[b.xmin, y], [b.xmax, y]] : [[b.xmax, y], [b.xmin, y]]));
  const columnXs = n % 2 === 0 ? [...xs].reverse() : xs;
  const columns = columnXs.flatMap((x, i) => (i % 2 === 0 ? [[x, b.ymax], [x, b.ymin]] : [[x, b.ymin], [x, b.ymax]]));
  return [...rows, ...columns];
}

/** The region with a margin, so the implicit form finds the curve right up to the region's edge. */
function gridBounds(region: Bounds): Bounds {
  const margin = 0.1 * Math.max(region.xmax - region.xmin, region.ymax - region.ymin);
  return { xmin: region.xmin - margin, xmax: region.xmax + margin, ymin: region.ymin - margin, ymax: region.ymax + margin };
}

function sampled(curve: Plane, params: readonly number[]): number[][] {
  return params.map((s) => [...curve(s)]);
}

export const representations = defineLesson({
  id: 'representations',
  title: 'Three ways to write a curve',
  order: 2,
  intro:
    '<p>Before choosing cubics we need a way to write a curve down at all. There are three. <strong>Explicit</strong>: y is a function of x, as in y = x²/4. ' +
    '<strong>Implicit</strong>: the curve is where some f(x, y) is zero, as in 4y − x² = 0 or x² + y² − r² = 0. <strong>Parametric</strong>: a point moves as t runs, as in x = 2t, y = t².</p>' +
    '<p>Pick a form and a shape, then compare what each costs and what it can express: the table scores the three forms on flexibility, efficiency, usability and boundary constraints, and the ▶ marks the cell the current picture shows. ' +
    'Drag P or Q to change the parabola or the circle.</p>',
  initial: () => ({
    points: [[2, 1], [2, 0]],
    t: 0,
    options: { form: 'explicit', shape: 'parabola', grid: 12, share: 0.5 },
  }),
  views: ['curve', 'equations', 'notes'],
  viewTitles: { equations: 'The same shape, three ways', notes: 'Trade-offs' },
  controls: [
    { type: 'select', key: 'form', label: 'Form', choices: FORMS.map(({ value, label }) => ({ value, label })) },
    { type: 'select', key: 'shape', label: 'Shape', choices: SHAPES },
    { type: 'range', key: 'grid', label: 'Implicit grid (cells per side)', views: ['curve'], min: MIN_GRID, max: MAX_GRID, step: 1 },
    { type: 'range', key: 'share', label: 'Parametric: share of t drawn', views: ['curve', 'equations'], min: MIN_SHARE, max: 1, step: MIN_SHARE },
  ],
  pointLabels: () => ['P, on the parabola', 'Q, on the circle'],
  moveHandle: (state, id, position) => (id === 'P' ? withPoint(state, 0, position) : id === 'Q' ? withPoint(state, 1, position) : state),
  validate: problemWith,
  derive(state) {
    const form = state.options.form as Form;
    const share = state.options.share as number;
    const n = state.options.grid as number;
    const shape = shapeOf(state);
    const { parametric } = shape;
    const t1 = parametric.range[0] + share * (parametric.range[1] - parametric.range[0]);

    const reference: CurveShape = {
      id: 'reference',
      polyline: sampled(parametric.point, uniformParams(parametric.range[0], parametric.range[1], REFERENCE_SAMPLES)),
      role: 'ghost',
      label: 'the whole shape',
    };
    let drawn: CurveShape;
    let overlays: Overlay[] = [];
    let readouts: string[];
    if (form === 'implicit') {
      const grid = gridBounds(shape.region);
      const zero = marchingSquares(shape.implicit.f, grid, n);
      const pieces: number[][] = [];
      for (let i = 0; i < zero.segments.length; i += 2) pieces.push([zero.segments[i]!, zero.segments[i + 1]!]);
      const corners = (n + 1) ** 2;
      drawn = { id: 'curve', polyline: pieces, pairs: true, role: 'main', label: 'the zero set found on the grid' };
      overlays = [{ kind: 'grid-cells', points: gridPolyline(grid, n) }];
      readouts = [
        `${zero.evaluations} evaluations of f on a ${n} × ${n} grid`,
        // Saddle cells cost one more evaluation each, at their centre (none for a parabola or a circle).
        `(${n + 1}² = ${corners} grid corners${zero.evaluations > corners ? ` + ${zero.evaluations - corners} saddle-cell centres` : ''})`,
        `${pieces.length / 2} segments found`,
      ];
    } else {
      const explicit = form === 'explicit';
      const curve: Plane = explicit ? (x) => [x, shape.explicit.y(x)] : parametric.point;
      const params = explicit ? uniformParams(...shape.explicit.domain, SAMPLES) : uniformParams(parametric.range[0], t1, SAMPLES);
      drawn = { id: 'curve', polyline: sampled(curve, params), role: 'samples', dots: true, label: `the ${form} form, sampled` };
      const span = explicit
        ? `x from ${formatNumber(shape.explicit.domain[0])} to ${formatNumber(shape.explicit.domain[1])}`
        : state.options.shape === 'circle'
          ? `t from 0 to ${piText(t1)}: ${formatNumber((t1 * 180) / Math.PI, 1)}° of the circle`
          : `t from ${formatNumber(parametric.range[0])} to ${formatNumber(t1)}`;
      readouts = [span, `${SAMPLES} evaluations, ${SAMPLES} points on the curve`, `max deviation ${formatNumber(maxDeviation(curve, params), 4)} units`];
      if (!explicit) {
        overlays = [parametric.range[0], t1].map((t) => {
          const at = parametric.point(t);
          const v = parametric.velocity(t);
          return { kind: 'vector', points: [[...at], [at[0] + v[0], at[1] + v[1]]], color: 2 };
        });
        readouts.push('arrows: the velocity (x′(t), y′(t)) at both ends');
      }
    }

    const demo = shape.demos[form];
    const formHead = FORMS.find((f) => f.value === form)!.head;
    const rows = (Object.keys(TRADE_OFFS) as Criterion[]).map((criterion) => [
      criterion,
      ...FORMS.map((f) => `${criterion === demo.criterion && f.value === form ? '▶ ' : ''}${TRADE_OFFS[criterion][f.value]}`),
    ]);
    const forms: Record<Form, string> = { explicit: shape.explicit.tex, implicit: shape.implicit.tex, parametric: parametric.tex(t1) };
    const handles = [shape.handle];

    return {
      scene: {
        shapes: [reference, drawn],
        handles,
        overlays,
        bounds: fitBounds([[shape.region.xmin, shape.region.ymin], [shape.region.xmax, shape.region.ymax], shape.handle.position]),
        readouts,
      },
      equations: FORMS.map((f) => {
        const tex = `\\text{${f.head}:}\\quad ${forms[f.value]}`;
        return { label: f.head, tex: f.value === form ? `\\boxed{${tex}}` : tex };
      }),
      table: { head: ['', ...FORMS.map((f) => f.head)], rows },
      notes: [`The ▶ cell, ${demo.criterion} × ${formHead}: ${demo.note}`],
    };
  },
});
