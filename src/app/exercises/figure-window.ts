/**
 * Plane geometry for a figure's window (the continuity exercise's join figure): boxes, a point
 * held on a box's rim, how far a vector fits in a box, and a polyline kept to a box. Pure, so
 * the exercise's scene decides where things are drawn and the view only maps them.
 */

/** [xmin, xmax, ymin, ymax]. */
export type Box = [number, number, number, number];

/** The figure's view box (join-view.ts draws it to this): units wide and high, and the margin kept free on every side. */
export const FIGURE_BOX = { width: 400, height: 300, pad: 14 } as const;

/**
 * The box widened about its centre to the shape of the figure's drawing area: the figure shows
 * exactly this, so what is on its edge is on the figure's edge (a square window would leave
 * unused strips beside it, and a point "on the rim" would stand short of the figure's edge).
 */
export function toFigureShape([x0, x1, y0, y1]: Box): Box {
  const aspect = (FIGURE_BOX.width - 2 * FIGURE_BOX.pad) / (FIGURE_BOX.height - 2 * FIGURE_BOX.pad);
  const [w, h] = [x1 - x0, y1 - y0];
  if (w >= h * aspect) {
    const more = (w / aspect - h) / 2;
    return [x0, x1, y0 - more, y1 + more];
  }
  const more = (h * aspect - w) / 2;
  return [x0 - more, x1 + more, y0, y1];
}

export const inBox = (p: readonly number[], [x0, x1, y0, y1]: Box): boolean => p[0]! >= x0 && p[0]! <= x1 && p[1]! >= y0 && p[1]! <= y1;

/** The larger of the box's width and height. */
export const boxSpan = ([x0, x1, y0, y1]: Box): number => Math.max(x1 - x0, y1 - y0);

/** The box moved out by `d` on every side (in, for d < 0; never past its centre). */
export function growBox([x0, x1, y0, y1]: Box, d: number): Box {
  const dx = Math.max(d, -(x1 - x0) / 2);
  const dy = Math.max(d, -(y1 - y0) / 2);
  return [x0 - dx, x1 + dx, y0 - dy, y1 + dy];
}

/** The box scaled by k about its centre. */
export function scaleBox([x0, x1, y0, y1]: Box, k: number): Box {
  const [dx, dy] = [((k - 1) * (x1 - x0)) / 2, ((k - 1) * (y1 - y0)) / 2];
  return [x0 - dx, x1 + dx, y0 - dy, y1 + dy];
}

/** The point of the box nearest to p: each coordinate held to the box's range. */
export function clampToBox(p: readonly number[], [x0, x1, y0, y1]: Box): [number, number] {
  return [Math.min(x1, Math.max(x0, p[0]!)), Math.min(y1, Math.max(y0, p[1]!))];
}

/** The largest t in [0, 1] with from + t·v in the box (from inside it); 0 when from is outside. */
export function fitAlong(from: readonly number[], v: readonly number[], [x0, x1, y0, y1]: Box): number {
  if (!inBox(from, [x0, x1, y0, y1])) return 0;
  let t = 1;
  const limits: [number, number, number][] = [[from[0]!, v[0]!, v[0]! > 0 ? x1 : x0], [from[1]!, v[1]!, v[1]! > 0 ? y1 : y0]];
  for (const [p, d, edge] of limits) if (d !== 0) t = Math.min(t, (edge - p) / d);
  return Math.max(0, t);
}

/**
 * p brought to at most `radius` from `centre`, along the line from the centre: far points keep
 * their direction, so a line from one to a point near the centre keeps its slope to within
 * (distance of the near point) / radius, and what is drawn of it does not change visibly.
 */
function pullIn(p: readonly number[], centre: readonly number[], radius: number): number[] {
  const dx = p[0]! - centre[0]!;
  const dy = p[1]! - centre[1]!;
  const r = Math.hypot(dx, dy);
  return r <= radius ? [p[0]!, p[1]!] : [centre[0]! + (dx * radius) / r, centre[1]! + (dy * radius) / r];
}

