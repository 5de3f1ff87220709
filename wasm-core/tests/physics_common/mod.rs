//! The parameter sets and the tight trajectories the physics tests share.
// each test file uses some of these
#![allow(dead_code)]

use rototaxis_core::params::{InitVelocity, Initial, ModelKind, Params};
use rototaxis_core::trajectory::{trajectory, Method, Series, TrajectorySettings};
use std::f64::consts::FRAC_PI_4;

/// Fig. 7: μ̃ = 1, m = 1, γ_R = 2, so κ0 = 1/4 and R* = √(v0/κ0) = 2 with v0 = 1.
pub fn fig7() -> Params {
    Params { m: 1.0, mu: 1.0, gamma_r: 2.0, v0: 1.0, gamma: 1.0, ..Params::default() }
}

/// Fig. 5: γ = 0.5 (v0 = 2), γ_R = 0.25, μ̃ = 1.
pub fn fig5(m: f64) -> Params {
    Params { m, gamma: 0.5, v0: 2.0, gamma_r: 0.25, ..Params::default() }
}

pub fn fig5_initial() -> Initial {
    Initial { r0: 2.5, theta0: 0.0, phi0: FRAC_PI_4, init_velocity: InitVelocity::Rest }
}

pub fn tight(model: ModelKind, t_end: f64, samples: usize) -> TrajectorySettings {
    TrajectorySettings {
        model,
        method: Method::Dopri5 { rtol: 1e-12, atol: 1e-13, dt_max: 0.05 },
        t_end,
        samples,
        ..TrajectorySettings::default()
    }
}

pub fn run(p: &Params, ic: &Initial, s: &TrajectorySettings) -> Series {
    let (series, failure) = trajectory(p, ic, s).expect("valid input");
    assert!(failure.is_none(), "{failure:?}");
    series
}

/// Without rotation an internal torque M turns the heading at the constant rate Ω = M/γ_R once
/// φ̇ = Ω (eq. (2)), and eq. (1) is linear in the velocity: in complex form, z = x + iy,
/// m v̇ = −γ v + γ v0 e^(i(φ0 + Ωt)), whose solution from v(0) = v0 e^(iφ0) is
/// v(t) = A e^(iΩt) + (v(0) − A) e^(−γt/m), A = v0 e^(iφ0) / (1 + i mΩ/γ), so
/// z(t) = z0 + A (e^(iΩt) − 1)/(iΩ) + (v(0) − A)(1 − e^(−γt/m)) m/γ: a circle of radius |A|/Ω
/// after a transient. R(t) = |z(t)|.
pub fn turning_swimmer_radius(p: &Params, ic: &Initial, t: f64) -> f64 {
    let mul = |a: (f64, f64), b: (f64, f64)| (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0);
    let div = |a: (f64, f64), b: (f64, f64)| {
        let d = b.0 * b.0 + b.1 * b.1;
        ((a.0 * b.0 + a.1 * b.1) / d, (a.1 * b.0 - a.0 * b.1) / d)
    };
    let w = p.torque_m / p.gamma_r;
    let k = p.gamma / p.m;
    let v_start = (p.v0 * ic.phi0.cos(), p.v0 * ic.phi0.sin());
    let a = div(v_start, (1.0, w / k));
    let circle = div(mul(a, ((w * t).cos() - 1.0, (w * t).sin())), (0.0, w));
    let transient = (1.0 - (-k * t).exp()) / k;
    let x = ic.r0 * ic.theta0.cos() + circle.0 + (v_start.0 - a.0) * transient;
    let y = ic.r0 * ic.theta0.sin() + circle.1 + (v_start.1 - a.1) * transient;
    x.hypot(y)
}
