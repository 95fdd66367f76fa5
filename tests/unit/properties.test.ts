// Properties of the maths that must hold for every input, not just the lecture's numbers.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  CUBIC_KINDS,
  applyAffine,
  barycentricEval,
  barycentricWeights,
  bernstein,
  bernsteinPolynomial,
  basisMatrixExact,
  bezierPoint,
  bezierPointBernstein,
  deCasteljau,
  bsplineBasis,
  checkBasis,
  clampedKnots,
  continuityAtJoin,
  convexHull,
  cubicCoefficients,
  cubicFamily,
  deBoor,
  elevateDegree,
  evalPoly,
  derivativeFloat,
  familySystem,
  powerToBezier,
  identity,
  insertKnot,
  insideConvex,
  lagrangeCoefficients,
  lagrangeExact,
  evalPolyExact,
  rational,
  sampleCubic,
  interleavedToPoints,
  samplePiecewise,
  splitBezier,
  uniformKnots,
  bezierToHermite,
  hermiteToBezier,
  derivativeAt,
  pointAt,
  transformCoefficients,
  arcLength,
  type Constraint,
  basisFromConstraints,
  SingularConstraintsError,
} from '../../src/core';

fc.configureGlobal({ seed: 20261214, numRuns: 200 });

const coord = fc.double({ min: -100, max: 100, noNaN: true, noDefaultInfinity: true });
const point2 = fc.tuple(coord, coord);
const near = (a: number, b: number, tol = 1e-7) => Math.abs(a - b) <= tol * Math.max(1, Math.abs(a), Math.abs(b));
const t01 = fc.double({ min: 0, max: 1, noNaN: true });

/** Per-axis coefficients of one segment of a family from 4 points. */
const segmentOf = (kind: (typeof CUBIC_KINDS)[number], pts: readonly (readonly number[])[]) =>
  [0, 1].map((k) => cubicCoefficients(kind, pts.map((p) => p[k]!)));

describe('constraint solver', () => {
  it('M·C = I for every family', () => {
    for (const kind of CUBIC_KINDS) {
      const { basis, geometryMap } = familySystem(kind);
      // M = C⁻¹R, so M·(R⁻¹) is C⁻¹; check C·M = R instead, which needs no inverse of R.
      const c = familySystem(kind).constraintMatrix;
      const product = c.map((row) => basis[0]!.map((_, j) => row.reduce((s, x, k) => s.add(x.mul(basis[k]![j]!)), rational(0))));
      expect(product).toEqual(geometryMap);
    }
    expect(checkBasis(familySystem('hermite').basis, cubicFamily('hermite').constraints)).toEqual(identity(4));
  });

  it('any four distinct value constraints give a basis that interpolates them', () => {
    const param = fc.integer({ min: -6, max: 6 }).map((n) => `${n}/3`);
    fc.assert(
      fc.property(fc.uniqueArray(param, { minLength: 4, maxLength: 4, selector: (s) => rational(s).toString() }), (ts) => {
        const constraints: Constraint[] = ts.map((t) => ({ t, derivative: 0 }));
        const m = basisFromConstraints(constraints).map((row) => row.map(rational));
        ts.forEach((t, j) => {
          // Column j is the blending function that is 1 at tⱼ and 0 at the other three.
          ts.forEach((s, i) => {
            const value = evalPolyExact(m.map((row) => row[j]!), rational(s));
            expect(value.toString()).toBe(i === j ? '1' : '0');
          });
        });
      }),
    );
  });

  it('a Catmull-Rom tension means the same whether given as a number, a decimal or a fraction', () => {
    fc.assert(
      fc.property(fc.integer({ min: 0, max: 20 }), (k) => {
        const exact = basisMatrixExact('catmull-rom', `${k}/20`);
        expect(basisMatrixExact('catmull-rom', k / 20)).toEqual(exact);
        expect(basisMatrixExact('catmull-rom', String(k / 20))).toEqual(exact);
        const floats = cubicCoefficients('catmull-rom', [0, 0, 1, 1], k / 20);
        exact.forEach((row, i) => expect(near(floats[i]!, rational(row[2]!).add(rational(row[3]!)).toNumber(), 1e-12)).toBe(true));
      }),
    );
  });

  it('a repeated constraint is reported as dependent', () => {
    fc.assert(
      fc.property(fc.integer({ min: 0, max: 3 }), fc.integer({ min: 0, max: 3 }), (i, j) => {
        fc.pre(i !== j);
        const cs: Constraint[] = [0, 1, 2, 3].map((k) => ({ t: k, derivative: 0 }));
        cs[j] = cs[i]!;
        expect(() => basisFromConstraints(cs)).toThrow(SingularConstraintsError);
      }),
    );
  });
});

