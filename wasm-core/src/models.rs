//! The equations of motion, each as a right-hand side written into an output buffer.
//!
//! The Cartesian models carry c = cos φ and s = sin φ in the state (ċ = −s φ̇, ṡ = c φ̇), so the
//! inner loop needs no trigonometry: it is fast and gives the same bits natively and in WASM.

use crate::params::{InitVelocity, Initial, Params};

pub use crate::system::System;

/// Indices of the inertial state [x, y, vx, vy, φ, φ̇, cos φ, sin φ].
pub mod ix {
    pub const X: usize = 0;
    pub const Y: usize = 1;
    pub const VX: usize = 2;
    pub const VY: usize = 3;
    pub const PHI: usize = 4;
    pub const W: usize = 5;
    pub const C: usize = 6;
    pub const S: usize = 7;
}

/// The inertial model, eqs. (1)-(2), in the rest frame.
#[derive(Debug, Clone, Copy)]
pub struct Inertial {
    pub p: Params,
    /// the coefficients of the right-hand side, folded once (see `rhs`)
    pub c: InertialCoeffs,
    inv_m: f64,
    inv_j: f64,
}

/// eqs. (1)-(2) divided through by m and J:
///   v̇ = gv n̂ − gm (v − ω × R),              gv = γv0/m, gm = γ/m
///   φ̈ = a − b φ̇ − kj (y cos φ − x sin φ),    a = (M + γ_R ω)/J, b = γ_R/J, kj = (m/2)μ̃lω²/J
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InertialCoeffs {
    pub gv: f64,
    pub gm: f64,
    pub omega: f64,
    pub a: f64,
    pub b: f64,
    pub kj: f64,
}

impl InertialCoeffs {
    pub fn new(p: &Params) -> Self {
        let j = p.inertia();
        InertialCoeffs {
            gv: p.gamma * p.v0 / p.m,
            gm: p.gamma / p.m,
            omega: p.omega,
            a: (p.torque_m + p.gamma_r * p.omega) / j,
            b: p.gamma_r / j,
            kj: p.torque_coefficient() / j,
        }
    }

    /// The decay rates of the friction terms, the linear part that the exponential schemes solve
    /// exactly (integrate/etd.rs): γ/m on the velocity, γ_R/J on φ̇.
    pub fn rates(&self) -> (f64, f64) {
        (self.gm, self.b)
    }

    /// The accelerations (v̇x, v̇y, φ̈); the batched tile kernel uses exactly this arithmetic.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)] // the state's scalars, kept apart so the batched kernel can share it
    pub fn accel(&self, x: f64, y: f64, vx: f64, vy: f64, w: f64, c: f64, s: f64) -> (f64, f64, f64) {
        (
            self.gv * c - self.gm * (vx + self.omega * y),
            self.gv * s - self.gm * (vy - self.omega * x),
            self.a - self.b * w - self.kj * (y * c - x * s),
        )
    }
}

impl Inertial {
    pub fn new(p: Params) -> Self {
        Inertial { p, c: InertialCoeffs::new(&p), inv_m: 1.0 / p.m, inv_j: 1.0 / p.inertia() }
    }

    /// The initial state for (R_int, θ_int, φ_int) and the velocity convention of docs/physics.md.
    pub fn initial_state(&self, ic: &Initial) -> [f64; 8] {
        let (st, ct) = (libm::sin(ic.theta0), libm::cos(ic.theta0));
        let (s, c) = (libm::sin(ic.phi0), libm::cos(ic.phi0));
        let (x, y) = (ic.r0 * ct, ic.r0 * st);
        let w = self.p.omega;
        let (vx, vy, phidot) = match ic.init_velocity {
            InitVelocity::Rest => (0.0, 0.0, 0.0),
            // ω × R = ω (−y, x)
            InitVelocity::Fluid => (-w * y, w * x, w),
            // eq. (5) and (6)
            InitVelocity::Swim => {
                let od = Overdamped::new(self.p);
                (self.p.v0 * c - w * y, self.p.v0 * s + w * x, od.phi_dot(x, y, c, s))
            }
        };
        [x, y, vx, vy, ic.phi0, phidot, c, s]
    }
}

