/**
 * What the core computed for a state, in a JSON shape for course pages (the embed API's
 * `derived`): exact coefficients per axis, each segment's float coefficients, badges.
 */
import type { LessonModel } from './model/types';

export interface Derived {
  /** Exact [a, b, c, d] per axis of the lesson's current system, e.g. { x: ["3","-5","1","3"] }. */
  coefficients?: Record<string, string[]>;
  /** Main curve: per segment, per axis, power coefficients highest first. */
  segments?: number[][][];
  /** Badge label → holds. */
  badges?: Record<string, boolean>;
  summary?: Record<string, number | string | boolean>;
}

export function derivedOf(model: LessonModel): Derived {
  const out: Derived = {};
  if (model.system) out.coefficients = Object.fromEntries(model.system.axes.map((a) => [a.name.toLowerCase(), [...a.coefficients]]));
  const main = model.scene?.shapes.find((s) => s.role === 'main' && s.segments);
  if (main?.segments) out.segments = main.segments.map((seg) => seg.map((axis) => [...axis]));
  if (model.badges?.length) out.badges = Object.fromEntries(model.badges.map((b) => [b.label, b.on]));
  if (model.summary) out.summary = { ...model.summary };
  return out;
}
