import type { Page } from '@playwright/test';
import { continuityAtJoin, cubicCoefficients, type CubicKind } from '../../src/core';
import { dragHandle, expect, openLesson, pressHandle, test, tablePoints } from './fixtures';

const segment = (kind: CubicKind, geometry: number[][]) => [0, 1].map((k) => cubicCoefficients(kind, geometry.map((p) => p[k]!)));

/** Uniform cubic B-spline: piece j reads points j … j + 3. */
const bsplinePieces = (points: number[][]) => points.slice(3).map((_, j) => segment('bspline', points.slice(j, j + 4)));

/** Catmull-Rom through every point, the end points repeated as their missing neighbours. */
function catmullRomPieces(points: number[][]) {
  const padded = [points[0]!, ...points, points[points.length - 1]!];
  return points.slice(1).map((_, j) => segment('catmull-rom', padded.slice(j, j + 4)));
}

const weakestC = (pieces: number[][][]) => Math.min(...pieces.slice(1).map((b, j) => continuityAtJoin(pieces[j]!, b).C));

/** Indices of the pieces whose coefficients differ between two point sets. */
const changed = (before: number[][][], after: number[][][]) =>
  before.map((_, j) => j).filter((j) => JSON.stringify(before[j]) !== JSON.stringify(after[j]));

async function highlighted(page: Page, family: string): Promise<number[]> {
  const ids = await page.locator(`[data-view="curve"] [data-shape^="hl-${family}-"]`).evaluateAll((paths) => paths.map((p) => p.getAttribute('data-shape')!));
  return ids.map((id) => Number(id.split('-').pop())).sort((a, b) => a - b);
}

const FAMILY_SHAPES = ['lagrange', 'catmull-rom', 'bezier', 'bspline'];

