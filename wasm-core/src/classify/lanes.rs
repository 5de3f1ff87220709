//! The SIMD layout the two map kernels share: LANES cells side by side in structure-of-arrays
//! form, seven components each (φ itself is not carried: nothing depends on it but cos φ and
//! sin φ), and eqs. (1)–(2) evaluated lane by lane through the scalar functions of models.rs, so
//! that a lane's arithmetic is the scalar path's, in the same order and without fused
//! multiply-adds: the same bits natively and in WASM.
//!
//! The fixed-step kernel (batch.rs) carries the relative velocity u = v − v0 n̂ − ω × R of
//! `models::Relative` in components 2 and 3 and steps with ETDRK4; the adaptive kernel
//! (adaptive.rs) carries the rest-frame velocity and steps with DP5.
// the loops run over the lanes and index several arrays at once: written for the vectoriser
#![allow(clippy::needless_range_loop)]

use super::decide::starts_beyond;
use super::{CellResult, ClassifySettings};
use crate::integrate::EtdCoeffs;
use crate::models::{ix, InertialCoeffs, Relative};

/// Cells per batch: four fill AVX2's 256-bit registers natively; in WASM, whose simd128 holds two
/// f64, two lanes measured fastest (npm run bench). The lane count changes no bit.
#[cfg(not(target_arch = "wasm32"))]
pub const LANES: usize = 4;
#[cfg(target_arch = "wasm32")]
pub const LANES: usize = 2;

/// Where component `i` of the 8-component state (models::ix) sits in the batched one, which
/// carries every component but φ itself (`ix::PHI`).
const fn carried_index(i: usize) -> usize {
    assert!(i != ix::PHI, "φ is not carried");
    if i > ix::PHI {
        i - 1
    } else {
        i
    }
}

// component indices of the batched state: x, y, the velocity (rest-frame or relative), φ̇, cos φ,
// sin φ, in the order of models::ix
pub const X: usize = carried_index(ix::X);
pub const Y: usize = carried_index(ix::Y);
pub const VX: usize = carried_index(ix::VX);
pub const VY: usize = carried_index(ix::VY);
pub const W: usize = carried_index(ix::W);
pub const C: usize = carried_index(ix::C);
pub const S: usize = carried_index(ix::S);
pub const NC: usize = 7;

pub type Block = [[f64; LANES]; NC];

/// The 7 carried components of an 8-component state [x, y, vx, vy, φ, φ̇, cos φ, sin φ].
#[inline(always)]
pub fn carried(u: &[f64; 8]) -> [f64; NC] {
    [u[ix::X], u[ix::Y], u[ix::VX], u[ix::VY], u[ix::W], u[ix::C], u[ix::S]]
}

/// Lane l of a block as an 8-component state (φ, not carried, set to 0).
#[inline(always)]
pub fn lane(y: &Block, l: usize) -> [f64; 8] {
    let mut u = [0.0; 8];
    for (i, slot) in [(ix::X, X), (ix::Y, Y), (ix::VX, VX), (ix::VY, VY), (ix::W, W), (ix::C, C), (ix::S, S)] {
        u[i] = y[slot][l];
    }
    u
}

/// A resting, finite state for an empty lane.
pub const EMPTY: [f64; NC] = [0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0];

/// eqs. (1)–(2) in rest-frame variables, lane by lane, through `InertialCoeffs::accel` (the
/// adaptive kernel's right-hand side).
#[inline(always)]
pub fn rhs(q: &InertialCoeffs, u: &Block, du: &mut Block) {
    for l in 0..LANES {
        let (x, y, vx, vy, w, c, s) = (u[X][l], u[Y][l], u[VX][l], u[VY][l], u[W][l], u[C][l], u[S][l]);
        let (ax, ay, aw) = q.accel(x, y, vx, vy, w, c, s);
        du[X][l] = vx;
        du[Y][l] = vy;
        du[VX][l] = ax;
        du[VY][l] = ay;
        du[W][l] = aw;
        du[C][l] = -s * w;
        du[S][l] = c * w;
    }
}

/// The nonlinear part N of eqs. (1)–(2) in relative variables, lane by lane, through
/// `Relative::forcing`.
#[inline(always)]
pub fn forcing(q: &Relative, u: &Block, du: &mut Block) {
    for l in 0..LANES {
        let f = q.forcing(u[X][l], u[Y][l], u[VX][l], u[VY][l], u[W][l], u[C][l], u[S][l]);
        for i in 0..NC {
            du[i][l] = f[i];
        }
    }
}

/// The constants of one ETDRK4 step of size h: those of u (rate γ/m) and of φ̇ (rate γ_R/J).
#[derive(Debug, Clone, Copy)]
pub struct Etd {
    pub h: f64,
    pub u: EtdCoeffs,
    pub w: EtdCoeffs,
}

