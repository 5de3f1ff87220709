//! The fit (src/fit) on synthetic tracks: the core's converged trajectory (Dormand–Prince at
//! tight tolerances, an integrator the fit does not use), sampled, with Gaussian measurement
//! noise of known σ. A noise-free track gives the truth back to 1e-6; a noisy one within its
//! stated errors; over 100 tracks the 95 % intervals hold the truth in 90–99 % of them.

use rototaxis_core::fit::free::{parse_list, Free};
use rototaxis_core::fit::track::Track;
use rototaxis_core::fit::{fit, FitSpec, ModelFit};
use rototaxis_core::params::{Initial, ModelKind, Params};
use rototaxis_core::rng::Rng;
use rototaxis_core::trajectory::{trajectory, Method, TrajectorySettings};

/// A track of `samples` samples over [0, t_end] from the truth, with noise σ on x and y and σ_φ
/// on φ (None: no φ column).
fn synthetic(
    p: &Params,
    ic: &Initial,
    model: ModelKind,
    t_end: f64,
    samples: usize,
    noise: (f64, Option<f64>, u64),
) -> Track {
    let (sigma, sigma_phi, seed) = noise;
    let settings = TrajectorySettings {
        model,
        t_end,
        samples,
        method: Method::Dopri5 { rtol: 1e-12, atol: 1e-13, dt_max: 0.05 },
        ..TrajectorySettings::default()
    };
    let (s, failure) = trajectory(p, ic, &settings).unwrap();
    assert!(failure.is_none(), "{failure:?}");
    let mut rng = Rng::new(seed);
    let mut noisy = |v: f64, sd: f64| v + sd * rng.normal();
    let x = s.x.iter().map(|&v| noisy(v, sigma)).collect();
    let y = s.y.iter().map(|&v| noisy(v, sigma)).collect();
    let phi = sigma_phi.map(|sd| s.phi.iter().map(|&v| noisy(v, sd)).collect());
    Track { t: s.t.clone(), x, y, phi, ignored: vec![] }
}

fn spec(model: ModelKind, free: &str, truth: &Params, guess: &[(Free, f64)]) -> FitSpec {
    let mut base = *truth;
    for &(f, v) in guess {
        f.set(&mut base, v);
    }
    FitSpec { model, free: parse_list(free).unwrap(), base, windows: None, starts: 3 }
}

fn truth_of(f: &ModelFit, truth: &Params) -> Vec<f64> {
    f.free.iter().map(|p| p.get(truth)).collect()
}

#[test]
fn a_noise_free_track_gives_the_truth_back_to_1e_6() {
    // inertial, confined on its circle (Fig. 5, m = 0.15), guesses 30 % off
    let truth = Params { m: 0.15, ..Params::default() };
    let track = synthetic(&truth, &Initial::default(), ModelKind::Inertial, 30.0, 301, (0.0, None, 1));
    let s = spec(ModelKind::Inertial, "m,gamma_r,v0", &truth, &[(Free::M, 0.2), (Free::GammaR, 0.15), (Free::V0, 2.5)]);
    let f = fit(&track, &s).unwrap();
    assert!(f.converged, "{}", f.termination);
    for (est, want) in f.estimates.iter().zip(truth_of(&f, &truth)) {
        assert!(((est - want) / want).abs() < 1e-6, "{:?}: {est} against {want}", f.free);
    }
    // overdamped, with φ: v0 and κ0 (through μ̃)
    let truth = Params { mu: 0.8, ..Params::default() };
    let track = synthetic(&truth, &Initial::default(), ModelKind::Overdamped, 30.0, 301, (0.0, Some(0.0), 2));
    let s = spec(ModelKind::Overdamped, "v0,mu", &truth, &[(Free::V0, 1.5), (Free::Mu, 0.5)]);
    let f = fit(&track, &s).unwrap();
    assert!(f.converged, "{}", f.termination);
    for (est, want) in f.estimates.iter().zip(truth_of(&f, &truth)) {
        assert!(((est - want) / want).abs() < 1e-6, "{:?}: {est} against {want}", f.free);
    }
}

