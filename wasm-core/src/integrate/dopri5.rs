//! Dormand–Prince 5(4) with error control (Hairer, Nørsett & Wanner, "Solving ODEs I", II.4-5)
//! and its fourth-order continuous extension for dense output.

use super::{all_finite, IntegrationError};
use crate::system::System;

// The nodes c_i are not needed: every system here is autonomous.
pub(crate) const A21: f64 = 1.0 / 5.0;
pub(crate) const A31: f64 = 3.0 / 40.0;
pub(crate) const A32: f64 = 9.0 / 40.0;
pub(crate) const A41: f64 = 44.0 / 45.0;
pub(crate) const A42: f64 = -56.0 / 15.0;
pub(crate) const A43: f64 = 32.0 / 9.0;
pub(crate) const A51: f64 = 19372.0 / 6561.0;
pub(crate) const A52: f64 = -25360.0 / 2187.0;
pub(crate) const A53: f64 = 64448.0 / 6561.0;
pub(crate) const A54: f64 = -212.0 / 729.0;
pub(crate) const A61: f64 = 9017.0 / 3168.0;
pub(crate) const A62: f64 = -355.0 / 33.0;
pub(crate) const A63: f64 = 46732.0 / 5247.0;
pub(crate) const A64: f64 = 49.0 / 176.0;
pub(crate) const A65: f64 = -5103.0 / 18656.0;
pub(crate) const A71: f64 = 35.0 / 384.0;
pub(crate) const A73: f64 = 500.0 / 1113.0;
pub(crate) const A74: f64 = 125.0 / 192.0;
pub(crate) const A75: f64 = -2187.0 / 6784.0;
pub(crate) const A76: f64 = 11.0 / 84.0;
// b5 − b4: the embedded error estimate
pub(crate) const E1: f64 = 71.0 / 57600.0;
pub(crate) const E3: f64 = -71.0 / 16695.0;
pub(crate) const E4: f64 = 71.0 / 1920.0;
pub(crate) const E5: f64 = -17253.0 / 339200.0;
pub(crate) const E6: f64 = 22.0 / 525.0;
pub(crate) const E7: f64 = -1.0 / 40.0;
// dense output (continuous extension of order 4)
pub(crate) const D1: f64 = -12715105075.0 / 11282082432.0;
pub(crate) const D3: f64 = 87487479700.0 / 32700410799.0;
pub(crate) const D4: f64 = -10690763975.0 / 1880347072.0;
pub(crate) const D5: f64 = 701980252875.0 / 199316789632.0;
pub(crate) const D6: f64 = -1453857185.0 / 822651844.0;
pub(crate) const D7: f64 = 69997945.0 / 29380423.0;

/// Relative and absolute tolerance of the local error, per component.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerances {
    pub rtol: f64,
    pub atol: f64,
}

impl Default for Tolerances {
    fn default() -> Self {
        Tolerances { rtol: 1e-9, atol: 1e-11 }
    }
}

/// Counters of the work done.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Stats {
    pub accepted: u64,
    pub rejected: u64,
    pub rhs_evals: u64,
}

/// An adaptive Dormand–Prince integrator that the caller drives step by step.
#[derive(Debug, Clone)]
pub struct Dopri5<const N: usize> {
    pub t: f64,
    pub y: [f64; N],
    pub tol: Tolerances,
    pub h: f64,
    pub h_max: f64,
    pub stats: Stats,
    t_old: f64,
    h_old: f64,
    k1: [f64; N],
    fsal_ready: bool,
    dense: [[f64; N]; 5],
}

impl<const N: usize> Dopri5<N> {
    pub fn new(t0: f64, y0: [f64; N], tol: Tolerances) -> Self {
        Dopri5 {
            t: t0,
            y: y0,
            tol,
            h: 0.0,
            h_max: f64::INFINITY,
            stats: Stats::default(),
            t_old: t0,
            h_old: 0.0,
            k1: [0.0; N],
            fsal_ready: false,
            dense: [[0.0; N]; 5],
        }
    }

    /// Start of the last accepted step: `interpolate` is valid on [t_prev, t].
    pub fn t_prev(&self) -> f64 {
        self.t_old
    }

    fn ensure_k1<S: System<N>>(&mut self, sys: &S) {
        if !self.fsal_ready {
            sys.rhs(&self.y, &mut self.k1);
            self.stats.rhs_evals += 1;
            self.fsal_ready = true;
        }
    }

    fn initial_step(&self) -> f64 {
        // Hairer's simple first guess: h = 0.01 ‖y‖/‖f‖ on the tolerance scale.
        let (mut d0, mut d1) = (0.0, 0.0);
        for i in 0..N {
            let sk = self.tol.atol + self.tol.rtol * self.y[i].abs();
            d0 += (self.y[i] / sk).powi(2);
            d1 += (self.k1[i] / sk).powi(2);
        }
        let h = if d0 < 1e-10 || d1 < 1e-10 { 1e-6 } else { 0.01 * (d0 / d1).sqrt() };
        h.min(self.h_max)
    }