impl Etd {
    pub fn new(q: &Relative, h: f64) -> Self {
        let (g, b) = q.c.rates();
        Etd { h, u: EtdCoeffs::new(g, h), w: EtdCoeffs::new(b, h) }
    }
}

/// One ETDRK4 coefficient set per lane, structure of arrays (integrate::EtdCoeffs, the block's
/// entries for the slow partner included).
#[derive(Debug, Clone, Copy, Default)]
pub struct CoeffLanes {
    half: [f64; LANES],
    q: [f64; LANES],
    whole: [f64; LANES],
    w1: [f64; LANES],
    w23: [f64; LANES],
    w4: [f64; LANES],
    qq: [f64; LANES],
    p: [f64; LANES],
    v1: [f64; LANES],
    v23: [f64; LANES],
    v4: [f64; LANES],
}

impl CoeffLanes {
    fn set(&mut self, l: usize, c: &EtdCoeffs) {
        (self.half[l], self.q[l], self.whole[l]) = (c.half, c.q, c.whole);
        (self.w1[l], self.w23[l], self.w4[l]) = (c.w1, c.w23, c.w4);
        (self.qq[l], self.p[l]) = (c.qq, c.p);
        (self.v1[l], self.v23[l], self.v4[l]) = (c.v1, c.v23, c.v4);
    }
}

/// Each lane's step h and RK4 fractions h/2, h/3, h/6, computed as `integrate::etdrk4_step`
/// computes them; and, for ETDRK4, each lane's coefficients of u and φ̇. In the common case every
/// lane holds the same numbers; a cell whose start spins faster takes its own step
/// (step_limit::start_rate).
#[derive(Debug, Clone, Copy, Default)]
pub struct StepLanes {
    pub h: [f64; LANES],
    h2: [f64; LANES],
    h3: [f64; LANES],
    h6: [f64; LANES],
    u: CoeffLanes,
    w: CoeffLanes,
}

impl StepLanes {
    /// Lane l steps h (a classical RK4 lane: no coefficients).
    pub fn set(&mut self, l: usize, h: f64) {
        (self.h[l], self.h2[l], self.h3[l], self.h6[l]) = (h, 0.5 * h, h / 3.0, h / 6.0);
    }

    /// Lane l steps ETDRK4 with `e`.
    pub fn set_etd(&mut self, l: usize, e: &Etd) {
        self.set(l, e.h);
        self.u.set(l, &e.u);
        self.w.set(l, &e.w);
    }
}

/// The components without a linear part, stepped with RK4's stages and weights.
const PLAIN: [usize; 2] = [C, S];
/// The block's pairs: the position integrates the relative velocity (models::Relative::pairs).
const PAIRS: [(usize, usize); 2] = [(X, VX), (Y, VY)];

/// One ETDRK4 step of every lane: `integrate::etdrk4_step` on `Relative`, component by
/// component in the same order (tested bit for bit), then the heading projected. long: the four
/// stages written out in one function, so that the vectoriser keeps a block in registers.
#[inline(always)]
pub fn etdrk4(q: &Relative, e: &StepLanes, y: &mut Block) {
    let lin = [(VX, &e.u), (VY, &e.u), (W, &e.w)];
    let c = &e.u;
    let mut n1 = [[0.0; LANES]; NC];
    let mut k = [[0.0; LANES]; NC];
    let mut a = [[0.0; LANES]; NC];
    let mut tmp = [[0.0; LANES]; NC];
    let mut acc = [[0.0; LANES]; NC];
    forcing(q, y, &mut n1);
    for (i, f) in PAIRS {
        for l in 0..LANES {
            acc[i][l] = y[i][l] + c.p[l] * y[f][l] + e.h6[l] * n1[i][l] + c.v1[l] * n1[f][l];
            a[i][l] = y[i][l] + c.q[l] * y[f][l] + e.h2[l] * n1[i][l] + c.qq[l] * n1[f][l];
        }
    }
    for i in PLAIN {
        for l in 0..LANES {
            acc[i][l] = y[i][l] + e.h6[l] * n1[i][l];
            a[i][l] = y[i][l] + e.h2[l] * n1[i][l];
        }
    }
    for (i, c) in lin {
        for l in 0..LANES {
            acc[i][l] = c.whole[l] * y[i][l] + c.w1[l] * n1[i][l];
            a[i][l] = c.half[l] * y[i][l] + c.q[l] * n1[i][l];
        }
    }
    forcing(q, &a, &mut k);
    for (i, f) in PAIRS {
        for l in 0..LANES {
            acc[i][l] += e.h3[l] * k[i][l] + c.v23[l] * k[f][l];
            tmp[i][l] = y[i][l] + c.q[l] * y[f][l] + e.h2[l] * k[i][l] + c.qq[l] * k[f][l];
        }
    }
    for i in PLAIN {
        for l in 0..LANES {
            acc[i][l] += e.h3[l] * k[i][l];
            tmp[i][l] = y[i][l] + e.h2[l] * k[i][l];
        }
    }
    for (i, c) in lin {
        for l in 0..LANES {
            acc[i][l] += c.w23[l] * k[i][l];
            tmp[i][l] = c.half[l] * y[i][l] + c.q[l] * k[i][l];
        }
    }
    forcing(q, &tmp, &mut k);
    for (i, f) in PAIRS {
        for l in 0..LANES {
            acc[i][l] += e.h3[l] * k[i][l] + c.v23[l] * k[f][l];
            tmp[i][l] = a[i][l]
                + c.q[l] * a[f][l]
                + e.h2[l] * (2.0 * k[i][l] - n1[i][l])
                + c.qq[l] * (2.0 * k[f][l] - n1[f][l]);
        }
    }
    for i in PLAIN {
        for l in 0..LANES {
            acc[i][l] += e.h3[l] * k[i][l];
            tmp[i][l] = y[i][l] + e.h[l] * k[i][l];
        }
    }
    for (i, c) in lin {
        for l in 0..LANES {
            acc[i][l] += c.w23[l] * k[i][l];
            tmp[i][l] = c.half[l] * a[i][l] + c.q[l] * (2.0 * k[i][l] - n1[i][l]);
        }
    }
    forcing(q, &tmp, &mut k);
    for (i, f) in PAIRS {
        for l in 0..LANES {
            y[i][l] = acc[i][l] + e.h6[l] * k[i][l] + c.v4[l] * k[f][l];
        }
    }
    for i in PLAIN {
        for l in 0..LANES {
            y[i][l] = acc[i][l] + e.h6[l] * k[i][l];
        }
    }
    for (i, c) in lin {
        for l in 0..LANES {
            y[i][l] = acc[i][l] + c.w4[l] * k[i][l];
        }
    }
    project(q, y);
}

