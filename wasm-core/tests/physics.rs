//! The core against the paper's exact results (never against its own earlier output).

use rototaxis_core::classify::{self, ClassifySettings, Grid, MapMethod, Outcome, TileRect};
use rototaxis_core::integrate::{rk4_step, Dopri5, Tolerances};
use rototaxis_core::limit_cycles::{self, Branch};
use rototaxis_core::models::{Inertial, Overdamped, System};
use rototaxis_core::overdamped;
use rototaxis_core::params::{InitVelocity, Initial, ModelKind, Params};
use rototaxis_core::trajectory::{trajectory, Method, Series, TrajectorySettings};
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

/// Fig. 7: μ̃ = 1, m = 1, γ_R = 2, so κ0 = 1/4 and R* = √(v0/κ0) = 2 with v0 = 1.
fn fig7() -> Params {
    Params { m: 1.0, mu: 1.0, gamma_r: 2.0, v0: 1.0, gamma: 1.0, ..Params::default() }
}

/// Fig. 5: γ = 0.5 (v0 = 2), γ_R = 0.25, μ̃ = 1.
fn fig5(m: f64) -> Params {
    Params { m, gamma: 0.5, v0: 2.0, gamma_r: 0.25, ..Params::default() }
}

fn fig5_initial() -> Initial {
    Initial { r0: 2.5, theta0: 0.0, phi0: FRAC_PI_4, init_velocity: InitVelocity::Rest }
}

fn tight(model: ModelKind, t_end: f64, samples: usize) -> TrajectorySettings {
    TrajectorySettings {
        model,
        method: Method::Dopri5 { rtol: 1e-12, atol: 1e-13, dt_max: 0.05 },
        t_end,
        samples,
        ..TrajectorySettings::default()
    }
}

fn run(p: &Params, ic: &Initial, s: &TrajectorySettings) -> Series {
    let (series, failure) = trajectory(p, ic, s).expect("valid input");
    assert!(failure.is_none(), "{failure:?}");
    series
}

// ---- overdamped: the invariant, the fixed point and its frequency ----

#[test]
fn overdamped_invariant_is_conserved_to_1e9_over_t200() {
    let p = fig7();
    for (r0, theta0, phi0) in [(2.3, FRAC_PI_2 + 0.4, 0.0), (5.0, FRAC_PI_4, 0.0), (1.2, 0.3, 2.0)] {
        let ic = Initial { r0, theta0, phi0, init_velocity: InitVelocity::Rest };
        let s = run(&p, &ic, &tight(ModelKind::Overdamped, 200.0, 4001));
        let i0 = overdamped::invariant(&p, r0, theta0 - phi0);
        let worst = (0..s.len())
            .map(|k| ((overdamped::invariant(&p, s.r[k], s.theta[k] - s.phi[k]) - i0) / i0).abs())
            .fold(0.0, f64::max);
        assert!(worst < 1e-9, "relative drift {worst:e} from R={r0}");
    }
}

#[test]
fn overdamped_fixed_point_stays_put() {
    for p in [fig7(), Params { v0: 2.5, gamma_r: 0.5, m: 0.6, ..fig7() }] {
        let rs = overdamped::r_star(&p).unwrap();
        assert!((rs - (p.v0 / p.kappa0()).sqrt()).abs() < 1e-15);
        let ic = Initial { r0: rs, theta0: FRAC_PI_2, phi0: 0.0, init_velocity: InitVelocity::Rest };
        let s = run(&p, &ic, &tight(ModelKind::Overdamped, 200.0, 201));
        let worst = s.r.iter().map(|r| (r - rs).abs()).fold(0.0, f64::max);
        assert!(worst < 1e-9 * rs, "R drifted by {worst:e}");
    }
}

#[test]
fn no_fixed_point_without_a_rototactic_torque_or_a_swimming_speed() {
    // R* = √(v0/κ0) and √(2κ0 v0) exist for κ0 > 0 and v0 > 0 alone, and only where finite
    let none = |p: Params, what: &str| {
        p.validate().unwrap();
        assert_eq!(overdamped::r_star(&p), None, "R* {what}");
        assert_eq!(overdamped::linear_frequency(&p), None, "frequency {what}");
        let s = overdamped::summary(&p, &Initial::default()).unwrap();
        assert_eq!((s.r_star, s.linear_frequency, s.epicycle_amplitude), (None, None, None), "summary {what}");
    };
    none(Params { v0: 0.0, ..fig7() }, "at v0 = 0");
    // nor is there an invariant without swimming (eq. 12 divides by v0)
    assert_eq!(overdamped::summary(&Params { v0: 0.0, ..fig7() }, &Initial::default()).unwrap().invariant, None);
    none(Params { mu: 0.0, ..fig7() }, "at μ̃ = 0");
    none(Params { mu: -0.5, ..fig7() }, "at μ̃ < 0");
    none(Params { mu: -0.5, v0: 0.0, ..fig7() }, "at μ̃ < 0, v0 = 0");
    // a denormal μ̃: κ0 ≈ 1e-310, so v0/κ0 overflows
    let p = Params { mu: 1e-310, ..fig7() };
    p.validate().unwrap();
    assert_eq!(overdamped::r_star(&p), None);
    // a tiny γ_R: κ0 = 5e305 is finite, R* tiny, 2κ0 v0 overflows
    let p = Params { gamma_r: 1e-306, v0: 1e3, ..fig7() };
    p.validate().unwrap();
    assert!(overdamped::r_star(&p).unwrap() > 0.0);
    assert_eq!(overdamped::linear_frequency(&p), None);
}

#[test]
fn the_summary_measures_a_start_from_the_nearer_fixed_point() {
    // α_int = θ − φ wrapped to (−π, π]; δR̃max = √(v0 δα²/(2κ0) + δR²) about (R*, +π/2) when
    // sin α_int ≥ 0 and about (R*, −π/2) otherwise; I from eq. (12)
    let p = Params { v0: 1.5, ..fig7() };
    let rs = (p.v0 / p.kappa0()).sqrt();
    for (r, th, ph, alpha) in [(2.0, 2.9, 0.4, 2.5), (3.1, -0.2, 1.1, -1.3), (1.2, 3.0, -3.0, 6.0 - 2.0 * PI)] {
        let s = overdamped::summary(&p, &Initial { r0: r, theta0: th, phi0: ph, init_velocity: InitVelocity::Rest })
            .unwrap();
        assert!((s.alpha_int - alpha).abs() < 1e-14, "α_int {} against {alpha}", s.alpha_int);
        let d_alpha = alpha - FRAC_PI_2.copysign(alpha);
        let amplitude = (p.v0 * d_alpha * d_alpha / (2.0 * p.kappa0()) + (r - rs) * (r - rs)).sqrt();
        assert!((s.epicycle_amplitude.unwrap() - amplitude).abs() < 1e-14, "δR̃max at α = {alpha}");
        let invariant = r * alpha.sin() * (-p.kappa0() * r * r / (2.0 * p.v0)).exp();
        assert!((s.invariant.unwrap() - invariant).abs() < 1e-14);
        assert_eq!((s.r_star, s.kappa0), (Some(rs), p.kappa0()));
    }
}

/// The period of R(t) − R* from its upward zero crossings (interpolated linearly; at a zero of
/// a sinusoid the curvature vanishes, so this is accurate to the sampling's third order).
fn measured_frequency(s: &Series, centre: f64) -> f64 {
    let mut crossings = Vec::new();
    for k in 1..s.len() {
        let (a, b) = (s.r[k - 1] - centre, s.r[k] - centre);
        if a < 0.0 && b >= 0.0 {
            crossings.push(s.t[k - 1] + (s.t[k] - s.t[k - 1]) * (-a) / (b - a));
        }
    }
    assert!(crossings.len() >= 3, "too few oscillations");
    let periods = (crossings.len() - 1) as f64;
    2.0 * PI * periods / (crossings[crossings.len() - 1] - crossings[0])
}

#[test]
fn small_oscillations_about_r_star_have_frequency_sqrt_2_kappa0_v0() {
    // v0 = 1 (the paper's √(2κ0)) and v0 ≠ 1 (√(2κ0 v0))
    for p in [fig7(), Params { v0: 2.5, gamma_r: 0.5, m: 0.6, ..fig7() }] {
        let rs = overdamped::r_star(&p).unwrap();
        let w = overdamped::linear_frequency(&p).unwrap();
        assert!((w - (2.0 * p.kappa0() * p.v0).sqrt()).abs() < 1e-15);
        let ic = Initial { r0: rs * (1.0 + 1e-5), theta0: FRAC_PI_2, phi0: 0.0, init_velocity: InitVelocity::Rest };
        let t_end = 12.0 * 2.0 * PI / w;
        let s = run(&p, &ic, &tight(ModelKind::Overdamped, t_end, 24001));
        let measured = measured_frequency(&s, rs);
        assert!(((measured - w) / w).abs() < 1e-4, "measured {measured}, theory {w}");
    }
}

#[test]
fn linear_theory_is_exact_in_the_small_amplitude_limit() {
    let p = fig7();
    let a = overdamped::linear_accuracy(&p, 2e-4, 1e-4, 3.0).unwrap();
    assert!(a.deviation < 2e-3, "{a:?}");
    // and the paper's claim: within 5 % for ±10 % deviations (on the grid's corners at least)
    let rs = overdamped::r_star(&p).unwrap();
    for (dr, da) in [(0.1 * rs, 0.0), (-0.1 * rs, 0.0), (0.0, 0.1 * PI), (0.0, -0.1 * PI)] {
        let a = overdamped::linear_accuracy(&p, dr, da, 3.0).unwrap();
        assert!(a.deviation < 0.05, "{dr} {da}: {a:?}");
        assert_eq!(a.failure, None);
    }
}

/// The largest |R − R*| on the orbit through (R0, α0), from the invariant alone: the orbit is
/// the level set I(R, α) = I(R0, α0) of eq. (12), and R is extremal where Ṙ = v0 cos α = 0, at
/// α = π/2, where R e^(−κ0R²/(2v0)) = I(R0, α0). Its two roots, one each side of R*, by bisection.
fn exact_excursion(p: &Params, r0: f64, alpha0: f64) -> f64 {
    let rs = overdamped::r_star(p).unwrap();
    let level = overdamped::invariant(p, r0, alpha0);
    let g = |r: f64| r * (-p.kappa0() * r * r / (2.0 * p.v0)).exp() - level;
    let root = |mut a: f64, mut b: f64| {
        // g(R*) > 0 is the maximum; g < 0 at the far end
        for _ in 0..200 {
            let mid = 0.5 * (a + b);
            if (g(mid) > 0.0) == (g(a) > 0.0) {
                a = mid;
            } else {
                b = mid;
            }
        }
        0.5 * (a + b)
    };
    let (inner, outer) = (root(rs, 0.0), root(rs, 50.0 * rs));
    (rs - inner).max(outer - rs)
}

