//! One shooting window: the model integrated from a fitted state through the sample times, by
//! classical RK4 with fixed substeps (a smooth function of the parameters, so that the finite
//! differences of the fit's Jacobian are clean; an adaptive step is not).

use crate::integrate::rk4_step;
use crate::models::{Inertial, Overdamped};
use crate::params::{ModelKind, Params};
use crate::step_limit::{limit, Scheme};

/// The largest substep, in units of 1/ω: RK4's error at it is far below any measured noise.
pub const H_ACCURACY: f64 = 0.005;
/// The most substeps one simulation takes (a parameter set so stiff that it needs more is refused).
pub const STEPS_MAX: u64 = 20_000_000;

/// The components of a window's fitted state: inertial [x, y, vx, vy, φ, φ̇] (the initial
/// velocities fitted with it), overdamped [x, y, φ].
pub fn state_dim(model: ModelKind) -> usize {
    match model {
        ModelKind::Inertial => 6,
        ModelKind::Overdamped => 3,
    }
}

/// The substep for `p` on a stretch of track within radius `r_max`: `accuracy` in units of the
/// fastest smooth rate (`smooth_rate`), or half RK4's stability limit where the swimmer is light
/// and stiff.
pub fn substep(p: &Params, model: ModelKind, r_max: f64, accuracy: f64) -> f64 {
    let stable = limit(p, model, 2.0 * r_max + 2.0 * p.l, Scheme::Rk4, 0.0);
    (0.5 * stable).min(accuracy / smooth_rate(p, model, r_max))
}

/// The fastest rate at which the state turns, within radius `r_max`: 1, the rotation |ω|, the
/// spin |ω + M/γ_R| the internal torque drives, and, with inertia, the pendulum in φ that the
/// torque of eq. (4) makes of eq. (2) about alignment, J φ̈ = −(m/2) μ̃ l ω² R (φ − θ), at the angular frequency
/// ω_p = |ω| √(2 |μ̃| R / l) (J = m l²/4), counted at a third: H_ACCURACY was measured where
/// R ≤ 4, ω_p ≤ 3 (shoot's test, 2.3e-8), and a swimmer escaping to R = 300 swings 9 times faster.
pub fn smooth_rate(p: &Params, model: ModelKind, r_max: f64) -> f64 {
    let spin = (p.omega + p.torque_m / p.gamma_r).abs();
    let pendulum = match model {
        ModelKind::Inertial => p.omega.abs() * libm::sqrt(2.0 * p.mu.abs() * r_max / p.l) / 3.0,
        ModelKind::Overdamped => 0.0,
    };
    1f64.max(p.omega.abs()).max(spin).max(pendulum)
}

/// The fitted states at `times` (`times[0]` is the window's start, where the state is `s0`), or
/// None if the integration left the finite numbers or would take more than `STEPS_MAX` steps.
pub fn simulate(model: ModelKind, p: &Params, s0: &[f64], times: &[f64], h_max: f64) -> Option<Vec<f64>> {
    let d = state_dim(model);
    let span = times.last()? - times[0];
    if !(h_max > 0.0) || span / h_max > STEPS_MAX as f64 {
        return None;
    }
    let mut out = Vec::with_capacity(times.len() * d);
    out.extend_from_slice(&s0[..d]);
    match model {
        ModelKind::Inertial => {
            let sys = Inertial::new(*p);
            let [x, y, vx, vy, phi, w] = [s0[0], s0[1], s0[2], s0[3], s0[4], s0[5]];
            let mut u = [x, y, vx, vy, phi, w, libm::cos(phi), libm::sin(phi)];
            for pair in times.windows(2) {
                advance(&sys, &mut u, pair[1] - pair[0], h_max);
                out.extend_from_slice(&u[..6]);
            }
        }
        ModelKind::Overdamped => {
            let sys = Overdamped::new(*p);
            let mut u = [s0[0], s0[1], s0[2], libm::cos(s0[2]), libm::sin(s0[2])];
            for pair in times.windows(2) {
                advance(&sys, &mut u, pair[1] - pair[0], h_max);
                out.extend_from_slice(&u[..3]);
            }
        }
    }
    out.iter().all(|v| v.is_finite()).then_some(out)
}

/// Integrate over `dt` in equal substeps of at most `h_max`.
fn advance<S: crate::system::System<N>, const N: usize>(sys: &S, u: &mut [f64; N], dt: f64, h_max: f64) {
    let n = (dt / h_max).ceil().max(1.0) as usize;
    let h = dt / n as f64;
    for _ in 0..n {
        rk4_step(sys, u, h);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::Initial;
    use crate::trajectory::{trajectory, Method, TrajectorySettings};

    /// The window's RK4 against the core's adaptive trajectory at tight tolerances (a converged
    /// solution, not its own output): the fit's model error is far below any measured noise.
    #[test]
    fn follows_the_converged_trajectory() {
        let p = Params { m: 0.15, ..Params::default() };
        let ic = Initial::default();
        let settings = TrajectorySettings {
            t_end: 20.0,
            samples: 201,
            method: Method::Dopri5 { rtol: 1e-12, atol: 1e-13, dt_max: 0.05 },
            ..TrajectorySettings::default()
        };
        let (series, failure) = trajectory(&p, &ic, &settings).unwrap();
        assert!(failure.is_none());
        let s0 = Inertial::new(p).initial_state(&ic);
        let got =
            simulate(ModelKind::Inertial, &p, &s0[..6], &series.t, substep(&p, ModelKind::Inertial, 5.0, H_ACCURACY))
                .unwrap();
        let worst = (0..series.t.len())
            .map(|i| (got[6 * i] - series.x[i]).abs().max((got[6 * i + 1] - series.y[i]).abs()))
            .fold(0.0, f64::max);
        // RK4 at h = 0.005 over 20 units of time: 2.3e-8 measured
        assert!(worst < 1e-7, "largest position error {worst:e}");
    }
}
