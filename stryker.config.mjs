// Stryker over the page's state: the field table and its validation, the URL codec, the store,
// the presets and the lecture sequence (`npm run mutants -- web`, see scripts/mutants.mjs). The
// unit tests are the ones that must catch a mutant; the incremental file lets a run resume.
export default {
  testRunner: 'vitest',
  vitest: { configFile: 'vitest.stryker.config.ts' },
  plugins: ['@stryker-mutator/vitest-runner'],
  mutate: ['web/src/state/**/*.ts'],
  // only the mutated files lose their type checks (a test compares a generated file byte for byte)
  disableTypeChecks: 'web/src/state/**/*.ts',
  coverageAnalysis: 'perTest',
  incremental: true,
  incrementalFile: 'reports/mutants/stryker-incremental.json',
  reporters: ['clear-text', 'progress', 'json'],
  jsonReporter: { fileName: 'reports/mutants/stryker.json' },
  thresholds: { high: 90, low: 85, break: null },
  concurrency: 2,
  tempDirName: '.stryker-tmp',
  // the sandbox is a copy of the project: of the Rust build (gigabytes, and written to while
  // cargo-mutants runs) the unit tests need only the CLI, which one of them compares with
  ignorePatterns: ['/wasm-core/target/*', '!/wasm-core/target/release', '/wasm-core/target/release/*', '!/wasm-core/target/release/rototaxis', '/.stryker-tmp'],
  cleanTempDir: 'always',
};
