//! `rototaxis`: the physics core on the command line, printing JSON on stdout.
//! Exit codes: 0 done; 1 the run finished but part of it failed (a trajectory that stopped, failed
//! cells or swimmers; the JSON says which, and is printed all the same); 2 a bad flag or value,
//! with one line naming it.

mod args;
mod contract;
mod csv_out;
mod figures_cmd;
mod fit_cmd;
mod help;
mod planes_cmd;
mod png_map;
mod shards;

use args::{Flags, UsageError};
use rototaxis_core::classify::{self, mosaic, ClassifySettings, Grid, Tile};
use rototaxis_core::ensemble;
use rototaxis_core::limit_cycles;
use rototaxis_core::overdamped;
use rototaxis_core::params::ModelKind;
use rototaxis_core::params::Params;
use rototaxis_core::schema;
use rototaxis_core::trajectory::{self, SERIES_NAMES};
use rototaxis_core::ENGINE_VERSION;
use serde_json::{json, Map, Value};
use std::time::Instant;

/// What a run prints: JSON, or a help text.
enum Output {
    Json(Value),
    Text(String),
}

/// The exit code of a run whose part failed (README, "The command line").
const EXIT_FAILED: i32 = 1;

fn main() {
    let argv: Vec<String> = std::env::args().skip(1).collect();
    match run(&argv) {
        Ok(Output::Json(v)) => {
            println!("{}", serde_json::to_string(&v).unwrap_or_else(|e| format!("{{\"error\":\"{e}\"}}")));
            if let Some(why) = failure_of(&v) {
                eprintln!("rototaxis: the run failed: {why}");
                std::process::exit(EXIT_FAILED);
            }
        }
        Ok(Output::Text(t)) => print!("{t}"),
        Err(UsageError(msg)) => {
            eprintln!("rototaxis: {msg}");
            std::process::exit(2);
        }
    }
}

/// Why a run's output is not wholly a result, read from its JSON: a trajectory's or a circle's
/// `failure`, a cell's `class` "failed", or a positive count of failed cells, swimmers or points.
fn failure_of(v: &Value) -> Option<String> {
    if let Some(f) = v.get("failure").and_then(Value::as_str) {
        return Some(f.to_string());
    }
    if v.get("class").and_then(Value::as_str) == Some("failed") {
        return Some("the cell's state became non-finite or unphysical (physical.rs)".into());
    }
    let failed = match v.get("failed") {
        Some(Value::Number(n)) => n.as_u64().unwrap_or(0),
        Some(Value::Array(a)) => a.iter().filter_map(Value::as_u64).sum(),
        _ => 0,
    };
    (failed > 0).then(|| format!("{failed} failed (cells, swimmers or points; see \"failed\")"))
}

