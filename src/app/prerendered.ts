/**
 * KaTeX's HTML for the formulas on each lesson's first screen, made at build time
 * (vite.config.ts, from first-screen-formulas.json) and carried by the lessons' page itself, one
 * JSON block per lesson. The first screen is then typeset without KaTeX, whose script (as large
 * as the app's own) loads after it is shown; any other formula is typeset by KaTeX as before.
 * The blocks hold markup KaTeX made from our own TeX, keyed by the TeX as tex.ts hands it to
 * KaTeX: nothing typed or linked reaches them.
 */

/** One formula of a lesson's block: its TeX, display mode and KaTeX's HTML. */
export type PrerenderedFormula = [tex: string, display: boolean, html: string];

const prerendered = new Map<string, string>();
const key = (tex: string, display: boolean) => `${display ? 'display' : 'inline'}:${tex}`;
const taken = new Set<string>();

/** KaTeX's HTML for `tex` (as handed to KaTeX), if the build made it. */
export function prerenderedHtml(tex: string, display: boolean): string | undefined {
  return prerendered.get(key(tex, display));
}

/** Takes in the page's prerendered formulas of `lesson`, once; a page without them has KaTeX typeset everything. */
export function usePrerenderedOf(lesson: string): void {
  if (taken.has(lesson)) return;
  taken.add(lesson);
  const block = [...document.querySelectorAll<HTMLScriptElement>('script[data-formulas-of]')].find((s) => s.dataset.formulasOf === lesson);
  try {
    for (const [tex, display, html] of JSON.parse(block?.textContent || '[]') as PrerenderedFormula[]) prerendered.set(key(tex, display), html);
  } catch {
    // A block that does not parse is our build's fault; KaTeX typesets those formulas instead.
  }
}
