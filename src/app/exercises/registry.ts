/**
 * Exercises are declarative, like lessons: a file per exercise type calls `defineExercise`
 * with a generator that turns a seed into a variant (the numbers, the parts, their hints and
 * worked solutions, and a pure `grade` per part). Nothing here touches the DOM, so variants and
 * marking are unit-tested without a browser; ui.ts draws them.
 */
import type { Rational } from '../../core';

/** Text with inline TeX between `$…$` (written in this repository, never from input). */
export type Rich = string;

/** A row or column heading: typeset on screen, said in words by a screen reader. */
export interface Label {
  tex: string;
  text: string;
}

/** One line of a worked solution: display TeX, and a sentence saying what the step does. */
export interface SolutionLine {
  tex?: string;
  note?: Rich;
}

/** What a check says about one answer. `score` is the partial credit, 0…1. */
export interface Grade {
  correct: boolean;
  score: number;
  /** Plain text (it is read out by the live region): what is wrong, in terms of the constraints. */
  message: string;
  /** Per-entry marks of a grid answer (rows × columns). */
  entries?: boolean[][];
  /** Per-option marks of a choice answer (whether each box is set as it should be). */
  options?: boolean[];
  /** A recognised, named mistake ('transposed', 'missing-half', 'g1-negative-alpha', …). */
  mistake?: string;
  /** The answer could not be read (a syntax error or an empty field): not an attempt. */
  unreadable?: boolean;
  /** For a syntax error in a polynomial: the 1-based column. */
  column?: number;
}

interface PartBase {
  /** Stable within the exercise: progress is stored under it. */
  id: string;
  /** Short heading, e.g. "The basis polynomial L₀". */
  title: string;
  prompt: Rich;
  /** Up to three, each a step further towards the answer. */
  hints: Rich[];
  /** The worked solution, line by line. */
  solution: SolutionLine[];
}

export interface PolynomialPart extends PartBase {
  kind: 'polynomial';
  /** TeX in front of the field, e.g. `L_0(t) =`. */
  lhs: string;
  /** The field's accessible name, e.g. "L0(t)". */
  label: string;
  /** A right answer as a student could type it (for tests and for "readable" checks). */
  answer: string;
  grade(input: string): Grade;
}

export interface GridPart extends PartBase {
  kind: 'grid';
  rows: Label[];
  columns: Label[];
  /** TeX in front of the grid, e.g. `C =` or `M =`. */
  lhs?: string;
  /** Drawn with matrix brackets (a matrix or vector), or as a plain table (a list of points). */
  brackets: boolean;
  answer: string[][];
  grade(input: string[][]): Grade;
  /** A curve view beside the grid whose handles edit its rows (join-view.ts draws it). */
  figure?: GridFigure;
  /** Drawn as de Casteljau's triangle instead of a table of rows. */
  triangle?: TriangleLayout;
}

/** A given entry of a triangle's top row: its name, and its value as the exercise states it. */
export interface GivenEntry {
  label: Label;
  value: Label;
}

/**
 * De Casteljau's table as textbooks draw it: the given top row of n entries, then the grid's rows
 * level by level (n − 1 entries, then n − 2, …, 1), each under the gap between the two it is
 * interpolated from. Only the presentation changes: the answer is still the grid's rows × columns.
 */
export interface TriangleLayout {
  top: GivenEntry[];
}

/** A point or vector the figure shows but the student cannot move. */
export interface FigureMark {
  id: string;
  label: string;
  position: number[];
  /** A vector: drawn from here to `position`. */
  from?: number[];
  /** Colour of a geometry entry (0–3), as in the lesson views. */
  color: number;
  /** Which way from the point its label goes (a unit vector, y up). */
  side: [number, number];
  /** A handle stands on the point: its label would cover the handle's, so it is left out. */
  covered?: boolean;
}

/** A draggable point: the grid row it stands for, and where it is drawn. */
export interface FigureHandle {
  id: string;
  label: string;
  kind: 'point' | 'tangent';
  /** The grid row it edits. */
  row: number;
  position: number[];
  /** A tangent tip is drawn with a stem from its anchor. */
  anchor?: number[];
  /** The row's values (a tangent's are the vector, not the tip), for the screen reader. */
  value: number[];
  color: number;
  /** Which way from the handle its label goes (a unit vector, y up). */
  side: [number, number];
  /**
   * Too far out for the window: the handle is drawn on its rim (at `position`) with an arrow
   * `toward` where the true point lies (a unit vector, y up), and its label gives `text`, the
   * row's value written out, e.g. `(1.00e6, 0)`.
   */
  offScale?: { toward: [number, number]; text: string };
}

