//! The allowed range of every input the core validates, declared once, and the error that names
//! a value outside it. Each range's message is derived from its numbers (`Range::allowed`), and a
//! range check can only be made through a declared `Range` or `IntRange`: `check_interval` is
//! private to this module. `crate::catalog` exports the table as JSON (`rototaxis schema`, the
//! WASM `schema()`), and the page's field table takes its ranges from that export.
//!
//! This module imports nothing from the crate: every other module may use it.

use serde::Serialize;
use std::fmt;

/// An invalid input: names the field, the value given and what is allowed.
#[derive(Debug, Clone, PartialEq)]
pub struct FieldError {
    pub field: &'static str,
    pub value: String,
    pub allowed: String,
}

impl FieldError {
    /// A value that breaks a condition that is not a range of its own (a product of two fields,
    /// a count of steps, an option): `allowed` says what holds.
    pub fn new(field: &'static str, value: impl fmt::Display, allowed: impl Into<String>) -> Self {
        FieldError { field, value: value.to_string(), allowed: allowed.into() }
    }

    /// A finite number that breaks a condition: the value written as a range error writes it.
    pub fn number(field: &'static str, value: f64, allowed: impl Into<String>) -> Self {
        FieldError { field, value: format_value(value), allowed: allowed.into() }
    }
}

impl fmt::Display for FieldError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} = {} is not allowed: {}", self.field, self.value, self.allowed)
    }
}

impl std::error::Error for FieldError {}

fn format_value(v: f64) -> String {
    if v.is_nan() {
        "NaN".into()
    } else if v.is_infinite() {
        if v > 0.0 {
            "inf".into()
        } else {
            "-inf".into()
        }
    } else {
        format!("{v}")
    }
}

/// Is `value` finite and in [lo, hi] (or (lo, hi] when `open_lo`)?
fn check_interval(
    field: &'static str,
    value: f64,
    lo: f64,
    hi: f64,
    open_lo: bool,
    allowed: impl FnOnce() -> String,
) -> Result<(), FieldError> {
    let ok = value.is_finite() && value <= hi && if open_lo { value > lo } else { value >= lo };
    if ok {
        Ok(())
    } else {
        Err(FieldError::number(field, value, allowed()))
    }
}

/// A closed or half-open interval [min, max] or (min, max] of finite numbers.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Range {
    pub field: &'static str,
    pub min: f64,
    pub max: f64,
    pub open_min: bool,
    /// The lower bound is another input's value (`min` is then the least that input can be):
    /// "(a_min, 10]". Checked with `check_above`.
    pub min_from: Option<&'static str>,
    /// A condition beside the interval, appended to the message: "phi_min < phi_max".
    pub also: Option<&'static str>,
}

impl Range {
    pub const fn closed(field: &'static str, min: f64, max: f64) -> Range {
        Range { field, min, max, open_min: false, min_from: None, also: None }
    }

    pub const fn open_min(field: &'static str, min: f64, max: f64) -> Range {
        Range { field, min, max, open_min: true, min_from: None, also: None }
    }

    /// The same range, its lower bound the value of the input `name`.
    pub const fn above(self, name: &'static str) -> Range {
        Range { min_from: Some(name), ..self }
    }

    /// The same range under another name (the four sides of a box).
    pub const fn named(self, field: &'static str) -> Range {
        Range { field, ..self }
    }

    /// The same range, with a condition beside it.
    pub const fn and(self, also: &'static str) -> Range {
        Range { also: Some(also), ..self }
    }

    /// "a finite number in (0, 1000]", and the condition beside it.
    pub fn allowed(&self) -> String {
        let lo = if self.open_min { '(' } else { '[' };
        let min = self.min_from.map_or_else(|| bound(self.min), str::to_string);
        let text = format!("a finite number in {lo}{min}, {}]", bound(self.max));
        match self.also {
            Some(also) => format!("{text}, {also}"),
            None => text,
        }
    }

