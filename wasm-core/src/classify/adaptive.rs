//! The maps' default kernel: Dormand–Prince 5(4) (the coefficients of integrate/dopri5.rs) with a
//! step size per SIMD lane. LANES cells advance side by side in structure-of-arrays form; each
//! lane has its own time, step and acceptance, so a lane's arithmetic — and its result — is that
//! of the cell alone, whatever the lane count or its neighbours (native and WASM: same bits; no
//! fused multiply-add, no libm in the step: the controller uses err^(−1/4) = 1/√√err).
//!
//! Why adaptive: the convergence study (scripts/convergence.mjs, docs/physics.md "Accuracy of the
//! maps") finds that DP5 at rtol 1e-4 keeps every test map within 0.05 % of the converged one at
//! 2–7× fewer right-hand-side evaluations than RK4 at dt = 0.025, and fewer than any fixed RK4
//! step that meets the same bound.

use super::early::{Certificates, CHECK_EVERY};
use super::lanes::next_inside;
use super::lanes::{carried, rhs, Block, C, LANES, NC, S, VX, VY, W, X, Y};
use super::{CellResult, ClassifySettings, Outcome};
use crate::integrate::step_control::factor;
use crate::models::InertialCoeffs;
use crate::params::Params;

// the Dormand–Prince 5(4) tableau, as the trajectories' integrator has it
use crate::integrate::dopri5::{
    A21, A31, A32, A41, A42, A43, A51, A52, A53, A54, A61, A62, A63, A64, A65, A71, A73, A74, A75, A76, E1, E3, E4, E5,
    E6, E7,
};

/// The first trial step of every cell (the controller adapts it from there).
pub const H0: f64 = 0.05;
/// The largest step: an escaping swimmer (|Ṙ| of order 10) cannot pass the cut-off and come back
/// within one step unseen.
pub const H_MAX: f64 = 1.0;
/// The absolute tolerance is this fraction of the relative one (cos φ, sin φ and the velocities
/// pass through 0).
pub const ATOL_PER_RTOL: f64 = 1e-2;
/// A cell whose step falls below this (times max(1, t)) failed: the equations became too stiff or
/// not finite.
const H_MIN: f64 = 1e-12;
/// A cell that needs more trial steps than this failed: its equations are too stiff for an
/// explicit method (the RK4 maps bound their work by T/dt ≤ 1e9 instead).
pub const MAX_ATTEMPTS: u64 = 10_000_000;

/// The lanes in flight: state, first stage (FSAL), time, step, R² at the last accepted step,
/// accepted steps to the next certificate check, and attempted steps.
struct Lanes {
    y: Block,
    k1: Block,
    t: [f64; LANES],
    t_prev: [f64; LANES],
    h: [f64; LANES],
    cell: [usize; LANES],
    active: [bool; LANES],
    r2_prev: [f64; LANES],
    countdown: [u64; LANES],
    attempts: [u64; LANES],
}

const EMPTY: [f64; NC] = [0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0];

impl Lanes {
    fn new() -> Self {
        let mut lanes = Lanes {
            y: [[0.0; LANES]; NC],
            k1: [[0.0; LANES]; NC],
            t: [0.0; LANES],
            t_prev: [0.0; LANES],
            h: [H0; LANES],
            cell: [0; LANES],
            active: [false; LANES],
            r2_prev: [0.0; LANES],
            countdown: [CHECK_EVERY; LANES],
            attempts: [0; LANES],
        };
        for l in 0..LANES {
            lanes.set(l, &EMPTY);
        }
        lanes
    }

    /// Put state v in lane l with its first stage (an empty lane holds a benign resting state).
    fn set(&mut self, l: usize, v: &[f64; NC]) {
        for (i, &vi) in v.iter().enumerate() {
            self.y[i][l] = vi;
            self.k1[i][l] = 0.0;
        }
        self.t[l] = 0.0;
        self.h[l] = H0;
        self.countdown[l] = CHECK_EVERY;
        self.attempts[l] = 0;
    }

