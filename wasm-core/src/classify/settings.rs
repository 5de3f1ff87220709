//! How a phase diagram classifies its cells: the final time, the cut-off, the method and its
//! step, the exact shortcuts and the refinement; and which scheme and step a map takes at a
//! parameter set (step_limit.rs holds the limits).

use super::refine;
use crate::params::{FieldError, ModelKind, Params};
use crate::schema;
use crate::step_limit::{Scheme, StepChoice};
use serde::{Deserialize, Serialize};

/// Which shortcuts a map may take. Both are exact (codes equal to brute force). The escape
/// certificate is off by default: it saves little (escapes are fast) and its time is only an
/// upper bound on the crossing (often tens of time units late), where brute force gives the time.
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct EarlyStop {
    pub escape: bool,
    pub settle: bool,
}

impl Default for EarlyStop {
    fn default() -> Self {
        EarlyStop { escape: false, settle: true }
    }
}

impl EarlyStop {
    pub const OFF: EarlyStop = EarlyStop { escape: false, settle: false };
}

/// How a phase diagram classifies each cell.
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ClassifySettings {
    pub model: ModelKind,
    /// final time T (docs/physics.md: 200)
    pub t_end: f64,
    /// radial cut-off (docs/physics.md: 50)
    pub cutoff: f64,
    /// how cells are integrated: ETDRK4 at dt (default; the overdamped model: RK4, or its exact
    /// orbit with `early.settle`), classical RK4 at dt, or adaptive DP5 (noise-free only)
    pub method: MapMethod,
    /// DP5's relative tolerance (absolute: 1e-2 of it)
    pub rtol: f64,
    /// the accuracy step in the parameters' time unit (step_limit::time_unit), capped at the
    /// scheme's stability limit (`step`); None: the maps' default for the parameters'
    /// noise, `DEFAULT_DT` or `NOISY_DT` (`dt_for`)
    pub dt: Option<f64>,
    /// exact shortcuts: stop a cell once its fate is certain (noise-free maps)
    pub early: EarlyStop,
    /// boundary-only refinement (approximate, opt-in): the coarse lattice spacing; 1 = off
    pub refine: u32,
}

impl Default for ClassifySettings {
    fn default() -> Self {
        ClassifySettings {
            model: ModelKind::Inertial,
            t_end: 200.0,
            cutoff: 50.0,
            method: MapMethod::Auto,
            rtol: DEFAULT_RTOL,
            dt: None,
            early: EarlyStop::default(),
            refine: 1,
        }
    }
}

/// The maps' accuracy step in the parameters' time unit, from the convergence study
/// (scripts/convergence.mjs, docs/physics.md "Accuracy of the maps"): ETDRK4 at it keeps every
/// paper map within a cell of the converged one and the domain study within its bound; on the
/// paper's panels the stability limit (≈ 0.095) is close to it, and a larger request is capped
/// there (tests/convergence.rs, tests/domain.rs).
pub const DEFAULT_DT: f64 = 0.09;

/// The step of noisy maps (stochastic Heun, second order in the mean, not RK4): the maps' step
/// before the convergence study, which covers only noise-free maps.
pub const NOISY_DT: f64 = 0.025;

/// Brute force, the bench's baseline: RK4 at this step with every shortcut off (the maps' step
/// until the convergence study; it differs from the converged maps in no cell).
pub const BRUTE_FORCE_DT: f64 = 0.025;

/// DP5's relative tolerance (method dopri5): within 0.05 % of the converged maps in the study.
pub const DEFAULT_RTOL: f64 = 1e-4;

/// How the cells of a map are integrated.
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum MapMethod {
    /// the default: classical RK4 where its step is the one ETDRK4 takes (the friction does not
    /// limit it: the paper's panels), ETDRK4 where the friction would (light, stiff swimmers), at
    /// equal steps the faster of the two (`ClassifySettings::resolved`); with noise and on the
    /// overdamped model as `etdrk4`
    Auto,
    /// fixed-step ETDRK4 (integrate/etd.rs), the friction terms solved exactly; with noise its
    /// exponential Heun step. On the overdamped model, which has no linear part, RK4 and Heun.
    Etdrk4,
    /// fixed-step classical RK4 (with noise Heun), in rest-frame variables: its stability limit
    /// also holds γ/m and γ_R/J (brute force: dt = 0.025 with the shortcuts off)
    Rk4,
    /// Dormand–Prince 5(4) at rtol, a step size per cell (classify/adaptive.rs); noise-free only
    Dopri5,
}