    /// The stages of one step of size h from (t, y): writes y_new and k7, returns the scaled error.
    fn attempt<S: System<N>>(&mut self, sys: &S, h: f64, y_new: &mut [f64; N], k: &mut [[f64; N]; 6]) -> f64 {
        let y = &self.y;
        let k1 = &self.k1;
        let mut tmp = [0.0; N];
        for i in 0..N {
            tmp[i] = y[i] + h * A21 * k1[i];
        }
        sys.rhs(&tmp, &mut k[0]); // k2
        for i in 0..N {
            tmp[i] = y[i] + h * (A31 * k1[i] + A32 * k[0][i]);
        }
        sys.rhs(&tmp, &mut k[1]); // k3
        for i in 0..N {
            tmp[i] = y[i] + h * (A41 * k1[i] + A42 * k[0][i] + A43 * k[1][i]);
        }
        sys.rhs(&tmp, &mut k[2]); // k4
        for i in 0..N {
            tmp[i] = y[i] + h * (A51 * k1[i] + A52 * k[0][i] + A53 * k[1][i] + A54 * k[2][i]);
        }
        sys.rhs(&tmp, &mut k[3]); // k5
        for i in 0..N {
            tmp[i] = y[i] + h * (A61 * k1[i] + A62 * k[0][i] + A63 * k[1][i] + A64 * k[2][i] + A65 * k[3][i]);
        }
        sys.rhs(&tmp, &mut k[4]); // k6
        for i in 0..N {
            y_new[i] = y[i] + h * (A71 * k1[i] + A73 * k[1][i] + A74 * k[2][i] + A75 * k[3][i] + A76 * k[4][i]);
        }
        sys.rhs(y_new, &mut k[5]); // k7 (first stage of the next step)
        self.stats.rhs_evals += 6;
        let mut err = 0.0;
        for i in 0..N {
            let e = h * (E1 * k1[i] + E3 * k[1][i] + E4 * k[2][i] + E5 * k[3][i] + E6 * k[4][i] + E7 * k[5][i]);
            let sk = self.tol.atol + self.tol.rtol * self.y[i].abs().max(y_new[i].abs());
            err += (e / sk) * (e / sk);
        }
        (err / N as f64).sqrt()
    }

    fn accept(&mut self, h: f64, y_new: [f64; N], k: &[[f64; N]; 6]) {
        let k1 = &self.k1;
        for i in 0..N {
            let dy = y_new[i] - self.y[i];
            let bspl = h * k1[i] - dy;
            self.dense[0][i] = self.y[i];
            self.dense[1][i] = dy;
            self.dense[2][i] = bspl;
            self.dense[3][i] = dy - h * k[5][i] - bspl;
            self.dense[4][i] =
                h * (D1 * k1[i] + D3 * k[1][i] + D4 * k[2][i] + D5 * k[3][i] + D6 * k[4][i] + D7 * k[5][i]);
        }
        self.t_old = self.t;
        self.h_old = h;
        self.t += h;
        self.y = y_new;
        self.k1 = k[5];
        self.stats.accepted += 1;
    }

    /// One accepted adaptive step that does not pass `t_stop`.
    pub fn step<S: System<N>>(&mut self, sys: &S, t_stop: f64) -> Result<(), IntegrationError> {
        self.ensure_k1(sys);
        if self.h <= 0.0 {
            self.h = self.initial_step();
        }
        let mut y_new = [0.0; N];
        let mut k = [[0.0; N]; 6];
        let mut rejected_once = false;
        loop {
            let remaining = t_stop - self.t;
            let mut h = self.h.min(self.h_max);
            let last = h >= remaining;
            if last {
                h = remaining;
            }
            if !(h > 1e-14 * self.t.abs().max(1.0)) {
                return Err(IntegrationError::StepSizeUnderflow { t: self.t });
            }
            let err = self.attempt(sys, h, &mut y_new, &mut k);
            if !err.is_finite() || !all_finite(&y_new) {
                // A non-finite trial: shrink hard and retry; the underflow check ends it.
                self.stats.rejected += 1;
                self.h = h * 0.1;
                rejected_once = true;
                if self.h < 1e-14 * self.t.abs().max(1.0) {
                    return Err(IntegrationError::NonFinite { t: self.t });
                }
                continue;
            }
            let mut fac = super::step_control::factor(err);
            if err <= 1.0 {
                if rejected_once {
                    fac = fac.min(1.0);
                }
                self.accept(h, y_new, &k);
                if last {
                    // keep the step size the controller wanted, not the clipped one
                    self.h = self.h.max(h * fac);
                } else {
                    self.h = h * fac;
                }
                return Ok(());
            }
            self.stats.rejected += 1;
            rejected_once = true;
            self.h = h * fac.min(1.0);
        }
    }

    /// One fixed step of size h, no error control (used to check the order of the method).
    pub fn step_fixed<S: System<N>>(&mut self, sys: &S, h: f64) {
        self.ensure_k1(sys);
        let mut y_new = [0.0; N];
        let mut k = [[0.0; N]; 6];
        self.attempt(sys, h, &mut y_new, &mut k);
        self.accept(h, y_new, &k);
    }

    /// Dense output at t in [t_prev, t], fourth order.
    pub fn interpolate(&self, t: f64) -> [f64; N] {
        if self.h_old == 0.0 {
            return self.y;
        }
        let th = (t - self.t_old) / self.h_old;
        let th1 = 1.0 - th;
        let d = &self.dense;
        let mut out = [0.0; N];
        for i in 0..N {
            out[i] = d[0][i] + th * (d[1][i] + th1 * (d[2][i] + th * (d[3][i] + th1 * d[4][i])));
        }
        out
    }
}
