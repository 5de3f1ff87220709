//! The scaling symmetries of eqs. (1), (2) and (4) (derived in docs/physics.md) as tests of every
//! public result, away from l = ω = 1, so that a wrong power of l, ω, m or γ fails somewhere:
//! 1. lengths ×λ: R, l, v0 ×λ; γ_R, M, D_t ×λ²;
//! 2. time ÷s: ω, v0, M ×s; m ÷s; T ÷s;
//! 3. forces ×c: m, γ, γ_R, M ×c.
//!
//! Powers of two scale floating point exactly, so there the phase-diagram tiles agree bit for bit.

use rototaxis_core::classify::{self, ClassifySettings, EarlyStop, Grid, TileRect};
use rototaxis_core::limit_cycles;
use rototaxis_core::overdamped;
use rototaxis_core::params::{InitVelocity, Initial, ModelKind, Params};
use rototaxis_core::trajectory::{trajectory, Method, Series, TrajectorySettings};

/// Away from the paper's units on purpose: l, ω ≠ 1, v0 ≠ 1/γ, M ≠ 0.
fn base() -> Params {
    Params {
        m: 0.15,
        mu: 0.9,
        l: 1.3,
        gamma: 0.5,
        gamma_r: 0.25,
        v0: 2.2,
        omega: 0.8,
        torque_m: 0.01,
        ..Params::default()
    }
}

fn start(iv: InitVelocity) -> Initial {
    Initial { r0: 2.5, theta0: 0.3, phi0: 0.9, init_velocity: iv }
}

fn lengths(p: &Params, ic: &Initial, lam: f64) -> (Params, Initial) {
    let q = Params {
        l: p.l * lam,
        v0: p.v0 * lam,
        gamma_r: p.gamma_r * lam * lam,
        torque_m: p.torque_m * lam * lam,
        noise_t: p.noise_t * lam * lam,
        ..*p
    };
    (q, Initial { r0: ic.r0 * lam, ..*ic })
}

fn time(p: &Params, s: f64) -> Params {
    Params { omega: p.omega * s, v0: p.v0 * s, m: p.m / s, torque_m: p.torque_m * s, ..*p }
}

fn forces(p: &Params, c: f64) -> Params {
    Params { m: p.m * c, gamma: p.gamma * c, gamma_r: p.gamma_r * c, torque_m: p.torque_m * c, ..*p }
}

fn run(model: ModelKind, p: &Params, ic: &Initial, t_end: f64) -> Series {
    let s = TrajectorySettings {
        model,
        method: Method::Dopri5 { rtol: 1e-11, atol: 1e-13, dt_max: 0.02 * t_end },
        t_end,
        samples: 201,
        ..TrajectorySettings::default()
    };
    let (series, failure) = trajectory(p, ic, &s).unwrap();
    assert!(failure.is_none());
    series
}

fn close(a: f64, b: f64, tol: f64, what: &str) {
    assert!((a - b).abs() <= tol * (1.0 + a.abs().max(b.abs())), "{what}: {a} vs {b}");
}

const MODELS: [ModelKind; 2] = [ModelKind::Inertial, ModelKind::Overdamped];

#[test]
fn trajectories_scale_with_length() {
    for model in MODELS {
        for iv in [InitVelocity::Rest, InitVelocity::Fluid, InitVelocity::Swim] {
            let (p, ic) = (base(), start(iv));
            let a = run(model, &p, &ic, 40.0);
            for lam in [0.5, 3.0, 7.3] {
                let (q, jc) = lengths(&p, &ic, lam);
                let b = run(model, &q, &jc, 40.0);
                for k in 0..a.t.len() {
                    let what = format!("{model:?} {iv:?} λ = {lam}, sample {k}");
                    close(b.x[k], lam * a.x[k], 1e-6, &what);
                    close(b.y[k], lam * a.y[k], 1e-6, &what);
                    close(b.phi[k], a.phi[k], 1e-6, &what);
                    // τ is a torque: it gains λ² like γ_R and M
                    close(b.torque[k], lam * lam * a.torque[k], 1e-6, &what);
                }
            }
        }
    }
}

#[test]
fn trajectories_scale_with_time() {
    for model in MODELS {
        for iv in [InitVelocity::Rest, InitVelocity::Fluid, InitVelocity::Swim] {
            let (p, ic) = (base(), start(iv));
            let a = run(model, &p, &ic, 40.0);
            for s in [0.25, 2.0, 3.7] {
                // the same samples, s times sooner
                let b = run(model, &time(&p, s), &ic, 40.0 / s);
                for k in 0..a.t.len() {
                    let what = format!("{model:?} {iv:?} s = {s}, sample {k}");
                    close(b.t[k], a.t[k] / s, 1e-12, &what);
                    close(b.x[k], a.x[k], 1e-6, &what);
                    close(b.y[k], a.y[k], 1e-6, &what);
                    close(b.phi_dot[k], s * a.phi_dot[k], 1e-6, &what);
                    close(b.r_dot[k], s * a.r_dot[k], 1e-6, &what);
                }
            }
        }
    }
}

