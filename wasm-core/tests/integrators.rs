//! The integrators against exact results: convergence orders, DP5's tolerance and step control,
//! dense output.

mod physics_common;

use physics_common::*;
use rototaxis_core::integrate::{rk4_step, Dopri5, Tolerances};
use rototaxis_core::models::{Inertial, Overdamped, System};
use rototaxis_core::params::{InitVelocity, Initial};

fn inertial_end_state(h: f64, t_end: f64) -> [f64; 8] {
    let sys = Inertial::new(fig5(0.15));
    let mut y = sys.initial_state(&fig5_initial());
    let n = (t_end / h).round() as usize;
    for _ in 0..n {
        rk4_step(&sys, &mut y, h);
    }
    y
}

fn dist(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum::<f64>().sqrt()
}

#[test]
fn rk4_converges_at_order_4() {
    let t = 4.0;
    let y: Vec<[f64; 8]> = [0.04, 0.02, 0.01, 0.005].iter().map(|&h| inertial_end_state(h, t)).collect();
    let e1 = dist(&y[0], &y[1]);
    let e2 = dist(&y[1], &y[2]);
    let e3 = dist(&y[2], &y[3]);
    // observed order log2(e(h)/e(h/2)) → 4, from above as the h⁵ term fades
    let (p1, p2) = ((e1 / e2).log2(), (e2 / e3).log2());
    assert!((p1 - 4.0).abs() < 0.2 && (p2 - 4.0).abs() < 0.1 && p2 < p1, "orders {p1} {p2}");
}

#[test]
fn dopri5_converges_at_order_5_and_meets_its_tolerance() {
    let sys = Overdamped::new(fig7());
    let y0 = sys.initial_state(&Initial { r0: 3.0, theta0: 0.7, phi0: 0.0, init_velocity: InitVelocity::Rest });
    let end = |h: f64| {
        let mut d = Dopri5::new(0.0, y0, Tolerances::default());
        for _ in 0..(2.0 / h).round() as usize {
            d.step_fixed(&sys, h);
        }
        d.y
    };
    let y: Vec<[f64; 5]> = [0.1, 0.05, 0.025].iter().map(|&h| end(h)).collect();
    let ratio = dist(&y[0], &y[1]) / dist(&y[1], &y[2]);
    assert!((ratio - 32.0).abs() < 4.0, "error ratio {ratio} (expect 2^5)");
    // adaptive: the global error follows the tolerance
    let adaptive = |rtol: f64| {
        let mut d = Dopri5::new(0.0, y0, Tolerances { rtol, atol: rtol * 1e-2 });
        while d.t < 2.0 {
            d.step(&sys, 2.0).unwrap();
        }
        d.y
    };
    let reference = end(0.001);
    let e6 = dist(&adaptive(1e-6), &reference);
    let e9 = dist(&adaptive(1e-9), &reference);
    assert!(e9 < e6 / 100.0 && e9 < 1e-7, "e(1e-6) = {e6:e}, e(1e-9) = {e9:e}");
}

/// ẏ = −k ⊙ (y − target): a linear relaxation whose right-hand side is known at every start.
struct Relax<const N: usize> {
    k: [f64; N],
    target: [f64; N],
}

impl<const N: usize> System<N> for Relax<N> {
    fn rhs(&self, y: &[f64; N], dy: &mut [f64; N]) {
        for i in 0..N {
            dy[i] = -self.k[i] * (y[i] - self.target[i]);
        }
    }
}

#[test]
fn dopri5s_first_step_is_hairers_first_guess() {
    // Hairer, Nørsett & Wanner, II.4: with sc_i = atol + rtol |y0_i|, d0 = ‖y0/sc‖, d1 = ‖f0/sc‖,
    // the first trial step is 0.01 d0/d1, or 1e-6 when either norm is below 1e-5, and never above
    // h_max. A first step that small is accepted, so after one step t is that h.
    let first = |sys: &Relax<2>, y0: [f64; 2], tol: Tolerances, h_max: f64| {
        let mut d = Dopri5::new(0.0, y0, tol);
        d.h_max = h_max;
        d.step(sys, 10.0).unwrap();
        assert_eq!(d.stats.rejected, 0);
        d.t
    };
    let tol = Tolerances { rtol: 1e-6, atol: 1e-9 };
    let decay = Relax { k: [1.0, 3.0], target: [0.0, 0.0] };
    let y0: [f64; 2] = [2.0, 1e-3];
    let sc = y0.map(|y| tol.atol + tol.rtol * y.abs());
    let f0 = [-2.0, -3e-3];
    let d0 = ((y0[0] / sc[0]).powi(2) + (y0[1] / sc[1]).powi(2)).sqrt();
    let d1 = ((f0[0] / sc[0]).powi(2) + (f0[1] / sc[1]).powi(2)).sqrt();
    let guess = 0.01 * d0 / d1;
    // both components weigh in: the guess lies between their own, 0.01 and 0.01/3
    assert!(guess > 0.01 / 3.0 + 1e-3 && guess < 0.01 - 1e-3, "{guess}");
    let h = first(&decay, y0, tol, f64::INFINITY);
    assert!((h / guess - 1.0).abs() < 1e-14, "first step {h}, the rule gives {guess}");
    // another tolerance weighs the components otherwise
    let loose = Tolerances { rtol: 1e-3, atol: 1e-3 };
    let sc = y0.map(|y| loose.atol + loose.rtol * y.abs());
    let d0 = ((y0[0] / sc[0]).powi(2) + (y0[1] / sc[1]).powi(2)).sqrt();
    let d1 = ((f0[0] / sc[0]).powi(2) + (f0[1] / sc[1]).powi(2)).sqrt();
    assert!((first(&decay, y0, loose, f64::INFINITY) / (0.01 * d0 / d1) - 1.0).abs() < 1e-14);
    // capped by h_max
    assert_eq!(first(&decay, y0, tol, 1e-3), 1e-3);
    // at y0 = 0 (d0 = 0) and at rest (f0 = 0, d1 = 0): 1e-6
    let towards_one = Relax { k: [1.0, 2.0], target: [1.0, 1.0] };
    assert_eq!(first(&towards_one, [0.0, 0.0], tol, f64::INFINITY), 1e-6);
    assert_eq!(first(&towards_one, [1.0, 1.0], tol, f64::INFINITY), 1e-6);
}

