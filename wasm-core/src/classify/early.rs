//! Exact early stopping for phase-diagram cells of the noise-free inertial model: a cell stops
//! as soon as its fate at time T is certain, with the same outcome code as the full run.
//!
//! ## Certified escape
//! From the polar equations (18), with g = γ/m and a = γv0/m (rest frame, w = θ̇):
//!   R̈ = R w² − g Ṙ + a cos α,        ẇ = −g (w − ω) − a sin α / R − 2 Ṙ w / R.
//! Neither depends on φ except through |cos α|, |sin α| ≤ 1. Take the region
//!   S = { R ≥ R1, Ṙ ≥ 0, w1 ≤ w ≤ w2, Ṙ ≤ κ R },   0 < w1 < ω < w2.
//! On each face the flow points inwards when
//!   (F1) Ṙ = 0:   R̈ ≥ R1 w1² − a > 0                           ⇐ R1 w1² > a
//!   (F2) w = w2:  ẇ ≤ −g (w2 − ω) + a/R1 < 0  (Ṙ w ≥ 0)          ⇐ g (w2 − ω) R1 > a
//!   (F3) w = w1:  ẇ ≥ g (ω − w1) − a/R1 − 2 κ w1 > 0              ⇐ that inequality
//!   (F4) Ṙ = κR:  d(Ṙ/R)/dt = R̈/R − (Ṙ/R)² ≤ w2² + a/R1 − g κ − κ² < 0
//! so S is forward invariant. Inside S, R̈ ≥ c R − g Ṙ with c = w1² − a/R > 0, hence
//! Ṙ(t) ≥ (c R/g)(1 − e^{−gt}) and R(t) ≥ R + (c R/g)(t − (1 − e^{−gt})/g): R passes any cut-off,
//! and a cell whose bound passes the cut-off before T is escaped for sure (brute force agrees).
//!
//! ## Certified confinement
//! A cell whose state enters the certified basin of a stable circular limit cycle (basin.rs: a
//! Lyapunov sublevel set of the reduced co-rotating system, with the nonlinear remainder bounded
//! on it) converges to the circle and stays inside R0 + ρe < cut-off: it is confined at T.

use super::approach::{self, Approach};
use super::basin::Basin;
use super::{CellResult, ClassifySettings, Outcome};
use crate::limit_cycles;
use crate::params::Params;

pub use super::settings::EarlyStop;

/// Steps between two checks of the certificates (cheap next to the integration).
pub const CHECK_EVERY: u64 = 40;
/// A cell farther than FAR basin radii (in R) from every stable circle is checked only every
/// CHECK_FAR × CHECK_EVERY steps: it cannot reach a basin sooner (from 1000 radii it needs
/// ln 1000 / |Re λ*| time units, hundreds of steps), so where no check can succeed, the checks cost
/// a quarter (under 3 %, `npm run bench`). The schedule depends on the cell alone: same bits.
pub const FAR: f64 = 1e3;
pub const CHECK_FAR: u64 = 8;

/// The invariant escape region S for the parameters, if one exists.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EscapeRegion {
    pub r1: f64,
    pub w1: f64,
    pub w2: f64,
    pub kappa: f64,
    g: f64,
    a: f64,
}

impl EscapeRegion {
    /// The smallest R1 over a few choices of w1, w2; None when ω ≤ 0 or v0 = 0 (no escape here).
    pub fn new(p: &Params) -> Option<Self> {
        let (g, a, w) = (p.gamma / p.m, p.gamma * p.v0 / p.m, p.omega);
        if !(w > 0.0) || !(a > 0.0) || !g.is_finite() || !a.is_finite() {
            return None;
        }
        let mut best: Option<EscapeRegion> = None;
        for i in 1..20 {
            let w1 = w * i as f64 / 20.0;
            for j in 1..20 {
                let w2 = w * (1.0 + j as f64 / 10.0);
                // R1 from (F1) and (F2), then κ from (F4) (smallest root, with a margin), then (F3)
                let r1 = (a / (w1 * w1)).max(a / (g * (w2 - w))) * 1.05;
                let rhs = w2 * w2 + a / r1;
                let kappa = 1.05 * (-g + (g * g + 4.0 * rhs).sqrt()) / 2.0;
                let f3 = g * (w - w1) - a / r1 - 2.0 * kappa * w1;
                let f4 = w2 * w2 + a / r1 - g * kappa - kappa * kappa;
                if f3 > 0.0 && f4 < 0.0 && r1.is_finite() && best.is_none_or(|b| r1 < b.r1) {
                    best = Some(EscapeRegion { r1, w1, w2, kappa, g, a });
                }
            }
        }
        best
    }

