//! An overdamped cell decided by its orbit, without integrating eqs. (5)–(6): the exact shortcut
//! of the overdamped maps (`early.settle`).
//!
//! ## The invariant with an internal torque, for every κ0
//!
//! The reduced flow is eqs. (10)–(11) with μ = M/γ_R: Ṙ = v0 cos α, α̇ = (κ0 R − v0/R) sin α − μ.
//! With x = κ0 R²/(2v0), A(R) = R e^{−x} and B(R) = μ (R²/(2v0)) φ1(−x) (φ1(z) = (e^z − 1)/z,
//! so B = (μ/κ0)(1 − e^{−x}) where κ0 ≠ 0),
//!   H(R, α) = A(R) sin α + B(R)
//! is constant along orbits: A' = e^{−x}(1 − 2x), B' = μ R e^{−x}/v0, and
//!   dH/dt = (A' sin α + B') v0 cos α + A cos α α̇
//!         = e^{−x} cos α [v0(1 − 2x) sin α + μR + (κ0R² − v0) sin α − μR] = 0.
//! With M = 0 it is eq. (12), R sin α e^{−κ0R²/(2v0)}.
//!
//! ## The orbit
//!
//! On the orbit through the start, sin α = S(R) = (H0 − B(R))/A(R), so R is confined to where
//! |S| ≤ 1: the component [R_lo, R_hi] of that set which holds R_int. Inside it cos α ≠ 0 and R
//! moves monotonically; at its ends cos α = 0 and, where the end is a simple root of 1 ∓ S, α̇ ≠ 0
//! (differentiating H: A' s + B' = −(A/v0) α̇ at sin α = s = ±1), so R turns there. So R runs
//! back and forth between R_lo and R_hi with the period 2τ(R_lo, R_hi),
//!   τ(a, b) = ∫_a^b dR / (v0 √(1 − S(R)²)),
//! and (with the roots below) never passes R_hi: an orbit with R_hi below the cut-off is
//! confined for all time, and one whose component reaches the cut-off crosses it at a time τ gives.
//!
//! Written relative to the start (R₀, α₀), with d = κ0(R² − R₀²)/(2v0),
//!   S(R) = (R₀ sin α₀ e^{d} − μ (R² − R₀²)/(2v0) φ1(d)) / R,
//! which neither overflows nor underflows where H0 itself would (H0 = R₀ sin α₀ e^{−x₀} is 0 in
//! floating point at κ0 = 20, R₀ = 10). f± = A (1 ∓ S) has f±' = e^{−x}(v0 ± μR − κ0R²)/v0: each
//! is monotone between the positive roots of a quadratic, so it has at most one root on each of at
//! most three pieces, found by bisection of a bracket: no root can be missed. Where no root lies
//! below R₀ the orbit runs through the centre (R_lo below 1e-15 R₀, where S underflows): the
//! swimmer crosses the centre and R turns there, as at a turning point.
//!
//! τ is a quadrature in θ with R = a + (b − a) sin²(θ/2) = b − (b − a) cos²(θ/2): the substitution
//! takes the 1/√ singularities at turning points away, and the integrand is smooth on [0, π].
//! Within the half next to a turning point R_e, 1 ∓ S is computed from R − R_e (above) as
//! S(R) − S(R_e) = ΔN/R − N(R_e)(R − R_e)/(R R_e), N = R S, with
//! ΔN = e^{d_e} (R₀ sin α₀ expm1(δ) − μ q φ1(δ)), q = (R² − R_e²)/(2v0), δ = κ0 q: no cancellation,
//! where 1 ∓ S itself would lose every digit next to the root. It can still be steep: where κ0 R²/v0 is large, S grows like e^{κ0R²/(2v0)} within v0/(κ0 R) of a turning point.
//! So the quadrature is adaptive: 10-point Gauss–Legendre on pieces graded towards both ends, each
//! piece split until the rule on it and on its halves agree to 1e-12 of the whole (at most 4096
//! pieces). The pieces and their cumulative times are kept as a table of t(θ): the start's phase
//! and R(T) are read off it (Newton's method in θ on one piece). Where the quadrature does not
//! settle, or where the orbit is degenerate (it starts on a turning point; an end is a double root,
//! a separatrix), the cell is integrated instead.

use super::{CellResult, ClassifySettings, Outcome};
use crate::params::{Initial, Params};

