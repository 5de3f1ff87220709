//! `rototaxis fit`: the model fitted to a measured track (src/fit, docs/fit.md). A bad file, an
//! unidentifiable set of free parameters or too few samples exit 2 with one line; a fit that did
//! not converge prints its JSON all the same and exits 1 (`failure`).

use crate::args::{Flags, UsageError};
use crate::contract;
use rototaxis_core::fit::free::parse_list;
use rototaxis_core::fit::outcome::outcome;
use rototaxis_core::fit::track::{parse_csv, Track};
use rototaxis_core::fit::{fit, nearest_convention, FitError, FitSpec, ModelFit};
use rototaxis_core::params::{ModelKind, Params};
use rototaxis_core::schema::fit::{STARTS, WINDOWS};
use serde_json::{json, Map, Value};

/// The models `--model` names: inertial, overdamped or both.
fn models(f: &Flags) -> Result<Vec<ModelKind>, UsageError> {
    match f.string("model").as_deref() {
        None | Some("inertial") => Ok(vec![ModelKind::Inertial]),
        Some("overdamped") => Ok(vec![ModelKind::Overdamped]),
        Some("both") => Ok(vec![ModelKind::Inertial, ModelKind::Overdamped]),
        Some(v) => Err(UsageError(format!("--model: '{v}' is not allowed: one of inertial, overdamped, both"))),
    }
}

fn read_track(f: &Flags) -> Result<(String, Track), UsageError> {
    let path = f.string("data").ok_or_else(|| {
        UsageError("--data: missing: the track's CSV file (columns t, x, y and optionally phi)".into())
    })?;
    let text = std::fs::read_to_string(&path).map_err(|e| UsageError(format!("--data: cannot read '{path}': {e}")))?;
    let track = parse_csv(&text).map_err(|e| UsageError(format!("{path}: {e}")))?;
    Ok((path, track))
}

/// `rototaxis fit`.
pub fn cmd_fit(f: &Flags) -> Result<Value, UsageError> {
    let (path, track) = read_track(f)?;
    let free_list = f
        .string("free")
        .ok_or_else(|| UsageError("--free: missing: the parameters to fit, for example m,gamma_r,v0".into()))?;
    let free = parse_list(&free_list).map_err(|e| UsageError(format!("--free: {e}")))?;
    let kinds = models(f)?;
    let base = f.params()?;
    let windows = f.has("windows").then(|| f.uint("windows", 0, WINDOWS)).transpose()?.map(|w| w as usize);
    let starts = f.uint("starts", 3, STARTS)? as usize;
    let mut fits = Vec::new();
    for model in &kinds {
        let spec = FitSpec { model: *model, free: free.clone(), base, windows, starts };
        let fitted = fit(&track, &spec).map_err(|e| match e {
            FitError::Unidentifiable(m) => UsageError(format!("--free: {m}")),
            FitError::TooFewSamples(m) => UsageError(format!("{path}: {m}")),
            FitError::NotIntegrable(m) => UsageError(format!(
                "{m}: give first guesses nearer the track with the parameter flags (--m, --gamma-r, …)"
            )),
        })?;
        fits.push(fitted);
    }
    let results: Vec<Value> = fits.iter().map(|m| model_json(m, &track)).collect();
    let best = preferred(&fits, |m| m.bic);
    let mut out = json!({
        "fits": results,
        "preferred": { "bic": fits[best].model, "aic": fits[preferred(&fits, |m| m.aic)].model },
        "data": { "file": path, "samples": track.len(), "phi": track.phi.is_some(), "ignored_columns": track.ignored },
        "settings": { "free": free.iter().map(|f| f.name()).collect::<Vec<_>>(), "windows": windows, "starts": starts,
                      "models": kinds },
    });
    let failed: Vec<&str> = fits.iter().filter(|m| !m.converged).map(|m| m.model.name()).collect();
    out["failure"] = if failed.is_empty() {
        Value::Null
    } else {
        json!(format!(
            "the {} fit did not converge ({}); try more --starts or a better first guess",
            failed.join(" and "),
            fits.iter().map(|m| m.termination.as_str()).collect::<Vec<_>>().join(", ")
        ))
    };
    let also: Vec<&'static str> = contract::NOISE.to_vec();
    Ok(contract::stamp(out, fits[best].model, &fits[best].params, &[], &also))
}

/// The index of the fit with the least criterion.
fn preferred(fits: &[ModelFit], criterion: impl Fn(&ModelFit) -> f64) -> usize {
    (0..fits.len()).min_by(|&a, &b| criterion(&fits[a]).total_cmp(&criterion(&fits[b]))).unwrap_or(0)
}

