//! The last stretch to a certified basin: a cell near a stable circle, but not yet inside its
//! basin (basin.rs), is carried on in the circle's reduced co-rotating coordinates with an
//! exponential integrator, whose steps the fast friction rates do not limit.
//!
//! ## Why
//! Near the circle the deviation e = z − z* of the reduced state z = (R, Ṙ, α, w, u) (basin.rs)
//! decays like e^{Re λ* t}, |Re λ*| ≈ 0.1 on Fig. 4's maps, while the map's fixed step is held by
//! the stiffest region any cell may reach (dt ≈ 0.07 there). From V = 10⁴·level to the basin's
//! level a cell needs ln 10⁴ / (2 |Re λ*|) ≈ 36 time units, some 500 of those steps: most of a
//! confined cell's work. Here the linear part is solved exactly and the steps are of order 1.
//!
//! ## The scheme
//! e′ = J e + N(e), N(e) = f(z* + e) − J e, with J the reduced Jacobian at the circle and f the
//! reduced right-hand side of eqs. (1)-(2) (the polar form of eq. 18, basin.rs). Cox and
//! Matthews' ETD2RK with the step h:
//!   a = E e + h φ1(hJ) N(e),    e_{n+1} = a + h φ2(hJ) (N(a) − N(e)),
//! E = e^{hJ}, φ1(z) = (e^z − 1)/z, φ2(z) = (e^z − 1 − z)/z², all three from one exponential of
//! the augmented matrix [[hJ, I, 0], [0, 0, I], [0, 0, 0]] (scaling and squaring of its Taylor
//! series: arithmetic only, the same bits natively and in WASM) at the finest step, and by
//! doubling at the coarser ones. The correction a → e_{n+1} estimates the local error of the
//! exponential Euler step a, and so bounds ETD2's: a step whose correction exceeds TOL of the
//! distance to the circle (in V's norm) is taken again at half the step. The tests below compare
//! the approach with eqs. (1)-(2) in Cartesian form integrated to convergence.
//!
//! ## Where it stops
//! - V ≤ level: inside the certified basin, confined for every later time (as basin.rs);
//! - at T: confined, R(T) = R0 + e_R (the region V ≤ 2·START·level lies inside the cut-off);
//! - V above twice its start, not finite, or a step that needs less than the finest: `None`, and
//!   the cell goes on in its kernel from where the approach began, as if it had never been tried.

use super::basin::{reduced_jacobian, Basin};
use super::{CellResult, Outcome};
use crate::models::InertialCoeffs;
use crate::params::Params;

/// The approach starts at V ≤ START · level: |ẽ| ≤ 100 ρe in the certificate's scaled
/// coordinates (|e_R| ≤ 0.95, half of R0, at Fig. 4 d). Not a linear regime: the step control
/// keeps the accuracy, and the tests hold it to the converged solution from there. (At 1000 the
/// map at m = 0.19 took 0.69 of the steps without the approach, at 10⁴ 0.61.)
pub const START: f64 = 10000.0;
/// The longest step in time units (1/ω), and the number of halvings of it the approach may take.
pub const H: f64 = 1.0;
pub const LEVELS: usize = 4;
/// The largest local error estimate of a step (ETD2 against ETD1, in V's norm) as a fraction of
/// the distance to the circle √V (at least the basin's size √level).
pub const TOL: f64 = 1e-2;

type M5 = [[f64; 5]; 5];
const N3: usize = 15;
type M15 = [[f64; N3]; N3];

/// The product of two N×N matrices (each entry summed in k order from 0: the same bits for every N).
fn mul<const N: usize>(a: &[[f64; N]; N], b: &[[f64; N]; N]) -> [[f64; N]; N] {
    let mut c = [[0.0; N]; N];
    for i in 0..N {
        for k in 0..N {
            let aik = a[i][k];
            for j in 0..N {
                c[i][j] += aik * b[k][j];
            }
        }
    }
    c
}