#[test]
fn the_numerical_excursion_is_the_invariants() {
    // Fig. 7's numerator and denominator: δR̃max of the linear theory exactly, max |R − R*| of
    // the full model against the level set of eq. (12), for small and large deviations
    for p in [fig7(), Params { v0: 1.7, gamma_r: 0.7, ..fig7() }] {
        let rs = overdamped::r_star(&p).unwrap();
        for (dr, da) in [(0.05, 0.0), (-0.3, 0.0), (0.0, 0.2), (0.2, -0.35), (-0.25, 0.3)] {
            let (d_r0, d_alpha0) = (dr * rs, da * PI);
            let a = overdamped::linear_accuracy(&p, d_r0, d_alpha0, 3.0).unwrap();
            let exact = exact_excursion(&p, rs + d_r0, FRAC_PI_2 + d_alpha0);
            assert!((a.numerical - exact).abs() < 1e-7 * rs, "{dr}, {da}: {} against {exact}", a.numerical);
            let linear = (p.v0 * d_alpha0 * d_alpha0 / (2.0 * p.kappa0()) + d_r0 * d_r0).sqrt();
            assert!((a.linear - linear).abs() < 1e-15 * rs);
            assert!(
                (a.ratio - linear / a.numerical).abs() < 1e-15 && (a.deviation - (a.ratio - 1.0).abs()).abs() < 1e-15
            );
        }
        // from α = π/2 the start is one extreme of R and the other is half an orbit away: three
        // quarters of the linear period reach it
        for dr in [0.08, -0.12] {
            let a = overdamped::linear_accuracy(&p, dr * rs, 0.0, 0.75).unwrap();
            let exact = exact_excursion(&p, rs + dr * rs, FRAC_PI_2);
            assert!((a.numerical - exact).abs() < 1e-7 * rs, "{dr} in 0.75 periods: {} against {exact}", a.numerical);
        }
        // the run is as long as asked: from below R* the far extreme is the larger, reached
        // after half an orbit; 0.6 linear periods reach it, 0.3 do not (R has not yet passed
        // R* + |δR0|, so the start's own deviation is the largest)
        let d_r0 = -0.05 * rs;
        let far = exact_excursion(&p, rs + d_r0, FRAC_PI_2);
        assert!(far > 1.01 * d_r0.abs());
        let a = overdamped::linear_accuracy(&p, d_r0, 0.0, 0.6).unwrap();
        assert!((a.numerical - far).abs() < 1e-7 * rs, "0.6 periods: {} against {far}", a.numerical);
        let a = overdamped::linear_accuracy(&p, d_r0, 0.0, 0.3).unwrap();
        assert!((a.numerical - d_r0.abs()).abs() < 1e-12 * rs, "0.3 periods: {} against {}", a.numerical, d_r0.abs());
        // at the fixed point itself there is no excursion: the ratio is 1, the deviation 0
        let a = overdamped::linear_accuracy(&p, 0.0, 0.0, 3.0).unwrap();
        assert_eq!((a.linear, a.numerical, a.ratio, a.deviation), (0.0, 0.0, 1.0, 0.0));
    }
}

#[test]
fn the_portrait_shows_the_fixed_point_and_the_start() {
    // R from 0 to max(2.6 R*, 1.25 R_int, 1); a grid of 1 to 2048 cells a side, else an error
    // naming n
    let at = |p: &Params, r0: f64| overdamped::portrait(p, &Initial { r0, ..Initial::default() }, 8, 8).unwrap().r_max;
    let p = fig7(); // R* = 2
    assert_eq!(at(&p, 1.0), 5.2);
    assert_eq!(at(&p, 6.0), 7.5);
    assert_eq!(at(&Params { mu: 0.0, ..p }, 0.4), 1.0);
    assert_eq!(at(&Params { v0: 0.01, ..p }, 0.2), 1.0); // R* = 0.2
    for (nr, na, field, value) in [(0, 8, "nr", 0), (8, 0, "na", 0), (2049, 8, "nr", 2049), (8, 2049, "na", 2049)] {
        let e = overdamped::portrait_grid(&p, 5.0, -PI, PI, nr, na).unwrap_err();
        assert_eq!((e.field, e.value), (field, value.to_string()));
        assert_eq!(e.allowed, "an integer in [1, 2048]");
    }
    assert_eq!(overdamped::portrait_grid(&p, 5.0, -PI, PI, 2048, 1).unwrap().len(), 2048 * 3);
    assert_eq!(overdamped::portrait_grid(&p, 5.0, -PI, PI, 1, 2048).unwrap().len(), 2048 * 3);
    // each cell holds eq. (12)'s I and eqs. (10)-(11)'s flow at its centre, row 0 the smallest R
    let p = Params { v0: 1.3, omega: 0.9, ..fig7() };
    let (nr, na, r_max, a0, a1) = (5, 7, 4.0, -2.0, 2.5);
    let grid = overdamped::portrait_grid(&p, r_max, a0, a1, nr, na).unwrap();
    let k0 = p.kappa0();
    for i in 0..nr {
        for j in 0..na {
            let r = r_max * (i as f64 + 0.5) / nr as f64;
            let a = a0 + (a1 - a0) * (j as f64 + 0.5) / na as f64;
            let cell = &grid[3 * (i * na + j)..3 * (i * na + j) + 3];
            let want =
                [r * a.sin() * (-k0 * r * r / (2.0 * p.v0)).exp(), p.v0 * a.cos(), (k0 * r - p.v0 / r) * a.sin()];
            for (got, want) in cell.iter().zip(want) {
                assert!((got - want).abs() < 1e-14, "cell ({i}, {j}): {got} against {want}");
            }
        }
    }
    // κ0 < 0: far out the invariant overflows, and is drawn as ±f64::MAX by the sign of sin α
    let repelled = Params { mu: -1.0, ..fig7() };
    let grid = overdamped::portrait_grid(&repelled, 200.0, -PI, PI, 4, 4).unwrap();
    let far_row = &grid[3 * 12..];
    let signs: Vec<f64> = far_row.chunks(3).map(|cell| cell[0]).collect();
    assert_eq!(signs, [-f64::MAX, -f64::MAX, f64::MAX, f64::MAX]);
    let portrait = overdamped::portrait(&p, &Initial { r0: 1.0, ..Initial::default() }, 4, 6).unwrap();
    let rm = portrait.r_max;
    assert_eq!(portrait.r_centres, [0.125 * rm, 0.375 * rm, 0.625 * rm, 0.875 * rm]);
    for (j, a) in portrait.alpha_centres.iter().enumerate() {
        assert!((a - (-PI + PI * (2 * j + 1) as f64 / 6.0)).abs() < 1e-15);
    }
}

#[test]
fn a_fig7_block_is_the_linear_accuracy_at_its_cell_centres() {
    // cell (col, row) of an nx × ny grid over (δR0/R*, δα0/π) ∈ [x0, x1] × [y0, y1] holds
    // |Δ_R − 1| at its centre, row 0 the smallest δα0; a block is that part of the whole grid
    let p = fig7();
    let rs = overdamped::r_star(&p).unwrap();
    let (bounds, nx, ny, periods) = ((-0.2, 0.3, -0.1, 0.25), 3, 4, 2.0);
    let whole = overdamped::accuracy_tile(&p, bounds, nx, ny, (0, 0, nx, ny), periods).unwrap();
    assert_eq!(whole.codes, vec![overdamped::CELL_OK; nx * ny]);
    for row in 0..ny {
        for col in 0..nx {
            let x = -0.2 + 0.5 * (col as f64 + 0.5) / nx as f64;
            let y = -0.1 + 0.35 * (row as f64 + 0.5) / ny as f64;
            let want = overdamped::linear_accuracy(&p, x * rs, y * PI, periods).unwrap().deviation;
            let got = whole.values[row * nx + col];
            assert!((got - want).abs() < 1e-15, "cell ({col}, {row}): {got} against {want}");
        }
    }
    let block = overdamped::accuracy_tile(&p, bounds, nx, ny, (1, 2, 2, 2), periods).unwrap();
    assert_eq!(block.values, [whole.values[7], whole.values[8], whole.values[10], whole.values[11]]);
    // a grid side of 0 or past 1024 names its side; a block outside its grid or an empty one
    // names rect; a bound outside [-0.99, 10] names itself; no fixed point names μ̃
    for (nx, ny, field) in [(0, 4, "nx"), (3, 0, "ny"), (1025, 4, "nx"), (3, 1025, "ny")] {
        let e = overdamped::accuracy_tile(&p, bounds, nx, ny, (0, 0, 1, 1), periods).unwrap_err();
        assert_eq!((e.field, e.allowed.as_str()), (field, "an integer in [1, 1024]"));
    }
    for (nx, ny, rect) in [
        (3, 4, (0, 0, 0, 1)),
        (3, 4, (0, 0, 1, 0)),
        (3, 4, (2, 0, 2, 1)),
        (3, 4, (0, 3, 1, 2)),
        (3, 4, (1, 0, 3, 1)),
        (3, 4, (0, 1, 1, 4)),
    ] {
        let e = overdamped::accuracy_tile(&p, bounds, nx, ny, rect, periods).unwrap_err();
        assert_eq!(e.field, "rect", "{nx}x{ny}, {rect:?}");
    }
    assert!(overdamped::accuracy_tile(&p, bounds, 1024, 1024, (1023, 1023, 1, 1), 0.5).is_ok());
    assert!(overdamped::accuracy_tile(&p, bounds, 3, 4, (1, 1, 2, 3), 0.5).is_ok());
    for (k, field) in ["x_min", "x_max", "y_min", "y_max"].into_iter().enumerate() {
        let mut b = [-0.2, 0.3, -0.1, 0.25];
        b[k] = -1.0;
        let e = overdamped::accuracy_tile(&p, (b[0], b[1], b[2], b[3]), 3, 4, (0, 0, 1, 1), periods).unwrap_err();
        assert_eq!(e.field, field);
    }
    let e = overdamped::accuracy_tile(&Params { mu: -0.5, ..p }, bounds, 3, 4, (0, 0, 1, 1), periods).unwrap_err();
    assert_eq!(e.field, "mu");
}

#[test]
fn a_linear_accuracy_run_that_cannot_finish_says_so() {
    // a start a hair from the centre, where α̇ ∝ v0/R: the adaptive step underflows at once, so
    // the maximum over the run so far is no result and must not be read as one
    let p = fig7();
    let rs = overdamped::r_star(&p).unwrap();
    let a = overdamped::linear_accuracy(&p, -rs * (1.0 - 1e-15), 1.5, 3.0).unwrap();
    assert!(a.failure.is_some(), "{a:?}");
}