/// Agreement demanded of a piece's rule and its halves', relative to the whole integral.
const QUADRATURE_TOL: f64 = 1e-12;
/// Most pieces of one adaptive quadrature.
const MAX_PIECES: usize = 4096;
/// A root closer than this (relative to R) to a piece's end is a tangency: no decision.
const TANGENT_TOL: f64 = 1e-12;

/// Gauss–Legendre nodes and weights on [−1, 1] (Newton on Pₙ from Tricomi's first guess).
fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        let mut x = libm::cos(std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5));
        let mut dp = 0.0;
        for _ in 0..100 {
            // P_n(x) and P_n'(x) by the three-term recurrence
            let (mut p0, mut p1) = (1.0, x);
            for k in 2..=n {
                let kf = k as f64;
                let p2 = ((2.0 * kf - 1.0) * x * p1 - (kf - 1.0) * p0) / kf;
                p0 = p1;
                p1 = p2;
            }
            dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
            let dx = p1 / dp;
            x -= dx;
            if dx.abs() < 1e-16 {
                break;
            }
        }
        out.push((x, 2.0 / ((1.0 - x * x) * dp * dp)));
    }
    out
}

/// φ1(z) = (e^z − 1)/z (1 at z = 0), through expm1: accurate at small |z|.
fn phi1(z: f64) -> f64 {
    if z == 0.0 {
        1.0
    } else {
        libm::expm1(z) / z
    }
}

/// The orbit through a start: R₀ and sin α₀.
#[derive(Clone, Copy)]
struct Orbit {
    r0: f64,
    sa: f64,
}

/// The overdamped orbits of one parameter set.
pub struct Orbits {
    v0: f64,
    kappa: f64,
    mu: f64,
    rule: &'static [(f64, f64)],
}

/// The 10-point Gauss–Legendre rule, computed once.
fn rule() -> &'static [(f64, f64)] {
    static RULE: std::sync::OnceLock<Vec<(f64, f64)>> = std::sync::OnceLock::new();
    RULE.get_or_init(|| gauss_legendre(10))
}

/// t(θ) on the substitution of one interval [a, b]: the accepted pieces [θ_k, θ_k+1] in order,
/// with the time at the start of each, and the whole τ(a, b).
struct Table {
    span: Span,
    pieces: Vec<(f64, f64, f64)>,
    total: f64,
}

/// Which way R moves at the start.
#[derive(Clone, Copy, PartialEq)]
enum Heading {
    Out,
    In,
}

/// An interval [a, b] of an orbit, and at each end the value ±1 of S when the end is a root
/// (a turning point); None at the centre or the cut-off.
#[derive(Clone, Copy)]
struct Span {
    a: f64,
    b: f64,
    at_a: Option<f64>,
    at_b: Option<f64>,
}

/// R at θ of the substitution on [a, b], and R − a or R − b (from the nearer end, accurately).
fn radius(sp: &Span, theta: f64) -> (f64, f64) {
    let (sh, ch) = (libm::sin(0.5 * theta), libm::cos(0.5 * theta));
    let w = sp.b - sp.a;
    if theta <= std::f64::consts::FRAC_PI_2 {
        let d = w * sh * sh;
        (sp.a + d, d)
    } else {
        let d = -w * ch * ch;
        (sp.b + d, d)
    }
}

impl Orbits {
    pub fn new(p: &Params) -> Self {
        Orbits { v0: p.v0, kappa: p.kappa0(), mu: p.torque_m / p.gamma_r, rule: rule() }
    }

    /// H(R, α) of the module's argument.
    pub fn invariant(&self, r: f64, alpha: f64) -> f64 {
        let x = self.kappa * r * r / (2.0 * self.v0);
        r * libm::exp(-x) * libm::sin(alpha) + self.mu * r * r / (2.0 * self.v0) * phi1(-x)
    }

    /// N(R) = R sin α at radius r on the orbit through `o`: R₀ sin α₀ e^d − μ (R² − R₀²)/(2v0) φ1(d).
    /// Where κ0 ≠ 0 and |d| > 1 it is written c e^d + μ/κ0 with c = R₀ sin α₀ − μ/κ0, which
    /// overflows only to ±∞ (the two terms of the first form can both be infinite); near d = 0 the
    /// first form keeps its digits (the second would cancel).
    fn n_of(&self, o: &Orbit, r: f64) -> f64 {
        let dr2 = (r * r - o.r0 * o.r0) / (2.0 * self.v0);
        let d = self.kappa * dr2;
        if self.kappa != 0.0 && d.abs() > 1.0 {
            let c = o.r0 * o.sa - self.mu / self.kappa;
            let grown = if c == 0.0 { 0.0 } else { c * libm::exp(d) };
            return grown + self.mu / self.kappa;
        }
        // each term 0 where its factor is (0 · ∞ would be NaN)
        let swim = if o.sa == 0.0 { 0.0 } else { o.r0 * o.sa * libm::exp(d) };
        let turn = if self.mu == 0.0 { 0.0 } else { self.mu * dr2 * phi1(d) };
        swim - turn
    }

