/**
 * The embed page (`embed.html#/<lesson>?views=curve,coefficients&s=…&theme=…`): named views
 * of one lesson, no chrome, and a postMessage API for course pages. Every incoming message
 * is checked for shape and source; anything else is ignored.
 */
import { derivedOf } from './derived';
import { katexNow, loadKatex, useKatexScript } from './katex-source';
import { getLesson, type LessonDefinition, type LessonState } from './lesson';
import type { LessonModel } from './model/types';
import { sanitizeState } from './persist';
import { parseRoute, type Route } from './route';
import { decodeState } from './share';
import { mountLesson, viewsShown, type MountedLesson } from './shell';
import { el, viewTypesets } from './views/registry';

const PREFIX = 'spline-lab:';
/** Opened inside a course page, not on its own. */
const hosted = () => window.parent !== window;
const post = (message: object) => hosted() && window.parent.postMessage(message, '*');
const CHANGE_THROTTLE_MS = 150;

type Incoming = { type: 'spline-lab:set-state'; state: unknown } | { type: 'spline-lab:get-state'; id: string | number } | { type: 'spline-lab:sized-by-host' };

function readMessage(data: unknown): Incoming | null {
  if (typeof data !== 'object' || data === null) return null;
  const m = data as Record<string, unknown>;
  // Any set-state is answered: with the new state, or with an error saying what did not fit.
  if (m.type === `${PREFIX}set-state`) return { type: `${PREFIX}set-state`, state: m.state };
  if (m.type === `${PREFIX}get-state` && (typeof m.id === 'string' || typeof m.id === 'number') && String(m.id).length <= 200) return { type: `${PREFIX}get-state`, id: m.id };
  if (m.type === `${PREFIX}sized-by-host`) return { type: `${PREFIX}sized-by-host` };
  return null;
}

/**
 * Starts the embed in `app`. `katexSrc` is KaTeX's script, loaded first when one of the views
 * typesets and no KaTeX is there yet: a lone curve (or the plots and notes) loads none.
 */
export function startEmbed(app: HTMLElement, katexSrc?: string): void {
  const route = parseRoute(location.hash);
  const params = new URLSearchParams(location.hash.split('?')[1] ?? '');
  const theme = params.get('theme');
  if (theme === 'transparent' || theme === 'light' || theme === 'dark') document.documentElement.dataset.theme = theme;
  document.body.classList.add('embed');
  const lesson = getLesson(route.lesson);
  if (!lesson) {
    app.append(el('p', { className: 'lesson-status', text: 'This embed names no known lesson. Check the lesson id after “#/”.' }));
    return;
  }
  const only: string[] = route.views?.length ? route.views : lesson.views;
  useKatexScript(katexSrc);
  const needsKatex = !katexNow() && viewsShown(lesson, only).some(viewTypesets);
  if (!needsKatex) return mountEmbed(app, lesson, route, only);
  loadKatex().then(
    () => mountEmbed(app, lesson, route, only),
    () => {
      const message = 'The typesetting script did not load, so this embed cannot show its maths. Reload the page to try again.';
      app.append(el('p', { className: 'lesson-status', text: message }));
      post({ type: `${PREFIX}error`, message });
    },
  );
}

function mountEmbed(app: HTMLElement, lesson: LessonDefinition, route: Route, only: string[]): void {
  const decoded = route.state ? decodeState(lesson, route.state) : null;
  let latest: { state: LessonState; model: LessonModel } | null = null;
  let changeTimer = 0;
  const onChange = (state: LessonState, model: LessonModel) => {
    latest = { state, model };
    if (changeTimer) return;
    changeTimer = window.setTimeout(() => {
      changeTimer = 0;
      if (latest) post({ type: `${PREFIX}change`, state: latest.state, derived: derivedOf(latest.model) });
    }, CHANGE_THROTTLE_MS);
  };
  const mounted: MountedLesson = mountLesson(app, lesson, {
    only,
    persist: false,
    // Opened on its own, the page has no one to tell: working out `derived` would be for nobody.
    ...(hosted() ? { onChange } : {}),
    ...(decoded && 'state' in decoded ? { initial: decoded.state } : {}),
    ...(decoded && 'notice' in decoded ? { notice: decoded.notice } : {}),
  });
  document.title = `${lesson.title} — Spline Lab`;

  window.addEventListener('message', (e: MessageEvent) => {
    if (e.source !== window.parent) return;
    const m = readMessage(e.data);
    if (!m) return;
    if (m.type === `${PREFIX}sized-by-host`) {
      document.body.classList.add('sized-by-host');
      return;
    }
    if (m.type === `${PREFIX}set-state`) {
      const state = sanitizeState(lesson, m.state);
      if (typeof state === 'string') post({ type: `${PREFIX}error`, message: `set-state was ignored: the state does not fit this lesson. ${state}` });
      else mounted.store.set(state);
      return;
    }
    const state = mounted.store.state;
    post({ type: `${PREFIX}state`, id: m.id, state, derived: derivedOf(lesson.derive(state)) });
  });

  // Auto-height for hosts: our own message, and Canvas LMS's frame-resize message.
  let lastHeight = 0;
  new ResizeObserver(() => {
    // The body's own height: the document's is never less than the iframe, so it could only grow.
    const height = Math.ceil(document.body.scrollHeight);
    if (height === lastHeight) return;
    lastHeight = height;
    post({ type: `${PREFIX}resize`, height });
    post({ subject: 'lti.frameResize', height });
  }).observe(document.body);
  post({ type: `${PREFIX}ready`, lesson: lesson.id });
}
