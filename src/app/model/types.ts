/**
 * What a lesson's `derive` hands to the views. Everything here was computed by the maths
 * core; views only draw it.
 */

/** A draggable thing on the curve view. */
export interface Handle {
  id: string;
  /** Accessible name and on-screen label, e.g. "P(1)". */
  label: string;
  position: number[];
  /** Geometry entry index: picks colour and dash pattern, links to matrix columns. */
  color: number;
  kind: 'point' | 'tangent';
  /** A tangent handle is drawn as an arrow from here. */
  anchor?: number[];
  /** Row of state.points the handle edits (for the table and keyboard). */
  row: number;
}

export interface CurveShape {
  id: string;
  /** Segments as per-axis power coefficients on t ∈ [0, 1]. */
  segments?: number[][][];
  /** Or an already flattened polyline [[x, y], …]. */
  polyline?: number[][];
  role: 'main' | 'alt' | 'ghost' | 'highlight' | 'samples';
  label?: string;
  /** Palette index for alt curves. */
  color?: number;
  /** Draw sample dots at the vertices. */
  dots?: boolean;
  /** The polyline is separate two-point segments (vertices 0–1, 2–3, …), e.g. a marching-squares zero set. */
  pairs?: boolean;
}

export interface Overlay {
  kind: 'control' | 'hull' | 'construction' | 'vector' | 'comb' | 'grid-cells' | 'tangent-line';
  points: number[][];
  closed?: boolean;
  color?: number;
  label?: string;
}

export interface CurveScene {
  shapes: CurveShape[];
  handles: Handle[];
  overlays: Overlay[];
  marker?: { point: number[]; tangent: number[]; label: string };
  /** Suggested world window [xmin, xmax, ymin, ymax]. */
  bounds: [number, number, number, number];
  /** Projection of 3D data: which axes go right and up. */
  projection?: [number, number];
  /** Short status lines under the plot (deviation, counts). */
  readouts?: string[];
  /** List the labelled shapes under the plot with their line styles (several curves at once). */
  legend?: boolean;
  /** Range of the t-slider (default [0, 1]; [0, n] for n segments). */
  tRange?: [number, number];
}

export interface SystemAxis {
  name: string;
  /** Geometry values, exact strings. */
  geometry: string[];
  /** R·geometry: the value each constraint asks for. */
  constraintValues: string[];
  /** [a, b, c, d], exact strings. */
  coefficients: string[];
  polynomialTeX: string;
  polynomialText: string;
}

export interface DerivationStep {
  /** e.g. "R2 ← R2 − R1" */
  operation: string;
  left: string[][];
  right: string[][];
}

export interface SystemModel {
  family: string;
  geometryLabels: string[];
  /** Constraint names with the axis left as `X`: "X(0)", "X'(1)". */
  constraintLabels: string[];
  constraintMatrix: string[][];
  geometryMap: string[][];
  basis: string[][];
  /** A common factor pulled out of the basis for display ("1/2", "1/6"), or "1". */
  basisFactor: string;
  basisScaled: string[][];
  /** The same for R: B-spline's sixths and thirds read as 1/6[1 4 1 0; …]. */
  geometryMapFactor?: string;
  geometryMapScaled?: string[][];
  /** Each row of R of two terms or more as its own factor times whole numbers, for the equations: B-spline's d = 1/6(x₁ + 4x₂ + x₃); factor "1" otherwise. */
  geometryRows: { factor: string; scaled: string[] }[];
  derivation: DerivationStep[];
  axes: SystemAxis[];
}

export interface BlendingFunction {
  label: string;
  color: number;
  coefficients: number[];
  tex: string;
  text: string;
}

/** The plotted functions' values at one t, for a plot's text alternative. */
export interface PlotReading {
  t: number;
  /** One value per plotted function, in plot order (functions, then sampled; or the axes). */
  values: number[];
}

export interface BlendingModel {
  title: string;
  functions: BlendingFunction[];
  /** Parameter range plotted. */
  range: [number, number];
  t: number;
  weights: number[];
  /** Marks on the t axis (knots, nodes). */
  marks?: number[];
  /** Extra sampled curves, e.g. N(i,p) of a general B-spline, as [t, value] polylines. */
  sampled?: { label: string; color: number; points: number[][] }[];
  /** Values at a few t (see plotReadings), read out to those who cannot see the plot. */
  readings?: PlotReading[];
}

export interface PerAxisModel {
  axes: { name: string; polyline: number[][]; color: number; marks?: number[][] }[];
  range: [number, number];
  t: number;
  /** Each axis's value at a few t (see plotReadings), read out to those who cannot see the plot. */
  readings?: PlotReading[];
}

export interface Badge {
  label: string;
  on: boolean;
  detail: string;
}

export interface LessonModel {
  scene?: CurveScene;
  system?: SystemModel;
  blending?: BlendingModel;
  perAxis?: PerAxisModel;
  /** Extra TeX blocks for the equations view (Lagrange's steps, general formulas). */
  equations?: { label: string; tex: string }[];
  badges?: Badge[];
  /** Facts for course pages (embed API `derived`), e.g. continuity levels; JSON-safe. */
  summary?: Record<string, number | string | boolean>;
  /** Free notes under the views (HTML-escaped text). */
  notes?: string[];
  /** A table of facts (representations lesson). */
  table?: { head: string[]; rows: string[][] };
  /** A warning to show (ill-conditioned, degenerate). */
  warning?: string;
}
