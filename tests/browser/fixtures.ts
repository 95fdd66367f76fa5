import { test as base, expect, type Page } from '@playwright/test';

/** Every page collects console errors and uncaught exceptions; a test fails if any appear. */
export const test = base.extend<{ errors: string[] }>({
  errors: async ({ page }, use) => {
    const errors: string[] = [];
    page.on('console', (m) => {
      if (m.type() === 'error') errors.push(m.text());
    });
    page.on('pageerror', (e) => errors.push(e.message));
    await use(errors);
    expect(errors, 'console errors and uncaught exceptions').toEqual([]);
  },
});

export { expect };

/** The routes a list page links to: the contents' lessons (path ""), or the exercises ("exercises"). */
export async function routesListed(page: Page, path = ''): Promise<string[]> {
  await page.goto(`./#/${path}`);
  await expect(page.locator('main a[href^="#/"]').first()).toBeVisible();
  return page.locator('main a[href^="#/"]').evaluateAll((links) => [...new Set(links.map((a) => a.getAttribute('href')!.slice(2)))]);
}

/** Opens a lesson with a clean saved state. */
export async function openLesson(page: Page, id: string): Promise<void> {
  await page.goto('./');
  await page.evaluate(() => localStorage.clear());
  await page.goto(`./#/${id}`);
  await expect(page.locator(`[data-lesson="${id}"]`)).toBeVisible();
  // Panels below the first screen are typeset just after it (aria-busy until then).
  await expect(page.locator('[data-view][aria-busy]')).toHaveCount(0);
}

export interface FirstFramePanel {
  view: string;
  inView: boolean;
  busy: boolean;
  katex: number;
  /** Each formula block in the panel: whether its top is on the screen, whether it waits, whether it has maths. */
  formulas: { inView: boolean; busy: boolean; typeset: boolean }[];
}

/**
 * Opens lesson `id` in a new document and records what its first frame with a draggable point
 * shows, as a person would see it.
 */
export async function firstFrame(page: Page, id: string): Promise<FirstFramePanel[]> {
  await page.goto('./');
  await page.evaluate(() => localStorage.clear());
  await page.addInitScript(() => {
    const observer = new MutationObserver(() => {
      if (!document.querySelector('[data-view="curve"] .handle')) return;
      observer.disconnect();
      requestAnimationFrame(() => {
        const onScreen = (e: Element) => e.getBoundingClientRect().top < innerHeight;
        (window as unknown as { firstFrame: unknown }).firstFrame = [...document.querySelectorAll<HTMLElement>('[data-view]')].map((p) => ({
          view: p.dataset.view,
          inView: onScreen(p),
          busy: p.getAttribute('aria-busy') === 'true',
          katex: p.querySelectorAll('.katex').length,
          formulas: [...p.querySelectorAll('div.tex')].map((f) => ({ inView: onScreen(f), busy: f.getAttribute('aria-busy') === 'true', typeset: f.querySelector('.katex') !== null })),
        }));
      });
    });
    observer.observe(document, { childList: true, subtree: true });
  });
  // A new document (a hash change alone would reuse the page without the script above).
  await page.goto('about:blank');
  await page.goto(`./#/${id}`);
  return page.waitForFunction(() => (window as unknown as { firstFrame?: unknown }).firstFrame).then((h) => h.jsonValue() as Promise<FirstFramePanel[]>);
}

/**
 * Typeset markup as the DOM holds it, for comparing: style attributes as the browser writes
 * them, no empty class attribute and no xmlns on an <svg> (the HTML parser puts it in the SVG
 * namespace either way). KaTeX's render and its HTML string (which the page carries for first
 * screens) differ only in those. Runs in the page: `page.evaluate(katexMarkup, html)`.
 */
export function katexMarkup(html: string): string {
  const scratch = document.createElement('template');
  scratch.innerHTML = html;
  for (const e of scratch.content.querySelectorAll<HTMLElement>('*')) {
    if (e.getAttribute('class') === '') e.removeAttribute('class');
    if (e.hasAttribute('style')) e.setAttribute('style', e.style.cssText);
    if (e.localName === 'svg') e.removeAttribute('xmlns');
  }
  return scratch.innerHTML;
}

/** The exact coefficient strings the coefficients view shows, per axis: { x: [a,b,c,d], … }. */
export async function shownCoefficients(page: Page): Promise<Record<string, string[]>> {
  return page.locator('[data-view="coefficients"] td[data-axis]').evaluateAll((cells) => {
    const out: Record<string, string[]> = {};
    for (const c of cells as HTMLElement[]) (out[c.dataset.axis!] ??= []).push(c.dataset.value!);
    return out;
  });
}

