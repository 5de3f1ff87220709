//! Ensembles against exact results (issue #15): the active Brownian particle, the free inertial
//! Langevin particle, the weak order of the stochastic Heun scheme, the noise-free limit, and
//! the independence of the result from chunks and threads. Every statistical tolerance comes
//! from the ensemble itself: a mean is held to its exact value within 4.5 standard errors
//! (a chance of about 1 in 150,000 per comparison of failing by accident).

use rototaxis_core::ensemble::{run_parallel, EnsembleRun, EnsembleSettings, EnsembleStats};
use rototaxis_core::params::{InitVelocity, Initial, ModelKind, Params};
use rototaxis_core::trajectory::{Method, Series, Simulation, TrajectorySettings};

const SIGMAS: f64 = 4.5;

fn within(label: &str, got: f64, exact: f64, se: f64) {
    assert!(se > 0.0, "{label}: no spread");
    let z = (got - exact) / se;
    eprintln!("{label}: {got:.5} against {exact:.5} ({z:+.2} standard errors)");
    assert!(z.abs() <= SIGMAS, "{label}: {got} is {z:.1} standard errors from {exact}");
}

fn run(p: &Params, ic: &Initial, s: &EnsembleSettings) -> EnsembleStats {
    run_parallel(p, ic, s, 2).unwrap()
}

#[test]
fn the_active_brownian_particle() {
    // overdamped, ω = 0: MSD = 4D_t t + (2v0²/D_r²)(D_r t − 1 + e^{−D_r t}), ⟨cos Δφ⟩ = e^{−D_r t}
    let (dt_, dr, v0) = (0.1, 0.5, 1.0);
    let p = Params { omega: 0.0, v0, gamma: 1.0, noise_t: dt_, noise_r: dr, seed: 3, ..Params::default() };
    let s = EnsembleSettings {
        model: ModelKind::Overdamped,
        n: 20_000,
        t_end: 8.0,
        samples: 9,
        dt: 0.01,
        cutoff: None,
        ..EnsembleSettings::default()
    };
    let st = run(&p, &Initial::default(), &s);
    assert_eq!((st.n, st.failed), (20_000, 0));
    for k in 1..st.times.len() {
        let t = st.times[k];
        let msd = 4.0 * dt_ * t + 2.0 * v0 * v0 / (dr * dr) * (dr * t - 1.0 + (-dr * t).exp());
        within(&format!("ABP MSD at t = {t}"), st.msd[k], msd, st.msd_se[k]);
        within(
            &format!("ABP ⟨cos Δφ⟩ at t = {t}"),
            st.orientation_correlation[k],
            (-dr * t).exp(),
            st.orientation_se[k],
        );
    }
}

/// The free inertial Langevin particle from rest (ω = 0, v0 = 0, τ = m/γ):
/// MSD = 4D_t [t − 2τ(1 − e^{−t/τ}) + (τ/2)(1 − e^{−2t/τ})].
fn langevin_msd(d: f64, tau: f64, t: f64) -> f64 {
    4.0 * d * (t - 2.0 * tau * (1.0 - (-t / tau).exp()) + 0.5 * tau * (1.0 - (-2.0 * t / tau).exp()))
}

fn langevin() -> (Params, Initial) {
    let p = Params { omega: 0.0, v0: 0.0, m: 0.2, gamma: 0.5, noise_t: 0.1, seed: 5, ..Params::default() };
    (p, Initial { init_velocity: InitVelocity::Rest, ..Initial::default() })
}

#[test]
fn the_free_inertial_langevin_particle() {
    let (p, ic) = langevin();
    let tau = p.m / p.gamma;
    let s =
        EnsembleSettings { n: 20_000, t_end: 4.0, samples: 11, dt: 0.005, cutoff: None, ..EnsembleSettings::default() };
    let st = run(&p, &ic, &s);
    for k in 1..st.times.len() {
        let t = st.times[k];
        within(&format!("Langevin MSD at t = {t}"), st.msd[k], langevin_msd(p.noise_t, tau, t), st.msd_se[k]);
    }
}

