//! Analysis of the overdamped model (Sec. "Overdamped Dynamics" and Appendix, Fig. 7).

use crate::integrate::{Dopri5, Tolerances};
use crate::models::Reduced;
use crate::params::{check_range, FieldError, Initial, Params};
use serde::Serialize;
use std::f64::consts::{FRAC_PI_2, PI};

/// κ0 = (m/2) μ̃ l ω² / γ_R
pub fn kappa0(p: &Params) -> f64 {
    p.kappa0()
}

/// The fixed point radius R* = √(v0/κ0), where κ0 > 0 (μ̃ > 0) and v0 > 0.
pub fn r_star(p: &Params) -> Option<f64> {
    let k = p.kappa0();
    Some((p.v0 / k).sqrt()).filter(|r| k > 0.0 && p.v0 > 0.0 && r.is_finite())
}

/// Frequency of small oscillations about (R*, ±π/2): √(2κ0 v0) (the paper's √(2κ0) has v0 = 1).
pub fn linear_frequency(p: &Params) -> Option<f64> {
    let k = p.kappa0();
    Some((2.0 * k * p.v0).sqrt()).filter(|w| k > 0.0 && p.v0 > 0.0 && w.is_finite() && *w > 0.0)
}

/// The invariant of eq. (transcedental): R sin α · exp(−κ0 R²/(2v0)) is constant along orbits
/// (valid for M = 0).
pub fn invariant(p: &Params, r: f64, alpha: f64) -> f64 {
    r * libm::sin(alpha) * libm::exp(-p.kappa0() * r * r / (2.0 * p.v0))
}

/// The linear theory's epicycle amplitude δR̃max = √(v0 δα0²/(2κ0) + δR0²).
pub fn epicycle_amplitude(p: &Params, d_r0: f64, d_alpha0: f64) -> f64 {
    (p.v0 * d_alpha0 * d_alpha0 / (2.0 * p.kappa0()) + d_r0 * d_r0).sqrt()
}

/// The overdamped summary for a parameter set and an initial condition.
#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    pub kappa0: f64,
    pub r_star: Option<f64>,
    pub linear_frequency: Option<f64>,
    /// α_int = θ_int − φ_int, wrapped to (−π, π]
    pub alpha_int: f64,
    /// the invariant's value at the initial condition (None when M ≠ 0: it is not conserved)
    pub invariant: Option<f64>,
    /// δR̃max about (R*, ±π/2), the sign chosen by the sign of sin α_int
    pub epicycle_amplitude: Option<f64>,
}


fn wrap(a: f64) -> f64 {
    libm::atan2(libm::sin(a), libm::cos(a))
}

pub fn summary(p: &Params, ic: &Initial) -> Result<Summary, FieldError> {
    p.validate()?;
    ic.validate()?;
    let alpha = wrap(ic.theta0 - ic.phi0);
    let rs = r_star(p);
    let amp = rs.map(|rs| {
        let a_star = if alpha >= 0.0 { FRAC_PI_2 } else { -FRAC_PI_2 };
        epicycle_amplitude(p, ic.r0 - rs, alpha - a_star)
    })
    .filter(|a| a.is_finite());
    Ok(Summary {
        kappa0: p.kappa0(),
        r_star: rs,
        linear_frequency: linear_frequency(p),
        alpha_int: alpha,
        invariant: (p.torque_m == 0.0 && p.v0 > 0.0)
            .then(|| invariant(p, ic.r0, alpha))
            .filter(|v| v.is_finite()),
        epicycle_amplitude: amp,
    })
}

/// Fig. 7's comparison of the linear theory with the numerics at one initial deviation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LinearAccuracy {
    /// δR̃max of the linear theory
    pub linear: f64,
    /// max_t |R(t) − R*| of the full overdamped model
    pub numerical: f64,
    /// Δ_R = δR̃max / max_t |R(t) − R*| (the paper's ratio)
    pub ratio: f64,
    /// |Δ_R − 1|: the relative deviation drawn at 5 % in Fig. 7
    pub deviation: f64,
}

/// Δ_R for a start at (R* + δR0, π/2 + δα0): integrate the reduced system for `periods` linear
/// periods with tight tolerance and take the largest radial excursion. Needs M = 0 and κ0 > 0.
pub fn linear_accuracy(p: &Params, d_r0: f64, d_alpha0: f64, periods: f64) -> Result<LinearAccuracy, FieldError> {
    p.validate()?;
    let allowed = "needs mu > 0, v0 > 0 (a fixed point R* exists)";
    let rs = r_star(p).ok_or(FieldError { field: "mu", value: format!("{}", p.mu), allowed })?;
    check_range("dR0", d_r0, -rs, 1e4, true, "a finite number > -R*")?;
    check_range("dalpha0", d_alpha0, -PI, PI, false, "a finite number in [-pi, pi]")?;
    check_range("periods", periods, 0.0, 1e4, true, "a finite number in (0, 10000]")?;
    let sys = Reduced::new(p);
    let period = 2.0 * PI / linear_frequency(p).unwrap_or(1.0);
    let t_end = periods * period;
    let mut d = Dopri5::new(0.0, [rs + d_r0, FRAC_PI_2 + d_alpha0], Tolerances { rtol: 1e-12, atol: 1e-13 });
    d.h_max = period / 50.0;
    let mut max_dev = d_r0.abs();
    while d.t < t_end {
        if d.step(&sys, t_end).is_err() {
            break;
        }
        // the excursion is extremal where Ṙ = v0 cos α = 0: sample the step densely
        for k in 1..=16 {
            let t = d.t_prev() + (d.t - d.t_prev()) * k as f64 / 16.0;
            max_dev = max_dev.max((d.interpolate(t)[0] - rs).abs());
        }
    }
    let linear = epicycle_amplitude(p, d_r0, d_alpha0);
    let ratio = if max_dev > 0.0 { linear / max_dev } else { 1.0 };
    Ok(LinearAccuracy { linear, numerical: max_dev, ratio, deviation: (ratio - 1.0).abs() })
}
