//! Circular limit cycles of the inertial model (eqs. eom_i_polar, eom_i_polar2, radius_limit),
//! their linear stability (eq. linearized_eom) and the instability transition m*.
//!
//! With R = R0, θ̇ = φ̇ = ω0, θ − φ = Δ the polar equations become (docs/physics.md)
//!   radial:      −m R0 ω0² = γ v0 cos Δ
//!   tangential:  γ R0 (ω0 − ω) = −γ v0 sin Δ
//!   rotational:  γ_R (ω0 − ω) = M − (m/2) μ̃ l ω² R0 sin Δ

use crate::models::{Inertial, System};
use crate::params::{FieldError, Params};
use crate::schema::limit_cycles as ranges;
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

/// A mass where a branch changes stability as m increases: Re λ* of eq. (23) crosses zero, or a
/// stable branch is born or dies (B± are born and die together where g of eq. 22 first touches
/// zero, `b_pair_edges`).
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Transition {
    pub branch: Branch,
    pub m: f64,
    /// as m increases: "stabilizes" (the branch is stable above m: Re λ* goes from + to −, or a
    /// branch is born stable) or "destabilizes" (stable below m only)
    #[cfg_attr(feature = "ts", ts(type = "'stabilizes' | 'destabilizes'"))]
    pub direction: &'static str,
    /// "crossing": Re λ* = 0 at m; "birth" or "death": the branch appears or vanishes at m, stable
    #[cfg_attr(feature = "ts", ts(type = "'crossing' | 'birth' | 'death'"))]
    pub kind: &'static str,
}

/// Where B± exist as m varies (the other parameters fixed): for m in (0, M1) ∪ (M2, ∞), and
/// nowhere else; `Some((M1, M2))` when the two intervals leave a gap (M1 < M2: the pair dies at
/// M1 and is born again at M2 as m increases), `None` when they exist for every m > 0 or never
/// (κ0 ≤ 0, v0 = 0 or ω = 0; `exist_anywhere`).
///
/// Why: with κ0 = c m (c = μ̃ l ω²/(2γ_R)) and A = γ² v0 c, B± exist at m exactly where some w has
/// φ(w, m) = m² w⁴ − A m + γ²(w − ω)² < 0 (eq. 22 with R0² = v0/κ0). For a given w that is an
/// interval of m, (m₋(w), m₊(w)), nonempty where 2 w² |w − ω| < γ v0 c =: 2a. The set W of such w
/// is one interval around [0, ω] when a ≥ 4|ω|³/27 (the largest w²|w − ω| between 0 and ω), and
/// otherwise two: W₀ around 0 and W_ω around ω. The union of the intervals over a connected set of
/// w is one interval: over W_ω it starts at m → 0 (m₋ → 0 as w → ω), over W₀ it runs to m → ∞
/// (m₊ → ∞ as w → 0). So B± exist on (0, M1) ∪ (M2, ∞) with M1 = sup over W_ω of m₊ and
/// M2 = inf over W₀ of m₋. Each is found by bisection in m of a predicate that is monotone by the
/// argument — "some w in W_ω (W₀) has φ < 0" — and φ is convex in w (∂²φ/∂w² = 12m²w² + 2γ² > 0),
/// so its minimum over a w-interval is found by bisection of ∂φ/∂w. No scan: no window is missed.
pub fn b_pair_edges(p: &Params) -> Option<(f64, f64)> {
    let w = p.omega.abs();
    let c = p.mu * p.l * p.omega * p.omega / (2.0 * p.gamma_r);
    if !(c > 0.0) || !(p.v0 > 0.0) || !(w > 0.0) {
        return None;
    }
    let a = 0.5 * p.gamma * p.v0 * c;
    if !(a < 4.0 * w * w * w / 27.0) {
        return None;
    }
    // the edges of W: where w²|w − ω| = a, on each side of 0, 2ω/3 and ω (with ω > 0: the mirror
    // image w ↦ −w, ω ↦ −ω changes nothing here)
    let cubic = |x: f64| x * x * (x - w).abs() - a;
    let w0 = (bisect(cubic, -w.max(1.0) * 1e3, 0.0), bisect(cubic, 0.0, 2.0 * w / 3.0));
    let ww = (bisect(cubic, 2.0 * w / 3.0, w), bisect(cubic, w, w + w.max(1.0) * 1e3));
    let (g2, big_a) = (p.gamma * p.gamma, p.gamma * p.gamma * p.v0 * c);
    let phi = |x: f64, m: f64| m * m * x.powi(4) - big_a * m + g2 * (x - w) * (x - w);
    // the smallest φ over [lo, hi] at m: φ is convex in w
    let min_phi = |lo: f64, hi: f64, m: f64| {
        let d = |x: f64| 4.0 * m * m * x.powi(3) + 2.0 * g2 * (x - w);
        let x = if d(lo) >= 0.0 {
            lo
        } else if d(hi) <= 0.0 {
            hi
        } else {
            bisect(d, lo, hi)
        };
        phi(x, m)
    };
    // M1: the largest m with some w in W_ω giving φ < 0; M2: the smallest with some w in W₀
    let exists_near_omega = |m: f64| min_phi(ww.0, ww.1, m) < 0.0;
    let exists_near_zero = |m: f64| min_phi(w0.0, w0.1, m) < 0.0;
    let m1 = edge_of(exists_near_omega, true)?;
    let m2 = edge_of(exists_near_zero, false)?;
    (m1 < m2).then_some((m1, m2))
}