describe('interpolation', () => {
  it('Lagrange passes through its points, exactly', () => {
    fc.assert(
      fc.property(fc.array(fc.integer({ min: -50, max: 50 }), { minLength: 1, maxLength: 7 }), (values) => {
        const p = lagrangeExact(values);
        values.forEach((v, i) => expect(evalPolyExact(p, rational(i)).toString()).toBe(String(v)));
      }),
    );
  });

  it('Lagrange through fractions at any distinct fractional nodes is the one polynomial of degree < n through them', () => {
    const fraction = fc.tuple(fc.integer({ min: -60, max: 60 }), fc.integer({ min: 1, max: 12 })).map(([n, d]) => rational(`${n}/${d}`));
    fc.assert(
      fc.property(fc.uniqueArray(fraction, { minLength: 1, maxLength: 7, selector: (r) => r.toString() }), fc.array(fraction, { minLength: 7, maxLength: 7 }), (nodes, pool) => {
        const values = pool.slice(0, nodes.length);
        const p = lagrangeExact(values, nodes);
        expect(p).toHaveLength(nodes.length);
        nodes.forEach((t, i) => expect(evalPolyExact(p, t).equals(values[i]!)).toBe(true));
      }),
    );
  });

  it('barycentric evaluation agrees with the expanded polynomial', () => {
    fc.assert(
      fc.property(fc.array(coord, { minLength: 2, maxLength: 6 }), t01, (values, u) => {
        const nodes = values.map((_, i) => i);
        const t = u * (values.length - 1);
        const direct = evalPoly(lagrangeCoefficients(values), t);
        expect(near(barycentricEval(nodes, values, barycentricWeights(nodes), t), direct, 1e-6)).toBe(true);
      }),
    );
  });

  it('Hermite and Catmull-Rom segments pass through their end points', () => {
    fc.assert(
      fc.property(fc.array(coord, { minLength: 4, maxLength: 4 }), (g) => {
        const h = cubicCoefficients('hermite', g);
        expect(near(evalPoly(h, 0), g[0]!)).toBe(true);
        expect(near(evalPoly(h, 1), g[1]!)).toBe(true);
        const c = cubicCoefficients('catmull-rom', g);
        expect(near(evalPoly(c, 0), g[1]!)).toBe(true);
        expect(near(evalPoly(c, 1), g[2]!)).toBe(true);
      }),
    );
  });
});

