/** World ↔ screen for a 2D plot: the bounds fitted, centred and y up, in a view box of the given size. */
export interface Frame {
  scale: number;
  ox: number;
  oy: number;
  bounds: [number, number, number, number];
}

export interface ViewBox {
  width: number;
  height: number;
  /** Margin kept free on every side, in view-box units. */
  pad: number;
}

export function frameFor(bounds: [number, number, number, number], box: ViewBox): Frame {
  const [xmin, xmax, ymin, ymax] = bounds;
  const { width: W, height: H, pad } = box;
  const scale = Math.min((W - 2 * pad) / (xmax - xmin), (H - 2 * pad) / (ymax - ymin));
  const ox = (W - (xmax - xmin) * scale) / 2 - xmin * scale;
  const oy = (H - (ymax - ymin) * scale) / 2 + ymax * scale;
  return { scale, ox, oy, bounds };
}

export const toScreen = (f: Frame, p: readonly number[]): [number, number] => [f.ox + p[0]! * f.scale, f.oy - p[1]! * f.scale];
export const toWorld = (f: Frame, x: number, y: number): [number, number] => [(x - f.ox) / f.scale, (f.oy - y) / f.scale];

/** A grid step of 1, 2 or 5 times a power of ten that cuts `span` into at most about `count` steps. */
export function niceStep(span: number, count = 10): number {
  const raw = span / count;
  const p = 10 ** Math.floor(Math.log10(raw));
  return [1, 2, 5, 10].map((m) => m * p).find((s) => s >= raw) ?? p * 10;
}

/**
 * A coordinate to two decimals, a hundredth of a pixel at 1:1, written from whole numbers: in
 * Chromium that is 2.4 times faster than toFixed(2), and a drag on the comparison writes 700 of
 * them a frame. Never "-0.00"; beyond whole numbers a double holds exactly, toFixed writes it.
 */
export function hundredths(x: number): string {
  const n = Math.round(x * 100);
  if (!Number.isSafeInteger(n)) return x.toFixed(2);
  const size = n < 0 ? -n : n;
  const whole = Math.floor(size / 100);
  const rest = size - whole * 100;
  return (n < 0 ? '-' : '') + whole + (rest < 10 ? '.0' : '.') + rest;
}

/** A point in path data. */
export const xy = (x: number, y: number): string => hundredths(x) + ' ' + hundredths(y);

/**
 * Screen points as a polyline's or polygon's `points`. A drag writes its geometry this way (and
 * as line ends): those attributes are not style properties, where a path's `d`, a transform or
 * a circle's centre are, and writing any of these made the browser restyle the page in every
 * frame, about 0.15 ms of a move's 0.7 in the lone-curve embed.
 */
export const pointsAttr = (points: readonly (readonly number[])[]): string => points.map((p) => xy(p[0]!, p[1]!)).join(' ');

/** A circle of radius `r` as polygon points, its sides short enough to stray from it by at most `tolerance`. */
export function circlePoints(cx: number, cy: number, r: number, tolerance = 0.1): string {
  const sides = Math.max(8, Math.ceil(Math.PI / Math.acos(Math.max(-1, 1 - tolerance / r))));
  let points = '';
  for (let i = 0; i < sides; i++) {
    const a = (2 * Math.PI * i) / sides;
    points += `${i ? ' ' : ''}${xy(cx + r * Math.cos(a), cy + r * Math.sin(a))}`;
  }
  return points;
}

/** An SVG path through screen points; with `pairs`, every other point starts a new piece. */
export function pathFromPoints(points: readonly (readonly number[])[], closed = false, pairs = false): string {
  if (points.length === 0) return '';
  const body = points.map((p, i) => `${i === 0 || (pairs && i % 2 === 0) ? 'M' : 'L'}${xy(p[0]!, p[1]!)}`).join('');
  return closed ? `${body}Z` : body;
}

/** The map from client coordinates to a plot's view-box units, or null while the plot is not laid out. */
export function clientToViewBox(plot: SVGSVGElement): DOMMatrixReadOnly | null {
  return plot.getScreenCTM()?.inverse() ?? null;
}

/** Where a pointer is in a plot's view-box units, by a map from `clientToViewBox`. */
export const viewBoxPoint = (map: DOMMatrixReadOnly, e: MouseEvent): [number, number] => [
  map.a * e.clientX + map.c * e.clientY + map.e,
  map.b * e.clientX + map.d * e.clientY + map.f,
];
