import AxeBuilder from '@axe-core/playwright';
import type { Locator, Page } from '@playwright/test';
import { basisMatrix, cubicCoefficients, evalPoly } from '../../src/core';
import { formatNumber } from '../../src/app/format';
import { expect, openLesson, test } from './fixtures';

/** WCAG 2.2 AA as axe-core knows it; nothing is excluded. */
const WCAG_TAGS = ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa', 'wcag22aa'];
const LESSONS = ['drawing', 'representations', 'degree', 'lagrange', 'hermite', 'continuity', 'catmull-rom', 'bezier', 'bspline', 'compare'];
const SCHEMES = ['light', 'dark'] as const;
const SIZES = { desktop: { width: 1280, height: 800 }, phone: { width: 390, height: 844 } };
/** One axe pass over a page full of KaTeX takes seconds (tens on a busy machine); a poll retries until the page has settled. */
const AXE_TIMEOUT = 60_000;

/** axe's violations on the page (or inside `include`), one line per rule with the elements it names. */
async function violations(page: Page, include?: string): Promise<string[]> {
  // Only violations are itemised (much faster on KaTeX pages). options() replaces the options, so it comes before withTags().
  let builder = new AxeBuilder({ page }).options({ resultTypes: ['violations'] }).withTags(WCAG_TAGS);
  if (include) builder = builder.include(include);
  const result = await builder.analyze();
  return result.violations.map((v) => `${v.id}: ${v.nodes.map((n) => `${n.target.join(' ')} (${n.failureSummary?.split('\n')[1]?.trim()})`).join('; ')}`);
}

/** Lessons typeset their maths in the frame after mounting; axe should see the finished page. */
async function settled(page: Page): Promise<void> {
  await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
}

/**
 * Non-text contrast (WCAG 1.4.11), which axe does not measure: every curve, point, marker and
 * plotted function against the background it is drawn on, its opacity included. Returns the
 * marks below 3:1.
 */
async function lowContrastGraphics(page: Page): Promise<string[]> {
  return page.evaluate(() => {
    const rgb = (css: string): number[] | null => {
      const m = /rgba?\(([\d.]+),\s*([\d.]+),\s*([\d.]+)(?:,\s*([\d.]+))?\)/.exec(css);
      return m ? [Number(m[1]), Number(m[2]), Number(m[3]), m[4] === undefined ? 1 : Number(m[4])] : null;
    };
    const luminance = (c: number[]) => {
      const [r, g, b] = c.slice(0, 3).map((v) => (v / 255 <= 0.03928 ? v / 255 / 12.92 : ((v / 255 + 0.055) / 1.055) ** 2.4));
      return 0.2126 * r! + 0.7152 * g! + 0.0722 * b!;
    };
    const ratio = (a: number[], b: number[]) => {
      const [hi, lo] = [luminance(a), luminance(b)].sort((x, y) => y - x);
      return (hi! + 0.05) / (lo! + 0.05);
    };
    /** The opaque colour behind an element: the first ancestor with a background, over white. */
    const backdrop = (node: Element): number[] => {
      for (let n: Element | null = node; n; n = n.parentElement ?? ((n.getRootNode() as ShadowRoot).host ?? null)) {
        const c = rgb(getComputedStyle(n).backgroundColor);
        if (c && c[3]! > 0) return c;
      }
      return [255, 255, 255, 1];
    };
    const opacity = (node: Element) => {
      let o = 1;
      for (let n: Element | null = node; n && !(n instanceof HTMLElement); n = n.parentElement) o *= Number(getComputedStyle(n).opacity);
      return o;
    };
    const failures: string[] = [];
    const marks = '.shape, .overlay, .axis-lines, .handle-dot, .handle-stem, .marker-dot, .marker-tangent, .fn-line, .fn-dot, .fn-cursor, .fn-mark-dot, .legend-swatch path';
    for (const node of document.querySelectorAll<SVGGraphicsElement>(marks)) {
      if (node.getBoundingClientRect().width === 0 && node.getBoundingClientRect().height === 0) continue;
      const style = getComputedStyle(node);
      if (style.visibility === 'hidden' || node.closest('[hidden]')) continue;
      // A dot is seen by its fill; a line by its stroke.
      const paint = /dot/.test(node.getAttribute('class') ?? '') ? { color: style.fill, alpha: Number(style.fillOpacity) } : { color: style.stroke, alpha: Number(style.strokeOpacity) };
      const colour = rgb(paint.color);
      if (!colour) continue;
      const back = backdrop(node.ownerSVGElement ?? node);
      const alpha = colour[3]! * paint.alpha * opacity(node);
      const seen = colour.slice(0, 3).map((v, i) => v * alpha + back[i]! * (1 - alpha));
      const r = ratio(seen, back);
      if (r < 3) failures.push(`${node.tagName}.${node.getAttribute('class')}${node.dataset.shape ? `[${node.dataset.shape}]` : ''}: ${r.toFixed(2)}`);
    }
    return failures;
  });
}

