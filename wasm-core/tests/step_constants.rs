//! The constants of the step rule (step_limit.rs, docs/physics.md "Integrating the maps") sit
//! inside the stability intervals of the schemes as the code runs them: at C/ρ a mode that moves
//! at the rate ρ neither grows nor is lost, and past the scheme's own interval it grows. Each is
//! measured on the kernels themselves (etdrk4_step, exp_heun_step), not on their polynomials.

use rototaxis_core::integrate::{etd, etdrk4_step, exp_heun_step, ExpHeunCoeffs, Split};
use rototaxis_core::models::System;
use rototaxis_core::rng::Rng;
use rototaxis_core::step_limit::{ETDRK4_C, HEUN_C, HEUN_REAL_C, RK4_REAL_C};

/// A mode at the rate ρ: x' = ρ y, y' = −ρ x on the imaginary axis (`decay` false), or x' = −ρ x
/// on the real one; all of it explicit (rate 0), as the torque's oscillation is in the maps.
struct Mode {
    rho: f64,
    decay: bool,
}

impl System<2> for Mode {
    fn rhs(&self, u: &[f64; 2], du: &mut [f64; 2]) {
        self.nonlinear(u, du)
    }
}

impl Split<2> for Mode {
    fn rates(&self) -> [f64; 2] {
        [0.0; 2]
    }
    fn nonlinear(&self, u: &[f64; 2], du: &mut [f64; 2]) {
        *du = if self.decay { [-self.rho * u[0], -self.rho * u[1]] } else { [self.rho * u[1], -self.rho * u[0]] };
    }
}

/// |u| after `steps` ETDRK4 steps of ρh = `rho_h` from |u| = 1.
fn etdrk4_growth(decay: bool, rho_h: f64, steps: usize) -> f64 {
    let m = Mode { rho: 3.0, decay };
    let h = rho_h / m.rho;
    let co = etd::coefficients(&m, h);
    let mut u = [1.0, 0.0];
    for _ in 0..steps {
        etdrk4_step(&m, &co, &mut u, h);
    }
    u[0].hypot(u[1])
}

/// The same for the noise-free exponential Heun step.
fn heun_growth(decay: bool, rho_h: f64, steps: usize) -> f64 {
    let m = Mode { rho: 3.0, decay };
    let h = rho_h / m.rho;
    let co: [ExpHeunCoeffs; 2] = std::array::from_fn(|_| ExpHeunCoeffs::new(0.0, h));
    let mut rng = Rng::stream(1, 0);
    let mut u = [1.0, 0.0];
    for _ in 0..steps {
        exp_heun_step(&m, &co, &mut u, h, &mut rng);
    }
    u[0].hypot(u[1])
}

#[test]
fn etdrk4s_constant_is_inside_rk4s_interval_on_the_imaginary_axis() {
    // at ρh = 2 an oscillation is damped by |R(2i)| = √5/3 = 0.745 a step, never grown (ρ bounds
    // the rates from above: the modes the maps meet sit at ρh well below 2)
    let per_step = etdrk4_growth(false, ETDRK4_C, 100).powf(0.01);
    assert!((per_step - 5f64.sqrt() / 3.0).abs() < 1e-12, "{per_step}");
    // the interval ends at 2√2: just past it the mode grows
    assert!(etdrk4_growth(false, 2.0 * 2f64.sqrt() * 1.02, 2000) > 10.0);
    // the constant keeps 30 % from the end
    assert!(ETDRK4_C <= 0.71 * 2.0 * 2f64.sqrt());
}

#[test]
fn the_classical_constants_are_inside_their_real_intervals() {
    // RK4 on a decay: stable up to ρh = 2.785, Heun up to 2
    assert!(etdrk4_growth(true, RK4_REAL_C, 1000) < 1e-100);
    assert!(etdrk4_growth(true, 2.80, 1000) > 1.0);
    assert!(heun_growth(true, HEUN_REAL_C, 1000) < 1e-100);
    assert!(heun_growth(true, 2.05, 1000) > 1.0);
}

#[test]
fn the_heun_constant_bounds_the_growth_of_an_undamped_oscillation() {
    // Heun grows an undamped oscillation by |R(iρh)| = (1 + (ρh)⁴/4)^½ a step and never decays
    // it: at ρh = 1/2 that is 0.78 % a step (e-folding in 129 steps), which the friction's damping
    // of the modes the maps meet outweighs; twice the constant grows it 16 times faster
    let g = heun_growth(false, HEUN_C, 100);
    assert!((g - (1.0 + HEUN_C.powi(4) / 4.0).powf(50.0)).abs() < 1e-9, "{g}");
    let per_step = g.ln() / 100.0;
    assert!(per_step > 0.0 && per_step < 0.008, "{per_step}");
    let twice = heun_growth(false, 2.0 * HEUN_C, 100).ln() / 100.0;
    assert!(twice > 12.0 * per_step, "{twice} {per_step}");
}