    pub fn check(&self, value: f64) -> Result<(), FieldError> {
        debug_assert!(
            self.min_from.is_none(),
            "{}: a range above another input is checked with check_above",
            self.field
        );
        check_interval(self.field, value, self.min, self.max, self.open_min, || self.allowed())
    }

    /// The check of a range whose lower bound is another input's value `lower`.
    pub fn check_above(&self, value: f64, lower: f64) -> Result<(), FieldError> {
        check_interval(self.field, value, lower.max(self.min), self.max, self.open_min, || self.allowed())
    }
}

/// A closed interval [min, max] of integers.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct IntRange {
    pub field: &'static str,
    pub min: u64,
    pub max: u64,
}

impl IntRange {
    pub const fn new(field: &'static str, min: u64, max: u64) -> IntRange {
        IntRange { field, min, max }
    }

    /// "an integer in [1, 4096]"
    pub fn allowed(&self) -> String {
        format!("an integer in [{}, {}]", self.min, self.max)
    }

    pub fn contains(&self, value: u64) -> bool {
        (self.min..=self.max).contains(&value)
    }

    pub fn check(&self, value: u64) -> Result<(), FieldError> {
        if self.contains(value) {
            Ok(())
        } else {
            Err(FieldError::new(self.field, value, self.allowed()))
        }
    }

    /// The same range under another name (the two sides of a grid).
    pub const fn named(self, field: &'static str) -> IntRange {
        IntRange { field, ..self }
    }

    /// The largest value as a `u32` (every count range fits one).
    pub const fn max_u32(&self) -> u32 {
        self.max as u32
    }
}

