//! The data of the paper's figures that no other subcommand prints whole, and `--format csv`
//! for them all: `stability-curve` (Fig. 6), `accuracy-map` (Fig. 7) and `portrait` (Fig. 2).
//! Each computes what the page's view computes, with the same core functions and settings, so
//! a figure bundle's README can name the command line that regenerates each of its CSV files
//! byte for byte (the bundle test runs them).

use crate::args::{Flags, UsageError};
use crate::contract;
use crate::csv_out::{js_number, table};
use rototaxis_core::classify::{Grid, Outcome, Tile};
use rototaxis_core::limit_cycles;
use rototaxis_core::overdamped;
use rototaxis_core::params::{ModelKind, Params};
use rototaxis_core::schema;
use rototaxis_core::trajectory::{self, Series, SERIES_NAMES};
use serde_json::{json, Value};

/// `--format json|csv` (default json).
pub fn csv_wanted(f: &Flags) -> Result<bool, UsageError> {
    match f.string("format").as_deref() {
        None | Some("json") => Ok(false),
        Some("csv") => Ok(true),
        Some(v) => Err(UsageError(format!("--format: '{v}' is not allowed: json or csv"))),
    }
}

/// A trajectory's samples as the page's trajectory.csv holds them: a column per series.
pub fn trajectory_csv(series: &Series) -> String {
    let cols = series.columns();
    table(&SERIES_NAMES, (0..series.len()).map(|i| cols.iter().map(|c| js_number(c[i])).collect()))
}

/// A map of initial conditions as the page's phase-diagram.csv holds it: a row per cell,
/// row-major from the smallest R_int.
pub fn phase_diagram_csv(g: &Grid, tile: &Tile, first_cell: usize) -> String {
    let rows = tile.codes.iter().zip(&tile.values).enumerate().map(|(i, (&code, &value))| {
        let k = first_cell + i;
        let (col, row) = ((k % g.nx as usize) as u32, (k / g.nx as usize) as u32);
        let fate = Outcome::ALL.iter().find(|o| **o as u8 == code).map(|o| o.name()).unwrap_or("unknown");
        vec![js_number(g.phi(col)), js_number(g.r(row)), code.to_string(), fate.to_string(), js_number(value)]
    });
    table(&["phi_int", "R_int", "code", "fate", "value"], rows)
}

/// `rototaxis stability-curve`: Fig. 6 at the masses given, per mass every circular branch
/// with λ* (eq. 23) and R(T) of the simulation from the initial condition.
pub fn cmd_stability_curve(f: &Flags) -> Result<(Value, Option<String>), UsageError> {
    let p = f.params()?;
    let ic = f.initial()?;
    let model = f.model()?;
    let t_end = f.f64("t", 200.0)?;
    let masses = crate::planes_cmd::axis(f, "m", "n", (0.02, 1.0))?;
    // `--shard K/N`: only masses K of N, each row as in the whole sweep
    let shard = crate::shards::Shard::parse(f)?;
    let (from, to) = shard.map_or((0, masses.len()), |s| s.range(masses.len()));
    let mut json_rows = Vec::new();
    let mut csv_rows: Vec<Vec<String>> = Vec::new();
    for &m in &masses[from..to] {
        let pm = Params { m, ..p };
        let trajectory::FinalRadius { r_t, failure: r_failure, escaped } =
            trajectory::final_radius(&pm, &ic, model, t_end)?;
        let (circles, error) = match limit_cycles::stability(&pm) {
            Ok(list) => (list, None),
            Err(e) => (Vec::new(), Some(e.to_string())),
        };
        let failure = [
            error.as_ref().map(|e| format!("analysis failed: {e}")),
            r_failure.as_ref().map(|e| format!("R(T) failed: {e}")),
        ]
        .into_iter()
        .flatten()
        .collect::<Vec<_>>()
        .join("; ");
        csv_rows.extend(curve_csv_rows(m, r_t, escaped, &circles, &failure));
        json_rows.push(json!({ "m": m, "R_T": r_t, "escaped": escaped, "circles": circles, "error": error, "R_T_failure": r_failure }));
    }
    let csv = table(
        &[
            "m",
            "R_T",
            "escaped",
            "branch",
            "b",
            "omega0",
            "delta",
            "re_lambda_star",
            "im_lambda_star",
            "stable",
            "failure",
        ],
        csv_rows,
    );
    // R(T) adapts its step (DP5): no one fixed step, so `integration` is null as for a dopri5
    // trajectory; the settings name the method and its tolerances
    let out = json!({
        "rows": json_rows, "axes": {"m": masses},
        "settings": trajectory::final_radius_settings(model, t_end), "integration": Value::Null,
        "initial": ic,
    });
    let mut out = contract::stamp(out, model, &p, &["m"], &[]);
    if let Some(s) = shard {
        out["shard"] = s.json(from, to, masses.len());
        out = crate::shards::seal(out);
    }
    Ok((out, csv_wanted(f)?.then_some(csv)))
}