/** Presses the pointer on the centre of curve handle `id` and leaves it down; returns where. */
export async function pressHandle(page: Page, id: string): Promise<[number, number]> {
  const handle = page.locator(`[data-view="curve"] .handle[data-id="${id}"] .handle-dot`);
  await handle.scrollIntoViewIfNeeded();
  const box = (await handle.boundingBox())!;
  const x = box.x + box.width / 2;
  const y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  return [x, y];
}

/** Drags a handle (by data-id) by a world-independent pixel offset. */
export async function dragHandle(page: Page, id: string, dx: number, dy: number): Promise<void> {
  const [x, y] = await pressHandle(page, id);
  for (let i = 1; i <= 8; i++) await page.mouse.move(x + (dx * i) / 8, y + (dy * i) / 8);
  await page.mouse.up();
}

/** The numeric table's values as typed text, row by row. */
export async function tableText(page: Page): Promise<string[][]> {
  const cells = await page.locator('[data-view="curve"] .coords input').evaluateAll((inputs) =>
    (inputs as HTMLInputElement[]).map((i) => ({ row: Number(i.dataset.row), axis: Number(i.dataset.axis), value: i.value })),
  );
  const rows: string[][] = [];
  for (const c of cells) (rows[c.row] ??= [])[c.axis] = c.value;
  return rows;
}

/** The numeric table's points, row by row. */
export async function tablePoints(page: Page): Promise<number[][]> {
  return (await tableText(page)).map((row) => row.map(Number));
}

/**
 * Stamps, from now on, when text is written inside each element that `selector` matches: once per
 * task that writes there (one write sets several numbers and their faces), at its first text
 * write. An observer would hear a write only once the rest of its task had run, up to tens of ms
 * later, so its times would jitter by the work that followed. Returns a reader of the stamps, one
 * list per element.
 */
export async function stampWrites(page: Page, selector: string): Promise<() => Promise<number[][]>> {
  await page.evaluate((selector) => {
    const roots = [...document.querySelectorAll(selector)];
    const stamps: number[][] = roots.map(() => []);
    const inTask = new Set<number>();
    (window as unknown as { writeStamps: number[][] }).writeStamps = stamps;
    for (const [proto, name] of [[CharacterData.prototype, 'data'], [Node.prototype, 'textContent'], [Node.prototype, 'nodeValue']] as const) {
      const own = Object.getOwnPropertyDescriptor(proto, name)!;
      Object.defineProperty(proto, name, {
        ...own,
        set(this: Node, value: string) {
          roots.forEach((root, i) => {
            if (inTask.has(i) || !root.contains(this)) return;
            inTask.add(i);
            stamps[i]!.push(performance.now());
            // The task's script ends before its microtasks run: later writes in it are the same write.
            queueMicrotask(() => inTask.delete(i));
          });
          own.set!.call(this, value);
        },
      });
    }
  }, selector);
  return () => page.evaluate(() => (window as unknown as { writeStamps: number[][] }).writeStamps);
}

/**
 * In the page: how far a face (live-numbers.ts) stands from the unseen digits of `span`: the
 * largest of the gaps between their centres, their tops and their heights, in pixels.
 */
function faceOffset(span: Element, face: Element): number {
  const box = (node: Node) => {
    const range = document.createRange();
    range.selectNodeContents(node);
    return range.getBoundingClientRect();
  };
  const [r, f] = [box(span), box(face)];
  return Math.max(Math.abs(r.left + r.width / 2 - (f.left + f.width / 2)), Math.abs(r.top - f.top), Math.abs(r.height - f.height));
}

/** In the page: of the faces in a number's formula block (or block of live text), the one over its digits (the nearest). */
function faceOver(span: Element): Element | null {
  const faces = [...(span.closest('[data-tex], .live-numbers')?.querySelectorAll(':scope > .live-face') ?? [])];
  return faces.sort((a, b) => faceOffset(span, a) - faceOffset(span, b))[0] ?? null;
}

/** In the page: the numbers whose digits are unseen under faces (not an entry's room, nor copies in it). */
function hiddenNumbers(): Element[] {
  return [...document.querySelectorAll('[data-view] .katex-html .live-room')].filter((span) => !span.closest('.live-entry > .live-room'));
}

/** Puts the face helpers above on the page's window, for the tests' page functions. */
export const lendFaceHelpers = (page: Page) => page.evaluate(`window.faceOffset = ${faceOffset}; window.faceOver = ${faceOver}; window.hiddenNumbers = ${hiddenNumbers};`);
export type FaceHelpers = { faceOffset: typeof faceOffset; faceOver: typeof faceOver; hiddenNumbers: typeof hiddenNumbers };