/** The part [t0, t1] of the segment a + t(b − a), t in [0, 1], inside the box (Liang–Barsky), or null. */
export function clipSegment(a: readonly number[], b: readonly number[], [x0, x1, y0, y1]: Box): [number, number] | null {
  let t0 = 0;
  let t1 = 1;
  const d = [b[0]! - a[0]!, b[1]! - a[1]!];
  const sides: [number, number][] = [[-d[0]!, a[0]! - x0], [d[0]!, x1 - a[0]!], [-d[1]!, a[1]! - y0], [d[1]!, y1 - a[1]!]];
  for (const [p, q] of sides) {
    if (p === 0) {
      if (q < 0) return null;
      continue;
    }
    const r = q / p;
    if (p < 0) t0 = Math.max(t0, r);
    else t1 = Math.min(t1, r);
    if (t0 > t1) return null;
  }
  return [t0, t1];
}

const along = (a: readonly number[], b: readonly number[], t: number): number[] =>
  t === 0 ? [a[0]!, a[1]!] : t === 1 ? [b[0]!, b[1]!] : [a[0]! + t * (b[0]! - a[0]!), a[1]! + t * (b[1]! - a[1]!)];

/** Where on the box's border p (a point on it) lies: the distance from (xmin, ymin) going round anticlockwise. */
function aroundBorder(p: readonly number[], [x0, x1, y0, y1]: Box): number {
  const [w, h] = [x1 - x0, y1 - y0];
  const [x, y] = [p[0]!, p[1]!];
  const gaps = [Math.abs(y - y0), Math.abs(x - x1), Math.abs(y - y1), Math.abs(x - x0)];
  const side = gaps.indexOf(Math.min(...gaps));
  return side === 0 ? x - x0 : side === 1 ? w + (y - y0) : side === 2 ? w + h + (x1 - x) : 2 * w + h + (y1 - y);
}

/** The box's corners passed going the shorter way round its border from a to b (both on it). */
function cornersBetween(a: readonly number[], b: readonly number[], box: Box): number[][] {
  const [x0, x1, y0, y1] = box;
  const [w, h] = [x1 - x0, y1 - y0];
  const perimeter = 2 * (w + h);
  const corners: [number, number[]][] = [[0, [x0, y0]], [w, [x1, y0]], [w + h, [x1, y1]], [2 * w + h, [x0, y1]]];
  const sa = aroundBorder(a, box);
  const forward = (aroundBorder(b, box) - sa + perimeter) % perimeter;
  const ahead = (s: number) => (s - sa + perimeter) % perimeter;
  if (forward <= perimeter / 2) {
    return corners.filter(([s]) => ahead(s) > 0 && ahead(s) < forward).sort(([s], [t]) => ahead(s) - ahead(t)).map(([, c]) => c);
  }
  const behind = (s: number) => (sa - s + perimeter) % perimeter;
  const back = perimeter - forward;
  return corners.filter(([s]) => behind(s) > 0 && behind(s) < back).sort(([s], [t]) => behind(s) - behind(t)).map(([, c]) => c);
}

/**
 * A polyline kept to a box: what lies inside is unchanged, and where the line leaves the box
 * and comes back it follows the box's border instead. With the box well outside what a figure
 * shows, the drawing is the same, but no coordinate is far out (a curve through a typed 10⁴⁰
 * would give the browser numbers it cannot draw). Points must be finite.
 */
export function keepToBox(points: readonly (readonly number[])[], box: Box): number[][] {
  const centre = [(box[0] + box[1]) / 2, (box[2] + box[3]) / 2];
  // Pulled in first, so the clipping below works with numbers near the box's size.
  const near = points.map((p) => pullIn(p, centre, 1e6 * boxSpan(box)));
  const out: number[][] = [];
  const push = (p: number[]) => {
    const last = out.at(-1);
    if (!last || last[0] !== p[0] || last[1] !== p[1]) out.push(p);
  };
  if (near.length === 1 && inBox(near[0]!, box)) return [near[0]!];
  let left: number[] | null = null; // where the line last left the box, while it is outside
  for (let i = 0; i + 1 < near.length; i++) {
    const [a, b] = [near[i]!, near[i + 1]!];
    const part = clipSegment(a, b, box);
    if (!part) continue;
    // Held to the box: rounding could leave a point on the border a hair outside it.
    const [enter, leave] = [clampToBox(along(a, b, part[0]), box), clampToBox(along(a, b, part[1]), box)];
    if (left) cornersBetween(left, enter, box).forEach(push);
    push(enter);
    push(leave);
    left = part[1] < 1 ? leave : null;
  }
  return out;
}
