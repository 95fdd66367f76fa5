import type { Page } from '@playwright/test';
import { expect, katexMarkup, lendFaceHelpers, openLesson, pressHandle, tableText, test, type FaceHelpers } from './fixtures';

/**
 * Formulas whose numbers change are patched in place (src/app/tex.ts) rather than typeset
 * again. A patch must leave exactly what a fresh typeset of the new TeX gives: the reload
 * below typesets the same state afresh, and the two outputs are compared node for node.
 */
/** A table field's text ("1.15", "-23/20") as a number. */
const exactNumber = (text: string) => (text.includes('/') ? Number(text.split('/')[0]) / Number(text.split('/')[1]) : Number(text));

/** What each formula shows (its text, with the faces' text in place of the unseen digits under them), and whether it is current rather than waiting out of sight. */
async function seenFormulas(page: Page) {
  await lendFaceHelpers(page);
  return page.locator('[data-view] .tex').evaluateAll((blocks) =>
    blocks.map((block) => {
      const { faceOver } = window as unknown as FaceHelpers;
      const walker = document.createTreeWalker(block.querySelector('.katex-html')!, NodeFilter.SHOW_TEXT);
      let text = '';
      for (let node = walker.nextNode(); node; node = walker.nextNode()) {
        const room = node.parentElement?.closest('.live-room');
        if (!room) text += node.textContent;
        else if (!room.closest('.live-entry > .live-room')) text += faceOver(room)?.textContent ?? '?';
      }
      return { text, current: !block.closest('[aria-busy]') };
    }),
  );
}

/** At 1920×1080, where most formulas are in sight: presses `handle` and moves it `moves` steps of `step` px; returns where it was pressed. */
async function dragOnWideScreen(page: Page, lesson: string, handle: string, [dx, dy]: [number, number], moves: number): Promise<[number, number]> {
  await page.setViewportSize({ width: 1920, height: 1080 });
  await openLesson(page, lesson);
  // Every formula's MathML in first: a formula still waiting for it stays busy through the drag,
  // and would count as not current (on a slow machine the drag could start before it came).
  await expect(page.locator('[data-view] .tex[aria-busy]')).toHaveCount(0);
  const [x, y] = await pressHandle(page, handle);
  for (let i = 1; i <= moves; i++) await page.mouse.move(x + dx * i, y + dy * i);
  return [x, y];
}

/** With the pointer still down: lifting it shows plain KaTeX output, reading as the faces did in every formula that was current. */
async function expectSameTextOnLift(page: Page, currentAtLeast: number): Promise<void> {
  const during = await seenFormulas(page);
  expect(during.filter((f) => f.current).length).toBeGreaterThanOrEqual(currentAtLeast);
  await page.mouse.up();
  await expect(page.locator('[data-view] .live-room, [data-view] .live-entry, [data-view] .live-face')).toHaveCount(0);
  const lifted = await seenFormulas(page);
  expect(lifted.map((f, i) => (during[i]!.current ? f.text : null))).toEqual(during.map((f) => (f.current ? f.text : null)));
}

