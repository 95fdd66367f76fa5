/**
 * Function plots against t: the blending (basis) functions with a cursor at the current t,
 * and x(t), y(t), z(t) per axis. Both draw polylines the core sampled or coefficients it solved.
 */
import { interleavedToPoints, rescalePoly, sampleCubic } from '../../core';
import { formatNumber } from '../format';
import { liveText } from '../live-numbers';
import { writtenAfterLift } from '../pointer';
import { renderTeX, texLabelText } from '../tex';
import type { LessonModel, PlotReading } from '../model/types';
import { circlePoints, niceStep, pointsAttr } from './frame';
import { defineView, el, plotSvg, setAttr, setAttrs, setHidden, setText, setTexts, svg, trackScreenScale, type ViewContext } from './registry';

const W = 480;
const H = 260;
const PAD = { left: 36, right: 12, top: 12, bottom: 26 };
/** The weights' dots on the cursor, in view-box units. */
const DOT_R = 5;

/** `count` children of `group`, kept across frames and made by `make` when more are needed (frame.ts says why they are polylines, polygons and lines). */
function keptChildren<E extends SVGElement>(group: SVGGElement, count: number, make: () => E): E[] {
  while (group.children.length < count) group.append(make());
  while (group.children.length > count) group.lastChild!.remove();
  return [...group.children] as E[];
}

/** The multiples of `step` from `lo` to `hi`, rounded so that 0.1 · 3 reads 0.3. */
function stepsWithin(lo: number, hi: number, step: number): number[] {
  const first = Math.ceil(lo / step);
  return Array.from({ length: Math.floor(hi / step) - first + 1 }, (_, i) => Number(((first + i) * step).toPrecision(12)));
}

interface Series {
  label: string;
  color: number;
  points: number[][];
}

/** Samples a blending polynomial over [t0, t1] as [t, value] pairs, with the core's sampler. */
function samplePolynomial(coefficients: readonly number[], [t0, t1]: [number, number], count = 97): number[][] {
  return interleavedToPoints(sampleCubic([[t1 - t0, t0], rescalePoly(coefficients, t0, t1)], count), 2);
}

/**
 * How a plot marks its values: the blending functions' 0 and 1 (their weights sum to 1), or
 * for coordinates, steps that fit their range, which snaps out to a step so that it holds still
 * while a point is dragged.
 */
type ValueMarks = 'zero and one' | 'steps';

