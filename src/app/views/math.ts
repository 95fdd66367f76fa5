/**
 * The KaTeX views of a cubic family's constraint system: equations, constraint matrix,
 * basis matrix (with its derivation) and coefficients. They format what the core solved.
 */
import { fractionTeX, geometryTeX, matrixTeX, renderTeX, texLabelText } from '../tex';
import type { LessonModel, SystemModel } from '../model/types';
import { defineView, el, setAttr, type ViewContext } from './registry';

const UNKNOWNS = ['a', 'b', 'c', 'd'];

/** "3a + 2b + c" from a row of exact entries; entries wrapped per column when `color` is set. */
export function combinationTeX(row: readonly string[], names: readonly string[], color?: (j: number) => number): string {
  const terms: string[] = [];
  row.forEach((value, j) => {
    if (value === '0') return;
    const negative = value.startsWith('-');
    const abs = negative ? value.slice(1) : value;
    const body = `${abs === '1' ? '' : fractionTeX(abs)}${names[j]}`;
    const term = color ? geometryTeX(color(j), body) : body;
    terms.push(terms.length === 0 ? `${negative ? '-' : ''}${term}` : `${negative ? '-' : '+'} ${term}`);
  });
  return terms.length ? terms.join(' ') : '0';
}

const isUnitRow = (row: readonly string[]) => row.filter((x) => x !== '0').length === 1 && row.includes('1');

function axisGeometryNames(system: SystemModel, axis: string): string[] {
  const lower = axis.toLowerCase();
  // Hermite names are functions of the axis (X(0)); neighbour-point names become x_{i-1} etc.
  return system.geometryLabels.map((g) => (g.startsWith('P') ? g.replace(/^P/, axis) : g.replace(/^p/, lower)));
}

/** A block that typesets TeX into a persistent element. */
function texBlock(className = 'tex'): HTMLDivElement {
  return el('div', { className });
}

/** The i-th TeX block of a list, created on first use (one per axis, kept across frames). */
function blockAt(blocks: HTMLDivElement[], container: HTMLElement, i: number): HTMLDivElement {
  let block = blocks[i];
  if (!block) {
    block = texBlock();
    blocks.push(block);
    container.append(block);
  }
  return block;
}

function createEquations(root: HTMLElement, _ctx: ViewContext) {
  const blocks = el('div', { className: 'equations' });
  root.append(blocks);
  const axisBlocks: HTMLDivElement[] = [];
  return {
    update(model: LessonModel) {
      const system = model.system;
      const rows: string[] = [];
      if (system) {
        system.axes.forEach((axis) => {
          const names = axisGeometryNames(system, axis.name);
          const lines = system.constraintMatrix.map((cRow, i) => {
            const label = system.constraintLabels[i]!.replace(/^X/, axis.name);
            const lhs = combinationTeX(cRow, UNKNOWNS);
            const rRow = system.geometryMap[i]!;
            const { factor, scaled } = system.geometryRows[i]!;
            // One factor before the terms, not one in each: d = 1/6(x₁ + 4x₂ + x₃) also fits a phone.
            const combination = factor === '1' ? combinationTeX(rRow, names, (j) => j) : `${fractionTeX(factor)}(${combinationTeX(scaled, names, (j) => j)})`;
            const rhs = isUnitRow(rRow)
              ? geometryTeX(rRow.indexOf('1'), fractionTeX(axis.constraintValues[i]!))
              : `${combination} = ${fractionTeX(axis.constraintValues[i]!)}`;
            return `${label}\\colon & ${lhs} = ${rhs}`;
          });
          rows.push(`\\begin{aligned} ${lines.join(' \\\\ ')} \\end{aligned}`);
        });
      }
      for (const extra of model.equations ?? []) rows.push(extra.tex);
      while (axisBlocks.length < rows.length) {
        const b = texBlock();
        axisBlocks.push(b);
        blocks.append(b);
      }
      axisBlocks.forEach((b, i) => {
        b.hidden = i >= rows.length;
        if (i < rows.length) renderTeX(b, rows[i]!);
      });
    },
  };
}

function geometryVectorTeX(system: SystemModel, axis?: string): string {
  const names = axis ? axisGeometryNames(system, axis) : system.geometryLabels;
  return matrixTeX(names.map((g, j) => [geometryTeX(j, g)]));
}

