/**
 * Turns a cubic family and its geometry into the models the matrix, equation, coefficient
 * and blending views draw. All numbers come from the core's one constraint solver.
 */
import {
  ONE,
  cubicCoefficients,
  derivativeAt,
  pointAt,
  evalPoly,
  familySystem,
  matVec,
  polyToTeX,
  polyToText,
  nearestSimpleFraction,
  rational,
  type CubicKind,
  type EliminationStep,
  type Rational,
  type RationalLike,
  cubicFamily,
  commonDenominator,
  greatestCommonFactor,
} from '../../core';
import { AXIS_NAMES, formatExact } from '../format';
import { lazy } from './lazy';
import { plotReadings } from './readings';
import type { BlendingModel, DerivationStep, SystemModel } from './types';

const CONSTRAINT_LABELS = ['X(0)', 'X(1)', "X'(0)", "X'(1)"];

export function describeOperation(step: EliminationStep): string {
  const op = step.operation;
  switch (op.kind) {
    case 'swap':
      return `R_{${op.rows[0] + 1}} \\leftrightarrow R_{${op.rows[1] + 1}}`;
    case 'scale':
      // A factor of −1 is a change of sign: "−R₂", not "−1 R₂".
      return `R_{${op.row + 1}} \\leftarrow ${op.factor.equals(ONE.neg()) ? '-' : `${factorTeX(op.factor)}\\,`}R_{${op.row + 1}}`;
    case 'add': {
      const negative = op.factor.sign() < 0;
      const abs = negative ? op.factor.neg() : op.factor;
      const coefficient = abs.equals(ONE) ? '' : `${factorTeX(abs)}\\,`;
      return `R_{${op.target + 1}} \\leftarrow R_{${op.target + 1}} ${negative ? '-' : '+'} ${coefficient}R_{${op.source + 1}}`;
    }
  }
}

function factorTeX(r: Rational): string {
  return r.isInteger() ? r.toString() : r.toTeX();
}

/** The largest 1/n with every entry of the matrix a whole multiple of it (for ½[…], 1/6[…]). */
export function commonFactor(m: readonly (readonly Rational[])[]): Rational {
  return rational(`1/${commonDenominator(m.flat())}`);
}

const strings = (m: readonly (readonly Rational[])[]) => m.map((row) => row.map(String));

/**
 * A number as a student would type it, for exact arithmetic: a simple fraction when the
 * double is one (a typed 1/3), else the 12 significant digits the table shows.
 */
export function exactValue(x: number): Rational {
  return nearestSimpleFraction(x) ?? rational(formatExact(x));
}

/** The parts of a family's system that no geometry changes, worked out once per family and tension (a drag re-derives every frame). */
const systemParts = new Map<string, Omit<SystemModel, 'axes'>>();
const familyKey = (kind: CubicKind, tension: RationalLike) => `${kind}:${rational(tension)}`;

function invariantSystem(kind: CubicKind, tension: RationalLike): Omit<SystemModel, 'axes'> {
  const key = familyKey(kind, tension);
  const cached = systemParts.get(key);
  if (cached) return cached;
  const system = familySystem(kind, tension);
  const family = cubicFamily(kind, tension);
  const factor = commonFactor(system.basis);
  const mapFactor = commonFactor(system.geometryMap);
  const derivation: DerivationStep[] = system.derivation.steps.map((step) => ({
    operation: describeOperation(step),
    left: strings(step.left),
    right: strings(step.right),
  }));
  const parts = {
    family: family.name,
    geometryLabels: family.geometry,
    constraintLabels: CONSTRAINT_LABELS,
    constraintMatrix: strings(system.constraintMatrix),
    geometryMap: strings(system.geometryMap),
    basis: strings(system.basis),
    basisFactor: factor.toString(),
    basisScaled: system.basis.map((row) => row.map((x) => x.div(factor).toString())),
    geometryMapFactor: mapFactor.toString(),
    geometryMapScaled: system.geometryMap.map((row) => row.map((x) => x.div(mapFactor).toString())),
    geometryRows: system.geometryMap.map((row) => {
      // A row of one term keeps its coefficient: X(0) = x_1, not 1(x_1).
      const f = row.filter((x) => !x.isZero()).length > 1 ? greatestCommonFactor(row) : ONE;
      return { factor: f.toString(), scaled: row.map((x) => x.div(f).toString()) };
    }),
    derivation,
  };
  systemParts.set(key, parts);
  return parts;
}

