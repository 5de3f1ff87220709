//! The phase-diagram kernel: LANES cells of the noise-free inertial model integrated side by
//! side in structure-of-arrays form, so the compiler can use SIMD (SSE2/AVX natively, simd128 in
//! WASM). Every lane does exactly the arithmetic of `rk4_step` on `Inertial::rhs`, in the same
//! order and without fused multiply-adds, so each cell's result is bit-identical to the scalar
//! path (tested below). φ itself is not integrated: nothing depends on it but cos φ and sin φ.

use super::early::Certificates;
use super::{decide, starts_beyond, CellResult, ClassifySettings, MapMethod};
use crate::models::InertialCoeffs;
use crate::params::Params;

/// Cells per batch: four fill AVX2's 256-bit registers natively; in WASM, whose simd128 holds two
/// f64, two lanes measured fastest (npm run bench). The lane count changes no bit.
#[cfg(not(target_arch = "wasm32"))]
pub const LANES: usize = 4;
#[cfg(target_arch = "wasm32")]
pub const LANES: usize = 2;

// component indices of the batched state
pub(super) const X: usize = 0;
pub(super) const Y: usize = 1;
const VX: usize = 2;
const VY: usize = 3;
const W: usize = 4;
const C: usize = 5;
pub(super) const S: usize = 6;
pub(super) const NC: usize = 7;

pub(super) type Block = [[f64; LANES]; NC];

/// eqs. (1)-(2) lane by lane, through the same `InertialCoeffs::accel` as `Inertial::rhs`.
#[inline(always)]
pub(super) fn rhs(q: &InertialCoeffs, u: &Block, du: &mut Block) {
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
    run_cells_any(p, settings, cert, next_cell, initial, keep_going, done)
}

