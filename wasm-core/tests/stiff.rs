//! Every fixed-step path at the stiffest points the sliders and the planes reach (docs/physics.md,
//! "Integrating the maps"): the lightest swimmer with the largest frictions, γ/m and γ_R/J in the thousands
//! to hundreds of thousands. Each deterministic path agrees with DP5; each noisy one with the same
//! scheme converged (an eighth of its step), within its statistical error.

use rototaxis_core::classify::{self, reference, ClassifySettings, EarlyStop, Grid, MapMethod, Outcome, TileRect};
use rototaxis_core::ensemble::{run_parallel, EnsembleSettings};
use rototaxis_core::params::{InitVelocity, Initial, ModelKind, Params};
use rototaxis_core::planes::{confined_fraction, PlaneAxes, PlaneY};
use rototaxis_core::trajectory::{trajectory, Method, TrajectorySettings};

/// The planes' lightest swimmer (m = 0.001) with the sliders' largest frictions: γ/m = 5000,
/// γ_R/J = 2e4.
fn planes_corner() -> Params {
    Params { m: 0.001, gamma: 5.0, gamma_r: 5.0, v0: 0.2, ..Params::default() }
}

/// The sliders' corner (m = 0.01, l = 0.1, ω = 3): γ/m = 500, γ_R/J = 2e5, the torque's stiffness
/// 2μ̃ω²/l = 180 per unit of R.
fn sliders_corner() -> Params {
    Params { m: 0.01, gamma: 5.0, gamma_r: 5.0, l: 0.1, omega: 3.0, v0: 10.0, ..Params::default() }
}

fn grid(iv: InitVelocity) -> Grid {
    Grid { nx: 4, ny: 4, r_min: 0.5, r_max: 8.0, init_velocity: iv, ..Grid::default() }
}

/// DP5 at rtol 1e-10 in every cell: the convergence study's reference.
fn dp5(p: &Params, model: ModelKind, g: &Grid, s: &ClassifySettings) -> Vec<u8> {
    let r = reference::Reference { rtol: 1e-10, h_max: reference::H_MAX };
    (0..g.nx * g.ny).map(|k| reference::cell(p, model, g, k % g.nx, k / g.nx, s.t_end, s.cutoff, r).0 as u8).collect()
}

#[test]
fn the_maps_fixed_steps_agree_with_dp5_at_the_stiffest_corners() {
    for (p, name) in [(planes_corner(), "planes"), (sliders_corner(), "sliders")] {
        for iv in [InitVelocity::Rest, InitVelocity::Swim] {
            let g = grid(iv);
            let s = ClassifySettings { t_end: 10.0, cutoff: 20.0, ..ClassifySettings::default() };
            let want = dp5(&p, ModelKind::Inertial, &g, &s);
            assert!(want.iter().all(|&c| c != Outcome::Failed as u8));
            for method in [MapMethod::Etdrk4, MapMethod::Rk4] {
                let s = ClassifySettings { method, ..s };
                let t = classify::compute_tile(&p, &g, &TileRect::whole(&g), &s).unwrap();
                assert_eq!(t.codes, want, "{name} corner, {iv:?}, {method:?}");
                // ETDRK4 keeps the accuracy step; RK4's step is held to its friction limit
                let step = s.step(&p).unwrap();
                if method == MapMethod::Rk4 {
                    assert!(step.used < 2.0 / (p.gamma / p.m).max(p.gamma_r / p.inertia()) * 1.0001, "{step:?}");
                }
            }
        }
    }
}

#[test]
fn the_overdamped_map_agrees_with_dp5_at_the_sliders_largest_kappa0() {
    // m = 2, γ_R = 0.05: κ0 = 20, the relaxation κ0 R up to 1000 at the cut-off
    let p = Params { m: 2.0, gamma_r: 0.05, ..Params::default() };
    let g = grid(InitVelocity::Rest);
    let s = ClassifySettings { model: ModelKind::Overdamped, t_end: 50.0, ..ClassifySettings::default() };
    let want = dp5(&p, ModelKind::Overdamped, &g, &s);
    for early in [EarlyStop::default(), EarlyStop::OFF] {
        let t = classify::compute_tile(&p, &g, &TileRect::whole(&g), &ClassifySettings { early, ..s }).unwrap();
        assert_eq!(t.codes, want, "{early:?}");
    }
    // the orbit decides every cell without integrating (its work is the quadrature's, a few
    // hundred RK4-step equivalents a cell against tens of thousands)
    let exact = classify::compute_tile(&p, &g, &TileRect::whole(&g), &s).unwrap();
    let ode =
        classify::compute_tile(&p, &g, &TileRect::whole(&g), &ClassifySettings { early: EarlyStop::OFF, ..s }).unwrap();
    assert!(exact.steps * 20 < ode.steps, "{} against {}", exact.steps, ode.steps);
}

