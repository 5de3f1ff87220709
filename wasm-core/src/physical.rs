//! What a solution of the equations of motion cannot do: a priori bounds that every numerical
//! state is checked against before its run counts as an escape (or as confined at T). A state that
//! breaks one is the product of a numerical blow-up, not of the physics, and its cell is `failed`.
//!
//! ## The argument
//!
//! Up to the first crossing of the cut-off R_c an exact solution of eqs. (1)–(2) keeps R ≤ R_c, and
//! then:
//!
//! - **(N) the heading is a unit vector**: ċ = −s φ̇, ṡ = c φ̇ conserve c² + s². The adaptive
//!   kernels integrate c and s without renormalising them, so for them |c² + s² − 1| is a record
//!   of every step since the start: a step whose error is large in the heading (the mark of an
//!   unstable step, where the error grows by a factor per step) leaves it far from 0 for good.
//!   The fixed-step kernels put the heading back on the unit circle after every step (`project`
//!   of integrate/etd.rs's `Split`); for them (N) holds by construction and (V), (S) and (J)
//!   catch a blow-up.
//! - **(V) the speed is bounded**: eq. (1) reads v̇ = (γ/m)(v∞ − v) with v∞ = v0 n̂ + ω × R, so
//!   d|v|/dt ≤ (γ/m)(|v∞| − |v|) and |v(t)| ≤ max(|v(0)|, v0 + |ω| R_max) with R_max the largest
//!   radius so far.
//! - **(S) the spin is bounded**: eq. (2) reads J d(φ̇ − ω_M)/dt = −γ_R (φ̇ − ω_M) + τ with
//!   ω_M = ω + M/γ_R and |τ| ≤ (m/2)|μ̃| l ω² R (eq. 4), so
//!   |φ̇ − ω_M| ≤ max(|φ̇(0) − ω_M|, |κ0| R_max).
//! - **(J) a step moves the swimmer by at most its step times the speed bound**: |ΔR| ≤ h V.
//!   Within the step that crosses the cut-off R_max ≤ R_c + hV; so V ≤ max(|v(0)|,
//!   (v0 + |ω|R_c)/(1 − |ω|h)) holds over that step too, the bound used below with R_max = the
//!   larger of R_c and the state's R.
//!
//! The overdamped model, eqs. (5)–(6), has Ṙ = v0 n̂ + ω × R itself, so (J) holds with
//! V = v0 + |ω| R_max, and (N) as above.
//!
//! The checks allow a relative slack of `SLACK` (the kernels' own error is orders of magnitude
//! smaller where they converge, `npm run convergence`) and, with noise, ten standard deviations of
//! the stationary noise on the velocity and the spin: a Gaussian excursion that large has a
//! probability below 10⁻²³ per sample. A blow-up grows by a factor at every step and breaks the
//! bounds by orders of magnitude.

use crate::params::{ModelKind, Params};

/// Relative slack of every bound.
pub const SLACK: f64 = 0.05;
/// How far c² + s² may drift from 1 in a noise-free run (the largest drift in the domain study
/// is below 1e-5; an unstable step changes it by order one).
pub const NORM_DRIFT: f64 = 0.25;

/// The bounds of one parameter set and cut-off.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bounds {
    model: ModelKind,
    v0: f64,
    omega: f64,
    /// ω_M = ω + M/γ_R
    omega_m: f64,
    /// |κ0| = (m/2)|μ̃| l ω²/γ_R
    kappa: f64,
    cutoff: f64,
    /// ten standard deviations of the stationary noise of the velocity and of φ̇ (0 without noise)
    noise_v: f64,
    noise_w: f64,
    /// the position's own noise in the overdamped model, per √h: 10 √(2 D_t)
    noise_x: f64,
    noisy: bool,
}

/// What the bounds need of a run's start: |v(0)| and |φ̇(0) − ω_M|.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Start {
    pub speed: f64,
    pub spin: f64,
}

impl Bounds {
    pub fn new(p: &Params, model: ModelKind, cutoff: f64) -> Self {
        let j = p.inertia();
        Bounds {
            model,
            v0: p.v0,
            omega: p.omega.abs(),
            omega_m: p.omega + p.torque_m / p.gamma_r,
            kappa: p.kappa0().abs(),
            cutoff,
            // the Ornstein–Uhlenbeck parts of eqs. (1)–(2): σ²/(2 rate) = γ D_t/m and γ_R D_r/J
            noise_v: 10.0 * (p.gamma * p.noise_t / p.m).sqrt(),
            noise_w: 10.0 * (p.gamma_r * p.noise_r / j).sqrt(),
            noise_x: 10.0 * (2.0 * p.noise_t).sqrt(),
            noisy: p.has_noise(),
        }
    }

    /// The start of an inertial run from its rest-frame state [x, y, vx, vy, φ, φ̇, c, s].
    pub fn start(&self, u: &[f64; 8]) -> Start {
        Start { speed: u[2].hypot(u[3]), spin: (u[5] - self.omega_m).abs() }
    }

    /// The speed bound (V) with R_max = max(R_c, r), for a step of h.
    fn speed(&self, st: &Start, r: f64, h: f64) -> f64 {
        let reach = self.v0 + self.omega * r.max(self.cutoff);
        let within = if self.omega * h < 0.5 { reach / (1.0 - self.omega * h) } else { 2.0 * reach };
        st.speed.max(within)
    }

    /// Whether an inertial rest-frame state (x, y, vx, vy, φ̇, c, s) at radius r, reached by a
    /// step of h from radius r_prev, is one an exact solution can reach from `st`: (N), (V), (S)
    /// and (J) of the module's argument.
    pub fn inertial(&self, st: &Start, u: &[f64; 7], r: f64, r_prev: f64, h: f64) -> bool {
        let [_, _, vx, vy, w, c, s] = *u;
        let v_max = self.speed(st, r, h) * (1.0 + SLACK) + self.noise_v;
        let spin_max = st.spin.max(self.kappa * r.max(self.cutoff)) * (1.0 + SLACK) + self.noise_w;
        let norm_ok = self.noisy || (c * c + s * s - 1.0).abs() <= NORM_DRIFT;
        norm_ok
            && vx.hypot(vy) <= v_max
            && (w - self.omega_m).abs() <= spin_max
            && r - r_prev <= h * v_max + 1e-12 * r.max(1.0)
    }

    /// The same for an overdamped state: (N) without noise, and (J) with V = v0 + |ω| R_max (and
    /// the position's own noise).
    pub fn overdamped(&self, c: f64, s: f64, r: f64, r_prev: f64, h: f64) -> bool {
        let norm_ok = self.noisy || (c * c + s * s - 1.0).abs() <= NORM_DRIFT;
        let v_max = (self.v0 + self.omega * r.max(self.cutoff)) * (1.0 + SLACK);
        norm_ok && r - r_prev <= h * v_max + self.noise_x * h.sqrt() + 1e-12 * r.max(1.0)
    }

    pub fn model(&self) -> ModelKind {
        self.model
    }
}