for (const colorScheme of SCHEMES) {
  test.describe(`accessibility, ${colorScheme} scheme`, () => {
    test.use({ colorScheme });
    test.describe.configure({ timeout: 180_000 });

    for (const [size, viewport] of Object.entries(SIZES)) {
      test(`the table of contents has no WCAG 2.2 AA violations (${size})`, async ({ page, errors }) => {
        void errors;
        await page.setViewportSize(viewport);
        await page.goto('./#/');
        await expect(page.locator('main nav a').first()).toBeVisible();
        await expect.poll(() => violations(page), { timeout: AXE_TIMEOUT }).toEqual([]);
      });
      for (const id of LESSONS) {
        test(`${id} has no WCAG 2.2 AA violations (${size})`, async ({ page, errors }) => {
          void errors;
          await page.setViewportSize(viewport);
          await openLesson(page, id);
          await settled(page);
          await expect.poll(() => violations(page), { timeout: AXE_TIMEOUT }).toEqual([]);
        });
      }
    }

    test('the contents list exactly the lessons checked here', async ({ page, errors }) => {
      void errors;
      await page.goto('./#/');
      const listed = await page.locator('main nav a').evaluateAll((links) => links.map((a) => a.getAttribute('href')!.replace('#/', '')));
      expect(listed).toEqual(LESSONS);
    });

    test('curves, points, markers and plotted functions keep 3:1 against their backgrounds', async ({ page, errors }) => {
      void errors;
      for (const id of LESSONS) {
        await openLesson(page, id);
        await settled(page);
        expect(await lowContrastGraphics(page), id).toEqual([]);
      }
      // Views only some options show: the implicit grid, B-spline reach highlights and knots, Bézier's hull.
      await openLesson(page, 'representations');
      await page.locator('[data-option="form"]').selectOption('implicit');
      await expect(page.locator('.overlay-grid-cells')).toHaveCount(1);
      expect(await lowContrastGraphics(page), 'representations, implicit').toEqual([]);
      await openLesson(page, 'bspline');
      await page.locator('[data-option="general"]').check();
      await page.locator('[data-option="influence"]').selectOption({ index: 1 });
      await expect(page.locator('.shape-highlight').first()).toBeVisible();
      await expect(page.locator('.fn-mark').first()).toBeVisible();
      expect(await lowContrastGraphics(page), 'bspline, general').toEqual([]);
    });

    for (const step of [1, 2, 3, 4, 7]) {
      test(`presentation step ${step} has no violations`, async ({ page, errors }) => {
        void errors;
        await openLesson(page, 'hermite');
        await page.goto(`./#/hermite/${step}`);
        await expect(page.locator('[data-role="step"]')).toContainText(`${step} / 7`);
        await settled(page);
        await expect.poll(() => violations(page), { timeout: AXE_TIMEOUT }).toEqual([]);
      });
    }

    for (const [key, layer] of [['o', 'overview'], ['?', 'help']]) {
      test(`the presentation ${layer} layer has no violations`, async ({ page, errors }) => {
        void errors;
        await openLesson(page, 'hermite');
        await page.goto('./#/hermite/2');
        await page.keyboard.press(key!);
        await expect(page.locator(`[data-role="layer-${layer}"]`)).toBeVisible();
        await expect.poll(() => violations(page), { timeout: AXE_TIMEOUT }).toEqual([]);
      });
    }

    test('maths too wide for a phone can be scrolled from the keyboard, and the tab stop goes when it fits', async ({ page, errors }) => {
      void errors;
      await page.setViewportSize(SIZES.phone);
      await openLesson(page, 'lagrange');
      // A point far out: fractions of nine digits in every aligned row, which no line break can narrow.
      const field = page.getByRole('textbox', { name: 'P0 (t = 0) x' });
      await field.fill('-987654.321');
      await field.press('Enter');
      const wide = page.locator('[data-view="equations"] .tex').last();
      await expect.poll(() => wide.evaluate((n) => n.scrollWidth > n.clientWidth)).toBe(true);
      await expect(wide).toHaveAttribute('tabindex', '0');
      await wide.focus();
      await page.keyboard.press('ArrowRight');
      await expect.poll(() => wide.evaluate((n) => n.scrollLeft)).toBeGreaterThan(0);
      await page.setViewportSize({ width: 1800, height: 900 });
      await expect.poll(() => wide.evaluate((n) => n.scrollWidth > n.clientWidth)).toBe(false);
      await expect(wide).not.toHaveAttribute('tabindex');
    });

    test('every overflowing region of every slide can take focus or holds something that can', async ({ page, errors }) => {
      void errors;
      await openLesson(page, 'hermite');
      for (let step = 1; step <= 7; step++) {
        await page.goto(`./#/hermite/${step}`);
        await expect(page.locator('[data-role="step"]')).toContainText(`${step} / 7`);
        await settled(page);
        const unreachable = () => page.locator('.panel, .tex, .derivation li').evaluateAll((boxes) =>
          boxes.filter((box) => {
            const s = getComputedStyle(box);
            const scrolls = (o: string) => o === 'auto' || o === 'scroll';
            const overflows = (scrolls(s.overflowX) && box.scrollWidth > box.clientWidth) || (scrolls(s.overflowY) && box.scrollHeight > box.clientHeight);
            const focusable = [...box.querySelectorAll('a[href], button, input, select, textarea, [tabindex]')].some((n) => n.getAttribute('tabindex') !== '-1' && n.getClientRects().length > 0);
            return overflows && box.getAttribute('tabindex') !== '0' && !focusable;
          }).map((box) => box.className));
        await expect.poll(unreachable, { message: `step ${step}` }).toEqual([]);
      }
    });

    test('Hermite in states its first screen does not show: highlight, selection, derivation, a refused value', async ({ page, errors }) => {
      void errors;
      await openLesson(page, 'hermite');
      await page.locator('[data-role="derive"]').click();
      await expect(page.locator('[data-role="derivation"] li').first()).toBeVisible();
      const field = page.getByRole('textbox', { name: 'P(1) y' });
      await field.fill('2..5');
      await field.press('Enter');
      await expect(page.locator('.field-error')).toBeVisible();
      // A click selects a point (the single-pointer way to move it); focusing one highlights its entries everywhere.
      await page.locator('[data-view="curve"] .handle[data-id="p0"] .handle-dot').click();
      await expect(page.locator('[data-view="curve"] .handle[data-id="p0"]')).toHaveClass(/selected/);
      await page.locator('[data-view="curve"] .handle[data-id="p1"]').focus();
      await expect(page.locator('[data-lesson="hermite"]')).toHaveAttribute('data-highlight', '1');
      // The selection ring is a graphic too.
      expect(await lowContrastGraphics(page), 'selection ring').toEqual([]);
      await expect.poll(() => violations(page), { timeout: AXE_TIMEOUT }).toEqual([]);
    });

    test('the B-spline lesson in its general mode, with knots to drag, has no violations', async ({ page, errors }) => {
      void errors;
      await openLesson(page, 'bspline');
      await page.locator('[data-option="general"]').check();
      await expect(page.locator('.fn-mark').first()).toBeVisible();
      await expect.poll(() => violations(page), { timeout: AXE_TIMEOUT }).toEqual([]);
    });

    for (const url of ['./embed.html#/hermite', './embed.html#/bezier?views=curve&theme=transparent']) {
      test(`the embed page ${url.slice('./embed.html'.length)} has no violations`, async ({ page, errors }) => {
        void errors;
        await page.goto(url);
        await expect(page.locator('[data-lesson]')).toBeVisible();
        await settled(page);
        await expect.poll(() => violations(page), { timeout: AXE_TIMEOUT }).toEqual([]);
      });
    }

    test('the custom element has no violations inside its region', async ({ page, errors }) => {
      void errors;
      await page.goto('./examples/element.html');
      await expect(page.locator('spline-lab [data-view="curve"]')).toBeVisible();
      await settled(page);
      // The example page's own styles are deliberately hostile (red text on white, below 4.5:1):
      // that is the host's doing, so only the element is held to WCAG here.
      await expect.poll(() => violations(page, 'spline-lab'), { timeout: AXE_TIMEOUT }).toEqual([]);
      // The host's `* { color: red !important }` reaches the element itself but stops at its container.
      const ink = await page.locator('spline-lab .coef-table th').first().evaluate((th) => getComputedStyle(th).color);
      expect(ink).not.toBe('rgb(255, 0, 0)');
    });
  });
}

