/* tslint:disable */
/* eslint-disable */

/**
 * A block of the Fig. 7 map: per cell a code (0 a result, 2 failed) and |Δ_R − 1| (or the
 * time of the failure).
 */
export class AccuracyTile {
    private constructor();
    free(): void;
    [Symbol.dispose](): void;
    codes(): Uint8Array;
    values(): Float64Array;
    /**
     * The cell centres of the block's columns (δR0/R*) and rows (δα0/π).
     */
    xs(): Float64Array;
    ys(): Float64Array;
}

/**
 * An ensemble of noisy swimmers (ensemble.rs) advanced by the caller in step budgets; its
 * statistics so far as JSON (the keys of `rototaxis ensemble`).
 */
export class EnsembleRun {
    free(): void;
    [Symbol.dispose](): void;
    /**
     * The kept positions of the cloud's swimmers done so far: swimmer-major, then sample, then
     * x and y (rest frame).
     */
    cloud(): Float64Array;
    constructor(params: string, initial: string, settings: string);
    /**
     * Integrate whole swimmers until about `step_budget` steps are spent; true when all are done.
     */
    run(step_budget: number): boolean;
    /**
     * The statistics of the swimmers done so far, as JSON.
     */
    stats(): string;
    steps(): number;
    swimmersDone(): number;
}

/**
 * A block of the confinement plane in progress: per point the confined fraction of a map of
 * initial conditions, run in chunks like `TileRun`.
 */
export class FractionTileRun {
    free(): void;
    [Symbol.dispose](): void;
    /**
     * The confined fraction per point, row-major within the block.
     */
    fractions(): Float64Array;
    constructor(params: string, axes: string, rect: string, grid: string, settings: string);
    /**
     * Spend about `step_budget` integration steps; true when the block is complete.
     */
    run(step_budget: number): boolean;
    steps(): number;
}

/**
 * The overdamped phase portrait of Fig. 2 (overdamped::Portrait).
 */
export class Portrait {
    private constructor();
    free(): void;
    [Symbol.dispose](): void;
    alphaCentres(): Float64Array;
    fixedPointInvariant(): number | undefined;
    /**
     * [I, Ṙ, α̇] per cell of the nr × na grid, row-major, row 0 = smallest R
     */
    grid(): Float64Array;
    level(): number | undefined;
    rCentres(): Float64Array;
    rMax(): number;
    rStar(): number | undefined;
}

/**
 * A tile of a noisy probability map: realisations `r_from..r_to` of every cell,
 * run in chunks like `TileRun`.
 */
export class RealizationTileRun {
    free(): void;
    [Symbol.dispose](): void;
    /**
     * Per cell, row-major within the tile: the realisations that stayed confined to T.
     */
    confined(): Uint8Array;
    /**
     * Per cell: the realisations counted (those that did not fail).
     */
    counted(): Uint8Array;
    constructor(params: string, grid: string, rect: string, settings: string, r_from: number, r_to: number);
    /**
     * φ_int at the centre of each column of the tile (Grid::phi).
     */
    phis(): Float64Array;
    /**
     * R_int at the centre of each row of the tile (Grid::r).
     */
    radii(): Float64Array;
    /**
     * Spend about `step_budget` integration steps; true when the tile is complete.
     */
    run(step_budget: number): boolean;
    /**
     * The stochastic scheme's step and its stability limit (step_limit.rs), as JSON.
     */
    step(): string;
    steps(): number;
}

/**
 * A phase-diagram tile computed in chunks, so a worker can drop it between chunks.
 */
export class TileRun {
    free(): void;
    [Symbol.dispose](): void;
    cellsDone(): number;
    /**
     * 0 confined, 1 escaped, 2 failed; row-major within the tile.
     */
    codes(): Uint8Array;
    constructor(params: string, grid: string, rect: string, settings: string);
    /**
     * φ_int at the centre of each column of the tile (Grid::phi).
     */
    phis(): Float64Array;
    /**
     * R_int at the centre of each row of the tile (Grid::r).
     */
    radii(): Float64Array;
    /**
     * Spend about `step_budget` integration steps; true when the tile is complete.
     */
    run(step_budget: number): boolean;
    /**
     * The map's fixed step and its stability limit (step_limit.rs), as JSON; null for dopri5.
     */
    step(): string;
    steps(): number;
    /**
     * Escape time (escaped), final radius (confined) or failure time (failed).
     */
    values(): Float64Array;
}

/**
 * A trajectory advanced by the caller; samples come out as rows of 13 numbers
 * (t, x, y, x_rot, y_rot, phi, theta, phi_dot, theta_dot, r, r_dot, torque, v2).
 */
