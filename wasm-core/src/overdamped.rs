//! Analysis of the overdamped model (the section on overdamped dynamics and Appendix, Fig. 7).

use crate::integrate::{Dopri5, IntegrationError, Tolerances};
use crate::models::Reduced;
use crate::params::{FieldError, Initial, Params};
use crate::schema::overdamped as ranges;
use serde::Serialize;
use std::f64::consts::{FRAC_PI_2, PI};

/// The fixed point radius R* = √(v0/κ0), where κ0 > 0 (μ̃ > 0) and v0 > 0 (κ0 ≤ 0 gives an
/// infinite or NaN root: no fixed point), and None where it overflows.
pub fn r_star(p: &Params) -> Option<f64> {
    Some((p.v0 / p.kappa0()).sqrt()).filter(|r| p.v0 > 0.0 && r.is_finite())
}

/// Frequency of small oscillations about (R*, ±π/2): √(2κ0 v0) (the paper's √(2κ0) has v0 = 1).
/// None without a fixed point (κ0 ≤ 0 or v0 = 0 give a root of zero or NaN) or where it
/// overflows.
pub fn linear_frequency(p: &Params) -> Option<f64> {
    Some((2.0 * p.kappa0() * p.v0).sqrt()).filter(|w| w.is_finite() && *w > 0.0)
}

/// The invariant of eq. (12): R sin α · exp(−κ0 R²/(2v0)) is constant along orbits
/// (valid for M = 0).
pub fn invariant(p: &Params, r: f64, alpha: f64) -> f64 {
    r * libm::sin(alpha) * libm::exp(-p.kappa0() * r * r / (2.0 * p.v0))
}

/// The linear theory's epicycle amplitude δR̃max = √(v0 δα0²/(2κ0) + δR0²).
pub fn epicycle_amplitude(p: &Params, d_r0: f64, d_alpha0: f64) -> f64 {
    (p.v0 * d_alpha0 * d_alpha0 / (2.0 * p.kappa0()) + d_r0 * d_r0).sqrt()
}

/// The overdamped summary for a parameter set and an initial condition.
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    pub kappa0: f64,
    pub r_star: Option<f64>,
    pub linear_frequency: Option<f64>,
    /// α_int = θ_int − φ_int, wrapped to (−π, π]
    pub alpha_int: f64,
    /// the invariant's value at the initial condition (None when M ≠ 0: it is not conserved)
    pub invariant: Option<f64>,
    /// δR̃max about (R*, ±π/2), the sign chosen by the sign of sin α_int
    pub epicycle_amplitude: Option<f64>,
}

fn wrap(a: f64) -> f64 {
    libm::atan2(libm::sin(a), libm::cos(a))
}

pub fn summary(p: &Params, ic: &Initial) -> Result<Summary, FieldError> {
    p.validate()?;
    ic.validate()?;
    let alpha = wrap(ic.theta0 - ic.phi0);
    let rs = r_star(p);
    let amp = rs
        .map(|rs| {
            let a_star = if alpha >= 0.0 { FRAC_PI_2 } else { -FRAC_PI_2 };
            epicycle_amplitude(p, ic.r0 - rs, alpha - a_star)
        })
        .filter(|a| a.is_finite());
    Ok(Summary {
        kappa0: p.kappa0(),
        r_star: rs,
        linear_frequency: linear_frequency(p),
        alpha_int: alpha,
        invariant: (p.torque_m == 0.0 && p.v0 > 0.0).then(|| invariant(p, ic.r0, alpha)).filter(|v| v.is_finite()),
        epicycle_amplitude: amp,
    })
}

/// Fig. 7's comparison of the linear theory with the numerics at one initial deviation.
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LinearAccuracy {
    /// δR̃max of the linear theory
    pub linear: f64,
    /// max_t |R(t) − R*| of the full overdamped model
    pub numerical: f64,
    /// Δ_R = δR̃max / max_t |R(t) − R*| (the paper's ratio)
    pub ratio: f64,
    /// |Δ_R − 1|: the relative deviation drawn at 5 % in Fig. 7
    pub deviation: f64,
    /// the integration stopped before the last period: `numerical` is then a maximum over part
    /// of the run only, and the cell is a failure, never a result
    #[cfg_attr(feature = "ts", ts(type = "string | null"))]
    pub failure: Option<IntegrationError>,
}

/// The error of an analysis that needs the fixed point R* = √(v0/κ0) (below eq. 12).
fn no_fixed_point(p: &Params) -> FieldError {
    FieldError::number("mu", p.mu, "needs mu > 0, v0 > 0 (a fixed point R* exists)")
}

/// How `linear_accuracy` integrates (the CLI prints it as the run's `integration`): adaptive
/// DP5 at these tolerances, its step at most 1/`steps_per_period` of a linear period.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct AccuracyIntegration {
    pub method: &'static str,
    pub rtol: f64,
    pub atol: f64,
    pub steps_per_period: f64,
}

