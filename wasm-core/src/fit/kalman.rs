//! Process noise: the likelihood of a track under eqs. (1)–(2) with their Langevin forces
//! (docs/physics.md, "Noise and internal torque": f = γ√(2D_t) ξ on the velocity, g = γ_R√(2D_r) ξ
//! on φ̇) and Gaussian measurement noise, by the extended Kalman filter; and its maximum over
//! D_t, D_r, σ (and σ_φ) with the dynamic parameters held at a deterministic fit's estimates.
//!
//! Between two samples the filter's mean follows the deterministic equations by RK4 substeps,
//! and its covariance P follows P ← F P Fᵀ + Q h per substep, F the substep map's Jacobian (central
//! differences) and Q = diag(0, 0, q_t, q_t, 0, q_r), q_t = (γ/m)² 2D_t, q_r = (γ_R/J)² 2D_r. At
//! a sample the innovation ν (x, y and φ wrapped, when given) updates both; the log-likelihood is
//! −½ Σ (νᵀS⁻¹ν + ln det S + k ln 2π). The maximum is found by Nelder–Mead in the logarithms of
//! the noise levels (a smooth function of four unknowns at most: no gradient needed), and the
//! standard errors come from the Hessian of −ln L there.

use nalgebra::{DMatrix, DVector, Matrix6, Vector6};

use super::free::Free;
use super::track::Track;
use crate::integrate::rk4_step;
use crate::models::Inertial;
use crate::params::Params;
use crate::system::System;

/// The largest substep of the filter's prediction, in units of 1/ω.
const H_FILTER: f64 = 0.02;
/// The floor of every noise level the search may reach (its logarithm stays finite).
const FLOOR: f64 = 1e-12;

/// The noise levels a track holds, and how sure that is.
#[derive(Debug, Clone)]
pub struct ProcessNoise {
    pub noise_t: f64,
    pub noise_r: f64,
    pub sigma: f64,
    pub sigma_phi: Option<f64>,
    /// standard errors of noise_t, noise_r, sigma (and sigma_phi), in the same order
    pub standard_errors: Vec<f64>,
    /// every parameter, the free ones at their estimates with the noise
    pub params: Params,
    /// the free parameters, fitted with the noise, and their standard errors
    pub estimates: Vec<f64>,
    pub estimate_errors: Vec<f64>,
    pub log_likelihood: f64,
    pub evaluations: usize,
    pub converged: bool,
}

fn wrap(a: f64) -> f64 {
    a - std::f64::consts::TAU * libm::round(a / std::f64::consts::TAU)
}

/// One RK4 substep of the 6-component state [x, y, vx, vy, φ, φ̇] (eqs. 1–2).
fn step(sys: &Inertial, s: &Vector6<f64>, h: f64) -> Vector6<f64> {
    let mut u = [s[0], s[1], s[2], s[3], s[4], s[5], libm::cos(s[4]), libm::sin(s[4])];
    rk4_step(sys, &mut u, h);
    Vector6::new(u[0], u[1], u[2], u[3], u[4], u[5])
}

/// The right-hand side of eqs. (1)–(2) for the 6-component state.
fn rhs(sys: &Inertial, s: &Vector6<f64>) -> Vector6<f64> {
    let u = [s[0], s[1], s[2], s[3], s[4], s[5], libm::cos(s[4]), libm::sin(s[4])];
    let mut du = [0.0; 8];
    sys.rhs(&u, &mut du);
    Vector6::new(du[0], du[1], du[2], du[3], du[4], du[5])
}

/// The substep map's Jacobian: exp(hA) to third order, A the right-hand side's Jacobian by
/// central differences (a quarter of the cost of differencing the RK4 step itself).
fn jacobian(sys: &Inertial, s: &Vector6<f64>, h: f64) -> Matrix6<f64> {
    let mut a = Matrix6::zeros();
    for j in 0..6 {
        let e = 1e-6 * s[j].abs().max(1.0);
        let (mut p, mut m) = (*s, *s);
        p[j] += e;
        m[j] -= e;
        a.set_column(j, &((rhs(sys, &p) - rhs(sys, &m)) / (2.0 * e)));
    }
    let ha = a * h;
    let ha2 = ha * ha;
    Matrix6::identity() + ha + ha2 * 0.5 + ha2 * ha * (1.0 / 6.0)
}