#[test]
fn trajectories_do_not_change_when_every_force_scales() {
    for model in MODELS {
        let (p, ic) = (base(), start(InitVelocity::Rest));
        let a = run(model, &p, &ic, 40.0);
        for c in [0.3, 4.0] {
            let b = run(model, &forces(&p, c), &ic, 40.0);
            for k in 0..a.t.len() {
                close(b.x[k], a.x[k], 1e-6, &format!("{model:?} c = {c}, sample {k}"));
                close(b.torque[k], c * a.torque[k], 1e-6, &format!("{model:?} c = {c}, torque {k}"));
            }
        }
    }
}

#[test]
fn limit_cycles_and_their_eigenvalues_scale() {
    let p = Params { torque_m: 0.0, ..base() };
    let circles = limit_cycles::stability(&p).unwrap();
    assert!(circles.len() >= 2, "{circles:?}");
    let check = |q: &Params, b_factor: f64, rate: f64, what: &str| {
        let other = limit_cycles::stability(q).unwrap();
        assert_eq!(other.len(), circles.len(), "{what}");
        for (a, b) in circles.iter().zip(&other) {
            assert_eq!(a.circle.branch, b.circle.branch, "{what}");
            close(b.circle.b, b_factor * a.circle.b, 1e-9, what);
            close(b.circle.omega0, rate * a.circle.omega0, 1e-9, what);
            close(b.circle.delta, a.circle.delta, 1e-9, what);
            assert_eq!(a.stable, b.stable, "{what}");
            for (x, y) in a.eigenvalues.iter().zip(&b.eigenvalues) {
                close(y.re, rate * x.re, 1e-7, what);
                close(y.im.abs(), rate * x.im.abs(), 1e-7, what);
            }
        }
    };
    for lam in [0.5, 3.0] {
        check(&lengths(&p, &start(InitVelocity::Rest), lam).0, lam, 1.0, &format!("λ = {lam}"));
    }
    for s in [0.5, 3.0] {
        check(&time(&p, s), 1.0, s, &format!("s = {s}"));
    }
    for c in [0.2, 5.0] {
        check(&forces(&p, c), 1.0, 1.0, &format!("c = {c}"));
    }
}

#[test]
fn the_transition_masses_scale() {
    // Fig. 6 parameters, written away from the paper's units
    let p = Params { m: 0.15, mu: 1.0, l: 1.0, gamma: 0.5, gamma_r: 0.25, v0: 2.0, omega: 1.0, ..Params::default() };
    let m_star: Vec<f64> = limit_cycles::transitions(&p, 0.02, 1.0, 200).unwrap().iter().map(|t| t.m).collect();
    assert_eq!(m_star.len(), 2);
    for lam in [0.5, 2.5] {
        let q = lengths(&p, &start(InitVelocity::Rest), lam).0;
        let got: Vec<f64> = limit_cycles::transitions(&q, 0.02, 1.0, 200).unwrap().iter().map(|t| t.m).collect();
        for (a, b) in m_star.iter().zip(&got) {
            close(*b, *a, 1e-6, &format!("m* at λ = {lam}"));
        }
    }
    for s in [0.5, 2.0] {
        // the masses ÷s: search the range ÷s
        let got: Vec<f64> =
            limit_cycles::transitions(&time(&p, s), 0.02 / s, 1.0 / s, 200).unwrap().iter().map(|t| t.m).collect();
        for (a, b) in m_star.iter().zip(&got) {
            close(*b, *a / s, 1e-6, &format!("m* at s = {s}"));
        }
    }
    for c in [0.5, 3.0] {
        let got: Vec<f64> =
            limit_cycles::transitions(&forces(&p, c), 0.02 * c, 1.0 * c, 200).unwrap().iter().map(|t| t.m).collect();
        for (a, b) in m_star.iter().zip(&got) {
            close(*b, *a * c, 1e-6, &format!("m* at c = {c}"));
        }
    }
}

