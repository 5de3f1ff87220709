//! Trajectories sampled at chosen times, with every series that Figs. 3 and 5 plot.
//! A [`Simulation`] is driven by its caller (advance to a time, at most k steps), so an
//! animation can spend a fixed budget per frame.

use crate::integrate::{
    all_finite, etd, etdrk4_step, exp_heun_step, Dopri5, ExpHeunCoeffs, IntegrationError, Split, Tolerances,
};
use crate::models::{Inertial, Overdamped, Relative, System};
use crate::params::{FieldError, Initial, ModelKind, Params};
use crate::rng::Rng;
use crate::schema;
use crate::step_limit::{Scheme, StepChoice};
use serde::{Deserialize, Serialize};

/// How to integrate. With noise on, a fixed-step stochastic scheme is used: the exponential
/// Heun step (dopri5, etdrk4) or Heun's (rk4), at `dt` (dopri5: the smaller of dt_max and 0.01);
/// every fixed step is the smaller of the one asked for and the stability limit of step_limit.rs.
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "lowercase")]
pub enum Method {
    /// classical RK4 with a fixed step (its stability limit holds γ/m and γ_R/J too)
    Rk4 { dt: f64 },
    /// ETDRK4 with a fixed step, the friction solved exactly (integrate/etd.rs)
    Etdrk4 { dt: f64 },
    /// Dormand–Prince 5(4), adaptive
    Dopri5 { rtol: f64, atol: f64, dt_max: f64 },
}

impl Default for Method {
    fn default() -> Self {
        Method::Dopri5 { rtol: 1e-9, atol: 1e-11, dt_max: 0.1 }
    }
}

impl Method {
    pub fn validate(&self) -> Result<(), FieldError> {
        match *self {
            Method::Rk4 { dt } | Method::Etdrk4 { dt } => schema::trajectory::DT.check(dt),
            Method::Dopri5 { rtol, atol, dt_max } => {
                schema::trajectory::RTOL.check(rtol)?;
                schema::trajectory::ATOL.check(atol)?;
                schema::trajectory::DT_MAX.check(dt_max)
            }
        }
    }

    /// The fixed step asked for: the method's, and with noise the stochastic scheme's.
    fn fixed_dt(&self) -> f64 {
        match *self {
            Method::Rk4 { dt } | Method::Etdrk4 { dt } => dt,
            Method::Dopri5 { dt_max, .. } => dt_max.min(0.01),
        }
    }

    /// The fixed-step scheme of the method, with or without noise (None: adaptive).
    fn scheme(&self, noisy: bool) -> Option<Scheme> {
        match (*self, noisy) {
            (Method::Rk4 { .. }, false) => Some(Scheme::Rk4),
            (Method::Rk4 { .. }, true) => Some(Scheme::Heun),
            (Method::Etdrk4 { .. }, false) => Some(Scheme::Etdrk4),
            (Method::Etdrk4 { .. } | Method::Dopri5 { .. }, true) => Some(Scheme::ExpHeun),
            (Method::Dopri5 { .. }, false) => None,
        }
    }
}

/// The radius a fixed-step trajectory is kept stable to when it has no `r_stop`: the page's escape
/// radius, max(100, 20 R_int).
pub fn default_limit_radius(ic: &Initial) -> f64 {
    (20.0 * ic.r0).max(100.0)
}

/// Dense-output points per adaptive step at which θ is unwrapped.
const THETA_SUBSTEPS: usize = 8;

/// Largest simulated time accepted.
pub use crate::schema::T_MAX;
/// Largest number of samples of one trajectory.
pub const SAMPLES_MAX: usize = schema::trajectory::SAMPLES.max as usize;

/// One instant of a trajectory: everything Figs. 3 and 5 plot.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct Sample {
    pub t: f64,
    pub x: f64,
    pub y: f64,
    pub x_rot: f64,
    pub y_rot: f64,
    pub phi: f64,
    pub theta: f64,
    pub phi_dot: f64,
    pub theta_dot: f64,
    pub r: f64,
    pub r_dot: f64,
    pub torque: f64,
    pub v2: f64,
}

