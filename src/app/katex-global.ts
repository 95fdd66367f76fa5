/**
 * KaTeX as the app and embed pages have it: the published build, loaded by a script of its own
 * that sets `window.katex` (vite.config.ts aliases `katex` here in those builds). It is read when
 * a formula is typeset, not when the page's script starts: the embed loads KaTeX only when one of
 * its views typesets (embed.ts). The <spline-lab> element bundles KaTeX itself.
 */
import type Katex from 'katex';

const loaded = (): typeof Katex => (globalThis as unknown as { katex: typeof Katex }).katex;

export default {
  render: (...args: Parameters<typeof Katex.render>): void => loaded().render(...args),
};
