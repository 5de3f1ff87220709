//! Confined or escaping (Fig. 4): a radial cut-off at time T, and phase-diagram tiles.
//!
//! A tile is a pure function of its inputs: fixed-step RK4 with cos φ and sin φ carried in the
//! state, no libm inside the loop, so the same inputs give the same bits natively and in WASM.

mod adaptive;
pub mod basin;
mod batch;
pub mod early;
mod lanes;
pub mod mosaic;
pub mod orbit;
pub mod realization;
pub mod reference;
pub mod refine;

#[cfg(not(target_arch = "wasm32"))]
pub use batch::BASELINE_ONLY;
pub use batch::LANES;
pub use early::EarlyStop;

use crate::integrate::{all_finite, etd, etdrk4_step, exp_heun_step, ExpHeunCoeffs, Split};
use crate::models::{od, Inertial, Overdamped, Relative};
use crate::params::{FieldError, InitVelocity, Initial, ModelKind, Params};
use crate::physical::{Bounds, Start};
use crate::rng::Rng;
use crate::schema;
pub use crate::step_limit::Scheme as StepScheme;
use crate::step_limit::{Scheme, StepChoice};
use refine::Refinement;
use serde::{Deserialize, Serialize};

/// The fate of one initial condition.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[repr(u8)]
pub enum Outcome {
    /// R(T) ≤ cut-off: negative rototaxis (blue)
    Confined = 0,
    /// R crossed the cut-off before T: positive rototaxis (yellow)
    Escaped = 1,
    /// the state became non-finite
    Failed = 2,
}

impl Outcome {
    pub const ALL: [Outcome; 3] = [Outcome::Confined, Outcome::Escaped, Outcome::Failed];

    pub fn name(self) -> &'static str {
        match self {
            Outcome::Confined => "confined",
            Outcome::Escaped => "escaped",
            Outcome::Failed => "failed",
        }
    }

    /// The map colour (sRGB): the paper's blue and yellow, which stay apart under colour-vision
    /// deficiency (tested on the page's side), and red for a failure.
    pub fn colour(self) -> [u8; 3] {
        match self {
            Outcome::Confined => [33, 102, 172],
            Outcome::Escaped => [250, 210, 40],
            Outcome::Failed => [200, 30, 30],
        }
    }
}

/// The result for one cell.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CellResult {
    pub outcome: Outcome,
    /// escape time (escaped), R(T) (confined; for a cell stopped in a certified basin its
    /// circle's R0, within the basin's radius of R(T)) or the time of failure (failed)
    pub value: f64,
    /// the radius when the run stopped (finite or 0 when failed)
    pub r_final: f64,
    pub steps: u64,
}

/// How a phase diagram classifies each cell.
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ClassifySettings {
    pub model: ModelKind,
    /// final time T (docs/physics.md: 200)
    pub t_end: f64,
    /// radial cut-off (docs/physics.md: 50)
    pub cutoff: f64,
    /// how cells are integrated: ETDRK4 at dt (default; the overdamped model: RK4, or its exact
    /// orbit with `early.settle`), classical RK4 at dt, or adaptive DP5 (noise-free only)
    pub method: MapMethod,
    /// DP5's relative tolerance (absolute: 1e-2 of it)
    pub rtol: f64,
    /// the accuracy step in the parameters' time unit (step_limit::time_unit), capped at the
    /// scheme's stability limit (`step`); the noisy maps' too
    pub dt: f64,
    /// exact shortcuts: stop a cell once its fate is certain (noise-free maps)
    pub early: EarlyStop,
    /// boundary-only refinement (approximate, opt-in): the coarse lattice spacing; 1 = off
    pub refine: u32,
}

impl Default for ClassifySettings {
    fn default() -> Self {
        ClassifySettings {
            model: ModelKind::Inertial,
            t_end: 200.0,
            cutoff: 50.0,
            method: MapMethod::Auto,
            rtol: DEFAULT_RTOL,
            dt: DEFAULT_DT,
            early: EarlyStop::default(),
            refine: 1,
        }
    }
}

/// The maps' accuracy step in the parameters' time unit, from the convergence study
/// (scripts/convergence.mjs, docs/physics.md "Accuracy of the maps"): ETDRK4 at it keeps every
/// paper map within a cell of the converged one and the domain study within its bound; on the
/// paper's panels the stability limit (≈ 0.095) is close to it, and a larger request is capped
/// there (tests/convergence.rs, tests/domain.rs).
pub const DEFAULT_DT: f64 = 0.09;

