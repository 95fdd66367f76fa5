/**
 * Lesson state in a link: `v1.` + base64url(JSON [points, t, options]). Decoding validates
 * the shape against the lesson's own defaults (sanitizeState) and reports, never throws.
 */
import type { LessonDefinition, LessonState } from './lesson';
import { sanitizeState } from './persist';

const VERSION = 'v1';
const round = (x: number) => Number(x.toPrecision(10));

function toBase64Url(text: string): string {
  const bytes = new TextEncoder().encode(text);
  let binary = '';
  for (const b of bytes) binary += String.fromCharCode(b);
  return btoa(binary).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

function fromBase64Url(text: string): string {
  const binary = atob(text.replace(/-/g, '+').replace(/_/g, '/'));
  return new TextDecoder().decode(Uint8Array.from(binary, (c) => c.charCodeAt(0)));
}

export function encodeState(state: LessonState): string {
  const compact = [state.points.map((p) => p.map(round)), round(state.t), state.options];
  return `${VERSION}.${toBase64Url(JSON.stringify(compact))}`;
}

export type Decoded = { state: LessonState } | { notice: string };

export function decodeState(lesson: LessonDefinition, text: string): Decoded {
  const [version, body] = text.split('.', 2);
  if (version !== VERSION || !body) return { notice: 'This link was made by another version of Spline Lab, so the lesson opens with its own numbers.' };
  try {
    const parsed: unknown = JSON.parse(fromBase64Url(body));
    if (Array.isArray(parsed) && parsed.length === 3) {
      const [points, t, options] = parsed as [unknown, unknown, unknown];
      const state = sanitizeState(lesson, { points, t, options });
      if (typeof state === 'string') return { notice: `The lesson state in this link does not fit this lesson. ${state} The lesson opens with its own numbers.` };
      return { state };
    }
  } catch {
    // fall through: malformed base64 or JSON
  }
  return { notice: 'The lesson state in this link could not be read, so the lesson opens with its own numbers.' };
}
