// The page's architecture as rules (`npm run lint:deps`, a step of `npm test`). Layers, from the
// bottom: shared/ (types and pure data crossing the worker boundary) ← state/ (the store, the
// field table, links) ← engine/, phase/, trajectory/ (talking to the workers, caching) ← views/
// (drawing) ← app/ (wiring sections together) ← main.ts. The workers see shared/ only.
module.exports = {
  forbidden: [
    { name: 'no-circular', severity: 'error', from: {}, to: { circular: true } },
    {
      name: 'shared-is-the-bottom',
      comment: 'shared/ holds the wire types: it imports nothing of the page or the workers',
      severity: 'error',
      from: { path: '^web/src/shared/' },
      to: { path: '^web/src/(state|engine|phase|trajectory|views|app|worker)/' },
    },
    {
      name: 'state-below-the-views',
      severity: 'error',
      from: { path: '^web/src/state/' },
      to: { path: '^web/src/(engine|phase|trajectory|views|app|worker)/' },
    },
    {
      name: 'engine-and-phase-do-not-draw',
      comment: 'the worker clients and the tile machinery know no view and no section',
      severity: 'error',
      from: { path: '^web/src/(engine|phase|trajectory)/' },
      to: { path: '^web/src/(views|app)/' },
    },
    {
      name: 'views-do-not-drive-the-scheduler',
      comment: 'a view draws what a controller hands it (MapSink); it never submits work (swc does not tell type-only imports apart, so the types of phase/controller and phase/cache stay allowed)',
      severity: 'error',
      from: { path: '^web/src/views/' },
      to: { path: '^web/src/(app/|phase/scheduler|engine/)' },
    },
    {
      name: 'workers-see-only-shared',
      comment: 'worker code runs without a DOM: it imports shared/ and the WASM glue only',
      severity: 'error',
      from: { path: '^web/src/worker/' },
      to: { path: '^web/src/(state|engine|phase|trajectory|views|app)/' },
    },
    {
      name: 'only-app-makes-workers',
      severity: 'error',
      from: { path: '^web/src/', pathNot: '^web/src/app/workers' },
      to: { path: '^web/src/worker/.*\\.worker\\.ts' },
    },
  ],
  options: {
    doNotFollow: { path: 'node_modules' },
    tsPreCompilationDeps: true,
    // TypeScript 7 has no JS compiler API for dependency-cruiser to parse with: swc parses the .ts files
    parser: 'swc',
    tsConfig: { fileName: 'web/tsconfig.json' },
  },
};
