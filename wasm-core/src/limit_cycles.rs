//! Circular limit cycles of the inertial model (eqs. eom_i_polar, eom_i_polar2, radius_limit),
//! their linear stability (eq. linearized_eom) and the instability transition m*.
//!
//! With R = R0, θ̇ = φ̇ = ω0, θ − φ = Δ the polar equations become (docs/physics.md)
//!   radial:      −m R0 ω0² = γ v0 cos Δ
//!   tangential:  γ R0 (ω0 − ω) = −γ v0 sin Δ
//!   rotational:  γ_R (ω0 − ω) = M − (m/2) μ̃ l ω² R0 sin Δ

use crate::models::{Inertial, System};
use crate::params::{check_range, FieldError, Params};
use nalgebra::SMatrix;
use serde::Serialize;

/// Which family a circle belongs to.
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Branch {
    /// ω0 = ω, Δ = π, R0 = γv0/(mω²): co-rotating with the fluid, no torque
    #[serde(rename = "A")]
    A,
    /// R0 = R* = √(v0/κ0), the root ω0 of smaller ω0/ω (the smaller ω0 when ω > 0)
    #[serde(rename = "B-")]
    BMinus,
    /// R0 = R*, the root of larger ω0/ω (the Fig. 5 circle; the mirror ω ↦ −ω keeps the names)
    #[serde(rename = "B+")]
    BPlus,
    /// with an internal torque M ≠ 0 the families deform: the k-th circle by increasing R0
    #[serde(rename = "M")]
    Torque,
}

impl Branch {
    pub fn name(self) -> &'static str {
        match self {
            Branch::A => "A",
            Branch::BMinus => "B-",
            Branch::BPlus => "B+",
            Branch::Torque => "M",
        }
    }
}

/// A circular limit cycle: radius R0 = b (eq. radius_limit), frequency ω0, phase lag Δ.
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Circle {
    pub branch: Branch,
    #[serde(rename = "R0")]
    pub r0: f64,
    pub omega0: f64,
    pub delta: f64,
    /// eq. (22): b = γ v0 / √(m²ω0⁴ + γ²(ω − ω0)²)
    pub b: f64,
}

/// eq. (22)
pub fn radius_b(p: &Params, omega0: f64) -> f64 {
    p.gamma * p.v0 / (p.m * p.m * omega0.powi(4) + p.gamma * p.gamma * (p.omega - omega0).powi(2)).sqrt()
}

/// The residuals of the three stationary equations (radial, tangential, rotational).
pub fn residuals(p: &Params, c: &Circle) -> [f64; 3] {
    let k = p.torque_coefficient();
    [
        -p.m * c.r0 * c.omega0 * c.omega0 - p.gamma * p.v0 * libm::cos(c.delta),
        p.gamma * c.r0 * (c.omega0 - p.omega) + p.gamma * p.v0 * libm::sin(c.delta),
        p.gamma_r * (c.omega0 - p.omega) - p.torque_m + k * c.r0 * libm::sin(c.delta),
    ]
}

fn circle(p: &Params, branch: Branch, r0: f64, omega0: f64) -> Circle {
    // Δ from the radial and tangential equations
    let cos_d = -p.m * r0 * omega0 * omega0 / (p.gamma * p.v0);
    let sin_d = -r0 * (omega0 - p.omega) / p.v0;
    Circle { branch, r0, omega0, delta: libm::atan2(sin_d, cos_d), b: radius_b(p, omega0) }
}

/// Bisection for a sign change of f on [a, b] to full precision.
fn bisect(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    let mut fa = f(a);
    for _ in 0..200 {
        let mid = 0.5 * (a + b);
        if mid <= a || mid >= b {
            break;
        }
        let fm = f(mid);
        if fm == 0.0 {
            return mid;
        }
        if (fm < 0.0) == (fa < 0.0) {
            a = mid;
            fa = fm;
        } else {
            b = mid;
        }
    }
    0.5 * (a + b)
}

/// Every circular limit cycle for the parameters (none unless v0 > 0 and ω ≠ 0). Circles whose
/// numbers overflow (R0 → ∞ as ω → 0) are left out.
pub fn circles(p: &Params) -> Vec<Circle> {
    if p.v0 <= 0.0 || p.omega == 0.0 {
        return Vec::new();
    }
    let all = if p.torque_m != 0.0 { circles_with_torque(p) } else { circles_without_torque(p) };
    all.into_iter().filter(|c| [c.r0, c.omega0, c.delta, c.b].iter().all(|v| v.is_finite()) && c.r0 > 0.0).collect()
}