describe('Bézier', () => {
  const controls = fc.array(point2, { minLength: 2, maxLength: 8 });

  it('Bernstein polynomials sum to one', () => {
    fc.assert(
      fc.property(fc.integer({ min: 0, max: 12 }), t01, (n, t) => {
        let sum = 0;
        for (let i = 0; i <= n; i++) sum += bernstein(n, i, t);
        expect(near(sum, 1, 1e-12)).toBe(true);
      }),
    );
  });

  it('expanded Bernstein polynomials are the Bézier basis matrix columns, and evaluate to bernstein()', () => {
    const m = basisMatrixExact('bezier');
    [0, 1, 2, 3].forEach((j) => expect(bernsteinPolynomial(3, j).map(String)).toEqual(m.map((row) => row[j])));
    fc.assert(
      fc.property(fc.integer({ min: 0, max: 9 }), fc.integer({ min: 0, max: 9 }), fc.integer({ min: 0, max: 16 }), (n, i, k) => {
        fc.pre(i <= n);
        const t = k / 16;
        expect(near(evalPolyExact(bernsteinPolynomial(n, i), rational(t)).toNumber(), bernstein(n, i, t), 1e-12)).toBe(true);
      }),
    );
  });

  it('de Casteljau equals the Bernstein form', () => {
    fc.assert(
      fc.property(controls, t01, (pts, t) => {
        const a = bezierPoint(pts, t);
        const b = bezierPointBernstein(pts, t);
        a.forEach((x, k) => expect(near(x, b[k]!, 1e-9)).toBe(true));
      }),
    );
  });

  it('the in-place curve point is the last level of the full construction', () => {
    fc.assert(
      fc.property(controls, t01, (pts, t) => {
        const levels = deCasteljau(pts, t);
        expect(bezierPoint(pts, t)).toEqual(levels[levels.length - 1]![0]);
      }),
    );
  });

  it('the matrix form equals de Casteljau for cubics', () => {
    fc.assert(
      fc.property(fc.array(point2, { minLength: 4, maxLength: 4 }), t01, (pts, t) => {
        const p = pointAt(segmentOf('bezier', pts), t);
        const q = bezierPoint(pts, t);
        p.forEach((x, k) => expect(near(x, q[k]!, 1e-9)).toBe(true));
      }),
    );
  });

  it('stays inside the convex hull of its control points', () => {
    fc.assert(
      fc.property(controls, t01, (pts, t) => {
        expect(insideConvex(convexHull(pts), bezierPoint(pts, t), 1e-7)).toBe(true);
      }),
    );
  });

  it('is affine invariant', () => {
    fc.assert(
      fc.property(controls, t01, fc.tuple(coord, coord, coord, coord, coord, coord), (pts, t, [a, b, c, d, e, f]) => {
        const map = { linear: [[a, b], [c, d]], translation: [e, f] };
        const transformedCurve = applyAffine(map, bezierPoint(pts, t));
        const curveOfTransformed = bezierPoint(pts.map((p) => applyAffine(map, p)), t);
        transformedCurve.forEach((x, k) => expect(near(x, curveOfTransformed[k]!, 1e-6)).toBe(true));
      }),
    );
  });

  it('split halves and degree elevation trace the same curve', () => {
    fc.assert(
      fc.property(controls, fc.double({ min: 0.05, max: 0.95, noNaN: true }), t01, (pts, s, u) => {
        const [left, right] = splitBezier(pts, s);
        const whole = bezierPoint(pts, u * s);
        bezierPoint(left, u).forEach((x, k) => expect(near(x, whole[k]!, 1e-7)).toBe(true));
        const whole2 = bezierPoint(pts, s + u * (1 - s));
        bezierPoint(right, u).forEach((x, k) => expect(near(x, whole2[k]!, 1e-7)).toBe(true));
        const elevated = bezierPoint(elevateDegree(pts), u);
        bezierPoint(pts, u).forEach((x, k) => expect(near(x, elevated[k]!, 1e-7)).toBe(true));
      }),
    );
  });

  it('Hermite ↔ Bézier round-trips', () => {
    fc.assert(
      fc.property(fc.array(point2, { minLength: 4, maxLength: 4 }), (pts) => {
        hermiteToBezier(bezierToHermite(pts)).forEach((p, i) => p.forEach((x, k) => expect(near(x, pts[i]![k]!, 1e-9)).toBe(true)));
      }),
    );
  });
});

