// Generated from the Rust types by ts-rs (wasm-core/tests/ts_bindings.rs; `npm run gen`): do not edit.
// The types that cross the worker boundary as JSON, as the core reads and writes them.

export type Params = { 
/**
 * total mass m = m1 + m2
 */
m: number, 
/**
 * scaled mass difference μ̃ = (m1 − m2)/m
 */
mu: number, 
/**
 * rod length l
 */
l: number, 
/**
 * translational friction γ
 */
gamma: number, 
/**
 * rotational friction γ_R
 */
gamma_r: number, 
/**
 * self-propulsion speed v0
 */
v0: number, 
/**
 * global rotation ω (> 0: counter-clockwise about +z)
 */
omega: number, 
/**
 * internal torque M (circle swimmers)
 */
torque_m: number, 
/**
 * translational diffusion D_t: f = γ √(2 D_t) ξ(t), ⟨ξ_i(t) ξ_j(t')⟩ = δ_ij δ(t − t')
 */
noise_t: number, 
/**
 * rotational diffusion D_r: g = γ_R √(2 D_r) ξ(t)
 */
noise_r: number, 
/**
 * seed of the noise
 */
seed: number, };

export type ModelKind = "inertial" | "overdamped";

export type InitVelocity = "rest" | "fluid" | "swim";

export type Initial = { r0: number, theta0: number, phi0: number, init_velocity: InitVelocity, };

export type ClassifySettings = { model: ModelKind, 
/**
 * final time T (docs/physics.md: 200)
 */
t_end: number, 
/**
 * radial cut-off (docs/physics.md: 50)
 */
cutoff: number, 
/**
 * how cells are integrated: ETDRK4 at dt (default; the overdamped model: RK4, or its exact
 * orbit with `early.settle`), classical RK4 at dt, or adaptive DP5 (noise-free only)
 */
method: MapMethod, 
/**
 * DP5's relative tolerance (absolute: 1e-2 of it)
 */
rtol: number, 
/**
 * the accuracy step in the parameters' time unit (step_limit::time_unit), capped at the
 * scheme's stability limit (`step`); None: the maps' default for the parameters'
 * noise, `DEFAULT_DT` or `NOISY_DT` (`dt_for`)
 */
dt: number | null, 
/**
 * exact shortcuts: stop a cell once its fate is certain (noise-free maps)
 */
early: EarlyStop, 
/**
 * boundary-only refinement (approximate, opt-in): the coarse lattice spacing; 1 = off
 */
refine: number, };

export type EarlyStop = { escape: boolean, settle: boolean, };

export type MapMethod = "auto" | "etdrk4" | "rk4" | "dopri5";

export type Grid = { nx: number, ny: number, phi_min: number, phi_max: number, r_min: number, r_max: number, 
/**
 * θ_int of every cell (the paper: 0)
 */
theta0: number, init_velocity: InitVelocity, };

export type TileRect = { col0: number, row0: number, cols: number, rows: number, };

export type Method = { "kind": "rk4", dt: number, } | { "kind": "etdrk4", dt: number, } | { "kind": "dopri5", rtol: number, atol: number, dt_max: number, };

export type TrajectorySettings = { model: ModelKind, method: Method, 
/**
 * final time T
 */
t_end: number, 
/**
 * number of samples, evenly spaced on [0, T]
 */
samples: number, 
/**
 * stop once R exceeds this radius: the swimmer has escaped (positive rototaxis). Escape is
 * exponential and the rotational equation stiffens like √R, so running on only costs time.
 */
r_stop: number | null, 
/**
 * give up (a `StepBudget` failure) after this many steps
 */
max_steps: number, };

export type Summary = { kappa0: number, r_star: number | null, linear_frequency: number | null, 
/**
 * α_int = θ_int − φ_int, wrapped to (−π, π]
 */
alpha_int: number, 
/**
 * the invariant's value at the initial condition (None when M ≠ 0: it is not conserved)
 */
invariant: number | null, 
/**
 * δR̃max about (R*, ±π/2), the sign chosen by the sign of sin α_int
 */
epicycle_amplitude: number | null, };

export type LinearAccuracy = { 
/**
 * δR̃max of the linear theory
 */
linear: number, 
/**
 * max_t |R(t) − R*| of the full overdamped model
 */
numerical: number, 
/**
 * Δ_R = δR̃max / max_t |R(t) − R*| (the paper's ratio)
 */
ratio: number, 
/**
 * |Δ_R − 1|: the relative deviation drawn at 5 % in Fig. 7
 */
deviation: number, 
/**
 * the integration stopped before the last period: `numerical` is then a maximum over part
 * of the run only, and the cell is a failure, never a result
 */
failure: string | null, };

