import { KATEX_OPTIONS as OPTIONS } from './katex-options';
import { katexNow, loadKatex } from './katex-source';
import { emsOf, fitEntry, setEntry, setNumber } from './live-numbers';
import { isPointerDown, onPointerLift } from './pointer';
import { prerenderedHtml } from './prerendered';
import { whenQuiet } from './quiet';
import { afterNextFrame, inNextTask } from './tasks';

/**
 * KaTeX into an element, cheaply enough to run on every frame of a drag.
 *
 * Unchanged TeX is skipped: most formulas (constraint and basis matrices) stay the same. TeX
 * that changed only in its numbers (coefficients, geometry entries) is patched in place
 * instead of typeset again, which would rebuild a thousand nodes and restyle, lay out and
 * paint them all:
 * - a number that keeps its form (whole, or a fraction, and its sign) gets new digits. KaTeX
 *   lays digits out by text flow and gives every digit the same height, so this is the very
 *   output a fresh typeset would give;
 * - a matrix or aligned entry that changes form (3 ↔ −³⁄₂₀) is typeset alone and swapped in
 *   (during a drag, into a face of its own: live-numbers.ts).
 *   Its row keeps its height, which differs from a fresh typeset's by at most 0.005 em;
 * - a binary + or − between terms that flips gets the other character: KaTeX sets both with the
 *   same width and spacing.
 * Anything else (a term appears or goes) is typeset afresh; during a drag, a shape the formula
 * had before comes back as its own nodes, patched (see `kept`).
 *
 * The MathML that screen readers use is built apart from what is seen: a fresh typeset makes
 * only KaTeX's HTML, and the formula carries aria-busy until its MathML is in. Both MathML that
 * is missing and MathML that patches left behind are built once the numbers have been still
 * for a moment and no pointer is down, a few formulas per task. At load the MathML was a sixth
 * of the page's work (Lagrange: 373 → 314 ms of main-thread work without it).
 */

/** A number the patcher may change: "3", "-2.5", "\tfrac{61}{20}", "-\frac{1}{4}". */
interface Value {
  tex: string;
  form: 'whole' | 'tfrac' | 'frac';
  negative: boolean;
  /** The digits as written: one number, or numerator and denominator. */
  digits: string[];
  /** An entry of a matrix or aligned block in text style: may be typeset alone when its form changes. */
  entry: boolean;
}

/** A formula's TeX read as its shape and the values and signs in it (valuesOf). */
type Parsed = ReturnType<typeof valuesOf>;

interface Slot {
  wrapper: HTMLElement;
  /** The span of each of the value's numbers, or null if they could not be told apart. */
  digits: HTMLElement[] | null;
}

interface Typeset {
  tex: string;
  display: boolean;
  /** The TeX with every value replaced by `#` and every binary sign by `±`: equal shapes differ only in those. */
  shape: string;
  values: Value[];
  /** Each value's output, or null where the output cannot be patched. */
  slots: Slot[] | null;
  /** The binary + and − between terms, in order. */
  signs: string[];
  /** Each sign's output span, or null if they could not be told apart. */
  signSlots: HTMLElement[] | null;
}

const typeset = new WeakMap<Element, Typeset>();
/** Formulas whose MathML is behind what they show (patched), or missing (typeset afresh). */
const staleMathML = new Set<HTMLElement>();
const withoutMathML = new WeakSet<HTMLElement>();
/** How long the numbers must be still before the patched formulas' MathML is rebuilt. */
const SETTLE_MS = 250;
// While a pointer is down the numbers keep changing (a drag): the MathML waits until it lifts.
onPointerLift(() => {
  if (staleMathML.size) scheduleSettle();
});

