//! Exponential time differencing for systems whose stiff part is linear: u̇ = L u + N(u). Eqs.
//! (1)–(2) are of this kind: the friction terms −(γ/m) v and −(γ_R/J) φ̇ are linear, and the
//! rates γ/m and γ_R/J = 4γ_R/(m l²) grow without bound as the swimmer gets lighter, while
//! everything else in the equations moves on the time scales of ω and of the torque. L holds, per
//! fast component f, its decay −λ_f on the diagonal, and, for a slow component s that integrates
//! it (Ṙ ∋ u, φ̇ in φ's equation), the entry L_sf = 1: the pair's 2×2 block [[0, 1], [0, −λ]] is
//! solved exactly, so that the slow component receives ∫ u dt over a step exactly however fast u
//! relaxes. (Without the block, the slow component's quadrature samples the fast one at the
//! stages: in the stiff limit that is second order only, and with noise it turns the fast
//! component's stationary spread into a random walk of the slow one, σ²h/(4λ) a step against the
//! exact σ²/(2λ²) per unit time: the heading diffused 300 times too fast at λh = 670.) The schemes'
//! step is then limited by N alone (step_limit.rs), not by γ/m or γ_R/J.
//!
//! The block's matrix functions are, with z = −λh: e^{hL}_sf = h φ1(z), and φ_k(hL)_sf = h φ_{k+1}(z)
//! (since φ_k(z) − 1/k! = z φ_{k+1}(z)).
//!
//! - `etdrk4_step`: Cox & Matthews' ETDRK4 (J. Comput. Phys. 176, 430 (2002)), fourth order. With
//!   λ = 0 its formulas are classical RK4, and components without a linear part are stepped with
//!   exactly `rk4_step`'s arithmetic.
//! - `exp_heun_step`: the stochastic scheme of the noisy runs. Its deterministic part is the
//!   second-order ETD2RK predictor–corrector (Cox & Matthews), its noise the exact stochastic
//!   convolution of the linear part: on a fast component the Ornstein–Uhlenbeck increment
//!   I1 = σ ∫₀ʰ e^{−λ(h−s)} dW(s), on its slow partner I2 = σ ∫₀ʰ (1 − e^{−λ(h−s)})/λ dW(s), drawn
//!   jointly Gaussian with their exact covariance; with λ = 0 and no pair it is the stochastic
//!   Heun step of `heun_step`.
//!
//! The φ-functions φ_k(z) (φ0 = e^z, φ_{k+1}(z) = (φ_k(z) − 1/k!)/z) are summed as their Taylor
//! series where |z| < 1, where the recurrence would cancel, and by the recurrence elsewhere, where
//! it is well conditioned; only libm's exp, so the same bits natively and in WASM.

use crate::rng::Rng;

/// φ1(z), φ2(z), φ3(z): φ1 = (e^z − 1)/z, φ2 = (e^z − 1 − z)/z², φ3 = (e^z − 1 − z − z²/2)/z³.
pub fn phi123(z: f64) -> (f64, f64, f64) {
    let [p1, p2, p3, _] = phis(z);
    (p1, p2, p3)
}

/// φ1(z) … φ4(z), φ_k(z) = Σ_j z^j/(j + k)!.
pub fn phis(z: f64) -> [f64; 4] {
    if z.abs() < 1.0 {
        // Σ_j (z^j/j!) · j!/(j + k)!: 22 terms leave less than 1/22!
        let mut p = [0.0; 4];
        let mut term = 1.0; // z^j/j!
        for j in 0..22 {
            let jf = j as f64;
            let mut r = 1.0;
            for (k, pk) in p.iter_mut().enumerate() {
                r /= jf + 1.0 + k as f64; // j!/(j+k+1)!
                *pk += term * r;
            }
            term *= z / (jf + 1.0);
        }
        p
    } else {
        let e = libm::exp(z);
        let p1 = (e - 1.0) / z;
        let p2 = (p1 - 1.0) / z;
        let p3 = (p2 - 0.5) / z;
        let p4 = (p3 - 1.0 / 6.0) / z;
        [p1, p2, p3, p4]
    }
}

