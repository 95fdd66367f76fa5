/**
 * Presentation mode: the lesson as a slide on a fixed 1280×720 stage scaled to the screen,
 * stepped with the keys a clicker or a reveal.js user expects. The step lives in the URL
 * (`#/hermite/3`), so links and the back button restore it.
 */
import { allLessons, lessonSteps, type LessonDefinition, type LessonStep } from './lesson';
import { el } from './views/registry';

export const STAGE_WIDTH = 1280;
export const STAGE_HEIGHT = 720;

export type PresentAction = 'next' | 'prev' | 'first' | 'last' | 'overview' | 'black' | 'help' | 'leave' | 'fullscreen' | 'notes' | 'toggle';

/** Keys to actions; `null` for keys presentation mode leaves alone. */
export function actionForKey(e: KeyboardEvent, presenting: boolean): PresentAction | null {
  if (e.ctrlKey || e.metaKey || e.altKey) return null;
  const target = e.target as HTMLElement | null;
  // Typing in a field, moving a slider or a point: those keys belong to the control.
  if (target?.closest('input, textarea, select, [contenteditable="true"], [role="slider"]')) return null;
  const key = e.key;
  if (!presenting) return key === 'p' || key === 'P' ? 'toggle' : null;
  switch (key) {
    case 'ArrowRight': case ' ': case 'PageDown': case 'n': case 'N': return 'next';
    case 'ArrowLeft': case 'PageUp': case 'p': case 'P': return 'prev';
    case 'Home': return 'first';
    case 'End': return 'last';
    case 'o': case 'O': return 'overview';
    case 'b': case 'B': case '.': return 'black';
    case '?': return 'help';
    case 'Escape': return 'leave';
    case 'f': case 'F': return 'fullscreen';
    case 's': case 'S': return 'notes';
    default: return null;
  }
}

/** Shows only the panels of one step and says where we are. */
export function applyStep(root: HTMLElement, lesson: LessonDefinition, step: number | null): void {
  const steps = lessonSteps(lesson);
  const current: LessonStep | undefined = step === null ? undefined : steps[step - 1];
  root.dataset.presenting = String(Boolean(current));
  for (const panel of root.querySelectorAll<HTMLElement>('.views-grid > .panel')) {
    const view = panel.dataset.view;
    const shown = !current || (view ? current.views.includes(view as never) : Boolean(current.idea));
    panel.classList.toggle('step-hidden', !shown);
  }
  fitPanelText(root, Boolean(current));
  if (current) {
    root.dataset.stepViews = String(current.views.length + (current.idea ? 1 : 0));
    let badge = root.querySelector<HTMLElement>('[data-role="step"]');
    if (!badge) {
      badge = el('p', { className: 'step-badge', attrs: { 'data-role': 'step', 'aria-live': 'polite' } });
      root.append(badge);
    }
    badge.textContent = `${current.title === lesson.title ? lesson.title : `${lesson.title}: ${titleFor(current, lesson)}`} · ${step} / ${steps.length}`;
    delete badge.dataset.more;
    if (!root.dataset.pagingWatched) {
      root.dataset.pagingWatched = '';
      // Scroll does not bubble: caught on the way down, from whichever panel scrolled.
      root.addEventListener('scroll', () => showMoreBelow(root), { capture: true, passive: true });
    }
  } else {
    root.querySelector('[data-role="step"]')?.remove();
  }
}

const shownPanels = (root: HTMLElement) => [...root.querySelectorAll<HTMLElement>('.views-grid > .panel:not(.step-hidden)')];
const moreBelow = (panel: HTMLElement) => panel.scrollTop + panel.clientHeight < panel.scrollHeight - 1;
const moreAbove = (panel: HTMLElement) => panel.scrollTop > 0;

/**
 * The badge says when a panel of the step has more below what is shown (`data-more`, drawn by
 * the style sheet): the panel's scroll position tells a screen reader the same, and a live
 * badge whose text said it would speak at every page.
 */
function showMoreBelow(root: HTMLElement): void {
  const badge = root.querySelector<HTMLElement>('[data-role="step"]');
  if (!badge) return;
  if (shownPanels(root).some(moreBelow)) badge.dataset.more = '';
  else delete badge.dataset.more;
}

/** How much of the last page a new page keeps in sight, in the stage's px: a line or two to read on from. */
const PAGE_OVERLAP_PX = 60;

/**
 * A step whose panel still does not fit at the smallest text scrolls; Next and Previous page
 * through it before they leave the step, so a clicker reaches all of it without a mouse, as a
 * PDF viewer pages through a tall slide. Returns whether it paged.
 */
export function pageWithinStep(root: HTMLElement, direction: 1 | -1): boolean {
  const panels = shownPanels(root);
  const panel = direction > 0 ? panels.find(moreBelow) : panels.reverse().find(moreAbove);
  if (!panel) return false;
  const reduce = typeof matchMedia === 'function' && matchMedia('(prefers-reduced-motion: reduce)').matches;
  panel.scrollBy({ top: direction * Math.max(1, panel.clientHeight - PAGE_OVERLAP_PX), behavior: reduce ? 'instant' : 'smooth' });
  return true;
}

/** The stage's text sizes, in px, a panel steps down through before its content scrolls: 20 on the stage is 30 on a 1080p projector. */
const FITTED_SIZES = [26, 24, 22, 20];
/** The fitting of a step: the frame it waits for, then what watches its panels. */
interface StepFitting {
  frame: number;
  watcher?: ResizeObserver;
}
const fitting = new WeakMap<HTMLElement, StepFitting>();

const overflows = (panel: HTMLElement) => panel.scrollHeight > panel.clientHeight + 1 || panel.scrollWidth > panel.clientWidth + 1;

