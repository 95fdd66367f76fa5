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
const emsOf = (text: string): number => [...text].reduce((sum, c) => sum + (EMS[c] ?? 0.5), 0);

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

/**
 * Gives the numbers changed in the last frame their faces. Called at the start of a drag
 * frame, before any view writes: the layout is clean then, and reading sizes costs nothing.
 */
export function holdNumbers(): void {
  if (!due.size) return;
  const spans = [...due].filter((span) => span.isConnected && !faces.has(span));
  due.clear();
  const sizes = spans.map((span) => span.getBoundingClientRect());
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
}

onPointerLift(() => {
  due.clear();
  for (const [span, { face }] of faces) {
    span.classList.remove('live');
    span.textContent = face.textContent;
  }
  faces.clear();
});