/// The log-likelihood of `track` from the state `s0` (covariance `p0`) at the first sample.
pub fn log_likelihood(
    track: &Track,
    p: &Params,
    s0: &[f64],
    p0: &Matrix6<f64>,
    sigma: f64,
    sigma_phi: f64,
) -> Option<f64> {
    let sys = Inertial::new(*p);
    let j = p.inertia();
    let (ft, fr) = (p.gamma / p.m, p.gamma_r / j);
    let (qt, qr) = (ft * ft * 2.0 * p.noise_t, fr * fr * 2.0 * p.noise_r);
    let k = if track.phi.is_some() { 3 } else { 2 };
    let mut s = Vector6::from_column_slice(&s0[..6]);
    let mut cov = *p0;
    let mut ll = 0.0;
    for i in 0..track.len() {
        if i > 0 {
            let dt = track.t[i] - track.t[i - 1];
            let n = libm::ceil(dt / H_FILTER).max(1.0) as usize;
            let h = dt / n as f64;
            for _ in 0..n {
                let f = jacobian(&sys, &s, h);
                s = step(&sys, &s, h);
                cov = f * cov * f.transpose();
                cov[(2, 2)] += qt * h;
                cov[(3, 3)] += qt * h;
                cov[(5, 5)] += qr * h;
            }
        }
        // the update: H picks x, y (and φ)
        let picks: &[usize] = if k == 3 { &[0, 1, 4] } else { &[0, 1] };
        let mut nu = DVector::zeros(k);
        nu[0] = track.x[i] - s[0];
        nu[1] = track.y[i] - s[1];
        if let Some(phi) = &track.phi {
            nu[2] = wrap(phi[i] - s[4]);
        }
        let mut sm = DMatrix::from_fn(k, k, |a, b| cov[(picks[a], picks[b])]);
        for (a, noise) in [sigma, sigma, sigma_phi].iter().take(k).enumerate() {
            sm[(a, a)] += noise * noise;
        }
        let chol = sm.clone().cholesky()?;
        let det: f64 = chol.l().diagonal().iter().map(|d| d * d).product();
        let sinv_nu = chol.solve(&nu);
        ll -= 0.5 * (nu.dot(&sinv_nu) + libm::log(det) + k as f64 * libm::log(std::f64::consts::TAU));
        // K = P Hᵀ S⁻¹; s += K ν; P −= K H P
        let pht = DMatrix::from_fn(6, k, |a, b| cov[(a, picks[b])]);
        let gain = &pht * chol.inverse();
        let ds = &gain * &nu;
        for a in 0..6 {
            s[a] += ds[a];
        }
        let khp = &gain * pht.transpose();
        for a in 0..6 {
            for b in 0..6 {
                cov[(a, b)] -= khp[(a, b)];
            }
        }
        // symmetric, as it is in exact arithmetic
        cov = (cov + cov.transpose()) * 0.5;
    }
    ll.is_finite().then_some(ll)
}

/// Nelder–Mead on `f` from `x0` with first steps `steps`: the minimum, its value and the
/// evaluations, or None where f was never finite.
fn nelder_mead(
    f: &mut dyn FnMut(&[f64]) -> f64,
    x0: &[f64],
    steps: &[f64],
    budget: usize,
) -> (Vec<f64>, f64, usize, bool) {
    let n = x0.len();
    let mut simplex: Vec<(Vec<f64>, f64)> = Vec::with_capacity(n + 1);
    let mut evals = 0;
    let mut eval = |x: &[f64], evals: &mut usize| {
        *evals += 1;
        let v = f(x);
        if v.is_finite() {
            v
        } else {
            f64::INFINITY
        }
    };
    simplex.push((x0.to_vec(), eval(x0, &mut evals)));
    for i in 0..n {
        let mut x = x0.to_vec();
        x[i] += steps[i];
        let v = eval(&x, &mut evals);
        simplex.push((x, v));
    }
    let mut converged = false;
    while evals < budget {
        simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
        let (best, worst) = (simplex[0].1, simplex[n].1);
        if (worst - best).abs() <= 1e-9 * (best.abs() + 1e-9) {
            converged = true;
            break;
        }
        let centroid: Vec<f64> = (0..n).map(|j| simplex[..n].iter().map(|p| p.0[j]).sum::<f64>() / n as f64).collect();
        let along =
            |t: f64| -> Vec<f64> { (0..n).map(|j| centroid[j] + t * (simplex[n].0[j] - centroid[j])).collect() };
        let xr = along(-1.0);
        let fr = eval(&xr, &mut evals);
        if fr < simplex[0].1 {
            let xe = along(-2.0);
            let fe = eval(&xe, &mut evals);
            simplex[n] = if fe < fr { (xe, fe) } else { (xr, fr) };
        } else if fr < simplex[n - 1].1 {
            simplex[n] = (xr, fr);
        } else {
            let xc = if fr < worst { along(-0.5) } else { along(0.5) };
            let fc = eval(&xc, &mut evals);
            if fc < worst.min(fr) {
                simplex[n] = (xc, fc);
            } else {
                // shrink towards the best
                let b = simplex[0].0.clone();
                for p in simplex.iter_mut().skip(1) {
                    p.0 = (0..n).map(|j| b[j] + 0.5 * (p.0[j] - b[j])).collect();
                    p.1 = eval(&p.0, &mut evals);
                }
            }
        }
    }
    simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
    let (x, v) = simplex.swap_remove(0);
    (x, v, evals, converged)
}