/// One model's fit as JSON: every quantity keyed by its JSON name.
fn model_json(m: &ModelFit, track: &Track) -> Value {
    let names: Vec<&str> = m.free.iter().map(|f| f.name()).collect();
    let keyed = |values: &[f64]| -> Map<String, Value> {
        names.iter().zip(values).map(|(n, v)| (n.to_string(), json!(v))).collect()
    };
    let correlation: Map<String, Value> =
        names.iter().zip(&m.correlation).map(|(n, row)| (n.to_string(), Value::Object(keyed(row)))).collect();
    let state_names: &[&str] = match m.model {
        ModelKind::Inertial => &["x", "y", "vx", "vy", "phi", "phi_dot"],
        ModelKind::Overdamped => &["x", "y", "phi"],
    };
    let state = |v: &[f64]| -> Map<String, Value> {
        state_names.iter().zip(v).map(|(n, v)| (n.to_string(), json!(v))).collect()
    };
    let fate = outcome(m.model, &m.params, &m.initial);
    let column = |c: usize, of: &[[f64; 3]]| {
        of.iter().map(|r| if r[c].is_finite() { json!(r[c]) } else { Value::Null }).collect::<Vec<_>>()
    };
    json!({
        "model": m.model,
        "estimates": keyed(&m.estimates),
        "standard_errors": keyed(&m.standard_errors),
        "correlation": correlation,
        "sigma": m.sigma,
        "sigma_phi": m.sigma_phi,
        "log_likelihood": m.log_likelihood,
        "aic": m.aic,
        "bic": m.bic,
        "fitted_quantities": m.fitted_quantities,
        "converged": m.converged,
        "termination": m.termination,
        "iterations": m.evaluations,
        "windows": m.windows,
        "continuity": m.continuity,
        "initial_state": state(&m.initial),
        "initial_state_errors": state(&m.initial_se),
        "params": m.params,
        "residuals": { "t": track.t, "x": column(0, &m.residuals), "y": column(1, &m.residuals), "phi": column(2, &m.residuals) },
        "fitted": { "t": track.t, "x": column(0, &m.fitted), "y": column(1, &m.fitted), "phi": column(2, &m.fitted) },
        "outcome": fate,
        "page_link": page_link(m, track),
        // the link starts from a convention: how far its velocity is from the fitted one
        "page_link_initial_velocity": (m.model == ModelKind::Inertial).then(|| {
            let (iv, gap) = nearest_convention(&m.params, &m.initial);
            json!({ "convention": iv.name(), "difference": gap })
        }),
    })
}

/// A number for a link: ten significant digits, far more than any fit's error, as short as
/// they allow (1.5e-11, not 0.000000000015).
fn link_number(v: f64) -> String {
    let rounded: f64 = format!("{v:.9e}").parse().unwrap_or(v);
    let plain = format!("{rounded}");
    let sci = format!("{rounded:e}");
    if sci.len() < plain.len() {
        sci
    } else {
        plain
    }
}

/// The explorer's link that opens the fit: the fitted parameters in explicit units, the fitted
/// initial position and heading, and of the initial-velocity conventions the one nearest the
/// fitted velocity (docs/fit.md says how near).
pub fn page_link(m: &ModelFit, track: &Track) -> String {
    let p: &Params = &m.params;
    let s = &m.initial;
    let (x, y) = (s[0], s[1]);
    let phi = if m.model == ModelKind::Inertial { s[4] } else { s[2] };
    let duration = (track.t[track.len() - 1] - track.t[0]).max(10.0).ceil();
    let n = link_number;
    let mut q = format!(
        "?v=1&model={}&pu=0&m={}&g={}&gr={}&mu={}&v0={}&w={}&l={}&M={}&R0={}&th0={}&ph0={}&T={}",
        m.model.name(),
        n(p.m),
        n(p.gamma),
        n(p.gamma_r),
        n(p.mu),
        n(p.v0),
        n(p.omega),
        n(p.l),
        n(p.torque_m),
        n(x.hypot(y)),
        n(libm::atan2(y, x)),
        n(phi - std::f64::consts::TAU * (phi / std::f64::consts::TAU).round()),
        duration
    );
    if m.model == ModelKind::Inertial {
        q.push_str(&format!("&iv={}", nearest_convention(p, s).0.name()));
    }
    q.push_str("#frames");
    q
}