    /// sin α at radius r on the orbit through `o`.
    fn s(&self, o: &Orbit, r: f64) -> f64 {
        self.n_of(o, r) / r
    }

    /// S(R) − S(R_e) at R = R_e + dr, without cancellation (the module's argument):
    /// ΔN/R − N(R_e) dr/(R R_e), ΔN = N(R) − N(R_e) = c e^{d_e} expm1(δ) where κ0 ≠ 0, −μ q at κ0 = 0.
    fn gap(&self, o: &Orbit, re: f64, dr: f64) -> f64 {
        let r = re + dr;
        let q = dr * (2.0 * re + dr) / (2.0 * self.v0);
        let dn = if self.kappa != 0.0 {
            let c = o.r0 * o.sa - self.mu / self.kappa;
            let de = self.kappa * (re * re - o.r0 * o.r0) / (2.0 * self.v0);
            if c == 0.0 {
                0.0
            } else {
                c * libm::exp(de) * libm::expm1(self.kappa * q)
            }
        } else {
            -self.mu * q
        };
        dn / r - self.n_of(o, re) * dr / (r * re)
    }

    /// dt/dθ on the substitution of a span: (b − a)/2 sin θ / (v0 |cos α|).
    fn rate(&self, o: &Orbit, sp: &Span, theta: f64) -> f64 {
        let (r, dr) = radius(sp, theta);
        let end = if theta <= std::f64::consts::FRAC_PI_2 { (sp.a, sp.at_a) } else { (sp.b, sp.at_b) };
        let c2 = match end {
            // next to a turning point where S = ±1: 1 ∓ S = ∓D and 1 ± S = 2 ± D
            (re, Some(se)) => {
                let d = self.gap(o, re, dr);
                (-se * d) * (2.0 + se * d)
            }
            _ => {
                let s = self.s(o, r);
                (1.0 - s) * (1.0 + s)
            }
        };
        let (sh, ch) = (libm::sin(0.5 * theta), libm::cos(0.5 * theta));
        (sp.b - sp.a) * sh * ch / (self.v0 * c2.sqrt())
    }

    /// The positive roots below `r_max` of v0 ± μR − κ0R² (where f± turn), sorted.
    fn turns(&self, sign: f64, r_max: f64) -> Vec<f64> {
        let (a, b, c) = (-self.kappa, sign * self.mu, self.v0);
        let mut roots = Vec::new();
        if a == 0.0 {
            if b != 0.0 {
                roots.push(-c / b);
            }
        } else {
            let d = b * b - 4.0 * a * c;
            if d >= 0.0 {
                let q = -0.5 * (b + if b < 0.0 { -1.0 } else { 1.0 } * d.sqrt());
                if q != 0.0 {
                    roots.push(q / a);
                    roots.push(c / q);
                }
            }
        }
        roots.retain(|&r| r > 0.0 && r < r_max && r.is_finite());
        roots.sort_by(f64::total_cmp);
        roots
    }

    /// The roots in [r_min, r_max] of F = 1 ∓ S (sign = +1: 1 − S), one per monotone piece of
    /// f±, or None where one touches a piece's end (a tangency: the orbit is degenerate) or F is
    /// not a number.
    fn roots(&self, o: &Orbit, sign: f64, r_min: f64, r_max: f64) -> Option<Vec<(f64, f64)>> {
        let f = |r: f64| 1.0 - sign * self.s(o, r);
        let mut ends = vec![r_min];
        ends.extend(self.turns(sign, r_max).into_iter().filter(|&r| r > r_min));
        ends.push(r_max);
        let mut out = Vec::new();
        for (i, w) in ends.windows(2).enumerate() {
            let (mut a, mut b) = (w[0], w[1]);
            let (fa, fb) = (f(a), f(b));
            if fa.is_nan() || fb.is_nan() {
                return None;
            }
            // a root on a turning point of f± is a double root
            let inner_a = i > 0;
            let inner_b = i + 2 < ends.len();
            if (inner_a && fa.abs() < TANGENT_TOL) || (inner_b && fb.abs() < TANGENT_TOL) {
                return None;
            }
            if (fa < 0.0) == (fb < 0.0) {
                continue;
            }
            let neg_at_a = fa < 0.0;
            for _ in 0..2000 {
                // geometric while the bracket spans decades (R_lo can be tiny), then halving
                let m = if b > 4.0 * a { (a * b).sqrt() } else { 0.5 * (a + b) };
                if m <= a || m >= b {
                    break;
                }
                if (f(m) < 0.0) == neg_at_a {
                    a = m;
                } else {
                    b = m;
                }
            }
            out.push((0.5 * (a + b), sign));
        }
        Some(out)
    }