#[test]
fn an_integration_error_says_what_stopped_it_and_when() {
    use rototaxis_core::integrate::{all_finite, IntegrationError};
    for (e, text) in [
        (IntegrationError::StepSizeUnderflow { t: 2.5 }, "step size underflow at t = 2.5"),
        (IntegrationError::NonFinite { t: 7.25 }, "non-finite state at t = 7.25"),
        (IntegrationError::StepBudget { t: 40.0 }, "step budget exhausted at t = 40"),
    ] {
        assert_eq!(e.to_string(), text);
        assert_eq!(serde_json::to_value(e).unwrap(), text);
        assert_eq!(e.time().to_string(), text.rsplit(' ').next().unwrap());
    }
    assert!(all_finite(&[1.0, -2.0, 0.0]));
    for bad in [[1.0, f64::NAN, 0.0], [f64::INFINITY, 0.0, 0.0], [0.0, 0.0, f64::NEG_INFINITY]] {
        assert!(!all_finite(&bad), "{bad:?}");
    }
}

// ---- convergence order ----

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
    // before and the clipped step times the controller's factor (at most 10; a smooth decay at
    // rtol 1e-2 has an error far below 1.7e-6 of a step of 0.04, so the factor is 10)
    let decay = Relax { k: [1.0], target: [0.0] };
    let tol = Tolerances { rtol: 1e-2, atol: 1e-4 };
    let mut d = Dopri5::new(0.0, [1.0], tol);
    d.h = 0.05;
    d.step(&decay, 0.04).unwrap();
    assert_eq!((d.t, d.h), (0.04, 0.04 * 10.0));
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

// ---- Fig. 5: the circular limit cycle ----

#[test]
fn fig5_heavy_swimmer_settles_on_the_circle_of_radius_b() {
    let p = fig5(0.15);
    let circle = limit_cycles::circles(&p).into_iter().find(|c| c.branch == Branch::BPlus).unwrap();
    assert!((circle.b - 2.582).abs() < 1e-3);
    let s = run(&p, &fig5_initial(), &tight(ModelKind::Inertial, 800.0, 8001));
    let tail = &s.r[s.len() - 500..];
    for r in tail {
        assert!((r - circle.b).abs() < 1e-6, "R = {r}, b = {}", circle.b);
    }
    // phase-locked: θ̇ = φ̇ = ω0 and θ − φ = Δ (mod 2π)
    let k = s.len() - 1;
    assert!((s.theta_dot[k] - circle.omega0).abs() < 1e-6);
    assert!((s.phi_dot[k] - circle.omega0).abs() < 1e-6);
    let lag = (s.theta[k] - s.phi[k] - circle.delta).rem_euclid(2.0 * PI);
    assert!(lag.min(2.0 * PI - lag) < 1e-6);
}

#[test]
fn fig5_light_swimmer_stays_epicyclic() {
    let s = run(&fig5(0.05), &fig5_initial(), &tight(ModelKind::Inertial, 800.0, 8001));
    let tail = &s.r[s.len() - 1000..];
    let (lo, hi) = tail.iter().fold((f64::MAX, f64::MIN), |(a, b), &r| (a.min(r), b.max(r)));
    let mean = tail.iter().sum::<f64>() / tail.len() as f64;
    assert!((hi - lo) / mean > 0.10, "R oscillates by only {}", (hi - lo) / mean);
    assert!(hi < 10.0, "stays confined");
}

// ---- limit cycles and their stability ----

fn parameter_sets() -> Vec<Params> {
    vec![
        fig5(0.15),
        fig5(0.05),
        Params::default(),
        Params { m: 0.3, mu: 0.6, l: 1.4, gamma: 0.8, gamma_r: 0.35, v0: 1.7, omega: 1.3, ..Params::default() },
        Params { torque_m: 0.05, ..fig5(0.15) },
        Params { torque_m: -0.1, mu: 0.5, ..Params::default() },
    ]
}

#[test]
fn every_circle_satisfies_the_three_stationary_equations() {
    for p in parameter_sets() {
        let cs = limit_cycles::circles(&p);
        assert!(!cs.is_empty(), "{p:?}");
        for c in &cs {
            for r in limit_cycles::residuals(&p, c) {
                assert!(r.abs() < 1e-12, "{c:?} residual {r:e}");
            }
            assert!((c.b - c.r0).abs() < 1e-12 * c.r0, "eq. (22): b = R0");
            // off the circle the residuals are the equations' own: each is linear in R0, so a
            // radius δ too large leaves δ(−m ω0², γ(ω0 − ω), (m/2)μ̃lω² sin Δ)
            let d = 0.01 * c.r0;
            let off = limit_cycles::residuals(&p, &limit_cycles::Circle { r0: c.r0 + d, ..*c });
            let want = [
                -p.m * c.omega0 * c.omega0 * d,
                p.gamma * (c.omega0 - p.omega) * d,
                p.torque_coefficient() * c.delta.sin() * d,
            ];
            for (got, want) in off.iter().zip(want) {
                assert!((got - want).abs() < 1e-10 * (1.0 + want.abs()), "{c:?}: {got} against {want}");
            }
        }
    }
}

#[test]
fn the_b_branches_are_born_together_where_g_first_touches_zero() {
    // R0 = R* needs g(ω0) = m²ω0⁴ + γ²(ω0 − ω)² − γ²v0κ0 = 0: B− and B+ exist once γ²v0κ0
    // passes min_w [m²w⁴ + γ²(w − ω)²] and are born together at its minimiser w*. The minimum
    // here by a ternary search of that convex function, not by the code's root of g'.
    let base = Params { m: 1.3, gamma: 0.7, omega: 0.9, v0: 1.2, l: 1.1, gamma_r: 0.8, ..Params::default() };
    let h = |w: f64| base.m * base.m * w.powi(4) + base.gamma * base.gamma * (w - base.omega).powi(2);
    let (mut a, mut b) = (0.0, base.omega);
    for _ in 0..200 {
        let (x1, x2) = (a + (b - a) / 3.0, b - (b - a) / 3.0);
        if h(x1) < h(x2) {
            b = x2;
        } else {
            a = x1;
        }
    }
    let (w_star, h_star) = (0.5 * (a + b), h(0.5 * (a + b)));
    // κ0 = (m/2)μ̃lω²/γ_R: the μ̃ that puts γ²v0κ0 at h* (1 ± 10⁻⁴)
    let (g2, w2) = (base.gamma * base.gamma, base.omega * base.omega);
    let at = |factor: f64| {
        let kappa0 = h_star * factor / (g2 * base.v0);
        Params { mu: 2.0 * kappa0 * base.gamma_r / (base.m * base.l * w2), ..base }
    };
    let branches = |p: &Params| limit_cycles::circles(p).iter().map(|c| c.branch).collect::<Vec<_>>();
    assert_eq!(branches(&at(1.0 - 1e-4)), [Branch::A]);
    let p = at(1.0 + 1e-4);
    let cs = limit_cycles::circles(&p);
    assert_eq!(cs.iter().map(|c| c.branch).collect::<Vec<_>>(), [Branch::A, Branch::BMinus, Branch::BPlus]);
    let (minus, plus) = (cs[1].omega0, cs[2].omega0);
    assert!(minus < w_star && w_star < plus && plus - minus < 0.01, "ω0± = {minus}, {plus} about w* = {w_star}");
}

#[test]
fn the_circles_of_the_mirror_image_turn_the_other_way() {
    // the reflection y ↦ −y (θ, φ ↦ −θ, −φ) maps eqs. (1)-(2) at (ω, M) onto themselves at
    // (−ω, −M): each circle keeps R0 and b, and ω0 and Δ change sign
    let mut sets = parameter_sets();
    sets.push(Params { omega: 0.3, mu: 0.8, gamma_r: 2.0, ..Params::default() });
    // fast rotation, a light swimmer: |ω| beyond √(v0κ0) + 1
    sets.push(Params { m: 0.05, mu: 1.0, l: 1.0, gamma: 1.0, v0: 1.0, omega: 3.0, gamma_r: 0.5, ..Params::default() });
    for p in sets {
        let mirror = Params { omega: -p.omega, torque_m: -p.torque_m, ..p };
        let (cs, ms) = (limit_cycles::circles(&p), limit_cycles::circles(&mirror));
        assert_eq!(cs.len(), ms.len(), "{p:?}");
        for (c, m) in cs.iter().zip(&ms) {
            let near = |a: f64, b: f64| (a - b).abs() < 1e-9 * (1.0 + a.abs());
            let wrap = |a: f64| libm::atan2(a.sin(), a.cos());
            assert_eq!(c.branch, m.branch);
            assert!(near(c.r0, m.r0) && near(c.b, m.b) && near(c.omega0, -m.omega0), "{c:?} against {m:?}");
            assert!(
                near(wrap(c.delta), wrap(-m.delta)) || near(c.delta.abs(), std::f64::consts::PI),
                "{c:?} against {m:?}"
            );
        }
    }
}

#[test]
fn b_minus_is_the_slower_circle_and_b_plus_the_faster() {
    // docs/physics.md: R0 = R*, ω0 the root of g with the smaller ω0/ω (B−) and the larger (B+),
    // at fast and at slow rotation (where the first bracket of the roots is at its smallest),
    // turning either way
    let mut sets = parameter_sets();
    sets.push(Params { omega: 0.3, mu: 0.8, gamma_r: 2.0, ..Params::default() });
    // fast rotation, a light swimmer: |ω| beyond √(v0κ0) + 1
    sets.push(Params { m: 0.05, mu: 1.0, l: 1.0, gamma: 1.0, v0: 1.0, omega: 3.0, gamma_r: 0.5, ..Params::default() });
    for p in sets.into_iter().filter(|p| p.torque_m == 0.0).flat_map(|p| [p, Params { omega: -p.omega, ..p }]) {
        let cs = limit_cycles::circles(&p);
        let at = |b: Branch| cs.iter().find(|c| c.branch == b).map(|c| c.omega0 / p.omega);
        let (minus, plus) = (at(Branch::BMinus).unwrap(), at(Branch::BPlus).unwrap());
        assert!(minus < plus, "{p:?}: ω0/ω of B− {minus}, of B+ {plus}");
    }
}

#[test]
fn a_small_circle_with_an_internal_torque_is_found() {
    // lengths ×λ (R, l, v0; γ_R and M ×λ²) scale every circle by λ: at λ = 0.05 the circles
    // of Fig. 5 with M lie well inside R0 < 1, where the scan must reach too
    let p = Params { torque_m: 0.05, ..fig5(0.15) };
    let lam = 0.05;
    let q =
        Params { l: p.l * lam, v0: p.v0 * lam, gamma_r: p.gamma_r * lam * lam, torque_m: p.torque_m * lam * lam, ..p };
    let (cs, qs) = (limit_cycles::circles(&p), limit_cycles::circles(&q));
    assert!(!cs.is_empty());
    assert_eq!(cs.len(), qs.len());
    for (c, d) in cs.iter().zip(&qs) {
        assert!((d.r0 - lam * c.r0).abs() < 1e-9 * c.r0 && (d.omega0 - c.omega0).abs() < 1e-9, "{c:?} against {d:?}");
    }
}

#[test]
fn no_circles_without_rotation_or_swimming() {
    // the circles of eq. (22) are those of the rotating fluid: none at ω = 0, even with an
    // internal torque, and none at v0 = 0
    for p in [
        Params { omega: 0.0, ..fig5(0.15) },
        Params { omega: 0.0, torque_m: 0.05, ..fig5(0.15) },
        Params { v0: 0.0, torque_m: 0.05, ..fig5(0.15) },
    ] {
        assert_eq!(limit_cycles::circles(&p), [], "{p:?}");
    }
}

