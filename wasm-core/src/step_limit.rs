//! The largest step each fixed-step path may take at a parameter set: every fixed-step run takes
//! dt = min(the step asked for, the limit here), so it is stable by construction wherever the
//! sliders, the planes and the CLI let a user go, and each output states the dt it used.
//!
//! ## The rates
//!
//! The exponential schemes (integrate/etd.rs, `models::Relative`) solve the friction terms of
//! eqs. (1)–(2) exactly, so γ/m and γ_R/J = 4γ_R/(m l²) do not limit their step. What they
//! integrate explicitly moves at the rates (with K = |kj| R_c, kj = (m/2)μ̃lω²/J = 2μ̃ω²/l the
//! torque's stiffness per unit radius at the cut-off, b = γ_R/J):
//!
//! - the rotation of the fluid, |ω| (the overdamped velocity ω × R turns with it);
//! - the torque's slow rate: eq. (2) linearised at radius R is J δφ̈ + γ_R δφ̇ + K' δφ = 0, whose
//!   slow root has |λ| ≤ min(√K, 2K/b) (√K when underdamped, (b − √(b² − 4K))/2 ≤ 2K/b when
//!   overdamped), at most that at R ≤ R_c;
//! - the heading's spin |φ̇|: φ̇ − ω_M relaxes towards τ/γ_R, |τ/γ_R| ≤ K/b, and in the underdamped
//!   case the torque's pendulum cannot spin it faster than about 2√K; so
//!   |φ̇| ≤ |ω| + |M|/γ_R + 2 min(√K, 2K/b).
//!
//! ρ = |ω| + |M|/γ_R + 2 min(√K, 2K/b) bounds all three, and the limit is `ETDRK4_C`/ρ:
//! ETDRK4 reduces to RK4 on the explicit part, whose stability interval on the imaginary axis is
//! |ρ h| < 2√2 ≈ 2.83. The constant is set below that, and the domain study (`npm run
//! convergence`) holds the maps to their bound at it.
//!
//! The classical schemes (`rk4`: RK4 and Heun on eqs. (1)–(2) as they are) integrate the friction
//! explicitly too: their limit is also `RK4_REAL_C`/max(γ/m, γ_R/J) (`HEUN_REAL_C` for Heun),
//! inside their real stability intervals 2.79 and 2.
//!
//! The overdamped model, eqs. (5)–(6), has no linear part: RK4 and Heun integrate it as it is,
//! and in Cartesian form its Jacobian is bounded by ρ = |ω| + |M|/γ_R + 2|κ0| R_c + 2√(|κ0| v0)
//! (the heading's relaxation κ0 R, the rotation and the spin, the small oscillation √(2κ0v0)).

use crate::params::{ModelKind, Params};
use serde::Serialize;

/// ρ h at the limit of ETDRK4 (and of RK4 on the overdamped model): below RK4's 2√2 on the
/// imaginary axis (tests/step_constants.rs).
pub const ETDRK4_C: f64 = 2.0;
/// ρ h at the limit of the exponential Heun step (and of Heun on the overdamped model): Heun's
/// real stability interval is 2, and on the imaginary axis it grows an undamped oscillation by
/// (1 + (ρh)⁴/4)^½ a step: at ρh ≤ 1/2 by at most 0.78 % a step, less than the friction damps
/// the modes the noisy paths meet (tests/step_constants.rs; tests/stiff.rs holds the noisy paths
/// to converged runs at the stiffest corners).
pub const HEUN_C: f64 = 0.5;
/// γ h (γ = γ/m or γ_R/J) at the limit of classical RK4 on the friction terms: below its real
/// stability interval 2.79. (Heun's is 2: `HEUN_REAL_C`.)
pub const RK4_REAL_C: f64 = 2.0;
pub const HEUN_REAL_C: f64 = 1.5;

/// A fixed-step scheme.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Scheme {
    /// ETDRK4 (integrate/etd.rs): on the overdamped model RK4
    Etdrk4,
    /// the exponential stochastic Heun step: on the overdamped model Heun
    ExpHeun,
    /// classical RK4 on eqs. (1)–(2) as they are
    Rk4,
    /// the stochastic Heun step on eqs. (1)–(2) as they are
    Heun,
}

impl Scheme {
    pub fn name(self) -> &'static str {
        match self {
            Scheme::Etdrk4 => "etdrk4",
            Scheme::ExpHeun => "exp_heun",
            Scheme::Rk4 => "rk4",
            Scheme::Heun => "heun",
        }
    }
}

/// ρ of the module's argument for a model at cut-off `r_cut`.
pub fn rate(p: &Params, model: ModelKind, r_cut: f64) -> f64 {
    let spin = p.omega.abs() + (p.torque_m / p.gamma_r).abs();
    match model {
        ModelKind::Inertial => {
            let k = (p.torque_coefficient() / p.inertia()).abs() * r_cut;
            let b = p.gamma_r / p.inertia();
            spin + 2.0 * k.sqrt().min(2.0 * k / b)
        }
        ModelKind::Overdamped => {
            let kappa = p.kappa0().abs();
            spin + 2.0 * kappa * r_cut + 2.0 * (kappa * p.v0).sqrt()
        }
    }
}

