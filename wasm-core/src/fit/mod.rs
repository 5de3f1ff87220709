//! Fitting the model to a measured track: the free parameters of eqs. (1)–(2) or of
//! the overdamped eqs. (5)–(6), and the swimmer's initial state with them, by multiple shooting
//! and Levenberg–Marquardt on banded normal equations (lm.rs says why not a crate's).
//!
//! The track is cut into windows, each shot from a fitted state of its own; the residuals are
//! the data's misfit, in units of the measurement noise, and the jumps between one window's end
//! and the next window's start, weighted `CONTINUITY` times more (a penalty that makes the
//! windows one trajectory at the optimum: a noise-free track is fitted exactly). The noise σ of
//! the positions (and σ_φ of φ, when the track has it) is estimated from the residuals and the
//! fit repeated with it, so the standard errors from the Jacobian at the optimum are in the
//! data's own units. Several starts; the best likelihood wins. A fit whose misfit stands far
//! above the track's own noise (its third differences: no model needed) did not follow the
//! track: it is fitted again with windows half as long, and if it still does not follow, says so.

pub mod free;
pub mod kalman;
pub mod lm;
pub mod outcome;
pub mod report;
pub mod shoot;
pub mod track;

use nalgebra::{DMatrix, DVector};

use crate::models::Inertial;
use crate::params::{InitVelocity, Initial, ModelKind, Params};
use free::Free;
use shoot::{simulate, state_dim, substep};
use track::Track;

/// How much more a jump between windows weighs than a sample's misfit, at the end of the
/// continuation: the fit starts with the windows loosely tied (each one near its own data, a
/// smoother landscape than one long shot) and ties them tighter in steps.
pub const CONTINUITY: [f64; 3] = [10.0, 100.0, 1e3];
/// The substep while the windows are being tied, and at the end (shoot::H_ACCURACY).
const H_COARSE: f64 = 0.02;
/// The default window's duration, in units of 1/ω: short enough that a window shot from a rough
/// first guess stays near its data.
pub const WINDOW_T: f64 = 2.5;
/// The half-width of the local quadratic the first guesses of velocity and heading come from.
const GUESS_SPAN: f64 = 0.3;
/// A fit follows the track when its σ is at most this many times the noise the track's third
/// differences show (`noise_from_differences`, an upper bound of the true noise).
const FOLLOWS: f64 = 2.0;
/// How often a fit that does not follow the track is tried again, each time with windows half
/// as long (where the windows were not given).
const WINDOW_HALVINGS: usize = 2;
/// The integrator's error (`model_error`) may be at most this share of σ; above it the substep
/// is halved, `SUBSTEP_HALVINGS` times at most (H_ACCURACY / 4: 256 times less error).
const MODEL_ERROR_SHARE: f64 = 0.1;
const SUBSTEP_HALVINGS: usize = 2;
/// Rounds of (estimate σ and σ_φ, fit again with their ratio) on a track with φ.
const NOISE_ROUNDS: usize = 2;
/// The optimiser's budget: this many evaluations per unknown and run.
const PATIENCE: usize = 30;
/// The budget of each start on the first stage: a start that has not settled by then is far
/// from the best (a start that wanders off costs this much, not the whole budget); the best
/// then goes on with the whole budget.
const START_PATIENCE: usize = 2;
/// The largest step of a parameter fitted as its logarithm, in one iteration (a factor e^0.7 = 2):
/// a log-parameter does not leap decades in the first iterations. The others (μ̃, v0, ω, M):
/// this fraction of max(|value|, 0.1).
const MAX_STEP: f64 = 0.7;

/// What to fit.
#[derive(Debug, Clone)]
pub struct FitSpec {
    pub model: ModelKind,
    pub free: Vec<Free>,
    /// every parameter's value: the fixed ones as they stay, the free ones' first guess
    pub base: Params,
    /// shooting windows; None: one per `WINDOW_T` of the track, each with at least 4 samples
    pub windows: Option<usize>,
    /// starts of the optimiser (the first at `base`, the others scaled from it)
    pub starts: usize,
}

/// One model's fit.
#[derive(Debug, Clone)]
pub struct ModelFit {
    pub model: ModelKind,
    pub free: Vec<Free>,
    /// every parameter, the free ones at their estimates
    pub params: Params,
    pub estimates: Vec<f64>,
    pub standard_errors: Vec<f64>,
    /// of the free parameters, in the order of `free`
    pub correlation: Vec<Vec<f64>>,
    pub sigma: f64,
    pub sigma_phi: Option<f64>,
    pub log_likelihood: f64,
    pub aic: f64,
    pub bic: f64,
    /// parameters, initial state and noise levels: AIC's and BIC's k
    pub fitted_quantities: usize,
    pub converged: bool,
    pub termination: String,
    pub evaluations: usize,
    pub windows: usize,
    pub starts: usize,
    /// the fitted state at the first sample (`shoot::state_dim`) and its standard errors
    pub initial: Vec<f64>,
    pub initial_se: Vec<f64>,
    /// the model at each sample (x, y, φ), each window from its own fitted start
    pub fitted: Vec<[f64; 3]>,
    /// data minus model at each sample (x, y, and φ wrapped to (−π, π], NaN without φ)
    pub residuals: Vec<[f64; 3]>,
    /// the largest jump between one window's end and the next one's start, in units of l
    pub continuity: f64,
    /// the noise of the positions (and of φ) from the track's third differences, no model
    /// needed (`noise_from_differences`)
    pub data_noise: (f64, Option<f64>),
    /// σ (and σ_φ) at most `FOLLOWS` times `data_noise`: the model follows the track
    pub follows: bool,
    /// a positive parameter that stopped at the end of its range (`schema::PARAM_MAX`)
    pub at_range_edge: Option<Free>,
}

