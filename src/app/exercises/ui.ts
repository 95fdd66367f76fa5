/**
 * The exercise pages: `#/exercises` (the list, with progress export and import) and
 * `#/exercises/<id>?seed=<n>` (one variant, part by part). Each answer is typeset back as it is
 * typed, checked by the exercise's pure `grade`, and the feedback, hints and worked solution
 * are announced in live regions. Progress is saved after every action. A grid part with a
 * figure (the continuity exercise) can also be answered by dragging in it: join-view.ts.
 */
import { POLYNOMIAL_EXAMPLES, ParseError, polyToTeX, readPolynomial } from '../../core';
import { download } from '../export';
import { getLesson } from '../lesson';
import { breakableList, renderTeX } from '../tex';
import { el, keepOverflowReachable } from '../views/registry';
import './index';
import { joinView } from './join-view';
import { headedColumns } from './parts';
import {
  exerciseRecord,
  loadProgress,
  mergeProgress,
  partRecord,
  progressFile,
  readProgressFile,
  recordCheck,
  recordHint,
  recordSolution,
  saveProgress,
  type PartProgress,
  type Progress,
} from './progress';
import {
  MAX_SEED,
  allExercises,
  formatExerciseRoute,
  getExercise,
  parseExerciseRoute,
  type AnswerValue,
  type ChoicePart,
  type ExerciseDefinition,
  type ExercisePart,
  type Grade,
  type GridPart,
  type Label,
  type PolynomialPart,
  type Rich,
  type SolutionLine,
  type TriangleLayout,
} from './registry';

/** Text with `$…$` TeX into a node, each formula typeset inline. */
function rich(node: HTMLElement, text: Rich): HTMLElement {
  text.split('$').forEach((piece, i) => {
    if (i % 2 === 0) {
      if (piece) node.append(piece);
      return;
    }
    const span = el('span', { className: 'tex-inline' });
    renderTeX(span, piece, false);
    node.append(span);
  });
  return node;
}

function texNode(tex: string, display: boolean, className = 'tex'): HTMLElement {
  const node = el(display ? 'div' : 'span', { className });
  renderTeX(node, tex, display);
  return node;
}

/** A name or value typeset on screen and said in words: the TeX is hidden from the reader. */
function spoken<T extends HTMLElement>(node: T, { tex, text }: Label): T {
  const math = texNode(tex, false, 'tex-inline');
  math.setAttribute('aria-hidden', 'true');
  node.append(math, el('span', { className: 'visually-hidden', text }));
  return node;
}

const capitalize = (text: string) => text.charAt(0).toUpperCase() + text.slice(1);
const percent = (x: number) => `${Math.round(x * 100)}%`;

/** One answer widget: what it holds, and how it shows a check's marks. */
interface Widget {
  root: HTMLElement;
  read(): AnswerValue;
  write(answer: AnswerValue): void;
  mark(grade: Grade | null): void;
}

function polynomialWidget(part: PolynomialPart, id: string): Widget {
  const input = el('input', {
    attrs: { id, type: 'text', spellcheck: 'false', autocomplete: 'off', autocapitalize: 'off', 'data-role': 'answer', 'aria-describedby': `${id}-preview` },
  });
  const lhs = texNode(part.lhs, false, 'tex-inline');
  lhs.setAttribute('aria-hidden', 'true');
  const label = el('label', { className: 'ex-lhs', attrs: { for: id } }, el('span', { className: 'visually-hidden', text: part.label }), lhs);
  const previewMath = el('span', { className: 'ex-preview-math' });
  const preview = el('p', { className: 'ex-preview', attrs: { id: `${id}-preview`, 'data-role': 'preview' } });
  const error = el('p', { className: 'ex-syntax', attrs: { id: `${id}-error`, 'data-role': 'syntax-error' } });
  error.hidden = true;

  const showError = (text: string, e: ParseError) => {
    const chars = Array.from(text);
    const at = Math.min(e.column - 1, chars.length);
    const echo = el('code', { className: 'ex-echo' }, chars.slice(0, at).join(''), el('mark', { text: chars[at] ?? ' ' }), chars.slice(at + 1).join(''));
    error.replaceChildren(el('span', { text: `${e.message}: ` }), echo);
    // In the preview's place, right under the field: nothing below moves.
    preview.hidden = true;
    error.hidden = false;
    input.setAttribute('aria-invalid', 'true');
    input.setAttribute('aria-describedby', `${id}-error`);
  };
  const refresh = () => {
    const text = input.value;
    error.hidden = true;
    preview.hidden = false;
    input.removeAttribute('aria-invalid');
    input.setAttribute('aria-describedby', `${id}-preview`);
    if (text.trim() === '') {
      preview.replaceChildren(el('span', { className: 'ex-muted', text: `Type a polynomial in t, such as ${POLYNOMIAL_EXAMPLES.join(' or ')}, to see it typeset here.` }));
      return;
    }
    try {
      const { coefficients } = readPolynomial(text);
      renderTeX(previewMath, `${part.lhs} ${polyToTeX(coefficients)}`, false);
      preview.replaceChildren(el('span', { className: 'ex-muted', text: 'Reads as ' }), previewMath);
    } catch (e) {
      if (!(e instanceof ParseError)) throw e;
      preview.replaceChildren();
      showError(text, e);
    }
  };
  input.addEventListener('input', refresh);
  refresh();
  return {
    root: el('div', { className: 'ex-poly' }, el('div', { className: 'ex-poly-row' }, label, input), preview, error),
    read: () => input.value,
    write: (answer) => {
      if (typeof answer !== 'string') return;
      input.value = answer;
      refresh();
    },
    mark: (grade) => input.closest('.ex-poly')!.setAttribute('data-mark', grade === null || grade.unreadable ? '' : grade.correct ? 'ok' : 'bad'),
  };
}


