// The continuity exercise's figure stays readable for any typed value: labels never cover each
// other or a point, stay inside the figure, and a value off the window's scale is named on its
// label while the given segment keeps its size.
import type { Locator, Page } from '@playwright/test';
import { expect, test } from './fixtures';

const FIELDS = ['P₂(0), x', 'P₂(0), y', 'P₂′(0), x', 'P₂′(0), y'];

async function openContinuity(page: Page): Promise<Locator> {
  await page.goto('./');
  await page.evaluate(() => localStorage.clear());
  await page.goto('./#/exercises/continuity');
  const part = page.locator('[data-part="c1"]');
  await expect(part.locator('.jv-svg')).toBeVisible();
  return part;
}

async function type(part: Locator, values: readonly string[]): Promise<void> {
  for (const [i, value] of values.entries()) await part.locator(`input[aria-label="${FIELDS[i]}"]`).fill(value);
}

interface FigureReport {
  labels: string[];
  problems: string[];
  /** Screen distance between the given points P₁(0) and P₁(1). */
  given: number;
}

/** Every drawn label's box against the figure, the other labels, and every point and handle. */
function report(svg: Locator): Promise<FigureReport> {
  return svg.evaluate((plot) => {
    const box = (e: Element) => e.getBoundingClientRect();
    const labels = [...plot.querySelectorAll('text.jv-label, text.handle-label')].filter((t) => box(t).width > 0);
    const points = [...plot.querySelectorAll('.handle-dot, .jv-mark circle')];
    const name = (e: Element) => e.textContent || (e.closest('[data-id]') as HTMLElement | null)?.dataset.id || (e.closest('[data-mark]') as HTMLElement).dataset.mark!;
    const meets = (a: DOMRect, b: DOMRect) => a.left < b.right - 0.5 && b.left < a.right - 0.5 && a.top < b.bottom - 0.5 && b.top < a.bottom - 0.5;
    const figure = box(plot);
    const problems: string[] = [];
    labels.forEach((label, i) => {
      const a = box(label);
      if (a.left < figure.left - 0.5 || a.right > figure.right + 0.5 || a.top < figure.top - 0.5 || a.bottom > figure.bottom + 0.5) problems.push(`${name(label)} sticks out of the figure`);
      if (/NaN|Infinity/.test(label.textContent!)) problems.push(`${name(label)} shows a non-number`);
      for (const other of labels.slice(i + 1)) if (meets(a, box(other))) problems.push(`${name(label)} covers ${name(other)}`);
      for (const point of points) if (meets(a, box(point))) problems.push(`${name(label)} covers the point ${name(point)}`);
    });
    const centre = (id: string) => {
      const b = box(plot.querySelector(`[data-mark="${id}"] circle`)!);
      return [b.left + b.width / 2, b.top + b.height / 2];
    };
    const [p, q] = [centre('p1-0'), centre('p1-1')];
    return { labels: labels.map((l) => l.textContent!), problems, given: Math.hypot(p[0]! - q[0]!, p[1]! - q[1]!) };
  });
}

/** Huge, tiny and mixed-sign values a student may type, with what the off-scale labels must say. */
const CASES: { values: string[]; says: string[] }[] = [
  { values: ['2', '2', '1e6', '0'], says: ['P₂′(0) = (1.00e6, 0)'] },
  { values: ['-250000', '2', '1/3', '1e6'], says: ['P₂(0) = (-250000, 2)', 'P₂′(0) = (0.3333, 1.00e6)'] },
  { values: ['-1e6', '-1e6', '-1e6', '1e6'], says: ['P₂(0) = (-1.00e6, -1.00e6)', 'P₂′(0) = (-1.00e6, 1.00e6)'] },
  { values: ['40', '2', '1', '0'], says: ['P₂(0) = (40, 2)'] },
  { values: ['2', '2', '1e400', '-1e400'], says: ['P₂′(0) = (1.00e400, -1.00e400)'] },
  { values: ['1e-6', '1e-6', '1e-6', '0'], says: [] },
  { values: ['2.5', '2', '1/2', '0'], says: [] },
];

for (const viewport of [{ width: 1280, height: 800 }, { width: 390, height: 844 }]) {
  test(`the continuity figure stays readable for huge, tiny and mixed typed values (${viewport.width} px)`, async ({ page, errors }) => {
    void errors;
    await page.setViewportSize(viewport);
    const part = await openContinuity(page);
    const svg = part.locator('.jv-svg');
    await svg.scrollIntoViewIfNeeded();
    const before = await report(svg);
    expect(before.problems).toEqual([]);
    for (const { values, says } of CASES) {
      await type(part, values);
      const now = await report(svg);
      expect(now.problems, values.join(', ')).toEqual([]);
      for (const text of says) expect(now.labels, values.join(', ')).toContain(text);
      // The window keeps the given segment at a readable size (it is one unit long here).
      expect(now.given, values.join(', ')).toBeGreaterThan(before.given / 3);
    }
  });
}

test('the tip of a tangent drawn from an off-scale P₂(0) is dragged as drawn, and the fields follow', async ({ page, errors }) => {
  void errors;
  const part = await openContinuity(page);
  await type(part, ['-250000', '2', '1/3', '1e6']);
  const tip = part.locator('.handle[data-id="tangent"]');
  await expect(tip.locator('.handle-label')).toHaveText('P₂′(0) = (0.3333, 1.00e6)');
  const target = part.locator('[data-mark="p1-0"] circle');
  await tip.locator('.handle-dot').dragTo(target);
  const to = (await target.boundingBox())!;
  // P₂(0) stays where it was typed; the tangent is the arrow as drawn, from the rim to the pointer.
  await expect(part.locator(`input[aria-label="${FIELDS[0]}"]`)).toHaveValue('-250000');
  const x = Number(await part.locator(`input[aria-label="${FIELDS[2]}"]`).inputValue());
  expect(x).toBeGreaterThan(1);
  expect(x).toBeLessThan(10);
  await expect(part.locator(`input[aria-label="${FIELDS[3]}"]`)).toHaveValue('0');
  await expect(tip.locator('.handle-label')).toHaveText('P₂′(0)');
  const dot = (await tip.locator('.handle-dot').boundingBox())!;
  expect(Math.abs(dot.x + dot.width / 2 - (to.x + to.width / 2))).toBeLessThan(20);
  expect((await report(part.locator('.jv-svg'))).problems).toEqual([]);
});
