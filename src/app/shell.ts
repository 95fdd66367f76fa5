/**
 * Mounting a lesson: its chrome, controls and views, and the one-way pipeline
 * inputs → state → derive (core) → views.
 */
import { allLessons, checkPointCount, getLesson, sameState, type Control, type LessonDefinition, type LessonState, type ViewName } from './lesson';
import type { LessonModel } from './model/types';
import { downloadPng, downloadState, downloadSvg, panelTeX, readStateFile } from './export';
import { clearState, loadState, saveState } from './persist';
import { createSizeHold } from './hold';
import { isPointerDown, onPointerLift, writtenAtReadingPace } from './pointer';
import { holdNumbers, placeFaces } from './live-numbers';
import { createWaiting, isBelowFold } from './waiting';
import { drawFirstScreen, typesetInSteps } from './tex';
import { present } from './model/lazy';
import { VIEW_PARTS } from './model/parts';
import { Store } from './store';
import { exercisesFor, formatExerciseRoute } from './exercises/registry';
import { createView, el, keepOverflowReachable, setHidden, setText, viewDragPace, type ViewContext, type ViewInstance } from './views/registry';

export interface MountedLesson {
  root: HTMLElement;
  store: Store<LessonState>;
  dispose(): void;
}

/** Message beside the field that produced it; the field keeps what was typed. */
export function reportInvalid(where: HTMLElement, message: string | null): void {
  const id = `${where.id || (where.id = `f${Math.random().toString(36).slice(2, 9)}`)}-error`;
  let note = document.getElementById(id);
  if (!message) {
    where.removeAttribute('aria-invalid');
    where.removeAttribute('aria-describedby');
    note?.remove();
    return;
  }
  if (!note) {
    note = el('span', { className: 'field-error', attrs: { id, role: 'alert' } });
    where.insertAdjacentElement('afterend', note);
  }
  note.textContent = message;
  where.setAttribute('aria-invalid', 'true');
  where.setAttribute('aria-describedby', id);
}

function controlNode(control: Control, store: Store<LessonState>, lesson: LessonDefinition, status: HTMLElement): HTMLElement {
  const node = controlElement(control, store, lesson, status);
  const shownWhen = control.shownWhen;
  if (shownWhen) store.subscribe((s) => setHidden(node, !shownWhen(s)));
  return node;
}

function controlElement(control: Control, store: Store<LessonState>, lesson: LessonDefinition, status: HTMLElement): HTMLElement {
  const set = (key: string, value: number | boolean | string) => {
    const state = store.state;
    const next = { ...state, options: { ...state.options, [key]: value } };
    store.set(lesson.onOptionChange?.(next, key) ?? next);
  };
  switch (control.type) {
    case 'range': {
      const maxFor = (s: LessonState) => String(typeof control.max === 'function' ? control.max(s) : control.max);
      const input = el('input', { attrs: { type: 'range', min: String(control.min), max: maxFor(store.state), step: String(control.step), 'data-option': control.key } });
      const out = el('output');
      input.addEventListener('input', () => set(control.key, Number(input.value)));
      const label = el('label', { className: 'control' }, `${control.label} `, input, out);
      store.subscribe((s) => {
        const max = maxFor(s);
        if (input.max !== max) input.max = max;
        const v = String(s.options[control.key]);
        if (input.value !== v) input.value = v;
        setText(out, v);
      });
      return label;
    }
    case 'toggle': {
      const input = el('input', { attrs: { type: 'checkbox', 'data-option': control.key } });
      input.addEventListener('change', () => set(control.key, input.checked));
      store.subscribe((s) => {
        const checked = Boolean(s.options[control.key]);
        if (input.checked !== checked) input.checked = checked;
      });
      return el('label', { className: 'control' }, input, ` ${control.label}`);
    }
    case 'select': {
      const select = el('select', { attrs: { 'data-option': control.key } }, ...control.choices.map((c) => el('option', { text: c.label, attrs: { value: c.value } })));
      select.addEventListener('change', () => set(control.key, select.value));
      // Written only when it changes: a drag sets a state per frame, and the select is redrawn for each write.
      store.subscribe((s) => {
        const value = String(s.options[control.key]);
        if (select.value !== value) select.value = value;
      });
      return el('label', { className: 'control' }, `${control.label} `, select);
    }
    case 'text': {
      const input = el('input', { attrs: { type: 'text', spellcheck: 'false', 'data-option': control.key } });
      const commit = () => {
        let next: LessonState;
        try {
          next = control.commit(store.state, input.value);
        } catch (err) {
          reportInvalid(input, (err as Error).message);
          return;
        }
        const problem = checkPointCount(lesson, next) ?? lesson.validate?.(next) ?? null;
        reportInvalid(input, problem);
        if (!problem) store.set(next);
      };
      input.addEventListener('change', commit);
      input.addEventListener('keydown', (e) => e.key === 'Enter' && commit());
      store.subscribe((s) => {
        // Leave a field the student is typing in, or one showing a refused value, as it is.
        const value = control.value(s);
        if (document.activeElement !== input && !input.hasAttribute('aria-invalid') && input.value !== value) input.value = value;
      });
      return el('label', { className: 'control control-text' }, `${control.label} `, input);
    }
    case 'button': {
      const button = el('button', { className: 'btn', text: control.label, attrs: { type: 'button' } });
      button.addEventListener('click', () => {
        const next = control.action(store.state);
        const problem = checkPointCount(lesson, next) ?? lesson.validate?.(next) ?? null;
        status.textContent = problem ?? '';
        if (!problem) store.set(next);
      });
      return button;
    }
  }
}

