import { expect, openLesson, pressHandle, tableText, test } from './fixtures';

test('the built app renders its table of contents with no console error', async ({ page, errors }) => {
  void errors;
  await page.goto('./');
  await expect(page.getByRole('navigation', { name: 'Lessons' }).first()).toBeVisible();
  await expect(page.locator('h1')).toHaveText('Parametric cubic curves, live');
});

test('an unknown lesson says so and offers the list', async ({ page, errors }) => {
  void errors;
  await page.goto('./#/no-such-lesson');
  await expect(page.locator('main')).toContainText('There is no lesson called');
});

test('the built site works from file:// (a course can hand it out as a folder)', async ({ page, errors }) => {
  void errors;
  const { pathToFileURL } = await import('node:url');
  const { resolve } = await import('node:path');
  const dist = process.env.DIST ?? 'dist';
  await page.goto(`${pathToFileURL(resolve(dist, 'index.html')).href}#/hermite`);
  await expect(page.locator('[data-view="coefficients"] td[data-axis="x"][data-coef="b"]')).toHaveAttribute('data-value', '-5');
  await page.goto(`${pathToFileURL(resolve(dist, 'embed.html')).href}#/bezier?views=curve`);
  await expect(page.locator('[data-view="curve"] .handle')).toHaveCount(4);
  // An embed that typesets loads KaTeX's script from the folder too.
  await page.goto(`${pathToFileURL(resolve(dist, 'embed.html')).href}#/bezier?views=coefficients`);
  await page.reload();
  await expect(page.locator('[data-view="coefficients"] .katex').first()).toBeVisible();
});

test('an embed loads KaTeX when one of its views typesets, and a lone curve, plot or notes loads none', async ({ page, request, errors }) => {
  void errors;
  const requested: string[] = [];
  page.on('request', (r) => requested.push(r.url().split('/').pop()!));
  await page.goto('./embed.html#/bezier?views=basis-matrix');
  await expect(page.locator('[data-view="basis-matrix"] .katex').first()).toBeVisible();
  const own = await page.evaluate(() => ({ src: document.scripts[0]!.getAttribute('src')!, katex: document.scripts[0]!.dataset.katex! }));
  expect(own.katex).toMatch(/^\.\/assets\/katex-[0-9a-f]{8}\.js$/);
  expect(await (await request.get(new URL(own.src, page.url()).href)).text()).not.toContain('KaTeX parse error');
  expect(requested.filter((f) => f.startsWith('katex-'))).toHaveLength(1);
  // Every lesson's views that show no formula, alone: no KaTeX, and the views work.
  const formulaFree: Record<string, string> = {
    drawing: 'curve,notes', representations: 'curve,notes', degree: 'curve,per-axis,notes', lagrange: 'curve,per-axis,notes', hermite: 'curve,per-axis',
    continuity: 'curve,notes', 'catmull-rom': 'curve,notes', bezier: 'curve,notes', bspline: 'curve,notes,per-axis', compare: 'curve,notes',
  };
  for (const [lesson, views] of Object.entries(formulaFree)) {
    requested.length = 0;
    await page.goto(`./embed.html#/${lesson}?views=${views}`);
    await page.reload();
    for (const view of views.split(',')) await expect(page.locator(`[data-view="${view}"]`)).toHaveCount(1);
    // It works: the arrow keys move a point.
    const handle = page.locator('[data-view="curve"] .handle').first();
    const before = await handle.getAttribute('aria-valuetext');
    await handle.focus();
    await page.keyboard.press('ArrowRight');
    await expect(handle).not.toHaveAttribute('aria-valuetext', before!);
    expect(await page.evaluate(() => 'katex' in window)).toBe(false);
    expect(requested.filter((f) => f.startsWith('katex-'))).toEqual([]);
  }
});

test('an embed whose KaTeX script fails to load says so, instead of showing empty maths', async ({ page, errors }) => {
  await page.route(/katex-[0-9a-f]{8}\.js$/, (route) => route.abort());
  await page.goto('./embed.html#/hermite?views=curve,coefficients');
  await expect(page.locator('.lesson-status')).toContainText('The typesetting script did not load');
  await expect(page.locator('[data-view]')).toHaveCount(0);
  // The browser's own report of the refused request is the only error.
  expect(errors.splice(0)).toEqual([expect.stringMatching(/Failed to load resource/)]);
});

test('the stylesheet comes inside each page: no stylesheet request, none written by a script, KaTeX’s faces found from the page', async ({ page, errors }) => {
  void errors;
  const requested: string[] = [];
  page.on('request', (r) => requested.push(r.url()));
  for (const path of ['./#/hermite', './embed.html#/bezier?views=basis-matrix']) {
    const html = await (await page.goto(path))!.text();
    await expect(page.locator('.katex').first()).toBeVisible();
    // One <style> in the page as it was sent, holding KaTeX's rules and ours.
    const styles = html.match(/<style>[\s\S]*?<\/style>/g) ?? [];
    expect(styles).toHaveLength(1);
    expect(styles[0]).toContain('.katex .vlist');
    expect(styles[0]).toContain('.views-grid');
    expect(await page.evaluate(() => document.querySelectorAll('style, link[rel="stylesheet"]').length)).toBe(1);
    // Its font URLs point into assets/ from the page: a face no first screen needs loads from there.
    expect(styles[0]).toMatch(/url\(\.\/assets\/KaTeX_Main-Bold-[\w-]+\.woff2\)/);
    expect(await page.evaluate(async () => (await document.fonts.load('700 20px KaTeX_Main', 'x')).map((f) => f.status))).toEqual(['loaded']);
  }
  expect(requested.filter((url) => /\.css(\?|$)/.test(url))).toEqual([]);
});

