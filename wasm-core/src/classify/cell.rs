//! One cell at a time, the scalar path: every model and method, with or without noise. A tile's
//! noise-free inertial cells take the batched kernels (kernel.rs) instead, which give the same bits.

use super::decide::{decide, starts_beyond};
use super::early::{self, EarlyStop};
use super::{adaptive, kernel, lanes, orbit, CellResult, ClassifySettings, MapMethod, Outcome};
use crate::integrate::{all_finite, etd, etdrk4_step, exp_heun_step, ExpHeunCoeffs, Split};
use crate::models::{od, Inertial, Overdamped, Relative};
use crate::params::{FieldError, Initial, ModelKind, Params};
use crate::physical::{Bounds, Start};
use crate::rng::Rng;
use crate::step_limit::StepChoice;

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

pub(super) fn classify_unchecked(p: &Params, ic: &Initial, settings: &ClassifySettings, stream: u64) -> CellResult {
    let orbits = (settings.model == ModelKind::Overdamped).then(|| orbit::Orbits::new(p));
    classify_realization(p, ic, settings, stream, 0, orbits.as_ref())
}

/// The seed of realisation r of a noisy cell: realisation 0 is the map's single noisy run, and
/// realisation r draws from `Rng::stream(seed + r·φ64, cell)`, so the first K of them are the
/// same for any larger K (a probability map refines by adding realisations).
fn realization_seed(seed: u64, r: u32) -> u64 {
    seed.wrapping_add((r as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15))
}

pub(super) fn classify_realization(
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
            kernel::run_cells(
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::classify::Outcome;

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
}