/** The fields of a grid part, rows × columns, each said as its row and, if headed, its column ("p₀₁, x"). */
function gridFields(part: GridPart, id: string): HTMLInputElement[][] {
  const inputs: HTMLInputElement[][] = part.rows.map((r, i) =>
    part.columns.map((c, j) => {
      const input = el('input', {
        attrs: { type: 'text', spellcheck: 'false', autocomplete: 'off', inputmode: 'text', 'aria-label': headedColumns(part.columns) ? `${r.text}, ${c.text}` : r.text, 'data-row': String(i), 'data-col': String(j), id: `${id}-${i}-${j}` },
      });
      input.addEventListener('input', () => {
        delete input.parentElement!.dataset.mark;
        input.removeAttribute('aria-invalid');
      });
      // Up and down move between rows, as in a spreadsheet; left and right stay inside the entry.
      input.addEventListener('keydown', (e) => {
        const target = e.key === 'ArrowDown' ? inputs[i + 1]?.[j] : e.key === 'ArrowUp' ? inputs[i - 1]?.[j] : undefined;
        if (target) {
          e.preventDefault();
          target.focus();
        }
      });
      return input;
    }),
  );
  return inputs;
}

/** The fields as a table: a row per grid row under the column headings, with the part's TeX in front. */
function gridTable(part: GridPart, inputs: readonly HTMLInputElement[][]): HTMLElement {
  const table = el('table', { className: `ex-grid${part.brackets ? ' ex-matrix' : ''}`, attrs: { 'data-role': 'grid' } });
  table.append(el('caption', { className: 'visually-hidden', text: part.title }));
  if (headedColumns(part.columns)) {
    const head = el('tr', {}, el('td'));
    part.columns.forEach((c) => head.append(spoken(el('th', { attrs: { scope: 'col' } }), c)));
    table.append(el('thead', {}, head));
  }
  const body = el('tbody');
  part.rows.forEach((r, i) => body.append(el('tr', {}, spoken(el('th', { attrs: { scope: 'row' } }), r), ...inputs[i]!.map((input) => el('td', {}, input)))));
  table.append(body);
  const lhs = part.lhs ? texNode(part.lhs, false, 'tex-inline ex-grid-lhs') : null;
  lhs?.setAttribute('aria-hidden', 'true');
  return el('div', { className: 'ex-grid-wrap' }, ...(lhs ? [lhs] : []), table);
}

/**
 * The fields as de Casteljau's triangle: the given top row, then a row per level. With n given
 * entries the grid has 2n columns and each entry spans two, one column further in per level, so
 * it sits under the gap between its two parents. The rows come level by level, left to right,
 * so that is also the order of the fields for the keyboard. Too narrow for that, the CSS stacks
 * the levels instead.
 */
