import { SplineError, requireFinite } from './errors';

export interface Bounds {
  xmin: number;
  xmax: number;
  ymin: number;
  ymax: number;
}

export interface ZeroSet {
  /** Line segments [x1, y1, x2, y2, …], two points per segment. */
  segments: number[];
  /** How many times f was called: the cost of finding the zero set on this grid. */
  evaluations: number;
}

/**
 * Marching squares: samples f on an (nx + 1)×(ny + 1) grid and, in each cell whose corners
 * change sign, joins the edge crossings found by linear interpolation. Saddle cells are
 * resolved by the value at the cell centre (one more evaluation).
 */
export function marchingSquares(f: (x: number, y: number) => number, bounds: Bounds, nx: number, ny = nx): ZeroSet {
  const { xmin, xmax, ymin, ymax } = bounds;
  [xmin, xmax, ymin, ymax].forEach((v) => requireFinite(v, 'bounds'));
  if (!(xmax > xmin && ymax > ymin)) throw new SplineError('bad-argument', 'The grid needs xmax > xmin and ymax > ymin.');
  if (!Number.isInteger(nx) || !Number.isInteger(ny) || nx < 1 || ny < 1 || nx * ny > 4_000_000) {
    throw new SplineError('bad-argument', `The grid size must be whole numbers from 1 up (and at most 4 million cells); got ${nx}×${ny}.`);
  }
  let evaluations = 0;
  const eval_ = (x: number, y: number) => {
    evaluations++;
    const v = f(x, y);
    return Number.isFinite(v) ? v : NaN;
  };
  const dx = (xmax - xmin) / nx;
  const dy = (ymax - ymin) / ny;
  const grid = new Float64Array((nx + 1) * (ny + 1));
  for (let j = 0; j <= ny; j++) for (let i = 0; i <= nx; i++) grid[j * (nx + 1) + i] = eval_(xmin + i * dx, ymin + j * dy);

  const segments: number[] = [];
  for (let j = 0; j < ny; j++) {
    for (let i = 0; i < nx; i++) {
      const v = [grid[j * (nx + 1) + i]!, grid[j * (nx + 1) + i + 1]!, grid[(j + 1) * (nx + 1) + i + 1]!, grid[(j + 1) * (nx + 1) + i]!];
      if (v.some(Number.isNaN)) continue;
      const x0 = xmin + i * dx, y0 = ymin + j * dy;
      const corners = [[x0, y0], [x0 + dx, y0], [x0 + dx, y0 + dy], [x0, y0 + dy]] as const;
      const crossings: number[][] = [];
      for (let e = 0; e < 4; e++) {
        const a = v[e]!, b = v[(e + 1) % 4]!;
        if ((a < 0) !== (b < 0)) {
          const u = a / (a - b);
          const p = corners[e]!, q = corners[(e + 1) % 4]!;
          crossings.push([p[0] + u * (q[0] - p[0]), p[1] + u * (q[1] - p[1]), e]);
        }
      }
      if (crossings.length === 2) {
        segments.push(crossings[0]![0]!, crossings[0]![1]!, crossings[1]![0]!, crossings[1]![1]!);
      } else if (crossings.length === 4) {
        const centre = eval_(x0 + dx / 2, y0 + dy / 2);
        // Crossings are on edges 0…3 in order. If the centre shares corner 0's sign, corners 0
        // and 2 connect through it and the segments cut off corners 1 and 3; else the reverse.
        const throughCentre = (centre < 0) === (v[0]! < 0);
        const pairs = throughCentre ? [[0, 1], [2, 3]] : [[3, 0], [1, 2]];
        for (const [p, q] of pairs) segments.push(crossings[p!]![0]!, crossings[p!]![1]!, crossings[q!]![0]!, crossings[q!]![1]!);
      }
    }
  }
  return { segments, evaluations };
}