fn wrap(a: f64) -> f64 {
    a - std::f64::consts::TAU * (a / std::f64::consts::TAU).round()
}

/// The shooting problem the optimiser sees: unknowns [free coordinates, window states].
struct Shooting<'a> {
    model: ModelKind,
    free: &'a [Free],
    base: Params,
    track: &'a Track,
    /// sample ranges [a, b]: window k runs from sample a to sample b = the next window's a
    windows: Vec<(usize, usize)>,
    /// the largest radius of each window's samples (its substep's stiffness and pendulum)
    r_max: Vec<f64>,
    sigma: f64,
    sigma_phi: f64,
    /// the weight of the jumps between windows (a step of `CONTINUITY`)
    tie: f64,
    /// the largest substep (1/ω units)
    accuracy: f64,
    x: DVector<f64>,
}

impl Shooting<'_> {
    fn d(&self) -> usize {
        state_dim(self.model)
    }

    fn per_sample(&self) -> usize {
        if self.track.phi.is_some() {
            3
        } else {
            2
        }
    }

    fn params_at(&self, x: &DVector<f64>) -> Params {
        let mut p = self.base;
        for (k, f) in self.free.iter().enumerate() {
            f.set(&mut p, f.from_coord(x[k]));
        }
        p
    }

    fn state<'x>(&self, x: &'x DVector<f64>, k: usize) -> &'x [f64] {
        let at = self.free.len() + k * self.d();
        &x.as_slice()[at..at + self.d()]
    }

    /// The samples whose misfit window k holds: its own, the last window its end too.
    fn own(&self, k: usize) -> std::ops::Range<usize> {
        let (a, b) = self.windows[k];
        a..if k + 1 == self.windows.len() { b + 1 } else { b }
    }

    fn block_rows(&self, k: usize) -> usize {
        self.own(k).len() * self.per_sample() + if k + 1 < self.windows.len() { self.d() } else { 0 }
    }

    /// Window k's residual rows: its samples' misfits, then its jump to the next window's start.
    fn block(&self, p: &Params, h: f64, k: usize, s: &[f64], next: Option<&[f64]>) -> Option<Vec<f64>> {
        let (a, b) = self.windows[k];
        let d = self.d();
        let states = simulate(self.model, p, s, &self.track.t[a..=b], h)?;
        let phi_at = if self.model == ModelKind::Inertial { 4 } else { 2 };
        let mut rows = Vec::with_capacity(self.block_rows(k));
        for i in self.own(k) {
            let u = &states[(i - a) * d..(i - a + 1) * d];
            rows.push((self.track.x[i] - u[0]) / self.sigma);
            rows.push((self.track.y[i] - u[1]) / self.sigma);
            if let Some(phi) = &self.track.phi {
                rows.push(wrap(phi[i] - u[phi_at]) / self.sigma_phi);
            }
        }
        if let Some(n) = next {
            let end = &states[(b - a) * d..];
            for c in 0..d {
                // φ only matters modulo 2π (the equations hold cos φ and sin φ): a next window that
                // starts a turn later is the same trajectory
                let jump = if c == phi_at { wrap(end[c] - n[c]) } else { end[c] - n[c] };
                rows.push(jump * self.tie / self.sigma);
            }
        }
        Some(rows)
    }

    fn residuals_at(&self, x: &DVector<f64>) -> Option<DVector<f64>> {
        let p = self.params_at(x);
        if p.validate().is_err() {
            return None;
        }
        let mut all = Vec::new();
        for k in 0..self.windows.len() {
            let next = (k + 1 < self.windows.len()).then(|| self.state(x, k + 1));
            let h = substep(&p, self.model, self.r_max[k], self.accuracy);
            all.extend(self.block(&p, h, k, self.state(x, k), next)?);
        }
        Some(DVector::from_vec(all))
    }

    /// Central differences: a parameter's column from every window, a window state's from its
    /// own window and (exactly) the previous window's jump.
    fn jacobian_at(&self, x: &DVector<f64>) -> Option<DMatrix<f64>> {
        let rows: usize = (0..self.windows.len()).map(|k| self.block_rows(k)).sum();
        let n = x.len();
        let mut jac = DMatrix::zeros(rows, n);
        let step = |v: f64| 1e-6 * v.abs().max(1.0);
        for j in 0..self.free.len() {
            let h = step(x[j]);
            let (mut xp, mut xm) = (x.clone(), x.clone());
            xp[j] += h;
            xm[j] -= h;
            // central differences; one-sided at the edge of a parameter's range (μ̃ = ±1)
            let col = match (self.residuals_at(&xp), self.residuals_at(&xm)) {
                (Some(rp), Some(rm)) => (rp - rm) / (2.0 * h),
                (Some(rp), None) => (rp - self.residuals_at(x)?) / h,
                (None, Some(rm)) => (self.residuals_at(x)? - rm) / h,
                (None, None) => return None,
            };
            jac.set_column(j, &col);
        }
        let p = self.params_at(x);
        let d = self.d();
        let mut offset = 0;
        for k in 0..self.windows.len() {
            let hs = substep(&p, self.model, self.r_max[k], self.accuracy);
            let next = (k + 1 < self.windows.len()).then(|| self.state(x, k + 1));
            for c in 0..d {
                let j = self.free.len() + k * d + c;
                let h = step(x[j]);
                let mut s = self.state(x, k).to_vec();
                s[c] += h;
                let plus = self.block(&p, hs, k, &s, next)?;
                s[c] -= 2.0 * h;
                let minus = self.block(&p, hs, k, &s, next)?;
                for (r, (a, b)) in plus.iter().zip(&minus).enumerate() {
                    jac[(offset + r, j)] = (a - b) / (2.0 * h);
                }
                // the previous window's jump (end − this start) falls as this start rises
                if k > 0 {
                    let jump_row = offset - d + c;
                    jac[(jump_row, j)] = -self.tie / self.sigma;
                }
            }
            offset += self.block_rows(k);
        }
        Some(jac)
    }
}

