//! Levenberg–Marquardt on the normal equations, for Jacobians that are mostly zeros.
//!
//! Why not the `levenberg-marquardt` crate (a port of MINPACK's lmder, tried first): it
//! factors the dense Jacobian by Householder QR at every iteration. The shooting Jacobian of a
//! 2,000-sample track in 20 windows is 4,114 × 124 and 95 % zeros; on it the crate spent 93 % of
//! a 19.6 s fit in its QR (perf, 2026-12-22). Here JᵀJ is formed from each column's band of
//! non-zero rows and solved by Cholesky: the same fit takes a fraction of a second.
//!
//! The iteration is Marquardt's, with Nielsen's update of the damping (K. Madsen, H. B. Nielsen,
//! O. Tingleff, "Methods for non-linear least squares problems", DTU 2004, Algorithm 3.16),
//! scaled by diag(JᵀJ), and a bound on each step's size per unknown (`Problem::max_step`).

use nalgebra::{DMatrix, DVector};

/// A least-squares problem: the residuals r(x), their Jacobian, and where its columns are zero.
pub trait Problem {
    fn residuals(&self, x: &DVector<f64>) -> Option<DVector<f64>>;
    fn jacobian(&self, x: &DVector<f64>) -> Option<DMatrix<f64>>;
    /// Column j's non-zero rows lie in `bands()[j]` (start, end): JᵀJ skips the rest.
    fn bands(&self) -> Vec<(usize, usize)>;
    /// The largest |δ_j| of one step in unknown j (f64::INFINITY: none).
    fn max_step(&self) -> Vec<f64>;
}

/// How the iteration ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Termination {
    /// the relative decrease of the cost fell below `FTOL`
    Cost,
    /// the step fell below `XTOL` relative to the unknowns
    Step,
    /// the gradient vanished (below `GTOL`)
    Gradient,
    /// the budget of evaluations ran out
    Budget,
    /// the residuals or the Jacobian could not be evaluated at the start
    NotEvaluable,
    /// the damped normal equations could not be solved at any damping
    Singular,
}

impl Termination {
    pub fn converged(self) -> bool {
        matches!(self, Termination::Cost | Termination::Step | Termination::Gradient)
    }
}

/// The result of a minimisation.
#[derive(Debug, Clone)]
pub struct Report {
    pub x: DVector<f64>,
    /// ½‖r‖² at `x`
    pub cost: f64,
    pub evaluations: usize,
    pub termination: Termination,
}

const FTOL: f64 = 1e-10;
const XTOL: f64 = 1e-10;
const GTOL: f64 = 1e-12;
/// The first damping μ: the step solves (JᵀJ + μ diag(JᵀJ)) δ = −Jᵀr, so μ is relative to
/// each unknown's own curvature (not to the largest of them: with residuals in units of a small
/// σ that would start μ at 1e13 and stop at once on a step of nothing).
const TAU: f64 = 1e-3;
/// The floor of the scaling diag(JᵀJ), relative to its largest element: a column that is
/// all but zero still damps its unknown.
const SCALE_FLOOR: f64 = 1e-12;

/// JᵀJ and Jᵀr, each pair of columns over the rows both can be non-zero in.
pub fn normal_equations(j: &DMatrix<f64>, r: &DVector<f64>, bands: &[(usize, usize)]) -> (DMatrix<f64>, DVector<f64>) {
    let n = j.ncols();
    let mut a = DMatrix::zeros(n, n);
    let mut g = DVector::zeros(n);
    for p in 0..n {
        let cp = j.column(p);
        let (lo_p, hi_p) = bands[p];
        g[p] = (lo_p..hi_p).map(|i| cp[i] * r[i]).sum();
        for q in p..n {
            let (lo, hi) = (lo_p.max(bands[q].0), hi_p.min(bands[q].1));
            if lo >= hi {
                continue;
            }
            let cq = j.column(q);
            let v: f64 = (lo..hi).map(|i| cp[i] * cq[i]).sum();
            a[(p, q)] = v;
            a[(q, p)] = v;
        }
    }
    (a, g)
}

