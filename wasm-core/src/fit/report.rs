//! A fit's report: the fits of one or more models to one track as the JSON that the CLI prints
//! and the page reads (docs/fit.md, "The output"), the model the criteria prefer, and the page
//! link that opens each fit.

use serde::Deserialize;
use serde_json::{json, Map, Value};

use super::free::{self, Free};
use super::outcome::outcome;
use super::track::Track;
use super::{fit_with_progress, kalman, nearest_convention, FitError, FitSpec, ModelFit};
use crate::params::{ModelKind, Params};

/// What to fit, as the page sends it: `{"models": ["inertial"], "free": ["m", "gamma_r"],
/// "params": {...}, "windows": null, "starts": 3}`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Request {
    pub models: Vec<ModelKind>,
    pub free: Vec<String>,
    /// every parameter: the fixed ones' values and the free ones' first guess
    pub params: Params,
    #[serde(default)]
    pub windows: Option<usize>,
    #[serde(default = "default_starts")]
    pub starts: usize,
    /// also estimate the process noise D_t, D_r of the inertial fit (kalman.rs)
    #[serde(default)]
    pub process_noise: bool,
}

fn default_starts() -> usize {
    3
}

/// The fits of `request`'s models to `track` (`file` names it in the report), with each
/// stage reported to `progress` as it begins. Returns the report and the preferred fit (least
/// BIC).
pub fn report(
    track: &Track,
    request: &Request,
    file: &str,
    progress: &mut dyn FnMut(&str),
) -> Result<(Value, ModelFit), FitError> {
    let free = free::parse_list(&request.free.join(",")).map_err(FitError::Unidentifiable)?;
    let free_names: Vec<&str> = free.iter().map(|f: &Free| f.name()).collect();
    let mut fits = Vec::new();
    for model in &request.models {
        let spec = FitSpec {
            model: *model,
            free: free.clone(),
            base: request.params,
            windows: request.windows,
            starts: request.starts,
        };
        let name = model.name();
        fits.push(fit_with_progress(track, &spec, &mut |stage| progress(&format!("{name}: {stage}")))?);
    }
    if fits.is_empty() {
        return Err(FitError::Unidentifiable("no model to fit: name inertial, overdamped or both".into()));
    }
    let best = preferred(&fits, |m| m.bic);
    let mut results: Vec<Value> = fits.iter().map(|m| model_json(m, track)).collect();
    if request.process_noise {
        for (m, out) in fits.iter().zip(results.iter_mut()).filter(|(m, _)| m.model == ModelKind::Inertial) {
            progress("inertial: the process noise (Kalman filter)");
            out["process_noise"] = process_noise_json(m, track);
        }
    }
    let mut out = json!({
        "fits": results,
        "preferred": { "bic": fits[best].model, "aic": fits[preferred(&fits, |m| m.aic)].model },
        "data": { "file": file, "samples": track.len(), "phi": track.phi.is_some(), "ignored_columns": track.ignored },
        "settings": { "free": free_names, "windows": request.windows, "starts": request.starts, "models": request.models },
    });
    // a model that does not follow the track, beside one that converged, is the wrong model
    // for it (what `--model both` asks), not a failure
    let any_converged = fits.iter().any(|m| m.converged);
    let failed: Vec<String> = fits
        .iter()
        .filter(|m| {
            let wrong_model = any_converged && m.termination == "Misfit";
            !m.converged && !wrong_model
        })
        .map(|m| format!("the {} fit did not converge: {}", m.model.name(), super::why_not(m)))
        .collect();
    out["failure"] = if failed.is_empty() { Value::Null } else { json!(failed.join("; ")) };
    Ok((out, fits.swap_remove(best)))
}

/// The process noise of an inertial fit (kalman.rs): D_t, D_r, σ (σ_φ) and the free
/// parameters fitted again with them, each with its standard error; null where the filter
/// could not run.
fn process_noise_json(m: &ModelFit, track: &Track) -> Value {
    let mut p0 = nalgebra::Matrix6::zeros();
    // the filter starts unsure of the fitted state: σ in position, 0.1 in velocity and angle
    for (i, v) in [m.sigma, m.sigma, 0.1, 0.1, 0.1, 0.1].iter().enumerate() {
        p0[(i, i)] = v * v;
    }
    let Some(n) = kalman::fit_process_noise(track, &m.params, &m.free, &m.initial, &p0, m.sigma, (1e-3, 1e-3)) else {
        return Value::Null;
    };
    let names: Vec<&str> = m.free.iter().map(|f| f.name()).collect();
    let keyed = |values: &[f64]| -> Map<String, Value> {
        names.iter().zip(values).map(|(k, v)| (k.to_string(), json!(v))).collect()
    };
    json!({
        "noise_t": n.noise_t, "noise_r": n.noise_r, "sigma": n.sigma, "sigma_phi": n.sigma_phi,
        "standard_errors": { "noise_t": n.standard_errors[0], "noise_r": n.standard_errors[1], "sigma": n.standard_errors[2],
                             "sigma_phi": n.standard_errors.get(3) },
        "estimates": keyed(&n.estimates), "estimate_errors": keyed(&n.estimate_errors),
        "log_likelihood": n.log_likelihood, "evaluations": n.evaluations, "converged": n.converged,
    })
}

/// The index of the fit with the least criterion.
fn preferred(fits: &[ModelFit], criterion: impl Fn(&ModelFit) -> f64) -> usize {
    (0..fits.len()).min_by(|&a, &b| criterion(&fits[a]).total_cmp(&criterion(&fits[b]))).unwrap_or(0)
}

/// One model's fit as JSON: every quantity keyed by its JSON name.
pub fn model_json(m: &ModelFit, track: &Track) -> Value {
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
        "noise_from_differences": { "positions": m.data_noise.0, "phi": m.data_noise.1 },
        "follows_track": m.follows,
        "at_range_edge": m.at_range_edge.map(|f| f.name()),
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
        n(libm::hypot(x, y)),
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