/// The step of noisy maps (stochastic Heun, second order in the mean, not RK4): the maps' step
/// before the convergence study, which covers only noise-free maps.
pub const NOISY_DT: f64 = 0.025;

/// Brute force, the bench's baseline: RK4 at this step with every shortcut off (the maps' step
/// until the convergence study; it differs from the converged maps in no cell).
pub const BRUTE_FORCE_DT: f64 = 0.025;

/// DP5's relative tolerance (method dopri5): within 0.05 % of the converged maps in the study.
pub const DEFAULT_RTOL: f64 = 1e-4;

/// How the cells of a map are integrated.
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum MapMethod {
    /// the default: classical RK4 where its step is the one ETDRK4 takes (the friction does not
    /// limit it: the paper's panels), ETDRK4 where the friction would (light, stiff swimmers), at
    /// equal steps the faster of the two (`ClassifySettings::resolved`); with noise and on the
    /// overdamped model as `etdrk4`
    Auto,
    /// fixed-step ETDRK4 (integrate/etd.rs), the friction terms solved exactly; with noise its
    /// exponential Heun step. On the overdamped model, which has no linear part, RK4 and Heun.
    Etdrk4,
    /// fixed-step classical RK4 (with noise Heun), in rest-frame variables: its stability limit
    /// also holds γ/m and γ_R/J (brute force: dt = 0.025 with the shortcuts off)
    Rk4,
    /// Dormand–Prince 5(4) at rtol, a step size per cell (classify/adaptive.rs); noise-free only
    Dopri5,
}

impl MapMethod {
    pub const ALLOWED: &'static str = "one of auto, etdrk4, rk4, dopri5";

    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "auto" => Some(MapMethod::Auto),
            "etdrk4" => Some(MapMethod::Etdrk4),
            "rk4" => Some(MapMethod::Rk4),
            "dopri5" => Some(MapMethod::Dopri5),
            _ => None,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            MapMethod::Auto => "auto",
            MapMethod::Etdrk4 => "etdrk4",
            MapMethod::Rk4 => "rk4",
            MapMethod::Dopri5 => "dopri5",
        }
    }
}

impl ClassifySettings {
    /// `validate`, and what holds only for the settings together with the parameters: a noisy
    /// map has a fixed-step scheme, and the run fits in 1e9 steps of the step it takes there.
    pub fn validate_for(&self, p: &Params) -> Result<(), FieldError> {
        self.validate()?;
        if p.has_noise() && self.method == MapMethod::Dopri5 {
            return Err(FieldError {
                field: "method",
                value: "dopri5".into(),
                allowed: "etdrk4 or rk4 with noise: noisy maps step with the stochastic Heun schemes",
            });
        }
        if let Some(c) = self.step(p) {
            if self.t_end / c.used > 1e9 {
                return Err(FieldError {
                    field: "t",
                    value: format!("{}", self.t_end),
                    allowed: "at most 1e9 steps of the step these parameters allow (docs/physics.md, \"The step\"): a shorter t, a smaller cut-off or less stiff parameters",
                });
            }
        }
        Ok(())
    }

    pub fn validate(&self) -> Result<(), FieldError> {
        schema::classify::T.check(self.t_end)?;
        schema::classify::CUTOFF.check(self.cutoff)?;
        schema::classify::DT.check(self.dt)?;
        schema::classify::RTOL.check(self.rtol)?;
        refine::validate(self.refine)?;
        if self.t_end / self.dt > 1e9 {
            return Err(FieldError {
                field: "t",
                value: format!("{}", self.t_end),
                allowed: "at most 1e9 steps of dt: raise dt or lower t",
            });
        }
        Ok(())
    }

    /// The fixed step a run of these settings takes at parameters p: dt, or the stability limit
    /// of its scheme there when that is smaller (step_limit.rs); noisy runs step with the
    /// stochastic scheme of the method. None for dopri5, whose step adapts.
    /// This is the map's step, every start's at rest or with the fluid; a start that spins faster
    /// takes its own (`step_at`).
    pub fn step(&self, p: &Params) -> Option<StepChoice> {
        self.step_at(p, 0.0)
    }

