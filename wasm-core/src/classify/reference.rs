//! The reference maps of the convergence study (docs/physics.md, "Accuracy of the maps"): every
//! cell integrated with adaptive Dormand–Prince 5(4) at a tight tolerance, no shortcut. Slow, and
//! scalar: the page never uses it; `rototaxis phase-diagram --method dopri5` and
//! `scripts/convergence.mjs` do, to check that the fixed-step RK4 of the maps has converged.

use super::{Grid, Outcome};
use crate::integrate::{Dopri5, Tolerances};
use crate::models::{Inertial, Overdamped, System};
use crate::params::{ModelKind, Params};

/// The largest step of the reference: R changes by at most |Ṙ| h ≲ 1 per step near the cut-off,
/// so a cell cannot pass the cut-off and come back within one step unseen.
pub const H_MAX: f64 = 0.05;

/// How the reference integrates: DP5's relative tolerance (absolute: 1e-2 of it) and largest step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reference {
    pub rtol: f64,
    pub h_max: f64,
}

impl Reference {
    pub fn validate(&self) -> Result<(), crate::schema::FieldError> {
        crate::schema::reference::RTOL.check(self.rtol)?;
        crate::schema::reference::H_MAX.check(self.h_max)
    }
}

/// The fate of one cell at T (cut-off `cutoff`), and the right-hand-side evaluations it took.
#[allow(clippy::too_many_arguments)]
pub fn cell(
    p: &Params,
    model: ModelKind,
    grid: &Grid,
    col: u32,
    row: u32,
    t_end: f64,
    cutoff: f64,
    r: Reference,
) -> (Outcome, u64) {
    let ic = grid.initial(col, row);
    let tol = Tolerances { rtol: r.rtol, atol: r.rtol * 1e-2 };
    match model {
        ModelKind::Inertial => {
            let sys = Inertial::new(*p);
            run(&sys, sys.initial_state(&ic), t_end, cutoff, tol, r.h_max)
        }
        ModelKind::Overdamped => {
            let sys = Overdamped::new(*p);
            run(&sys, sys.initial_state(&ic), t_end, cutoff, tol, r.h_max)
        }
    }
}

fn run<S: System<N>, const N: usize>(
    sys: &S,
    y0: [f64; N],
    t_end: f64,
    cutoff: f64,
    tol: Tolerances,
    h_max: f64,
) -> (Outcome, u64) {
    let rc2 = cutoff * cutoff;
    if y0[0] * y0[0] + y0[1] * y0[1] > rc2 {
        return (Outcome::Escaped, 0);
    }
    let mut s = Dopri5::new(0.0, y0, tol);
    s.h_max = h_max;
    while s.t < t_end {
        if s.step(sys, t_end).is_err() {
            return (Outcome::Failed, s.stats.rhs_evals);
        }
        let r2 = s.y[0] * s.y[0] + s.y[1] * s.y[1];
        if !(r2 <= rc2) {
            let outcome = if r2.is_finite() { Outcome::Escaped } else { Outcome::Failed };
            return (outcome, s.stats.rhs_evals);
        }
    }
    (Outcome::Confined, s.stats.rhs_evals)
}