/// The ETDRK4 coefficients of one component with decay rate λ ≥ 0 at step h (z = −λh): the half
/// step e^{z/2} and q = (h/2) φ1(z/2) of the stages, the whole step e^z and the weights
/// w1 = h(φ1 − 3φ2 + 4φ3), w23 = h(2φ2 − 4φ3) (for each of the two middle stages), w4 = h(4φ3 − φ2);
/// and the entries of the same matrix functions for a slow component that integrates this one
/// (L_sf = 1, the module's block): of e^{hL/2} and (h/2)φ1(hL/2), q (as above) and
/// qq = (h/2)² φ2(z/2); of e^{hL}, p = h φ1(z); and of h w_k(hL), v1 = h²(φ2 − 3φ3 + 4φ4),
/// v23 = h²(2φ3 − 4φ4), v4 = h²(4φ4 − φ3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EtdCoeffs {
    pub half: f64,
    pub q: f64,
    pub whole: f64,
    pub w1: f64,
    pub w23: f64,
    pub w4: f64,
    pub qq: f64,
    pub p: f64,
    pub v1: f64,
    pub v23: f64,
    pub v4: f64,
}

impl EtdCoeffs {
    pub fn new(rate: f64, h: f64) -> Self {
        let z = -rate * h;
        let [h1, h2, _, _] = phis(0.5 * z);
        let [p1, p2, p3, p4] = phis(z);
        EtdCoeffs {
            half: libm::exp(0.5 * z),
            q: 0.5 * h * h1,
            whole: libm::exp(z),
            w1: h * (p1 - 3.0 * p2 + 4.0 * p3),
            w23: h * (2.0 * p2 - 4.0 * p3),
            w4: h * (4.0 * p3 - p2),
            qq: 0.25 * h * h * h2,
            p: h * p1,
            v1: h * h * (p2 - 3.0 * p3 + 4.0 * p4),
            v23: h * h * (2.0 * p3 - 4.0 * p4),
            v4: h * h * (4.0 * p4 - p3),
        }
    }
}

pub use crate::system::Split;

/// The coefficients of every component of a split system at step h (one per component; the
/// components with rate 0 are stepped as RK4 and ignore theirs).
pub fn coefficients<S: Split<N>, const N: usize>(sys: &S, h: f64) -> [EtdCoeffs; N] {
    let rates = sys.rates();
    std::array::from_fn(|i| EtdCoeffs::new(rates[i], h))
}

/// How each component is stepped: with the decaying ETD formulas, as the slow partner of a fast
/// component (the block), or with classical RK4's stages and weights.
#[derive(Clone, Copy)]
enum Role {
    Decay,
    Slow(usize),
    Plain,
}

fn roles<S: Split<N>, const N: usize>(sys: &S) -> [Role; N] {
    let rates = sys.rates();
    let mut r = std::array::from_fn(|i| if rates[i] == 0.0 { Role::Plain } else { Role::Decay });
    for &(slow, fast) in sys.pairs() {
        r[slow] = Role::Slow(fast);
    }
    r
}

