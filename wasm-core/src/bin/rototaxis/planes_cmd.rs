//! `rototaxis stability-map` and `fraction-map`: the parameter planes.

use crate::args::{Flags, UsageError};
use crate::contract;
use crate::shards::Shard;
use rototaxis_core::classify::{ClassifySettings, Grid};
use rototaxis_core::params::{ModelKind, Params};
use rototaxis_core::planes::{self, PlaneAxes, PlaneY};
use rototaxis_core::schema;
use serde_json::{json, Value};

/// The values of one axis: `--NAME-list a,b,…`, or `--NAME-min A --NAME-max B` with `count`
/// values evenly spaced, both ends included (as the page's plane: PlaneAxes).
pub fn axis(f: &Flags, name: &str, count_flag: &str, default: (f64, f64)) -> Result<Vec<f64>, UsageError> {
    if let Some(list) = f.string(&format!("{name}-list")) {
        let values: Result<Vec<f64>, _> = list.split(',').map(|v| v.trim().parse::<f64>()).collect();
        return match values {
            Ok(v) if schema::planes::NX.contains(v.len() as u64) && v.iter().all(|x| x.is_finite() && *x > 0.0) => {
                Ok(v)
            }
            _ => Err(UsageError(format!(
                "--{name}-list: '{list}' is not allowed: {} positive numbers, comma-separated",
                schema::planes::NX.max
            ))),
        };
    }
    let lo = f.f64(&format!("{name}-min"), default.0)?;
    let hi = f.f64(&format!("{name}-max"), default.1)?;
    let n = f.uint(count_flag, 32, schema::planes::NX)? as u32;
    let a = PlaneAxes {
        m_min: lo,
        m_max: hi,
        nx: n,
        y: PlaneY::GammaR,
        y_min: 1.0,
        y_max: 1.0,
        ny: 1,
        v0_follows_gamma: false,
    };
    a.validate().map_err(|e| {
        UsageError(format!(
            "--{name}-{}: {} is not allowed: {}",
            if e.field == "m_min" { "min" } else { "max" },
            e.value,
            e.allowed
        ))
    })?;
    Ok((0..n).map(|i| a.m(i)).collect())
}

/// The plane's vertical parameter: γ_R (`--gr-…`) unless `--g-min`, `--g-max` or `--g-list` is
/// given, then γ (with v0 = 1/γ in paper units, unless --v0 is given).
fn vertical(f: &Flags) -> Result<(PlaneY, Vec<f64>), UsageError> {
    let gamma = ["g-min", "g-max", "g-list"].iter().any(|k| f.has(k));
    if gamma {
        Ok((PlaneY::Gamma, axis(f, "g", "ny", (0.1, 1.0))?))
    } else {
        Ok((PlaneY::GammaR, axis(f, "gr", "ny", (0.05, 1.0))?))
    }
}

fn point(base: &Params, y: PlaneY, v0_follows: bool, m: f64, v: f64) -> Params {
    match y {
        PlaneY::GammaR => Params { m, gamma_r: v, ..*base },
        PlaneY::Gamma => Params { m, gamma: v, v0: if v0_follows { 1.0 / v } else { base.v0 }, ..*base },
    }
}

/// The parameters a plane scans: m and its vertical one (and v0 where it follows γ).
fn swept(y: PlaneY, v0_follows: bool) -> Vec<&'static str> {
    let mut keys = vec!["m", y_key(y)];
    if y == PlaneY::Gamma && v0_follows {
        keys.push("v0");
    }
    keys
}

fn y_key(y: PlaneY) -> &'static str {
    match y {
        PlaneY::GammaR => "gamma_r",
        PlaneY::Gamma => "gamma",
    }
}