/// |estimate − truth| within 4 standard errors, each parameter.
fn within_errors(f: &ModelFit, truth: &Params) {
    assert!(f.converged, "{}", f.termination);
    for ((est, se), (want, p)) in f.estimates.iter().zip(&f.standard_errors).zip(truth_of(f, truth).iter().zip(&f.free))
    {
        assert!(se.is_finite() && *se > 0.0, "{}: se {se}", p.name());
        assert!((est - want).abs() < 4.0 * se, "{}: {est} ± {se} against {want}", p.name());
    }
}

#[test]
fn noisy_tracks_give_the_truth_within_their_errors_confined_escaping_with_and_without_phi() {
    // confined (Fig. 5 right, m = 0.15) without φ; σ = 0.02 l
    let confined = Params { m: 0.15, ..Params::default() };
    let track = synthetic(&confined, &Initial::default(), ModelKind::Inertial, 40.0, 401, (0.02, None, 3));
    let f = fit(&track, &spec(ModelKind::Inertial, "m,gamma_r", &confined, &[(Free::M, 0.2), (Free::GammaR, 0.25)]))
        .unwrap();
    within_errors(&f, &confined);
    assert!((f.sigma - 0.02).abs() < 0.004, "σ {}", f.sigma);
    assert!(f.sigma_phi.is_none());
    // escaping (Fig. 5 left, m = 0.05, R grows), with φ, over several windows
    let escaping = Params { m: 0.05, gamma_r: 0.25, ..Params::default() };
    let track = synthetic(&escaping, &Initial::default(), ModelKind::Inertial, 40.0, 401, (0.02, Some(0.02), 4));
    assert!(track.x.last().unwrap().hypot(*track.y.last().unwrap()) > 4.0, "the track escapes");
    let f = fit(&track, &spec(ModelKind::Inertial, "m,gamma_r,v0", &escaping, &[(Free::M, 0.07), (Free::GammaR, 0.3)]))
        .unwrap();
    within_errors(&f, &escaping);
    assert!(f.windows >= 4, "{} windows", f.windows);
    assert!((f.sigma_phi.unwrap() - 0.02).abs() < 0.004, "σ_φ {:?}", f.sigma_phi);
    // overdamped, without φ
    let od = Params { mu: 0.8, torque_m: 0.1, ..Params::default() };
    let track = synthetic(&od, &Initial::default(), ModelKind::Overdamped, 40.0, 401, (0.02, None, 5));
    let f = fit(
        &track,
        &spec(ModelKind::Overdamped, "v0,mu,torque_m", &od, &[(Free::V0, 1.5), (Free::Mu, 0.5), (Free::TorqueM, 0.0)]),
    )
    .unwrap();
    within_errors(&f, &od);
}

#[test]
fn its_95_percent_intervals_hold_the_truth_in_90_to_99_percent_of_100_tracks() {
    let truth = Params { m: 0.15, ..Params::default() };
    let mut covered = [0usize; 2];
    let n = 100;
    for seed in 0..n {
        let track = synthetic(&truth, &Initial::default(), ModelKind::Inertial, 20.0, 201, (0.03, None, 1000 + seed));
        let f = fit(&track, &spec(ModelKind::Inertial, "m,gamma_r", &truth, &[])).unwrap();
        assert!(f.converged, "seed {seed}: {}", f.termination);
        for (k, ((est, se), want)) in f.estimates.iter().zip(&f.standard_errors).zip(truth_of(&f, &truth)).enumerate() {
            if (est - want).abs() <= 1.96 * se {
                covered[k] += 1;
            }
        }
    }
    println!("95 % intervals: m covered in {}, gamma_r in {} of {n} tracks", covered[0], covered[1]);
    for c in covered {
        assert!((90..=99).contains(&c), "covered {c} of {n}");
    }
}