/** The views a lesson shows: all of them, or those of `only` it has, in the lesson's order. */
export function viewsShown(lesson: LessonDefinition, only?: readonly string[]): ViewName[] {
  return only ? lesson.views.filter((v) => only.includes(v)) : lesson.views;
}

/** Mounts one lesson with the views it names (all of them, or the `only` subset for embeds). */
export interface MountOptions {
  /** Only these views, no idea panel or lesson chrome (embeds). */
  only?: string[];
  /** Start from this state (a shared link) instead of the saved one. */
  initial?: LessonState;
  /** A notice to show at once (an unreadable link). */
  notice?: string;
  /** Save to localStorage (default true). */
  persist?: boolean;
  /** Called after every rendered change with the state and what the core derived from it. */
  onChange?: (state: LessonState, model: LessonModel) => void;
}

export function mountLesson(container: HTMLElement, lesson: LessonDefinition, options: MountOptions = {}): MountedLesson {
  const loaded = options.initial ? { state: options.initial, notice: options.notice } : options.persist === false ? { state: lesson.initial(), notice: options.notice } : { ...loadState(lesson), ...(options.notice ? { notice: options.notice } : {}) };
  const store = new Store<LessonState>(loaded.state, sameState);
  const root = el('section', { className: 'lesson', attrs: { 'data-lesson': lesson.id, 'aria-labelledby': `title-${lesson.id}` } });
  const head = el('header', { className: 'slide-head' });
  const title = el('h1', { text: lesson.title, attrs: { id: `title-${lesson.id}` } });
  const intro = el('div', { className: 'intro' });
  intro.innerHTML = lesson.intro; // written in this repository, never from input
  const idea = el('div', { className: 'panel panel-idea', attrs: { 'data-role': 'idea' } }, intro);
  if (lesson.commonMistake) {
    idea.append(el('aside', { className: 'mistake' }, el('strong', { text: 'Common mistake: ' }), lesson.commonMistake));
  }
  const practice = exercisesFor(lesson.id);
  if (practice.length) {
    idea.append(el('p', { className: 'practise', attrs: { 'data-role': 'practise' } }, ...practice.flatMap((e, i) => [i ? ' · ' : 'Practise: ', el('a', { text: e.title, attrs: { href: formatExerciseRoute(e.id, 0) } })])));
  }
  head.append(title);
  const status = el('p', { className: 'lesson-status', attrs: { role: 'status', 'data-role': 'status' } });
  if (loaded.notice) status.textContent = loaded.notice;
  const controls = el('div', { className: 'controls' });
  const names = viewsShown(lesson, options.only);
  // A control that changes none of the views shown (an embed's) would do nothing.
  const acting = (lesson.controls ?? []).filter((c) => !c.views || c.views.some((v) => names.includes(v)));
  for (const c of acting) controls.append(controlNode(c, store, lesson, status));
  const reset = el('button', { className: 'btn', text: 'Reset', attrs: { type: 'button', 'data-role': 'reset' } });
  reset.addEventListener('click', () => {
    clearState(lesson.id);
    status.textContent = '';
    store.set(lesson.initial());
  });
  controls.append(reset);
  head.append(controls, status);
  const grid = el('div', { className: 'views-grid' });
  root.append(head, grid);
  container.append(root);

  const ctx: ViewContext = {
    lesson,
    getState: () => store.state,
    setState: (next, timing) => (timing?.now ? store.setNow(next) : store.set(next)),
    highlight: (index) => {
      if (index === null) delete root.dataset.highlight;
      else root.dataset.highlight = String(index % 4);
    },
    reportInvalid,
  };
  const views: { panel: HTMLElement; name: ViewName; view: ViewInstance }[] = names.map((name) => {
    const panel = el('div');
    grid.append(panel);
    return { panel, name, view: createView(name, panel, ctx) };
  });
  // The idea sits beside the curve, so the curve is on screen from the first moment (slide-like).
  if (!options.only) {
    grid.insertBefore(idea, views.find((v) => v.name !== 'curve')?.panel ?? null);
    for (const { panel, name } of views) addPanelTools(panel, name, lesson);
    controls.append(stateFileTools(lesson, store, status));
  }
  grid.style.setProperty('--panels-beside-curve', String(grid.children.length - 1));

  let good: { state: LessonState; model: LessonModel } | null = null;
  const checkOverflow = keepOverflowReachable(root);
  const waitingViews = views.map((entry) => ({
    ...entry,
    read: viewDragPace(entry.name) === 'reading',
    refresh: () => {
      if (good && !entry.panel.hidden) entry.view.update(good.model, good.state);
    },
  }));
  const waiting = createWaiting(waitingViews, typesetInSteps);
  const sizes = createSizeHold();
  const stopListening = onPointerLift(() => {
    sizes.release();
    waiting.catchUp(true);
  });
  /** Whether a render is drawing: it holds the numbers before and places their faces after. */
  let rendering = false;
  // During a drag the views that are read (viewDragPace) follow at a reader's pace: with the
  // plots of a frame when the pace allows, else on their own between frames, and at the lift.
  const drawRead = writtenAtReadingPace((entries: readonly (typeof waitingViews)[number][]) => {
    const between = !rendering && isPointerDown();
    if (between) holdNumbers();
    for (const entry of entries) {
      if (entry.panel.hidden) continue;
      if (isPointerDown() && waiting.isOffscreen(entry.panel)) waiting.wait(entry);
      else waiting.show(entry);
    }
    if (between) placeFaces();
  });
  const render = (state: LessonState) => {
    let model: LessonModel;
    try {
      // One gate for every way a state arrives (drag, table, control, link, storage).
      const problem = checkPointCount(lesson, state) ?? lesson.validate?.(state) ?? null;
      if (problem) throw new Error(problem);
      model = lesson.derive(state);
    } catch (err) {
      // Keep the last good state on screen and say why the change was refused.
      status.textContent = `That change was not applied: ${(err as Error).message}`;
      if (good && good.state !== state) store.set(good.state);
      return;
    }
    if (good && status.textContent?.startsWith('That change')) status.textContent = '';
    const first = good === null;
    good = { state, model };
    // A view whose part of the model is absent (a Bézier above degree 3 has no 4×4 system) hides.
    const shown = waitingViews.filter(({ panel, name }) => {
      setHidden(panel, !hasPart(model, name));
      return !panel.hidden;
    });
    const dragging = isPointerDown();
    if (dragging) {
      sizes.hold(shown.map(({ panel }) => panel));
      holdNumbers();
    }
    // The first screen is typeset at once; what lies below it waits for the next tasks: the
    // panels below it, and the formulas below it in a panel that reaches past it (tex.ts). The
    // first view shown is on it: asking the layout about it would only lay out empty panels.
    let belowFold = false;
    const read: typeof shown = [];
    const draw = () =>
      shown.forEach((entry, i) => {
        if (first && i > 0) belowFold ||= isBelowFold(entry.panel);
        if (first ? belowFold : dragging && waiting.isOffscreen(entry.panel)) waiting.wait(entry);
        else if (dragging && entry.read) read.push(entry);
        else waiting.show(entry);
      });
    rendering = true;
    try {
      if (first) drawFirstScreen(draw);
      else draw();
      if (dragging) drawRead(read);
    } finally {
      rendering = false;
    }
    if (dragging) placeFaces();
    waiting.drain();
    checkOverflow();
    if (options.persist !== false) saveState(lesson.id, state);
    options.onChange?.(state, model);
  };
  store.subscribe(render);
  store.flush();
  return {
    root,
    store,
    dispose: () => {
      store.dispose();
      waiting.dispose();
      drawRead.cancel();
      for (const { view } of views) view.dispose?.();
      stopListening();
      sizes.release();
    },
  };
}

