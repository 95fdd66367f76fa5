import { defineConfig } from 'vitest/config';

// A relative base lets the built site run from any sub-folder of a course server,
// a static host, or file://.
export default defineConfig({
  base: './',
  build: { target: 'es2022', sourcemap: false },
  test: {
    include: ['tests/unit/**/*.test.ts'],
    environment: 'node',
  },
});