    /// The fixed step of a start whose spin exceeds ω_M by `start_spin` (step_limit::start_rate).
    pub fn step_at(&self, p: &Params, start_spin: f64) -> Option<StepChoice> {
        Scheme::of(self.resolved(p), p.has_noise())
            .map(|s| StepChoice::new(p, self.model, self.cutoff, s, self.dt, start_spin))
    }

    /// The method a map of these settings runs at p: `auto` decided, the others as they are.
    /// `auto` is classical RK4 where RK4's stability limit (which also holds the friction rates
    /// γ/m and γ_R/J) is no smaller than the step ETDRK4 takes, so that both take the same step
    /// and RK4's lighter kernel (about 2.5 times the steps per second) is the faster; else ETDRK4.
    /// Decided once per map at its common step, so every cell of a map runs the same kernel.
    pub fn resolved(&self, p: &Params) -> MapMethod {
        if self.method != MapMethod::Auto {
            return self.method;
        }
        if self.model == ModelKind::Overdamped || p.has_noise() {
            return MapMethod::Etdrk4;
        }
        let etd = StepChoice::new(p, self.model, self.cutoff, Scheme::Etdrk4, self.dt, 0.0);
        let rk4 = StepChoice::new(p, self.model, self.cutoff, Scheme::Rk4, self.dt, 0.0);
        if rk4.used >= etd.used {
            MapMethod::Rk4
        } else {
            MapMethod::Etdrk4
        }
    }

    /// The number of fixed steps and their size at parameters p: n = ⌈T/dt⌉ steps of T/n ≤ dt,
    /// dt the step of `step(p)` (dopri5: its largest step, as if fixed).
    pub fn steps(&self, p: &Params) -> (u64, f64) {
        self.steps_at(p, 0.0)
    }

    /// `steps` for a start whose spin exceeds ω_M by `start_spin`.
    pub fn steps_at(&self, p: &Params, start_spin: f64) -> (u64, f64) {
        steps_of(self.t_end, self.step_at(p, start_spin).map_or(self.dt, |c| c.used))
    }
}

/// n = ⌈T/dt⌉ steps of T/n ≤ dt.
pub fn steps_of(t_end: f64, dt: f64) -> (u64, f64) {
    let n = (t_end / dt - 1e-9).ceil().max(1.0) as u64;
    (n, t_end / n as f64)
}

/// How a model's fixed-step run is stepped and checked against the bounds of physical.rs.
pub trait MapModel<const N: usize>: Split<N> {
    /// Whether state y at radius r, reached by a step of h from radius r_prev, is one that a
    /// solution started as `origin` can reach.
    fn physical(&self, b: &Bounds, origin: &Start, y: &[f64; N], r: f64, r_prev: f64, h: f64) -> bool;
}

impl MapModel<8> for Relative {
    fn physical(&self, b: &Bounds, origin: &Start, y: &[f64; 8], r: f64, r_prev: f64, h: f64) -> bool {
        b.inertial(origin, &lanes::carried(&self.to_rest(y)), r, r_prev, h)
    }
}

impl MapModel<8> for Inertial {
    fn physical(&self, b: &Bounds, origin: &Start, y: &[f64; 8], r: f64, r_prev: f64, h: f64) -> bool {
        b.inertial(origin, &lanes::carried(y), r, r_prev, h)
    }
}

impl MapModel<5> for Overdamped {
    fn physical(&self, b: &Bounds, _origin: &Start, y: &[f64; 5], r: f64, r_prev: f64, h: f64) -> bool {
        b.overdamped(y[od::C], y[od::S], r, r_prev, h)
    }
}

