//! Ensembles of noisy swimmers: N copies of the model with the thermal noise of the
//! paper's equations of motion, f = γ√(2D_t) ξ on the translation and g = γ_R√(2D_r) ξ on the
//! rotation (docs/physics.md, "Noise"), integrated with the stochastic Heun scheme, and the
//! statistics the page and `rototaxis ensemble` show: the mean squared displacement, the
//! orientation correlation, the confined fraction against time, P(R) at T and the mean
//! first-passage time to the cut-off.
//!
//! Swimmer k draws its start (within the cloud) and every noise increment from its own stream,
//! `Rng::stream(seed, k)`, a function of (seed, k) alone, and the sums run over swimmers in
//! index order: the result does not depend on how the swimmers are cut into chunks or threads,
//! and is the same bits natively and in WASM (libm, no fused multiply-add).

use crate::classify::MapModel;
use crate::integrate::etd::Layer;
use crate::integrate::{exp_heun_step, ExpHeunCoeffs};
use crate::models::{Inertial, Overdamped, Relative};
use crate::params::{FieldError, Initial, ModelKind, Params};
use crate::physical::{Bounds, Start};
use crate::rng::Rng;
use crate::schema::ensemble as ranges;
use crate::step_limit::{Scheme, StepChoice};
use serde::{Deserialize, Serialize};

/// How an ensemble is run.
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct EnsembleSettings {
    pub model: ModelKind,
    /// swimmers
    pub n: u32,
    pub t_end: f64,
    /// sample times, evenly spaced on [0, T], both ends included
    pub samples: u32,
    /// the Heun step (each sample interval is cut into equal steps no longer than this)
    pub dt: f64,
    /// the radius whose first passage counts as an escape; None: no cut-off
    pub cutoff: Option<f64>,
    /// the cloud of starts: R uniform in [R0 − spread_r, R0 + spread_r] (at least 0), φ in
    /// [φ0 − spread_phi, φ0 + spread_phi]
    pub spread_r: f64,
    pub spread_phi: f64,
    /// the bins of P(R) at T
    pub bins: u32,
    /// the first `cloud` swimmers keep their positions at every sample (the page's animated
    /// cloud); 0: none
    pub cloud: u32,
}

impl Default for EnsembleSettings {
    fn default() -> Self {
        EnsembleSettings {
            model: ModelKind::Inertial,
            n: 512,
            t_end: 200.0,
            samples: 201,
            dt: 0.01,
            cutoff: Some(50.0),
            spread_r: 0.0,
            spread_phi: 0.0,
            bins: 40,
            cloud: 0,
        }
    }
}

/// Most swimmers of one ensemble (the CLI; the page allows 10⁴).
pub const N_MAX: u32 = ranges::N.max_u32();
/// Most swimmers whose positions are kept.
pub const CLOUD_MAX: u32 = ranges::CLOUD.max_u32();

impl EnsembleSettings {
    pub fn validate(&self) -> Result<(), FieldError> {
        ranges::N.check(self.n.into())?;
        ranges::SAMPLES.check(self.samples.into())?;
        ranges::BINS.check(self.bins.into())?;
        ranges::CLOUD.check(self.cloud.into())?;
        if self.cloud as u64 * self.samples as u64 > 4_000_000 {
            return Err(FieldError::new("cloud", self.cloud, "at most 4e6 kept positions (cloud × samples)"));
        }
        ranges::T.check(self.t_end)?;
        ranges::DT.check(self.dt)?;
        if let Some(c) = self.cutoff {
            ranges::CUTOFF.check(c)?;
        }
        ranges::SPREAD_R.check(self.spread_r)?;
        ranges::SPREAD_PHI.check(self.spread_phi)?;
        let steps = self.steps_per_sample() as f64 * (self.samples - 1) as f64 * self.n as f64;
        if steps > 1e12 {
            return Err(FieldError {
                field: "n",
                value: self.n.to_string(),
                allowed: "at most 1e12 swimmer-steps in all: fewer swimmers, a shorter t or a larger dt".into(),
            });
        }
        Ok(())
    }