test.describe('patched formulas', () => {
  test('new digits and a flipped binary sign read exactly as a fresh typeset', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'lagrange');
    const block = page.locator('[data-view="equations"] .tex').filter({ hasText: 'x(t)=' }).filter({ hasText: 'y(t)' });
    await expect(block).toHaveAttribute('data-tex', /z\(t\) &= \\frac\{3\}\{2\}t\^\{2\} - \\frac\{5\}\{2\}t \+ 2 /);
    await block.locator('.katex-html').evaluate((node) => ((node as HTMLElement & { kept?: boolean }).kept = true));
    // z₁ = 2.4 makes z(t) = ⅒t² + ³⁄₁₀t + 2: new digits, and the − before the t term turns +.
    const field = page.locator('[data-view="curve"] .coords input[data-row="1"][data-axis="2"]');
    await field.fill('2.4');
    await field.press('Enter');
    await expect(block).toHaveAttribute('data-tex', /z\(t\) &= \\frac\{1\}\{10\}t\^\{2\} \+ \\frac\{3\}\{10\}t \+ 2 /);
    const patched = await block.locator('.katex-html').evaluate((node) => ({ kept: Boolean((node as HTMLElement & { kept?: boolean }).kept), html: node.innerHTML }));
    expect(patched.kept, 'the formula was patched in place, not typeset again').toBe(true);
    // The state is saved a moment after the change; the reload typesets it from scratch.
    await expect.poll(() => page.evaluate(() => localStorage.getItem('spline-lab:v1:lesson:lagrange') ?? '')).toContain('2.4');
    await page.reload();
    await page.waitForFunction(() => !document.querySelector('[data-view][aria-busy]'));
    const fresh = await block.locator('.katex-html').evaluate((node) => ({ kept: Boolean((node as HTMLElement & { kept?: boolean }).kept), html: node.innerHTML }));
    expect(fresh.kept).toBe(false);
    expect(await page.evaluate(katexMarkup, patched.html)).toBe(await page.evaluate(katexMarkup, fresh.html));
  });

  test('a drag typesets at most one formula afresh per frame, and every formula is current once the pointer lifts', async ({ page, errors }) => {
    void errors;
    // Tall enough for every step in sight: a formula out of sight would wait instead.
    await page.setViewportSize({ width: 1600, height: 1400 });
    await openLesson(page, 'lagrange');
    // Count the fresh typesets (new KaTeX output in a formula block) in each animation frame.
    // A frame's callbacks get the time the frame began, and its pointer events and callbacks
    // all run after that time and before the next frame's: each typeset is counted in the
    // last frame begun before it.
    await page.evaluate(() => {
      const w = window as unknown as { frameStarts: number[]; typesets: number[] };
      w.frameStarts = [];
      w.typesets = [];
      const tick = (start: number) => {
        w.frameStarts.push(start);
        requestAnimationFrame(tick);
      };
      requestAnimationFrame(tick);
      new MutationObserver((records) => {
        // A face drawn over a number during the drag (live-numbers.ts) is not a typeset.
        for (const r of records) if ((r.target as Element).classList.contains('tex') && [...r.addedNodes].some((n) => !(n as Element).classList?.contains('live-face'))) w.typesets.push(performance.now());
      }).observe(document.querySelector('[data-view="equations"]')!, { subtree: true, childList: true });
    });
    // P0 starts at y = 0: leaving it makes a constant term appear in y(t), while x₀ changes form
    // in Step 4 — two formulas that need a fresh typeset in the same frames.
    const start = (await tableText(page))[0]!.map(exactNumber);
    const [x, y] = await pressHandle(page, 'p0');
    for (let i = 1; i <= 30; i++) await page.mouse.move(x + 3 * i, y - 2 * i);
    const during = await page.evaluate(() => {
      const { frameStarts, typesets } = window as unknown as { frameStarts: number[]; typesets: number[] };
      const perFrame = new Map<number, number>();
      for (const at of typesets) {
        const frame = frameStarts.filter((start) => start <= at).length;
        perFrame.set(frame, (perFrame.get(frame) ?? 0) + 1);
      }
      return [...perFrame.values()];
    });
    await page.mouse.up();
    expect(during.reduce((a, b) => a + b, 0), 'the drag needed fresh typesets').toBeGreaterThanOrEqual(2);
    expect(Math.max(...during)).toBeLessThanOrEqual(1);
    // After the lift every formula shows the final state: the same TeX and text as a fresh page.
    const shown = () => page.locator('[data-view="equations"] .tex').evaluateAll((blocks) => blocks.map((b) => [(b as HTMLElement).dataset.tex, b.querySelector('.katex-html')?.textContent]));
    const lifted = await shown();
    // The state is saved a moment after the change; the reload typesets it from scratch.
    const stored = () => page.evaluate(() => (JSON.parse(localStorage.getItem('spline-lab:v1:lesson:lagrange') ?? '{}') as { points?: number[][] }).points?.[0] ?? null);
    const final = (await tableText(page))[0]!.map(exactNumber);
    expect(final).not.toEqual(start);
    await expect.poll(stored).toEqual(final);
    await page.reload();
    await page.waitForFunction(() => !document.querySelector('[data-view][aria-busy]'));
    expect(lifted).toEqual(await shown());
  });

  test('during a drag a shape that comes back brings back its own nodes, patched, reading as a fresh typeset', async ({ page, errors }) => {
    void errors;
    await page.setViewportSize({ width: 1280, height: 800 });
    await openLesson(page, 'representations');
    await expect(page.locator('[data-view] .tex[aria-busy]')).toHaveCount(0);
    // P = (2, 1): 4y − x² = 0, with no coefficient written before x². Any other y writes one.
    const implicit = page.locator('[data-view="equations"] .tex').nth(1);
    await expect(implicit).toHaveAttribute('data-tex', /4y - x\^\{2\} = 0/);
    await implicit.locator('.katex-html').evaluate((node) => ((node as HTMLElement & { kept?: boolean }).kept = true));
    const start = (await tableText(page))[0];
    const [x, y] = await pressHandle(page, 'P');
    for (const dy of [-6, -12, -18, -12, -6]) {
      await page.mouse.move(x, y + dy);
      await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
    }
    await expect(implicit).not.toHaveAttribute('data-tex', /4y - x\^\{2\} = 0/);
    await page.mouse.move(x + 1, y);
    await page.mouse.move(x, y);
    await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
    expect((await tableText(page))[0]).toEqual(start);
    await expect(implicit).toHaveAttribute('data-tex', /4y - x\^\{2\} = 0/);
    // The nodes it showed before the drag, not a fresh typeset's.
    expect(await implicit.evaluate((block) => (block.querySelector('.katex-html') as HTMLElement & { kept?: boolean }).kept === true)).toBe(true);
    // Away from P = (2, 1) again and lifted there: the output is a fresh typeset's, face for face.
    await page.mouse.move(x + 9, y - 9);
    await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
    // A formula typeset afresh during the drag has no MathML yet, so it is busy and not compared here; the reload compares all.
    await expectSameTextOnLift(page, 1);
    const shown = () => page.locator('[data-view="equations"] .tex').evaluateAll((blocks) => blocks.map((b) => [(b as HTMLElement).dataset.tex, b.querySelector('.katex-html')?.textContent]));
    const lifted = await shown();
    const final = (await tableText(page))[0];
    const stored = () => page.evaluate(() => (JSON.parse(localStorage.getItem('spline-lab:v1:lesson:representations') ?? '{}') as { points?: number[][] }).points?.[0] ?? null);
    await expect.poll(stored).toEqual(final!.map(exactNumber));
    await page.reload();
    await page.waitForFunction(() => !document.querySelector('[data-view][aria-busy]'));
    expect(lifted).toEqual(await shown());
  });

  test('during a drag a formula out of sight waits, busy, and catches up in sight or on the lift', async ({ page, errors }) => {
    void errors;
    await page.setViewportSize({ width: 1280, height: 800 });
    await openLesson(page, 'catmull-rom');
    // At this size the x equations begin in view and the y equations lie below it.
    const formulas = page.locator('[data-view="equations"] .tex');
    const [xBlock, yBlock] = [formulas.nth(0), formulas.nth(1)];
    const inView = (block: typeof xBlock) => block.evaluate((node) => node.getBoundingClientRect().top < innerHeight);
    expect([await inView(xBlock), await inView(yBlock)]).toEqual([true, false]);
    const start = [await xBlock.getAttribute('data-tex'), await yBlock.getAttribute('data-tex')];
    // p0 sets the tangent at p1, so a row of each formula changes.
    const [x, y] = await pressHandle(page, 'p0');
    for (let i = 1; i <= 6; i++) await page.mouse.move(x + 9 * i, y - 7 * i);
    await expect(xBlock).not.toHaveAttribute('data-tex', start[0]!);
    await expect(xBlock).not.toHaveAttribute('aria-busy');
    await expect(yBlock).toHaveAttribute('aria-busy', 'true');
    expect(await yBlock.getAttribute('data-tex')).toBe(start[1]);
    // Scrolled into view while the pointer is still down, it catches up.
    await yBlock.evaluate((node) => node.scrollIntoView({ block: 'center' }));
    await expect(yBlock).not.toHaveAttribute('aria-busy');
    await expect(yBlock).not.toHaveAttribute('data-tex', start[1]!);
    await page.evaluate(() => scrollTo(0, 0));
    for (let i = 7; i <= 9; i++) await page.mouse.move(x + 9 * i, y - 7 * i);
    await expect(yBlock).toHaveAttribute('aria-busy', 'true');
    await page.mouse.up();
    await expect(page.locator('[data-view] [aria-busy]')).toHaveCount(0);
    const lifted = await formulas.evaluateAll((blocks) => blocks.map((b) => (b as HTMLElement).dataset.tex));
    await page.waitForTimeout(400);
    await page.reload();
    await page.waitForFunction(() => !document.querySelector('[data-view][aria-busy]'));
    expect(await formulas.evaluateAll((blocks) => blocks.map((b) => (b as HTMLElement).dataset.tex))).toEqual(lifted);
  });

  test('during a drag a changed number is drawn by a face over its own room, and the lift shows plain digits reading the same', async ({ page, errors }) => {
    void errors;
    const [x, y] = await dragOnWideScreen(page, 'catmull-rom', 'p1', [4, -3], 12);
    await expect.poll(() => page.locator('[data-view] .tex .live-room').count()).toBeGreaterThan(3);
    await lendFaceHelpers(page);
    // Each face's text stands where the number's own digits do: centred on them, on their line;
    // and each face is over one number.
    const placed = await page.evaluate(() => {
      const { faceOver, faceOffset, hiddenNumbers } = window as unknown as FaceHelpers;
      const numbers = hiddenNumbers();
      const misplaced = numbers.flatMap((span) => {
        const face = faceOver(span);
        if (!face) return [`${span.textContent}: no face`];
        const off = faceOffset(span, face);
        return off > 0.05 ? [`${span.textContent} → ${face.textContent}: ${off.toFixed(2)} px`] : [];
      });
      return { misplaced, numbers: numbers.length, faces: new Set(numbers.map(faceOver)).size, all: document.querySelectorAll('[data-view] [data-tex] > .live-face').length };
    });
    expect(placed.misplaced).toEqual([]);
    expect(placed.faces).toBe(placed.numbers);
    expect(placed.all).toBe(placed.numbers);
    // A room grows when a value needs more of it, and never shrinks while the pointer is down.
    await page.evaluate(() => {
      (window as unknown as { rooms: Map<Element, number> }).rooms = new Map((window as unknown as FaceHelpers).hiddenNumbers().map((s) => [s, s.getBoundingClientRect().width]));
    });
    for (let i = 1; i <= 12; i++) await page.mouse.move(x + 48 - 7 * i, y - 36 + 5 * i);
    // Still pressed, the page catches up with the last move (fresh typesets go one per frame).
    await page.waitForTimeout(300);
    const shrunk = await page.evaluate(() => [...(window as unknown as { rooms: Map<Element, number> }).rooms].filter(([s, w]) => s.isConnected && s.classList.contains('live-room') && s.getBoundingClientRect().width < w - 0.01).length);
    expect(shrunk).toBe(0);
    await expectSameTextOnLift(page, 3);
  });

  test('during a drag a matrix entry that changes form is drawn by a face over its own room, on its own baseline', async ({ page, errors }) => {
    void errors;
    // p0's x is 1/4: moving it passes whole numbers and fractions, so the x vector's and the
    // coefficients' entries change form.
    const [x, y] = await dragOnWideScreen(page, 'bezier', 'p0', [3, -2], 24);
    await expect.poll(() => page.locator('[data-view] .tex .live-entry').count()).toBeGreaterThan(1);
    await page.waitForTimeout(300);
    /** Each entry's room and face: where each one's content stands, and the baseline each sets it on. */
    const entries = () =>
      page.locator('[data-view] .tex .live-entry').evaluateAll((wrappers) =>
        wrappers.map((wrapper) => {
          const [room, face] = [wrapper.querySelector(':scope > .live-room')!, wrapper.querySelector(':scope > .live-face')!];
          const line = face.firstElementChild!;
          const box = (node: Node) => {
            const range = document.createRange();
            range.selectNodeContents(node);
            const { left, right } = range.getBoundingClientRect();
            return { left, right };
          };
          /** A box of no size on the line's baseline, after what it holds. */
          const baseline = (node: Element) => {
            const probe = document.createElement('span');
            probe.style.cssText = 'display:inline-block;width:0;height:0;vertical-align:baseline';
            node.append(probe);
            const y = probe.getBoundingClientRect().bottom;
            probe.remove();
            return y;
          };
          const { left, right, width } = wrapper.getBoundingClientRect();
          const faceBox = face.getBoundingClientRect();
          return { roomBox: box(room), faceBox: box(line), width, sideways: Math.max(Math.abs(faceBox.left - left), Math.abs(faceBox.right - right)), lower: baseline(line) - baseline(room) };
        }),
      );
    const held = await entries();
    // Each face covers its room exactly, and sets the entry on the room's own baseline.
    expect(Math.max(...held.map((e) => e.sideways))).toBeLessThan(0.05);
    expect(Math.max(...held.map((e) => Math.abs(e.lower)))).toBeLessThan(0.05);
    // As the value changes the room keeps the widest form so far: never narrower than the face's entry.
    for (let i = 1; i <= 30; i++) await page.mouse.move(x + 72 - 5 * i, y - 48 + 3 * i);
    await page.waitForTimeout(300);
    const later = await entries();
    expect(later.length).toBeGreaterThanOrEqual(held.length);
    for (const e of later) {
      expect(e.faceBox.left).toBeGreaterThanOrEqual(e.roomBox.left - 0.5);
      expect(e.faceBox.right).toBeLessThanOrEqual(e.roomBox.right + 0.5);
    }
    const widths = held.map((e) => e.width);
    expect(later.slice(0, held.length).every((e, i) => e.width >= widths[i]! - 0.01)).toBe(true);
    // The faces stretch no formula block in sight (held during the drag, it would grow to take
    // them in): each is as tall as when the lift shows the same numbers.
    const heights = () => page.locator('[data-view] .tex').evaluateAll((blocks) => blocks.map((b) => (b.closest('[aria-busy]') ? null : b.getBoundingClientRect().height)));
    const whileHeld = await heights();
    // The x and y systems of the basis matrix.
    await expectSameTextOnLift(page, 2);
    const lifted = await heights();
    expect(Math.max(...whileHeld.map((h, i) => (h === null ? 0 : Math.abs(h - lifted[i]!))))).toBeLessThan(0.5);
  });

  test('a drag started while the maths below the first screen is still being typeset leaves what a fresh page shows', async ({ page, errors }) => {
    void errors;
    await page.setViewportSize({ width: 1280, height: 800 });
    // A slow machine: each task the page sets for later comes a third of a second later, so the
    // catch-up below the first screen is still going on when the point is pressed.
    await page.addInitScript(() => {
      const later = window.setTimeout;
      window.setTimeout = ((run: () => void, ms?: number) => later(run, Math.max(ms ?? 0, 300))) as typeof window.setTimeout;
    });
    // The premise: some panel or formula below the screen has not been typeset yet when the point
    // is pressed. On a fast moment the catch-up can still win the race: then the page is opened again.
    let pressed: [number, number] | null = null;
    for (let attempt = 0; attempt < 3 && !pressed; attempt++) {
      await page.goto('./');
      await page.evaluate(() => localStorage.clear());
      await page.goto('./#/catmull-rom');
      const at = await pressHandle(page, 'p2');
      if ((await page.locator('[data-view][aria-busy]').count()) > 0) pressed = at;
      else await page.mouse.up();
    }
    expect(pressed, 'a panel below the screen was still waiting when the point was pressed').not.toBeNull();
    const [x, y] = pressed!;
    for (let i = 1; i <= 6; i++) await page.mouse.move(x + 8 * i, y + 5 * i);
    await page.mouse.up();
    await expect(page.locator('[data-view][aria-busy], [data-view] [aria-busy]')).toHaveCount(0);
    const formulas = page.locator('[data-view] [data-tex]');
    const shown = () => formulas.evaluateAll((blocks) => blocks.map((b) => (b as HTMLElement).dataset.tex));
    const lifted = await shown();
    expect(lifted.every((tex) => tex)).toBe(true);
    await expect.poll(() => page.evaluate(() => localStorage.getItem('spline-lab:v1:lesson:catmull-rom') ?? '')).not.toBe('');
    await page.waitForTimeout(400);
    await page.reload();
    await page.waitForFunction(() => !document.querySelector('[data-view][aria-busy]'));
    expect(await shown()).toEqual(lifted);
  });

  test('no style rule selects on data-tex, which every patch rewrites (a rule on it restyled each formula block every frame)', async ({ page, errors }) => {
    void errors;
    await openLesson(page, 'catmull-rom');
    const selectors = await page.evaluate(() => {
      const all: string[] = [];
      const walk = (rules: CSSRuleList) => {
        for (const rule of rules) {
          if (rule instanceof CSSStyleRule) all.push(rule.selectorText);
          if ('cssRules' in rule) walk((rule as CSSGroupingRule).cssRules);
        }
      };
      for (const sheet of document.styleSheets) walk(sheet.cssRules);
      return all;
    });
    expect(selectors.length).toBeGreaterThan(100);
    expect(selectors.filter((s) => s.includes('data-tex'))).toEqual([]);
  });
});
