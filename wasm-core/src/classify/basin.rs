//! A certified basin of a stable circular limit cycle: a set of states from which the swimmer
//! provably converges to the circle, so a map cell that enters it is confined at T (for any T).
//!
//! ## The reduced system
//! The inertial model, eqs. (1)-(2), is invariant under a common rotation θ → θ + c, φ → φ + c.
//! In z = (R, Ṙ, α, w, u) with α = θ − φ, w = θ̇, u = φ̇ (rest frame) it reads, with gv = γv0/m,
//! gm = γ/m, A = (M + γ_R ω)/J, B = γ_R/J, K = (m/2)μ̃lω²/J (the polar form of eq. 18):
//!   Ṙ = Ṙ
//!   R̈ = R w² + gv cos α − gm Ṙ
//!   α̇ = w − u
//!   ẇ = −gv sin α / R − gm (w − ω) − 2 Ṙ w / R
//!   u̇ = A − B u − K R sin α
//! A circle (R0, ω0, Δ) of eqs. (19)-(21) is the equilibrium z* = (R0, 0, Δ, ω0, ω0): the shift
//! along the circle, the zero mode of eq. (23), is gone, and the circle is stable exactly when
//! every eigenvalue of the 5×5 Jacobian J at z* has Re λ < 0 (the other five of eq. 23).
//!
//! ## The certificate
//! Write z = z* + e, scale it, ẽ = W e with a fixed diagonal W (`SCALE`), and write
//! f̃(ẽ) = W f(z* + W⁻¹ẽ) = J̃ ẽ + r(ẽ), J̃ = W J W⁻¹. On the ball |ẽ| ≤ ρ (so |e_a| ≤ ρ/W_a) each
//! component's Hessian is bounded entry by entry (`hessian_bound`: R ≥ R0 − ρ/W_R > 0,
//! |Ṙ| ≤ ρ/W_Ṙ, |w| ≤ |ω0| + ρ/W_w, |sin|, |cos| ≤ 1), so ‖D²f̃‖ ≤ M(ρ) = (Σ_i ‖H̃_i‖_F²)^½ and, by
//! Taylor's theorem with the integral remainder on the segment (the ball is convex),
//! |r(ẽ)| ≤ ½ M |ẽ|². Below, e stands for ẽ and J for J̃.
//! P solves the Lyapunov equation Jᵀ P + P J = −I up to a residual E (computed, ε = ‖E‖_F).
//! For V(e) = eᵀ P e,
//!   V̇ = −|e|² + eᵀ E e + 2 eᵀ P r(e) ≤ −(1 − ε)|e|² + ‖P‖ M |e|³,
//! with ‖P‖ = λmax(P). Take ρe = min(ρ, 0.9(1 − ε)/(‖P‖ M)): for 0 < |e| ≤ ρe,
//! V̇ ≤ −0.1(1 − ε)|e|² < 0. The sublevel set Ω = {V ≤ c}, c = λmin(P) ρe², lies in that ball
//! (|e|² ≤ V/λmin), so Ω is forward invariant and V decays at least like e^{−kt},
//! k = 0.1(1 − ε)/‖P‖: the swimmer converges to the circle and R stays below R0 + ρe/W_R. When
//! R0 + ρe/W_R < cut-off, a cell inside Ω is confined at every later time. λmin(P) is taken 1e-9 below
//! its computed value, λmax 1e-9 above, and c a further 1 % lower, which covers the rounding of
//! the floating-point arithmetic (the symmetric eigenvalues are backward stable to ~1e-15 ‖P‖).
//! The radius ρ is chosen by halving from R0/2 to the largest ρe.

use crate::limit_cycles::Circle;
use crate::params::Params;
use nalgebra::{SMatrix, SVector};

pub type Mat5 = SMatrix<f64, 5, 5>;

/// The reduced right-hand side's coefficients (module comment).
#[derive(Debug, Clone, Copy)]
struct Coeffs {
    gv: f64,
    gm: f64,
    kj: f64,
    b: f64,
}

impl Coeffs {
    fn new(p: &Params) -> Self {
        let j = p.inertia();
        Coeffs { gv: p.gamma * p.v0 / p.m, gm: p.gamma / p.m, kj: p.torque_coefficient() / j, b: p.gamma_r / j }
    }
}

