import { afterEach, beforeEach, describe, expect, test, vi } from 'vitest';
import fc from 'fast-check';
import { sameState, type LessonState } from '../../src/app/lesson';
import { Store } from '../../src/app/store';

/** Frame callbacks queued by the store, run by the test when it says a frame has come. */
let frames: Map<number, () => void>;
beforeEach(() => {
  frames = new Map();
  let id = 0;
  vi.stubGlobal('requestAnimationFrame', (cb: () => void) => (frames.set(++id, cb), id));
  vi.stubGlobal('cancelAnimationFrame', (handle: number) => frames.delete(handle));
});
afterEach(() => vi.unstubAllGlobals());
const nextFrame = () => {
  const due = [...frames.values()];
  frames.clear();
  due.forEach((cb) => cb());
};

const state = (points: number[][], t = 0.5, options: LessonState['options'] = {}): LessonState => ({ points, t, options });

function watched(initial: LessonState) {
  const store = new Store(initial, sameState);
  const drawn: LessonState[] = [];
  store.subscribe((s) => drawn.push(s));
  return { store, drawn };
}

describe('store', () => {
  test('set draws the newest state once, in the next frame', () => {
    const { store, drawn } = watched(state([[0, 0]]));
    store.set(state([[1, 0]]));
    store.set(state([[2, 0]]));
    expect(drawn).toEqual([]);
    nextFrame();
    expect(drawn).toEqual([state([[2, 0]])]);
  });

  test('setNow draws at once, and the frame a set had asked for draws nothing again', () => {
    const { store, drawn } = watched(state([[0, 0]]));
    store.set(state([[1, 0]]));
    store.setNow(state([[2, 0]]));
    expect(drawn).toEqual([state([[2, 0]])]);
    nextFrame();
    expect(drawn).toHaveLength(1);
  });

  test('a state equal to the current one draws nothing, and keeps a pending change', () => {
    const { store, drawn } = watched(state([[0, 0]]));
    store.setNow(state([[0, 0]]));
    store.set(state([[0, 0]]));
    nextFrame();
    expect(drawn).toEqual([]);
    store.set(state([[1, 0]]));
    store.setNow(state([[1, 0]]));
    expect(drawn).toEqual([]);
    nextFrame();
    expect(drawn).toEqual([state([[1, 0]])]);
  });
});

describe('sameState', () => {
  const arbState = fc.record({
    points: fc.array(fc.array(fc.double({ noNaN: true }), { minLength: 2, maxLength: 3 }), { minLength: 1, maxLength: 5 }),
    t: fc.double({ min: 0, max: 1, noNaN: true }),
    options: fc.dictionary(fc.constantFrom('tension', 'mode', 'closed'), fc.oneof(fc.double({ noNaN: true }), fc.boolean(), fc.string())),
  });

  test('equals a structural copy, and differs where JSON differs', () => {
    fc.assert(
      fc.property(arbState, arbState, (a, b) => {
        expect(sameState(a, structuredClone(a))).toBe(true);
        const differ = JSON.stringify(a) !== JSON.stringify(b);
        if (differ) expect(sameState(a, b)).toBe(false);
      }),
      { seed: 20261215, numRuns: 500 },
    );
  });

  test('tells one changed coordinate, t or option apart', () => {
    const base = state([[0, 0], [1, 2]], 0.5, { tension: 0.5 });
    expect(sameState(base, state([[0, 0], [1, 2.05]], 0.5, { tension: 0.5 }))).toBe(false);
    expect(sameState(base, state([[0, 0], [1, 2]], 0.25, { tension: 0.5 }))).toBe(false);
    expect(sameState(base, state([[0, 0], [1, 2]], 0.5, { tension: 1 }))).toBe(false);
    expect(sameState(base, state([[0, 0], [1, 2]], 0.5, {}))).toBe(false);
    expect(sameState(base, state([[0, 0], [1, 2], [3, 4]], 0.5, { tension: 0.5 }))).toBe(false);
  });
});