/// ẏ = −y²: blows up nowhere forwards, but a first stage of a huge start overflows.
struct Quadratic;

impl System<1> for Quadratic {
    fn rhs(&self, y: &[f64; 1], dy: &mut [f64; 1]) {
        dy[0] = -y[0] * y[0];
    }
}

#[test]
fn dopri5_counts_its_work_and_its_tolerance_is_relative_and_per_component() {
    // every trial step costs six evaluations after the first (FSAL), accepted or rejected
    let decay = Relax { k: [1.0, 1.0], target: [0.0, 0.0] };
    let tol = Tolerances { rtol: 1e-10, atol: 1e-20 };
    let mut d = Dopri5::new(0.0, [1.0, 1.0], tol);
    d.h = 1.0; // far too long a first trial for 1e-10
    d.step(&decay, 10.0).unwrap();
    assert!(d.stats.rejected >= 2, "{:?}", d.stats);
    assert_eq!(d.stats.accepted, 1);
    assert_eq!(d.stats.rhs_evals, 1 + 6 * (d.stats.rejected + 1));
    // relative: the same problem at 1000 times the scale takes the same steps (atol negligible)
    // and the RMS norm: two equal components take the steps of one
    let times = |y0: f64, two: bool| {
        let mut t = Vec::new();
        if two {
            let mut d = Dopri5::new(0.0, [y0, y0], tol);
            while d.t < 5.0 {
                d.step(&decay, 5.0).unwrap();
                t.push(d.t);
            }
        } else {
            let mut d = Dopri5::new(0.0, [y0], tol);
            while d.t < 5.0 {
                d.step(&Relax { k: [1.0], target: [0.0] }, 5.0).unwrap();
                t.push(d.t);
            }
        }
        t
    };
    let one = times(1.0, false);
    assert!(one.len() > 20);
    assert_eq!(times(1.0, true), one);
    let scaled = times(1000.0, true);
    assert_eq!(scaled.len(), one.len());
    assert!(scaled.iter().zip(&one).all(|(a, b)| (a - b).abs() < 1e-6 * b), "{scaled:?} against {one:?}");
}

#[test]
fn dopri5_keeps_the_step_it_wanted_after_a_step_clipped_to_the_stop() {
    // a last step clipped to t_stop leaves the next step at the larger of the step wanted
    // before and the clipped step times the controller's factor (at most 5; a smooth decay at
    // rtol 1e-2 has an error far below 1.7e-6 of a step of 0.04, so the factor is 5)
    let decay = Relax { k: [1.0], target: [0.0] };
    let tol = Tolerances { rtol: 1e-2, atol: 1e-4 };
    let mut d = Dopri5::new(0.0, [1.0], tol);
    d.h = 0.05;
    d.step(&decay, 0.04).unwrap();
    assert_eq!((d.t, d.h), (0.04, 0.04 * 5.0));
    // a tiny clipped step keeps the step wanted before it
    let wanted = d.h;
    d.step(&decay, 0.04 + 1e-3).unwrap();
    assert_eq!(d.h, wanted);
}

#[test]
fn dopri5_shrinks_a_non_finite_trial_tenfold_until_it_gives_up() {
    // from y = 1e100 a step of 1 overflows in its first stages (y² = 1e200, then 1e400); each
    // non-finite trial is retried at a tenth, until the step falls below 1e-14 max(1, |t|): there
    // the integration stops with NonFinite at the start time, and no step taken
    for t0 in [0.0, 30.0] {
        let mut d = Dopri5::new(t0, [1e100], Tolerances::default());
        d.h = 1.0;
        let e = d.step(&Quadratic, t0 + 1.0).unwrap_err();
        assert_eq!(e, rototaxis_core::integrate::IntegrationError::NonFinite { t: t0 });
        let floor = 1e-14 * f64::max(1.0, t0);
        let (mut h, mut trials) = (1.0f64, 0);
        while h >= floor {
            h *= 0.1;
            trials += 1;
        }
        assert_eq!((d.stats.rejected, d.stats.accepted, d.t), (trials, 0, t0), "t0 = {t0}");
        assert!(d.h < floor && d.h >= 0.1 * floor, "t0 = {t0}: last trial {}", d.h);
    }
}

#[test]
fn dense_output_matches_the_steps_to_fourth_order() {
    let sys = Overdamped::new(fig7());
    let y0 = sys.initial_state(&Initial { r0: 3.0, theta0: 0.7, phi0: 0.0, init_velocity: InitVelocity::Rest });
    let mut d = Dopri5::new(0.0, y0, Tolerances { rtol: 1e-11, atol: 1e-12 });
    d.h_max = 0.5;
    d.step(&sys, 10.0).unwrap();
    d.step(&sys, 10.0).unwrap();
    let tm = 0.5 * (d.t_prev() + d.t);
    let dense = d.interpolate(tm);
    let mut fine = y0;
    let n = 20000;
    for _ in 0..n {
        rk4_step(&sys, &mut fine, tm / n as f64);
    }
    assert!(dist(&dense, &fine) < 1e-8, "{:e}", dist(&dense, &fine));
}
