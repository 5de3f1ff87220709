//! The thin wasm-bindgen layer: JSON in for settings, typed arrays out for bulk data, and a
//! thrown `Error` whose message names the field, the value and the allowed range.

use crate::classify::realization::RealizationJob;
use crate::classify::{ClassifySettings, Grid, TileJob, TileRect};
use crate::params::{Initial, Params};
use crate::trajectory::{Progress, Series, Simulation, TrajectorySettings};
use crate::{limit_cycles, overdamped, ENGINE_VERSION};
use serde::de::DeserializeOwned;
use wasm_bindgen::prelude::*;

fn parse<T: DeserializeOwned>(what: &str, json: &str) -> Result<T, JsError> {
    serde_json::from_str(json).map_err(|e| JsError::new(&format!("{what}: {e}")))
}

fn field(e: crate::FieldError) -> JsError {
    JsError::new(&e.to_string())
}

#[wasm_bindgen(js_name = engineVersion)]
pub fn engine_version() -> String {
    ENGINE_VERSION.to_string()
}

/// The allowed range of every input field (schema.rs), as JSON.
#[wasm_bindgen]
pub fn schema() -> String {
    crate::catalog::schema().to_string()
}

/// Validate parameters: throws the first bad field.
#[wasm_bindgen(js_name = validateParams)]
pub fn validate_params(params: &str) -> Result<(), JsError> {
    parse::<Params>("params", params)?.validate().map_err(field)
}

/// A trajectory advanced by the caller; samples come out as rows of 13 numbers
/// (t, x, y, x_rot, y_rot, phi, theta, phi_dot, theta_dot, r, r_dot, torque, v2).
#[wasm_bindgen]
pub struct TrajectoryRun {
    sim: Simulation,
    buf: Series,
}

#[wasm_bindgen]
impl TrajectoryRun {
    #[wasm_bindgen(constructor)]
    pub fn new(params: &str, initial: &str, settings: &str) -> Result<TrajectoryRun, JsError> {
        let p: Params = parse("params", params)?;
        let ic: Initial = parse("initial", initial)?;
        let s: TrajectorySettings = parse("settings", settings)?;
        let sim = Simulation::new(&p, &ic, &s).map_err(field)?;
        Ok(TrajectoryRun { sim, buf: Series::default() })
    }

    /// Advance to time `t_target` with at most `max_steps` steps; returns the new samples.
    pub fn advance(&mut self, t_target: f64, max_steps: u32) -> Vec<f64> {
        self.buf.clear();
        let _: Progress = self.sim.advance(t_target, max_steps as u64, &mut self.buf);
        self.buf.to_rows()
    }

    pub fn done(&self) -> bool {
        self.sim.is_done()
    }

    pub fn time(&self) -> f64 {
        self.sim.time()
    }

    pub fn steps(&self) -> f64 {
        self.sim.steps() as f64
    }

    /// The time at which R passed `r_stop` (the run then ends), if it did.
    pub fn escaped(&self) -> Option<f64> {
        self.sim.escaped()
    }

    /// Why the integration stopped early, if it did.
    pub fn failure(&self) -> Option<String> {
        self.sim.failure().map(|e| e.to_string())
    }
}

/// A phase-diagram tile computed in chunks, so a worker can drop it between chunks.
#[wasm_bindgen]
pub struct TileRun {
    job: TileJob,
    step: Option<crate::step_limit::StepChoice>,
}

#[wasm_bindgen]
impl TileRun {
    #[wasm_bindgen(constructor)]
    pub fn new(params: &str, grid: &str, rect: &str, settings: &str) -> Result<TileRun, JsError> {
        let p: Params = parse("params", params)?;
        let g: Grid = parse("grid", grid)?;
        let r: TileRect = parse("rect", rect)?;
        let s: ClassifySettings = parse("settings", settings)?;
        Ok(TileRun { job: TileJob::new(&p, &g, &r, &s).map_err(field)?, step: s.step(&p) })
    }

