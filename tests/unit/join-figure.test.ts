// The continuity figure's window for any typed value: what is drawn to scale, what goes on the
// rim with its value, and the polylines kept drawable. No DOM: the scene is pure.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { readNumber } from '../../src/core';
import { continuityGiven, joinFigure } from '../../src/app/exercises/continuity';
import { boxSpan, clipSegment, growBox, inBox, keepToBox, toFigureShape, FIGURE_BOX, type Box } from '../../src/app/exercises/figure-window';
import type { FigureScene } from '../../src/app/exercises/registry';

const R = (x: string) => readNumber(x).value;
const grid = (rows: string[][]) => rows.map((row) => row.map(R));
const handle = (scene: FigureScene, id: string) => scene.handles.find((h) => h.id === id)!;

/** Typed answers far off any variant's window, below its grid, and of mixed signs. */
const EXTREME = [
  [['2', '2'], ['1e6', '0']],
  [['-250000', '2'], ['1/3', '1e6']],
  [['-1e6', '-1e6'], ['-1e6', '1e6']],
  [['40', '2'], ['1', '0']],
  [['2', '2'], ['1e400', '-1e400']],
  [['1e20', '3'], ['1', '1']],
  [['1e-6', '1e-6'], ['1e-6', '0']],
  [['1/3', '-1e15'], ['0', '0']],
];

describe('figure-window geometry', () => {
  const box: Box = [0, 10, 0, 10];

  it('keeps a polyline inside a box unchanged, and routes what leaves it along the border', () => {
    const inside = [[1, 1], [2, 3], [9, 9]];
    expect(keepToBox(inside, box)).toEqual(inside);
    // Out through the right side, back in through the top: the corner between is passed.
    const out = keepToBox([[5, 5], [20, 5], [20, 20], [5, 20], [5, 6]], box);
    expect(out).toEqual([[5, 5], [10, 5], [10, 10], [5, 10], [5, 6]]);
    for (const p of out) expect(inBox(p, box)).toBe(true);
    // Entirely outside: nothing to draw.
    expect(keepToBox([[20, 20], [30, 30]], box)).toEqual([]);
  });

  it('a line from 10⁴⁰ into the box enters where the true line does', () => {
    const [far, near] = [[1e40, 1e40 * 0.5], [5, 5]];
    const kept = keepToBox([far, near], box);
    expect(kept).toHaveLength(2);
    // The true line through (5, 5) with slope 1/2 leaves x = 10 at y = 7.5.
    expect(kept[0]![0]).toBeCloseTo(10, 9);
    expect(kept[0]![1]).toBeCloseTo(7.5, 9);
    expect(kept[1]).toEqual(near);
  });

  it('clips a segment to a box (Liang–Barsky) and widens a box to the figure’s shape', () => {
    expect(clipSegment([-5, 5], [15, 5], box)).toEqual([0.25, 0.75]);
    expect(clipSegment([-5, -5], [-1, 20], box)).toBeNull();
    const shaped = toFigureShape([0, 5, -1, 4]);
    const aspect = (FIGURE_BOX.width - 2 * FIGURE_BOX.pad) / (FIGURE_BOX.height - 2 * FIGURE_BOX.pad);
    expect((shaped[1] - shaped[0]) / (shaped[3] - shaped[2])).toBeCloseTo(aspect, 12);
    expect([shaped[2], shaped[3], (shaped[0] + shaped[1]) / 2]).toEqual([-1, 4, 2.5]);
  });
});