#[test]
fn the_branches_are_named_as_in_docs_physics_md() {
    for (b, name) in [(Branch::A, "A"), (Branch::BMinus, "B-"), (Branch::BPlus, "B+"), (Branch::Torque, "M")] {
        assert_eq!(b.name(), name);
        assert_eq!(serde_json::to_value(b).unwrap(), name);
    }
}

#[test]
fn branches_of_docs_physics_md() {
    let p = fig5(0.15);
    let cs = limit_cycles::circles(&p);
    let a = cs.iter().find(|c| c.branch == Branch::A).unwrap();
    assert!((a.r0 - p.gamma * p.v0 / (p.m * p.omega * p.omega)).abs() < 1e-14);
    assert_eq!(a.omega0, p.omega);
    let rs = overdamped::r_star(&p).unwrap();
    for b in cs.iter().filter(|c| c.branch != Branch::A) {
        assert!((b.r0 - rs).abs() < 1e-14, "B± lie on R*");
    }
    // no B branches for μ̃ ≤ 0
    assert!(limit_cycles::circles(&Params { mu: -0.5, ..p }).iter().all(|c| c.branch == Branch::A));
}

#[test]
fn the_papers_matrix_in_paper_units_is_ours() {
    // eq. (23) exactly as printed, valid for γv0 = l = ω = 1
    let p = Params { m: 0.15, gamma: 0.5, v0: 2.0, gamma_r: 0.25, l: 1.0, omega: 1.0, ..Params::default() };
    for c in limit_cycles::circles(&p) {
        let (r0, w0, sd, cd, m, g, mu) = (c.r0, c.omega0, c.delta.sin(), c.delta.cos(), p.m, p.gamma, p.mu);
        let damp = [[-g / m, 2.0 * r0 * w0, 0.0], [-2.0 * w0 / r0, -g / m, 0.0], [0.0, 0.0, -4.0 * p.gamma_r / m]];
        let stiff = [
            [w0 * w0, -sd / m, sd / m],
            [-g * (w0 - 1.0) / (m * r0), -cd / (m * r0), cd / (m * r0)],
            [-2.0 * mu * sd, -2.0 * mu * r0 * cd, 2.0 * mu * r0 * cd],
        ];
        let a = limit_cycles::linear_matrix(&p, &c);
        for i in 0..3 {
            for j in 0..3 {
                assert!((a[(3 + i, j)] - stiff[i][j]).abs() < 1e-13, "K[{i}][{j}]");
                assert!((a[(3 + i, 3 + j)] - damp[i][j]).abs() < 1e-13, "C[{i}][{j}]");
            }
        }
    }
}

#[test]
fn matrix_and_numerical_jacobian_give_the_same_eigenvalues() {
    for p in parameter_sets() {
        for st in limit_cycles::stability(&p).unwrap() {
            assert_eq!((st.eigenvalues.len(), st.eigenvalues_numerical.len()), (6, 6));
            for (a, b) in st.eigenvalues.iter().zip(&st.eigenvalues_numerical) {
                assert!((a.re - b.re).abs() < 1e-6 && (a.im - b.im).abs() < 1e-6, "{a:?} vs {b:?}");
            }
            // the zero mode δθ = δφ
            assert!(st.eigenvalues.iter().any(|e| e.re.hypot(e.im) < 1e-9), "{:?}", st.eigenvalues);
        }
    }
}

#[test]
fn fig5_circle_is_stable_and_the_transitions_bracket_it() {
    let p = fig5(0.15);
    let st = limit_cycles::stability(&p).unwrap();
    let bplus = st.iter().find(|s| s.circle.branch == Branch::BPlus).unwrap();
    assert_eq!(bplus.stable, Some(true));
    let ts = limit_cycles::transitions(&p, 0.01, 1.0, 200).unwrap();
    let bt: Vec<_> = ts.iter().filter(|t| t.branch == Branch::BPlus).collect();
    assert_eq!(bt.len(), 2, "{ts:?}");
    let (lower, upper) = (bt[0], bt[1]);
    assert!(lower.m < 0.15 && 0.15 < upper.m && upper.m < 1.0);
    assert_eq!(lower.direction, "stabilizes");
    assert_eq!(upper.direction, "destabilizes");
    for t in bt {
        let re = limit_cycles::re_lambda_star(&p, Branch::BPlus, t.m).unwrap();
        assert!(re.abs() < 1e-9, "Re λ* at m* = {re:e}");
    }
    // m = 0.05 is below m*: the circle is unstable, as Fig. 5 (left) shows
    assert!(lower.m > 0.05);
    // a scan reports the crossings inside its range alone, each once, however fine
    let b_plus = |m_min: f64, m_max: f64, n: usize| {
        let ts = limit_cycles::transitions(&p, m_min, m_max, n).unwrap();
        ts.into_iter().filter(|t| t.branch == Branch::BPlus).map(|t| t.m).collect::<Vec<_>>()
    };
    assert!(b_plus(0.1, 0.8, 50).is_empty());
    let only_lower = b_plus(0.06, 0.1, 8);
    assert_eq!(only_lower.len(), 1);
    assert!((only_lower[0] - lower.m).abs() < 1e-9);
    let only_upper = b_plus(0.5, 0.9, 400);
    assert_eq!(only_upper.len(), 1);
    assert!((only_upper[0] - upper.m).abs() < 1e-9);
}

// ---- classification (Fig. 4) ----

#[test]
fn cells_well_inside_the_fig4_domains() {
    let s = ClassifySettings::default();
    let cases = [
        (0.2, 2.5, -2.5, Outcome::Confined),
        (0.2, 1.5, 2.4, Outcome::Confined),
        (0.08, 5.0, -2.0, Outcome::Confined),
        (0.2, 9.0, 0.0, Outcome::Escaped),
        (0.4, 8.0, 1.0, Outcome::Escaped),
    ];
    for (m, r0, phi0, expected) in cases {
        let p = Params { m, gamma_r: 0.2, ..Params::default() };
        let ic = Initial { r0, theta0: 0.0, phi0, init_velocity: InitVelocity::Rest };
        let c = classify::classify(&p, &ic, &s, 0).unwrap();
        assert_eq!(c.outcome, expected, "m={m} R={r0} φ={phi0}");
        if expected == Outcome::Escaped {
            assert!(c.value > 0.0 && c.value < s.t_end && c.steps < 8000, "stops at the cut-off");
        }
    }
    // a confined cell of the m = 0.2 panel ends on the B+ circle, R0 = R* = 2, up to the ETDRK4
    // error of the maps' step, which falls as dt⁴ (about 1.2e-5 at dt = 0.09, 16 times less at half
    // of it; classical RK4's is 5.4e-6: away from stiffness ETDRK4's error constant is larger)
    let p = Params { m: 0.2, gamma_r: 0.2, ..Params::default() };
    let ic = Initial { r0: 2.5, theta0: 0.0, phi0: -2.5, init_velocity: InitVelocity::Rest };
    let off = |dt: f64| {
        let s = ClassifySettings { dt, ..s };
        (classify::classify(&p, &ic, &s, 0).unwrap().r_final - 2.0).abs()
    };
    let (coarse, fine) = (off(0.09), off(0.045));
    assert!(coarse < 2e-5, "{coarse}");
    assert!((coarse / fine - 16.0).abs() < 2.0, "fourth order: {}", coarse / fine);
}

#[test]
fn overdamped_swimmers_never_escape() {
    let p = Params { m: 0.4, gamma_r: 0.2, ..Params::default() };
    let s = ClassifySettings { model: ModelKind::Overdamped, ..ClassifySettings::default() };
    let g = Grid { nx: 12, ny: 10, ..Grid::default() };
    let tile = classify::compute_tile(&p, &g, &TileRect::whole(&g), &s).unwrap();
    assert!(tile.codes.iter().all(|&c| c == 0));
}

#[test]
fn tiles_do_not_depend_on_how_the_grid_is_cut() {
    let p = Params { m: 0.1, gamma_r: 0.2, ..Params::default() };
    let s = ClassifySettings { t_end: 80.0, ..ClassifySettings::default() };
    let g = Grid { nx: 20, ny: 18, ..Grid::default() };
    let whole = classify::compute_tile(&p, &g, &TileRect::whole(&g), &s).unwrap();
    for (cols, rows) in [(7u32, 5u32), (20, 1), (3, 18)] {
        for threads in [1, 3] {
            let rects = classify::mosaic::tiles(&g, cols, rows);
            assert_eq!(rects.iter().map(|r| r.len()).sum::<usize>(), 20 * 18);
            let m = classify::mosaic::mosaic(&p, &g, &s, &rects, threads).unwrap();
            assert_eq!(m.codes, whole.codes);
            assert!(m.values.iter().zip(&whole.values).all(|(a, b)| a.to_bits() == b.to_bits()));
        }
    }
}

#[test]
fn a_chunked_tile_equals_a_whole_one() {
    let p = Params { m: 0.15, gamma_r: 0.2, ..Params::default() };
    let s = ClassifySettings { t_end: 50.0, ..ClassifySettings::default() };
    let g = Grid { nx: 16, ny: 16, ..Grid::default() };
    let whole = classify::compute_tile(&p, &g, &TileRect::whole(&g), &s).unwrap();
    let mut job = classify::TileJob::new(&p, &g, &TileRect::whole(&g), &s).unwrap();
    let mut chunks = 0;
    while !job.run(3000) {
        chunks += 1;
    }
    assert!(chunks > 3);
    assert_eq!(job.tile, whole);
    // the batch stops taking cells once its budget is spent: cells that all stay in take n
    // steps each and finish together, LANES at a time, so a budget of n is one batch
    let (_, near) = beside_b_plus(&p, 4, 3, 0.02);
    let full = ClassifySettings { early: classify::EarlyStop::OFF, ..s };
    let (n, _) = full.steps(&p);
    let mut job = classify::TileJob::new(&p, &near, &TileRect::whole(&near), &full).unwrap();
    assert!(!job.run(n));
    assert_eq!((job.cells_done(), job.tile.steps), (classify::LANES, classify::LANES as u64 * n));
    // the adaptive kernel too: a chunk ends once its budget of steps is spent
    let s = ClassifySettings { method: classify::MapMethod::Dopri5, ..s };
    let whole = classify::compute_tile(&p, &g, &TileRect::whole(&g), &s).unwrap();
    let mut job = classify::TileJob::new(&p, &g, &TileRect::whole(&g), &s).unwrap();
    let mut chunks = 0;
    while !job.run(3000) {
        chunks += 1;
    }
    assert!(chunks > 3, "{chunks} chunks of {} steps", whole.steps);
    assert_eq!(job.tile, whole);
}

