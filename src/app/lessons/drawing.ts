import { SplineError, flattenFunction, maxDeviation, pointAt, uniformParams } from '../../core';
import { formatNumber } from '../format';
import { defineLesson, withPoint, type LessonState } from '../lesson';
import { segmentCoefficients } from '../model/cubic';
import { curveSamples, fitBounds } from '../model/scene';
import type { Handle } from '../model/types';

const LABELS = ['p₀', 'p₁', 'p₂', 'p₃'];
const HANDLE_IDS = ['p0', 'p1', 'p2', 'p3'];
const MIN_SAMPLES = 2;
const MAX_SAMPLES = 64;
const MIN_TOLERANCE = 0.005;
const MAX_TOLERANCE = 0.5;
/** Adaptive flattening always splits twice first (5 samples), so one bend cannot hide a second. */
const ADAPTIVE_MIN_DEPTH = 2;

/** Deviations are small numbers; three significant digits are what a student can compare. */
const significant = (x: number) => formatNumber(Number(x.toPrecision(3)), 8);

interface Polyline {
  params: number[];
  points: number[][];
  deviation: number;
}

type Curve = (t: number) => readonly [number, number];

function uniformPolyline(curve: Curve, count: number): Polyline {
  const params = uniformParams(0, 1, count);
  return { params, points: params.map((t) => [...curve(t)]), deviation: maxDeviation(curve, params) };
}

function adaptivePolyline(curve: Curve, tolerance: number): Polyline {
  const { points, params } = flattenFunction(curve, 0, 1, tolerance, ADAPTIVE_MIN_DEPTH);
  const pairs = params.map((_, i) => [points[2 * i]!, points[2 * i + 1]!]);
  return { params, points: pairs, deviation: maxDeviation(curve, params) };
}

function optionProblem(state: LessonState): string | null {
  const { samples, tolerance, sampling } = state.options;
  if (typeof samples !== 'number' || !Number.isInteger(samples) || samples < MIN_SAMPLES || samples > MAX_SAMPLES) {
    return `The number of samples must be a whole number from ${MIN_SAMPLES} to ${MAX_SAMPLES}.`;
  }
  if (typeof tolerance !== 'number' || !(tolerance >= MIN_TOLERANCE && tolerance <= MAX_TOLERANCE)) {
    return `The tolerance must be between ${MIN_TOLERANCE} and ${MAX_TOLERANCE}.`;
  }
  if (sampling !== 'uniform' && sampling !== 'adaptive') return 'Sampling must be uniform or adaptive.';
  return null;
}

export const drawing = defineLesson({
  id: 'drawing',
  title: 'Drawing a curve',
  order: 1,
  intro:
    '<p>A screen cannot draw a curve, only straight lines. So every program that shows a curve does the same two things: it works out a few points on it (<strong>samples</strong>) and joins neighbours with straight segments. ' +
    'The question is how many samples, and where. Too few and the polyline cuts corners; the <strong>maximum deviation</strong> below measures by how much, in the same units as the grid.</p>' +
    '<p><strong>Uniform</strong> sampling spaces the parameter evenly and spends as many points on straight stretches as on tight bends. <strong>Adaptive</strong> sampling keeps splitting a piece in half until the curve’s midpoint is within a tolerance of the segment’s midpoint, so points gather where the curve bends. ' +
    'Drag the four control points of this cubic to make the bend sharper and watch both numbers.</p>',
  initial: () => ({
    points: [[0, 0], [1, 4], [4, 4], [5, 0]],
    t: 0,
    options: { sampling: 'uniform', samples: 6, tolerance: 0.05 },
  }),
  views: ['curve', 'notes'],
  controls: [
    {
      type: 'select',
      key: 'sampling',
      label: 'Sampling',
      choices: [
        { value: 'uniform', label: 'uniform in t' },
        { value: 'adaptive', label: 'adaptive (tolerance)' },
      ],
    },
    { type: 'range', key: 'samples', label: 'Uniform samples', min: MIN_SAMPLES, max: MAX_SAMPLES, step: 1 },
    { type: 'range', key: 'tolerance', label: 'Adaptive tolerance', min: MIN_TOLERANCE, max: MAX_TOLERANCE, step: MIN_TOLERANCE },
  ],
  pointLabels: () => LABELS,
  moveHandle: (state, id, position) => {
    const row = HANDLE_IDS.indexOf(id);
    return row < 0 ? state : withPoint(state, row, position);
  },
  validate: optionProblem,
  derive(state) {
    const problem = optionProblem(state);
    if (problem) throw new SplineError('bad-argument', problem);
    const samples = state.options.samples as number;
    const tolerance = state.options.tolerance as number;
    const adaptive = state.options.sampling === 'adaptive';
    const segment = segmentCoefficients('bezier', state.points);
    const curve: Curve = (t) => {
      const [x, y] = pointAt(segment, t) as [number, number];
      return [x, y];
    };

    const uniform = uniformPolyline(curve, samples);
    const tolerated = adaptivePolyline(curve, tolerance);
    const shown = adaptive ? tolerated : uniform;
    const count = shown.points.length;
    const handles: Handle[] = state.points.map((p, i) => ({ id: HANDLE_IDS[i]!, label: LABELS[i]!, position: p, color: i, kind: 'point', row: i }));

    // The two fair comparisons: the same deviation for fewer points, or the same points for a smaller deviation.
    const matchingDeviation = adaptivePolyline(curve, Math.max(uniform.deviation, 1e-9));
    const sameBudget = uniformPolyline(curve, tolerated.points.length);
    const notes = adaptive
      ? [
          `Adaptive at tolerance ${significant(tolerance)}: ${tolerated.points.length} samples, max deviation ${significant(tolerated.deviation)}.`,
          `Uniform with the same ${tolerated.points.length} samples: max deviation ${significant(sameBudget.deviation)}.`,
        ]
      : [
          `Uniform with ${samples} samples: max deviation ${significant(uniform.deviation)}.`,
          `Adaptive at tolerance ${significant(uniform.deviation)} (that deviation as its target): ${matchingDeviation.points.length} samples, measured deviation ${significant(matchingDeviation.deviation)}.`,
        ];
    notes.push(
      'Adaptive sampling tests each piece only at its midpoint, so its measured deviation can come out a little above or below the tolerance.',
      'Try: drag p₁ and p₂ close together over the middle to make a sharp corner; uniform sampling needs many more samples to follow it.',
    );

    return {
      scene: {
        shapes: [
          { id: 'curve', segments: [segment], role: 'main', label: 'the curve' },
          { id: 'samples', polyline: shown.points, role: 'samples', dots: true, label: 'the polyline through the samples' },
        ],
        handles,
        overlays: [{ kind: 'control', points: state.points }],
        bounds: fitBounds([...state.points, ...curveSamples([segment])]),
        readouts: [
          adaptive ? `Adaptive sampling, tolerance ${significant(tolerance)}` : 'Uniform sampling in t',
          `${count} samples, ${count - 1} segments`,
          `max deviation ${significant(shown.deviation)} units`,
        ],
      },
      notes,
    };
  },
});
