//! What every run's JSON names, under the same keys in every subcommand (docs/cli.md, "The
//! contract a script can rely on"):
//!
//! - `model`: the equations run, `inertial` (eqs. 1–2) or `overdamped` (eqs. 5–6);
//! - `params`: the parameters as run, without the ones a sweep scans (those are its `axes`);
//! - `unused`: the names in `params` that this run does not read (γ in the overdamped model,
//!   the seed of a noise-free run), so that a script never takes them for inputs;
//! - `engine`: the core's version;
//! - `initial`: the initial condition (r0, θ0, φ0 and its velocity convention), where the run has
//!   one;
//! - `settings` and `integration`: the run's settings (T, the cut-off, the method, rtol, …) and
//!   the step taken, where it integrates;
//! - `axes`: for a sweep, the values of each scanned quantity, in the order of its layout.
//!
//! `KEYS` lists which of them each subcommand prints; tests/cli.rs checks every subcommand's JSON
//! against it, and `npm run docs` writes it into docs/cli.md.

use rototaxis_core::params::{ModelKind, Params};
use rototaxis_core::ENGINE_VERSION;
use serde_json::{json, Value};

/// The keys of every run.
pub const ALWAYS: [&str; 4] = ["model", "params", "unused", "engine"];

/// Per subcommand, the keys it prints beside `ALWAYS` (`merge` prints the keys of the run it
/// joins; `schema` is not a run and prints `engine` only).
pub const KEYS: &[(&str, &[&str])] = &[
    ("trajectory", &["initial", "settings", "integration"]),
    ("phase-diagram", &["settings", "integration", "axes"]),
    ("classify", &["initial", "settings", "integration"]),
    ("ensemble", &["initial", "settings", "integration"]),
    ("limit-cycles", &[]),
    ("stability", &[]),
    ("transition", &["settings", "axes"]),
    ("stability-curve", &["initial", "settings", "integration", "axes"]),
    ("stability-map", &["axes"]),
    ("fraction-map", &["settings", "integration", "axes"]),
    ("overdamped", &["initial"]),
    ("linear-accuracy", &["settings", "integration"]),
    ("accuracy-map", &["settings", "integration", "axes"]),
    ("portrait", &["initial", "axes"]),
    ("bench", &["settings", "integration", "axes"]),
    ("fit", &["settings"]),
];

/// `out` (a JSON object) with `model`, `params` (less the `swept` ones), `unused` and `engine`.
/// The parameters a run never reads are named in `unused`: γ in the overdamped model (which sees
/// only κ0 and v0, docs/physics.md), the seed where there is no noise, and `also`.
pub fn stamp(mut out: Value, model: ModelKind, p: &Params, swept: &[&str], also: &[&'static str]) -> Value {
    let mut params = serde_json::to_value(p).unwrap_or(Value::Null);
    if let Some(o) = params.as_object_mut() {
        for key in swept {
            o.remove(*key);
        }
    }
    let mut unused: Vec<&'static str> = Vec::new();
    if model == ModelKind::Overdamped {
        unused.push("gamma");
    }
    if !p.has_noise() {
        unused.push("seed");
    }
    for key in also {
        if !unused.contains(key) {
            unused.push(key);
        }
    }
    unused.retain(|k| !swept.contains(k));
    if let Some(o) = out.as_object_mut() {
        o.insert("model".into(), json!(model));
        o.insert("params".into(), params);
        o.insert("unused".into(), json!(unused));
        o.insert("engine".into(), json!(ENGINE_VERSION));
    }
    out
}

/// The noise of a run that is noise-free by construction (the limit cycles, the overdamped
/// invariant): its noise parameters are not read.
pub const NOISE: [&str; 3] = ["noise_t", "noise_r", "seed"];