pub const ACCURACY_INTEGRATION: AccuracyIntegration =
    AccuracyIntegration { method: "dopri5", rtol: 1e-12, atol: 1e-13, steps_per_period: 50.0 };

/// Δ_R for a start at (R* + δR0, π/2 + δα0): integrate the reduced system for `periods` linear
/// periods with tight tolerance and take the largest radial excursion. Needs M = 0 and κ0 > 0.
pub fn linear_accuracy(p: &Params, d_r0: f64, d_alpha0: f64, periods: f64) -> Result<LinearAccuracy, FieldError> {
    p.validate()?;
    let rs = r_star(p).ok_or_else(|| no_fixed_point(p))?;
    ranges::D_R0.check_above(d_r0, -rs)?;
    ranges::D_ALPHA0.check(d_alpha0)?;
    ranges::PERIODS.check(periods)?;
    let sys = Reduced::new(p);
    let period = 2.0 * PI / linear_frequency(p).unwrap_or(1.0);
    let t_end = periods * period;
    let how = ACCURACY_INTEGRATION;
    let mut d = Dopri5::new(0.0, [rs + d_r0, FRAC_PI_2 + d_alpha0], Tolerances { rtol: how.rtol, atol: how.atol });
    d.h_max = period / how.steps_per_period;
    let mut max_dev = d_r0.abs();
    let mut failure = None;
    while d.t < t_end {
        if let Err(e) = d.step(&sys, t_end) {
            failure = Some(e);
            break;
        }
        max_dev = max_dev.max(step_excursion(&d, rs));
    }
    let linear = epicycle_amplitude(p, d_r0, d_alpha0);
    let ratio = if max_dev > 0.0 { linear / max_dev } else { 1.0 };
    Ok(LinearAccuracy { linear, numerical: max_dev, ratio, deviation: (ratio - 1.0).abs(), failure })
}

/// The largest |R − R*| within the last step of `d`: the excursion is extremal where
/// Ṙ = v0 cos α = 0, so the step's dense output is sampled at 17 points and an interior extremum
/// is then located by golden-section search on the interpolant, to its own accuracy rather than
/// to the sampling's (which would depend on the step the controller chose).
fn step_excursion(d: &Dopri5<2>, rs: f64) -> f64 {
    const SAMPLES: usize = 16;
    let (t0, t1) = (d.t_prev(), d.t);
    let at = |t: f64| (d.interpolate(t)[0] - rs).abs();
    let times: Vec<f64> = (0..=SAMPLES).map(|k| t0 + (t1 - t0) * k as f64 / SAMPLES as f64).collect();
    let (k, best) =
        times.iter().map(|&t| at(t)).enumerate().fold((0, f64::MIN), |b, (k, v)| if v > b.1 { (k, v) } else { b });
    if k == 0 || k == SAMPLES {
        return best;
    }
    let (mut a, mut b) = (times[k - 1], times[k + 1]);
    let g = (5f64.sqrt() - 1.0) / 2.0;
    for _ in 0..60 {
        let (c, e) = (b - g * (b - a), a + g * (b - a));
        if at(c) >= at(e) {
            b = e;
        } else {
            a = c;
        }
    }
    best.max(at(0.5 * (a + b)))
}

/// The code of a Fig. 7 cell with a result; a failed one has `Outcome::Failed`'s code, 2, as in
/// the phase diagrams.
pub const CELL_OK: u8 = 0;

/// A block of the Fig. 7 map: per cell a code (`CELL_OK`, or `Outcome::Failed as u8` for a failed
/// integration) and a value (|Δ_R − 1|, or the time of the failure).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct AccuracyTile {
    pub codes: Vec<u8>,
    pub values: Vec<f64>,
    /// the cell centres of the block's columns in δR0/R*, and of its rows in δα0/π
    pub xs: Vec<f64>,
    pub ys: Vec<f64>,
}

/// The centre of cell i of n over [lo, hi]: lo + (hi − lo)(i + ½)/n (Fig. 7's grid).
pub fn cell_centre(lo: f64, hi: f64, n: usize, i: usize) -> f64 {
    lo + (hi - lo) * (i as f64 + 0.5) / n as f64
}

/// The overdamped phase portrait of Fig. 2 around an initial condition, with everything the view
/// draws besides the grid: the extent, the fixed point and the invariant's values.
#[derive(Debug, Clone, PartialEq)]
pub struct Portrait {
    /// [I, Ṙ, α̇] per cell, row-major, row 0 = smallest R (see `portrait_grid`)
    pub grid: Vec<f64>,
    /// R ∈ (0, r_max), α ∈ (−π, π): r_max = max(2.6 R*, 1.25 R_int, 1)
    pub r_max: f64,
    /// R of each row's centre and α of each column's centre
    pub r_centres: Vec<f64>,
    pub alpha_centres: Vec<f64>,
    /// the fixed point (R*, ±π/2), if there is one
    pub r_star: Option<f64>,
    /// I at the fixed point, R* e^(−1/2): the largest |I| of the closed orbits
    pub fixed_point_invariant: Option<f64>,
    /// I at the initial condition (its orbit is drawn bold); None when M ≠ 0 (I is not conserved)
    pub level: Option<f64>,
}