    fn load(&mut self, q: &InertialCoeffs, l: usize, k: usize, u: &[f64; 8], r2: f64) {
        // φ itself is not carried: cos φ and sin φ are
        let c = carried(u);
        self.set(l, &c);
        // the first stage, as `rhs` computes it for this lane
        let (ax, ay, aw) = q.accel(c[X], c[Y], c[VX], c[VY], c[W], c[C], c[S]);
        for (i, v) in [(X, c[VX]), (Y, c[VY]), (VX, ax), (VY, ay), (W, aw), (C, -c[S] * c[W]), (S, c[C] * c[W])] {
            self.k1[i][l] = v;
        }
        self.cell[l] = k;
        self.active[l] = true;
        self.r2_prev[l] = r2;
    }

    fn clear(&mut self, l: usize) {
        self.active[l] = false;
        self.set(l, &EMPTY);
    }
}

/// The stages of one trial step, kept between steps so that nothing is zeroed in the loop.
struct Stages {
    k2: Block,
    k3: Block,
    k4: Block,
    k5: Block,
    k6: Block,
    /// f(y_new): the next step's first stage
    k7: Block,
    tmp: Block,
    y_new: Block,
    err: [f64; LANES],
}

impl Stages {
    fn new() -> Self {
        let z = [[0.0; LANES]; NC];
        Stages { k2: z, k3: z, k4: z, k5: z, k6: z, k7: z, tmp: z, y_new: z, err: [0.0; LANES] }
    }
}

/// The larger of two numbers (a plain comparison: one SIMD max).
#[inline(always)]
fn larger(a: f64, b: f64) -> f64 {
    if a > b {
        a
    } else {
        b
    }
}

/// One trial step of every lane with its own h: y_new, its derivative k7 and the scaled error
/// norm per lane, into `st`.
#[inline(always)]
fn attempt(q: &InertialCoeffs, y: &Block, k1: &Block, h: &[f64; LANES], rtol: f64, st: &mut Stages) {
    let atol = rtol * ATOL_PER_RTOL;
    let Stages { k2, k3, k4, k5, k6, k7, tmp, y_new, err } = st;
    for i in 0..NC {
        for l in 0..LANES {
            tmp[i][l] = y[i][l] + h[l] * (A21 * k1[i][l]);
        }
    }
    rhs(q, tmp, k2);
    for i in 0..NC {
        for l in 0..LANES {
            tmp[i][l] = y[i][l] + h[l] * (A31 * k1[i][l] + A32 * k2[i][l]);
        }
    }
    rhs(q, tmp, k3);
    for i in 0..NC {
        for l in 0..LANES {
            tmp[i][l] = y[i][l] + h[l] * (A41 * k1[i][l] + A42 * k2[i][l] + A43 * k3[i][l]);
        }
    }
    rhs(q, tmp, k4);
    for i in 0..NC {
        for l in 0..LANES {
            tmp[i][l] = y[i][l] + h[l] * (A51 * k1[i][l] + A52 * k2[i][l] + A53 * k3[i][l] + A54 * k4[i][l]);
        }
    }
    rhs(q, tmp, k5);
    for i in 0..NC {
        for l in 0..LANES {
            tmp[i][l] =
                y[i][l] + h[l] * (A61 * k1[i][l] + A62 * k2[i][l] + A63 * k3[i][l] + A64 * k4[i][l] + A65 * k5[i][l]);
        }
    }
    rhs(q, tmp, k6);
    for i in 0..NC {
        for l in 0..LANES {
            y_new[i][l] =
                y[i][l] + h[l] * (A71 * k1[i][l] + A73 * k3[i][l] + A74 * k4[i][l] + A75 * k5[i][l] + A76 * k6[i][l]);
        }
    }
    rhs(q, y_new, k7);
    *err = [0.0; LANES];
    for i in 0..NC {
        for l in 0..LANES {
            let e =
                h[l] * (E1 * k1[i][l] + E3 * k3[i][l] + E4 * k4[i][l] + E5 * k5[i][l] + E6 * k6[i][l] + E7 * k7[i][l]);
            let sk = atol + rtol * larger(y[i][l].abs(), y_new[i][l].abs());
            let r = e / sk;
            err[l] += r * r;
        }
    }
    for e in err.iter_mut() {
        *e = (*e / NC as f64).sqrt();
    }
}