/** Shrinks a panel's text a step at a time while its content does not fit it. */
function shrinkToFit(panel: HTMLElement): void {
  for (const size of FITTED_SIZES) {
    if (!overflows(panel)) return;
    if (parseFloat(panel.style.fontSize || '99') <= size) continue;
    panel.style.fontSize = `${size}px`;
  }
}

/**
 * On a slide, a panel whose content does not fit (a lesson's idea in 28 px, a wide system of
 * equations) shrinks its text, down to 20 px, before it scrolls; its plot has first given up
 * the height it can (styles.css). Each step starts again from the stage's size. Content that
 * grows later (typeset after the step, a longer number) shrinks it further, never back up:
 * growing back would resize what is watched and refit it again, frame after frame.
 */
function fitPanelText(root: HTMLElement, presenting: boolean): void {
  const panels = [...root.querySelectorAll<HTMLElement>('.views-grid > .panel')];
  for (const panel of panels) panel.style.removeProperty('font-size');
  const previous = fitting.get(root);
  if (previous) {
    cancelAnimationFrame(previous.frame);
    previous.watcher?.disconnect();
    fitting.delete(root);
  }
  if (!presenting) return;
  const shown = panels.filter((p) => !p.classList.contains('step-hidden'));
  // After the frame's layout, with the slide's styles applied (the body's class follows this call).
  const state: StepFitting = {
    frame: requestAnimationFrame(() => {
      if (!root.isConnected) return;
      shown.forEach(shrinkToFit);
      showMoreBelow(root);
      state.watcher = new ResizeObserver((entries) => {
        for (const panel of new Set(entries.map((e) => e.target.parentElement?.closest<HTMLElement>('.panel')))) if (panel) shrinkToFit(panel);
        showMoreBelow(root);
      });
      for (const panel of shown) for (const child of panel.children) state.watcher.observe(child);
    }),
  };
  fitting.set(root, state);
}

const VIEW_TITLES: Record<string, string> = {
  curve: 'the curve',
  equations: 'constraint equations',
  'constraint-matrix': 'constraint matrix',
  'basis-matrix': 'basis matrix',
  coefficients: 'coefficients',
  blending: 'blending functions',
  'per-axis': 'coordinates against t',
  notes: 'what the numbers say',
};

/** A step's title; a step named after a view takes the title the lesson gives that view, as its panel does. */
export function titleFor(step: LessonStep, lesson: LessonDefinition): string {
  const ownTitle = lesson.viewTitles?.[step.title as keyof NonNullable<LessonDefinition['viewTitles']>];
  return ownTitle ?? VIEW_TITLES[step.title] ?? step.title;
}

/** Scales the stage to fit the window, letterboxed. */
export function fitStage(stage: HTMLElement): void {
  const scale = Math.min(window.innerWidth / STAGE_WIDTH, window.innerHeight / STAGE_HEIGHT);
  stage.style.setProperty('--stage-scale', String(scale));
  stage.style.setProperty('--stage-left', `${(window.innerWidth - STAGE_WIDTH * scale) / 2}px`);
  stage.style.setProperty('--stage-top', `${(window.innerHeight - STAGE_HEIGHT * scale) / 2}px`);
}

/** A full-screen layer (overview, help, black); one at a time; Esc or the same key closes it. */
/** `current` is the lesson on the stage: the overview starts on its card. */
export function showLayer(kind: 'overview' | 'help' | 'black', onPick: (lesson: string) => void, current?: string): HTMLElement {
  document.querySelector('.present-layer')?.remove();
  const layer = el('div', { className: `present-layer layer-${kind}`, attrs: { 'data-role': `layer-${kind}`, role: kind === 'black' ? 'presentation' : 'dialog', 'aria-label': kind, tabindex: '-1' } });
  if (kind === 'overview') {
    const grid = el('ol', { className: 'overview-grid' });
    for (const l of allLessons()) {
      const button = el('button', { className: 'overview-card', attrs: { type: 'button', 'data-lesson-card': l.id } }, el('strong', { text: l.title }), el('span', { text: `${lessonSteps(l).length} steps` }));
      button.addEventListener('click', () => onPick(l.id));
      grid.append(el('li', {}, button));
    }
    layer.append(el('h2', { text: 'All lessons' }), grid);
  } else if (kind === 'help') {
    const keys: [string, string][] = [
      ['→  Space  PageDown  N', 'next step (first the rest of a tall one)'], ['←  PageUp  P', 'previous step (or page)'], ['Home / End', 'first / last step'],
      ['O', 'overview of all lessons'], ['B', 'black screen'], ['F', 'full screen'], ['S', 'speaker notes window'], ['?', 'this help'], ['Esc', 'leave presentation mode'],
    ];
    layer.append(el('h2', { text: 'Keys' }), el('dl', { className: 'key-help' }, ...keys.flatMap(([k, v]) => [el('dt', { text: k }), el('dd', { text: v })])));
  }
  document.body.append(layer);
  // Focus goes into the layer, so keys and a screen reader follow it there.
  (layer.querySelector<HTMLElement>(`[data-lesson-card="${current}"]`) ?? layer.querySelector<HTMLElement>('button') ?? layer).focus();
  return layer;
}

export function closeLayer(): boolean {
  const layer = document.querySelector('.present-layer');
  layer?.remove();
  return Boolean(layer);
}

export const PRESENT_CHANNEL = 'spline-lab-present';
export type PresentMessage = { type: 'position'; lesson: string; step: number; total: number; title: string; notes: string; next?: string } | { type: 'command'; action: 'next' | 'prev' } | { type: 'hello' };