    /// Steps between two samples: the interval T/(S − 1) cut into steps of at most dt.
    pub fn steps_per_sample(&self) -> u64 {
        self.steps_per_sample_at(self.dt)
    }

    fn steps_per_sample_at(&self, dt: f64) -> u64 {
        let interval = self.t_end / (self.samples - 1) as f64;
        (interval / dt - 1e-9).ceil().max(1.0) as u64
    }

    /// The radius up to which the step is kept stable: the cut-off, or without one the page's
    /// escape radius max(100, 20 R_int) (a swimmer past it without a cut-off has failed).
    pub fn limit_radius(&self, ic: &Initial) -> f64 {
        self.cutoff.unwrap_or_else(|| crate::trajectory::default_limit_radius(ic) + self.spread_r)
    }

    /// The step the swimmers take: dt, or the stability limit of the stochastic scheme there
    /// (the exponential Heun step; Heun's on the overdamped model), step_limit.rs.
    pub fn step(&self, p: &Params, ic: &Initial) -> StepChoice {
        self.step_at(p, ic, 0.0)
    }

    /// The step of a swimmer whose start spins faster than ω_M by `start_spin`.
    pub fn step_at(&self, p: &Params, ic: &Initial, start_spin: f64) -> StepChoice {
        StepChoice::new(p, self.model, self.limit_radius(ic), Scheme::ExpHeun, self.dt, start_spin)
    }

    /// Steps between two samples at the step the swimmers take.
    pub fn steps_per_sample_for(&self, p: &Params, ic: &Initial) -> u64 {
        self.steps_per_sample_at(self.step(p, ic).used)
    }
}

/// The statistics of an ensemble (the JSON of `rototaxis ensemble`).
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EnsembleStats {
    pub times: Vec<f64>,
    /// mean of |R(t) − R(0)|² over the swimmers inside the cut-off at t (an escaped swimmer is
    /// followed no further); null where none is
    #[cfg_attr(feature = "ts", ts(type = "Array<number | null>"))]
    pub msd: Series,
    /// its standard error (the sample's standard deviation over √n)
    #[cfg_attr(feature = "ts", ts(type = "Array<number | null>"))]
    pub msd_se: Series,
    /// mean of cos(φ(t) − φ(0)) over the same swimmers
    #[cfg_attr(feature = "ts", ts(type = "Array<number | null>"))]
    pub orientation_correlation: Series,
    /// its standard error
    #[cfg_attr(feature = "ts", ts(type = "Array<number | null>"))]
    pub orientation_se: Series,
    /// the fraction of swimmers that have not passed the cut-off by t
    pub confined_fraction: Vec<f64>,
    pub r_histogram: Histogram,
    pub mfpt: FirstPassage,
    /// swimmers counted (those whose state stayed finite)
    pub n: u32,
    /// swimmers whose state became non-finite: left out of every statistic
    pub failed: u32,
}

#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Histogram {
    /// bins + 1 edges from 0 to the cut-off (or to the largest R(T) without one)
    pub edges: Vec<f64>,
    pub counts: Vec<u32>,
    /// swimmers beyond the last edge
    pub beyond: u32,
}

/// The mean first-passage time to the cut-off over the swimmers that passed it by T (a mean
/// conditioned on escaping within T), with the normal 95 % interval of that mean.
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FirstPassage {
    pub mean: Option<f64>,
    pub ci95: Option<[f64; 2]>,
    pub escaped: u32,
}

/// Swimmers per block. A block's statistics are summed swimmer by swimmer in index order, and the
/// blocks are merged in index order (Chan's update of mean and squared deviations): the same
/// bits however the swimmers are cut into chunks, threads or the CLI's shards, whose unit is
/// the block (`Block`).
pub const BLOCK: u32 = 256;

/// The blocks of an ensemble of `s.n` swimmers; the last may hold fewer than `BLOCK`.
pub fn block_count(s: &EnsembleSettings) -> u32 {
    s.n.div_ceil(BLOCK)
}