/// One ETDRK4 step (Cox & Matthews' eqs. (26)–(29)) with the coefficients of `coefficients(sys, h)`:
///   a = e^{hL/2} u + (h/2)φ1(hL/2) N(u),  b = e^{hL/2} u + (h/2)φ1(hL/2) N(a),
///   c = e^{hL/2} a + (h/2)φ1(hL/2) (2N(b) − N(u)),
///   u' = e^{hL} u + h w1(hL) N(u) + h w23(hL) (N(a) + N(b)) + h w4(hL) N(c).
/// A component with rate 0 and no partner takes classical RK4's stages and weights in
/// `rk4_step`'s order; a slow partner s of a fast f takes its row of the block:
/// a_s = u_s + q u_f + (h/2) N_s + qq N_f, …, u'_s = u_s + p u_f + h(N_s/6 + …) + v1 N_f + ….
#[inline(always)]
pub fn etdrk4_step<S: Split<N>, const N: usize>(sys: &S, co: &[EtdCoeffs; N], y: &mut [f64; N], h: f64) {
    let role = roles(sys);
    let (h2, h3, h6) = (0.5 * h, h / 3.0, h / 6.0);
    let mut n1 = [0.0; N];
    let mut k = [0.0; N];
    let mut a = [0.0; N];
    let mut tmp = [0.0; N];
    let mut acc = [0.0; N];
    sys.nonlinear(y, &mut n1);
    for i in 0..N {
        match role[i] {
            Role::Plain => {
                acc[i] = y[i] + h6 * n1[i];
                a[i] = y[i] + h2 * n1[i];
            }
            Role::Decay => {
                acc[i] = co[i].whole * y[i] + co[i].w1 * n1[i];
                a[i] = co[i].half * y[i] + co[i].q * n1[i];
            }
            Role::Slow(f) => {
                let c = &co[f];
                acc[i] = y[i] + c.p * y[f] + h6 * n1[i] + c.v1 * n1[f];
                a[i] = y[i] + c.q * y[f] + h2 * n1[i] + c.qq * n1[f];
            }
        }
    }
    sys.nonlinear(&a, &mut k);
    for i in 0..N {
        match role[i] {
            Role::Plain => {
                acc[i] += h3 * k[i];
                tmp[i] = y[i] + h2 * k[i];
            }
            Role::Decay => {
                acc[i] += co[i].w23 * k[i];
                tmp[i] = co[i].half * y[i] + co[i].q * k[i];
            }
            Role::Slow(f) => {
                let c = &co[f];
                acc[i] += h3 * k[i] + c.v23 * k[f];
                tmp[i] = y[i] + c.q * y[f] + h2 * k[i] + c.qq * k[f];
            }
        }
    }
    sys.nonlinear(&tmp, &mut k);
    for i in 0..N {
        match role[i] {
            Role::Plain => {
                acc[i] += h3 * k[i];
                tmp[i] = y[i] + h * k[i];
            }
            Role::Decay => {
                acc[i] += co[i].w23 * k[i];
                tmp[i] = co[i].half * a[i] + co[i].q * (2.0 * k[i] - n1[i]);
            }
            Role::Slow(f) => {
                let c = &co[f];
                acc[i] += h3 * k[i] + c.v23 * k[f];
                tmp[i] = a[i] + c.q * a[f] + h2 * (2.0 * k[i] - n1[i]) + c.qq * (2.0 * k[f] - n1[f]);
            }
        }
    }
    sys.nonlinear(&tmp, &mut k);
    for i in 0..N {
        y[i] = match role[i] {
            Role::Plain => acc[i] + h6 * k[i],
            Role::Decay => acc[i] + co[i].w4 * k[i],
            Role::Slow(f) => acc[i] + h6 * k[i] + co[f].v4 * k[f],
        };
    }
}

/// Levels of the graded first interval (`Layer`).
pub const LAYER_LEVELS: i32 = 20;

/// The first interval [0, h] of a fixed-step exponential run, taken in sub-steps h/2^K, h/2^K,
/// h/2^(K−1), …, h/2 (K = `LAYER_LEVELS`; they add up to h).
///
/// Why: a start off the slow manifold (at rest, say, while the friction sets v = v0 n̂ + ω × R
/// within m/γ) has a layer in u and φ̇ at t = 0. The schemes solve the layer's decay exactly, but
/// their first stage samples u and φ̇ at t = 0, before the decay, with the weight h/6 (ETDRK4) or
/// h/2 (Heun): a one-time error of order h |Δv| in the position and h |Δφ̇| in the heading,
/// however stiff the friction. Graded sub-steps leave that error to the first one, h/2^K of it,
/// for 2K/(T/h) more work (about 2 % of a T = 200 map at dt = 0.09).
pub struct Layer<const N: usize> {
    /// per sub-step size h/2^j, j = K, K−1, …, 1: the ETDRK4 and the exponential Heun coefficients
    pub sizes: Vec<(f64, [EtdCoeffs; N], [ExpHeunCoeffs; N])>,
}

impl<const N: usize> Layer<N> {
    pub fn new<S: Split<N>>(sys: &S, h: f64) -> Self {
        let rates = sys.rates();
        let sizes = (1..=LAYER_LEVELS)
            .rev()
            .map(|j| {
                let hj = h / 2f64.powi(j);
                (hj, coefficients(sys, hj), std::array::from_fn(|i| ExpHeunCoeffs::new(rates[i], hj)))
            })
            .collect();
        Layer { sizes }
    }

    /// The sub-steps in order: the smallest twice, then doubling.
    fn steps(&self) -> impl Iterator<Item = usize> + '_ {
        std::iter::once(0).chain(0..self.sizes.len())
    }

    /// The first interval with ETDRK4, the state projected after each sub-step.
    pub fn etdrk4<S: Split<N>>(&self, sys: &S, y: &mut [f64; N]) {
        for j in self.steps() {
            let (hj, co, _) = &self.sizes[j];
            etdrk4_step(sys, co, y, *hj);
            sys.project(y);
        }
    }

    /// The first interval with the exponential Heun step, one noise draw per sub-step.
    pub fn exp_heun<S: Split<N>>(&self, sys: &S, y: &mut [f64; N], rng: &mut Rng) {
        for j in self.steps() {
            let (hj, _, co) = &self.sizes[j];
            exp_heun_step(sys, co, y, *hj, rng);
        }
    }
}