/** One segment's constraint system, solved exactly on first read; `geometryLabels` names its geometry entries where a lesson numbers them (B-spline's p_{i}). */
export function systemModel(
  kind: CubicKind,
  geometry: readonly (readonly number[])[],
  tension: RationalLike = '1/2',
  geometryLabels?: string[],
): SystemModel {
  const system = familySystem(kind, tension);
  const dim = geometry[0]?.length ?? 1;
  const solveAxes = () => Array.from({ length: dim }, (_, k) => {
    const g = geometry.map((p) => exactValue(p[k]!));
    const coefficients = matVec(system.basis, g);
    const name = AXIS_NAMES[k]!.toUpperCase();
    return {
      name,
      geometry: g.map(String),
      constraintValues: matVec(system.geometryMap, g).map(String),
      coefficients: coefficients.map(String),
      polynomialTeX: polyToTeX(coefficients),
      polynomialText: polyToText(coefficients),
    };
  });
  // Exact coefficients cost a drag frame a few hundred microseconds: solved on first read, so
  // a page without the maths views (a curve-only embed) never pays for them.
  const invariant = invariantSystem(kind, tension);
  return lazy({ ...invariant, geometryLabels: geometryLabels ?? invariant.geometryLabels }, { axes: solveAxes });
}

/** Blending functions depend on the family alone: built once per family, tension and labels. */
const blendingFunctions = new Map<string, BlendingModel['functions']>();

function familyBlendingFunctions(kind: CubicKind, tension: RationalLike, labels?: string[]): BlendingModel['functions'] {
  const key = `${familyKey(kind, tension)}:${labels?.join('|') ?? ''}`;
  const cached = blendingFunctions.get(key);
  if (cached) return cached;
  const system = familySystem(kind, tension);
  const functions = cubicFamily(kind, tension).geometry.map((g, j) => {
    const column = system.basis.map((row) => row[j]!);
    return {
      label: labels?.[j] ?? g,
      color: j,
      coefficients: column.map((x) => x.toNumber()),
      tex: polyToTeX(column),
      text: polyToText(column),
    };
  });
  blendingFunctions.set(key, functions);
  return functions;
}

/** Column j of M read as a polynomial in t: the blending function of geometry entry j. */
export function blendingModel(kind: CubicKind, t: number, tension: RationalLike = '1/2', labels?: string[]): BlendingModel {
  const functions = familyBlendingFunctions(kind, tension, labels);
  return {
    title: `${cubicFamily(kind, tension).name} blending functions`,
    functions,
    range: [0, 1],
    t,
    weights: functions.map((f) => evalPoly(f.coefficients, t)),
    readings: plotReadings([0, 1], (u) => functions.map((f) => evalPoly(f.coefficients, u))),
  };
}

/** Per-axis float coefficients of one segment from its four geometry points. */
export function segmentCoefficients(kind: CubicKind, geometry: readonly (readonly number[])[], tension: RationalLike = '1/2'): number[][] {
  const dim = geometry[0]!.length;
  return Array.from({ length: dim }, (_, k) => cubicCoefficients(kind, geometry.map((p) => p[k]!), tension));
}

/** Point and velocity at t of a segment, for the t marker. */
export function markerAt(segment: readonly (readonly number[])[], t: number): { point: number[]; tangent: number[] } {
  return { point: pointAt(segment, t), tangent: derivativeAt(segment, t) };
}
