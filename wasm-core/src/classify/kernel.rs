//! The batched kernels of a map's noise-free inertial cells, one entry point: adaptive DP5
//! (adaptive.rs), ETDRK4 or classical RK4 lanes (batch.rs) as the settings resolve, compiled for
//! the best instruction set this CPU has. Every path gives the bits of the scalar one (cell.rs).

use super::early::Certificates;
use super::{adaptive, batch, CellResult, ClassifySettings, MapMethod};
use crate::params::Params;

/// [`run_cells_generic`] compiled for the best instruction set this CPU has (same bits: no FMA).
/// Benchmarks only: skip the AVX2 path and run the baseline (SSE2, two f64 per register — the
/// width of WASM's simd128), to compare WASM with native at equal SIMD width. Same bits either way.
#[cfg(not(target_arch = "wasm32"))]
pub static BASELINE_ONLY: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

pub fn run_cells(
    p: &Params,
    settings: &ClassifySettings,
    cert: &Certificates,
    next_cell: impl FnMut() -> Option<usize>,
    initial: impl Fn(usize) -> [f64; 8],
    keep_going: impl FnMut(u64) -> bool,
    done: impl FnMut(usize, CellResult),
) {
    #[cfg(target_arch = "x86_64")]
    {
        if !BASELINE_ONLY.load(std::sync::atomic::Ordering::Relaxed) && std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports AVX2, checked just above.
            unsafe { run_cells_avx2(p, settings, cert, next_cell, initial, keep_going, done) };
            return;
        }
    }
    run_cells_any(p, settings, cert, next_cell, initial, keep_going, done)
}

/// The kernel of the settings' method: adaptive DP5 (adaptive.rs), ETDRK4 or RK4.
#[inline(always)]
fn run_cells_any(
    p: &Params,
    settings: &ClassifySettings,
    cert: &Certificates,
    next_cell: impl FnMut() -> Option<usize>,
    initial: impl Fn(usize) -> [f64; 8],
    keep_going: impl FnMut(u64) -> bool,
    done: impl FnMut(usize, CellResult),
) {
    match settings.resolved(p) {
        MapMethod::Dopri5 => adaptive::run_cells(p, settings, cert, next_cell, initial, keep_going, done),
        MapMethod::Etdrk4 => batch::run_exponential(p, settings, cert, next_cell, initial, keep_going, done),
        // (`resolved` never gives `auto`)
        MapMethod::Rk4 | MapMethod::Auto => {
            batch::run_classical(p, settings, cert, next_cell, initial, keep_going, done)
        }
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn run_cells_avx2(
    p: &Params,
    settings: &ClassifySettings,
    cert: &Certificates,
    next_cell: impl FnMut() -> Option<usize>,
    initial: impl Fn(usize) -> [f64; 8],
    keep_going: impl FnMut(u64) -> bool,
    done: impl FnMut(usize, CellResult),
) {
    run_cells_any(p, settings, cert, next_cell, initial, keep_going, done)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::classify::Grid;
    use crate::models::Inertial;
    use crate::params::Params;

    /// The scalar path of the kernel the settings resolve to.
    fn scalar_cell(p: &Params, u0: [f64; 8], settings: &ClassifySettings) -> CellResult {
        match settings.resolved(p) {
            MapMethod::Etdrk4 => super::super::cell::classify_inertial(p, &u0, settings, None),
            _ => {
                let origin = crate::physical::Bounds::new(p, settings.model, settings.cutoff).start(&u0);
                super::super::cell::classify_state(&Inertial::new(*p), p, u0, origin, settings, None)
            }
        }
    }

    #[test]
    fn batched_cells_are_bit_identical_to_scalar_ones() {
        // the default (auto: RK4 at these masses), ETDRK4 and RK4, each against its scalar path
        for (m, method) in [0.05, 0.1, 0.2, 0.4]
            .into_iter()
            .flat_map(|m| [MapMethod::Auto, MapMethod::Etdrk4, MapMethod::Rk4].map(|x| (m, x)))
        {
            let p = Params { m, gamma_r: 0.2, ..Params::default() };
            let g = Grid { nx: 23, ny: 17, ..Grid::default() };
            let s = ClassifySettings { t_end: 60.0, cutoff: 30.0, method, ..ClassifySettings::default() };
            let sys = Inertial::new(p);
            let init = |k: usize| sys.initial_state(&g.initial((k % 23) as u32, (k / 23) as u32));
            let mut results = vec![None; 23 * 17];
            let mut next = 0usize;
            run_cells(
                &p,
                &s,
                &Certificates::new(&p, s.cutoff, s.t_end, crate::classify::EarlyStop::OFF),
                || {
                    next += 1;
                    (next <= 23 * 17).then_some(next - 1)
                },
                init,
                |_| true,
                |k, r| results[k] = Some(r),
            );
            for (k, r) in results.iter().enumerate() {
                let r = r.expect("every cell done");
                let reference = scalar_cell(&p, init(k), &s);
                assert_eq!(r.outcome, reference.outcome, "cell {k} m {m} {method:?}");
                assert_eq!(r.value.to_bits(), reference.value.to_bits(), "cell {k} m {m} {method:?}");
                assert_eq!(r.steps, reference.steps);
            }
        }
    }
}
