import { solveConstraints, type Constraint, type ConstraintSystem } from './constraints';
import { SplineError, requireFiniteAll, requireLength } from './errors';
import { exactMatrix, matVec, matrixToNumbers, matrixToStrings } from './matrix';
import { Rational, rational, type RationalLike } from './rational';

export type CubicKind = 'hermite' | 'catmull-rom' | 'bezier' | 'bspline';
export const CUBIC_KINDS: readonly CubicKind[] = ['hermite', 'catmull-rom', 'bezier', 'bspline'];

/** A cubic family is data for the one solver: four constraints and the map R. */
export interface CubicFamily {
  kind: CubicKind;
  name: string;
  constraints: Constraint[];
  /** R, rows in constraint order, columns in geometry order. */
  geometryMap: Rational[][];
  /** Names of the geometry vector's entries, in the lecture's order (TeX). */
  geometry: string[];
  /** Whether the curve passes through its geometry points. */
  interpolating: boolean;
}

/** P(0), P(1), P'(0), P'(1): the constraints every family below shares. */
export const ENDPOINT_CONSTRAINTS: readonly Constraint[] = [
  { t: 0, derivative: 0 },
  { t: 1, derivative: 0 },
  { t: 0, derivative: 1 },
  { t: 1, derivative: 1 },
];

const NEIGHBOURS = ['p_{i-1}', 'p_{i}', 'p_{i+1}', 'p_{i+2}'];

export function cubicFamily(kind: CubicKind, tension: RationalLike = '1/2'): CubicFamily {
  const constraints = [...ENDPOINT_CONSTRAINTS];
  switch (kind) {
    case 'hermite':
      return {
        kind, name: 'Hermite', constraints, interpolating: true,
        geometry: ['P(0)', 'P(1)', "P'(0)", "P'(1)"],
        geometryMap: exactMatrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]),
      };
    case 'catmull-rom': {
      // Tangent at pᵢ is τ·(pᵢ₊₁ − pᵢ₋₁); the lecture's spline is τ = ½.
      const tau = rational(tension);
      const t = tau.toString();
      const minus = tau.neg().toString();
      return {
        kind, name: 'Catmull-Rom', constraints, interpolating: true, geometry: NEIGHBOURS,
        geometryMap: exactMatrix([[0, 1, 0, 0], [0, 0, 1, 0], [minus, 0, t, 0], [0, minus, 0, t]]),
      };
    }
    case 'bezier':
      // Ends at p0 and p3; tangents 3(p1 − p0) and 3(p3 − p2).
      return {
        kind, name: 'Bézier', constraints, interpolating: false,
        geometry: ['p_0', 'p_1', 'p_2', 'p_3'],
        geometryMap: exactMatrix([[1, 0, 0, 0], [0, 0, 0, 1], [-3, 3, 0, 0], [0, 0, -3, 3]]),
      };
    case 'bspline':
      // Uniform cubic B-spline: the joint's position and tangent from its three neighbours.
      return {
        kind, name: 'B-spline', constraints, interpolating: false, geometry: NEIGHBOURS,
        geometryMap: exactMatrix([
          ['1/6', '2/3', '1/6', 0],
          [0, '1/6', '2/3', '1/6'],
          ['-1/2', 0, '1/2', 0],
          [0, '-1/2', 0, '1/2'],
        ]),
      };
    default:
      throw new SplineError('bad-argument', `Unknown curve kind "${String(kind)}"; use one of ${CUBIC_KINDS.join(', ')}.`);
  }
}

const systems = new Map<string, ConstraintSystem>();
const floatBases = new Map<string, number[][]>();

/** A tension's exact form, by the number or text it was given as (a slider gives the same few numbers). */
const tensionKeys = new Map<number | string, string>();

function systemKey(kind: CubicKind, tension: RationalLike | undefined): string {
  // This key is computed on every drag frame, for every segment: no BigInt parse once a tension has been seen.
  if (tension === undefined) return `${kind}:1/2`;
  if (typeof tension !== 'number' && typeof tension !== 'string') return `${kind}:${rational(tension).toString()}`;
  let exact = tensionKeys.get(tension);
  if (exact === undefined) tensionKeys.set(tension, (exact = rational(tension).toString()));
  return `${kind}:${exact}`;
}

/** The solved system of a family; memoised because drag handlers ask for it every frame. */
export function familySystem(kind: CubicKind, tension?: RationalLike): ConstraintSystem {
  const key = systemKey(kind, tension);
  let system = systems.get(key);
  if (!system) {
    const family = cubicFamily(kind, tension);
    system = solveConstraints(family.constraints, family.geometryMap);
    systems.set(key, system);
  }
  return system;
}

function floatBasis(kind: CubicKind, tension: RationalLike | undefined): number[][] {
  const key = systemKey(kind, tension);
  let m = floatBases.get(key);
  if (!m) floatBases.set(key, (m = matrixToNumbers(familySystem(kind, tension).basis)));
  return m;
}

export function basisMatrixExact(kind: CubicKind, tension?: RationalLike): string[][] {
  return matrixToStrings(familySystem(kind, tension).basis);
}

export function basisMatrix(kind: CubicKind, tension?: RationalLike): number[][] {
  return floatBasis(kind, tension).map((row) => [...row]);
}

/** [a, b, c, d] for one coordinate from its four geometry values, in floating point. */
export function cubicCoefficients(kind: CubicKind, geometry: readonly number[], tension?: RationalLike): number[] {
  requireLength(geometry, 4, `A ${kind} geometry vector`);
  requireFiniteAll(geometry, 'geometry');
  const m = floatBasis(kind, tension);
  const [g0, g1, g2, g3] = geometry as [number, number, number, number];
  const row = (r: readonly number[]) => r[0]! * g0 + r[1]! * g1 + r[2]! * g2 + r[3]! * g3;
  return [row(m[0]!), row(m[1]!), row(m[2]!), row(m[3]!)];
}

/** [a, b, c, d] exactly, reading each geometry value as the decimal a student typed. */
export function cubicCoefficientsExact(kind: CubicKind, geometry: readonly RationalLike[], tension?: RationalLike): Rational[] {
  requireLength(geometry, 4, `A ${kind} geometry vector`);
  return matVec(familySystem(kind, tension).basis, geometry.map(rational));
}
