// A section below the screen (web/src/app/deferral.ts): its work waits, the newest request per
// key, until the observer says it is near the screen; its views count as busy only from then; the
// page counts as busy until the observer's first answer.
import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import { Deferral, startAllDeferred } from '../../web/src/app/deferral';

type Answer = (entries: { isIntersecting: boolean }[]) => void;
let observers: { answer: Answer; disconnected: boolean }[] = [];

beforeEach(() => {
  observers = [];
  (globalThis as Record<string, unknown>).IntersectionObserver = class {
    private o: { answer: Answer; disconnected: boolean };
    constructor(answer: Answer) {
      this.o = { answer, disconnected: false };
      observers.push(this.o);
    }
    observe(): void {}
    disconnect(): void {
      this.o.disconnected = true;
    }
  };
});
afterEach(() => {
  startAllDeferred();
  delete (globalThis as Record<string, unknown>).IntersectionObserver;
});

function section() {
  const busy = new Map<string, boolean>();
  const root = { dataset: {} as Record<string, string> } as unknown as HTMLElement;
  const d = new Deferral(root, 'phase', (view, b) => busy.set(view, b));
  const busyNow = () => [...busy].filter(([, b]) => b).map(([v]) => v);
  return { d, root, busyNow, answer: (near: boolean) => observers.at(-1)!.answer([{ isIntersecting: near }]) };
}

describe('a deferred section', () => {
  it('counts as busy until the observer answers, then waits without being busy', () => {
    const { d, root, busyNow, answer } = section();
    expect(busyNow()).toEqual(['near-phase']);
    expect(root.dataset.deferred).toBe('true');
    answer(false);
    expect(busyNow()).toEqual([]);
    expect(d.waiting).toBe(true);
  });

  it('runs the newest request of each key when it comes near, and only then reports its views', () => {
    const { d, root, busyNow, answer } = section();
    const ran: string[] = [];
    d.run('main', () => ran.push('main 1'));
    d.run('tomo', () => ran.push('tomo 1'));
    d.run('main', () => ran.push('main 2'));
    d.busy('map', true);
    d.busy('tomography', true);
    d.busy('tomography', false);
    answer(false);
    expect(ran).toEqual([]);
    expect(busyNow()).toEqual([]);
    answer(true);
    expect(ran).toEqual(['main 2', 'tomo 1']);
    expect(busyNow()).toEqual(['map']);
    expect(root.dataset.deferred).toBeUndefined();
    expect(observers.at(-1)!.disconnected).toBe(true);
    // started, it stays started: requests and busy states go through at once
    d.run('main', () => ran.push('main 3'));
    d.busy('map', false);
    expect(ran.at(-1)).toBe('main 3');
    expect(busyNow()).toEqual([]);
  });

  it('starts with every other waiting section on startAllDeferred (a scene, a bundle, a link)', () => {
    const a = section();
    const b = section();
    let ran = 0;
    a.d.run('x', () => ran++);
    b.d.run('x', () => ran++);
    startAllDeferred();
    expect(ran).toBe(2);
    expect(a.d.waiting || b.d.waiting).toBe(false);
  });

  it('starts at once where there is no IntersectionObserver', () => {
    delete (globalThis as Record<string, unknown>).IntersectionObserver;
    const busy: string[] = [];
    const d = new Deferral({ dataset: {} } as unknown as HTMLElement, 'x', (v) => busy.push(v));
    let ran = false;
    d.run('k', () => (ran = true));
    expect(ran).toBe(true);
    expect(busy).toEqual([]);
  });
});
