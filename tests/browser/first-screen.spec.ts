import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import type { Browser, Page } from '@playwright/test';
import { expect, katexMarkup, openLesson, routesListed, test } from './fixtures';

/**
 * The lessons' page carries KaTeX's HTML for every lesson's first screen (vite.config.ts,
 * prerenderedFormulas) and loads KaTeX's script after that screen is shown.
 */

const katexSource = readFileSync(createRequire(import.meta.url).resolve('katex/dist/katex.min.js'), 'utf8');

interface FirstScreen {
  /** Whether KaTeX's script had been asked for: a formula of the first screen waited for it. */
  katexRequested: boolean;
  katexLoaded: boolean;
  /** Each formula typeset by then (those of the first screen): its TeX and its HTML. */
  formulas: { tex: string; html: string }[];
}

/**
 * Opens lesson `id` in a new browser context and reads its first frame with a draggable point.
 * With `throughKatex`, KaTeX is there before the page's script, and the page's blocks are taken
 * out once it is parsed (before its scripts run): every formula is typeset by KaTeX's render.
 * Its HTML is then normalised in `page` (katexMarkup).
 */
async function firstScreen(browser: Browser, page: Page, id: string, { width = 1280, height = 720, throughKatex = false } = {}): Promise<FirstScreen> {
  const context = await browser.newContext({ baseURL: test.info().project.use.baseURL, viewport: { width, height } });
  const opened = await context.newPage();
  const errors: string[] = [];
  opened.on('pageerror', (e) => errors.push(e.message));
  opened.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  if (throughKatex) await opened.addInitScript({ content: katexSource });
  await opened.addInitScript((withoutBlocks: boolean) => {
    if (withoutBlocks) {
      document.addEventListener('readystatechange', () => {
        for (const block of document.querySelectorAll('script[data-formulas-of]')) block.remove();
      });
    }
    const observer = new MutationObserver(() => {
      if (!document.querySelector('[data-view="curve"] .handle')) return;
      observer.disconnect();
      requestAnimationFrame(() => {
        (window as unknown as { firstScreen: FirstScreen }).firstScreen = {
          katexRequested: document.querySelector('script[src*="katex-"]') !== null,
          katexLoaded: 'katex' in window,
          formulas: [...document.querySelectorAll<HTMLElement>('[data-view] [data-tex]')].map((f) => ({ tex: f.dataset.tex!, html: f.innerHTML })),
        };
      });
    });
    observer.observe(document, { childList: true, subtree: true });
  }, throughKatex);
  await opened.goto(`./#/${id}`);
  const first = (await (await opened.waitForFunction(() => (window as unknown as { firstScreen?: FirstScreen }).firstScreen)).jsonValue()) as FirstScreen;
  // KaTeX follows, for the formulas below the screen and those that change.
  await opened.waitForFunction(() => typeof (window as unknown as { katex?: { render?: unknown } }).katex?.render === 'function');
  await context.close();
  expect(errors, `${id}: console errors and uncaught exceptions`).toEqual([]);
  const formulas = await Promise.all(first.formulas.map(async (f) => ({ tex: f.tex, html: await page.evaluate(katexMarkup, f.html) })));
  return { ...first, formulas };
}

test('every lesson’s first screen is typeset before KaTeX loads, at laptop, projector and phone sizes', async ({ browser, page, errors }) => {
  void errors;
  test.setTimeout(120_000);
  const ids = await routesListed(page);
  expect(ids.length).toBeGreaterThanOrEqual(10);
  let formulas = 0;
  for (const [width, height] of [[1280, 800], [1920, 1080], [390, 844]] as const) {
    for (const id of ids) {
      const first = await firstScreen(browser, page, id, { width, height });
      const at = `${id} at ${width}×${height}`;
      expect(first.katexRequested, `${at}: a formula of its first screen waited for KaTeX (run npm run formulas)`).toBe(false);
      expect(first.katexLoaded, `${at}: KaTeX ran before the first screen`).toBe(false);
      formulas += first.formulas.length;
    }
  }
  // The lessons with maths on their first screen have it there (Hermite's constraints, Bézier's matrix…).
  expect(formulas).toBeGreaterThan(30);
});

test('a formula that came with the page is KaTeX’s own output, node for node', async ({ browser, page, errors }) => {
  void errors;
  await page.goto('./');
  for (const id of ['lagrange', 'hermite', 'continuity', 'catmull-rom', 'bezier', 'bspline']) {
    const prerendered = await firstScreen(browser, page, id, { width: 1920, height: 1080 });
    const typeset = await firstScreen(browser, page, id, { width: 1920, height: 1080, throughKatex: true });
    expect(prerendered.katexLoaded).toBe(false);
    expect(typeset.katexLoaded).toBe(true);
    expect(prerendered.formulas.length, id).toBeGreaterThan(0);
    expect(prerendered.formulas, id).toEqual(typeset.formulas);
  }
});

test('KaTeX loads once, after the first screen, from the script the page names', async ({ page, request, errors }) => {
  void errors;
  const requested: string[] = [];
  page.on('request', (r) => requested.push(r.url().split('/').pop()!));
  await openLesson(page, 'hermite');
  await page.waitForFunction(() => typeof (window as unknown as { katex?: { render?: unknown } }).katex?.render === 'function');
  const own = await page.evaluate(() => [...document.querySelectorAll<HTMLScriptElement>('script[src]')].map((s) => ({ src: s.getAttribute('src')!, defer: s.defer, katex: s.dataset.katex })));
  // The page's own deferred script names KaTeX's, which the app added once it was wanted.
  expect(own).toHaveLength(2);
  expect(own[0]!.defer).toBe(true);
  expect(own[0]!.katex).toMatch(/^\.\/assets\/katex-[0-9a-f]{8}\.js$/);
  expect(own[1]!.src).toBe(own[0]!.katex);
  expect(requested.filter((f) => f.startsWith('katex-'))).toHaveLength(1);
  // The page's own script carries no copy of KaTeX.
  expect(await (await request.get(new URL(own[0]!.src, page.url()).href)).text()).not.toContain('KaTeX parse error');
  // The formulas follow a change: a point moved by a key changes the coefficients' TeX.
  const coefficients = page.locator('[data-view="coefficients"] div.tex').first();
  const before = await coefficients.getAttribute('data-tex');
  const handle = page.locator('[data-view="curve"] .handle').first();
  await handle.focus();
  await page.keyboard.press('ArrowRight');
  await expect(coefficients).not.toHaveAttribute('data-tex', before!);
  await expect(coefficients.locator('.katex')).toBeVisible();
});

test('a lesson whose KaTeX script fails to load still shows its first screen, and says what is missing', async ({ page, errors }) => {
  await page.route(/katex-[0-9a-f]{8}\.js$/, (route) => route.abort());
  await page.goto('./#/hermite');
  await expect(page.locator('.lesson-status[role="alert"]')).toContainText('The typesetting script did not load');
  const onScreen = await page.evaluate(() =>
    [...document.querySelectorAll('[data-view] div.tex')].filter((f) => f.getBoundingClientRect().top < innerHeight).map((f) => f.querySelector('.katex-html') !== null),
  );
  expect(onScreen.length).toBeGreaterThan(0);
  expect(onScreen.every(Boolean)).toBe(true);
  // The browser's own report of the refused request is the only error.
  expect(errors.splice(0)).toEqual([expect.stringMatching(/Failed to load resource/)]);
});
