/**
 * The figure beside a grid answer (GridFigure, e.g. the continuity exercise's two segments):
 * the grid's fields and the figure's handles are two faces of one exact state. Typing moves a
 * handle; dragging one (or the arrow keys on it, Shift for bigger steps) writes the fields. A
 * field that cannot be read says so beside the grid and the figure keeps its last good value.
 * The figure computes nothing: the scene (curve samples from the core, positions, window, what
 * is off the window's scale) comes from the exercise, the view maps it to the screen. The one
 * decision it makes is screen layout: where each label goes so that none covers another or a
 * point (see layoutLabels).
 */
import { ParseError, readNumber, type Rational } from '../../core';
import { formatNumber, pointValueText } from '../format';
import { frameFor as fitFrame, pathFromPoints, toScreen, toWorld, type Frame } from '../views/frame';
import { handlePointer, type ViewBoxPoint } from '../views/handle-pointer';
import { el, setAttr, setAttrs, setText, svg, trackScreenScale } from '../views/registry';
import { clipSegment, FIGURE_BOX } from './figure-window';
import type { FigureHandle, FigureMark, FigureScene, GridFigure } from './registry';

const { width: W, height: H, pad: PAD } = FIGURE_BOX;

const frameFor = (bounds: [number, number, number, number]): Frame => fitFrame(bounds, { width: W, height: H, pad: PAD });
const fixed = (x: number) => x.toFixed(2);

/** A box in view-box units: left, top, right, bottom. */
type Rect = [number, number, number, number];
const area = (a: Rect, b: Rect) => Math.max(0, Math.min(a[2], b[2]) - Math.max(a[0], b[0])) * Math.max(0, Math.min(a[3], b[3]) - Math.max(a[1], b[1]));
const around = ([x, y]: readonly number[], r: number): Rect => [x! - r, y! - r, x! + r, y! + r];

/** A label's size: its width, and its box's top and height from the baseline, for a font of `em` units. */
interface TextSize { width: number; top: number; height: number; em: number }

/** Where a label goes: its text's x, y, dy (in em) and anchor, its box, and how far it was moved to stay inside the figure. */
interface LabelPlace { x: number; y: number; dy: number; anchor: 'start' | 'middle' | 'end'; box: Rect; shift: number }

/** Labels keep this far from the figure's edge and from each other. */
const EDGE = 3;
const SPACE = 2;

/**
 * A label `gap` units from (x, y) toward `side` (y up), anchored so it grows away from the
 * point, and moved inside the figure if it would stick out.
 */
function labelPlace([sx, sy]: readonly [number, number], x: number, y: number, gap: number, size: TextSize): LabelPlace {
  const dy = sy > 0.35 ? -0.1 : sy < -0.35 ? 0.8 : 0.35;
  const anchor = sx > 0.35 ? 'start' : sx < -0.35 ? 'end' : 'middle';
  const [lx, ly] = [x + sx * gap, y - sy * gap];
  const left = lx - (anchor === 'end' ? size.width : anchor === 'middle' ? size.width / 2 : 0);
  const top = ly + dy * size.em + size.top;
  const shiftX = Math.max(0, EDGE - left) - Math.max(0, left + size.width - (W - EDGE));
  const shiftY = Math.max(0, EDGE - top) - Math.max(0, top + size.height - (H - EDGE));
  const box: Rect = [left + shiftX, top + shiftY, left + shiftX + size.width, top + shiftY + size.height];
  return { x: lx + shiftX, y: ly + shiftY, dy, anchor, box, shift: Math.hypot(shiftX, shiftY) };
}

/** The corners of an arrowhead just outside a dot of radius r (at the origin), pointing `toward` (y up). */
function arrowPoints([tx, ty]: readonly [number, number], r: number): [[number, number], [number, number], [number, number]] {
  const [dx, dy] = [tx, -ty];
  const point = (along: number, across: number): [number, number] => [dx * along - dy * across, dy * along + dx * across];
  return [point(r + 11, 0), point(r + 2, 5), point(r + 2, -5)];
}