/// exp(M) by scaling and squaring of its Taylor series (degree 18 at ‖M‖₁ ≤ 1/2: the truncation
/// error is below 2⁻¹⁹/19! ≈ 1.6e-23 of ‖M‖).
fn expm15(m: &M15) -> M15 {
    let norm = (0..N3).map(|j| (0..N3).map(|i| m[i][j].abs()).sum::<f64>()).fold(0.0, f64::max);
    let mut squarings = 0;
    let mut scale = 1.0;
    while norm * scale > 0.5 && squarings < 60 {
        scale *= 0.5;
        squarings += 1;
    }
    let mut a = [[0.0; N3]; N3];
    for i in 0..N3 {
        for j in 0..N3 {
            a[i][j] = m[i][j] * scale;
        }
    }
    // Horner: I + a (I + a/2 (I + a/3 (…)))
    let mut s = [[0.0; N3]; N3];
    for (i, row) in s.iter_mut().enumerate() {
        row[i] = 1.0;
    }
    for k in (1..=18).rev() {
        let mut t = mul(&a, &s);
        for (i, row) in t.iter_mut().enumerate() {
            for v in row.iter_mut() {
                *v /= k as f64;
            }
            row[i] += 1.0;
        }
        s = t;
    }
    for _ in 0..squarings {
        s = mul(&s, &s);
    }
    s
}

/// E = e^{hJ}, hφ1(hJ), hφ2(hJ).
fn etd_matrices(j: &M5, h: f64) -> (M5, M5, M5) {
    let mut m = [[0.0; N3]; N3];
    for a in 0..5 {
        for b in 0..5 {
            m[a][b] = h * j[a][b];
        }
        m[a][5 + a] = 1.0;
        m[5 + a][10 + a] = 1.0;
    }
    let x = expm15(&m);
    let (mut e, mut p1, mut p2) = ([[0.0; 5]; 5], [[0.0; 5]; 5], [[0.0; 5]; 5]);
    for a in 0..5 {
        for b in 0..5 {
            e[a][b] = x[a][b];
            p1[a][b] = h * x[a][5 + b];
            p2[a][b] = h * x[a][10 + b];
        }
    }
    (e, p1, p2)
}

fn apply(m: &M5, v: &[f64; 5]) -> [f64; 5] {
    let mut out = [0.0; 5];
    for (o, row) in out.iter_mut().zip(m) {
        for (&mij, &vj) in row.iter().zip(v) {
            *o += mij * vj;
        }
    }
    out
}

/// The approach to one stable circle's basin.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Approach {
    q: InertialCoeffs,
    j: M5,
    /// (E, hφ1, hφ2) for the steps H, H/2, …, H/2^(LEVELS − 1)
    levels: [(M5, M5, M5); LEVELS],
}

/// From (E, hφ1, hφ2) of the step h, those of 2h: E(2h) = E(h)², hφ1 gives (I + E) hφ1, and
/// hφ2 = (1/h)∫₀ʰ (h − s) e^{sJ} ds gives (hφ1 + (I + E) hφ2)/2 (split the integral at h).
fn doubled((e, p1, p2): &(M5, M5, M5)) -> (M5, M5, M5) {
    let mut ie = *e;
    for (i, row) in ie.iter_mut().enumerate() {
        row[i] += 1.0;
    }
    let e2 = mul(e, e);
    let p1_2 = mul(&ie, p1);
    let iep2 = mul(&ie, p2);
    let p2_2 = std::array::from_fn(|i| std::array::from_fn(|j| 0.5 * (p1[i][j] + iep2[i][j])));
    (e2, p1_2, p2_2)
}