const TEX_VIEWS: ViewName[] = ['equations', 'constraint-matrix', 'basis-matrix', 'coefficients'];

/** Export buttons in a panel's heading: the curve as SVG/PNG, the maths as TeX. */
function addPanelTools(panel: HTMLElement, name: ViewName, lesson: LessonDefinition): void {
  const heading = panel.querySelector('.panel-title');
  if (!heading) return;
  const tools = el('span', { className: 'panel-tools' });
  const button = (text: string, role: string, run: () => unknown) => {
    const b = el('button', { className: 'btn btn-small', text, attrs: { type: 'button', 'data-role': role } });
    b.addEventListener('click', () => void run());
    tools.append(b);
    return b;
  };
  if (name === 'curve') {
    const svgOf = () => panel.querySelector<SVGSVGElement>('svg.curve-svg')!;
    button('SVG', 'export-svg', () => downloadSvg(svgOf(), `${lesson.id}-curve`));
    button('PNG ×2', 'export-png', () => downloadPng(svgOf(), `${lesson.id}-curve`));
  }
  if (TEX_VIEWS.includes(name)) {
    const copy = button('Copy TeX', 'copy-tex', async () => {
      const ok = await navigator.clipboard?.writeText(panelTeX(panel)).then(() => true, () => false);
      copy.textContent = ok ? 'Copied' : 'Copy failed';
      setTimeout(() => (copy.textContent = 'Copy TeX'), 1500);
    });
  }
  if (tools.childElementCount) heading.append(tools);
}

