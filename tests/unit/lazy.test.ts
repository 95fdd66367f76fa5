import { describe, expect, test } from 'vitest';
import { lazy, present } from '../../src/app/model/lazy';

describe('lazy model parts', () => {
  test('a part is computed on its first read, once, and present() does not compute it', () => {
    let runs = 0;
    const model = lazy({ eager: 1 }, { part: () => (runs++, [runs]) });
    expect(present(model, 'part')).toBe(true);
    expect(runs).toBe(0);
    expect(model.part).toEqual([1]);
    expect(model.part).toBe(model.part);
    expect(runs).toBe(1);
    expect(JSON.parse(JSON.stringify(model))).toEqual({ eager: 1, part: [1] });
  });

  test('present() tells absent and empty eager parts apart from present ones', () => {
    const model: { a?: number[]; b?: string; c?: object } = { a: [1], b: '' };
    expect([present(model, 'a'), present(model, 'b'), present(model, 'c')]).toEqual([true, false, false]);
  });

});