impl Approach {
    /// For the basin of a stable circle at p; None when the region V ≤ 2·START·level could
    /// reach R = 0 or the cut-off, or the matrices are not finite.
    pub fn new(p: &Params, basin: &Basin, cutoff: f64) -> Option<Self> {
        // V ≥ λmin |ẽ|² and level = 0.99 λmin ρe², so |e_R| ≤ √(V/level) · radius / √0.99
        let reach = (2.0 * START / 0.99).sqrt() * basin.radius;
        let c = &basin.circle;
        if !(c.r0 - reach > 0.0 && c.r0 + reach < cutoff) {
            return None;
        }
        let jm = reduced_jacobian(p, c);
        let j: M5 = std::array::from_fn(|a| std::array::from_fn(|b| jm[(a, b)]));
        // the finest step from the exponential, the coarser ones by doubling
        let finest = H / (1u32 << (LEVELS - 1)) as f64;
        let mut levels = [etd_matrices(&j, finest); LEVELS];
        for k in (0..LEVELS - 1).rev() {
            levels[k] = doubled(&levels[k + 1]);
        }
        let finite =
            levels.iter().all(|(e, p1, p2)| [e, p1, p2].iter().all(|m| m.iter().flatten().all(|v| v.is_finite())));
        finite.then_some(Approach { q: InertialCoeffs::new(p), j, levels })
    }

    /// N(e) = f(z* + e) − J e: the reduced right-hand side (basin.rs) less its linear part.
    fn nonlinear(&self, basin: &Basin, e: &[f64; 5]) -> [f64; 5] {
        let q = &self.q;
        let c = &basin.circle;
        let (r, rd, w, u) = (c.r0 + e[0], e[1], c.omega0 + e[3], c.omega0 + e[4]);
        // α = Δ + e_α
        let (se, ce) = (libm::sin(e[2]), libm::cos(e[2]));
        let (cd, sd) = basin.direction();
        let (ca, sa) = (cd * ce - sd * se, sd * ce + cd * se);
        let f = [
            rd,
            r * w * w + q.gv * ca - q.gm * rd,
            w - u,
            -q.gv * sa / r - q.gm * (w - q.omega) - 2.0 * rd * w / r,
            q.a - q.b * u - q.kj * r * sa,
        ];
        let je = apply(&self.j, e);
        [f[0] - je[0], f[1] - je[1], f[2] - je[2], f[3] - je[3], f[4] - je[4]]
    }

    /// One ETD2RK step with the matrices (e, p1, p2) of its length: the new deviation and the
    /// correction over the exponential Euler step (ETD1), whose size bounds ETD1's local error
    /// and so, conservatively, ETD2's.
    fn step(&self, basin: &Basin, x: &[f64; 5], (e, p1, p2): (&M5, &M5, &M5)) -> ([f64; 5], [f64; 5]) {
        let n0 = self.nonlinear(basin, x);
        let (ex, pn) = (apply(e, x), apply(p1, &n0));
        let a = [ex[0] + pn[0], ex[1] + pn[1], ex[2] + pn[2], ex[3] + pn[3], ex[4] + pn[4]];
        let n1 = self.nonlinear(basin, &a);
        let d = [n1[0] - n0[0], n1[1] - n0[1], n1[2] - n0[2], n1[3] - n0[3], n1[4] - n0[4]];
        let pd = apply(p2, &d);
        ([a[0] + pd[0], a[1] + pd[1], a[2] + pd[2], a[3] + pd[3], a[4] + pd[4]], pd)
    }

    /// From deviation e at time t (V(e) = v ≤ START·level): confined (in the basin, or at T),
    /// with the approach's steps; None when the region is left.
    pub fn run(&self, basin: &Basin, e: [f64; 5], v: f64, t: f64, t_end: f64) -> Option<CellResult> {
        self.run_visiting(basin, e, v, t, t_end, |_, _| {})
    }