/** The hidden table a plot reads out: its column heads and its rows of cells. */
async function readings(plot: Locator): Promise<{ head: string[]; rows: string[][] }> {
  const table = plot.locator('[data-role="plot-readings"]');
  return {
    head: await table.locator('thead th').allTextContents(),
    rows: await table.locator('tbody tr').evaluateAll((trs) => trs.map((tr) => [...tr.children].map((c) => c.textContent ?? ''))),
  };
}

test.describe('maths for screen readers', () => {
  test('formulas reach the accessibility tree as MathML, their letters plain rather than the italic code points they are drawn with', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'hermite');
    // A fresh typeset shows KaTeX's HTML at once; its MathML follows in the next tasks, the formula busy until then.
    await expect(page.locator('.tex[aria-busy]')).toHaveCount(0);
    const cdp = await page.context().newCDPSession(page);
    const { nodes } = (await cdp.send('Accessibility.getFullAXTree')) as { nodes: { nodeId: string; role?: { value: string }; name?: { value: string }; childIds?: string[] }[] };
    const byId = new Map(nodes.map((n) => [n.nodeId, n]));
    const textUnder = (id: string): string => {
      const node = byId.get(id);
      if (!node) return '';
      return node.role?.value === 'StaticText' ? (node.name?.value ?? '') : (node.childIds ?? []).map(textUnder).join('');
    };
    const identifiers = nodes.filter((n) => n.role?.value === 'MathMLIdentifier').map((n) => textUnder(n.nodeId));
    expect(nodes.filter((n) => n.role?.value === 'MathMLMath').length).toBeGreaterThan(5);
    expect(identifiers).toEqual(expect.arrayContaining(['X', 'Y', 'a', 'b', 'c', 'd', 't']));
    // Mathematical Alphanumeric Symbols (𝑋, 𝑎): what text-transform: math-auto draws a lone <mi> with.
    expect(identifiers.filter((text) => /[\u{1D400}-\u{1D7FF}]/u.test(text))).toEqual([]);
  });

  test('each formula gets the MathML of the TeX it shows once the page is still, and is busy until then', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'lagrange');
    const formulas = page.locator('[data-tex]');
    await expect(page.locator('[data-tex][aria-busy]')).toHaveCount(0);
    const check = () =>
      formulas.evaluateAll((els) =>
        els.map((el) => {
          const maths = el.querySelectorAll('.katex > .katex-mathml > math');
          return { tex: (el as HTMLElement).dataset.tex, maths: maths.length, annotation: maths[0]?.querySelector('annotation')?.textContent };
        }),
      );
    const all = await check();
    expect(all.length).toBeGreaterThan(5);
    expect(all).toEqual(all.map((f) => ({ tex: f.tex, maths: 1, annotation: f.tex })));
    // Moved, the formulas are patched or typeset again; once still, their MathML reads the new TeX.
    const handle = page.locator('[data-view="curve"] .handle').first();
    await handle.focus();
    for (let i = 0; i < 3; i++) await page.keyboard.press('Shift+ArrowUp');
    await expect(page.locator('[data-tex][aria-busy]')).toHaveCount(0);
    await expect.poll(async () => (await check()).filter((f) => f.annotation !== f.tex || f.maths !== 1)).toEqual([]);
    expect((await check()).map((f) => f.tex)).not.toEqual(all.map((f) => f.tex));
  });
});

