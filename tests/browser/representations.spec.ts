import type { Page } from '@playwright/test';
import { marchingSquares } from '../../src/core';
import { expect, openLesson, test } from './fixtures';

const readouts = (page: Page) => page.locator('[data-view="curve"] .readouts');
const markedCell = (page: Page) => page.locator('[data-view="notes"] .facts td', { hasText: '▶' });

async function pick(page: Page, form: string, shape: string) {
  await page.locator('[data-option="form"]').selectOption(form);
  await page.locator('[data-option="shape"]').selectOption(shape);
}

/** The lesson's default circle: Q = (2, 0), so r = 2, in the region [−2, 2]² with a 10 % margin. */
const CIRCLE = (x: number, y: number) => x * x + y * y - 4;
const CIRCLE_GRID = { xmin: -2.4, xmax: 2.4, ymin: -2.4, ymax: 2.4 };

test.describe('Three ways to write a curve', () => {
  test('opens on the explicit parabola y = x²/4 with the trade-offs table', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'representations');
    await expect(readouts(page)).toContainText('x from -4 to 4');
    await expect(readouts(page)).toContainText('25 evaluations, 25 points on the curve');
    await expect(page.locator('[data-view="equations"] .tex').first()).toHaveAttribute('data-tex', /\\boxed\{.*y = \\frac\{1\}\{4\}x\^\{2\}/);
    await expect(page.locator('[data-view="equations"] .tex').nth(1)).toHaveAttribute('data-tex', /4y - x\^\{2\} = 0/);
    await expect(page.locator('[data-view="notes"] .facts tbody tr')).toHaveCount(4);
    await expect(markedCell(page)).toHaveCount(1);
    await expect(markedCell(page)).toContainText('every evaluation is a point on the curve');
    await expect(page.locator('[data-role="t-slider"]')).toBeHidden();
  });

  test('the implicit grid costs exactly what marching squares counts: (n + 1)² evaluations for a circle', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'representations');
    await pick(page, 'implicit', 'circle');
    for (const n of [3, 8, 40]) {
      await page.locator('[data-option="grid"]').fill(String(n));
      const zero = marchingSquares(CIRCLE, CIRCLE_GRID, n);
      // A circle has no saddle cells, so the cost is the grid's corners and nothing else.
      expect(zero.evaluations).toBe((n + 1) ** 2);
      await expect(readouts(page)).toContainText(`${zero.evaluations} evaluations of f on a ${n} × ${n} grid`);
      await expect(readouts(page)).toContainText(`(${n + 1}² = ${(n + 1) ** 2} grid corners)`);
      await expect(readouts(page)).toContainText(`${zero.segments.length / 4} segments found`);
    }
    await expect(markedCell(page)).toContainText('Closed curves are fine');
  });

  test('a shorter t-range draws a shorter piece of the parametric circle', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'representations');
    await pick(page, 'parametric', 'circle');
    await expect(readouts(page)).toContainText('t from 0 to π: 180° of the circle');
    await expect(page.locator('[data-view="equations"] .tex').nth(2)).toHaveAttribute('data-tex', /\\boxed\{.*t \\in \[0,\\, \\pi\]/);
    const arc = page.locator('[data-view="curve"] [data-shape="curve"]');
    const half = (await arc.boundingBox())!;
    await page.locator('[data-option="share"]').fill('0.25');
    await expect(readouts(page)).toContainText('t from 0 to 0.5π: 90° of the circle');
    const quarter = (await arc.boundingBox())!;
    // From (2, 0) round to (−2, 0) is two radii wide; a quarter turn to (0, 2) is one.
    expect(quarter.width / half.width).toBeCloseTo(0.5, 1);
    expect(quarter.height).toBeCloseTo(half.height, 0);
    await expect(markedCell(page)).toContainText('a piece is a shorter t-range');
  });

  test('the keyboard moves Q and the circle’s equations follow exactly', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'representations');
    await pick(page, 'implicit', 'circle');
    const handle = page.locator('[data-view="curve"] .handle[data-id="Q"]');
    await handle.focus();
    await page.keyboard.press('ArrowRight');
    await expect(handle).toHaveAttribute('aria-valuetext', 'Q: x 2.1, y 0');
    await expect(page.getByRole('textbox', { name: 'Q, on the circle x' })).toHaveValue('2.1');
    await expect(page.locator('[data-view="equations"] .tex').nth(1)).toHaveAttribute('data-tex', /x\^\{2\} \+ y\^\{2\} - 4\.41 = 0/);
  });

  test('coefficients made from P read as decimals, keep their form as P moves, and k stays an exact fraction', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'representations');
    const formulas = page.locator('[data-view="equations"] .tex');
    // A mark on each form's typeset output tells a patched formula from one typeset afresh.
    type Marked = Element & { marked?: boolean };
    const mark = () => formulas.evaluateAll((els) => els.forEach((el) => ((el.querySelector('.katex') as Marked).marked = true)));
    const stillMarked = () => formulas.evaluateAll((els) => els.map((el) => Boolean((el.querySelector('.katex') as Marked | null)?.marked)));
    const handle = page.locator('[data-view="curve"] .handle[data-id="P"]');
    await expect(formulas.nth(2)).toHaveAttribute('data-tex', /x = 2t,/);
    await mark();
    await handle.focus();
    await page.keyboard.press('ArrowRight');
    await expect(handle).toHaveAttribute('aria-valuetext', 'P: x 2.1, y 1');
    await expect(formulas.nth(1)).toHaveAttribute('data-tex', /4\.41y - x\^\{2\} = 0/);
    await expect(formulas.nth(2)).toHaveAttribute('data-tex', /x = 2\.1t,\\; y = t\^\{2\}/);
    await expect(formulas.nth(1).locator('.katex-html')).toContainText('4.41y');
    await expect(formulas.first()).toHaveAttribute('data-tex', /y = \\frac\{100\}\{441\}x\^\{2\}/);
    // 2 → 2.1 changes digits only: the implicit and parametric forms are patched, not typeset again
    // (as fractions, 4 → 441/100 changed form and was).
    expect((await stillMarked()).slice(1)).toEqual([true, true]);
  });

  test('a point that fits no parabola is refused with a message and the last good curve stays', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'representations');
    const field = page.getByRole('textbox', { name: 'P, on the parabola y' });
    await field.fill('0');
    await field.press('Enter');
    await expect(field).toHaveAttribute('aria-invalid', 'true');
    await expect(page.locator('.field-error')).toContainText('P must be off both axes');
    await expect(page.locator('[data-view="equations"] .tex').nth(1)).toHaveAttribute('data-tex', /4y - x\^\{2\} = 0/);
    await expect(page.locator('[data-lesson]')).not.toContainText('NaN');
    await field.fill('2');
    await field.press('Enter');
    await expect(page.locator('.field-error')).toHaveCount(0);
    await expect(page.locator('[data-view="equations"] .tex').first()).toHaveAttribute('data-tex', /y = \\frac\{1\}\{2\}x\^\{2\}/);
  });
});