describe('the continuity figure for any typed value', () => {
  it('normal values are drawn where they are, with nothing off the scale', () => {
    const figure = joinFigure(continuityGiven(0));
    const scene = figure.scene(grid([['3/2', '1'], ['1', '-1/2']]));
    expect(scene.handles.map((h) => [h.id, h.position, h.offScale])).toEqual([['start', [1.5, 1], undefined], ['tangent', [2.5, 0.5], undefined]]);
    expect(scene.bounds).toEqual(figure.scene(figure.start).bounds);
  });

  it('a huge value keeps the window, is drawn on its rim, and its label gives the value', () => {
    const figure = joinFigure(continuityGiven(0));
    const own = figure.scene(figure.start).bounds;
    const huge = figure.scene(grid([['2', '2'], ['1e6', '0']]));
    expect(huge.bounds).toEqual(own);
    const tip = handle(huge, 'tangent');
    expect(tip.offScale).toEqual({ toward: [1, 0], text: '(1.00e6, 0)' });
    // Along the true tangent from the join, stopped short of the window's right edge.
    expect(tip.anchor).toEqual([2, 2]);
    expect(tip.position[1]).toBe(2);
    expect(tip.position[0]).toBeGreaterThan(own[1] - 0.05 * boxSpan(own));
    expect(tip.position[0]).toBeLessThan(own[1]);
    expect(handle(huge, 'start').offScale).toBeUndefined();

    const far = figure.scene(grid([['-250000', '2'], ['1/3', '1e6']]));
    expect(far.bounds).toEqual(own);
    const start = handle(far, 'start');
    // On the left rim at its true height, pointing left.
    expect(start.position[1]).toBe(2);
    expect(start.position[0]).toBeGreaterThan(own[0]);
    expect(start.offScale).toEqual({ toward: [-1, 0], text: '(-250000, 2)' });
    expect(handle(far, 'tangent').offScale?.text).toBe('(0.3333, 1.00e6)');
    expect(handle(far, 'tangent').anchor).toEqual(start.position);

    // Beyond what a double holds, written from the exact value.
    expect(handle(figure.scene(grid([['2', '2'], ['1e400', '-9.996e400']])), 'tangent').offScale?.text).toBe('(1.00e400, -1.00e401)');
  });

  it('a typed value a little outside the window still grows it, as far as one window beyond', () => {
    const figure = joinFigure(continuityGiven(0));
    const own = figure.scene(figure.start).bounds;
    const near = figure.scene(grid([['8', '2'], ['1', '0']]));
    expect(near.bounds[1]).toBeGreaterThanOrEqual(9);
    expect(near.handles.every((h) => !h.offScale)).toBe(true);
    // 40 is further than that: the window stays, and P₂(0) is on its rim.
    const far = figure.scene(grid([['40', '2'], ['1', '0']]));
    expect(far.bounds).toEqual(own);
    expect(handle(far, 'start').offScale?.text).toBe('(40, 2)');
  });

  it('dragging the tip of a tangent whose P₂(0) is off the window moves it as drawn, from the rim', () => {
    const figure = joinFigure(continuityGiven(0));
    const values = grid([['-250000', '2'], ['1/3', '1e6']]);
    const scene = figure.scene(values);
    const from = handle(scene, 'tangent').anchor!;
    expect(inBox(from, scene.bounds)).toBe(true);
    const to = [3, 2];
    const dragged = figure.drag(values, 'tangent', to, figure.scene(values));
    expect(dragged[0]!.map(String)).toEqual(['-250000', '2']);
    const tip = handle(figure.scene(dragged), 'tangent');
    expect(tip.offScale).toBeUndefined();
    for (const k of [0, 1]) expect(Math.abs(tip.position[k]! - to[k]!)).toBeLessThanOrEqual(0.25);
    // The arrow as drawn: a few units long, not the 250 000 from the true P₂(0).
    expect(dragged[1]!.map((x) => x.toNumber())).toEqual(to.map((x, k) => Math.round((x - from[k]!) * 2) / 2));
    expect(Math.abs(dragged[1]![0]!.toNumber())).toBeLessThan(10);
  });

  it('whatever is typed, in every variant, everything drawn is finite, inside a window of readable scale', () => {
    const value = fc.oneof(
      fc.constantFrom('0', '1e6', '-250000', '1/3', '1e-6', '-1e6', '1e15', '1e400', '-1e400', '7/2'),
      fc.integer({ min: -9, max: 9 }).map(String),
    );
    fc.assert(
      fc.property(fc.integer({ min: 0, max: 60 }), fc.array(value, { minLength: 4, maxLength: 4 }), (seed, typed) => {
        const figure = joinFigure(continuityGiven(seed));
        const own = figure.scene(figure.start).bounds;
        const scene = figure.scene(grid([typed.slice(0, 2), typed.slice(2)]));
        const b = scene.bounds;
        // Never squeezed far: at most what lies within the variant's window and as much again
        // on every side (three across), with fitBounds' margin (a fifth) and its rounding to a
        // half power of ten on each side.
        const across = 3 * boxSpan(own);
        expect(boxSpan(b)).toBeLessThanOrEqual(1.4 * across + 10 ** Math.floor(Math.log10(1.4 * across)) + 1e-9);
        for (const p of [...scene.handles.flatMap((h) => [h.position, ...(h.anchor ? [h.anchor] : [])]), ...scene.marks.map((m) => m.position)]) {
          expect(p.every(Number.isFinite)).toBe(true);
          expect(inBox(p, b), `${typed}: ${p} in ${b}`).toBe(true);
        }
        const drawable = growBox(b, boxSpan(b));
        for (const c of scene.curves) for (const p of c.points) expect(p.every(Number.isFinite) && inBox(p, drawable), `${c.id} ${p}`).toBe(true);
        for (const h of scene.handles) {
          if (h.offScale) {
            expect(h.offScale.text).not.toMatch(/NaN|Infinity|—/);
            expect(Math.hypot(...h.offScale.toward)).toBeCloseTo(1, 9);
          }
          expect(Math.hypot(...h.side)).toBeCloseTo(1, 9);
        }
        // The tangent is drawn from where P₂(0) is drawn, in its true direction.
        const tip = handle(scene, 'tangent');
        const v = tip.value;
        const drawn = [tip.position[0]! - tip.anchor![0]!, tip.position[1]! - tip.anchor![1]!];
        if (Number.isFinite(v[0]) && Number.isFinite(v[1]) && Math.hypot(drawn[0]!, drawn[1]!) > 1e-9 * boxSpan(b)) {
          const n = Math.hypot(v[0]!, v[1]!);
          expect((drawn[0]! * v[1]! - drawn[1]! * v[0]!) / n / Math.hypot(drawn[0]!, drawn[1]!)).toBeCloseTo(0, 6);
          expect(drawn[0]! * v[0]! + drawn[1]! * v[1]!).toBeGreaterThan(0);
        }
      }),
      // A fixed seed, as the other property tests have (15 000 random runs passed too).
      { seed: 20260514, numRuns: 300 },
    );
  }, 30_000);

  it('the extreme cases the review found draw on the variant’s own window', () => {
    for (const seed of [0, 1, 2, 3]) {
      const figure = joinFigure(continuityGiven(seed));
      const own = figure.scene(figure.start).bounds;
      for (const typed of EXTREME) {
        const scene = figure.scene(grid(typed));
        expect(boxSpan(scene.bounds), `seed ${seed} ${typed}`).toBeLessThanOrEqual(3 * boxSpan(own));
      }
    }
  });
});
