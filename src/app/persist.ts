import { MAX_COORDINATE } from './input';
import { checkPointCount, type LessonDefinition, type LessonState } from './lesson';
import { writtenAfterLift } from './pointer';

const PREFIX = 'spline-lab:v1:lesson:';

function storage(): Storage | null {
  try {
    return globalThis.localStorage ?? null;
  } catch {
    return null; // storage disabled (private mode, sandboxed iframe)
  }
}

/**
 * Whether `value` has the shape of the lesson's own state: same number of points with the
 * same dimension, finite numbers, the same option keys with the same types, t in range.
 */
export function sanitizeState(lesson: LessonDefinition, value: unknown): LessonState | null {
  const base = lesson.initial();
  if (typeof value !== 'object' || value === null) return null;
  const v = value as Partial<LessonState>;
  if (!Array.isArray(v.points) || typeof v.t !== 'number' || !Number.isFinite(v.t) || typeof v.options !== 'object' || v.options === null) return null;
  const dim = base.points[0]?.length ?? 2;
  if (v.points.length > 1000) return null;
  const points = v.points.map((p) => (Array.isArray(p) && p.length === dim && p.every((x) => typeof x === 'number' && Number.isFinite(x) && Math.abs(x) <= MAX_COORDINATE) ? [...p] : null));
  if (points.some((p) => p === null)) return null;
  const options: LessonState['options'] = {};
  for (const [key, def] of Object.entries(base.options)) {
    const got = (v.options as Record<string, unknown>)[key];
    options[key] = typeof got === typeof def && (typeof got !== 'number' || Number.isFinite(got)) ? (got as typeof def) : def;
  }
  const state: LessonState = { points: points as number[][], t: Math.min(Math.max(v.t, 0), 1e6), options };
  return checkPointCount(lesson, state) || lesson.validate?.(state) ? null : state;
}

export function loadState(lesson: LessonDefinition): { state: LessonState; notice?: string } {
  const raw = storage()?.getItem(PREFIX + lesson.id);
  if (!raw) return { state: lesson.initial() };
  try {
    const state = sanitizeState(lesson, JSON.parse(raw));
    if (state) return { state };
  } catch {
    // fall through to the reset below
  }
  storage()?.removeItem(PREFIX + lesson.id);
  return { state: lesson.initial(), notice: 'The saved state of this lesson could not be read, so it was reset to the defaults.' };
}

const pending = new Map<string, LessonState>();

function writeState(lessonId: string, state: LessonState): void {
  try {
    storage()?.setItem(PREFIX + lessonId, JSON.stringify(state));
  } catch {
    // quota or disabled storage: the lesson still works, it just won't survive a reload
  }
}
/**
 * During a drag a lesson's state is written when the pointer lifts, as the link is: a
 * localStorage write is synchronous, and one every 300 ms cost a drag 30 µs per move on average.
 * One writer per lesson, so a page of several lessons keeps each one's newest state.
 */
const writers = new Map<string, (state: LessonState) => void>();
function writerFor(lessonId: string): (state: LessonState) => void {
  let write = writers.get(lessonId);
  if (!write) writers.set(lessonId, (write = writtenAfterLift((state: LessonState) => writeState(lessonId, state))));
  return write;
}

/** Saves the newest state at most every 300 ms: drags produce a state per frame. */
export function saveState(lessonId: string, state: LessonState): void {
  const scheduled = pending.has(lessonId);
  pending.set(lessonId, state);
  if (scheduled) return;
  window.setTimeout(() => {
    const latest = pending.get(lessonId);
    pending.delete(lessonId);
    if (latest) writerFor(lessonId)(latest);
  }, 300);
}

export function clearState(lessonId: string): void {
  pending.delete(lessonId);
  storage()?.removeItem(PREFIX + lessonId);
}

const URL_PREFIX = 'spline-lab:v1:url:';

/**
 * The state this tab last wrote into the address bar. A reload brings that link back, but
 * localStorage may hold a newer state (the bar is updated at most once a second): a link
 * equal to our own last write is ours, and the saved state wins over it.
 */
export function rememberUrlState(lessonId: string, encoded: string): void {
  try {
    storage()?.setItem(URL_PREFIX + lessonId, encoded);
  } catch {
    // storage disabled: links still work, reloads may be a second behind
  }
}

export function isOwnUrlState(lessonId: string, encoded: string): boolean {
  return storage()?.getItem(URL_PREFIX + lessonId) === encoded;
}
