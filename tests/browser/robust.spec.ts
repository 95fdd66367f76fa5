// Random, hostile and extreme input in the real page: nothing throws, nothing renders NaN or
// Infinity, nothing is inserted as HTML, the last good state stays. Cases come from seeded
// fast-check runs, so a failure reproduces.
import fc from 'fast-check';
import { cubicCoefficientsExact } from '../../src/core';
import { expect, openLesson, shownCoefficients, tablePoints, test } from './fixtures';
import { formatPoint } from '../../src/app/format';
import type { Page } from '@playwright/test';

const SEED = 1214;
const sample = <T>(arb: fc.Arbitrary<T>, n: number) => fc.sample(arb, { seed: SEED, numRuns: n });
const hostile = ['<img src=x onerror=alert(1)>', '"><svg onload=alert(1)>', 'NaN', 'Infinity', '1e400', '-1e999', '1/0', '0/0', '--1', '1..2', '', '   ', '\u0000', '①', '½', '1e-400', '9'.repeat(500)];

async function expectSane(page: Page) {
  const text = await page.locator('main').innerText();
  expect(text).not.toMatch(/\bNaN\b|Infinity/);
  // Every attribute a plot draws its geometry with.
  const geometry = await page.locator('svg :is(path, polyline, polygon, line, circle)').evaluateAll((nodes) =>
    nodes.map((n) => ['d', 'points', 'x1', 'y1', 'x2', 'y2', 'cx', 'cy'].map((name) => n.getAttribute(name) ?? '').join(' ')),
  );
  for (const drawn of geometry) expect(drawn).not.toMatch(/NaN|Infinity/);
  expect(await page.locator('main img, main script').count()).toBe(0);
}

test('fuzz: random and hostile text in every numeric field keeps the last good curve', async ({ page, errors }) => {
  void errors;
  await openLesson(page, 'hermite');
  const inputs = [...hostile, ...sample(fc.oneof(fc.string({ maxLength: 12 }), fc.double().map(String), fc.stringMatching(/^[-+0-9./e ]{1,8}$/)), 400)];
  const outcome = await page.evaluate((cases) => {
    const fields = [...document.querySelectorAll<HTMLInputElement>('[data-view="curve"] .coords input')];
    let accepted = 0;
    cases.forEach((value, i) => {
      const field = fields[i % fields.length]!;
      field.value = value;
      field.dispatchEvent(new Event('change'));
      if (!field.hasAttribute('aria-invalid')) accepted++;
    });
    return { accepted, fields: fields.map((f) => f.value) };
  }, inputs);
  expect(outcome.accepted).toBeGreaterThan(0);
  await page.waitForTimeout(100);
  await expectSane(page);
  // Whatever was accepted last, the coefficients shown are the core's for the table's numbers.
  const fields = page.locator('[data-view="curve"] .coords input');
  const invalid = await fields.evaluateAll((fs) => fs.flatMap((f, i) => (f.hasAttribute('aria-invalid') ? [i] : [])));
  for (const i of invalid) {
    await fields.nth(i).fill('1');
    await fields.nth(i).press('Enter');
  }
  const values = await page.locator('[data-view="curve"] .coords input').evaluateAll((fs) => (fs as HTMLInputElement[]).map((f) => f.value));
  const column = (k: number) => [0, 1, 2, 3].map((r) => values[r * 2 + k]!);
  await expect.poll(() => shownCoefficients(page)).toEqual({ x: cubicCoefficientsExact('hermite', column(0)).map(String), y: cubicCoefficientsExact('hermite', column(1)).map(String) });
});

test('fuzz: random and hostile messages to the embed are ignored', async ({ page, errors }) => {
  void errors;
  await page.goto('./embed.html#/hermite?views=coefficients');
  await expect(page.locator('td[data-axis="x"][data-coef="b"]')).toHaveAttribute('data-value', '-5');
  const messages: unknown[] = sample<unknown>(fc.oneof(fc.jsonValue(), fc.record({ type: fc.constantFrom('spline-lab:set-state', 'spline-lab:get-state', 'spline-lab:x'), state: fc.jsonValue(), id: fc.jsonValue() })), 600);
  await page.evaluate((ms: unknown[]) => {
    // Sent as if from a parent: the embed only listens to window.parent, which is itself here.
    for (const m of ms) window.postMessage(m, '*');
  }, messages as never);
  await page.waitForTimeout(300);
  await expectSane(page);
  const values = await page.locator('td[data-axis]').evaluateAll((cells) => cells.map((c) => (c as HTMLElement).dataset.value));
  for (const v of values) expect(v).toMatch(/^-?\d+(\/\d+)?$/);
});

