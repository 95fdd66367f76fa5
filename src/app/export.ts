/**
 * Getting things out for an instructor's own slides: the curve as SVG or 2× PNG, the TeX of
 * a panel, and the lesson state as JSON (and back).
 */
import type { LessonDefinition, LessonState } from './lesson';
import { sanitizeState } from './persist';
import { el } from './views/registry';

/** Presentation attributes resolved from CSS, so the file looks the same outside the app. */
const STYLE_PROPERTIES = ['fill', 'fill-opacity', 'stroke', 'stroke-width', 'stroke-dasharray', 'stroke-linecap', 'stroke-linejoin', 'opacity', 'font-size', 'font-family', 'paint-order', 'visibility'] as const;

export function standaloneSvg(source: SVGSVGElement): string {
  const copy = source.cloneNode(true) as SVGSVGElement;
  const originals = [source, ...source.querySelectorAll('*')];
  const copies = [copy, ...copy.querySelectorAll('*')];
  originals.forEach((node, i) => {
    const style = getComputedStyle(node);
    const target = copies[i] as SVGElement;
    target.setAttribute('style', STYLE_PROPERTIES.map((p) => `${p}:${style.getPropertyValue(p)}`).join(';'));
    target.removeAttribute('class');
    target.removeAttribute('tabindex');
  });
  copy.setAttribute('xmlns', 'http://www.w3.org/2000/svg');
  const [, , w, h] = (source.getAttribute('viewBox') ?? '0 0 640 480').split(' ');
  copy.setAttribute('width', w!);
  copy.setAttribute('height', h!);
  const background = getComputedStyle(source).backgroundColor;
  copy.insertAdjacentHTML('afterbegin', `<rect width="100%" height="100%" fill="${background}"/>`);
  return new XMLSerializer().serializeToString(copy);
}

export function download(name: string, blob: Blob): void {
  const url = URL.createObjectURL(blob);
  const a = el('a', { attrs: { href: url, download: name } });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

export function downloadSvg(svg: SVGSVGElement, name: string): void {
  download(`${name}.svg`, new Blob([standaloneSvg(svg)], { type: 'image/svg+xml' }));
}

/** The SVG drawn at twice its size onto a canvas: crisp on a slide. */
export async function downloadPng(svg: SVGSVGElement, name: string, scale = 2): Promise<void> {
  const text = standaloneSvg(svg);
  const url = URL.createObjectURL(new Blob([text], { type: 'image/svg+xml' }));
  try {
    const image = new Image();
    image.src = url;
    await image.decode();
    const canvas = el('canvas');
    canvas.width = image.width * scale;
    canvas.height = image.height * scale;
    const g = canvas.getContext('2d')!;
    g.scale(scale, scale);
    g.drawImage(image, 0, 0);
    const blob = await new Promise<Blob | null>((resolve) => canvas.toBlob(resolve, 'image/png'));
    if (blob) download(`${name}.png`, blob);
  } finally {
    URL.revokeObjectURL(url);
  }
}

export function downloadState(lesson: LessonDefinition, state: LessonState): void {
  const file = { app: 'spline-lab', version: 1, lesson: lesson.id, state };
  download(`${lesson.id}-state.json`, new Blob([JSON.stringify(file, null, 2)], { type: 'application/json' }));
}

/** Reads a state file; returns the state, or a message saying why it was refused. */
export function readStateFile(lesson: LessonDefinition, text: string): LessonState | string {
  try {
    const file = JSON.parse(text) as { app?: unknown; version?: unknown; lesson?: unknown; state?: unknown };
    if (file.app !== 'spline-lab' || file.version !== 1) return 'This is not a Spline Lab state file (or it comes from another version).';
    if (file.lesson !== lesson.id) return `This file is for the lesson “${String(file.lesson).slice(0, 40)}”, not “${lesson.id}”.`;
    const state = sanitizeState(lesson, file.state);
    return typeof state === 'string' ? `The state in this file does not fit this lesson. ${state}` : state;
  } catch {
    return 'This file is not valid JSON.';
  }
}

/** All the TeX of a panel, one formula per paragraph. */
export function panelTeX(panel: HTMLElement): string {
  return [...panel.querySelectorAll<HTMLElement>('[data-tex]')].filter((n) => !n.closest('[hidden]')).map((n) => n.dataset.tex!).join('\n\n');
}
