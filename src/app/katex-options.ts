/** The options of every formula KaTeX typesets, at run time (tex.ts) and at build time (vite.config.ts). */
export const KATEX_OPTIONS = {
  throwOnError: false,
  // Only our own \htmlClass / \htmlData are trusted: they tie matrix columns to colours and mark values.
  trust: (context: { command: string }) => context.command === '\\htmlClass' || context.command === '\\htmlData',
  strict: 'ignore',
} as const;