impl lm::Problem for Shooting<'_> {
    fn residuals(&self, x: &DVector<f64>) -> Option<DVector<f64>> {
        self.residuals_at(x)
    }

    fn jacobian(&self, x: &DVector<f64>) -> Option<DMatrix<f64>> {
        self.jacobian_at(x)
    }

    /// A parameter's column reaches every row; a window state's, its own window's rows and the
    /// previous window's jump.
    fn bands(&self) -> Vec<(usize, usize)> {
        let rows: usize = (0..self.windows.len()).map(|k| self.block_rows(k)).sum();
        let mut bands = vec![(0, rows); self.free.len()];
        let mut offset = 0;
        for k in 0..self.windows.len() {
            let from = if k > 0 { offset - self.d() } else { 0 };
            bands.extend(std::iter::repeat_n((from, offset + self.block_rows(k)), self.d()));
            offset += self.block_rows(k);
        }
        bands
    }

    fn max_step(&self) -> Vec<f64> {
        let mut m: Vec<f64> = self
            .free
            .iter()
            .enumerate()
            .map(|(j, f)| if f.positive() { MAX_STEP } else { MAX_STEP * self.x[j].abs().max(0.1) })
            .collect();
        m.resize(self.x.len(), f64::INFINITY);
        m
    }
}

/// Minimise from the problem's unknowns, `patience` evaluations per unknown at most; the
/// unknowns become the result where it could be evaluated.
fn solve(problem: &mut Shooting, patience: usize) -> lm::Report {
    let report = lm::minimize(problem, problem.x.clone(), patience * (problem.x.len() + 1));
    if report.cost.is_finite() {
        problem.x.copy_from(&report.x);
    }
    report
}

/// The windows of a track: `k` of about equal duration, each with at least 4 samples.
fn cut(track: &Track, k: usize) -> Vec<(usize, usize)> {
    let n = track.len();
    let k = k.clamp(1, ((n - 1) / 3).max(1));
    let (t0, t1) = (track.t[0], track.t[n - 1]);
    let mut bounds = vec![0];
    for w in 1..k {
        let target = t0 + (t1 - t0) * w as f64 / k as f64;
        let i = track.t.partition_point(|&t| t < target);
        if i >= bounds.last().unwrap() + 3 && i + 3 < n {
            bounds.push(i);
        }
    }
    bounds.push(n - 1);
    bounds.windows(2).map(|w| (w[0], w[1])).collect()
}