/// The Jacobian of the reduced system at the circle, z = (R, Ṙ, α, w, u).
pub fn reduced_jacobian(p: &Params, c: &Circle) -> Mat5 {
    let q = Coeffs::new(p);
    let (r0, w0, sd, cd) = (c.r0, c.omega0, libm::sin(c.delta), libm::cos(c.delta));
    #[rustfmt::skip]
    let j = Mat5::new(
        0.0, 1.0, 0.0, 0.0, 0.0,
        // R̈ = R w² + gv cos α − gm Ṙ
        w0 * w0, -q.gm, -q.gv * sd, 2.0 * r0 * w0, 0.0,
        // α̇ = w − u
        0.0, 0.0, 0.0, 1.0, -1.0,
        // ẇ = −gv sin α / R − gm (w − ω) − 2 Ṙ w / R
        q.gv * sd / (r0 * r0), -2.0 * w0 / r0, -q.gv * cd / r0, -q.gm, 0.0,
        // u̇ = A − B u − K R sin α
        -q.kj * sd, 0.0, -q.kj * r0 * cd, 0.0, -q.b,
    );
    j
}

/// The coordinate scaling of the certificate, ẽ = W e with W = diag(SCALE) in (R, Ṙ, α, w, u):
/// any W gives a valid certificate; this one, found by a search on the Fig. 4 circles
/// (m = 0.1–0.4), makes the basin 1.6–7 times longer along the slowest mode than W = I.
pub const SCALE: [f64; 5] = [1.0, 0.5, 2.0, 1.0, 1.0];

/// M(ρ): a bound on ‖D²f̃‖ over the ball |ẽ| ≤ ρ in the scaled coordinates (module comment),
/// where |e_a| ≤ ρ/W_a, from each component's Hessian bounded entry by entry; H̃_i[a][b] =
/// W_i H_i[a][b]/(W_a W_b). Needs ρ/W_R < R0.
pub fn hessian_bound(p: &Params, c: &Circle, rho: f64, w: &[f64; 5]) -> f64 {
    let q = Coeffs::new(p);
    let r_min = c.r0 - rho / w[0];
    let r_max = c.r0 + rho / w[0];
    let rd = rho / w[1];
    let om = c.omega0.abs() + rho / w[3];
    // z = (R, Ṙ, α, w, u) = indices 0..5
    let s = |i: usize, a: usize, b: usize, v: f64| {
        let x = w[i] * v / (w[a] * w[b]);
        x * x
    };
    // products, not powi: the same bits natively and in WASM
    let (r2, r3) = (r_min * r_min, r_min * r_min * r_min);
    // R̈: ∂R∂w = 2w (twice), ∂w∂w = 2R, ∂α∂α = −gv cos α
    let h2 = 2.0 * s(1, 0, 3, 2.0 * om) + s(1, 3, 3, 2.0 * r_max) + s(1, 2, 2, q.gv);
    // ẇ: −gv sin α / R gives ∂R∂R = −2 gv sin α/R³, ∂R∂α = gv cos α/R² (twice), ∂α∂α = gv sin α/R;
    // −2 Ṙ w / R gives ∂Ṙ∂w = −2/R, ∂Ṙ∂R = 2w/R², ∂w∂R = 2Ṙ/R² (each twice), ∂R∂R = −4Ṙw/R³
    let h4 = s(3, 0, 0, 2.0 * q.gv / r3 + 4.0 * rd * om / r3)
        + 2.0 * s(3, 0, 2, q.gv / r2)
        + s(3, 2, 2, q.gv / r_min)
        + 2.0 * s(3, 1, 3, 2.0 / r_min)
        + 2.0 * s(3, 1, 0, 2.0 * om / r2)
        + 2.0 * s(3, 3, 0, 2.0 * rd / r2);
    // u̇: ∂R∂α = −K cos α (twice), ∂α∂α = K R sin α
    let h5 = 2.0 * s(4, 0, 2, q.kj) + s(4, 2, 2, q.kj * r_max);
    (h2 + h4 + h5).sqrt()
}

/// P with Jᵀ P + P J = −I (symmetrised), from the Kronecker form of the Lyapunov equation.
pub fn lyapunov(j: &Mat5) -> Option<Mat5> {
    let mut k = SMatrix::<f64, 25, 25>::zeros();
    let mut rhs = SVector::<f64, 25>::zeros();
    // (Jᵀ P + P J)_{ab} = Σ_i J_{ia} P_{ib} + Σ_i P_{ai} J_{ib}; P_{xy} at index 5x + y
    for a in 0..5 {
        for b in 0..5 {
            let row = 5 * a + b;
            for i in 0..5 {
                k[(row, 5 * i + b)] += j[(i, a)];
                k[(row, 5 * a + i)] += j[(i, b)];
            }
            rhs[row] = if a == b { -1.0 } else { 0.0 };
        }
    }
    let x = k.lu().solve(&rhs)?;
    let p = Mat5::from_fn(|a, b| 0.5 * (x[5 * a + b] + x[5 * b + a]));
    p.iter().all(|v| v.is_finite()).then_some(p)
}