export type Branch = "A" | "B-" | "B+" | "M";

export type Circle = { branch: Branch, R0: number, omega0: number, delta: number, 
/**
 * eq. (22): b = γ v0 / √(m²ω0⁴ + γ²(ω − ω0)²)
 */
b: number, };

export type Eigen = { re: number, im: number, };

export type Stability = { lambda_star: Eigen | null, stable: boolean | null, eigenvalues: Array<Eigen>, eigenvalues_numerical: Array<Eigen>, 
/**
 * why the stability is unknown (`stable` is then None): the linearisation was not finite or
 * its eigenvalues did not converge; never an empty list read as "no eigenvalue"
 */
failure: string | null, branch: Branch, R0: number, omega0: number, delta: number, 
/**
 * eq. (22): b = γ v0 / √(m²ω0⁴ + γ²(ω − ω0)²)
 */
b: number, };

export type Transition = { branch: Branch, m: number, 
/**
 * as m increases: "stabilizes" (the branch is stable above m: Re λ* goes from + to −, or a
 * branch is born stable) or "destabilizes" (stable below m only)
 */
direction: 'stabilizes' | 'destabilizes', 
/**
 * "crossing": Re λ* = 0 at m; "birth" or "death": the branch appears or vanishes at m, stable
 */
kind: 'crossing' | 'birth' | 'death', };

export type Analysis = { overdamped: Summary, circles: Array<Stability>, engine: string, };

export type EnsembleSettings = { model: ModelKind, 
/**
 * swimmers
 */
n: number, t_end: number, 
/**
 * sample times, evenly spaced on [0, T], both ends included
 */
samples: number, 
/**
 * the Heun step (each sample interval is cut into equal steps no longer than this)
 */
dt: number, 
/**
 * the radius whose first passage counts as an escape; None: no cut-off
 */
cutoff: number | null, 
/**
 * the cloud of starts: R uniform in [R0 − spread_r, R0 + spread_r] (at least 0), φ in
 * [φ0 − spread_phi, φ0 + spread_phi]
 */
spread_r: number, spread_phi: number, 
/**
 * the bins of P(R) at T
 */
bins: number, 
/**
 * the first `cloud` swimmers keep their positions at every sample (the page's animated
 * cloud); 0: none
 */
cloud: number, };

export type EnsembleStats = { times: Array<number>, 
/**
 * mean of |R(t) − R(0)|² over the swimmers inside the cut-off at t (an escaped swimmer is
 * followed no further); null where none is
 */
msd: Array<number | null>, 
/**
 * its standard error (the sample's standard deviation over √n)
 */
msd_se: Array<number | null>, 
/**
 * mean of cos(φ(t) − φ(0)) over the same swimmers
 */
orientation_correlation: Array<number | null>, 
/**
 * its standard error
 */
orientation_se: Array<number | null>, 
/**
 * the fraction of swimmers that have not passed the cut-off by t
 */
confined_fraction: Array<number>, r_histogram: Histogram, mfpt: FirstPassage, 
/**
 * swimmers counted (those whose state stayed finite)
 */
n: number, 
/**
 * swimmers whose state became non-finite: left out of every statistic
 */
failed: number, };

export type Histogram = { 
/**
 * bins + 1 edges from 0 to the cut-off (or to the largest R(T) without one)
 */
edges: Array<number>, counts: Array<number>, 
/**
 * swimmers beyond the last edge
 */
beyond: number, };

export type FirstPassage = { mean: number | null, ci95: [number, number] | null, escaped: number, };

export type PlaneAxes = { m_min: number, m_max: number, nx: number, y: PlaneY, y_min: number, y_max: number, ny: number, v0_follows_gamma: boolean, };

export type PlaneY = "gamma_r" | "gamma";

export type StepChoice = { 
/**
 * the scheme
 */
scheme: 'etdrk4' | 'exp_heun' | 'rk4' | 'heun', 
/**
 * the step asked for (a map's accuracy step of the convergence study in units of
 * `time_unit`, or a trajectory's own dt)
 */
requested: number, 
/**
 * the accuracy step at these parameters: `requested` in units of `time_unit` for maps and
 * ensembles, `requested` itself for a trajectory
 */
accuracy: number, 
/**
 * the stability limit of the scheme at these parameters
 */
limit: number, 
/**
 * the step taken: the smaller of `accuracy` and `limit`
 */
used: number, };