    /// `run`, showing `visit` the deviation after each step (the tests compare it).
    fn run_visiting(
        &self,
        basin: &Basin,
        e: [f64; 5],
        v: f64,
        t: f64,
        t_end: f64,
        mut visit: impl FnMut(f64, &[f64; 5]),
    ) -> Option<CellResult> {
        let (mut x, mut t, mut steps) = (e, t, 0u64);
        let bound = 2.0 * v;
        let mut level = 0;
        let mut v = v;
        while t < t_end {
            let h = H / (1u32 << level) as f64;
            let partial;
            let (m, t_next) = if t + h < t_end {
                let (e, p1, p2) = &self.levels[level];
                ((e, p1, p2), t + h)
            } else {
                partial = etd_matrices(&self.j, t_end - t);
                ((&partial.0, &partial.1, &partial.2), t_end)
            };
            let (next, correction) = self.step(basin, &x, m);
            steps += 1;
            // a step less accurate than TOL of the distance to the circle is taken again at half
            // the step, and a cell that needs less than the finest is given back
            let err2 = basin.value(&correction) / (TOL * TOL * v.max(basin.level));
            if !(err2 <= 1.0) {
                if level + 1 < LEVELS && err2.is_finite() {
                    level += 1;
                    continue;
                }
                return None;
            }
            (x, t, v) = (next, t_next, basin.value(&next));
            visit(t, &x);
            // the region left
            if !(v <= bound) {
                return None;
            }
            let r = basin.circle.r0 + x[0];
            if v <= basin.level {
                return Some(CellResult { outcome: Outcome::Confined, value: basin.circle.r0, r_final: r, steps });
            }
            if t >= t_end {
                return Some(CellResult { outcome: Outcome::Confined, value: r, r_final: r, steps });
            }
            // ETD1's error goes as h²: a quarter of the tolerance allows the doubled step
            if level > 0 && err2 <= 1.0 / 16.0 {
                level -= 1;
            }
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::classify::early::Attractors;
    use crate::models::Inertial;
    use crate::rng::Rng;

    fn fig4(m: f64) -> Params {
        Params { m, gamma_r: 0.2, ..Params::default() }
    }

    fn to_m5(m: &crate::classify::basin::Mat5) -> M5 {
        std::array::from_fn(|a| std::array::from_fn(|b| m[(a, b)]))
    }

    #[test]
    fn the_matrices_are_the_exponential_and_its_phi_functions() {
        // against nalgebra's Padé exponential and φ1 = (hJ)⁻¹(E − I), φ2 = (hJ)⁻¹(φ1 − I)
        for (m, h) in [(0.2, 1.0), (0.2, 0.37), (0.05, 1.0), (0.4, 2.5)] {
            let p = fig4(m);
            for c in crate::limit_cycles::circles(&p) {
                let jm = reduced_jacobian(&p, &c);
                let (e, p1, p2) = etd_matrices(&to_m5(&jm), h);
                let hj = jm * h;
                let exact_e = hj.exp();
                let Some(inv) = hj.try_inverse() else { continue };
                let id = crate::classify::basin::Mat5::identity();
                let phi1 = inv * (exact_e - id);
                let phi2 = inv * (phi1 - id);
                let scale = exact_e.norm().max(1.0);
                for a in 0..5 {
                    for b in 0..5 {
                        assert!((e[a][b] - exact_e[(a, b)]).abs() < 1e-12 * scale, "m = {m} h = {h} E[{a}][{b}]");
                        assert!((p1[a][b] - h * phi1[(a, b)]).abs() < 1e-10 * scale, "m = {m} h = {h} φ1[{a}][{b}]");
                        assert!((p2[a][b] - h * phi2[(a, b)]).abs() < 1e-9 * scale, "m = {m} h = {h} φ2[{a}][{b}]");
                    }
                }
            }
        }
    }

    #[test]
    fn the_doubled_steps_have_the_matrices_of_their_length() {
        for m in [0.15, 0.2, 0.4] {
            let p = fig4(m);
            let att = Attractors::new(&p, 50.0, 200.0);
            for a in att.approaches.iter().flatten() {
                for (k, level) in a.levels.iter().enumerate() {
                    let direct = etd_matrices(&a.j, H / (1u32 << k) as f64);
                    for (x, y) in [(&level.0, &direct.0), (&level.1, &direct.1), (&level.2, &direct.2)] {
                        for (rx, ry) in x.iter().zip(y) {
                            for (vx, vy) in rx.iter().zip(ry) {
                                assert!((vx - vy).abs() < 1e-12, "m = {m} level {k}: {vx} against {vy}");
                            }
                        }
                    }
                }
            }
        }
    }

    /// The Cartesian state (θ = α, φ = 0) of the reduced state z.
    fn cartesian(z: [f64; 5]) -> [f64; 8] {
        let (s, c) = (libm::sin(z[2]), libm::cos(z[2]));
        [z[0] * c, z[0] * s, z[1] * c - z[0] * z[3] * s, z[1] * s + z[0] * z[3] * c, 0.0, z[4], 1.0, 0.0]
    }

    fn view(u: &[f64; 8]) -> [f64; 7] {
        [u[0], u[1], u[2], u[3], u[5], u[6], u[7]]
    }

    /// From V = START·level in random directions, the approach against the Cartesian model of
    /// eqs. (1)-(2) integrated by fine RK4 (converged): after every step the difference, in V's
    /// norm, is within a few per cent of the basin's size, and where the approach enters the basin
    /// the converged solution is at its edge. Returns (runs, entered, given back).
    fn follows_the_converged_solution(p: &Params, seed: u64) -> (usize, usize, usize) {
        let att = Attractors::new(p, 50.0, 200.0);
        let sys = Inertial::new(*p);
        let mut rng = Rng::stream(seed, 0);
        let (mut runs, mut entered, mut back) = (0, 0, 0);
        let mut worst_all: f64 = 0.0;
        for (b, a) in att.basins.iter().zip(&att.approaches) {
            let a = a.as_ref().expect("an approach for Fig. 4's basins");
            let c = b.circle;
            for _ in 0..24 {
                let d: [f64; 5] = std::array::from_fn(|_| rng.normal());
                let scale = (START * b.level / b.value(&d)).sqrt() * (1.0 - 1e-9);
                let e0 = d.map(|x| x * scale);
                let z = [c.r0 + e0[0], e0[1], c.delta + e0[2], c.omega0 + e0[3], c.omega0 + e0[4]];
                let mut u = cartesian(z);
                let e = b.deviation(view(&u));
                let v = b.value(&e);
                let mut worst: f64 = 0.0;
                let mut t_ref = 0.0;
                let dt = 1e-3;
                let result = a.run_visiting(b, e, v, 0.0, 200.0, |t, x| {
                    while t_ref < t - 0.5 * dt {
                        crate::integrate::rk4_step(&sys, &mut u, dt);
                        t_ref += dt;
                    }
                    let r = b.deviation(view(&u));
                    let diff: [f64; 5] = std::array::from_fn(|i| x[i] - r[i]);
                    // relative to the distance from the circle, and never below the basin's size
                    let size = b.value(&r).max(b.level);
                    worst = worst.max((b.value(&diff) / size).sqrt());
                });
                runs += 1;
                match result {
                    Some(r) => {
                        assert_eq!(r.outcome, Outcome::Confined);
                        entered += 1;
                        let v_ref = b.lyapunov_value(view(&u));
                        assert!(v_ref <= 1.2 * b.level, "m = {}: the converged V/level there {}", p.m, v_ref / b.level);
                    }
                    None => back += 1,
                }
                worst_all = worst_all.max(worst);
                assert!(worst <= 0.05, "m = {}: the difference {worst} of the distance", p.m);
            }
        }
        eprintln!("m = {}: worst difference {worst_all:.2e} of the distance", p.m);
        (runs, entered, back)
    }

    #[test]
    fn the_approach_follows_the_converged_solution_on_fig_4() {
        for m in [0.15, 0.2, 0.3, 0.4] {
            let (runs, entered, back) = follows_the_converged_solution(&fig4(m), 3);
            eprintln!("m = {m}: {entered} of {runs} entered, {back} given back");
            assert!(entered * 10 >= runs * 9, "m = {m}: the approach should serve most cells: {entered} of {runs}");
        }
    }
}