/// Minimise ½‖r(x)‖² from `x0` within `budget` evaluations of r (each Jacobian counts as one).
pub fn minimize<P: Problem>(problem: &P, x0: DVector<f64>, budget: usize) -> Report {
    let bands = problem.bands();
    let max_step = problem.max_step();
    let mut x = x0;
    let mut evaluations = 1;
    let fail = |x: DVector<f64>, evaluations, termination| Report { x, cost: f64::INFINITY, evaluations, termination };
    let Some(mut r) = problem.residuals(&x) else { return fail(x, evaluations, Termination::NotEvaluable) };
    let mut cost = 0.5 * r.norm_squared();
    let Some(jac) = problem.jacobian(&x) else { return fail(x, evaluations, Termination::NotEvaluable) };
    evaluations += 1;
    let (mut a, mut g) = normal_equations(&jac, &r, &bands);
    let mut mu = TAU;
    let mut nu = 2.0;
    let report = |x, cost, evaluations, termination| Report { x, cost, evaluations, termination };
    loop {
        if g.amax() <= GTOL {
            return report(x, cost, evaluations, Termination::Gradient);
        }
        if evaluations >= budget {
            return report(x, cost, evaluations, Termination::Budget);
        }
        let floor = SCALE_FLOOR * (0..a.nrows()).map(|i| a[(i, i)]).fold(0.0, f64::max);
        let damping: Vec<f64> = (0..a.nrows()).map(|i| mu * a[(i, i)].max(floor).max(f64::MIN_POSITIVE)).collect();
        let mut damped = a.clone();
        for (i, d) in damping.iter().enumerate() {
            damped[(i, i)] += d;
        }
        let Some(chol) = damped.cholesky() else {
            mu *= nu;
            nu *= 2.0;
            if !mu.is_finite() {
                return report(x, cost, evaluations, Termination::Singular);
            }
            continue;
        };
        let step = chol.solve(&(-&g));
        // a step longer than an unknown allows is damped more, without evaluating it
        if step.iter().zip(&max_step).any(|(d, m)| d.abs() > *m) {
            mu *= nu;
            nu *= 2.0;
            continue;
        }
        if step.norm() <= XTOL * (x.norm() + XTOL) {
            return report(x, cost, evaluations, Termination::Step);
        }
        let x_new = &x + &step;
        evaluations += 1;
        let trial = problem.residuals(&x_new);
        let new_cost = trial.as_ref().map_or(f64::INFINITY, |t| 0.5 * t.norm_squared());
        // the decrease the linear model predicts: ½ δᵀ(μ D δ − g)
        let predicted: f64 = 0.5 * (0..step.len()).map(|i| step[i] * (damping[i] * step[i] - g[i])).sum::<f64>();
        let rho = (cost - new_cost) / predicted;
        if new_cost.is_finite() && rho > 0.0 {
            let decrease = cost - new_cost;
            x = x_new;
            r = trial.unwrap_or(r);
            cost = new_cost;
            if decrease <= FTOL * cost {
                return report(x, cost, evaluations, Termination::Cost);
            }
            let Some(jac) = problem.jacobian(&x) else {
                return report(x, cost, evaluations, Termination::NotEvaluable);
            };
            evaluations += 1;
            (a, g) = normal_equations(&jac, &r, &bands);
            let q = 2.0 * rho - 1.0;
            mu *= (1.0 - q * q * q).max(1.0 / 3.0);
            nu = 2.0;
        } else {
            mu *= nu;
            nu *= 2.0;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Rosenbrock's valley as residuals (10(y − x²), 1 − x): its minimum (1, 1) is exact.
    struct Rosenbrock;

    impl Problem for Rosenbrock {
        fn residuals(&self, x: &DVector<f64>) -> Option<DVector<f64>> {
            Some(DVector::from_vec(vec![10.0 * (x[1] - x[0] * x[0]), 1.0 - x[0]]))
        }
        fn jacobian(&self, x: &DVector<f64>) -> Option<DMatrix<f64>> {
            Some(DMatrix::from_row_slice(2, 2, &[-20.0 * x[0], 10.0, -1.0, 0.0]))
        }
        fn bands(&self) -> Vec<(usize, usize)> {
            vec![(0, 2), (0, 1)]
        }
        fn max_step(&self) -> Vec<f64> {
            vec![f64::INFINITY; 2]
        }
    }

    #[test]
    fn finds_rosenbrocks_minimum_from_the_classic_start() {
        let rep = minimize(&Rosenbrock, DVector::from_vec(vec![-1.2, 1.0]), 1000);
        assert!(rep.termination.converged(), "{:?}", rep.termination);
        assert!((rep.x[0] - 1.0).abs() < 1e-8 && (rep.x[1] - 1.0).abs() < 1e-8, "{}", rep.x);
    }

    #[test]
    fn the_banded_normal_equations_equal_the_dense_ones() {
        // column 1 is zero outside rows 0..2, column 2 outside 2..4
        let j = DMatrix::from_row_slice(4, 3, &[1.0, 2.0, 0.0, 3.0, -1.0, 0.0, 0.5, 0.0, 4.0, -2.0, 0.0, 1.5]);
        let r = DVector::from_vec(vec![0.3, -0.7, 1.1, 0.2]);
        let (a, g) = normal_equations(&j, &r, &[(0, 4), (0, 2), (2, 4)]);
        assert!((a - j.transpose() * &j).amax() < 1e-15);
        assert!((g - j.transpose() * &r).amax() < 1e-15);
    }
}