/** Commands whose first argument is a name or text, not maths: it belongs to the shape. */
const NAME_ARGUMENT = new Set(['\\htmlClass', '\\htmlData', '\\htmlId', '\\htmlStyle', '\\begin', '\\end', '\\color', '\\textcolor', '\\text', '\\textbf', '\\textit', '\\textrm', '\\mathrm', '\\operatorname']);
/** Commands whose arguments are set smaller (scripts), where an entry cannot be typeset alone. */
const SMALLER_ARGUMENTS: Record<string, number> = { '\\frac': 2, '\\tfrac': 2, '\\dfrac': 2, '\\sqrt': 1, '\\binom': 2, '^': 1, '_': 1 };
const COMMAND = /\\[A-Za-z]+|\\./y;
const BRACED = /\{[^{}]*\}/y;
const VALUE = /(-?)(?:\\(t?frac)\{(\d+)\}\{(\d+)\}|(\d+(?:\.\d+)?))/y;

function matchAt(re: RegExp, text: string, at: number): RegExpExecArray | null {
  re.lastIndex = at;
  return re.exec(text);
}

/** Splits TeX into its shape and its values, marking each value with \htmlData so its output can be found. */
function valuesOf(tex: string): { shape: string; values: Value[]; signs: string[]; marked: string } {
  let shape = '';
  let marked = '';
  const values: Value[] = [];
  const signs: string[] = [];
  let environments = 0;
  /** Open brace groups: true for the arguments of SMALLER_ARGUMENTS. */
  const groups: boolean[] = [];
  let smallerPending = 0;
  /** A minus here is a sign (KaTeX sets it as unary): start, after =, &, \\, an environment's start, a coloured entry's start. */
  let operandStart = true;
  const keep = (text: string, startsOperand = false) => {
    shape += text;
    marked += text;
    if (text.trim()) operandStart = startsOperand;
  };
  for (let i = 0; i < tex.length; ) {
    const c = tex[i]!;
    const value = c === '-' && !operandStart ? null : matchAt(VALUE, tex, i);
    if (value && !(smallerPending > 0 && !value[2])) {
      const [whole, sign, fraction, numerator, denominator, number] = value;
      values.push({
        tex: whole,
        form: fraction ? (fraction as 'tfrac' | 'frac') : 'whole',
        negative: sign === '-',
        digits: fraction ? [numerator!, denominator!] : [number!],
        entry: environments > 0 && !groups.includes(true) && smallerPending === 0,
      });
      shape += '#';
      marked += `\\htmlData{n=${values.length - 1}}{${whole}}`;
      operandStart = false;
      i += whole.length;
      continue;
    }
    if (c === '\\') {
      const command = matchAt(COMMAND, tex, i)![0];
      i += command.length;
      const argument = NAME_ARGUMENT.has(command) ? matchAt(BRACED, tex, i) : null;
      if (argument) i += argument[0].length;
      if (command === '\\begin') environments++;
      if (command === '\\end') environments--;
      // \htmlClass{g0}{ opens a coloured entry: a minus right after it is a sign.
      const coloured = (command === '\\htmlClass' || command === '\\htmlData') && tex[i] === '{';
      keep(command + (argument?.[0] ?? ''), command === '\\\\' || command === '\\begin');
      if (coloured) {
        groups.push(false);
        keep('{', true);
        i++;
      }
      smallerPending = SMALLER_ARGUMENTS[command] ?? 0;
      continue;
    }
    if (c === '{') {
      groups.push(smallerPending > 0);
      if (smallerPending > 0) smallerPending--;
      keep(c);
    } else if (c === '}') {
      groups.pop();
      keep(c);
    } else if (c === '^' || c === '_') {
      keep(c);
      smallerPending = 1;
    } else if ((c === '+' || c === '-') && !operandStart) {
      // A binary sign: + and − are set alike (same width, same spacing), so a flip is a patch.
      signs.push(c);
      shape += '±';
      marked += c;
      operandStart = true;
    } else {
      // A single-character argument (t^3) uses up one pending argument.
      if (smallerPending > 0 && c.trim()) smallerPending--;
      keep(c, c === '=' || c === '&');
    }
    i++;
  }
  return { shape, values, signs, marked };
}

/** KaTeX's output for a binary sign: the character it sets. */
const SIGN_OUTPUT: Record<string, string> = { '+': '+', '-': '\u2212' };