impl MapMethod {
    pub const ALLOWED: &'static str = "one of auto, etdrk4, rk4, dopri5";

    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "auto" => Some(MapMethod::Auto),
            "etdrk4" => Some(MapMethod::Etdrk4),
            "rk4" => Some(MapMethod::Rk4),
            "dopri5" => Some(MapMethod::Dopri5),
            _ => None,
        }
    }

    /// The fixed-step scheme of the method, with or without noise (dopri5 has none: None).
    pub fn scheme(self, noisy: bool) -> Option<Scheme> {
        match (self, noisy) {
            // `auto` is decided per map (ClassifySettings::resolved); undecided, it is ETDRK4
            (MapMethod::Etdrk4 | MapMethod::Auto, false) => Some(Scheme::Etdrk4),
            (MapMethod::Etdrk4 | MapMethod::Auto, true) => Some(Scheme::ExpHeun),
            (MapMethod::Rk4, false) => Some(Scheme::Rk4),
            (MapMethod::Rk4, true) => Some(Scheme::Heun),
            (MapMethod::Dopri5, _) => None,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            MapMethod::Auto => "auto",
            MapMethod::Etdrk4 => "etdrk4",
            MapMethod::Rk4 => "rk4",
            MapMethod::Dopri5 => "dopri5",
        }
    }
}

impl ClassifySettings {
    /// `validate`, and what holds only for the settings together with the parameters: a noisy
    /// map has a fixed-step scheme, and the run fits in 1e9 steps of the step it takes there.
    pub fn validate_for(&self, p: &Params) -> Result<(), FieldError> {
        self.validate()?;
        if p.has_noise() && self.method == MapMethod::Dopri5 {
            return Err(FieldError {
                field: "method",
                value: "dopri5".into(),
                allowed: "etdrk4 or rk4 with noise: noisy maps step with the stochastic Heun schemes".into(),
            });
        }
        if let Some(c) = self.step(p) {
            if self.t_end / c.used > 1e9 {
                return Err(FieldError {
                    field: "t",
                    value: format!("{}", self.t_end),
                    allowed: "at most 1e9 steps of the step these parameters allow (docs/physics.md, \"The step\"): a shorter t, a smaller cut-off or less stiff parameters".into(),
                });
            }
        }
        Ok(())
    }

    pub fn validate(&self) -> Result<(), FieldError> {
        schema::classify::T.check(self.t_end)?;
        schema::classify::CUTOFF.check(self.cutoff)?;
        if let Some(dt) = self.dt {
            schema::classify::DT.check(dt)?;
        }
        schema::classify::RTOL.check(self.rtol)?;
        refine::validate(self.refine)?;
        // (the defaults cannot exceed it: T_MAX / NOISY_DT < 1e9)
        if self.dt.is_some_and(|dt| self.t_end / dt > 1e9) {
            return Err(FieldError {
                field: "t",
                value: format!("{}", self.t_end),
                allowed: "at most 1e9 steps of dt: raise dt or lower t".into(),
            });
        }
        Ok(())
    }

    /// The fixed step a run of these settings takes at parameters p: dt, or the stability limit
    /// of its scheme there when that is smaller (step_limit.rs); noisy runs step with the
    /// stochastic scheme of the method. None for dopri5, whose step adapts.
    /// This is the map's step, every start's at rest or with the fluid; a start that spins faster
    /// takes its own (`step_at`).
    pub fn step(&self, p: &Params) -> Option<StepChoice> {
        self.step_at(p, 0.0)
    }

    /// The fixed step of a start whose spin exceeds ω_M by `start_spin` (step_limit::start_rate).
    pub fn step_at(&self, p: &Params, start_spin: f64) -> Option<StepChoice> {
        self.resolved(p)
            .scheme(p.has_noise())
            .map(|s| StepChoice::new(p, self.model, self.cutoff, s, self.dt_for(p), start_spin))
    }