describe('B-splines', () => {
  const degree = fc.integer({ min: 1, max: 5 });

  it('basis functions sum to one on the domain (uniform and clamped)', () => {
    fc.assert(
      fc.property(degree, fc.integer({ min: 0, max: 6 }), t01, (p, extra, u) => {
        const n = p + 1 + extra;
        for (const knots of [uniformKnots(n, p), clampedKnots(n, p)]) {
          const lo = knots[p]!, hi = knots[knots.length - p - 1]!;
          const t = lo + u * (hi - lo);
          let sum = 0;
          for (let i = 0; i < n; i++) sum += bsplineBasis(knots, p, i, t);
          expect(near(sum, 1, 1e-12)).toBe(true);
        }
      }),
    );
  });

  it('with uniform knots the general algorithm equals the cubic matrix form', () => {
    fc.assert(
      fc.property(fc.array(point2, { minLength: 4, maxLength: 9 }), t01, (pts, u) => {
        const knots = uniformKnots(pts.length, 3);
        const segments = pts.length - 3;
        const s = Math.min(segments - 1, Math.floor(u * segments));
        const local = u * segments - s;
        const viaMatrix = pointAt(segmentOf('bspline', pts.slice(s, s + 4)), local);
        const viaDeBoor = deBoor(pts, knots, 3, 3 + s + local);
        viaMatrix.forEach((x, k) => expect(near(x, viaDeBoor[k]!, 1e-9)).toBe(true));
      }),
    );
  });

  it('clamped curves start and end at the end points, and stay in the hull', () => {
    fc.assert(
      fc.property(degree, fc.array(point2, { minLength: 6, maxLength: 9 }), t01, (p, pts, t) => {
        const knots = clampedKnots(pts.length, p);
        deBoor(pts, knots, p, 0).forEach((x, k) => expect(near(x, pts[0]![k]!, 1e-9)).toBe(true));
        deBoor(pts, knots, p, 1).forEach((x, k) => expect(near(x, pts[pts.length - 1]![k]!, 1e-9)).toBe(true));
        expect(insideConvex(convexHull(pts), deBoor(pts, knots, p, t), 1e-7)).toBe(true);
      }),
    );
  });

  it('knot insertion keeps the curve', () => {
    fc.assert(
      fc.property(degree, fc.array(point2, { minLength: 6, maxLength: 8 }), t01, t01, (p, pts, s, t) => {
        const knots = clampedKnots(pts.length, p);
        const refined = insertKnot(pts, knots, p, s);
        expect(refined.points.length).toBe(pts.length + 1);
        const a = deBoor(pts, knots, p, t);
        const b = deBoor(refined.points, refined.knots, p, t);
        a.forEach((x, k) => expect(near(x, b[k]!, 1e-7)).toBe(true));
      }),
    );
  });
});

describe('continuity at joins', () => {
  const pts = (n: number) => fc.array(fc.tuple(fc.integer({ min: -20, max: 20 }), fc.integer({ min: -20, max: 20 })), { minLength: n, maxLength: n });

  it('the differences at a join are those of the derivatives taken term by term', () => {
    const poly = fc.array(fc.integer({ min: -50, max: 50 }).map((n) => n / 4), { minLength: 1, maxLength: 6 });
    const segment = fc.array(poly, { minLength: 2, maxLength: 2 });
    const nth = (p: number[], k: number) => Array.from({ length: k }).reduce<number[]>((q) => derivativeFloat(q), p);
    fc.assert(
      fc.property(segment, segment, (a, b) => {
        const { differences } = continuityAtJoin(a, b);
        differences.forEach((row, k) =>
          row.forEach((d, axis) => expect(near(d, evalPoly(nth(b[axis]!, k), 0) - evalPoly(nth(a[axis]!, k), 1), 1e-9)).toBe(true)),
        );
      }),
    );
  });

  it('Catmull-Rom joins are C¹, uniform B-spline joins C²', () => {
    fc.assert(
      fc.property(pts(5), (p) => {
        const cr = continuityAtJoin(segmentOf('catmull-rom', p.slice(0, 4)), segmentOf('catmull-rom', p.slice(1, 5)));
        expect(cr.C).toBeGreaterThanOrEqual(1);
        const bs = continuityAtJoin(segmentOf('bspline', p.slice(0, 4)), segmentOf('bspline', p.slice(1, 5)));
        expect(bs.C).toBeGreaterThanOrEqual(2);
      }),
    );
  });

  it('a scaled tangent is G¹ with that α, not C¹', () => {
    fc.assert(
      fc.property(pts(2), fc.integer({ min: 2, max: 5 }), (p, alpha) => {
        const [[x0, y0], [x1, y1]] = p as [[number, number], [number, number]];
        fc.pre(x1 !== 0 || y1 !== 0);
        const a = [cubicCoefficients('hermite', [x0, 0, 1, x1]), cubicCoefficients('hermite', [y0, 0, 1, y1])];
        const b = [cubicCoefficients('hermite', [0, 5, alpha * x1, 2]), cubicCoefficients('hermite', [0, 5, alpha * y1, 2])];
        const j = continuityAtJoin(a, b);
        expect(j.C).toBe(0);
        expect(j.G).toBeGreaterThanOrEqual(1);
        expect(j.alpha).toBeCloseTo(alpha, 9);
        const reversed = [cubicCoefficients('hermite', [0, 5, -alpha * x1, 2]), cubicCoefficients('hermite', [0, 5, -alpha * y1, 2])];
        expect(continuityAtJoin(a, reversed).G).toBe(0);
      }),
    );
  });

  it('ends that do not meet are −1', () => {
    const a = [[0, 0, 1, 0], [0, 0, 1, 0]];
    const b = [[0, 0, 1, 2], [0, 0, 1, 0]];
    expect(continuityAtJoin(a, b)).toMatchObject({ C: -1, G: -1 });
  });

  it('a reparametrised continuation is G² but not C²', () => {
    // b(t) = a(1 + t/2) re-expanded: same curve run at half speed, so G³ (geometrically identical).
    const a = [[1, -2, 3, 0], [2, 0, -1, 1]];
    const shift = (p: number[]) => {
      // p(1 + t/2) as a cubic in t.
      const [A, B, C, D] = p as [number, number, number, number];
      return [A / 8, (3 * A) / 4 + B / 4, (3 * A) / 2 + B + C / 2, A + B + C + D];
    };
    const j = continuityAtJoin(a, a.map(shift));
    expect(j.C).toBe(0);
    expect(j.G).toBe(3);
    expect(j.alpha).toBeCloseTo(0.5, 12);
  });
});