/// The edge of a set of masses that is (0, M) (`below` true) or (M, ∞): M by bisection in log m
/// over [1e-12, 1e12], or None when the predicate holds at neither end of its own side.
fn edge_of(holds: impl Fn(f64) -> bool, below: bool) -> Option<f64> {
    let (mut lo, mut hi) = (1e-12_f64, 1e12_f64);
    if holds(lo) != below || holds(hi) == below {
        return None;
    }
    for _ in 0..200 {
        let mid = (lo * hi).sqrt();
        if mid <= lo || mid >= hi {
            break;
        }
        if holds(mid) == below {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some((lo * hi).sqrt())
}

/// Re λ* at a scan point, or None where the branch does not exist there.
type Sample = (f64, Option<f64>);

/// The sign changes of Re λ* of one branch on [a, b], where it exists throughout: a scan of
/// `n` masses, each gap between neighbours split again (to depth 12) where Re λ* could reach zero
/// inside it — where its smaller end is within twice the neighbouring slopes times the gap — then
/// bisection of every sign change to full precision.
fn crossings(p: &Params, branch: Branch, a: f64, b: f64, n: usize) -> Vec<(f64, bool)> {
    let re = |m: f64| re_lambda_star(p, branch, m);
    let samples: Vec<Sample> = (0..=n).map(|i| a + (b - a) * i as f64 / n as f64).map(|m| (m, re(m))).collect();
    let mut out = Vec::new();
    for (i, w) in samples.windows(2).enumerate() {
        let slope = |j: usize| match (samples.get(j), samples.get(j + 1)) {
            (Some(&(m0, Some(r0))), Some(&(m1, Some(r1)))) => ((r1 - r0) / (m1 - m0)).abs(),
            _ => 0.0,
        };
        let s = slope(i.saturating_sub(1)).max(slope(i)).max(slope(i + 1));
        split(&re, w[0], w[1], s, 12, &mut out);
    }
    out
}

/// One gap of the scan: a sign change is bisected; a gap where Re λ* could reach zero unseen is
/// split in two.
fn split(re: &impl Fn(f64) -> Option<f64>, x: Sample, y: Sample, slope: f64, depth: u32, out: &mut Vec<(f64, bool)>) {
    let ((m0, Some(r0)), (m1, Some(r1))) = (x, y) else { return };
    if (r0 < 0.0) != (r1 < 0.0) {
        let ms = bisect(|m| re(m).unwrap_or(f64::NAN), m0, m1);
        out.push((ms, r0 > 0.0));
        return;
    }
    if depth > 0 && r0.abs().min(r1.abs()) < 2.0 * slope * (m1 - m0) {
        let mid = 0.5 * (m0 + m1);
        let z = (mid, re(mid));
        split(re, x, z, slope, depth - 1, out);
        split(re, z, y, slope, depth - 1, out);
    }
}

/// Every m in [m_min, m_max] where a branch changes stability: Re λ* crossing zero (a scan of `n`
/// masses refined where Re λ* nears zero, then bisection to full precision), and the births and
/// deaths of B± (found exactly, `b_pair_edges`) where the branch appears or vanishes stable.
/// Sorted by m.
pub fn transitions(p: &Params, m_min: f64, m_max: f64, n: usize) -> Result<Vec<Transition>, FieldError> {
    p.validate()?;
    ranges::M_MIN.check(m_min)?;
    ranges::M_MAX.check_above(m_max, m_min)?;
    let n = n.clamp(ranges::N.min as usize, ranges::N.max as usize);
    let mut out = Vec::new();
    if p.torque_m != 0.0 {
        return Ok(out);
    }
    let cross = |branch: Branch, a: f64, b: f64, out: &mut Vec<Transition>| {
        for (m, stabilizes) in crossings(p, branch, a, b, n) {
            let direction = if stabilizes { "stabilizes" } else { "destabilizes" };
            out.push(Transition { branch, m, direction, kind: "crossing" });
        }
    };
    cross(Branch::A, m_min, m_max, &mut out);
    // B±: where they exist within [m_min, m_max], and each edge of that where they appear or vanish
    let edges = b_pair_edges(p);
    let spans: Vec<(f64, f64)> = match edges {
        Some((m1, m2)) => [(m_min, m1.min(m_max)), (m2.max(m_min), m_max)].into_iter().filter(|(a, b)| a < b).collect(),
        None if exist_anywhere(p) => vec![(m_min, m_max)],
        None => Vec::new(),
    };
    for branch in [Branch::BMinus, Branch::BPlus] {
        for &(a, b) in &spans {
            cross(branch, a, b, &mut out);
        }
        if let Some((m1, m2)) = edges {
            // just inside each edge, relative 1e-9: at the edge itself B± meet (a double root)
            let stable_at = |m: f64| re_lambda_star(p, branch, m).is_some_and(|r| r < 0.0);
            if m1 > m_min && m1 < m_max && stable_at(m1 * (1.0 - 1e-9)) {
                out.push(Transition { branch, m: m1, direction: "destabilizes", kind: "death" });
            }
            if m2 > m_min && m2 < m_max && stable_at(m2 * (1.0 + 1e-9)) {
                out.push(Transition { branch, m: m2, direction: "stabilizes", kind: "birth" });
            }
        }
    }
    out.sort_by(|a, b| a.m.total_cmp(&b.m));
    Ok(out)
}

/// Whether B± exist for any m: κ0 > 0 (μ̃ > 0), v0 > 0 and ω ≠ 0 (then for all m near 0).
pub fn exist_anywhere(p: &Params) -> bool {
    p.mu > 0.0 && p.v0 > 0.0 && p.omega != 0.0
}