/// The stability.csv rows of one mass: one per circle, or one with the failure where none.
fn curve_csv_rows(
    m: f64,
    r_t: Option<f64>,
    escaped: bool,
    circles: &[limit_cycles::Stability],
    failure: &str,
) -> Vec<Vec<String>> {
    let base = vec![js_number(m), r_t.map(js_number).unwrap_or_default(), escaped.to_string()];
    let opt = |x: Option<f64>| x.map(js_number).unwrap_or_default();
    if circles.is_empty() {
        let mut row = base;
        row.extend(std::iter::repeat_n(String::new(), 7));
        row.push(failure.to_string());
        return vec![row];
    }
    circles
        .iter()
        .map(|c| {
            let mut row = base.clone();
            row.extend([
                serde_json::to_value(c.circle.branch)
                    .ok()
                    .and_then(|v| v.as_str().map(String::from))
                    .unwrap_or_default(),
                js_number(c.circle.b),
                js_number(c.circle.omega0),
                js_number(c.circle.delta),
                opt(c.lambda_star.map(|l| l.re)),
                opt(c.lambda_star.map(|l| l.im)),
                c.stable.map(|s| s.to_string()).unwrap_or_default(),
                failure.to_string(),
            ]);
            row
        })
        .collect()
}

/// `rototaxis accuracy-map`: Fig. 7 on an nx × ny grid of (δR0/R*, δα0/π) within ±box: per
/// cell Δ_R's deviation |Δ_R − 1| (code 0), or the time of a failure (code 2).
pub fn cmd_accuracy_map(f: &Flags) -> Result<(Value, Option<String>), UsageError> {
    let p = f.params()?;
    let half = f.f64("box", 0.1)?;
    schema::overdamped::ACCURACY_HALF_WIDTH.check(half)?;
    let nx = f.uint("nx", 64, schema::overdamped::ACCURACY_SIDE)? as usize;
    let ny = f.uint("ny", nx as u64, schema::overdamped::ACCURACY_SIDE)? as usize;
    let periods = f.f64("periods", 3.0)?;
    let bounds = (-half, half, -half, half);
    let mut settings = json!(overdamped::ACCURACY_INTEGRATION);
    settings["box"] = json!(half);
    settings["periods"] = json!(periods);
    let tile = overdamped::accuracy_tile(&p, bounds, nx, ny, (0, 0, nx, ny), periods)?;
    let rows = (0..nx * ny).map(|k| {
        vec![
            js_number(tile.xs[k % nx]),
            js_number(tile.ys[k / nx]),
            tile.codes[k].to_string(),
            js_number(tile.values[k]),
        ]
    });
    let csv = table(&["dR0_over_Rstar", "dalpha0_over_pi", "code", "value"], rows);
    let out = json!({
        "nx": nx, "ny": ny,
        "layout": "row-major, row 0 = smallest dalpha0, cell centres",
        "codes": tile.codes, "values": tile.values,
        "axes": {"dR0_over_Rstar": tile.xs, "dalpha0_over_pi": tile.ys},
        // the step adapts (DP5): the settings hold its tolerances, `integration` is null
        "settings": settings,
        "integration": Value::Null,
    });
    let out = contract::stamp(out, ModelKind::Overdamped, &p, &[], &contract::NOISE);
    Ok((out, csv_wanted(f)?.then_some(csv)))
}

/// `rototaxis portrait`: Fig. 2, the overdamped R–α plane on an nr × na grid sized around the
/// initial condition: per cell the invariant I (eq. 12) and the flow (Ṙ, α̇) of eqs. (10)–(11).
pub fn cmd_portrait(f: &Flags) -> Result<(Value, Option<String>), UsageError> {
    let p = f.params()?;
    let ic = f.initial()?;
    let nr = f.uint("nr", 140, schema::overdamped::PORTRAIT_SIDE)? as usize;
    let na = f.uint("na", 180, schema::overdamped::PORTRAIT_SIDE)? as usize;
    let pt = overdamped::portrait(&p, &ic, nr, na)?;
    let rows = (0..nr * na).map(|k| {
        let (i, j) = (k / na, k % na);
        let g = &pt.grid[3 * k..3 * k + 3];
        vec![
            js_number(pt.r_centres[i]),
            js_number(pt.alpha_centres[j]),
            js_number(g[0]),
            js_number(g[1]),
            js_number(g[2]),
        ]
    });
    let csv = table(&["R", "alpha", "invariant", "R_dot", "alpha_dot"], rows);
    let out = json!({
        "nr": nr, "na": na, "r_max": pt.r_max, "r_star": pt.r_star,
        "fixed_point_invariant": pt.fixed_point_invariant, "level": pt.level,
        "axes": {"alpha": pt.alpha_centres, "R": pt.r_centres}, "grid": pt.grid,
        "layout": "[invariant, R_dot, alpha_dot] per cell, row-major, row 0 = smallest R",
        "initial": ic,
    });
    // the closed forms of eqs. (10)-(12), no integration
    let out = contract::stamp(out, ModelKind::Overdamped, &p, &[], &contract::NOISE);
    Ok((out, csv_wanted(f)?.then_some(csv)))
}
