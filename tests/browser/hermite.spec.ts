import { cubicCoefficientsExact } from '../../src/core';
import { READING_PACE_MS } from '../../src/app/pointer';
import { dragHandle, expect, firstFrame, openLesson, pressHandle, shownCoefficients, tablePoints, tableText, test } from './fixtures';

const COEFFICIENT_AXES = ['x', 'y'] as const;

/** The core's exact coefficients for geometry rows of exact strings (row i, axis k). */
function coefficientsOf(rows: string[][]): Record<string, string[]> {
  return Object.fromEntries(COEFFICIENT_AXES.map((name, k) => [name, cubicCoefficientsExact('hermite', [0, 1, 2, 3].map((row) => rows[row]![k]!)).map(String)]));
}

/** The core's coefficients for what the table of exact values shows. */
async function coreCoefficients(page: import('@playwright/test').Page) {
  return coefficientsOf(await tableText(page));
}

/**
 * The core's coefficients for the geometry the equations in sight show (each constraint's value,
 * \htmlClass{gJ}{value}): current during a drag, when the table may wait out of sight and the
 * state is saved only at the lift.
 */
async function equationCoefficients(page: import('@playwright/test').Page) {
  const blocks = await page.locator('[data-view="equations"] .tex').evaluateAll((nodes) => nodes.map((n) => (n as HTMLElement).dataset.tex ?? ''));
  const exact = (tex: string) => tex.replace(/^(-?)\\tfrac\{(\d+)\}\{(\d+)\}$/, '$1$2/$3');
  const axes = blocks.map((tex) => [...tex.matchAll(/\\htmlClass\{g\d\}\{((?:[^{}]|\{[^{}]*\})*)\}/g)].map((m) => exact(m[1]!)));
  return coefficientsOf([0, 1, 2, 3].map((row) => axes.map((values) => values[row]!)));
}

