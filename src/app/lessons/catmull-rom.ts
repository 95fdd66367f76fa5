import { continuityAtJoin } from '../../core';
import { formatNumber } from '../format';
import { defineLesson, withPoint, type LessonState } from '../lesson';
import { blendingModel, markerAt, systemModel } from '../model/cubic';
import { lazy } from '../model/lazy';
import { curveSamples, withWindowAround } from '../model/scene';
import { locate, windowedSegments } from '../model/spline';
import type { Badge, Handle, Overlay } from '../model/types';

const MIN_POINTS = 4;
const MAX_POINTS = 200;

const initial = (): LessonState => ({
  points: [[0, 0], [1, 2], [3, 2.5], [4.5, 1], [6, 2], [7, 0]],
  t: 1.5,
  options: { segment: 1, tension: 0.5, showTangents: true },
});

function selectedSegment(state: LessonState): number {
  return Math.min(state.points.length - 2, Math.max(0, Math.round(Number(state.options.segment))));
}

function addPoint(state: LessonState): LessonState {
  if (state.points.length >= MAX_POINTS) return state;
  const last = state.points[state.points.length - 1]!;
  const prev = state.points[state.points.length - 2]!;
  const next = last.map((x, k) => Number((x + (x - prev[k]!)).toFixed(2)));
  return { ...state, points: [...state.points, next] };
}

function removePoint(state: LessonState): LessonState {
  if (state.points.length <= MIN_POINTS) return state;
  const points = state.points.slice(0, -1);
  return { ...state, points, t: Math.min(state.t, points.length - 1), options: { ...state.options, segment: Math.min(selectedSegment(state), points.length - 2) } };
}

export const catmullRom = defineLesson({
  id: 'catmull-rom',
  title: 'Catmull-Rom splines',
  order: 7,
  intro:
    '<p>Typing a tangent at every point gets tedious fast. Catmull-Rom takes the tangents from the points themselves: at p<sub>i</sub> the curve heads parallel to the chord from its previous neighbour to its next one, ' +
    'τ·(p<sub>i+1</sub> − p<sub>i−1</sub>), with τ = ½ in the classic spline. Each segment from p<sub>i</sub> to p<sub>i+1</sub> is then a Hermite curve whose four conditions are read off four neighbouring points, ' +
    'so its geometry vector is [p<sub>i−1</sub>, p<sub>i</sub>, p<sub>i+1</sub>, p<sub>i+2</sub>], and the basis matrix absorbs the tangent rule.</p>' +
    '<p>Neighbouring segments compute the same tangent at their shared point, so every join is C¹, automatically. Pick a segment to see its system; at the ends the missing neighbour repeats the end point.</p>',
  commonMistake:
    'the lecture’s constraint slide writes X(1) = a + b + c, dropping d, and its matrix row as [1 1 1 0]. X(1) is a + b + c + d, so the row is [1 1 1 1]; with the slip, the matrix would not give the ½[…] basis.',
  initial,
  views: ['curve', 'equations', 'basis-matrix', 'coefficients', 'blending', 'notes'],
  controls: [
    { type: 'range', key: 'segment', label: 'Segment i', views: ['curve', 'equations', 'basis-matrix', 'coefficients'], min: 0, max: (state) => state.points.length - 2, step: 1 },
    { type: 'range', key: 'tension', label: 'Tension τ', min: 0, max: 1, step: 0.05 },
    { type: 'toggle', key: 'showTangents', label: 'Tangent at each point', views: ['curve'] },
    { type: 'button', label: 'Add a point', action: addPoint },
    { type: 'button', label: 'Remove the last point', action: removePoint },
  ],
  pointLabels: (state) => state.points.map((_, i) => `p${i}`),
  moveHandle: (state, id, position) => withPoint(state, Number(id.slice(1)), position),
  pointRange: [MIN_POINTS, MAX_POINTS],
  derive(state) {
    const tension = Number(state.options.tension);
    const segments = windowedSegments('catmull-rom', state.points, tension);
    const chosen = selectedSegment(state);
    const segment = segments[chosen]!;
    const { index, t } = locate(state.t, segments.length);
    const marker = markerAt(segments[index]!.coefficients, t);
    const handles: Handle[] = state.points.map((p, i) => ({
      id: `p${i}`,
      label: `p${i}`,
      position: p,
      // Colour the selected segment's window like its geometry entries; others stay neutral.
      color: segment.window.includes(i) ? segment.window.lastIndexOf(i) : 4,
      kind: 'point',
      row: i,
    }));
    const overlays: Overlay[] = state.options.showTangents
      ? state.points.map((p, i) => {
          const prev = state.points[Math.max(0, i - 1)]!;
          const next = state.points[Math.min(state.points.length - 1, i + 1)]!;
          const tangent = p.map((_, k) => tension * (next[k]! - prev[k]!));
          return { kind: 'vector', points: [p, p.map((x, k) => x + tangent[k]!)], label: `τ(p${i + 1} − p${i - 1})` };
        })
      : [];
    const badges = (): Badge[] =>
      segments.slice(1).map((s, i) => {
        const join = continuityAtJoin(segments[i]!.coefficients, s.coefficients);
        return {
          label: `Join at p${i + 1}`,
          on: join.C >= 1,
          detail: `C${join.C < 0 ? '—' : join.C}, G${join.G < 0 ? '—' : join.G}${join.C >= 1 ? '' : `: tangents differ by ${join.differences[1]!.map((d) => formatNumber(d)).join(', ')}`}`,
        };
      });
    const scene = withWindowAround(
      {
        shapes: [
          { id: 'spline', segments: segments.map((s) => s.coefficients), role: 'main' },
          { id: 'selected', segments: [segment.coefficients], role: 'highlight' },
        ],
        handles,
        overlays,
        marker: { ...marker, label: 'P(t)' },
        tRange: [0, segments.length],
        readouts: [`Segment ${chosen}: p${chosen} → p${chosen + 1}, geometry [p${segment.window.join(', p')}]`, `τ = ${formatNumber(tension)}`],
      },
      () => [...state.points, ...curveSamples(segments.map((s) => s.coefficients))],
    );
    return lazy(
      {
        scene,
        system: systemModel('catmull-rom', segment.geometry, tension),
        notes: [
          `Every join is C¹ because both segments use the same tangent τ(p(i+1) − p(i−1)) there.`,
          tension === 0 ? 'With τ = 0 every tangent is zero: the curve stops dead at each point (still C¹, but only because both sides are zero).' : `Larger τ means longer tangents and rounder, looser curves; smaller τ pulls the curve tight to the chords.`,
        ],
      },
      { blending: () => blendingModel('catmull-rom', t, tension), badges },
    );
  },
});