/// The sums of a run of swimmers: one block, or the merged blocks before it.
#[derive(Debug, Clone, Default, PartialEq)]
struct Sums {
    /// per sample: the moments of |R − R(0)|² and of cos(φ − φ(0))
    d2: Vec<Moments>,
    cos: Vec<Moments>,
    confined: Vec<u32>,
    r_end: Vec<f64>,
    passages: Vec<f64>,
    failed: u32,
    steps: u64,
    /// the kept positions: per cloud swimmer in index order, per sample, x and y (NaN after a
    /// swimmer's state stopped being finite)
    cloud: Vec<f64>,
}

impl Sums {
    fn new(samples: usize) -> Self {
        Sums {
            d2: vec![Moments::default(); samples],
            cos: vec![Moments::default(); samples],
            confined: vec![0; samples],
            ..Sums::default()
        }
    }

    fn is_empty(&self) -> bool {
        self.r_end.is_empty() && self.failed == 0 && self.steps == 0
    }

    fn add(&mut self, w: Swimmer) {
        self.steps += w.steps;
        self.cloud.extend_from_slice(&w.xy);
        if !w.finite {
            self.failed += 1;
            return;
        }
        // an escaped swimmer counts in the moments up to its passage: at each sample the moments
        // are over the swimmers still inside, as many as `confined` counts
        let passed_at = w.passage.map(|(sample, _)| sample).unwrap_or(usize::MAX);
        for (k, (d2, c)) in w.d2.iter().zip(&w.cos).enumerate().take(passed_at) {
            self.d2[k].add(*d2);
            self.cos[k].add(*c);
        }
        for (k, c) in self.confined.iter_mut().enumerate() {
            if k < passed_at {
                *c += 1;
            }
        }
        if let Some((_, t)) = w.passage {
            self.passages.push(t);
        }
        self.r_end.push(w.r_end);
    }

    /// The next block's sums after these (the swimmers in index order).
    fn merge(&mut self, b: &Sums) {
        for (a, b) in self.d2.iter_mut().zip(&b.d2) {
            a.merge(b);
        }
        for (a, b) in self.cos.iter_mut().zip(&b.cos) {
            a.merge(b);
        }
        for (a, b) in self.confined.iter_mut().zip(&b.confined) {
            *a += b;
        }
        self.r_end.extend_from_slice(&b.r_end);
        self.passages.extend_from_slice(&b.passages);
        self.failed += b.failed;
        self.steps += b.steps;
        self.cloud.extend_from_slice(&b.cloud);
    }
}

/// One block's sums as the CLI's shards carry them (`ensemble --shard`, `merge`): swimmers
/// [index · BLOCK, (index + 1) · BLOCK) of the ensemble.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Block {
    pub index: u32,
    /// swimmers counted in the moments (the finite ones)
    pub counted: u64,
    pub msd_mean: Vec<f64>,
    pub msd_m2: Vec<f64>,
    pub cos_mean: Vec<f64>,
    pub cos_m2: Vec<f64>,
    pub confined: Vec<u32>,
    pub r_end: Vec<f64>,
    pub passages: Vec<f64>,
    pub failed: u32,
    pub steps: u64,
    /// the cloud's positions, a non-finite one as null
    #[serde(with = "nan_as_null")]
    pub cloud: Vec<f64>,
}

impl Block {
    #[cfg(not(target_arch = "wasm32"))]
    fn of(index: u32, s: &Sums) -> Block {
        let part = |m: &[Moments], f: fn(&Moments) -> f64| m.iter().map(f).collect::<Vec<f64>>();
        Block {
            index,
            counted: s.r_end.len() as u64,
            msd_mean: part(&s.d2, |m| m.mean),
            msd_m2: part(&s.d2, |m| m.m2),
            cos_mean: part(&s.cos, |m| m.mean),
            cos_m2: part(&s.cos, |m| m.m2),
            confined: s.confined.clone(),
            r_end: s.r_end.clone(),
            passages: s.passages.clone(),
            failed: s.failed,
            steps: s.steps,
            cloud: s.cloud.clone(),
        }
    }