/** The output spans of the binary signs, in order, if they match the TeX's one for one. */
function signSpans(el: HTMLElement, signs: readonly string[]): HTMLElement[] | null {
  const spans = [...el.querySelectorAll<HTMLElement>('.katex-html .mbin')].filter((s) => s.textContent === '+' || s.textContent === '\u2212');
  return spans.length === signs.length && spans.every((s, i) => s.textContent === SIGN_OUTPUT[signs[i]!]) ? spans : null;
}

/** The spans of a value's numbers inside its output, in the value's order (a fraction's denominator comes first in the DOM). */
function digitSpans(wrapper: HTMLElement, value: Value): HTMLElement[] | null {
  const leaves = [...wrapper.querySelectorAll<HTMLElement>('span')].filter((s) => s.childElementCount === 0 && /^\d/.test(s.textContent ?? ''));
  const found = value.digits.map((d) => leaves.filter((s) => s.textContent === d));
  if (found.some((f) => f.length !== 1) || leaves.length !== value.digits.length || (value.digits.length === 2 && value.digits[0] === value.digits[1])) return null;
  // A sign must have come out unary, as the value typeset alone would set it.
  if (value.negative && !(wrapper.firstElementChild?.classList.contains('mord') && wrapper.firstElementChild.textContent === '−')) return null;
  return found.map((f) => f[0]!);
}

/** Typesets `el` afresh: from the build's HTML if it made this formula, else with KaTeX; false if KaTeX is not here yet. */
function typesetAfresh(el: HTMLElement, tex: string, display: boolean): boolean {
  const { shape, values, signs, marked } = valuesOf(tex);
  const html = prerenderedHtml(marked, display);
  const katex = katexNow();
  if (html === undefined && !katex) return false;
  const last = typeset.get(el);
  if (!last) watchSight(el);
  else if (isPointerDown()) keep(el, last);
  el.dataset.tex = tex;
  if (html === undefined) katex!.render(marked, el, { ...OPTIONS, displayMode: display, output: 'html' });
  else el.innerHTML = html;
  const wrappers = el.querySelectorAll<HTMLElement>('.katex-html [data-n]');
  let slots: Slot[] | null = wrappers.length === values.length ? [] : null;
  wrappers.forEach((wrapper) => {
    const n = Number(wrapper.dataset.n);
    if (slots && values[n]) slots[n] = { wrapper, digits: digitSpans(wrapper, values[n]) };
    else slots = null;
  });
  typeset.set(el, { tex, display, shape, values, slots, signs, signSlots: signSpans(el, signs) });
  withoutMathML.add(el);
  el.setAttribute('aria-busy', 'true');
  staleMathML.add(el);
  scheduleSettle();
  return true;
}

/**
 * Entries typeset alone so far, by TeX. A drag snaps points to a grid, so the same few entries
 * come back again and again: a copy of their nodes costs a tenth of typesetting them.
 */
const entryTypeset = new Map<string, readonly Element[]>();
const ENTRIES_KEPT = 500;

/** A matrix entry typeset alone (KaTeX is here: see `alone`): its nodes, to stand in the entry's place. */
function entryNodes(value: Value): Element[] {
  let nodes = entryTypeset.get(value.tex);
  if (!nodes) {
    const scratch = document.createElement('span');
    katexNow()!.render(value.tex, scratch, { ...OPTIONS, displayMode: false, output: 'html' });
    nodes = [...scratch.querySelectorAll('.katex-html > .katex-base > *, .katex-html > *:not(.katex-base)')].filter((n) => !n.classList.contains('katex-strut') && !n.classList.contains('katex-base'));
    if (entryTypeset.size >= ENTRIES_KEPT) entryTypeset.clear();
    entryTypeset.set(value.tex, nodes);
  }
  return nodes.map((node) => node.cloneNode(true) as Element);
}