test('fuzz: random hashes show a lesson or the contents, never a blank page', async ({ page, errors }) => {
  void errors;
  await page.goto('./');
  const hashes = [...sample(fc.stringMatching(/^#\/[a-z-]{0,12}(\/[0-9]{0,3})?(\?s=[A-Za-z0-9._%-]{0,30})?$/), 40), '#/hermite/999', '#/hermite/-1', '#/<img src=x onerror=alert(1)>', '#/hermite?s=v1.<script>', '#/%E0%A4%A'];
  for (const h of hashes) {
    await page.evaluate((x) => (location.hash = x), h);
    await expect(page.locator('main h1').first()).toBeVisible();
  }
  await expectSane(page);
});

test.describe('extreme but valid input', () => {
  const linkTo = (lesson: string, state: unknown) => `./#/${lesson}?s=v1.${Buffer.from(JSON.stringify(state)).toString('base64url')}`;

  test('coordinates of ±1e6 and 1e-6, zero-length tangents and coincident points', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'hermite');
    await page.goto(linkTo('hermite', [[[1e6, -1e6], [-1e6, 1e6], [0, 0], [0, 0]], 0.5, {}]));
    await expect(page.locator('[data-view="coefficients"] td[data-axis="x"][data-coef="a"]')).toHaveAttribute('data-value', cubicCoefficientsExact('hermite', [1e6, -1e6, 0, 0])[0]!.toString());
    await expectSane(page);
    await page.goto(linkTo('hermite', [[[1e-6, 2e-6], [3e-6, 1e-6], [1e-6, 0], [0, 1e-6]], 0.5, {}]));
    await expect(page.locator('[data-view="coefficients"] td[data-axis="x"][data-coef="d"]')).toHaveAttribute('data-value', '1/1000000');
    await expectSane(page);
    await page.goto(linkTo('bezier', [[[2, 2], [2, 2], [2, 2], [2, 2]], 0.5, { showHull: true, showConstruction: true, transform: 'rotate' }]));
    await expect(page.locator('[data-badge="Inside the convex hull"]')).toHaveAttribute('data-on', 'true');
    await expectSane(page);
  });

  test('knots of full multiplicity and beyond: the curve starts and ends where the repeated knots pin it', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'bspline');
    await page.locator('[data-option="general"]').check();
    const points = await tablePoints(page);
    const field = page.locator('[data-option="knots"]');
    const readouts = page.locator('[data-view="curve"] .readouts');
    // Cubic: a knot repeated p + 1 = 4 times pins the curve to a control point; the domain ends at
    // the knot 1 of full multiplicity, so the curve is p0…p3's Bézier. Seven zeros leave the first
    // three basis functions no span at all: the curve starts at p3.
    for (const [knots, first, last] of [['0 0 0 0 1 1 1 1 4 4 4', 0, 3], ['0 0 0 0 0 0 0 4 4 4 4', 3, 6]] as const) {
      await field.fill(knots);
      await field.press('Enter');
      await expect(readouts).toContainText(`Starts at ${formatPoint(points[first]!)}, ends at ${formatPoint(points[last]!)}`);
      await expect(page.locator('.field-error')).toHaveCount(0);
      await expectSane(page);
    }
  });

  test('200 Catmull-Rom points', async ({ page, errors }) => {
    void errors;
    const points = Array.from({ length: 200 }, (_, i) => [i / 10, Math.sin(i / 7) * 3]);
    await page.goto(linkTo('catmull-rom', [points, 100.5, { segment: 150, tension: 0.5, showTangents: true }]));
    await expect(page.locator('[data-view="curve"] .handle')).toHaveCount(200);
    await expect(page.locator('[data-badge="Join at p150"]')).toHaveAttribute('data-on', 'true');
    await expectSane(page);
  });
});

test('the app runs under a Content-Security-Policy without unsafe-eval, scripts from self only', async ({ page, errors }) => {
  void errors;
  const violations: string[] = [];
  await page.exposeFunction('reportViolation', (v: string) => violations.push(v));
  await page.addInitScript(() => document.addEventListener('securitypolicyviolation', (e) => (window as unknown as { reportViolation: (v: string) => void }).reportViolation(`${e.violatedDirective} ${e.blockedURI}`)));
  for (const path of ['./', './embed.html#/bezier?views=curve']) {
    await page.goto(path);
    const csp = await page.locator('meta[http-equiv="Content-Security-Policy"]').getAttribute('content');
    expect(csp).toMatch(/script-src 'self'(;|$)/);
    expect(csp).not.toMatch(/unsafe-eval/);
  }
  for (const id of ['drawing', 'representations', 'degree', 'lagrange', 'hermite', 'continuity', 'catmull-rom', 'bezier', 'bspline', 'compare']) {
    await page.goto(`./#/${id}`);
    await expect(page.locator(`[data-lesson="${id}"]`)).toBeVisible();
  }
  await page.keyboard.press('p');
  await page.keyboard.press('PageDown');
  expect(violations).toEqual([]);
});
