// Fit a measured track (docs/fit.md): drop a CSV file on the section or choose one, pick the
// model and the free parameters (the sliders fix the others and give the first guesses), and the
// fit runs in a worker of its own, with its stages on screen and a Cancel that ends the worker.
// The report shows every model's estimates with their errors, the residuals, and "Open the fit",
// which sets the sliders from the fit's link and draws the track's samples over both frames
// beside the fitted model (the phase diagram's marker is then the track's start).

import { createFitWorker } from './workers';
import { landOnView } from './landing';
import type { FitReport, FitRequest, Model, ModelFitReport, Response } from '../shared/protocol';
import { coreParams, type State } from '../state/schema';
import type { Store } from '../state/store';
import { decodeUrl } from '../state/url';
import { button } from '../views/button';
import type { TrackOverlay } from '../views/frames';
import { renderResiduals, renderTables } from '../views/fit-report';

/** The parameters a fit can free, by their JSON names, as the page labels them. */
const FREE: readonly [string, string][] = [
  ['m', 'm'],
  ['gamma', 'γ'],
  ['gamma_r', 'γ_R'],
  ['mu', 'μ̃'],
  ['v0', 'v0'],
  ['l', 'l'],
  ['omega', 'ω'],
  ['torque_m', 'M'],
];
const FREE_DEFAULT = new Set(['m', 'gamma_r', 'v0']);
/** The synthetic example track in public/ (its header names the parameters that made it). */
const EXAMPLE = 'fit-example.csv';

export interface FitHooks {
  busy(busy: boolean): void;
  /** draw the track's samples over both frames (null: none) */
  showTrack(track: TrackOverlay | null): void;
}

export class FitSection {
  private track: { csv: string; file: string } | null = null;
  private worker: Worker | null = null;
  private report: FitReport | null = null;
  private id = 0;
  private readonly status: HTMLElement;
  private readonly fitButton: HTMLButtonElement;
  private readonly cancelButton: HTMLButtonElement;
  private readonly model: HTMLSelectElement;
  private readonly processNoise: HTMLInputElement;
  private readonly free = new Map<string, HTMLInputElement>();
  private readonly results: HTMLElement;
  private readonly tables: HTMLElement;
  private readonly residuals: HTMLElement;
  private readonly actions: HTMLElement;

  constructor(
    readonly root: HTMLElement,
    private readonly store: Store,
    private readonly hooks: FitHooks,
  ) {
    root.dataset.state = 'idle';
    const h = document.createElement('h2');
    h.textContent = 'Fit the model to a measured track';
    const intro = document.createElement('p');
    intro.className = 'fit-intro';
    intro.textContent =
      'A CSV file with a header naming t, x, y and optionally phi: the positions in the lab frame in units of l, t in 1/ω, φ in radians. Drop it here or choose it. The sliders fix the other parameters and give the first guesses.';
    const pick = this.picker();
    this.model = document.createElement('select');
    this.model.id = 'fit-model';
    for (const [value, text] of [
      ['inertial', 'inertial, eqs. (1)–(2)'],
      ['overdamped', 'overdamped, eqs. (5)–(6)'],
      ['both', 'both, compared by AIC and BIC'],
    ]) {
      this.model.add(new Option(text, value));
    }
    const modelLabel = document.createElement('label');
    modelLabel.htmlFor = this.model.id;
    modelLabel.textContent = 'Model ';
    const freeBox = this.freeBox();
    this.fitButton = button('Fit', () => this.run(), { className: 'fit-run' });
    this.fitButton.disabled = true;
    this.cancelButton = button('Cancel', () => this.cancel('cancelled'), { className: 'fit-cancel' });
    this.cancelButton.hidden = true;
    this.processNoise = document.createElement('input');
    this.processNoise.type = 'checkbox';
    this.processNoise.id = 'fit-process-noise';
    const noiseLabel = document.createElement('label');
    noiseLabel.htmlFor = this.processNoise.id;
    noiseLabel.className = 'fit-check';
    noiseLabel.append(this.processNoise, ' and the process noise D_t, D_r (inertial, Kalman filter)');
    const options = document.createElement('div');
    options.className = 'fit-row';
    options.append(modelLabel, this.model, noiseLabel, this.fitButton, this.cancelButton);

    this.status = document.createElement('p');
    this.status.className = 'fit-status';
    this.status.setAttribute('role', 'status');
    this.status.textContent = 'No track yet.';
    this.results = document.createElement('div');
    this.results.className = 'fit-results';
    this.results.hidden = true;
    this.tables = document.createElement('div');
    this.tables.className = 'fit-tables';
    this.residuals = document.createElement('figure');
    this.residuals.className = 'fit-residual-plot';
    this.actions = document.createElement('div');
    this.actions.className = 'fit-row';
    this.results.append(this.tables, this.residuals, this.actions);
    root.append(h, intro, pick, options, freeBox, this.status, this.results);

    root.addEventListener('dragover', (e) => {
      e.preventDefault();
      root.classList.add('fit-drop');
    });
    root.addEventListener('dragleave', () => root.classList.remove('fit-drop'));
    root.addEventListener('drop', (e) => {
      e.preventDefault();
      root.classList.remove('fit-drop');
      const f = e.dataTransfer?.files[0];
      if (f) void f.text().then((text) => this.load(text, f.name));
    });
  }

