/**
 * The KaTeX fonts of the first screens (the main and math fonts of every formula, and the two
 * sizes of Lagrange's tall parentheses), registered from bytes inside the bundle just
 * before the first formula is typeset. Each entry point imports this module for that; it
 * stays out of tex.ts, so code that imports the views outside a bundler needs no font file.
 * Fetched through KaTeX's @font-face rules, they arrived only after the first formulas were
 * styled, and Blink resolved fallback fonts meanwhile: that style pass took 73 ms instead of 7
 * (hermite, traced). A face built from bytes is loaded at once and, added after the
 * stylesheet's faces, is the one used. It works from file://, where a
 * <link rel=preload crossorigin> fails, and needs no CSP allowance.
 */
import { beforeFirstFormula } from './tex';
import { bytesOf } from './base64';
import mainRegular from 'katex/dist/fonts/KaTeX_Main-Regular.woff2?inline';
import mathItalic from 'katex/dist/fonts/KaTeX_Math-Italic.woff2?inline';
import size1 from 'katex/dist/fonts/KaTeX_Size1-Regular.woff2?inline';
import size2 from 'katex/dist/fonts/KaTeX_Size2-Regular.woff2?inline';

const FACES: [family: string, dataUrl: string, descriptors: FontFaceDescriptors][] = [
  ['KaTeX_Main', mainRegular, { style: 'normal', weight: '400' }],
  ['KaTeX_Math', mathItalic, { style: 'italic', weight: '400' }],
  ['KaTeX_Size1', size1, { style: 'normal', weight: '400' }],
  ['KaTeX_Size2', size2, { style: 'normal', weight: '400' }],
];

function registerFirstFonts(): void {
  if (typeof FontFace === 'undefined' || typeof document === 'undefined' || !document.fonts) return;
  for (const [family, dataUrl, descriptors] of FACES) {
    const bytes = bytesOf(dataUrl.slice(dataUrl.indexOf(',') + 1));
    document.fonts.add(new FontFace(family, bytes, { ...descriptors, display: 'block' }));
  }
}

beforeFirstFormula(registerFirstFonts);