/// Velocity and acceleration at sample i: a quadratic fitted by least squares to the samples
/// within `GUESS_SPAN` of it (at least two on each side where the track has them).
fn local_derivatives(track: &Track, i: usize) -> [f64; 4] {
    let n = track.len();
    let (mut lo, mut hi) = (i, i);
    while lo > 0 && (track.t[i] - track.t[lo - 1] <= GUESS_SPAN || i - lo < 2) {
        lo -= 1;
    }
    while hi + 1 < n && (track.t[hi + 1] - track.t[i] <= GUESS_SPAN || hi - i < 2) {
        hi += 1;
    }
    // normal equations of c0 + c1 τ + c2 τ², τ = t_j − t_i
    let mut a = nalgebra::Matrix3::<f64>::zeros();
    let (mut bx, mut by) = (nalgebra::Vector3::<f64>::zeros(), nalgebra::Vector3::<f64>::zeros());
    for j in lo..=hi {
        let tau = track.t[j] - track.t[i];
        let basis = nalgebra::Vector3::new(1.0, tau, tau * tau);
        a += basis * basis.transpose();
        bx += basis * track.x[j];
        by += basis * track.y[j];
    }
    match a.try_inverse() {
        Some(inv) => {
            let (cx, cy) = (inv * bx, inv * by);
            [cx[1], cy[1], 2.0 * cx[2], 2.0 * cy[2]]
        }
        None => [0.0; 4],
    }
}

/// A first guess of the state at sample i from the data and the parameters' guess: the position,
/// the velocity of a local quadratic, and φ from the track or else from eq. (1) solved for the
/// heading, n̂ ∝ m R̈ + γ(Ṙ − ω × R) (eq. 5's Ṙ − ω × R for the overdamped model); φ̇ from the
/// headings either side.
fn guess_state(model: ModelKind, track: &Track, p: &Params, i: usize) -> Vec<f64> {
    let n = track.len();
    let heading = |i: usize| match &track.phi {
        Some(phi) => phi[i],
        None => {
            let [vx, vy, ax, ay] = local_derivatives(track, i);
            let inertia = if model == ModelKind::Inertial { p.m / p.gamma } else { 0.0 };
            libm::atan2(inertia * ay + vy - p.omega * track.x[i], inertia * ax + vx + p.omega * track.y[i])
        }
    };
    let phi = heading(i);
    match model {
        ModelKind::Overdamped => vec![track.x[i], track.y[i], phi],
        ModelKind::Inertial => {
            let [vx, vy, ..] = local_derivatives(track, i);
            let (a, b) = (i.saturating_sub(1), (i + 1).min(n - 1));
            let w = wrap(heading(b) - heading(a)) / (track.t[b] - track.t[a]);
            vec![track.x[i], track.y[i], vx, vy, phi, w]
        }
    }
}

/// The values each start takes for the free parameters: the first as given, the others scaled.
fn start_values(free: &[Free], base: &Params, start: usize) -> Vec<f64> {
    const FACTORS: [f64; 7] = [1.0, 0.5, 2.0, 0.7, 1.4, 0.35, 2.8];
    free.iter()
        .enumerate()
        .map(|(j, f)| {
            let v = f.get(base);
            if start == 0 {
                return v;
            }
            let g = FACTORS[(start + j) % FACTORS.len()];
            match f {
                Free::Mu => (v * g).clamp(-1.0, 1.0),
                Free::TorqueM => v * g + (g - 1.0) * 0.1,
                _ => v * g,
            }
        })
        .collect()
}

/// Fit each window's state to its own samples, the parameters held at their first guess.
fn fit_states(problem: &mut Shooting) {
    let d = problem.d();
    let n_free = problem.free.len();
    let p = problem.params_at(&problem.x);
    for k in 0..problem.windows.len() {
        let (a, b) = problem.windows[k];
        let part = Track {
            t: problem.track.t[a..=b].to_vec(),
            x: problem.track.x[a..=b].to_vec(),
            y: problem.track.y[a..=b].to_vec(),
            phi: problem.track.phi.as_ref().map(|phi| phi[a..=b].to_vec()),
            ignored: vec![],
        };
        let at = n_free + k * d;
        let one = Shooting {
            model: problem.model,
            free: &[],
            base: p,
            track: &part,
            windows: vec![(0, b - a)],
            r_max: vec![problem.r_max[k]],
            sigma: 1.0,
            sigma_phi: 1.0,
            tie: 0.0,
            accuracy: H_COARSE,
            x: DVector::from_column_slice(&problem.x.as_slice()[at..at + d]),
        };
        let mut one = one;
        if solve(&mut one, PATIENCE).cost.is_finite() {
            problem.x.as_mut_slice()[at..at + d].copy_from_slice(one.x.as_slice());
        }
    }
}

/// The sums of squares of the raw misfits: positions (both coordinates) and φ.
fn raw_misfit(fit: &Shooting, res: &DVector<f64>) -> (f64, f64) {
    let (mut pos, mut phi) = (0.0, 0.0);
    let mut r = 0;
    for k in 0..fit.windows.len() {
        for _ in fit.own(k) {
            let (ex, ey) = (res[r] * fit.sigma, res[r + 1] * fit.sigma);
            pos += ex * ex + ey * ey;
            if fit.track.phi.is_some() {
                let ephi = res[r + 2] * fit.sigma_phi;
                phi += ephi * ephi;
            }
            r += fit.per_sample();
        }
        if k + 1 < fit.windows.len() {
            r += fit.d();
        }
    }
    (pos, phi)
}

