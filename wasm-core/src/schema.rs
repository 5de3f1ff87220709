//! The allowed range of every input field, defined once. Validation uses these ranges; the CLI
//! prints them (`rototaxis schema`), the WASM API exports them (`schema()`), and the page's field
//! table takes its ranges from them (web/src/shared/core-schema.generated.ts, which a test
//! compares with `rototaxis schema`).

use crate::params::{check_range, FieldError};
use serde::Serialize;
use serde_json::{json, Map, Value};

/// A closed or half-open interval [min, max] or (min, max] of finite numbers.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Range {
    pub field: &'static str,
    pub min: f64,
    pub max: f64,
    pub open_min: bool,
    /// how an error states it; begins with `describe(min, max, open_min)` (tested)
    pub allowed: &'static str,
}

impl Range {
    pub fn check(&self, value: f64) -> Result<(), FieldError> {
        check_range(self.field, value, self.min, self.max, self.open_min, self.allowed)
    }

    /// "a finite number in (0, 1000]"
    pub fn describe(&self) -> String {
        let lo = if self.open_min { '(' } else { '[' };
        format!("a finite number in {lo}{}, {}]", bound(self.min), bound(self.max))
    }
}

fn bound(v: f64) -> String {
    if v.abs() >= 1e5 || (v != 0.0 && v.abs() < 1e-3) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

const fn closed(field: &'static str, min: f64, max: f64, allowed: &'static str) -> Range {
    Range { field, min, max, open_min: false, allowed }
}

const fn open_min(field: &'static str, min: f64, max: f64, allowed: &'static str) -> Range {
    Range { field, min, max, open_min: true, allowed }
}

/// Largest magnitude accepted for any parameter: keeps every product in the equations finite.
pub const PARAM_MAX: f64 = 1e3;
/// Largest R_int, and largest |θ_int|, |φ_int|.
pub const R_MAX: f64 = 1e4;
pub const ANGLE_MAX: f64 = 1e4;
/// Longest run.
pub const T_MAX: f64 = 1e7;

/// `Params`: eqs. (1)-(4).
pub mod params {
    use super::*;
    const POS: &str = "a finite number in (0, 1000]";
    const SYM: &str = "a finite number in [-1000, 1000]";
    const NONNEG: &str = "a finite number in [0, 1000]";
    pub const M: Range = open_min("m", 0.0, PARAM_MAX, POS);
    pub const MU: Range = closed("mu", -1.0, 1.0, "a finite number in [-1, 1]");
    pub const L: Range = open_min("l", 0.0, PARAM_MAX, POS);
    pub const GAMMA: Range = open_min("gamma", 0.0, PARAM_MAX, POS);
    pub const GAMMA_R: Range = open_min("gamma_r", 0.0, PARAM_MAX, POS);
    pub const V0: Range = closed("v0", 0.0, PARAM_MAX, NONNEG);
    pub const OMEGA: Range = closed("omega", -PARAM_MAX, PARAM_MAX, SYM);
    pub const TORQUE_M: Range = closed("torque_m", -PARAM_MAX, PARAM_MAX, SYM);
    pub const NOISE_T: Range = closed("noise_t", 0.0, PARAM_MAX, NONNEG);
    pub const NOISE_R: Range = closed("noise_r", 0.0, PARAM_MAX, NONNEG);
    pub const ALL: [Range; 10] = [M, MU, L, GAMMA, GAMMA_R, V0, OMEGA, TORQUE_M, NOISE_T, NOISE_R];
}

/// `Initial`: (R_int, θ_int, φ_int).
pub mod initial {
    use super::*;
    pub const R0: Range = closed("r0", 0.0, R_MAX, "a finite number in [0, 10000]");
    pub const THETA0: Range = closed("theta0", -ANGLE_MAX, ANGLE_MAX, "a finite number in [-10000, 10000]");
    pub const PHI0: Range = closed("phi0", -ANGLE_MAX, ANGLE_MAX, "a finite number in [-10000, 10000]");
    pub const ALL: [Range; 3] = [R0, THETA0, PHI0];
}

/// `ClassifySettings`: how a phase-diagram cell is classified.
pub mod classify {
    use super::*;
    pub const T: Range = open_min("t", 0.0, T_MAX, "a finite number in (0, 1e7]");
    pub const CUTOFF: Range = open_min("cutoff", 0.0, 1e6, "a finite number in (0, 1e6]");
    pub const DT: Range = closed("dt", 1e-7, 1.0, "a finite number in [1e-7, 1]");
    pub const RTOL: Range = closed("rtol", 1e-12, 1e-2, "a finite number in [1e-12, 0.01]");
    pub const ALL: [Range; 4] = [T, CUTOFF, DT, RTOL];
}

/// `Grid`: the box of initial conditions (besides phi_min < phi_max, r_min < r_max).
pub mod grid {
    use super::*;
    const ANG: &str = "a finite number in [-100, 100], phi_min < phi_max";
    const RAD: &str = "a finite number in [0, 10000], r_min < r_max";
    pub const PHI_MIN: Range = closed("phi_min", -100.0, 100.0, ANG);
    pub const PHI_MAX: Range = closed("phi_max", -100.0, 100.0, ANG);
    pub const R_MIN: Range = closed("r_min", 0.0, R_MAX, RAD);
    pub const R_MAX_: Range = closed("r_max", 0.0, R_MAX, RAD);
    pub const THETA0: Range = closed("theta0", -ANGLE_MAX, ANGLE_MAX, "a finite number in [-10000, 10000]");
    pub const ALL: [Range; 5] = [PHI_MIN, PHI_MAX, R_MIN, R_MAX_, THETA0];
    /// Largest grid side.
    pub const SIDE_MAX: u32 = 4096;
}

/// `TrajectorySettings`.
pub mod trajectory {
    use super::*;
    pub const T: Range = open_min("t", 0.0, T_MAX, "a finite number in (0, 1e7]");
    pub const R_STOP: Range = open_min("r_stop", 0.0, 1e12, "a finite number in (0, 1e12]");
    pub const ALL: [Range; 2] = [T, R_STOP];
}

fn group(ranges: &[Range]) -> Value {
    let mut m = Map::new();
    for r in ranges {
        m.insert(r.field.into(), json!({ "min": r.min, "max": r.max, "open_min": r.open_min, "allowed": r.allowed }));
    }
    Value::Object(m)
}

/// Every range and every enumerated value the core accepts, as JSON.
pub fn schema() -> Value {
    json!({
        "params": group(&params::ALL),
        "initial": group(&initial::ALL),
        "classify": group(&classify::ALL),
        "grid": group(&grid::ALL),
        "trajectory": group(&trajectory::ALL),
        "enums": {
            "model": ["inertial", "overdamped"],
            "method": ["rk4", "dopri5"],
            "init_velocity": ["rest", "fluid", "swim"],
            "refine": crate::classify::refine::STRIDES,
        },
        "grid_side_max": grid::SIDE_MAX,
        // how the page's maps integrate (classify::ClassifySettings::default): the step and the
        // method of the convergence study (docs/physics.md, "Accuracy of the maps")
        "map_integration": {
            "method": crate::classify::ClassifySettings::default().method,
            "dt": crate::classify::DEFAULT_DT,
            "noisy_dt": crate::classify::NOISY_DT,
            "rtol": crate::classify::DEFAULT_RTOL,
            "brute_force_dt": crate::classify::BRUTE_FORCE_DT,
        },
        "outcomes": crate::classify::Outcome::ALL
            .iter()
            .map(|o| json!({ "code": *o as u8, "name": o.name(), "rgb": o.colour() }))
            .collect::<Vec<_>>(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_message_states_its_range() {
        for r in params::ALL.iter().chain(&initial::ALL).chain(&classify::ALL).chain(&grid::ALL).chain(&trajectory::ALL)
        {
            assert!(
                r.allowed.starts_with(&r.describe()),
                "{}: '{}' does not start with '{}'",
                r.field,
                r.allowed,
                r.describe()
            );
        }
    }

    #[test]
    fn check_accepts_the_range_and_refuses_outside_it() {
        let r = params::M;
        assert!(r.check(1e-300).is_ok() && r.check(1000.0).is_ok());
        for bad in [0.0, -1.0, 1000.0001, f64::NAN, f64::INFINITY] {
            assert_eq!(r.check(bad).unwrap_err().field, "m");
        }
        let c = params::V0;
        assert!(c.check(0.0).is_ok());
        assert!(c.check(-1e-300).is_err());
    }
}
