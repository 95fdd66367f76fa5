/**
 * `<spline-lab lesson="hermite" views="curve,coefficients">`: one live view of a lesson for
 * static course sites. Everything renders inside a shadow root, so the host page's CSS cannot
 * reach in (and ours cannot leak out).
 */
import katex from 'katex';
import katexCss from 'katex/dist/katex.min.css?inline';
import appCss from './styles.css?inline';
import './app/views';
import './app/lessons';
import './app/fonts';
import { provideKatex } from './app/katex-source';
import { getLesson } from './app/lesson';
import { mountLesson, type MountedLesson } from './app/shell';

// The element's bundle carries KaTeX itself.
provideKatex(katex);

const FONT_FACE = /@font-face\s*{[^}]*}/g;
/** The app's :root rules (palette, fonts) apply to the element itself inside its shadow tree. */
const hostRules = (css: string) => css.replace(/:root/g, ':host');

// Taking the CSS as a parameter matters: the bundler builds the imported string from
// pieces, and a method called on the import directly would bind to its last piece only.
const fontFaces = (css: string) => (css.match(FONT_FACE) ?? []).join('\n');
const withoutFontFaces = (css: string) => css.replace(FONT_FACE, '');

/** @font-face does not work inside a shadow root, so KaTeX's fonts are declared once on the page. */
function declareFonts(): void {
  if (document.querySelector('style[data-spline-lab-fonts]')) return;
  const style = document.createElement('style');
  style.dataset.splineLabFonts = '';
  style.textContent = fontFaces(katexCss);
  document.head.append(style);
}

export class SplineLabElement extends HTMLElement {
  static observedAttributes = ['lesson', 'views'];
  private mounted: MountedLesson | null = null;

  connectedCallback(): void {
    this.render();
  }

  attributeChangedCallback(): void {
    if (this.isConnected) this.render();
  }

  disconnectedCallback(): void {
    this.mounted?.dispose();
    this.mounted = null;
  }

  private render(): void {
    declareFonts();
    const shadow = this.shadowRoot ?? this.attachShadow({ mode: 'open' });
    this.mounted?.dispose();
    const style = document.createElement('style');
    // :root rules of the app apply to the element's host inside the shadow tree.
    style.textContent = `${withoutFontFaces(katexCss)}\n${hostRules(appCss)}\n:host { display: block; }`;
    const container = document.createElement('div');
    container.className = 'embed';
    shadow.replaceChildren(style, container);
    const lesson = getLesson(this.getAttribute('lesson') ?? '');
    if (!lesson) {
      container.textContent = `Spline Lab: no lesson called “${(this.getAttribute('lesson') ?? '').slice(0, 40)}”.`;
      return;
    }
    const views = (this.getAttribute('views') ?? '').split(',').map((v) => v.trim()).filter(Boolean);
    this.mounted = mountLesson(container, lesson, { only: views.length ? views : lesson.views, persist: false });
  }
}

if (!customElements.get('spline-lab')) customElements.define('spline-lab', SplineLabElement);