test.describe('plots for those who cannot see them', () => {
  test('Hermite: the blending and per-axis plots read out their functions at t = 0, ½, 1, as the core computes them', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'hermite');
    const ts = [0, 0.5, 1];
    const blending = page.locator('[data-view="blending"]');
    const M = basisMatrix('hermite');
    const column = (j: number) => M.map((row) => row[j]!);
    expect(await readings(blending)).toEqual({
      head: ['t', 'P sub 1(t)', 'P sub 2(t)', 'P sub 3(t)', 'P sub 4(t)'],
      rows: ts.map((t) => [formatNumber(t), ...[0, 1, 2, 3].map((j) => formatNumber(evalPoly(column(j), t), 3))]),
    });
    await expect(blending.locator('svg.fn-plot')).toHaveAttribute('aria-label', /P sub 1\(t\), P sub 2\(t\), P sub 3\(t\), P sub 4\(t\) against t/);

    // The lecture's example: X(t) = 3t³ − 5t² + t + 3, Y(t) = t³ − t² + 2.
    const x = cubicCoefficients('hermite', [3, 2, 1, 0]);
    const y = cubicCoefficients('hermite', [2, 2, 0, 1]);
    const perAxis = page.locator('[data-view="per-axis"]');
    expect(await readings(perAxis)).toEqual({
      head: ['t', 'x(t)', 'y(t)'],
      rows: ts.map((t) => [formatNumber(t), formatNumber(evalPoly(x, t), 3), formatNumber(evalPoly(y, t), 3)]),
    });
    // A drag changes the curve, and the read-out follows.
    await page.locator('[data-view="curve"] .handle[data-id="p1"]').focus();
    await page.keyboard.press('Shift+ArrowUp');
    const moved = cubicCoefficients('hermite', [2, 3, 0, 1]);
    await expect.poll(async () => (await readings(perAxis)).rows.map((r) => r[2])).toEqual(ts.map((t) => formatNumber(evalPoly(moved, t), 3)));
  });

  test('a pointer drag leaves the per-axis read-out as it was, and writes it with the new values once the pointer lifts', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'degree');
    const perAxis = page.locator('[data-view="per-axis"]');
    const line = perAxis.locator('.fn-line').first();
    const before = { readings: await readings(perAxis), line: await line.getAttribute('points') };
    expect(before.line).toMatch(/^-?\d/);
    const handle = page.locator('[data-view="curve"] .handle[data-id="p0"]');
    await handle.scrollIntoViewIfNeeded();
    const box = (await handle.locator('.handle-dot').boundingBox())!;
    const [x0, y0] = [box.x + box.width / 2, box.y + box.height / 2];
    await page.mouse.move(x0, y0);
    await page.mouse.down();
    for (let i = 1; i <= 10; i++) await page.mouse.move(x0 + 6 * i, y0 - 9 * i);
    // The plot in sight follows the drag; its hidden read-out waits.
    await expect(line).not.toHaveAttribute('points', before.line!);
    expect(await readings(perAxis)).toEqual(before.readings);
    await page.mouse.up();
    const [x, y] = (await handle.getAttribute('aria-valuetext'))!.match(/-?\d+(\.\d+)?/g)!.slice(-2).map(Number);
    // At t = 0 the one polynomial is P0 itself.
    await expect.poll(async () => (await readings(perAxis)).rows[0]!.slice(1).map(Number)).toEqual([x, y]);
    expect((await readings(perAxis)).rows[0]).not.toEqual(before.readings.rows[0]);
  });

  for (const id of LESSONS) {
    test(`${id}: every plot has a text alternative naming what it shows`, async ({ page, errors }) => {
      void errors;
      await openLesson(page, id);
      // The curve: its title names every point with its coordinates.
      const title = await page.locator('[data-view="curve"] svg.curve-svg > title').textContent();
      for (const text of await page.locator('[data-view="curve"] .handle').evaluateAll((hs) => hs.map((h) => h.getAttribute('aria-valuetext')!))) {
        expect(title).toContain(text);
      }
      for (const view of ['blending', 'per-axis']) {
        const plot = page.locator(`[data-view="${view}"]:not([hidden])`);
        if ((await plot.count()) === 0) continue;
        const lines = await plot.locator('.fn-line').count();
        const { head, rows } = await readings(plot);
        expect(head, view).toHaveLength(lines + 1);
        expect(rows, view).toHaveLength(3);
        for (const row of rows) {
          expect(row).toHaveLength(lines + 1);
          expect(row.every((cell) => /^-?\d+(\.\d+)?(e-?\d+)?$/.test(cell)), row.join(' ')).toBe(true);
        }
      }
    });
  }

  test('blending functions and coordinates differ by dash pattern as well as colour', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'hermite');
    for (const view of ['blending', 'per-axis']) {
      const dashes = await page.locator(`[data-view="${view}"] .fn-line`).evaluateAll((lines) => lines.map((l) => getComputedStyle(l).strokeDasharray));
      expect(dashes.length, view).toBeGreaterThan(1);
      expect(new Set(dashes).size, `${view}: ${dashes.join(' | ')}`).toBe(dashes.length);
    }
  });
});