/// Integrate one initial state with fixed steps and stop at the cut-off: ETDRK4 (RK4 on the
/// overdamped model) without noise, the exponential Heun step (Heun) with `rng`, at the step of
/// `settings.steps(p)`.
#[inline]
pub(crate) fn classify_state<S: MapModel<N>, const N: usize>(
    sys: &S,
    p: &Params,
    mut y: [f64; N],
    origin: Start,
    settings: &ClassifySettings,
    rng: Option<&mut Rng>,
) -> CellResult {
    let (n, h) = settings.steps_at(p, origin.spin);
    let r2_0 = y[0] * y[0] + y[1] * y[1];
    if let Some(r) = starts_beyond(r2_0, settings) {
        return r;
    }
    let bounds = Bounds::new(p, settings.model, settings.cutoff);
    let etd4 = etd::coefficients(sys, h);
    let rates = sys.rates();
    let heun: [ExpHeunCoeffs; N] = std::array::from_fn(|i| ExpHeunCoeffs::new(rates[i], h));
    // an exponential scheme takes its first interval in graded sub-steps (etd::Layer)
    let layer = rates.iter().any(|&r| r > 0.0).then(|| etd::Layer::new(sys, h));
    let mut r2_prev = r2_0;
    let mut rng = rng;
    // `decide` ends the run at step n at the latest (n ≥ 1)
    let mut k = 0;
    loop {
        k += 1;
        match (rng.as_deref_mut(), &layer) {
            (Some(g), Some(l)) if k == 1 => l.exp_heun(sys, &mut y, g),
            (Some(g), _) => exp_heun_step(sys, &heun, &mut y, h, g),
            (None, Some(l)) if k == 1 => l.etdrk4(sys, &mut y),
            (None, _) => {
                etdrk4_step(sys, &etd4, &mut y, h);
                sys.project(&mut y);
            }
        }
        let r2 = y[0] * y[0] + y[1] * y[1];
        let valid = || all_finite(&y) && sys.physical(&bounds, &origin, &y, r2.sqrt(), r2_prev.sqrt(), h);
        if let Some(r) = decide(k, n, h, r2_prev, r2, settings, valid) {
            return r;
        }
        r2_prev = r2;
    }
}

/// One inertial cell from its rest-frame state, in the relative variables of the maps.
pub(crate) fn classify_inertial(
    p: &Params,
    u0: &[f64; 8],
    settings: &ClassifySettings,
    rng: Option<&mut Rng>,
) -> CellResult {
    let bounds = Bounds::new(p, ModelKind::Inertial, settings.cutoff);
    // the map's common step fixes the variables, as the batched kernel has them
    let rel = Relative::new(p, settings.steps(p).1);
    classify_state(&rel, p, rel.from_rest(u0), bounds.start(u0), settings, rng)
}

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

/// The fixed step one cell takes (None for dopri5): the map's, or its own where its start spins
/// faster (step_limit::start_rate).
pub fn cell_step(p: &Params, ic: &Initial, settings: &ClassifySettings) -> Option<StepChoice> {
    let spin = match settings.model {
        ModelKind::Inertial => {
            Bounds::new(p, settings.model, settings.cutoff).start(&Inertial::new(*p).initial_state(ic)).spin
        }
        ModelKind::Overdamped => 0.0,
    };
    settings.step_at(p, spin)
}

/// Classify one initial condition; `stream` picks the noise stream (the cell index in a map).
pub fn classify(p: &Params, ic: &Initial, settings: &ClassifySettings, stream: u64) -> Result<CellResult, FieldError> {
    p.validate()?;
    ic.validate()?;
    settings.validate_for(p)?;
    Ok(classify_unchecked(p, ic, settings, stream))
}

fn classify_unchecked(p: &Params, ic: &Initial, settings: &ClassifySettings, stream: u64) -> CellResult {
    let orbits = (settings.model == ModelKind::Overdamped).then(|| orbit::Orbits::new(p));
    classify_realization(p, ic, settings, stream, 0, orbits.as_ref())
}

/// The seed of realisation r of a noisy cell: realisation 0 is the map's single noisy run, and
/// realisation r draws from `Rng::stream(seed + r·φ64, cell)`, so the first K of them are the
/// same for any larger K (a probability map refines by adding realisations).
fn realization_seed(seed: u64, r: u32) -> u64 {
    seed.wrapping_add((r as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15))
}

