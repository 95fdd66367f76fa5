import { expect, openLesson, routesListed, test } from './fixtures';

/**
 * On a laptop or a projector the curve stays on screen while the page scrolls (styles.css,
 * .panel-curve), so the maths beside it can be read while a point is dragged. A panel that
 * scrolled under it would be hidden: the curve has its column to itself.
 */

const SIZES = [
  { width: 1280, height: 800 },
  { width: 1920, height: 1080 },
];

for (const size of SIZES) {
  test(`at ${size.width}×${size.height}, scrolled anywhere, the curve covers no other panel of any lesson`, async ({ page, errors }) => {
    await page.setViewportSize(size);
    const covered: string[] = [];
    for (const id of await routesListed(page)) {
      await openLesson(page, id);
      const end = await page.evaluate(() => document.documentElement.scrollHeight - innerHeight);
      expect(end, `${id}: the page scrolls`).toBeGreaterThan(0);
      for (let y = 0; y < end + size.height / 3; y += size.height / 3) {
        await page.evaluate((top) => scrollTo(0, top), Math.min(y, end));
        covered.push(
          ...(await page.evaluate(() => {
            const curve = document.querySelector('.views-grid > [data-view="curve"]')!.getBoundingClientRect();
            return [...document.querySelectorAll<HTMLElement>('.views-grid > .panel:not([data-view="curve"])')].flatMap((panel) => {
              const box = panel.getBoundingClientRect();
              const width = Math.min(curve.right, box.right) - Math.max(curve.left, box.left);
              const height = Math.min(curve.bottom, box.bottom, innerHeight) - Math.max(curve.top, box.top, 0);
              return width > 0 && height > 0 ? [`${panel.dataset.view ?? panel.dataset.role} at scroll ${scrollY}: ${Math.round(width)}×${Math.round(height)} px`] : [];
            });
          })).map((c) => `${id}: ${c}`),
        );
      }
    }
    expect(covered).toEqual([]);
  });
}