/// The names of the output series, in the order of [`Series::columns`].
pub const SERIES_NAMES: [&str; 13] =
    ["t", "x", "y", "x_rot", "y_rot", "phi", "theta", "phi_dot", "theta_dot", "r", "r_dot", "torque", "v2"];

/// A trajectory as one array per series.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct Series {
    pub t: Vec<f64>,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub x_rot: Vec<f64>,
    pub y_rot: Vec<f64>,
    pub phi: Vec<f64>,
    pub theta: Vec<f64>,
    pub phi_dot: Vec<f64>,
    pub theta_dot: Vec<f64>,
    pub r: Vec<f64>,
    pub r_dot: Vec<f64>,
    pub torque: Vec<f64>,
    pub v2: Vec<f64>,
}

impl Series {
    pub fn push(&mut self, s: &Sample) {
        self.t.push(s.t);
        self.x.push(s.x);
        self.y.push(s.y);
        self.x_rot.push(s.x_rot);
        self.y_rot.push(s.y_rot);
        self.phi.push(s.phi);
        self.theta.push(s.theta);
        self.phi_dot.push(s.phi_dot);
        self.theta_dot.push(s.theta_dot);
        self.r.push(s.r);
        self.r_dot.push(s.r_dot);
        self.torque.push(s.torque);
        self.v2.push(s.v2);
    }

    pub fn len(&self) -> usize {
        self.t.len()
    }

    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    pub fn clear(&mut self) {
        for c in self.columns_mut() {
            c.clear();
        }
    }

    /// The series in the order of [`SERIES_NAMES`].
    pub fn columns(&self) -> [&Vec<f64>; 13] {
        [
            &self.t,
            &self.x,
            &self.y,
            &self.x_rot,
            &self.y_rot,
            &self.phi,
            &self.theta,
            &self.phi_dot,
            &self.theta_dot,
            &self.r,
            &self.r_dot,
            &self.torque,
            &self.v2,
        ]
    }

    fn columns_mut(&mut self) -> [&mut Vec<f64>; 13] {
        [
            &mut self.t,
            &mut self.x,
            &mut self.y,
            &mut self.x_rot,
            &mut self.y_rot,
            &mut self.phi,
            &mut self.theta,
            &mut self.phi_dot,
            &mut self.theta_dot,
            &mut self.r,
            &mut self.r_dot,
            &mut self.torque,
            &mut self.v2,
        ]
    }

    /// Interleaved row-major [n × 13] copy, for transfer to JavaScript in one buffer.
    pub fn to_rows(&self) -> Vec<f64> {
        let cols = self.columns();
        let mut out = Vec::with_capacity(self.len() * 13);
        for k in 0..self.len() {
            for c in cols.iter() {
                out.push(c[k]);
            }
        }
        out
    }
}

/// Position, velocity, angle data extracted from a model's state.
trait Observe<const N: usize>: System<N> {
    /// (x, y, vx, vy, φ, φ̇, cos φ, sin φ) at state u.
    fn kinematics(&self, u: &[f64; N]) -> [f64; 8];
    fn params(&self) -> &Params;
}

impl Observe<8> for Inertial {
    fn kinematics(&self, u: &[f64; 8]) -> [f64; 8] {
        *u
    }
    fn params(&self) -> &Params {
        &self.p
    }
}

impl Observe<8> for Relative {
    fn kinematics(&self, u: &[f64; 8]) -> [f64; 8] {
        self.to_rest(u)
    }
    fn params(&self) -> &Params {
        &self.p
    }
}

impl Observe<5> for Overdamped {
    fn kinematics(&self, u: &[f64; 5]) -> [f64; 8] {
        let mut du = [0.0; 5];
        self.rhs(u, &mut du);
        [u[0], u[1], du[0], du[1], u[2], du[2], u[3], u[4]]
    }
    fn params(&self) -> &Params {
        &self.p
    }
}