fn classify_realization(
    p: &Params,
    ic: &Initial,
    settings: &ClassifySettings,
    stream: u64,
    r: u32,
    orbit: Option<&orbit::Orbits>,
) -> CellResult {
    let mut rng = p.has_noise().then(|| Rng::stream(realization_seed(p.seed, r), stream));
    match (settings.model, settings.resolved(p)) {
        (ModelKind::Inertial, MapMethod::Dopri5) => {
            // the adaptive kernel on one cell: its result is the map cell's (no shortcut)
            let sys = Inertial::new(*p);
            let mut out = None;
            let mut given = false;
            batch::run_cells(
                p,
                settings,
                &early::Certificates::new(p, settings.cutoff, settings.t_end, EarlyStop::OFF),
                || (!std::mem::replace(&mut given, true)).then_some(0),
                |_| sys.initial_state(ic),
                |_| true,
                |_, r| out = Some(r),
            );
            out.expect("the kernel decides every cell it is given")
        }
        (ModelKind::Inertial, MapMethod::Etdrk4) => {
            classify_inertial(p, &Inertial::new(*p).initial_state(ic), settings, rng.as_mut())
        }
        // (`resolved` never gives `auto`)
        (ModelKind::Inertial, MapMethod::Rk4 | MapMethod::Auto) => {
            let sys = Inertial::new(*p);
            let u0 = sys.initial_state(ic);
            let origin = Bounds::new(p, ModelKind::Inertial, settings.cutoff).start(&u0);
            classify_state(&sys, p, u0, origin, settings, rng.as_mut())
        }
        // the exact shortcut: the orbit of the invariant decides a noise-free cell (orbit.rs)
        (ModelKind::Overdamped, _) if rng.is_none() && settings.early.settle && orbit.is_some() => {
            match orbit.and_then(|o| o.decide(ic, settings)) {
                Some(c) => c,
                None => classify_realization(
                    p,
                    ic,
                    &ClassifySettings { early: EarlyStop::OFF, ..*settings },
                    stream,
                    r,
                    None,
                ),
            }
        }
        (ModelKind::Overdamped, MapMethod::Dopri5) => adaptive_overdamped(p, ic, settings),
        (ModelKind::Overdamped, MapMethod::Etdrk4 | MapMethod::Rk4 | MapMethod::Auto) => {
            let sys = Overdamped::new(*p);
            classify_state(&sys, p, sys.initial_state(ic), Start::default(), settings, rng.as_mut())
        }
    }
}

/// One overdamped cell with adaptive DP5 at the settings' rtol (absolute: `adaptive::ATOL_PER_RTOL`
/// of it) and steps of at most `adaptive::H_MAX`, checked against the bounds at every step; the
/// escape time interpolated linearly in R within the step, as the fixed-step paths do.
fn adaptive_overdamped(p: &Params, ic: &Initial, settings: &ClassifySettings) -> CellResult {
    use crate::integrate::{Dopri5, Tolerances};
    let sys = Overdamped::new(*p);
    let y0 = sys.initial_state(ic);
    let r2_0 = y0[0] * y0[0] + y0[1] * y0[1];
    if let Some(r) = starts_beyond(r2_0, settings) {
        return r;
    }
    let bounds = Bounds::new(p, ModelKind::Overdamped, settings.cutoff);
    let tol = Tolerances { rtol: settings.rtol, atol: settings.rtol * adaptive::ATOL_PER_RTOL };
    let mut d = Dopri5::new(0.0, y0, tol);
    d.h_max = adaptive::H_MAX;
    let rc = settings.cutoff;
    let mut r_prev = r2_0.sqrt();
    let fail = |t: f64, steps: u64| CellResult { outcome: Outcome::Failed, value: t, r_final: 0.0, steps };
    while d.t < settings.t_end {
        let steps = d.stats.accepted + d.stats.rejected;
        if d.step(&sys, settings.t_end).is_err() || steps >= adaptive::MAX_ATTEMPTS {
            return fail(d.t, steps);
        }
        let y = d.y;
        let r = y[0].hypot(y[1]);
        let h = d.t - d.t_prev();
        if !(all_finite(&y) && bounds.overdamped(y[od::C], y[od::S], r, r_prev, h)) {
            return fail(d.t, d.stats.accepted + d.stats.rejected);
        }
        if r > rc {
            let t_esc = d.t_prev() + h * (rc - r_prev) / (r - r_prev);
            return CellResult {
                outcome: Outcome::Escaped,
                value: t_esc,
                r_final: r,
                steps: d.stats.accepted + d.stats.rejected,
            };
        }
        r_prev = r;
    }
    CellResult {
        outcome: Outcome::Confined,
        value: r_prev,
        r_final: r_prev,
        steps: d.stats.accepted + d.stats.rejected,
    }
}