#[test]
fn the_overdamped_quantities_scale() {
    let p = Params { torque_m: 0.0, ..base() };
    let ic = start(InitVelocity::Rest);
    let a = overdamped::summary(&p, &ic).unwrap();
    for lam in [0.5, 3.0] {
        let (q, jc) = lengths(&p, &ic, lam);
        let b = overdamped::summary(&q, &jc).unwrap();
        close(b.kappa0, a.kappa0 / lam, 1e-12, "κ0");
        close(b.r_star.unwrap(), lam * a.r_star.unwrap(), 1e-12, "R*");
        close(b.linear_frequency.unwrap(), a.linear_frequency.unwrap(), 1e-12, "√(2κ0v0)");
        close(b.epicycle_amplitude.unwrap(), lam * a.epicycle_amplitude.unwrap(), 1e-12, "δR̃max");
        // I = R sin α e^(−κ0R²/2v0) gains λ
        close(b.invariant.unwrap(), lam * a.invariant.unwrap(), 1e-12, "I");
    }
    for s in [0.5, 3.0] {
        let b = overdamped::summary(&time(&p, s), &ic).unwrap();
        close(b.kappa0, s * a.kappa0, 1e-12, "κ0");
        close(b.r_star.unwrap(), a.r_star.unwrap(), 1e-12, "R*");
        close(b.linear_frequency.unwrap(), s * a.linear_frequency.unwrap(), 1e-12, "frequency");
    }
    for c in [0.5, 3.0] {
        let b = overdamped::summary(&forces(&p, c), &ic).unwrap();
        close(b.kappa0, a.kappa0, 1e-12, "κ0");
        close(b.r_star.unwrap(), a.r_star.unwrap(), 1e-12, "R*");
    }
    // Fig. 7's Δ_R is a ratio of lengths: unchanged when lengths scale
    let d = overdamped::linear_accuracy(&p, 0.05, 0.1, 3.0).unwrap();
    let (q, _) = lengths(&p, &ic, 3.0);
    let e = overdamped::linear_accuracy(&q, 0.15, 0.1, 3.0).unwrap();
    close(e.ratio, d.ratio, 1e-7, "Δ_R");
}

#[test]
fn phase_diagram_tiles_scale_bit_for_bit_by_powers_of_two() {
    let p = Params { m: 0.15, mu: 1.0, l: 1.0, gamma: 0.5, gamma_r: 0.2, v0: 2.0, omega: 1.0, ..Params::default() };
    let g = Grid { nx: 12, ny: 10, ..Grid::default() };
    let s = ClassifySettings { t_end: 60.0, cutoff: 30.0, early: EarlyStop::OFF, ..ClassifySettings::default() };
    let a = classify::compute_tile(&p, &g, &TileRect::whole(&g), &s).unwrap();
    assert!(a.codes.contains(&0) && a.codes.contains(&1), "a map with both fates: {:?}", a.codes);
    for lam in [0.5, 2.0, 4.0] {
        let (q, _) = lengths(&p, &start(InitVelocity::Rest), lam);
        let h = Grid { r_min: g.r_min * lam, r_max: g.r_max * lam, ..g };
        let t = ClassifySettings { cutoff: s.cutoff * lam, ..s };
        let b = classify::compute_tile(&q, &h, &TileRect::whole(&h), &t).unwrap();
        assert_eq!(b.codes, a.codes, "λ = {lam}");
        for (k, (x, y)) in a.values.iter().zip(&b.values).enumerate() {
            // confined cells carry R(T) (×λ), escaped ones their escape time (unchanged)
            let want = if a.codes[k] == 0 { x * lam } else { *x };
            assert_eq!(y.to_bits(), want.to_bits(), "λ = {lam}, cell {k}");
        }
    }
    // time ÷ s: the maps' accuracy step is in units of 1/max(1, |ω| + v0/R_c, |ω + M/γ_R|)
    // (step_limit::time_unit), so at s = 2 the same dt is already half the step; at s = 0.5 the
    // unit is clamped at 1 and the step (twice the base map's) must be asked for
    let base = s.step(&p).unwrap().used;
    for sc in [0.5, 2.0, 4.0] {
        let dt = Some(if sc > 1.0 { s.dt_for(&p) } else { base / sc });
        let t = ClassifySettings { t_end: s.t_end / sc, dt, ..s };
        let b = classify::compute_tile(&time(&p, sc), &g, &TileRect::whole(&g), &t).unwrap();
        assert_eq!(b.codes, a.codes, "s = {sc}");
        for (k, (x, y)) in a.values.iter().zip(&b.values).enumerate() {
            let want = if a.codes[k] == 0 { *x } else { x / sc };
            assert_eq!(y.to_bits(), want.to_bits(), "s = {sc}, cell {k}");
        }
    }
}