function gridTriangle(part: GridPart, { top }: TriangleLayout, inputs: readonly HTMLInputElement[][], id: string): HTMLElement {
  const triangle = el('div', { className: 'ex-grid ex-tri', attrs: { 'data-role': 'grid', role: 'group', 'aria-label': part.title } });
  triangle.style.setProperty('--tri-columns', String(2 * top.length));
  const entry = (level: number, index: number, label: Label, body: HTMLElement) => {
    const nameId = `${id}-name-${level}-${index}`;
    const node = el('div', { className: 'ex-tri-entry', attrs: { role: 'group', 'aria-labelledby': nameId } }, spoken(el('span', { className: 'ex-tri-name', attrs: { id: nameId } }), label), body);
    node.style.gridRow = String(level + 1);
    node.style.gridColumn = `${1 + level + 2 * index} / span 2`;
    return node;
  };
  // A point as it is written, (x, y), with a field in each place; the fields' names say the rest.
  const punctuation = (text: string) => el('span', { text, attrs: { 'aria-hidden': 'true' } });
  const point = (fields: readonly HTMLInputElement[]) =>
    el('span', { className: 'ex-tri-point' }, punctuation('('), ...fields.flatMap((input, j) => [...(j ? [punctuation(',')] : []), el('span', { className: 'ex-tri-cell' }, input)]), punctuation(')'));
  let row = 0;
  for (let level = 0; level < top.length; level++) {
    const entries = Array.from({ length: top.length - level }, (_, index) => {
      if (level === 0) return entry(0, index, top[index]!.label, spoken(el('span', { className: 'ex-tri-given' }), top[index]!.value));
      const k = row++;
      return entry(level, index, part.rows[k]!, point(inputs[k]!));
    });
    triangle.append(el('div', { className: 'ex-tri-level' }, ...entries));
  }
  return el('div', { className: 'ex-tri-wrap' }, triangle);
}

function gridWidget(part: GridPart, id: string): Widget {
  const inputs = gridFields(part, id);
  const grid = part.triangle ? gridTriangle(part, part.triangle, inputs, id) : gridTable(part, inputs);
  // A figure beside the grid: its handles and the fields are one state (see join-view.ts).
  const figure = part.figure ? joinView(part.figure, inputs, id) : null;
  return {
    root: figure ? el('div', { className: 'ex-join' }, el('div', { className: 'ex-join-fields' }, grid, figure.errors), figure.figure) : grid,
    read: () => inputs.map((row) => row.map((input) => input.value)),
    write: (answer) => {
      if (!Array.isArray(answer) || answer.length !== inputs.length) return;
      answer.forEach((row, i) => {
        if (Array.isArray(row) && row.length === inputs[i]!.length) row.forEach((v, j) => (inputs[i]![j]!.value = String(v)));
      });
      figure?.sync();
    },
    mark: (grade) => {
      inputs.forEach((row, i) =>
        row.forEach((input, j) => {
          const good = grade?.entries?.[i]?.[j];
          const filled = input.value.trim() !== '';
          const mark = grade === null || good === undefined || (!filled && grade.unreadable) ? '' : good ? 'ok' : 'bad';
          input.parentElement!.dataset.mark = mark;
          if (mark === 'bad') input.setAttribute('aria-invalid', 'true');
          else input.removeAttribute('aria-invalid');
        }),
      );
    },
  };
}

function choiceWidget(part: ChoicePart, id: string): Widget {
  const boxes = part.options.map((option, k) => {
    const box = el('input', { attrs: { type: 'checkbox', id: `${id}-${k}`, 'data-option': String(k) } });
    const label = el('label', { className: 'control', attrs: { for: `${id}-${k}` } }, box, ' ');
    label.append(rich(el('span'), option));
    return { box, label };
  });
  const fieldset = el('fieldset', { className: 'ex-choice' }, el('legend', { className: 'visually-hidden', text: part.title }), ...boxes.map((b) => b.label));
  return {
    root: fieldset,
    read: () => boxes.flatMap((b, k) => (b.box.checked ? [k] : [])),
    write: (answer) => {
      if (!Array.isArray(answer)) return;
      boxes.forEach((b, k) => (b.box.checked = (answer as unknown[]).includes(k)));
    },
    mark: (grade) => boxes.forEach((b, k) => (b.label.dataset.mark = grade?.options?.[k] === undefined ? '' : grade.options[k] ? 'ok' : 'bad')),
  };
}

function widgetFor(part: ExercisePart, id: string): Widget {
  switch (part.kind) {
    case 'polynomial': return polynomialWidget(part, id);
    case 'grid': return gridWidget(part, id);
    case 'choice': return choiceWidget(part, id);
  }
}