/// A stable circle's certified basin Ω = {(z − z*)ᵀ P (z − z*) ≤ level}.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Basin {
    pub circle: Circle,
    /// (cos Δ, sin Δ)
    cd: f64,
    sd: f64,
    pub p: Mat5,
    pub level: f64,
    /// ρe/W_R: in Ω, |R − R0| ≤ radius
    pub radius: f64,
}

impl Basin {
    /// The certificate of the module comment in the scaled coordinates ẽ = W e (W = SCALE), or
    /// None when the circle is not stable (P is then not positive definite) or the numbers fail.
    pub fn new(p: &Params, c: &Circle) -> Option<Basin> {
        let w = SCALE;
        let wm = Mat5::from_diagonal(&SVector::<f64, 5>::from(w));
        let w_inv = Mat5::from_diagonal(&SVector::<f64, 5>::from(w.map(|x| 1.0 / x)));
        // the Jacobian of f̃(ẽ) = W f(W⁻¹ ẽ)
        let j = wm * reduced_jacobian(p, c) * w_inv;
        let pm = lyapunov(&j)?;
        let residual = (j.transpose() * pm + pm * j + Mat5::identity()).norm();
        if !(residual < 0.5) {
            return None;
        }
        let eig = pm.symmetric_eigenvalues();
        let lambda_min = eig.min() * (1.0 - 1e-9);
        // the operator norm of a symmetric P, 1e-9 above its computed value
        let p_norm = eig.max() * (1.0 + 1e-9);
        if !(lambda_min > 0.0) {
            return None;
        }
        let mut best = 0.0f64;
        // the ball must keep R ≥ R0/2: ρ/W_R ≤ R0/2
        let mut rho = 0.5 * c.r0 * w[0];
        for _ in 0..60 {
            let m = hessian_bound(p, c, rho, &w);
            let rho_e = rho.min(0.9 * (1.0 - residual) / (p_norm * m));
            best = best.max(rho_e);
            rho *= 0.7;
        }
        let level = 0.99 * lambda_min * best * best;
        // back to the original coordinates: V = ẽᵀ P ẽ = eᵀ (W P W) e
        (best > 0.0 && level.is_finite()).then(|| Basin {
            circle: *c,
            cd: libm::cos(c.delta),
            sd: libm::sin(c.delta),
            p: wm * pm * wm,
            level,
            radius: best / w[0],
        })
    }

    /// V(z − z*) for the Cartesian state (x, y, vx, vy, φ̇, cos φ, sin φ); NaN at R = 0.
    #[inline]
    pub fn lyapunov_value(&self, u: [f64; 7]) -> f64 {
        self.value(&self.deviation(u))
    }

    /// e = z − z* of the Cartesian state (x, y, vx, vy, φ̇, cos φ, sin φ), α − Δ wrapped to
    /// (−π, π]; NaN at R = 0.
    #[inline]
    pub fn deviation(&self, u: [f64; 7]) -> [f64; 5] {
        let [x, y, vx, vy, w_phi, c, s] = u;
        let r2 = x * x + y * y;
        let r = r2.sqrt();
        let r_dot = (x * vx + y * vy) / r;
        let theta_dot = (x * vy - y * vx) / r2;
        // α = θ − φ: cos α = (x c + y s)/R, sin α = (y c − x s)/R
        let (ca, sa) = ((x * c + y * s) / r, (y * c - x * s) / r);
        let d_alpha = libm::atan2(sa * self.cd - ca * self.sd, ca * self.cd + sa * self.sd);
        [r - self.circle.r0, r_dot, d_alpha, theta_dot - self.circle.omega0, w_phi - self.circle.omega0]
    }

    /// V(e) = eᵀ P e.
    #[inline]
    pub fn value(&self, e: &[f64; 5]) -> f64 {
        let mut v = 0.0;
        for (a, &ea) in e.iter().enumerate() {
            let mut row = 0.0;
            for (b, &eb) in e.iter().enumerate() {
                row += self.p[(a, b)] * eb;
            }
            v += ea * row;
        }
        v
    }