test.describe('Four curves lesson', () => {
  test('opens with the four families drawn over the same points, with a legend and no highlight yet', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'compare');
    for (const id of FAMILY_SHAPES) await expect(page.locator(`[data-view="curve"] [data-shape="${id}"]`)).toHaveCount(1);
    await expect(page.locator('.shape-legend li')).toHaveCount(4);
    await expect(page.locator('[data-view="curve"] .handle')).toHaveCount(7);
    await expect(page.locator('[data-view="curve"] [data-shape^="hl-"]')).toHaveCount(0);
    await expect(page.locator('[data-view="notes"] .notes')).toContainText('complicated curves are simple ones joined end to end');
    await expect(page.locator('[data-lesson]')).not.toContainText(/NaN|Infinity/);
  });

  test('the badges report Catmull-Rom C¹ and B-spline C², as the core measures the joins', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'compare');
    const points = await tablePoints(page);
    expect(weakestC(catmullRomPieces(points))).toBe(1);
    expect(weakestC(bsplinePieces(points))).toBe(2);
    const bezierJoin = continuityAtJoin(segment('bezier', points.slice(0, 4)), segment('bezier', points.slice(3, 7)));
    expect(bezierJoin.C).toBe(0);

    const catmullRom = page.locator('[data-badge="Catmull-Rom is C¹"]');
    await expect(catmullRom).toHaveAttribute('data-on', 'true');
    await expect(catmullRom).toContainText('weakest of 5 joins: C¹, G');
    const bspline = page.locator('[data-badge="B-spline is C²"]');
    await expect(bspline).toHaveAttribute('data-on', 'true');
    await expect(bspline).toContainText('weakest of 3 joins: C², G');
    const bezier = page.locator('[data-badge="Bézier is C¹ at P3"]');
    await expect(bezier).toHaveAttribute('data-on', 'false');
    await expect(bezier).toContainText('C⁰');

    await expect(page.locator('[data-badge="Lagrange interpolates"]')).toHaveAttribute('data-on', 'true');
    await expect(page.locator('[data-badge="Catmull-Rom interpolates"]')).toHaveAttribute('data-on', 'true');
    await expect(page.locator('[data-badge="Bézier approximates"]')).toContainText('passes through P0, P3, P6 (3 of 7)');
    await expect(page.locator('[data-badge="B-spline approximates"]')).toContainText('passes through none of the points');
  });

  test('lining up P2, P3, P4 evenly makes the Bézier join C¹', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'compare');
    // P3 = (4, 0.5) halfway between P2 and P4.
    for (const [name, value] of [['P2 x', '3'], ['P2 y', '2'], ['P4 x', '5'], ['P4 y', '-1']] as const) {
      const field = page.getByRole('textbox', { name });
      await field.fill(value);
      await field.press('Enter');
    }
    const points = await tablePoints(page);
    expect(continuityAtJoin(segment('bezier', points.slice(0, 4)), segment('bezier', points.slice(3, 7))).C).toBeGreaterThanOrEqual(1);
    await expect(page.locator('[data-badge="Bézier is C¹ at P3"]')).toHaveAttribute('data-on', 'true');
  });

  test('toggling a family hides its path and its legend entry, and brings them back', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'compare');
    const bezier = page.locator('[data-view="curve"] [data-shape="bezier"]');
    const toggle = page.getByRole('checkbox', { name: 'Bézier' });
    await toggle.uncheck();
    await expect(bezier).toHaveCount(0);
    await expect(page.locator('.shape-legend [data-legend="bezier"]')).toHaveCount(0);
    for (const id of ['lagrange', 'catmull-rom', 'bspline']) await expect(page.locator(`[data-view="curve"] [data-shape="${id}"]`)).toHaveCount(1);
    await toggle.check();
    await expect(bezier).toHaveCount(1);
    await expect(page.locator('.shape-legend [data-legend="bezier"]')).toHaveCount(1);
  });

  test('dragging a point highlights exactly the B-spline pieces that depend on it: at most 4', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'compare');
    for (const [handle, expected] of [['p0', [0]], ['p1', [0, 1]], ['p3', [0, 1, 2, 3]], ['p6', [3]]] as const) {
      const before = await tablePoints(page);
      await dragHandle(page, handle, 25, -20);
      await expect.poll(async () => (await tablePoints(page))[Number(handle.slice(1))]).not.toEqual(before[Number(handle.slice(1))]);
      const after = await tablePoints(page);
      const moved = changed(bsplinePieces(before), bsplinePieces(after));
      expect(moved).toEqual(expected);
      expect(await highlighted(page, 'bspline')).toEqual(moved);
      expect(moved.length).toBeLessThanOrEqual(4);
      // The other families light up the pieces the core says changed, too.
      expect(await highlighted(page, 'catmull-rom')).toEqual(changed(catmullRomPieces(before), catmullRomPieces(after)));
      expect(await highlighted(page, 'lagrange')).toEqual([0]);
      await expect(page.locator('[data-view="curve"] .readouts')).toContainText(`Pieces that depend on P${handle.slice(1)} are highlighted`);
    }
  });

  test('the highlight note that a drag brings grows its held panel: nothing is clipped', async ({ page, errors }) => {
    void errors;
    await page.setViewportSize({ width: 1280, height: 800 });
    await openLesson(page, 'compare');
    const readouts = page.locator('[data-view="curve"] .readouts');
    const heightBefore = (await readouts.boundingBox())!.height;
    const [x, y] = await pressHandle(page, 'p3');
    for (let i = 1; i <= 4; i++) await page.mouse.move(x + 6 * i, y - 4 * i);
    await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
    // The note is new text in a box held at its height from before the drag.
    await expect(readouts).toContainText('Pieces that depend on P3 are highlighted');
    expect((await readouts.boundingBox())!.height).toBeGreaterThan(heightBefore);
    const clipped = await page
      .locator('.views-grid > [data-view].held, .views-grid > [data-view] .held')
      .evaluateAll((nodes) => nodes.filter((n) => n.scrollHeight > n.clientHeight + 1).map((n) => n.className));
    expect(clipped).toEqual([]);
    await page.mouse.up();
  });
});