fn run(argv: &[String]) -> Result<Output, UsageError> {
    let Some(cmd) = argv.first() else {
        return Err(UsageError(help::usage()));
    };
    if matches!(cmd.as_str(), "-h" | "--help" | "help") {
        return Ok(Output::Text(help::overview()));
    }
    // files, not flags: the shards of one run
    if cmd == "merge" && !argv[1..].iter().any(|a| a == "--help" || a == "-h") {
        return shards::merge(&argv[1..]).map(Output::Json);
    }
    let flags = Flags::parse(&argv[1..])?;
    if flags.help {
        return help::subcommand(cmd)
            .map(Output::Text)
            .ok_or_else(|| UsageError(format!("unknown subcommand '{cmd}'; {}", help::usage())));
    }
    if cmd == "fit" {
        // its --model takes `both`, and it reads no initial condition: the initial state is fitted
        for name in ["r0", "theta0", "phi0", "init-velocity"] {
            flags.applies_only(name, "to runs from an initial condition: fit fits the initial state");
        }
        let out = fit_cmd::cmd_fit(&flags)?;
        flags.finish()?;
        return Ok(Output::Json(out));
    }
    let json = |v: Value| (v, None);
    let (out, csv) = match cmd.as_str() {
        "trajectory" => cmd_trajectory(&flags)?,
        "phase-diagram" => cmd_phase_diagram(&flags)?,
        "classify" => json(cmd_classify(&flags)?),
        "ensemble" => json(cmd_ensemble(&flags)?),
        "limit-cycles" => json(cmd_limit_cycles(&flags, false)?),
        "stability" => json(cmd_limit_cycles(&flags, true)?),
        "stability-curve" => figures_cmd::cmd_stability_curve(&flags)?,
        "transition" => json(cmd_transition(&flags)?),
        "stability-map" => json(planes_cmd::cmd_stability_map(&flags)?),
        "fraction-map" => json(planes_cmd::cmd_fraction_map(&flags)?),
        "overdamped" => json(cmd_overdamped(&flags)?),
        "linear-accuracy" => json(cmd_linear_accuracy(&flags)?),
        "accuracy-map" => figures_cmd::cmd_accuracy_map(&flags)?,
        "portrait" => figures_cmd::cmd_portrait(&flags)?,
        "bench" => json(cmd_bench(&flags)?),
        "schema" => json(with_engine(rototaxis_core::catalog::schema())),
        other => return Err(UsageError(format!("unknown subcommand '{other}'; {}", help::usage()))),
    };
    // `--format csv`: the rows of the page's CSV file of the same data (figure bundles)
    let want_csv = figures_cmd::csv_wanted(&flags)?;
    flags.common()?;
    flags.finish()?;
    match (want_csv, csv) {
        (false, _) => Ok(Output::Json(out)),
        (true, Some(text)) => Ok(Output::Text(text)),
        (true, None) => Err(UsageError(format!(
            "--format: csv is not available for {cmd}: trajectory, phase-diagram, stability-curve, accuracy-map and portrait print it"
        ))),
    }
}

/// `v` (an object) with the core's version: the schema is of this engine.
fn with_engine(mut v: Value) -> Value {
    v["engine"] = json!(ENGINE_VERSION);
    v
}

fn cmd_trajectory(f: &Flags) -> Result<(Value, Option<String>), UsageError> {
    let p = f.params()?;
    let ic = f.initial()?;
    let s = f.trajectory_settings()?;
    let mut sim = trajectory::Simulation::new(&p, &ic, &s)?;
    let mut series = trajectory::Series::default();
    while sim.advance(s.t_end, u64::MAX, &mut series) != trajectory::Progress::Done {}
    let mut obj = Map::new();
    for (name, col) in SERIES_NAMES.iter().zip(series.columns()) {
        obj.insert(name.to_string(), json!(col));
    }
    obj.insert("failure".into(), sim.failure().map(|e| json!(e.to_string())).unwrap_or(Value::Null));
    // an escape is a result: the time R passed r_stop
    obj.insert("escaped".into(), json!(sim.escaped()));
    obj.insert("initial".into(), json!(ic));
    obj.insert("settings".into(), json!(s));
    obj.insert("integration".into(), json!(sim.step()));
    let csv = figures_cmd::csv_wanted(f)?.then(|| figures_cmd::trajectory_csv(&series));
    Ok((contract::stamp(Value::Object(obj), s.model, &p, &[], &[]), csv))
}

/// The whole grid on `threads` threads, cut as `classify::mosaic::cli_tiles` cuts it.
pub fn phase_diagram(
    p: &Params,
    g: &Grid,
    s: &ClassifySettings,
    threads: usize,
    tile: u32,
) -> Result<Tile, UsageError> {
    Ok(mosaic::mosaic(p, g, s, &mosaic::cli_tiles(g, s, tile), threads)?)
}

/// The convergence study's reference (classify::reference): adaptive DP5 in every cell, no
/// shortcut; `steps` counts right-hand-side evaluations, `values` stay 0.
fn reference_map(
    p: &Params,
    g: &Grid,
    s: &ClassifySettings,
    r: classify::reference::Reference,
    threads: usize,
) -> Result<Tile, UsageError> {
    use rayon::prelude::*;
    r.validate().map_err(|e| UsageError::from(rename_field(e, &[("h_max", "dt-max")])))?;
    if p.has_noise() {
        return Err(UsageError("--method: dopri5 maps are noise-free: drop --noise-t and --noise-r".into()));
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|_| UsageError(format!("--threads: {threads} threads cannot be started here")))?;
    let cells: Vec<(classify::Outcome, u64)> = pool.install(|| {
        (0..g.nx * g.ny)
            .into_par_iter()
            .map(|k| classify::reference::cell(p, s.model, g, k % g.nx, k / g.nx, s.t_end, s.cutoff, r))
            .collect()
    });
    Ok(Tile {
        codes: cells.iter().map(|c| c.0 as u8).collect(),
        values: vec![0.0; cells.len()],
        steps: cells.iter().map(|c| c.1).sum(),
    })
}

