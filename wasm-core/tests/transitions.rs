//! `transition` finds every change of stability of the circles in its mass range (docs/physics.md,
//! "The linearisation (eq. 23) and m*"): the crossings of Re λ* = 0 and the births and deaths of a
//! stable B± pair member, the latter exactly where g of eq. (22) has a double root.

use rototaxis_core::limit_cycles::{self, b_pair_edges, circles, re_lambda_star, transitions, Branch};
use rototaxis_core::params::Params;

/// The point where a 400-mass scan lost a window: B− is born stable near m = 1.08 and loses its
/// stability 0.0026 later.
fn narrow_window() -> Params {
    Params { gamma: 0.151182, gamma_r: 0.915075, mu: 0.686843, omega: 1.0, v0: 1.780956, ..Params::default() }
}

fn exists(p: &Params, branch: Branch, m: f64) -> bool {
    circles(&Params { m, ..*p }).iter().any(|c| c.branch == branch)
}

#[test]
fn a_stable_window_born_with_b_plus_minus_is_found() {
    let p = narrow_window();
    let t = transitions(&p, 0.005, 2.0, 400).unwrap();
    let b_minus: Vec<_> = t.iter().filter(|t| t.branch == Branch::BMinus).collect();
    assert_eq!(b_minus.len(), 2, "{t:?}");
    let (birth, crossing) = (b_minus[0], b_minus[1]);
    assert_eq!((birth.kind, birth.direction), ("birth", "stabilizes"));
    assert_eq!((crossing.kind, crossing.direction), ("crossing", "destabilizes"));
    assert!((crossing.m - 1.082172).abs() < 1e-6, "m* = {}", crossing.m);
    // the birth: B− absent just below, present and stable just above, unstable past m*
    let mb = birth.m;
    assert!(!exists(&p, Branch::BMinus, mb * (1.0 - 1e-7)) && exists(&p, Branch::BMinus, mb * (1.0 + 1e-7)));
    assert!(re_lambda_star(&p, Branch::BMinus, 0.5 * (mb + crossing.m)).unwrap() < 0.0);
    assert!(re_lambda_star(&p, Branch::BMinus, crossing.m + 1e-4).unwrap() > 0.0);
    // and the window, 2.6e-3 wide, is narrower than the scan's step of 5e-3
    assert!(crossing.m - mb < (2.0 - 0.005) / 400.0);
}

#[test]
fn the_births_are_the_double_roots_of_the_circles_condition() {
    // at M1 and M2 the minimum over ω0 of g = m²ω0⁴ + γ²(ω0 − ω)² − γ² v0 κ0 is zero
    let p = narrow_window();
    let (m1, m2) = b_pair_edges(&p).expect("a gap in the existence of B±");
    for m in [m1, m2] {
        let q = Params { m, ..p };
        let (m2q, g2) = (q.m * q.m, q.gamma * q.gamma);
        let g = |w: f64| m2q * w.powi(4) + g2 * (w - q.omega).powi(2) - g2 * q.v0 * q.kappa0();
        // g is convex in ω0 (g'' = 12m²ω0² + 2γ² > 0): its minimum where g' = 0, by bisection
        let dg = |w: f64| 4.0 * m2q * w.powi(3) + 2.0 * g2 * (w - q.omega);
        let (mut a, mut b) = (-10.0, 10.0);
        for _ in 0..200 {
            let mid = 0.5 * (a + b);
            if dg(mid) < 0.0 {
                a = mid
            } else {
                b = mid
            }
        }
        let min = g(0.5 * (a + b));
        assert!(min.abs() < 1e-9 * g2 * q.v0 * q.kappa0(), "m = {m}: min g = {min}");
    }
    // B± exist below M1 and above M2 and not between
    assert!(exists(&p, Branch::BPlus, m1 * 0.99) && !exists(&p, Branch::BPlus, 0.5 * (m1 + m2)));
    assert!(exists(&p, Branch::BPlus, m2 * 1.01));
    // no gap where the rototaxis is strong enough: the Fig. 5 parameters have B± at every m
    assert_eq!(b_pair_edges(&Params { gamma: 0.5, v0: 2.0, gamma_r: 0.25, ..Params::default() }), None);
}

/// A small deterministic generator for the property test (splitmix64).
struct Mix(u64);
impl Mix {
    fn unit(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        (z ^ (z >> 31)) as f64 / u64::MAX as f64
    }
    fn log(&mut self, a: f64, b: f64) -> f64 {
        (a.ln() + self.unit() * (b.ln() - a.ln())).exp()
    }
}

