// The parameter planes: beside the phase diagram of initial conditions, the plane of
// parameters — over (m, γ_R), or (m, γ) — as the Mandelbrot set beside its Julia sets. The
// stability plane colours each point by the circles that are stable there (eq. 23), the B+
// stability boundary (the m* curve) drawn as a contour; the confinement plane by the fraction of
// its map of initial conditions that stays confined. A click sets m and γ_R (γ): the map and
// the trajectory follow; the current point is marked in both.

import { Deferral } from './deferral';
import { linkPrecision } from '../state/url';
import { MapController, QUEUE_ORDER } from '../phase/controller';
import type { TileCache } from '../phase/cache';
import type { Scheduler } from '../phase/scheduler';
import { CORE_SCHEMA } from '../shared/core-schema.generated';
import type { PlaneAxes } from '../shared/core-types.generated';
import { CONFINED, ESCAPED, type MapInputs, type PlaneSpec } from '../shared/tiles';
import type { State } from '../state/schema';
import type { Store } from '../state/store';
import { type CellStyle, PhaseMapView } from '../views/phasemap';
import { PROBABILITY_STYLE, rampColour } from '../views/probability';
import { mapInputs } from './phase';
import { decodeComparison } from '../state/compare';

/** The stability code's bits, as the core sets them (planes.rs, exported by `rototaxis schema`);
 *  BIRTH: a stable B± member is born or dies within the point's interval of m. */
const { a_stable: A, b_minus_stable: BM, b_plus_stable: BP, b_exist: EXIST, stable_birth: BIRTH } = CORE_SCHEMA.plane_bits;

/** What a stability code means, its colour and its words (the legend lists these). */
export const STABILITY_CLASSES: readonly { test: (c: number) => boolean; rgb: readonly [number, number, number]; text: string }[] = [
  { test: (c) => (c & BIRTH) !== 0, rgb: [152, 0, 67], text: 'a stable B± is born or dies within this point (a window narrower than the spacing)' },
  { test: (c) => (c & BP) !== 0 && (c & A) !== 0, rgb: [94, 60, 153], text: 'A and B+ stable' },
  { test: (c) => (c & BP) !== 0, rgb: [33, 102, 172], text: 'B+ stable (the Fig. 5 circle)' },
  { test: (c) => (c & BM) !== 0, rgb: [27, 158, 119], text: 'B− stable' },
  { test: (c) => (c & A) !== 0, rgb: [230, 159, 0], text: 'A stable only' },
  { test: (c) => (c & EXIST) !== 0, rgb: [150, 150, 150], text: 'B± exist, none stable' },
  { test: () => true, rgb: [225, 225, 225], text: 'no stable circle, no B±' },
];

const classOf = (code: number) => STABILITY_CLASSES.find((k) => k.test(code))!;

const STABILITY_STYLE: CellStyle = {
  rgb: (code) => classOf(code).rgb,
  text: (code) => classOf(code).text,
  summary: 'mean value',
  // the contour: the edge of B+ stability, the m* curve of Fig. 6 across the plane
  inside: (code) => (code & BP) !== 0,
};

const FRACTION_STYLE: CellStyle = {
  rgb: PROBABILITY_STYLE.rgb,
  text: (_code, f) => `confined fraction ${f.toFixed(3)}`,
  summary: 'mean value',
  // no contour: the few points of a confinement plane would draw it as a jagged diagonal
  inside: () => false,
};

export interface PlanesHooks {
  busy(view: string, busy: boolean): void;
  engine(): string;
}

export class PlanesSection {
  readonly stability: PhaseMapView;
  readonly fraction: PhaseMapView;
  private stabilityCtl: MapController;
  private fractionCtl: MapController;
  private last = ['', ''];
  /** the planes' tiles wait until the section comes near the screen */
  private readonly deferral: Deferral;

  constructor(
    private readonly root: HTMLElement,
    private readonly store: Store,
    scheduler: Scheduler,
    cache: TileCache,
    private readonly hooks: PlanesHooks,
  ) {
    this.deferral = new Deferral(root, 'planes', hooks.busy);
    const h = document.createElement('h2');
    h.textContent = 'Parameter planes';
    const note = document.createElement('p');
    note.className = 'planes-note';
    note.textContent = 'Each point a parameter set: click one to go there; the cross marks the current one.';
    const box = document.createElement('div');
    box.className = 'planes-grid';
    root.append(h, note, box);
    const pick = (m: number, y: number) => {
      const key = this.store.get().ply === 'g' ? 'g' : 'gr';
      this.store.set({ m: linkPrecision(m), [key]: linkPrecision(y) } as Partial<State>);
    };
    const axes = { x: 'm', y: 'γ_R' };
    this.stability = new PhaseMapView(box, { title: 'stable circles', cell: STABILITY_STYLE, axes, onPick: pick });
    this.stability.root.id = 'stability-plane';
    this.fraction = new PhaseMapView(box, { title: 'confined fraction', cell: FRACTION_STYLE, axes, onPick: pick });
    this.fraction.root.id = 'fraction-plane';
    this.legend(box);
    this.stability.onBusy = () => this.busy();
    // the other m* curve: A's stability edge, dashed (the B+ edge is the solid contour)
    this.stability.onComplete = () => {
      const d = this.stability.data();
      if (d)
        this.stability.setReferenceWalls(
          d.res,
          Uint8Array.from(d.codes, (c) => ((c & A) !== 0 ? ESCAPED : CONFINED)),
        );
    };
    this.fraction.onBusy = () => this.busy();
    this.stabilityCtl = new MapController('plane-stability', scheduler, cache, hooks.engine, this.stability, QUEUE_ORDER.stabilityPlane);
    this.fractionCtl = new MapController('plane-fraction', scheduler, cache, hooks.engine, this.fraction, QUEUE_ORDER.fractionPlane);
    store.subscribe(() => this.update());
    this.update();
  }