/// Why a fit was not run, or found nothing.
#[derive(Debug, Clone, PartialEq)]
pub enum FitError {
    /// the free parameters cannot be told apart from the track (free::check_identifiable)
    Unidentifiable(String),
    /// the track holds fewer values than the fit has unknowns
    TooFewSamples(String),
    /// no start could integrate the model over the track
    NotIntegrable(String),
}

impl std::fmt::Display for FitError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            FitError::Unidentifiable(m) | FitError::TooFewSamples(m) | FitError::NotIntegrable(m) => f.write_str(m),
        }
    }
}

/// The starts compete on the first, cheap stage (loosely tied windows, the coarse substep): the
/// best, and the evaluations all of them took.
fn best_start<'a>(
    track: &'a Track,
    spec: &'a FitSpec,
    windows: usize,
    progress: &mut dyn FnMut(&str),
) -> Result<(Shooting<'a>, usize), FitError> {
    let windows = cut(track, windows);
    let radius = |i: usize| libm::hypot(track.x[i], track.y[i]);
    let r_max: Vec<f64> = windows.iter().map(|&(a, b)| (a..=b).map(radius).fold(0.0, f64::max)).collect();
    let mut evaluations = 0;
    let mut best: Option<(f64, Shooting)> = None;
    for start in 0..spec.starts.max(1) {
        progress(&format!("start {} of {}", start + 1, spec.starts.max(1)));
        let mut base = spec.base;
        for (f, v) in spec.free.iter().zip(start_values(&spec.free, &spec.base, start)) {
            f.set(&mut base, v);
        }
        let mut x = spec.free.iter().map(|f| f.to_coord(f.get(&base))).collect::<Vec<_>>();
        for &(a, _) in &windows {
            x.extend(guess_state(spec.model, track, &base, a));
        }
        let mut problem = Shooting {
            model: spec.model,
            free: &spec.free,
            base: spec.base,
            track,
            windows: windows.clone(),
            r_max: r_max.clone(),
            sigma: 1.0,
            sigma_phi: 1.0,
            tie: CONTINUITY[0],
            accuracy: H_COARSE,
            x: DVector::from_vec(x),
        };
        // each window's state for this start's parameters, on its own, then all of them together
        fit_states(&mut problem);
        let report = solve(&mut problem, START_PATIENCE);
        evaluations += report.evaluations;
        if report.cost.is_finite() && best.as_ref().is_none_or(|(b, _)| report.cost < *b) {
            best = Some((report.cost, problem));
        }
    }
    let (_, problem) = best.ok_or_else(|| {
        FitError::NotIntegrable(
            "no start of the fit could integrate the model over the track (every one left the finite numbers)".into(),
        )
    })?;
    Ok((problem, evaluations))
}

/// Fit one model to a track.
pub fn fit(track: &Track, spec: &FitSpec) -> Result<ModelFit, FitError> {
    fit_with_progress(track, spec, &mut |_| {})
}

/// Fit one model to a track, each stage named to `progress` as it begins. A fit that does not
/// follow the track (`FOLLOWS`) is tried again with windows half as long, `WINDOW_HALVINGS`
/// times at most, where the request did not fix the windows; the best likelihood is kept.
pub fn fit_with_progress(track: &Track, spec: &FitSpec, progress: &mut dyn FnMut(&str)) -> Result<ModelFit, FitError> {
    free::check_identifiable(spec.model, &spec.base, &spec.free).map_err(FitError::Unidentifiable)?;
    let d = state_dim(spec.model);
    let k_eff = spec.free.len() + d;
    let noise_levels = if track.phi.is_some() { 2 } else { 1 };
    if track.observations() < k_eff + noise_levels + 1 {
        return Err(FitError::TooFewSamples(format!(
            "{} samples give {} values, too few for the {} free parameters, the {d} components of the initial state and the noise: the track needs at least {} values",
            track.len(),
            track.observations(),
            spec.free.len(),
            k_eff + noise_levels + 1
        )));
    }
    let duration = track.t[track.len() - 1] - track.t[0];
    let mut windows = spec.windows.unwrap_or_else(|| (duration / WINDOW_T).ceil() as usize);
    let (noise, noise_phi) = noise_from_differences(track);
    let mut evaluations = 0;
    let mut best: Option<ModelFit> = None;
    for halving in 0..=WINDOW_HALVINGS {
        let finer = cut(track, 2 * windows).len() > cut(track, windows).len();
        let last = spec.windows.is_some() || halving == WINDOW_HALVINGS || !finer;
        // a first stage far above the track's noise will not follow it: halve the windows at once
        let f = match fit_windows(track, spec, windows, (!last).then_some(FOLLOWS * noise), progress)? {
            Attempt::Loose { evaluations: e } => {
                evaluations += e;
                windows *= 2;
                progress(&format!(
                    "the first stage's misfit is far above the track's own noise: again with {windows} windows"
                ));
                continue;
            }
            Attempt::Done(f) => *f,
        };
        let mut f = f;
        evaluations += f.evaluations;
        f.data_noise = (noise, noise_phi);
        f.follows = f.sigma <= FOLLOWS * noise && f.sigma_phi.zip(noise_phi).is_none_or(|(s, n)| s <= FOLLOWS * n);
        let follows = f.follows;
        if best.as_ref().is_none_or(|b| {
            (f.follows && !b.follows) || (f.follows == b.follows && f.log_likelihood > b.log_likelihood)
        }) {
            best = Some(f);
        }
        if follows || last {
            break;
        }
        windows *= 2;
        progress(&format!("the misfit is far above the track's own noise: again with {windows} windows"));
    }
    let mut f = best.expect("one fit at least");
    f.evaluations = evaluations;
    if f.converged && !f.follows {
        f.converged = false;
        f.termination = "Misfit".into();
    } else if f.converged && f.at_range_edge.is_some() {
        f.converged = false;
        f.termination = "RangeEdge".into();
    }
    Ok(f)
}

