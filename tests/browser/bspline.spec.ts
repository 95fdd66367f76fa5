import type { Page } from '@playwright/test';
import { SplineError, checkKnots, cubicCoefficientsExact } from '../../src/core';
import { dragHandle, expect, openLesson, shownCoefficients, tableText, test } from './fixtures';

/** What the core says segment i's coefficients are, from its geometry [p(i−1), p(i), p(i+1), p(i+2)] in the table. */
async function coreCoefficients(page: Page, segment: number): Promise<Record<string, string[]>> {
  const geometry = (await tableText(page)).slice(segment - 1, segment + 3);
  return Object.fromEntries(['x', 'y'].map((name, k) => [name, cubicCoefficientsExact('bspline', geometry.map((p) => p[k]!)).map(String)]));
}

const highlights = (page: Page) => page.locator('[data-view="curve"] .shape-highlight');
const badges = (page: Page) => page.locator('[data-view="notes"] [data-badge]');

test.describe('B-spline lesson', () => {
  test('opens with the 1/6 basis matrix and the core’s coefficients for segment 2', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'bspline');
    await expect(page.locator('[data-view="basis-matrix"]')).toContainText('−6');
    expect(await page.locator('[data-view="basis-matrix"] .tex').first().getAttribute('data-tex')).toContain('M = C^{-1}R = \\tfrac{1}{6}\\begin{bmatrix}');
    expect(await shownCoefficients(page)).toEqual(await coreCoefficients(page, 2));
    await expect(badges(page)).toHaveCount(3);
    await expect(page.locator('[data-lesson]')).not.toContainText('NaN');
  });

  test('the segment selector feeds that segment’s four points to the coefficients', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'bspline');
    const before = await shownCoefficients(page);
    await page.locator('[data-option="segment"]').selectOption('4');
    await expect.poll(() => shownCoefficients(page)).not.toEqual(before);
    expect(await shownCoefficients(page)).toEqual(await coreCoefficients(page, 4));
    const field = page.getByRole('textbox', { name: 'p5 y' });
    await field.fill('-1/2');
    await field.press('Enter');
    const y = cubicCoefficientsExact('bspline', ['1', '0', '-1/2', '5']).map(String);
    await expect.poll(async () => (await shownCoefficients(page)).y).toEqual(y);
    expect(await shownCoefficients(page)).toEqual(await coreCoefficients(page, 4));
  });

  // Segment i reads p(i−1) … p(i+2), so point k reaches segments k−2 … k+1 (those that exist).
  for (const [point, reached] of [['p0', 1], ['p3', 4]] as const) {
    test(`dragging ${point} keeps every join C² and lights the ${reached} segment(s) it reaches`, async ({ page, errors }) => {
      void errors;
      await openLesson(page, 'bspline');
      await expect(highlights(page)).toHaveCount(0);
      await dragHandle(page, point, 40, -50);
      await expect(highlights(page)).toHaveCount(reached);
      await expect(page.locator('[data-option="influence"]')).toHaveValue(point.slice(1));
      expect(await shownCoefficients(page)).toEqual(await coreCoefficients(page, 2));
      await expect(badges(page)).toHaveCount(3);
      for (const badge of await badges(page).all()) await expect(badge).toHaveAttribute('data-on', 'true');
    });
  }

  test('the point selector and the keyboard show a point’s reach too', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'bspline');
    await page.locator('[data-option="influence"]').selectOption('6');
    await expect(highlights(page)).toHaveCount(1);
    await expect(page.locator('[data-view="curve"] .shape-highlight[data-shape="reach-3"]')).toHaveCount(1);
    await page.locator('[data-view="curve"] .handle[data-id="p2"]').focus();
    await page.keyboard.press('ArrowUp');
    await expect(highlights(page)).toHaveCount(3);
    await expect(page.getByRole('textbox', { name: 'p2 y' })).toHaveValue('4.1');
    for (const badge of await badges(page).all()) await expect(badge).toHaveAttribute('data-on', 'true');
  });

  test('a decreasing knot vector gets the core’s message beside the field and the curve stays', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'bspline');
    await page.locator('[data-option="general"]').check();
    const field = page.locator('[data-option="knots"]');
    await expect(field).toBeVisible();
    const curve = page.locator('[data-view="curve"] [data-shape="curve"]');
    const drawn = await curve.getAttribute('points');
    expect(drawn).toMatch(/^-?\d/);
    const typed = '0, 1, 2, 4, 3, 5, 6, 7, 8, 9, 10';
    let message = '';
    try {
      checkKnots(typed.split(', ').map(Number), 3, 7);
    } catch (err) {
      message = (err as SplineError).message;
    }
    expect(message).toContain('must not decrease');
    await field.fill(typed);
    await field.press('Enter');
    await expect(field).toHaveAttribute('aria-invalid', 'true');
    await expect(page.locator('[data-option="knots"] + .field-error')).toHaveText(message);
    await expect(field).toHaveValue(typed);
    expect(await curve.getAttribute('points')).toBe(drawn);
    await expect(page.locator('[data-option="knotPreset"]')).toHaveValue('uniform');
    await expect(page.locator('[data-lesson]')).not.toContainText('NaN');
  });

  test('clamped knots pin the curve to the first control point', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'bspline');
    await page.locator('[data-option="general"]').check();
    const first = (await tableText(page))[0]!;
    const atFirst = `P(t) = (${first.join(', ')})`;
    const slider = page.locator('[data-role="t-slider"]');
    const readout = page.locator('[data-role="t-readout"]');
    await expect(slider).toHaveAttribute('min', '3');
    await slider.fill('3');
    await expect(readout).toContainText('t = 3 ');
    await expect(readout).not.toContainText(atFirst);
    await page.locator('[data-option="knotPreset"]').selectOption('clamped');
    await expect(page.locator('[data-option="knots"]')).toHaveValue('0, 0, 0, 0, 0.25, 0.5, 0.75, 1, 1, 1, 1');
    await expect(slider).toHaveAttribute('min', '0');
    await slider.fill('0');
    await expect(readout).toContainText(`t = 0 · ${atFirst}`);
    await expect(page.locator('[data-view="curve"] .readouts')).toContainText(`Starts at (${first.join(', ')})`);
  });

  test('a doubled knot costs one derivative; any degree keeps the weights summing to 1', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'bspline');
    await page.locator('[data-option="general"]').check();
    const field = page.locator('[data-option="knots"]');
    await field.fill('0 0 0 0 1 2 2 4 4 4 4');
    await field.press('Enter');
    await expect(page.locator('[data-option="knotPreset"]')).toHaveValue('custom');
    const doubled = page.locator('[data-view="notes"] [data-badge="C² at knot t = 2 (×2)"]');
    await expect(doubled).toHaveAttribute('data-on', 'false');
    await expect(doubled).toContainText('C1');
    await expect(page.locator('[data-view="notes"] [data-badge="C² at knot t = 1"]')).toHaveAttribute('data-on', 'true');
    await page.locator('[data-option="knotPreset"]').selectOption('clamped');
    await page.locator('[data-option="degree"]').fill('5');
    await expect(page.locator('[data-option="knots"]')).toHaveValue('0, 0, 0, 0, 0, 0, 0.5, 1, 1, 1, 1, 1, 1');
    const weights = page.locator('[data-view="blending"] [data-role="weights"] li:not([hidden])');
    await expect(weights).toHaveCount(7);
    await expect(page.locator('[data-view="blending"] [data-tex="N_{0,5}"]')).toHaveCount(1);
    await expect(page.locator('[data-view="blending"] [data-tex="N_{6,5}"]')).toHaveCount(1);
    await expect(page.locator('[data-role="weight-sum"]')).toContainText(': 1');
    // The 4×4 matrix views describe the uniform cubic only.
    await expect(page.locator('[data-view="basis-matrix"]')).toBeHidden();
  });

  test('knots move by dragging them along the basis-function plot, or with the arrow keys', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'bspline');
    await page.locator('[data-option="general"]').check();
    await page.locator('[data-option="knotPreset"]').selectOption('clamped');
    const field = page.locator('[data-option="knots"]');
    const knobs = page.locator('[data-view="blending"] .fn-mark');
    await expect(knobs).toHaveCount(3);
    await expect(knobs.first()).toHaveAttribute('aria-label', 'knot at t = 0.25');
    await knobs.first().focus();
    await page.keyboard.press('ArrowRight');
    await expect(field).toHaveValue('0, 0, 0, 0, 0.3, 0.5, 0.75, 1, 1, 1, 1');
    await expect(page.locator('[data-option="knotPreset"]')).toHaveValue('custom');
    // Dragged past its neighbour, a knot stops on it: the two become a double knot.
    const box = (await knobs.nth(1).boundingBox())!;
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    for (let i = 1; i <= 6; i++) await page.mouse.move(box.x + box.width / 2 + i * 50, box.y + box.height / 2);
    await page.mouse.up();
    await expect(field).toHaveValue('0, 0, 0, 0, 0.3, 0.75, 0.75, 1, 1, 1, 1');
    await expect(knobs).toHaveCount(2);
    await expect(page.locator('[data-view="notes"] [data-badge="C² at knot t = 0.75 (×2)"]')).toHaveAttribute('data-on', 'false');
  });
});