    /// The map's fixed step and its stability limit (step_limit.rs), as JSON; null for dopri5.
    pub fn step(&self) -> String {
        serde_json::to_string(&self.step).unwrap_or_else(|_| "null".into())
    }

    /// Spend about `step_budget` integration steps; true when the tile is complete.
    pub fn run(&mut self, step_budget: f64) -> bool {
        self.job.run(step_budget.max(1.0) as u64)
    }

    #[wasm_bindgen(js_name = cellsDone)]
    pub fn cells_done(&self) -> u32 {
        self.job.cells_done() as u32
    }

    pub fn steps(&self) -> f64 {
        self.job.tile.steps as f64
    }

    /// φ_int at the centre of each column of the tile (Grid::phi).
    pub fn phis(&self) -> Vec<f64> {
        self.job.centres().0
    }

    /// R_int at the centre of each row of the tile (Grid::r).
    pub fn radii(&self) -> Vec<f64> {
        self.job.centres().1
    }

    /// 0 confined, 1 escaped, 2 failed; row-major within the tile.
    pub fn codes(&self) -> Vec<u8> {
        self.job.tile.codes.clone()
    }

    /// Escape time (escaped), final radius (confined) or failure time (failed).
    pub fn values(&self) -> Vec<f64> {
        self.job.tile.values.clone()
    }
}

/// A tile of a noisy probability map: realisations `r_from..r_to` of every cell,
/// run in chunks like `TileRun`.
#[wasm_bindgen]
pub struct RealizationTileRun {
    job: RealizationJob,
    step: Option<crate::step_limit::StepChoice>,
}

#[wasm_bindgen]
impl RealizationTileRun {
    #[wasm_bindgen(constructor)]
    pub fn new(
        params: &str,
        grid: &str,
        rect: &str,
        settings: &str,
        r_from: u32,
        r_to: u32,
    ) -> Result<RealizationTileRun, JsError> {
        let p: Params = parse("params", params)?;
        let g: Grid = parse("grid", grid)?;
        let r: TileRect = parse("rect", rect)?;
        let s: ClassifySettings = parse("settings", settings)?;
        Ok(RealizationTileRun {
            job: RealizationJob::new(&p, &g, &r, &s, r_from, r_to).map_err(field)?,
            step: s.step(&p),
        })
    }

    /// The stochastic scheme's step and its stability limit (step_limit.rs), as JSON.
    pub fn step(&self) -> String {
        serde_json::to_string(&self.step).unwrap_or_else(|_| "null".into())
    }

    /// Spend about `step_budget` integration steps; true when the tile is complete.
    pub fn run(&mut self, step_budget: f64) -> bool {
        self.job.run(step_budget.max(1.0) as u64)
    }

    pub fn steps(&self) -> f64 {
        self.job.steps as f64
    }

    /// φ_int at the centre of each column of the tile (Grid::phi).
    pub fn phis(&self) -> Vec<f64> {
        self.job.centres().0
    }

    /// R_int at the centre of each row of the tile (Grid::r).
    pub fn radii(&self) -> Vec<f64> {
        self.job.centres().1
    }

    /// Per cell, row-major within the tile: the realisations that stayed confined to T.
    pub fn confined(&self) -> Vec<u8> {
        self.job.confined.iter().map(|&c| c as u8).collect()
    }

    /// Per cell: the realisations counted (those that did not fail).
    pub fn counted(&self) -> Vec<u8> {
        self.job.counted.iter().map(|&c| c as u8).collect()
    }
}

/// A block of the stability plane: per point the bit mask of planes.rs, row-major.
#[wasm_bindgen(js_name = stabilityTile)]
pub fn stability_tile(params: &str, axes: &str, rect: &str) -> Result<Vec<u8>, JsError> {
    let p: Params = parse("params", params)?;
    let a: crate::planes::PlaneAxes = parse("axes", axes)?;
    let r: TileRect = parse("rect", rect)?;
    crate::planes::stability_tile(&p, &a, &r).map_err(field)
}