#[test]
fn the_criteria_prefer_the_model_that_made_the_track() {
    // an overdamped track (Fig. 2's parameters, κ0 = 1) and an inertial one (Fig. 5, m = 0.15)
    let od = Params { m: 2.0, gamma: 1.0, gamma_r: 1.0, v0: 1.0, ..Params::default() };
    let inertial = Params { m: 0.15, ..Params::default() };
    let cases = [(od, ModelKind::Overdamped, "v0,mu"), (inertial, ModelKind::Inertial, "m,gamma_r,v0,mu")];
    for (seed, (truth, made_by, _)) in cases.iter().enumerate() {
        let ic = Initial { r0: 2.0, ..Initial::default() };
        let track = synthetic(truth, &ic, *made_by, 30.0, 301, (0.02, None, 20 + seed as u64));
        let fits: Vec<ModelFit> = cases
            .iter()
            .map(|(_, model, free)| {
                fit(
                    &track,
                    &FitSpec { model: *model, free: parse_list(free).unwrap(), base: *truth, windows: None, starts: 3 },
                )
                .unwrap()
            })
            .collect();
        let (by_aic, by_bic) = (
            fits.iter().min_by(|a, b| a.aic.total_cmp(&b.aic)).unwrap(),
            fits.iter().min_by(|a, b| a.bic.total_cmp(&b.bic)).unwrap(),
        );
        assert_eq!(
            (by_aic.model, by_bic.model),
            (*made_by, *made_by),
            "a {made_by:?} track: AIC {:?}, BIC {:?}",
            fits.iter().map(|f| f.aic).collect::<Vec<_>>(),
            fits.iter().map(|f| f.bic).collect::<Vec<_>>()
        );
        let right = fits.iter().find(|f| f.model == *made_by).unwrap();
        within_errors(right, truth);
    }
}

#[test]
fn a_fit_started_far_from_the_truth_finds_it_or_says_it_did_not() {
    // the confined swimmer of Fig. 5, the guesses a factor 3-5 off
    let truth = Params { m: 0.15, ..Params::default() };
    let track = synthetic(&truth, &Initial::default(), ModelKind::Inertial, 30.0, 301, (0.02, None, 40));
    let mut found = 0;
    for (m, gamma_r, v0) in [(0.6, 0.05, 1.0), (0.03, 0.8, 4.0), (0.5, 0.6, 3.0), (0.05, 0.07, 1.2)] {
        let s =
            spec(ModelKind::Inertial, "m,gamma_r,v0", &truth, &[(Free::M, m), (Free::GammaR, gamma_r), (Free::V0, v0)]);
        match fit(&track, &s) {
            Ok(f) if f.converged && (f.sigma - 0.02).abs() < 0.005 => {
                within_errors(&f, &truth);
                found += 1;
            }
            // a fit that says it converged has found the noise's level: the truth, not a valley
            Ok(f) => assert!(
                !f.converged,
                "from ({m}, {gamma_r}, {v0}): converged with σ {} (the noise is 0.02): {:?}",
                f.sigma, f.estimates
            ),
            Err(e) => panic!("from ({m}, {gamma_r}, {v0}): {e}"),
        }
    }
    println!("{found} of 4 far starts found the truth");
    assert!(found >= 2, "{found} of 4 far starts found the truth");
}

/// The example track of docs/fit.md, public/fit-example.csv: synthetic, from the parameters its
/// header names. `UPDATE_EXAMPLE=1 cargo test --release --test fit` writes it.
fn example_track() -> String {
    let truth = Params { m: 0.15, gamma_r: 0.2, ..Params::default() };
    let (sigma, sigma_phi, seed) = (0.02, 0.05, 7);
    let track = synthetic(&truth, &Initial::default(), ModelKind::Inertial, 30.0, 301, (sigma, Some(sigma_phi), seed));
    let mut s = String::new();
    s += "# SYNTHETIC track, not a measurement: made by wasm-core/tests/fit.rs (example_track) from eqs. (1)-(2)\n";
    s += "# integrated by Dormand-Prince at rtol 1e-12, with Gaussian measurement noise added\n";
    s += &format!(
        "# truth: m = {}, gamma = {}, gamma_r = {}, mu = {}, v0 = {}, l = {}, omega = {}, torque_m = {} (paper units)\n",
        truth.m, truth.gamma, truth.gamma_r, truth.mu, truth.v0, truth.l, truth.omega, truth.torque_m
    );
    s += &format!("# initial: R = 2.5, theta = 0, phi = pi/4, at rest; noise: sigma = {sigma} (x, y), sigma_phi = {sigma_phi}, seed {seed}\n");
    s += "# fit it: rototaxis fit --data public/fit-example.csv --free m,gamma_r,v0\n";
    s += "t,x,y,phi\n";
    for (i, phi) in track.phi.as_ref().unwrap().iter().enumerate() {
        s += &format!("{:.2},{:.6},{:.6},{:.6}\n", track.t[i], track.x[i], track.y[i], phi);
    }
    s
}

