// Hostile and random input to everything that reads from outside: hashes, links, stored
// state, typed numbers. Seeded, so a failure reproduces.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import '../../src/app/lessons';
import { allLessons } from '../../src/app/lesson';
import { sanitizeState } from '../../src/app/persist';
import { formatRoute, parseRoute } from '../../src/app/route';
import { decodeState, encodeState } from '../../src/app/share';
import { parseNumberField } from '../../src/app/input';
import { SplineError } from '../../src/core';

fc.configureGlobal({ seed: 1214, numRuns: 2000 });

const lessons = allLessons();
const lesson = fc.constantFrom(...lessons);
const hostile = fc.constantFrom('<img src=x onerror=alert(1)>', '"><script>alert(1)</script>', '__proto__', 'constructor', 'NaN', 'Infinity', '-Infinity', '1e400', '1e-400', '', ' ', '\u0000', '../../etc', '%00', '#/x/../../', 'v1.', 'v1.e30', '😀');
const text = fc.oneof(fc.string(), fc.string({ unit: 'binary' }), hostile, fc.stringMatching(/^[#/?=&a-z0-9.%-]{0,40}$/));

function isFiniteState(state: { points: number[][]; t: number; options: Record<string, unknown> }): boolean {
  return state.points.every((p) => p.every(Number.isFinite)) && Number.isFinite(state.t) && Object.values(state.options).every((v) => typeof v !== 'number' || Number.isFinite(v));
}

describe('fuzz: routes', () => {
  it('parseRoute never throws, and what it returns is safe to format again', () => {
    fc.assert(
      fc.property(text, (hash) => {
        const r = parseRoute(hash);
        expect(r.lesson).toMatch(/^([a-z][a-z0-9-]{0,39})?$/);
        if (r.step !== undefined) expect(Number.isInteger(r.step) && r.step >= 1 && r.step <= 99).toBe(true);
        expect(parseRoute(formatRoute(r))).toEqual(r);
      }),
    );
  });
});

describe('fuzz: links and stored state', () => {
  it('decodeState never throws on any text, and only ever yields finite, valid states', () => {
    fc.assert(
      fc.property(lesson, text, (l, s) => {
        const decoded = decodeState(l, s);
        if ('state' in decoded) expect(isFiniteState(decoded.state)).toBe(true);
        else expect(decoded.notice).toMatch(/opens with its own numbers/);
      }),
    );
  });

  it('sanitizeState never throws on any JSON value and never lets a non-finite number through', () => {
    fc.assert(
      fc.property(lesson, fc.oneof(fc.jsonValue(), fc.anything()), (l, value) => {
        const state = sanitizeState(l, value);
        if (typeof state === 'string') expect(state).toMatch(/^[A-Z].*\.$/);
        else expect(isFiniteState(state)).toBe(true);
      }),
      { numRuns: 1000 },
    );
  });

  it('near-miss states (one coordinate replaced by junk) are refused', () => {
    fc.assert(
      fc.property(lesson, fc.constantFrom(NaN, Infinity, -Infinity, 1e300, '1', null, [], {}), fc.nat(), (l, junk, k) => {
        const s = l.initial();
        const row = k % s.points.length;
        s.points[row]![0] = junk as number;
        expect(sanitizeState(l, s)).toBe(`Point ${row + 1} is not ${s.points[0]!.length} finite numbers within ±1e9.`);
      }),
      { numRuns: 300 },
    );
  });

  it('a state with one point more than the lesson takes is refused, saying how many it has and how many the lesson takes', () => {
    for (const l of lessons) {
      const s = l.initial();
      const [min, max] = l.pointRange ?? [s.points.length, s.points.length];
      const points = Array.from({ length: max + 1 }, (_, i) => s.points[i % s.points.length]!);
      const takes = min === max ? `This lesson has exactly ${min} points.` : `Use ${min} to ${max} points.`;
      expect(decodeState(l, encodeState({ ...s, points }))).toEqual({ notice: `The lesson state in this link does not fit this lesson. It has ${max + 1} points. ${takes} The lesson opens with its own numbers.` });
    }
  });

  it('every lesson’s own state round-trips through a link', () => {
    for (const l of lessons) {
      const s = l.initial();
      const decoded = decodeState(l, encodeState(s));
      expect('state' in decoded && decoded.state).toEqual(s);
    }
  });
});

describe('fuzz: typed numbers', () => {
  it('a table field either reads a finite number or raises a SplineError with a message', () => {
    fc.assert(
      fc.property(fc.oneof(text, fc.double().map(String), fc.tuple(fc.integer(), fc.integer()).map(([a, b]) => `${a}/${b}`)), (input) => {
        try {
          const x = parseNumberField(input);
          expect(Number.isFinite(x)).toBe(true);
        } catch (e) {
          expect(e).toBeInstanceOf(SplineError);
          expect((e as Error).message.length).toBeGreaterThan(5);
        }
      }),
    );
  });
});