function gradeOf(part: ExercisePart, answer: AnswerValue): Grade {
  return (part.grade as (a: AnswerValue) => Grade)(answer);
}

function solutionItem(line: SolutionLine): HTMLElement {
  const li = el('li');
  if (line.note) li.append(rich(el('p', { className: 'ex-note' }), line.note));
  if (line.tex) li.append(texNode(line.tex, true));
  return li;
}

interface PartActions {
  record(): PartProgress;
  /** The part's content changed size (a hint or the solution appeared). */
  resized(): void;
  check(answer: AnswerValue, grade: Grade): void;
  hint(): void;
  solution(): void;
}

function partView(part: ExercisePart, index: number, total: number, actions: PartActions): HTMLElement {
  const id = `part-${part.id}`;
  const status = el('span', { className: 'ex-part-status', attrs: { 'data-role': 'part-status' } });
  const heading = el('h2', { attrs: { id: `${id}-title` } }, `Part ${index + 1} of ${total}: ${part.title} `, status);
  const widget = widgetFor(part, `${id}-answer`);
  const check = el('button', { className: 'btn btn-primary', text: 'Check', attrs: { type: 'submit', 'data-role': 'check' } });
  const hintButton = el('button', { className: 'btn', attrs: { type: 'button', 'data-role': 'hint' } });
  const solutionButton = el('button', { className: 'btn', attrs: { type: 'button', 'data-role': 'show-solution', 'aria-expanded': 'false', 'aria-controls': `${id}-solution` } });
  const form = el('form', { className: 'ex-answer', attrs: { novalidate: '', 'aria-labelledby': `${id}-title` } }, widget.root, el('div', { className: 'controls' }, check, hintButton, solutionButton));
  const feedback = el('p', { className: 'ex-feedback', attrs: { role: 'status', 'data-role': 'feedback' } });
  const hints = el('ol', { className: 'ex-hints', attrs: { 'data-role': 'hints', 'aria-live': 'polite', 'aria-label': 'Hints' } });
  const solution = el('div', { className: 'ex-solution', attrs: { id: `${id}-solution`, 'data-role': 'solution' } });
  solution.hidden = true;

  const showGrade = (grade: Grade | null) => {
    widget.mark(grade);
    feedback.dataset.result = grade === null ? '' : grade.unreadable ? 'unreadable' : grade.correct ? 'correct' : 'wrong';
    if (!grade) return feedback.replaceChildren();
    const lead = grade.unreadable ? 'Cannot check yet: ' : grade.correct ? '✓ ' : '✗ ';
    const credit = !grade.correct && !grade.unreadable && grade.score > 0 ? ` (partial credit: ${percent(grade.score)})` : '';
    feedback.textContent = `${lead}${grade.message}${credit}`;
  };
  const showStatus = () => {
    const r = actions.record();
    status.textContent = r.solved ? '✓ solved' : r.attempts > 0 ? `best ${percent(r.score)}` : '';
    status.dataset.state = r.solved ? 'solved' : r.attempts > 0 ? 'tried' : '';
  };
  const showHints = (count: number) => {
    while (hints.childElementCount < count) {
      const k = hints.childElementCount;
      hints.append(rich(el('li', { attrs: { 'data-hint': String(k + 1) } }), part.hints[k]!));
    }
    const left = part.hints.length - count;
    hintButton.textContent = left > 0 ? `Hint ${count + 1} of ${part.hints.length}` : 'No more hints';
    // A button that disables itself would drop the keyboard focus: hand it on to the next step.
    if (left <= 0 && document.activeElement === hintButton) solutionButton.focus();
    hintButton.disabled = left <= 0;
  };
  const showSolution = (open: boolean) => {
    if (open && !solution.childElementCount) {
      solution.append(el('h3', { text: 'Worked solution' }), el('ol', {}, ...part.solution.map(solutionItem)));
    }
    solution.hidden = !open;
    solutionButton.setAttribute('aria-expanded', String(open));
    solutionButton.textContent = open ? 'Hide the worked solution' : 'Show the worked solution';
  };

  form.addEventListener('submit', (e) => {
    e.preventDefault();
    const answer = widget.read();
    const grade = gradeOf(part, answer);
    showGrade(grade);
    actions.check(answer, grade);
    showStatus();
    // On a phone the message can land below the screen, under the part's buttons.
    feedback.scrollIntoView({ block: 'nearest' });
  });
  hintButton.addEventListener('click', () => {
    actions.hint();
    showHints(actions.record().hints);
    actions.resized();
  });
  solutionButton.addEventListener('click', () => {
    const open = solution.hidden;
    if (open) actions.solution();
    showSolution(open);
    actions.resized();
  });

  // Back where the student left it: the last answer with its marks, the hints, the solution.
  const saved = actions.record();
  if (saved.answer !== undefined) {
    widget.write(saved.answer);
    showGrade(gradeOf(part, widget.read()));
  }
  showHints(saved.hints);
  showSolution(saved.solution);
  showStatus();

  const prompt = rich(el('p', { className: 'ex-prompt' }), part.prompt);
  return el('li', { className: 'ex-part panel', attrs: { 'data-part': part.id, 'aria-labelledby': `${id}-title` } }, heading, prompt, form, feedback, hints, solution);
}