/// Classify the cells `next_cell()` hands out with per-lane adaptive DP5 (the contract of
/// `batch::run_cells`).
#[inline(always)]
pub(super) fn run_cells(
    p: &Params,
    settings: &ClassifySettings,
    cert: &Certificates,
    mut next_cell: impl FnMut() -> Option<usize>,
    initial: impl Fn(usize) -> [f64; 8],
    mut keep_going: impl FnMut(u64) -> bool,
    mut done: impl FnMut(usize, CellResult),
) {
    let q = InertialCoeffs::new(p);
    let (t_end, rtol) = (settings.t_end, settings.rtol);
    let rc2 = settings.cutoff * settings.cutoff;
    let checking = cert.any();
    let mut lanes = Lanes::new();
    let mut st = Stages::new();
    let mut feeding = true;
    let mut steps_total = 0u64;
    for l in 0..LANES {
        refill(&mut lanes, &q, l, feeding, settings, &mut next_cell, &initial, &mut done);
    }
    while lanes.active.iter().any(|&a| a) {
        // every lane's step, the last one clipped to end exactly at T
        let mut h = [0.0; LANES];
        let mut last = [false; LANES];
        for l in 0..LANES {
            let remaining = t_end - lanes.t[l];
            h[l] = lanes.h[l].min(H_MAX);
            last[l] = h[l] >= remaining;
            if last[l] {
                h[l] = remaining;
            }
        }
        attempt(&q, &lanes.y, &lanes.k1, &h, rtol, &mut st);
        let (y_new, k7, err) = (&st.y_new, &st.k7, &st.err);
        // acceptance and the next step, lane by lane but branch-free (the common path)
        let mut ok = [false; LANES];
        let mut event = false;
        let mut fac = [0.0; LANES];
        for l in 0..LANES {
            fac[l] = factor(err[l]);
        }
        for l in 0..LANES {
            ok[l] = err[l] <= 1.0;
            let fac = fac[l];
            let t_prev = lanes.t[l];
            lanes.t_prev[l] = t_prev;
            lanes.t[l] = if !ok[l] {
                t_prev
            } else if last[l] {
                t_end
            } else {
                t_prev + h[l]
            };
            lanes.h[l] = if !ok[l] {
                h[l] * fac.min(1.0)
            } else {
                // an accepted last step ends the cell at T (the lane's next cell starts from H0),
                // so only a step that was not the last has a successor
                h[l] * fac
            };
            lanes.attempts[l] += 1;
        }
        for i in 0..NC {
            for l in 0..LANES {
                lanes.y[i][l] = if ok[l] { y_new[i][l] } else { lanes.y[i][l] };
                lanes.k1[i][l] = if ok[l] { k7[i][l] } else { lanes.k1[i][l] };
            }
        }
        let mut r2 = [0.0; LANES];
        for l in 0..LANES {
            r2[l] = lanes.y[X][l] * lanes.y[X][l] + lanes.y[Y][l] * lanes.y[Y][l];
            if checking && ok[l] && lanes.active[l] {
                lanes.countdown[l] -= 1;
            }
            // past the cut-off (or NaN), at T, a certificate check due, or a failing step size
            event |= lanes.active[l]
                && (!(r2[l] <= rc2)
                    || (ok[l] && (lanes.t[l] >= t_end || (checking && lanes.countdown[l] == 0)))
                    || (!ok[l] && !(lanes.h[l] > H_MIN * lanes.t[l].max(1.0)))
                    || lanes.attempts[l] >= MAX_ATTEMPTS);
        }
        if !event {
            for l in 0..LANES {
                if ok[l] {
                    lanes.r2_prev[l] = r2[l];
                }
            }
            continue;
        }
        for l in 0..LANES {
            if !lanes.active[l] {
                continue;
            }
            let t = lanes.t[l];
            let result = if lanes.attempts[l] >= MAX_ATTEMPTS {
                Some(CellResult { outcome: Outcome::Failed, value: t, r_final: 0.0, steps: lanes.attempts[l] })
            } else if ok[l] {
                accepted(&mut lanes, l, r2[l], rc2, settings, checking, cert)
            } else {
                (!(lanes.h[l] > H_MIN * t.max(1.0))).then_some(CellResult {
                    outcome: Outcome::Failed,
                    value: t,
                    r_final: 0.0,
                    steps: lanes.attempts[l],
                })
            };
            if let Some(r) = result {
                done(lanes.cell[l], r);
                steps_total += r.steps;
                feeding = feeding && keep_going(steps_total);
                refill(&mut lanes, &q, l, feeding, settings, &mut next_cell, &initial, &mut done);
            }
        }
    }
}

