import { isPointerDown, onPointerLift } from './pointer';
import { el, setText } from './views/registry';

/**
 * Numbers that keep their room in a formula while a point is dragged.
 *
 * A patched number (tex.ts) is text deep inside KaTeX's nested inline tables, and Blink lays
 * out the whole formula again for it: at 1920×1080 that was half of a Catmull-Rom drag's
 * work per move. During a drag, a number that has changed once gets a face at the start of the
 * next frame: a box of the number's own size, placed over its digits, which stay in the
 * formula unseen and keep its room. A new value only changes the face's text, and a box of
 * fixed size with `contain: strict` is laid out on its own. The face is drawn in the formula's
 * block, not inside KaTeX's thirty nested boxes: Blink lays out a face a third as fast there.
 *
 * A matrix entry that changes form (3 ↔ −¹⁷⁄₄) is typeset alone (tex.ts); during a drag it gets
 * a face the same way, one that holds KaTeX's nodes rather than text.
 *
 * The room grows when a value needs more of it (the formula is laid out then) and does not
 * shrink until the pointer lifts, so nothing in the formula shifts sideways as the digits
 * change. When the pointer lifts every number shows its own digits again, as a fresh typeset
 * would. A block of plain text marked `.live-numbers` (the curve view's readout, a badge) keeps
 * its numbers the same way, rewritten at a reader's pace (liveText).
 */

interface Face {
  /** The formula's block (tex.ts's element), where the face is drawn. */
  host: HTMLElement;
  face: HTMLElement;
  /** What the room holds, in ems of KaTeX_Main. */
  ems: number;
  /** The size of one em here, in CSS pixels. */
  emPx: number;
}

/** Widths in KaTeX_Main (its font metrics): every digit is 0.5 em, the point 0.278, + and − 0.778. */
const EMS: Record<string, number> = { '.': 0.27778, '+': 0.77778, '\u2212': 0.77778 };
export const emsOf = (text: string): number => [...text].reduce((sum, c) => sum + (EMS[c] ?? 0.5), 0);

/** Each number's span (its room) and its face. */
const faces = new Map<HTMLElement, Face>();
/** Numbers changed during this drag that have no face yet: they get one at the next frame's start. */
const due = new Set<HTMLElement>();
/** Formula blocks laid out anew under their faces in this frame (a room grew, an entry was swapped in): their faces are placed again once the views have drawn. */
const shifted = new Set<HTMLElement>();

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
  setText(span, text);
  held.face.style.width = `${ems * held.emPx}px`;
  shifted.add(held.host);
}

/** Where a number's face is drawn: the formula block it is in (tex.ts), or a `.live-numbers` block of text (the curve view's readout). */
const hostOf = (node: Element): HTMLElement | null => node.closest<HTMLElement>('[data-tex], .live-numbers');

/** Where a host's own pixels start on screen, and how many screen pixels each one takes. */
interface Origin {
  x: number;
  y: number;
  scale: number;
}

/**
 * A host's origin for its faces: inside its border, scrolled with it, and scaled as the
 * presentation scales its stage (boxes are read on screen, faces are sized in the host's own pixels).
 */
function originOf(host: HTMLElement): Origin {
  const rect = host.getBoundingClientRect();
  // The used width, to the fraction of a pixel (offsetWidth's whole pixels put faces 0.3 px off); boxes are border-box.
  const ratio = rect.width / parseFloat(getComputedStyle(host).width);
  const scale = Number.isFinite(ratio) && ratio > 0 ? ratio : 1;
  return { x: rect.left + (host.clientLeft - host.scrollLeft) * scale, y: rect.top + (host.clientTop - host.scrollTop) * scale, scale };
}

/** Each host's origin, read once: a read after a write would lay the page out again. */
function originsOf(): (host: HTMLElement) => Origin {
  const origins = new Map<HTMLElement, Origin>();
  return (host) => {
    let origin = origins.get(host);
    if (!origin) origins.set(host, (origin = originOf(host)));
    return origin;
  };
}

/** Where a face goes in its host: over `rect`, the number's box on screen. */
function place(face: HTMLElement, origin: Origin, rect: DOMRect): void {
  face.style.left = `${(rect.left - origin.x) / origin.scale}px`;
  face.style.top = `${(rect.top - origin.y) / origin.scale}px`;
}

/** Removes the faces of the numbers inside `node`, whose nodes are about to be replaced. */
function dropFaces(node: Element): void {
  for (const [span, { face }] of faces) {
    if (!node.contains(span)) continue;
    face.remove();
    faces.delete(span);
  }
}

/**
 * Places the faces of the formulas laid out anew in this frame over their numbers again.
 * Called once the views have drawn: the reads lay out what the frame would lay out anyway.
 */
export function placeFaces(): void {
  if (!shifted.size) return;
  const origin = originsOf();
  const moves = [...faces].filter(([span, held]) => shifted.has(held.host) && span.isConnected).map(([span, { host, face }]) => [face, origin(host), span.getBoundingClientRect()] as const);
  shifted.clear();
  for (const [face, from, rect] of moves) place(face, from, rect);
}