/// `rototaxis phase-diagram`. long: one set of flags, read once, and the three ways a map is run
/// (the reference, realisations, tiles, each with or without a shard) share them.
fn cmd_phase_diagram(f: &Flags) -> Result<(Value, Option<String>), UsageError> {
    let p = f.params()?;
    let g = f.grid()?;
    let threads = f.uint("threads", 1, schema::run::THREADS)? as usize;
    let tile_side = f.uint("tile", mosaic::tile_side(g.nx.max(g.ny)).into(), schema::grid::TILE)? as u32;
    let png = f.string("png");
    let mut shard_of = None;
    let mut first_cell = 0;
    let model = f.model()?;
    // `--method reference`: the convergence study's DP5 at a tight tolerance, no shortcut
    let (tile, settings, integration) = if f.string("method").as_deref() == Some("reference") {
        f.applies_only("shard", "to the maps of every --method but reference (one converged run)");
        let r = classify::reference::Reference {
            rtol: f.f64("rtol", 1e-10)?,
            h_max: f.f64("dt-max", classify::reference::H_MAX)?,
        };
        let d = ClassifySettings::default();
        let s = ClassifySettings {
            model: f.model()?,
            t_end: f.f64("t", d.t_end)?,
            cutoff: f.f64("cutoff", d.cutoff)?,
            ..d
        };
        s.validate()?;
        let tile = reference_map(&p, &g, &s, r, threads)?;
        // the step adapts in every cell: no one step to name
        let settings = json!({"method": "reference", "rtol": r.rtol, "dt_max": r.h_max, "t_end": s.t_end, "cutoff": s.cutoff, "model": s.model});
        (tile, settings, Value::Null)
    } else if f.string("realizations").is_some() {
        // K noisy realisations per cell: the confinement probability in `values`, the majority in
        // `codes`; a shard computes its rows, each cell as in the whole map
        let k = f.uint("realizations", 1, schema::classify::REALIZATIONS)? as u32;
        let s = f.classify_settings()?;
        let shard = shards::Shard::parse(f)?;
        if shard.is_some() && png.is_some() {
            return Err(UsageError("--shard: not with --png (a shard holds part of the map)".into()));
        }
        let (r0, r1) = shard.map_or((0, g.ny as usize), |sh| sh.range(g.ny as usize));
        if let Some(sh) = shard {
            let cells = (r0 * g.nx as usize, r1 * g.nx as usize);
            shard_of = Some(sh.json(cells.0, cells.1, (g.nx * g.ny) as usize));
            first_cell = cells.0;
        }
        let (counts, steps) = classify::realizations_rows(&p, &g, &s, r0 as u32..r1 as u32, 0, k, threads)?;
        let values: Vec<f64> =
            counts.iter().map(|&(c, n)| if n > 0 { c as f64 / n as f64 } else { f64::NAN }).collect();
        let codes: Vec<u8> = counts
            .iter()
            .map(|&(c, n)| {
                if n == 0 {
                    classify::Outcome::Failed as u8
                } else if 2 * c >= n {
                    0
                } else {
                    1
                }
            })
            .collect();
        (Tile { codes, values, steps }, json!({ "realizations": k, "classify": s }), json!(s.step(&p)))
    } else if let Some(shard) = shards::Shard::parse(f)? {
        // rows (r0..r1) of the map: every cell of them, in the tiles of the whole run
        let s = f.classify_settings()?;
        if s.refine > 1 || png.is_some() {
            return Err(UsageError("--shard: not with --refine (its cells depend on the tiles) or --png".into()));
        }
        let (r0, r1) = shard.range(g.ny as usize);
        let rects: Vec<_> = mosaic::cli_tiles(&g, &s, tile_side)
            .into_iter()
            .filter_map(|t| {
                let lo = t.row0.max(r0 as u32);
                let hi = (t.row0 + t.rows).min(r1 as u32);
                (lo < hi).then(|| classify::TileRect { row0: lo, rows: hi - lo, ..t })
            })
            .collect();
        let whole = mosaic::mosaic(&p, &g, &s, &rects, threads)?;
        let cells = (r0 * g.nx as usize, r1 * g.nx as usize);
        let part = Tile {
            codes: whole.codes[cells.0..cells.1].to_vec(),
            values: whole.values[cells.0..cells.1].to_vec(),
            steps: whole.steps,
        };
        shard_of = Some(shard.json(cells.0, cells.1, (g.nx * g.ny) as usize));
        first_cell = cells.0;
        (part, json!(s), json!(s.step(&p)))
    } else {
        let s = f.classify_settings()?;
        (phase_diagram(&p, &g, &s, threads, tile_side)?, json!(s), json!(s.step(&p)))
    };
    if let Some(path) = &png {
        png_map::write(path, g.nx, g.ny, &tile.codes).map_err(|e| UsageError(format!("--png: {path}: {e}")))?;
    }
    let n = tile.codes.len() as f64;
    let count = |c: u8| tile.codes.iter().filter(|&&x| x == c).count();
    let out = json!({
        "nx": g.nx, "ny": g.ny,
        "codes": tile.codes,
        "values": tile.values,
        "confined_fraction": count(0) as f64 / n,
        "escaped_fraction": count(1) as f64 / n,
        "failed": count(2),
        "steps": tile.steps,
        "layout": "row-major, row 0 = the smallest R_int, cell centres",
        "axes": grid_axes(&g),
        "grid": g, "settings": settings, "integration": integration,
    });
    let mut out = contract::stamp(out, model, &p, &[], &[]);
    if let Some(s) = shard_of {
        out["shard"] = s;
        out = shards::seal(out);
    }
    let csv = figures_cmd::csv_wanted(f)?.then(|| figures_cmd::phase_diagram_csv(&g, &tile, first_cell));
    Ok((out, csv))
}