/// One classical RK4 step of every lane on eqs. (1)–(2) in rest-frame variables (`rhs`), then
/// the heading projected: `integrate::etdrk4_step` on `Inertial` (whose rates are 0, so its
/// formulas are RK4's) followed by `Inertial::project`, component by component.
#[inline(always)]
pub fn rk4(q: &InertialCoeffs, e: &StepLanes, y: &mut Block) {
    let mut k = [[0.0; LANES]; NC];
    let mut tmp = [[0.0; LANES]; NC];
    let mut acc = [[0.0; LANES]; NC];
    rhs(q, y, &mut k);
    for i in 0..NC {
        for l in 0..LANES {
            acc[i][l] = y[i][l] + e.h6[l] * k[i][l];
            tmp[i][l] = y[i][l] + e.h2[l] * k[i][l];
        }
    }
    rhs(q, &tmp, &mut k);
    for i in 0..NC {
        for l in 0..LANES {
            acc[i][l] += e.h3[l] * k[i][l];
            tmp[i][l] = y[i][l] + e.h2[l] * k[i][l];
        }
    }
    rhs(q, &tmp, &mut k);
    for i in 0..NC {
        for l in 0..LANES {
            acc[i][l] += e.h3[l] * k[i][l];
            tmp[i][l] = y[i][l] + e.h[l] * k[i][l];
        }
    }
    rhs(q, &tmp, &mut k);
    for i in 0..NC {
        for l in 0..LANES {
            y[i][l] = acc[i][l] + e.h6[l] * k[i][l];
        }
    }
    for l in 0..LANES {
        let norm = (y[C][l] * y[C][l] + y[S][l] * y[S][l]).sqrt();
        y[C][l] /= norm;
        y[S][l] /= norm;
    }
}

/// `Relative::resync` lane by lane: cos φ, sin φ back on the unit circle, u moved so that v is
/// unchanged (the projection of `integrate::etdrk4_step`'s runs onto c² + s² = 1).
#[inline(always)]
pub fn project(q: &Relative, y: &mut Block) {
    for l in 0..LANES {
        let (c, s) = (y[C][l], y[S][l]);
        let norm = (c * c + s * s).sqrt();
        y[C][l] = c / norm;
        y[S][l] = s / norm;
        y[VX][l] += q.v0 * (c - y[C][l]);
        y[VY][l] += q.v0 * (s - y[S][l]);
    }
}

/// The next cell `next_cell()` hands out that starts inside the cut-off, with its state and R²;
/// a cell that starts beyond it is decided at once (both kernels refill their lanes with this).
#[inline(always)]
pub(super) fn next_inside(
    settings: &ClassifySettings,
    next_cell: &mut impl FnMut() -> Option<usize>,
    initial: &impl Fn(usize) -> [f64; 8],
    done: &mut impl FnMut(usize, CellResult),
) -> Option<(usize, [f64; 8], f64)> {
    while let Some(k) = next_cell() {
        let u = initial(k);
        let r2 = u[0] * u[0] + u[1] * u[1];
        match starts_beyond(r2, settings) {
            Some(r) => done(k, r),
            None => return Some((k, u, r2)),
        }
    }
    None
}
