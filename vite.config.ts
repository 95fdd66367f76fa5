import { createHash } from 'node:crypto';
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { posix } from 'node:path';
import { defineConfig, type Plugin } from 'vitest/config';
import { KATEX_OPTIONS } from './src/app/katex-options.ts';

/**
 * Three builds into one dist/ (see the "build" script):
 * - the app (index.html) and the embed page (embed.html), each as one classic script that
 *   loads KaTeX's when it needs it (katexScript): ES modules do not load from file://, and a
 *   course may hand the site out as a folder;
 * - the <spline-lab> custom element as one ES module with a stable name, spline-lab.js.
 * A relative base lets all of it run from any sub-folder of a course server or static host.
 */
const entry = process.env.ENTRY ?? 'app';

/** Vite tags entry scripts type="module"; a classic build must load as a plain deferred script. */
const classicScript: Plugin = {
  name: 'spline-lab-classic-script',
  enforce: 'post',
  transformIndexHtml: {
    order: 'post',
    handler: (html) => html.replace(/<script type="module" crossorigin/g, '<script defer').replace(/ crossorigin/g, ''),
  },
};

/**
 * KaTeX's stylesheet offers each of its 20 faces as woff2, woff and ttf. Every browser the app
 * runs in takes woff2, and Blink makes a font resource for every URL when the sheet is applied:
 * 60 of them, 20 ms of the first style pass (lagrange, traced). Only the woff2 sources stay, and
 * the woff and ttf files are no longer shipped.
 */
const KATEX_CSS = /katex\/dist\/katex(\.min)?\.css/;
const WOFF_AND_TTF = /,\s*url\([^)]*\.woff\)\s*format\("woff"\),\s*url\([^)]*\.ttf\)\s*format\("truetype"\)/g;
const woff2Only: Plugin = {
  name: 'spline-lab-katex-woff2-only',
  enforce: 'pre',
  transform: (code, id) => (KATEX_CSS.test(id) ? code.replace(WOFF_AND_TTF, '') : undefined),
};

/** KaTeX's build and its hashed name, read when a page build first asks (not when Vitest loads this file). */
let katexBuild: { source: Buffer; fileName: string } | null = null;
function katexAsset(): { source: Buffer; fileName: string } {
  if (katexBuild) return katexBuild;
  const source = readFileSync(createRequire(import.meta.url).resolve('katex/dist/katex.min.js'));
  return (katexBuild = { source, fileName: `assets/katex-${createHash('sha256').update(source).digest('hex').slice(0, 8)}.js` });
}

/**
 * Both pages name KaTeX's script (its published build, which sets `window.katex`) in their
 * script's data-katex attribute and load it when a formula needs it (katex-source.ts): the
 * lessons' page after its first screen, which comes typeset with the page (prerenderedFormulas);
 * the embed page before it mounts, when one of its views typesets (a lone curve loads none).
 */
const katexScript: Plugin = {
  name: 'spline-lab-katex-script',
  apply: 'build',
  // After classicScript (also 'post'), which turns the page's module tag into a deferred one.
  enforce: 'post',
  generateBundle() {
    this.emitFile({ type: 'asset', ...katexAsset() });
  },
  transformIndexHtml: {
    order: 'post',
    handler: (html) => html.replace('<script defer', `<script defer data-katex="./${katexAsset().fileName}"`),
  },
};

/**
 * KaTeX's HTML for the formulas on each lesson's first screen (first-screen-formulas.json,
 * written by `npm run formulas`), in the lessons' page as one JSON block per lesson
 * (prerendered.ts). The page shows its first screen typeset without running KaTeX, and KaTeX's
 * script is off the way to it: interactive 43–86 ms sooner on seven pages (medians of 15
 * interleaved cold loads), for 10 KB gzip more in the page. A file per lesson, fetched once the
 * page's script had run, saved less than its round trip cost (−39 to +9 ms). A JSON block is
 * never run, so the CSP's script-src does not apply to it.
 */
const FIRST_SCREEN_FORMULAS = 'src/app/lessons/first-screen-formulas.json';

