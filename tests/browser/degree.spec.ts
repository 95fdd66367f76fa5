import type { Page } from '@playwright/test';
import { barycentricEval, barycentricWeights, defaultNodes, lagrangeCoefficients, lebesgueConstant, torsionAt } from '../../src/core';
import { formatNumber, formatPoint } from '../../src/app/format';
import { dragHandle, expect, openLesson, test, tablePoints } from './fixtures';

/** P(t) of the one polynomial through the points at t = 0, 1, …, n − 1, by the core's barycentric form. */
function corePoint(points: number[][], t: number): number[] {
  const nodes = defaultNodes(points.length);
  const weights = barycentricWeights(nodes);
  return [0, 1].map((k) => barycentricEval(nodes, points.map((p) => p[k]!), weights, t));
}

const threeDigits = (x: number) => formatNumber(Number(x.toPrecision(3)));
const pointCount = (page: Page) => page.locator('[data-option="pointCount"]');
const handles = (page: Page) => page.locator('[data-view="curve"] .handle');

test.describe('Why cubics lesson', () => {
  test('opens with six points, one polynomial of degree 5 and the Catmull-Rom cubics beside it', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'degree');
    await expect(handles(page)).toHaveCount(6);
    await expect(page.locator('[data-shape="polynomial"]')).toHaveCount(1);
    await expect(page.locator('[data-shape="catmull-rom"]')).toHaveCount(1);
    await expect(page.locator('.shape-legend li')).toHaveText(['one polynomial of degree 5', '5 Catmull-Rom cubics']);
    const readouts = page.locator('[data-view="curve"] .readouts');
    await expect(readouts).toContainText('one polynomial of degree 5');
    await expect(readouts).toContainText('5 multiply-adds for it, 3 for any cubic piece');
    await expect(readouts).toContainText(`Λ ≈ ${threeDigits(lebesgueConstant(defaultNodes(6)))}`);
    await expect(page.locator('[data-view="notes"] .warning')).toBeHidden();
    const points = await tablePoints(page);
    await expect(page.locator('[data-role="t-readout"]')).toContainText(`P(t) = ${formatPoint(corePoint(points, 2.5))}`);
  });

  test('raising n adds points, keeps the old ones, and warns once the interpolation is ill-conditioned', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'degree');
    const before = await tablePoints(page);
    await pointCount(page).fill('20');
    await expect(handles(page)).toHaveCount(20);
    const after = await tablePoints(page);
    expect(after).toHaveLength(20);
    expect(after.slice(0, 6)).toEqual(before);
    const lebesgue = lebesgueConstant(defaultNodes(20));
    expect(lebesgue).toBeGreaterThan(100);
    await expect(page.locator('[data-view="curve"] .readouts')).toContainText('one polynomial of degree 19');
    await expect(page.locator('[data-view="curve"] .readouts')).toContainText('19 multiply-adds for it');
    await expect(page.locator('[data-view="curve"] .readouts')).toContainText('Drawn by barycentric evaluation');
    const warning = page.locator('[data-view="notes"] .warning');
    await expect(warning).toBeVisible();
    await expect(warning).toContainText(`Ill-conditioned: Λ ≈ ${threeDigits(lebesgue)} for 20 equally spaced nodes`);
    await expect(page.locator('[data-lesson]')).not.toContainText(/NaN|Infinity/);

    await pointCount(page).fill('8');
    await expect(handles(page)).toHaveCount(8);
    expect((await tablePoints(page)).slice(0, 6)).toEqual(before);
    await expect(warning).toBeHidden();
  });

  test('with 25 points every number on the page is finite, even where the polynomial runs wild', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'degree');
    await pointCount(page).fill('25');
    await expect(handles(page)).toHaveCount(25);
    for (const t of ['0', '0.5', '12.37', '23.5', '24']) {
      await page.locator('[data-role="t-slider"]').fill(t);
      await expect(page.locator('[data-role="t-readout"]')).toContainText(`t = ${formatNumber(Number(t), 2)}`);
      const text = await page.locator('[data-lesson]').innerText();
      expect(text).not.toMatch(/NaN|Infinity|—/);
    }
    const points = await tablePoints(page);
    await expect(page.locator('[data-role="t-readout"]')).toContainText(`P(t) = ${formatPoint(corePoint(points, 24))}`);
    const drawn = await page.locator('[data-shape="polynomial"]').getAttribute('points');
    expect(drawn).toMatch(/^-?\d/);
    expect(drawn).not.toMatch(/NaN|Infinity/);
  });

  test('dragging a point changes the polynomial to what the core computes', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'degree');
    const shape = page.locator('[data-shape="polynomial"]');
    const before = await shape.getAttribute('points');
    expect(before).toMatch(/^-?\d/);
    const pointsBefore = await tablePoints(page);
    await dragHandle(page, 'p2', 50, -40);
    await expect.poll(() => shape.getAttribute('points')).not.toBe(before);
    const points = await tablePoints(page);
    expect(points[2]).not.toEqual(pointsBefore[2]);
    expect(points.filter((_, i) => i !== 2)).toEqual(pointsBefore.filter((_, i) => i !== 2));
    await expect(page.locator('[data-role="t-readout"]')).toContainText(`P(t) = ${formatPoint(corePoint(points, 2.5))}`);
  });

  test('the why-cubics note: the quadratic stays flat, the cubic twists by the torsion the core computes', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'degree');
    await dragHandle(page, 'p3', -30, 25);
    const lifted = (await tablePoints(page)).slice(0, 4).map((p, i) => [p[0]!, p[1]!, i % 2]);
    const cubic = [0, 1, 2].map((k) => lagrangeCoefficients(lifted.map((p) => p[k]!)));
    const quadratic = [0, 1, 2].map((k) => lagrangeCoefficients(lifted.slice(0, 3).map((p) => p[k]!)));
    const twist = torsionAt(cubic, 1.5);
    expect(Math.abs(twist)).toBeGreaterThan(1e-6);
    const notes = page.locator('[data-view="notes"] .notes');
    await expect(notes).toContainText(`x‴(t) = (0, 0, 0) at every t, so x′ · (x″ × x‴) = 0 and its torsion is ${formatNumber(torsionAt(quadratic, 1))}`);
    await expect(notes).toContainText(`The cubic through P0…P3 has torsion τ(1.5) = ${threeDigits(twist)} ≠ 0`);
  });

  test('a larger n survives a reload, and Reset goes back to six points', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'degree');
    await pointCount(page).fill('9');
    await dragHandle(page, 'p8', 30, 30);
    // Until the saved state (300 ms) and the link in the address bar (1 s), which a reload reads first, catch up.
    await page.waitForTimeout(1100);
    const points = await tablePoints(page);
    await page.reload();
    await expect(handles(page)).toHaveCount(9);
    expect(await tablePoints(page)).toEqual(points);
    await expect(pointCount(page)).toHaveValue('9');
    await page.locator('[data-role="reset"]').click();
    await expect(handles(page)).toHaveCount(6);
    await expect(pointCount(page)).toHaveValue('6');
  });
});
