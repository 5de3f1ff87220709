//! The circular limit cycles (eqs. 18–22) and their stability (eq. 23) against exact results,
//! and Fig. 5's swimmers settling on them or not.

mod physics_common;

use physics_common::*;
use rototaxis_core::limit_cycles::{self, Branch};
use rototaxis_core::overdamped;
use rototaxis_core::params::{ModelKind, Params};
use std::f64::consts::PI;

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