function createConstraintMatrix(root: HTMLElement) {
  const symbolic = texBlock();
  const numeric = el('div', { className: 'numeric' });
  root.append(symbolic, numeric);
  const blocks: HTMLDivElement[] = [];
  return {
    update(model: LessonModel) {
      const system = model.system;
      if (!system) return;
      const c = matrixTeX(system.constraintMatrix);
      const unknowns = matrixTeX(UNKNOWNS.map((u) => [u]));
      const isIdentity = system.geometryMap.every((row, i) => row.every((x, j) => x === (i === j ? '1' : '0')));
      // R with its common factor pulled out, as M is: 1/6[1 4 1 0; …] reads better than sixths in every cell.
      const { geometryMapFactor: k, geometryMapScaled: scaled } = system;
      const r = k && k !== '1' && scaled ? `${fractionTeX(k)}${matrixTeX(scaled)}` : matrixTeX(system.geometryMap.map((row) => row.map(fractionTeX)));
      const rhs = isIdentity ? geometryVectorTeX(system) : `${r}${geometryVectorTeX(system)}`;
      renderTeX(symbolic, `\\underbrace{${c}}_{C}${unknowns} = ${rhs}`);
      system.axes.forEach((axis, i) => {
        const b = blockAt(blocks, numeric, i);
        const values = matrixTeX(axis.constraintValues.map((v, j) => [geometryTeX(j, fractionTeX(v))]));
        renderTeX(b, `${axis.name}\\colon\\; ${c}${matrixTeX(UNKNOWNS.map((u) => [`${u}_${axis.name.toLowerCase()}`]))} = ${values}`);
      });
    },
  };
}

function createBasisMatrix(root: HTMLElement, ctx: ViewContext) {
  const legend = el('div', { className: 'legend', attrs: { role: 'group', 'aria-label': 'Geometry entries' } });
  const symbolic = texBlock();
  const numeric = el('div', { className: 'numeric' });
  const toggle = el('button', { className: 'btn', text: 'Derive M step by step', attrs: { type: 'button', 'aria-expanded': 'false', 'data-role': 'derive' } });
  const derivation = el('ol', { className: 'derivation', attrs: { 'data-role': 'derivation' } });
  derivation.hidden = true;
  root.append(legend, symbolic, numeric, toggle, derivation);
  const blocks: HTMLDivElement[] = [];
  let legendKey = '';
  let derivationKey = '';
  let lastSystem: SystemModel | undefined;

  toggle.addEventListener('click', () => {
    derivation.hidden = !derivation.hidden;
    toggle.setAttribute('aria-expanded', String(!derivation.hidden));
    toggle.textContent = derivation.hidden ? 'Derive M step by step' : 'Hide the derivation';
    if (lastSystem) drawDerivation(lastSystem);
  });

  function drawDerivation(system: SystemModel) {
    if (derivation.hidden) return;
    const key = system.derivation.map((s) => s.operation).join('|') + system.basis.join(';');
    if (key === derivationKey) return;
    derivationKey = key;
    const start = el('li');
    renderTeX(start, `\\left[\\,C \\;\\middle|\\; R\\,\\right] = \\left[\\,${matrixTeX(system.constraintMatrix, 'matrix')} \\;\\middle|\\; ${matrixTeX(system.geometryMap.map((r) => r.map(fractionTeX)), 'matrix')}\\,\\right]`);
    const items = system.derivation.map((step) => {
      const li = el('li');
      renderTeX(li, `${step.operation}:\\quad \\left[\\,${matrixTeX(step.left.map((r) => r.map(fractionTeX)), 'matrix')} \\;\\middle|\\; ${matrixTeX(step.right.map((r) => r.map(fractionTeX)), 'matrix')}\\,\\right]`);
      return li;
    });
    const end = el('li', { text: 'The left half is now the identity, so the right half is M = C⁻¹R.' });
    derivation.replaceChildren(start, ...items, end);
  }

  return {
    update(model: LessonModel) {
      const system = model.system;
      if (!system) return;
      lastSystem = system;
      const key = system.geometryLabels.join('|');
      if (key !== legendKey) {
        legendKey = key;
        legend.replaceChildren(
          ...system.geometryLabels.map((g, j) => {
            // The typeset label's MathML is not a name every tool reads: say it in words too.
            const chip = el('button', { className: `chip g${j}`, attrs: { type: 'button', 'data-geometry': String(j), 'aria-label': texLabelText(g) } });
            renderTeX(chip, g, false);
            chip.addEventListener('focus', () => ctx.highlight(j));
            chip.addEventListener('blur', () => ctx.highlight(null));
            chip.addEventListener('pointerenter', () => ctx.highlight(j));
            chip.addEventListener('pointerleave', () => ctx.highlight(null));
            return chip;
          }),
        );
      }
      const columns = (rows: string[][]) => rows.map((r) => r.map((x, j) => geometryTeX(j, fractionTeX(x))));
      const factor = system.basisFactor === '1' ? '' : fractionTeX(system.basisFactor);
      const m = `${factor}${matrixTeX(columns(system.basisScaled))}`;
      // On a phone the product M G goes to a line of its own (styles.css, .tex .katex-display).
      renderTeX(symbolic, `M = C^{-1}R = ${m},\\allowbreak\\qquad ${matrixTeX(UNKNOWNS.map((u) => [u]))} = M ${geometryVectorTeX(system)}`);
      system.axes.forEach((axis, i) => {
        const b = blockAt(blocks, numeric, i);
        const g = matrixTeX(axis.geometry.map((v, j) => [geometryTeX(j, fractionTeX(v))]));
        const result = matrixTeX(axis.coefficients.map((v) => [fractionTeX(v)]));
        renderTeX(b, `${axis.name}\\colon\\; ${m}${g} = ${result}`);
      });
      drawDerivation(system);
    },
  };
}