/// ρ of one start: the dynamics' ρ, or, where the start's own spin exceeds ω_M = ω + M/γ_R by
/// more than ρ, |ω_M| plus that excess. A start at the overdamped velocities (`swim`) spins at
/// ω + (M + τ)/γ_R, up to κ0 R_int, and where the rotation is underdamped that spin decays only at
/// the rate γ_R/J: the step must follow it. Starts at rest or with the fluid never exceed ρ
/// (their excess is |ω_M| or |M|/γ_R), so they share the map's step. `start_spin` is
/// |φ̇(0) − ω_M| (physical::Start); 0 for the overdamped model.
pub fn start_rate(p: &Params, model: ModelKind, r_cut: f64, start_spin: f64) -> f64 {
    let rho = rate(p, model, r_cut);
    match model {
        ModelKind::Inertial if start_spin > rho => (p.omega + p.torque_m / p.gamma_r).abs() + start_spin,
        _ => rho,
    }
}

/// The largest stable step of a scheme: its constant over ρ (of `start_rate`), and for the
/// classical schemes on eqs. (1)–(2) also over the friction rates γ/m and γ_R/J (infinite when
/// every rate is 0).
pub fn limit(p: &Params, model: ModelKind, r_cut: f64, scheme: Scheme, start_spin: f64) -> f64 {
    let rho = start_rate(p, model, r_cut, start_spin);
    let c = match scheme {
        Scheme::Etdrk4 | Scheme::Rk4 => ETDRK4_C,
        Scheme::ExpHeun | Scheme::Heun => HEUN_C,
    };
    let mut h = if rho > 0.0 { c / rho } else { f64::INFINITY };
    if model == ModelKind::Inertial {
        let friction = (p.gamma / p.m).max(p.gamma_r / p.inertia());
        match scheme {
            Scheme::Rk4 => h = h.min(RK4_REAL_C / friction),
            Scheme::Heun => h = h.min(HEUN_REAL_C / friction),
            Scheme::Etdrk4 | Scheme::ExpHeun => {}
        }
    }
    h
}

/// The time unit of an accuracy step: 1/max(1, |ω| + v0/R_c, |ω + M/γ_R|). The maps' dt = 0.09
/// was found in the paper's units, where ω = 1 sets time; by the scaling symmetry "time ÷ s"
/// (docs/physics.md) a map at s times the rates is the same map at s times smaller steps, so an
/// accuracy step is in units of the fastest rate at which the swimmer's state turns: the fluid's
/// rotation together with the swimming across the cut-off's radius (|ω| + v0/R_c: 1.04 for the
/// paper's maps), or its own spin with the internal torque. The domain study found the second
/// term needed where a fast swimmer crosses a small cut-off within a rotation (its d007:
/// |ω| + v0/R_c = 4.2). It never grows beyond dt for slower rates.
pub fn time_unit(p: &Params, r_cut: f64) -> f64 {
    let turning = p.omega.abs() + p.v0 / r_cut;
    1.0 / 1f64.max(turning).max((p.omega + p.torque_m / p.gamma_r).abs())
}

/// The step a fixed-step run takes, and why.
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StepChoice {
    /// the scheme
    #[cfg_attr(feature = "ts", ts(type = "'etdrk4' | 'exp_heun' | 'rk4' | 'heun'"))]
    pub scheme: Scheme,
    /// the step asked for (a map's accuracy step of the convergence study in units of
    /// `time_unit`, or a trajectory's own dt)
    pub requested: f64,
    /// the accuracy step at these parameters: `requested` in units of `time_unit` for maps and
    /// ensembles, `requested` itself for a trajectory
    pub accuracy: f64,
    /// the stability limit of the scheme at these parameters
    pub limit: f64,
    /// the step taken: the smaller of `accuracy` and `limit`
    pub used: f64,
}

impl StepChoice {
    /// The step of a map or an ensemble (its dt in units of `time_unit`) from a start whose spin
    /// exceeds ω_M by `start_spin` (0: the step every start at rest or with the fluid takes, the
    /// map's own).
    pub fn new(p: &Params, model: ModelKind, r_cut: f64, scheme: Scheme, requested: f64, start_spin: f64) -> Self {
        Self::with_accuracy(p, model, r_cut, scheme, requested, requested * time_unit(p, r_cut), start_spin)
    }

    /// The step of a trajectory: its dt as given, or the stability limit.
    pub fn absolute(p: &Params, model: ModelKind, r_cut: f64, scheme: Scheme, dt: f64, start_spin: f64) -> Self {
        Self::with_accuracy(p, model, r_cut, scheme, dt, dt, start_spin)
    }

    fn with_accuracy(
        p: &Params,
        model: ModelKind,
        r_cut: f64,
        scheme: Scheme,
        requested: f64,
        accuracy: f64,
        start_spin: f64,
    ) -> Self {
        let limit = limit(p, model, r_cut, scheme, start_spin);
        StepChoice { scheme, requested, accuracy, limit, used: accuracy.min(limit) }
    }

    /// Whether the stability limit, not the accuracy step, set the step.
    pub fn limited(&self) -> bool {
        self.used < self.accuracy
    }
}
