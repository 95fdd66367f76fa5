import type { ViewName } from '../lesson';
import type { LessonModel } from './types';

/** The parts of a lesson's model each view draws: a view is shown when one of its parts is there (shell.ts). */
export const VIEW_PARTS: Record<ViewName, readonly (keyof LessonModel)[]> = {
  curve: ['scene'],
  equations: ['system', 'equations'],
  'constraint-matrix': ['system'],
  'basis-matrix': ['system'],
  coefficients: ['system'],
  blending: ['blending'],
  'per-axis': ['perAxis'],
  notes: ['notes', 'table', 'warning', 'badges'],
};