/// The coefficients of the exponential Heun step of one component with decay rate λ at step h
/// (z = −λh): e^z, h φ1(z), h φ2(z), and the standard deviation √(h φ1(2z)) of the unit-amplitude
/// Ornstein–Uhlenbeck increment I1 = ∫₀ʰ e^{−λ(h−s)} dW(s) (√h when λ = 0); for a slow partner
/// (the module's block), the entries p = h φ1(z), r1 = h² φ2(z), r2 = h² φ3(z), and the part of its
/// noise I2 = ∫₀ʰ (1 − e^{−λ(h−s)})/λ dW(s) along I1 and apart from it: I2 = c12 ξ1 + sd2 ξ2 with
/// c12 = Cov(I1, I2)/sd(I1), sd2² = Var(I2) − c12², where Cov(I1, I2) = h² (φ1(2z) − φ1(z))/z and
/// Var(I2) = h³ (1 − 2φ1(z) + φ1(2z))/z² (each summed as its series where |z| < 1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExpHeunCoeffs {
    pub whole: f64,
    pub w1: f64,
    pub w2: f64,
    pub noise: f64,
    pub p: f64,
    pub r1: f64,
    pub r2: f64,
    pub c12: f64,
    pub sd2: f64,
}

/// (φ1(2z) − φ1(z))/z and (1 − 2φ1(z) + φ1(2z))/z²: Σ_k (2^{k+1} − 1) z^k/(k+2)! and
/// Σ_k (2^{k+2} − 2) z^k/(k+3)! where |z| < 1 (their closed forms cancel there).
fn integrated_noise(z: f64) -> (f64, f64) {
    if z.abs() < 1.0 {
        let (mut cov, mut var) = (0.0, 0.0);
        let (mut zk, mut fact2, mut fact3) = (1.0, 2.0, 6.0); // z^k, (k+2)!, (k+3)!
        let mut pow2 = 1.0; // 2^k
        for k in 0..30 {
            cov += (2.0 * pow2 - 1.0) * zk / fact2;
            var += (4.0 * pow2 - 2.0) * zk / fact3;
            let kf = k as f64;
            zk *= z;
            pow2 *= 2.0;
            fact2 *= kf + 3.0;
            fact3 *= kf + 4.0;
        }
        (cov, var)
    } else {
        let (p1, q1) = (phis(z)[0], phis(2.0 * z)[0]);
        ((q1 - p1) / z, (1.0 - 2.0 * p1 + q1) / (z * z))
    }
}

impl ExpHeunCoeffs {
    pub fn new(rate: f64, h: f64) -> Self {
        let z = -rate * h;
        let [p1, p2, p3, _] = phis(z);
        let q1 = phis(2.0 * z)[0];
        let var1 = h * q1;
        let (cov, var2) = integrated_noise(z);
        let (cov, var2) = (h * h * cov, h * h * h * var2);
        let c12 = cov / var1.sqrt();
        ExpHeunCoeffs {
            whole: libm::exp(z),
            w1: h * p1,
            w2: h * p2,
            noise: var1.sqrt(),
            p: h * p1,
            r1: h * h * p2,
            r2: h * h * p3,
            c12,
            sd2: (var2 - c12 * c12).max(0.0).sqrt(),
        }
    }
}