function createPlot(root: HTMLElement, label: string, valueMarks: ValueMarks) {
  const plot = plotSvg(W, H, { class: 'fn-plot', role: 'img', 'aria-label': label });
  const grid = svg('g', { class: 'grid' });
  const lines = svg('g', { class: 'fn-lines' });
  const cursor = svg('line', { class: 'fn-cursor', y1: PAD.top, y2: H - PAD.bottom });
  const dots = svg('g', { class: 'fn-dots' });
  plot.append(grid, lines, cursor, dots);
  root.append(plot);
  trackScreenScale(plot);
  let gridKey = '';
  const gridLines = svg('g');
  const valueLines = svg('g');
  const valueLabels = svg('g');
  const rangeLabels = [0, 1].map(() => svg('text', { class: 'tick' }));
  grid.append(gridLines, valueLines, valueLabels, ...rangeLabels);
  return {
    draw(series: Series[], range: [number, number], t: number, marks: number[] = []) {
      const values = series.flatMap((s) => s.points.map((p) => p[1]!)).filter(Number.isFinite);
      let lo = Math.min(0, ...values);
      let hi = Math.max(1, ...values);
      // Values too far apart for a finite step keep the 0 and 1 marks.
      const step = valueMarks === 'steps' ? niceStep(hi - lo, 8) : 0;
      const stepped = step > 0 && Number.isFinite(step);
      if (stepped) [lo, hi] = [Math.floor(lo / step) * step, Math.ceil(hi / step) * step];
      const pad = (hi - lo) * 0.05;
      lo -= pad;
      hi += pad;
      const sx = (x: number) => PAD.left + ((x - range[0]) / (range[1] - range[0] || 1)) * (W - PAD.left - PAD.right);
      const sy = (y: number) => H - PAD.bottom - ((y - lo) / (hi - lo)) * (H - PAD.top - PAD.bottom);
      const key = `${range}:${lo.toFixed(3)}:${hi.toFixed(3)}:${marks}`;
      if (key !== gridKey) {
        gridKey = key;
        // The value range follows the curves during a drag: move the grid's nodes rather than rebuild them.
        const ticks = [range[0], (range[0] + range[1]) / 2, range[1], ...marks];
        keptChildren(gridLines, ticks.length, () => svg('line', { class: 'grid-lines' })).forEach((line, i) => {
          const x = sx(ticks[i]!).toFixed(1);
          setAttrs(line, { x1: x, x2: x, y1: PAD.top, y2: H - PAD.bottom });
        });
        const levels = stepped ? stepsWithin(lo, hi, step) : [0, 1];
        keptChildren(valueLines, levels.length, () => svg('line')).forEach((line, i) => {
          const y = sy(levels[i]!).toFixed(1);
          setAttrs(line, { x1: PAD.left, x2: W - PAD.right, y1: y, y2: y, class: levels[i] === 0 || !stepped ? 'axis-lines' : 'grid-lines' });
        });
        keptChildren(valueLabels, levels.length, () => svg('text', { class: 'tick value-tick' })).forEach((text, i) => {
          setAttrs(text, { x: 4, y: sy(levels[i]!) + 4 });
          setText(text, formatNumber(levels[i]!));
        });
        rangeLabels.forEach((label, k) => {
          setAttrs(label, { x: sx(range[k]!) - 4, y: H - 8 });
          setText(label, formatNumber(range[k]!));
        });
      }
      const polylines = keptChildren(lines, series.length, () => svg('polyline'));
      series.forEach((s, i) => {
        const path = polylines[i]!;
        setAttr(path, 'class', `fn-line g${s.color % 4}`);
        setAttr(path, 'points', pointsAttr(s.points.map((p) => [sx(p[0]!), sy(p[1]!)])));
      });
      const x = sx(t);
      setAttr(cursor, 'x1', x.toFixed(1));
      setAttr(cursor, 'x2', x.toFixed(1));
      return { sx, sy };
    },
    dots,
    svg: plot,
  };
}

/**
 * Writes a table of a head row and body rows, each row headed by its first cell. A drag changes
 * the values every frame and rarely the table's layout (its head and the rows' lengths): the
 * cells are built again only for that, and otherwise keep their nodes and change their text.
 */
function createTableWriter(table: HTMLTableElement, caption?: string) {
  let layout = '';
  let cells: HTMLElement[] = [];
  return (head: readonly string[], rows: readonly (readonly string[])[]) => {
    const nextLayout = JSON.stringify([head, rows.map((r) => r.length)]);
    if (nextLayout !== layout) {
      layout = nextLayout;
      // Each cell names its column, for a phone's stacked rows (styles.css, .facts).
      const body = rows.map((r) => el('tr', {}, el('th', { attrs: { scope: 'row' } }), ...r.slice(1).map((_, j) => el('td', { attrs: head[j + 1] ? { 'data-column': head[j + 1]! } : {} }))));
      table.replaceChildren(
        ...(caption ? [el('caption', { text: caption })] : []),
        // An empty corner is no header: a blank <th> would be announced as one.
        el('thead', {}, el('tr', {}, ...head.map((h) => (h ? el('th', { text: h, attrs: { scope: 'col' } }) : el('td'))))),
        el('tbody', {}, ...body),
      );
      cells = body.flatMap((tr) => [...tr.children] as HTMLElement[]);
    }
    rows.flat().forEach((text, i) => setText(cells[i]!, text));
  };
}

/**
 * The plot's text alternative: a table, hidden from sight, of each function's value at the t
 * the model read it (both ends and the middle), headed by the functions' names. A pointer drag
 * changes the values every frame and no one reads them meanwhile, so they are written when the
 * pointer lifts: laying out the hidden text was 0.27 ms of Why cubics' 1.9 ms per move.
 */