/** How wide an entry typeset alone is, in ems: a text-style fraction sets its parts at 0.7, between null delimiters of 0.12. */
function entryEms(value: Value): number {
  const sign = value.negative ? emsOf('\u2212') : 0;
  return sign + (value.form === 'whole' ? emsOf(value.digits[0]!) : 0.24 + 0.7 * Math.max(...value.digits.map(emsOf)));
}

type Change = { value: Value; old: Value; slot: Slot };
const changesTo = (last: Typeset, values: Value[]): Change[] =>
  values.map((value, n) => ({ value, old: last.values[n]!, slot: last.slots![n]! })).filter(({ value, old }) => value.tex !== old.tex);
const digitsOnly = ({ value, old, slot }: Change) => value.form === old.form && value.negative === old.negative && slot.digits !== null;
// Typesetting an entry alone needs KaTeX, which loads after the first screen.
const alone = ({ value, old }: Change) => old.entry && value.form !== 'frac' && old.form !== 'frac' && katexNow() !== undefined;

/** Whether `last`, of the same shape, can be patched to show `next`: it has its value slots, and every value and sign that changes can be. */
function canPatch(last: Typeset, next: Parsed): boolean {
  if (!last.slots) return false;
  const signsChange = next.signs.some((sign, i) => sign !== last.signs[i]);
  return !(signsChange && !last.signSlots) && changesTo(last, next.values).every((c) => digitsOnly(c) || alone(c));
}

/** Patches `el`, showing `last`, to show `tex` (its values and signs `next`; canPatch said it can be). */
function patchTo(el: HTMLElement, last: Typeset, tex: string, next: Parsed): void {
  patch(last, next.values);
  next.signs.forEach((sign, i) => {
    if (sign !== last.signs[i]) setNumber(last.signSlots![i]!, SIGN_OUTPUT[sign]!);
  });
  last.tex = tex;
  last.values = next.values;
  last.signs = next.signs;
  el.dataset.tex = tex;
  staleMathML.add(el);
  scheduleSettle();
}

/** Patches `last` to show `values` (canPatch said it can be). */
function patch(last: Typeset, values: Value[]): void {
  for (const change of changesTo(last, values)) {
    const { value, slot } = change;
    if (digitsOnly(change)) {
      value.digits.forEach((d, k) => setNumber(slot.digits![k]!, d));
      if (value.entry) fitEntry(slot.wrapper, () => entryEms(value));
    } else {
      slot.digits = digitSpans(setEntry(slot.wrapper, entryNodes(value), entryEms(value)), value);
    }
  }
}

/** Builds the MathML of formulas patched or typeset afresh (screen readers read it, and no one sees it), SLICE_MS of them per task. */
function settle(): void {
  if (isPointerDown()) return;
  const katex = katexNow();
  if (!katex) return afterKatex(scheduleSettle);
  const until = performance.now() + SLICE_MS;
  for (const el of staleMathML) {
    if (performance.now() >= until) {
      inNextTask(settle);
      return;
    }
    staleMathML.delete(el);
    const last = typeset.get(el);
    // A block taken out of the page gets its MathML once it is drawn again (renderTeX).
    if (!last || !el.isConnected) continue;
    const shown = el.querySelector('.katex');
    const scratch = document.createElement('span');
    katex.render(last.tex, scratch, { ...OPTIONS, displayMode: last.display, output: 'mathml' });
    const fresh = scratch.querySelector('math');
    const math = shown?.querySelector(':scope > .katex-mathml > math');
    if (math && fresh) math.replaceWith(fresh);
    else if (shown && fresh) {
      // Where KaTeX puts it when it makes both: first in the formula, beside the HTML.
      const wrapper = document.createElement('span');
      wrapper.className = 'katex-mathml';
      wrapper.append(fresh);
      shown.prepend(wrapper);
    }
    // Without either (KaTeX's error text in place of a formula), there is no MathML to wait for.
    withoutMathML.delete(el);
    if (!postponed.has(el) && !queued.has(el)) el.removeAttribute('aria-busy');
  }
}