#[test]
fn the_example_track_is_the_synthetic_track_its_header_names_and_fits_back() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../public/fit-example.csv");
    let want = example_track();
    if std::env::var("UPDATE_EXAMPLE").is_ok() {
        std::fs::write(path, &want).unwrap();
    }
    let have = std::fs::read_to_string(path).expect("public/fit-example.csv (UPDATE_EXAMPLE=1 writes it)");
    assert!(
        have == want,
        "public/fit-example.csv is not the track tests/fit.rs makes: UPDATE_EXAMPLE=1 cargo test --release --test fit"
    );
    let track = rototaxis_core::fit::track::parse_csv(&have).unwrap();
    let truth = Params { m: 0.15, gamma_r: 0.2, ..Params::default() };
    let f = fit(
        &track,
        &spec(ModelKind::Inertial, "m,gamma_r,v0", &truth, &[(Free::M, 0.2), (Free::GammaR, 0.25), (Free::V0, 2.5)]),
    )
    .unwrap();
    within_errors(&f, &truth);
}

/// The Kalman filter on noisy swimmers: D_t and D_r within 3 of their standard errors on each
/// track (two in `npm test`; `KALMAN_TRACKS=20` for more), printed with σ and the parameters.
#[test]
fn the_kalman_filter_finds_the_process_noise_of_a_noisy_swimmer() {
    use rototaxis_core::fit::kalman::fit_process_noise;
    // Fig. 5's confined swimmer with intrinsic noise D_t, D_r, measured with noise σ
    let (dt_true, dr_true, sigma) = (0.004, 0.01, 0.01);
    let truth = Params { m: 0.15, noise_t: dt_true, noise_r: dr_true, seed: 3, ..Params::default() };
    let settings = TrajectorySettings {
        t_end: 60.0,
        samples: 601,
        method: Method::Etdrk4 { dt: 0.002 },
        ..TrajectorySettings::default()
    };
    let tracks = std::env::var("KALMAN_TRACKS").map_or(2, |v| v.parse().unwrap());
    for seed in 0..tracks {
        let p = Params { seed: 100 + seed, ..truth };
        let (s, failure) = trajectory(&p, &Initial::default(), &settings).unwrap();
        assert!(failure.is_none());
        let mut rng = Rng::new(500 + seed);
        let track = Track {
            t: s.t.clone(),
            x: s.x.iter().map(|&v| v + sigma * rng.normal()).collect(),
            y: s.y.iter().map(|&v| v + sigma * rng.normal()).collect(),
            phi: None,
            ignored: vec![],
        };
        // the deterministic fit first: its parameters and state start the filter's search
        let det = fit(
            &track,
            &spec(ModelKind::Inertial, "m,gamma_r,v0", &Params { noise_t: 0.0, noise_r: 0.0, ..truth }, &[]),
        )
        .unwrap();
        let mut p0 = nalgebra::Matrix6::zeros();
        for (i, v) in [sigma, sigma, 0.1, 0.1, 0.1, 0.1].iter().enumerate() {
            p0[(i, i)] = v * v;
        }
        let n = fit_process_noise(&track, &det.params, &det.free, &det.initial, &p0, det.sigma, (1e-3, 1e-3)).unwrap();
        println!(
            "track {seed}: D_t {:.5} ± {:.5} (truth {dt_true}), D_r {:.5} ± {:.5} (truth {dr_true}), σ {:.5} ± {:.5} (truth {sigma}); m, gamma_r, v0 {:.4?} ± {:.4?} (deterministic fit: m {:.4}, σ {:.3})",
            n.noise_t, n.standard_errors[0], n.noise_r, n.standard_errors[1], n.sigma, n.standard_errors[2], n.estimates, n.estimate_errors, det.estimates[0], det.sigma
        );
        assert!(n.converged);
        assert!(
            (n.noise_t - dt_true).abs() < 3.0 * n.standard_errors[0],
            "track {seed}: D_t {} ± {}",
            n.noise_t,
            n.standard_errors[0]
        );
        assert!(
            (n.noise_r - dr_true).abs() < 3.0 * n.standard_errors[1],
            "track {seed}: D_r {} ± {}",
            n.noise_r,
            n.standard_errors[1]
        );
    }
}

