import { polylineSamples, transformCoefficients } from '../../core';
import { parseNumberField } from '../input';
import { AXIS_NAMES, formatExact, formatNumber, formatPoint, pointValueText } from '../format';
import type { LessonState } from '../lesson';
import type { CurveScene, CurveShape, Handle } from '../model/types';
import { circlePoints, frameFor as fitFrame, niceStep, pathFromPoints, pointsAttr, toScreen, toWorld, xy, type Frame } from './frame';
import { createWaiting } from '../waiting';
import { liveText } from '../live-numbers';
import { writtenAtReadingPace } from '../pointer';
import { handlePointer, type ViewBoxPoint } from './handle-pointer';
import { defineView, el, plotSvg, setAttr, setAttrs, setHidden, setText, setTexts, svg, trackScreenScale, type ViewContext } from './registry';

const W = 640;
const H = 480;
const PAD = 24;
/** Pointer drags snap to a grid of 1/20 world units so exact fractions stay readable; Alt drags freely. */
const SNAPS_PER_UNIT = 20;
const KEY_STEP = 0.1;
const KEY_STEP_LARGE = 1;
const frameFor = (bounds: [number, number, number, number]): Frame => fitFrame(bounds, { width: W, height: H, pad: PAD });


/**
 * How far a drawn polynomial may stray from the true one, in CSS pixels of the plot as laid
 * out: a fixed share of the plot's units would show corners on a projector or waste points on
 * a phone (the comparison's four curves took 475 points a frame at 0.1 of a unit).
 */
const DRAWING_TOLERANCE_PX = 0.2;
/** The height, in view-box units, of the row the x axis labels take at the plot's bottom. */
const X_LABEL_ROW = 30;
/** The t marker's radius, in view-box units. */
const MARKER_R = 7;

/** The polyline points of segments joined end to end (each starts where the one before ends). */
function segmentsPoints(f: Frame, segments: readonly (readonly (readonly number[])[])[], projection: [number, number], tolerance: number): string {
  let points = '';
  segments.forEach((segment, s) => {
    const planar = [segment[projection[0]]!, segment[projection[1]]!];
    const screen = transformCoefficients(planar, { linear: [[f.scale, 0], [0, -f.scale]], translation: [f.ox, f.oy] });
    const samples = polylineSamples(screen, tolerance);
    // A later segment's first sample is the last one's end: written once.
    for (let i = s ? 2 : 0; i < samples.length; i += 2) points += `${points ? ' ' : ''}${xy(samples[i]!, samples[i + 1]!)}`;
  });
  return points;
}

/** Geometry entries 0–3 have their own colour; anything else is drawn neutral. */
const geometryClass = (color: number) => (color >= 0 && color < 4 ? `g${color}` : 'gn');

function shapeClass(shape: CurveShape): string {
  return `shape shape-${shape.role}${shape.color !== undefined ? ` c${shape.color % 6}` : ''}`;
}

function describeHandle(h: Handle, projection: [number, number]): string {
  const coords = h.kind === 'tangent' && h.anchor ? h.position.map((x, k) => x - h.anchor![k]!) : h.position;
  return pointValueText(h.label, coords) +
    (projection[0] !== 0 || projection[1] !== 1 ? ` (showing ${AXIS_NAMES[projection[0]]}${AXIS_NAMES[projection[1]]})` : '');
}

let viewCount = 0;

