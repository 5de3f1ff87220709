//! The one step-size controller of the adaptive schemes: the scalar Dormand–Prince of
//! trajectories and reference maps (dopri5.rs) and the map kernel's lanes (classify/adaptive.rs).

/// The factor by which the next step grows or shrinks for a scaled error `err` (1 = at the
/// tolerance): 0.9 err^(−1/4), within [0.2, 5]; a NaN gives 0.2 (`max` returns the number), so
/// a non-finite error shrinks the step. err^(−1/4) = 1/√√err: the square root is exact in IEEE
/// arithmetic, so the factor has the same bits natively and in WASM, and it is branch-free, so
/// the lanes' square roots run as one SIMD operation.
#[inline(always)]
#[allow(clippy::manual_clamp)] // clamp keeps a NaN, and a NaN error must shrink the step
pub fn factor(err: f64) -> f64 {
    (0.9 / err.sqrt().sqrt()).max(0.2).min(5.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_factor_grows_a_small_error_and_shrinks_a_large_one_within_its_bounds() {
        assert_eq!(factor(1.0), 0.9);
        assert_eq!(factor(1.0 / 16.0), 1.8);
        assert_eq!(factor(0.0), 5.0);
        assert_eq!(factor(1e8), 0.2);
        assert_eq!(factor(f64::NAN), 0.2);
        assert_eq!(factor(f64::INFINITY), 0.2);
    }
}
