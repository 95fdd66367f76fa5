import { expect, test, vi } from 'vitest';

/** Systems solved so far, counted through the core's one solver. */
const solved = vi.hoisted(() => ({ count: 0 }));
vi.mock('../../src/core/constraints', async (importOriginal) => {
  const real = await importOriginal<typeof import('../../src/core/constraints')>();
  return {
    ...real,
    solveConstraints: (...args: Parameters<typeof real.solveConstraints>) => {
      solved.count++;
      return real.solveConstraints(...args);
    },
  };
});

test('loading every lesson and exercise solves no system: a page pays for what it shows, when it shows it', async () => {
  await import('../../src/app/lessons');
  await import('../../src/app/exercises');
  expect(solved.count).toBe(0);
  // The count is live: the first use of a family's basis solves its system.
  const { basisMatrix } = await import('../../src/core');
  basisMatrix('catmull-rom');
  expect(solved.count).toBe(1);
});
