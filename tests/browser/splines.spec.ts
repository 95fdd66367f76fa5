// Catmull-Rom, Bézier, continuity and Lagrange lessons, driven as a student would.
import { bezierPoint, cubicCoefficientsExact, lagrangeExact, polyToTeX } from '../../src/core';
import { dragHandle, expect, firstFrame, lendFaceHelpers, openLesson, pressHandle, shownCoefficients, stampWrites, tablePoints, tableText, test, type FaceHelpers } from './fixtures';
import { formatNumber } from '../../src/app/format';
import { READING_PACE_MS } from '../../src/app/pointer';
import type { Page } from '@playwright/test';

const badge = (page: Page, label: string) => page.locator(`[data-badge="${label}"]`);

test.describe('Catmull-Rom lesson', () => {
  async function expectSegmentMatchesCore(page: Page, segment: number, tension = '1/2') {
    const pts = await tableText(page);
    const at = (j: number) => pts[Math.min(pts.length - 1, Math.max(0, j))]!;
    const window = [segment - 1, segment, segment + 1, segment + 2].map(at);
    const expected = { x: cubicCoefficientsExact('catmull-rom', window.map((p) => p[0]!), tension).map(String), y: cubicCoefficientsExact('catmull-rom', window.map((p) => p[1]!), tension).map(String) };
    await expect.poll(() => shownCoefficients(page)).toEqual(expected);
  }

  test('shows the ½[…] basis, the selected segment’s exact coefficients, and C¹ at every join', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'catmull-rom');
    await expect(page.locator('[data-view="basis-matrix"] .tex').first()).toHaveAttribute('data-tex', /\\tfrac\{1\}\{2\}\\begin\{bmatrix\}.*-1.*3.*-3.*1/);
    await expectSegmentMatchesCore(page, 1);
    for (const join of [1, 2, 3, 4]) await expect(badge(page, `Join at p${join}`)).toHaveAttribute('data-on', 'true');
    await dragHandle(page, 'p2', 40, 60);
    await expectSegmentMatchesCore(page, 1);
    for (const join of [1, 2, 3, 4]) await expect(badge(page, `Join at p${join}`)).toHaveAttribute('data-on', 'true');
  });

  test('a panel reaching below the first screen typesets the formulas on it at once, the rest just after', async ({ page, errors }) => {
    void errors;
    await page.setViewportSize({ width: 1280, height: 800 });
    const first = await firstFrame(page, 'catmull-rom');
    const equations = first.find((p) => p.view === 'equations')!;
    // The premise at this size: the x equations begin on the screen, the y equations below it.
    expect(equations.inView).toBe(true);
    expect(equations.formulas.map((f) => f.inView)).toEqual([true, false]);
    // On the screen it is typeset; below, it waits and says so, and so does its panel. Both are
    // busy for screen readers: the typeset one until its MathML follows.
    expect(equations.formulas.map((f) => [f.typeset, f.busy])).toEqual([[true, true], [false, true]]);
    expect(equations.busy).toBe(true);
    // Just after, everything is typeset, nothing is busy, and the y equations are this segment's.
    await expect(page.locator('[data-view][aria-busy], [data-view] [aria-busy]')).toHaveCount(0);
    const y = page.locator('[data-view="equations"] .tex').nth(1);
    await expect(y.locator('.katex')).toHaveCount(1);
    await expect(y).toHaveAttribute('data-tex', /Y\(0\)/);
    await expect(page.locator('[data-view="equations"] .tex').first()).toHaveAttribute('data-tex', /X\(0\)/);
  });

  test('during a drag the table of exact values waits while out of sight, busy, and catches up in sight or when the drag ends', async ({ page, errors }) => {
    void errors;
    await page.setViewportSize({ width: 1280, height: 800 });
    await openLesson(page, 'catmull-rom');
    const table = page.locator('[data-view="curve"] .point-table');
    // The premise at this size: the table lies below the screen.
    expect(await table.evaluate((node) => node.getBoundingClientRect().top >= innerHeight)).toBe(true);
    const start = await tableText(page);
    const [x, y] = await pressHandle(page, 'p1');
    for (let i = 1; i <= 6; i++) await page.mouse.move(x + 9 * i, y + 6 * i);
    await expect(table).toHaveAttribute('aria-busy', 'true');
    expect(await tableText(page)).toEqual(start);
    // Scrolled into view while the pointer is still down, it catches up.
    await table.evaluate((node) => node.scrollIntoView({ block: 'end' }));
    await expect(table).not.toHaveAttribute('aria-busy');
    expect((await tableText(page))[1]).not.toEqual(start[1]);
    await page.evaluate(() => scrollTo(0, 0));
    for (let i = 7; i <= 10; i++) await page.mouse.move(x + 9 * i, y + 6 * i);
    await expect(table).toHaveAttribute('aria-busy', 'true');
    await page.mouse.up();
    await expect(table).not.toHaveAttribute('aria-busy');
    // It shows where the point ended, as its handle says once the drag is over.
    const said = (await page.locator('[data-view="curve"] .handle[data-id="p1"]').getAttribute('aria-valuetext'))!.match(/x (\S+), y (\S+)/)!.slice(1).map(Number);
    const shown = (await tableText(page))[1]!.map((text) => (text.includes('/') ? Number(text.split('/')[0]) / Number(text.split('/')[1]) : Number(text)));
    expect(Math.max(...shown.map((v, k) => Math.abs(v - said[k]!)))).toBeLessThan(1e-3);
  });

  test('tension and segment controls change the system shown', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'catmull-rom');
    await page.locator('[data-option="segment"]').fill('3');
    await expectSegmentMatchesCore(page, 3);
    await page.locator('[data-option="tension"]').fill('0.3');
    await expectSegmentMatchesCore(page, 3, '3/10');
    await page.getByRole('button', { name: 'Add a point' }).click();
    await expect(page.locator('[data-view="curve"] .handle')).toHaveCount(7);
    await expect(badge(page, 'Join at p5')).toHaveAttribute('data-on', 'true');
  });
});

