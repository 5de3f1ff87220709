import { describe, expect, it } from 'vitest';
import { TileCache, inputsKey, tileKey } from '../../web/src/phase/cache';
import { levels, MapController, QUEUE_ORDER } from '../../web/src/phase/controller';
import { DEPTH_CELLS, DEPTH_MAX, Scheduler, poolSize, type TileDone, type WorkerLike } from '../../web/src/phase/scheduler';
import type { Request, Response } from '../../web/src/shared/protocol';
import type { MapInputs, TileJob } from '../../web/src/shared/tiles';

/** A worker that records what it is sent and answers when told to. */
class FakeWorker implements WorkerLike {
  onmessage: ((e: { data: Response }) => void) | null = null;
  onerror: ((e: unknown) => void) | null = null;
  sent: Request[] = [];
  /** the running tile first, then the waiting one (like tile.worker.ts), with their request ids */
  jobs: (TileJob & { id: number })[] = [];
  get current(): TileJob | null {
    return this.jobs[0] ?? null;
  }
  postMessage(msg: Request): void {
    this.sent.push(msg);
    if (msg.type === 'tile') this.jobs.push({ ...msg.job, id: msg.id });
    if (msg.type === 'cancelTiles') {
      const stale = this.jobs.filter((j) => j.owner === msg.owner && j.gen < msg.gen);
      this.jobs = this.jobs.filter((j) => !stale.includes(j));
      // the worker notices within one chunk
      for (const j of stale) queueMicrotask(() => this.onmessage?.({ data: { type: 'tileCancelled', id: j.id, owner: j.owner, gen: j.gen, key: j.key } }));
    }
  }
  finish(): void {
    const j = this.jobs.shift()!;
    const n = j.rect.cols * j.rect.rows;
    this.onmessage?.({
      data: {
        type: 'tile',
        id: j.id,
        owner: j.owner,
        gen: j.gen,
        key: j.key,
        rect: j.rect,
        codes: new Uint8Array(n),
        values: new Float64Array(n),
        phis: new Float64Array(j.rect.cols),
        radii: new Float64Array(j.rect.rows),
        steps: n,
        ms: 1,
      },
    });
  }
  terminate(): void {}
}

const inputs: MapInputs = {
  params: { m: 0.2, mu: 1, l: 1, gamma: 0.5, gamma_r: 0.2, v0: 2, omega: 1, torque_m: 0, noise_t: 0, noise_r: 0, seed: 1 },
  grid: { nx: 64, ny: 64, phi_min: -Math.PI, phi_max: Math.PI, r_min: 0, r_max: 10, theta0: 0, init_velocity: 'rest' },
  settings: { model: 'inertial', t_end: 200, cutoff: 50, method: 'rk4', rtol: 1e-4, dt: 0.08, early: { escape: false, settle: true }, refine: 1 },
};

function jobs(owner: string, gen: number, n: number, cells = 1): TileJob[] {
  return Array.from({ length: n }, (_, i) => ({
    kind: 'map' as const,
    owner,
    gen,
    key: `${owner}-${gen}-${i}`,
    inputs,
    rect: { col0: i, row0: 0, cols: cells, rows: 1 },
  }));
}

function setup(size = 2) {
  const workers: FakeWorker[] = [];
  const s = new Scheduler(() => {
    const w = new FakeWorker();
    workers.push(w);
    return w;
  }, size);
  const got: TileDone[] = [];
  const owner = { onTile: (r: TileDone) => got.push(r), onError: () => {} };
  return { s, workers, got, owner };
}

