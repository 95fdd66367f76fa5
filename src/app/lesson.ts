/**
 * Lessons are declarative: a file per lesson calls `defineLesson` with its state, the views
 * it shows and its text, the way KaTeX registers each function with `defineFunction`.
 * Adding a lesson touches no view.
 */
import type { LessonModel } from './model/types';

/** Everything a student can change in a lesson; plain JSON so it can be saved and shared. */
export interface LessonState {
  /** Geometry, in the lesson's own order (points, tangent vectors, …), each [x, y] or [x, y, z]. */
  points: number[][];
  /** The parameter shown by the t-slider. */
  t: number;
  options: Record<string, number | boolean | string>;
}

export type ViewName =
  | 'curve'
  | 'equations'
  | 'constraint-matrix'
  | 'basis-matrix'
  | 'coefficients'
  | 'blending'
  | 'per-axis'
  | 'notes';

/** One step of a lesson in presentation mode: what the slide shows, and what the speaker says. */
export interface LessonStep {
  title: string;
  views: ViewName[];
  /** Show the lesson's idea text on this step. */
  idea?: boolean;
  notes?: string;
}

export type Control = (
  /** `max` may follow the state (a segment slider's range follows the number of points). */
  | { type: 'range'; key: string; label: string; min: number; max: number | ((state: LessonState) => number); step: number }
  | { type: 'toggle'; key: string; label: string }
  | { type: 'select'; key: string; label: string; choices: { value: string; label: string }[] }
  | { type: 'button'; label: string; action: (state: LessonState) => LessonState }
  /**
   * A typed field (a knot vector, a list): `value` is what it shows, `commit` the state it asks
   * for; a SplineError from commit or a message from validate appears beside the field.
   */
  | { type: 'text'; key: string; label: string; value: (state: LessonState) => string; commit: (state: LessonState, text: string) => LessonState }
) & {
  /** Show the control only in some states (e.g. a mode's own settings). */
  shownWhen?: (state: LessonState) => boolean;
  /**
   * The views whose drawing it changes, when not all of them: an embed of other views leaves it
   * out, since it would change nothing there (tests/unit/controls.test.ts holds it to this).
   */
  views?: ViewName[];
};

export interface LessonDefinition {
  id: string;
  title: string;
  /** Position in the lecture's order. */
  order: number;
  /** A paragraph or two in our own words (trusted, written in this repo). */
  intro: string;
  /** A slip in the lecture worth pointing out, if any. */
  commonMistake?: string;
  initial: () => LessonState;
  /** State → everything the views show, computed by the maths core. */
  derive: (state: LessonState) => LessonModel;
  views: ViewName[];
  /** Panel headings where the generic one would mislead (Lagrange has no constraint matrix). */
  viewTitles?: Partial<Record<ViewName, string>>;
  controls?: Control[];
  /** Where a dragged handle with this id puts the state. */
  moveHandle?: (state: LessonState, id: string, position: number[]) => LessonState;
  /** Where dragging mark `mark` of the blending plot (a knot) to parameter t puts the state; marks are draggable only with this. */
  moveMark?: (state: LessonState, mark: number, t: number) => LessonState;
  /** A control just set option `key`: the state made consistent with it (e.g. points added or dropped for a new count). */
  onOptionChange?: (state: LessonState, key: string) => LessonState;
  /** Presentation steps in the lecture's order; by default the idea, then one view at a time. */
  steps?: LessonStep[];
  /** How many geometry rows a state may have; default exactly as many as `initial()`. */
  pointRange?: [number, number];
  /** Labels of state.points rows for the numeric table. */
  pointLabels?: (state: LessonState) => string[];
  /** Validates a state (from a table edit, a link, storage); returns a message or null. */
  validate?: (state: LessonState) => string | null;
}

const registry = new Map<string, LessonDefinition>();

export function defineLesson(lesson: LessonDefinition): LessonDefinition {
  if (registry.has(lesson.id)) throw new Error(`Lesson "${lesson.id}" is defined twice.`);
  registry.set(lesson.id, lesson);
  return lesson;
}

export function getLesson(id: string): LessonDefinition | undefined {
  return registry.get(id);
}

export function allLessons(): LessonDefinition[] {
  return [...registry.values()].sort((a, b) => a.order - b.order);
}

/** Whether two states show the same thing (a drag that snaps to where the point already is changes nothing). */
export function sameState(a: LessonState, b: LessonState): boolean {
  if (a === b) return true;
  if (a.t !== b.t || a.points.length !== b.points.length) return false;
  if (!a.points.every((p, i) => p.length === b.points[i]!.length && p.every((x, k) => Object.is(x, b.points[i]![k])))) return false;
  const keys = Object.keys(a.options);
  return keys.length === Object.keys(b.options).length && keys.every((k) => Object.is(a.options[k], b.options[k]));
}

/** Replaces one geometry row immutably. */
export function withPoint(state: LessonState, index: number, point: readonly number[]): LessonState {
  const points = state.points.map((p, i) => (i === index ? [...point] : p));
  return { ...state, points };
}

export function lessonSteps(lesson: LessonDefinition): LessonStep[] {
  if (lesson.steps) return lesson.steps;
  const others = lesson.views.filter((v) => v !== 'curve');
  const withCurve = lesson.views.includes('curve');
  return [
    { title: lesson.title, views: withCurve ? ['curve'] : others.slice(0, 1), idea: true },
    ...others.map((v) => ({ title: v, views: withCurve ? (['curve', v] as ViewName[]) : [v] })),
  ];
}

/** Whether a state has a number of geometry rows this lesson accepts; a message if not. */
export function checkPointCount(lesson: LessonDefinition, state: LessonState): string | null {
  const fixed = lesson.initial().points.length;
  const [min, max] = lesson.pointRange ?? [fixed, fixed];
  const n = state.points.length;
  if (n >= min && n <= max) return null;
  return min === max ? `This lesson has exactly ${min} points.` : `Use ${min} to ${max} points.`;
}