  /** Choose a file, or take the example. */
  private picker(): HTMLElement {
    const file = document.createElement('input');
    file.type = 'file';
    file.accept = '.csv,text/csv,text/plain';
    file.id = 'fit-file';
    file.addEventListener('change', () => {
      const f = file.files?.[0];
      if (f) void f.text().then((text) => this.load(text, f.name));
    });
    const fileLabel = document.createElement('label');
    fileLabel.htmlFor = file.id;
    fileLabel.className = 'fit-file-label';
    fileLabel.textContent = 'Choose a CSV file';
    const example = button('Use the example track (synthetic)', () => void this.loadExample(), { className: 'fit-example' });
    const pick = document.createElement('div');
    pick.className = 'fit-row';
    pick.append(fileLabel, file, example);
    return pick;
  }

  /** A checkbox per parameter a fit can free. */
  private freeBox(): HTMLElement {
    const freeBox = document.createElement('fieldset');
    freeBox.className = 'fit-free';
    const legend = document.createElement('legend');
    legend.textContent = 'Free parameters';
    freeBox.appendChild(legend);
    for (const [name, label] of FREE) {
      const l = document.createElement('label');
      const c = document.createElement('input');
      c.type = 'checkbox';
      c.value = name;
      c.checked = FREE_DEFAULT.has(name);
      this.free.set(name, c);
      l.append(c, ` ${label}`);
      freeBox.appendChild(l);
    }
    return freeBox;
  }

  /** The report shown (for tests and the bench). */
  get shown(): FitReport | null {
    return this.report;
  }

  /** A track's text, ready to fit. */
  load(csv: string, file: string): void {
    this.cancel('');
    this.track = { csv, file };
    const rows = csv.split('\n').filter((l) => l.trim() !== '' && !l.trimStart().startsWith('#')).length - 1;
    this.say(`${file}: ${Math.max(0, rows)} rows read. Choose the free parameters and press Fit.`);
    this.fitButton.disabled = false;
  }

  private async loadExample(): Promise<void> {
    const r = await fetch(new URL(EXAMPLE, document.baseURI));
    if (!r.ok) {
      this.say(`${EXAMPLE}: could not be loaded (${r.status})`, true);
      return;
    }
    this.load(await r.text(), EXAMPLE);
  }

  private say(text: string, error = false): void {
    this.status.textContent = text;
    this.status.classList.toggle('fit-error', error);
  }

