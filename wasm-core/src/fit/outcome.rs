//! What the fitted swimmer does: its fitted initial state run on, as a phase-diagram cell is, to
//! the maps' final time T or until it passes their cut-off (docs/physics.md: T = 200, cut-off 50),
//! and, for the inertial model, the circle it settles on with that circle's linear stability
//! (limit_cycles.rs, eqs. 15–23).

use serde::Serialize;

use super::shoot::{simulate, state_dim, substep, H_ACCURACY};
use crate::classify::ClassifySettings;
use crate::limit_cycles::{self, Stability};
use crate::params::{ModelKind, Params};

/// The fate of the fitted swimmer.
#[derive(Debug, Clone, Serialize)]
pub struct Outcome {
    /// "confined" (R stayed within the cut-off until T) or "escaping" (it passed the cut-off)
    pub class: &'static str,
    /// the time after the first sample at which R passed the cut-off
    pub t_escape: Option<f64>,
    /// R at T, or at the escape
    pub r_final: f64,
    /// inertial and confined: the circle whose R0 is nearest R(T), with its stability
    pub circle: Option<Stability>,
    /// |R(T) − R0| + R0 |θ̇(T) − ω0| of that circle, in units of l
    pub circle_distance: Option<f64>,
    /// the run's final time and cut-off
    pub t_end: f64,
    pub cutoff: f64,
}

/// Run the fitted state `s0` (`shoot::state_dim` components) of `model` at `p` to the maps' T.
pub fn outcome(model: ModelKind, p: &Params, s0: &[f64]) -> Option<Outcome> {
    let settings = ClassifySettings::default();
    let (t_end, cutoff) = (settings.t_end, settings.cutoff);
    let h = substep(p, model, cutoff, H_ACCURACY);
    let d = state_dim(model);
    let mut s = s0[..d].to_vec();
    let mut t = 0.0;
    let radius = |s: &[f64]| libm::hypot(s[0], s[1]);
    while t < t_end {
        let next = (t + 1.0).min(t_end);
        let states = simulate(model, p, &s, &[t, next], h)?;
        s.copy_from_slice(&states[d..]);
        t = next;
        if radius(&s) > cutoff {
            return Some(Outcome {
                class: "escaping",
                t_escape: Some(t),
                r_final: radius(&s),
                circle: None,
                circle_distance: None,
                t_end,
                cutoff,
            });
        }
    }
    let r_final = radius(&s);
    // B− and B+ share R0 (docs/physics.md): the circle is told by R and the angular speed θ̇
    let distance = |c: &Stability| {
        let theta_dot = (s[0] * s[3] - s[1] * s[2]) / (r_final * r_final).max(f64::MIN_POSITIVE);
        (c.circle.r0 - r_final).abs() + (c.circle.omega0 - theta_dot).abs() * c.circle.r0
    };
    let nearest = match model {
        ModelKind::Overdamped => None,
        ModelKind::Inertial => {
            limit_cycles::stability(p).ok()?.into_iter().min_by(|a, b| distance(a).total_cmp(&distance(b)))
        }
    };
    let circle_distance = nearest.as_ref().map(distance);
    Some(Outcome { class: "confined", t_escape: None, r_final, circle: nearest, circle_distance, t_end, cutoff })
}