    /// Whether (R, Ṙ, θ̇) lies in S.
    #[inline]
    pub fn contains(&self, r: f64, r_dot: f64, theta_dot: f64) -> bool {
        r >= self.r1 && r_dot >= 0.0 && theta_dot >= self.w1 && theta_dot <= self.w2 && r_dot <= self.kappa * r
    }

    /// A time within which R certainly passes `cutoff` from a state in S at radius r (an upper
    /// bound, found to 1e-6 of itself: this runs once per escaping cell).
    pub fn time_to(&self, r: f64, cutoff: f64) -> f64 {
        if r >= cutoff {
            return 0.0;
        }
        let c = self.w1 * self.w1 - self.a / r;
        let g = self.g;
        let bound = |t: f64| r + (c * r / g) * (t - (1.0 - libm::exp(-g * t)) / g);
        let mut hi = 1.0;
        while bound(hi) < cutoff && hi < 1e12 {
            hi *= 2.0;
        }
        let mut lo = 0.0;
        for _ in 0..24 {
            let mid = 0.5 * (lo + hi);
            if bound(mid) >= cutoff {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        hi
    }
}

/// The stable circles a confined cell may settle on, each with its certified basin (basin.rs).
#[derive(Debug, Clone)]
pub struct Attractors {
    pub basins: Vec<Basin>,
    /// per basin, the approach to it (approach.rs), where it fits inside the cut-off
    pub approaches: Vec<Option<Approach>>,
}

impl Attractors {
    /// The basins of the stable circles inside the cut-off that a cell can reach within T. Near a
    /// circle the distance decays like e^{Re λ* t}: from FAR basin radii a cell needs
    /// ln FAR / |Re λ*| to enter, so a circle with |Re λ*| T < ln FAR (Fig. 4 a and b, m = 0.08 and
    /// 0.1: 1.0 and 3.6 against 6.9) stops no cell in practice, and its checks would cost time.
    /// Leaving a basin out never changes a cell: the cell is then integrated to its end.
    pub fn new(p: &Params, cutoff: f64, t_end: f64) -> Self {
        let basins = limit_cycles::stability(p)
            .unwrap_or_default()
            .into_iter()
            .filter(|s| s.stable == Some(true))
            .filter(|s| s.lambda_star.is_some_and(|l| -l.re * t_end >= libm::log(FAR)))
            .filter_map(|s| Basin::new(p, &s.circle))
            // the basin must lie inside the cut-off: R ≤ R0 + ρe there
            .filter(|b| b.circle.r0 + b.radius < cutoff)
            .collect::<Vec<_>>();
        let approaches = basins.iter().map(|b| Approach::new(p, b, cutoff)).collect();
        Attractors { basins, approaches }
    }

    /// Whether radius r is farther than FAR basin radii from every stable circle.
    #[inline]
    pub fn far(&self, r: f64) -> bool {
        self.basins.iter().all(|b| !((r - b.circle.r0).abs() <= FAR * b.radius))
    }

    /// Whether the Cartesian state (x, y, vx, vy, φ̇, cos φ, sin φ), at radius r > 0, lies in a
    /// certified basin. Only a state within ρe of the circle's radius is tested in full: the rest
    /// cost one comparison.
    #[inline]
    pub fn settled(&self, u: [f64; 7], r: f64) -> Option<&Basin> {
        self.basins.iter().find(|b| (r - b.circle.r0).abs() <= b.radius && b.contains(u))
    }

    /// A state near a basin (V ≤ approach::START · level, at radius r), at time t: carried on to
    /// the basin or to T in the circle's coordinates (approach.rs); None if it is near none, or
    /// leaves the region on the way. The result's steps are the approach's.
    #[inline]
    pub fn approached(&self, u: [f64; 7], r: f64, t: f64, t_end: f64) -> Option<CellResult> {
        // |e_R| ≤ √(V/level) radius/√0.99: farther than that in R (and 10 % more), V > START · level
        let near = 1.1 * (approach::START / 0.99).sqrt();
        for (b, a) in self.basins.iter().zip(&self.approaches) {
            let Some(a) = a else { continue };
            if !((r - b.circle.r0).abs() <= near * b.radius) {
                continue;
            }
            let e = b.deviation(u);
            let v = b.value(&e);
            if v <= approach::START * b.level {
                return a.run(b, e, v, t, t_end);
            }
        }
        None
    }
}

/// Everything a tile needs to stop cells early.
pub struct Certificates {
    pub escape: Option<EscapeRegion>,
    pub attractors: Attractors,
}

impl Certificates {
    pub fn new(p: &Params, cutoff: f64, t_end: f64, early: EarlyStop) -> Self {
        Certificates {
            escape: if early.escape { EscapeRegion::new(p) } else { None },
            attractors: if early.settle {
                Attractors::new(p, cutoff, t_end)
            } else {
                Attractors { basins: Vec::new(), approaches: Vec::new() }
            },
        }
    }

    pub fn any(&self) -> bool {
        self.escape.is_some() || !self.attractors.basins.is_empty()
    }

    /// Steps to the next check of a cell at radius² r2 that no certificate stopped.
    #[inline]
    pub fn next_check_in(&self, r2: f64) -> u64 {
        if self.escape.is_none() && self.attractors.far(r2.sqrt()) {
            CHECK_FAR * CHECK_EVERY
        } else {
            CHECK_EVERY
        }
    }

    /// The certificates for a state u = (x, y, vx, vy, φ̇, cos φ, sin φ) at time t, R² = r2: a
    /// certified escape (its time an upper bound on the crossing) or a settled cell; `steps` is
    /// the caller's to fill.
    #[inline(never)]
    pub fn certify(&self, u: [f64; 7], t: f64, r2: f64, s: &ClassifySettings) -> Option<CellResult> {
        if !u.iter().all(|v| v.is_finite()) || r2 == 0.0 {
            return None;
        }
        let r = r2.sqrt();
        if let Some(region) = &self.escape {
            let r_dot = (u[0] * u[2] + u[1] * u[3]) / r;
            let theta_dot = (u[0] * u[3] - u[1] * u[2]) / r2;
            if region.contains(r, r_dot, theta_dot) {
                // R passes the cut-off no later than this: if that is before T, the fate is sealed
                let t_cross = t + region.time_to(r, s.cutoff);
                if t_cross <= s.t_end {
                    return Some(CellResult { outcome: Outcome::Escaped, value: t_cross, r_final: r, steps: 0 });
                }
            }
        }
        // R(T) of a settled cell is its circle's R0 to within the basin's radius (for every later
        // time, rigorously): R0 is the value, a better estimate of R(T) than R now
        if let Some(b) = self.attractors.settled(u, r) {
            return Some(CellResult { outcome: Outcome::Confined, value: b.circle.r0, r_final: r, steps: 0 });
        }
        self.attractors.approached(u, r, t, s.t_end)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_checks_where_no_basin_can_be_reached_within_t() {
        let fig4 = |m: f64| Params { m, gamma_r: 0.2, ..Params::default() };
        let settle = EarlyStop::default();
        // m = 0.05: no stable circle; m = 0.08 and 0.1: |Re λ*| T = 1.0 and 3.6 < ln 1000
        for m in [0.05, 0.08, 0.1] {
            assert!(!Certificates::new(&fig4(m), 50.0, 200.0, settle).any(), "m = {m}");
        }
        // from m = 0.15 on the circle is reached within T, and at m = 0.1 with a ten times longer T
        for m in [0.15, 0.2, 0.25, 0.4] {
            assert_eq!(Certificates::new(&fig4(m), 50.0, 200.0, settle).attractors.basins.len(), 1, "m = {m}");
        }
        assert!(Certificates::new(&fig4(0.1), 50.0, 2000.0, settle).any());
        // a circle beyond the cut-off is not a basin of the map
        assert!(!Certificates::new(&fig4(0.2), 2.0, 200.0, settle).any());
    }

    #[test]
    fn far_cells_are_checked_less_often() {
        let c =
            Certificates::new(&Params { m: 0.2, gamma_r: 0.2, ..Params::default() }, 50.0, 200.0, EarlyStop::default());
        let b = c.attractors.basins[0];
        let near = b.circle.r0 + 10.0 * b.radius;
        let far = b.circle.r0 + 2.0 * FAR * b.radius;
        assert_eq!(c.next_check_in(near * near), CHECK_EVERY);
        assert_eq!(c.next_check_in(far * far), CHECK_FAR * CHECK_EVERY);
        // with the escape certificate on, every cell is checked at the short interval
        let all = Certificates::new(
            &Params { m: 0.2, gamma_r: 0.2, ..Params::default() },
            50.0,
            200.0,
            EarlyStop { escape: true, settle: true },
        );
        assert_eq!(all.next_check_in(far * far), CHECK_EVERY);
    }

    #[test]
    fn far_means_more_than_far_basin_radii_beyond_the_circle() {
        let c =
            Certificates::new(&Params { m: 0.2, gamma_r: 0.2, ..Params::default() }, 50.0, 200.0, EarlyStop::default());
        let b = c.attractors.basins[0];
        // FAR radii reach past the centre (the radius is under 1 % of R0), so only the outer
        // side has a far region
        let reach = FAR * b.radius;
        assert!(reach > b.circle.r0);
        for r in [0.0, 0.5 * b.circle.r0, b.circle.r0, b.circle.r0 + reach * (1.0 - 1e-9)] {
            assert!(!c.attractors.far(r), "R = {r}");
        }
        for r in [b.circle.r0 + reach * (1.0 + 1e-9), 3.0 * reach] {
            assert!(c.attractors.far(r), "R = {r}");
        }
        // a state within the basin's radius in R is tested in full, one outside it is not settled
        let on = |r: f64| {
            let (w, ph) = (b.circle.omega0, -b.circle.delta);
            [r, 0.0, 0.0, r * w, w, libm::cos(ph), libm::sin(ph)]
        };
        assert!(c.attractors.settled(on(b.circle.r0), b.circle.r0).is_some());
        let out = b.circle.r0 + 1.01 * b.radius;
        assert!(c.attractors.settled(on(out), out).is_none());
    }

    /// A state (x, y, vx, vy, φ̇, cos φ, sin φ) at radius r, angle θ, with Ṙ and θ̇ given.
    fn polar_state(r: f64, th: f64, r_dot: f64, th_dot: f64) -> [f64; 7] {
        let (s, c) = (libm::sin(th), libm::cos(th));
        [r * c, r * s, r_dot * c - r * th_dot * s, r_dot * s + r * th_dot * c, 1.0, 1.0, 0.0]
    }

    #[test]
    fn the_escape_region_is_bounded_by_its_four_faces() {
        let p = Params { m: 0.2, gamma_r: 0.2, ..Params::default() };
        let s = EscapeRegion::new(&p).unwrap();
        let r = 2.0 * s.r1;
        let (w_mid, rd_mid) = (0.5 * (s.w1 + s.w2), 0.5 * s.kappa * r);
        let (lo, hi) = (1.0 - 1e-9, 1.0 + 1e-9);
        assert!(s.contains(r, rd_mid, w_mid));
        // on each face (inside) and a hair beyond it
        assert!(s.contains(s.r1, rd_mid, w_mid) && !s.contains(s.r1 * lo, rd_mid, w_mid));
        assert!(s.contains(r, 0.0, w_mid) && !s.contains(r, -1e-12, w_mid));
        assert!(s.contains(r, rd_mid, s.w1) && !s.contains(r, rd_mid, s.w1 * lo));
        assert!(s.contains(r, rd_mid, s.w2) && !s.contains(r, rd_mid, s.w2 * hi));
        assert!(s.contains(r, s.kappa * r, w_mid) && !s.contains(r, s.kappa * r * hi, w_mid));
    }

    #[test]
    fn the_certified_escape_time_is_where_the_lower_bound_on_r_reaches_the_cut_off() {
        // module comment: in S, R(t) ≥ R + (cR/g)(t − (1 − e^{−gt})/g) with c = w1² − a/R
        let p = Params { m: 0.2, gamma_r: 0.2, ..Params::default() };
        let s = EscapeRegion::new(&p).unwrap();
        let (g, a) = (p.gamma / p.m, p.gamma * p.v0 / p.m);
        for (r, cutoff) in [(s.r1, 50.0), (1.5 * s.r1, 50.0), (s.r1, 1e4), (30.0, 31.0)] {
            let c = s.w1 * s.w1 - a / r;
            let bound = |t: f64| r + (c * r / g) * (t - (1.0 - (-g * t).exp()) / g);
            let t = s.time_to(r, cutoff);
            assert!(bound(t) >= cutoff && bound(t * (1.0 - 1e-5)) < cutoff, "R = {r}, cut-off {cutoff}: t = {t}");
        }
        assert_eq!(s.time_to(50.0, 50.0), 0.0);
        assert_eq!(s.time_to(60.0, 50.0), 0.0);
        // the certificate: a state in S escapes by t + that time, if before T; one outside is not
        // certified (it is far from the stable circle, so not settled either)
        let certs = Certificates::new(&p, 50.0, 200.0, EarlyStop { escape: true, settle: true });
        let settings = ClassifySettings::default();
        let r = 1.2 * s.r1;
        for th in [0.3, 2.0, -2.5] {
            let u = polar_state(r, th, 0.5 * s.kappa * r, 0.5 * (s.w1 + s.w2));
            let e = certs.certify(u, 7.5, r * r, &settings).expect("certified");
            assert_eq!(e.outcome, Outcome::Escaped);
            assert!((e.value - (7.5 + s.time_to(r, 50.0))).abs() < 1e-12, "θ = {th}: {}", e.value);
            assert!((e.r_final - r).abs() < 1e-12);
            let late = certs.certify(u, 199.0, r * r, &settings);
            assert!(late.is_none(), "past T: not certain by T");
            let slow = polar_state(r, th, 0.5 * s.kappa * r, 0.9 * s.w1);
            assert!(certs.certify(slow, 7.5, r * r, &settings).is_none());
        }
        // a state that is not finite, or at the centre, is never certified
        let mut nan = polar_state(r, 0.3, 0.5 * s.kappa * r, 0.5 * (s.w1 + s.w2));
        nan[4] = f64::NAN;
        assert!(certs.certify(nan, 7.5, r * r, &settings).is_none());
        assert!(certs.certify([0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 0.0], 7.5, 0.0, &settings).is_none());
    }

    #[test]
    fn an_escape_region_exists_for_the_fig4_parameters_and_satisfies_its_conditions() {
        for m in [0.08, 0.1, 0.15, 0.2, 0.25, 0.4] {
            let p = Params { m, gamma_r: 0.2, ..Params::default() };
            let s = EscapeRegion::new(&p).expect("a region");
            let (g, a, w) = (p.gamma / p.m, p.gamma * p.v0 / p.m, p.omega);
            // (F1)-(F4) of the module comment
            assert!(s.r1 * s.w1 * s.w1 > a);
            assert!(g * (s.w2 - w) * s.r1 > a);
            assert!(g * (w - s.w1) - a / s.r1 - 2.0 * s.kappa * s.w1 > 0.0);
            assert!(s.w2 * s.w2 + a / s.r1 - g * s.kappa - s.kappa * s.kappa < 0.0);
            // beyond the co-rotating circle R_A = γv0/(mω²), as docs/physics.md says escape must be
            assert!(s.r1 > a / (w * w), "m = {m}: R1 = {}", s.r1);
        }
        assert!(EscapeRegion::new(&Params { omega: -1.0, ..Params::default() }).is_none());
    }
}