#[test]
fn a_fixed_step_trajectory_agrees_with_dp5_at_the_sliders_corner() {
    let p = sliders_corner();
    let ic = Initial { r0: 3.0, ..Initial::default() };
    let run = |method| {
        let s = TrajectorySettings {
            method,
            t_end: 5.0,
            samples: 51,
            r_stop: Some(100.0),
            ..TrajectorySettings::default()
        };
        let (series, failure) = trajectory(&p, &ic, &s).unwrap();
        assert!(failure.is_none(), "{method:?}: {failure:?}");
        series
    };
    let tight = run(Method::Dopri5 { rtol: 1e-11, atol: 1e-13, dt_max: 0.01 });
    for method in [Method::Etdrk4 { dt: 0.01 }, Method::Rk4 { dt: 0.01 }] {
        let s = run(method);
        // relative to R (the swimmer runs out to R ≈ 55 by T = 5)
        let worst = s.r.iter().zip(&tight.r).map(|(a, b)| (a - b).abs() / b).fold(0.0, f64::max);
        assert!(worst < 1e-6, "{method:?}: R off by {worst} of itself");
    }
}

#[test]
fn the_confinement_plane_is_the_dp5_maps_fraction_at_the_planes_corner() {
    let p = planes_corner();
    let g = grid(InitVelocity::Rest);
    let s = ClassifySettings { t_end: 10.0, cutoff: 20.0, ..ClassifySettings::default() };
    let want = dp5(&p, ModelKind::Inertial, &g, &s);
    let fraction = want.iter().filter(|&&c| c == 0).count() as f64 / want.len() as f64;
    // the plane's point at the corner: m = plm0 = 0.001 and γ_R = ply1 = 5 of the box
    let axes = PlaneAxes {
        m_min: 0.001,
        m_max: 1.0,
        nx: 2,
        y: PlaneY::GammaR,
        y_min: 0.05,
        y_max: 5.0,
        ny: 2,
        v0_follows_gamma: false,
    };
    let q = axes.params(&p, 0, 1);
    assert_eq!((q.m, q.gamma_r), (p.m, p.gamma_r));
    assert_eq!(confined_fraction(&q, &g, &s).unwrap().0, fraction);
}

/// The difference of two estimates of a probability from n runs each, in standard errors.
fn z(a: f64, b: f64, n: f64) -> f64 {
    let p = 0.5 * (a + b);
    let se = (2.0 * p * (1.0 - p) / n).sqrt().max(1e-9);
    (a - b).abs() / se
}

#[test]
fn the_noisy_paths_agree_with_their_converged_runs_at_the_stiffest_corner() {
    // the ensemble and the probability map at the sliders' corner with noise, against the same
    // scheme at an eighth of its step; the noise makes the fates random, so they agree within
    // their statistical errors (4 standard errors: a false alarm once in 16,000 comparisons)
    let p = Params { noise_t: 0.05, noise_r: 0.05, seed: 5, ..sliders_corner() };
    let ic = Initial { r0: 3.0, init_velocity: InitVelocity::Rest, ..Initial::default() };
    // the swimmers run out to R ≈ 55 by T = 5: a cut-off of 50 leaves a random few confined
    let s = EnsembleSettings { n: 400, t_end: 5.0, samples: 11, cutoff: Some(50.0), ..EnsembleSettings::default() };
    let fine = EnsembleSettings { dt: s.dt / 8.0, ..s };
    assert!(s.step(&p, &ic).used > 2.0 * fine.step(&p, &ic).used, "the two steps differ");
    let (a, b) = (run_parallel(&p, &ic, &s, 2).unwrap(), run_parallel(&p, &ic, &fine, 2).unwrap());
    assert_eq!((a.failed, b.failed), (0, 0));
    let (fa, fb) = (*a.confined_fraction.last().unwrap(), *b.confined_fraction.last().unwrap());
    assert!(fa > 0.05 && fa < 0.95, "the fates are random here: {fa}");
    assert!(z(fa, fb, 400.0) < 4.0, "confined at T: {fa} against {fb}");
    let k = a.msd.len() - 1;
    let se = (a.msd_se[k].powi(2) + b.msd_se[k].powi(2)).sqrt();
    assert!((a.msd[k] - b.msd[k]).abs() < 4.0 * se, "MSD at T: {} ± {} against {}", a.msd[k], a.msd_se[k], b.msd[k]);
    // the probability map: per cell the fraction of 64 realisations confined at T, both schemes
    let g = Grid { nx: 3, ny: 2, r_min: 1.0, r_max: 6.0, ..Grid::default() };
    for method in [MapMethod::Etdrk4, MapMethod::Rk4] {
        let map = ClassifySettings { method, t_end: 5.0, cutoff: 50.0, dt: Some(0.025), ..ClassifySettings::default() };
        let (coarse, _) = classify::realizations(&p, &g, &map, 0, 64, 2).unwrap();
        let (converged, _) =
            classify::realizations(&p, &g, &ClassifySettings { dt: Some(0.025 / 8.0), ..map }, 0, 64, 2).unwrap();
        for (k, (c, f)) in coarse.iter().zip(&converged).enumerate() {
            let (pc, pf) = (c.0 as f64 / c.1 as f64, f.0 as f64 / f.1 as f64);
            assert!(z(pc, pf, 64.0) < 4.0, "{method:?} cell {k}: {pc} against {pf}");
        }
    }
}
