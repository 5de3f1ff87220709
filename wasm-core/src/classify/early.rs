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
//! A cell whose state lies within EPS of a circular limit cycle that is linearly stable
//! (Re λ* < 0, the zero mode — a shift along the circle — excluded) stays on it: the circle is a
//! hyperbolically stable periodic orbit and its basin contains a neighbourhood whose size is set
//! by the curvature of the equations (order 1 in these units), far above EPS = 1e-6 even after the
//! transient growth a non-normal linearisation allows (its eigenvector condition number is O(10-100) here). R then stays
//! within O(EPS) of b < cut-off for all later times, so the cell is confined at T.

use crate::limit_cycles::{self, Circle};
use crate::params::Params;
use serde::{Deserialize, Serialize};

/// Which shortcuts a map may take. Both are exact (codes equal to brute force). The escape
/// certificate is off by default: it saves little (escapes are fast) and its time is only an
/// upper bound on the crossing (often tens of time units late), where brute force gives the time.
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct EarlyStop {
    pub escape: bool,
    pub settle: bool,
}

impl Default for EarlyStop {
    fn default() -> Self {
        EarlyStop { escape: false, settle: true }
    }
}

impl EarlyStop {
    pub const OFF: EarlyStop = EarlyStop { escape: false, settle: false };
}

/// Steps between two checks of the certificates (cheap next to the integration).
pub const CHECK_EVERY: u64 = 40;
/// Distance to a stable circle below which a cell is certified confined.
pub const EPS: f64 = 1e-6;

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
        let bound = |t: f64| r + (c * r / g) * (t - (1.0 - (-g * t).exp()) / g);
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

/// The stable circles a confined cell may settle on, with their phase lag as (cos Δ, sin Δ).
#[derive(Debug, Clone)]
pub struct Attractors {
    pub circles: Vec<(Circle, f64, f64)>,
}

impl Attractors {
    pub fn new(p: &Params, cutoff: f64) -> Self {
        let circles = limit_cycles::stability(p)
            .unwrap_or_default()
            .into_iter()
            .filter(|s| s.stable == Some(true) && s.circle.r0 < 0.5 * cutoff)
            .map(|s| (s.circle, s.circle.delta.cos(), s.circle.delta.sin()))
            .collect();
        Attractors { circles }
    }

    /// Whether the Cartesian state (x, y, vx, vy, φ̇, cos φ, sin φ) lies within EPS of a stable circle.
    #[inline]
    pub fn settled(&self, u: [f64; 7]) -> bool {
        let [x, y, vx, vy, w, c, s] = u;
        let r2 = x * x + y * y;
        if r2 == 0.0 {
            return false;
        }
        let r = r2.sqrt();
        let r_dot = (x * vx + y * vy) / r;
        let theta_dot = (x * vy - y * vx) / r2;
        // α = θ − φ: cos α = (x c + y s)/R, sin α = (y c − x s)/R
        let (ca, sa) = ((x * c + y * s) / r, (y * c - x * s) / r);
        self.circles.iter().any(|(k, cd, sd)| {
            (r - k.r0).abs() < EPS * k.r0.max(1.0)
                && r_dot.abs() < EPS
                && (theta_dot - k.omega0).abs() < EPS
                && (w - k.omega0).abs() < EPS
                && (ca - cd).abs() < EPS
                && (sa - sd).abs() < EPS
        })
    }
}

/// Everything a tile needs to stop cells early.
pub struct Certificates {
    pub escape: Option<EscapeRegion>,
    pub attractors: Attractors,
}

impl Certificates {
    pub fn new(p: &Params, cutoff: f64, early: EarlyStop) -> Self {
        Certificates {
            escape: if early.escape { EscapeRegion::new(p) } else { None },
            attractors: if early.settle { Attractors::new(p, cutoff) } else { Attractors { circles: Vec::new() } },
        }
    }

    pub fn any(&self) -> bool {
        self.escape.is_some() || !self.attractors.circles.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