enum Engine<const N: usize> {
    /// ETDRK4 (RK4 where the system has no linear part) at a fixed step, the heading projected
    Fixed {
        y: [f64; N],
        t: f64,
        dt: f64,
        co: [etd::EtdCoeffs; N],
    },
    Adaptive(Dopri5<N>),
    /// the exponential Heun step (Heun's without a linear part)
    Stochastic {
        y: [f64; N],
        t: f64,
        dt: f64,
        co: [ExpHeunCoeffs; N],
        rng: Rng,
    },
}

/// A model, its integrator and the sampling clock.
struct Runner<S, const N: usize> {
    sys: S,
    engine: Engine<N>,
    steps: u64,
}

impl<S: Observe<N> + Split<N>, const N: usize> Runner<S, N> {
    /// A runner at the fixed step `dt` (None: the adaptive method).
    fn new(sys: S, y0: [f64; N], method: Method, dt: Option<f64>) -> Self {
        let engine = match (dt, method) {
            (Some(dt), _) if sys.params().has_noise() => {
                let rates = sys.rates();
                let co = std::array::from_fn(|i| ExpHeunCoeffs::new(rates[i], dt));
                Engine::Stochastic { y: y0, t: 0.0, dt, co, rng: Rng::new(sys.params().seed) }
            }
            (Some(dt), _) => Engine::Fixed { y: y0, t: 0.0, dt, co: etd::coefficients(&sys, dt) },
            (None, Method::Dopri5 { rtol, atol, dt_max }) => {
                let mut d = Dopri5::new(0.0, y0, Tolerances { rtol, atol });
                d.h_max = dt_max;
                Engine::Adaptive(d)
            }
            (None, _) => unreachable!("a fixed-step method has a step"),
        };
        Runner { sys, engine, steps: 0 }
    }

    fn time(&self) -> f64 {
        match &self.engine {
            Engine::Fixed { t, .. } | Engine::Stochastic { t, .. } => *t,
            Engine::Adaptive(d) => d.t,
        }
    }

    fn state(&self) -> [f64; N] {
        match &self.engine {
            Engine::Fixed { y, .. } | Engine::Stochastic { y, .. } => *y,
            Engine::Adaptive(d) => d.y,
        }
    }

    /// The state at t, which must lie within the last step (dense output for the adaptive method).
    fn state_at(&self, t: f64) -> [f64; N] {
        match &self.engine {
            Engine::Adaptive(d) if t < d.t => d.interpolate(t),
            _ => self.state(),
        }
    }

    /// One step that ends at or before t_stop. Fixed-step methods shorten the step to land on t_stop.
    fn step(&mut self, t_stop: f64) -> Result<(), IntegrationError> {
        self.steps += 1;
        match &mut self.engine {
            Engine::Fixed { y, t, dt, co } => {
                let h = dt.min(t_stop - *t);
                let exponential = self.sys.rates().iter().any(|&r| r > 0.0);
                if *t == 0.0 && exponential {
                    // the first interval graded, as the maps take it (etd::Layer)
                    etd::Layer::new(&self.sys, h).etdrk4(&self.sys, y);
                } else if h == *dt {
                    etdrk4_step(&self.sys, co, y, h);
                } else {
                    // a last step shortened to land on a sample: its own coefficients
                    etdrk4_step(&self.sys, &etd::coefficients(&self.sys, h), y, h);
                }
                if !(*t == 0.0 && exponential) {
                    self.sys.project(y);
                }
                *t = if h == *dt { *t + h } else { t_stop };
                if !all_finite(y) {
                    return Err(IntegrationError::NonFinite { t: *t });
                }
            }
            Engine::Stochastic { y, t, dt, co, rng } => {
                let h = dt.min(t_stop - *t);
                let exponential = self.sys.rates().iter().any(|&r| r > 0.0);
                if *t == 0.0 && exponential {
                    etd::Layer::new(&self.sys, h).exp_heun(&self.sys, y, rng);
                } else if h == *dt {
                    exp_heun_step(&self.sys, co, y, h, rng);
                } else {
                    let rates = self.sys.rates();
                    let short: [ExpHeunCoeffs; N] = std::array::from_fn(|i| ExpHeunCoeffs::new(rates[i], h));
                    exp_heun_step(&self.sys, &short, y, h, rng);
                }
                *t = if h == *dt { *t + h } else { t_stop };
                if !all_finite(y) {
                    return Err(IntegrationError::NonFinite { t: *t });
                }
            }
            Engine::Adaptive(d) => d.step(&self.sys, t_stop)?,
        }
        Ok(())
    }

