//! The phase-diagram kernel: LANES cells of the noise-free inertial model integrated side by
//! side (lanes.rs), so the compiler can use SIMD (SSE2/AVX natively, simd128 in WASM). Every lane
//! steps with ETDRK4 in the relative variables of `models::Relative`, exactly the arithmetic of
//! `integrate::etdrk4_step`, in the same order and without fused multiply-adds, so each cell's
//! result is bit-identical to the scalar path (tested below), natively and in WASM.

use super::decide::decide;
use super::early::Certificates;
use super::lanes::{self, carried, lane, next_inside, Block, Etd, StepLanes, EMPTY, LANES, NC, X, Y};
use super::{CellResult, ClassifySettings};
use crate::integrate::etd::Layer;
use crate::models::{InertialCoeffs, Relative};
use crate::params::Params;
use crate::physical::{Bounds, Start};

/// How the lanes are stepped, and in which variables they carry the velocity. Each lane has its
/// own step: the run's, or a faster-spinning start's own (step_limit::start_rate).
trait Scheme {
    fn state_of_rest(&self, u: &[f64; 8]) -> [f64; 8];
    fn to_rest(&self, u: &[f64; 8]) -> [f64; 8];
    /// Lane l steps h from now on.
    fn set_lane(&mut self, l: usize, h: f64);
    /// The first step, of size h, of one cell in the scheme's variables (a lane starts after it).
    fn first(&self, h: f64, u: &mut [f64; 8]);
    fn step(&self, y: &mut Block);
}

/// ETDRK4 in the relative variables of `models::Relative` (the default, `etdrk4`); its first
/// interval graded (integrate::etd::Layer), as the scalar path takes it. The run's own step's
/// constants are kept; a lane with another step has them worked out when it is loaded.
struct Exponential {
    q: Relative,
    h: f64,
    etd: Etd,
    layer: Layer<8>,
    lanes: StepLanes,
}

impl Exponential {
    fn new(p: &Params, h: f64) -> Self {
        let q = Relative::new(p, h);
        let etd = Etd::new(&q, h);
        let mut lanes = StepLanes::default();
        for l in 0..LANES {
            lanes.set_etd(l, &etd);
        }
        Exponential { q, h, etd, layer: Layer::new(&q, h), lanes }
    }
}

impl Scheme for Exponential {
    #[inline(always)]
    fn state_of_rest(&self, u: &[f64; 8]) -> [f64; 8] {
        self.q.from_rest(u)
    }
    #[inline(always)]
    fn to_rest(&self, u: &[f64; 8]) -> [f64; 8] {
        self.q.to_rest(u)
    }
    fn set_lane(&mut self, l: usize, h: f64) {
        if h == self.h {
            self.lanes.set_etd(l, &self.etd);
        } else {
            self.lanes.set_etd(l, &Etd::new(&self.q, h));
        }
    }
    fn first(&self, h: f64, u: &mut [f64; 8]) {
        if h == self.h {
            self.layer.etdrk4(&self.q, u)
        } else {
            Layer::new(&self.q, h).etdrk4(&self.q, u)
        }
    }
    #[inline(always)]
    fn step(&self, y: &mut Block) {
        lanes::etdrk4(&self.q, &self.lanes, y)
    }
}

/// Classical RK4 in rest-frame variables (`rk4`): its step is also limited by γ/m and γ_R/J.
struct Classical {
    q: InertialCoeffs,
    lanes: StepLanes,
}

impl Scheme for Classical {
    #[inline(always)]
    fn state_of_rest(&self, u: &[f64; 8]) -> [f64; 8] {
        *u
    }
    #[inline(always)]
    fn to_rest(&self, u: &[f64; 8]) -> [f64; 8] {
        *u
    }
    fn set_lane(&mut self, l: usize, h: f64) {
        self.lanes.set(l, h);
    }
    fn first(&self, h: f64, u: &mut [f64; 8]) {
        // classical RK4 has no layer: its first step is an ordinary one, taken here
        let mut y = [[0.0; LANES]; NC];
        for (i, v) in carried(u).into_iter().enumerate() {
            y[i][0] = v;
        }
        let mut one = StepLanes::default();
        one.set(0, h);
        lanes::rk4(&self.q, &one, &mut y);
        *u = lane(&y, 0);
    }
    #[inline(always)]
    fn step(&self, y: &mut Block) {
        lanes::rk4(&self.q, &self.lanes, y)
    }
}

