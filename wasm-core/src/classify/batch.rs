//! The phase-diagram kernel: LANES cells of the noise-free inertial model integrated side by
//! side in structure-of-arrays form, so the compiler can use SIMD (SSE2/AVX natively, simd128 in
//! WASM). Every lane does exactly the arithmetic of `rk4_step` on `Inertial::rhs`, in the same
//! order and without fused multiply-adds, so each cell's result is bit-identical to the scalar
//! path (tested below). φ itself is not integrated: nothing depends on it but cos φ and sin φ.

use super::early::{Certificates, CHECK_EVERY};
use super::{confined, escaped, CellResult, ClassifySettings, Outcome};
use crate::models::InertialCoeffs;
use crate::params::Params;

/// Cells per batch: four fill AVX2's 256-bit registers natively; in WASM, whose simd128 holds two
/// f64, two lanes measured fastest (npm run bench). The lane count changes no bit.
#[cfg(not(target_arch = "wasm32"))]
pub const LANES: usize = 4;
#[cfg(target_arch = "wasm32")]
pub const LANES: usize = 2;

// component indices of the batched state
const X: usize = 0;
const Y: usize = 1;
const VX: usize = 2;
const VY: usize = 3;
const W: usize = 4;
const C: usize = 5;
const S: usize = 6;
const NC: usize = 7;

type Block = [[f64; LANES]; NC];

/// eqs. (1)-(2) lane by lane, through the same `InertialCoeffs::accel` as `Inertial::rhs`.
#[inline(always)]
fn rhs(q: &InertialCoeffs, u: &Block, du: &mut Block) {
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

#[inline(always)]
fn rk4(q: &InertialCoeffs, y: &mut Block, h: f64) {
    let (h2, h3, h6) = (0.5 * h, h / 3.0, h / 6.0);
    let mut k = [[0.0; LANES]; NC];
    let mut tmp = [[0.0; LANES]; NC];
    let mut acc = [[0.0; LANES]; NC];
    rhs(q, y, &mut k);
    for i in 0..NC {
        for l in 0..LANES {
            acc[i][l] = y[i][l] + h6 * k[i][l];
            tmp[i][l] = y[i][l] + h2 * k[i][l];
        }
    }
    rhs(q, &tmp, &mut k);
    for i in 0..NC {
        for l in 0..LANES {
            acc[i][l] += h3 * k[i][l];
            tmp[i][l] = y[i][l] + h2 * k[i][l];
        }
    }
    rhs(q, &tmp, &mut k);
    for i in 0..NC {
        for l in 0..LANES {
            acc[i][l] += h3 * k[i][l];
            tmp[i][l] = y[i][l] + h * k[i][l];
        }
    }
    rhs(q, &tmp, &mut k);
    for i in 0..NC {
        for l in 0..LANES {
            y[i][l] = acc[i][l] + h6 * k[i][l];
        }
    }
}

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
    run_cells_generic(p, settings, cert, next_cell, initial, keep_going, done)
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
    run_cells_generic(p, settings, cert, next_cell, initial, keep_going, done)
}