export class TrajectoryRun {
    free(): void;
    [Symbol.dispose](): void;
    /**
     * Advance to time `t_target` with at most `max_steps` steps; returns the new samples.
     */
    advance(t_target: number, max_steps: number): Float64Array;
    done(): boolean;
    /**
     * The time at which R passed `r_stop` (the run then ends), if it did.
     */
    escaped(): number | undefined;
    /**
     * Why the integration stopped early, if it did.
     */
    failure(): string | undefined;
    constructor(params: string, initial: string, settings: string);
    steps(): number;
    time(): number;
}

/**
 * Compute a block of the Fig. 7 map.
 */
export function accuracyTile(params: string, x_min: number, x_max: number, y_min: number, y_max: number, nx: number, ny: number, col0: number, row0: number, cols: number, rows: number, periods: number): AccuracyTile;

/**
 * The theory panel: κ0, R*, the linear frequency, the invariant and every circle with its
 * stability, as JSON.
 */
export function analysis(params: string, initial: string): string;

export function engineVersion(): string;

/**
 * Fig. 6's R(T) at parameters `params` from `initial` (trajectory::final_radius), as JSON
 * {r_t, failure, escaped}.
 */
export function finalRadius(params: string, initial: string, model: string, t_end: number): string;

/**
 * Fit the model to a measured track (fit::report, docs/fit.md): `csv` the file's text, `file`
 * its name, `request` a `fit::report::Request` as JSON; `progress` is called with the name of
 * each stage as it begins. The report as JSON, or the CLI's one-line message.
 */
export function fitTrack(csv: string, file: string, request: string, progress: Function): string;

/**
 * Fig. 7 at one initial deviation, as JSON.
 */
export function linearAccuracy(params: string, d_r0: number, d_alpha0: number, periods: number): string;

/**
 * The masses of a plane block's columns, then the γ_R (or γ) of its rows, as the core spaces
 * them (`PlaneAxes::block_values`).
 */
export function planeBlockValues(axes: string, rect: string): Float64Array;

/**
 * The portrait around an initial condition on an nr × na grid of the R–α plane.
 */
export function portrait(params: string, initial: string, nr: number, na: number): Portrait;

/**
 * The allowed range of every input field (schema.rs), as JSON.
 */
export function schema(): string;

/**
 * Every circle with its stability at each mass of `masses`, as JSON rows {m, circles, error}:
 * a mass whose analysis fails has `circles: null` and the reason in `error`, never an empty
 * list that would read as "no circle".
 */
export function stabilityCurve(params: string, masses: Float64Array | number[]): string;

/**
 * A block of the stability plane: per point the bit mask of planes.rs, row-major.
 */
export function stabilityTile(params: string, axes: string, rect: string): Uint8Array;

/**
 * Every m in [m_min, m_max] where Re λ* of a branch crosses zero, as JSON.
 */
export function transitions(params: string, m_min: number, m_max: number, n: number): string;

/**
 * Validate parameters: throws the first bad field.
 */
export function validateParams(params: string): void;

export type InitInput = RequestInfo | URL | Response | BufferSource | WebAssembly.Module;