/** Save the state as a JSON file, and load one back (validated like a link). */
function stateFileTools(lesson: LessonDefinition, store: Store<LessonState>, status: HTMLElement): HTMLElement {
  const save = el('button', { className: 'btn', text: 'Save state', attrs: { type: 'button', 'data-role': 'save-state' } });
  save.addEventListener('click', () => downloadState(lesson, store.state));
  const input = el('input', { attrs: { type: 'file', accept: 'application/json,.json', 'data-role': 'load-state', 'aria-label': 'Load a saved state' } });
  input.addEventListener('change', async () => {
    const file = input.files?.[0];
    if (!file) return;
    const result = readStateFile(lesson, await file.text());
    input.value = '';
    if (typeof result === 'string') status.textContent = result;
    else {
      status.textContent = '';
      store.set(result);
    }
  });
  return el('span', { className: 'state-file' }, save, el('label', { className: 'btn file-label' }, 'Load state', input));
}

/** Whether the model has what a view draws; a lazy part (model/lazy.ts) is not computed to find out. */
function hasPart(model: LessonModel, view: ViewName): boolean {
  return VIEW_PARTS[view].some((key) => {
    if (!present(model, key)) return false;
    // A lazy part is there without working it out; a list is there when it has an entry.
    if (Object.getOwnPropertyDescriptor(model, key)?.get) return true;
    const value = model[key];
    return !Array.isArray(value) || value.length > 0;
  });
}

export function toc(current: string | null): HTMLElement {
  const nav = el('nav', { className: 'toc', attrs: { 'aria-label': 'Lessons' } });
  const list = el('ol');
  for (const l of allLessons()) {
    const a = el('a', { text: l.title, attrs: { href: `#/${l.id}` } });
    if (l.id === current) a.setAttribute('aria-current', 'page');
    list.append(el('li', {}, a));
  }
  nav.append(list);
  return nav;
}