/** A column heading for an axis: X_a (a segment's X) reads as X with a subscript a. */
function axisHeading(name: string): HTMLTableCellElement {
  const [base, sub] = name.split('_');
  return el('th', { attrs: { scope: 'col' } }, base!, ...(sub ? [el('sub', { text: sub })] : []));
}

function createCoefficients(root: HTMLElement) {
  const table = el('table', { className: 'coef-table' });
  const polys = el('div', { className: 'polys' });
  root.append(table, polys);
  let shapeKey = '';
  const cells = new Map<string, HTMLElement>();
  const polyBlocks: HTMLDivElement[] = [];
  return {
    update(model: LessonModel) {
      const system = model.system;
      if (!system) return;
      const key = system.axes.map((a) => a.name).join('');
      if (key !== shapeKey) {
        shapeKey = key;
        cells.clear();
        const head = el('tr', {}, el('th', { text: 'coefficient', attrs: { scope: 'col' } }), ...system.axes.map((a) => axisHeading(a.name)));
        const rows = UNKNOWNS.map((u, i) =>
          el('tr', {}, el('th', { text: u, attrs: { scope: 'row' } }), ...system.axes.map((a) => {
            const td = el('td', { attrs: { 'data-axis': a.name.toLowerCase(), 'data-coef': u } });
            cells.set(`${a.name}${i}`, td);
            return td;
          })),
        );
        table.replaceChildren(el('thead', {}, head), el('tbody', {}, ...rows));
      }
      system.axes.forEach((axis, k) => {
        axis.coefficients.forEach((v, i) => {
          const td = cells.get(`${axis.name}${i}`)!;
          setAttr(td, 'data-value', v);
          renderTeX(td, fractionTeX(v), false);
        });
        let b = polyBlocks[k];
        if (!b) {
          b = texBlock();
          b.dataset.role = 'polynomial';
          // A named maths expression: the label is the polynomial in plain text.
          b.setAttribute('role', 'math');
          polyBlocks.push(b);
          polys.append(b);
        }
        setAttr(b, 'data-axis', axis.name.toLowerCase());
        setAttr(b, 'aria-label', `${axis.name}(t) = ${axis.polynomialText}`);
        renderTeX(b, `${axis.name}(t) = ${axis.polynomialTeX}`);
      });
    },
  };
}

defineView('equations', 'Constraint equations', createEquations, { dragPace: 'reading' });
defineView('constraint-matrix', 'Constraint matrix', (root) => createConstraintMatrix(root), { dragPace: 'reading' });
defineView('basis-matrix', 'Basis matrix', createBasisMatrix, { dragPace: 'reading' });
defineView('coefficients', 'Coefficients', (root) => createCoefficients(root), { dragPace: 'reading' });