/** A number in plain text: digits with a sign, a point and an exponent as formatNumber writes them. */
const NUMBER = /-?\d+(?:\.\d+)?(?:e[-+]?\d+)?/g;

/**
 * A writer of plain text into `into` (inside a `.live-numbers` block) that keeps its words and
 * writes only its numbers, each by setNumber: while the words stay, a drag changes numbers on
 * faces and the line around them is not laid out again. New words build the text anew. Its
 * callers pace their writes during a drag (the curve view's text, the shell's read views).
 */
export function liveText(into: HTMLElement): (text: string) => void {
  let words: string | null = null;
  let numbers: HTMLElement[] = [];
  /** What each number last showed: one that did not change is not written, and gets no face. */
  let shown: string[] = [];
  return (text) => {
    const values = text.match(NUMBER) ?? [];
    const between = text.split(NUMBER);
    const key = between.join('\u0000');
    if (key !== words) {
      words = key;
      dropFaces(into);
      numbers = values.map(() => el('span'));
      shown = [];
      into.replaceChildren(...between.flatMap((w, i) => [...(w ? [w] : []), ...(numbers[i] ? [numbers[i]] : [])]));
    }
    values.forEach((value, i) => {
      if (shown[i] === value) return;
      shown[i] = value;
      setNumber(numbers[i]!, value);
    });
  };
}

/** A matrix entry during a drag: its widest content so far keeps its room, a face shows the current one. */
interface EntryFace {
  /** The entry's widest form so far, unseen: it keeps the entry's room. */
  room: HTMLElement;
  /** The line inside the face that holds the entry's nodes. */
  line: HTMLElement;
  ems: number;
  emPx: number;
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
  dropFaces(held?.line ?? wrapper);
  if (!held) {
    wrapper.replaceChildren(...nodes);
    if (isPointerDown()) {
      dueEntries.add(wrapper);
      const host = hostOf(wrapper);
      if (host) shifted.add(host);
    }
    return wrapper;
  }
  held.line.replaceChildren(...nodes);
  fitEntry(wrapper, () => ems);
  return held.line;
}

/** Grows an entry's room, if it has a face, to what its face now shows (`ems` wide, asked only then). */
export function fitEntry(wrapper: HTMLElement, emsOfShown: () => number): void {
  const held = entryFaces.get(wrapper);
  if (!held) return;
  const ems = emsOfShown();
  if (ems <= held.ems) return;
  held.ems = ems;
  held.room.replaceChildren(...[...held.line.children].map((node) => node.cloneNode(true)));
  held.line.parentElement!.style.width = `${ems * held.emPx}px`;
  const host = hostOf(wrapper);
  if (host) shifted.add(host);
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
  const origin = originsOf();
  const sizes = spans.map((span) => {
    const host = hostOf(span);
    const { fontFamily, fontSize, fontStyle, fontWeight, fontVariantNumeric, color } = getComputedStyle(span);
    return { host, origin: host && origin(host), rect: span.getBoundingClientRect(), font: { fontFamily, fontSize, fontStyle, fontWeight, fontVariantNumeric, color } };
  });
  const entrySizes = entries.map((wrapper) => {
    const host = hostOf(wrapper);
    const scale = host ? origin(host).scale : 1;
    const rect = wrapper.getBoundingClientRect();
    const [width, height] = [rect.width / scale, rect.height / scale];
    const { fontSize, lineHeight } = getComputedStyle(wrapper);
    const emPx = parseFloat(fontSize);
    // Unitless, as KaTeX sets it: a fraction's smaller parts inherit the factor, not the pixels.
    return { width, height, emPx, lineHeight: lineHeight === 'normal' ? lineHeight : String(parseFloat(lineHeight) / emPx) };
  });
  spans.forEach((span, i) => {
    const { host, origin: from, rect, font } = sizes[i]!;
    const text = span.textContent ?? '';
    const ems = emsOf(text);
    if (!host || !from || !rect.width || !rect.height || !ems) return;
    const [width, height] = [rect.width / from.scale, rect.height / from.scale];
    const face = document.createElement('span');
    face.className = 'live-face';
    face.setAttribute('aria-hidden', 'true');
    face.textContent = text;
    // A line as tall as the span: its text sits on the span's own baseline.
    Object.assign(face.style, font, { width: `${width}px`, height: `${height}px`, lineHeight: `${height}px` });
    place(face, from, rect);
    span.classList.add('live-room');
    if (!host.classList.contains('live-host')) host.classList.add('live-host');
    host.append(face);
    faces.set(span, { host, face, ems, emPx: width / ems });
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
  shifted.clear();
  for (const [span, { face }] of faces) {
    span.classList.remove('live-room');
    span.textContent = face.textContent;
    face.remove();
  }
  faces.clear();
  for (const [wrapper, { line }] of entryFaces) {
    wrapper.classList.remove('live-entry');
    wrapper.replaceChildren(...line.children);
  }
  entryFaces.clear();
});