describe('Scheduler', () => {
  it('hands out tiles in order, several per worker so none idles between tiles', () => {
    const { s, workers, got, owner } = setup(2);
    s.submit('main', 1, jobs('main', 1, 9, 1024), owner);
    // full-resolution tiles of 1024 cells: four fill a worker's DEPTH_CELLS
    expect([DEPTH_CELLS, DEPTH_MAX]).toEqual([4096, 8]);
    // every worker's first place before any second one
    expect(workers.map((w) => w.jobs.map((j) => j.key))).toEqual([
      ['main-1-0', 'main-1-2', 'main-1-4', 'main-1-6'],
      ['main-1-1', 'main-1-3', 'main-1-5', 'main-1-7'],
    ]);
    workers[0].finish();
    expect(workers[0].jobs.map((j) => j.key)).toEqual(['main-1-2', 'main-1-4', 'main-1-6', 'main-1-8']);
    while (workers.some((w) => w.current)) for (const w of workers) if (w.current) w.finish();
    expect(got.map((r) => r.key).sort()).toEqual(Array.from({ length: 9 }, (_, i) => `main-1-${i}`).sort());
    expect(s.pending('main')).toEqual({ queued: 0, running: 0, generations: [] });
  });

  it('holds busy workers for an input until released, once per hold, and new tiles end the hold', () => {
    const { s, workers, owner } = setup(2);
    s.submit('main', 1, jobs('main', 1, 2, 1024), owner);
    const sent = (w: FakeWorker) => w.sent.filter((m) => m.type === 'holdTiles' || m.type === 'releaseTiles').map((m) => m.type);
    s.hold(200);
    s.hold(200);
    expect(workers.map(sent)).toEqual([['holdTiles'], ['holdTiles']]);
    expect(workers[0].sent.find((m) => m.type === 'holdTiles')).toEqual({ type: 'holdTiles', ms: 200 });
    s.release();
    s.release();
    expect(workers.map(sent)).toEqual([
      ['holdTiles', 'releaseTiles'],
      ['holdTiles', 'releaseTiles'],
    ]);
    // an input whose handler asks for tiles (a slider moved): they start at once
    s.hold(200);
    s.submit('main', 2, jobs('main', 2, 2, 1024), owner);
    expect(sent(workers[0]).slice(-2)).toEqual(['holdTiles', 'releaseTiles']);
    // idle workers are not told to hold
    const idle = setup(2);
    idle.s.submit('main', 1, jobs('main', 1, 1, 1024), idle.owner);
    idle.s.hold(200);
    expect(idle.workers.map(sent)).toEqual([['holdTiles'], []]);
  });

  it('sends all 16 tiles of a coarse map at once, and full-resolution tiles four at a time', () => {
    const coarse = setup(2);
    coarse.s.submit('main', 1, jobs('main', 1, 16, 256), coarse.owner);
    expect(coarse.workers.map((w) => w.jobs.length)).toEqual([8, 8]);
    const full = setup(2);
    full.s.submit('main', 1, jobs('main', 1, 64, 1024), full.owner);
    expect(full.workers.map((w) => w.jobs.length)).toEqual([4, 4]);
    full.workers[1].finish();
    expect(full.workers.map((w) => w.jobs.length)).toEqual([4, 4]);
  });

  it('drops queued tiles of an old generation, cancels running ones and never delivers them', async () => {
    const { s, workers, got, owner } = setup(2);
    s.submit('main', 1, jobs('main', 1, 6), owner);
    s.submit('main', 2, jobs('main', 2, 3), owner);
    // the running gen-1 tiles were told to stop
    for (const w of workers) expect(w.sent.some((m) => m.type === 'cancelTiles' && m.gen === 2)).toBe(true);
    await Promise.resolve();
    await Promise.resolve();
    // their slots went to gen-2 tiles: at most one generation is in flight
    expect(s.pending('main').generations).toEqual([2]);
    while (workers.some((w) => w.current)) for (const w of workers) if (w.current) w.finish();
    expect(got.map((r) => r.gen)).toEqual([2, 2, 2]);
  });

  it('does not deliver a result that arrives after its generation was replaced', () => {
    const { s, workers, got, owner } = setup(1);
    const seen: string[] = [];
    s.onResult = (r) => seen.push(r.key);
    s.submit('main', 1, jobs('main', 1, 1), owner);
    // the worker finished before it could see the cancel
    const w = workers[0];
    const job = w.jobs.shift()!;
    s.submit('main', 2, jobs('main', 2, 1), owner);
    w.onmessage?.({
      data: {
        type: 'tile',
        id: job.id,
        owner: 'main',
        gen: 1,
        key: job.key,
        rect: job.rect,
        codes: new Uint8Array(1),
        values: new Float64Array(1),
        phis: new Float64Array(1),
        radii: new Float64Array(1),
        steps: 1,
        ms: 1,
      },
    });
    expect(got).toEqual([]);
    // but it is still a correct tile for its key: the cache may keep it
    expect(seen).toEqual(['main-1-0']);
  });

  it('serves owners by priority and keeps them apart', () => {
    const { s, workers, owner } = setup(1);
    s.submit('tomo', 1, jobs('tomo', 1, 2), owner, 5);
    s.submit('main', 1, jobs('main', 1, 2), owner, 0);
    // the tomography tiles already handed out finish; then the main map goes first
    workers[0].finish();
    workers[0].finish();
    expect(workers[0].current?.owner).toBe('main');
    s.submit('main', 2, [], owner, 0);
    expect(s.pending('tomo')).toEqual({ queued: 0, running: 0, generations: [] });
    expect(s.pending('main').generations).toEqual([1]);
  });

  it("takes every map's coarse level before any full level: Fig. 4's main map and its panels are whole first", () => {
    const { s, workers } = setup(1);
    const sink = { begin() {}, tile() {}, progress() {}, complete() {}, error() {} };
    const cache = new TileCache();
    const main = new MapController('main', s, cache, () => 'test', sink, QUEUE_ORDER.main);
    const panels = [0, 1].map((i) => new MapController(`tomo-${i}`, s, cache, () => 'test', sink, QUEUE_ORDER.tomography(i)));
    main.update(inputs, 256);
    for (const [i, p] of panels.entries()) p.update({ ...inputs, params: { ...inputs.params, m: 0.1 + i / 10 } }, 128);
    const taken: string[] = [];
    while (workers[0].current) {
      const j = workers[0].current;
      const what = `${j.owner} ${j.inputs.grid.nx}`;
      if (taken.at(-1) !== what) taken.push(what);
      workers[0].finish();
    }
    expect(taken).toEqual(['main 64', 'tomo-0 64', 'tomo-1 64', 'main 256', 'tomo-0 128', 'tomo-1 128']);
  });

  it('replaces a crashed worker and computes its tiles again, each delivered once', () => {
    const { s, workers, got, owner } = setup(2);
    s.submit('main', 1, jobs('main', 1, 6), owner);
    const dead = workers[0];
    const lost = dead.jobs.map((j) => j.key);
    // the worker dies mid-tile: an error event, no answer
    dead.onerror?.(new Event('error'));
    expect(s.restarts).toBe(1);
    expect(workers).toHaveLength(3);
    const fresh = workers[2];
    expect(fresh.jobs.map((j) => j.key)).toEqual(lost);
    while (workers.some((w) => w !== dead && w.current)) for (const w of workers) if (w !== dead && w.current) w.finish();
    expect(got.map((r) => r.key).sort()).toEqual(
      jobs('main', 1, 6)
        .map((j) => j.key)
        .sort(),
    );
  });

  it('replaces a worker whose WASM trapped, and reports the error', () => {
    const errors: string[] = [];
    const { s, workers } = setup(1);
    s.submit('main', 1, jobs('main', 1, 2), { onTile: () => {}, onError: (m) => errors.push(m) });
    const w = workers[0];
    const j = w.jobs.shift()!;
    w.onmessage?.({ data: { type: 'error', id: j.id, code: 'trap', message: 'RuntimeError: unreachable' } });
    expect(errors).toEqual(['RuntimeError: unreachable']);
    expect(s.restarts).toBe(1);
    expect(workers[1].jobs.length).toBeGreaterThan(0);
  });

  it('retries a trapping tile once on a fresh worker, then delivers it as failed cells', () => {
    const errors: string[] = [];
    const got: TileDone[] = [];
    const { s, workers } = setup(1);
    s.submit('main', 1, jobs('main', 1, 1), { onTile: (r) => got.push(r), onError: (m) => errors.push(m) });
    const trap = (w: FakeWorker) => {
      const j = w.jobs.shift()!;
      w.onmessage?.({ data: { type: 'error', id: j.id, code: 'trap', message: 'RuntimeError: unreachable' } });
    };
    trap(workers[0]);
    expect(workers[1].jobs[0].attempt).toBe(1);
    trap(workers[1]);
    expect(s.restarts).toBe(2);
    expect(got).toHaveLength(1);
    expect(Array.from(got[0].codes)).toEqual([2]);
    expect(errors).toHaveLength(2);
  });

  it('delivers a tile the core refused as failed cells at once, naming the field, and keeps the worker', () => {
    const errors: string[] = [];
    const got: TileDone[] = [];
    const { s, workers } = setup(1);
    s.submit('main', 1, jobs('main', 1, 2), { onTile: (r) => got.push(r), onError: (m) => errors.push(m) });
    const w = workers[0];
    const j = w.jobs.shift()!;
    w.onmessage?.({ data: { type: 'error', id: j.id, code: 'invalid-input', message: 'm = -1 is not allowed: a finite number in (0, 1000]' } });
    expect(errors).toEqual(['m = -1 is not allowed: a finite number in (0, 1000]']);
    expect(s.restarts).toBe(0);
    expect(workers).toHaveLength(1);
    expect(got.map((r) => [r.key, Array.from(r.codes)])).toEqual([[j.key, [2]]]);
    // no retry: the other tile goes on in the same worker
    expect(w.jobs.map((x) => x.key)).toEqual(['main-1-1']);
  });

  it('ignores an answer whose id it never sent', () => {
    const { s, workers, got, owner } = setup(1);
    s.submit('main', 1, jobs('main', 1, 1), owner);
    workers[0].onmessage?.({ data: { type: 'error', id: 9999, code: 'trap', message: 'stray' } });
    expect(s.restarts).toBe(0);
    workers[0].finish();
    expect(got).toHaveLength(1);
  });

  it('sizes the pool from the cores, at least two workers', () => {
    expect(poolSize(2)).toBe(2);
    expect(poolSize(1)).toBe(2);
    expect(poolSize(undefined)).toBe(2);
    expect(poolSize(6)).toBe(6);
    expect(poolSize(64)).toBe(8);
  });
});