    /// (cos Δ, sin Δ) of the circle.
    pub fn direction(&self) -> (f64, f64) {
        (self.cd, self.sd)
    }

    /// Whether the state lies in Ω.
    #[inline]
    pub fn contains(&self, u: [f64; 7]) -> bool {
        // at R = 0 the value is NaN, which lies below no level
        self.lyapunov_value(u) <= self.level
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::limit_cycles::{self, eigenvalues, linear_matrix, Branch};
    use crate::models::{Inertial, System};
    use crate::rng::Rng;
    use std::f64::consts::{FRAC_PI_2, PI};

    fn fig4(m: f64) -> Params {
        Params { m, gamma_r: 0.2, ..Params::default() }
    }

    fn stable_circle(p: &Params) -> Circle {
        limit_cycles::stability(p)
            .unwrap()
            .into_iter()
            .find(|s| s.stable == Some(true))
            .expect("a stable circle")
            .circle
    }

    /// The reduced right-hand side derived from the Cartesian model that is integrated (θ = α,
    /// φ = 0): independent of `reduced_jacobian` and `hessian_bound`.
    fn reduced_rhs(sys: &Inertial, z: [f64; 5]) -> [f64; 5] {
        let [r, rd, al, w, u] = z;
        let (s, c) = (libm::sin(al), libm::cos(al));
        let state = [r * c, r * s, rd * c - r * w * s, rd * s + r * w * c, 0.0, u, 1.0, 0.0];
        let mut du = [0.0; 8];
        sys.rhs(&state, &mut du);
        let (ax, ay) = (du[2], du[3]);
        [rd, ax * c + ay * s + r * w * w, w - u, (-ax * s + ay * c - 2.0 * rd * w) / r, du[5]]
    }

    fn equilibrium(c: &Circle) -> [f64; 5] {
        [c.r0, 0.0, c.delta, c.omega0, c.omega0]
    }

    #[test]
    fn the_circle_is_an_equilibrium_of_the_reduced_system() {
        for m in [0.05, 0.1, 0.2, 0.4] {
            let p = fig4(m);
            let sys = Inertial::new(p);
            for c in limit_cycles::circles(&p) {
                let f = reduced_rhs(&sys, equilibrium(&c));
                assert!(f.iter().all(|v| v.abs() < 1e-12), "m = {m} {:?}: {f:?}", c.branch);
            }
        }
    }

    #[test]
    fn the_reduced_jacobian_is_the_derivative_of_the_model_and_has_the_eigenvalues_of_eq_23() {
        for m in [0.05, 0.08, 0.15, 0.2, 0.4] {
            let p = fig4(m);
            let sys = Inertial::new(p);
            for c in limit_cycles::circles(&p) {
                let j = reduced_jacobian(&p, &c);
                let z0 = equilibrium(&c);
                for b in 0..5 {
                    let h = 1e-6;
                    let (mut zp, mut zm) = (z0, z0);
                    zp[b] += h;
                    zm[b] -= h;
                    let (fp, fm) = (reduced_rhs(&sys, zp), reduced_rhs(&sys, zm));
                    for a in 0..5 {
                        let d = (fp[a] - fm[a]) / (2.0 * h);
                        assert!((d - j[(a, b)]).abs() < 1e-6 * j[(a, b)].abs().max(1.0), "m = {m} J[{a}][{b}]");
                    }
                }
                // eq. (23) has the same five eigenvalues and the zero mode (a shift along the circle)
                let full = eigenvalues(&linear_matrix(&p, &c)).unwrap();
                let reduced = j.complex_eigenvalues();
                for e in reduced.iter() {
                    let near = full.iter().map(|f| (f.re - e.re).hypot(f.im - e.im)).fold(f64::INFINITY, f64::min);
                    assert!(near < 1e-8, "m = {m} {:?}: {e} not in eq. (23)", c.branch);
                }
                assert!(full.iter().any(|f| f.re.hypot(f.im) < 1e-10), "the zero mode");
            }
        }
    }

    #[test]
    fn a_basin_exactly_for_the_stable_circles() {
        for m in [0.05, 0.08, 0.1, 0.15, 0.2, 0.25, 0.4] {
            let p = fig4(m);
            for s in limit_cycles::stability(&p).unwrap() {
                let b = Basin::new(&p, &s.circle);
                assert_eq!(b.is_some(), s.stable == Some(true), "m = {m} {:?}", s.circle.branch);
                if let Some(b) = b {
                    assert_eq!(s.circle.branch, Branch::BPlus);
                    // the circle's own states are inside, on the axes too; the centre is not
                    let c = s.circle;
                    for th in [0.0, FRAC_PI_2, PI, 2.0, -1.0] {
                        let (sn, cs) = (libm::sin(th), libm::cos(th));
                        let ph = th - c.delta;
                        let on = [
                            c.r0 * cs,
                            c.r0 * sn,
                            -c.r0 * c.omega0 * sn,
                            c.r0 * c.omega0 * cs,
                            c.omega0,
                            libm::cos(ph),
                            libm::sin(ph),
                        ];
                        assert!(b.lyapunov_value(on) < 1e-20 && b.contains(on), "m = {m} θ = {th}");
                    }
                    assert!(!b.contains([0.0, 0.0, 0.0, 0.0, c.omega0, 1.0, 0.0]));
                    assert!(b.level > 0.0 && b.radius > 0.0 && b.radius < 0.5 * s.circle.r0);
                    eprintln!("m = {m}: basin radius in R {:.2e}, level {:.2e}", b.radius, b.level);
                }
            }
        }
    }

    #[test]
    fn the_lyapunov_equation_is_solved() {
        let p = fig4(0.2);
        let c = stable_circle(&p);
        let j = reduced_jacobian(&p, &c);
        let pm = lyapunov(&j).unwrap();
        let residual = j.transpose() * pm + pm * j + Mat5::identity();
        assert!(residual.norm() < 1e-10, "{residual}");
        assert!(pm.symmetric_eigenvalues().min() > 0.0);
        assert_eq!(pm, pm.transpose());
    }

    #[test]
    fn the_remainder_is_within_the_hessian_bound_on_the_ball() {
        // |f̃(ẽ) − J̃ ẽ| ≤ ½ M |ẽ|² at random points of the ball |ẽ| ≤ ρ, f from the Cartesian model
        let mut rng = Rng::stream(7, 0);
        for m in [0.15, 0.2, 0.4] {
            let p = fig4(m);
            let sys = Inertial::new(p);
            let c = stable_circle(&p);
            let w = SCALE;
            let j = reduced_jacobian(&p, &c);
            let z0 = equilibrium(&c);
            for rho in [0.01, 0.1, 0.5] {
                let m_bound = hessian_bound(&p, &c, rho, &w);
                let mut tightest = 0.0f64;
                for _ in 0..2000 {
                    let mut e: [f64; 5] = std::array::from_fn(|_| rng.normal());
                    let norm = e.iter().map(|v| v * v).sum::<f64>().sqrt();
                    let len = rho * rng.uniform().sqrt();
                    e.iter_mut().for_each(|v| *v *= len / norm);
                    // ẽ → z = z* + W⁻¹ ẽ; f̃ = W f
                    let z: [f64; 5] = std::array::from_fn(|a| z0[a] + e[a] / w[a]);
                    let f = reduced_rhs(&sys, z);
                    let mut rem = 0.0;
                    for a in 0..5 {
                        let lin: f64 = (0..5).map(|b| j[(a, b)] * e[b] / w[b]).sum();
                        rem += (w[a] * (f[a] - lin)).powi(2);
                    }
                    let ratio = rem.sqrt() / (0.5 * m_bound * len * len);
                    assert!(ratio <= 1.0, "m = {m} ρ = {rho}: remainder {ratio} of the bound");
                    tightest = tightest.max(ratio);
                }
                eprintln!("m = {m} ρ = {rho}: the remainder reaches {tightest:.2} of the bound");
            }
        }
    }

    #[test]
    fn the_hessian_bound_is_the_largest_second_derivative_over_the_box() {
        // M(ρ)² = Σ_i Σ_ab (W_i sup|∂a∂b f_i| / (W_a W_b))², the sup over the box of the module
        // comment. Every entry is a product of |sin α| or |cos α|, a power of R, |Ṙ| and |w|, so
        // its sup is at a corner of the box in (R, Ṙ, w) and at an end of its α range or a
        // multiple of π/2 inside it; a box wider than π in α holds both |sin| = 1 and |cos| = 1.
        // Here the Hessians are second differences of the Cartesian model's reduced flow, and a
        // W away from 1 tells each W_a apart.
        let w = [1.3, 0.7, 0.5, 0.8, 1.1];
        for m in [0.15, 0.2, 0.4] {
            let p = fig4(m);
            let sys = Inertial::new(p);
            let c = stable_circle(&p);
            for rho in [1.0, 1.5] {
                let (dr, drd, dal, dw) = (rho / w[0], rho / w[1], rho / w[2], rho / w[3]);
                assert!(2.0 * dal > PI && dr < c.r0);
                let mut alphas = vec![c.delta - dal, c.delta + dal];
                let mut k = ((c.delta - dal) / FRAC_PI_2).ceil();
                while k * FRAC_PI_2 < c.delta + dal {
                    alphas.push(k * FRAC_PI_2);
                    k += 1.0;
                }
                let mut sup = [[[0.0f64; 5]; 5]; 5];
                for r in [c.r0 - dr, c.r0 + dr] {
                    for rd in [-drd, drd] {
                        for om in [c.omega0 - dw, c.omega0 + dw] {
                            for &al in &alphas {
                                let z = [r, rd, al, om, c.omega0];
                                let h = 1e-4;
                                for a in 0..5 {
                                    for b in 0..5 {
                                        let at = |sa: f64, sb: f64| {
                                            let mut y = z;
                                            y[a] += sa * h;
                                            y[b] += sb * h;
                                            reduced_rhs(&sys, y)
                                        };
                                        let (pp, pm, mp, mm) =
                                            (at(1.0, 1.0), at(1.0, -1.0), at(-1.0, 1.0), at(-1.0, -1.0));
                                        for i in 0..5 {
                                            let d = (pp[i] - pm[i] - mp[i] + mm[i]) / (4.0 * h * h);
                                            sup[i][a][b] = sup[i][a][b].max(d.abs());
                                        }
                                    }
                                }
                            }
                        }
                    }
                }
                let mut m2 = 0.0;
                for (i, si) in sup.iter().enumerate() {
                    for (a, sa) in si.iter().enumerate() {
                        for (b, &v) in sa.iter().enumerate() {
                            m2 += (w[i] * v / (w[a] * w[b])).powi(2);
                        }
                    }
                }
                let bound = hessian_bound(&p, &c, rho, &w);
                let rel = bound / m2.sqrt() - 1.0;
                assert!(rel.abs() < 1e-5, "m = {m} ρ = {rho}: bound {bound}, sup over the box {}", m2.sqrt());
            }
        }
    }

    #[test]
    fn trajectories_from_the_edge_of_the_basin_stay_in_it_and_converge() {
        // brute force on the flow itself: start on the boundary V = level in random directions,
        // integrate with a fine RK4 step; V never exceeds the level and decays to the circle
        let mut rng = Rng::stream(11, 0);
        for m in [0.15, 0.2, 0.4] {
            let p = fig4(m);
            let sys = Inertial::new(p);
            let c = stable_circle(&p);
            let b = Basin::new(&p, &c).unwrap();
            for _ in 0..20 {
                let d: [f64; 5] = std::array::from_fn(|_| rng.normal());
                let v: f64 = (0..5).map(|a| (0..5).map(|k| d[a] * b.p[(a, k)] * d[k]).sum::<f64>()).sum();
                let scale = (b.level / v).sqrt() * (1.0 - 1e-9);
                let z = [
                    c.r0 + d[0] * scale,
                    d[1] * scale,
                    c.delta + d[2] * scale,
                    c.omega0 + d[3] * scale,
                    c.omega0 + d[4] * scale,
                ];
                // Cartesian state with θ = α, φ = 0
                let (s, co) = (libm::sin(z[2]), libm::cos(z[2]));
                let mut u = [
                    z[0] * co,
                    z[0] * s,
                    z[1] * co - z[0] * z[3] * s,
                    z[1] * s + z[0] * z[3] * co,
                    0.0,
                    z[4],
                    1.0,
                    0.0,
                ];
                let view = |u: &[f64; 8]| [u[0], u[1], u[2], u[3], u[5], u[6], u[7]];
                let v0 = b.lyapunov_value(view(&u));
                assert!((v0 / b.level - 1.0).abs() < 1e-6, "starts on the edge: {}", v0 / b.level);
                for step in 1..=40_000 {
                    crate::integrate::rk4_step(&sys, &mut u, 0.005);
                    let r = (u[0] * u[0] + u[1] * u[1]).sqrt();
                    let v = b.lyapunov_value(view(&u));
                    assert!(v <= b.level * (1.0 + 1e-6), "m = {m} step {step}: V/level = {}", v / b.level);
                    assert!((r - c.r0).abs() <= b.radius * (1.0 + 1e-6));
                }
                assert!(b.lyapunov_value(view(&u)) < 1e-3 * b.level, "converges to the circle");
            }
        }
    }
}
