/**
 * When deferred work runs; each function returns a cancel. Work put off after the first screen
 * (waiting.ts, tex.ts) starts after the next frame, so the first screen is painted before it: a
 * timer set during the first render ran before that frame and held it up (Catmull-Rom at
 * 1920×1080, A/B: interactive 632 → 557 ms).
 */

/** Runs `run` in a task of its own, as soon as the browser gets to it. */
export function inNextTask(run: () => void): () => void {
  const timer = setTimeout(run, 0);
  return () => clearTimeout(timer);
}

/** Runs `run` in a task after the next frame. */
export function afterNextFrame(run: () => void): () => void {
  let cancelTask = () => {};
  const frame = requestAnimationFrame(() => (cancelTask = inNextTask(run)));
  return () => {
    cancelAnimationFrame(frame);
    cancelTask();
  };
}