#[test]
fn a_chunk_of_the_cell_by_cell_path_stops_once_its_budget_is_spent() {
    // overdamped and noisy maps go cell by cell: an overdamped cell integrated (no shortcut) never
    // escapes here, so each takes exactly n = ⌈T/dt⌉ steps, and a chunk of budget b finishes
    // ⌈b/n⌉ cells (at least b steps, stopping as soon as they are spent); the chunks add up to the
    // whole tile, steps included
    let p = Params { m: 0.15, gamma_r: 0.2, ..Params::default() };
    let g = Grid { nx: 4, ny: 3, ..Grid::default() };
    let overdamped = ClassifySettings {
        model: ModelKind::Overdamped,
        t_end: 20.0,
        early: classify::EarlyStop::OFF,
        ..ClassifySettings::default()
    };
    let (n, _) = overdamped.steps(&p);
    let whole = classify::compute_tile(&p, &g, &TileRect::whole(&g), &overdamped).unwrap();
    assert_eq!(whole.steps, 12 * n);
    let mut job = classify::TileJob::new(&p, &g, &TileRect::whole(&g), &overdamped).unwrap();
    assert!(!job.run(n));
    assert_eq!(job.cells_done(), 1);
    assert!(!job.run(2 * n + 1));
    assert_eq!(job.cells_done(), 4);
    assert!(!job.run(1));
    assert_eq!((job.cells_done(), job.tile.steps), (5, 5 * n));
    assert!(job.run(u64::MAX) && job.is_done());
    assert_eq!(job.tile, whole);
    // a noisy inertial map, in chunks of a few hundred steps
    let noisy = Params { noise_t: 0.05, seed: 3, ..p };
    let s = ClassifySettings { t_end: 20.0, ..ClassifySettings::default() };
    let whole = classify::compute_tile(&noisy, &g, &TileRect::whole(&g), &s).unwrap();
    let mut job = classify::TileJob::new(&noisy, &g, &TileRect::whole(&g), &s).unwrap();
    let mut chunks = 1;
    while !job.run(300) {
        chunks += 1;
    }
    assert!(chunks > 3, "{chunks} chunks");
    assert_eq!(job.tile, whole);
    assert!(whole.steps > 0 && whole.steps <= 12 * s.steps(&noisy).0);
}

#[test]
fn the_reduced_flow_with_an_internal_torque_is_the_cartesian_models() {
    // eqs. (10)-(11) with M: α̇ = θ̇ − φ̇ = (κ0 R − v0/R) sin α − M/γ_R, read here from the
    // Cartesian right-hand side that is integrated
    let p = Params { mu: 0.7, l: 1.3, omega: 0.9, v0: 1.4, gamma_r: 0.6, torque_m: 0.08, ..Params::default() };
    let od = Overdamped::new(p);
    let reduced = rototaxis_core::models::Reduced::new(&p);
    for (r, th, ph) in [(2.1_f64, 0.4_f64, -1.2_f64), (0.7, -2.5, 0.3)] {
        let u = [r * th.cos(), r * th.sin(), ph, ph.cos(), ph.sin()];
        let mut du = [0.0; 5];
        od.rhs(&u, &mut du);
        let rdot = (u[0] * du[0] + u[1] * du[1]) / r;
        let thdot = (u[0] * du[1] - u[1] * du[0]) / (r * r);
        let (r_dot, alpha_dot) = reduced.velocity(r, th - ph);
        assert!((r_dot - rdot).abs() < 1e-13, "Ṙ {r_dot} against {rdot}");
        assert!((alpha_dot - (thdot - du[2])).abs() < 1e-13, "α̇ {alpha_dot} against {}", thdot - du[2]);
    }
}

#[test]
fn the_three_initial_velocities_at_a_general_start() {
    // docs/physics.md, "Initial velocity": at rest; with the fluid, Ṙ = ω × R and φ̇ = ω; as the
    // overdamped swimmer, Ṙ = v0 n̂ + ω × R (eq. 5) and φ̇ from eq. (6), written here in polar
    // form, φ̇ = ω + (M − (m/2)μ̃lω² R sin(θ − φ))/γ_R
    let p = Params { m: 0.3, mu: 0.6, l: 1.7, omega: 0.8, v0: 1.3, gamma_r: 0.45, torque_m: 0.05, ..Params::default() };
    let model = Inertial::new(p);
    let (r, th, ph) = (2.5_f64, 2.2_f64, -0.9_f64);
    let at = |v| model.initial_state(&Initial { r0: r, theta0: th, phi0: ph, init_velocity: v });
    let close = |a: f64, b: f64, what: &str| assert!((a - b).abs() < 1e-14, "{what}: {a} against {b}");
    let (x, y) = (r * th.cos(), r * th.sin());
    for u in [at(InitVelocity::Rest), at(InitVelocity::Fluid), at(InitVelocity::Swim)] {
        close(u[0], x, "x");
        close(u[1], y, "y");
        close(u[4], ph, "φ");
        close(u[6], ph.cos(), "cos φ");
        close(u[7], ph.sin(), "sin φ");
    }
    assert_eq!([at(InitVelocity::Rest)[2], at(InitVelocity::Rest)[3], at(InitVelocity::Rest)[5]], [0.0; 3]);
    let fluid = at(InitVelocity::Fluid);
    close(fluid[2], -p.omega * y, "fluid ẋ");
    close(fluid[3], p.omega * x, "fluid ẏ");
    close(fluid[5], p.omega, "fluid φ̇");
    let swim = at(InitVelocity::Swim);
    close(swim[2], p.v0 * ph.cos() - p.omega * y, "swimming ẋ");
    close(swim[3], p.v0 * ph.sin() + p.omega * x, "swimming ẏ");
    let torque = p.torque_m - 0.5 * p.m * p.mu * p.l * p.omega * p.omega * r * (th - ph).sin();
    close(swim[5], p.omega + torque / p.gamma_r, "swimming φ̇");
}

// ---- noise ----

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

// ---- trajectories ----

#[test]
fn trajectory_series_are_consistent() {
    let p = fig5(0.15);
    let s = run(&p, &fig5_initial(), &tight(ModelKind::Inertial, 30.0, 3001));
    assert_eq!(s.len(), 3001);
    assert_eq!(s.t[3000], 30.0);
    for k in 0..s.len() {
        assert!((s.r[k] - s.x[k].hypot(s.y[k])).abs() < 1e-12);
        // rotating frame keeps R
        assert!((s.r[k] - s.x_rot[k].hypot(s.y_rot[k])).abs() < 1e-12);
        // eq. (3)
        let tau = -p.torque_coefficient() * s.r[k] * (s.theta[k] - s.phi[k]).sin();
        assert!((s.torque[k] - tau).abs() < 1e-9);
    }
    // unwrapped angles: no jumps of 2π between samples
    for k in 1..s.len() {
        assert!((s.theta[k] - s.theta[k - 1]).abs() < 1.0 && (s.phi[k] - s.phi[k - 1]).abs() < 1.0);
    }
    // Ṙ integrates to R
    let integral: f64 = (1..s.len()).map(|k| 0.5 * (s.r_dot[k] + s.r_dot[k - 1]) * (s.t[k] - s.t[k - 1])).sum();
    assert!((integral - (s.r[3000] - s.r[0])).abs() < 1e-4);
}

#[test]
fn an_escaping_swimmer_stops_at_r_stop() {
    // Fig. 4 (d): R_int = 9, φ_int = 0 escapes
    let p = Params { m: 0.2, gamma_r: 0.2, ..Params::default() };
    let ic = Initial { r0: 9.0, theta0: 0.0, phi0: 0.0, init_velocity: InitVelocity::Rest };
    let s = TrajectorySettings { r_stop: Some(100.0), t_end: 200.0, samples: 2001, ..TrajectorySettings::default() };
    let mut sim = rototaxis_core::trajectory::Simulation::new(&p, &ic, &s).unwrap();
    let mut out = Series::default();
    while sim.advance(200.0, 1000, &mut out) != rototaxis_core::trajectory::Progress::Done {}
    let t = sim.escaped().expect("escapes");
    assert!(t > 0.0 && t < 100.0 && sim.failure().is_none());
    assert!(out.len() < 2001 && *out.r.last().unwrap() < 100.0);
    // and a step budget ends a run as a failure, never a hang
    let tiny = TrajectorySettings { max_steps: 10, ..s };
    let (_, failure) = trajectory(&p, &ic, &tiny).unwrap();
    assert!(matches!(failure, Some(rototaxis_core::integrate::IntegrationError::StepBudget { .. })));
}

#[test]
fn theta_is_unwrapped_through_close_passes_by_the_centre() {
    // Fig. 3: the rosette passes near the rotation centre, where θ turns by almost π quickly
    let p = Params { m: 2.0, mu: 1.0, gamma_r: 1.0, v0: 1.0, gamma: 1.0, ..Params::default() };
    let ic = Initial { r0: 5.0, theta0: FRAC_PI_4, phi0: 0.0, init_velocity: InitVelocity::Rest };
    let page = TrajectorySettings {
        model: ModelKind::Overdamped,
        method: Method::Dopri5 { rtol: 1e-9, atol: 1e-11, dt_max: 0.05 },
        t_end: 60.0,
        samples: 1201,
        ..TrajectorySettings::default()
    };
    let a = run(&p, &ic, &page);
    let fine = TrajectorySettings { method: Method::Rk4 { dt: 0.0005 }, ..page };
    let b = run(&p, &ic, &fine);
    let rmin = a.r.iter().cloned().fold(f64::MAX, f64::min);
    assert!(rmin < 0.3, "the orbit passes close to the centre (R_min = {rmin})");
    let worst = a.theta.iter().zip(&b.theta).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max);
    assert!(worst < 1e-3, "θ differs by {worst} from the fine-step reference");
}

#[test]
fn rk4_and_dopri5_trajectories_agree() {
    let p = fig5(0.15);
    let a = run(&p, &fig5_initial(), &tight(ModelKind::Inertial, 20.0, 201));
    let rk = TrajectorySettings { method: Method::Rk4 { dt: 0.005 }, ..tight(ModelKind::Inertial, 20.0, 201) };
    let b = run(&p, &fig5_initial(), &rk);
    let max_diff = |u: &[f64], v: &[f64]| u.iter().zip(v).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    let (ex, ep) = (max_diff(&a.x, &b.x), max_diff(&a.phi, &b.phi));
    assert!(ex < 1e-7 && ep < 1e-7, "{ex:e} {ep:e}");
}

