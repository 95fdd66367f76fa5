import { describe, expect, it } from 'vitest';
import '../../src/app/lessons';
import { allLessons, type Control, type LessonDefinition, type LessonState } from '../../src/app/lesson';
import { VIEW_PARTS } from '../../src/app/model/parts';
import type { LessonModel } from '../../src/app/model/types';

/** The states a control can ask for from `state`, each as the page makes it (shell.ts). */
function changedBy(control: Control, state: LessonState, lesson: LessonDefinition): LessonState[] {
  const withOption = (key: string, value: number | boolean | string) => {
    const next = { ...state, options: { ...state.options, [key]: value } };
    return lesson.onOptionChange?.(next, key) ?? next;
  };
  switch (control.type) {
    case 'toggle':
      return [withOption(control.key, !state.options[control.key])];
    case 'select':
      return control.choices.filter((c) => c.value !== String(state.options[control.key])).map((c) => withOption(control.key, c.value));
    case 'range': {
      const max = typeof control.max === 'function' ? control.max(state) : control.max;
      return [control.min, max, control.min + Math.round((max - control.min) / control.step / 2) * control.step].map((v) => withOption(control.key, v));
    }
    case 'button':
      return [control.action(state)];
    case 'text':
      return [];
  }
}

/** A model part as plain text, lazy parts worked out and exact numbers written out. */
const partText = (model: LessonModel, key: keyof LessonModel) => JSON.stringify(model[key] ?? null, (_, v: unknown) => (typeof v === 'bigint' ? v.toString() : v));

describe('controls that name their views', () => {
  const cases = allLessons().flatMap((lesson) => (lesson.controls ?? []).filter((c) => c.views).map((control) => ({ lesson, control })));

  it('exist, and name views of their own lesson', () => {
    expect(cases.length).toBeGreaterThan(5);
    for (const { lesson, control } of cases) for (const v of control.views!) expect(lesson.views, `${lesson.id}: ${control.label}`).toContain(v);
  });

  it.each(cases.map(({ lesson, control }) => [lesson.id, control.label, lesson, control] as const))('%s, “%s”, changes no other view', (_, __, lesson, control) => {
    // From the first state and from each one any control leads to (a mode where this one acts), where it is shown.
    const initial = lesson.initial();
    const starts = [initial, ...(lesson.controls ?? []).flatMap((c) => changedBy(c, initial, lesson))].filter((s) => control.shownWhen?.(s) ?? true);
    const others = lesson.views.filter((v) => !control.views!.includes(v));
    let changedOwn = false;
    for (const state of starts) {
      const before = lesson.derive(state);
      for (const next of changedBy(control, state, lesson)) {
        const after = lesson.derive(next);
        for (const view of others) for (const key of VIEW_PARTS[view]) expect(partText(after, key), `${view} (${key})`).toBe(partText(before, key));
        changedOwn ||= control.views!.some((view) => VIEW_PARTS[view].some((key) => partText(after, key) !== partText(before, key)));
      }
    }
    // And it does change a view it names: else it belongs in no embed at all.
    expect(changedOwn).toBe(true);
  });
});
