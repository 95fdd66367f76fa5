import AxeBuilder from '@axe-core/playwright';
import { readFile } from 'node:fs/promises';
import type { Locator, Page } from '@playwright/test';
import { constraintRow, cubicCoefficientsExact, deCasteljau, ENDPOINT_CONSTRAINTS, lagrangeBasisExact, lagrangeExact, polyToText } from '../../src/core';
import { bezierGiven } from '../../src/app/exercises/bezier';
import { hermiteGiven } from '../../src/app/exercises/hermite';
import { PROGRESS_KEY } from '../../src/app/exercises/progress';
import { expect, test } from './fixtures';

/** Opens an exercise page with no saved progress. */
async function openExercise(page: Page, route: string): Promise<void> {
  await page.goto('./');
  await page.evaluate(() => localStorage.clear());
  await page.goto(`./#/exercises${route}`);
  await expect(page.locator('main h1')).toBeVisible();
}

const part = (page: Page, id: string) => page.locator(`[data-part="${id}"]`);
const feedback = (p: Locator) => p.locator('[data-role="feedback"]');

/** A grid entry by its accessible name (a CSS query: role queries over pages full of MathML are slow). */
const entry = (p: Locator, label: string) => p.locator(`input[aria-label="${label}"]`);

/** Types a matrix row by row into a grid part; the fields are found by their labels. */
async function fillGrid(p: Locator, rows: readonly (readonly string[])[], label: (i: number, j: number) => string): Promise<void> {
  for (const [i, row] of rows.entries()) for (const [j, value] of row.entries()) await entry(p, label(i, j)).fill(value);
}

/** Drags a figure handle with the mouse (press, move in steps, release) onto the centre of `target`. */
async function dragOnto(page: Page, handle: Locator, target: Locator): Promise<void> {
  await handle.scrollIntoViewIfNeeded();
  const from = (await handle.locator('.handle-dot').boundingBox())!;
  const to = (await target.boundingBox())!;
  await page.mouse.move(from.x + from.width / 2, from.y + from.height / 2);
  await page.mouse.down();
  await page.mouse.move(to.x + to.width / 2, to.y + to.height / 2, { steps: 8 });
  await page.mouse.up();
}

const JOIN_ROWS = ['P₂(0)', 'P₂′(0)'];
const joinField = (p: Locator, row: number, axis: 'x' | 'y') => entry(p, `${JOIN_ROWS[row]}, ${axis}`);

/** Every exercise in the registry; the list page is checked to offer exactly these. */
const EXERCISES = ['lagrange', 'hermite', 'basis-hermite', 'basis-catmull-rom', 'basis-bezier', 'basis-bspline', 'blending', 'continuity', 'bezier', 'bspline'];

/** De Casteljau's table level by level: the given control points, then the points to fill in. */
const CASTELJAU_LEVELS = [['p₀', 'p₁', 'p₂', 'p₃'], ['p₀₁', 'p₁₂', 'p₂₃'], ['p₀₁₂', 'p₁₂₃'], ['p₀₁₂₃']];
const CASTELJAU_ROWS = CASTELJAU_LEVELS.slice(1).flat();
const casteljauField = (i: number, j: number) => `${CASTELJAU_ROWS[i]}, ${'xy'[j]}`;

/** An entry of the table by its name: a given point or a pair of fields. */
const casteljauEntry = (p: Locator, name: string) => p.getByRole('group', { name, exact: true });

/** The de Casteljau part on a screen of this size, and where each entry of its table is, level by level. */
async function openCasteljau(page: Page, width: number, height: number): Promise<{ p: Locator; boxes: { x: number; y: number; width: number; height: number }[][] }> {
  await page.setViewportSize({ width, height });
  await openExercise(page, '/bezier');
  const p = part(page, 'casteljau');
  await expect(casteljauEntry(p, CASTELJAU_LEVELS[0]![0]!)).toBeVisible();
  const boxes = await Promise.all(CASTELJAU_LEVELS.map((names) => Promise.all(names.map(async (name) => (await casteljauEntry(p, name).boundingBox())!))));
  return { p, boxes };
}
const centreX = (box: { x: number; width: number }) => box.x + box.width / 2;

const CONDITIONS = ['X(0)', 'X(1)', 'X′(0)', 'X′(1)'];
const UNKNOWNS = ['a', 'b', 'c', 'd'];

