/**
 * Numbers that stand in for a plot for someone who cannot see it: each plotted function's
 * value at a few parameters.
 */
import type { PlotReading } from './types';

/** A plot's values where a reader looks first: both ends and the middle of its range. */
export function plotReadings(range: readonly [number, number], valuesAt: (t: number) => number[]): PlotReading[] {
  return [range[0], (range[0] + range[1]) / 2, range[1]].map((t) => ({ t, values: valuesAt(t) }));
}
