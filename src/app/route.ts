/**
 * The hash route: `#/<lesson>[/<step>][?s=<state>&views=a,b]`. Parsing never throws and
 * never trusts its input: unknown parts are dropped, numbers are bounded.
 */
export interface Route {
  lesson: string;
  /** 1-based presentation step; absent outside presentation mode. */
  step?: number;
  /** Encoded lesson state (see share.ts). */
  state?: string;
  /** Views to show (embeds). */
  views?: string[];
}

const ID = /^[a-z][a-z0-9-]{0,39}$/;
const VIEW = /^[a-z][a-z-]{0,29}$/;

export function parseRoute(hash: string): Route {
  const raw = hash.replace(/^#\/?/, '');
  const [path = '', query = ''] = raw.split('?', 2);
  const [lessonPart = '', stepPart] = path.split('/');
  const lesson = ID.test(lessonPart) ? lessonPart : '';
  const route: Route = { lesson };
  const step = Number(stepPart);
  if (stepPart !== undefined && Number.isInteger(step) && step >= 1 && step <= 99) route.step = step;
  const params = new URLSearchParams(query);
  const s = params.get('s');
  if (s && s.length <= 8192) route.state = s;
  const views = params.get('views');
  if (views) route.views = views.split(',').filter((v) => VIEW.test(v)).slice(0, 12);
  return route;
}

export function formatRoute(route: Route): string {
  let hash = `#/${route.lesson}`;
  if (route.step !== undefined) hash += `/${route.step}`;
  const params = new URLSearchParams();
  if (route.views?.length) params.set('views', route.views.join(','));
  if (route.state) params.set('s', route.state);
  const query = params.toString();
  return query ? `${hash}?${query}` : hash;
}

/** The raw path segment, for a "no such lesson" message (already length-limited). */
export function requestedLesson(hash: string): string {
  return hash.replace(/^#\/?/, '').split(/[/?]/)[0]?.slice(0, 40) ?? '';
}