/** What a figure draws for one state of the grid: all numbers computed, nothing left to the view. */
export interface FigureScene {
  /** World window [xmin, xmax, ymin, ymax]. */
  bounds: [number, number, number, number];
  curves: { id: string; label: string; role: 'given' | 'answer'; points: number[][] }[];
  marks: FigureMark[];
  handles: FigureHandle[];
}

/**
 * A figure beside a grid answer: the grid's exact values are its state, typing moves the
 * handles and dragging them fills the fields. Pure: the view only draws and forwards input.
 */
export interface GridFigure {
  /** Accessible name of the figure. */
  label: string;
  /** The state shown while the fields are empty (an unanswered start, not the answer). */
  start: Rational[][];
  scene(values: readonly (readonly Rational[])[]): FigureScene;
  /**
   * The values after handle `id` was dragged to world point `to` (snapped to the figure's grid);
   * `drawn` is the scene of `values` as the figure shows it, where each handle is drawn.
   */
  drag(values: readonly (readonly Rational[])[], id: string, to: readonly number[], drawn: FigureScene): Rational[][];
  /** The values after an arrow key on handle `id` (direction in x and y; `big` with Shift). */
  step(values: readonly (readonly Rational[])[], id: string, direction: readonly [number, number], big: boolean): Rational[][];
  /** How a value is written into a field after a drag (`1.5`, `-1/3`). */
  format(value: Rational): string;
}

export interface ChoicePart extends PartBase {
  kind: 'choice';
  options: Rich[];
  /** Indices of the options that should be ticked. */
  answer: number[];
  grade(selected: number[]): Grade;
}

export type ExercisePart = PolynomialPart | GridPart | ChoicePart;
/** Any part's answer, as stored in progress. */
export type AnswerValue = string | string[][] | number[];

export interface Variant {
  /** What is given, in words. */
  statement: Rich;
  /** The given numbers, as display TeX lines. */
  given: string[];
  parts: ExercisePart[];
}

export interface ExerciseDefinition {
  id: string;
  title: string;
  /** Position in the list (the lecture's order). */
  order: number;
  /** The lesson this exercise practises (its id); the lesson links here. */
  lesson: string;
  /** One sentence for the list. */
  summary: string;
  /** Seed 0 is the lecture's own numbers (or see `origin`); any other seed a fresh, readable variant. */
  generate(seed: number): Variant;
  /** False when every seed gives the same exercise (nothing to vary). */
  varies?: boolean;
  /** What seed 0's numbers are, when not the lecture's own (the lecture has no example there). */
  origin?: string;
}

const registry = new Map<string, ExerciseDefinition>();

export function defineExercise(exercise: ExerciseDefinition): ExerciseDefinition {
  if (registry.has(exercise.id)) throw new Error(`Exercise "${exercise.id}" is defined twice.`);
  registry.set(exercise.id, exercise);
  return exercise;
}

export function getExercise(id: string): ExerciseDefinition | undefined {
  return registry.get(id);
}

export function allExercises(): ExerciseDefinition[] {
  return [...registry.values()].sort((a, b) => a.order - b.order);
}

/** The exercises that practise a lesson, for its "Practise" links. */
export function exercisesFor(lessonId: string): ExerciseDefinition[] {
  return allExercises().filter((e) => e.lesson === lessonId);
}

/** The route prefix: `#/exercises` lists them, `#/exercises/<id>?seed=<n>` opens one. */
export const EXERCISES_ROUTE = 'exercises';
/** Seeds are small whole numbers so they can be read out to a class. */
export const MAX_SEED = 99_999;

export interface ExerciseRoute {
  /** Absent for the list. */
  id?: string;
  seed: number;
  /** The seed in the link could not be used (shown as a notice; seed 0 is used). */
  badSeed?: boolean;
}

/** `#/exercises/hermite?seed=42` → { id: 'hermite', seed: 42 }. Never throws. */
export function parseExerciseRoute(hash: string): ExerciseRoute {
  const raw = hash.replace(/^#\/?/, '');
  const [path = '', query = ''] = raw.split('?', 2);
  const [, idPart = ''] = path.split('/');
  const route: ExerciseRoute = { seed: 0 };
  if (/^[a-z][a-z0-9-]{0,39}$/.test(idPart)) route.id = idPart;
  const seedText = new URLSearchParams(query).get('seed');
  if (seedText !== null) {
    const seed = Number(seedText);
    if (/^\d{1,6}$/.test(seedText.trim()) && seed <= MAX_SEED) route.seed = seed;
    else route.badSeed = true;
  }
  return route;
}

export function formatExerciseRoute(id: string, seed: number): string {
  return seed === 0 ? `#/${EXERCISES_ROUTE}/${id}` : `#/${EXERCISES_ROUTE}/${id}?seed=${seed}`;
}