/// The maximum-likelihood D_t, D_r, σ (and σ_φ) of `track`, with the parameters `free` fitted
/// with them from `p` (a deterministic fit's estimates), from the fitted state `s0` (its
/// covariance `p0`); the search starts at `sigma` (the deterministic fit's noise) and D_t, D_r
/// at `start`.
pub fn fit_process_noise(
    track: &Track,
    p: &Params,
    free: &[Free],
    s0: &[f64],
    p0: &Matrix6<f64>,
    sigma: f64,
    start: (f64, f64),
) -> Option<ProcessNoise> {
    let with_phi = track.phi.is_some();
    let noise_dim = if with_phi { 4 } else { 3 };
    let levels = |u: &[f64]| -> (Params, f64, f64) {
        let mut q = Params { noise_t: libm::exp(u[0]).max(FLOOR), noise_r: libm::exp(u[1]).max(FLOOR), ..*p };
        for (k, f) in free.iter().enumerate() {
            f.set(&mut q, f.from_coord(u[noise_dim + k]));
        }
        (q, libm::exp(u[2]).max(FLOOR), if with_phi { libm::exp(u[3]).max(FLOOR) } else { 1.0 })
    };
    let mut nll = |u: &[f64]| {
        let (q, s, sp) = levels(u);
        if q.validate().is_err() {
            return f64::INFINITY;
        }
        log_likelihood(track, &q, s0, p0, s, sp).map_or(f64::INFINITY, |l| -l)
    };
    let mut x0 = vec![libm::log(start.0.max(FLOOR)), libm::log(start.1.max(FLOOR)), libm::log(sigma.max(FLOOR))];
    if with_phi {
        x0.push(libm::log(sigma.max(FLOOR)));
    }
    let mut steps = vec![1.0; x0.len()];
    for f in free {
        let c = f.to_coord(f.get(p));
        x0.push(c);
        // a tenth of the value (of its logarithm's unit where it is positive)
        steps.push(if f.positive() { 0.1 } else { 0.1 * c.abs().max(0.1) });
    }
    let (u, _, first, _) = nelder_mead(&mut nll, &x0, &steps, 400 * x0.len());
    // a restart from the best point: Nelder–Mead can stall on a ridge (σ against D_t here)
    let steps: Vec<f64> = steps.iter().map(|s| 0.3 * s).collect();
    let (u, best, again, converged) = nelder_mead(&mut nll, &u, &steps, 400 * x0.len());
    let evaluations = first + again;
    if !best.is_finite() {
        return None;
    }
    // the Hessian of −ln L in the logarithms, by central differences, over the unknowns not at
    // the floor (a noise level the search drove to zero has no error to give); se(v) = v se(ln v)
    let n = u.len();
    let active: Vec<usize> = (0..n).filter(|&i| i >= noise_dim || u[i] > libm::log(FLOOR) + 3.0).collect();
    let cov = inverse_hessian(&mut nll, &u, best, &active);
    let (q, s, sp) = levels(&u);
    let values = [q.noise_t, q.noise_r, s, sp];
    let se = |i: usize| match (active.iter().position(|&a| a == i), cov.as_ref()) {
        (Some(k), Some(c)) => c[(k, k)].max(0.0).sqrt(),
        _ => f64::NAN,
    };
    let standard_errors = (0..noise_dim).map(|i| values[i] * se(i)).collect();
    let estimates: Vec<f64> = free.iter().map(|f| f.get(&q)).collect();
    let estimate_errors = free
        .iter()
        .enumerate()
        .map(|(k, f)| if f.positive() { estimates[k] * se(noise_dim + k) } else { se(noise_dim + k) })
        .collect();
    Some(ProcessNoise {
        noise_t: q.noise_t,
        noise_r: q.noise_r,
        sigma: s,
        sigma_phi: with_phi.then_some(sp),
        standard_errors,
        params: q,
        estimates,
        estimate_errors,
        log_likelihood: -best,
        evaluations,
        converged,
    })
}

/// The inverse of −ln L's Hessian over the unknowns `active` at its minimum `u` (value `best`),
/// by central differences of step 1e-3 in the logarithms; None where it is not positive definite.
fn inverse_hessian(nll: &mut dyn FnMut(&[f64]) -> f64, u: &[f64], best: f64, active: &[usize]) -> Option<DMatrix<f64>> {
    let e = 1e-3;
    let mut at = |d: &[(usize, f64)]| {
        let mut x = u.to_vec();
        for &(i, v) in d {
            x[i] += v;
        }
        nll(&x)
    };
    let mut hess = DMatrix::zeros(active.len(), active.len());
    for (ka, &a) in active.iter().enumerate() {
        for (kb, &b) in active.iter().enumerate().skip(ka) {
            let v = if a == b {
                (at(&[(a, e)]) - 2.0 * best + at(&[(a, -e)])) / (e * e)
            } else {
                (at(&[(a, e), (b, e)]) - at(&[(a, e), (b, -e)]) - at(&[(a, -e), (b, e)]) + at(&[(a, -e), (b, -e)]))
                    / (4.0 * e * e)
            };
            hess[(ka, kb)] = v;
            hess[(kb, ka)] = v;
        }
    }
    hess.cholesky().map(|c| c.inverse())
}