  private busy(): void {
    this.deferral.busy(
      'planes',
      [this.stability, this.fraction].some((v) => v.root.dataset.state === 'busy'),
    );
  }

  private legend(box: HTMLElement): void {
    const legend = document.createElement('ul');
    legend.className = 'planes-legend';
    for (const k of STABILITY_CLASSES) {
      const li = document.createElement('li');
      const swatch = document.createElement('span');
      swatch.className = 'swatch';
      swatch.style.background = `rgb(${k.rgb.join(',')})`;
      li.append(swatch, k.text);
      legend.appendChild(li);
    }
    const edges = document.createElement('li');
    edges.textContent = 'lines: the m* curves, solid where B+ turns stable or unstable, dashed for A';
    legend.appendChild(edges);
    const ramp = document.createElement('li');
    const bar = document.createElement('span');
    bar.className = 'probability-bar';
    bar.style.background = `linear-gradient(to right, ${[0, 0.5, 1].map((p) => `rgb(${rampColour(p).join(',')}) ${p * 100}%`).join(', ')})`;
    ramp.append('confined fraction 0 ', bar, ' 1');
    legend.appendChild(ramp);
    box.appendChild(legend);
  }

  update(): void {
    const s = this.store.get();
    // this runs on every change of the state: touch the DOM only where something changes
    if (this.root.hidden === s.plane) this.root.hidden = !s.plane;
    if (!s.plane) {
      this.deferral.run('stability', () => this.stabilityCtl.stop());
      this.deferral.run('fraction', () => this.fractionCtl.stop());
      this.last = ['', ''];
      this.deferral.busy('planes', false);
      return;
    }
    const yName = s.ply === 'g' ? 'γ' : 'γ_R';
    const b = decodeComparison(s.cmp, s).state;
    for (const v of [this.stability, this.fraction]) {
      v.setAxes('m', yName);
      v.setMarker(s.m, s.ply === 'g' ? s.g : s.gr);
      v.setMarkerB(b && { phi: b.m, r: s.ply === 'g' ? b.g : b.gr });
    }
    const [stability, fraction] = this.inputs(s);
    const keys = [JSON.stringify([this.hooks.engine(), stability]), JSON.stringify([this.hooks.engine(), fraction])];
    if (keys[0] !== this.last[0]) {
      this.stability.setReferenceWalls(0, null);
      this.deferral.run('stability', () => this.stabilityCtl.update(stability.inputs, s.plres, { kind: 'plane', plane: stability.plane }));
    }
    if (keys[1] !== this.last[1]) {
      this.deferral.run('fraction', () => this.fractionCtl.update(fraction.inputs, s.plfres, { kind: 'plane', plane: fraction.plane }));
    }
    this.last = keys;
  }

  /**
   * The planes' inputs: every parameter but the two on the axes (fixed to the box's corner, so a
   * move of m or γ_R moves the cross, not the plane), and for the confinement plane the map of
   * initial conditions the phase diagram uses, at `plic` per side, noise-free.
   */
  private inputs(s: State): { inputs: MapInputs; plane: PlaneSpec }[] {
    const map = mapInputs(s, s.plm0, s.plic, false);
    const params = { ...map.params, m: s.plm0, ...(s.ply === 'g' ? { gamma: s.ply0, v0: s.pu ? 1 / s.ply0 : map.params.v0 } : { gamma_r: s.ply0 }) };
    const axes = (n: number): PlaneAxes => ({
      m_min: Math.min(s.plm0, s.plm1),
      m_max: Math.max(s.plm0, s.plm1),
      nx: n,
      y: s.ply === 'g' ? 'gamma' : 'gamma_r',
      y_min: Math.min(s.ply0, s.ply1),
      y_max: Math.max(s.ply0, s.ply1),
      ny: n,
      v0_follows_gamma: s.pu,
    });
    // the views' boxes: each point a cell centred on its value
    const box = (n: number) => {
      const a = axes(n);
      const dm = n > 1 ? (a.m_max - a.m_min) / (n - 1) : 1;
      const dy = n > 1 ? (a.y_max - a.y_min) / (n - 1) : 1;
      return { phi_min: a.m_min - dm / 2, phi_max: a.m_max + dm / 2, r_min: a.y_min - dy / 2, r_max: a.y_max + dy / 2 };
    };
    const plane = (n: number): MapInputs => ({ ...map, params, grid: { ...map.grid, ...box(n), nx: n, ny: n } });
    return [
      { inputs: plane(s.plres), plane: { kind: 'stability', axes: axes(s.plres) } },
      { inputs: plane(s.plfres), plane: { kind: 'fraction', axes: axes(s.plfres), grid: map.grid } },
    ];
  }
}
