import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bytesOf } from '../../src/app/base64';

describe('bytesOf', () => {
  it('gives the bytes a base64 string encodes', () => {
    fc.assert(
      fc.property(fc.uint8Array({ maxLength: 300 }), (bytes) => {
        expect([...bytesOf(Buffer.from(bytes).toString('base64'))]).toEqual([...bytes]);
      }),
      { seed: 20261217, numRuns: 500 },
    );
  });
});