/// The kernel of the settings' method: adaptive DP5 (adaptive.rs) or fixed-step RK4.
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
    match settings.method {
        MapMethod::Dopri5 => super::adaptive::run_cells(p, settings, cert, next_cell, initial, keep_going, done),
        MapMethod::Rk4 => run_cells_generic(p, settings, cert, next_cell, initial, keep_going, done),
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

/// LANES cells in flight: their batched state, which cell each lane holds, the global step it
/// started at, R² after its previous step, and the global step of its next certificate check.
struct Lanes {
    y: Block,
    cell: [usize; LANES],
    start: [u64; LANES],
    active: [bool; LANES],
    r2_prev: [f64; LANES],
    check_at: [u64; LANES],
}

impl Lanes {
    fn new() -> Self {
        let mut lanes = Lanes {
            y: [[0.0; LANES]; NC],
            cell: [0; LANES],
            start: [0; LANES],
            active: [false; LANES],
            r2_prev: [0.0; LANES],
            check_at: [u64::MAX; LANES],
        };
        for l in 0..LANES {
            lanes.clear(l);
        }
        lanes
    }

    /// Leave lane l empty, in a benign state (no motion, finite arithmetic).
    #[inline(always)]
    fn clear(&mut self, l: usize) {
        self.active[l] = false;
        for (i, v) in [0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0].into_iter().enumerate() {
            self.y[i][l] = v;
        }
        self.r2_prev[l] = 0.0;
        self.check_at[l] = u64::MAX;
    }

    /// Start cell k, inertial state u (R² = r2, inside the cut-off), in lane l at global `step`.
    #[inline(always)]
    fn load(&mut self, l: usize, k: usize, u: &[f64; 8], r2: f64, step: u64, first_check: u64) {
        // φ itself (u[4]) is not carried: cos φ and sin φ are
        for (i, v) in [u[0], u[1], u[2], u[3], u[5], u[6], u[7]].into_iter().enumerate() {
            self.y[i][l] = v;
        }
        self.cell[l] = k;
        self.start[l] = step;
        self.check_at[l] = step + first_check;
        self.active[l] = true;
        self.r2_prev[l] = r2;
    }

    /// One RK4 step of every lane: R² per lane, and whether any lane is past the cut-off (or NaN).
    #[inline(always)]
    fn step(&mut self, q: &InertialCoeffs, h: f64, rc2: f64) -> ([f64; LANES], bool) {
        rk4(q, &mut self.y, h);
        let mut r2 = [0.0f64; LANES];
        let mut out = false;
        for (l, r) in r2.iter_mut().enumerate() {
            *r = self.y[X][l] * self.y[X][l] + self.y[Y][l] * self.y[Y][l];
            out |= !(*r <= rc2);
        }
        (r2, out)
    }

    /// The first global step at which a lane is due for a certificate check. Each cell is
    /// checked every CHECK_EVERY of its own steps, so where it stops depends neither on its lane
    /// nor on the lane count (same bits natively and in WASM); one comparison per step.
    fn next_check(&self) -> u64 {
        self.check_at.iter().copied().min().unwrap_or(u64::MAX)
    }

    /// The first global step at which an active lane reaches T.
    fn next_due(&self, n: u64) -> Option<u64> {
        (0..LANES).filter(|&l| self.active[l]).map(|l| self.start[l] + n).min()
    }
}

/// Fill lane l with the next cell `next_cell()` hands out while `feeding`; a cell that starts
/// beyond the cut-off is decided at once, and with no cell left the lane stays empty.
#[inline(always)]
#[allow(clippy::too_many_arguments)] // the kernel's closures, kept generic so they inline
fn refill(
    lanes: &mut Lanes,
    l: usize,
    step: u64,
    feeding: bool,
    settings: &ClassifySettings,
    cert: &Certificates,
    next_cell: &mut impl FnMut() -> Option<usize>,
    initial: &impl Fn(usize) -> [f64; 8],
    done: &mut impl FnMut(usize, CellResult),
) {
    lanes.clear(l);
    if !feeding {
        return;
    }
    if let Some((k, u, r2)) = next_inside(settings, next_cell, initial, done) {
        lanes.load(l, k, &u, r2, step, cert.next_check_in(r2));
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

/// Classify the cells `next_cell()` hands out, LANES at a time, refilling a lane as soon as its
/// cell is decided (by `decide`, the rules the scalar path uses too, or by a certificate).
/// Stops handing out new cells once `keep_going(steps)` says no and returns when every started
/// cell is finished. `initial(cell)` gives the 8-component inertial state.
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
    let checking = cert.any();
    let mut lanes = Lanes::new();
    let mut step: u64 = 0;
    let mut feeding = true;
    let mut steps_total = 0u64;
    for l in 0..LANES {
        refill(&mut lanes, l, step, feeding, settings, cert, &mut next_cell, &initial, &mut done);
    }
    let mut due = lanes.next_due(n);
    let mut next_check = if checking { lanes.next_check() } else { u64::MAX };
    while let Some(due_step) = due {
        let (r2, out) = lanes.step(&q, h, rc2);
        step += 1;
        if !out && step < due_step && step < next_check {
            lanes.r2_prev = r2;
            continue;
        }
        // the slow path: some lane crossed the cut-off, failed, reached T, or is due for the
        // early-stopping certificates
        for l in 0..LANES {
            if !lanes.active[l] {
                continue;
            }
            let check_due = checking && lanes.check_at[l] == step;
            if check_due {
                lanes.check_at[l] += cert.next_check_in(r2[l]);
            }
            let k = step - lanes.start[l];
            let y = &lanes.y;
            let finite = || (0..NC).all(|i| y[i][l].is_finite());
            let result = match decide(k, n, h, lanes.r2_prev[l], r2[l], settings, finite) {
                Some(r) => Some(r),
                None if check_due => {
                    let u = [y[X][l], y[Y][l], y[VX][l], y[VY][l], y[W][l], y[C][l], y[S][l]];
                    cert.certify(u, k as f64 * h, r2[l], settings).map(|r| CellResult { steps: k, ..r })
                }
                None => None,
            };
            match result {
                Some(r) => {
                    done(lanes.cell[l], r);
                    steps_total += r.steps;
                    feeding = feeding && keep_going(steps_total);
                    refill(&mut lanes, l, step, feeding, settings, cert, &mut next_cell, &initial, &mut done);
                }
                None => lanes.r2_prev[l] = r2[l],
            }
        }
        due = lanes.next_due(n);
        if checking {
            next_check = lanes.next_check();
        }
    }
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
                assert_eq!(r.outcome, reference.outcome, "cell {k} m {m}");
                assert_eq!(r.value.to_bits(), reference.value.to_bits(), "cell {k} m {m}");
                assert_eq!(r.steps, reference.steps);
            }
        }
    }
}