/// ETDRK4 lanes in the relative variables (the `etdrk4` method).
#[inline(always)]
pub(super) fn run_exponential(
    p: &Params,
    settings: &ClassifySettings,
    cert: &Certificates,
    next_cell: impl FnMut() -> Option<usize>,
    initial: impl Fn(usize) -> [f64; 8],
    keep_going: impl FnMut(u64) -> bool,
    done: impl FnMut(usize, CellResult),
) {
    let mut scheme = Exponential::new(p, settings.steps(p).1);
    run_cells_generic(&mut scheme, p, settings, cert, next_cell, initial, keep_going, done)
}

/// Classical RK4 lanes in rest-frame variables (the `rk4` method, and `auto` where it is RK4).
#[inline(always)]
pub(super) fn run_classical(
    p: &Params,
    settings: &ClassifySettings,
    cert: &Certificates,
    next_cell: impl FnMut() -> Option<usize>,
    initial: impl Fn(usize) -> [f64; 8],
    keep_going: impl FnMut(u64) -> bool,
    done: impl FnMut(usize, CellResult),
) {
    let mut scheme = Classical { q: InertialCoeffs::new(p), lanes: StepLanes::default() };
    run_cells_generic(&mut scheme, p, settings, cert, next_cell, initial, keep_going, done)
}

/// LANES cells in flight: their batched state (relative variables), which cell each lane holds,
/// the global step it started at, R² after its previous step, the global step of its next
/// certificate check, and what the physical bounds need of its start.
struct Lanes {
    y: Block,
    cell: [usize; LANES],
    start: [u64; LANES],
    /// the cell's steps to T and its step size
    n: [u64; LANES],
    h: [f64; LANES],
    active: [bool; LANES],
    r2_prev: [f64; LANES],
    check_at: [u64; LANES],
    origin: [Start; LANES],
}

