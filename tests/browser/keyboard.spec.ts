import type { Locator, Page } from '@playwright/test';
import { expect, openLesson, test } from './fixtures';

const LESSONS = ['drawing', 'representations', 'degree', 'lagrange', 'hermite', 'continuity', 'catmull-rom', 'bezier', 'bspline', 'compare'];
const SIZES = { desktop: { width: 1280, height: 800 }, phone: { width: 390, height: 844 } };
/** WCAG 2.5.8: a pointer target at least 24 × 24 CSS pixels. */
const MIN_TARGET = 24;

const handles = (page: Page) => page.locator('[data-view="curve"] .handle');

/** "P(1): x 2, y 3.5" → { label: "P(1)", x: 2, y: 3.5 } (and z when there is one). */
function readValueText(text: string): { label: string; coords: Record<string, number> } {
  const match = /^(.+): (.+)$/.exec(text);
  expect(match, `aria-valuetext "${text}"`).not.toBeNull();
  const coords: Record<string, number> = {};
  for (const pair of match![2]!.replace(/ \(showing \w+\)$/, '').split(', ')) {
    const [axis, value] = pair.split(' ');
    coords[axis!] = Number(value);
  }
  return { label: match![1]!, coords };
}

async function valueText(handle: Locator) {
  return readValueText((await handle.getAttribute('aria-valuetext'))!);
}

/** Presses Tab from the top of the page and returns, in order, the handles it stops on. */
async function tabToHandles(page: Page, wanted: number): Promise<string[]> {
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  const reached: string[] = [];
  for (let i = 0; i < 300 && reached.length < wanted; i++) {
    await page.keyboard.press('Tab');
    const id = await page.evaluate(() => document.activeElement?.closest<SVGElement>('[data-view="curve"] .handle')?.dataset.id ?? null);
    if (id && !reached.includes(id)) reached.push(id);
  }
  return reached;
}

/** The visible dot's centre of a handle, in page pixels. */
async function centre(page: Page, id: string): Promise<{ x: number; y: number }> {
  const box = (await page.locator(`[data-view="curve"] .handle[data-id="${id}"] .handle-dot`).boundingBox())!;
  return { x: box.x + box.width / 2, y: box.y + box.height / 2 };
}

