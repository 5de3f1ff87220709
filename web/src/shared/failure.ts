// A thrown error as the message map's failure: its code and its message (see FailureCode).

import type { FailureCode } from './protocol';

/** The core's refusals read "<field> = <value> is not allowed: <range>" or "<what>: <serde error>". */
const INVALID = /( is not allowed: |^(params|initial|settings|grid|rect): )/;

export function failureOf(e: unknown): { code: FailureCode; message: string } {
  const message = e instanceof Error ? e.message : String(e);
  if (typeof WebAssembly !== 'undefined' && e instanceof WebAssembly.RuntimeError) return { code: 'trap', message };
  if (INVALID.test(message)) return { code: 'invalid-input', message };
  return { code: 'internal', message };
}
