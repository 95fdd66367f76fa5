/**
 * Exercise progress (attempts, scores, hints, last answers) in localStorage under one versioned
 * key. Everything read back, from storage or from an imported file, is validated: a record that
 * does not fit is reset with a notice, never trusted and never a crash.
 */
import type { AnswerValue, Grade } from './registry';

export const PROGRESS_KEY = 'spline-lab:v1:progress';
export const PROGRESS_VERSION = 1;

export interface PartProgress {
  /** Checks of a readable answer. */
  attempts: number;
  /** Best partial credit so far, 0…1. */
  score: number;
  solved: boolean;
  /** How many hints are shown. */
  hints: number;
  /** Whether the worked solution was opened. */
  solution: boolean;
  /** The last answer checked. */
  answer?: AnswerValue;
}

export interface ExerciseProgress {
  /** The variant the parts below belong to. */
  seed: number;
  /** Checks over all variants. */
  attempts: number;
  /** Score of the current variant (mean of its parts' best scores), 0…1. */
  score: number;
  /** Best score over all variants. */
  best: number;
  parts: Record<string, PartProgress>;
}

export interface Progress {
  version: typeof PROGRESS_VERSION;
  exercises: Record<string, ExerciseProgress>;
}

export const emptyProgress = (): Progress => ({ version: PROGRESS_VERSION, exercises: {} });

const ID = /^[a-z][a-z0-9-]{0,39}$/;
const PART_ID = /^[A-Za-z][A-Za-z0-9-]{0,39}$/;
const MAX_TEXT = 2000;
const MAX_GRID = 12;

const isRecord = (x: unknown): x is Record<string, unknown> => typeof x === 'object' && x !== null && !Array.isArray(x);
const isCount = (x: unknown): x is number => typeof x === 'number' && Number.isInteger(x) && x >= 0 && x <= 1e7;
const isFraction = (x: unknown): x is number => typeof x === 'number' && Number.isFinite(x) && x >= 0 && x <= 1;
const isText = (x: unknown): x is string => typeof x === 'string' && x.length <= MAX_TEXT;

function isAnswer(x: unknown): x is AnswerValue {
  if (isText(x)) return true;
  if (!Array.isArray(x) || x.length > MAX_GRID * MAX_GRID) return false;
  if (x.every((v) => isCount(v) && v < 100)) return true;
  return x.length <= MAX_GRID && x.every((row) => Array.isArray(row) && row.length <= MAX_GRID && row.every((v) => typeof v === 'string' && v.length <= 200));
}

function validPart(x: unknown): PartProgress | null {
  if (!isRecord(x)) return null;
  const { attempts, score, solved, hints, solution, answer } = x;
  if (!isCount(attempts) || !isFraction(score) || typeof solved !== 'boolean' || !isCount(hints) || hints > 3 || typeof solution !== 'boolean') return null;
  if (answer !== undefined && !isAnswer(answer)) return null;
  return { attempts, score, solved, hints, solution, ...(answer !== undefined ? { answer } : {}) };
}

function validExercise(x: unknown): ExerciseProgress | null {
  if (!isRecord(x)) return null;
  const { seed, attempts, score, best, parts } = x;
  if (!isCount(seed) || !isCount(attempts) || !isFraction(score) || !isFraction(best) || !isRecord(parts)) return null;
  const out: Record<string, PartProgress> = {};
  for (const [id, part] of Object.entries(parts)) {
    const valid = PART_ID.test(id) ? validPart(part) : null;
    if (!valid) return null;
    out[id] = valid;
  }
  return { seed, attempts, score, best, parts: out };
}

/** The progress in `value`, or null if anything in it does not have the expected shape. */
export function validateProgress(value: unknown): Progress | null {
  if (!isRecord(value) || value.version !== PROGRESS_VERSION || !isRecord(value.exercises)) return null;
  const exercises: Record<string, ExerciseProgress> = {};
  for (const [id, record] of Object.entries(value.exercises)) {
    const valid = ID.test(id) ? validExercise(record) : null;
    if (!valid) return null;
    exercises[id] = valid;
  }
  return { version: PROGRESS_VERSION, exercises };
}

export const RESET_NOTICE_CORRUPT = 'Your saved exercise progress could not be read, so it was reset. Scores start again from zero.';
export const RESET_NOTICE_OLD = 'Your saved exercise progress came from an older version of Spline Lab, so it was reset. Scores start again from zero.';

