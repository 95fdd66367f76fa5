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