describe('tileKey(engine, inputs, rect)', () => {
  const rect = { col0: 0, row0: 0, cols: 16, rows: 16 };
  it('changes with every input', () => {
    const base = tileKey('0.1.0', inputs, rect);
    const variants: MapInputs[] = [];
    for (const k of Object.keys(inputs.params) as (keyof MapInputs['params'])[])
      variants.push({ ...inputs, params: { ...inputs.params, [k]: inputs.params[k] + 1 } });
    for (const k of Object.keys(inputs.grid) as (keyof MapInputs['grid'])[]) {
      const v = inputs.grid[k];
      variants.push({ ...inputs, grid: { ...inputs.grid, [k]: typeof v === 'number' ? v + 1 : 'fluid' } });
    }
    for (const k of Object.keys(inputs.settings) as (keyof MapInputs['settings'])[]) {
      const v = inputs.settings[k];
      variants.push({ ...inputs, settings: { ...inputs.settings, [k]: typeof v === 'number' ? v * 2 : 'overdamped' } });
    }
    const keys = new Set([base, ...variants.map((v) => tileKey('0.1.0', v, rect))]);
    expect(keys.size).toBe(variants.length + 1);
    expect(tileKey('0.2.0', inputs, rect)).not.toBe(base);
    expect(tileKey('0.1.0', inputs, { ...rect, col0: 16 })).not.toBe(base);
  });
  it('does not depend on property order', () => {
    const reordered: MapInputs = { settings: { ...inputs.settings }, grid: { ...inputs.grid }, params: { ...inputs.params } };
    expect(inputsKey('e', reordered)).toBe(inputsKey('e', inputs));
  });
});