fn circles_without_torque(p: &Params) -> Vec<Circle> {
    let mut out = Vec::new();
    // branch A: ω0 = ω, Δ = π, R0 = γv0/(mω²)
    let r_a = p.gamma * p.v0 / (p.m * p.omega * p.omega);
    out.push(Circle {
        branch: Branch::A,
        r0: r_a,
        omega0: p.omega,
        delta: std::f64::consts::PI,
        b: radius_b(p, p.omega),
    });
    // branches B±: R0² = v0/κ0 and g(ω0) = m²ω0⁴ + γ²(ω0 − ω)² − γ²v0κ0 = 0 (convex in ω0)
    let kappa0 = p.kappa0();
    if kappa0 > 0.0 {
        let r0 = (p.v0 / kappa0).sqrt();
        let (m2, g2) = (p.m * p.m, p.gamma * p.gamma);
        let g = |w: f64| m2 * w.powi(4) + g2 * (w - p.omega).powi(2) - g2 * p.v0 * kappa0;
        // the minimum of g: g'(w) = 4m²w³ + 2γ²(w − ω) is increasing, one root between 0 and ω
        let dg = |w: f64| 4.0 * m2 * w.powi(3) + 2.0 * g2 * (w - p.omega);
        let w_min = bisect(dg, p.omega.min(0.0), p.omega.max(0.0));
        if g(w_min) < 0.0 {
            // each root lies within √(v0κ0) + |ω| of the minimum: there g ≥ 0
            let span = 2.0 * ((p.v0 * kappa0).sqrt() + p.omega.abs() + 1.0);
            let mut lo = w_min - span;
            while g(lo) < 0.0 {
                lo -= span;
            }
            let mut hi = w_min + span;
            while g(hi) < 0.0 {
                hi += span;
            }
            let (lower, upper) = (bisect(g, lo, w_min), bisect(g, w_min, hi));
            let (w_minus, w_plus) = if p.omega > 0.0 { (lower, upper) } else { (upper, lower) };
            out.push(circle(p, Branch::BMinus, r0, w_minus));
            out.push(circle(p, Branch::BPlus, r0, w_plus));
        }
    }
    out
}

/// With M ≠ 0: from the tangential and rotational equations u = ω0 − ω = M/(γ_R − K R0²/v0),
/// and the radial and tangential ones give F(R0) = R0²(m²ω0⁴ + γ²u²) − γ²v0² = 0.
fn circles_with_torque(p: &Params) -> Vec<Circle> {
    let k = p.torque_coefficient();
    let u_of = |r: f64| p.torque_m / (p.gamma_r - k * r * r / p.v0);
    let f = |r: f64| {
        let u = u_of(r);
        r * r * (p.m * p.m * (p.omega + u).powi(4) + p.gamma * p.gamma * u * u) - (p.gamma * p.v0).powi(2)
    };
    // scan R0 on a logarithmic grid for the sign changes of F
    let (lo, hi, n) = (1e-4_f64, 1e5_f64, 4000);
    let mut out = Vec::new();
    let mut prev: Option<(f64, f64)> = None;
    for i in 0..=n {
        let r = lo * (hi / lo).powf(i as f64 / n as f64);
        let fr = f(r);
        if let Some((r_prev, f_prev)) = prev {
            // The pole of u at K R0² = γ_R v0 needs no guard: u → ±∞ there, so F → +∞ on both
            // sides and the pole is never a sign change of F. A sign change across a step that
            // holds the pole brackets a true root beside it, and bisection finds it: the half
            // beyond the pole keeps F's sign. (A guard that skipped such steps lost that circle,
            // one within a step, 0.5 % of R0, of the pole.)
            if fr.is_finite() && f_prev.is_finite() && (fr < 0.0) != (f_prev < 0.0) {
                let r0 = bisect(f, r_prev, r);
                out.push(circle(p, Branch::Torque, r0, p.omega + u_of(r0)));
            }
        }
        prev = Some((r, fr));
    }
    out
}

pub type Mat6 = SMatrix<f64, 6, 6>;

/// A complex eigenvalue.
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Eigen {
    pub re: f64,
    pub im: f64,
}

