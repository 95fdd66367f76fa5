import { evalPoly, flattenFunction, maxDeviation, uniformParams } from '../../core';
import { formatNumber } from '../format';
import { defineLesson, withPoint, type LessonState } from '../lesson';
import { segmentCoefficients } from '../model/cubic';
import { curveSamples, withWindowAround } from '../model/scene';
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
  points: number[][];
  deviation: number;
}

type Curve = (t: number) => readonly [number, number];

function uniformPolyline(curve: Curve, count: number): Polyline {
  const params = uniformParams(0, 1, count);
  return { points: params.map((t) => [...curve(t)]), deviation: maxDeviation(curve, params) };
}

function adaptivePolyline(curve: Curve, tolerance: number): Polyline {
  const { points, params } = flattenFunction(curve, 0, 1, tolerance, ADAPTIVE_MIN_DEPTH);
  const pairs = params.map((_, i) => [points[2 * i]!, points[2 * i + 1]!]);
  return { points: pairs, deviation: maxDeviation(curve, params) };
}

/** Tolerances tried for a target deviation, largest first, as factors 2^(k/4) from 8 down to 1/16. */
const TOLERANCE_FACTORS = Array.from({ length: 29 }, (_, i) => 2 ** ((12 - i) / 4));

/**
 * Adaptive sampling that stays within `deviation`, at the largest tolerance tried that does (so
 * with about the fewest samples; larger tolerances are also the cheap ones to try), or null.
 */
function adaptiveWithin(curve: Curve, deviation: number): Polyline | null {
  for (const factor of TOLERANCE_FACTORS) {
    const candidate = adaptivePolyline(curve, deviation * factor);
    if (candidate.deviation <= deviation) return candidate;
  }
  return null;
}

/** Below this the polyline is the curve, to rounding: a straight segment. */
const STRAIGHT = 1e-9;

function comparison(curve: Curve, shown: Polyline, adaptive: boolean, tolerance: number): string[] {
  if (shown.deviation < STRAIGHT) return ['This curve is straight: any two samples draw it exactly.'];
  if (adaptive) {
    const sameBudget = uniformPolyline(curve, shown.points.length);
    return [
      `Adaptive at tolerance ${significant(tolerance)}: ${shown.points.length} samples, max deviation ${significant(shown.deviation)}.`,
      `Uniform with the same ${shown.points.length} samples: max deviation ${significant(sameBudget.deviation)}.`,
    ];
  }
  const matching = adaptiveWithin(curve, shown.deviation);
  return [
    `Uniform with ${shown.points.length} samples: max deviation ${significant(shown.deviation)}.`,
    matching
      ? `Adaptive sampling needs ${matching.points.length} samples to stay within the same deviation (it reaches ${significant(matching.deviation)}).`
      : 'Adaptive sampling found no tolerance that stays within the same deviation.',
  ];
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
    '<p>A screen draws only straight lines, so a program shows a curve by computing points on it (<strong>samples</strong>) and joining neighbours. ' +
    'The <strong>maximum deviation</strong> says how far the polyline strays from the curve, in grid units. <strong>Uniform</strong> sampling steps t evenly; ' +
    '<strong>adaptive</strong> sampling halves each piece until its midpoint is within a tolerance, so you choose the error and it finds the count. Drag the control points to sharpen the bend.</p>',
  initial: () => ({
    points: [[0, 0], [4, 5], [1, 5], [5, 0]],
    t: 0,
    options: { sampling: 'uniform', samples: 8, tolerance: 0.05 },
  }),
  views: ['curve', 'notes'],
  viewTitles: { notes: 'Uniform or adaptive' },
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
    const samples = state.options.samples as number;
    const tolerance = state.options.tolerance as number;
    const adaptive = state.options.sampling === 'adaptive';
    const segment = segmentCoefficients('bezier', state.points);
    // Straight Horner per axis: the comparisons below evaluate the curve tens of thousands of times a frame.
    const curve: Curve = (t) => [evalPoly(segment[0]!, t), evalPoly(segment[1]!, t)];

    const shown = adaptive ? adaptivePolyline(curve, tolerance) : uniformPolyline(curve, samples);
    const count = shown.points.length;
    const handles: Handle[] = state.points.map((p, i) => ({ id: HANDLE_IDS[i]!, label: LABELS[i]!, position: p, color: i, kind: 'point', row: i }));

    const notes = comparison(curve, shown, adaptive, tolerance);
    notes.push(
      'The adaptive test looks only at each piece’s midpoint, so its measured deviation can land a little above or below the tolerance.',
      'On a single cubic neither always wins. Uniform t already crowds samples into tight bends, because the parameter slows down there; and halving gives a symmetric curve 3, 5, 9, 17… samples. ' +
        'Adaptive sampling’s strength is that you state the error you accept and it finds the count, for any curve at any zoom: this app draws its curves that way, to a third of a pixel.',
    );

    return {
      scene: withWindowAround({
        shapes: [
          { id: 'curve', segments: [segment], role: 'main', label: 'the curve' },
          { id: 'samples', polyline: shown.points, role: 'samples', dots: true, label: 'the polyline through the samples' },
        ],
        handles,
        overlays: [{ kind: 'control', points: state.points }],
        readouts: [
          adaptive ? `Adaptive sampling, tolerance ${significant(tolerance)}` : 'Uniform sampling in t',
          `${count} samples, ${count - 1} segments`,
          `max deviation ${significant(shown.deviation)} units`,
        ],
      }, () => [...state.points, ...curveSamples([segment])]),
      notes,
    };
  },
});