/// The (φ_int, R_int) grid of a phase diagram: nx columns in φ, ny rows in R, cell centres.
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Grid {
    pub nx: u32,
    pub ny: u32,
    pub phi_min: f64,
    pub phi_max: f64,
    pub r_min: f64,
    pub r_max: f64,
    /// θ_int of every cell (the paper: 0)
    pub theta0: f64,
    pub init_velocity: InitVelocity,
}

impl Default for Grid {
    fn default() -> Self {
        Grid {
            nx: 128,
            ny: 128,
            phi_min: -std::f64::consts::PI,
            phi_max: std::f64::consts::PI,
            r_min: 0.0,
            r_max: 10.0,
            theta0: 0.0,
            init_velocity: InitVelocity::Rest,
        }
    }
}

/// Largest grid side.
pub const GRID_MAX: u32 = schema::grid::SIDE_MAX;

impl Grid {
    pub fn validate(&self) -> Result<(), FieldError> {
        for (field, n) in [("nx", self.nx), ("ny", self.ny)] {
            if n == 0 || n > GRID_MAX {
                return Err(FieldError { field, value: n.to_string(), allowed: "an integer in [1, 4096]" });
            }
        }
        use schema::grid::{PHI_MAX, PHI_MIN, R_MAX_, R_MIN, THETA0};
        PHI_MIN.check(self.phi_min)?;
        PHI_MAX.check(self.phi_max)?;
        if !(self.phi_max > self.phi_min) {
            return Err(FieldError { field: "phi_max", value: format!("{}", self.phi_max), allowed: PHI_MAX.allowed });
        }
        R_MIN.check(self.r_min)?;
        R_MAX_.check(self.r_max)?;
        if !(self.r_max > self.r_min) {
            return Err(FieldError { field: "r_max", value: format!("{}", self.r_max), allowed: R_MAX_.allowed });
        }
        THETA0.check(self.theta0)
    }

    /// φ_int at the centre of column j: φ_j = φ_min + (j + ½)Δφ.
    pub fn phi(&self, col: u32) -> f64 {
        self.phi_min + (col as f64 + 0.5) * (self.phi_max - self.phi_min) / self.nx as f64
    }

    /// R_int at the centre of row i: R_i = R_min + (i + ½)ΔR (row 0 = smallest R).
    pub fn r(&self, row: u32) -> f64 {
        self.r_min + (row as f64 + 0.5) * (self.r_max - self.r_min) / self.ny as f64
    }

    pub fn initial(&self, col: u32, row: u32) -> Initial {
        Initial { r0: self.r(row), theta0: self.theta0, phi0: self.phi(col), init_velocity: self.init_velocity }
    }
}

/// A rectangular block of the grid.
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct TileRect {
    pub col0: u32,
    pub row0: u32,
    pub cols: u32,
    pub rows: u32,
}

impl TileRect {
    pub fn whole(g: &Grid) -> Self {
        TileRect { col0: 0, row0: 0, cols: g.nx, rows: g.ny }
    }

    pub fn validate(&self, g: &Grid) -> Result<(), FieldError> {
        let bad =
            |field, value: u32| FieldError { field, value: value.to_string(), allowed: "a block inside the grid" };
        if self.cols == 0 || self.col0 as u64 + self.cols as u64 > g.nx as u64 {
            return Err(bad("cols", self.cols));
        }
        if self.rows == 0 || self.row0 as u64 + self.rows as u64 > g.ny as u64 {
            return Err(bad("rows", self.rows));
        }
        Ok(())
    }

    pub fn len(&self) -> usize {
        self.cols as usize * self.rows as usize
    }

    /// The cell centres of the block in `grid`: φ_int of each column and R_int of each row.
    pub fn centres(&self, grid: &Grid) -> (Vec<f64>, Vec<f64>) {
        (
            (self.col0..self.col0 + self.cols).map(|c| grid.phi(c)).collect(),
            (self.row0..self.row0 + self.rows).map(|i| grid.r(i)).collect(),
        )
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// A computed tile, row-major within the block.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Tile {
    pub codes: Vec<u8>,
    pub values: Vec<f64>,
    pub steps: u64,
}

/// A tile in progress: the caller runs it in chunks and can drop it between chunks.
pub struct TileJob {
    p: Params,
    grid: Grid,
    rect: TileRect,
    settings: ClassifySettings,
    /// the early-stopping certificates, worked out once per tile (they need the limit cycles)
    certificates: early::Certificates,
    /// the cells of the current level (refinement), or None: every cell in order
    order: Option<(Refinement, Vec<u32>)>,
    /// the next position in the order
    next: usize,
    finished: usize,
    /// cells given a code from their neighbours without being integrated (refinement)
    pub filled: usize,
    pub tile: Tile,
}

impl TileJob {
    /// The cell centres of the tile: φ_int of each column and R_int of each row.
    pub fn centres(&self) -> (Vec<f64>, Vec<f64>) {
        self.rect.centres(&self.grid)
    }