fn bound(v: f64) -> String {
    if v.abs() >= 1e5 || (v != 0.0 && v.abs() < 1e-3) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// Largest magnitude accepted for any parameter: keeps every product in the equations finite.
pub const PARAM_MAX: f64 = 1e3;
/// Largest R_int, and largest |θ_int|, |φ_int|.
pub const R_MAX: f64 = 1e4;
pub const ANGLE_MAX: f64 = 1e4;
/// Longest run.
pub const T_MAX: f64 = 1e7;
/// Largest side of a grid of initial conditions, and of a parameter plane.
pub const SIDE_MAX: u64 = 4096;

/// `Params`: eqs. (1)-(4).
pub mod params {
    use super::*;
    pub const M: Range = Range::open_min("m", 0.0, PARAM_MAX);
    pub const MU: Range = Range::closed("mu", -1.0, 1.0);
    pub const L: Range = Range::open_min("l", 0.0, PARAM_MAX);
    pub const GAMMA: Range = Range::open_min("gamma", 0.0, PARAM_MAX);
    pub const GAMMA_R: Range = Range::open_min("gamma_r", 0.0, PARAM_MAX);
    pub const V0: Range = Range::closed("v0", 0.0, PARAM_MAX);
    pub const OMEGA: Range = Range::closed("omega", -PARAM_MAX, PARAM_MAX);
    pub const TORQUE_M: Range = Range::closed("torque_m", -PARAM_MAX, PARAM_MAX);
    pub const NOISE_T: Range = Range::closed("noise_t", 0.0, PARAM_MAX);
    pub const NOISE_R: Range = Range::closed("noise_r", 0.0, PARAM_MAX);
    pub const ALL: [Range; 10] = [M, MU, L, GAMMA, GAMMA_R, V0, OMEGA, TORQUE_M, NOISE_T, NOISE_R];
    /// The seed of the noise.
    pub const SEED: IntRange = IntRange::new("seed", 0, u64::MAX);
    pub const INTS: [IntRange; 1] = [SEED];
}

/// `Initial`: (R_int, θ_int, φ_int).
pub mod initial {
    use super::*;
    pub const R0: Range = Range::closed("r0", 0.0, R_MAX);
    pub const THETA0: Range = Range::closed("theta0", -ANGLE_MAX, ANGLE_MAX);
    pub const PHI0: Range = Range::closed("phi0", -ANGLE_MAX, ANGLE_MAX);
    pub const ALL: [Range; 3] = [R0, THETA0, PHI0];
}

/// `ClassifySettings`: how a phase-diagram cell is classified.
pub mod classify {
    use super::*;
    pub const T: Range = Range::open_min("t", 0.0, T_MAX);
    pub const CUTOFF: Range = Range::open_min("cutoff", 0.0, 1e6);
    pub const DT: Range = Range::closed("dt", 1e-7, 1.0);
    pub const RTOL: Range = Range::closed("rtol", 1e-12, 1e-2);
    pub const ALL: [Range; 4] = [T, CUTOFF, DT, RTOL];
    /// Noisy realisations of one cell (the CLI's `--realizations`).
    pub const REALIZATIONS: IntRange = IntRange::new("realizations", 1, 100_000);
    /// Realisations one tile job computes.
    pub const REALIZATIONS_PER_JOB: IntRange = IntRange::new("realizations_per_job", 1, 255);
    /// The boundary refinement's first stride (one of `refine::STRIDES`, the CLI's `--refine`).
    pub const REFINE: IntRange = IntRange::new("refine", 1, 16);
    pub const INTS: [IntRange; 3] = [REALIZATIONS, REALIZATIONS_PER_JOB, REFINE];
}

/// `Grid`: the box of initial conditions.
pub mod grid {
    use super::*;
    pub const PHI_MIN: Range = Range::closed("phi_min", -100.0, 100.0).and("phi_min < phi_max");
    pub const PHI_MAX: Range = Range::closed("phi_max", -100.0, 100.0).and("phi_min < phi_max");
    pub const R_MIN: Range = Range::closed("r_min", 0.0, R_MAX).and("r_min < r_max");
    pub const R_MAX_: Range = Range::closed("r_max", 0.0, R_MAX).and("r_min < r_max");
    pub const THETA0: Range = Range::closed("theta0", -ANGLE_MAX, ANGLE_MAX);
    pub const ALL: [Range; 5] = [PHI_MIN, PHI_MAX, R_MIN, R_MAX_, THETA0];
    /// Cells per side.
    pub const NX: IntRange = IntRange::new("nx", 1, SIDE_MAX);
    pub const NY: IntRange = NX.named("ny");
    /// A tile's side (the CLI's `--tile`).
    pub const TILE: IntRange = IntRange::new("tile", 2, SIDE_MAX);
    pub const INTS: [IntRange; 3] = [NX, NY, TILE];
}

/// `TrajectorySettings` and its `Method`.
pub mod trajectory {
    use super::*;
    pub const T: Range = Range::open_min("t", 0.0, T_MAX);
    pub const R_STOP: Range = Range::open_min("r_stop", 0.0, 1e12);
    pub const DT: Range = Range::closed("dt", 1e-6, 1.0);
    pub const RTOL: Range = Range::closed("rtol", 1e-14, 1e-2);
    pub const ATOL: Range = Range::closed("atol", 1e-16, 1e-2);
    pub const DT_MAX: Range = Range::closed("dt_max", 1e-6, 1e3);
    pub const ALL: [Range; 6] = [T, R_STOP, DT, RTOL, ATOL, DT_MAX];
    pub const SAMPLES: IntRange = IntRange::new("samples", 2, 10_000_000);
    pub const MAX_STEPS: IntRange = IntRange::new("max_steps", 1, u64::MAX);
    pub const INTS: [IntRange; 2] = [SAMPLES, MAX_STEPS];
}

/// `EnsembleSettings`: N noisy swimmers from a cloud of initial conditions.
pub mod ensemble {
    use super::*;
    pub const T: Range = Range::open_min("t", 0.0, 1e6);
    pub const DT: Range = Range::closed("dt", 1e-5, 1.0);
    pub const CUTOFF: Range = Range::open_min("cutoff", 0.0, 1e6);
    pub const SPREAD_R: Range = Range::closed("ic_spread_r", 0.0, 1e4);
    pub const SPREAD_PHI: Range = Range::closed("ic_spread_phi", 0.0, 1e4);
    pub const ALL: [Range; 5] = [T, DT, CUTOFF, SPREAD_R, SPREAD_PHI];
    pub const N: IntRange = IntRange::new("n", 1, 1_000_000);
    pub const SAMPLES: IntRange = IntRange::new("samples", 2, 100_000);
    pub const BINS: IntRange = IntRange::new("bins", 1, 10_000);
    /// Swimmers whose positions are kept.
    pub const CLOUD: IntRange = IntRange::new("cloud", 0, 4096);
    pub const INTS: [IntRange; 4] = [N, SAMPLES, BINS, CLOUD];
}

/// `PlaneAxes`: the parameter planes over (m, γ_R) or (m, γ), both ends included.
pub mod planes {
    use super::*;
    pub const M_MIN: Range = Range::open_min("m_min", 0.0, PARAM_MAX);
    pub const M_MAX: Range = Range::closed("m_max", 0.0, PARAM_MAX).above("m_min");
    pub const Y_MIN: Range = Range::open_min("y_min", 0.0, PARAM_MAX);
    pub const Y_MAX: Range = Range::closed("y_max", 0.0, PARAM_MAX).above("y_min");
    pub const ALL: [Range; 4] = [M_MIN, M_MAX, Y_MIN, Y_MAX];
    pub const NX: IntRange = IntRange::new("nx", 1, SIDE_MAX);
    pub const NY: IntRange = NX.named("ny");
    pub const INTS: [IntRange; 2] = [NX, NY];
}

/// The overdamped analysis: Fig. 2's portrait and Fig. 7's linear-theory accuracy.
pub mod overdamped {
    use super::*;
    /// δR0 of one accuracy run, above −R*.
    pub const D_R0: Range = Range::open_min("dR0", -R_MAX, R_MAX).above("-R*");
    pub const D_ALPHA0: Range = Range::closed("dalpha0", -std::f64::consts::PI, std::f64::consts::PI);
    pub const PERIODS: Range = Range::open_min("periods", 0.0, 1e4);
    /// The portrait's box: R ∈ (0, r_max], α ∈ [a_min, a_max].
    pub const PORTRAIT_R_MAX: Range = Range::open_min("r_max", 0.0, 1e4);
    pub const PORTRAIT_A_MIN: Range = Range::closed("a_min", -10.0, 10.0);
    pub const PORTRAIT_A_MAX: Range = Range::open_min("a_max", -10.0, 10.0).above("a_min");
    /// Fig. 7's box, in δR0/R* and δα0/π.
    pub const ACCURACY_BOX: Range = Range::closed("x_min", -0.99, 10.0);
    /// The half-width of Fig. 7's square box (the CLI's `--box`, the page's `accx`).
    pub const ACCURACY_HALF_WIDTH: Range = Range::open_min("box", 0.0, 0.99);
    pub const ALL: [Range; 8] =
        [D_R0, D_ALPHA0, PERIODS, PORTRAIT_R_MAX, PORTRAIT_A_MIN, PORTRAIT_A_MAX, ACCURACY_BOX, ACCURACY_HALF_WIDTH];
    pub const PORTRAIT_SIDE: IntRange = IntRange::new("n", 1, 2048);
    pub const ACCURACY_SIDE: IntRange = IntRange::new("nx", 1, 1024);
    pub const INTS: [IntRange; 2] = [PORTRAIT_SIDE, ACCURACY_SIDE];
}

/// The stability of the circles against m (Fig. 6).
pub mod limit_cycles {
    use super::*;
    pub const M_MIN: Range = Range::open_min("m_min", 0.0, PARAM_MAX);
    pub const M_MAX: Range = Range::open_min("m_max", 0.0, PARAM_MAX).above("m_min");
    pub const ALL: [Range; 2] = [M_MIN, M_MAX];
    /// Masses of the scan.
    pub const N: IntRange = IntRange::new("n", 8, 100_000);
    pub const INTS: [IntRange; 1] = [N];
}

/// The convergence study's reference maps (`classify::reference`).
pub mod reference {
    use super::*;
    pub const RTOL: Range = Range::closed("rtol", 1e-13, 1e-3);
    pub const H_MAX: Range = Range::open_min("h_max", 0.0, 10.0);
    pub const ALL: [Range; 2] = [RTOL, H_MAX];
}

/// How a run is spread over threads (the CLI).
pub mod run {
    use super::*;
    pub const THREADS: IntRange = IntRange::new("threads", 1, 256);
    pub const INTS: [IntRange; 1] = [THREADS];
}

/// Fitting a track (src/fit): shooting windows (at most one per three samples is taken whatever
/// is asked) and starts of the optimiser.
pub mod fit {
    use super::*;
    pub const WINDOWS: IntRange = IntRange::new("windows", 1, 100_000);
    pub const STARTS: IntRange = IntRange::new("starts", 1, 50);
    pub const INTS: [IntRange; 2] = [WINDOWS, STARTS];
}

/// Every group of ranges, by the name the export gives it.
pub const GROUPS: [(&str, &[Range], &[IntRange]); 12] = [
    ("params", &params::ALL, &params::INTS),
    ("initial", &initial::ALL, &[]),
    ("classify", &classify::ALL, &classify::INTS),
    ("grid", &grid::ALL, &grid::INTS),
    ("trajectory", &trajectory::ALL, &trajectory::INTS),
    ("ensemble", &ensemble::ALL, &ensemble::INTS),
    ("planes", &planes::ALL, &planes::INTS),
    ("overdamped", &overdamped::ALL, &overdamped::INTS),
    ("limit_cycles", &limit_cycles::ALL, &limit_cycles::INTS),
    ("reference", &reference::ALL, &[]),
    ("run", &[], &run::INTS),
    ("fit", &[], &fit::INTS),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_message_is_written_from_its_numbers() {
        assert_eq!(params::M.allowed(), "a finite number in (0, 1000]");
        assert_eq!(classify::CUTOFF.allowed(), "a finite number in (0, 1e6]");
        assert_eq!(classify::DT.allowed(), "a finite number in [1e-7, 1]");
        assert_eq!(grid::PHI_MAX.allowed(), "a finite number in [-100, 100], phi_min < phi_max");
        assert_eq!(planes::M_MAX.allowed(), "a finite number in [m_min, 1000]");
        assert_eq!(grid::NX.allowed(), "an integer in [1, 4096]");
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
        let n = ensemble::CLOUD;
        assert!(n.check(0).is_ok() && n.check(4096).is_ok() && n.check(4097).is_err());
    }

    #[test]
    fn a_range_above_another_input_takes_its_value_as_the_bound() {
        let r = overdamped::PORTRAIT_A_MAX;
        assert!(r.check_above(1.0, 0.5).is_ok());
        assert!(r.check_above(0.5, 0.5).is_err(), "open at a_min");
        assert!(planes::M_MAX.check_above(0.5, 0.5).is_ok(), "closed at m_min");
        assert_eq!(r.check_above(0.2, 0.5).unwrap_err().allowed, "a finite number in (a_min, 10]");
    }

    #[test]
    fn every_field_of_a_group_is_named_once() {
        for (group, ranges, ints) in GROUPS {
            let mut names: Vec<_> = ranges.iter().map(|r| r.field).chain(ints.iter().map(|r| r.field)).collect();
            let n = names.len();
            names.sort();
            names.dedup();
            assert_eq!(names.len(), n, "{group}: a field named twice");
        }
    }
}
