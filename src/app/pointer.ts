/**
 * Whether a pointer is down anywhere on the page (a drag is going on), and a way to hear when
 * it lifts. Work that nobody can see during a drag (MathML, panels scrolled out of view) waits
 * for the lift.
 */
let down = false;
const lifts = new Set<() => void>();

if (typeof window !== 'undefined') {
  const lift = () => {
    if (!down) return;
    down = false;
    for (const listener of [...lifts]) listener();
  };
  const listen = { capture: true, passive: true };
  window.addEventListener('pointerdown', () => (down = true), listen);
  for (const type of ['pointerup', 'pointercancel', 'blur']) window.addEventListener(type, lift, listen);
}

export const isPointerDown = (): boolean => down;

/** Calls `listener` each time the pointer lifts; returns the unsubscribe. */
export function onPointerLift(listener: () => void): () => void {
  lifts.add(listener);
  return () => lifts.delete(listener);
}

/**
 * A writer for what no one reads while a pointer drags (a plot's text alternative, the link in the
 * address bar): it writes at once when no pointer is down, and otherwise once, with the newest
 * value, when the pointer lifts.
 */
export function writtenAfterLift<T>(write: (value: T) => void): (value: T) => void {
  let pending: { value: T } | null = null;
  return (value) => {
    if (!down) return write(value);
    if (!pending) {
      const stop = onPointerLift(() => {
        stop();
        const { value: newest } = pending!;
        pending = null;
        write(newest);
      });
    }
    pending = { value };
  };
}

/** How often a drag rewrites text that is read rather than watched: digits that change sixty times a second cannot be read. */
export const READING_PACE_MS = 125;

/** How long after a paced write falls due it waits for a frame to make it: a frame and a little. */
const AT_REST_MS = 20;

/** A writer at a reader's pace (writtenAtReadingPace). */
export interface PacedWriter<T> {
  (value: T, now?: boolean): void;
  /** Drops the write that is due, if one is: whatever writes the text instead makes it needless. */
  cancel(): void;
}

/**
 * A writer for text that is read rather than watched (a readout's digits, a badge's numbers, the
 * point table's fields): during a drag it writes at most once every READING_PACE_MS, the newest
 * value after each interval (AT_REST_MS) and when the pointer lifts; with no pointer down, or with
 * `now`, it writes at once. `held` runs each time a value is held back (the table marks itself busy).
 */
export function writtenAtReadingPace<T>(write: (value: T) => void, held?: () => void): PacedWriter<T> {
  let pending: { value: T } | null = null;
  let writtenAt = -Infinity;
  let timer = 0;
  let stopListening: (() => void) | null = null;
  const cancel = () => {
    pending = null;
    clearTimeout(timer);
    timer = 0;
    stopListening?.();
    stopListening = null;
  };
  const writeNow = (value: T) => {
    cancel();
    writtenAt = performance.now();
    write(value);
  };
  const writePending = () => pending && writeNow(pending.value);
  const paced = (value: T, now = false) => {
    if (!down || now) return writeNow(value);
    const wait = READING_PACE_MS - (performance.now() - writtenAt);
    if (wait <= 0) return writeNow(value);
    pending = { value };
    held?.();
    // While the pointer moves, the next frame's render makes the write that falls due, with the
    // rest of that frame's drawing; the timer makes it only for a pointer at rest.
    timer ||= window.setTimeout(writePending, wait + AT_REST_MS);
    stopListening ??= onPointerLift(writePending);
  };
  return Object.assign(paced, { cancel });
}
