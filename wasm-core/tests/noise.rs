//! The stochastic schemes against exact results: free diffusion, Heun's method without noise,
//! the heading on the unit circle, repeatability.

mod physics_common;

use physics_common::*;
use rototaxis_core::models::{Inertial, Overdamped, System};
use rototaxis_core::params::{InitVelocity, Initial, Params};
use rototaxis_core::trajectory::TrajectorySettings;

#[test]
fn stochastic_scheme_reproduces_free_diffusion() {
    // v0 = 0, ω = 0, R = 0: the torque vanishes, so ⟨Δx²⟩ = 2 D_t t and ⟨Δφ²⟩ = 2 D_r t exactly
    let (dt_, dr_) = (0.3, 0.7);
    let p = Params { v0: 0.0, omega: 0.0, noise_t: dt_, noise_r: dr_, mu: 0.0, ..Params::default() };
    let sys = Overdamped::new(p);
    let (t_end, h, runs) = (2.0, 0.01, 4000);
    let (mut sx, mut sp) = (0.0, 0.0);
    for k in 0..runs {
        let mut rng = rototaxis_core::rng::Rng::stream(9, k);
        let mut y = sys.initial_state(&Initial { r0: 0.0, theta0: 0.0, phi0: 0.0, init_velocity: InitVelocity::Rest });
        for _ in 0..(t_end / h) as usize {
            rototaxis_core::integrate::heun_step(&sys, &mut y, h, &mut rng);
        }
        sx += y[0] * y[0];
        sp += y[2] * y[2];
    }
    let (vx, vp) = (sx / runs as f64, sp / runs as f64);
    // 4000 samples: relative standard error of a variance √(2/4000) ≈ 2.2 %
    assert!((vx / (2.0 * dt_ * t_end) - 1.0).abs() < 0.08, "{vx}");
    assert!((vp / (2.0 * dr_ * t_end) - 1.0).abs() < 0.08, "{vp}");
    let mut du = [0.0; 5];
    sys.rhs(&[0.0, 0.0, 0.0, 1.0, 0.0], &mut du);
    assert_eq!(du, [0.0; 5]);
}

/// ẏ = −y: a system without noise (the trait's default amplitudes), solved by e^{−t}.
struct Decay;

impl System<1> for Decay {
    fn rhs(&self, y: &[f64; 1], dy: &mut [f64; 1]) {
        dy[0] = -y[0];
    }
}

#[test]
fn the_stochastic_step_of_a_system_without_noise_is_heuns_method() {
    // with σ = 0 the predictor-corrector is the trapezoidal Heun method: one step multiplies
    // by 1 − h + h²/2, the global error is O(h²), and no random number is drawn
    let mut rng = rototaxis_core::rng::Rng::new(5);
    let mut y = [1.0];
    rototaxis_core::integrate::heun_step(&Decay, &mut y, 0.1, &mut rng);
    assert!((y[0] - 0.905).abs() < 1e-15, "{}", y[0]);
    assert_eq!(rng.next_u64(), rototaxis_core::rng::Rng::new(5).next_u64());
    let mut error = |n: usize| {
        let mut y = [1.0];
        for _ in 0..n {
            rototaxis_core::integrate::heun_step(&Decay, &mut y, 1.0 / n as f64, &mut rng);
        }
        (y[0] - (-1.0f64).exp()).abs()
    };
    let order = (error(40) / error(80)).log2();
    assert!((order - 2.0).abs() < 0.05, "order {order}");
}

#[test]
fn the_noisy_swimmers_heading_stays_a_unit_vector_at_angle_phi() {
    // the noise kicks φ̇ (inertial) or φ (overdamped), never cos φ and sin φ: each stochastic
    // step brings them back, to the unit circle (inertial: Heun's drift of |n̂| alone would be
    // (hφ̇)⁴/8 a step) or to (cos φ, sin φ) themselves (overdamped)
    let p = Params { noise_t: 0.02, noise_r: 0.5, ..fig5(0.15) };
    let mut rng = rototaxis_core::rng::Rng::new(3);
    let inertial = Inertial::new(p);
    let mut y = inertial.initial_state(&Initial { r0: 1.0, theta0: 0.3, phi0: 0.2, init_velocity: InitVelocity::Rest });
    y[5] = 3.0; // a fast turn: h φ̇ = 0.03
    for _ in 0..2000 {
        rototaxis_core::integrate::heun_step(&inertial, &mut y, 0.01, &mut rng);
    }
    assert!((y[6] * y[6] + y[7] * y[7] - 1.0).abs() < 1e-14, "|n̂|² = {}", y[6] * y[6] + y[7] * y[7]);
    let overdamped = Overdamped::new(p);
    let mut y =
        overdamped.initial_state(&Initial { r0: 1.0, theta0: 0.3, phi0: 0.2, init_velocity: InitVelocity::Rest });
    for _ in 0..2000 {
        rototaxis_core::integrate::heun_step(&overdamped, &mut y, 0.01, &mut rng);
    }
    assert!((y[3] - y[2].cos()).abs() < 1e-15 && (y[4] - y[2].sin()).abs() < 1e-15, "{y:?}");
}

#[test]
fn noisy_runs_repeat_bit_for_bit() {
    let p = Params { noise_t: 0.01, noise_r: 0.02, seed: 42, ..fig5(0.15) };
    let s = TrajectorySettings { t_end: 20.0, samples: 201, ..TrajectorySettings::default() };
    let a = run(&p, &fig5_initial(), &s);
    let b = run(&p, &fig5_initial(), &s);
    assert_eq!(a, b);
    let c = run(&Params { seed: 43, ..p }, &fig5_initial(), &s);
    assert_ne!(a.r, c.r);
}