/// An independent reference: Re λ* of every branch on `n` log-spaced masses, each change of sign
/// or of existence bisected (existence by `circles`, stability by the eigenvalues).
fn dense_scan(p: &Params, m_min: f64, m_max: f64, n: usize) -> Vec<(Branch, f64, bool)> {
    let mut out = Vec::new();
    for branch in [Branch::A, Branch::BMinus, Branch::BPlus] {
        let stable = |m: f64| re_lambda_star(p, branch, m).map(|r| r < 0.0);
        let mut prev: Option<(f64, Option<bool>)> = None;
        for i in 0..=n {
            let m = m_min * (m_max / m_min).powf(i as f64 / n as f64);
            let s = stable(m);
            if let Some((m0, s0)) = prev {
                // a change of "stable": a crossing, or a birth or death of a stable branch
                if s0.unwrap_or(false) != s.unwrap_or(false) {
                    let (mut a, mut b) = (m0, m);
                    for _ in 0..100 {
                        let mid = 0.5 * (a + b);
                        if stable(mid).unwrap_or(false) == s0.unwrap_or(false) {
                            a = mid;
                        } else {
                            b = mid;
                        }
                    }
                    out.push((branch, 0.5 * (a + b), s.unwrap_or(false)));
                }
            }
            prev = Some((m, s));
        }
    }
    out.sort_by(|a, b| a.1.total_cmp(&b.1));
    out
}

/// The property: at random points of the allowed box, `transition` with its 400-mass scan finds
/// every change of stability a 20,000-mass scan finds, to 1e-5 relative, and no other. The short
/// version runs in `npm test`; `npm run fuzz` runs 200 points (TRANSITION_POINTS).
#[test]
fn transition_finds_what_a_dense_scan_finds_at_random_points() {
    let points: usize = std::env::var("TRANSITION_POINTS").ok().and_then(|v| v.parse().ok()).unwrap_or(12);
    let mut u = Mix(36);
    let (m_min, m_max) = (0.005, 2.0);
    let mut births_seen = 0;
    for k in 0..points {
        let p = Params {
            gamma: u.log(0.05, 5.0),
            gamma_r: u.log(0.01, 5.0),
            mu: u.unit(),
            v0: u.log(0.1, 10.0),
            omega: if u.unit() < 0.5 { 1.0 } else { u.log(0.3, 3.0) },
            ..Params::default()
        };
        let found = transitions(&p, m_min, m_max, 400).unwrap();
        let reference = dense_scan(&p, m_min, m_max, 20_000);
        let what = format!("point {k}: {p:?}\n  found {found:?}\n  scan {reference:?}");
        assert_eq!(found.len(), reference.len(), "{what}");
        for (t, (branch, m, stable_above)) in found.iter().zip(&reference) {
            assert_eq!(t.branch, *branch, "{what}");
            assert!((t.m - m).abs() < 1e-5 * m, "{what}");
            assert_eq!(t.direction == "stabilizes", *stable_above, "{what}");
        }
        births_seen += found.iter().filter(|t| t.kind != "crossing").count();
    }
    eprintln!("{points} points, {births_seen} births or deaths of a stable branch");
}

#[test]
fn never_are_both_members_of_the_pair_born_stable() {
    // at the birth B− and B+ are one circle whose linearisation has a second zero eigenvalue
    // besides the rotation's; past it that eigenvalue is ±c√(m − M2), of opposite signs on the two
    // branches: one of them is born a saddle. Searched over the box: never both.
    let mut u = Mix(7);
    let mut births = 0;
    for _ in 0..400 {
        let p = Params {
            gamma: u.log(0.05, 5.0),
            gamma_r: u.log(0.01, 5.0),
            mu: u.unit(),
            v0: u.log(0.1, 10.0),
            omega: u.log(0.3, 3.0),
            ..Params::default()
        };
        let Some((_, m2)) = b_pair_edges(&p) else { continue };
        births += 1;
        let m = m2 * (1.0 + 1e-6);
        let stable = |b: Branch| limit_cycles::re_lambda_star(&p, b, m).is_some_and(|r| r < 0.0);
        assert!(!(stable(Branch::BMinus) && stable(Branch::BPlus)), "{p:?}");
    }
    assert!(births > 20, "{births} births in the sample");
}