/// A map of initial conditions' axes: the cell centres of φ_int (columns) and R_int (rows).
pub fn grid_axes(g: &Grid) -> Value {
    json!({
        "phi_int": (0..g.nx).map(|i| g.phi(i)).collect::<Vec<f64>>(),
        "R_int": (0..g.ny).map(|j| g.r(j)).collect::<Vec<f64>>(),
    })
}

/// `rototaxis ensemble`: N noisy swimmers (ensemble.rs), their statistics as one JSON object.
fn cmd_ensemble(f: &Flags) -> Result<Value, UsageError> {
    let p = f.params()?;
    let ic = f.initial()?;
    let d = ensemble::EnsembleSettings::default();
    let cutoff = match f.string("cutoff").as_deref() {
        Some("none") => None,
        _ => Some(f.f64("cutoff", 50.0)?),
    };
    let s = ensemble::EnsembleSettings {
        model: f.model()?,
        n: f.uint("n", d.n as u64, schema::ensemble::N)? as u32,
        t_end: f.f64("t", d.t_end)?,
        samples: f.uint("samples", d.samples as u64, schema::ensemble::SAMPLES)? as u32,
        dt: f.f64("dt", d.dt)?,
        cutoff,
        spread_r: f.f64("ic-spread-r", 0.0)?,
        spread_phi: f.f64("ic-spread-phi", 0.0)?,
        bins: f.uint("bins", d.bins as u64, schema::ensemble::BINS)? as u32,
        cloud: f.uint("cloud", 0, schema::ensemble::CLOUD)? as u32,
    };
    let threads = f.uint("threads", 1, schema::run::THREADS)? as usize;
    // `--shard K/N`: only blocks of swimmers K of N, their sums for `merge`
    if let Some(shard) = shards::Shard::parse(f)? {
        let total = ensemble::block_count(&s) as usize;
        let (b0, b1) = shard.range(total);
        let blocks = ensemble::block_range(&p, &ic, &s, b0 as u32..b1 as u32, threads)?;
        let out = json!({
            "shard": shard.json(b0, b1, total),
            "blocks": blocks,
            "settings": s, "integration": s.step(&p, &ic), "initial": ic,
        });
        return Ok(shards::seal(contract::stamp(out, s.model, &p, &[], &[])));
    }
    let run = ensemble::run_blocks(&p, &ic, &s, threads)?;
    Ok(ensemble_json(&run, &s, &p, &ic))
}