    pub fn new(p: &Params, grid: &Grid, rect: &TileRect, settings: &ClassifySettings) -> Result<Self, FieldError> {
        p.validate()?;
        grid.validate()?;
        rect.validate(grid)?;
        settings.validate_for(p)?;
        let n = rect.len();
        let order = (settings.refine > 1).then(|| {
            let mut r = Refinement::new(rect, settings.refine);
            let first = r.first_level();
            (r, first)
        });
        Ok(TileJob {
            p: *p,
            grid: *grid,
            rect: *rect,
            settings: *settings,
            certificates: early::Certificates::new(p, settings.cutoff, settings.t_end, settings.early),
            order,
            next: 0,
            finished: 0,
            filled: 0,
            tile: Tile { codes: vec![0; n], values: vec![0.0; n], steps: 0 },
        })
    }

    pub fn cells_done(&self) -> usize {
        self.finished
    }

    pub fn is_done(&self) -> bool {
        self.finished >= self.rect.len()
    }

    /// Compute cells until at least `step_budget` integration steps are spent or the tile is
    /// complete; every cell started is finished. Returns true when the tile is complete.
    pub fn run(&mut self, step_budget: u64) -> bool {
        let start = self.tile.steps;
        loop {
            let level_len = self.order.as_ref().map_or(self.rect.len(), |(_, l)| l.len());
            if self.next < level_len {
                let spent = self.tile.steps - start;
                if spent >= step_budget {
                    break;
                }
                self.run_level(step_budget - spent);
                continue;
            }
            // this level is complete: the next one, if refining
            let Some((refinement, list)) = self.order.as_mut() else {
                break;
            };
            let mut filled = 0;
            match refinement.next_level(&mut self.tile.codes, &mut self.tile.values, &mut filled) {
                Some(l) => {
                    *list = l;
                    self.next = 0;
                    self.filled += filled;
                    self.finished += filled;
                }
                None => break,
            }
        }
        self.is_done()
    }