/** A lesson's block: [TeX, display, KaTeX's HTML] for each of its formulas, as JSON. */
function formulaBlock(katex: typeof import('katex').default, formulas: [tex: string, display: boolean][]): string {
  const json = JSON.stringify(formulas.map(([tex, display]) => [tex, display, katex.renderToString(tex, { ...KATEX_OPTIONS, displayMode: display, output: 'html' })]));
  // Written \u003c (the same JSON), a "<" cannot end the block early or open a comment in it;
  // written \uXXXX, KaTeX's few non-ASCII characters leave the page on the decoder's ASCII path
  // (Hermite and Bézier at 1920×1080: 13 ms sooner, medians of 31 interleaved cold loads).
  return json.replace(/<(?=\/script|!--)/gi, '\\u003c').replace(/[\u0080-\uffff]/g, (c) => `\\u${c.charCodeAt(0).toString(16).padStart(4, '0')}`);
}

const prerenderedFormulas: Plugin = {
  name: 'spline-lab-prerendered-formulas',
  apply: 'build',
  // KaTeX is imported when a page is built, not when Vitest loads this file (as katexAsset reads its build).
  transformIndexHtml: async () => {
    const { default: katex } = await import('katex');
    const firstScreens = JSON.parse(readFileSync(FIRST_SCREEN_FORMULAS, 'utf8')) as Record<string, [tex: string, display: boolean][]>;
    return Object.entries(firstScreens).map(([lesson, formulas]) => ({
      tag: 'script',
      attrs: { type: 'application/json', 'data-formulas-of': lesson },
      children: formulaBlock(katex, formulas),
      injectTo: 'body' as const,
    }));
  },
};

/**
 * The page's stylesheet (KaTeX's and ours, one file with cssCodeSplit off) goes into the page
 * itself as a <style>. The script used to insert it in its first task, so until the script ran
 * the page painted unstyled (a Times "Skip to the lesson" link); now its first paint is styled,
 * and the sheet is parsed while the scripts compile. Interactive moved within the noise (medians
 * of 17 interleaved cold loads on six pages, −24 to +7 ms), with no request more. Its url()s,
 * written relative to the stylesheet, are rewritten relative to the page.
 */
const inlineStylesheet: Plugin = {
  name: 'spline-lab-inline-stylesheet',
  apply: 'build',
  enforce: 'post',
  transformIndexHtml: {
    order: 'post',
    handler: (html, { bundle }) =>
      html.replace(/<link rel="stylesheet"[^>]*href="\.\/([^"]+\.css)"[^>]*>/g, (link, fileName: string) => {
        const asset = bundle?.[fileName];
        const source = asset?.type === 'asset' ? String(asset.source) : '';
        if (!source || source.includes('</style')) return link;
        delete bundle![fileName];
        const folder = posix.dirname(fileName);
        const css = source.replace(/url\((?!data:)(["']?)([^)"']+)\1\)/g, (_, quote: string, url: string) => `url(${quote}./${posix.join(folder, url)}${quote})`);
        return `<style>${css}</style>`;
      }),
  },
};

const page = (input: string) => ({
  plugins: [woff2Only, classicScript, katexScript, ...(entry === 'app' ? [prerenderedFormulas] : []), inlineStylesheet],
  build: {
    target: 'es2022',
    emptyOutDir: entry === 'app',
    cssCodeSplit: false,
    rollupOptions: { input, output: { format: 'iife' as const, inlineDynamicImports: true } },
  },
});

const element = {
  plugins: [woff2Only],
  build: {
    target: 'es2022',
    emptyOutDir: false,
    rollupOptions: {
      input: 'src/element.ts',
      output: { format: 'es' as const, inlineDynamicImports: true, entryFileNames: 'spline-lab.js' },
    },
  },
};

export default defineConfig({
  base: './',
  ...(entry === 'embed' ? page('embed.html') : entry === 'element' ? element : page('index.html')),
  test: {
    include: ['tests/unit/**/*.test.ts'],
    environment: 'node',
  },
});
