// The fit worker: one per fit, so that cancelling is terminating it. It loads the core, fits the
// track it is sent (wasm-core/src/fit, docs/fit.md) and posts each stage as it begins, then the
// report or the core's message.

import { fitTrack } from '../../wasm/pkg/rototaxis_core.js';
import { failureOf } from '../shared/failure';
import type { Request, Response } from '../shared/protocol';
import { loadCore } from './core';

declare const self: DedicatedWorkerGlobalScope;

const ready = loadCore();

function post(msg: Response): void {
  self.postMessage(msg);
}

self.onmessage = (e: MessageEvent<Request>) => {
  const req = e.data;
  if (req.type !== 'fit') return;
  void ready
    .then(() => {
      const json = fitTrack(req.csv, req.file, JSON.stringify(req.request), (stage: string) => post({ type: 'fitProgress', id: req.id, stage }));
      post({ type: 'fit', id: req.id, report: JSON.parse(json) });
    })
    .catch((err: unknown) => post({ type: 'error', id: req.id, ...failureOf(err) }));
};
