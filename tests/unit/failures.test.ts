// A failed cell is a failure: left out of every statistic, never read as a result.
import { describe, expect, it } from 'vitest';
import { failureOf } from '../../web/src/shared/failure';
import { summarize } from '../../web/src/views/accuracy';

describe('summarize(values, known) of the Fig. 7 map', () => {
  it('takes the largest deviation over the cells with a result only, and counts the failed ones', () => {
    // a failed cell carries its failure time (here 7.5), which must not read as a deviation
    const values = Float64Array.from([0.01, 7.5, 0.03, 0]);
    const known = Uint8Array.from([1, 2, 1, 0]);
    expect(summarize(values, known)).toEqual({ max: 0.03, failed: 1 });
  });

  it('a map of failures only has no largest deviation', () => {
    expect(summarize(Float64Array.from([3, 4]), Uint8Array.from([2, 2]))).toEqual({ max: 0, failed: 2 });
  });
});

describe('failureOf(e)', () => {
  it('reads the core refusing a value as invalid input, naming the field', () => {
    expect(failureOf(new Error('m = -1 is not allowed: a finite number in (0, 1000]'))).toEqual({
      code: 'invalid-input',
      message: 'm = -1 is not allowed: a finite number in (0, 1000]',
    });
    expect(failureOf(new Error('grid: unknown field `nz`')).code).toBe('invalid-input');
  });
  it('reads a WASM trap as a trap, and anything else as internal', () => {
    expect(failureOf(new WebAssembly.RuntimeError('unreachable')).code).toBe('trap');
    expect(failureOf(new TypeError('x is undefined')).code).toBe('internal');
    expect(failureOf('plain text')).toEqual({ code: 'internal', message: 'plain text' });
  });
});