    fn fixed_step(&self) -> bool {
        !matches!(self.engine, Engine::Adaptive(_))
    }
}

/// What `Simulation` needs of a runner, whatever its model and state size.
trait Run {
    fn time(&self) -> f64;
    fn steps(&self) -> u64;
    /// One step towards the next sample at `t_sample` (fixed-step methods land on it; the
    /// adaptive one steps freely towards `t_end` and interpolates); returns the new (x, y).
    fn step_towards(&mut self, t_sample: f64, t_end: f64) -> Result<(f64, f64), IntegrationError>;
    /// The start of the last step, for the adaptive method (which has dense output).
    fn step_start(&self) -> Option<f64>;
    /// (x, y) at t within the last step.
    fn position_at(&self, t: f64) -> (f64, f64);
    /// The sample at t within the last step, with θ already unwrapped.
    fn sample_at(&self, t: f64, theta: f64, omega: f64) -> Sample;
}

impl<S: Observe<N> + Split<N>, const N: usize> Run for Runner<S, N> {
    fn time(&self) -> f64 {
        Runner::time(self)
    }
    fn steps(&self) -> u64 {
        self.steps
    }
    fn step_towards(&mut self, t_sample: f64, t_end: f64) -> Result<(f64, f64), IntegrationError> {
        let stop = if self.fixed_step() { t_sample } else { t_end };
        self.step(stop)?;
        let u = self.state();
        Ok((u[0], u[1]))
    }
    fn step_start(&self) -> Option<f64> {
        match &self.engine {
            Engine::Adaptive(d) => Some(d.t_prev()),
            _ => None,
        }
    }
    fn position_at(&self, t: f64) -> (f64, f64) {
        let u = self.state_at(t);
        (u[0], u[1])
    }
    fn sample_at(&self, t: f64, theta: f64, omega: f64) -> Sample {
        observe(&self.sys, &self.state_at(t), t, theta, omega)
    }
}

/// The settings of one trajectory.
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TrajectorySettings {
    pub model: ModelKind,
    pub method: Method,
    /// final time T
    pub t_end: f64,
    /// number of samples, evenly spaced on [0, T]
    pub samples: usize,
    /// stop once R exceeds this radius: the swimmer has escaped (positive rototaxis). Escape is
    /// exponential and the rotational equation stiffens like √R, so running on only costs time.
    pub r_stop: Option<f64>,
    /// give up (a `StepBudget` failure) after this many steps
    pub max_steps: u64,
}

impl Default for TrajectorySettings {
    fn default() -> Self {
        TrajectorySettings {
            model: ModelKind::Inertial,
            method: Method::default(),
            t_end: 200.0,
            samples: 2001,
            r_stop: None,
            max_steps: DEFAULT_MAX_STEPS,
        }
    }
}

/// The default step budget of one trajectory.
pub const DEFAULT_MAX_STEPS: u64 = 50_000_000;

impl TrajectorySettings {
    pub fn validate(&self) -> Result<(), FieldError> {
        self.method.validate()?;
        schema::trajectory::T.check(self.t_end)?;
        if let Some(r) = self.r_stop {
            schema::trajectory::R_STOP.check(r)?;
        }
        schema::trajectory::MAX_STEPS.check(self.max_steps)?;
        schema::trajectory::SAMPLES.check(self.samples as u64)
    }
}

