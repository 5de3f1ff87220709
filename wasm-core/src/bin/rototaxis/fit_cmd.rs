//! `rototaxis fit`: the model fitted to a measured track (src/fit, docs/fit.md). A bad file, an
//! unidentifiable set of free parameters or too few samples exit 2 with one line; a fit that did
//! not converge prints its JSON all the same and exits 1 (`failure`).

use crate::args::{Flags, UsageError};
use crate::contract;
use rototaxis_core::fit::free::parse_list;
use rototaxis_core::fit::report::{report, Request};
use rototaxis_core::fit::track::{parse_csv, Track};
use rototaxis_core::fit::FitError;
use rototaxis_core::params::ModelKind;
use rototaxis_core::schema::fit::{STARTS, WINDOWS};
use serde_json::Value;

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
    let process_noise = match f.string("process-noise").as_deref() {
        None | Some("off") => false,
        Some("on") => true,
        Some(v) => return Err(UsageError(format!("--process-noise: '{v}' is not allowed: on or off"))),
    };
    let free = free.iter().map(|f| f.name().to_string()).collect();
    let request = Request { models: kinds, free, params: base, windows, starts, process_noise };
    let (out, best) = report(&track, &request, &path, &mut |_| {}).map_err(|e| match e {
        FitError::Unidentifiable(m) => UsageError(format!("--free: {m}")),
        FitError::TooFewSamples(m) => UsageError(format!("{path}: {m}")),
        FitError::NotIntegrable(m) => {
            UsageError(format!("{m}: give first guesses nearer the track with the parameter flags (--m, --gamma-r, …)"))
        }
    })?;
    Ok(contract::stamp(out, best.model, &best.params, &[], &contract::NOISE))
}
