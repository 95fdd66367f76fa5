import type { LessonDefinition, LessonState, ViewName } from '../lesson';
import type { LessonModel } from '../model/types';
import { whenQuiet } from '../quiet';

/** What a view may do besides drawing: change the one state, and link a geometry entry. */
export interface ViewContext {
  lesson: LessonDefinition;
  getState(): LessonState;
  /** `now` draws it in this task, for input that arrives once per frame (see Store.setNow). */
  setState(next: LessonState, timing?: { now: boolean }): void;
  /** Highlights geometry entry `index` in every view (null clears). */
  highlight(index: number | null): void;
  /** Shows (or clears) a message next to the control that produced it. */
  reportInvalid(where: HTMLElement, message: string | null): void;
}

export interface ViewInstance {
  update(model: LessonModel, state: LessonState): void;
  /** Lets go of what the view holds outside its panel (observers, window listeners). */
  dispose?(): void;
}

export type ViewFactory = (root: HTMLElement, ctx: ViewContext) => ViewInstance;

/**
 * How a view follows a drag: a plot is watched and is drawn every frame; maths and words are
 * read, and digits that change sixty times a second cannot be, so they follow at a reader's
 * pace (READING_PACE_MS) and catch up when the pointer lifts.
 */
export type DragPace = 'frame' | 'reading';

const views = new Map<ViewName, { title: string; factory: ViewFactory; typesets: boolean; dragPace: DragPace }>();

/** `typesets: false` declares a view that never shows a formula: an embed of such views alone loads no KaTeX. */
export function defineView(name: ViewName, title: string, factory: ViewFactory, { typesets = true, dragPace = 'frame' as DragPace } = {}): void {
  views.set(name, { title, factory, typesets, dragPace });
}

/** Whether a view may typeset a formula (an unknown one may). */
export function viewTypesets(name: ViewName): boolean {
  return views.get(name)?.typesets ?? true;
}

/** How a view follows a drag (DragPace). */
export function viewDragPace(name: ViewName): DragPace {
  return views.get(name)?.dragPace ?? 'frame';
}

export function createView(name: ViewName, root: HTMLElement, ctx: ViewContext): ViewInstance {
  const view = views.get(name);
  if (!view) throw new Error(`No view named "${name}".`);
  root.dataset.view = name;
  root.classList.add('panel', `panel-${name}`);
  const heading = document.createElement('h2');
  heading.className = 'panel-title';
  heading.textContent = ctx.lesson.viewTitles?.[name] ?? view.title;
  root.append(heading);
  return view.factory(root, ctx);
}

/** Small DOM helper: element with class and text. */
export function el<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  props: { className?: string; text?: string; attrs?: Record<string, string> } = {},
  ...children: (Node | string)[]
): HTMLElementTagNameMap[K] {
  const node = document.createElement(tag);
  if (props.className) node.className = props.className;
  if (props.text !== undefined) node.textContent = props.text;
  for (const [k, v] of Object.entries(props.attrs ?? {})) node.setAttribute(k, v);
  node.append(...children);
  return node;
}

export const SVG_NS = 'http://www.w3.org/2000/svg';

export function svg<K extends keyof SVGElementTagNameMap>(tag: K, attrs: Record<string, string | number> = {}): SVGElementTagNameMap[K] {
  const node = document.createElementNS(SVG_NS, tag);
  for (const [k, v] of Object.entries(attrs)) node.setAttribute(k, String(v));
  return node;
}

/**
 * A plot's <svg> with a width × height view box, its box kept to that shape: a slide sizes a
 * plot by the height it has left, and a box of another shape would show what lies past the
 * view box.
 */
export function plotSvg(width: number, height: number, attrs: Record<string, string | number>): SVGSVGElement {
  const plot = svg('svg', { viewBox: `0 0 ${width} ${height}`, ...attrs });
  plot.style.aspectRatio = `${width} / ${height}`;
  return plot;
}

/** Sets textContent only when it changed (keeps layout work off the drag path). */
export function setText(node: Node, text: string): void {
  if (node.textContent === text) return;
  const only = node.firstChild;
  // Changing the one text node keeps its layout object; replacing it would build a new one.
  if (only && only === node.lastChild && only.nodeType === Node.TEXT_NODE) (only as Text).data = text;
  else node.textContent = text;
}