/// How an `advance` call ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Progress {
    /// reached the requested time (or T)
    Reached,
    /// the step budget of this call ran out first; call again
    Budget,
    /// T has been reached: the trajectory is complete
    Done,
}

/// A trajectory in progress, sampled at t_k = k T/(n − 1).
pub struct Simulation {
    runner: Box<dyn Run>,
    settings: TrajectorySettings,
    /// the fixed step and its stability limit (None: the adaptive method)
    step: Option<StepChoice>,
    /// a fixed-step run without r_stop fails past this radius (its step's stability limit)
    limit_radius: f64,
    omega: f64,
    next_sample: usize,
    theta_unwrapped: f64,
    theta_wrapped: f64,
    failure: Option<IntegrationError>,
    escaped: Option<f64>,
}

fn observe<S: Observe<N>, const N: usize>(sys: &S, u: &[f64; N], t: f64, theta: f64, omega: f64) -> Sample {
    let [x, y, vx, vy, phi, phi_dot, c, s] = sys.kinematics(u);
    let r2 = x * x + y * y;
    let r = r2.sqrt();
    let (r_dot, theta_dot) = if r2 > 0.0 { ((x * vx + y * vy) / r, (x * vy - y * vx) / r2) } else { (0.0, 0.0) };
    // rotating frame: rotate the rest-frame position by −ωt
    let (sw, cw) = (libm::sin(omega * t), libm::cos(omega * t));
    Sample {
        t,
        x,
        y,
        x_rot: x * cw + y * sw,
        y_rot: -x * sw + y * cw,
        phi,
        theta,
        phi_dot,
        theta_dot,
        r,
        r_dot,
        torque: sys.params().torque(x, y, c, s),
        v2: vx * vx + vy * vy,
    }
}

fn wrap_pi(a: f64) -> f64 {
    let two_pi = 2.0 * std::f64::consts::PI;
    let mut d = a % two_pi;
    if d > std::f64::consts::PI {
        d -= two_pi;
    } else if d < -std::f64::consts::PI {
        d += two_pi;
    }
    d
}

impl Simulation {
    pub fn new(p: &Params, ic: &Initial, settings: &TrajectorySettings) -> Result<Self, FieldError> {
        p.validate()?;
        ic.validate()?;
        settings.validate()?;
        let method = settings.method;
        // a fixed step is stable up to r_stop, or up to the default radius (then the run stops there)
        let limit_radius = settings.r_stop.unwrap_or_else(|| default_limit_radius(ic));
        let spin = match settings.model {
            ModelKind::Inertial => {
                crate::physical::Bounds::new(p, settings.model, limit_radius)
                    .start(&Inertial::new(*p).initial_state(ic))
                    .spin
            }
            ModelKind::Overdamped => 0.0,
        };
        let step = method
            .scheme(p.has_noise())
            .map(|scheme| StepChoice::absolute(p, settings.model, limit_radius, scheme, method.fixed_dt(), spin));
        if let Some(c) = step {
            if settings.t_end / c.used > settings.max_steps as f64 {
                return Err(FieldError {
                    field: "t",
                    value: format!("{}", settings.t_end),
                    allowed: "a run within the step budget at the step these parameters allow: a shorter t, or dopri5"
                        .into(),
                });
            }
        }
        let dt = step.map(|c| c.used);
        let runner: Box<dyn Run> = match (settings.model, step.map(|c| c.scheme)) {
            (ModelKind::Inertial, Some(Scheme::Etdrk4 | Scheme::ExpHeun)) => {
                let sys = Relative::new(p, dt.expect("an exponential scheme has a fixed step"));
                let y0 = sys.from_rest(&Inertial::new(*p).initial_state(ic));
                Box::new(Runner::new(sys, y0, method, dt))
            }
            (ModelKind::Inertial, _) => {
                let sys = Inertial::new(*p);
                let y0 = sys.initial_state(ic);
                Box::new(Runner::new(sys, y0, method, dt))
            }
            (ModelKind::Overdamped, _) => {
                let sys = Overdamped::new(*p);
                let y0 = sys.initial_state(ic);
                Box::new(Runner::new(sys, y0, method, dt))
            }
        };
        let theta0 = libm::atan2(libm::sin(ic.theta0), libm::cos(ic.theta0));
        Ok(Simulation {
            runner,
            settings: *settings,
            step,
            limit_radius,
            omega: p.omega,
            next_sample: 0,
            // θ starts at θ_int itself (unwrapped from there on)
            theta_unwrapped: ic.theta0,
            theta_wrapped: theta0,
            failure: None,
            escaped: None,
        })
    }