/// What `rototaxis ensemble` prints for a finished run (and `merge` for its shards).
pub fn ensemble_json(
    run: &ensemble::EnsembleRun,
    s: &ensemble::EnsembleSettings,
    p: &Params,
    ic: &rototaxis_core::params::Initial,
) -> Value {
    let mut v = serde_json::to_value(run.stats()).unwrap_or(Value::Null);
    if let Value::Object(o) = &mut v {
        if s.cloud > 0 {
            o.insert("cloud".into(), json!(run.cloud()));
        }
        o.insert("settings".into(), json!(s));
        o.insert("integration".into(), json!(s.step(p, ic)));
        o.insert("initial".into(), json!(ic));
    }
    contract::stamp(v, s.model, p, &[], &[])
}

fn cmd_classify(f: &Flags) -> Result<Value, UsageError> {
    let p = f.params()?;
    let ic = f.initial()?;
    let s = f.classify_settings()?;
    let c = classify::classify(&p, &ic, &s, 0)?;
    let out = json!({
        "class": c.outcome.name(),
        "r_final": c.r_final,
        "t_escape": if c.outcome == classify::Outcome::Escaped { json!(c.value) } else { Value::Null },
        "t_failed": if c.outcome == classify::Outcome::Failed { json!(c.value) } else { Value::Null },
        "steps": c.steps,
        "settings": s, "integration": classify::cell_step(&p, &ic, &s), "initial": ic,
    });
    Ok(contract::stamp(out, s.model, &p, &[], &[]))
}

fn cmd_limit_cycles(f: &Flags, full: bool) -> Result<Value, UsageError> {
    let p = f.params()?;
    let st = limit_cycles::stability(&p)?;
    let solutions: Vec<Value> = st
        .iter()
        .map(|s| {
            let mut v = json!({
                "branch": s.circle.branch.name(), "R0": s.circle.r0, "omega0": s.circle.omega0,
                "delta": s.circle.delta, "b": s.circle.b,
                "lambda_star": s.lambda_star.map(|l| json!({"re": l.re, "im": l.im})),
                "stable": s.stable,
                "failure": s.failure,
                "residuals": limit_cycles::residuals(&p, &s.circle),
            });
            if full {
                v["eigenvalues"] = json!(s.eigenvalues);
                v["eigenvalues_numerical"] = json!(s.eigenvalues_numerical);
            }
            v
        })
        .collect();
    // the circles of the noise-free inertial model, eqs. (15)-(23)
    Ok(contract::stamp(json!({ "solutions": solutions }), ModelKind::Inertial, &p, &[], &contract::NOISE))
}

fn cmd_transition(f: &Flags) -> Result<Value, UsageError> {
    let p = f.params()?;
    let m_min = f.f64("m-min", 0.01)?;
    let m_max = f.f64("m-max", 1.0)?;
    let n = f.uint("n", 400, schema::limit_cycles::N)? as usize;
    let t = limit_cycles::transitions(&p, m_min, m_max, n)
        .map_err(|e| UsageError::from(rename_field(e, &[("m_min", "m-min"), ("m_max", "m-max")])))?;
    let list: Vec<Value> = t
        .iter()
        .map(|t| json!({"branch": t.branch.name(), "m": t.m, "direction": t.direction, "kind": t.kind}))
        .collect();
    let out = json!({
        "m_star": list,
        "b_pair_edges": limit_cycles::b_pair_edges(&p).map(|(a, b)| json!({"dies": a, "born": b})),
        // a search, not a list: n masses evenly spaced on [m_min, m_max], each sign change of
        // Re λ* or edge of the pair B± then bisected
        "axes": {"m": {"min": m_min, "max": m_max, "scan": n}},
        "settings": {"scan": n},
    });
    // the mass is scanned (`axes`), so the parameters are the others: --m is not used
    Ok(contract::stamp(out, ModelKind::Inertial, &p, &["m"], &contract::NOISE))
}

fn rename_field(
    mut e: rototaxis_core::FieldError,
    names: &[(&'static str, &'static str)],
) -> rototaxis_core::FieldError {
    if let Some((_, to)) = names.iter().find(|(from, _)| *from == e.field) {
        e.field = to;
    }
    e
}