/// The masses of a plane block's columns, then the γ_R (or γ) of its rows, as the core spaces
/// them (`PlaneAxes::block_values`).
#[wasm_bindgen(js_name = planeBlockValues)]
pub fn plane_block_values(axes: &str, rect: &str) -> Result<Vec<f64>, JsError> {
    let a: crate::planes::PlaneAxes = parse("axes", axes)?;
    let r: TileRect = parse("rect", rect)?;
    a.validate().map_err(field)?;
    let (m, y) = a.block_values(&r);
    Ok([m, y].concat())
}

/// A block of the confinement plane in progress: per point the confined fraction of a map of
/// initial conditions, run in chunks like `TileRun`.
#[wasm_bindgen]
pub struct FractionTileRun {
    job: crate::planes::FractionJob,
}

#[wasm_bindgen]
impl FractionTileRun {
    #[wasm_bindgen(constructor)]
    pub fn new(params: &str, axes: &str, rect: &str, grid: &str, settings: &str) -> Result<FractionTileRun, JsError> {
        let p: Params = parse("params", params)?;
        let a: crate::planes::PlaneAxes = parse("axes", axes)?;
        let r: TileRect = parse("rect", rect)?;
        let g: Grid = parse("grid", grid)?;
        let s: ClassifySettings = parse("settings", settings)?;
        Ok(FractionTileRun { job: crate::planes::FractionJob::new(&p, &a, &r, &g, &s).map_err(field)? })
    }

    /// Spend about `step_budget` integration steps; true when the block is complete.
    pub fn run(&mut self, step_budget: f64) -> bool {
        self.job.run(step_budget.max(1.0) as u64)
    }

    pub fn steps(&self) -> f64 {
        self.job.steps as f64
    }

    /// The confined fraction per point, row-major within the block.
    pub fn fractions(&self) -> Vec<f64> {
        self.job.fractions.clone()
    }
}

/// The theory panel: κ0, R*, the linear frequency, the invariant and every circle with its
/// stability, as JSON.
#[wasm_bindgen(js_name = analysis)]
pub fn analysis(params: &str, initial: &str) -> Result<String, JsError> {
    let p: Params = parse("params", params)?;
    let ic: Initial = parse("initial", initial)?;
    let a = crate::Analysis::new(&p, &ic).map_err(field)?;
    serde_json::to_string(&a).map_err(|e| JsError::new(&e.to_string()))
}

/// Every m in [m_min, m_max] where Re λ* of a branch crosses zero, as JSON.
#[wasm_bindgen(js_name = transitions)]
pub fn transitions(params: &str, m_min: f64, m_max: f64, n: u32) -> Result<String, JsError> {
    let p: Params = parse("params", params)?;
    let t = limit_cycles::transitions(&p, m_min, m_max, n as usize).map_err(field)?;
    serde_json::to_string(&t).map_err(|e| JsError::new(&e.to_string()))
}

/// Every circle with its stability at each mass of `masses`, as JSON rows {m, circles, error}:
/// a mass whose analysis fails has `circles: null` and the reason in `error`, never an empty
/// list that would read as "no circle".
#[wasm_bindgen(js_name = stabilityCurve)]
pub fn stability_curve(params: &str, masses: &[f64]) -> Result<String, JsError> {
    let p: Params = parse("params", params)?;
    p.validate().map_err(field)?;
    let mut rows = Vec::new();
    for &m in masses {
        let row = match limit_cycles::stability(&Params { m, ..p }) {
            Ok(list) => serde_json::json!({ "m": m, "circles": list, "error": null }),
            Err(e) => serde_json::json!({ "m": m, "circles": null, "error": e.to_string() }),
        };
        rows.push(row);
    }
    Ok(serde_json::Value::Array(rows).to_string())
}