test.describe('keyboard and single-pointer use of the points', () => {
  // Every point of every lesson, one key at a time: slow on a busy machine.
  test.describe.configure({ timeout: 120_000 });
  for (const id of LESSONS) {
    test(`${id}: Tab reaches every point; each is named, moves with the arrows and says where it is`, async ({ page, errors }) => {
      void errors;
      await openLesson(page, id);
      const ids = await handles(page).evaluateAll((nodes) => nodes.map((n) => (n as SVGElement).dataset.id!));
      expect(ids.length).toBeGreaterThan(0);
      expect((await tabToHandles(page, ids.length)).sort()).toEqual([...ids].sort());

      // Sliders with a name of their own and a value inside their range.
      const sliders = await handles(page).evaluateAll((nodes) => nodes.map((n) => ({
        role: n.getAttribute('role'), name: n.getAttribute('aria-label') ?? '',
        now: Number(n.getAttribute('aria-valuenow')), min: Number(n.getAttribute('aria-valuemin')), max: Number(n.getAttribute('aria-valuemax')),
      })));
      expect(new Set(sliders.map((h) => h.name)).size).toBe(sliders.length);
      for (const h of sliders) {
        expect(h.role).toBe('slider');
        expect(h.name.trim()).not.toBe('');
        expect(h.now).toBeGreaterThanOrEqual(h.min);
        expect(h.now).toBeLessThanOrEqual(h.max);
      }
      await expect(page.getByRole('slider', { name: sliders[0]!.name, exact: true })).toHaveCount(1);

      for (const [i, handleId] of ids.entries()) {
        const handle = page.locator(`[data-view="curve"] .handle[data-id="${handleId}"]`);
        const before = await valueText(handle);
        expect(before.label).toBe(sliders[i]!.name);
        await handle.focus();
        await page.keyboard.press('ArrowRight');
        await expect.poll(async () => (await valueText(handle)).coords.x).toBeCloseTo(before.coords.x! + 0.1, 6);
        await page.keyboard.press('Shift+ArrowUp');
        await expect.poll(async () => (await valueText(handle)).coords.y).toBeCloseTo(before.coords.y! + 1, 6);
      }
    });
  }

  test('the value text reads like “P(1): x 2, y 3.5” and follows a typed value', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'hermite');
    const field = page.getByRole('textbox', { name: 'P(1) y' });
    await field.fill('3.5');
    await field.press('Enter');
    await expect(page.locator('[data-view="curve"] .handle[data-id="p1"]')).toHaveAttribute('aria-valuetext', 'P(1): x 2, y 3.5');
  });

  for (const [size, viewport] of Object.entries(SIZES)) {
    test(`a click selects a point and a second click puts it there (${size})`, async ({ page, errors }) => {
      void errors;
      await page.setViewportSize(viewport);
      await openLesson(page, 'bezier');
      // Bézier opens with p0 = (0, 0) and p1 = (1, 3): their dots give the plot's scale.
      const p0 = await centre(page, 'p0');
      const p1 = await centre(page, 'p1');
      const target = { x: 2.5, y: 1.5 };
      const at = { x: p0.x + target.x * (p1.x - p0.x), y: p0.y + (target.y / 3) * (p1.y - p0.y) };
      expect(await page.evaluate(({ x, y }) => document.elementFromPoint(x, y)?.closest('.handle') ?? null, at)).toBeNull();

      await page.locator('[data-view="curve"] .handle[data-id="p0"] .handle-dot').click();
      await expect(page.locator('[data-view="curve"] .handle[data-id="p0"]')).toHaveClass(/selected/);
      await page.mouse.click(at.x, at.y);
      await expect(page.locator('[data-view="curve"] .handle[data-id="p0"]')).toHaveAttribute('aria-valuetext', 'p0: x 2.5, y 1.5');
      await expect(page.locator('[data-view="curve"] .handle.selected')).toHaveCount(0);
      await expect(page.getByRole('textbox', { name: 'p0 x' })).toHaveValue('2.5');

      // A click on a selected point lets it go again; a click on the plot then moves nothing.
      await page.locator('[data-view="curve"] .handle[data-id="p1"] .handle-dot').click();
      await page.locator('[data-view="curve"] .handle[data-id="p1"] .handle-dot').click();
      await expect(page.locator('[data-view="curve"] .handle.selected')).toHaveCount(0);
      await page.mouse.click(at.x + 20, at.y);
      await expect(page.locator('[data-view="curve"] .handle[data-id="p1"]')).toHaveAttribute('aria-valuetext', 'p1: x 1, y 3');
    });

    test(`every point and knot is a target of at least 24 × 24 px (${size})`, async ({ page, errors }) => {
      void errors;
      await page.setViewportSize(viewport);
      const small = (locator: Locator) =>
        locator.evaluateAll((nodes, min) => nodes.map((n) => n.getBoundingClientRect()).filter((r) => r.width < min || r.height < min).map((r) => `${r.width.toFixed(1)}×${r.height.toFixed(1)}`), MIN_TARGET);
      for (const id of LESSONS) {
        await openLesson(page, id);
        const hits = page.locator('[data-view="curve"] .handle-hit');
        expect(await hits.count(), id).toBeGreaterThan(0);
        expect(await small(hits), id).toEqual([]);
      }
      // Knots are draggable on the B-spline basis plot in its general mode.
      await openLesson(page, 'bspline');
      await page.locator('[data-option="general"]').check();
      const knots = page.locator('[data-view="blending"] .fn-mark-hit');
      await expect(knots.first()).toBeVisible();
      expect(await small(knots), 'knots').toEqual([]);
    });
  }

  test('a focused point shows a focus ring; the others do not', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'hermite');
    const ring = (id: string) => page.locator(`[data-view="curve"] .handle[data-id="${id}"] .handle-hit`).evaluate((hit) => ({ stroke: getComputedStyle(hit).stroke, width: parseFloat(getComputedStyle(hit).strokeWidth) }));
    expect((await ring('p0')).stroke).toBe('none');
    const [first] = await tabToHandles(page, 1);
    const focused = await ring(first!);
    expect(focused.stroke).not.toBe('none');
    expect(focused.width).toBeGreaterThanOrEqual(2);
    const other = (await handles(page).evaluateAll((nodes) => nodes.map((n) => (n as SVGElement).dataset.id!))).find((h) => h !== first)!;
    expect((await ring(other)).stroke).toBe('none');
  });
});