test('the fonts of the first formulas come with the script: no request for them, loaded before the first formula', async ({ page, errors }) => {
  void errors;
  const fonts: string[] = [];
  page.on('request', (r) => r.url().includes('KaTeX_') && fonts.push(r.url().split('/').pop()!));
  await page.goto('./#/hermite');
  await expect(page.locator('[data-view="equations"] .katex').first()).toBeVisible();
  const loaded = await page.evaluate(() => [...document.fonts].filter((f) => f.status === 'loaded').map((f) => `${f.family} ${f.style}`));
  expect(loaded).toEqual(expect.arrayContaining(['KaTeX_Main normal', 'KaTeX_Math italic']));
  // Lagrange's first screen has tall parentheses (the Size1 and Size2 fonts).
  await page.goto('./#/lagrange');
  await expect(page.locator('[data-view="equations"] .katex').first()).toBeVisible();
  await expect(page.locator('[data-view][aria-busy]')).toHaveCount(0);
  expect(fonts.filter((f) => /KaTeX_(Main-Regular|Math-Italic|Size1-Regular|Size2-Regular)/.test(f))).toEqual([]);
});

test('a KaTeX face not bundled with the script loads from its woff2, the only source the build keeps', async ({ page, errors }) => {
  void errors;
  const fonts: string[] = [];
  page.on('requestfinished', async (r) => r.url().includes('KaTeX_') && fonts.push(`${r.url().split('/').pop()} ${(await r.response())?.status()}`));
  await openLesson(page, 'hermite');
  // Bold letters (\mathbf) are set in KaTeX_Main Bold, which no first screen needs.
  const faces = await page.evaluate(async () => (await document.fonts.load('700 20px KaTeX_Main', 'x')).map((f) => `${f.family} ${f.weight} ${f.status}`));
  expect(faces).toEqual(['KaTeX_Main 700 loaded']);
  expect(fonts).toEqual([expect.stringMatching(/^KaTeX_Main-Bold-[\w-]+\.woff2 200$/)]);
  // Nor does the site carry the woff and ttf copies any more.
  const { readdirSync } = await import('node:fs');
  const assets = readdirSync(`${process.env.DIST ?? 'dist'}/assets`);
  expect(assets.filter((f) => /\.(woff|ttf)$/.test(f))).toEqual([]);
});

test('the address bar keeps its link during a drag and holds the new state once the pointer lifts', async ({ page, errors }) => {
  void errors;
  await openLesson(page, 'hermite');
  const before = page.url();
  const [x, y] = await pressHandle(page, 'p0');
  // Longer than the link's one-second throttle.
  for (let i = 1; i <= 15; i++) {
    await page.mouse.move(x + 4 * i, y - 3 * i);
    await page.waitForTimeout(100);
  }
  expect(page.url()).toBe(before);
  await page.mouse.up();
  await expect.poll(() => page.url(), { timeout: 5000 }).toContain('?s=');
  const dragged = await tableText(page);
  // The link opens the state the drag left.
  const link = page.url();
  const other = await page.context().newPage();
  await other.goto(link);
  await expect(other.locator('[data-lesson="hermite"]')).toBeVisible();
  expect(await tableText(other)).toEqual(dragged);
});

test("a drag leaves the lesson's controls alone, and a change from elsewhere still reaches them", async ({ page, errors }) => {
  void errors;
  // Counts every write to a select's value or a checkbox's state: each redraws the control.
  await page.addInitScript(() => {
    const w = window as unknown as { controlWrites: number };
    w.controlWrites = 0;
    for (const [proto, name] of [[HTMLSelectElement.prototype, 'value'], [HTMLInputElement.prototype, 'checked']] as const) {
      const own = Object.getOwnPropertyDescriptor(proto, name)!;
      Object.defineProperty(proto, name, { ...own, set(value: unknown) { w.controlWrites++; own.set!.call(this, value); } });
    }
  });
  await openLesson(page, 'bezier');
  const affine = page.locator('select[data-option="transform"]');
  const hull = page.locator('input[data-option="showHull"]');
  const writes = () => page.evaluate(() => (window as unknown as { controlWrites: number }).controlWrites);
  const before = await writes();
  const [x, y] = await pressHandle(page, 'p1');
  for (let i = 1; i <= 10; i++) await page.mouse.move(x + 5 * i, y + 3 * i);
  await page.mouse.up();
  expect(await writes()).toBe(before);
  await affine.selectOption({ index: 1 });
  await hull.uncheck();
  await page.getByRole('button', { name: 'Reset' }).click();
  await expect(affine).toHaveValue('none');
  await expect(hull).toBeChecked();
});