#[test]
fn the_stochastic_heun_scheme_has_weak_order_two() {
    // the bias of the active Brownian particle's MSD at t = 4 (D_t = 0, D_r = 1, v0 = 1) at a
    // coarse step h = 1 and at h/2: its ratio is 2² = 4 (both biases far above the statistical
    // error with 10⁶ swimmers)
    let p = Params { omega: 0.0, v0: 1.0, gamma: 1.0, noise_t: 0.0, noise_r: 1.0, seed: 8, ..Params::default() };
    let t: f64 = 4.0;
    let exact = 2.0 * (t - 1.0 + (-t).exp());
    let bias = |h: f64| {
        let s = EnsembleSettings {
            model: ModelKind::Overdamped,
            n: 1_000_000,
            t_end: t,
            samples: 2,
            dt: h,
            cutoff: None,
            ..EnsembleSettings::default()
        };
        let st = run(&p, &Initial::default(), &s);
        (st.msd[1] - exact, st.msd_se[1])
    };
    let (b1, e1) = bias(1.0);
    let (b2, e2) = bias(0.5);
    // the order from the two biases, and the range their standard errors allow
    let order = |a: f64, b: f64| (a / b).abs().log2();
    let lo = order(b1.abs() - SIGMAS * e1, b2.abs() + SIGMAS * e2);
    let hi = order(b1.abs() + SIGMAS * e1, b2.abs() - SIGMAS * e2);
    eprintln!("weak error of the MSD: {b1:.4} ± {e1:.4} at h = 1, {b2:.4} ± {e2:.4} at 1/2: order {:.2} (between {lo:.2} and {hi:.2})", order(b1, b2));
    assert!(b2.abs() > 10.0 * e2, "the finer bias must stand out of the noise");
    assert!(lo <= 2.0 && 2.0 <= hi && lo > 1.4, "weak order between {lo} and {hi}");
}

#[test]
fn without_noise_every_swimmer_follows_the_deterministic_run() {
    // Fig. 5 parameters, D = 0: the Heun path converges to the DP5 trajectory at second order
    let p = Params { m: 0.15, gamma: 0.5, v0: 2.0, gamma_r: 0.25, ..Params::default() };
    let ic = Initial::default();
    let t_end = 20.0;
    let ts = TrajectorySettings {
        t_end,
        samples: 11,
        method: Method::Dopri5 { rtol: 1e-11, atol: 1e-13, dt_max: 0.05 },
        ..TrajectorySettings::default()
    };
    let mut sim = Simulation::new(&p, &ic, &ts).unwrap();
    let mut series = Series::default();
    while sim.advance(t_end, 10_000_000, &mut series) != rototaxis_core::trajectory::Progress::Done {}
    let (x, y) = (&series.x, &series.y);
    let reference: Vec<f64> = (0..11).map(|k| (x[k] - x[0]).powi(2) + (y[k] - y[0]).powi(2)).collect();
    let worst = |dt: f64| {
        let s = EnsembleSettings { n: 3, t_end, samples: 11, dt, cutoff: None, ..EnsembleSettings::default() };
        let st = run(&p, &ic, &s);
        // without noise the three swimmers are one
        assert!(st.msd_se.iter().zip(&st.msd).all(|(e, m)| *e <= 1e-9 * m.max(1.0)), "{:?}", st.msd_se);
        st.msd.iter().zip(&reference).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max)
    };
    let scale = reference.iter().copied().fold(0.0, f64::max);
    let (coarse, fine) = (worst(0.01) / scale, worst(0.005) / scale);
    eprintln!(
        "noise-free Heun against DP5, relative to the largest |ΔR|²: {coarse:.2e} at dt = 0.01, {fine:.2e} at 0.005"
    );
    assert!(coarse < 1e-2 && (coarse / fine - 4.0).abs() < 1.0, "second order: {}", coarse / fine);
}