/** One child of `parent` per text, made with `make` when there are too few, each showing its text: a drag changes the texts, and the children stay. */
export function setTexts(parent: Element, texts: readonly string[], make: () => Element): void {
  while (parent.children.length < texts.length) parent.append(make());
  while (parent.children.length > texts.length) parent.lastElementChild!.remove();
  texts.forEach((text, i) => setText(parent.children[i]!, text));
}

export function setAttr(node: Element, name: string, value: string): void {
  if (node.getAttribute(name) !== value) node.setAttribute(name, value);
}

/** Sets `hidden` only when it changes: writing the same value again still changes the attribute. */
export function setHidden(node: HTMLElement, hidden: boolean): void {
  if (node.hidden !== hidden) node.hidden = hidden;
}

/** setAttr for several attributes; numbers are written as `svg` writes them. */
export function setAttrs(node: Element, attrs: Record<string, string | number>): void {
  for (const [name, value] of Object.entries(attrs)) setAttr(node, name, String(value));
}

/**
 * Keeps `--svg-px` on a plot: view-box units per CSS pixel as it is drawn (at least 1), by its
 * width or, where a slide gives it less height than its shape needs, by its height (the drawing
 * is fitted inside its box). Hit targets and labels scale with it, so a plot drawn small on a
 * phone or a slide keeps 24 px targets and readable labels. `rescaled` runs after each change,
 * with the view-box units per CSS pixel, and after the window's, without (a presentation scales
 * its stage). Returns the function that stops it.
 */
export function trackScreenScale(plot: SVGSVGElement, rescaled?: (unitsPerPx?: number) => void): () => void {
  const observer = new ResizeObserver(([entry]) => {
    const { width, height } = entry?.contentRect ?? { width: 0, height: 0 };
    if (width <= 0 || height <= 0) return;
    const box = plot.viewBox.baseVal;
    const unitsPerPx = Math.max(box.width / width, box.height / height);
    // Rounded up: rounded to nearest, a 24-unit target came out at 23.99 px on a 390 px phone.
    plot.style.setProperty('--svg-px', (Math.ceil(Math.max(1, unitsPerPx) * 1000) / 1000).toFixed(3));
    rescaled?.(unitsPerPx);
  });
  const onWindowResize = () => rescaled?.();
  observer.observe(plot);
  if (rescaled) window.addEventListener('resize', onWindowResize);
  return () => {
    observer.disconnect();
    if (rescaled) window.removeEventListener('resize', onWindowResize);
  };
}

const SCROLL_CONTAINERS = '.panel, .tex, .derivation li';
const FOCUSABLE = 'a[href], button, input, select, textarea, [tabindex]:not([tabindex="-1"])';
const scrolls = (overflow: string) => overflow === 'auto' || overflow === 'scroll';
const OVERFLOW_CHECK_MS = 200;

/**
 * Gives a tab stop to every scroll container under `root` that overflows with nothing inside
 * to focus (a wide matrix on a phone, a long slide), so the keyboard can scroll it. Returns a
 * function to call after the content changed (it checks shortly after); layout changes check by themselves.
 */
export function keepOverflowReachable(root: HTMLElement): () => void {
  const check = () => {
    // Innermost first: a block that gets a tab stop is the focusable content of the panel around it.
    for (const box of [...root.querySelectorAll<HTMLElement>(SCROLL_CONTAINERS)].reverse()) {
      const style = getComputedStyle(box);
      const overflows = (scrolls(style.overflowX) && box.scrollWidth > box.clientWidth) || (scrolls(style.overflowY) && box.scrollHeight > box.clientHeight);
      // Controls hidden on a slide (display: none) cannot take focus: they do not count.
      const focusable = [...box.querySelectorAll(FOCUSABLE)].some((node) => node.getClientRects().length > 0);
      if (overflows && !focusable) {
        box.tabIndex = 0;
        box.dataset.scrollStop = '';
      } else if ('scrollStop' in box.dataset) {
        box.removeAttribute('tabindex');
        delete box.dataset.scrollStop;
      }
    }
  };
  // Sizes read right after a change force a layout inside the frame, and a drag changes the
  // content (and panel heights) every frame: check once it has been still for a moment instead.
  const schedule = whenQuiet(OVERFLOW_CHECK_MS, check);
  // A slide change shows and hides panels without resizing the lesson: watch each panel too.
  const observer = new ResizeObserver(schedule);
  for (const box of [root, ...root.querySelectorAll<HTMLElement>('.panel')]) observer.observe(box);
  return schedule;
}