/// Why a fit did not converge, in a sentence (from its `termination`).
pub fn why_not(f: &ModelFit) -> String {
    match f.termination.as_str() {
        "Misfit" => format!(
            "its misfit sigma = {:.3e} is {:.0} times the noise the track's own third differences show ({:.3e}): \
             it does not follow the track (a local minimum, or the wrong model); try more windows (--windows), more starts or a better first guess",
            f.sigma,
            f.sigma / f.data_noise.0,
            f.data_noise.0
        ),
        "RangeEdge" => format!(
            "{} stopped at the edge of its allowed range, so the optimum is not inside it; try a better first guess",
            f.at_range_edge.map_or("a parameter", |p| p.name())
        ),
        other => format!("{other}; try more starts or a better first guess"),
    }
}

/// The noise of the positions (and of φ) that the track shows without any model: its third
/// differences. White noise of σ gives a third difference of variance 20σ²; a smooth path adds
/// (Δt)³ x''', small where the sampling is dense. So this bounds the true noise from above, and
/// a fit that follows the track leaves misfits no larger (infinite: fewer than 4 samples).
pub fn noise_from_differences(track: &Track) -> (f64, Option<f64>) {
    let n = track.len();
    if n < 4 {
        return (f64::INFINITY, track.phi.as_ref().map(|_| f64::INFINITY));
    }
    let third = |v: &[f64], i: usize| v[i + 3] - 3.0 * v[i + 2] + 3.0 * v[i + 1] - v[i];
    // φ may be wrapped to (−π, π]: difference its steps, each wrapped
    let third_phi = |v: &[f64], i: usize| {
        let step = |j: usize| wrap(v[j + 1] - v[j]);
        step(i + 2) - 2.0 * step(i + 1) + step(i)
    };
    let square = |v: f64| v * v;
    let count = (n - 3) as f64;
    let pos: f64 = (0..n - 3).map(|i| square(third(&track.x, i)) + square(third(&track.y, i))).sum();
    let phi = track
        .phi
        .as_ref()
        .map(|phi| ((0..n - 3).map(|i| square(third_phi(phi, i))).sum::<f64>() / (20.0 * count)).sqrt());
    ((pos / (40.0 * count)).sqrt(), phi)
}

/// A fit with one number of windows: done, or given up after the first stage.
enum Attempt {
    Done(Box<ModelFit>),
    /// the first stage's RMS misfit of the positions stood above `give_up`
    Loose {
        evaluations: usize,
    },
}