#[test]
fn the_result_is_the_same_for_any_chunks_and_threads() {
    let p = Params { m: 0.2, gamma_r: 0.2, noise_t: 0.01, noise_r: 0.02, seed: 9, ..Params::default() };
    let ic = Initial { r0: 2.0, ..Initial::default() };
    let s = EnsembleSettings {
        n: 600,
        t_end: 30.0,
        samples: 7,
        dt: 0.02,
        spread_r: 0.5,
        spread_phi: 0.3,
        ..EnsembleSettings::default()
    };
    let whole = run_parallel(&p, &ic, &s, 1).unwrap();
    assert_eq!(run_parallel(&p, &ic, &s, 3).unwrap(), whole);
    let mut chunked = EnsembleRun::new(&p, &ic, &s).unwrap();
    let mut calls = 0;
    while !chunked.run(5_000) {
        calls += 1;
    }
    assert!(calls > 10);
    assert_eq!(chunked.stats(), whole);
    // another seed is another ensemble
    let other = run_parallel(&Params { seed: 10, ..p }, &ic, &s, 1).unwrap();
    assert_ne!(other.msd, whole.msd);
}

#[test]
fn bad_settings_name_their_field() {
    let p = Params::default();
    let ic = Initial::default();
    let cases: [(EnsembleSettings, &str); 6] = [
        (EnsembleSettings { n: 0, ..EnsembleSettings::default() }, "n"),
        (EnsembleSettings { samples: 1, ..EnsembleSettings::default() }, "samples"),
        (EnsembleSettings { t_end: f64::NAN, ..EnsembleSettings::default() }, "t"),
        (EnsembleSettings { dt: 0.0, ..EnsembleSettings::default() }, "dt"),
        (EnsembleSettings { cutoff: Some(-1.0), ..EnsembleSettings::default() }, "cutoff"),
        (EnsembleSettings { spread_r: -0.1, ..EnsembleSettings::default() }, "ic_spread_r"),
    ];
    for (s, field) in cases {
        assert_eq!(EnsembleRun::new(&p, &ic, &s).err().map(|e| e.field), Some(field));
    }
    let e = EnsembleRun::new(&Params { noise_r: -1.0, ..p }, &ic, &EnsembleSettings::default()).err().unwrap();
    assert_eq!(e.field, "noise_r");
}

#[test]
fn probability_maps_refine_by_adding_realisations() {
    use rototaxis_core::classify::{compute_tile, realizations, ClassifySettings, Grid, TileRect};
    let g = Grid { nx: 6, ny: 5, ..Grid::default() };
    let s = ClassifySettings { t_end: 60.0, dt: Some(0.025), ..ClassifySettings::default() };
    let noisy = Params { m: 0.2, gamma_r: 0.2, noise_r: 0.02, seed: 2, ..Params::default() };
    let k8 = realizations(&noisy, &g, &s, 0, 8, 2).unwrap().0;
    let k16 = realizations(&noisy, &g, &s, 0, 16, 2).unwrap().0;
    let more = realizations(&noisy, &g, &s, 8, 16, 1).unwrap().0;
    for i in 0..k8.len() {
        // the first 8 realisations are those of any larger K
        assert_eq!(k16[i], (k8[i].0 + more[i].0, k8[i].1 + more[i].1), "cell {i}");
    }
    // realisation 0 is the map's own noisy run
    let single = compute_tile(&noisy, &g, &TileRect::whole(&g), &s).unwrap();
    let first = realizations(&noisy, &g, &s, 0, 1, 1).unwrap().0;
    for (i, &(c, n)) in first.iter().enumerate() {
        assert_eq!(n, 1);
        assert_eq!(c == 1, single.codes[i] == 0, "cell {i}");
    }
    // some cell is undecided: the noise matters near a domain wall
    assert!(k16.iter().any(|&(c, n)| c > 0 && c < n));
    // without noise every realisation is the deterministic cell
    let quiet = Params { noise_r: 0.0, ..noisy };
    let det = compute_tile(&quiet, &g, &TileRect::whole(&g), &s).unwrap();
    for (i, &(c, n)) in realizations(&quiet, &g, &s, 0, 4, 2).unwrap().0.iter().enumerate() {
        assert_eq!((c, n), (if det.codes[i] == 0 { 4 } else { 0 }, 4), "cell {i}");
    }
}