    /// The rule's ∫ dt/dθ over [t0, t1] on the substitution of [a, b], or None where the
    /// integrand is not finite.
    fn piece(&self, o: &Orbit, sp: &Span, t0: f64, t1: f64) -> Option<f64> {
        let (mid, half) = (0.5 * (t0 + t1), 0.5 * (t1 - t0));
        let mut sum = 0.0;
        for &(x, w) in self.rule {
            let g = self.rate(o, sp, mid + half * x);
            if !g.is_finite() {
                return None;
            }
            sum += w * g;
        }
        Some(half * sum)
    }

    /// The table of t(θ) on a span (a < b), or None where the quadrature does not settle.
    fn table(&self, o: &Orbit, sp: Span) -> Option<Table> {
        let pi = std::f64::consts::PI;
        // pieces graded towards both ends, where the layers of turning points lie
        let mut cuts = vec![0.0];
        for k in (1..=6).rev() {
            cuts.push(0.5 * pi / 4f64.powi(k));
        }
        cuts.push(0.5 * pi);
        for k in 1..=6 {
            cuts.push(pi - 0.5 * pi / 4f64.powi(k));
        }
        cuts.push(pi);
        let mut stack: Vec<(f64, f64, f64)> = Vec::new();
        let mut scale = 0.0;
        for w in cuts.windows(2).rev() {
            let i = self.piece(o, &sp, w[0], w[1])?;
            scale += i.abs();
            stack.push((w[0], w[1], i));
        }
        let tol = QUADRATURE_TOL * scale;
        let mut done: Vec<(f64, f64, f64)> = Vec::new();
        while let Some((t0, t1, whole)) = stack.pop() {
            let m = 0.5 * (t0 + t1);
            let (l, r) = (self.piece(o, &sp, t0, m)?, self.piece(o, &sp, m, t1)?);
            if (l + r - whole).abs() <= tol * (t1 - t0) / pi || t1 - t0 < 1e-12 {
                done.push((t0, m, l));
                done.push((m, t1, r));
            } else if done.len() + stack.len() > MAX_PIECES {
                return None;
            } else {
                stack.push((m, t1, r));
                stack.push((t0, m, l));
            }
        }
        let mut pieces = Vec::with_capacity(done.len());
        let mut t = 0.0;
        for (t0, t1, i) in done {
            pieces.push((t0, t1, t));
            t += i;
        }
        Some(Table { span: sp, pieces, total: t })
    }

    /// The time from R = a to θ on a table's interval.
    fn time_at(&self, o: &Orbit, tab: &Table, theta: f64) -> Option<f64> {
        let k = tab.pieces.partition_point(|p| p.1 < theta).min(tab.pieces.len() - 1);
        let (t0, _, start) = tab.pieces[k];
        Some(start + self.piece(o, &tab.span, t0, theta)?)
    }

    /// θ of radius r on a table's interval.
    fn theta_of(tab: &Table, r: f64) -> f64 {
        let sp = &tab.span;
        libm::acos((1.0 - 2.0 * (r - sp.a) / (sp.b - sp.a)).clamp(-1.0, 1.0))
    }

    /// The radius at time s ∈ [0, τ(a, b)] after R = a: Newton's method in θ, kept inside a
    /// bisection bracket.
    fn radius_after(&self, o: &Orbit, tab: &Table, s: f64) -> Option<f64> {
        let pi = std::f64::consts::PI;
        let (mut lo, mut hi) = (0.0, pi);
        let mut theta = pi * (s / tab.total).clamp(0.0, 1.0);
        for _ in 0..100 {
            let f = self.time_at(o, tab, theta)? - s;
            if f > 0.0 {
                hi = theta;
            } else {
                lo = theta;
            }
            let g = self.rate(o, &tab.span, theta);
            let mut next = if g.is_finite() && g > 0.0 { theta - f / g } else { 0.5 * (lo + hi) };
            if !(next > lo && next < hi) {
                next = 0.5 * (lo + hi);
            }
            let done = (next - theta).abs() < 1e-14 || hi - lo < 1e-14;
            theta = next;
            if done {
                break;
            }
        }
        Some(radius(&tab.span, theta).0)
    }