    pub fn sample_time(&self, k: usize) -> f64 {
        self.settings.t_end * k as f64 / (self.settings.samples - 1) as f64
    }

    pub fn time(&self) -> f64 {
        self.runner.time()
    }

    pub fn steps(&self) -> u64 {
        self.runner.steps()
    }

    pub fn failure(&self) -> Option<IntegrationError> {
        self.failure
    }

    /// The fixed step the run takes and its stability limit (None: the adaptive method).
    pub fn step(&self) -> Option<StepChoice> {
        self.step
    }

    pub fn samples_emitted(&self) -> usize {
        self.next_sample
    }

    /// The time at which R passed `r_stop`, if it did.
    pub fn escaped(&self) -> Option<f64> {
        self.escaped
    }

    pub fn is_done(&self) -> bool {
        self.next_sample >= self.settings.samples || self.failure.is_some() || self.escaped.is_some()
    }

    fn track_theta(&mut self, x: f64, y: f64) -> f64 {
        if x != 0.0 || y != 0.0 {
            let th = libm::atan2(y, x);
            self.theta_unwrapped += wrap_pi(th - self.theta_wrapped);
            self.theta_wrapped = th;
        }
        self.theta_unwrapped
    }

    /// Advance until every sample with t_k ≤ t_target is in `out`, taking at most `max_steps`
    /// steps. Samples are appended to `out` in time order.
    pub fn advance(&mut self, t_target: f64, max_steps: u64, out: &mut Series) -> Progress {
        let t_goal = t_target.min(self.settings.t_end);
        let mut budget = max_steps;
        loop {
            // emit every sample the integrator has already passed
            while self.next_sample < self.settings.samples {
                let ts = self.sample_time(self.next_sample);
                if ts > self.time() {
                    break;
                }
                if !self.emit(ts, out) {
                    return Progress::Done;
                }
            }
            if self.is_done() {
                return Progress::Done;
            }
            let ts = self.sample_time(self.next_sample);
            if ts > t_goal {
                return Progress::Reached;
            }
            if budget == 0 {
                return Progress::Budget;
            }
            budget -= 1;
            if self.steps() >= self.settings.max_steps {
                self.failure = Some(IntegrationError::StepBudget { t: self.time() });
                return Progress::Done;
            }
            // fixed-step methods land exactly on the next sample; the adaptive one interpolates
            let (x, y) = match self.runner.step_towards(ts, self.settings.t_end) {
                Ok(xy) => xy,
                Err(e) => {
                    self.failure = Some(e);
                    return Progress::Done;
                }
            };
            // θ is unwrapped from positions in time order: the samples inside this step, and
            // for the adaptive method THETA_SUBSTEPS points of its dense output, so a close pass
            // by the centre (θ turning fast) is followed without a 2π slip; then the step end.
            let t_end = self.time();
            let (t_start, subs) = match self.runner.step_start() {
                Some(t0) => (t0, THETA_SUBSTEPS),
                None => (t_end, 1),
            };
            for j in 1..=subs {
                let tj = if j == subs { t_end } else { t_start + (t_end - t_start) * j as f64 / subs as f64 };
                while self.next_sample < self.settings.samples {
                    let ts = self.sample_time(self.next_sample);
                    if ts >= tj {
                        break;
                    }
                    if !self.emit(ts, out) {
                        return Progress::Done;
                    }
                }
                if j < subs {
                    let (xj, yj) = self.runner.position_at(tj);
                    self.track_theta(xj, yj);
                }
            }
            self.track_theta(x, y);
            if let Some(r_stop) = self.settings.r_stop {
                if x * x + y * y > r_stop * r_stop {
                    self.escaped = Some(self.time());
                    return Progress::Done;
                }
            } else if self.step.is_some() && x * x + y * y > self.limit_radius * self.limit_radius {
                self.failure = Some(IntegrationError::BeyondStepLimit { t: self.time(), r: x.hypot(y) });
                return Progress::Done;
            }
        }
    }