/// Fill lane l with the next cell while `feeding` (a cell starting beyond the cut-off is decided
/// at once); with no cell left the lane stays empty.
#[inline(always)]
#[allow(clippy::too_many_arguments)] // the kernel's closures, kept generic so they inline
fn refill(
    lanes: &mut Lanes,
    q: &InertialCoeffs,
    l: usize,
    feeding: bool,
    settings: &ClassifySettings,
    next_cell: &mut impl FnMut() -> Option<usize>,
    initial: &impl Fn(usize) -> [f64; 8],
    done: &mut impl FnMut(usize, CellResult),
) {
    lanes.clear(l);
    if !feeding {
        return;
    }
    if let Some((k, u, r2)) = next_inside(settings, next_cell, initial, done) {
        lanes.load(q, l, k, &u, r2);
    }
}

/// The decision rules after an accepted step of lane l from t_prev to t (the rules of
/// `super::decide`, in time rather than steps): past the cut-off, escaped at the crossing
/// interpolated linearly in R; at T, confined; else the certificates when a check is due.
#[inline(always)]
fn accepted(
    lanes: &mut Lanes,
    l: usize,
    r2: f64,
    rc2: f64,
    settings: &ClassifySettings,
    checking: bool,
    cert: &Certificates,
) -> Option<CellResult> {
    let (x, y) = (lanes.y[X][l], lanes.y[Y][l]);
    let (t_prev, t) = (lanes.t_prev[l], lanes.t[l]);
    let steps = lanes.attempts[l];
    if !(r2 <= rc2) {
        let finite = r2.is_finite() && (0..NC).all(|i| lanes.y[i][l].is_finite());
        return Some(if finite {
            let (r_prev, r) = (lanes.r2_prev[l].sqrt(), r2.sqrt());
            let t_esc = t_prev + (t - t_prev) * (settings.cutoff - r_prev) / (r - r_prev);
            CellResult { outcome: Outcome::Escaped, value: t_esc, r_final: r, steps }
        } else {
            CellResult { outcome: Outcome::Failed, value: t, r_final: 0.0, steps }
        });
    }
    lanes.r2_prev[l] = r2;
    if t >= settings.t_end {
        let r = r2.sqrt();
        return Some(CellResult { outcome: Outcome::Confined, value: r, r_final: r, steps });
    }
    if checking && lanes.countdown[l] == 0 {
        lanes.countdown[l] = cert.next_check_in(r2);
        let u = [x, y, lanes.y[VX][l], lanes.y[VY][l], lanes.y[W][l], lanes.y[C][l], lanes.y[S][l]];
        return cert.certify(u, t, r2, settings).map(|r| CellResult { steps: steps + r.steps, ..r });
    }
    None
}