/// The portrait of Fig. 2 on an nr × na grid, sized to show R* and the initial condition.
pub fn portrait(p: &Params, ic: &Initial, nr: usize, na: usize) -> Result<Portrait, FieldError> {
    let s = summary(p, ic)?;
    let r_max = (2.6 * s.r_star.unwrap_or(0.0)).max(1.25 * ic.r0).max(1.0);
    let grid = portrait_grid(p, r_max, -PI, PI, nr, na)?;
    Ok(Portrait {
        grid,
        r_max,
        r_centres: (0..nr).map(|i| r_max * (i as f64 + 0.5) / nr as f64).collect(),
        alpha_centres: (0..na).map(|j| -PI + 2.0 * PI * (j as f64 + 0.5) / na as f64).collect(),
        r_star: s.r_star,
        // eq. (12) at (R*, π/2) with κ0 R*² = v0: R* · 1 · e^(−1/2)
        fixed_point_invariant: s.r_star.filter(|_| p.torque_m == 0.0).map(|rs| invariant(p, rs, FRAC_PI_2)),
        level: s.invariant,
    })
}

/// The overdamped phase portrait (Fig. 2) on a grid of the R–α plane: for each cell centre
/// (row i: R, column j: α) the invariant I(R, α) and the flow (Ṙ, α̇) of eqs. (10)-(11),
/// interleaved as [I, Ṙ, α̇] row-major, row 0 = smallest R.
pub fn portrait_grid(
    p: &Params,
    r_max: f64,
    a_min: f64,
    a_max: f64,
    nr: usize,
    na: usize,
) -> Result<Vec<f64>, FieldError> {
    p.validate()?;
    ranges::PORTRAIT_R_MAX.check(r_max)?;
    ranges::PORTRAIT_A_MIN.check(a_min)?;
    ranges::PORTRAIT_A_MAX.check_above(a_max, a_min)?;
    ranges::PORTRAIT_SIDE.named("nr").check(nr as u64)?;
    ranges::PORTRAIT_SIDE.named("na").check(na as u64)?;
    let sys = Reduced::new(p);
    let mut out = Vec::with_capacity(nr * na * 3);
    for i in 0..nr {
        let r = r_max * (i as f64 + 0.5) / nr as f64;
        for j in 0..na {
            let a = a_min + (a_max - a_min) * (j as f64 + 0.5) / na as f64;
            let inv = invariant(p, r, a);
            let (dr, da) = sys.velocity(r, a);
            // an overflowing invariant (κ0 < 0, large R) is clamped, never NaN
            out.push(if inv.is_finite() { inv } else { inv.signum() * f64::MAX });
            out.push(dr);
            out.push(da);
        }
    }
    Ok(out)
}

/// Fig. 7 on a block of the (δR0/R*, δα0/π) grid: the deviation |Δ_R − 1| per cell, row-major
/// within the block, row 0 = smallest δα0. `box` = (x_min, x_max, y_min, y_max) in those units.
pub fn accuracy_tile(
    p: &Params,
    bounds: (f64, f64, f64, f64),
    nx: usize,
    ny: usize,
    rect: (usize, usize, usize, usize),
    periods: f64,
) -> Result<AccuracyTile, FieldError> {
    let rs = r_star(p).ok_or_else(|| no_fixed_point(p))?;
    let (x0, x1, y0, y1) = bounds;
    for (field, v) in [("x_min", x0), ("x_max", x1), ("y_min", y0), ("y_max", y1)] {
        ranges::ACCURACY_BOX.named(field).check(v)?;
    }
    ranges::ACCURACY_SIDE.check(nx as u64)?;
    ranges::ACCURACY_SIDE.named("ny").check(ny as u64)?;
    let (col0, row0, cols, rows) = rect;
    if cols == 0 || rows == 0 || col0 + cols > nx || row0 + rows > ny {
        return Err(FieldError::new("rect", format!("{cols}x{rows} at ({col0},{row0})"), "a block inside the grid"));
    }
    let mut out = AccuracyTile {
        codes: Vec::with_capacity(cols * rows),
        values: Vec::with_capacity(cols * rows),
        xs: (col0..col0 + cols).map(|c| cell_centre(x0, x1, nx, c)).collect(),
        ys: (row0..row0 + rows).map(|r| cell_centre(y0, y1, ny, r)).collect(),
    };
    for row in row0..row0 + rows {
        let da = PI * cell_centre(y0, y1, ny, row);
        for col in col0..col0 + cols {
            let dr = rs * cell_centre(x0, x1, nx, col);
            let a = linear_accuracy(p, dr, da, periods)?;
            match a.failure {
                None => {
                    out.codes.push(CELL_OK);
                    out.values.push(a.deviation);
                }
                Some(e) => {
                    out.codes.push(crate::classify::Outcome::Failed as u8);
                    out.values.push(e.time());
                }
            }
        }
    }
    Ok(out)
}