/// Fig. 6's R(T) at parameters `params` from `initial` (trajectory::final_radius), as JSON
/// {r_t, failure, escaped}.
#[wasm_bindgen(js_name = finalRadius)]
pub fn final_radius(params: &str, initial: &str, model: &str, t_end: f64) -> Result<String, JsError> {
    let p: Params = parse("params", params)?;
    let ic: Initial = parse("initial", initial)?;
    let model: crate::params::ModelKind = parse("model", &format!("\"{model}\""))?;
    let r = crate::trajectory::final_radius(&p, &ic, model, t_end).map_err(field)?;
    Ok(serde_json::to_string(&r).unwrap_or_default())
}

/// Fig. 7 at one initial deviation, as JSON.
#[wasm_bindgen(js_name = linearAccuracy)]
pub fn linear_accuracy(params: &str, d_r0: f64, d_alpha0: f64, periods: f64) -> Result<String, JsError> {
    let p: Params = parse("params", params)?;
    let a = overdamped::linear_accuracy(&p, d_r0, d_alpha0, periods).map_err(field)?;
    serde_json::to_string(&a).map_err(|e| JsError::new(&e.to_string()))
}

/// The overdamped phase portrait of Fig. 2 (overdamped::Portrait).
#[wasm_bindgen]
pub struct Portrait {
    inner: overdamped::Portrait,
}

#[wasm_bindgen]
impl Portrait {
    /// [I, Ṙ, α̇] per cell of the nr × na grid, row-major, row 0 = smallest R
    pub fn grid(&self) -> Vec<f64> {
        self.inner.grid.clone()
    }
    #[wasm_bindgen(js_name = rMax)]
    pub fn r_max(&self) -> f64 {
        self.inner.r_max
    }
    #[wasm_bindgen(js_name = rCentres)]
    pub fn r_centres(&self) -> Vec<f64> {
        self.inner.r_centres.clone()
    }
    #[wasm_bindgen(js_name = alphaCentres)]
    pub fn alpha_centres(&self) -> Vec<f64> {
        self.inner.alpha_centres.clone()
    }
    #[wasm_bindgen(js_name = rStar)]
    pub fn r_star(&self) -> Option<f64> {
        self.inner.r_star
    }
    #[wasm_bindgen(js_name = fixedPointInvariant)]
    pub fn fixed_point_invariant(&self) -> Option<f64> {
        self.inner.fixed_point_invariant
    }
    pub fn level(&self) -> Option<f64> {
        self.inner.level
    }
}

/// The portrait around an initial condition on an nr × na grid of the R–α plane.
#[wasm_bindgen(js_name = portrait)]
pub fn portrait(params: &str, initial: &str, nr: u32, na: u32) -> Result<Portrait, JsError> {
    let p: Params = parse("params", params)?;
    let ic: Initial = parse("initial", initial)?;
    Ok(Portrait { inner: overdamped::portrait(&p, &ic, nr as usize, na as usize).map_err(field)? })
}

/// A block of the Fig. 7 map: per cell a code (0 a result, 2 failed) and |Δ_R − 1| (or the
/// time of the failure).
#[wasm_bindgen]
pub struct AccuracyTile {
    tile: overdamped::AccuracyTile,
}

#[wasm_bindgen]
impl AccuracyTile {
    pub fn codes(&self) -> Vec<u8> {
        self.tile.codes.clone()
    }
    pub fn values(&self) -> Vec<f64> {
        self.tile.values.clone()
    }
    /// The cell centres of the block's columns (δR0/R*) and rows (δα0/π).
    pub fn xs(&self) -> Vec<f64> {
        self.tile.xs.clone()
    }
    pub fn ys(&self) -> Vec<f64> {
        self.tile.ys.clone()
    }
}