impl System<8> for Inertial {
    #[inline(always)]
    fn rhs(&self, u: &[f64; 8], du: &mut [f64; 8]) {
        let [x, y, vx, vy, _phi, w, c, s] = *u;
        du[ix::X] = vx;
        du[ix::Y] = vy;
        // eq. (1): m R̈ = −γ(Ṙ − ω × R) + γ v0 n̂,  ω × R = ω(−y, x);
        // eq. (2): J φ̈ = −γ_R(φ̇ − ω) + M + τ, τ from eq. (4) = −(m/2)μ̃lω²(y cos φ − x sin φ)
        let (ax, ay, aw) = self.c.accel(x, y, vx, vy, w, c, s);
        du[ix::VX] = ax;
        du[ix::VY] = ay;
        du[ix::PHI] = w;
        du[ix::W] = aw;
        du[ix::C] = -s * w;
        du[ix::S] = c * w;
    }

    fn noise_amplitudes(&self) -> [f64; 8] {
        // f = γ√(2D_t) ξ enters m v̇; g = γ_R√(2D_r) ξ enters J φ̈
        let ft = self.p.gamma * (2.0 * self.p.noise_t).sqrt() * self.inv_m;
        let fr = self.p.gamma_r * (2.0 * self.p.noise_r).sqrt() * self.inv_j;
        [0.0, 0.0, ft, ft, 0.0, fr, 0.0, 0.0]
    }

    /// The noise acts on φ̇, not on φ: cos φ and sin φ are integrated with it and only brought
    /// back to the unit circle (a square root, not two trigonometric calls per step).
    fn resync(&self, u: &mut [f64; 8]) {
        let norm = (u[ix::C] * u[ix::C] + u[ix::S] * u[ix::S]).sqrt();
        u[ix::C] /= norm;
        u[ix::S] /= norm;
    }
}

/// eqs. (1)–(2) as they are, without a linear part: the exponential schemes are then classical
/// RK4 and Heun (the maps' `rk4` method), with the heading projected after a deterministic step.
impl crate::integrate::Split<8> for Inertial {
    fn rates(&self) -> [f64; 8] {
        [0.0; 8]
    }

    #[inline(always)]
    fn nonlinear(&self, u: &[f64; 8], du: &mut [f64; 8]) {
        self.rhs(u, du)
    }

    #[inline(always)]
    fn project(&self, u: &mut [f64; 8]) {
        self.resync(u)
    }
}

/// eqs. (1)–(2) in the variables of the exponential schemes (integrate/etd.rs): the state
/// [x, y, ux, uy, φ, φ̇, cos φ, sin φ] carries, in place of the velocity v, its difference from the
/// overdamped velocity of eq. (5), u = v − v0 n̂ − ω × R. Eq. (1) then reads
///   u̇ = −(γ/m) u − v0 ṅ − ω × v,   ṅ = φ̇ (−sin φ, cos φ),   v = u + v0 n̂ + ω × R,
/// whose only large coefficient, γ/m, multiplies u: the friction is the linear part, and what is
/// left moves on the time scales of ω, φ̇ and the torque whatever the mass. (Split on v instead,
/// the forcing (γ/m)(v0 n̂ + ω × R) grows like 1/m, and ETDRK4's stages lag it: in the stiff limit
/// the slow motion is then integrated to first order only, a spurious outward drift of ω²h/6.)
/// Eq. (2) likewise: in place of φ̇ the state carries ψ = φ̇ − ω_M + c p, with ω_M = ω + M/γ_R,
/// p = R sin(θ − φ) = y cos φ − x sin φ and c = kj/(b + 1/h) (kj = (m/2)μ̃lω²/J, b = γ_R/J). For
/// any constant c, eq. (2) reads ψ̇ = −b ψ + (b c − kj) p + c ṗ. Where the rotation is stiff
/// (b h ≫ 1) c → κ0 = kj/b and ψ is φ̇'s departure from the overdamped spin of eq. (6), which its
/// forcing then hardly moves; where it is not (b h ≪ 1) c → 0 and ψ ≈ φ̇ − ω_M, eq. (2) as it is.
/// (With φ̇ itself the stages lag the slaved spin ω_M − κ0 p: second order in the stiff limit, an
/// escape time 0.5 early at the domain study's d132.) h is the run's step: any c is exact.
#[derive(Debug, Clone, Copy)]
pub struct Relative {
    pub p: Params,
    pub c: InertialCoeffs,
    pub v0: f64,
    /// ω_M = ω + M/γ_R and the c of ψ = φ̇ − ω_M + c p
    omega_m: f64,
    spin_c: f64,
    /// the noise of eqs. (1)–(2), as `Inertial` has it: u gains v's noise, ψ φ̇'s
    noise: [f64; 8],
}

