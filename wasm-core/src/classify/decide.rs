//! The decision rules of a cell, written once for the scalar path (cell.rs) and the batched
//! kernels (batch.rs, adaptive.rs): escaped at the crossing of the cut-off, confined at T, failed
//! when the state is not valid.

use super::{CellResult, ClassifySettings, Outcome};

/// A cell that starts beyond the cut-off has escaped at t = 0.
#[inline(always)]
pub(crate) fn starts_beyond(r2: f64, settings: &ClassifySettings) -> Option<CellResult> {
    (r2 > settings.cutoff * settings.cutoff).then(|| CellResult {
        outcome: Outcome::Escaped,
        value: 0.0,
        r_final: r2.sqrt(),
        steps: 0,
    })
}

/// The decision rules of a cell after its step k of n, R² = `r2` (and `r2_prev` a step before),
/// written once for the scalar and the batched path:
/// - R past the cut-off (or not a number): escaped at the interpolated crossing time, or failed
///   at t = k h if the state is not finite or breaks the bounds of physical.rs (`valid`);
/// - k = n: confined with R(T), or failed at T if the state is not valid;
/// - else `None`: keep integrating.
#[inline(always)]
pub(crate) fn decide(
    k: u64,
    n: u64,
    h: f64,
    r2_prev: f64,
    r2: f64,
    settings: &ClassifySettings,
    valid: impl Fn() -> bool,
) -> Option<CellResult> {
    if !(r2 <= settings.cutoff * settings.cutoff) {
        return Some(if r2.is_finite() && valid() {
            escaped(k, h, r2_prev, r2, settings.cutoff)
        } else {
            CellResult { outcome: Outcome::Failed, value: k as f64 * h, r_final: 0.0, steps: k }
        });
    }
    if k == n {
        return Some(if valid() {
            confined(n, r2)
        } else {
            CellResult { outcome: Outcome::Failed, value: settings.t_end, r_final: 0.0, steps: n }
        });
    }
    None
}

/// The crossing time, interpolated linearly in R within the last step.
#[inline]
fn escaped(k: u64, h: f64, r2_prev: f64, r2: f64, cutoff: f64) -> CellResult {
    let (r_prev, r) = (r2_prev.sqrt(), r2.sqrt());
    let t_esc = (k - 1) as f64 * h + h * (cutoff - r_prev) / (r - r_prev);
    CellResult { outcome: Outcome::Escaped, value: t_esc, r_final: r, steps: k }
}

#[inline]
fn confined(n: u64, r2: f64) -> CellResult {
    let r = r2.sqrt();
    CellResult { outcome: Outcome::Confined, value: r, r_final: r, steps: n }
}