function createReadings(root: HTMLElement, caption: string) {
  const table = el('table', { attrs: { 'data-role': 'plot-readings' } });
  const wrap = el('div', { className: 'visually-hidden' }, table);
  root.append(wrap);
  const writeTable = createTableWriter(table, caption);
  const write = writtenAfterLift(([names, readings]: [string[], PlotReading[]]) => {
    const rows = readings.map((r) => [formatNumber(r.t), ...r.values.map((v) => formatNumber(v, 3))]);
    setHidden(wrap, rows.length === 0);
    writeTable(['t', ...names], rows);
  });
  return (names: string[], readings: PlotReading[] = []) => write([names, readings]);
}

/**
 * Handles on the blending plot's interior marks (knots) when the lesson can move them:
 * drag along t, or focus and use the arrow keys. The lesson's moveMark decides the new state.
 */
function createMarkHandles(plot: SVGSVGElement, ctx: ViewContext) {
  const moveMark = ctx.lesson.moveMark;
  const layer = svg('g', { class: 'fn-marks' });
  plot.append(layer);
  if (moveMark) {
    // Handles inside make the plot a group, and sideways touch drags move knots instead of scrolling.
    plot.setAttribute('role', 'group');
    plot.classList.add('fn-plot-marks');
  }
  let range: [number, number] = [0, 1];
  let marks: number[] = [];
  let dragging: { mark: number; pointer: number; count: number } | null = null;
  const toT = (clientX: number) => {
    const m = plot.getScreenCTM();
    const x = m ? new DOMPoint(clientX, 0).matrixTransform(m.inverse()).x : PAD.left;
    return range[0] + ((x - PAD.left) / (W - PAD.left - PAD.right)) * (range[1] - range[0]);
  };
  const move = (mark: number, t: number, timing?: { now: boolean }) => {
    if (!moveMark) return;
    const next = moveMark(ctx.getState(), mark, t);
    if (!ctx.lesson.validate?.(next)) ctx.setState(next, timing);
  };
  plot.addEventListener('pointerdown', (e) => {
    const knob = (e.target as Element).closest<SVGGElement>('.fn-mark');
    if (!knob) return;
    e.preventDefault();
    knob.focus();
    plot.setPointerCapture(e.pointerId);
    dragging = { mark: Number(knob.dataset.mark), pointer: e.pointerId, count: marks.length };
  });
  plot.addEventListener('pointermove', (e) => {
    if (dragging?.pointer === e.pointerId) move(dragging.mark, toT(e.clientX), { now: true });
  });
  const end = (e: PointerEvent) => {
    if (dragging?.pointer !== e.pointerId) return;
    dragging = null;
    if (plot.hasPointerCapture(e.pointerId)) plot.releasePointerCapture(e.pointerId);
  };
  plot.addEventListener('pointerup', end);
  plot.addEventListener('pointercancel', end);
  return {
    update(nextMarks: number[], nextRange: [number, number], sx: (t: number) => number) {
      if (!moveMark) return;
      marks = nextMarks;
      range = nextRange;
      // A knot dropped on its neighbour merges with it; the drag ends there rather than carry both along.
      if (dragging && marks.length !== dragging.count) dragging = null;
      // The plot's ends are the curve's domain: only the marks strictly inside can move.
      const inner = marks.map((t, mark) => ({ t, mark })).filter(({ t }) => t > range[0] && t < range[1]);
      while (layer.children.length < inner.length) {
        const knob = svg('g', { class: 'fn-mark', tabindex: 0, role: 'slider', 'aria-roledescription': 'draggable knot' });
        knob.append(svg('rect', { class: 'fn-mark-hit', x: -12, y: -14, width: 24, height: 28 }), svg('path', { class: 'fn-mark-dot', d: 'M0 -9L7 3H-7Z' }));
        knob.addEventListener('keydown', (e) => {
          const dir = e.key === 'ArrowLeft' || e.key === 'ArrowDown' ? -1 : e.key === 'ArrowRight' || e.key === 'ArrowUp' ? 1 : 0;
          if (!dir) return;
          e.preventDefault();
          const mark = Number(knob.dataset.mark);
          const step = (range[1] - range[0]) / (e.shiftKey ? 5 : 20);
          move(mark, marks[mark]! + dir * step);
        });
        layer.append(knob);
      }
      while (layer.children.length > inner.length) layer.lastChild!.remove();
      inner.forEach(({ t, mark }, i) => {
        const knob = layer.children[i] as SVGGElement;
        knob.dataset.mark = String(mark);
        setAttr(knob, 'transform', `translate(${sx(t).toFixed(1)} ${H - PAD.bottom + 8})`);
        setAttr(knob, 'aria-label', `knot at t = ${formatNumber(t)}`);
        setAttr(knob, 'aria-valuenow', formatNumber(t));
        setAttr(knob, 'aria-valuemin', formatNumber(range[0]));
        setAttr(knob, 'aria-valuemax', formatNumber(range[1]));
      });
    },
  };
}