function notices(messages: readonly string[]): HTMLElement {
  const box = el('p', { className: 'lesson-status', attrs: { role: 'status', 'data-role': 'notice' } });
  box.textContent = messages.join(' ');
  return box;
}

function randomSeed(except: number): number {
  for (;;) {
    const seed = 1 + Math.floor(Math.random() * MAX_SEED);
    if (seed !== except) return seed;
  }
}

function showExercise(main: HTMLElement, exercise: ExerciseDefinition, seed: number, start: Progress, messages: string[]): void {
  let progress = start;
  const variant = exercise.generate(seed);
  const partIds = variant.parts.map((p) => p.id);
  const record = () => exerciseRecord(progress, exercise.id, seed);
  const update = (next: Progress) => {
    progress = next;
    saveProgress(progress);
    showScore();
  };

  document.title = `${exercise.title} — Exercises — Spline Lab`;
  const root = el('section', { className: 'exercise', attrs: { 'data-exercise': exercise.id, 'data-seed': String(seed), 'aria-labelledby': 'exercise-title' } });
  const crumbs = el('nav', { className: 'ex-crumbs', attrs: { 'aria-label': 'Breadcrumb' } }, el('a', { text: 'Exercises', attrs: { href: '#/exercises' } }), ` › ${exercise.title}`);
  const title = el('h1', { text: exercise.title, attrs: { id: 'exercise-title' } });
  const tools = el('div', { className: 'controls ex-variant' });
  if (exercise.varies !== false) {
    const origin = exercise.origin ?? 'the lecture’s numbers';
    tools.append(el('span', { attrs: { 'data-role': 'variant' }, text: seed === 0 ? `${capitalize(origin)}.` : `Variant ${seed}: share this page’s link and everyone gets the same numbers.` }));
    const fresh = el('button', { className: 'btn', text: 'New numbers', attrs: { type: 'button', 'data-role': 'new-variant' } });
    fresh.addEventListener('click', () => (location.hash = formatExerciseRoute(exercise.id, randomSeed(seed))));
    tools.append(fresh);
    if (seed !== 0) tools.append(el('a', { className: 'btn', text: capitalize(origin), attrs: { href: formatExerciseRoute(exercise.id, 0), 'data-role': 'lecture-variant' } }));
  }
  const lesson = getLesson(exercise.lesson);
  if (lesson) tools.append(el('a', { className: 'btn', text: `Lesson: ${lesson.title}`, attrs: { href: `#/${lesson.id}`, 'data-role': 'lesson-link' } }));
  const score = el('p', { className: 'ex-score', attrs: { 'data-role': 'score' } });
  const showScore = () => {
    const r = record();
    const solved = partIds.filter((p) => r.parts[p]?.solved).length;
    score.textContent =
      solved === partIds.length
        ? `Score ${percent(r.score)}: every part is right.${exercise.varies === false ? '' : ' Try new numbers to practise again.'}`
        : `Score ${percent(r.score)}: ${solved} of ${partIds.length} parts right, ${r.attempts} ${r.attempts === 1 ? 'check' : 'checks'}.`;
  };
  showScore();

  // Inline maths in display style: on a phone it breaks after a comma instead of running off the screen.
  const givenLines = variant.given.map((g) => el('p', { className: 'ex-given-line' }, texNode(`\\displaystyle ${breakableList(g)}`, false, 'tex-inline')));
  const given = el('div', { className: 'panel ex-given', attrs: { 'data-role': 'given' } }, rich(el('p'), variant.statement), ...givenLines);
  const parts = el('ol', { className: 'ex-parts' });
  const resized = keepOverflowReachable(root);
  variant.parts.forEach((part, i) =>
    parts.append(
      partView(part, i, variant.parts.length, {
        record: () => partRecord(record(), part.id),
        resized,
        check: (answer, grade) => update(recordCheck(progress, exercise.id, seed, partIds, part.id, answer, grade)),
        hint: () => update(recordHint(progress, exercise.id, seed, partIds, part.id, part.hints.length)),
        solution: () => update(recordSolution(progress, exercise.id, seed, partIds, part.id)),
      }),
    ),
  );
  root.append(crumbs, title, notices(messages), tools, given, score, parts);
  main.append(root);
  resized();
}

