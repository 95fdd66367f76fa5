/**
 * The app around the lessons: the hash route, table of contents, previous/next, shareable
 * links, and presentation mode with its speaker-notes window.
 */
import { loadKatex, useKatexScript } from './katex-source';
import { allLessons, getLesson, lessonSteps, type LessonDefinition } from './lesson';
import { PRESENT_CHANNEL, actionForKey, applyStep, closeLayer, fitStage, pageWithinStep, showLayer, titleFor, type PresentAction, type PresentMessage } from './present';
import { formatRoute, parseRoute, requestedLesson, type Route } from './route';
import { isOwnUrlState, rememberUrlState } from './persist';
import { usePrerenderedOf } from './prerendered';
import { writtenAfterLift } from './pointer';
import { decodeState, encodeState } from './share';
import { mountLesson, toc, type MountedLesson } from './shell';
import { EXERCISES_ROUTE } from './exercises/registry';
import { mountExercises } from './exercises/ui';
import { afterNextFrame } from './tasks';
import { el } from './views/registry';

const SPEAKER_NOTES = 'speaker-notes';

/** The second window: where the deck is, what to say, and buttons that drive the main window. */
function showSpeakerNotes(main: HTMLElement, channel: BroadcastChannel | null): void {
  document.title = 'Speaker notes — Spline Lab';
  const where = el('h1', { text: 'Waiting for the presentation…', attrs: { 'data-role': 'notes-title' } });
  const notes = el('p', { className: 'speaker-notes', attrs: { 'data-role': 'notes-text' } });
  const next = el('p', { className: 'speaker-next' });
  const command = (action: 'next' | 'prev') => channel?.postMessage({ type: 'command', action } satisfies PresentMessage);
  const prevButton = el('button', { className: 'btn', text: '← Previous', attrs: { type: 'button' } });
  const nextButton = el('button', { className: 'btn', text: 'Next →', attrs: { type: 'button' } });
  prevButton.addEventListener('click', () => command('prev'));
  nextButton.addEventListener('click', () => command('next'));
  main.replaceChildren(where, notes, next, el('div', { className: 'controls' }, prevButton, nextButton));
  channel?.addEventListener('message', (e: MessageEvent<PresentMessage>) => {
    const m = e.data;
    if (m?.type !== 'position') return;
    where.textContent = `${m.lesson} — ${m.title} (${m.step} / ${m.total})`;
    notes.textContent = m.notes || 'No notes for this step.';
    next.textContent = m.next ? `Next: ${m.next}` : 'Last step of this lesson.';
  });
  channel?.postMessage({ type: 'hello' } satisfies PresentMessage);
}

/** URL updates from state changes replace history at most this often. */
const URL_THROTTLE_MS = 1000;

function copyText(text: string): Promise<boolean> {
  return navigator.clipboard?.writeText(text).then(() => true, () => false) ?? Promise.resolve(false);
}