function createBlending(root: HTMLElement, ctx: ViewContext) {
  const plot = createPlot(root, 'Blending functions', 'zero and one');
  const markHandles = createMarkHandles(plot.svg, ctx);
  const list = el('ul', { className: 'weights', attrs: { 'data-role': 'weights' } });
  const sum = el('p', { className: 'weight-sum', attrs: { 'data-role': 'weight-sum' } });
  const alt = el('p', { className: 'visually-hidden' });
  root.append(list, sum, alt);
  const readings = createReadings(root, 'Values of the blending functions');
  const items: { li: HTMLLIElement; tex: HTMLSpanElement; value: HTMLSpanElement }[] = [];
  // A point drag moves t and the weights, not the blending functions: sample each only when it changes.
  let sampledFor: { key: string; points: number[][] }[] = [];
  const samplesOf = (coefficients: readonly number[], range: [number, number], i: number) => {
    const key = `${coefficients}:${range}`;
    if (sampledFor[i]?.key !== key) sampledFor[i] = { key, points: samplePolynomial(coefficients, range) };
    return sampledFor[i]!.points;
  };
  return {
    update(model: LessonModel) {
      const b = model.blending;
      if (!b) return;
      sampledFor = sampledFor.slice(0, b.functions.length);
      const series: Series[] = [
        ...b.functions.map((f, i) => ({ label: f.label, color: f.color, points: samplesOf(f.coefficients, b.range, i) })),
        ...(b.sampled ?? []),
      ];
      const { sx, sy } = plot.draw(series, b.range, b.t, b.marks);
      markHandles.update(b.marks ?? [], b.range, sx);
      const dots = keptChildren(plot.dots, b.weights.length, () => svg('polygon'));
      b.weights.forEach((w, i) => {
        const dot = dots[i]!;
        setAttr(dot, 'class', `fn-dot g${(series[i]?.color ?? i) % 4}`);
        setAttr(dot, 'points', circlePoints(sx(b.t), sy(w), DOT_R));
      });
      const labels = [...b.functions.map((f) => ({ label: f.label, tex: f.tex, color: f.color })), ...(b.sampled ?? []).map((s) => ({ label: s.label, tex: '', color: s.color }))];
      while (items.length < labels.length) {
        const tex = el('span', { className: 'w-tex' });
        const value = el('span', { className: 'w-value' });
        const li = el('li', {}, tex, value);
        const index = items.length;
        li.tabIndex = 0;
        li.addEventListener('focus', () => ctx.highlight(labels[index]?.color ?? index));
        li.addEventListener('blur', () => ctx.highlight(null));
        list.append(li);
        items.push({ li, tex, value });
      }
      items.forEach((it, i) => {
        it.li.hidden = i >= labels.length;
        const l = labels[i];
        if (!l) return;
        setAttr(it.li, 'class', `g${l.color % 4}`);
        renderTeX(it.tex, l.tex ? `${l.label}(t) = ${l.tex}` : l.label, false);
        setText(it.value, ` = ${formatNumber(b.weights[i] ?? NaN, 3)}`);
      });
      const total = b.weights.reduce((s, w) => s + w, 0);
      setText(sum, `Sum of the weights at t = ${formatNumber(b.t, 2)}: ${formatNumber(total, 6)}`);
      const names = labels.map((l) => `${texLabelText(l.label)}(t)`);
      setAttr(plot.svg, 'aria-label', `${b.title}: ${names.join(', ')} against t`);
      setText(alt, [b.title, ...b.functions.map((f) => `${texLabelText(f.label)}(t) = ${f.text}`)].join('. ') + '.');
      readings(names, b.readings);
    },
  };
}