impl Relative {
    /// The variables of a run with step h (the map's own for a map: the same for every cell).
    pub fn new(p: &Params, h: f64) -> Self {
        let c = InertialCoeffs::new(p);
        let spin_c = c.kj / (c.b + 1.0 / h);
        let omega_m = p.omega + p.torque_m / p.gamma_r;
        Relative { p: *p, c, v0: p.v0, omega_m, spin_c, noise: Inertial::new(*p).noise_amplitudes() }
    }

    /// The state in relative variables from the rest-frame state of `Inertial`.
    #[inline(always)]
    pub fn from_rest(&self, u: &[f64; 8]) -> [f64; 8] {
        let [x, y, vx, vy, phi, w, c, s] = *u;
        let om = self.c.omega;
        let psi = w - self.omega_m + self.spin_c * (y * c - x * s);
        [x, y, vx - self.v0 * c + om * y, vy - self.v0 * s - om * x, phi, psi, c, s]
    }

    /// The rest-frame state of `Inertial` from the relative one.
    #[inline(always)]
    pub fn to_rest(&self, r: &[f64; 8]) -> [f64; 8] {
        let [x, y, ux, uy, phi, psi, c, s] = *r;
        let (vx, vy) = self.velocity(x, y, ux, uy, c, s);
        [x, y, vx, vy, phi, self.spin(x, y, psi, c, s), c, s]
    }

    /// φ̇ = ψ + ω_M − c p.
    #[inline(always)]
    pub fn spin(&self, x: f64, y: f64, psi: f64, c: f64, s: f64) -> f64 {
        psi + self.omega_m - self.spin_c * (y * c - x * s)
    }

    /// v = u + v0 n̂ + ω × R.
    #[inline(always)]
    pub fn velocity(&self, x: f64, y: f64, ux: f64, uy: f64, c: f64, s: f64) -> (f64, f64) {
        let om = self.c.omega;
        (ux + self.v0 * c - om * y, uy + self.v0 * s + om * x)
    }

    /// The nonlinear part N of one state (the right-hand side less L u: without −(γ/m) u and
    /// −(γ_R/J) ψ, and without u in Ṙ and ψ in φ's own equation, which the block of
    /// integrate/etd.rs integrates exactly), given as scalars so that the batched kernel runs
    /// exactly this arithmetic lane by lane: [N_x, N_y, N_ux, N_uy, N_ψ, ċ, ṡ]; N_φ = ω_M − c p.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)] // the state's scalars, kept apart for the batched kernel
    pub fn forcing(&self, x: f64, y: f64, ux: f64, uy: f64, psi: f64, c: f64, s: f64) -> [f64; 7] {
        let q = &self.c;
        let (vx, vy) = self.velocity(x, y, ux, uy, c, s);
        let p = y * c - x * s;
        let w = psi + self.omega_m - self.spin_c * p;
        // ṗ = v_y cos φ − v_x sin φ − φ̇ (y sin φ + x cos φ)
        let p_dot = vy * c - vx * s - w * (y * s + x * c);
        // Ṙ − u = v0 n̂ + ω × R; u̇ + (γ/m)u = −v0 φ̇ (−s, c) − ω (−v_y, v_x);
        // ψ̇ + (γ_R/J) ψ = (b c − kj) p + c ṗ, from J φ̈ + γ_R φ̇ = M + γ_R ω + τ (eqs. 2, 4)
        [
            self.v0 * c - q.omega * y,
            self.v0 * s + q.omega * x,
            self.v0 * w * s + q.omega * vy,
            -self.v0 * w * c - q.omega * vx,
            (q.b * self.spin_c - q.kj) * p + self.spin_c * p_dot,
            -s * w,
            c * w,
        ]
    }
}

impl System<8> for Relative {
    fn rhs(&self, u: &[f64; 8], du: &mut [f64; 8]) {
        use crate::integrate::Split;
        // N plus L u: the decays and the block's couplings Ṙ ∋ u, φ̇ ∋ w
        self.nonlinear(u, du);
        let (g, b) = self.c.rates();
        du[ix::X] += u[ix::VX];
        du[ix::Y] += u[ix::VY];
        du[ix::PHI] += u[ix::W];
        du[ix::VX] -= g * u[ix::VX];
        du[ix::VY] -= g * u[ix::VY];
        du[ix::W] -= b * u[ix::W];
    }