/// Classify the cells `next_cell()` hands out, LANES at a time, refilling a lane as soon as its
/// cell is decided. Stops handing out new cells once `keep_going(steps)` says no and returns
/// when every started cell is finished. `initial(cell)` gives the 8-component inertial state.
#[inline(always)]
fn run_cells_generic(
    p: &Params,
    settings: &ClassifySettings,
    cert: &Certificates,
    mut next_cell: impl FnMut() -> Option<usize>,
    initial: impl Fn(usize) -> [f64; 8],
    mut keep_going: impl FnMut(u64) -> bool,
    mut done: impl FnMut(usize, CellResult),
) {
    let q = InertialCoeffs::new(p);
    let (n, h) = settings.steps();
    let rc2 = settings.cutoff * settings.cutoff;
    let mut y: Block = [[0.0; LANES]; NC];
    // per lane: its cell, the global step it started at, R² after the previous step
    let mut cell = [0usize; LANES];
    let mut start = [0u64; LANES];
    let mut active = [false; LANES];
    let mut r2_prev = [0.0f64; LANES];
    let mut step: u64 = 0;
    let mut feeding = true;
    let checking = cert.any();
    let mut countdown = [CHECK_EVERY; LANES];
    let mut steps_total = 0u64;

    // Load the next cell into lane l (cells that start beyond the cut-off are decided at once);
    // with no cell left the lane idles in a benign state (no motion, finite arithmetic).
    macro_rules! load {
        ($l:expr) => {{
            let l = $l;
            active[l] = false;
            for (i, v) in [0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0].into_iter().enumerate() {
                y[i][l] = v;
            }
            r2_prev[l] = 0.0;
            while feeding {
                let Some(k) = next_cell() else { break };
                let u = initial(k);
                let r2 = u[0] * u[0] + u[1] * u[1];
                if r2 > rc2 {
                    done(k, CellResult { outcome: Outcome::Escaped, value: 0.0, r_final: r2.sqrt(), steps: 0 });
                    continue;
                }
                for (i, v) in [u[0], u[1], u[2], u[3], u[5], u[6], u[7]].into_iter().enumerate() {
                    y[i][l] = v;
                }
                cell[l] = k;
                start[l] = step;
                countdown[l] = CHECK_EVERY;
                active[l] = true;
                r2_prev[l] = r2;
                break;
            }
        }};
    }

    for l in 0..LANES {
        load!(l);
    }
    let next_due =
        |active: &[bool; LANES], start: &[u64; LANES]| (0..LANES).filter(|&l| active[l]).map(|l| start[l] + n).min();
    let mut due = next_due(&active, &start);
    while let Some(due_step) = due {
        rk4(&q, &mut y, h);
        step += 1;
        let mut r2 = [0.0f64; LANES];
        let mut out = false;
        for l in 0..LANES {
            r2[l] = y[X][l] * y[X][l] + y[Y][l] * y[Y][l];
            out |= !(r2[l] <= rc2);
        }
        // each cell is checked every CHECK_EVERY of its own steps, so where it stops does not
        // depend on which lane it ran in or on the lane count (same bits natively and in WASM);
        // countdowns, not `k % CHECK_EVERY`: no division in the hot loop
        let mut check = false;
        if checking {
            for c in countdown.iter_mut() {
                *c -= 1;
                check |= *c == 0;
            }
        }
        if !out && step < due_step && !check {
            r2_prev = r2;
            continue;
        }
        // the slow path: some lane crossed the cut-off, failed, reached T, or is due for the
        // early-stopping certificates
        for l in 0..LANES {
            let due = countdown[l] == 0;
            if due {
                countdown[l] = CHECK_EVERY;
            }
            if !active[l] {
                continue;
            }
            let k = step - start[l];
            let finite = || (0..NC).all(|i| y[i][l].is_finite());
            let result = if !(r2[l] <= rc2) {
                Some(if r2[l].is_finite() && finite() {
                    escaped(k, h, r2_prev[l], r2[l], settings.cutoff)
                } else {
                    CellResult { outcome: Outcome::Failed, value: k as f64 * h, r_final: 0.0, steps: k }
                })
            } else if k == n {
                Some(if finite() {
                    confined(n, r2[l])
                } else {
                    CellResult { outcome: Outcome::Failed, value: settings.t_end, r_final: 0.0, steps: n }
                })
            } else if due {
                certify(cert, &y, l, k, h, r2[l], settings)
            } else {
                None
            };
            match result {
                Some(r) => {
                    done(cell[l], r);
                    steps_total += r.steps;
                    feeding = feeding && keep_going(steps_total);
                    load!(l);
                }
                None => r2_prev[l] = r2[l],
            }
        }
        due = next_due(&active, &start);
    }
}

/// The early-stopping certificates for lane l after k steps (see `early.rs`).
#[inline(never)]
fn certify(
    cert: &Certificates,
    y: &Block,
    l: usize,
    k: u64,
    h: f64,
    r2: f64,
    s: &ClassifySettings,
) -> Option<CellResult> {
    let u = [y[X][l], y[Y][l], y[VX][l], y[VY][l], y[W][l], y[C][l], y[S][l]];
    if !u.iter().all(|v| v.is_finite()) || r2 == 0.0 {
        return None;
    }
    let r = r2.sqrt();
    if let Some(region) = &cert.escape {
        let r_dot = (u[0] * u[2] + u[1] * u[3]) / r;
        let theta_dot = (u[0] * u[3] - u[1] * u[2]) / r2;
        if region.contains(r, r_dot, theta_dot) {
            // R passes the cut-off no later than this: if that is before T, the fate is sealed
            let t_cross = k as f64 * h + region.time_to(r, s.cutoff);
            if t_cross <= s.t_end {
                return Some(CellResult { outcome: Outcome::Escaped, value: t_cross, r_final: r, steps: k });
            }
        }
    }
    if cert.attractors.settled(u) {
        return Some(CellResult { outcome: Outcome::Confined, value: r, r_final: r, steps: k });
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::classify::Grid;
    use crate::models::Inertial;

    fn scalar_cell(p: &Params, u0: [f64; 8], settings: &ClassifySettings) -> CellResult {
        crate::classify::classify_state(&Inertial::new(*p), u0, settings, None)
    }

    #[test]
    fn batched_cells_are_bit_identical_to_scalar_ones() {
        for m in [0.05, 0.1, 0.2, 0.4] {
            let p = Params { m, gamma_r: 0.2, ..Params::default() };
            let g = Grid { nx: 23, ny: 17, ..Grid::default() };
            let s = ClassifySettings { t_end: 60.0, cutoff: 30.0, ..ClassifySettings::default() };
            let sys = Inertial::new(p);
            let init = |k: usize| sys.initial_state(&g.initial((k % 23) as u32, (k / 23) as u32));
            let mut results = vec![None; 23 * 17];
            let mut next = 0usize;
            run_cells(
                &p,
                &s,
                &Certificates::new(&p, s.cutoff, crate::classify::EarlyStop::OFF),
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
                assert_eq!(r.outcome, reference.outcome, "cell {k} m {m}");
                assert_eq!(r.value.to_bits(), reference.value.to_bits(), "cell {k} m {m}");
                assert_eq!(r.steps, reference.steps);
            }
        }
    }
}