function createCurveView(root: HTMLElement, ctx: ViewContext) {
  const figure = el('figure', { className: 'curve-figure' });
  const plot = plotSvg(W, H, { class: 'curve-svg', role: 'group' });
  const title = svg('title');
  const defs = svg('defs');
  plot.append(title, defs);
  const gridLayer = svg('g', { class: 'grid' });
  const overlayLayer = svg('g', { class: 'overlays' });
  const shapeLayer = svg('g', { class: 'shapes' });
  const markerLayer = svg('g', { class: 'marker' });
  const handleLayer = svg('g', { class: 'handles' });
  plot.append(gridLayer, overlayLayer, shapeLayer, markerLayer, handleLayer);
  const caption = el('figcaption', { className: 'readouts', attrs: { 'aria-live': 'polite' } });
  const legend = el('ul', { className: 'shape-legend', attrs: { 'aria-label': 'Curves on the plot' } });
  legend.hidden = true;
  figure.append(plot, legend, caption);

  const tRow = el('div', { className: 't-row' });
  const tLabel = el('label', { className: 't-label' });
  const tText = el('span', { text: 't' });
  const tInput = el('input', { attrs: { type: 'range', min: '0', max: '1', step: '0.01', 'data-role': 't-slider' } });
  tLabel.append(tText, tInput);
  const tReadout = el('output', { className: 't-readout live-numbers', attrs: { 'data-role': 't-readout' } });
  const play = el('button', { className: 'btn', text: 'Play', attrs: { type: 'button', 'aria-pressed': 'false', 'data-role': 'play' } });
  tRow.append(tLabel, play);

  const tableWrap = el('div', { className: 'point-table' });
  // The table keeps its elements: its body is watched for being in sight while a handle is dragged.
  const tableHead = el('thead');
  const tableBody = el('tbody');
  const coords = el('table', { className: 'coords' }, el('caption', { text: 'Exact values (type a number or a fraction such as -1/2)' }), tableHead, tableBody);
  // The readout is a block of its own, not an item of the row: its text changes every drag
  // frame, and a block directly in the panel is laid out on its own then (app/hold.ts).
  root.append(figure, tRow, tReadout, tableWrap);

  let frame = frameFor([-1, 1, -1, 1]);
  let projection: [number, number] = [0, 1];
  let handles: Handle[] = [];
  /** Where the last arrow key asked a handle to go, until the next drawing shows it. */
  let keyMoved: { id: string; position: number[] } | null = null;
  const handleNodes = new Map<string, SVGGElement>();
  const handleParts = new WeakMap<SVGGElement, { stem: SVGPolylineElement; hit: SVGPolygonElement; dot: SVGPolygonElement; anchor: SVGPolylineElement; label: SVGTextElement; marker: SVGMarkerElement }>();
  /** Marker ids are the document's: this view's are set apart by a number of its own. */
  const uid = `curve${viewCount++}`;
  let labelCount = 0;
  const shapeNodes = new Map<string, SVGPathElement | SVGPolylineElement>();
  let lastGridKey = '';

  const lesson = ctx.lesson;
  const move = (id: string, world: number[], timing?: { now: boolean }) => {
    if (!lesson.moveHandle) return;
    const state = ctx.getState();
    const h = handles.find((x) => x.id === id);
    if (!h) return;
    // A drag in a 2D projection of 3D data keeps the hidden coordinate.
    const full = [...h.position];
    full[projection[0]] = world[0]!;
    full[projection[1]] = world[1]!;
    ctx.setState(lesson.moveHandle(state, id, full), timing);
  };
  // Dividing by the whole number gives the double nearest the decimal (6 / 20 is 0.3), where
  // multiplying by 0.05 gave 0.30000000000000004 to the state, links and saved files.
  const snap = (x: number, free: boolean) => (free ? Number(x.toFixed(4)) : Math.round(x * SNAPS_PER_UNIT) / SNAPS_PER_UNIT);
  /** A pointer's view-box point in world units, snapped unless `free`. */
  const pointerWorld = (at: ViewBoxPoint, free: boolean): number[] => (at ? toWorld(frame, at[0], at[1]) : [0, 0]).map((x) => snap(x, free));

  const pointer = handlePointer(plot, root, {
    // Pointer moves come once per frame: drawn at once, not a frame callback later.
    drag: (id, at, e) => move(id, pointerWorld(at, e.altKey), { now: true }),
    place: (id, at) => move(id, pointerWorld(at, false)),
    selected: (id) => {
      handleNodes.forEach((node, key) => node.classList.toggle('selected', key === id));
      root.classList.toggle('has-selection', id !== null);
    },
    ended: () => {
      if (unspoken) describeScene(unspoken.scene, unspoken.t);
      // The lift writes the text at once: a paced write still due would only write it again.
      writeText.cancel();
      tableWaiting.catchUp(true);
    },
  });

  function handleNode(h: Handle): SVGGElement {
    let g = handleNodes.get(h.id);
    if (g) return g;
    g = svg('g', { class: `handle handle-${h.kind} ${geometryClass(h.color)}`, tabindex: 0, role: 'slider', 'data-id': h.id, 'aria-roledescription': 'draggable point' });
    const stem = svg('polyline', { class: 'handle-stem' });
    const hit = svg('polygon', { class: 'handle-hit' });
    const dot = svg('polygon', { class: 'handle-dot' });
    // The label is a marker at a point that moves with the handle: text whose own position
    // changed would be laid out again in every drag frame (0.09 ms of a move here).
    const marker = svg('marker', { id: `${uid}-label-${labelCount++}`, markerUnits: 'userSpaceOnUse', markerWidth: 1, markerHeight: 1, overflow: 'visible' });
    // Offsets in em follow the label's size, which grows on a small plot.
    const label = svg('text', { class: 'handle-label', dx: '0.8em', dy: '-0.8em' });
    marker.append(label);
    defs.append(marker);
    const anchor = svg('polyline', { class: 'handle-anchor', 'marker-start': `url(#${marker.id})` });
    g.append(stem, hit, dot, anchor);
    handleParts.set(g, { stem, hit, dot, anchor, label, marker });
    g.addEventListener('keydown', (e) => {
      const dirs: Record<string, [number, number]> = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] };
      const d = dirs[e.key];
      if (e.key === 'Escape') pointer.select(null);
      if (!d) return;
      e.preventDefault();
      const cur = handles.find((x) => x.id === h.id);
      if (!cur) return;
      // Keys faster than frames: step from where the last key put the point, not from the last drawing.
      const from = keyMoved?.id === h.id ? keyMoved.position : cur.position;
      const step = e.shiftKey ? KEY_STEP_LARGE : KEY_STEP;
      const px = Number((from[projection[0]]! + d[0] * step).toFixed(6));
      const py = Number((from[projection[1]]! + d[1] * step).toFixed(6));
      const position = [...from];
      position[projection[0]] = px;
      position[projection[1]] = py;
      keyMoved = { id: h.id, position };
      move(h.id, [px, py]);
    });
    g.addEventListener('focus', () => ctx.highlight(h.color < 4 ? h.color : null));
    g.addEventListener('blur', () => ctx.highlight(null));
    g.addEventListener('pointerenter', () => ctx.highlight(h.color < 4 ? h.color : null));
    g.addEventListener('pointerleave', () => ctx.highlight(null));
    handleNodes.set(h.id, g);
    handleLayer.append(g);
    return g;
  }

  function drawGrid() {
    const [xmin, xmax, ymin, ymax] = frame.bounds;
    const key = frame.bounds.join(',');
    if (key === lastGridKey) return;
    lastGridKey = key;
    gridLayer.replaceChildren();
    const [x0, y0] = toWorld(frame, 0, H);
    const [x1, y1] = toWorld(frame, W, 0);
    const step = niceStep(Math.max(xmax - xmin, ymax - ymin));
    const lines: string[] = [];
    const labels: SVGTextElement[] = [];
    for (let x = Math.ceil(x0 / step) * step; x <= x1; x += step) {
      const [sx] = toScreen(frame, [x, 0]);
      lines.push(`M${sx.toFixed(1)} 0V${H}`);
      const t = svg('text', { x: sx + 3, y: H - 6, class: 'tick' });
      t.textContent = formatNumber(x);
      labels.push(t);
    }
    for (let y = Math.ceil(y0 / step) * step; y <= y1; y += step) {
      const [, sy] = toScreen(frame, [0, y]);
      lines.push(`M0 ${sy.toFixed(1)}H${W}`);
      // The x labels' row has the bottom: a y label there would sit on the first of them.
      if (sy - 3 > H - X_LABEL_ROW) continue;
      const t = svg('text', { x: 4, y: sy - 3, class: 'tick' });
      t.textContent = formatNumber(y);
      labels.push(t);
    }
    const [ax, ay] = toScreen(frame, [0, 0]);
    gridLayer.append(
      svg('path', { d: lines.join(''), class: 'grid-lines' }),
      svg('path', { d: `M0 ${ay.toFixed(1)}H${W}M${ax.toFixed(1)} 0V${H}`, class: 'axis-lines' }),
      ...labels,
    );
  }

  function project(p: readonly number[]): [number, number] {
    return toScreen(frame, [p[projection[0]] ?? 0, p[projection[1]] ?? 0]);
  }

  function drawShapes(scene: CurveScene) {
    const seen = new Set<string>();
    for (const shape of scene.shapes) {
      seen.add(shape.id);
      // Pieces apart (pairs) need a path; anything joined is a polyline, whose points are no style property.
      const tag = shape.pairs ? 'path' : 'polyline';
      let node = shapeNodes.get(shape.id);
      if (node?.tagName !== tag) {
        const fresh = svg(tag, { 'data-shape': shape.id });
        if (node) node.replaceWith(fresh);
        else shapeLayer.append(fresh);
        node = fresh;
        shapeNodes.set(shape.id, node);
      }
      setAttr(node, 'class', shapeClass(shape));
      const screen = (shape.polyline ?? []).map(project);
      if (shape.pairs) setAttr(node, 'd', pathFromPoints(screen, false, true));
      else setAttr(node, 'points', shape.segments ? segmentsPoints(frame, shape.segments, projection, drawingTolerance) : pointsAttr(screen));
      if (shape.dots && shape.polyline) {
        setAttr(node, 'marker-mid', 'url(#dot)');
        setAttr(node, 'marker-start', 'url(#dot)');
        setAttr(node, 'marker-end', 'url(#dot)');
      }
    }
    shapeNodes.forEach((node, id) => {
      if (!seen.has(id)) {
        node.remove();
        shapeNodes.delete(id);
      }
    });
  }

  /** One span per status line, kept across frames: a drag changes their text, not their number. */
  function drawReadouts(lines: readonly string[]) {
    setTexts(caption, lines, () => el('span'));
  }

  let legendKey = '';
  /** Labelled shapes, each with a swatch styled by the same classes as its curve. */
  function drawLegend(scene: CurveScene) {
    const listed = scene.legend ? scene.shapes.filter((s) => s.label) : [];
    const key = listed.map((s) => `${shapeClass(s)}:${s.label}`).join('|');
    if (key === legendKey) return;
    legendKey = key;
    legend.hidden = listed.length === 0;
    legend.replaceChildren(
      ...listed.map((s) => {
        const swatch = svg('svg', { viewBox: '0 0 36 12', class: 'legend-swatch', 'aria-hidden': 'true' });
        swatch.append(svg('path', { d: 'M3 6H33', class: shapeClass(s) }));
        return el('li', { attrs: { 'data-legend': s.id } }, swatch, ` ${s.label}`);
      }),
    );
  }

  /** The layer's i-th child as a `tag` element: kept across frames, replaced only if its kind changed. */
  function childAt<K extends 'polyline' | 'polygon'>(layer: SVGGElement, i: number, tag: K): SVGElementTagNameMap[K] {
    const node = layer.children[i];
    if (node?.tagName === tag) return node as SVGElementTagNameMap[K];
    const fresh = svg(tag);
    if (node) node.replaceWith(fresh);
    else layer.append(fresh);
    return fresh;
  }

  function drawOverlays(scene: CurveScene) {
    // The nodes stay and only their attributes change: new nodes every frame would cost style and layout.
    scene.overlays.forEach((o, i) => {
      const pts = o.points.map(project);
      const cls = `overlay overlay-${o.kind}${o.color !== undefined ? ` g${o.color % 4}` : ''}`;
      const node = childAt(overlayLayer, i, o.closed ? 'polygon' : 'polyline');
      setAttr(node, 'points', pointsAttr(pts));
      setAttr(node, 'class', cls);
      setAttr(node, 'marker-end', o.kind === 'vector' ? 'url(#arrow)' : 'none');
    });
    while (overlayLayer.children.length > scene.overlays.length) overlayLayer.lastElementChild!.remove();
  }

  /** The drawing tolerance in view-box units, for the plot's size on screen: curves, dots and rings alike. */
  let drawingTolerance = DRAWING_TOLERANCE_PX;
  function drawMarker(scene: CurveScene) {
    if (!scene.marker) {
      markerLayer.replaceChildren();
      return;
    }
    const [x, y] = project(scene.marker.point);
    // The velocity is drawn at a third of its length: a cubic's speed is about three times its
    // chord, and the full arrow would leave the plot.
    const tip = project(scene.marker.point.map((v, k) => v + scene.marker!.tangent[k]! / 3));
    // Lines are polylines of two points throughout: one attribute a frame, where a line's ends are four.
    setAttrs(childAt(markerLayer, 0, 'polyline'), { points: `${xy(x, y)} ${xy(tip[0], tip[1])}`, class: 'marker-tangent', 'marker-end': 'url(#arrow)' });
    setAttrs(childAt(markerLayer, 1, 'polygon'), { points: circlePoints(x, y, MARKER_R, drawingTolerance), class: 'marker-dot', 'data-role': 't-marker' });
  }

  let drawnScene: CurveScene | null = null;
  // Sizes change at rest (a drag holds them): the curves and handles are drawn again for them.
  const stopScaleTracking = trackScreenScale(plot, (unitsPerPx) => {
    if (unitsPerPx) drawingTolerance = DRAWING_TOLERANCE_PX * unitsPerPx;
    if (!drawnScene || pointer.isDragging()) return;
    readRadii();
    drawShapes(drawnScene);
    drawMarker(drawnScene);
    drawHandles(drawnScene);
  });
  const handleKeys = new WeakMap<SVGGElement, string>();
  /**
   * The handles' radii in view-box units, as the style sheet sizes them (style.css): read at
   * rest, since the page's size or the presentation changes them and a drag holds both.
   */
  let radii = { hit: 16, dot: 8, tangent: 6, key: '' };
  function readRadii() {
    const style = getComputedStyle(plot);
    const read = (name: string, fallback: number) => parseFloat(style.getPropertyValue(name)) || fallback;
    const next = { hit: read('--handle-hit-r', 16), dot: read('--handle-dot-r', 8), tangent: read('--handle-tangent-r', 6) };
    radii = { ...next, key: `${next.hit},${next.dot},${next.tangent}` };
  }
  function drawHandles(scene: CurveScene) {
    handles = scene.handles;
    keyMoved = null;
    const seen = new Set(handles.map((h) => h.id));
    handleNodes.forEach((node, id) => {
      if (!seen.has(id)) {
        node.remove();
        handleParts.get(node)?.marker.remove();
        handleNodes.delete(id);
      }
    });
    for (const h of handles) {
      const g = handleNode(h);
      // A drag moves one handle: the others are skipped without reading their attributes back.
      const key = [h.position.join(), h.anchor?.join(), h.label, h.kind, h.color, pointer.selected() === h.id, frame.bounds.join(), projection.join(), radii.key, drawingTolerance].join('|');
      if (handleKeys.get(g) === key) continue;
      handleKeys.set(g, key);
      const [x, y] = project(h.position);
      setAttr(g, 'class', `handle handle-${h.kind} ${geometryClass(h.color)}${pointer.selected() === h.id ? ' selected' : ''}`);
      const { stem, hit, dot, anchor, label } = handleParts.get(g)!;
      setAttr(hit, 'points', circlePoints(x, y, radii.hit, drawingTolerance));
      setAttr(dot, 'points', circlePoints(x, y, h.kind === 'tangent' ? radii.tangent : radii.dot, drawingTolerance));
      // Twice: a polyline of one point draws no marker.
      setAttr(anchor, 'points', `${xy(x, y)} ${xy(x, y)}`);
      if (h.kind === 'tangent' && h.anchor) {
        const [axs, ays] = project(h.anchor);
        setAttr(stem, 'points', `${xy(axs, ays)} ${xy(x, y)}`);
      }
      setText(label, h.label);
    }
  }

  /**
   * What a screen reader reads of the plot: its title and each handle's value. A pointer drag
   * changes them every frame and no one hears them meanwhile (a live region would only chatter),
   * so they are written when the drag ends; a key press writes them at once.
   */
  const spokenKeys = new WeakMap<SVGGElement, string>();
  /** The scene a drag has drawn but not yet described, with its t. */
  let unspoken: { scene: CurveScene; t: number } | null = null;
  function describeScene(scene: CurveScene, t: number) {
    unspoken = null;
    for (const h of scene.handles) {
      const g = handleNodes.get(h.id);
      if (!g) continue;
      const x = h.position[projection[0]]!;
      const key = [h.position.join(), h.anchor?.join(), h.label, frame.bounds[0], frame.bounds[1], projection.join()].join('|');
      if (spokenKeys.get(g) === key) continue;
      spokenKeys.set(g, key);
      setAttr(g, 'aria-label', h.label);
      // A slider's value is its x; the plot's x range bounds it (valuetext says both coordinates).
      setAttr(g, 'aria-valuenow', formatNumber(x));
      setAttr(g, 'aria-valuemin', formatNumber(Math.min(frame.bounds[0], x)));
      setAttr(g, 'aria-valuemax', formatNumber(Math.max(frame.bounds[1], x)));
      setAttr(g, 'aria-valuetext', describeHandle(h, projection));
    }
    const markerText = scene.marker ? ` ${scene.marker.label} at t = ${formatNumber(t)}: ${formatPoint(scene.marker.point)}.` : '';
    setText(title, `${lesson.title}: curve. ${scene.handles.map((h) => describeHandle(h, projection)).join('; ')}.${markerText}`);
  }

  /**
   * The readout under the plot keeps its words and writes only its numbers (liveText): during a
   * drag a number that changes gets a face of its own, so the line around it is not laid out
   * again. Laying out that line was 0.05–0.14 ms of a drag's move.
   */
  const writeTReadout = liveText(tReadout);
  function drawTReadout(scene: CurveScene, t: number) {
    const marker = scene.marker;
    const point = marker ? ` · ${marker.label} = (${marker.point.map((x) => formatNumber(x)).join(', ')}) · arrow: velocity ÷ 3` : '';
    writeTReadout(`t = ${formatNumber(t, 2)}${point}`);
  }

  /** A table row takes the colour of the handle it edits (its row index if none). */
  const rowColor = (row: number) => handles.find((h) => h.row === row)?.color ?? row % 4;
  const tableInputs = new Map<string, HTMLInputElement>();
  /** The value each field last showed; a field being edited or holding a refused entry is left alone. */
  const tableValues = new Map<string, { value: number; shown: string }>();
  const tableRows: HTMLTableRowElement[] = [];
  let tableKey = '';
  function drawTable(state: LessonState) {
    const labels = lesson.pointLabels?.(state) ?? state.points.map((_, i) => `Point ${i + 1}`);
    const dim = state.points[0]?.length ?? 2;
    const key = `${labels.join('|')}:${dim}`;
    if (key !== tableKey) {
      tableKey = key;
      tableInputs.clear();
      tableValues.clear();
      tableRows.length = 0;
      tableHead.replaceChildren(el('tr', {}, el('th', { text: 'entry', attrs: { scope: 'col' } }), ...Array.from({ length: dim }, (_, k) => el('th', { text: AXIS_NAMES[k]!, attrs: { scope: 'col' } }))));
      const rows = labels.map((label, row) => {
        const tr = el('tr', {}, el('th', { text: label, attrs: { scope: 'row' } }));
        for (let k = 0; k < dim; k++) {
          const input = el('input', { attrs: { type: 'text', inputmode: 'decimal', 'aria-label': `${label} ${AXIS_NAMES[k]}`, 'data-row': String(row), 'data-axis': String(k), spellcheck: 'false' } });
          const cell = el('td', {}, input);
          input.addEventListener('change', () => commitField(input, row, k));
          input.addEventListener('keydown', (e) => e.key === 'Enter' && commitField(input, row, k));
          input.addEventListener('focus', () => {
            const color = rowColor(row);
            ctx.highlight(color < 4 ? color : null);
          });
          input.addEventListener('blur', () => ctx.highlight(null));
          tableInputs.set(`${row}:${k}`, input);
          tr.append(cell);
        }
        tableRows.push(tr);
        return tr;
      });
      tableBody.replaceChildren(...rows);
      if (!coords.isConnected) tableWrap.append(coords);
    }
    tableRows.forEach((tr, row) => setAttr(tr, 'class', geometryClass(rowColor(row))));
    state.points.forEach((p, row) =>
      p.forEach((v, k) => {
        const key = `${row}:${k}`;
        const input = tableInputs.get(key);
        // A drag moves one point: the others keep their value, and their exact form need not be found again.
        if (!input || document.activeElement === input || input.hasAttribute('aria-invalid')) return;
        const last = tableValues.get(key);
        if (last?.value === v && input.value === last.shown) return;
        const shown = formatExact(v);
        tableValues.set(key, { value: v, shown });
        if (input.value !== shown) input.value = shown;
      }),
    );
  }

  /** During a drag the table below the plot waits while out of sight, as panels do (waiting.ts): its fields would be laid out for no one. */
  let tableState = ctx.getState();
  // Its fields, not its caption: at 1920×1080 the caption alone shows below the plot.
  const table = { panel: tableWrap, sight: tableBody, refresh: () => drawTable(tableState) };
  const tableWaiting = createWaiting([table]);

  /**
   * The text around the plot: its status lines, legend, t slider and readout, and the table.
   * All of it is read rather than watched, so during a drag it is written at a reader's pace
   * (writtenAtReadingPace) while the plot follows every frame; in between, the table waits, busy.
   * Checked for changes in every frame, this text cost the lone-curve embed about 0.04 of its
   * 0.44 ms of work per move, for numbers already shown only 8 times a second.
   */
  function drawText({ scene, state, t }: { scene: CurveScene; state: LessonState; t: number }) {
    tableState = state;
    if (pointer.isDragging() && tableWaiting.isOffscreen(tableBody)) tableWaiting.wait(table);
    else tableWaiting.show(table);
    drawReadouts(scene.readouts ?? []);
    drawLegend(scene);
    const [tMin, tMax] = scene.tRange ?? [0, 1];
    setAttr(tInput, 'min', String(tMin));
    setAttr(tInput, 'max', String(tMax));
    if (tInput.value !== String(t)) tInput.value = String(t);
    setAttr(tInput, 'aria-valuetext', `t = ${formatNumber(t)}`);
    drawTReadout(scene, t);
    setHidden(tRow, !scene.marker);
    setHidden(tReadout, !scene.marker);
  }
  const writeText = writtenAtReadingPace(drawText, () => tableWaiting.wait(table));

  function commitField(input: HTMLInputElement, row: number, axis: number) {
    const state = ctx.getState();
    let value: number;
    try {
      value = parseNumberField(input.value);
    } catch (err) {
      ctx.reportInvalid(input, (err as Error).message);
      return;
    }
    const points = state.points.map((p, i) => (i === row ? p.map((x, k) => (k === axis ? value : x)) : p));
    const next = { ...state, points };
    const problem = lesson.validate?.(next) ?? null;
    ctx.reportInvalid(input, problem);
    if (!problem) ctx.setState(next);
  }

  tInput.addEventListener('input', () => {
    const state = ctx.getState();
    ctx.setState({ ...state, t: Number(tInput.value) }, { now: true });
  });

  let playing = 0;
  function stopPlay() {
    if (playing) cancelAnimationFrame(playing);
    playing = 0;
    play.textContent = 'Play';
    play.setAttribute('aria-pressed', 'false');
    tReadout.removeAttribute('aria-live');
  }
  play.addEventListener('click', () => {
    if (playing) return stopPlay();
    play.textContent = 'Pause';
    play.setAttribute('aria-pressed', 'true');
    // An <output> is a live region: while t runs it would talk without pause.
    tReadout.setAttribute('aria-live', 'off');
    // Asked at each start, so a preference changed while the page is open counts.
    const reduce = typeof matchMedia === 'function' && matchMedia('(prefers-reduced-motion: reduce)').matches;
    let last = performance.now();
    const min = Number(tInput.min);
    const max = Number(tInput.max);
    const tick = (now: number) => {
      const state = ctx.getState();
      // Reduced motion: jump in tenths twice a second instead of gliding.
      const dt = reduce ? (now - last >= 500 ? (max - min) / 10 : 0) : ((now - last) / 4000) * (max - min);
      if (dt > 0) {
        last = now;
        const t = Math.min(Math.max(state.t, min), max);
        const next = t + dt > max + 1e-9 ? min : Math.min(max, t + dt);
        ctx.setState({ ...state, t: Number(next.toFixed(4)) }, { now: true });
      }
      playing = requestAnimationFrame(tick);
    };
    playing = requestAnimationFrame(tick);
  });

  const arrow = svg('marker', { id: 'arrow', viewBox: '0 0 10 10', refX: 9, refY: 5, markerWidth: 7, markerHeight: 7, orient: 'auto-start-reverse' });
  arrow.append(svg('path', { d: 'M0 0L10 5L0 10z', class: 'arrow-head' }));
  const dot = svg('marker', { id: 'dot', viewBox: '0 0 10 10', refX: 5, refY: 5, markerWidth: 5, markerHeight: 5 });
  dot.append(svg('circle', { cx: 5, cy: 5, r: 4, class: 'sample-dot' }));
  defs.append(arrow, dot);

  return {
    dispose: () => {
      stopScaleTracking();
      writeText.cancel();
      tableWaiting.dispose();
    },
    update(model: import('../model/types').LessonModel, state: LessonState) {
      const scene = model.scene;
      if (!scene) return;
      projection = scene.projection ?? [0, 1];
      if (!pointer.isDragging()) {
        frame = frameFor(scene.bounds);
        readRadii();
      }
      drawGrid();
      drawShapes(scene);
      drawOverlays(scene);
      drawMarker(scene);
      drawHandles(scene);
      drawnScene = scene;
      const [tMin, tMax] = scene.tRange ?? [0, 1];
      // A t left over from another range (a lesson switching modes) is shown where the lesson clamps it.
      const t = Math.min(Math.max(state.t, tMin), tMax);
      if (pointer.isDragging()) unspoken = { scene, t };
      else describeScene(scene, t);
      writeText({ scene, state, t });
    },
  };
}

defineView('curve', 'Curve', createCurveView, { typesets: false });