/** The t-slider's value on every animation frame for `ms` milliseconds, with the time it was seen. */
function watchT(page: Page, ms: number): Promise<{ at: number; t: number }[]> {
  return page.evaluate((duration) => new Promise<{ at: number; t: number }[]>((done) => {
    const seen: { at: number; t: number }[] = [];
    const start = performance.now();
    const frame = (now: number) => {
      seen.push({ at: now, t: Number(document.querySelector<HTMLInputElement>('[data-role="t-slider"]')!.value) });
      if (now - start < duration) requestAnimationFrame(frame);
      else done(seen);
    };
    requestAnimationFrame(frame);
  }), ms);
}

/** Runs of one value: how far t moved into each from the one before, and when it first showed. */
function runs(seen: { at: number; t: number }[]): { step: number; from: number }[] {
  return seen.flatMap(({ at, t }, i) => (i === 0 || t !== seen[i - 1]!.t ? [{ step: i === 0 ? 0 : t - seen[i - 1]!.t, from: at }] : []));
}

const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)]!;

/** After Pause, a frame already asked for may still land: let it, then t must stay put. */
async function expectStill(page: Page) {
  await page.waitForTimeout(100);
  expect(new Set((await watchT(page, 700)).map((s) => s.t)).size).toBe(1);
}

test.describe('playing t', () => {
  test('glides, and Pause stops it where it is', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'hermite');
    const play = page.locator('[data-view="curve"] [data-role="play"]');
    await play.click();
    await expect(play).toHaveAttribute('aria-pressed', 'true');
    await expect(play).toHaveText('Pause');
    // Forward moves (a wrap from the end back to 0 left out), each as small as a frame is short.
    const moves = runs(await watchT(page, 1500)).slice(1).map((r) => r.step).filter((step) => step > 0);
    expect(moves.length).toBeGreaterThanOrEqual(3);
    expect(median(moves)).toBeLessThan(0.05);
    await play.click();
    await expect(play).toHaveAttribute('aria-pressed', 'false');
    await expect(play).toHaveText('Play');
    await expectStill(page);
  });

  test.describe('with reduced motion', () => {
    test.use({ reducedMotion: 'reduce' });

    test('jumps in tenths, each shown for half a second, instead of gliding; and pauses', async ({ page, errors }) => {
      void errors;
      await openLesson(page, 'hermite');
      const play = page.locator('[data-view="curve"] [data-role="play"]');
      const marker = page.locator('[data-role="t-marker"]');
      const markerAt = async () => {
        const box = (await marker.boundingBox())!;
        return `${box.x + box.width / 2},${box.y + box.height / 2}`;
      };
      const before = await markerAt();
      await play.click();
      const shown = runs(await watchT(page, 2600));
      // Every jump is a tenth (a wrap from the end back to 0 aside), and each value stays about half a second.
      expect(shown.length).toBeGreaterThanOrEqual(4);
      for (const run of shown.slice(1)) if (run.step > 0) expect(run.step).toBeCloseTo(0.1, 6);
      for (let i = 2; i < shown.length; i++) expect(shown[i]!.from - shown[i - 1]!.from).toBeGreaterThan(450);
      expect(await markerAt()).not.toBe(before);
      await play.click();
      await expect(play).toHaveAttribute('aria-pressed', 'false');
      await expectStill(page);
    });
  });
});
