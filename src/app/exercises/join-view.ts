/**
 * The figure beside a grid answer (GridFigure, e.g. the continuity exercise's two segments):
 * the grid's fields and the figure's handles are two faces of one exact state. Typing moves a
 * handle; dragging one (or the arrow keys on it, Shift for bigger steps) writes the fields. A
 * field that cannot be read says so beside the grid and the figure keeps its last good value.
 * The figure computes nothing: the scene (curve samples from the core, positions, window) comes
 * from the exercise, the view maps it to the screen.
 */
import { ParseError, readNumber, type Rational } from '../../core';
import { formatNumber, pointValueText } from '../format';
import { frameFor as fitFrame, pathFromPoints, toScreen, toWorld, type Frame } from '../views/frame';
import { handlePointer, type ViewBoxPoint } from '../views/handle-pointer';
import { el, setAttr, setAttrs, setText, svg, trackScreenScale } from '../views/registry';
import type { FigureHandle, FigureScene, GridFigure } from './registry';

const W = 400;
const H = 300;
const PAD = 14;

const frameFor = (bounds: [number, number, number, number]): Frame => fitFrame(bounds, { width: W, height: H, pad: PAD });
const fixed = (x: number) => x.toFixed(2);

/** A label `gap` units from (x, y) on the side the exercise chose, anchored so it grows away from the point. */
function labelPlace([sx, sy]: readonly [number, number], x: number, y: number, gap: number): Record<string, string> {
  return {
    x: fixed(x + sx * gap),
    y: fixed(y - sy * gap),
    dy: sy > 0.35 ? '-0.1em' : sy < -0.35 ? '0.8em' : '0.35em',
    'text-anchor': sx > 0.35 ? 'start' : sx < -0.35 ? 'end' : 'middle',
  };
}

/** `P₂(0): x 2, y 3.5`, as the lesson's curve view says it. */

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
  trackScreenScale(plot);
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

  let marksKey = '';
  function drawMarks() {
    const key = `${frame.bounds.join(',')}:${scene.marks.map((m) => (m.covered ? 1 : 0)).join('')}`;
    if (key === marksKey) return;
    marksKey = key;
    markLayer.replaceChildren(
      ...scene.marks.map((m) => {
        const g = svg('g', { class: `jv-mark g${m.color}`, 'data-mark': m.id });
        const [x, y] = toScreen(frame, m.position);
        if (m.from) {
          const [fx, fy] = toScreen(frame, m.from);
          g.append(svg('line', { class: 'jv-vector', x1: fixed(fx), y1: fixed(fy), x2: fixed(x), y2: fixed(y) }));
        }
        g.append(svg('circle', { class: m.from ? 'jv-tip' : 'jv-point', cx: fixed(x), cy: fixed(y), r: m.from ? 4 : 5 }));
        const label = svg('text', { class: 'jv-label', ...labelPlace(m.side, x, y, 12) });
        label.textContent = m.label;
        if (!m.covered) g.append(label);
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
      const [stem, , , label] = g.children as unknown as [SVGLineElement, SVGCircleElement, SVGCircleElement, SVGTextElement];
      if (h.anchor) {
        const [axs, ays] = toScreen(frame, h.anchor);
        setAttrs(stem, { x1: fixed(axs - x), y1: fixed(ays - y) });
      }
      setAttrs(label, labelPlace(h.side, 0, 0, 16));
      setText(label, h.label);
    }
  }

  function draw() {
    scene = spec.scene(values);
    if (!pointer.isDragging() && scene.bounds.join(',') !== frame.bounds.join(',')) frame = frameFor(scene.bounds);
    drawGrid();
    drawCurves();
    drawMarks();
    drawHandles();
  }

  // ----- pointer: drag a handle, or pick one and then tap where it goes

  const pointerWorld = (at: ViewBoxPoint): [number, number] => (at ? toWorld(frame, Math.min(W, Math.max(0, at[0])), Math.min(H, Math.max(0, at[1]))) : [0, 0]);
  // A touch that starts on a handle drags it; anywhere else it scrolls the page as usual.
  plot.addEventListener('touchstart', (e) => {
    if ((e.target as Element).closest('.handle')) e.preventDefault();
  }, { passive: false });
  const pointer = handlePointer(plot, figure, {
    drag: (handle, at) => {
      const next = spec.drag(values, handle, pointerWorld(at));
      if (next.some((row, i) => row.some((x, j) => !x.equals(values[i]![j]!)))) commit(next);
    },
    place: (handle, at) => {
      commit(spec.drag(values, handle, pointerWorld(at)));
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