    /// The accuracy step asked for at parameters p: `dt`, or by default `NOISY_DT` for a noisy
    /// map (stochastic Heun, whose step the convergence study does not cover) and `DEFAULT_DT`
    /// for a noise-free one. The one place that rule is written: the page and the CLI leave
    /// `dt` out.
    pub fn dt_for(&self, p: &Params) -> f64 {
        self.dt.unwrap_or(if p.has_noise() { NOISY_DT } else { DEFAULT_DT })
    }

    /// The method a map of these settings runs at p: `auto` decided, the others as they are.
    /// `auto` is classical RK4 where RK4's stability limit (which also holds the friction rates
    /// γ/m and γ_R/J) is no smaller than the step ETDRK4 takes, so that both take the same step
    /// and RK4's lighter kernel (about 2.5 times the steps per second) is the faster; else ETDRK4.
    /// Decided once per map at its common step, so every cell of a map runs the same kernel.
    pub fn resolved(&self, p: &Params) -> MapMethod {
        if self.method != MapMethod::Auto {
            return self.method;
        }
        if self.model == ModelKind::Overdamped || p.has_noise() {
            return MapMethod::Etdrk4;
        }
        let etd = StepChoice::new(p, self.model, self.cutoff, Scheme::Etdrk4, self.dt_for(p), 0.0);
        let rk4 = StepChoice::new(p, self.model, self.cutoff, Scheme::Rk4, self.dt_for(p), 0.0);
        if rk4.used >= etd.used {
            MapMethod::Rk4
        } else {
            MapMethod::Etdrk4
        }
    }

    /// The number of fixed steps and their size at parameters p: n = ⌈T/dt⌉ steps of T/n ≤ dt,
    /// dt the step of `step(p)` (dopri5: its largest step, as if fixed).
    pub fn steps(&self, p: &Params) -> (u64, f64) {
        self.steps_at(p, 0.0)
    }

    /// `steps` for a start whose spin exceeds ω_M by `start_spin`.
    pub fn steps_at(&self, p: &Params, start_spin: f64) -> (u64, f64) {
        steps_of(self.t_end, self.step_at(p, start_spin).map_or(self.dt_for(p), |c| c.used))
    }
}

/// n = ⌈T/dt⌉ steps of T/n ≤ dt.
pub fn steps_of(t_end: f64, dt: f64) -> (u64, f64) {
    let n = (t_end / dt - 1e-9).ceil().max(1.0) as u64;
    (n, t_end / n as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_are_the_ceiling_of_t_over_dt_whatever_the_rounding() {
        let steps = |t_end: f64, dt: f64| steps_of(t_end, dt);
        // exact ratios: no extra step
        assert_eq!(steps(1.0, 0.5), (2, 0.5));
        assert_eq!(steps(200.0, 0.25), (800, 0.25));
        // a ratio that rounds a hair above an integer is still that integer of steps
        let mut above = 0;
        for k in 1..2000 {
            let (t, dt) = (k as f64 * 0.05, 0.05);
            let ratio = t / dt;
            let (n, h) = steps(t, dt);
            assert_eq!(n, k as u64, "T = {t}, dt = {dt}, T/dt = {ratio:e}");
            assert!(h <= dt * (1.0 + 1e-12) && (h * n as f64 - t).abs() < 1e-9 * t);
            if ratio > k as f64 {
                above += 1;
            }
        }
        assert!(above > 0, "no ratio above its integer: the case is not exercised");
        // a ratio between integers takes the next one, with a smaller step
        let (n, h) = steps(1.0, 0.3);
        assert_eq!(n, 4);
        assert!((h - 0.25).abs() < 1e-15);
    }

    #[test]
    fn at_most_1e9_steps_the_bound_itself_allowed() {
        // dt = 2⁻¹³ and T = 1e9 dt are exact in binary: T/dt is exactly 1e9
        let dt = 2f64.powi(-13);
        let t = 1e9 * dt;
        let s = |t_end: f64| ClassifySettings { t_end, dt: Some(dt), ..ClassifySettings::default() };
        assert_eq!(t / dt, 1e9);
        assert!(s(t).validate().is_ok());
        let e = s(t * (1.0 + 1e-15)).validate().unwrap_err();
        assert_eq!(e.field, "t");
        assert!(e.to_string().contains("at most 1e9 steps of dt"), "{e}");
    }
}
