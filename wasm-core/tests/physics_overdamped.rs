//! The overdamped model against its exact results: the invariant of eq. (12), the fixed point R*
//! and its frequency, the linear theory (Fig. 7), the portrait (Fig. 2).

mod physics_common;

use physics_common::*;
use rototaxis_core::overdamped;
use rototaxis_core::params::{InitVelocity, Initial, ModelKind, Params};
use rototaxis_core::trajectory::Series;
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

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