/// eq. (23), for general parameters, as a first-order system in
/// z = (δR, δθ, δφ, δṘ, δθ̇, δφ̇): ż = A z with A = [[0, I], [K, C]].
pub fn linear_matrix(p: &Params, c: &Circle) -> Mat6 {
    let (r0, w0, sd, cd) = (c.r0, c.omega0, libm::sin(c.delta), libm::cos(c.delta));
    let gm = p.gamma / p.m;
    let gv = p.gamma * p.v0 / p.m;
    let kj = p.torque_coefficient() / p.inertia(); // = 2μ̃ω²/l
    let mut a = Mat6::zeros();
    for i in 0..3 {
        a[(i, i + 3)] = 1.0;
    }
    // δR̈ = ω0² δR − (γv0/m) sinΔ (δθ − δφ) − (γ/m) δṘ + 2 R0 ω0 δθ̇
    a[(3, 0)] = w0 * w0;
    a[(3, 1)] = -gv * sd;
    a[(3, 2)] = gv * sd;
    a[(3, 3)] = -gm;
    a[(3, 4)] = 2.0 * r0 * w0;
    // δθ̈ = −γ(ω0 − ω)/(m R0) δR − (γv0/m) cosΔ/R0 (δθ − δφ) − (2ω0/R0) δṘ − (γ/m) δθ̇
    a[(4, 0)] = -gm * (w0 - p.omega) / r0;
    a[(4, 1)] = -gv * cd / r0;
    a[(4, 2)] = gv * cd / r0;
    a[(4, 3)] = -2.0 * w0 / r0;
    a[(4, 4)] = -gm;
    // δφ̈ = −(K/J)(sinΔ δR + R0 cosΔ (δθ − δφ)) − (γ_R/J) δφ̇
    a[(5, 0)] = -kj * sd;
    a[(5, 1)] = -kj * r0 * cd;
    a[(5, 2)] = kj * r0 * cd;
    a[(5, 5)] = -p.gamma_r / p.inertia();
    a
}

/// The polar equations of motion derived from the Cartesian model that is integrated:
/// z = (R, θ, φ, Ṙ, θ̇, φ̇) ↦ ż.
fn polar_rhs(model: &Inertial, z: &[f64; 6]) -> [f64; 6] {
    let [r, th, phi, rd, thd, phd] = *z;
    let (s, c) = (libm::sin(th), libm::cos(th));
    let u = [r * c, r * s, rd * c - r * thd * s, rd * s + r * thd * c, phi, phd, libm::cos(phi), libm::sin(phi)];
    let mut du = [0.0; 8];
    model.rhs(&u, &mut du);
    let (ax, ay) = (du[2], du[3]);
    [rd, thd, phd, ax * c + ay * s + r * thd * thd, (-ax * s + ay * c - 2.0 * rd * thd) / r, du[5]]
}

/// A central-difference Jacobian of the full equations at the circle, independent of
/// [`linear_matrix`].
pub fn numerical_jacobian(p: &Params, c: &Circle) -> Mat6 {
    let model = Inertial::new(*p);
    let z0 = [c.r0, c.delta, 0.0, 0.0, c.omega0, c.omega0];
    let mut a = Mat6::zeros();
    for j in 0..6 {
        let h = 1e-6 * z0[j].abs().max(1.0);
        let (mut zp, mut zm) = (z0, z0);
        zp[j] += h;
        zm[j] -= h;
        let (fp, fm) = (polar_rhs(&model, &zp), polar_rhs(&model, &zm));
        for i in 0..6 {
            a[(i, j)] = (fp[i] - fm[i]) / (2.0 * h);
        }
    }
    a
}

/// The eigenvalues, sorted by decreasing real part (then imaginary part), or None when the
/// matrix is not finite or the Schur iteration does not converge.
pub fn eigenvalues(a: &Mat6) -> Option<Vec<Eigen>> {
    if !a.iter().all(|v| v.is_finite()) {
        return None;
    }
    let schur = nalgebra::Schur::try_new(*a, f64::EPSILON, 10_000)?;
    let mut e: Vec<Eigen> = schur.complex_eigenvalues().iter().map(|z| Eigen { re: z.re, im: z.im }).collect();
    if !e.iter().all(|z| z.re.is_finite() && z.im.is_finite()) {
        return None;
    }
    e.sort_by(|x, y| y.re.total_cmp(&x.re).then(y.im.total_cmp(&x.im)));
    Some(e)
}

