import katex from 'katex';

/**
 * KaTeX into an element, skipped when the TeX has not changed: during a drag most
 * formulas (constraint and basis matrices) stay the same, and re-typesetting them would
 * cost more than everything else in the frame.
 */
const rendered = new WeakMap<Element, string>();

export function renderTeX(el: HTMLElement, tex: string, display = true): void {
  if (rendered.get(el) === tex) return;
  rendered.set(el, tex);
  katex.render(tex, el, {
    displayMode: display,
    output: 'htmlAndMathml',
    throwOnError: false,
    // Only our own \htmlClass / \htmlData are trusted: they tie matrix columns to colours.
    trust: (context) => context.command === '\\htmlClass' || context.command === '\\htmlData',
    strict: 'ignore',
  });
  el.dataset.tex = tex;
}

/** Wraps TeX so its colour and hover highlight follow geometry entry `index`. */
export function geometryTeX(index: number, tex: string): string {
  return `\\htmlClass{g${index}}{${tex}}`;
}

/** `\begin{pmatrix} … \end{pmatrix}` from rows of TeX cells. */
export function matrixTeX(rows: readonly (readonly string[])[], env = 'bmatrix'): string {
  return `\\begin{${env}} ${rows.map((r) => r.join(' & ')).join(' \\\\ ')} \\end{${env}}`;
}

/** Exact string such as "-1/2" to TeX. */
export function fractionTeX(value: string): string {
  const m = /^(-?)(\d+)\/(\d+)$/.exec(value);
  return m ? `${m[1]}\\tfrac{${m[2]}}{${m[3]}}` : value;
}