#[test]
fn the_portrait_knows_its_fixed_point_and_the_orbit_of_the_start() {
    // Fig. 2/3: κ0 = v0 = 1, so R* = 1 and I(R*, π/2) = R* e^(−κ0R*²/2v0) = e^(−1/2)
    let p = Params { m: 2.0, mu: 1.0, l: 1.0, gamma: 1.0, gamma_r: 1.0, v0: 1.0, omega: 1.0, ..Params::default() };
    let ic = rototaxis_core::params::Initial { r0: 5.0, theta0: PI / 4.0, phi0: 0.0, ..Default::default() };
    let pt = overdamped::portrait(&p, &ic, 20, 30).unwrap();
    assert_eq!(pt.r_star, Some(1.0));
    assert!((pt.fixed_point_invariant.unwrap() - (-0.5f64).exp()).abs() < 1e-15);
    // the extent shows R* and the start: max(2.6 R*, 1.25 R_int, 1)
    assert_eq!(pt.r_max, 6.25);
    // eq. (12) at the start: R sin α e^(−κ0 R²/2v0), α = π/4
    let want = 5.0 * (PI / 4.0).sin() * (-12.5f64).exp();
    assert!((pt.level.unwrap() - want).abs() < 1e-18, "{:?}", pt.level);
    assert_eq!((pt.grid.len(), pt.r_centres.len(), pt.alpha_centres.len()), (20 * 30 * 3, 20, 30));
    assert!((pt.r_centres[0] - 6.25 / 40.0).abs() < 1e-15 && (pt.alpha_centres[0] + PI - PI / 30.0).abs() < 1e-15);
    // with an internal torque the invariant is not conserved: no orbit of the start, no level
    let q = Params { torque_m: 0.1, ..p };
    let pt = overdamped::portrait(&q, &ic, 4, 4).unwrap();
    assert_eq!((pt.level, pt.fixed_point_invariant), (None, None));
}

#[test]
fn a_start_beyond_the_cut_off_has_escaped_at_once_in_both_paths() {
    let p = Params { m: 0.2, gamma_r: 0.2, ..Params::default() };
    let s = ClassifySettings { cutoff: 5.0, ..ClassifySettings::default() };
    // scalar path, at every position angle (R² = X² + Y², not only along the X axis), both models
    for model in [ModelKind::Inertial, ModelKind::Overdamped] {
        for theta0 in [0.0, FRAC_PI_2, 2.0, PI, -FRAC_PI_2] {
            let sm = ClassifySettings { model, ..s };
            let c = classify::classify(&p, &Initial { r0: 5.5, theta0, ..Initial::default() }, &sm, 0).unwrap();
            assert_eq!((c.outcome, c.value, c.steps), (Outcome::Escaped, 0.0, 0), "{model:?} θ0 = {theta0}");
            assert!((c.r_final - 5.5).abs() < 1e-14, "{model:?} θ0 = {theta0}: {}", c.r_final);
        }
    }
    // batched path and adaptive kernel: grids whose upper rows start outside R < 5, the lower
    // ones inside, at three position angles
    for (theta0, method) in
        [0.0, FRAC_PI_2, 2.0].into_iter().flat_map(|t| [(t, MapMethod::Rk4), (t, MapMethod::Dopri5)])
    {
        let g = Grid { nx: 4, ny: 10, r_min: 0.0, r_max: 10.0, theta0, ..Grid::default() };
        let t = classify::compute_tile(&p, &g, &TileRect::whole(&g), &ClassifySettings { method, ..s }).unwrap();
        for row in 0..10 {
            let r = g.r(row);
            for col in 0..4 {
                let k = (row * 4 + col) as usize;
                if r > 5.0 {
                    assert_eq!(
                        (t.codes[k], t.values[k]),
                        (Outcome::Escaped as u8, 0.0),
                        "{method:?} θ0 = {theta0} row {row}"
                    );
                } else {
                    assert!(t.values[k] > 0.0, "{method:?} θ0 = {theta0} row {row} col {col}: a start inside runs");
                }
            }
        }
    }
}

#[test]
fn a_swimmer_that_neither_swims_nor_turns_stays_where_it_started_in_every_path() {
    // v0 = ω = M = 0: no force and no torque, every derivative is exactly 0 and the state
    // stays as it started: confined at R(T) = R0 exactly. R0 = 0.01 = ATOL_PER_RTOL puts
    // x where the adaptive kernel's absolute and relative error scales are equal.
    let p = Params { v0: 0.0, omega: 0.0, torque_m: 0.0, m: 0.2, gamma_r: 0.2, ..Params::default() };
    for r0 in [0.01, 0.37, 2.0] {
        let ic = Initial { r0, theta0: 0.0, phi0: 1.0, init_velocity: InitVelocity::Rest };
        for (model, method) in [
            (ModelKind::Inertial, classify::MapMethod::Rk4),
            (ModelKind::Inertial, classify::MapMethod::Dopri5),
            (ModelKind::Overdamped, classify::MapMethod::Rk4),
        ] {
            let s = ClassifySettings { model, method, t_end: 50.0, ..ClassifySettings::default() };
            let c = classify::classify(&p, &ic, &s, 0).unwrap();
            assert_eq!((c.outcome, c.value, c.r_final), (Outcome::Confined, r0, r0), "{model:?} {method:?} R0 = {r0}");
        }
    }
}