const scheduleSettle = whenQuiet(SETTLE_MS, settle);

/** Runs `run` once KaTeX is here, loading it if need be (a failure is the page's to report). */
function afterKatex(run: () => void): void {
  loadKatex().then(run, () => undefined);
}

/** Formulas wait, queued, for KaTeX: the drain stops until it is here. */
let awaitingKatex = false;
function waitForKatex(el: HTMLElement, tex: string, display: boolean): void {
  queue(el, tex, display);
  if (awaitingKatex) return;
  awaitingKatex = true;
  afterKatex(() => {
    awaitingKatex = false;
    if (!drainDue) drain();
  });
}

let beforeFirst: (() => void) | null = null;
/** Runs `prepare` once, just before the first formula is typeset (app/fonts.ts registers its faces so). */
export function beforeFirstFormula(prepare: () => void): void {
  beforeFirst = prepare;
}

/**
 * While a pointer is down, at most this many formulas are typeset afresh per frame; the others
 * keep their last output and wait for the next frame. A fresh typeset of a large formula takes
 * 10–30 ms here, and two in one frame (a term appears in two formulas at once) drop a frame.
 * Patches are not limited: they cost a fraction of a millisecond.
 */
const FRESH_PER_FRAME = 1;
let freshThisFrame = 0;
const postponed = new Map<HTMLElement, { tex: string; display: boolean }>();
function typesetPostponed(): void {
  for (const [el, { tex, display }] of [...postponed]) renderTeX(el, tex, display);
}
/**
 * A frame runs its pointer events, then its frame callbacks: a drag is drawn in the first, and
 * this callback, the frame's last script, spends what is left of the allowance on the formulas
 * that waited before it renews it for the next frame.
 */
let nextFrame = 0;
const onNextFrame = () => {
  if (!nextFrame) {
    nextFrame = requestAnimationFrame(() => {
      nextFrame = 0;
      typesetPostponed();
      freshThisFrame = 0;
    });
  }
};
onPointerLift(typesetPostponed);

/**
 * While a pointer is down, a formula out of sight waits too, as a panel out of sight does
 * (waiting.ts): its numbers would be laid out every frame for no one. A panel half in view
 * has formulas out of it (Catmull-Rom's y equations at 1280×800). A waiting formula is marked
 * busy, and catches up as it comes into view or the pointer lifts.
 */
const outOfSight = new WeakSet<Element>();
let sight: IntersectionObserver | null = null;
function watchSight(el: HTMLElement): void {
  sight ??= new IntersectionObserver((entries) => {
    for (const { target, isIntersecting } of entries) {
      if (!isIntersecting) {
        outOfSight.add(target);
        continue;
      }
      outOfSight.delete(target);
      // In the next frame's callback, within its allowance: this report comes late in a frame
      // whose allowance may be spent.
      if (postponed.has(target as HTMLElement)) onNextFrame();
    }
  });
  sight.observe(el);
}

/**
 * Opening a lesson, work waits for the tasks after the first screen so the page answers a drag
 * or a key between them (as waiting.ts does for whole panels):
 * - the first screen is typeset at once. In a panel that reaches below the screen, a display
 *   formula whose top is below the screen's bottom waits, and so does every formula after it in
 *   that panel (a view draws from the top down). Only display formulas are asked, each once:
 *   asking is a layout;
 * - a panel brought up after it typesets formulas afresh for SLICE_MS at most (and at least
 *   one), and the rest in the tasks after it: a panel of three large formulas was one task of
 *   150 ms, which a drag started then had to wait out.
 * The waiting formulas are typeset from the task after the next frame on (tasks.ts). A waiting
 * formula and its panel carry aria-busy until it is typeset.
 */
