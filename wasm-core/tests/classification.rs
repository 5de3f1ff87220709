//! Confined or escaping (Fig. 4): cells against exact crossings, tiles against their cutting,
//! every path against the others.

mod physics_common;

use physics_common::*;
use rototaxis_core::classify::{self, ClassifySettings, Grid, MapMethod, Outcome, TileRect};
use rototaxis_core::limit_cycles::{self, Branch};
use rototaxis_core::models::{Inertial, Overdamped, System};
use rototaxis_core::params::{InitVelocity, Initial, ModelKind, Params};
use std::f64::consts::FRAC_PI_2;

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
        let s = ClassifySettings { dt: Some(dt), ..s };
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
        dt: Some(0.01),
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
        dt: Some(0.05),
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
    // that far from every circle), so a cell stopped in a basin took a multiple of 40 steps, and
    // one stopped by the approach to it (approach.rs) that multiple and the approach's own steps,
    // of up to one time unit each (fewer than the remaining RK4 steps)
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
        assert!(one.steps >= 40 && one.steps < n, "R = {r}: stopped after {} steps of {n}", one.steps);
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
