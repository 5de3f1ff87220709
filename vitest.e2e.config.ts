import { defineConfig } from 'vitest/config';

// Browser tests: Debian's Chromium driven by playwright-core against `vite preview` of dist/.
export default defineConfig({
  test: {
    include: ['tests/e2e/**/*.test.ts'],
    environment: 'node',
    testTimeout: 90_000,
    hookTimeout: 60_000,
    fileParallelism: false,
    // a real browser on a loaded 2-core machine: a test gets one retry, and `npm test` names
    // every test that needed it in its summary (scripts/test-all.mjs), to be mended
    retry: 1,
  },
});