interface Scope {
  /** The first screen: the panels found to reach below it (their later formulas wait). Null for a panel brought up later. */
  belowIn: Set<Element> | null;
  /** Until when fresh typesets go ahead; after it they wait (panels brought up later). */
  until: number;
}
/** How long a task spends on fresh typesets when it may wait: short enough that a drag starting meanwhile is not held up. */
const SLICE_MS = 8;
let scope: Scope | null = null;
/** Formulas waiting for a later task, with their panel. */
const queued = new Map<HTMLElement, Element>();
let drainDue = false;
function drain(): void {
  drainDue = false;
  if (isPointerDown()) return;
  const until = performance.now() + SLICE_MS;
  let sliced = false;
  for (const el of [...queued.keys()]) {
    const waiting = postponed.get(el);
    if (waiting) renderTeX(el, waiting.tex, waiting.display);
    if ((sliced = performance.now() >= until)) break;
  }
  // What is left waits for KaTeX, unless the slice ran out first.
  if (queued.size && (sliced || !awaitingKatex)) {
    drainDue = true;
    inNextTask(drain);
  }
}

function inScope(within: Scope, draw: () => void): void {
  scope = within;
  try {
    draw();
  } finally {
    scope = null;
  }
  if (queued.size && !drainDue) {
    drainDue = true;
    afterNextFrame(drain);
  }
}

/** Runs `draw` (a lesson's first render); the formulas it leaves below the screen are typeset after the next frame, SLICE_MS of them per task. */
export function drawFirstScreen(draw: () => void): void {
  inScope({ belowIn: new Set(), until: Infinity }, draw);
}

/** Runs `draw` (a panel brought up after the first screen): the formulas it typesets afresh after the first SLICE_MS wait for the next tasks. */
export function typesetInSteps(draw: () => void): void {
  inScope({ belowIn: null, until: performance.now() + SLICE_MS }, draw);
}

const panelOf = (el: HTMLElement): Element => el.closest('[data-view]') ?? document.body;

function queue(el: HTMLElement, tex: string, display: boolean, panel = panelOf(el)): void {
  postponed.set(el, { tex, display });
  queued.set(el, panel);
  el.setAttribute('aria-busy', 'true');
  panel.setAttribute('aria-busy', 'true');
}

/** Whether a formula of the first render is below the screen (see drawFirstScreen); the panels found so far are `belowIn`. */
function belowFirstScreen(belowIn: Set<Element>, panel: Element, el: HTMLElement, display: boolean): boolean {
  if (belowIn.has(panel)) return true;
  if (!display || el.getBoundingClientRect().top < window.innerHeight) return false;
  belowIn.add(panel);
  return true;
}

/**
 * During a drag, what a formula showed before it changed shape, by shape. A drag goes back and
 * forth, so a shape comes back (y = t² and y = 2t² as P crosses a whole y): its nodes, faces
 * and all, are swapped back in and patched rather than typeset afresh.
 * Dropped when the pointer lifts, with the faces.
 */
const kept = new Map<HTMLElement, Map<string, { nodes: ChildNode[]; last: Typeset }>>();
const KEPT_PER_FORMULA = 8;
onPointerLift(() => kept.clear());
const shapeKey = (display: boolean, shape: string) => `${display}:${shape}`;

function keep(el: HTMLElement, last: Typeset): void {
  const shapes = kept.get(el) ?? new Map<string, { nodes: ChildNode[]; last: Typeset }>();
  if (shapes.size >= KEPT_PER_FORMULA) shapes.clear();
  shapes.set(shapeKey(last.display, last.shape), { nodes: [...el.childNodes], last });
  kept.set(el, shapes);
}

/** Swaps in what `el` showed when it last had the shape of `next` and patches it to `tex`; false if it never had that shape. */
function swapKept(el: HTMLElement, tex: string, display: boolean, next: Parsed): boolean {
  const shapes = kept.get(el);
  const back = shapes?.get(shapeKey(display, next.shape));
  const last = typeset.get(el);
  if (!back || !last || !canPatch(back.last, next)) return false;
  keep(el, last);
  el.replaceChildren(...back.nodes);
  typeset.set(el, back.last);
  patchTo(el, back.last, tex, next);
  // What it shows was typeset during this drag, with no MathML yet, or before it, with MathML the patch leaves stale.
  if (el.querySelector('.katex-mathml')) {
    withoutMathML.delete(el);
    markCurrent(el);
  } else {
    withoutMathML.add(el);
    el.setAttribute('aria-busy', 'true');
  }
  return true;
}

