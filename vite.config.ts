import { defineConfig } from 'vitest/config';

// A relative base lets the built site run from any sub-folder of a course server,
// a static host, or file://.
export default defineConfig({
  base: './',
  build: {
    target: 'es2022',
    sourcemap: false,
    // The app, the embed page, and the <spline-lab> custom element for static course sites.
    rollupOptions: {
      input: { main: 'index.html', embed: 'embed.html', element: 'src/element.ts' },
      // The element keeps a stable name so course sites can link to it.
      output: { entryFileNames: (chunk) => (chunk.name === 'element' ? 'spline-lab.js' : 'assets/[name]-[hash].js') },
    },
  },
  test: {
    include: ['tests/unit/**/*.test.ts'],
    environment: 'node',
  },
});
