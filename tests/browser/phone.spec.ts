import type { Page } from '@playwright/test';
import { expect, openLesson, routesListed, test } from './fixtures';

/**
 * On a phone every formula, matrix and table a lesson or an exercise shows fits its panel: a
 * display formula breaks after a relation (styles.css, .tex .katex-display), the maths scales
 * with the screen, and the facts table stacks its rows. Nothing is left past the edge, where a
 * student would not know to scroll.
 */

const PHONES = [
  { width: 390, height: 844 },
  { width: 360, height: 740 },
  { width: 320, height: 640 },
];

/** What runs past its panel's edge on the page as shown: formulas, tables and the page itself. */
function overflowing(page: Page): Promise<string[]> {
  return page.evaluate(() => {
    const shown = (e: Element) => (e as HTMLElement).offsetParent !== null && !e.closest('.visually-hidden');
    const where = (e: Element) => e.closest('[data-view]')?.getAttribute('data-view') ?? e.closest('[data-role]')?.getAttribute('data-role') ?? 'page';
    const found: string[] = [];
    if (document.documentElement.scrollWidth > innerWidth) found.push(`the page: ${document.documentElement.scrollWidth} px wide in ${innerWidth}`);
    for (const tex of document.querySelectorAll('.tex')) {
      if (shown(tex) && tex.scrollWidth > tex.clientWidth + 1) {
        const source = tex.querySelector('annotation')?.textContent ?? '';
        found.push(`${where(tex)}: a formula ${tex.scrollWidth} px wide in ${tex.clientWidth}: ${source.slice(0, 60)}`);
      }
    }
    for (const table of document.querySelectorAll('table')) {
      const box = table.closest('.panel, .tex');
      if (!box || !shown(table)) continue;
      const right = box.getBoundingClientRect().right - parseFloat(getComputedStyle(box).paddingRight);
      const over = table.getBoundingClientRect().right - right;
      if (over > 1) found.push(`${where(table)}: a table ${Math.round(over)} px past its panel`);
    }
    return found;
  });
}

for (const size of PHONES) {
  test.describe(`at ${size.width}×${size.height}`, () => {
    test.use({ viewport: size });

    test('every lesson shows all its maths and tables inside their panels', async ({ page }) => {
      const found: string[] = [];
      for (const id of await routesListed(page)) {
        await openLesson(page, id);
        found.push(...(await overflowing(page)).map((f) => `${id} — ${f}`));
      }
      expect(found).toEqual([]);
    });

    test('Lagrange with six points, the most it builds step by step, shows all its maths inside its panels', async ({ page }) => {
      await openLesson(page, 'lagrange');
      for (let i = 0; i < 3; i++) await page.getByRole('button', { name: 'Add a point' }).click();
      await expect(page.locator('[data-view="equations"] .tex').filter({ hasText: 't5' })).not.toHaveCount(0);
      await expect(page.locator('[aria-busy]')).toHaveCount(0);
      expect(await overflowing(page)).toEqual([]);
    });

    test('every exercise shows its question and answer fields inside the screen', async ({ page }) => {
      const found: string[] = [];
      for (const route of (await routesListed(page, 'exercises')).filter((r) => r.startsWith('exercises/'))) {
        await page.goto(`./#/${route}`);
        await expect(page.locator('[data-role="given"]')).toBeVisible();
        await expect(page.locator('[aria-busy]')).toHaveCount(0);
        found.push(...(await overflowing(page)).map((f) => `${route} — ${f}`));
      }
      expect(found).toEqual([]);
    });
  });
}

/** The left edge of each unbreakable piece of a formula: a piece left of the one before it starts a new line. */
const pieceLefts = (page: Page, view: string) =>
  page.locator(`[data-view="${view}"] .tex`).first().evaluate((tex) => [...tex.querySelectorAll('.katex-html > .katex-base')].map((b) => b.getBoundingClientRect().left));
const lineCount = (lefts: number[]) => 1 + lefts.filter((x, i) => i > 0 && x < lefts[i - 1]!).length;

test('the basis matrix and M G share a line on a laptop and take a line each on a phone', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await openLesson(page, 'hermite');
  expect(lineCount(await pieceLefts(page, 'basis-matrix'))).toBe(1);
  await page.setViewportSize({ width: 360, height: 740 });
  await expect.poll(async () => lineCount(await pieceLefts(page, 'basis-matrix'))).toBe(2);
  const lines = await page.locator('[data-view="basis-matrix"] .tex').first().evaluate((tex) => {
    const bases = [...tex.querySelectorAll('.katex-html > .katex-base')] as HTMLElement[];
    const second = bases.findIndex((b, i) => i > 0 && b.getBoundingClientRect().left < bases[i - 1]!.getBoundingClientRect().left);
    // KaTeX puts zero-width spaces between pieces.
    const text = (from: number, to: number) => bases.slice(from, to).map((b) => b.textContent).join('').replace(/\u200b/g, '');
    return [text(0, second), text(second, bases.length)];
  });
  expect(lines[0]).toMatch(/^M=C−1R=/);
  expect(lines[1]).toMatch(/^abcd=M/);
});

test('on a phone the facts table shows each row as a card, every cell under its column’s name', async ({ page }) => {
  await page.setViewportSize({ width: 390, height: 844 });
  await openLesson(page, 'representations');
  const table = page.locator('[data-view="notes"] table.facts');
  // Still a table to a screen reader, with its headers.
  await expect(table.getByRole('columnheader', { name: 'Parametric' })).toHaveCount(1);
  await expect(table.getByRole('rowheader', { name: 'Efficiency' })).toHaveCount(1);
  const row = table.locator('tbody tr').first();
  await expect(row.getByRole('cell').last()).toHaveAccessibleName(/^Parametric: /);
  const boxes = await row.locator('th, td').evaluateAll((cells) => cells.map((c) => c.getBoundingClientRect()).map((r) => ({ top: r.top, bottom: r.bottom, left: r.left })));
  for (let i = 1; i < boxes.length; i++) {
    expect(boxes[i]!.top).toBeGreaterThanOrEqual(boxes[i - 1]!.bottom - 1);
    expect(Math.abs(boxes[i]!.left - boxes[0]!.left)).toBeLessThan(2);
  }
  await page.setViewportSize({ width: 1280, height: 800 });
  await expect(row.getByRole('cell').last()).not.toHaveAccessibleName(/^Parametric: /);
});

test('on a phone the top bar takes two rows, down to 320 px; the arrows show no title yet keep their names', async ({ page }) => {
  await page.setViewportSize({ width: 360, height: 740 });
  await openLesson(page, 'hermite');
  const rows = () => page.locator('.topbar').evaluate((bar) => new Set([...bar.querySelectorAll(':scope > a, :scope > details > summary, :scope > .pager > a, :scope > .pager > button')].filter((n) => n.getClientRects().length).map((n) => { const r = n.getBoundingClientRect(); return Math.round((r.top + r.bottom) / 2); })).size);
  expect(await rows()).toBe(2);
  await page.setViewportSize({ width: 320, height: 640 });
  expect(await rows()).toBe(2);
  await page.setViewportSize({ width: 360, height: 740 });
  const previous = page.getByRole('link', { name: '← Lagrange interpolation' });
  await expect(previous).toHaveText('←Lagrange interpolation');
  expect((await previous.boundingBox())!.width).toBeLessThan(48);
  await expect(page.getByRole('button', { name: 'Present (P)' })).toBeVisible();
  await page.setViewportSize({ width: 1280, height: 800 });
  expect((await previous.boundingBox())!.width).toBeGreaterThan(150);
});