    /// Push the sample at t; a sample with a non-finite value (an overflow in v², say) ends the
    /// run as a failure instead. Returns false then.
    fn emit(&mut self, t: f64, out: &mut Series) -> bool {
        let s = self.sample_at(t);
        let values = [s.x, s.y, s.x_rot, s.y_rot, s.phi, s.theta, s.phi_dot, s.theta_dot, s.r, s.r_dot, s.torque, s.v2];
        if values.iter().all(|v| v.is_finite()) {
            out.push(&s);
            self.next_sample += 1;
            true
        } else {
            self.failure = Some(IntegrationError::NonFinite { t });
            false
        }
    }

    fn sample_at(&mut self, t: f64) -> Sample {
        let (x, y) = self.runner.position_at(t);
        let theta = self.track_theta(x, y);
        self.runner.sample_at(t, theta, self.omega)
    }
}

/// The whole trajectory at once (the CLI's `trajectory`). Stops early, with the samples so far,
/// if the integration fails.
pub fn trajectory(
    p: &Params,
    ic: &Initial,
    settings: &TrajectorySettings,
) -> Result<(Series, Option<IntegrationError>), FieldError> {
    let mut sim = Simulation::new(p, ic, settings)?;
    let mut out = Series::default();
    while sim.advance(settings.t_end, u64::MAX, &mut out) != Progress::Done {}
    Ok((out, sim.failure()))
}

/// Fig. 6's R(T) of one mass: the radius at T of the simulation from the initial condition (the
/// stop radius when it escaped), or why the integration failed. The page's sweep and
/// `rototaxis stability-curve` both take it from here.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FinalRadius {
    pub r_t: Option<f64>,
    pub failure: Option<String>,
    pub escaped: bool,
}

/// R(T) of an escaped run: the stop radius.
pub const FINAL_RADIUS_STOP: f64 = 1e3;

/// How Fig. 6's R(T) is integrated: DP5 at rtol 1e-8, the two samples 0 and T, stopped past R =
/// `FINAL_RADIUS_STOP`.
pub fn final_radius_settings(model: ModelKind, t_end: f64) -> TrajectorySettings {
    TrajectorySettings {
        model,
        method: Method::Dopri5 { rtol: 1e-8, atol: 1e-10, dt_max: 0.1 },
        t_end,
        samples: 2,
        r_stop: Some(FINAL_RADIUS_STOP),
        max_steps: 5_000_000,
    }
}

/// R(T) from the initial condition at parameters p (Fig. 6).
pub fn final_radius(p: &Params, ic: &Initial, model: ModelKind, t_end: f64) -> Result<FinalRadius, FieldError> {
    let s = final_radius_settings(model, t_end);
    s.validate()?;
    let mut sim = Simulation::new(p, ic, &s)?;
    let mut out = Series::default();
    while !sim.is_done() {
        sim.advance(f64::INFINITY, u64::MAX, &mut out);
    }
    let escaped = sim.escaped().is_some();
    if let Some(e) = sim.failure() {
        return Ok(FinalRadius { r_t: None, failure: Some(e.to_string()), escaped });
    }
    let r = if escaped { FINAL_RADIUS_STOP } else { *out.columns()[9].last().unwrap_or(&f64::NAN) };
    Ok(FinalRadius { r_t: Some(r), failure: None, escaped })
}