export interface InitOutput {
    readonly memory: WebAssembly.Memory;
    readonly __wbg_accuracytile_free: (a: number, b: number) => void;
    readonly __wbg_ensemblerun_free: (a: number, b: number) => void;
    readonly __wbg_fractiontilerun_free: (a: number, b: number) => void;
    readonly __wbg_portrait_free: (a: number, b: number) => void;
    readonly __wbg_realizationtilerun_free: (a: number, b: number) => void;
    readonly __wbg_tilerun_free: (a: number, b: number) => void;
    readonly __wbg_trajectoryrun_free: (a: number, b: number) => void;
    readonly accuracyTile: (a: number, b: number, c: number, d: number, e: number, f: number, g: number, h: number, i: number, j: number, k: number, l: number, m: number) => [number, number, number];
    readonly accuracytile_codes: (a: number) => [number, number];
    readonly accuracytile_values: (a: number) => [number, number];
    readonly accuracytile_xs: (a: number) => [number, number];
    readonly accuracytile_ys: (a: number) => [number, number];
    readonly analysis: (a: number, b: number, c: number, d: number) => [number, number, number, number];
    readonly engineVersion: () => [number, number];
    readonly ensemblerun_cloud: (a: number) => [number, number];
    readonly ensemblerun_new: (a: number, b: number, c: number, d: number, e: number, f: number) => [number, number, number];
    readonly ensemblerun_run: (a: number, b: number) => number;
    readonly ensemblerun_stats: (a: number) => [number, number];
    readonly ensemblerun_steps: (a: number) => number;
    readonly ensemblerun_swimmersDone: (a: number) => number;
    readonly finalRadius: (a: number, b: number, c: number, d: number, e: number, f: number, g: number) => [number, number, number, number];
    readonly fitTrack: (a: number, b: number, c: number, d: number, e: number, f: number, g: any) => [number, number, number, number];
    readonly fractiontilerun_fractions: (a: number) => [number, number];
    readonly fractiontilerun_new: (a: number, b: number, c: number, d: number, e: number, f: number, g: number, h: number, i: number, j: number) => [number, number, number];
    readonly fractiontilerun_run: (a: number, b: number) => number;
    readonly fractiontilerun_steps: (a: number) => number;
    readonly linearAccuracy: (a: number, b: number, c: number, d: number, e: number) => [number, number, number, number];
    readonly planeBlockValues: (a: number, b: number, c: number, d: number) => [number, number, number, number];
    readonly portrait: (a: number, b: number, c: number, d: number, e: number, f: number) => [number, number, number];
    readonly portrait_alphaCentres: (a: number) => [number, number];
    readonly portrait_fixedPointInvariant: (a: number) => [number, number];
    readonly portrait_grid: (a: number) => [number, number];
    readonly portrait_level: (a: number) => [number, number];
    readonly portrait_rCentres: (a: number) => [number, number];
    readonly portrait_rMax: (a: number) => number;
    readonly portrait_rStar: (a: number) => [number, number];
    readonly realizationtilerun_confined: (a: number) => [number, number];
    readonly realizationtilerun_counted: (a: number) => [number, number];
    readonly realizationtilerun_new: (a: number, b: number, c: number, d: number, e: number, f: number, g: number, h: number, i: number, j: number) => [number, number, number];
    readonly realizationtilerun_phis: (a: number) => [number, number];
    readonly realizationtilerun_radii: (a: number) => [number, number];
    readonly realizationtilerun_run: (a: number, b: number) => number;
    readonly realizationtilerun_step: (a: number) => [number, number];
    readonly realizationtilerun_steps: (a: number) => number;
    readonly schema: () => [number, number];
    readonly stabilityCurve: (a: number, b: number, c: number, d: number) => [number, number, number, number];
    readonly stabilityTile: (a: number, b: number, c: number, d: number, e: number, f: number) => [number, number, number, number];
    readonly tilerun_cellsDone: (a: number) => number;
    readonly tilerun_codes: (a: number) => [number, number];
    readonly tilerun_new: (a: number, b: number, c: number, d: number, e: number, f: number, g: number, h: number) => [number, number, number];
    readonly tilerun_phis: (a: number) => [number, number];
    readonly tilerun_radii: (a: number) => [number, number];
    readonly tilerun_run: (a: number, b: number) => number;
    readonly tilerun_step: (a: number) => [number, number];
    readonly tilerun_steps: (a: number) => number;
    readonly tilerun_values: (a: number) => [number, number];
    readonly trajectoryrun_advance: (a: number, b: number, c: number) => [number, number];
    readonly trajectoryrun_done: (a: number) => number;
    readonly trajectoryrun_escaped: (a: number) => [number, number];
    readonly trajectoryrun_failure: (a: number) => [number, number];
    readonly trajectoryrun_new: (a: number, b: number, c: number, d: number, e: number, f: number) => [number, number, number];
    readonly trajectoryrun_steps: (a: number) => number;
    readonly trajectoryrun_time: (a: number) => number;
    readonly transitions: (a: number, b: number, c: number, d: number, e: number) => [number, number, number, number];
    readonly validateParams: (a: number, b: number) => [number, number];
    readonly __wbindgen_exn_store: (a: number) => void;
    readonly __externref_table_alloc: () => number;
    readonly __wbindgen_externrefs: WebAssembly.Table;
    readonly __wbindgen_malloc: (a: number, b: number) => number;
    readonly __wbindgen_realloc: (a: number, b: number, c: number, d: number) => number;
    readonly __wbindgen_free: (a: number, b: number, c: number) => void;
    readonly __externref_table_dealloc: (a: number) => void;
    readonly __wbindgen_start: () => void;
}

export type SyncInitInput = BufferSource | WebAssembly.Module;

/**
 * Instantiates the given `module`, which can either be bytes or
 * a precompiled `WebAssembly.Module`.
 *
 * @param {{ module: SyncInitInput }} module - Passing `SyncInitInput` directly is deprecated.
 *
 * @returns {InitOutput}
 */
export function initSync(module: { module: SyncInitInput } | SyncInitInput): InitOutput;

/**
 * If `module_or_path` is {RequestInfo} or {URL}, makes a request and
 * for everything else, calls `WebAssembly.instantiate` directly.
 *
 * @param {{ module_or_path: InitInput | Promise<InitInput> }} module_or_path - Passing `InitInput` directly is deprecated.
 *
 * @returns {Promise<InitOutput>}
 */
export default function __wbg_init (module_or_path?: { module_or_path: InitInput | Promise<InitInput> } | InitInput | Promise<InitInput>): Promise<InitOutput>;
