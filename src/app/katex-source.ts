/**
 * Where the app's KaTeX comes from. The lessons' and embed pages load KaTeX's published build as
 * a script of their own (it sets `window.katex`), and only when a formula needs it: a lesson's
 * first screen comes typeset from the build (prerendered.ts), so KaTeX loads after it is shown.
 * The <spline-lab> element bundles KaTeX and hands it over with `provideKatex`.
 */
import type Katex from 'katex';

export type KatexRender = Pick<typeof Katex, 'render'>;

let provided: KatexRender | undefined;
let scriptSrc: string | undefined;
let loading: Promise<KatexRender> | undefined;

/** KaTeX, if it is here yet. */
export function katexNow(): KatexRender | undefined {
  return provided ?? (globalThis as { katex?: KatexRender }).katex;
}

/** KaTeX bundled with the code (the <spline-lab> element). */
export function provideKatex(katex: KatexRender): void {
  provided = katex;
}

/**
 * The page's KaTeX script (its data-katex attribute, which the build writes), loaded by
 * `loadKatex`. The dev server's pages name none: there it is KaTeX's build in node_modules.
 */
export function useKatexScript(src: string | undefined): void {
  scriptSrc = src ?? (import.meta.env.DEV ? '/node_modules/katex/dist/katex.min.js' : undefined);
}

/**
 * KaTeX, loading its script the first time it is asked for. The promise is shared: the page
 * that started loading reports a failure (app.ts, embed.ts); other callers only wait for it.
 */
export function loadKatex(): Promise<KatexRender> {
  const here = katexNow();
  if (here) return Promise.resolve(here);
  loading ??= new Promise((resolve, reject) => {
    if (!scriptSrc) return reject(new Error('This page names no KaTeX script.'));
    const script = document.createElement('script');
    script.src = scriptSrc;
    script.addEventListener('load', () => {
      const katex = katexNow();
      if (katex) resolve(katex);
      else reject(new Error(`${scriptSrc} set no window.katex`));
    });
    script.addEventListener('error', () => reject(new Error(`${scriptSrc} did not load`)));
    document.head.append(script);
  });
  return loading;
}
