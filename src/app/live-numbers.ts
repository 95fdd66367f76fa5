import { isPointerDown, onPointerLift } from './pointer';
import { setText } from './views/registry';

/**
 * Numbers that keep their room in a formula while a point is dragged.
 *
 * A patched number (tex.ts) is text deep inside KaTeX's nested inline tables, and Blink lays
 * out the whole formula again for it: at 1920×1080 that was half of a Catmull-Rom drag's
 * work per move. During a drag, a number that has changed once gets a face at the start of the
 * next frame: a box of the number's own size, placed over its digits, which stay in the
 * formula unseen and keep its room. A new value only changes the face's text, and a box of
 * fixed size with `contain: strict` is laid out on its own.
 *
 * A matrix entry that changes form (3 ↔ −¹⁷⁄₄) is typeset alone (tex.ts); during a drag it gets
 * a face the same way, one that holds KaTeX's nodes rather than text.
 *
 * The room grows when a value needs more of it (the formula is laid out then) and does not
 * shrink until the pointer lifts, so nothing in the formula shifts sideways as the digits
 * change. When the pointer lifts every number shows its own digits again, as a fresh typeset
 * would.
 */

interface Face {
  /** The number's digits as typeset, unseen: they keep its room. */
  room: HTMLElement;
  face: HTMLElement;
  /** What the room holds, in ems of KaTeX_Main. */
  ems: number;
  /** The size of one em here, in CSS pixels. */
  emPx: number;
}

/** Widths in KaTeX_Main (its font metrics): every digit is 0.5 em, the point 0.278, + and − 0.778. */
const EMS: Record<string, number> = { '.': 0.27778, '+': 0.77778, '\u2212': 0.77778 };
export const emsOf = (text: string): number => [...text].reduce((sum, c) => sum + (EMS[c] ?? 0.5), 0);

const faces = new Map<HTMLElement, Face>();
/** Numbers changed during this drag that have no face yet: they get one at the next frame's start. */
const due = new Set<HTMLElement>();

/** Shows `text` in a number's span (a leaf of KaTeX's output: digits, or a binary sign). */
export function setNumber(span: HTMLElement, text: string): void {
  const held = faces.get(span);
  if (!held) {
    setText(span, text);
    if (isPointerDown()) due.add(span);
    return;
  }
  setText(held.face, text);
  const ems = emsOf(text);
  if (ems <= held.ems) return;
  held.ems = ems;
  setText(held.room, text);
  held.face.style.width = `${ems * held.emPx}px`;
}

/** A matrix entry during a drag: its widest content so far keeps its room, a face shows the current one. */
interface EntryFace extends Omit<Face, 'face'> {
  /** The line inside the face that holds the entry's nodes. */
  line: HTMLElement;
}

const entryFaces = new Map<HTMLElement, EntryFace>();
/** How far an entry's face reaches past the wrapper's box, above and below, in ems. */
const REACH = 0.35;
const dueEntries = new Set<HTMLElement>();

/**
 * Shows an entry's nodes (typeset alone) in its wrapper, `ems` wide, and returns the element
 * that holds them: during a drag, from the entry's second change on, that is its face, where
 * its digits are patched (and get faces) as they are in the formula.
 */
export function setEntry(wrapper: HTMLElement, nodes: readonly Element[], ems: number): HTMLElement {
  const held = entryFaces.get(wrapper);
  if (!held) {
    wrapper.replaceChildren(...nodes);
    if (isPointerDown()) dueEntries.add(wrapper);
    return wrapper;
  }
  held.line.replaceChildren(...nodes);
  fitEntry(wrapper, ems);
  return held.line;
}

/** Grows an entry's room, if it has a face, to `ems`: what its face now shows. */
export function fitEntry(wrapper: HTMLElement, ems: number): void {
  const held = entryFaces.get(wrapper);
  if (!held || ems <= held.ems) return;
  held.ems = ems;
  held.room.replaceChildren(...[...held.line.children].map((node) => node.cloneNode(true)));
  held.line.parentElement!.style.width = `${ems * held.emPx}px`;
}

/**
 * Gives the numbers and entries changed in the last frame their faces. Called at the start of
 * a drag frame, before any view writes: the layout is clean then, and reading sizes costs nothing.
 */
export function holdNumbers(): void {
  if (!due.size && !dueEntries.size) return;
  const entries = [...dueEntries].filter((wrapper) => wrapper.isConnected && !entryFaces.has(wrapper));
  const spans = [...due].filter((span) => span.isConnected && !faces.has(span));
  due.clear();
  dueEntries.clear();
  const sizes = spans.map((span) => span.getBoundingClientRect());
  const entrySizes = entries.map((wrapper) => {
    const { width, height } = wrapper.getBoundingClientRect();
    const { fontSize, lineHeight } = getComputedStyle(wrapper);
    const emPx = parseFloat(fontSize);
    // Unitless, as KaTeX sets it: a fraction's smaller parts inherit the factor, not the pixels.
    return { width, height, emPx, lineHeight: lineHeight === 'normal' ? lineHeight : String(parseFloat(lineHeight) / emPx) };
  });
  spans.forEach((span, i) => {
    const { width, height } = sizes[i]!;
    const text = span.textContent ?? '';
    const ems = emsOf(text);
    if (!width || !height || !ems) return;
    const room = document.createElement('span');
    room.className = 'live-room';
    room.textContent = text;
    const face = document.createElement('span');
    face.className = 'live-face';
    face.textContent = text;
    // A line as tall as the span: its text sits on the span's own baseline.
    face.style.cssText = `width:${width}px;height:${height}px;line-height:${height}px`;
    span.classList.add('live');
    span.replaceChildren(room, face);
    faces.set(span, { room, face, ems, emPx: width / ems });
  });
  entries.forEach((wrapper, i) => {
    const { width, height, emPx, lineHeight } = entrySizes[i]!;
    if (!width || !height || !emPx) return;
    const room = document.createElement('span');
    room.className = 'live-room';
    room.append(...[...wrapper.children].map((node) => node.cloneNode(true)));
    const line = document.createElement('span');
    line.style.lineHeight = lineHeight;
    line.append(...wrapper.children);
    const face = document.createElement('span');
    face.className = 'live-face';
    // The face's line reaches REACH above and below the wrapper's, and is centred on it, so the
    // entry sits on the wrapper's own baseline as long as nothing in it stands taller (a text
    // fraction stands 0.14 em above). Any more, and the face would stretch the formula's block
    // below its last row while it is held.
    // In whole pixels: Blink places a line by whole pixels of half-leading.
    const reach = Math.ceil(REACH * emPx);
    const tall = height + 2 * reach;
    face.style.cssText = `width:${width}px;top:${-reach}px;height:${tall}px;line-height:${tall}px`;
    face.append(line);
    wrapper.classList.add('live-entry');
    wrapper.replaceChildren(room, face);
    entryFaces.set(wrapper, { room, line, ems: width / emPx, emPx });
  });
}

onPointerLift(() => {
  due.clear();
  dueEntries.clear();
  for (const [span, { face }] of faces) {
    span.classList.remove('live');
    span.textContent = face.textContent;
  }
  faces.clear();
  for (const [wrapper, { line }] of entryFaces) {
    wrapper.classList.remove('live-entry');
    wrapper.replaceChildren(...line.children);
  }
  entryFaces.clear();
});
