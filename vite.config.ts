import { readFileSync } from 'node:fs';
import { createHash } from 'node:crypto';
import { fileURLToPath } from 'node:url';
import { defineConfig, type Plugin } from 'vitest/config';

/**
 * Three builds into one dist/ (see the "build" script):
 * - the app (index.html) and the embed page (embed.html), each as classic scripts, KaTeX's
 *   and the page's own: ES modules do not load from file://, and a course may hand the site
 *   out as a folder;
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

/**
 * KaTeX ships as a script of its own (its UMD build, which defines the global `katex`), before
 * the page's. Blink fetches and parses the two deferred scripts at once, on two threads: as one
 * script of 600 KB, the parse held back the first screen by a further 40 ms or so on these
 * two-core machines (interactive 359 → 322 ms for Lagrange, 388 → 338 for Representations).
 * The file name carries a hash of its content, as Vite's own assets do.
 */
const KATEX_SCRIPT = readFileSync(fileURLToPath(import.meta.resolve('katex/dist/katex.min.js')), 'utf8');
const katexScriptName = `assets/katex-${createHash('sha256').update(KATEX_SCRIPT).digest('hex').slice(0, 8)}.js`;
const katexOwnScript: Plugin = {
  name: 'spline-lab-katex-own-script',
  apply: 'build',
  enforce: 'post',
  generateBundle() {
    this.emitFile({ type: 'asset', fileName: katexScriptName, source: KATEX_SCRIPT });
  },
  transformIndexHtml: {
    order: 'post',
    handler: (html) => html.replace(/<script /, `<script defer src="./${katexScriptName}"></script>\n    <script `),
  },
};

const page = (input: string) => ({
  plugins: [woff2Only, classicScript, katexOwnScript],
  build: {
    target: 'es2022',
    emptyOutDir: entry === 'app',
    rollupOptions: { input, external: ['katex'], output: { format: 'iife' as const, inlineDynamicImports: true, globals: { katex: 'katex' } } },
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
