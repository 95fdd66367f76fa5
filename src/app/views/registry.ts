import type { LessonDefinition, LessonState, ViewName } from '../lesson';
import type { LessonModel } from '../model/types';

/** What a view may do besides drawing: change the one state, and link a geometry entry. */
export interface ViewContext {
  lesson: LessonDefinition;
  getState(): LessonState;
  setState(next: LessonState): void;
  /** Highlights geometry entry `index` in every view (null clears). */
  highlight(index: number | null): void;
  /** Shows (or clears) a message next to the control that produced it. */
  reportInvalid(where: HTMLElement, message: string | null): void;
}

export interface ViewInstance {
  update(model: LessonModel, state: LessonState): void;
}

export type ViewFactory = (root: HTMLElement, ctx: ViewContext) => ViewInstance;

const views = new Map<ViewName, { title: string; factory: ViewFactory }>();

export function defineView(name: ViewName, title: string, factory: ViewFactory): void {
  views.set(name, { title, factory });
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

/** Sets textContent only when it changed (keeps layout work off the drag path). */
export function setText(node: Node, text: string): void {
  if (node.textContent !== text) node.textContent = text;
}

export function setAttr(node: Element, name: string, value: string): void {
  if (node.getAttribute(name) !== value) node.setAttribute(name, value);
}
