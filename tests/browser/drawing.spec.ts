import type { Page } from '@playwright/test';
import { cubicCoefficients, flattenFunction, maxDeviation, pointAt, uniformParams } from '../../src/core';
import { READING_PACE_MS } from '../../src/app/pointer';
import { dragHandle, expect, openLesson, pressHandle, stampWrites, test } from './fixtures';

const readouts = (page: Page) => page.locator('[data-view="curve"] .readouts');

/** The sample count and the deviation the readouts show, as numbers. */
async function shown(page: Page): Promise<{ samples: number; segments: number; deviation: number }> {
  const text = await readouts(page).innerText();
  const counts = /(\d+) samples, (\d+) segments/.exec(text);
  const deviation = /max deviation ([-\d.e]+) units/.exec(text);
  expect(counts, text).not.toBeNull();
  expect(deviation, text).not.toBeNull();
  return { samples: Number(counts![1]), segments: Number(counts![2]), deviation: Number(deviation![1]) };
}

/** The control points now in the table, and the curve the core makes of them. */
async function coreCurve(page: Page): Promise<(t: number) => [number, number]> {
  const values = await page.locator('[data-view="curve"] .coords input').evaluateAll((inputs) =>
    (inputs as HTMLInputElement[]).map((i) => ({ row: Number(i.dataset.row), axis: Number(i.dataset.axis), value: Number(i.value) })),
  );
  const axis = (k: number) => [0, 1, 2, 3].map((row) => values.find((v) => v.row === row && v.axis === k)!.value);
  const segment = [cubicCoefficients('bezier', axis(0)), cubicCoefficients('bezier', axis(1))];
  return (t) => pointAt(segment, t) as [number, number];
}

const threeDigits = (x: number) => Number(x.toPrecision(3));

async function setSamples(page: Page, n: number) {
  await page.locator('[data-option="samples"]').fill(String(n));
  await expect(readouts(page)).toContainText(`${n} samples, ${n - 1} segments`);
}

test.describe('Drawing a curve', () => {
  test('opens with the polyline, its sample count and the core’s deviation', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'drawing');
    await expect(page.locator('[data-view="curve"] [data-shape="samples"]')).toBeVisible();
    await expect(page.locator('[data-view="curve"] [data-shape="curve"]')).toBeVisible();
    await expect(page.locator('[data-role="t-slider"]')).toBeHidden();
    const curve = await coreCurve(page);
    expect(await shown(page)).toEqual({ samples: 8, segments: 7, deviation: threeDigits(maxDeviation(curve, uniformParams(0, 1, 8))) });
  });

  test('more samples, smaller deviation: each count matches the core', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'drawing');
    const curve = await coreCurve(page);
    let previous = Infinity;
    for (const n of [3, 8, 16, 64]) {
      await setSamples(page, n);
      const { samples, deviation } = await shown(page);
      expect(samples).toBe(n);
      expect(deviation).toBe(threeDigits(maxDeviation(curve, uniformParams(0, 1, n))));
      expect(deviation).toBeLessThan(previous);
      previous = deviation;
    }
    await expect(page.locator('[data-view="notes"]')).toContainText('Uniform with 64 samples');
  });

  test('adaptive sampling shows its tolerance, and a smaller tolerance takes more samples', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'drawing');
    await page.locator('[data-option="sampling"]').selectOption('adaptive');
    await expect(readouts(page)).toContainText('Adaptive sampling, tolerance 0.05');
    const curve = await coreCurve(page);
    const coarse = await shown(page);
    expect(coarse.samples).toBe(flattenFunction(curve, 0, 1, 0.05, 2).params.length);
    await page.locator('[data-option="tolerance"]').fill('0.005');
    await expect(readouts(page)).toContainText('tolerance 0.005');
    const fine = await shown(page);
    const expected = flattenFunction(curve, 0, 1, 0.005, 2).params;
    expect(fine.samples).toBe(expected.length);
    expect(fine.samples).toBeGreaterThan(coarse.samples);
    expect(fine.deviation).toBe(threeDigits(maxDeviation(curve, expected)));
    await expect(page.locator('[data-view="notes"]')).toContainText(`Uniform with the same ${fine.samples} samples`);
  });

  test('dragging a control point changes the deviation to the core’s value for the new curve', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'drawing');
    const before = await shown(page);
    await dragHandle(page, 'p1', 80, -60);
    await expect.poll(async () => (await shown(page)).deviation).not.toBe(before.deviation);
    const curve = await coreCurve(page);
    expect((await shown(page)).deviation).toBe(threeDigits(maxDeviation(curve, uniformParams(0, 1, 8))));
  });

  test('during a drag the status lines under the plot are written at a reader’s pace, and the newest at the lift', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'drawing');
    const stamps = await stampWrites(page, '[data-view="curve"] .readouts');
    const before = await shown(page);
    const [x, y] = await pressHandle(page, 'p1');
    const moves = 40;
    for (let i = 1; i <= moves; i++) await page.mouse.move(x + 3 * i, y - 2 * i);
    await page.waitForTimeout(2 * READING_PACE_MS);
    const [times = []] = await stamps();
    // The deviation changes with most moves: written each frame, its writes would be a frame apart.
    expect(times.length).toBeGreaterThanOrEqual(2);
    const gaps = times.slice(1).map((t, k) => t - times[k]!);
    expect(Math.min(...gaps)).toBeGreaterThan(READING_PACE_MS - 10);
    // A last move, lifted at once: the lift writes the newest deviation, not the interval's.
    await page.mouse.move(x + 3 * moves + 40, y - 2 * moves - 30);
    await page.mouse.up();
    const after = await shown(page);
    expect(after.deviation).not.toBe(before.deviation);
    expect(after.deviation).toBe(threeDigits(maxDeviation(await coreCurve(page), uniformParams(0, 1, 8))));
  });

  test('the keyboard moves a control point and the numbers follow', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'drawing');
    const handle = page.locator('[data-view="curve"] .handle[data-id="p2"]');
    await handle.focus();
    await page.keyboard.press('Shift+ArrowUp');
    await expect(handle).toHaveAttribute('aria-valuetext', 'p₂: x 1, y 6');
    await expect(page.getByRole('textbox', { name: 'p₂ y' })).toHaveValue('6');
    const curve = await coreCurve(page);
    expect((await shown(page)).deviation).toBe(threeDigits(maxDeviation(curve, uniformParams(0, 1, 8))));
  });

  test('the notes follow a moved point in place: each note keeps its node and reads the new numbers', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'drawing');
    const notes = page.locator('[data-view="notes"] ul.notes > li');
    const before = await notes.allTextContents();
    expect(before.length).toBeGreaterThan(1);
    await notes.evaluateAll((lis) => lis.forEach((li) => ((li as HTMLElement & { kept?: boolean }).kept = true)));
    const handle = page.locator('[data-view="curve"] .handle').nth(1);
    await handle.focus();
    for (let i = 0; i < 3; i++) await page.keyboard.press('Shift+ArrowUp');
    await expect.poll(() => notes.allTextContents()).not.toEqual(before);
    expect(await notes.evaluateAll((lis) => lis.map((li) => Boolean((li as HTMLElement & { kept?: boolean }).kept)))).toEqual(before.map(() => true));
  });
});