/** The iframe snippet for a lesson's current state and chosen views. */
export function embedSnippet(lesson: LessonDefinition, state: MountedLesson['store']['state'], views: string[]): string {
  const src = new URL(`embed.html${formatRoute({ lesson: lesson.id, views, state: encodeState(state) })}`, location.href).href;
  const escape = (text: string) => text.replace(/&/g, '&amp;').replace(/"/g, '&quot;');
  return `<iframe src="${escape(src)}" title="${escape(`Spline Lab: ${lesson.title}`)}" loading="lazy" allow="fullscreen" style="width:100%;height:640px;border:0"></iframe>`;
}

function openEmbedDialog(lesson: LessonDefinition, view: MountedLesson): void {
  const dialog = el('dialog', { className: 'embed-dialog', attrs: { 'aria-labelledby': 'embed-title', 'data-role': 'embed-dialog' } });
  const chosen = new Set<string>(lesson.views);
  const code = el('textarea', { attrs: { readonly: '', rows: '5', 'aria-label': 'Embed code', 'data-role': 'embed-code' } });
  const refresh = () => (code.value = embedSnippet(lesson, view.store.state, lesson.views.filter((v) => chosen.has(v))));
  const boxes = lesson.views.map((name) => {
    const box = el('input', { attrs: { type: 'checkbox', 'data-embed-view': name } });
    box.checked = true;
    box.addEventListener('change', () => {
      if (box.checked) chosen.add(name);
      else chosen.delete(name);
      refresh();
    });
    return el('label', { className: 'control' }, box, ` ${name}`);
  });
  const copy = el('button', { className: 'btn', text: 'Copy', attrs: { type: 'button' } });
  const said = el('span', { attrs: { role: 'status' } });
  copy.addEventListener('click', async () => (said.textContent = (await copyText(code.value)) ? 'Copied.' : 'Select the code and copy it.'));
  const close = el('button', { className: 'btn', text: 'Close', attrs: { type: 'button' } });
  close.addEventListener('click', () => dialog.close());
  dialog.addEventListener('close', () => dialog.remove());
  dialog.append(
    el('h2', { text: `Embed “${lesson.title}”`, attrs: { id: 'embed-title' } }),
    el('p', { text: 'Pick the views, then paste the code into a course page. Add spline-lab-host.js to the page for automatic height.' }),
    el('div', { className: 'controls' }, ...boxes),
    code,
    el('div', { className: 'controls' }, copy, close, said),
  );
  refresh();
  document.body.append(dialog);
  dialog.showModal();
}

/** `katexSrc` is KaTeX's script, which the page names (vite.config.ts): it loads after the first screen is shown. */
export function startApp(app: HTMLElement, katexSrc?: string): void {
  useKatexScript(katexSrc);
  const header = el('header', { className: 'topbar' });
  const main = el('main', { attrs: { id: 'main', tabindex: '-1' } });
  app.append(header, main);
  const channel = typeof BroadcastChannel === 'function' ? new BroadcastChannel(PRESENT_CHANNEL) : null;
  let mounted: { lesson: LessonDefinition; view: MountedLesson } | null = null;
  let step: number | null = null;
  let urlTimer = 0;

  const currentRoute = (): Route => parseRoute(location.hash);

  const go = (route: Route, replace = false) => {
    const hash = formatRoute(route);
    if (replace) history.replaceState(null, '', hash);
    else location.hash = hash;
  };

  const writeUrl = () => {
    if (!mounted) return;
    const encoded = encodeState(mounted.view.store.state);
    rememberUrlState(mounted.lesson.id, encoded);
    go({ ...currentRoute(), lesson: mounted.lesson.id, state: encoded }, true);
  };
  /**
   * Keeps the link in the address bar equal to the state, without flooding history. During a
   * drag the link is written when the pointer lifts: replacing the URL took 5–8 ms here, a
   * dropped frame once a second.
   */
  const writeUrlWhenUp = writtenAfterLift<void>(writeUrl);
  const syncUrl = () => {
    if (urlTimer || !mounted) return;
    urlTimer = window.setTimeout(() => {
      urlTimer = 0;
      writeUrlWhenUp();
    }, URL_THROTTLE_MS);
  };

  const broadcast = () => {
    if (!channel || !mounted || step === null) return;
    const steps = lessonSteps(mounted.lesson);
    const current = steps[step - 1]!;
    const message: PresentMessage = {
      type: 'position', lesson: mounted.lesson.title, step, total: steps.length,
      title: titleFor(current, mounted.lesson), notes: current.notes ?? '', ...(steps[step] ? { next: titleFor(steps[step]!, mounted.lesson) } : {}),
    };
    channel.postMessage(message);
  };

  const setPresenting = (on: boolean) => {
    document.body.classList.toggle('presenting', on);
    if (on) fitStage(main);
  };

  const renderHeader = (lesson: LessonDefinition | undefined) => {
    const lessons = allLessons();
    const index = lesson ? lessons.indexOf(lesson) : -1;
    const prev = lessons[index - 1];
    const next = lessons[index + 1];
    const menu = el('details', { className: 'toc-menu' }, el('summary', { text: 'Lessons' }), toc(lesson?.id ?? null));
    const brand = el('a', { className: 'brand', text: 'Spline Lab', attrs: { href: '#/' } });
    const tools = el('div', { className: 'pager' });
    if (lesson) {
      // On a phone the key hint is read, not shown (.wide-only): there is no keyboard to press it on.
      const present = el('button', { className: 'btn btn-parts', attrs: { type: 'button', 'data-role': 'present' } }, 'Present', el('span', { className: 'wide-only', text: '(P)' }));
      present.addEventListener('click', () => act('toggle'));
      const share = el('button', { className: 'btn', text: 'Copy link', attrs: { type: 'button', 'data-role': 'copy-link' } });
      const said = el('span', { className: 'copied', attrs: { role: 'status' } });
      share.addEventListener('click', async () => {
        if (!mounted) return;
        const link = new URL(formatRoute({ lesson: mounted.lesson.id, state: encodeState(mounted.view.store.state) }), location.href).href;
        share.dataset.link = link;
        said.textContent = (await copyText(link)) ? 'Link copied.' : `Copy this link: ${link}`;
      });
      const embed = el('button', { className: 'btn', text: 'Embed', attrs: { type: 'button', 'data-role': 'embed' } });
      embed.addEventListener('click', () => mounted && openEmbedDialog(mounted.lesson, mounted.view));
      tools.append(present, share, embed, said);
    }
    // On a phone the neighbours' titles are read, not shown: the arrows keep the bar to two rows.
    const title = (t: string) => el('span', { className: 'wide-only', text: t });
    if (prev) tools.append(el('a', { className: 'btn btn-parts', attrs: { href: `#/${prev.id}`, rel: 'prev', 'data-role': 'prev' } }, '←', title(prev.title)));
    if (next) tools.append(el('a', { className: 'btn btn-parts', attrs: { href: `#/${next.id}`, rel: 'next', 'data-role': 'next' } }, title(next.title), '→'));
    const exercises = el('a', { className: 'btn', text: 'Exercises', attrs: { href: `#/${EXERCISES_ROUTE}`, 'data-role': 'exercises' } });
    if (currentRoute().lesson === EXERCISES_ROUTE) exercises.setAttribute('aria-current', 'page');
    header.replaceChildren(brand, menu, exercises, tools);
  };

  const route = () => {
    const r = currentRoute();
    const lesson = getLesson(r.lesson);
    if (lesson && mounted?.lesson === lesson && (!r.state || r.state === encodeState(mounted.view.store.state))) {
      // Same lesson and state: only the step changed (presentation keys, back button).
      showStep(r.step ?? null);
      return;
    }
    if (r.lesson === SPEAKER_NOTES) {
      mounted?.view.dispose();
      mounted = null;
      header.replaceChildren();
      showSpeakerNotes(main, channel);
      return;
    }
    mounted?.view.dispose();
    mounted = null;
    main.replaceChildren();
    renderHeader(lesson);
    if (r.lesson === EXERCISES_ROUTE) {
      setPresenting(false);
      mountExercises(main, location.hash);
      return;
    }
    if (!lesson) {
      setPresenting(false);
      const asked = requestedLesson(location.hash);
      if (asked) main.append(el('p', { className: 'lesson-status', text: `There is no lesson called “${asked}”. Pick one below.` }));
      main.append(el('h1', { text: 'Parametric cubic curves, live' }), el('p', { className: 'intro', text: 'Each lesson follows one step of the lecture. Drag the points, type exact numbers, and watch every matrix, coefficient and plot follow.' }), toc(null));
      document.title = 'Spline Lab';
      return;
    }
    document.title = `${lesson.title} — Spline Lab`;
    // Our own last link (a reload) yields to the saved state, which may be newer; a foreign link wins.
    const decoded = r.state && !isOwnUrlState(lesson.id, r.state) ? decodeState(lesson, r.state) : null;
    usePrerenderedOf(lesson.id);
    const view = mountLesson(main, lesson, {
      ...(decoded && 'state' in decoded ? { initial: decoded.state } : {}),
      ...(decoded && 'notice' in decoded ? { notice: decoded.notice } : {}),
      onChange: syncUrl,
    });
    mounted = { lesson, view };
    showStep(r.step ?? null);
  };

  const showStep = (s: number | null) => {
    if (!mounted) return;
    const total = lessonSteps(mounted.lesson).length;
    step = s === null ? null : Math.min(Math.max(1, s), total);
    applyStep(mounted.view.root, mounted.lesson, step);
    setPresenting(step !== null);
    broadcast();
  };

  const moveTo = (s: number | null) => {
    if (!mounted) return;
    go({ lesson: mounted.lesson.id, ...(s === null ? {} : { step: s }) });
  };

  const act = (action: PresentAction) => {
    if (!mounted) return;
    const total = lessonSteps(mounted.lesson).length;
    const layerOpen = document.querySelector('.present-layer');
    if (layerOpen && action !== 'overview' && action !== 'help' && action !== 'black') closeLayer();
    switch (action) {
      case 'toggle': return moveTo(step === null ? 1 : null);
      case 'leave': return layerOpen ? undefined : moveTo(null);
      case 'next':
        if (step !== null && pageWithinStep(mounted.view.root, 1)) return;
        return step !== null && step < total ? moveTo(step + 1) : nextLesson(1);
      case 'prev':
        if (step !== null && pageWithinStep(mounted.view.root, -1)) return;
        return step !== null && step > 1 ? moveTo(step - 1) : nextLesson(-1);
      case 'first': return moveTo(1);
      case 'last': return moveTo(total);
      case 'fullscreen':
        if (document.fullscreenElement) void document.exitFullscreen();
        else void document.documentElement.requestFullscreen?.().catch(() => undefined);
        return;
      case 'notes':
        window.open(`${location.pathname}#/${SPEAKER_NOTES}`, 'spline-lab-notes', 'width=720,height=540');
        return;
      case 'overview':
      case 'help':
      case 'black': {
        const wasSame = document.querySelector(`.layer-${action}`);
        closeLayer();
        if (!wasSame) showLayer(action, (id) => { closeLayer(); go({ lesson: id, step: 1 }); }, mounted.lesson.id);
        return;
      }
    }
  };

  /** Past the last step, the deck goes on to the next lesson (and back before the first). */
  const nextLesson = (direction: 1 | -1) => {
    if (!mounted || step === null) return;
    const lessons = allLessons();
    const target = lessons[lessons.indexOf(mounted.lesson) + direction];
    if (target) go({ lesson: target.id, step: direction === 1 ? 1 : lessonSteps(target).length });
  };

  window.addEventListener('keydown', (e) => {
    if (e.key === 'Escape' && closeLayer()) return;
    const action = actionForKey(e, step !== null);
    if (!action) return;
    e.preventDefault();
    act(action);
  });
  window.addEventListener('resize', () => step !== null && fitStage(main));
  channel?.addEventListener('message', (e: MessageEvent<PresentMessage>) => {
    const m = e.data;
    if (m?.type === 'command' && (m.action === 'next' || m.action === 'prev')) act(m.action);
    if (m?.type === 'hello') broadcast();
  });
  window.addEventListener('hashchange', route);
  route();
  // The first screen's formulas came with the page (prerendered.ts): KaTeX is for the rest.
  afterNextFrame(() =>
    loadKatex().catch(() => main.prepend(el('p', { className: 'lesson-status', attrs: { role: 'alert' }, text: 'The typesetting script did not load, so formulas that change cannot be shown. Reload the page to try again.' }))),
  );
}