test.describe('exercises', () => {
  test('Lagrange end to end: typeset as typed, a wrong basis polynomial named by its condition, a hint, the solution, then right', async ({ page, errors }) => {
    void errors;
    test.slow(); // many typed fields on a page of typeset maths
    await openExercise(page, '/lagrange');
    await expect(page.locator('[data-role="given"] .ex-given-line .tex-inline')).toHaveAttribute('data-tex', /P_0 = \(1, 0, 2\)\},.*P_1 = \(1, 1, 1\)\},.*P_2 = \(2, -1, 3\)\}/);
    const l0 = part(page, 'L0');
    const field = l0.getByRole('textbox', { name: 'L0(t)' });
    await field.fill('t^2 - 3t + 2');
    // Shown back typeset before any check.
    await expect(l0.locator('[data-role="preview"] .katex')).toBeVisible();
    await expect(l0.locator('[data-role="preview"]')).toContainText('Reads as');
    await l0.getByRole('button', { name: 'Check' }).click();
    await expect(feedback(l0)).toHaveText('✗ Your L₀(0) = 2; it must be 1. (partial credit: 75%)');
    await expect(feedback(l0)).toHaveAttribute('role', 'status');
    await l0.getByRole('button', { name: 'Hint 1 of 3' }).click();
    await expect(l0.locator('[data-role="hints"] li')).toHaveCount(1);
    await expect(l0.locator('[data-role="hints"] li').first()).toContainText('must be zero at');
    await l0.getByRole('button', { name: 'Show the worked solution' }).click();
    const solution = l0.locator('[data-role="solution"]');
    await expect(solution).toBeVisible();
    await expect(solution.locator('li')).toHaveCount(3);
    await expect(solution).toContainText('The factors make it zero at the other nodes');
    // The substitution, as the core computes it.
    const basis = lagrangeBasisExact([0, 1, 2]);
    await field.fill('(t-1)(t-2)/2');
    await field.press('Enter');
    await expect(feedback(l0)).toContainText('✓ Correct.');
    await expect(l0.locator('[data-role="part-status"]')).toHaveText('✓ solved');
    for (const i of [1, 2]) {
      const p = part(page, `L${i}`);
      await p.getByRole('textbox', { name: `L${i}(t)` }).fill(polyToText(basis[i]!));
      await p.getByRole('button', { name: 'Check' }).click();
      await expect(feedback(p)).toContainText('✓ Correct.');
    }
    const points = [[1, 0, 2], [1, 1, 1], [2, -1, 3]];
    for (const [k, axis] of ['x', 'y', 'z'].entries()) {
      const p = part(page, axis);
      await p.getByRole('textbox', { name: `${axis}(t)` }).fill(polyToText(lagrangeExact(points.map((q) => q[k]!))));
      await p.getByRole('button', { name: 'Check' }).click();
      await expect(feedback(p)).toContainText('✓ Correct.');
    }
    await expect(page.locator('[data-role="score"]')).toHaveText(/^Score 100%: every part is right\./);
  });

  test('Hermite end to end: the constraint left out, the reversed coefficients, X(1) named, a hint, the row reduction, then right', async ({ page, errors }) => {
    void errors;
    test.slow(); // 40 typed entries on a page of typeset maths
    await openExercise(page, '/hermite');
    const given = [3, 2, 1, 0];
    const rows = ENDPOINT_CONSTRAINTS.map((c, i) => [...constraintRow(c).map(String), String(given[i])]);
    const equations = part(page, 'equations');
    const label = (i: number, j: number) => `${CONDITIONS[i]}, ${j < 4 ? UNKNOWNS[j] : 'right side'}`;
    const leftOutD = rows.map((r) => [...r]);
    leftOutD[1]![3] = '0';
    await fillGrid(equations, leftOutD, label);
    await equations.getByRole('button', { name: 'Check' }).click();
    await expect(feedback(equations)).toHaveText('✗ Row 2 encodes X(1) = a + b + c + d: you left out d. (partial credit: 75%)');
    const d = entry(equations, 'X(1), d');
    await expect(d).toHaveAttribute('aria-invalid', 'true');
    await expect(entry(equations, 'X(1), c')).not.toHaveAttribute('aria-invalid', 'true');
    await expect(d).toHaveAccessibleName('X(1), d');
    await d.fill('1');
    await d.press('Enter');
    await expect(feedback(equations)).toHaveText('✓ Correct.');

    const matrix = part(page, 'matrix');
    await fillGrid(matrix, rows.map((r) => r.slice(0, 4)), (i, j) => `${CONDITIONS[i]}, ${UNKNOWNS[j]}`);
    await matrix.getByRole('button', { name: 'Check' }).click();
    await expect(feedback(matrix)).toHaveText('✓ Correct.');

    const coefficients = part(page, 'coefficients');
    const abcd = cubicCoefficientsExact('hermite', given).map(String);
    await fillGrid(coefficients, [...abcd].reverse().map((v) => [v]), (i) => UNKNOWNS[i]!);
    await coefficients.getByRole('button', { name: 'Check' }).click();
    await expect(feedback(coefficients)).toContainText('Your entries are in reverse order');
    // The worked solution is the core's row reduction, one operation per line.
    await coefficients.getByRole('button', { name: 'Show the worked solution' }).click();
    await expect(coefficients.locator('[data-role="solution"] li').first()).toContainText('row-reduce');
    expect(await coefficients.locator('[data-role="solution"] li').count()).toBeGreaterThan(5);
    await fillGrid(coefficients, abcd.map((v) => [v]), (i) => UNKNOWNS[i]!);
    await coefficients.getByRole('button', { name: 'Check' }).click();
    await expect(feedback(coefficients)).toHaveText('✓ Correct.');

    const x = part(page, 'X');
    const field = x.getByRole('textbox', { name: 'X(t)' });
    await field.fill('3t^3 - 5t^2 + t + 5');
    await field.press('Enter');
    await expect(feedback(x)).toContainText('Your X(1) = 4; it must be 2.');
    await x.getByRole('button', { name: 'Hint 1 of 3' }).click();
    await x.getByRole('button', { name: 'Hint 2 of 3' }).click();
    await expect(x.locator('[data-role="hints"] li')).toHaveCount(2);
    await expect(x.getByRole('button', { name: 'Hint 3 of 3' })).toBeEnabled();
    await x.getByRole('button', { name: 'Show the worked solution' }).click();
    await expect(x.locator('[data-role="solution"]')).toContainText('Check: it meets all four conditions.');
    await field.fill('3t³ − 5t² + t + 3');
    await field.press('Enter');
    await expect(feedback(x)).toHaveText('✓ Correct. It meets every condition: X(0) = 3, X(1) = 2, X′(0) = 1 and X′(1) = 0.');

    const y = part(page, 'Y');
    await y.getByRole('textbox', { name: 'Y(t)' }).fill('t^3 - t^2 + 2');
    await y.getByRole('button', { name: 'Check' }).click();
    await expect(feedback(y)).toContainText('✓ Correct.');
    await expect(page.locator('[data-role="score"]')).toHaveText(/^Score 100%: every part is right\./);
  });

  test('a syntax error names the character beside the field and keeps what was typed', async ({ page, errors }) => {
    void errors;
    await openExercise(page, '/hermite');
    const x = part(page, 'X');
    const field = x.getByRole('textbox', { name: 'X(t)' });
    const check = x.getByRole('button', { name: 'Check' });
    await field.fill('3t^3 - 5t^2 + t');
    await expect(x.locator('[data-role="preview"] .katex')).toBeVisible();
    const buttonsAt = (await check.boundingBox())!.y;
    await field.fill('3t^3 - 5t^2 + t + (3');
    const error = x.locator('[data-role="syntax-error"]');
    await expect(error).toBeVisible();
    // The message takes the preview's place, right under the field, and nothing below it moves.
    await expect(x.locator('[data-role="preview"]')).toBeHidden();
    expect((await error.boundingBox())!.y - ((await field.boundingBox())!.y + (await field.boundingBox())!.height)).toBeLessThan(16);
    expect((await check.boundingBox())!.y).toBeCloseTo(buttonsAt, 0);
    await expect(error).toContainText('missing ")" for "(" at character 19');
    await expect(error.locator('mark')).toHaveText('(');
    await expect(field).toHaveAttribute('aria-invalid', 'true');
    await expect(field).toHaveAttribute('aria-describedby', await error.getAttribute('id') ?? 'missing');
    await field.press('Enter');
    await expect(feedback(x)).toHaveText('Cannot check yet: missing ")" for "(" at character 19');
    await expect(field).toHaveValue('3t^3 - 5t^2 + t + (3');
    await expect(page.locator('[data-role="score"]')).toContainText('0 checks');
  });

  test('on a phone, Check brings its message on screen, and on a laptop a focused button stays clear of the top bar', async ({ page, errors }) => {
    void errors;
    await page.setViewportSize({ width: 390, height: 844 });
    await openExercise(page, '/lagrange');
    const l0 = part(page, 'L0');
    await l0.getByRole('textbox', { name: 'L0(t)' }).fill('t^2 - 3t + 2');
    await l0.getByRole('button', { name: 'Check' }).click();
    await expect(feedback(l0)).toContainText('✗');
    await expect(feedback(l0)).toBeInViewport({ ratio: 0.95 });

    await page.setViewportSize({ width: 1280, height: 800 });
    await openExercise(page, '/lagrange');
    await page.evaluate(() => scrollTo(0, document.documentElement.scrollHeight));
    const bar = await page.locator('.topbar').boundingBox();
    for (let i = 0; i < 14; i++) {
      await page.keyboard.press('Shift+Tab');
      const focused = await page.evaluate(() => {
        const e = document.activeElement as HTMLElement | null;
        return e && !e.closest('.topbar') ? { top: e.getBoundingClientRect().top, what: `${e.tagName} ${e.textContent?.slice(0, 30)}` } : null;
      });
      if (focused) expect(focused.top, focused.what).toBeGreaterThanOrEqual(bar!.y + bar!.height - 1);
    }
  });

  test('progress survives a reload: answers, marks, hints, solution and score', async ({ page, errors }) => {
    void errors;
    await openExercise(page, '/hermite');
    const x = part(page, 'X');
    await x.getByRole('textbox', { name: 'X(t)' }).fill('3t^3 - 5t^2 + t + 5');
    await x.getByRole('button', { name: 'Check' }).click();
    await x.getByRole('button', { name: 'Hint 1 of 3' }).click();
    await x.getByRole('button', { name: 'Show the worked solution' }).click();
    await expect(page.locator('[data-role="score"]')).toHaveText('Score 12%: 0 of 5 parts right, 1 check.');
    await page.reload();
    await expect(x.getByRole('textbox', { name: 'X(t)' })).toHaveValue('3t^3 - 5t^2 + t + 5');
    await expect(feedback(x)).toContainText('Your X(1) = 4; it must be 2.');
    await expect(x.locator('[data-role="hints"] li')).toHaveCount(1);
    await expect(x.locator('[data-role="solution"]')).toBeVisible();
    await expect(x.locator('[data-role="part-status"]')).toHaveText('best 60%');
    await expect(page.locator('[data-role="score"]')).toHaveText('Score 12%: 0 of 5 parts right, 1 check.');
    await page.goto('./#/exercises');
    await expect(page.locator('[data-exercise-id="hermite"] [data-role="exercise-progress"]')).toHaveText('Best 12%, 1 check');
    await expect(page.locator('[data-exercise-id="lagrange"] [data-role="exercise-progress"]')).toHaveText('Not started');
  });

  test('a corrupted or old progress record is reset with a notice, never a crash', async ({ page, errors }) => {
    void errors;
    for (const [record, words] of [['{"version":1,"exercises":{"hermite":', 'could not be read'], ['{"version":0,"exercises":{}}', 'older version']] as const) {
      await page.goto('./');
      await page.evaluate(([key, value]) => localStorage.setItem(key!, value!), [PROGRESS_KEY, record]);
      await page.goto('./#/exercises/hermite');
      await expect(page.locator('[data-role="notice"]')).toContainText(words);
      await expect(page.locator('[data-role="notice"]')).toContainText('so it was reset');
      await expect(part(page, 'X').getByRole('textbox', { name: 'X(t)' })).toBeEditable();
      expect(JSON.parse((await page.evaluate((key) => localStorage.getItem(key), PROGRESS_KEY))!)).toEqual({ version: 1, exercises: {} });
      await page.reload();
      await expect(page.locator('[data-role="notice"]')).toBeHidden();
    }
  });

  test('the seed in the link reproduces the same numbers; New numbers gives another variant', async ({ page, errors }) => {
    void errors;
    await openExercise(page, '/hermite?seed=42');
    const { x } = hermiteGiven(42);
    const givenTeX = page.locator('[data-role="given"] .ex-given-line .tex-inline');
    await expect(givenTeX).toHaveAttribute('data-tex', new RegExp(`X\\(0\\) = ${x[0]}\\},.*X\\(1\\) = ${x[1]}\\},`));
    const first = await page.locator('[data-role="given"]').textContent();
    await expect(page.locator('[data-role="variant"]')).toContainText('Variant 42');
    await page.goto('./#/exercises');
    await page.goto('./#/exercises/hermite?seed=42');
    await expect(page.locator('[data-role="given"]')).toHaveText(first!);
    await page.getByRole('link', { name: 'The lecture’s numbers' }).click();
    await expect(page).toHaveURL(/#\/exercises\/hermite$/);
    await expect(givenTeX).toHaveAttribute('data-tex', /X\(0\) = 3\},.*X\(1\) = 2\},.*X'\(0\) = 1\},.*X'\(1\) = 0\}$/);
    await page.getByRole('button', { name: 'New numbers' }).click();
    await expect(page).toHaveURL(/#\/exercises\/hermite\?seed=\d+$/);
    const seed = Number(new URL(page.url()).hash.split('seed=')[1]);
    const fresh = hermiteGiven(seed).x;
    await expect(givenTeX).toHaveAttribute('data-tex', new RegExp(`X\\(0\\) = ${fresh[0]}\\},.*X'\\(1\\) = ${fresh[3]}\\}$`));
    await page.goto('./#/exercises/hermite?seed=oops');
    await expect(page.locator('[data-role="notice"]')).toContainText('not a whole number');
  });

  test('progress is exported as a JSON file and imported back; a bad file is refused', async ({ page, errors }) => {
    void errors;
    await openExercise(page, '/lagrange');
    const l0 = part(page, 'L0');
    await l0.getByRole('textbox', { name: 'L0(t)' }).fill('(t-1)(t-2)/2');
    await l0.getByRole('button', { name: 'Check' }).click();
    await page.getByRole('link', { name: 'Exercises', exact: true }).first().click();
    const [download] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Export progress' }).click()]);
    expect(download.suggestedFilename()).toBe('spline-lab-progress.json');
    const text = await readFile((await download.path())!, 'utf8');
    expect(JSON.parse(text)).toMatchObject({ app: 'spline-lab', kind: 'exercise-progress', version: 1, exercises: { lagrange: { attempts: 1 } } });
    await page.evaluate(() => localStorage.clear());
    await page.reload();
    await expect(page.locator('[data-exercise-id="lagrange"] [data-role="exercise-progress"]')).toHaveText('Not started');
    const input = page.locator('[data-role="import-progress"]');
    await input.setInputFiles({ name: 'broken.json', mimeType: 'application/json', buffer: Buffer.from('{"app":"spline-lab","kind":"exercise-progress","version":1,"exercises":{"lagrange":{"seed":"x"}}}') });
    await expect(page.locator('[data-role="progress-status"]')).toHaveText('This progress file is damaged (some records do not have the expected shape), so nothing was imported.');
    await input.setInputFiles({ name: 'progress.json', mimeType: 'application/json', buffer: Buffer.from(text) });
    await expect(page.locator('[data-role="progress-status"]')).toHaveText('Imported progress for 1 exercise.');
    await expect(page.locator('[data-exercise-id="lagrange"] [data-role="exercise-progress"]')).toHaveText('Best 17%, 1 check');
    await page.locator('[data-exercise-id="lagrange"] a').first().click();
    await expect(part(page, 'L0').getByRole('textbox', { name: 'L0(t)' })).toHaveValue('(t-1)(t-2)/2');
  });

  test('lessons link to their exercises, the top bar to the list, and an unknown exercise says so', async ({ page, errors }) => {
    void errors;
    await page.goto('./#/hermite');
    const practise = page.locator('[data-lesson="hermite"] [data-role="practise"]');
    await expect(practise).toContainText('Practise: Hermite constraints · The Hermite basis matrix · Blending functions');
    await practise.getByRole('link', { name: 'Hermite constraints' }).click();
    await expect(page.locator('[data-exercise="hermite"]')).toBeVisible();
    await expect(page).toHaveTitle('Hermite constraints — Exercises — Spline Lab');
    await page.getByRole('link', { name: 'Lesson: Hermite curves' }).click();
    await expect(page.locator('[data-lesson="hermite"]')).toBeVisible();
    await page.locator('header [data-role="exercises"]').click();
    await expect(page.locator('[data-role="exercise-list"] li')).toHaveCount(10);
    await page.goto('./#/exercises/no-such-thing');
    await expect(page.locator('[data-role="notice"]')).toContainText('There is no exercise called “no-such-thing”');
    await expect(page.locator('[data-role="exercise-list"]')).toBeVisible();
  });

  test('continuity and local control: a backwards tangent is named, and ticked segments are marked one by one', async ({ page, errors }) => {
    void errors;
    await openExercise(page, '/continuity');
    const g1 = part(page, 'g1-alpha');
    const [join, incoming] = [[2, 2], [0, 1]]; // P₁(1) and P₁′(1) of the lecture's curve
    await fillGrid(g1, [join.map(String), incoming.map((v) => String(-2 * v))], (i, j) => `${['P₂(0)', 'P₂′(0)'][i]}, ${'xy'[j]}`);
    await g1.getByRole('button', { name: 'Check' }).click();
    await expect(feedback(g1)).toContainText('it points backwards. G¹ needs α > 0');
    await entry(g1, 'P₂′(0), y').fill('2');
    await entry(g1, 'P₂′(0), y').press('Enter');
    await expect(feedback(g1)).toHaveText('✓ Correct: the join is G¹ with α = 2.');

    await page.goto('./#/exercises/bspline');
    const local = part(page, 'local');
    await local.getByRole('checkbox', { name: 'Segment 1' }).check();
    await local.getByRole('checkbox', { name: 'Segment 2' }).check();
    await local.getByRole('button', { name: 'Check' }).click();
    await expect(feedback(local)).toContainText('Segment 1 uses p₀…p₃; p₄ is not among them, so it stays.');
    await expect(local.locator('label[data-mark="bad"]')).toHaveCount(4);
    await local.getByRole('checkbox', { name: 'Segment 1' }).uncheck();
    for (const s of [3, 4, 5]) await local.getByRole('checkbox', { name: `Segment ${s}` }).check();
    await local.getByRole('button', { name: 'Check' }).click();
    await expect(feedback(local)).toHaveText('✓ Correct: p₄ is one of the four points of segments 2, 3, 4 and 5 only.');
  });

  test('continuity by dragging: P₂(0) dragged onto the join is G⁰, arrow keys on the tangent make it C¹, and the fields follow', async ({ page, errors }) => {
    void errors;
    test.slow(); // five figures and a page of typeset maths, dragged and keyed
    await openExercise(page, '/continuity');
    const g0 = part(page, 'g0');
    const start = g0.locator('.handle[data-id="start"]');
    // Before anything is typed, the figure starts off the join (the lecture's P₁(1) = (2, 2)), clear of the given points.
    await expect(start).toHaveAttribute('role', 'slider');
    await expect(start).toHaveAttribute('aria-label', 'P₂(0)');
    await expect(start).toHaveAttribute('aria-valuetext', 'P₂(0): x 1, y 1');
    await expect(joinField(g0, 0, 'x')).toHaveValue('');
    for (const id of ['start', 'tangent']) {
      const hit = (await g0.locator(`.handle[data-id="${id}"] .handle-hit`).boundingBox())!;
      expect(Math.min(hit.width, hit.height), `${id} hit target`).toBeGreaterThanOrEqual(24);
    }
    await dragOnto(page, start, g0.locator('[data-mark="p1-1"] circle'));
    await expect(start).toHaveAttribute('aria-valuetext', 'P₂(0): x 2, y 2');
    await expect(start).toBeFocused();
    // The drag wrote the figure's state into the fields: the start point and the tangent it kept.
    await expect(joinField(g0, 0, 'x')).toHaveValue('2');
    await expect(joinField(g0, 0, 'y')).toHaveValue('2');
    await expect(joinField(g0, 1, 'x')).toHaveValue('0');
    await expect(joinField(g0, 1, 'y')).toHaveValue('-1');
    await g0.getByRole('button', { name: 'Check' }).click();
    await expect(feedback(g0)).toContainText('✓ Correct: the join is G⁰, P₂(0) = P₁(1) = (2, 2).');
    await expect(feedback(g0)).toContainText('G⁰ and C⁰ are the same condition');
    await expect(g0.locator('td[data-mark="ok"]')).toHaveCount(2);
    await expect(g0.locator('[data-role="part-status"]')).toHaveText('✓ solved');

    const c1 = part(page, 'c1');
    const c1Start = c1.locator('.handle[data-id="start"]');
    const tangent = c1.locator('.handle[data-id="tangent"]');
    await dragOnto(page, c1Start, c1.locator('[data-mark="p1-1"] circle'));
    await expect(joinField(c1, 0, 'x')).toHaveValue('2');
    await c1.getByRole('button', { name: 'Check' }).click();
    // C⁰ is right (the start point's entries are marked so); the tangent the drag kept points backwards.
    await expect(feedback(c1)).toHaveText('✗ Your tangent is −1 × P₁′(1): it points backwards. G¹ needs α > 0; with α < 0 the curve doubles back on itself at the join. C¹ needs P₂′(0) = P₁′(1) = (0, 1). (partial credit: 50%)');
    await expect(joinField(c1, 0, 'x').locator('..')).toHaveAttribute('data-mark', 'ok');
    await expect(joinField(c1, 0, 'y').locator('..')).toHaveAttribute('data-mark', 'ok');
    await expect(joinField(c1, 1, 'y').locator('..')).toHaveAttribute('data-mark', 'bad');
    // The tangent tip by keyboard: steps of a half, Shift for steps of 2.
    await tangent.focus();
    await expect(tangent).toHaveAttribute('aria-valuetext', 'P₂′(0): x 0, y -1');
    await page.keyboard.press('Shift+ArrowUp');
    await expect(tangent).toHaveAttribute('aria-valuetext', 'P₂′(0): x 0, y 1');
    await page.keyboard.press('Shift+ArrowRight');
    await expect(tangent).toHaveAttribute('aria-valuetext', 'P₂′(0): x 2, y 1');
    for (const key of ['ArrowLeft', 'ArrowLeft', 'ArrowLeft', 'ArrowLeft']) await page.keyboard.press(key);
    await expect(tangent).toHaveAttribute('aria-valuetext', 'P₂′(0): x 0, y 1');
    await expect(joinField(c1, 1, 'x')).toHaveValue('0');
    await expect(joinField(c1, 1, 'y')).toHaveValue('1');
    // A moved handle clears the stale marks, as typing does.
    await expect(joinField(c1, 1, 'y').locator('..')).not.toHaveAttribute('data-mark', 'bad');
    await c1.getByRole('button', { name: 'Check' }).click();
    await expect(feedback(c1)).toHaveText('✓ Correct: the join is C¹: same point, same tangent.');

    // Typing moves the handle; a field that cannot be read says so and the figure keeps its last value.
    const y = joinField(c1, 1, 'y');
    await y.fill('1/2');
    await expect(tangent).toHaveAttribute('aria-valuetext', 'P₂′(0): x 0, y 0.5');
    await y.fill('1/');
    const problem = c1.locator('[data-role="field-errors"]');
    await expect(problem).toContainText('P₂′(0), y:');
    await expect(problem).toContainText('keeps the last value it could read, 0.5');
    await expect(y).toHaveAttribute('aria-invalid', 'true');
    await expect(y).toHaveAttribute('aria-describedby', (await problem.getAttribute('id'))!);
    await expect(tangent).toHaveAttribute('aria-valuetext', 'P₂′(0): x 0, y 0.5');
    await y.fill('1');
    await expect(problem).toBeEmpty();
    await expect(tangent).toHaveAttribute('aria-valuetext', 'P₂′(0): x 0, y 1');

    // After a reload the figure stands where the last checked answer put it.
    await page.reload();
    await expect(part(page, 'c1').locator('.handle[data-id="tangent"]')).toHaveAttribute('aria-valuetext', 'P₂′(0): x 0, y 1');
    await expect(part(page, 'g0').locator('.handle[data-id="start"]')).toHaveAttribute('aria-valuetext', 'P₂(0): x 2, y 2');
    await expect(page.locator('[data-role="score"]')).toHaveText('Score 40%: 2 of 5 parts right, 3 checks.');
  });

  test('de Casteljau’s table is a triangle: the control points on top, each entry centred under its two parents, Tab level by level', async ({ page, errors }) => {
    void errors;
    const { p, boxes } = await openCasteljau(page, 1280, 800);
    // The top row is given: the exact control points of the statement, with nothing to type.
    for (const [i, point] of bezierGiven(0).points.entries()) {
      const given = casteljauEntry(p, CASTELJAU_LEVELS[0]![i]!);
      await expect(given).toContainText(`(${point.join(', ')})`);
      await expect(given.locator('input')).toHaveCount(0);
    }
    for (let level = 1; level < boxes.length; level++) {
      boxes[level]!.forEach((box, i) => {
        const [left, right] = [boxes[level - 1]![i]!, boxes[level - 1]![i + 1]!];
        const name = CASTELJAU_LEVELS[level]![i]!;
        expect(centreX(box), `${name} right of its left parent`).toBeGreaterThan(centreX(left));
        expect(centreX(box), `${name} left of its right parent`).toBeLessThan(centreX(right));
        expect(Math.abs(centreX(box) - (centreX(left) + centreX(right)) / 2), `${name} centred under its parents`).toBeLessThan(2);
        expect(box.y, `${name} below its parents`).toBeGreaterThanOrEqual(Math.max(left.y + left.height, right.y + right.height));
      });
      // A level is a row: its entries side by side, one top.
      for (const box of boxes[level]!) expect(box.y, `level ${level} in one row`).toBeCloseTo(boxes[level]![0]!.y, 0);
    }
    // Tab: level 1 left to right, then level 2, then the curve point; x before y in each entry.
    const order = CASTELJAU_ROWS.flatMap((_, i) => [casteljauField(i, 0), casteljauField(i, 1)]);
    await entry(p, order[0]!).focus();
    const visited = [order[0]!];
    for (let k = 1; k < order.length; k++) {
      await page.keyboard.press('Tab');
      visited.push(await page.evaluate(() => document.activeElement?.getAttribute('aria-label') ?? 'no field'));
    }
    expect(visited).toEqual(order);
  });

  test('on a phone de Casteljau’s table stacks a level per row, the entries wrapping, and nothing runs past the screen', async ({ page, errors }) => {
    void errors;
    const { p, boxes } = await openCasteljau(page, 390, 844);
    for (let level = 1; level < boxes.length; level++) {
      const above = Math.max(...boxes[level - 1]!.map((b) => b.y + b.height));
      expect(Math.min(...boxes[level]!.map((b) => b.y)), `level ${level} below level ${level - 1}`).toBeGreaterThanOrEqual(above);
    }
    const panel = (await p.boundingBox())!;
    for (const [level, row] of boxes.entries()) {
      row.forEach((box, i) => {
        const name = CASTELJAU_LEVELS[level]![i]!;
        expect(box.x, `${name} inside the panel`).toBeGreaterThanOrEqual(panel.x);
        expect(box.x + box.width, `${name} inside the panel`).toBeLessThanOrEqual(panel.x + panel.width);
      });
    }
    // No sideways scrolling: neither the page nor the part's panel.
    expect(await page.evaluate(() => document.documentElement.scrollWidth - innerWidth)).toBeLessThanOrEqual(0);
    expect(await p.evaluate((n) => n.scrollWidth - n.clientWidth)).toBeLessThanOrEqual(0);
  });

  test('de Casteljau: a point built from a wrong parent is traced back, marks per field survive a reload, an unreadable field is named', async ({ page, errors }) => {
    void errors;
    await openExercise(page, '/bezier');
    const p = part(page, 'casteljau');
    const right = deCasteljau(bezierGiven(0).points, 0.5).slice(1).flat().map((point) => point.map(String));
    const wrong = right.map((row) => [...row]);
    wrong[0] = ['2', '2'];
    wrong[3] = ['3', '3']; // right for the wrong p₀₁
    await fillGrid(p, wrong, casteljauField);
    await p.getByRole('button', { name: 'Check' }).click();
    const story = '✗ p₀₁ = 1/2·p₀ + 1/2·p₁ = (1, 2), not (2, 2). p₀₁₂ is right for your p₀₁ and p₁₂, but one of those is wrong: fix the level above first. (partial credit: 83%)';
    await expect(feedback(p)).toHaveText(story);
    const p01x = entry(p, 'p₀₁, x');
    await expect(p01x).toHaveAttribute('aria-invalid', 'true');
    await expect(p01x.locator('..')).toHaveAttribute('data-mark', 'bad');
    await expect(entry(p, 'p₀₁, y').locator('..')).toHaveAttribute('data-mark', 'ok');
    await p.getByRole('button', { name: 'Show the worked solution' }).click();
    await expect(p.locator('[data-role="solution"] li')).toHaveCount(6);
    await page.reload();
    await expect(p01x).toHaveValue('2');
    await expect(p01x.locator('..')).toHaveAttribute('data-mark', 'bad');
    await expect(feedback(p)).toHaveText(story);
    await expect(p.locator('[data-role="solution"]')).toBeVisible();
    // Typing clears the entry's mark; a field that cannot be read stops the check and is marked.
    await p01x.fill('1');
    await expect(p01x.locator('..')).not.toHaveAttribute('data-mark', 'bad');
    const p12y = entry(p, 'p₁₂, y');
    await p12y.fill('4/');
    await p12y.press('Enter');
    await expect(feedback(p)).toHaveText('Cannot check yet: Cannot read the y of p₁₂: expected a number at character 3.');
    await expect(p12y).toHaveAttribute('aria-invalid', 'true');
    await expect(p).not.toContainText('NaN');
    await fillGrid(p, right, casteljauField);
    await p12y.press('Enter');
    await expect(feedback(p)).toContainText('✓ Correct');
    await expect(p.locator('[data-role="part-status"]')).toHaveText('✓ solved');
  });

  test('the exercise list offers exactly the exercises checked for accessibility below', async ({ page, errors }) => {
    void errors;
    await openExercise(page, '');
    const listed = await page.locator('a.ex-list-title').evaluateAll((links) => links.map((a) => a.getAttribute('href')!.replace(/^#\/exercises\/|\?.*$/g, '')));
    expect(listed.sort()).toEqual([...EXERCISES].sort());
  });

  for (const colorScheme of ['light', 'dark'] as const) {
    test.describe(`${colorScheme} scheme`, () => {
      test.use({ colorScheme });
      for (const route of ['', ...EXERCISES.map((id) => `/${id}`)]) {
        test(`#/exercises${route} passes axe (WCAG 2.2 AA) with hints, solutions and marks on screen`, async ({ page, errors }) => {
          void errors;
          test.slow(); // axe over pages of typeset maths (MathML for every formula)
          await openExercise(page, route);
          // Every hint and solution open, every field filled and checked: in one go, since each
          // traced action snapshots a page full of typeset maths (the clicking is tested above).
          await page.evaluate(() => {
            const all = (selector: string) => [...document.querySelectorAll<HTMLElement>(selector)];
            all('[data-role="hint"]').forEach((b) => b.click());
            all('[data-role="show-solution"]').forEach((b) => b.click());
            all('.ex-part input[type="text"]').forEach((f) => {
              (f as HTMLInputElement).value = '1';
              f.dispatchEvent(new Event('input', { bubbles: true }));
            });
            all('.ex-part form').forEach((f) => (f as HTMLFormElement).requestSubmit());
            // Each Check scrolled its message into view: back at the top, no button lies half
            // under the sticky top bar, where axe would count only its uncovered part as its size.
            window.scrollTo(0, 0);
          });
          if (route) await expect(page.locator('[data-role="feedback"][data-result]').first()).toBeVisible();
          const results = await new AxeBuilder({ page }).options({ resultTypes: ['violations'] }).withTags(['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa', 'wcag22aa']).analyze();
          expect(results.violations.map((v) => `${v.id} ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`)).toEqual([]);
        });
      }
    });
  }
});