test.describe('Bézier lesson', () => {
  test('during a drag the table waits while only its caption is in sight', async ({ page, errors }) => {
    void errors;
    await page.setViewportSize({ width: 1920, height: 1080 });
    await openLesson(page, 'bezier');
    const table = page.locator('[data-view="curve"] .point-table');
    // The premise at this size: the caption shows below the plot, the fields do not.
    const [caption, field] = await Promise.all([table.locator('caption'), table.locator('input').first()].map((n) => n.evaluate((node) => node.getBoundingClientRect().top)));
    expect(caption).toBeLessThan(1080);
    expect(field).toBeGreaterThanOrEqual(1080);
    const start = await tableText(page);
    const [x, y] = await pressHandle(page, 'p1');
    for (let i = 1; i <= 6; i++) await page.mouse.move(x + 9 * i, y + 6 * i);
    await expect(table).toHaveAttribute('aria-busy', 'true');
    expect(await tableText(page)).toEqual(start);
    await page.mouse.up();
    await expect(table).not.toHaveAttribute('aria-busy');
    expect((await tableText(page))[1]).not.toEqual(start[1]);
  });

  test('during a drag a table in sight follows at a reading pace, and holds the point where the pointer rests', async ({ page, errors }) => {
    void errors;
    await page.setViewportSize({ width: 1280, height: 1400 });
    await openLesson(page, 'bezier');
    const table = page.locator('[data-view="curve"] .point-table');
    // The premise at this size: the fields are in sight.
    expect(await table.locator('input').last().evaluate((node) => node.getBoundingClientRect().bottom <= innerHeight)).toBe(true);
    const start = await tableText(page);
    const [x, y] = await pressHandle(page, 'p1');
    for (let i = 1; i <= 12; i++) await page.mouse.move(x + 6 * i, y + 4 * i);
    // The pointer rests, still down: the last position reaches the table without another move.
    await expect(table).not.toHaveAttribute('aria-busy');
    const resting = await tableText(page);
    expect(resting[1]).not.toEqual(start[1]);
    await page.mouse.up();
    await expect(table).not.toHaveAttribute('aria-busy');
    expect(await tableText(page)).toEqual(resting);
    const said = (await page.locator('[data-view="curve"] .handle[data-id="p1"]').getAttribute('aria-valuetext'))!.match(/x (\S+), y (\S+)/)!.slice(1);
    expect(resting[1]).toEqual(said);
  });

  test('during a drag the readout changes its numbers on faces over the line, and reads as plain text after the lift', async ({ page, errors }) => {
    void errors;
    await page.setViewportSize({ width: 1280, height: 800 });
    await openLesson(page, 'bezier');
    await lendFaceHelpers(page);
    const readout = page.locator('[data-role="t-readout"]');
    await expect(readout).toHaveText(/^t = 0\.4 · B\(t\) = \(\S+, \S+\) · arrow: velocity ÷ 3$/);
    const words = () => readout.evaluate((node) => [...node.childNodes].filter((n) => n.nodeType === Node.TEXT_NODE).map((n) => n.textContent));
    const wordsBefore = await words();
    const [x, y] = await pressHandle(page, 'p1');
    for (let i = 1; i <= 8; i++) await page.mouse.move(x + 7 * i, y - 5 * i);
    // The numbers follow at a reader's pace: the newest are written within one interval.
    await page.waitForTimeout(2 * READING_PACE_MS);
    // x and y of B(0.4) changed and show on faces over their unseen digits; t did not, and has
    // none, nor has the 3 of "velocity ÷ 3".
    const faces = await readout.evaluate((node) =>
      [...node.querySelectorAll(':scope > span:not(.live-face)')].map((span) => {
        const face = [...node.querySelectorAll(':scope > .live-face')].sort((a, b) => (window as unknown as FaceHelpers).faceOffset(span, a) - (window as unknown as FaceHelpers).faceOffset(span, b))[0];
        return span.classList.contains('live-room') && face ? { text: face.textContent, offset: (window as unknown as FaceHelpers).faceOffset(span, face) } : null;
      }),
    );
    expect(faces.length).toBe(4);
    expect([faces[0], faces[3]]).toEqual([null, null]);
    expect(faces.slice(1, 3).every((f) => f !== null && f.offset < 1)).toBe(true);
    expect(await words()).toEqual(wordsBefore);
    await page.mouse.up();
    await expect(readout.locator('.live-face')).toHaveCount(0);
    // What the faces showed last is the core's point at t for the points the drag left.
    const pts = await tablePoints(page);
    const point = bezierPoint(pts, 0.4);
    const said = `(${point.map((v) => formatNumber(v)).join(', ')})`;
    await expect(readout).toHaveText(`t = 0.4 · B(t) = ${said} · arrow: velocity ÷ 3`);
    expect(`(${faces.slice(1, 3).map((f) => f!.text).join(', ')})`).toBe(said);
  });

  test('during a drag the readout and the badges write their numbers at a reader’s pace, and the newest at the lift', async ({ page, errors }) => {
    void errors;
    await page.setViewportSize({ width: 1920, height: 1080 });
    await openLesson(page, 'bezier');
    const stamps = await stampWrites(page, '[data-role="t-readout"], .badge-detail');
    const [x, y] = await pressHandle(page, 'p0');
    const moves = 40;
    // One move of many steps: they come faster than frames, as a hand's do.
    await page.mouse.move(x + 3 * moves, y - 2 * moves, { steps: moves });
    await page.waitForTimeout(2 * READING_PACE_MS);
    const writes = await stamps();
    // Every move changes B(t) and B(0): written each frame, they would be a move apart. A badge
    // is written after the views drawn before it in the same paced write, which a busy machine
    // slows by up to tens of ms, so its stamps stand a little off the pace they keep.
    const written = writes.filter((times) => times.length > 1);
    expect(written.length).toBeGreaterThanOrEqual(2);
    for (const times of written) {
      const gaps = times.slice(1).map((t, k) => t - times[k]!);
      expect(Math.min(...gaps)).toBeGreaterThan(READING_PACE_MS - 30);
    }
    // A last move, lifted at once: the lift writes its numbers, not the interval's.
    await page.mouse.move(x + 3 * moves + 40, y - 2 * moves - 30);
    await page.mouse.up();
    await expect(page.locator('[data-view="notes"] .live-face')).toHaveCount(0);
    const p0 = (await tableText(page))[0]!;
    expect(await badge(page, 'Starts at p0').locator('.badge-detail').textContent()).toBe(`B(0) = (${p0.join(', ')})`);
    const pts = await tablePoints(page);
    expect(await page.locator('[data-role="t-readout"]').textContent()).toBe(`t = 0.4 · B(t) = (${bezierPoint(pts, 0.4).map((v) => formatNumber(v)).join(', ')}) · arrow: velocity ÷ 3`);
  });

  test('during a drag a badge changes its numbers on faces, keeps its words, and reads as plain text after the lift', async ({ page, errors }) => {
    void errors;
    await page.setViewportSize({ width: 1920, height: 1080 });
    await openLesson(page, 'bezier');
    await lendFaceHelpers(page);
    const start = badge(page, 'Starts at p0').locator('.badge-detail');
    const textNodes = () => start.evaluate((node) => [...node.childNodes].filter((n) => n.nodeType === Node.TEXT_NODE).map((n) => n.textContent));
    const wordsBefore = await textNodes();
    const [x, y] = await pressHandle(page, 'p0');
    for (let i = 1; i <= 8; i++) await page.mouse.move(x + 7 * i, y - 5 * i);
    await page.waitForTimeout(2 * READING_PACE_MS);
    await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
    // B(0) is p0, and both its numbers changed: each shows on a face over its room, in place.
    const faces = await start.evaluate((node) => {
      const { faceOver, faceOffset } = window as unknown as FaceHelpers;
      return [...node.querySelectorAll('.live-room')].map((room) => {
        const face = faceOver(room as HTMLElement);
        return face ? { text: face.textContent, offset: faceOffset(room as HTMLElement, face) } : null;
      });
    });
    expect(faces).toHaveLength(2);
    expect(faces.every((f) => f !== null && f.offset < 1)).toBe(true);
    expect(await textNodes()).toEqual(wordsBefore);
    await page.mouse.up();
    await expect(page.locator('[data-view="notes"] .live-face')).toHaveCount(0);
    const p0 = (await tableText(page))[0]!;
    await expect(start).toHaveText(`B(0) = (${p0.join(', ')})`);
    expect(faces.map((f) => f!.text)).toEqual(p0);
  });

  test('the properties hold live, including affine invariance', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'bezier');
    for (const b of ['Starts at p0', 'Ends at p3', 'Tangent along p0p1', 'Inside the convex hull']) await expect(badge(page, b)).toHaveAttribute('data-on', 'true');
    await page.locator('[data-option="transform"]').selectOption('shear');
    await expect(badge(page, 'Affine invariance')).toHaveAttribute('data-on', 'true');
    await dragHandle(page, 'p1', 80, 30);
    await expect(badge(page, 'Inside the convex hull')).toHaveAttribute('data-on', 'true');
    const pts = await tableText(page);
    await expect.poll(() => shownCoefficients(page)).toEqual({
      x: cubicCoefficientsExact('bezier', pts.map((p) => p[0]!)).map(String),
      y: cubicCoefficientsExact('bezier', pts.map((p) => p[1]!)).map(String),
    });
  });

  test('raising the degree keeps the curve and switches to Bernstein blending of degree 4', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'bezier');
    const readout = page.locator('[data-role="t-readout"]');
    const before = await readout.textContent();
    await page.getByRole('button', { name: 'Raise the degree (same curve)' }).click();
    await expect(page.locator('[data-view="curve"] .handle')).toHaveCount(5);
    await expect(page.locator('[data-view="basis-matrix"]')).toBeHidden();
    await expect(page.locator('[data-view="blending"]')).toContainText('B4,4');
    await expect(badge(page, 'Ends at p4')).toHaveAttribute('data-on', 'true');
    // Same point at the same t: the curve did not change.
    await expect(readout).toHaveText(before!);
  });
});