/** The formula shows its TeX (or is about to, in this call): neither it nor a panel waiting only for it is busy. */
function markCurrent(el: HTMLElement): void {
  if (!withoutMathML.has(el)) el.removeAttribute('aria-busy');
  const panel = queued.get(el);
  if (!panel) return;
  queued.delete(el);
  if (![...queued.values()].includes(panel)) panel.removeAttribute('aria-busy');
}

export function renderTeX(el: HTMLElement, tex: string, display = true): void {
  postponed.delete(el);
  const last = typeset.get(el);
  if (scope?.belowIn && !last) {
    const panel = panelOf(el);
    if (belowFirstScreen(scope.belowIn, panel, el, display)) {
      queue(el, tex, display, panel);
      return;
    }
  }
  const shown = last?.tex === tex && last.display === display;
  if (last && !shown && isPointerDown() && outOfSight.has(el)) {
    postponed.set(el, { tex, display });
    if (!el.hasAttribute('aria-busy')) el.setAttribute('aria-busy', 'true');
    return;
  }
  markCurrent(el);
  if (shown) {
    if (withoutMathML.has(el) && !staleMathML.has(el)) {
      staleMathML.add(el);
      scheduleSettle();
    }
    return;
  }
  // Read for a patch, and during a drag for a shape kept from before, too.
  const next = last && (last.slots || isPointerDown()) ? valuesOf(tex) : null;
  if (next && last!.display === display && next.shape === last!.shape && canPatch(last!, next)) {
    patchTo(el, last!, tex, next);
    return;
  }
  if (isPointerDown()) {
    if (next && swapKept(el, tex, display, next)) return;
    onNextFrame();
    if (freshThisFrame >= FRESH_PER_FRAME) {
      postponed.set(el, { tex, display });
      return;
    }
    freshThisFrame++;
  }
  if (scope && performance.now() >= scope.until) {
    queue(el, tex, display);
    return;
  }
  if (beforeFirst) {
    const prepare = beforeFirst;
    beforeFirst = null;
    prepare();
  }
  if (!typesetAfresh(el, tex, display)) waitForKatex(el, tex, display);
}

/** Wraps TeX so its colour and hover highlight follow geometry entry `index`. */
export function geometryTeX(index: number, tex: string): string {
  return `\\htmlClass{g${index}}{${tex}}`;
}

/**
 * A list of formulas, "a = 1,\; b = 2", that a narrow screen breaks only between items, never
 * after an "=" inside one: each item is a group, with an \allowbreak after its comma. TeX that
 * starts an environment is returned as it is.
 */
export function breakableList(tex: string): string {
  return tex.startsWith('\\begin') ? tex : `{${tex.replace(/,\\(;|quad|qquad)/g, '},\\allowbreak\\$1{')}}`;
}

/** A short TeX label (p_{i-1}, B_{0,3}, P'(0)) in words a screen reader says well: "p sub i-1". */
export function texLabelText(tex: string): string {
  return tex.replace(/_\{([^}]*)\}|_(\w)/g, (_, group: string | undefined, single: string | undefined) => ` sub ${group ?? single}`).replace(/[{}]/g, '');
}

/** `\begin{pmatrix} … \end{pmatrix}` from rows of TeX cells. */
export function matrixTeX(rows: readonly (readonly string[])[], env = 'bmatrix'): string {
  return `\\begin{${env}} ${rows.map((r) => r.join(' & ')).join(' \\\\ ')} \\end{${env}}`;
}

/** Exact string such as "-1/2" to TeX. */
export function fractionTeX(value: string): string {
  const m = /^(-?)(\d+)\/(\d+)$/.exec(value);
  return m ? `${m[1]}\\tfrac{${m[2]}}{${m[3]}}` : value;
}