/// The fit wherever the sliders reach: the eight corners of (m, γ, γ_R) at the sliders' ends
/// (m 0.01–2, γ 0.05–5, γ_R 0.01–5; v0 = 2), noise-free tracks without φ, m and γ_R free,
/// guesses 20 % off. Light and stiff, heavy and free, confined and escaping to R = 2000: each
/// gives the truth back to 1e-5 (measured: 6e-12 to 1.6e-6, the largest at the stiff swimmer
/// escaping to R = 2000). One corner, heavy with γ = 5 and γ_R = 0.01 (a pendulum in φ with
/// almost no damping, swinging faster as the swimmer escapes to R = 300, where a swim speed of 2
/// barely shows in the positions), is not found: it must say so and never claim convergence.
#[test]
fn the_sliders_corners_give_the_truth_back_or_say_they_did_not() {
    let mut wrong = vec![];
    for &m in &[0.01, 2.0] {
        for &gamma in &[0.05, 5.0] {
            for &gamma_r in &[0.01, 5.0] {
                let truth = Params { m, gamma, gamma_r, ..Params::default() };
                let track = synthetic(&truth, &Initial::default(), ModelKind::Inertial, 20.0, 201, (0.0, None, 3));
                let guess = [(Free::M, 1.2 * m), (Free::GammaR, 0.8 * gamma_r)];
                let f = fit(&track, &spec(ModelKind::Inertial, "m,gamma_r", &truth, &guess)).unwrap();
                let worst =
                    f.estimates.iter().zip(truth_of(&f, &truth)).map(|(e, w)| ((e - w) / w).abs()).fold(0.0, f64::max);
                eprintln!(
                    "m {m} gamma {gamma} gamma_r {gamma_r}: {} {:?}, worst {worst:.1e}, sigma {:.1e}",
                    f.termination, f.estimates, f.sigma
                );
                let hard = m == 2.0 && gamma == 5.0 && gamma_r == 0.01;
                if (f.converged && worst > 1e-5) || (!f.converged && !hard) {
                    wrong.push((m, gamma, gamma_r, f.termination.clone(), worst));
                }
            }
        }
    }
    assert!(wrong.is_empty(), "{wrong:?}");
}

/// The overdamped model at the corners of the sliders' m (0.01–2) and γ_R (0.01–5), v0 = 2: κ0
/// from 0.001 to 100. Noise-free tracks without φ, m and v0 free from guesses 20 % off. Three
/// give the truth back to 1e-6 (measured: 1e-10 to 8e-10); m = 2 with γ_R = 0.01 (κ0 = 100: the
/// heading snaps to the torque's alignment within 0.01/ω) is not found, and must say so.
#[test]
fn the_overdamped_corners_give_the_truth_back_or_say_they_did_not() {
    let mut wrong = vec![];
    for &m in &[0.01, 2.0] {
        for &gamma_r in &[0.01, 5.0] {
            let truth = Params { m, gamma_r, ..Params::default() };
            let track = synthetic(&truth, &Initial::default(), ModelKind::Overdamped, 20.0, 201, (0.0, None, 5));
            let guess = [(Free::M, 1.2 * m), (Free::V0, 0.8 * truth.v0)];
            let f = fit(&track, &spec(ModelKind::Overdamped, "m,v0", &truth, &guess)).unwrap();
            let worst =
                f.estimates.iter().zip(truth_of(&f, &truth)).map(|(e, w)| ((e - w) / w).abs()).fold(0.0, f64::max);
            eprintln!("overdamped m {m} gamma_r {gamma_r}: {} {:?}, worst {worst:.1e}", f.termination, f.estimates);
            let hard = m == 2.0 && gamma_r == 0.01;
            if (f.converged && worst > 1e-6) || (!f.converged && !hard) {
                wrong.push((m, gamma_r, f.termination.clone(), worst));
            }
        }
    }
    assert!(wrong.is_empty(), "{wrong:?}");
}