function createPerAxis(root: HTMLElement) {
  const plot = createPlot(root, 'Coordinates against t', 'steps');
  const legend = el('ul', { className: 'weights' });
  root.append(legend);
  const readings = createReadings(root, 'Values of the coordinates');
  let legendKey = '';
  return {
    update(model: LessonModel) {
      const p = model.perAxis;
      if (!p) return;
      plot.draw(p.axes.map((a) => ({ label: a.name, color: a.color, points: a.polyline })), p.range, p.t);
      const names = p.axes.map((a) => `${a.name}(t)`);
      const key = p.axes.map((a) => `${a.color}:${a.name}`).join('|');
      if (key !== legendKey) {
        legendKey = key;
        legend.replaceChildren(...p.axes.map((a) => el('li', { className: `g${a.color % 4}`, text: `${a.name}(t)` })));
      }
      setAttr(plot.svg, 'aria-label', `${names.join(', ')} against t`);
      readings(names, p.readings);
    },
  };
}

function createNotes(root: HTMLElement) {
  const badges = el('ul', { className: 'badges', attrs: { 'data-role': 'badges' } });
  const warning = el('p', { className: 'warning', attrs: { role: 'status' } });
  const table = el('table', { className: 'facts' });
  const notes = el('ul', { className: 'notes' });
  root.append(badges, warning, table, notes);
  // A drag changes the badges' details and sometimes a verdict, and the numbers in the notes; the
  // table keeps its cells while its headings and rows stay, and each badge and note keeps its nodes
  // (a note built anew each frame was styled and shaped anew: Drawing rebuilt its list every move).
  // A badge's detail writes its numbers on faces during a drag (liveText): the list of badges
  // around it is not laid out again as B(0) = (0.5, −0.15) becomes (0.5, 0.3). The shell already
  // draws this view at a reader's pace during a drag, so the detail is written when drawn.
  const badgeNodes: { li: HTMLLIElement; label: HTMLElement; verdict: Text; writeDetail: (text: string) => void }[] = [];
  const writeTable = createTableWriter(table);
  return {
    update(model: LessonModel) {
      const shown = model.badges ?? [];
      while (badgeNodes.length < shown.length) {
        const label = el('strong');
        const verdict = document.createTextNode('');
        const detail = el('span', { className: 'badge-detail' });
        const li = el('li', { className: 'badge live-numbers' }, label, verdict, detail);
        badges.append(li);
        badgeNodes.push({ li, label, verdict, writeDetail: liveText(detail) });
      }
      while (badgeNodes.length > shown.length) badgeNodes.pop()!.li.remove();
      shown.forEach((b, i) => {
        const { li, label, verdict, writeDetail } = badgeNodes[i]!;
        // By class, not the whole attribute: a face's host carries a class of its own (live-host).
        if (!li.classList.contains(b.on ? 'on' : 'off')) {
          li.classList.toggle('on', b.on);
          li.classList.toggle('off', !b.on);
        }
        setAttr(li, 'data-badge', b.label);
        setAttr(li, 'data-on', String(b.on));
        setText(label, b.label);
        setText(verdict, ` ${b.on ? '✓ holds' : '✗ broken'} `);
        writeDetail(b.detail);
      });
      setText(warning, model.warning ?? '');
      setHidden(warning, !model.warning);
      if (model.table) writeTable(model.table.head, model.table.rows);
      setHidden(table, !model.table);
      setTexts(notes, model.notes ?? [], () => el('li'));
    },
  };
}

defineView('blending', 'Blending functions', createBlending);
defineView('per-axis', 'Coordinates against t', (root) => createPerAxis(root), { typesets: false });
defineView('notes', 'What the numbers say', (root) => createNotes(root), { typesets: false, dragPace: 'reading' });