impl Lanes {
    fn new() -> Self {
        let mut lanes = Lanes {
            y: [[0.0; LANES]; NC],
            cell: [0; LANES],
            start: [0; LANES],
            n: [1; LANES],
            h: [0.0; LANES],
            active: [false; LANES],
            r2_prev: [0.0; LANES],
            check_at: [u64::MAX; LANES],
            origin: [Start::default(); LANES],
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
        for (i, v) in EMPTY.into_iter().enumerate() {
            self.y[i][l] = v;
        }
        self.r2_prev[l] = 0.0;
        self.check_at[l] = u64::MAX;
    }

    /// Start cell k in lane l at global `step`, its first step already taken: state u in the
    /// scheme's variables, R² = r2 after that step (and inside the cut-off).
    #[inline(always)]
    #[allow(clippy::too_many_arguments)] // the lane's start, as the kernel hands it over
    fn load(
        &mut self,
        l: usize,
        k: usize,
        u: &[f64; 8],
        r2: f64,
        step: u64,
        first_check: u64,
        origin: Start,
        (n, h): (u64, f64),
    ) {
        for (i, v) in carried(u).into_iter().enumerate() {
            self.y[i][l] = v;
        }
        self.cell[l] = k;
        self.start[l] = step;
        (self.n[l], self.h[l]) = (n, h);
        // the cell's step first_check (it took its first step before this global step)
        self.check_at[l] = step + first_check - 1;
        self.active[l] = true;
        self.r2_prev[l] = r2;
        self.origin[l] = origin;
    }

    /// One step of every lane: R² per lane, and whether any lane is past the cut-off (or NaN).
    #[inline(always)]
    fn step(&mut self, scheme: &impl Scheme, rc2: f64) -> ([f64; LANES], bool) {
        scheme.step(&mut self.y);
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

    /// The first global step at which an active lane reaches T (its cell's step n; it took its
    /// first step when it was loaded).
    fn next_due(&self) -> Option<u64> {
        (0..LANES).filter(|&l| self.active[l]).map(|l| self.start[l] + self.n[l] - 1).min()
    }
}

/// What a kernel needs to start its cells: the parameters, the bounds and the settings.
struct Feed<'a> {
    p: &'a Params,
    bounds: &'a Bounds,
    settings: &'a ClassifySettings,
    cert: &'a Certificates,
}

/// Fill lane l with the next cell `next_cell()` hands out while `feeding`, its first step taken
/// (`Scheme::first`): a cell that starts beyond the cut-off, or is decided by its first step, is
/// done at once, and with no cell left the lane stays empty.
#[inline(always)]
#[allow(clippy::too_many_arguments)] // the kernel's closures, kept generic so they inline
fn refill(
    lanes: &mut Lanes,
    q: &mut impl Scheme,
    l: usize,
    step: u64,
    feeding: bool,
    f: &Feed,
    next_cell: &mut impl FnMut() -> Option<usize>,
    initial: &impl Fn(usize) -> [f64; 8],
    done: &mut impl FnMut(usize, CellResult),
) {
    lanes.clear(l);
    if !feeding {
        return;
    }
    while let Some((k, u, r2)) = next_inside(f.settings, next_cell, initial, done) {
        let origin = f.bounds.start(&u);
        // the cell's own step (the run's unless its start spins faster), as the scalar path's
        let (n, h) = f.settings.steps_at(f.p, origin.spin);
        let mut y = q.state_of_rest(&u);
        q.first(h, &mut y);
        let r2_1 = y[0] * y[0] + y[1] * y[1];
        let rest = carried(&q.to_rest(&y));
        let valid =
            || rest.iter().all(|v| v.is_finite()) && f.bounds.inertial(&origin, &rest, r2_1.sqrt(), r2.sqrt(), h);
        match decide(1, n, h, r2, r2_1, f.settings, valid) {
            Some(r) => done(k, r),
            None => {
                q.set_lane(l, h);
                lanes.load(l, k, &y, r2_1, step, f.cert.next_check_in(r2_1), origin, (n, h));
                return;
            }
        }
    }
}

/// Classify the cells `next_cell()` hands out, LANES at a time, refilling a lane as soon as its
/// cell is decided (by `decide`, the rules the scalar path uses too, or by a certificate).
/// Stops handing out new cells once `keep_going(steps)` says no and returns when every started
/// cell is finished. `initial(cell)` gives the 8-component rest-frame inertial state.
#[inline(always)]
#[allow(clippy::too_many_arguments)] // the kernel's closures, kept generic so they inline
#[allow(clippy::needless_range_loop)] // a lane's index reaches all of the batch's per-lane arrays
fn run_cells_generic(
    q: &mut impl Scheme,
    p: &Params,
    settings: &ClassifySettings,
    cert: &Certificates,
    mut next_cell: impl FnMut() -> Option<usize>,
    initial: impl Fn(usize) -> [f64; 8],
    mut keep_going: impl FnMut(u64) -> bool,
    mut done: impl FnMut(usize, CellResult),
) {
    let bounds = Bounds::new(p, settings.model, settings.cutoff);
    let feed = Feed { p, bounds: &bounds, settings, cert };
    let rc2 = settings.cutoff * settings.cutoff;
    let checking = cert.any();
    let mut lanes = Lanes::new();
    let mut step: u64 = 0;
    let mut feeding = true;
    let mut steps_total = 0u64;
    for l in 0..LANES {
        refill(&mut lanes, q, l, step, feeding, &feed, &mut next_cell, &initial, &mut done);
    }
    let mut due = lanes.next_due();
    let mut next_check = if checking { lanes.next_check() } else { u64::MAX };
    while let Some(due_step) = due {
        let (r2, out) = lanes.step(&*q, rc2);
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
            // the cell's own step: it took its first when it was loaded
            let k = step - lanes.start[l] + 1;
            let (n, h) = (lanes.n[l], lanes.h[l]);
            let rest = q.to_rest(&lane(&lanes.y, l));
            let u = carried(&rest);
            let (origin, r2_prev) = (lanes.origin[l], lanes.r2_prev[l]);
            let valid =
                || u.iter().all(|v| v.is_finite()) && bounds.inertial(&origin, &u, r2[l].sqrt(), r2_prev.sqrt(), h);
            let result = match decide(k, n, h, r2_prev, r2[l], settings, valid) {
                Some(r) => Some(r),
                None if check_due => {
                    cert.certify(u, k as f64 * h, r2[l], settings).map(|r| CellResult { steps: k + r.steps, ..r })
                }
                None => None,
            };
            match result {
                Some(r) => {
                    done(lanes.cell[l], r);
                    steps_total += r.steps;
                    feeding = feeding && keep_going(steps_total);
                    refill(&mut lanes, q, l, step, feeding, &feed, &mut next_cell, &initial, &mut done);
                }
                None => lanes.r2_prev[l] = r2[l],
            }
        }
        due = lanes.next_due();
        if checking {
            next_check = lanes.next_check();
        }
    }
}