    fn sums(&self, samples: usize) -> Result<Sums, FieldError> {
        let bad = |what: &'static str| FieldError {
            field: "blocks",
            value: format!("block {}", self.index),
            allowed: what.into(),
        };
        let lens =
            [self.msd_mean.len(), self.msd_m2.len(), self.cos_mean.len(), self.cos_m2.len(), self.confined.len()];
        if lens.iter().any(|&l| l != samples) {
            return Err(bad("a value per sample of the run's settings"));
        }
        if self.r_end.len() as u64 != self.counted {
            return Err(bad("an R(T) per counted swimmer"));
        }
        if self.confined.iter().any(|&c| c as u64 > self.counted) {
            return Err(bad("at most the counted swimmers inside the cut-off at each sample"));
        }
        // the moments at sample k are over the swimmers still inside then (`Sums::add`)
        let moments = |mean: &[f64], m2: &[f64]| {
            mean.iter()
                .zip(m2)
                .zip(&self.confined)
                .map(|((&mean, &m2), &n)| Moments { n: n as u64, mean, m2 })
                .collect()
        };
        Ok(Sums {
            d2: moments(&self.msd_mean, &self.msd_m2),
            cos: moments(&self.cos_mean, &self.cos_m2),
            confined: self.confined.clone(),
            r_end: self.r_end.clone(),
            passages: self.passages.clone(),
            failed: self.failed,
            steps: self.steps,
            cloud: self.cloud.clone(),
        })
    }
}

/// JSON has no NaN: a non-finite number is written as null and read back as NaN.
/// A statistic per sample, NaN where it has no value (no swimmer inside the cut-off), written as
/// null in JSON. It reads as the Vec of its values.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Series(pub Vec<f64>);

impl std::ops::Deref for Series {
    type Target = Vec<f64>;
    fn deref(&self) -> &Vec<f64> {
        &self.0
    }
}

impl<'a> IntoIterator for &'a Series {
    type Item = &'a f64;
    type IntoIter = std::slice::Iter<'a, f64>;
    fn into_iter(self) -> Self::IntoIter {
        self.0.iter()
    }
}

impl Serialize for Series {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        nan_as_null::serialize(&self.0, s)
    }
}

mod nan_as_null {
    use serde::{Deserialize, Deserializer, Serializer};

    pub fn serialize<S: Serializer>(v: &[f64], s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(v.iter().map(|x| x.is_finite().then_some(*x)))
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<f64>, D::Error> {
        Ok(Vec::<Option<f64>>::deserialize(d)?.into_iter().map(|x| x.unwrap_or(f64::NAN)).collect())
    }
}

/// An ensemble in progress: swimmers are integrated one after another (`run` takes a step
/// budget), summed in blocks of `BLOCK` merged in order.
pub struct EnsembleRun {
    p: Params,
    ic: Initial,
    s: EnsembleSettings,
    next: u32,
    /// the blocks done, merged
    done: Sums,
    /// the block in progress
    block: Sums,
}

impl EnsembleRun {
    pub fn new(p: &Params, ic: &Initial, s: &EnsembleSettings) -> Result<Self, FieldError> {
        p.validate()?;
        ic.validate()?;
        s.validate()?;
        let steps = s.steps_per_sample_for(p, ic) as f64 * (s.samples - 1) as f64 * s.n as f64;
        if steps > 1e12 {
            return Err(FieldError {
                field: "n",
                value: s.n.to_string(),
                allowed: "at most 1e12 swimmer-steps at the step these parameters allow: fewer swimmers, a shorter t or a smaller cut-off".into(),
            });
        }
        let k = s.samples as usize;
        let mut done = Sums::new(k);
        done.r_end.reserve(s.n as usize);
        done.cloud.reserve(2 * k * s.cloud.min(s.n) as usize);
        Ok(EnsembleRun { p: *p, ic: *ic, s: *s, next: 0, done, block: Sums::new(k) })
    }

