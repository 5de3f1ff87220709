//! Trajectories against exact results: their series, the stop radius, θ unwrapped, the paths
//! of a swimmer that does not swim or turns on a circle.

mod physics_common;

use physics_common::*;
use rototaxis_core::classify::{self, ClassifySettings, Grid, MapMethod, Outcome, TileRect};
use rototaxis_core::overdamped;
use rototaxis_core::params::{InitVelocity, Initial, ModelKind, Params};
use rototaxis_core::trajectory::{trajectory, Method, Series, TrajectorySettings};
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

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
            let error = |method, rtol, dt: f64| {
                let c = classify::classify(&p, &ic, &ClassifySettings { method, rtol, dt: Some(dt), ..s }, 0).unwrap();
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