/// λ*: the eigenvalue with the largest real part, the zero mode (δθ = δφ) excluded; of a
/// complex pair, the one with Im λ ≥ 0.
pub fn lambda_star(eigs: &[Eigen]) -> Option<Eigen> {
    let zero =
        eigs.iter().enumerate().min_by(|a, b| a.1.re.hypot(a.1.im).total_cmp(&b.1.re.hypot(b.1.im))).map(|(i, _)| i);
    eigs.iter()
        .enumerate()
        .filter(|(i, _)| Some(*i) != zero)
        .map(|(_, e)| *e)
        .max_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)))
}

/// A circle with its stability (None where the eigenvalue problem could not be solved).
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Stability {
    #[serde(flatten)]
    pub circle: Circle,
    pub lambda_star: Option<Eigen>,
    pub stable: Option<bool>,
    pub eigenvalues: Vec<Eigen>,
    pub eigenvalues_numerical: Vec<Eigen>,
    /// why the stability is unknown (`stable` is then None): the linearisation was not finite or
    /// its eigenvalues did not converge; never an empty list read as "no eigenvalue"
    pub failure: Option<String>,
}

pub fn stability(p: &Params) -> Result<Vec<Stability>, FieldError> {
    p.validate()?;
    Ok(circles(p)
        .into_iter()
        .map(|c| {
            let (eigs, failure) = match eigenvalues(&linear_matrix(p, &c)) {
                Some(e) => (e, None),
                None => (Vec::new(), Some("the eigenvalues of eq. (23) could not be computed".to_string())),
            };
            let ls = lambda_star(&eigs);
            Stability {
                circle: c,
                lambda_star: ls,
                stable: ls.map(|l| l.re < 0.0),
                eigenvalues: eigs,
                // a cross-check only (tests, `rototaxis stability`): empty when it fails
                eigenvalues_numerical: eigenvalues(&numerical_jacobian(p, &c)).unwrap_or_default(),
                failure,
            }
        })
        .collect())
}

/// Re λ* of a branch at mass m, or None where the branch does not exist.
pub fn re_lambda_star(p: &Params, branch: Branch, m: f64) -> Option<f64> {
    let q = Params { m, ..*p };
    let c = circles(&q).into_iter().find(|c| c.branch == branch)?;
    lambda_star(&eigenvalues(&linear_matrix(&q, &c))?).map(|l| l.re)
}

/// A mass where Re λ* of a branch crosses zero.
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Transition {
    pub branch: Branch,
    pub m: f64,
    /// as m increases: "stabilizes" (Re λ* goes from + to −) or "destabilizes"
    #[cfg_attr(feature = "ts", ts(type = "'stabilizes' | 'destabilizes'"))]
    pub direction: &'static str,
}

/// Every m in [m_min, m_max] where Re λ* of a branch crosses zero: a scan of `n` masses,
/// then bisection of each sign change to full precision.
pub fn transitions(p: &Params, m_min: f64, m_max: f64, n: usize) -> Result<Vec<Transition>, FieldError> {
    p.validate()?;
    check_range("m_min", m_min, 0.0, 1e3, true, "a finite number in (0, 1000]")?;
    check_range("m_max", m_max, m_min, 1e3, true, "a finite number in (m_min, 1000]")?;
    let n = n.clamp(8, 100_000);
    let mut out = Vec::new();
    let branches: &[Branch] = if p.torque_m == 0.0 { &[Branch::A, Branch::BMinus, Branch::BPlus] } else { &[] };
    for &branch in branches {
        let mut prev: Option<(f64, f64)> = None;
        for i in 0..=n {
            let m = m_min + (m_max - m_min) * i as f64 / n as f64;
            let cur = re_lambda_star(p, branch, m).map(|re| (m, re));
            if let (Some((m0, r0)), Some((m1, r1))) = (prev, cur) {
                if (r0 < 0.0) != (r1 < 0.0) {
                    let f = |m: f64| re_lambda_star(p, branch, m).unwrap_or(f64::NAN);
                    let ms = bisect(f, m0, m1);
                    let direction = if r0 > 0.0 { "stabilizes" } else { "destabilizes" };
                    out.push(Transition { branch, m: ms, direction });
                }
            }
            prev = cur;
        }
    }
    Ok(out)
}