/** Reads a stored record (the raw string, or null if there is none); never throws. */
export function parseStoredProgress(raw: string | null): { progress: Progress; notice?: string } {
  if (raw === null) return { progress: emptyProgress() };
  let value: unknown;
  try {
    value = JSON.parse(raw);
  } catch {
    return { progress: emptyProgress(), notice: RESET_NOTICE_CORRUPT };
  }
  const progress = validateProgress(value);
  if (progress) return { progress };
  const old = isRecord(value) && typeof value.version === 'number' && value.version < PROGRESS_VERSION;
  return { progress: emptyProgress(), notice: old ? RESET_NOTICE_OLD : RESET_NOTICE_CORRUPT };
}

function storage(): Storage | null {
  try {
    return globalThis.localStorage ?? null;
  } catch {
    return null; // storage disabled (private mode, sandboxed iframe)
  }
}

/** The stored progress; a record that cannot be used is replaced by an empty one, with a notice. */
export function loadProgress(): { progress: Progress; notice?: string } {
  let raw: string | null = null;
  try {
    raw = storage()?.getItem(PROGRESS_KEY) ?? null;
  } catch {
    raw = null;
  }
  const loaded = parseStoredProgress(raw);
  if (loaded.notice) saveProgress(loaded.progress);
  return loaded;
}

export function saveProgress(progress: Progress): void {
  try {
    storage()?.setItem(PROGRESS_KEY, JSON.stringify(progress));
  } catch {
    // quota or disabled storage: the exercises still work, progress just won't survive a reload
  }
}

// ---------------------------------------------------------------------------------------------
// Updates (pure: each returns a new Progress)

const freshPart = (): PartProgress => ({ attempts: 0, score: 0, solved: false, hints: 0, solution: false });

/** The exercise's record for this variant: a different seed starts the parts afresh. */
export function exerciseRecord(progress: Progress, id: string, seed: number): ExerciseProgress {
  const record = progress.exercises[id];
  if (!record) return { seed, attempts: 0, score: 0, best: 0, parts: {} };
  return record.seed === seed ? record : { ...record, seed, score: 0, parts: {} };
}

export function partRecord(record: ExerciseProgress, partId: string): PartProgress {
  return record.parts[partId] ?? freshPart();
}

function updatePart(progress: Progress, id: string, seed: number, partIds: readonly string[], partId: string, change: (p: PartProgress) => PartProgress): Progress {
  const record = exerciseRecord(progress, id, seed);
  const parts = { ...record.parts, [partId]: change(partRecord(record, partId)) };
  const score = partIds.reduce((sum, p) => sum + (parts[p]?.score ?? 0), 0) / Math.max(1, partIds.length);
  const attempts = record.attempts + ((parts[partId]!.attempts - partRecord(record, partId).attempts));
  const next: ExerciseProgress = { seed, attempts, score, best: Math.max(record.best, score), parts };
  return { ...progress, exercises: { ...progress.exercises, [id]: next } };
}

/** A check of a part: an attempt (if the answer could be read), the best score, the answer. */
export function recordCheck(progress: Progress, id: string, seed: number, partIds: readonly string[], partId: string, answer: AnswerValue, grade: Grade): Progress {
  return updatePart(progress, id, seed, partIds, partId, (p) => ({
    ...p,
    answer,
    attempts: p.attempts + (grade.unreadable ? 0 : 1),
    score: Math.max(p.score, grade.unreadable ? 0 : grade.score),
    solved: p.solved || grade.correct,
  }));
}

export function recordHint(progress: Progress, id: string, seed: number, partIds: readonly string[], partId: string, hintCount: number): Progress {
  return updatePart(progress, id, seed, partIds, partId, (p) => ({ ...p, hints: Math.min(hintCount, p.hints + 1) }));
}

export function recordSolution(progress: Progress, id: string, seed: number, partIds: readonly string[], partId: string): Progress {
  return updatePart(progress, id, seed, partIds, partId, (p) => ({ ...p, solution: true }));
}

// ---------------------------------------------------------------------------------------------
// Export and import

export function progressFile(progress: Progress): string {
  return JSON.stringify({ app: 'spline-lab', kind: 'exercise-progress', ...progress }, null, 2);
}

/** Reads an exported file: the progress in it, or a message saying why it was refused. */
export function readProgressFile(text: string): Progress | string {
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch {
    return 'This file is not valid JSON, so nothing was imported.';
  }
  if (!isRecord(value) || value.app !== 'spline-lab' || value.kind !== 'exercise-progress') {
    return 'This is not a Spline Lab progress file, so nothing was imported.';
  }
  if (value.version !== PROGRESS_VERSION) return 'This progress file comes from another version of Spline Lab, so nothing was imported.';
  return validateProgress(value) ?? 'This progress file is damaged (some records do not have the expected shape), so nothing was imported.';
}

/** Imported records replace the same exercises' records; others are kept. */
export function mergeProgress(current: Progress, imported: Progress): Progress {
  return { version: PROGRESS_VERSION, exercises: { ...current.exercises, ...imported.exercises } };
}