test.describe('Continuity lesson', () => {
  test('snap buttons produce each level, and the badges say so', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'continuity');
    await expect(badge(page, 'C⁰')).toHaveAttribute('data-on', 'false');
    await page.getByRole('button', { name: 'Snap to G¹' }).click();
    await expect(badge(page, 'G¹')).toHaveAttribute('data-on', 'true');
    await expect(badge(page, 'C¹')).toHaveAttribute('data-on', 'false');
    await expect(badge(page, 'G¹')).toContainText('α = 1.4142');
    await page.getByRole('button', { name: 'Snap to C¹' }).click();
    await expect(badge(page, 'C¹')).toHaveAttribute('data-on', 'true');
    await expect(badge(page, 'C²')).toHaveAttribute('data-on', 'false');
    await page.getByRole('button', { name: 'Snap to C²' }).click();
    await expect(badge(page, 'C²')).toHaveAttribute('data-on', 'true');
    await expect(badge(page, 'G²')).toHaveAttribute('data-on', 'true');
  });

  test('turning b′(0) against a′(1) is not G¹ (α must be positive)', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'continuity');
    await page.getByRole('button', { name: 'Snap to C¹' }).click();
    const x = page.getByRole('textbox', { name: "b'(0) x" });
    const y = page.getByRole('textbox', { name: "b'(0) y" });
    await x.fill('0');
    await x.press('Enter');
    await y.fill('-2');
    await y.press('Enter');
    await expect(badge(page, 'C⁰')).toHaveAttribute('data-on', 'true');
    await expect(badge(page, 'G¹')).toHaveAttribute('data-on', 'false');
  });
});

