/**
 * Views that nobody can see yet wait, and catch up before anyone can read them:
 * - on first render, views below the fold are typeset after the lesson is interactive, one
 *   per task (and its formulas spread over tasks: tex.ts's typesetInSteps), so a drag that
 *   starts meanwhile is not held up;
 * - while a point is dragged, views scrolled out of sight wait: laying out their maths every
 *   frame would show nothing. They catch up when they come into view, and all of them when
 *   the pointer lifts (or the page is printed).
 * A waiting panel carries `aria-busy="true"`: its content is not current.
 */
import { isPointerDown } from './pointer';
import { afterNextFrame, inNextTask } from './tasks';

export interface WaitingView {
  panel: HTMLElement;
  /** The part of the panel whose being in sight counts (the panel itself unless given): a table whose caption alone shows is out of sight. */
  sight?: HTMLElement;
  /** Brings the view up to date with the last good state. */
  refresh(): void;
}

export interface Waiting<V extends WaitingView> {
  /** Whether a view's panel (or its `sight`) is out of sight, as the last intersection report said. */
  isOffscreen(panel: HTMLElement): boolean;
  wait(view: V): void;
  /** Brings the view up to date now. */
  show(view: V): void;
  /** Brings up every waiting view in sight (all of them with `all`). */
  catchUp(all: boolean): void;
  /** Brings up the remaining views one per task, unless a pointer is down (the lift does it). */
  drain(): void;
  dispose(): void;
}

/** Whether a panel starts below the first screen (unconnected panels are not). */
export function isBelowFold(panel: HTMLElement): boolean {
  return panel.isConnected && panel.getBoundingClientRect().top >= window.innerHeight;
}

/** `inSteps` runs the bringing up of a view in a task of its own (tex.ts spreads its formulas over tasks). */
export function createWaiting<V extends WaitingView>(views: readonly V[], inSteps: (bringUp: () => void) => void = (bringUp) => bringUp()): Waiting<V> {
  const offscreen = new Set<HTMLElement>();
  const waiting = new Set<V>();
  /** Cancels the step that is due, if one is. */
  let cancelStep: (() => void) | null = null;
  const show = (view: V) => {
    waiting.delete(view);
    view.panel.removeAttribute('aria-busy');
    view.refresh();
  };
  const catchUp = (all: boolean) => {
    for (const view of [...waiting]) if (all || !offscreen.has(view.sight ?? view.panel)) show(view);
  };
  const step = () => {
    cancelStep = null;
    if (isPointerDown()) return;
    const next = waiting.values().next();
    if (!next.done) inSteps(() => show(next.value));
    if (waiting.size) cancelStep = inNextTask(step);
  };
  const visibility = new IntersectionObserver((entries) => {
    for (const e of entries) {
      if (e.isIntersecting) offscreen.delete(e.target as HTMLElement);
      else offscreen.add(e.target as HTMLElement);
    }
    catchUp(false);
  });
  for (const { panel, sight } of views) visibility.observe(sight ?? panel);
  const beforePrint = () => catchUp(true);
  window.addEventListener('beforeprint', beforePrint);
  return {
    isOffscreen: (panel) => offscreen.has(panel),
    wait(view) {
      // A drag asks every frame: the attribute is written once (a write is a mutation even unchanged).
      if (waiting.has(view)) return;
      waiting.add(view);
      view.panel.setAttribute('aria-busy', 'true');
    },
    show,
    catchUp,
    drain() {
      // During a drag the lift brings everything up: a timer per frame would only find the pointer down.
      if (waiting.size && !cancelStep && !isPointerDown()) cancelStep = afterNextFrame(step);
    },
    dispose() {
      visibility.disconnect();
      window.removeEventListener('beforeprint', beforePrint);
      cancelStep?.();
    },
  };
}