/// Without rotation an internal torque M turns the heading at the constant rate Ω = M/γ_R once
/// φ̇ = Ω (eq. (2)), and eq. (1) is linear in the velocity: in complex form, z = x + iy,
/// m v̇ = −γ v + γ v0 e^(i(φ0 + Ωt)), whose solution from v(0) = v0 e^(iφ0) is
/// v(t) = A e^(iΩt) + (v(0) − A) e^(−γt/m), A = v0 e^(iφ0) / (1 + i mΩ/γ), so
/// z(t) = z0 + A (e^(iΩt) − 1)/(iΩ) + (v(0) − A)(1 − e^(−γt/m)) m/γ: a circle of radius |A|/Ω
/// after a transient. R(t) = |z(t)|.
fn turning_swimmer_radius(p: &Params, ic: &Initial, t: f64) -> f64 {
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

#[test]
fn a_swimmer_turned_by_its_internal_torque_without_rotation_circles_as_the_exact_solution() {
    let p = Params { omega: 0.0, torque_m: 0.1, ..Params::default() };
    // Swim starts with v = v0 n̂ and φ̇ = M/γ_R (eqs. (5)-(6) at ω = 0)
    for ic in [
        Initial { r0: 3.0, theta0: 0.0, phi0: 1.0, init_velocity: InitVelocity::Swim },
        Initial { r0: 0.5, theta0: 2.0, phi0: -2.5, init_velocity: InitVelocity::Swim },
    ] {
        for t_end in [7.3, 40.0] {
            let exact = turning_swimmer_radius(&p, &ic, t_end);
            let s = ClassifySettings {
                t_end,
                cutoff: 50.0,
                early: classify::EarlyStop::OFF,
                ..ClassifySettings::default()
            };
            let error = |method, rtol, dt| {
                let c = classify::classify(&p, &ic, &ClassifySettings { method, rtol, dt, ..s }, 0).unwrap();
                assert_eq!(c.outcome, Outcome::Confined, "{method:?} T = {t_end}");
                (c.value - exact).abs()
            };
            // the adaptive kernel, from its first step on (the heading turns at once): within
            // 10 rtol of the exact R(T) (measured: 1.5 to 7 rtol, T = 7.3 and 40), falling with rtol
            let (loose, tight) = (error(MapMethod::Dopri5, 1e-6, 0.1), error(MapMethod::Dopri5, 1e-10, 0.1));
            assert!(loose < 1e-5 && tight < 1e-9, "{ic:?} T = {t_end}: DP5 errors {loose:e}, {tight:e}");
            assert!(tight < loose / 1000.0, "{ic:?} T = {t_end}: DP5 errors {loose:e}, {tight:e}");
            // RK4 is fourth order: halving dt divides its error by 2⁴ (measured 15.7 to 16.1)
            let (coarse, fine) = (error(MapMethod::Rk4, 1e-6, 0.01), error(MapMethod::Rk4, 1e-6, 0.005));
            assert!(
                coarse < 1e-9 && (14.0..18.0).contains(&(coarse / fine)),
                "{ic:?} T = {t_end}: RK4 errors {coarse:e}, {fine:e}"
            );
        }
    }
}

#[test]
fn a_swimmer_that_circles_out_past_a_small_cut_off_and_back_has_escaped_at_its_crossing() {
    // the exact circle of the turning swimmer (ω = 0, Ω = M/γ_R = 1, radius 0.28) from R = 0.05
    // reaches R = 0.555 and comes back: with the cut-off at 0.5 (below 1, where R² and R differ
    // in order) it escaped at its first crossing, though it is inside again at T
    let p = Params { omega: 0.0, v0: 0.3, torque_m: 0.2, ..Params::default() };
    let g = Grid {
        nx: 1,
        ny: 1,
        r_min: 0.04,
        r_max: 0.06,
        phi_min: FRAC_PI_2 - 0.01,
        phi_max: FRAC_PI_2 + 0.01,
        init_velocity: InitVelocity::Swim,
        ..Grid::default()
    };
    let ic = g.initial(0, 0);
    let s = ClassifySettings {
        t_end: 6.0,
        cutoff: 0.5,
        dt: 0.01,
        early: classify::EarlyStop::OFF,
        ..ClassifySettings::default()
    };
    let radius = |t: f64| turning_swimmer_radius(&p, &ic, t);
    assert!(radius(s.t_end) < 0.4, "inside again at T: {}", radius(s.t_end));
    // the first crossing, by bisection on the exact solution (R rises through 0.5 to 0.555 at t = 3)
    let (mut lo, mut hi) = (0.0, 3.0);
    assert!(radius(hi) > 0.5);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if radius(mid) > 0.5 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    // the crossing is interpolated linearly in R within the step: h²R''/8 off at most
    for (method, off) in [(MapMethod::Rk4, 1e-4), (MapMethod::Dopri5, 2e-3)] {
        let settings = ClassifySettings { method, rtol: 1e-8, ..s };
        let t = classify::compute_tile(&p, &g, &TileRect::whole(&g), &settings).unwrap();
        assert_eq!(t.codes[0], Outcome::Escaped as u8, "{method:?}");
        assert!((t.values[0] - lo).abs() < off, "{method:?}: escaped at {}, crossing at {lo}", t.values[0]);
        let c = classify::classify(&p, &ic, &settings, 0).unwrap();
        assert_eq!((c.outcome, c.value), (Outcome::Escaped, t.values[0]), "{method:?}: one cell is its map cell");
    }
}

#[test]
fn a_rotation_stiffer_than_any_step_is_solved_by_etdrk4_and_refused_for_rk4() {
    // J = m l²/4 = 1e-104: γ_R/J = 2e103, and the internal torque M = 1e-104 gives φ̈ = 1 at rest.
    // One classical RK4 step of h = 1 multiplies φ̇ by about (hγ_R/J)^k at its k-th stage: φ̈
    // overflows, while the position, three stages from it, crosses the cut-off finite. Such a
    // step is no longer taken: RK4's limit holds γ_R/J (2/2e103, which T = 1 cannot afford, so the
    // run is refused naming t), and ETDRK4 solves the friction exactly: with μ̃ = ω = 0 and
    // M/γ_R = 5e-104 the swimmer runs straight out along its heading, accelerating from rest.
    let p = Params { m: 1.0, l: 2e-52, mu: 0.0, omega: 0.0, v0: 2.0, torque_m: 1e-104, ..Params::default() };
    assert!(p.validate().is_ok());
    let s = ClassifySettings {
        t_end: 1.0,
        dt: 0.05,
        cutoff: 5.0,
        early: classify::EarlyStop::OFF,
        ..ClassifySettings::default()
    };
    let ic = Initial { r0: 4.8, theta0: 0.0, phi0: 0.0, init_velocity: InitVelocity::Fluid };
    let rk4 = ClassifySettings { method: classify::MapMethod::Rk4, ..s };
    assert_eq!(classify::classify(&p, &ic, &rk4, 0).unwrap_err().field, "t");
    let c = classify::classify(&p, &ic, &s, 0).unwrap();
    assert_eq!(c.outcome, Outcome::Escaped);
    // A start co-moving with the fluid, which is at rest (ω = 0): v(0) = 0, so the swimmer
    // accelerates towards v0 at the rate γ/m = 0.5; the exact crossing of
    // R(t) = 4.8 + v0 (t − (1 − e^{−γt/m}) m/γ) = 5:
    let exact = {
        let (g, v0) = (p.gamma / p.m, p.v0);
        let r = |t: f64| 4.8 + v0 * (t - (1.0 - (-g * t).exp()) / g);
        let (mut a, mut b) = (0.0, 1.0);
        for _ in 0..100 {
            let mid = 0.5 * (a + b);
            if r(mid) < 5.0 {
                a = mid
            } else {
                b = mid
            }
        }
        a
    };
    // the crossing is interpolated linearly in R within its step of h = 0.05
    assert!((c.value - exact).abs() < 1e-3, "crossing at {} against {exact}", c.value);
    // the batch: a one-cell grid at (almost) the same start, and its cell alone
    let g = Grid {
        nx: 1,
        ny: 1,
        r_min: 4.7,
        r_max: 4.9,
        phi_min: -0.1,
        phi_max: 0.1,
        init_velocity: InitVelocity::Fluid,
        ..Grid::default()
    };
    let t = classify::compute_tile(&p, &g, &TileRect::whole(&g), &s).unwrap();
    let one = classify::classify(&p, &g.initial(0, 0), &s, 0).unwrap();
    assert_eq!((t.codes[0], t.values[0].to_bits()), (Outcome::Escaped as u8, one.value.to_bits()));
}

#[test]
fn the_outcomes_are_named_and_coded_as_the_cli_and_the_page_read_them() {
    // the CLI's "class" field and the figure bundles' fate names; the page reads the codes
    let named: Vec<(&str, u8)> = Outcome::ALL.iter().map(|o| (o.name(), *o as u8)).collect();
    assert_eq!(named, [("confined", 0), ("escaped", 1), ("failed", 2)]);
    // the figures' colours: the paper's blue for confined, its yellow for escaped, red for failed
    let [c, e, f] = Outcome::ALL.map(|o| o.colour());
    assert!(c[2] > c[0] + 100 && c[2] > c[1], "confined is blue: {c:?}");
    assert!(e[0] > e[2] + 150 && e[1] > e[2] + 150, "escaped is yellow: {e:?}");
    assert!(f[0] > f[1] + 100 && f[0] > f[2] + 100, "failed is red: {f:?}");
}

/// Without rotation there is no torque and no fictitious force: a swimmer that starts with its
/// swimming velocity, Ṙ = v0 n̂, keeps it in both models, so R(t) = |R_int + v0 t n̂| and the
/// cut-off Rc is crossed at t* = (−R_int cos β + √(Rc² − R_int² sin² β))/v0, β = φ_int − θ_int.
fn straight_line_crossing(r0: f64, beta: f64, v0: f64, rc: f64) -> f64 {
    (-r0 * beta.cos() + (rc * rc - (r0 * beta.sin()).powi(2)).sqrt()) / v0
}

#[test]
fn an_escape_time_is_the_crossing_time_of_the_straight_line() {
    // radially outward, R(t) = R_int + v0 t is linear, so the crossing interpolated linearly in
    // R within the last step is exact to rounding, in every path; at a general heading R(t) is
    // convex and the interpolation errs by at most h² R''/8 (R'' ≤ v0² R_int²/Rc³)
    let p = Params { omega: 0.0, v0: 1.3, m: 0.2, gamma_r: 0.2, ..Params::default() };
    let rc = 20.0;
    let (radial, general) = (1e-11, 2e-3);
    for (model, method) in [
        (ModelKind::Inertial, classify::MapMethod::Rk4),
        (ModelKind::Inertial, classify::MapMethod::Dopri5),
        (ModelKind::Overdamped, classify::MapMethod::Rk4),
    ] {
        let s = ClassifySettings {
            model,
            method,
            cutoff: rc,
            t_end: 60.0,
            early: classify::EarlyStop::OFF,
            ..ClassifySettings::default()
        };
        let what = format!("{model:?} {method:?}");
        // one cell, straight out from R = 3.7 at φ = θ = 0.4
        let ic = Initial { r0: 3.7, theta0: 0.4, phi0: 0.4, init_velocity: InitVelocity::Swim };
        let c = classify::classify(&p, &ic, &s, 0).unwrap();
        let exact = (rc - 3.7) / p.v0;
        assert_eq!(c.outcome, Outcome::Escaped, "{what}");
        assert!((c.value - exact).abs() < radial, "{what}: {} against {exact}", c.value);
        assert!((c.r_final - rc).abs() <= p.v0 * 1.0 + 1e-12 && c.r_final > rc, "{what}: R at the stop {}", c.r_final);
        // stopped at T inside the cut-off: R(T) = R_int + v0 T, the last step ending at T exactly
        // (T = 7.45: the adaptive kernel's steps on a straight line, 0.05, 0.25 and then 1,
        // do not land on it unclipped)
        let s_short = ClassifySettings { t_end: 7.45, ..s };
        let c = classify::classify(&p, &ic, &s_short, 0).unwrap();
        let exact = 3.7 + p.v0 * 7.45;
        assert_eq!(c.outcome, Outcome::Confined, "{what}");
        assert!((c.value - exact).abs() < radial && c.r_final == c.value, "{what}: R(T) {} against {exact}", c.value);
        // a map of cells a hair apart, heading β = 1 off the radius: every lane of the batch
        // crosses in the same step (and R(t) is not linear: no extrapolation would hit the time)
        let g = Grid {
            nx: 2 * classify::LANES as u32,
            ny: 1,
            phi_min: 1.4 - 1e-12,
            phi_max: 1.4 + 1e-12,
            r_min: 3.7 - 1e-12,
            r_max: 3.7 + 1e-12,
            theta0: 0.4,
            init_velocity: InitVelocity::Swim,
        };
        let t = classify::compute_tile(&p, &g, &TileRect::whole(&g), &s).unwrap();
        let exact = straight_line_crossing(3.7, 1.0, p.v0, rc);
        assert!(t.values.iter().all(|v| (v - exact).abs() < general), "{what}: {:?} against {exact}", t.values);
        // a map of headings β from −π to π and starts from 0.5 to 9.5
        let g = Grid {
            nx: 9,
            ny: 4,
            r_min: 0.0,
            r_max: 10.0,
            theta0: 0.3,
            init_velocity: InitVelocity::Swim,
            ..Grid::default()
        };
        let t = classify::compute_tile(&p, &g, &TileRect::whole(&g), &s).unwrap();
        for row in 0..g.ny {
            for col in 0..g.nx {
                let k = (row * g.nx + col) as usize;
                let exact = straight_line_crossing(g.r(row), g.phi(col) - g.theta0, p.v0, rc);
                assert_eq!(t.codes[k], Outcome::Escaped as u8, "{what} row {row} col {col}");
                assert!(
                    (t.values[k] - exact).abs() < general,
                    "{what} row {row} col {col}: {} against {exact}",
                    t.values[k]
                );
            }
        }
    }
}

#[test]
fn one_cell_is_its_map_cell_whatever_the_model_method_and_noise() {
    // `classify` is what the page's hover and the CLI's `classify` report for a cell of the map:
    // the same bits, for every model, method and noise
    let p = Params { m: 0.15, gamma_r: 0.2, ..Params::default() };
    let noisy = Params { noise_t: 0.02, noise_r: 0.01, seed: 9, ..p };
    let g = Grid { nx: 5, ny: 4, r_min: 1.0, r_max: 9.0, ..Grid::default() };
    let base = ClassifySettings { t_end: 40.0, early: classify::EarlyStop::OFF, ..ClassifySettings::default() };
    let overdamped_rk4 = ClassifySettings { model: ModelKind::Overdamped, ..base };
    let rk4 = ClassifySettings { method: classify::MapMethod::Rk4, ..base };
    let dp5 = ClassifySettings { method: classify::MapMethod::Dopri5, ..base };
    for (params, s) in [
        (p, base),
        (p, rk4),
        (p, dp5),
        (p, overdamped_rk4),
        (p, ClassifySettings { method: classify::MapMethod::Dopri5, ..overdamped_rk4 }),
        (p, ClassifySettings { early: classify::EarlyStop::default(), ..overdamped_rk4 }),
        (noisy, base),
        (noisy, rk4),
        (noisy, overdamped_rk4),
    ] {
        let t = classify::compute_tile(&params, &g, &TileRect::whole(&g), &s).unwrap();
        for row in 0..g.ny {
            for col in 0..g.nx {
                let k = (row * g.nx + col) as usize;
                let stream = (row * g.nx + col) as u64;
                let c = classify::classify(&params, &g.initial(col, row), &s, stream).unwrap();
                let what = format!("{:?} {:?} noise {} row {row} col {col}", s.model, s.method, params.noise_t);
                assert_eq!((c.outcome as u8, c.value.to_bits()), (t.codes[k], t.values[k].to_bits()), "{what}");
            }
        }
        // a fixed step of T/n ≤ dt: a cell confined at T took n steps
        let fixed = s.method != classify::MapMethod::Dopri5 && !(s.model == ModelKind::Overdamped && s.early.settle);
        if fixed {
            let (n, _) = s.steps(&params);
            let c = classify::classify(&params, &Initial { r0: 2.0, ..Initial::default() }, &s, 0).unwrap();
            assert_eq!((c.outcome, c.steps), (Outcome::Confined, n), "{:?} {:?}", s.model, s.method);
        }
    }
    // every method is the one asked for: the overdamped model's RK4 and DP5 differ in their work
    // and their values, and agree in every fate; a noisy map with dopri5 is refused
    let a = classify::compute_tile(&p, &g, &TileRect::whole(&g), &overdamped_rk4).unwrap();
    let b = classify::compute_tile(
        &p,
        &g,
        &TileRect::whole(&g),
        &ClassifySettings { method: classify::MapMethod::Dopri5, ..overdamped_rk4 },
    )
    .unwrap();
    assert_eq!(a.codes, b.codes);
    assert!(a.steps != b.steps && a.values != b.values, "{} against {} steps", a.steps, b.steps);
    assert_eq!(classify::compute_tile(&noisy, &g, &TileRect::whole(&g), &dp5).unwrap_err().field, "method");
    // and noise makes the runs differ from the noise-free ones (the seed is used)
    let quiet = classify::compute_tile(&p, &g, &TileRect::whole(&g), &base).unwrap();
    let loud = classify::compute_tile(&noisy, &g, &TileRect::whole(&g), &base).unwrap();
    assert!(quiet.values.iter().zip(&loud.values).all(|(a, b)| a != b));
}

/// The B+ circle and an nx × ny grid of starts at rest beside it: within `d` of its R0 and of
/// φ = −Δ (on the circle α = θ − φ = Δ, so φ = −Δ at θ = 0).
fn beside_b_plus(p: &Params, nx: u32, ny: u32, d: f64) -> (limit_cycles::Circle, Grid) {
    let b = limit_cycles::circles(p).into_iter().find(|c| c.branch == Branch::BPlus).unwrap();
    let g = Grid {
        nx,
        ny,
        phi_min: -b.delta - d,
        phi_max: -b.delta + d,
        r_min: b.r0 - d,
        r_max: b.r0 + d,
        ..Grid::default()
    };
    (b, g)
}

#[test]
fn a_confined_cell_of_the_adaptive_kernel_ends_on_the_circle_at_t() {
    // DP5 at rtol 1e-4 on one cell and on a map: every cell that stays in is confined at T (none
    // left failing when it is the last lane to finish), and the Fig. 4 c start ends on B+, R0 = 2
    let p = Params { m: 0.2, gamma_r: 0.2, ..Params::default() };
    let s = ClassifySettings {
        method: classify::MapMethod::Dopri5,
        early: classify::EarlyStop::OFF,
        ..ClassifySettings::default()
    };
    let ic = Initial { r0: 2.5, theta0: 0.0, phi0: -2.5, init_velocity: InitVelocity::Rest };
    let c = classify::classify(&p, &ic, &s, 0).unwrap();
    assert_eq!(c.outcome, Outcome::Confined);
    assert!((c.value - 2.0).abs() < 1e-3 && c.value == c.r_final, "R(T) = {}", c.value);
    assert!(c.steps > 100 && c.steps < 20_000, "{} steps", c.steps);
    for early in [classify::EarlyStop::OFF, classify::EarlyStop::default()] {
        let s = ClassifySettings { early, ..s };
        let g = Grid { nx: 6, ny: 6, r_min: 1.0, r_max: 4.0, ..Grid::default() };
        let t = classify::compute_tile(&p, &g, &TileRect::whole(&g), &s).unwrap();
        assert!(!t.codes.contains(&(Outcome::Failed as u8)), "{early:?}: {:?}", t.codes);
        assert!(t.codes.contains(&(Outcome::Confined as u8)));
    }
    // starts about the B+ circle: with the basin certificate every cell stops once it is in the
    // basin, its value the circle's R0 = 2 exactly, in a fraction of the steps to T (each cell
    // still counts the steps it took). rtol 1e-6: at the default 1e-4 the kernel's own error
    // (9e-5 in R) leaves its numerical circle outside the certified level set, and no cell settles
    let s = ClassifySettings { rtol: 1e-6, ..s };
    let (b, g) = beside_b_plus(&p, 3, 3, 0.05);
    let full = classify::compute_tile(&p, &g, &TileRect::whole(&g), &s).unwrap();
    let settled = classify::compute_tile(
        &p,
        &g,
        &TileRect::whole(&g),
        &ClassifySettings { early: classify::EarlyStop::default(), ..s },
    )
    .unwrap();
    assert_eq!(full.codes, [Outcome::Confined as u8; 9]);
    assert_eq!(settled.codes, full.codes);
    assert!(settled.values.iter().all(|&v| v == b.r0), "{:?}", settled.values);
    assert!(full.values.iter().all(|&v| (v - 2.0).abs() < 1e-5 && v != b.r0), "{:?}", full.values);
    assert!(
        settled.steps >= 9 * 40 && settled.steps < full.steps / 2,
        "{} steps settled, {} to T",
        settled.steps,
        full.steps
    );
}

#[test]
fn the_adaptive_kernels_error_falls_with_its_tolerance() {
    // the Fig. 4 c start settles on B+ (R0 = R* = 2), and by T = 400 its distance from the
    // circle, e^(Re λ* T), is far below the integration's: |R(T) − 2| measures the kernel's
    // global error. It stays below rtol and falls with it; a fifth-order method needs
    // 100^(1/5) ≈ 2.5 times the steps for a tolerance 100 times smaller.
    let p = Params { m: 0.2, gamma_r: 0.2, ..Params::default() };
    let ic = Initial { r0: 2.5, theta0: 0.0, phi0: -2.5, init_velocity: InitVelocity::Rest };
    let run = |p: &Params, ic: &Initial, rtol: f64, lambda: f64| {
        let s = ClassifySettings {
            method: classify::MapMethod::Dopri5,
            rtol,
            t_end: 400.0,
            cutoff: 50.0 * lambda,
            early: classify::EarlyStop::OFF,
            ..ClassifySettings::default()
        };
        let c = classify::classify(p, ic, &s, 0).unwrap();
        assert_eq!(c.outcome, Outcome::Confined, "rtol {rtol}, λ = {lambda}");
        ((c.value / lambda - 2.0).abs(), c.steps)
    };
    let rtols = [1e-4, 1e-6, 1e-8, 1e-10];
    let runs: Vec<(f64, u64)> = rtols.iter().map(|&rtol| run(&p, &ic, rtol, 1.0)).collect();
    eprintln!("(|R(T) − R0|, steps) at rtol {rtols:?}: {runs:?}");
    for (k, &(err, _)) in runs.iter().enumerate() {
        assert!(err < 2.0 * rtols[k], "rtol {}: error {err}", rtols[k]);
    }
    for w in runs.windows(2) {
        assert!(w[1].0 < w[0].0 / 30.0, "the error falls with rtol: {runs:?}");
        let more = w[1].1 as f64 / w[0].1 as f64;
        assert!((2.1..3.0).contains(&more), "fifth order: {more} times the steps for rtol / 100");
    }
    // starts that already turn (φ̇ ≠ 0: with the fluid, or as the overdamped swimmer) meet it
    // too, from their first step on: an error in the heading's (cos φ, sin φ) would stay, |n̂| is
    // conserved by the flow, and would move the circle the swimmer settles on
    for v in [InitVelocity::Fluid, InitVelocity::Swim] {
        let (err, _) = run(&p, &Initial { init_velocity: v, ..ic }, 1e-10, 1.0);
        assert!(err < 2e-10, "{v:?}: error {err} at rtol 1e-10");
    }
    // the tolerance is relative: the length scaling (R, l, v0 × λ, γ_R × λ²) leaves the steps
    // and the relative error as they are (the absolute part, 1e-2 rtol, only matters where a
    // component passes through 0)
    let (err1, steps1) = runs[1];
    for lambda in [4.0, 20.0f64] {
        let q = Params { l: lambda, v0: p.v0 * lambda, gamma_r: 0.2 * lambda * lambda, ..p };
        let (err, steps) = run(&q, &Initial { r0: 2.5 * lambda, ..ic }, 1e-6, lambda);
        assert!((steps as f64 / steps1 as f64 - 1.0).abs() < 0.01, "λ = {lambda}: {steps} steps, {steps1} at λ = 1");
        assert!((err / err1 - 1.0).abs() < 0.05, "λ = {lambda}: relative error {err}, {err1} at λ = 1");
    }
}

#[test]
fn the_certificates_stop_cells_at_their_checks_and_change_no_code() {
    // RK4 maps: the certificates are checked every CHECK_EVERY = 40 steps of a cell (or 8 times
    // that far from every circle), so a cell stopped in a basin took a multiple of 40 steps
    let p = Params { m: 0.2, gamma_r: 0.2, ..Params::default() };
    let b = limit_cycles::circles(&p).into_iter().find(|c| c.branch == Branch::BPlus).unwrap();
    let off = ClassifySettings { early: classify::EarlyStop::OFF, ..ClassifySettings::default() };
    let settle = ClassifySettings { early: classify::EarlyStop::default(), ..off };
    let (n, _) = off.steps(&p);
    for (r, dphi) in [(1.97, 0.0), (2.03, 0.02), (2.0, -0.03), (1.9, 0.05)] {
        let g = Grid {
            nx: 1,
            ny: 1,
            phi_min: -b.delta + dphi - 0.01,
            phi_max: -b.delta + dphi + 0.01,
            r_min: r - 0.01,
            r_max: r + 0.01,
            ..Grid::default()
        };
        let one = classify::compute_tile(&p, &g, &TileRect::whole(&g), &settle).unwrap();
        assert_eq!((one.codes[0], one.values[0]), (Outcome::Confined as u8, b.r0), "R = {r}");
        assert!(
            one.steps.is_multiple_of(40) && one.steps >= 40 && one.steps < n,
            "R = {r}: stopped after {} steps of {n}",
            one.steps
        );
    }
    // the escape certificate (opt-in): the same codes in fewer steps, an escaped cell's time
    // never before the crossing of the full run, and some of them stopped before it
    let g = Grid { nx: 12, ny: 12, ..Grid::default() };
    let full = classify::compute_tile(&p, &g, &TileRect::whole(&g), &off).unwrap();
    let escape = ClassifySettings { early: classify::EarlyStop { escape: true, settle: false }, ..off };
    let early = classify::compute_tile(&p, &g, &TileRect::whole(&g), &escape).unwrap();
    assert_eq!(early.codes, full.codes);
    assert!(early.steps < full.steps, "{} steps against {}", early.steps, full.steps);
    let mut certified = 0;
    for k in 0..full.codes.len() {
        if full.codes[k] == Outcome::Escaped as u8 {
            assert!(early.values[k] >= full.values[k] - 1e-9 && early.values[k] <= off.t_end, "cell {k}");
            certified += (early.values[k] > full.values[k] + 1e-6) as usize;
        } else {
            assert_eq!(early.values[k].to_bits(), full.values[k].to_bits());
        }
    }
    assert!(certified > 5, "{certified} cells certified");
}

#[test]
fn a_blocks_centres_are_its_cells_initial_conditions() {
    // φ_j = φ_min + (j + ½)Δφ, R_i = R_min + (i + ½)ΔR: what the page draws each cell at
    let g = Grid { nx: 8, ny: 5, phi_min: -1.0, phi_max: 3.0, r_min: 2.0, r_max: 7.0, ..Grid::default() };
    let rect = TileRect { col0: 3, row0: 1, cols: 4, rows: 3 };
    let (phi, r) = rect.centres(&g);
    assert_eq!(phi, [0.75, 1.25, 1.75, 2.25]);
    assert_eq!(r, [3.5, 4.5, 5.5]);
    let s = ClassifySettings::default();
    let job = classify::TileJob::new(&Params::default(), &g, &rect, &s).unwrap();
    assert_eq!(job.centres(), (phi.clone(), r.clone()));
    let noisy = Params { noise_t: 0.1, ..Params::default() };
    let job = classify::realization::RealizationJob::new(&noisy, &g, &rect, &s, 0, 4).unwrap();
    assert_eq!(job.centres(), (phi, r));
}
