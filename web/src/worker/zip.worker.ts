// A figure bundle's zip, compressed off the main thread: fflate's zipSync, so the bytes are the
// ones the page made before (in one task, Fig. 4's 1.9 MB had taken 334 ms of the main thread).
// fflate's own asynchronous zip builds its workers from its functions' source text, which the
// minified build breaks: the callback never came.

import { zipSync, type Zippable } from 'fflate';

declare const self: DedicatedWorkerGlobalScope;

/** What the page sends: the files by path, and the date every entry carries. */
export interface ZipRequest {
  tree: Zippable;
  mtime: number;
}

self.onmessage = (e: MessageEvent<ZipRequest>) => {
  try {
    const zip = zipSync(e.data.tree, { level: 6, mtime: new Date(e.data.mtime) });
    self.postMessage({ zip }, [zip.buffer]);
  } catch (err) {
    self.postMessage({ error: String(err) });
  }
};