    /// Cells of the current level, from `next` on, until about `step_budget` steps are spent.
    fn run_level(&mut self, step_budget: u64) {
        let list: Option<&[u32]> = self.order.as_ref().map(|(_, l)| l.as_slice());
        let level_len = list.map_or(self.rect.len(), |l| l.len());
        let cell = |i: usize| list.map_or(i, |l| l[i] as usize);
        let batched = self.settings.model == ModelKind::Inertial && !self.p.has_noise();
        let (grid, rect) = (self.grid, self.rect);
        let position = |k: usize| (rect.col0 + k as u32 % rect.cols, rect.row0 + k as u32 / rect.cols);
        if batched {
            let sys = Inertial::new(self.p);
            let mut next = self.next;
            let tile = &mut self.tile;
            let mut finished = 0usize;
            batch::run_cells(
                &self.p,
                &self.settings,
                &self.certificates,
                || {
                    let i = next;
                    next += 1;
                    (i < level_len).then(|| cell(i))
                },
                |k| {
                    let (col, row) = position(k);
                    sys.initial_state(&grid.initial(col, row))
                },
                |steps| steps < step_budget,
                |k, r| {
                    tile.codes[k] = r.outcome as u8;
                    tile.values[k] = r.value;
                    tile.steps += r.steps;
                    finished += 1;
                },
            );
            self.next = next.min(level_len);
            self.finished += finished;
        } else {
            let start = self.tile.steps;
            while self.next < level_len && self.tile.steps - start < step_budget {
                let k = cell(self.next);
                let (col, row) = position(k);
                let stream = row as u64 * self.grid.nx as u64 + col as u64;
                let c = classify_unchecked(&self.p, &self.grid.initial(col, row), &self.settings, stream);
                self.tile.codes[k] = c.outcome as u8;
                self.tile.values[k] = c.value;
                self.tile.steps += c.steps;
                self.next += 1;
                self.finished += 1;
            }
        }
    }
}

/// The confinement probability of every cell of a noisy map over realisations
/// `r_from..r_to` (issue #15, `rototaxis phase-diagram --realizations K`): per cell, the
/// realisations confined at T and those that did not fail. Without noise every realisation is
/// the same run. Also the integration steps spent.
#[cfg(not(target_arch = "wasm32"))]
pub fn realizations(
    p: &Params,
    grid: &Grid,
    settings: &ClassifySettings,
    r_from: u32,
    r_to: u32,
    threads: usize,
) -> Result<(Vec<(u32, u32)>, u64), FieldError> {
    use rayon::prelude::*;
    p.validate()?;
    grid.validate()?;
    settings.validate_for(p)?;
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().map_err(|_| FieldError {
        field: "threads",
        value: threads.to_string(),
        allowed: "a thread count this machine can start",
    })?;
    let cells: Vec<(u32, u32, u64)> = pool.install(|| {
        (0..grid.nx * grid.ny)
            .into_par_iter()
            .map(|k| {
                realization::count_cell(p, &grid.initial(k % grid.nx, k / grid.nx), settings, k as u64, r_from..r_to)
            })
            .collect()
    });
    Ok((cells.iter().map(|&(c, n, _)| (c, n)).collect(), cells.iter().map(|c| c.2).sum()))
}

/// A whole tile at once.
pub fn compute_tile(p: &Params, grid: &Grid, rect: &TileRect, settings: &ClassifySettings) -> Result<Tile, FieldError> {
    let mut job = TileJob::new(p, grid, rect, settings)?;
    job.run(u64::MAX);
    Ok(job.tile)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_start_beyond_the_cutoff_has_escaped_before_any_step() {
        let p = Params::default();
        let s = ClassifySettings { t_end: 10.0, ..ClassifySettings::default() };
        let at = |r0: f64| classify(&p, &Initial { r0, ..Initial::default() }, &s, 0).unwrap();
        let beyond = at(60.0);
        assert_eq!((beyond.outcome, beyond.value, beyond.steps), (Outcome::Escaped, 0.0, 0));
        assert!((beyond.r_final - 60.0).abs() < 1e-12, "{beyond:?}");
        // on the cut-off itself a start is not beyond it: it is integrated
        assert!(at(s.cutoff).steps > 0);
        assert!(at(49.0).steps > 0);
    }

    #[test]
    fn steps_are_the_ceiling_of_t_over_dt_whatever_the_rounding() {
        let steps = |t_end: f64, dt: f64| steps_of(t_end, dt);
        // exact ratios: no extra step
        assert_eq!(steps(1.0, 0.5), (2, 0.5));
        assert_eq!(steps(200.0, 0.25), (800, 0.25));
        // a ratio that rounds a hair above an integer is still that integer of steps
        let mut above = 0;
        for k in 1..2000 {
            let (t, dt) = (k as f64 * 0.05, 0.05);
            let ratio = t / dt;
            let (n, h) = steps(t, dt);
            assert_eq!(n, k as u64, "T = {t}, dt = {dt}, T/dt = {ratio:e}");
            assert!(h <= dt * (1.0 + 1e-12) && (h * n as f64 - t).abs() < 1e-9 * t);
            if ratio > k as f64 {
                above += 1;
            }
        }
        assert!(above > 0, "no ratio above its integer: the case is not exercised");
        // a ratio between integers takes the next one, with a smaller step
        let (n, h) = steps(1.0, 0.3);
        assert_eq!(n, 4);
        assert!((h - 0.25).abs() < 1e-15);
    }

    #[test]
    fn at_most_1e9_steps_the_bound_itself_allowed() {
        // dt = 2⁻¹³ and T = 1e9 dt are exact in binary: T/dt is exactly 1e9
        let dt = 2f64.powi(-13);
        let t = 1e9 * dt;
        let s = |t_end: f64| ClassifySettings { t_end, dt, ..ClassifySettings::default() };
        assert_eq!(t / dt, 1e9);
        assert!(s(t).validate().is_ok());
        let e = s(t * (1.0 + 1e-15)).validate().unwrap_err();
        assert_eq!(e.field, "t");
        assert!(e.to_string().contains("at most 1e9 steps of dt"), "{e}");
    }
}