test.describe('Hermite lesson', () => {
  test('opens on the lecture example: X(t) = 3t³ − 5t² + t + 3, Y(t) = t³ − t² + 2', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'hermite');
    expect(await shownCoefficients(page)).toEqual({ x: ['3', '-5', '1', '3'], y: ['1', '-1', '0', '2'] });
    await expect(page.locator('[data-view="coefficients"] [data-role="polynomial"][data-axis="x"]')).toHaveAttribute('aria-label', 'X(t) = 3t^3 - 5t^2 + t + 3');
    await expect(page.locator('[data-view="basis-matrix"]')).toContainText('−3');
  });

  test('typing a value updates the coefficients to the core’s exact values', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'hermite');
    const field = page.getByRole('textbox', { name: "P'(0) x" });
    await field.fill('-1/2');
    await field.press('Enter');
    await expect.poll(() => shownCoefficients(page)).toEqual({ x: cubicCoefficientsExact('hermite', [3, 2, '-1/2', 0]).map(String), y: ['1', '-1', '0', '2'] });
    expect((await shownCoefficients(page)).x).toEqual(['3/2', '-2', '-1/2', '3']);
  });

  test('bad input gets a message beside the field and the last good curve stays', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'hermite');
    const field = page.getByRole('textbox', { name: 'P(1) y' });
    await field.fill('2..5');
    await field.press('Enter');
    await expect(field).toHaveAttribute('aria-invalid', 'true');
    await expect(page.locator('.field-error')).toContainText('is not a number');
    await expect(field).toHaveValue('2..5');
    expect(await shownCoefficients(page)).toEqual({ x: ['3', '-5', '1', '3'], y: ['1', '-1', '0', '2'] });
    await expect(page.locator('[data-lesson]')).not.toContainText('NaN');
    await field.fill('3');
    await field.press('Enter');
    await expect(page.locator('.field-error')).toHaveCount(0);
  });

  test('dragging a point changes the coefficients to exactly the core’s values', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'hermite');
    await dragHandle(page, 'p1', 60, -40);
    await expect.poll(async () => (await shownCoefficients(page)).x).not.toEqual(['3', '-5', '1', '3']);
    expect(await shownCoefficients(page)).toEqual(await coreCoefficients(page));
    await dragHandle(page, 'd0', -30, 50);
    expect(await shownCoefficients(page)).toEqual(await coreCoefficients(page));
  });

  test('after a drag, the point and the plot say where the point ended (their text waits for the lift)', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'hermite');
    await dragHandle(page, 'p1', 60, -40);
    const x = await page.getByRole('textbox', { name: 'P(1) x' }).inputValue();
    const y = await page.getByRole('textbox', { name: 'P(1) y' }).inputValue();
    expect([x, y]).not.toEqual(['2', '2']);
    const spoken = `P(1): x ${x}, y ${y}`;
    await expect(page.locator('[data-view="curve"] .handle[data-id="p1"]')).toHaveAttribute('aria-valuetext', spoken);
    await expect(page.locator('[data-view="curve"] .handle[data-id="p1"]')).toHaveAttribute('aria-valuenow', x);
    await expect(page.locator('[data-view="curve"] svg.curve-svg > title')).toContainText(spoken);
  });

  test('during a drag the curve follows every frame and the maths at a reader’s pace; the lift shows the last position', async ({ page, errors }) => {
    void errors;
    await page.setViewportSize({ width: 1280, height: 800 });
    await openLesson(page, 'hermite');
    // When each frame first shows a new curve path and new equations' TeX.
    await page.evaluate(() => {
      const w = window as unknown as { changes: { curve: number[]; maths: number[] }; stopLooking: boolean };
      w.changes = { curve: [], maths: [] };
      const curve = document.querySelector('[data-view="curve"] .shape-main')!;
      const maths = document.querySelector('[data-view="equations"] .tex')!;
      const last = { curve: curve.getAttribute('points'), maths: maths.getAttribute('data-tex') };
      const look = (now: number) => {
        const shown = { curve: curve.getAttribute('points'), maths: maths.getAttribute('data-tex') };
        for (const key of ['curve', 'maths'] as const) {
          if (shown[key] !== last[key]) w.changes[key].push(now);
          last[key] = shown[key];
        }
        if (!w.stopLooking) requestAnimationFrame(look);
      };
      requestAnimationFrame(look);
    });
    const [x, y] = await pressHandle(page, 'p1');
    // One call of many steps: its moves come about a frame apart, faster than a reader's pace.
    await page.mouse.move(x + 160, y - 120, { steps: 40 });
    const changes = await page.evaluate(() => {
      const w = window as unknown as { changes: { curve: number[]; maths: number[] }; stopLooking: boolean };
      w.stopLooking = true;
      return w.changes;
    });
    // The curve changes with most moves (two moves may share a frame, or a grid position).
    expect(changes.curve.length).toBeGreaterThan(15);
    // The equations follow during the drag, never twice within READING_PACE_MS (a frame is seen up
    // to a frame late: 16.7 ms, and slack for a busy machine). Drawn every frame, they changed a frame or two apart.
    expect(changes.maths.length).toBeGreaterThan(2);
    const gaps = changes.maths.slice(1).map((t, i) => t - changes.maths[i]!);
    expect(Math.min(...gaps)).toBeGreaterThan(READING_PACE_MS - 30);
    await page.mouse.move(x + 170, y - 130);
    await page.mouse.up();
    // The lift draws the last position at once, in the equations and in every panel that waited.
    expect(await equationCoefficients(page)).toEqual(await coreCoefficients(page));
    expect(await shownCoefficients(page)).toEqual(await coreCoefficients(page));
  });

  test('a panel out of sight during a drag catches up when scrolled into view, and every panel once the pointer lifts', async ({ page, errors }) => {
    void errors;
    await page.setViewportSize({ width: 1280, height: 800 });
    await openLesson(page, 'hermite');
    const coefficients = page.locator('[data-view="coefficients"]');
    // The premise: at this size the coefficients are below the fold.
    expect((await coefficients.boundingBox())!.y).toBeGreaterThan(800);
    const [x, y] = await pressHandle(page, 'p1');
    for (let i = 1; i <= 8; i++) await page.mouse.move(x + 7 * i, y - 5 * i);
    await expect.poll(async () => (await equationCoefficients(page)).x).not.toEqual(['3', '-5', '1', '3']);
    const during = await equationCoefficients(page);
    await coefficients.evaluate((panel) => panel.scrollIntoView());
    await expect.poll(() => shownCoefficients(page)).toEqual(during);
    await page.evaluate(() => window.scrollTo(0, 0));
    for (let i = 1; i <= 4; i++) await page.mouse.move(x + 56 - 9 * i, y - 40 + 6 * i);
    await page.mouse.up();
    expect(await shownCoefficients(page)).toEqual(await coreCoefficients(page));
    expect(await shownCoefficients(page)).not.toEqual(during);
  });

  test('the first screen is drawn at once, the panels below it just after (aria-busy until then)', async ({ page, errors }) => {
    void errors;
    await page.setViewportSize({ width: 1280, height: 800 });
    const first = await firstFrame(page, 'hermite');
    const inView = first.filter((p) => p.inView);
    const below = first.filter((p) => !p.inView);
    // The premise at this size: the curve and the equations are in view, the matrices below.
    expect(inView.map((p) => p.view)).toEqual(['curve', 'equations']);
    // What is in view is there; what is below says it is not ready yet and has no maths yet.
    expect(inView.map((p) => p.busy)).toEqual([false, false]);
    expect(inView.find((p) => p.view === 'equations')!.katex).toBeGreaterThan(0);
    expect(below.map((p) => [p.view, p.busy, p.katex])).toEqual(below.map((p) => [p.view, true, 0]));
    await expect(page.locator('[data-view][aria-busy]')).toHaveCount(0);
    await expect(page.locator('[data-view="basis-matrix"] .katex').first()).toBeVisible();
    expect(await shownCoefficients(page)).toEqual({ x: ['3', '-5', '1', '3'], y: ['1', '-1', '0', '2'] });
  });

  test('while a point is dragged the panels hold their size, grow rather than clip, and size to their content after', async ({ page, errors }) => {
    void errors;
    await page.setViewportSize({ width: 1280, height: 800 });
    await openLesson(page, 'hermite');
    const boxes = () =>
      page.locator('.views-grid > [data-view]').evaluateAll((panels) =>
        panels.map((p) => ({ view: (p as HTMLElement).dataset.view, top: p.getBoundingClientRect().top + scrollY, height: p.getBoundingClientRect().height, held: p.classList.contains('held'), clipped: p.scrollHeight > p.clientHeight + 1, inline: (p as HTMLElement).style.height })),
      );
    const before = await boxes();
    // What no drag changes: each panel's heading, plot and table caption, the curve's readout line.
    const fixedParts = () =>
      page.locator('.views-grid > [data-view] :is(.panel-title, svg, caption)').evaluateAll((nodes) => nodes.map((n) => [n.getBoundingClientRect().left, n.getBoundingClientRect().top + scrollY]));
    const fixedBefore = await fixedParts();
    const [x, y] = await pressHandle(page, 'p1');
    // Odd steps give fractions in the equations and matrices: content that can grow taller.
    for (let i = 1; i <= 12; i++) {
      await page.mouse.move(x + 7 * i, y - 5 * i);
      if (i === 1) {
        // The boxes inside a panel are held too, each laid out on its own: holding them moves nothing.
        const heldInside = await page.locator('.views-grid > [data-view] .held').evaluateAll((nodes) => nodes.map((n) => n.className));
        expect(heldInside.filter((c) => c.includes('tex')).length, 'formula blocks held').toBeGreaterThan(0);
        expect(heldInside.some((c) => c.includes('point-table')) && heldInside.some((c) => c.includes('t-readout')), 'table and t readout held').toBe(true);
        const fixedDuring = await fixedParts();
        fixedDuring.forEach(([left, top], k) => {
          expect(Math.abs(left! - fixedBefore[k]![0]!), `part ${k} left`).toBeLessThanOrEqual(0.5);
          expect(Math.abs(top! - fixedBefore[k]![1]!), `part ${k} top`).toBeLessThanOrEqual(0.5);
        });
      }
      const during = await boxes();
      for (const [k, panel] of during.entries()) {
        expect(panel.held, `${panel.view} held`).toBe(true);
        // A panel above may grow to fit a taller fraction: nothing ever moves up or shrinks.
        expect(panel.top, `${panel.view} does not move up`).toBeGreaterThanOrEqual(before[k]!.top - 0.5);
        expect(panel.height, `${panel.view} does not shrink`).toBeGreaterThanOrEqual(before[k]!.height - 0.5);
      }
    }
    // One frame after it grew, no held panel hides any of its content.
    await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
    await page.mouse.move(x + 90, y - 61);
    await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
    expect((await boxes()).filter((p) => p.clipped).map((p) => p.view)).toEqual([]);
    // Nor does any box held inside a panel (each is asked only after a change in it).
    const clippedInside = await page.locator('.views-grid > [data-view] .held').evaluateAll((nodes) => nodes.filter((n) => n.scrollHeight > n.clientHeight + 1).map((n) => n.className));
    expect(clippedInside).toEqual([]);
    await page.mouse.up();
    const after = await boxes();
    expect(after.map((p) => [p.held, p.inline])).toEqual(after.map(() => [false, '']));
    await expect(page.locator('.held, .views-grid > [data-view] > [style*="height"], .views-grid .tex[style*="height"]')).toHaveCount(0);
    expect(after.filter((p) => p.clipped).map((p) => p.view)).toEqual([]);
  });

  test('the keyboard moves a focused point (arrows, Shift for larger steps)', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'hermite');
    const handle = page.locator('[data-view="curve"] .handle[data-id="p0"]');
    await handle.focus();
    await page.keyboard.press('ArrowRight');
    await expect(handle).toHaveAttribute('aria-valuetext', 'P(0): x 3.1, y 2');
    await page.keyboard.press('Shift+ArrowUp');
    await expect(handle).toHaveAttribute('aria-valuetext', 'P(0): x 3.1, y 3');
    await expect(page.getByRole('textbox', { name: 'P(0) x' })).toHaveValue('3.1');
    expect(await shownCoefficients(page)).toEqual(await coreCoefficients(page));
  });

  test('the t-slider moves the marker along the curve', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'hermite');
    const marker = page.locator('[data-role="t-marker"]');
    const before = await marker.boundingBox();
    await page.locator('[data-role="t-slider"]').fill('0');
    await expect(page.locator('[data-role="t-readout"]')).toContainText('P(t) = (3, 2)');
    const after = await marker.boundingBox();
    expect(after!.x).not.toBeCloseTo(before!.x, 0);
    await page.locator('[data-role="t-slider"]').fill('1');
    await expect(page.locator('[data-role="t-readout"]')).toContainText('P(t) = (2, 2)');
  });

  test('the coordinates plot labels its values in even steps that cover its curves, and follows a typed point', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'hermite');
    const plot = page.locator('[data-view="per-axis"] svg.fn-plot');
    /** The value labels (number and height) and the heights of every curve's points. */
    const read = () =>
      plot.evaluate((svg) => ({
        labels: [...svg.querySelectorAll('.value-tick')].map((t) => ({ value: Number(t.textContent), y: Number(t.getAttribute('y')) - 4 })),
        ys: [...svg.querySelectorAll('polyline.fn-line')].flatMap((l) => [...(l as SVGPolylineElement).points].map((p) => p.y)),
      }));
    const check = async () => {
      const { labels, ys } = await read();
      expect(labels.length).toBeGreaterThanOrEqual(3);
      const steps = labels.slice(1).map((l, i) => l.value - labels[i]!.value);
      for (const step of steps) expect(step).toBeCloseTo(steps[0]!, 9);
      expect(steps[0]).toBeGreaterThan(0);
      // Higher values are drawn higher, at heights in proportion to the values.
      const perUnit = (labels[0]!.y - labels.at(-1)!.y) / (labels.at(-1)!.value - labels[0]!.value);
      for (const l of labels) expect(l.y).toBeCloseTo(labels[0]!.y - (l.value - labels[0]!.value) * perUnit, 0);
      expect(ys.length).toBeGreaterThan(0);
      for (const y of ys) {
        expect(y).toBeLessThanOrEqual(labels[0]!.y + 0.5);
        expect(y).toBeGreaterThanOrEqual(labels.at(-1)!.y - 0.5);
      }
      return labels.map((l) => l.value);
    };
    // x(t) runs from 3 to 2 and y(t) from 2 to 2: labels up to 3 at least.
    expect(Math.max(...(await check()))).toBeGreaterThanOrEqual(3);
    // P(1) typed far out: x(t) reaches 40, and the labels follow.
    await page.getByRole('textbox', { name: 'P(1) x' }).fill('40');
    await page.getByRole('textbox', { name: 'P(1) x' }).press('Enter');
    await expect.poll(async () => Math.max(...(await read()).labels.map((l) => l.value))).toBeGreaterThanOrEqual(40);
    expect(Math.max(...(await check()))).toBeLessThan(80);
  });

  test('the derivation shows the row reduction ending in the basis matrix', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'hermite');
    await page.locator('[data-role="derive"]').click();
    const steps = page.locator('[data-role="derivation"] li');
    expect(await steps.count()).toBeGreaterThan(3);
    await expect(steps.last()).toContainText('M = C⁻¹R');
  });

  test('a drag saves its state once, when the pointer lifts', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'hermite');
    const saved = () => page.evaluate(() => localStorage.getItem('spline-lab:v1:lesson:hermite'));
    const before = await saved();
    const [x, y] = await pressHandle(page, 'p0');
    for (let i = 1; i <= 6; i++) await page.mouse.move(x + 6 * i, y - 4 * i);
    // Longer than the 300 ms a typed change waits: the drag is still not written.
    await page.waitForTimeout(700);
    expect(await saved()).toBe(before);
    await page.mouse.up();
    const moved = (await tablePoints(page))[0];
    await expect.poll(async () => (JSON.parse((await saved()) ?? '{}') as { points?: number[][] }).points?.[0]).toEqual(moved);
  });

  test('state survives a reload; Reset restores the lecture’s numbers', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'hermite');
    const field = page.getByRole('textbox', { name: 'P(0) x' });
    await field.fill('4');
    await field.press('Enter');
    await expect.poll(async () => (await shownCoefficients(page)).x).toEqual(['5', '-8', '1', '4']);
    await page.waitForTimeout(400);
    await page.reload();
    await expect.poll(async () => (await shownCoefficients(page)).x).toEqual(['5', '-8', '1', '4']);
    await page.locator('[data-role="reset"]').click();
    await expect.poll(async () => (await shownCoefficients(page)).x).toEqual(['3', '-5', '1', '3']);
  });
});
