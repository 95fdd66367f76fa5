import { expect, lendFaceHelpers, openLesson, pressHandle, routesListed, test, type FaceHelpers } from './fixtures';

test.describe('presentation mode', () => {
  test('P enters, clicker keys step through Hermite, the URL follows, back restores, Esc leaves', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'hermite');
    await page.keyboard.press('p');
    await expect(page).toHaveURL(/#\/hermite\/1$/);
    await expect(page.locator('body')).toHaveClass(/presenting/);
    await expect(page.locator('[data-role="step"]')).toContainText('1 / 7');
    await page.keyboard.press('PageDown');
    await expect(page).toHaveURL(/#\/hermite\/2$/);
    await expect(page.locator('[data-view="equations"]')).toBeVisible();
    await expect(page.locator('[data-view="basis-matrix"]')).toBeHidden();
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press(' ');
    await expect(page).toHaveURL(/#\/hermite\/4$/);
    await expect(page.locator('[data-view="basis-matrix"]')).toBeVisible();
    await page.keyboard.press('PageUp');
    await expect(page).toHaveURL(/#\/hermite\/3$/);
    await expect(page.locator('[data-view="constraint-matrix"]')).toBeVisible();
    await page.goBack();
    await expect(page).toHaveURL(/#\/hermite\/4$/);
    await expect(page.locator('[data-role="step"]')).toContainText('4 / 7');
    await page.keyboard.press('End');
    await expect(page).toHaveURL(/#\/hermite\/7$/);
    await page.keyboard.press('Home');
    await expect(page).toHaveURL(/#\/hermite\/1$/);
    await page.keyboard.press('Escape');
    await expect(page).toHaveURL(/#\/hermite$/);
    await expect(page.locator('body')).not.toHaveClass(/presenting/);
    await expect(page.locator('[data-view="basis-matrix"]')).toBeVisible();
  });

  test('every step of every lesson fits its slide: panels inside the stage, the badge on its own line, plots whole, text shrunk before it scrolls', async ({ page, errors }) => {
    void errors;
    await page.setViewportSize({ width: 1280, height: 720 });
    const faults: string[] = [];
    for (const id of await routesListed(page)) {
      await openLesson(page, id);
      await page.goto(`./#/${id}/1`);
      const total = Number((await page.locator('[data-role="step"]').textContent())!.match(/\/ (\d+)$/)![1]);
      for (let step = 1; step <= total; step++) {
        // By its link: Next would first page through a step that scrolls (the test below).
        if (step > 1) await page.goto(`./#/${id}/${step}`);
        await expect(page.locator('[data-role="step"]')).toContainText(`${step} / ${total}`);
        // The text is fitted after the step's first frame.
        await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
        faults.push(
          ...(await page.evaluate(() => {
            const found: string[] = [];
            const stage = document.querySelector('main')!;
            const bottom = stage.getBoundingClientRect().top + (stage.clientHeight - parseFloat(getComputedStyle(stage).paddingBottom)) * (stage.getBoundingClientRect().height / stage.offsetHeight);
            const panels = [...document.querySelectorAll<HTMLElement>('.views-grid > .panel:not(.step-hidden)')];
            const badge = document.querySelector('[data-role="step"]')!.getBoundingClientRect();
            for (const panel of panels) {
              const name = panel.dataset.view ?? 'idea';
              const box = panel.getBoundingClientRect();
              if (box.bottom > bottom + 1) found.push(`${name} ends ${Math.round(box.bottom - bottom)} px below the stage`);
              if (box.bottom > badge.top + 1 && box.right > badge.left && box.left < badge.right) found.push(`the step badge lies on ${name}`);
              const overflowing = panel.scrollHeight > panel.clientHeight + 1 || panel.scrollWidth > panel.clientWidth + 1;
              if (overflowing && getComputedStyle(panel).fontSize !== '20px') found.push(`${name} scrolls with its text at ${getComputedStyle(panel).fontSize}`);
              for (const plot of panel.querySelectorAll<SVGSVGElement>('.curve-svg, .fn-plot')) {
                const p = plot.getBoundingClientRect();
                if (p.bottom > box.bottom + 1 || p.height < 100) found.push(`${name}: its plot is ${Math.round(p.height)} px tall, ending ${Math.round(p.bottom - box.bottom)} px past its panel`);
              }
            }
            return found;
          })).map((f) => `${id}/${step}: ${f}`),
        );
      }
    }
    expect(faults).toEqual([]);
  });

  test('Next pages through a step too tall for its slide before it moves on, and Previous pages back', async ({ page, errors }) => {
    void errors;
    await page.setViewportSize({ width: 1280, height: 720 });
    await page.emulateMedia({ reducedMotion: 'reduce' });
    await page.goto('./#/compare/2');
    const badge = page.locator('[data-role="step"]');
    await expect(badge).toContainText('2 / 2');
    const notes = page.locator('.views-grid > .panel[data-view="notes"]');
    const scroll = () => notes.evaluate((p) => ({ top: p.scrollTop, page: p.clientHeight, end: p.scrollHeight - p.clientHeight }));
    const first = await scroll();
    // Taller than the slide even at the smallest text: there is more, and the badge says so.
    expect(first.end).toBeGreaterThan(first.page);
    await expect(badge).toHaveAttribute('data-more', '');
    const tops = [first.top];
    for (let press = 0; press < 10; press++) {
      await page.keyboard.press('ArrowRight');
      const now = await scroll();
      if (now.top === tops[tops.length - 1]) break;
      // A page on, keeping a little of the last one in sight.
      expect(now.top - tops[tops.length - 1]!).toBeLessThan(now.page);
      expect(now.top === now.end || now.top - tops[tops.length - 1]! > now.page / 2).toBe(true);
      tops.push(now.top);
      await expect(badge).toContainText('2 / 2');
    }
    expect(tops.length).toBeGreaterThan(2);
    expect(tops[tops.length - 1]).toBe(first.end);
    await expect(badge).not.toHaveAttribute('data-more');
    // Back up a page at a time: the step stays until its top is in sight again.
    await page.keyboard.press('ArrowLeft');
    expect((await scroll()).top).toBeLessThan(first.end);
    await expect(badge).toHaveAttribute('data-more', '');
    await expect(badge).toContainText('2 / 2');
    for (let press = 0; press < 10 && (await scroll()).top > 0; press++) await page.keyboard.press('ArrowLeft');
    expect((await scroll()).top).toBe(0);
    await page.keyboard.press('ArrowLeft');
    await expect(badge).toContainText('1 / 2');
    // A step that fits moves on at once.
    await page.keyboard.press('ArrowRight');
    await expect(badge).toContainText('2 / 2');
  });

  test('a step shows the title its panel has in the lesson', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'lagrange');
    await page.goto('./#/lagrange/2');
    await expect(page.locator('[data-view="equations"] .panel-title')).toContainText('Building it step by step');
    await expect(page.locator('[data-role="step"]')).toHaveText('Lagrange interpolation: Building it step by step · 2 / 5');
  });

  test('a link to a step opens it; keys are ignored while typing; overview, help and black screen', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'hermite');
    await page.goto('./#/hermite/5');
    await expect(page.locator('[data-view="coefficients"]')).toBeVisible();
    await expect(page.locator('[data-view="equations"]')).toBeHidden();
    // The stage text is at least 28 px before scaling.
    const size = await page.locator('main').evaluate((m) => parseFloat(getComputedStyle(m).fontSize));
    expect(size).toBeGreaterThanOrEqual(28);
    await page.keyboard.press('o');
    await expect(page.locator('[data-role="layer-overview"]')).toBeVisible();
    // The overview starts on the lesson being shown, and its text grows with the screen as the stage's does.
    await expect(page.locator('[data-lesson-card="hermite"]')).toBeFocused();
    const layerFont = () => page.locator('.present-layer').evaluate((l) => parseFloat(getComputedStyle(l).fontSize));
    const at1280 = await layerFont();
    await page.setViewportSize({ width: 1920, height: 1080 });
    expect(await layerFont()).toBeCloseTo(at1280 * 1.5, 0);
    await page.locator('[data-lesson-card="bezier"]').click();
    await expect(page).toHaveURL(/#\/bezier\/1$/);
    await page.keyboard.press('b');
    await expect(page.locator('[data-role="layer-black"]')).toBeVisible();
    await page.keyboard.press('b');
    await expect(page.locator('[data-role="layer-black"]')).toHaveCount(0);
    await page.keyboard.press('?');
    await expect(page.locator('[data-role="layer-help"]')).toContainText('PageDown');
    await expect(page.locator('[data-role="layer-help"]')).toBeFocused();
    await page.keyboard.press('Escape');
    await expect(page.locator('[data-role="layer-help"]')).toHaveCount(0);
    await page.keyboard.press('Escape');
    await openLesson(page, 'hermite');
    const field = page.getByRole('textbox', { name: 'P(0) x' });
    await field.focus();
    await page.keyboard.press('p');
    await expect(page).toHaveURL(/#\/hermite$/);
    await expect(field).toHaveValue('3p');
  });

  test('the speaker notes window follows the deck and can drive it', async ({ page, context, errors }) => {
    void errors;
    await openLesson(page, 'hermite');
    await page.keyboard.press('p');
    // S means "speaker notes" only once the deck shows its first step: the address changes at
    // once, the deck a task later (on the hash change), and under load S could land in between.
    await expect(page.locator('body')).toHaveClass(/\bpresenting\b/);
    const popupPromise = context.waitForEvent('page');
    await page.keyboard.press('s');
    const notes = await popupPromise;
    await expect(notes.locator('[data-role="notes-title"]')).toContainText('1 / 7');
    await page.keyboard.press('PageDown');
    await expect(notes.locator('[data-role="notes-title"]')).toContainText('The constraint equations (2 / 7)');
    await expect(notes.locator('[data-role="notes-text"]')).toContainText('Differentiate');
    await notes.getByRole('button', { name: 'Next →' }).click();
    await expect(page).toHaveURL(/#\/hermite\/3$/);
  });

  test('a drag on a scaled slide moves nothing else on it, and draws the changing numbers in place', async ({ page, errors }) => {
    void errors;
    // 1920×1080 scales the 1280×720 stage by 1.5: boxes read on screen are 1.5 times their own size.
    await page.setViewportSize({ width: 1920, height: 1080 });
    await openLesson(page, 'hermite');
    await page.keyboard.press('p');
    // The deck takes its keys once it shows its first step (a task after the address changes).
    await expect(page.locator('[data-role="step"]')).toContainText('1 / 7');
    await page.keyboard.press('PageDown');
    await expect(page).toHaveURL(/#\/hermite\/2$/);
    const equations = page.locator('[data-view="equations"]');
    await expect(equations).toBeVisible();
    const layout = () => page.locator('.panel-title, [data-view] .tex').evaluateAll((nodes) => nodes.map((n) => Math.round(n.getBoundingClientRect().top * 10) / 10));
    const still = await layout();
    const [x, y] = await pressHandle(page, 'p1');
    for (let i = 1; i <= 12; i++) await page.mouse.move(x + 4 * i, y - 3 * i);
    await expect.poll(() => page.locator('[data-view] .katex-html .live-room').count()).toBeGreaterThan(1);
    await page.waitForTimeout(300);
    // Held during the drag, every panel and formula keeps its place (they were held 1.5 times too tall).
    expect(await layout()).toEqual(still);
    // Each face sits on the digits it stands for (it was sized and placed in screen pixels).
    await lendFaceHelpers(page);
    const off = await page.evaluate(() => {
      const { faceOver, faceOffset, hiddenNumbers } = window as unknown as FaceHelpers;
      return hiddenNumbers()
        .filter((span) => span.getClientRects().length > 0)
        .map((span) => {
          const face = faceOver(span);
          return face ? faceOffset(span, face) : Infinity;
        });
    });
    expect(Math.max(...off)).toBeLessThan(0.1);
    await page.mouse.up();
    await expect(page.locator('[data-view] .live-face')).toHaveCount(0);
  });
});

test.describe('shareable state', () => {
  test('a copied link restores the exact state', async ({ page, context, errors }) => {
    void errors;
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    await openLesson(page, 'hermite');
    const field = page.getByRole('textbox', { name: "P'(1) y" });
    await field.fill('-3/4');
    await field.press('Enter');
    await page.locator('[data-role="t-slider"]').fill('0.25');
    await page.locator('[data-role="copy-link"]').click();
    const link = await page.locator('[data-role="copy-link"]').getAttribute('data-link');
    expect(link).toMatch(/#\/hermite\?s=v1\./);
    const other = await context.newPage();
    await other.goto('about:blank');
    await other.evaluate(() => localStorage.clear()).catch(() => undefined);
    await other.goto(link!);
    await expect(other.getByRole('textbox', { name: "P'(1) y" })).toHaveValue('-0.75');
    await expect(other.locator('[data-role="t-readout"]')).toContainText('t = 0.25');
    await expect(other.locator('[data-view="coefficients"] td[data-axis="y"][data-coef="a"]')).toHaveAttribute('data-value', '-3/4');
  });

  test('a link with another number of points says what it has and what the lesson takes', async ({ page, errors }) => {
    void errors;
    const points = [[0, 0], [1, 1], [2, 0], [3, 1], [4, 0]];
    await page.goto(`./#/hermite?s=v1.${Buffer.from(JSON.stringify([points, 0, {}])).toString('base64url')}`);
    await expect(page.locator('[data-role="status"]')).toHaveText('The lesson state in this link does not fit this lesson. It has 5 points. This lesson has exactly 4 points. The lesson opens with its own numbers.');
    await expect(page.locator('[data-view="coefficients"] td[data-axis="x"][data-coef="b"]')).toHaveAttribute('data-value', '-5');
  });

  for (const [name, bad] of [
    ['an unknown version', 'v9.AAAA'],
    ['malformed base64', 'v1.%%%'],
    ['a hostile value', `v1.${Buffer.from(JSON.stringify([[['<img src=x onerror=alert(1)>', 1], [1, 1], [1, 1], [1, 1]], 0, {}])).toString('base64url')}`],
    ['wrong shape', `v1.${Buffer.from(JSON.stringify([[[1, 2]], 'x', null])).toString('base64url')}`],
    ['huge numbers', `v1.${Buffer.from(JSON.stringify([[[1e300, 1], [1, 1], [1, 1], [1, 1]], 0, {}])).toString('base64url')}`],
  ]) {
    test(`${name} in the URL shows a notice and falls back to the defaults`, async ({ page, errors }) => {
      void errors;
      await page.goto(`./#/hermite?s=${bad}`);
      await expect(page.locator('[data-role="status"]')).toContainText('opens with its own numbers');
      await expect(page.locator('[data-view="coefficients"] td[data-axis="x"][data-coef="b"]')).toHaveAttribute('data-value', '-5');
      expect(await page.locator('img').count()).toBe(0);
    });
  }
});