    fn noise_amplitudes(&self) -> [f64; 8] {
        self.noise
    }

    /// After a noisy step: cos φ, sin φ from φ, which the block integrates exactly (with its noise),
    /// with u moved so that the velocity v = u + v0 n̂ + ω × R is unchanged.
    fn resync(&self, u: &mut [f64; 8]) {
        let (c, s) = (u[ix::C], u[ix::S]);
        u[ix::C] = libm::cos(u[ix::PHI]);
        u[ix::S] = libm::sin(u[ix::PHI]);
        u[ix::VX] += self.v0 * (c - u[ix::C]);
        u[ix::VY] += self.v0 * (s - u[ix::S]);
    }
}

impl crate::integrate::Split<8> for Relative {
    fn rates(&self) -> [f64; 8] {
        let (g, b) = self.c.rates();
        [0.0, 0.0, g, g, 0.0, b, 0.0, 0.0]
    }

    /// Ṙ integrates u, φ integrates φ̇: the block of integrate/etd.rs.
    fn pairs(&self) -> &'static [(usize, usize)] {
        &[(ix::X, ix::VX), (ix::Y, ix::VY), (ix::PHI, ix::W)]
    }

    #[inline(always)]
    fn nonlinear(&self, u: &[f64; 8], du: &mut [f64; 8]) {
        let [x, y, ux, uy, _phi, psi, c, s] = *u;
        let [fx, fy, fux, fuy, fw, fc, fs] = self.forcing(x, y, ux, uy, psi, c, s);
        *du = [fx, fy, fux, fuy, self.omega_m - self.spin_c * (y * c - x * s), fw, fc, fs];
    }

    /// After a deterministic step: cos φ, sin φ back on the unit circle with v unchanged (a square
    /// root, not the trigonometry of `resync`).
    #[inline(always)]
    fn project(&self, u: &mut [f64; 8]) {
        let (c, s) = (u[ix::C], u[ix::S]);
        let norm = (c * c + s * s).sqrt();
        u[ix::C] = c / norm;
        u[ix::S] = s / norm;
        u[ix::VX] += self.v0 * (c - u[ix::C]);
        u[ix::VY] += self.v0 * (s - u[ix::S]);
    }
}

/// Indices of the overdamped state [x, y, φ, cos φ, sin φ].
pub mod od {
    pub const X: usize = 0;
    pub const Y: usize = 1;
    pub const PHI: usize = 2;
    pub const C: usize = 3;
    pub const S: usize = 4;
}

/// The overdamped model, eqs. (5)-(6), with the internal torque M added to τ.
#[derive(Debug, Clone, Copy)]
pub struct Overdamped {
    pub p: Params,
    inv_gr: f64,
    k: f64,
}

impl Overdamped {
    pub fn new(p: Params) -> Self {
        Overdamped { p, inv_gr: 1.0 / p.gamma_r, k: p.torque_coefficient() }
    }

    /// eq. (6): φ̇ = ω + (M + τ)/γ_R
    #[inline(always)]
    pub fn phi_dot(&self, x: f64, y: f64, c: f64, s: f64) -> f64 {
        self.p.omega + (self.p.torque_m - self.k * (y * c - x * s)) * self.inv_gr
    }

    pub fn initial_state(&self, ic: &Initial) -> [f64; 5] {
        let (s, c) = (libm::sin(ic.phi0), libm::cos(ic.phi0));
        [ic.r0 * libm::cos(ic.theta0), ic.r0 * libm::sin(ic.theta0), ic.phi0, c, s]
    }
}

impl System<5> for Overdamped {
    #[inline(always)]
    fn rhs(&self, u: &[f64; 5], du: &mut [f64; 5]) {
        let [x, y, _phi, c, s] = *u;
        // eq. (5): Ṙ = v0 n̂ + ω × R
        du[od::X] = self.p.v0 * c - self.p.omega * y;
        du[od::Y] = self.p.v0 * s + self.p.omega * x;
        let w = self.phi_dot(x, y, c, s);
        du[od::PHI] = w;
        du[od::C] = -s * w;
        du[od::S] = c * w;
    }