describe('geometry', () => {
  it('sampleCubic agrees with Horner evaluation', () => {
    fc.assert(
      fc.property(fc.array(fc.array(coord, { minLength: 4, maxLength: 4 }), { minLength: 2, maxLength: 3 }), fc.integer({ min: 2, max: 50 }), (coeffs, n) => {
        const out = sampleCubic(coeffs, n);
        for (let s = 0; s < n; s++) coeffs.forEach((p, k) => expect(near(out[s * coeffs.length + k]!, evalPoly(p, s / (n - 1)), 1e-9)).toBe(true));
      }),
    );
  });

  it('interleaved samples read back as the same points', () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 3 }), fc.array(coord, { maxLength: 30 }), (dim, values) => {
        const points = interleavedToPoints(Float64Array.from(values), dim);
        expect(points).toHaveLength(Math.floor(values.length / dim));
        expect(points.every((p) => p.length === dim)).toBe(true);
        expect(points.flat()).toEqual(values.slice(0, points.length * dim));
      }),
    );
  });

  it('samplePiecewise samples the whole spline uniformly in its global parameter', () => {
    fc.assert(
      fc.property(fc.array(point2, { minLength: 4, maxLength: 9 }), fc.integer({ min: 2, max: 60 }), (pts, count) => {
        const segments = pts.slice(0, -3).map((_, i) => segmentOf('catmull-rom', pts.slice(i, i + 4)));
        const out = samplePiecewise(segments, count);
        for (let j = 0; j < count; j++) {
          const u = (j * segments.length) / (count - 1);
          const index = Math.min(segments.length - 1, Math.floor(u));
          const expected = pointAt(segments[index]!, u - index);
          expected.forEach((x, k) => expect(near(out[j * 2 + k]!, x, 1e-9)).toBe(true));
        }
      }),
    );
  });

  it('a cubic drawn as a Bézier: its control values give back the same polynomial', () => {
    fc.assert(
      fc.property(fc.array(coord, { minLength: 1, maxLength: 4 }), t01, (p, t) => {
        const controls = powerToBezier(p).map((v) => [v]);
        expect(near(bezierPoint(controls, t)[0]!, evalPoly(p, t), 1e-9)).toBe(true);
      }),
    );
  });

  it('transforming coefficients equals transforming points, and arc length of a line is its length', () => {
    fc.assert(
      fc.property(fc.array(point2, { minLength: 4, maxLength: 4 }), t01, fc.tuple(coord, coord, coord, coord, coord, coord), (pts, t, [a, b, c, d, e, f]) => {
        const map = { linear: [[a, b], [c, d]], translation: [e, f] };
        const coeffs = segmentOf('bezier', pts);
        const p = pointAt(transformCoefficients(coeffs, map), t);
        const q = applyAffine(map, pointAt(coeffs, t));
        p.forEach((x, k) => expect(near(x, q[k]!, 1e-6)).toBe(true));
      }),
    );
    const line = [[0, 0, 3, 1], [0, 0, 4, 2]];
    expect(arcLength(line)).toBeCloseTo(5, 12);
    expect(derivativeAt(line, 0.3)).toEqual([3, 4]);
  });
});