  private request(s: State): FitRequest {
    const m = this.model.value;
    const models: Model[] = m === 'both' ? ['inertial', 'overdamped'] : [m as Model];
    const free = [...this.free].filter(([, c]) => c.checked).map(([name]) => name);
    return { models, free, params: coreParams(s), windows: null, starts: 3, process_noise: this.processNoise.checked };
  }

  /** Start the fit in a new worker; a running one is ended first. */
  run(): void {
    if (!this.track) return;
    this.cancel('');
    const request = this.request(this.store.get());
    if (request.free.length === 0) {
      this.say('Free parameters: choose at least one.', true);
      return;
    }
    const id = ++this.id;
    const started = performance.now();
    const worker = createFitWorker(this.store.get().kernel);
    this.worker = worker;
    this.setBusy(true);
    this.say('Fitting: loading the core…');
    worker.onmessage = (e: MessageEvent<Response>) => {
      const msg = e.data;
      if (this.worker !== worker || !('id' in msg) || msg.id !== id) return;
      if (msg.type === 'fitProgress') this.say(`Fitting (${((performance.now() - started) / 1000).toFixed(1)} s): ${msg.stage}…`);
      else if (msg.type === 'fit') this.finish(msg.report, performance.now() - started);
      else if (msg.type === 'error') this.fail(msg.message);
    };
    worker.onerror = (e) => this.fail(`the fit worker failed: ${e.message}`);
    worker.postMessage({ type: 'fit', id, csv: this.track.csv, file: this.track.file, request });
  }

  private setBusy(busy: boolean): void {
    this.root.dataset.state = busy ? 'busy' : 'idle';
    this.fitButton.disabled = busy || !this.track;
    this.cancelButton.hidden = !busy;
    this.hooks.busy(busy);
  }

  private end(): void {
    this.worker?.terminate();
    this.worker = null;
    this.setBusy(false);
  }

  /** End a running fit (the worker is terminated), saying `why` if anything ran. */
  cancel(why: string): void {
    if (!this.worker) return;
    this.end();
    if (why) this.say(`The fit was ${why}.`);
  }

  private fail(message: string): void {
    this.end();
    this.say(message, true);
  }

  private finish(report: FitReport, ms: number): void {
    this.end();
    this.report = report;
    const best = report.fits.find((f) => f.model === report.preferred.bic) ?? report.fits[0];
    const ignored = report.data.ignored_columns.length ? `; columns not read: ${report.data.ignored_columns.join(', ')}` : '';
    this.say(
      `${report.data.file}: ${report.data.samples} samples${report.data.phi ? ' with φ' : ''}, fitted in ${(ms / 1000).toFixed(1)} s${ignored}.` +
        (report.failure ? ` ${report.failure}.` : ''),
      report.failure !== null,
    );
    this.results.hidden = false;
    renderTables(this.tables, report);
    renderResiduals(this.residuals, best);
    this.actions.replaceChildren(
      ...report.fits.map((f) => button(`Open the ${f.model} fit`, () => this.open(f), { className: 'fit-open' })),
      button('Hide the track', () => this.hooks.showTrack(null), { className: 'fit-hide' }),
    );
  }

  /** Set the sliders from the fit's link, draw the track over the frames, and go to them. */
  open(f: ModelFitReport): void {
    const [query] = f.page_link.split('#');
    const decoded = decodeUrl(query).state;
    const patch: Partial<Record<keyof State, unknown>> = {};
    for (const key of new URLSearchParams(query).keys()) if (key in decoded && key !== 'v') patch[key as keyof State] = decoded[key as keyof State];
    this.store.set(patch as Partial<State>);
    const { t, x, y } = f.fitted;
    const t0 = t[0];
    this.hooks.showTrack({
      t: Float64Array.from(t, (v) => v - t0),
      x: Float64Array.from(x, (v, i) => v + (f.residuals.x[i] ?? 0)),
      y: Float64Array.from(y, (v, i) => v + (f.residuals.y[i] ?? 0)),
      omega: f.params.omega,
    });
    landOnView('frames');
  }
}