    /// The cell's fate at T with the cut-off of `settings`, or None where the orbit is
    /// degenerate or the quadrature does not converge (the cell is then integrated). The value is
    /// R(T) for a confined cell and the crossing time for an escaped one; `steps` counts the
    /// quadrature's integrand evaluations over 4 (an RK4 step is 4 evaluations), for the tile's
    /// work budget.
    pub fn decide(&self, ic: &Initial, settings: &ClassifySettings) -> Option<CellResult> {
        let (r0, rc, t_end) = (ic.r0, settings.cutoff, settings.t_end);
        if !(r0 > 0.0) || !(self.v0 > 0.0) || r0 > rc {
            return None;
        }
        let alpha = ic.theta0 - ic.phi0;
        let (sa, ca) = (libm::sin(alpha), libm::cos(alpha));
        if ca.abs() < 1e-9 {
            return None;
        }
        let o = Orbit { r0, sa };
        // the component of |S| ≤ 1 that holds R₀, within [1e-15 R₀, R_c]
        let r_min = 1e-15 * r0;
        let mut roots = self.roots(&o, 1.0, r_min, rc)?;
        roots.extend(self.roots(&o, -1.0, r_min, rc)?);
        let below = roots.iter().copied().filter(|&(r, _)| r < r0).max_by(|x, y| x.0.total_cmp(&y.0));
        let above = roots.iter().copied().filter(|&(r, _)| r > r0).min_by(|x, y| x.0.total_cmp(&y.0));
        // no root below R₀: the orbit runs through the centre
        let (r_lo, at_lo) = below.map_or((0.0, None), |(r, s)| (r, Some(s)));
        let (r_hi, at_hi) = above.map_or((f64::INFINITY, None), |(r, s)| (r, Some(s)));
        let heading = if ca > 0.0 { Heading::Out } else { Heading::In };
        if r_hi > rc {
            // the component reaches the cut-off: crossed on the first outward pass, after going
            // in to R_lo first when heading in
            let tab = self.table(&o, Span { a: r_lo, b: rc, at_a: at_lo, at_b: None })?;
            let from_lo = self.time_at(&o, &tab, Self::theta_of(&tab, r0))?;
            let steps = self.work(&tab);
            let (t, start) = match heading {
                Heading::Out => (tab.total - from_lo, from_lo),
                Heading::In => (tab.total + from_lo, -from_lo),
            };
            if t <= t_end {
                return Some(CellResult { outcome: Outcome::Escaped, value: t, r_final: rc, steps });
            }
            // not across by T: R(T) on the way (time from R_lo, mirrored while still heading in)
            let s = (start + t_end).abs();
            let r = self.radius_after(&o, &tab, s)?;
            return Some(CellResult { outcome: Outcome::Confined, value: r, r_final: r, steps });
        }
        let tab = self.table(&o, Span { a: r_lo, b: r_hi, at_a: at_lo, at_b: at_hi })?;
        let half = tab.total;
        let from_lo = self.time_at(&o, &tab, Self::theta_of(&tab, r0))?;
        let start = match heading {
            Heading::Out => from_lo,
            Heading::In => 2.0 * half - from_lo,
        };
        // the phase after R_lo at T, folded onto the outward half
        let phase = (start + t_end) % (2.0 * half);
        let s = if phase <= half { phase } else { 2.0 * half - phase };
        let r = self.radius_after(&o, &tab, s)?;
        Some(CellResult { outcome: Outcome::Confined, value: r, r_final: r, steps: self.work(&tab) })
    }

