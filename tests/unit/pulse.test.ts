// The main thread's pulse: the page beats while it computes (app/pulse.ts), and a worker that
// misses beats waits between chunks, never longer than GIVE_UP_MS (worker/pulse.ts).
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { PULSE_MS, Pulse } from '../../web/src/app/pulse';
import { GIVE_UP_MS, LATE_MS, heard, mainThreadBusy } from '../../web/src/worker/pulse';

beforeEach(() => {
  vi.useFakeTimers({ toFake: ['setTimeout', 'clearTimeout', 'setInterval', 'clearInterval', 'performance'] });
});
afterEach(() => {
  heard(false);
  vi.useRealTimers();
  vi.unstubAllGlobals();
});

describe('a worker’s side of the pulse', () => {
  it('never waits while no pulse is expected', () => {
    vi.advanceTimersByTime(10_000);
    expect(mainThreadBusy()).toBeNull();
    heard(true);
    heard(false);
    vi.advanceTimersByTime(LATE_MS + 10);
    expect(mainThreadBusy()).toBeNull();
  });

  it('waits once beats are late, until the next beat', async () => {
    heard(true);
    vi.advanceTimersByTime(LATE_MS - 1);
    expect(mainThreadBusy()).toBeNull();
    vi.advanceTimersByTime(2);
    const wait = mainThreadBusy();
    expect(wait).not.toBeNull();
    let resumed = false;
    void wait!.then(() => {
      resumed = true;
    });
    vi.advanceTimersByTime(20);
    await Promise.resolve();
    expect(resumed).toBe(false);
    heard(true);
    await Promise.resolve();
    expect(resumed).toBe(true);
    expect(mainThreadBusy()).toBeNull();
  });

  it('goes on GIVE_UP_MS after the last beat, and waits no more for that silence', async () => {
    heard(true);
    vi.advanceTimersByTime(100);
    let resumed = false;
    void mainThreadBusy()!.then(() => {
      resumed = true;
    });
    await vi.advanceTimersByTimeAsync(GIVE_UP_MS - 100 - 1);
    expect(resumed).toBe(false);
    await vi.advanceTimersByTimeAsync(1);
    expect(resumed).toBe(true);
    expect(mainThreadBusy()).toBeNull();
  });
});

describe('the page’s side of the pulse', () => {
  function page() {
    const doc = Object.assign(new EventTarget(), { visibilityState: 'visible' as 'visible' | 'hidden' });
    vi.stubGlobal('document', doc);
    const beats: boolean[] = [];
    const pulse = new Pulse([{ pulse: (on) => beats.push(on) }]);
    return { doc, beats, pulse };
  }

  it('beats every PULSE_MS while busy and says when it ends', () => {
    const { beats, pulse } = page();
    pulse.setBusy(false);
    vi.advanceTimersByTime(1000);
    expect(beats).toEqual([]);
    pulse.setBusy(true);
    expect(beats).toEqual([true]);
    vi.advanceTimersByTime(4 * PULSE_MS);
    expect(beats).toEqual([true, true, true, true, true]);
    pulse.setBusy(true);
    expect(beats).toHaveLength(5);
    pulse.setBusy(false);
    vi.advanceTimersByTime(1000);
    expect(beats).toEqual([true, true, true, true, true, false]);
  });

  it('stops while the page is hidden, and beats again when it shows', () => {
    const { doc, beats, pulse } = page();
    pulse.setBusy(true);
    doc.visibilityState = 'hidden';
    doc.dispatchEvent(new Event('visibilitychange'));
    expect(beats).toEqual([true, false]);
    vi.advanceTimersByTime(1000);
    expect(beats).toEqual([true, false]);
    doc.visibilityState = 'visible';
    doc.dispatchEvent(new Event('visibilitychange'));
    vi.advanceTimersByTime(PULSE_MS);
    expect(beats).toEqual([true, false, true, true]);
  });
});