    fn noise_amplitudes(&self) -> [f64; 5] {
        // overdamped: f/γ = √(2D_t) ξ, g/γ_R = √(2D_r) ξ
        let t = (2.0 * self.p.noise_t).sqrt();
        [t, t, (2.0 * self.p.noise_r).sqrt(), 0.0, 0.0]
    }

    fn resync(&self, u: &mut [f64; 5]) {
        u[od::C] = libm::cos(u[od::PHI]);
        u[od::S] = libm::sin(u[od::PHI]);
    }
}

/// eqs. (5)–(6) have no linear part: the exponential schemes are RK4 and Heun on them.
impl crate::integrate::Split<5> for Overdamped {
    fn rates(&self) -> [f64; 5] {
        [0.0; 5]
    }

    #[inline(always)]
    fn nonlinear(&self, u: &[f64; 5], du: &mut [f64; 5]) {
        self.rhs(u, du)
    }

    /// cos φ, sin φ back on the unit circle (a square root, not the trigonometric `resync`).
    #[inline(always)]
    fn project(&self, u: &mut [f64; 5]) {
        let norm = (u[od::C] * u[od::C] + u[od::S] * u[od::S]).sqrt();
        u[od::C] /= norm;
        u[od::S] /= norm;
    }
}

/// The reduced overdamped system in (R, α = θ − φ), eqs. (10)-(11);
/// with an internal torque M, α̇ gains −M/γ_R.
#[derive(Debug, Clone, Copy)]
pub struct Reduced {
    pub v0: f64,
    pub kappa0: f64,
    pub m_over_gr: f64,
}

impl Reduced {
    pub fn new(p: &Params) -> Self {
        Reduced { v0: p.v0, kappa0: p.kappa0(), m_over_gr: p.torque_m / p.gamma_r }
    }

    /// (Ṙ, α̇) at (R, α).
    #[inline]
    pub fn velocity(&self, r: f64, alpha: f64) -> (f64, f64) {
        // eq. (10): Ṙ = v0 cos α;  eq. (11): α̇ = (κ0 R − v0/R) sin α
        (self.v0 * libm::cos(alpha), (self.kappa0 * r - self.v0 / r) * libm::sin(alpha) - self.m_over_gr)
    }
}

impl System<2> for Reduced {
    fn rhs(&self, u: &[f64; 2], du: &mut [f64; 2]) {
        let (dr, da) = self.velocity(u[0], u[1]);
        du[0] = dr;
        du[1] = da;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn overdamped_polar_components_match_eqs_eom_oo() {
        // eqs. (7)-(8): Ṙ = v0 cos(θ−φ), θ̇ = ω − v0 sin(θ−φ)/R
        let p = Params { v0: 1.7, omega: 0.8, ..Params::default() };
        let od = Overdamped::new(p);
        let (r, th, ph) = (3.1_f64, 0.7_f64, -0.4_f64);
        let u = [r * th.cos(), r * th.sin(), ph, ph.cos(), ph.sin()];
        let mut du = [0.0; 5];
        od.rhs(&u, &mut du);
        let rdot = (u[0] * du[0] + u[1] * du[1]) / r;
        let thdot = (u[0] * du[1] - u[1] * du[0]) / (r * r);
        assert!((rdot - p.v0 * (th - ph).cos()).abs() < 1e-13);
        assert!((thdot - (p.omega - p.v0 * (th - ph).sin() / r)).abs() < 1e-13);
        // eq. (11) follows: α̇ = θ̇ − φ̇ = (κ0 R − v0/R) sin α
        let red = Reduced::new(&p);
        let (_, adot) = red.velocity(r, th - ph);
        assert!((thdot - du[2] - adot).abs() < 1e-13);
    }

    #[test]
    fn initial_velocity_conventions() {
        let p = Params::default();
        let m = Inertial::new(p);
        let ic = Initial { r0: 2.0, theta0: 0.0, phi0: 0.3, init_velocity: InitVelocity::Fluid };
        let u = m.initial_state(&ic);
        assert_eq!([u[2], u[3], u[5]], [0.0, p.omega * 2.0, p.omega]);
        let u = m.initial_state(&Initial { init_velocity: InitVelocity::Rest, ..ic });
        assert_eq!([u[2], u[3], u[5]], [0.0, 0.0, 0.0]);
        let u = m.initial_state(&Initial { init_velocity: InitVelocity::Swim, ..ic });
        assert!((u[2] - p.v0 * 0.3f64.cos()).abs() < 1e-15);
    }
}