/// Compute a block of the Fig. 7 map.
#[wasm_bindgen(js_name = accuracyTile)]
#[allow(clippy::too_many_arguments)]
pub fn accuracy_tile(
    params: &str,
    x_min: f64,
    x_max: f64,
    y_min: f64,
    y_max: f64,
    nx: u32,
    ny: u32,
    col0: u32,
    row0: u32,
    cols: u32,
    rows: u32,
    periods: f64,
) -> Result<AccuracyTile, JsError> {
    let p: Params = parse("params", params)?;
    let tile = overdamped::accuracy_tile(
        &p,
        (x_min, x_max, y_min, y_max),
        nx as usize,
        ny as usize,
        (col0 as usize, row0 as usize, cols as usize, rows as usize),
        periods,
    )
    .map_err(field)?;
    Ok(AccuracyTile { tile })
}

/// Test hook, only in the test build (`--features test-hooks`): trap (a Rust panic aborts to a
/// WASM `unreachable`), as a bug in the kernel would.
#[cfg(feature = "test-hooks")]
#[wasm_bindgen(js_name = trapForTest)]
pub fn trap_for_test() {
    panic!("trap requested by a test");
}

/// An ensemble of noisy swimmers (ensemble.rs) advanced by the caller in step budgets; its
/// statistics so far as JSON (the keys of `rototaxis ensemble`).
#[wasm_bindgen(js_name = EnsembleRun)]
pub struct EnsembleRunJs {
    run: crate::ensemble::EnsembleRun,
}

#[wasm_bindgen(js_class = EnsembleRun)]
impl EnsembleRunJs {
    #[wasm_bindgen(constructor)]
    pub fn new(params: &str, initial: &str, settings: &str) -> Result<EnsembleRunJs, JsError> {
        let p: Params = parse("params", params)?;
        let ic: Initial = parse("initial", initial)?;
        let s: crate::ensemble::EnsembleSettings = parse("settings", settings)?;
        Ok(EnsembleRunJs { run: crate::ensemble::EnsembleRun::new(&p, &ic, &s).map_err(field)? })
    }

    /// Integrate whole swimmers until about `step_budget` steps are spent; true when all are done.
    pub fn run(&mut self, step_budget: f64) -> bool {
        self.run.run(step_budget.max(1.0) as u64)
    }

    #[wasm_bindgen(js_name = swimmersDone)]
    pub fn swimmers_done(&self) -> u32 {
        self.run.swimmers_done()
    }

    pub fn steps(&self) -> f64 {
        self.run.steps() as f64
    }

    /// The statistics of the swimmers done so far, as JSON.
    pub fn stats(&self) -> String {
        serde_json::to_string(&self.run.stats()).unwrap_or_default()
    }

    /// The kept positions of the cloud's swimmers done so far: swimmer-major, then sample, then
    /// x and y (rest frame).
    pub fn cloud(&self) -> Vec<f64> {
        self.run.cloud()
    }
}

/// Fit the model to a measured track (fit::report, docs/fit.md): `csv` the file's text, `file`
/// its name, `request` a `fit::report::Request` as JSON; `progress` is called with the name of
/// each stage as it begins. The report as JSON, or the CLI's one-line message.
#[wasm_bindgen(js_name = fitTrack)]
pub fn fit_track(csv: &str, file: &str, request: &str, progress: &js_sys::Function) -> Result<String, JsError> {
    use crate::fit::{report, track, FitError};
    let track = track::parse_csv(csv).map_err(|e| JsError::new(&format!("{file}: {e}")))?;
    let req: report::Request = parse("request", request)?;
    req.params.validate().map_err(field)?;
    let mut stage = |s: &str| {
        // a progress line that cannot be shown is no reason to stop the fit
        let _ = progress.call1(&JsValue::NULL, &JsValue::from_str(s));
    };
    let (out, _) = report::report(&track, &req, file, &mut stage).map_err(|e| {
        JsError::new(&match e {
            FitError::Unidentifiable(m) => format!("free parameters: {m}"),
            FitError::TooFewSamples(m) => format!("{file}: {m}"),
            FitError::NotIntegrable(m) => format!("{m}: set the sliders nearer the track and fit again"),
        })
    })?;
    Ok(out.to_string())
}
