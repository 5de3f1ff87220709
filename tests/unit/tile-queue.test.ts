// A tile worker's queue (worker/tile-queue.ts): a tile at a time, each after a pause, so that a
// queue of tiles computed at once still hears the main thread's pulse between two of them.
import { describe, expect, it } from 'vitest';
import { TileQueue } from '../../web/src/worker/tile-queue';

/** A pause the test ends by hand, and the items computed so far. */
function harness() {
  const pauses: (() => void)[] = [];
  const computed: string[] = [];
  const queue = new TileQueue<string>(
    () => new Promise<void>((resolve) => pauses.push(resolve)),
    async (item) => {
      computed.push(item);
    },
  );
  const settle = () => new Promise<void>((r) => setTimeout(r, 0));
  const endPause = async () => {
    pauses.shift()!();
    await settle();
  };
  return { queue, pauses, computed, settle, endPause };
}

describe('a tile worker’s queue', () => {
  it('pauses before every tile, the first one too', async () => {
    const { queue, pauses, computed, settle, endPause } = harness();
    queue.push('a');
    queue.push('b');
    void queue.drain();
    await settle();
    expect(computed).toEqual([]);
    expect(pauses).toHaveLength(1);
    await endPause();
    expect(computed).toEqual(['a']);
    expect(pauses).toHaveLength(1);
    await endPause();
    expect(computed).toEqual(['a', 'b']);
    expect(pauses).toHaveLength(0);
  });

  it('drops what a cancel takes out during a pause, and computes the rest in order', async () => {
    const { queue, computed, settle, endPause } = harness();
    for (const item of ['a1', 'b1', 'a2', 'b2']) queue.push(item);
    void queue.drain();
    await settle();
    expect(queue.remove((item) => item.startsWith('a'))).toEqual(['a1', 'a2']);
    await endPause();
    await endPause();
    expect(computed).toEqual(['b1', 'b2']);
  });

  it('computes each tile once when drain is called again while it drains', async () => {
    const { queue, computed, settle, endPause } = harness();
    queue.push('a');
    void queue.drain();
    queue.push('b');
    void queue.drain();
    await settle();
    await endPause();
    await endPause();
    expect(computed).toEqual(['a', 'b']);
    // drained: a later tile starts a new drain
    queue.push('c');
    void queue.drain();
    await settle();
    await endPause();
    expect(computed).toEqual(['a', 'b', 'c']);
  });
});