/// One fit with `windows` windows: the best start, the windows tied, the noise, the fine substep;
/// given up after the best start where its RMS misfit exceeds `give_up`.
fn fit_windows(
    track: &Track,
    spec: &FitSpec,
    windows: usize,
    give_up: Option<f64>,
    progress: &mut dyn FnMut(&str),
) -> Result<Attempt, FitError> {
    let k_eff = spec.free.len() + state_dim(spec.model);
    let (mut problem, mut evaluations) = best_start(track, spec, windows, progress)?;
    if let (Some(limit), Some(res)) = (give_up, problem.residuals_at(&problem.x)) {
        let (pos, _) = raw_misfit(&problem, &res);
        if libm::sqrt(pos / (2.0 * track.len() as f64)) > limit {
            return Ok(Attempt::Loose { evaluations });
        }
    }
    // the best start to the end of the first stage, then tie the windows tighter; on the fine
    // substep estimate the noise and fit again with it
    progress("tying the windows into one trajectory");
    for &tie in &CONTINUITY[..CONTINUITY.len() - 1] {
        problem.tie = tie;
        evaluations += solve(&mut problem, PATIENCE).evaluations;
    }
    problem.tie = CONTINUITY[CONTINUITY.len() - 1];
    // every row is in units of σ, so the optimum does not depend on σ itself, only on σ/σ_φ:
    // with φ, estimate both and fit again with their ratio
    if track.phi.is_some() {
        progress("estimating the noise of x, y and φ");
        for _ in 0..NOISE_ROUNDS {
            evaluations += solve(&mut problem, PATIENCE).evaluations;
            let Some(res) = problem.residuals_at(&problem.x) else { break };
            estimate_noise(&mut problem, &res, k_eff);
        }
    }
    // the last run on the fine substep, and the noise of its misfits
    progress("the last run on the fine substep");
    problem.accuracy = shoot::H_ACCURACY;
    let mut report = solve(&mut problem, PATIENCE);
    evaluations += report.evaluations;
    if let Some(res) = problem.residuals_at(&problem.x) {
        estimate_noise(&mut problem, &res, k_eff);
    }
    // the integrator's own error must stay far below the noise, or it is what the estimates
    // follow (a noise-free track): halve the substep (RK4: 16 times less error) and fit again
    for _ in 0..SUBSTEP_HALVINGS {
        if model_error(&problem) <= MODEL_ERROR_SHARE * problem.sigma {
            break;
        }
        progress("the integrator's error is near the misfit: again on a finer substep");
        problem.accuracy *= 0.5;
        report = solve(&mut problem, PATIENCE);
        evaluations += report.evaluations;
        if let Some(res) = problem.residuals_at(&problem.x) {
            estimate_noise(&mut problem, &res, k_eff);
        }
    }
    let termination = (format!("{:?}", report.termination), report.termination.converged());
    let res = problem
        .residuals_at(&problem.x)
        .ok_or_else(|| FitError::NotIntegrable("the fitted model cannot be integrated over the track".into()))?;
    let (pos, phi) = raw_misfit(&problem, &res);
    let ll = log_likelihood(track, pos, phi);
    Ok(Attempt::Done(Box::new(summarise(problem, ll, termination.0, termination.1, evaluations, spec.starts.max(1)))))
}

/// σ of the positions and σ_φ of φ from the misfits (their sums of squares over the degrees of
/// freedom each holds of the fitted quantities).
fn estimate_noise(problem: &mut Shooting, res: &DVector<f64>, k_eff: usize) {
    let (pos, phi) = raw_misfit(problem, res);
    let track = problem.track;
    let n = track.observations() as f64;
    let dof = |count: f64| (count - k_eff as f64 * count / n).max(1.0);
    let r_max = problem.r_max.iter().fold(1f64, |a, &b| a.max(b));
    problem.sigma = (pos / dof(2.0 * track.len() as f64)).sqrt().max(1e-12 * r_max);
    if track.phi.is_some() {
        problem.sigma_phi = (phi / dof(track.len() as f64)).sqrt().max(1e-12);
    }
}

/// The Gaussian log-likelihood at the noise's maximum-likelihood estimate, of positions and φ.
fn log_likelihood(track: &Track, pos: f64, phi: f64) -> f64 {
    let part = |rss: f64, count: f64| -0.5 * count * (libm::log(std::f64::consts::TAU * rss / count) + 1.0);
    let n = track.len() as f64;
    part(pos, 2.0 * n) + if track.phi.is_some() { part(phi, n) } else { 0.0 }
}

/// Estimates, standard errors and the rest from the optimum.
fn summarise(
    problem: Shooting,
    ll: f64,
    termination: String,
    converged: bool,
    evaluations: usize,
    starts: usize,
) -> ModelFit {
    let n_free = problem.free.len();
    let d = problem.d();
    let x = problem.x.clone();
    let params = problem.params_at(&x);
    // the covariance of the unknowns: (JᵀJ)⁻¹, the residuals being in units of the noise (JᵀJ
    // by the optimiser's banded products and inverted by Cholesky: the same bits natively and
    // in WASM, where a general product takes a fused multiply-add on one and not the other)
    let bands = lm::Problem::bands(&problem);
    let cov = problem
        .jacobian_at(&x)
        .and_then(|j| lm::normal_equations(&j, &DVector::zeros(j.nrows()), &bands).0.cholesky())
        .map(|c| c.inverse())
        .unwrap_or_else(|| DMatrix::from_element(x.len(), x.len(), f64::NAN));
    let se_coord = |j: usize| cov[(j, j)].max(0.0).sqrt();
    let estimates: Vec<f64> = problem.free.iter().map(|f| f.get(&params)).collect();
    // a positive parameter is fitted as its logarithm: se(v) = v se(ln v)
    let standard_errors = problem
        .free
        .iter()
        .enumerate()
        .map(|(j, f)| if f.positive() { estimates[j] * se_coord(j) } else { se_coord(j) })
        .collect();
    let correlation =
        (0..n_free).map(|a| (0..n_free).map(|b| cov[(a, b)] / (se_coord(a) * se_coord(b))).collect()).collect();
    let initial = problem.state(&x, 0).to_vec();
    let initial_se = (0..d).map(|c| se_coord(n_free + c)).collect();
    let (fitted, residuals, continuity) = stitch(&problem, &params);
    let k = n_free + d + if problem.track.phi.is_some() { 2 } else { 1 };
    let n_obs = problem.track.observations() as f64;
    ModelFit {
        model: problem.model,
        free: problem.free.to_vec(),
        params,
        estimates,
        standard_errors,
        correlation,
        sigma: problem.sigma,
        sigma_phi: problem.track.phi.as_ref().map(|_| problem.sigma_phi),
        log_likelihood: ll,
        aic: 2.0 * k as f64 - 2.0 * ll,
        bic: k as f64 * libm::log(n_obs) - 2.0 * ll,
        fitted_quantities: k,
        converged: converged && ll.is_finite(),
        termination,
        evaluations,
        windows: problem.windows.len(),
        starts,
        initial,
        initial_se,
        fitted,
        residuals,
        continuity,
        data_noise: (f64::NAN, None),
        follows: true,
        at_range_edge: at_range_edge(&problem),
    }
}