    /// The work of a table, in RK4 steps (4 integrand evaluations each): its pieces, each
    /// evaluated three times over the rule's nodes.
    fn work(&self, tab: &Table) -> u64 {
        (tab.pieces.len() as u64 / 2) * 3 * self.rule.len() as u64 / 4
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::integrate::{Dopri5, Tolerances};
    use crate::models::Reduced;
    use crate::params::ModelKind;

    fn run(p: &Params, r0: f64, alpha0: f64, t_end: f64) -> Vec<(f64, f64, f64)> {
        // the reduced flow, eqs. (10)-(11) with M, at a tolerance far below the quadrature's
        let sys = Reduced::new(p);
        let mut d = Dopri5::new(0.0, [r0, alpha0], Tolerances { rtol: 1e-12, atol: 1e-14 });
        d.h_max = 0.01;
        let mut out = vec![(0.0, r0, alpha0)];
        while d.t < t_end {
            d.step(&sys, t_end).unwrap();
            out.push((d.t, d.y[0], d.y[1]));
        }
        out
    }

    #[test]
    fn the_invariant_with_an_internal_torque_is_conserved_for_both_signs_of_kappa0() {
        // H = e^{−x} R sin α + μ (R²/2v0) φ1(−x) along the reduced flow, for κ0 > 0, < 0 and = 0
        for (mu, torque) in [(1.0, 0.3), (-0.6, 0.2), (0.0, -0.4), (0.8, 0.0)] {
            let p = Params { m: 0.4, mu, gamma_r: 0.3, v0: 1.3, torque_m: torque, ..Params::default() };
            let o = Orbits::new(&p);
            let path = run(&p, 1.7, 2.2, 6.0);
            let h0 = o.invariant(1.7, 2.2);
            for &(t, r, a) in &path {
                let h = o.invariant(r, a);
                // the integration's own error grows where e^{−x} does (κ0 < 0); a wrong H is off at order 1
                assert!((h - h0).abs() < 1e-8 * h0.abs().max(1.0), "μ̃ {mu}, M {torque}, t {t}: H {h} against {h0}");
            }
        }
    }

    #[test]
    fn the_orbit_gives_r_at_t_and_the_escape_time_of_a_tight_integration() {
        let s = |t_end: f64, cutoff: f64| ClassifySettings {
            model: ModelKind::Overdamped,
            t_end,
            cutoff,
            ..ClassifySettings::default()
        };
        // closed orbits (κ0 > 0) with and without M: R(T) to 1e-7
        for (mu, torque, r0, phi0) in [(1.0, 0.0, 1.4, -1.0), (0.7, 0.15, 2.2, 2.0), (1.0, -0.2, 0.9, 0.4)] {
            let p = Params { m: 0.5, mu, gamma_r: 0.4, v0: 1.0, torque_m: torque, ..Params::default() };
            let o = Orbits::new(&p);
            let ic = Initial { r0, theta0: 0.0, phi0, ..Initial::default() };
            let t_end = 37.3;
            let c = o.decide(&ic, &s(t_end, 50.0)).expect("a closed orbit, decided");
            let path = run(&p, r0, -phi0, t_end);
            let r_t = path.last().unwrap().1;
            assert_eq!(c.outcome, Outcome::Confined);
            assert!((c.value - r_t).abs() < 1e-7, "μ̃ {mu}, M {torque}: R(T) {} against {r_t}", c.value);
        }
        // an open orbit (κ0 < 0) crosses the cut-off: the time to 1e-7
        let p = Params { m: 0.5, mu: -0.8, gamma_r: 0.4, v0: 1.0, ..Params::default() };
        let o = Orbits::new(&p);
        let ic = Initial { r0: 1.2, theta0: 0.0, phi0: 0.7, ..Initial::default() };
        let c = o.decide(&ic, &s(100.0, 6.0)).expect("decided");
        let path = run(&p, 1.2, -0.7, 100.0);
        let k = path.iter().position(|x| x.1 > 6.0).unwrap();
        let ((t0, r0, _), (t1, r1, _)) = (path[k - 1], path[k]);
        let t_cross = t0 + (t1 - t0) * (6.0 - r0) / (r1 - r0);
        assert_eq!(c.outcome, Outcome::Escaped);
        assert!((c.value - t_cross).abs() < 1e-5, "escape at {} against {t_cross}", c.value);
    }

    #[test]
    fn degenerate_orbits_are_left_to_the_integration() {
        let p = Params { m: 0.5, gamma_r: 0.4, v0: 1.0, ..Params::default() };
        let o = Orbits::new(&p);
        let s = ClassifySettings { model: ModelKind::Overdamped, ..ClassifySettings::default() };
        // a start on a turning point (cos α = 0) and a swimmer that does not swim
        assert!(o
            .decide(&Initial { r0: 1.0, theta0: 0.0, phi0: -std::f64::consts::FRAC_PI_2, ..Initial::default() }, &s)
            .is_none());
        let still = Orbits::new(&Params { v0: 0.0, ..p });
        assert!(still.decide(&Initial::default(), &s).is_none());
    }
}