/// One exponential stochastic Heun step with additive noise σ (`sys.noise_amplitudes()`):
///   ΔZ_f = σ_f I1, ΔZ_s = σ_f I2 for a slow partner s of f, σ_i √h ξ_i for any other noise,
///   ũ = e^{hL} u + h φ1(hL) N(u) + ΔZ,  u' = e^{hL} u + h φ1(hL) N(u) + h φ2(hL) (N(ũ) − N(u)) + ΔZ.
/// A component with rate 0 and no partner is `heun_step`'s, to the bit: ũ = u + h f + σ√h ξ,
/// u' = u + ((f + f̃) h/2 + σ√h ξ). The normal deviates are drawn in component order, one per
/// noisy component, then one per pair whose fast component is noisy.
pub fn exp_heun_step<S: Split<N>, const N: usize>(
    sys: &S,
    co: &[ExpHeunCoeffs; N],
    y: &mut [f64; N],
    h: f64,
    rng: &mut Rng,
) {
    let role = roles(sys);
    let sigma = sys.noise_amplitudes();
    let sqrt_h = h.sqrt();
    let mut dw = [0.0; N];
    let mut xi = [0.0; N];
    for i in 0..N {
        if sigma[i] != 0.0 {
            xi[i] = rng.normal();
            let sd = if matches!(role[i], Role::Decay) { co[i].noise } else { sqrt_h };
            dw[i] = sigma[i] * sd * xi[i];
        }
    }
    for &(s, f) in sys.pairs() {
        if sigma[f] != 0.0 {
            dw[s] += sigma[f] * (co[f].c12 * xi[f] + co[f].sd2 * rng.normal());
        }
    }
    let mut f0 = [0.0; N];
    let mut f1 = [0.0; N];
    let mut pred = [0.0; N];
    sys.nonlinear(y, &mut f0);
    for i in 0..N {
        pred[i] = match role[i] {
            Role::Plain => y[i] + h * f0[i] + dw[i],
            Role::Decay => co[i].whole * y[i] + co[i].w1 * f0[i] + dw[i],
            Role::Slow(f) => y[i] + co[f].p * y[f] + h * f0[i] + co[f].r1 * f0[f] + dw[i],
        };
    }
    sys.resync(&mut pred);
    sys.nonlinear(&pred, &mut f1);
    for i in 0..N {
        y[i] = match role[i] {
            Role::Plain => y[i] + (0.5 * h * (f0[i] + f1[i]) + dw[i]),
            Role::Decay => co[i].whole * y[i] + co[i].w1 * f0[i] + co[i].w2 * (f1[i] - f0[i]) + dw[i],
            Role::Slow(f) => {
                let c = &co[f];
                y[i] + c.p * y[f] + 0.5 * h * (f0[i] + f1[i]) + c.r1 * f0[f] + c.r2 * (f1[f] - f0[f]) + dw[i]
            }
        };
    }
    sys.resync(y);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_phi_functions_are_their_closed_forms_on_both_sides_of_the_switch() {
        for &z in &[-1e-12, -1e-3, -0.3, -0.999_999, -1.0, -1.000_001, -3.0, -40.0, -1e6, 0.0, 0.5, 0.999] {
            let (p1, p2, p3) = phi123(z);
            if z.abs() > 1e-2 {
                let e = z.exp();
                assert!((p1 - (e - 1.0) / z).abs() <= 1e-14 * p1.abs().max(1e-300), "φ1({z})");
                assert!((p2 - (e - 1.0 - z) / (z * z)).abs() <= 1e-12 * p2.abs(), "φ2({z})");
                assert!((p3 - (e - 1.0 - z - z * z / 2.0) / (z * z * z)).abs() <= 1e-9 * p3.abs(), "φ3({z})");
            }
            // the limits at 0 and the large-|z| asymptotes −1/z, −1/z, −1/(2z)
            if z.abs() < 1e-9 {
                assert!((p1 - 1.0).abs() < 1e-9 && (p2 - 0.5).abs() < 1e-9 && (p3 - 1.0 / 6.0).abs() < 1e-9);
            }
            if z < -1e5 {
                assert!(
                    (p1 * -z - 1.0).abs() < 1e-4 && (p2 * -z - 1.0).abs() < 1e-4 && (p3 * -2.0 * z - 1.0).abs() < 1e-4
                );
            }
        }
        // continuous across |z| = 1 to rounding
        let (a, b) = (phi123(-1.0 + 1e-15), phi123(-1.0 - 1e-15));
        assert!((a.0 - b.0).abs() < 1e-14 && (a.1 - b.1).abs() < 1e-14 && (a.2 - b.2).abs() < 1e-13);
    }

    #[test]
    fn with_no_decay_the_weights_are_rk4s() {
        let c = EtdCoeffs::new(0.0, 0.3);
        let close = |a: f64, b: f64| (a - b).abs() < 1e-15;
        assert!(close(c.half, 1.0) && close(c.whole, 1.0) && close(c.q, 0.15));
        assert!(close(c.w1, 0.05) && close(c.w23, 0.1) && close(c.w4, 0.05));
        let e = ExpHeunCoeffs::new(0.0, 0.3);
        assert!(close(e.whole, 1.0) && close(e.w1, 0.3) && close(e.w2, 0.15) && close(e.noise, 0.3f64.sqrt()));
    }
}