/// A positive parameter (fitted as its logarithm) whose estimate cannot move up or down by
/// 0.1 % and stay in its range: its range's end (`schema::PARAM_MAX`) is an arbitrary bound, not
/// an optimum. (μ̃ = ±1 is not: that end is a swimmer with one bead massless.)
fn at_range_edge(problem: &Shooting) -> Option<Free> {
    problem.free.iter().enumerate().find_map(|(j, f)| {
        let moved = |by: f64| {
            let mut x = problem.x.clone();
            x[j] += by;
            problem.params_at(&x).validate().is_ok()
        };
        (f.positive() && !(moved(1e-3) && moved(-1e-3))).then_some(*f)
    })
}

/// The model at every sample, each window from its own start, the misfits and the largest jump.
fn stitch(problem: &Shooting, p: &Params) -> (Vec<[f64; 3]>, Vec<[f64; 3]>, f64) {
    let d = problem.d();
    let phi_at = if problem.model == ModelKind::Inertial { 4 } else { 2 };
    let (mut fitted, mut residuals, mut jump) = (vec![], vec![], 0.0f64);
    for k in 0..problem.windows.len() {
        let (a, b) = problem.windows[k];
        let h = substep(p, problem.model, problem.r_max[k], problem.accuracy);
        let Some(states) = simulate(problem.model, p, problem.state(&problem.x, k), &problem.track.t[a..=b], h) else {
            break;
        };
        for i in problem.own(k) {
            let u = &states[(i - a) * d..];
            fitted.push([u[0], u[1], u[phi_at]]);
            let dphi = problem.track.phi.as_ref().map_or(f64::NAN, |phi| wrap(phi[i] - u[phi_at]));
            residuals.push([problem.track.x[i] - u[0], problem.track.y[i] - u[1], dphi]);
        }
        if k + 1 < problem.windows.len() {
            let (end, next) = (&states[(b - a) * d..], problem.state(&problem.x, k + 1));
            jump = jump.max(libm::hypot(end[0] - next[0], end[1] - next[1]));
        }
    }
    (fitted, residuals, jump)
}

/// The RMS change of the fitted positions when the substep is halved: the integrator's error
/// (RK4's error at h is 16/15 of this change).
fn model_error(problem: &Shooting) -> f64 {
    let p = problem.params_at(&problem.x);
    let (coarse, ..) = stitch(problem, &p);
    let finer = Shooting {
        accuracy: 0.5 * problem.accuracy,
        x: problem.x.clone(),
        r_max: problem.r_max.clone(),
        windows: problem.windows.clone(),
        ..*problem
    };
    let (fine, ..) = stitch(&finer, &p);
    if coarse.len() != fine.len() || coarse.is_empty() {
        return f64::INFINITY;
    }
    let ss: f64 =
        coarse.iter().zip(&fine).map(|(a, b)| (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1])).sum();
    libm::sqrt(ss / (2.0 * coarse.len() as f64))
}

/// Of the page's initial-velocity conventions (params.rs, `InitVelocity`), the one nearest the
/// fitted inertial state `s` [x, y, vx, vy, φ, φ̇], and the distance |(Δvx, Δvy, Δφ̇)| to it: the
/// page starts the swimmer from a convention, the fit from a velocity of its own.
pub fn nearest_convention(p: &Params, s: &[f64]) -> (InitVelocity, f64) {
    let sys = Inertial::new(*p);
    let (r0, theta0) = (libm::hypot(s[0], s[1]), libm::atan2(s[1], s[0]));
    [InitVelocity::Rest, InitVelocity::Fluid, InitVelocity::Swim]
        .into_iter()
        .map(|iv| {
            let u = sys.initial_state(&Initial { r0, theta0, phi0: s[4], init_velocity: iv });
            {
                let (a, b, c) = (u[2] - s[2], u[3] - s[3], u[5] - s[5]);
                (iv, (a * a + b * b + c * c).sqrt())
            }
        })
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap_or((InitVelocity::Rest, f64::NAN))
}