pub fn cmd_stability_map(f: &Flags) -> Result<Value, UsageError> {
    let base = f.params()?;
    let v0_follows = !f.has("v0");
    let ms = axis(f, "m", "nx", (0.02, 1.0))?;
    let (y, ys) = vertical(f)?;
    // `--shard K/N`: only points K of N (row-major), each as in the whole plane
    let shard = Shard::parse(f)?;
    let total = ms.len() * ys.len();
    let (from, to) = shard.map_or((0, total), |s| s.range(total));
    let mut codes = Vec::with_capacity(to - from);
    for k in from..to {
        let (i, m, v) = (k % ms.len(), ms[k % ms.len()], ys[k / ms.len()]);
        let p = point(&base, y, v0_follows, m, v);
        p.validate()?;
        // the point's interval of m: half the gaps to its neighbours (the list may be uneven)
        let gap = |j: Option<&f64>| j.map_or(0.0, |&n| (n - m).abs());
        let spacing = gap(ms.get(i + 1)).max(gap(i.checked_sub(1).and_then(|k| ms.get(k))));
        codes.push(planes::stability_code(&p) | planes::stable_birth_bit(&p, spacing));
    }
    let out = json!({
        "axes": {"m": ms, y_key(y): ys}, "codes": codes,
        "bits": {"A_stable": planes::A_STABLE, "B_minus_stable": planes::B_MINUS_STABLE, "B_plus_stable": planes::B_PLUS_STABLE, "B_exist": planes::B_EXIST, "stable_birth": planes::STABLE_BIRTH},
        "layout": "row-major, row 0 = the smallest of the vertical axis",
    });
    let mut out = contract::stamp(out, ModelKind::Inertial, &base, &swept(y, v0_follows), &contract::NOISE);
    if let Some(s) = shard {
        out["shard"] = s.json(from, to, total);
        out = crate::shards::seal(out);
    }
    Ok(out)
}

pub fn cmd_fraction_map(f: &Flags) -> Result<Value, UsageError> {
    use rayon::prelude::*;
    let base = f.params()?;
    let v0_follows = !f.has("v0");
    let ms = axis(f, "m", "nx", (0.02, 1.0))?;
    let (y, ys) = vertical(f)?;
    let n = f.uint("ic-n", 32, schema::grid::NX)? as u32;
    let d = Grid::default();
    let grid = Grid {
        nx: n,
        ny: n,
        phi_min: f.f64("phi-min", d.phi_min)?,
        phi_max: f.f64("phi-max", d.phi_max)?,
        r_min: f.f64("r-min", d.r_min)?,
        r_max: f.f64("r-max", d.r_max)?,
        theta0: f.f64("theta0", d.theta0)?,
        init_velocity: f.init_velocity()?,
    };
    grid.validate()?;
    let settings: ClassifySettings = f.classify_settings()?;
    let threads = f.uint("threads", 1, schema::run::THREADS)? as usize;
    let shard = Shard::parse(f)?;
    let total = ms.len() * ys.len();
    let (from, to) = shard.map_or((0, total), |s| s.range(total));
    let points: Vec<Params> =
        (from..to).map(|k| point(&base, y, v0_follows, ms[k % ms.len()], ys[k / ms.len()])).collect();
    for p in &points {
        p.validate()?;
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| UsageError(format!("--threads: {e}")))?;
    let results: Result<Vec<(f64, u64)>, _> =
        pool.install(|| points.par_iter().map(|p| planes::confined_fraction(p, &grid, &settings)).collect());
    let results = results?;
    let out = json!({
        "axes": {"m": ms, y_key(y): ys},
        "confined_fraction": results.iter().map(|r| r.0).collect::<Vec<f64>>(),
        "steps": results.iter().map(|r| r.1).sum::<u64>(),
        "layout": "row-major, row 0 = the smallest of the vertical axis",
        "grid": grid, "settings": settings,
        // the step depends on the point (its stability limit): one per point, in the layout
        "integration": points.iter().map(|p| settings.step(p)).collect::<Vec<_>>(),
    });
    let mut out = contract::stamp(out, settings.model, &base, &swept(y, v0_follows), &[]);
    if let Some(s) = shard {
        out["shard"] = s.json(from, to, total);
        out = crate::shards::seal(out);
    }
    Ok(out)
}
