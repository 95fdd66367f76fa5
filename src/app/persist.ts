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

/** The most points a link, file or message may bring: no lesson takes more than 200. */
const MAX_POINTS_READ = 1000;

/**
 * `value` as a state of the lesson, if it has the lesson's shape: points of the same dimension,
 * as many as the lesson takes, finite numbers, the same option keys with the same types, and
 * whatever the lesson itself requires (validate). Otherwise a sentence saying what does not
 * fit, for the notice or message that refuses it.
 */
export function sanitizeState(lesson: LessonDefinition, value: unknown): LessonState | string {
  const base = lesson.initial();
  const v = (typeof value === 'object' && value !== null ? value : {}) as Partial<LessonState>;
  if (!Array.isArray(v.points) || typeof v.t !== 'number' || !Number.isFinite(v.t) || typeof v.options !== 'object' || v.options === null) {
    return 'It is not a lesson state: it needs points, a finite t and options.';
  }
  const dim = base.points[0]?.length ?? 2;
  if (v.points.length > MAX_POINTS_READ) return `It has ${v.points.length} points; at most ${MAX_POINTS_READ} are read.`;
  const bad = v.points.findIndex((p) => !(Array.isArray(p) && p.length === dim && p.every((x) => typeof x === 'number' && Number.isFinite(x) && Math.abs(x) <= MAX_COORDINATE)));
  if (bad >= 0) return `Point ${bad + 1} is not ${dim} finite numbers within ±${MAX_COORDINATE.toExponential().replace('e+', 'e')}.`;
  const options: LessonState['options'] = {};
  for (const [key, def] of Object.entries(base.options)) {
    const got = (v.options as Record<string, unknown>)[key];
    options[key] = typeof got === typeof def && (typeof got !== 'number' || Number.isFinite(got)) ? (got as typeof def) : def;
  }
  const state: LessonState = { points: v.points.map((p) => [...(p as number[])]), t: Math.min(Math.max(v.t, 0), 1e6), options };
  const count = checkPointCount(lesson, state);
  if (count) return `It has ${state.points.length} points. ${count}`;
  return lesson.validate?.(state) ?? state;
}

export function loadState(lesson: LessonDefinition): { state: LessonState; notice?: string } {
  const raw = storage()?.getItem(PREFIX + lesson.id);
  if (!raw) return { state: lesson.initial() };
  try {
    const state = sanitizeState(lesson, JSON.parse(raw));
    if (typeof state !== 'string') return { state };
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
