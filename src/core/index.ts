/**
 * Spline Lab's maths core: pure TypeScript, no DOM. Tests and course pages outside this
 * repository import from here; the names below are a public contract (see README.md).
 */
export * from './errors';
export * from './rational';
export * from './polynomial';
export * from './matrix';
export * from './constraints';
export * from './families';
export * from './lagrange';
export * from './points';
export * from './bezier';
export * from './bspline';
export * from './continuity';
export * from './sampling';
export * from './polyline';
export * from './geometry';
export * from './implicit';
export * from './answers';