test.describe('Lagrange lesson', () => {
  test('builds x(t) = ½t² − ½t + 1 through the lecture’s points, in steps, and y, z too', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'lagrange');
    const equations = page.locator('[data-view="equations"]');
    await expect(equations).toContainText('Step 4');
    const all = equations.locator('.tex').last();
    for (const k of [0, 1, 2]) {
      const values = [[1, 0, 2], [1, 1, 1], [2, -1, 3]].map((p) => p[k]!);
      await expect(all).toHaveAttribute('data-tex', new RegExp(polyToTeX(lagrangeExact(values)).replace(/[\\{}^+.()]/g, (c) => `\\${c}`)));
    }
    await page.locator('[data-option="axis"]').selectOption('z');
    await expect(equations).toContainText('z(t)');
  });

  test('many points: the view stays finite and warns that the curve is ill-conditioned', async ({ page, errors }) => {
    void errors;
    test.setTimeout(90_000); // 22 clicks, each re-deriving and re-typesetting the lesson
    await openLesson(page, 'lagrange');
    const add = page.getByRole('button', { name: 'Add a point' });
    for (let i = 0; i < 22; i++) await add.click();
    await expect(page.locator('[data-view="curve"] .handle')).toHaveCount(25);
    await expect(page.locator('[data-lesson="lagrange"]')).toContainText('Ill-conditioned');
    const text = await page.locator('[data-lesson="lagrange"]').innerText();
    expect(text).not.toMatch(/NaN|Infinity/);
    const drawn = await page.locator('[data-shape="curve"]').getAttribute('points');
    expect(drawn).toMatch(/^-?\d/);
    expect(drawn).not.toMatch(/NaN|Infinity/);
  });

  test('a drag in the xz projection moves x and z and keeps y', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'lagrange');
    await page.locator('[data-option="projection"]').selectOption('xz');
    await dragHandle(page, 'p1', 50, -50);
    const p1 = (await tableText(page))[1]!;
    expect(p1[1]).toBe('1');
    expect(p1[0]).not.toBe('1');
    expect(p1[2]).not.toBe('1');
  });
});

test.describe('dragging', () => {
  test('a drag that scrolls the page midway still puts the point where the pointer lets go', async ({ page, errors }) => {
    void errors;
    await page.setViewportSize({ width: 1280, height: 600 });
    await openLesson(page, 'bezier');
    const dot = page.locator('[data-view="curve"] .handle[data-id="p2"] .handle-dot');
    const [x, y] = await pressHandle(page, 'p2');
    await page.mouse.move(x - 20, y + 20);
    const scrolled = await page.evaluate(() => scrollY);
    await page.mouse.wheel(0, 120);
    await expect.poll(() => page.evaluate(() => scrollY)).toBeGreaterThan(scrolled);
    const shift = (await page.evaluate(() => scrollY)) - scrolled;
    // The same spot of the plot is now `shift` pixels higher on the screen.
    await page.mouse.move(x - 40, y + 40 - shift);
    await page.mouse.up();
    const box = (await dot.boundingBox())!;
    // A pointer drag snaps to 1/20 of a unit: a few pixels at most on this plot.
    expect(Math.abs(box.x + box.width / 2 - (x - 40))).toBeLessThan(6);
    expect(Math.abs(box.y + box.height / 2 - (y + 40 - shift))).toBeLessThan(6);
  });
});