describe('TileCache', () => {
  it('keeps tiles by key and drops the least recently used beyond its budget', () => {
    const c = new TileCache(3 * 9 * 16);
    const tile = () => ({ codes: new Uint8Array(16), values: new Float64Array(16), phis: new Float64Array(0), radii: new Float64Array(0) });
    c.set('a', tile());
    c.set('b', tile());
    c.set('c', tile());
    c.get('a');
    c.set('d', tile());
    expect(c.get('b')).toBeUndefined();
    expect(c.get('a')).toBeDefined();
    expect(c.size).toBe(3);
  });

  it('counts every array of a tile, and gives all of it back when the tile is dropped', () => {
    // a 16 × 16 tile as a worker sends it: codes, values, and its 16 centres in φ and in R
    const tile = () => ({ codes: new Uint8Array(256), values: new Float64Array(256), phis: new Float64Array(16), radii: new Float64Array(16) });
    const bytes = 256 + 8 * 256 + 8 * 16 + 8 * 16;
    const c = new TileCache(2 * bytes);
    c.set('a', tile());
    c.set('b', tile());
    expect(c.byteCount).toBe(2 * bytes);
    // a third drops the first; what is held stays the two tiles' bytes, never drifts upwards
    for (let k = 0; k < 50; k++) c.set(`t${k}`, tile());
    expect(c.size).toBe(2);
    expect(c.byteCount).toBe(2 * bytes);
  });
});

describe('levels(res)', () => {
  it('draws a coarse 64² level first, then the full map, covering every cell once', () => {
    const ls = levels(256);
    expect(ls.map((l) => l.res)).toEqual([64, 256]);
    for (const l of ls) expect(l.tiles.reduce((n, t) => n + t.cols * t.rows, 0)).toBe(l.res * l.res);
    expect(levels(48).map((l) => l.res)).toEqual([48]);
  });

  it('takes a smaller coarse side where asked (a tomography panel: 32² before 128²)', () => {
    const ls = levels(128, 32);
    expect(ls.map((l) => [l.res, l.index])).toEqual([
      [32, 0],
      [128, 1],
    ]);
    for (const l of ls) expect(l.tiles.reduce((n, t) => n + t.cols * t.rows, 0)).toBe(l.res * l.res);
    expect(levels(32, 32).map((l) => l.res)).toEqual([32]);
  });
});