    /// The run of `s.n` swimmers from its blocks' sums, merged in index order: every block
    /// exactly once (`ensemble --shard` computes some, `merge` joins them).
    pub fn from_blocks(p: &Params, ic: &Initial, s: &EnsembleSettings, blocks: &[Block]) -> Result<Self, FieldError> {
        let mut run = EnsembleRun::new(p, ic, s)?;
        let total = block_count(s);
        if blocks.len() as u32 != total || blocks.iter().enumerate().any(|(i, b)| b.index != i as u32) {
            return Err(FieldError {
                field: "blocks",
                value: format!("{} blocks", blocks.len()),
                allowed: "every block of the run once, in order".into(),
            });
        }
        for b in blocks {
            run.done.merge(&b.sums(s.samples as usize)?);
        }
        run.next = s.n;
        Ok(run)
    }

    /// The kept positions of the swimmers done so far (`EnsembleSettings::cloud`): swimmer-major,
    /// then sample, then x and y, in the rest frame.
    pub fn cloud(&self) -> Vec<f64> {
        let mut c = self.done.cloud.clone();
        c.extend_from_slice(&self.block.cloud);
        c
    }

    pub fn swimmers_done(&self) -> u32 {
        self.next
    }

    pub fn steps(&self) -> u64 {
        self.done.steps + self.block.steps
    }

    pub fn is_done(&self) -> bool {
        self.next >= self.s.n
    }

    /// Integrate whole swimmers until about `step_budget` steps are spent or all are done.
    pub fn run(&mut self, step_budget: u64) -> bool {
        let start = self.steps();
        while !self.is_done() && self.steps() - start < step_budget {
            let swimmer = self.swimmer(self.next);
            self.block.add(swimmer);
            self.next += 1;
            if self.next.is_multiple_of(BLOCK) || self.is_done() {
                let block = std::mem::replace(&mut self.block, Sums::new(self.s.samples as usize));
                self.done.merge(&block);
            }
        }
        self.is_done()
    }

    /// The statistics of the swimmers done so far.
    pub fn stats(&self) -> EnsembleStats {
        if self.block.is_empty() {
            return self.stats_of(&self.done);
        }
        let mut all = self.done.clone();
        all.merge(&self.block);
        self.stats_of(&all)
    }

    fn stats_of(&self, sums: &Sums) -> EnsembleStats {
        let n = sums.r_end.len() as u32;
        let nf = n.max(1) as f64;
        let samples = self.s.samples as usize;
        let times = (0..samples).map(|k| self.s.t_end * k as f64 / (samples - 1) as f64).collect();
        // a sample with no swimmer inside has no moments: NaN, null in JSON
        let known = |m: &Moments, x: f64| if m.n > 0 { x } else { f64::NAN };
        let means = |m: &[Moments]| Series(m.iter().map(|x| known(x, x.mean)).collect());
        let errors = |m: &[Moments]| Series(m.iter().map(|x| known(x, x.standard_error())).collect());
        EnsembleStats {
            times,
            msd: means(&sums.d2),
            msd_se: errors(&sums.d2),
            orientation_correlation: means(&sums.cos),
            orientation_se: errors(&sums.cos),
            confined_fraction: sums.confined.iter().map(|&c| c as f64 / nf).collect(),
            r_histogram: self.histogram(&sums.r_end),
            mfpt: first_passage(&sums.passages),
            n,
            failed: sums.failed,
        }
    }

    fn histogram(&self, r_end: &[f64]) -> Histogram {
        let bins = self.s.bins as usize;
        let top = self.s.cutoff.unwrap_or_else(|| r_end.iter().copied().fold(0.0, f64::max)).max(f64::MIN_POSITIVE);
        let edges: Vec<f64> = (0..=bins).map(|i| top * i as f64 / bins as f64).collect();
        let mut counts = vec![0u32; bins];
        let mut beyond = 0;
        for &r in r_end {
            if r > top {
                beyond += 1;
            } else {
                counts[((r / top * bins as f64) as usize).min(bins - 1)] += 1;
            }
        }
        Histogram { edges, counts, beyond }
    }
}

/// A running mean and sum of squared deviations (Welford): exact for identical values, and the
/// same bits for the same sequence of values; two runs merge by Chan's update.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
struct Moments {
    n: u64,
    mean: f64,
    m2: f64,
}

impl Moments {
    fn add(&mut self, x: f64) {
        self.n += 1;
        let d = x - self.mean;
        self.mean += d / self.n as f64;
        self.m2 += d * (x - self.mean);
    }