/** The label's own side first, then turned by more and more, at its gap and then further out. */
const TURNS = [0, 45, -45, 90, -90, 135, -135, 180].map((deg) => (deg * Math.PI) / 180);
const FARTHER = [0, 8, 18, 32, 50, 74, 104];

/** A label to place: its text, the point it names (in view-box units) and that point's radius. */
interface LabelJob {
  text: SVGTextElement;
  leader: SVGLineElement;
  at: [number, number];
  radius: number;
  side: [number, number];
  gap: number;
  /** Where the label's coordinates start (a handle's label is drawn in the handle's group). */
  origin: [number, number];
}

export interface JoinView {
  /** The figure, to place beside the grid. */
  figure: HTMLElement;
  /** Messages about fields that cannot be read, to place under the grid. */
  errors: HTMLElement;
  /** Reads every field again (after the fields were written from saved progress). */
  sync(): void;
}

const ARROWS: Record<string, [number, number]> = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] };

export function joinView(spec: GridFigure, inputs: HTMLInputElement[][], id: string): JoinView {
  let values: Rational[][] = spec.start.map((row) => [...row]);
  let scene: FigureScene = spec.scene(values);
  let frame = frameFor(scene.bounds);

  const captionId = `${id}-figure-help`;
  const plot = svg('svg', { viewBox: `0 0 ${W} ${H}`, class: 'jv-svg', role: 'group', 'aria-label': spec.label, 'aria-describedby': captionId, 'data-role': 'join-figure' });
  const gridLayer = svg('g', { class: 'grid' });
  const curveLayer = svg('g', { class: 'shapes' });
  const markLayer = svg('g', { class: 'jv-marks', 'aria-hidden': 'true' });
  const handleLayer = svg('g', { class: 'handles' });
  plot.append(gridLayer, curveLayer, markLayer, handleLayer);
  // Labels and dots are drawn larger on a small screen: measured again, and laid out again.
  trackScreenScale(plot, () => {
    sizes.clear();
    radii.clear();
    tickKey = '';
    drawHandles();
    layoutLabels();
  });
  const help = el('figcaption', { className: 'jv-help', attrs: { id: captionId }, text: 'Drag P₂(0) and the tip of P₂′(0): they snap to halves and fill in the fields. Or focus one and use the arrow keys (Shift: steps of 2), or type the values.' });
  const figure = el('figure', { className: 'jv-figure' }, plot, help);
  const errors = el('div', { className: 'jv-errors', attrs: { 'data-role': 'field-errors', id: `${id}-field-errors` } });

  // ----- fields → state

  const fieldErrors = new Map<string, string>();
  const labelOf = (i: number, j: number) => inputs[i]![j]!.getAttribute('aria-label') ?? `row ${i + 1}, column ${j + 1}`;
  function showErrors() {
    errors.replaceChildren(
      ...[...fieldErrors.entries()].map(([key, message]) => el('p', { className: 'ex-syntax', attrs: { 'data-field': key } }, message)),
    );
    inputs.forEach((row, i) =>
      row.forEach((input, j) => {
        if (fieldErrors.has(`${i}-${j}`)) {
          input.setAttribute('aria-invalid', 'true');
          input.setAttribute('aria-describedby', errors.id);
        } else if (input.getAttribute('aria-describedby') === errors.id) {
          input.removeAttribute('aria-describedby');
        }
      }),
    );
  }

  /** Takes field (i, j) into the state if it can be read; an empty field changes nothing. */
  function readField(i: number, j: number): void {
    const input = inputs[i]![j]!;
    const key = `${i}-${j}`;
    fieldErrors.delete(key);
    if (input.value.trim() === '') return;
    try {
      values[i]![j] = readNumber(input.value).value;
    } catch (e) {
      if (!(e instanceof ParseError)) throw e;
      const at = formatNumber(values[i]![j]!.toNumber());
      fieldErrors.set(key, `${labelOf(i, j)}: ${e.message}. The figure keeps the last value it could read, ${at}.`);
    }
  }

  inputs.forEach((row, i) =>
    row.forEach((input, j) =>
      input.addEventListener('input', () => {
        readField(i, j);
        showErrors();
        draw();
      }),
    ),
  );

  // ----- state → fields

  /** After a drag: every field that does not already read as the new value is written. */
  function commit(next: Rational[][]) {
    next.forEach((row, i) =>
      row.forEach((value, j) => {
        const input = inputs[i]![j]!;
        let shown: Rational | null = null;
        try {
          shown = input.value.trim() === '' ? null : readNumber(input.value).value;
        } catch (e) {
          if (!(e instanceof ParseError)) throw e;
        }
        if (shown?.equals(value)) return;
        input.value = spec.format(value);
        fieldErrors.delete(`${i}-${j}`);
        // A new value: the last check's marks no longer describe it (as when it is typed).
        delete input.parentElement!.dataset.mark;
        input.removeAttribute('aria-invalid');
      }),
    );
    values = next.map((r) => [...r]);
    showErrors();
    draw();
  }

  // ----- drawing

  let gridKey = '';
  function drawGrid() {
    const key = frame.bounds.join(',');
    if (key === gridKey) return;
    gridKey = key;
    const [x0, y0] = toWorld(frame, 0, H);
    const [x1, y1] = toWorld(frame, W, 0);
    const span = Math.max(x1 - x0, y1 - y0);
    const step = span <= 14 ? 1 : span <= 28 ? 2 : 10 ** Math.ceil(Math.log10(span / 14));
    const lines: string[] = [];
    const ticks: SVGTextElement[] = [];
    for (let x = Math.ceil(x0 / step) * step; x <= x1; x += step) {
      const [sx] = toScreen(frame, [x, 0]);
      lines.push(`M${fixed(sx)} 0V${H}`);
      // Labels along the bottom and the left edge, none cut off by the frame or on top of another.
      if (sx < 24 || sx > W - 16) continue;
      const t = svg('text', { x: fixed(sx + 3), y: H - 5, class: 'tick' });
      t.textContent = formatNumber(x);
      ticks.push(t);
    }
    for (let y = Math.ceil(y0 / step) * step; y <= y1; y += step) {
      const [, sy] = toScreen(frame, [0, y]);
      lines.push(`M0 ${fixed(sy)}H${W}`);
      if (sy < 18 || sy > H - 24) continue;
      const t = svg('text', { x: 3, y: fixed(sy - 3), class: 'tick' });
      t.textContent = formatNumber(y);
      ticks.push(t);
    }
    const [ax, ay] = toScreen(frame, [0, 0]);
    gridLayer.replaceChildren(
      svg('path', { d: lines.join(''), class: 'grid-lines' }),
      svg('path', { d: `M0 ${fixed(ay)}H${W}M${fixed(ax)} 0V${H}`, class: 'axis-lines' }),
      ...ticks,
    );
    gridLayer.setAttribute('aria-hidden', 'true');
  }

  const curveNodes = new Map<string, SVGPathElement>();
  function drawCurves() {
    for (const c of scene.curves) {
      let path = curveNodes.get(c.id);
      if (!path) {
        path = svg('path', { class: `shape ${c.role === 'given' ? 'shape-main' : 'shape-alt'}`, 'data-curve': c.id });
        curveNodes.set(c.id, path);
        curveLayer.append(path);
      }
      setAttr(path, 'd', pathFromPoints(c.points.map((p) => toScreen(frame, p))));
    }
  }

  interface MarkNode { mark: FigureMark; label: SVGTextElement; leader: SVGLineElement; at: [number, number] }
  let markNodes: MarkNode[] = [];
  let marksKey = '';
  function drawMarks() {
    const key = `${frame.bounds.join(',')}:${scene.marks.map((m) => (m.covered ? 1 : 0)).join('')}`;
    if (key === marksKey) return;
    marksKey = key;
    markNodes = [];
    markLayer.replaceChildren(
      ...scene.marks.map((m) => {
        const g = svg('g', { class: `jv-mark g${m.color}`, 'data-mark': m.id });
        const [x, y] = toScreen(frame, m.position);
        if (m.from) {
          const [fx, fy] = toScreen(frame, m.from);
          g.append(svg('line', { class: 'jv-vector', x1: fixed(fx), y1: fixed(fy), x2: fixed(x), y2: fixed(y) }));
        }
        g.append(svg('circle', { class: m.from ? 'jv-tip' : 'jv-point', cx: fixed(x), cy: fixed(y), r: m.from ? 4 : 5 }));
        const label = svg('text', { class: 'jv-label' });
        label.textContent = m.label;
        const leader = svg('line', { class: 'jv-leader', display: 'none' });
        if (!m.covered) {
          g.append(leader, label);
          markNodes.push({ mark: m, label, leader, at: [x, y] });
        }
        return g;
      }),
    );
  }

  const handleNodes = new Map<string, SVGGElement>();
  function handleNode(h: FigureHandle): SVGGElement {
    let g = handleNodes.get(h.id);
    if (g) return g;
    g = svg('g', { class: `handle handle-${h.kind} g${h.color}`, tabindex: 0, role: 'slider', 'aria-roledescription': 'draggable point', 'aria-label': h.label, 'data-id': h.id });
    g.append(
      svg('line', { class: 'handle-stem', x1: 0, y1: 0, x2: 0, y2: 0 }),
      svg('circle', { class: 'handle-hit', r: 16 }),
      svg('circle', { class: 'handle-dot', r: h.kind === 'tangent' ? 6 : 8 }),
      svg('text', { class: 'handle-label' }),
      svg('path', { class: 'jv-off', d: '' }),
      svg('line', { class: 'jv-leader', display: 'none' }),
    );
    g.addEventListener('keydown', (e) => {
      if (e.key === 'Escape') return pointer.select(null);
      const d = ARROWS[e.key];
      if (!d) return;
      e.preventDefault();
      commit(spec.step(values, h.id, d, e.shiftKey));
    });
    handleNodes.set(h.id, g);
    handleLayer.append(g);
    return g;
  }
  type HandleParts = [SVGLineElement, SVGCircleElement, SVGCircleElement, SVGTextElement, SVGPathElement, SVGLineElement];
  const partsOf = (g: SVGGElement) => g.children as unknown as HandleParts;

  function drawHandles() {
    for (const h of scene.handles) {
      const g = handleNode(h);
      const [x, y] = toScreen(frame, h.position);
      setAttr(g, 'transform', `translate(${fixed(x)} ${fixed(y)})`);
      g.classList.toggle('selected', pointer.selected() === h.id);
      const [xmin, xmax] = frame.bounds;
      const offset = h.anchor?.[0] ?? 0;
      setAttrs(g, {
        'aria-valuenow': formatNumber(h.value[0]!),
        'aria-valuemin': formatNumber(Math.min(xmin - offset, h.value[0]!)),
        'aria-valuemax': formatNumber(Math.max(xmax - offset, h.value[0]!)),
        'aria-valuetext': pointValueText(h.label, h.value),
      });
      const [stem, , dot, label, arrow] = partsOf(g);
      if (h.anchor) {
        const [axs, ays] = toScreen(frame, h.anchor);
        setAttrs(stem, { x1: fixed(axs - x), y1: fixed(ays - y) });
      }
      // Off the window's scale: an arrow out of the dot toward the true point, and the value on the label.
      setText(label, h.offScale ? `${h.label} = ${h.offScale.text}` : h.label);
      g.classList.toggle('off-scale', !!h.offScale);
      setAttr(arrow, 'd', h.offScale ? arrowPath(h.offScale.toward, radiusOf(dot)) : '');
    }
  }

  const arrowPath = (toward: readonly [number, number], r: number) => {
    const [tip, left, right] = arrowPoints(toward, r);
    return `M${fixed(tip[0])} ${fixed(tip[1])}L${fixed(left[0])} ${fixed(left[1])}L${fixed(right[0])} ${fixed(right[1])}Z`;
  };

  // ----- label layout: the view's one decision, made on the screen

  const sizes = new Map<string, TextSize>();
  const radii = new Map<SVGGraphicsElement, number>();
  /** A text's size as drawn (measured once per text and screen scale; estimated while the figure is not laid out). */
  function sizeOf(text: SVGTextElement): TextSize {
    const key = `${text.getAttribute('class')}|${text.textContent}`;
    const known = sizes.get(key);
    if (known) return known;
    const em = parseFloat(getComputedStyle(text).fontSize) || 15;
    const [x, y, dy, anchor] = ['x', 'y', 'dy', 'text-anchor'].map((name) => text.getAttribute(name));
    setAttrs(text, { x: 0, y: 0, dy: 0, 'text-anchor': 'start' });
    const box = text.isConnected ? text.getBBox() : null;
    [['x', x], ['y', y], ['dy', dy], ['text-anchor', anchor]].forEach(([name, value]) => (value === null ? text.removeAttribute(name!) : text.setAttribute(name!, value!)));
    if (!box || box.width === 0) return { width: 0.62 * em * (text.textContent ?? '').length, top: -0.8 * em, height: 1.15 * em, em };
    const size = { width: box.width, top: box.y, height: box.height, em };
    sizes.set(key, size);
    return size;
  }
  /** A dot's radius as drawn (the style scales it on small screens). */
  function radiusOf(dot: SVGGraphicsElement): number {
    const known = radii.get(dot);
    if (known) return known;
    const width = dot.isConnected ? dot.getBBox().width : 0;
    const r = width > 0 ? width / 2 : Number(dot.getAttribute('r'));
    if (width > 0) radii.set(dot, r);
    return r;
  }

  let tickBoxes: Rect[] = [];
  let tickKey = '';
  function ticksOf(): Rect[] {
    if (tickKey === gridKey && tickBoxes.length) return tickBoxes;
    tickKey = gridKey;
    tickBoxes = [...gridLayer.querySelectorAll<SVGTextElement>('text.tick')].map((t) => {
      const b = t.isConnected ? t.getBBox() : null;
      return b && b.width > 0 ? ([b.x, b.y, b.x + b.width, b.y + b.height] as Rect) : ([0, 0, 0, 0] as Rect);
    });
    return tickBoxes;
  }

  /**
   * Every label at its own side of its point if that is free, else at the best place around it:
   * turned, or further out with a leader line to the point. Each place has a cost: covering
   * another label, a point, a handle or an arrow costs most, so none does unless there is no
   * room at all; covering a tick number, crossing a curve or a tangent costs less, and so does each
   * step away from the label's own place, so a label stays near its point. The handles' labels
   * go first: they move with the student's hand, and the given points' labels make way.
   */
  function layoutLabels() {
    const jobs: LabelJob[] = [];
    const blocked: Rect[] = [];
    const lines: [[number, number], [number, number]][] = [];
    for (const h of scene.handles) {
      const g = handleNodes.get(h.id)!;
      const [, , dot, text, , leader] = partsOf(g);
      const at = toScreen(frame, h.position);
      const radius = radiusOf(dot);
      blocked.push(around(at, radius + 1));
      if (h.anchor) lines.push([toScreen(frame, h.anchor), at]);
      if (h.offScale) {
        const corners = arrowPoints(h.offScale.toward, radius);
        const [xs, ys] = [corners.map((q) => q[0] + at[0]), corners.map((q) => q[1] + at[1])];
        blocked.push([Math.min(...xs) - 1, Math.min(...ys) - 1, Math.max(...xs) + 1, Math.max(...ys) + 1]);
      }
      jobs.push({ text, leader, at, radius, side: h.side, gap: 16, origin: at });
    }
    for (const n of markNodes) jobs.push({ text: n.label, leader: n.leader, at: n.at, radius: n.mark.from ? 4 : 5, side: n.mark.side, gap: 12, origin: [0, 0] });
    for (const m of scene.marks) {
      blocked.push(around(toScreen(frame, m.position), (m.from ? 4 : 5) + 1));
      if (m.from) lines.push([toScreen(frame, m.from), toScreen(frame, m.position)]);
    }
    for (const c of scene.curves) {
      const points = c.points.map((q) => toScreen(frame, q));
      for (let i = 0; i + 1 < points.length; i++) lines.push([points[i]!, points[i + 1]!]);
    }
    const ticks = ticksOf();
    /** How much of the lines crosses a box: the length inside it. */
    const crossing = ([l, t, r, b]: Rect) => {
      let length = 0;
      for (const [p, q] of lines) {
        if (Math.max(p[0], q[0]) < l || Math.min(p[0], q[0]) > r || Math.max(p[1], q[1]) < t || Math.min(p[1], q[1]) > b) continue;
        const part = clipSegment(p, q, [l, r, t, b]);
        if (part) length += (part[1] - part[0]) * Math.hypot(q[0] - p[0], q[1] - p[1]);
      }
      return length;
    };
    for (const job of jobs) {
      const size = sizeOf(job.text);
      let best: { place: LabelPlace; cost: number; far: boolean } | null = null;
      search: for (const extra of FARTHER) {
        for (const [k, turn] of TURNS.entries()) {
          const [c, s] = [Math.cos(turn), Math.sin(turn)];
          const side: [number, number] = [job.side[0] * c - job.side[1] * s, job.side[0] * s + job.side[1] * c];
          const place = labelPlace(side, job.at[0], job.at[1], job.gap + extra, size);
          const covered = blocked.reduce((sum, b) => sum + area(place.box, b), 0);
          const ticked = ticks.reduce((sum, b) => sum + area(place.box, b), 0);
          const cost = covered * 1000 + ticked * 30 + crossing(place.box) * 10 + extra * 20 + k * 15;
          if (!best || cost < best.cost) best = { place, cost, far: extra > 0 || place.shift > 6 };
          if (cost === 0) break search;
        }
      }
      const { place, far } = best!;
      const [l, t, r, b] = place.box;
      blocked.push([l - SPACE, t - SPACE, r + SPACE, b + SPACE]);
      const [ox, oy] = job.origin;
      setAttrs(job.text, { x: fixed(place.x - ox), y: fixed(place.y - oy), dy: `${place.dy}em`, 'text-anchor': place.anchor });
      drawLeader(job, place.box, far);
    }
  }

  /** A thin line from a point to its label, when the label had to move away from it. */
  function drawLeader(job: LabelJob, box: Rect, far: boolean) {
    const [px, py] = job.at;
    const nx = Math.min(box[2], Math.max(box[0], px));
    const ny = Math.min(box[3], Math.max(box[1], py));
    const length = Math.hypot(nx - px, ny - py);
    if (!far || length < job.gap + 8) return setAttr(job.leader, 'display', 'none');
    const [ux, uy] = [(nx - px) / length, (ny - py) / length];
    const [ox, oy] = job.origin;
    setAttrs(job.leader, {
      display: 'inline',
      x1: fixed(px + ux * (job.radius + 2) - ox),
      y1: fixed(py + uy * (job.radius + 2) - oy),
      x2: fixed(nx - ux * 2 - ox),
      y2: fixed(ny - uy * 2 - oy),
    });
  }

  function draw() {
    scene = spec.scene(values);
    if (!pointer.isDragging() && scene.bounds.join(',') !== frame.bounds.join(',')) frame = frameFor(scene.bounds);
    drawGrid();
    drawCurves();
    drawMarks();
    drawHandles();
    layoutLabels();
  }

  // ----- pointer: drag a handle, or pick one and then tap where it goes

  const pointerWorld = (at: ViewBoxPoint): [number, number] => (at ? toWorld(frame, Math.min(W, Math.max(0, at[0])), Math.min(H, Math.max(0, at[1]))) : [0, 0]);
  // A touch that starts on a handle drags it; anywhere else it scrolls the page as usual.
  plot.addEventListener('touchstart', (e) => {
    if ((e.target as Element).closest('.handle')) e.preventDefault();
  }, { passive: false });
  const pointer = handlePointer(plot, figure, {
    drag: (handle, at) => {
      const next = spec.drag(values, handle, pointerWorld(at), scene);
      if (next.some((row, i) => row.some((x, j) => !x.equals(values[i]![j]!)))) commit(next);
    },
    place: (handle, at) => {
      commit(spec.drag(values, handle, pointerWorld(at), scene));
      handleNodes.get(handle)?.focus();
    },
    selected: (handle) => handleNodes.forEach((node, key) => node.classList.toggle('selected', key === handle)),
    ended: () => draw(),
  });

  const sync = () => {
    inputs.forEach((row, i) => row.forEach((_, j) => readField(i, j)));
    showErrors();
    draw();
  };
  sync();
  return { figure, errors, sync };
}