#[test]
fn the_cloud_keeps_the_positions_of_its_swimmers() {
    // ω = 0 without noise, overdamped: each swimmer swims straight on, R(t) = R(0) + v0 t n̂
    // (eq. 5 with no torque), which the Heun scheme integrates exactly
    let p = Params { omega: 0.0, v0: 1.5, ..Params::default() };
    let ic = Initial { r0: 2.0, theta0: 0.3, phi0: 1.1, init_velocity: InitVelocity::Rest };
    let s = EnsembleSettings {
        model: ModelKind::Overdamped,
        n: 4,
        t_end: 10.0,
        samples: 11,
        dt: 0.05,
        cutoff: None,
        spread_phi: 0.5,
        cloud: 3,
        ..EnsembleSettings::default()
    };
    let mut run = EnsembleRun::new(&p, &ic, &s).unwrap();
    run.run(u64::MAX);
    let cloud = run.cloud();
    assert_eq!(cloud.len(), 3 * 11 * 2);
    let (x0, y0) = (2.0 * 0.3f64.cos(), 2.0 * 0.3f64.sin());
    for w in 0..3 {
        let at = |k: usize| (cloud[(w * 11 + k) * 2], cloud[(w * 11 + k) * 2 + 1]);
        assert!((at(0).0 - x0).abs() < 1e-12 && (at(0).1 - y0).abs() < 1e-12);
        // the swimmer's own direction, from its displacement at t = 1
        let (dx, dy) = (at(1).0 - x0, at(1).1 - y0);
        assert!((dx.hypot(dy) - 1.5).abs() < 1e-12, "speed {}", dx.hypot(dy));
        let phi = dy.atan2(dx);
        assert!((phi - 1.1).abs() <= 0.5 + 1e-12, "direction {phi} outside the cloud 1.1 ± 0.5");
        for k in 0..11 {
            let t = k as f64;
            let (x, y) = at(k);
            assert!(
                (x - (x0 + 1.5 * t * phi.cos())).abs() < 1e-10 && (y - (y0 + 1.5 * t * phi.sin())).abs() < 1e-10,
                "swimmer {w} at t = {t}"
            );
        }
    }
}

#[test]
fn the_cloud_is_the_swimmers_the_statistics_count_in_any_chunks() {
    // one noisy swimmer: the MSD is its own |R(t) − R(0)|², from the kept positions, bit for bit
    let p = Params { m: 0.2, gamma_r: 0.2, noise_t: 0.01, noise_r: 0.02, seed: 4, ..Params::default() };
    let ic = Initial { r0: 2.0, ..Initial::default() };
    let one = EnsembleSettings { n: 1, t_end: 20.0, samples: 21, dt: 0.02, cloud: 1, ..EnsembleSettings::default() };
    let mut run = EnsembleRun::new(&p, &ic, &one).unwrap();
    run.run(u64::MAX);
    let (c, st) = (run.cloud().to_vec(), run.stats());
    // until it escapes: then the MSD has no swimmer (null), and the cloud holds the state at the
    // crossing, then nothing (an escaped swimmer is followed no further)
    let escaped = st.msd.iter().position(|m| m.is_nan()).unwrap_or(21);
    for k in 0..escaped {
        let (dx, dy) = (c[2 * k] - c[0], c[2 * k + 1] - c[1]);
        assert_eq!(dx * dx + dy * dy, st.msd[k], "sample {k}");
    }
    for k in escaped..21 {
        assert!(st.msd[k].is_nan(), "sample {k}");
        let r = c[2 * k].hypot(c[2 * k + 1]);
        assert!(if k == escaped { r > one.cutoff.unwrap() } else { r.is_nan() }, "sample {k}: R = {r}");
    }
    // many swimmers in small chunks keep the same cloud as in one go; at most n are kept
    let s = EnsembleSettings { n: 50, cloud: 80, ..one };
    let mut whole = EnsembleRun::new(&p, &ic, &s).unwrap();
    whole.run(u64::MAX);
    let mut chunked = EnsembleRun::new(&p, &ic, &s).unwrap();
    while !chunked.run(700) {}
    assert_eq!(whole.cloud().len(), 50 * 21 * 2);
    assert_eq!(
        chunked.cloud().iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
        whole.cloud().iter().map(|v| v.to_bits()).collect::<Vec<_>>()
    );
    let e = EnsembleRun::new(&p, &ic, &EnsembleSettings { cloud: 5000, ..s }).err().unwrap();
    assert_eq!(e.field, "cloud");
}
