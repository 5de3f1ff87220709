// The unit tests as Stryker runs them (stryker.config.mjs): the same files, with room for time.
// Under Stryker's instrumentation every line also counts its coverage, and a property test of
// thousands of cases can take ten times its usual run; its timeout would fail the initial run,
// not a mutant. The URL fuzz test (its own timeout grows with its runs) runs 1,000 cases here:
// it looks for a throw or an invalid state, which the deterministic tests would also meet.
import { defineConfig, mergeConfig } from 'vitest/config';
import base from './vitest.config';

export default mergeConfig(base, defineConfig({ test: { testTimeout: 600_000, hookTimeout: 600_000, env: { FUZZ_RUNS: '1000' } } }));