    /// The moments of these values followed by `b`'s (Chan, Golub & LeVeque): an empty side
    /// leaves the other's bits as they are.
    fn merge(&mut self, b: &Moments) {
        if b.n == 0 {
            return;
        }
        if self.n == 0 {
            *self = *b;
            return;
        }
        let n = self.n + b.n;
        let (na, nb, nn) = (self.n as f64, b.n as f64, n as f64);
        let d = b.mean - self.mean;
        self.mean += d * nb / nn;
        self.m2 += b.m2 + d * d * na * nb / nn;
        self.n = n;
    }

    /// The standard error of the mean: the sample's standard deviation over √n.
    fn standard_error(&self) -> f64 {
        if self.n < 2 {
            return 0.0;
        }
        let n = self.n as f64;
        (self.m2 / (n - 1.0) / n).sqrt()
    }
}

fn first_passage(times: &[f64]) -> FirstPassage {
    let escaped = times.len() as u32;
    if times.is_empty() {
        return FirstPassage { mean: None, ci95: None, escaped };
    }
    let n = times.len() as f64;
    let mean = times.iter().sum::<f64>() / n;
    let ci95 = (times.len() > 1).then(|| {
        let var = times.iter().map(|t| (t - mean) * (t - mean)).sum::<f64>() / (n - 1.0);
        let half = 1.959964 * (var / n).sqrt();
        [mean - half, mean + half]
    });
    FirstPassage { mean: Some(mean), ci95, escaped }
}

/// Swimmer k's start: the ensemble's initial condition moved within the cloud by two uniform
/// draws, the first two numbers of its stream.
fn start_of(ic: &Initial, s: &EnsembleSettings, rng: &mut Rng) -> Initial {
    let (u, v) = (rng.uniform(), rng.uniform());
    Initial {
        r0: (ic.r0 + s.spread_r * (2.0 * u - 1.0)).max(0.0),
        phi0: ic.phi0 + s.spread_phi * (2.0 * v - 1.0),
        ..*ic
    }
}

/// Where x, y and φ sit in a model's state.
#[derive(Clone, Copy)]
struct Layout {
    x: usize,
    y: usize,
    phi: usize,
}

fn ix_inertial() -> Layout {
    use crate::models::ix;
    Layout { x: ix::X, y: ix::Y, phi: ix::PHI }
}

fn ix_overdamped() -> Layout {
    use crate::models::od;
    Layout { x: od::X, y: od::Y, phi: od::PHI }
}

/// One swimmer's contribution: |R − R(0)|² and cos(φ − φ(0)) at every sample, the sample
/// interval and time of its first passage, R(T).
struct Swimmer {
    d2: Vec<f64>,
    cos: Vec<f64>,
    passage: Option<(usize, f64)>,
    r_end: f64,
    finite: bool,
    steps: u64,
    /// x and y at every sample when the swimmer is in the cloud, else empty
    xy: Vec<f64>,
}

/// One swimmer's run: state y (in the variables of `sys`), `origin` its start for the bounds.
#[allow(clippy::too_many_arguments)] // the run's parts, as `swimmer` hands them over
fn path<S: MapModel<N>, const N: usize>(
    sys: &S,
    mut y: [f64; N],
    origin: Start,
    at: Layout,
    s: &EnsembleSettings,
    step: &StepChoice,
    bounds: &Bounds,
    limit_radius: f64,
    rng: &mut Rng,
    keep: bool,
) -> Swimmer {
    let samples = s.samples as usize;
    let per = s.steps_per_sample_at(step.used);
    let h = s.t_end / ((samples - 1) as u64 * per) as f64;
    let rates = sys.rates();
    let co: [ExpHeunCoeffs; N] = std::array::from_fn(|i| ExpHeunCoeffs::new(rates[i], h));
    // an exponential scheme takes its first interval in graded sub-steps (etd::Layer)
    let layer = rates.iter().any(|&r| r > 0.0).then(|| Layer::new(sys, h));
    let (x0, y0, phi0) = (y[at.x], y[at.y], y[at.phi]);
    let rc2 = s.cutoff.map(|c| c * c);
    let lim2 = limit_radius * limit_radius;
    let mut w = Swimmer {
        d2: vec![0.0; samples],
        cos: vec![0.0; samples],
        passage: None,
        r_end: (x0 * x0 + y0 * y0).sqrt(),
        finite: true,
        steps: 0,
        xy: if keep { vec![f64::NAN; 2 * samples] } else { Vec::new() },
    };
    w.cos[0] = 1.0;
    if keep {
        (w.xy[0], w.xy[1]) = (x0, y0);
    }
    let r2_start = x0 * x0 + y0 * y0;
    if rc2.is_some_and(|c| r2_start > c) {
        // escaped at t = 0: in no statistic but the passages and R(T)
        w.passage = Some((0, 0.0));
        return w;
    }
    let mut r2_prev = r2_start;
    for k in 1..samples {
        for j in 0..per {
            match &layer {
                Some(l) if k == 1 && j == 0 => l.exp_heun(sys, &mut y, rng),
                _ => exp_heun_step(sys, &co, &mut y, h, rng),
            }
            w.steps += 1;
            let r2 = y[at.x] * y[at.x] + y[at.y] * y[at.y];
            if w.passage.is_none() {
                if let Some(c2) = rc2 {
                    if r2 > c2 {
                        // a passage counts only from a state the equations can reach (physical.rs)
                        if !sys.physical(bounds, &origin, &y, r2.sqrt(), r2_prev.sqrt(), h) {
                            w.finite = false;
                            return w;
                        }
                        // the crossing, interpolated linearly in R within the step
                        let (a, b, c) = (r2_prev.sqrt(), r2.sqrt(), c2.sqrt());
                        let t = ((k - 1) as u64 * per + j) as f64 * h + h * (c - a) / (b - a);
                        w.passage = Some((k, t));
                        // an escaped swimmer is followed no further: past the cut-off its step is
                        // not stable (step_limit.rs holds it to R ≤ R_c), and the statistics at t
                        // are those of the swimmers still inside (docs/physics.md, "Noise")
                        w.r_end = b;
                        if keep {
                            (w.xy[2 * k], w.xy[2 * k + 1]) = (y[at.x], y[at.y]);
                        }
                        return w;
                    }
                }
            }
            // without a cut-off, a swimmer past the radius its step is stable to has failed
            if rc2.is_none() && r2 > lim2 {
                w.finite = false;
                return w;
            }
            r2_prev = r2;
        }
        if !y.iter().all(|v| v.is_finite()) {
            w.finite = false;
            return w;
        }
        if keep {
            (w.xy[2 * k], w.xy[2 * k + 1]) = (y[at.x], y[at.y]);
        }
        let (dx, dy) = (y[at.x] - x0, y[at.y] - y0);
        w.d2[k] = dx * dx + dy * dy;
        w.cos[k] = libm::cos(y[at.phi] - phi0);
    }
    w.r_end = r2_prev.sqrt();
    w
}

/// A whole ensemble at once, its blocks over `threads` threads (native only): the same bits for
/// any thread count, since blocks are merged in order.
#[cfg(not(target_arch = "wasm32"))]
pub fn run_parallel(
    p: &Params,
    ic: &Initial,
    s: &EnsembleSettings,
    threads: usize,
) -> Result<EnsembleStats, FieldError> {
    Ok(run_blocks(p, ic, s, threads)?.stats())
}

/// `run_parallel`'s finished run, with its cloud.
#[cfg(not(target_arch = "wasm32"))]
pub fn run_blocks(p: &Params, ic: &Initial, s: &EnsembleSettings, threads: usize) -> Result<EnsembleRun, FieldError> {
    let blocks = block_range(p, ic, s, 0..block_count(s), threads)?;
    EnsembleRun::from_blocks(p, ic, s, &blocks)
}

/// The sums of blocks `range` (a shard of the run), over `threads` threads (native only).
#[cfg(not(target_arch = "wasm32"))]
pub fn block_range(
    p: &Params,
    ic: &Initial,
    s: &EnsembleSettings,
    range: std::ops::Range<u32>,
    threads: usize,
) -> Result<Vec<Block>, FieldError> {
    use rayon::prelude::*;
    EnsembleRun::new(p, ic, s)?;
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().map_err(|_| FieldError {
        field: "threads",
        value: threads.to_string(),
        allowed: "a thread count this machine can start".into(),
    })?;
    let blocks: Vec<u32> = range.filter(|&b| b < block_count(s)).collect();
    Ok(pool.install(|| {
        blocks
            .par_iter()
            .map(|&b| {
                let mut one = EnsembleRun::new(p, ic, s).expect("validated above");
                let mut sums = Sums::new(s.samples as usize);
                for k in b * BLOCK..((b + 1) * BLOCK).min(s.n) {
                    sums.add(one.swimmer(k));
                }
                Block::of(b, &sums)
            })
            .collect()
    }))
}

impl EnsembleRun {
    /// Swimmer k's path (the body of `run`, for the parallel runner).
    fn swimmer(&mut self, k: u32) -> Swimmer {
        let mut rng = Rng::stream(self.p.seed, k as u64);
        let ic = start_of(&self.ic, &self.s, &mut rng);
        let keep = k < self.s.cloud;
        let limit = self.s.limit_radius(&self.ic);
        let bounds = Bounds::new(&self.p, self.s.model, limit);
        let step = self.s.step(&self.p, &self.ic);
        match self.s.model {
            ModelKind::Inertial => {
                let u0 = Inertial::new(self.p).initial_state(&ic);
                let origin = bounds.start(&u0);
                let step = self.s.step_at(&self.p, &self.ic, origin.spin);
                let sys = Relative::new(&self.p, step.used);
                let y0 = sys.from_rest(&u0);
                path(&sys, y0, origin, ix_inertial(), &self.s, &step, &bounds, limit, &mut rng, keep)
            }
            ModelKind::Overdamped => {
                let sys = Overdamped::new(self.p);
                let y0 = sys.initial_state(&ic);
                path(&sys, y0, Start::default(), ix_overdamped(), &self.s, &step, &bounds, limit, &mut rng, keep)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Moments;

    fn of(xs: &[f64]) -> Moments {
        let mut m = Moments::default();
        for &x in xs {
            m.add(x);
        }
        m
    }

    /// Chan's merge of two runs is the one run's mean and squared deviations (to rounding), an
    /// empty side changes nothing, and identical values stay exact.
    #[test]
    fn merged_moments_are_the_moments_of_all_the_values() {
        let xs: Vec<f64> = (0..1000).map(|i| ((i * 7919) % 1013) as f64 / 17.0 + 3.0).collect();
        let whole = of(&xs);
        let mut a = of(&xs[..313]);
        a.merge(&of(&xs[313..]));
        assert_eq!(a.n, whole.n);
        assert!((a.mean - whole.mean).abs() < 1e-13 * whole.mean.abs());
        assert!((a.m2 - whole.m2).abs() < 1e-12 * whole.m2);
        // the exact values: mean and sum of squared deviations computed directly
        let mean = xs.iter().sum::<f64>() / xs.len() as f64;
        let m2: f64 = xs.iter().map(|x| (x - mean) * (x - mean)).sum();
        assert!((a.mean - mean).abs() < 1e-12 * mean && (a.m2 - m2).abs() < 1e-10 * m2);
        let mut e = Moments::default();
        e.merge(&whole);
        assert_eq!(e, whole);
        let mut w = whole;
        w.merge(&Moments::default());
        assert_eq!(w, whole);
        let mut same = of(&[2.5; 100]);
        same.merge(&of(&[2.5; 37]));
        assert_eq!((same.mean, same.m2), (2.5, 0.0));
    }
}