function showList(main: HTMLElement, start: Progress, messages: string[]): void {
  let progress = start;
  document.title = 'Exercises — Spline Lab';
  const root = el('section', { className: 'exercise-list', attrs: { 'data-role': 'exercise-list', 'aria-labelledby': 'exercises-title' } });
  const list = el('ol', { className: 'ex-list' });
  const render = () => {
    list.replaceChildren(
      ...allExercises().map((exercise) => {
        const r = progress.exercises[exercise.id];
        const lesson = getLesson(exercise.lesson);
        const state = r && r.attempts > 0 ? `Best ${percent(r.best)}, ${r.attempts} ${r.attempts === 1 ? 'check' : 'checks'}` : 'Not started';
        return el(
          'li',
          { className: 'panel', attrs: { 'data-exercise-id': exercise.id } },
          el('a', { className: 'ex-list-title', text: exercise.title, attrs: { href: formatExerciseRoute(exercise.id, 0) } }),
          el('p', { text: exercise.summary }),
          el('p', { className: 'ex-muted' }, el('span', { text: state, attrs: { 'data-role': 'exercise-progress' } }), ...(lesson ? [' · practises ', el('a', { text: lesson.title, attrs: { href: `#/${lesson.id}` } })] : [])),
        );
      }),
    );
  };
  render();
  const said = el('p', { className: 'ex-file-status', attrs: { role: 'status', 'data-role': 'progress-status' } });
  const exportButton = el('button', { className: 'btn', text: 'Export progress', attrs: { type: 'button', 'data-role': 'export-progress' } });
  exportButton.addEventListener('click', () => {
    download('spline-lab-progress.json', new Blob([progressFile(progress)], { type: 'application/json' }));
    said.textContent = 'Progress exported as spline-lab-progress.json.';
  });
  const input = el('input', { attrs: { type: 'file', accept: 'application/json,.json', 'data-role': 'import-progress', 'aria-label': 'Import progress from a file' } });
  input.addEventListener('change', async () => {
    const file = input.files?.[0];
    if (!file) return;
    const result = readProgressFile(await file.text());
    input.value = '';
    if (typeof result === 'string') {
      said.textContent = result;
      return;
    }
    progress = mergeProgress(progress, result);
    saveProgress(progress);
    render();
    const n = Object.keys(result.exercises).length;
    said.textContent = `Imported progress for ${n} ${n === 1 ? 'exercise' : 'exercises'}.`;
  });
  root.append(
    el('h1', { text: 'Exercises', attrs: { id: 'exercises-title' } }),
    notices(messages),
    el('p', { className: 'intro', text: 'The lecture’s exercises, checked as you go: type an answer, see it typeset, check it, and ask for up to three hints or the worked solution. Each exercise starts with the lecture’s numbers; New numbers gives a fresh variant whose link you can share.' }),
    list,
    el('div', { className: 'controls' }, exportButton, el('label', { className: 'btn file-label' }, 'Import progress', input), said),
  );
  main.append(root);
}

/** Mounts the page for `#/exercises…` into main. */
export function mountExercises(main: HTMLElement, hash: string): void {
  const route = parseExerciseRoute(hash);
  const loaded = loadProgress();
  const messages = loaded.notice ? [loaded.notice] : [];
  const exercise = route.id ? getExercise(route.id) : undefined;
  if (!exercise) {
    if (route.id) messages.push(`There is no exercise called “${route.id}”. Pick one below.`);
    showList(main, loaded.progress, messages);
    return;
  }
  if (route.badSeed) messages.push(`The seed in this link is not a whole number from 0 to ${MAX_SEED}, so the lecture’s numbers are shown.`);
  showExercise(main, exercise, route.seed, loaded.progress, messages);
}