fn cmd_overdamped(f: &Flags) -> Result<Value, UsageError> {
    let p = f.params()?;
    let ic = f.initial()?;
    let s = overdamped::summary(&p, &ic)?;
    let out = json!({
        "kappa0": s.kappa0, "r_star": s.r_star, "linear_frequency": s.linear_frequency,
        "alpha_int": s.alpha_int, "invariant": s.invariant, "delta_r_max": s.epicycle_amplitude,
        "initial": ic,
    });
    // closed forms of the noise-free overdamped model (eqs. 10-14): no integration
    Ok(contract::stamp(out, ModelKind::Overdamped, &p, &[], &contract::NOISE))
}

fn cmd_linear_accuracy(f: &Flags) -> Result<Value, UsageError> {
    let p = f.params()?;
    let dr = f.f64("dr0", 0.1)?;
    let da = f.f64("dalpha0", 0.1)?;
    let periods = f.f64("periods", 3.0)?;
    let a = overdamped::linear_accuracy(&p, dr, da, periods)?;
    let mut out = serde_json::to_value(a).unwrap_or(Value::Null);
    // the step adapts (DP5): the settings hold its tolerances, `integration` is null
    let mut settings = json!(overdamped::ACCURACY_INTEGRATION);
    settings["dr0"] = json!(dr);
    settings["dalpha0"] = json!(da);
    settings["periods"] = json!(periods);
    out["settings"] = settings;
    out["integration"] = Value::Null;
    Ok(contract::stamp(out, ModelKind::Overdamped, &p, &[], &contract::NOISE))
}

/// Cells per second on the Fig. 4 grid: m = 0.2, γ = 0.5, γ_R = 0.2, μ̃ = 1, 128×128, T = 200,
/// cut-off 100, single thread.
fn cmd_bench(f: &Flags) -> Result<Value, UsageError> {
    let p = Params { m: f.f64("m", 0.2)?, ..Params::default() };
    let n = f.uint("n", 128, schema::grid::NX)? as u32;
    let g = Grid { nx: n, ny: n, ..Grid::default() };
    let s = ClassifySettings {
        t_end: f.f64("t", 200.0)?,
        cutoff: f.f64("cutoff", 100.0)?,
        method: f.map_method()?,
        rtol: f.f64("rtol", classify::DEFAULT_RTOL)?,
        dt: Some(f.f64("dt", classify::DEFAULT_DT)?),
        early: f.early()?,
        refine: f.uint("refine", 1, schema::classify::REFINE)? as u32,
        ..ClassifySettings::default()
    };
    s.validate()?;
    // `--isa baseline`: no AVX2 (two f64 per register, as in WASM's simd128)
    let isa = f.string("isa").unwrap_or_else(|| "auto".into());
    match isa.as_str() {
        "auto" => classify::BASELINE_ONLY.store(false, std::sync::atomic::Ordering::Relaxed),
        "baseline" => classify::BASELINE_ONLY.store(true, std::sync::atomic::Ordering::Relaxed),
        v => return Err(UsageError(format!("--isa: '{v}' is not allowed: auto or baseline"))),
    }
    let start = Instant::now();
    let tile = phase_diagram(&p, &g, &s, 1, f.uint("tile", mosaic::tile_side(n).into(), schema::grid::TILE)? as u32)?;
    let secs = start.elapsed().as_secs_f64();
    let cells = tile.codes.len() as f64;
    eprintln!(
        "bench: native {:?} (rtol {}, dt {}), {}-cell batches, isa={isa}, {}x{} T={} cutoff={} early={:?} refine={}: {:.0} cells/s ({:.2} s, {:.1} M steps/s)",
        s.method, s.rtol, s.dt_for(&p), classify::LANES, n, n, s.t_end, s.cutoff, s.early, s.refine, cells / secs, secs, tile.steps as f64 / secs / 1e6
    );
    let out = json!({
        "cells_per_second": cells / secs, "seconds": secs, "cells": cells, "steps": tile.steps,
        "axes": grid_axes(&g), "grid": g, "settings": s, "integration": s.step(&p), "isa": isa,
    });
    Ok(contract::stamp(out, s.model, &p, &[], &[]))
}
