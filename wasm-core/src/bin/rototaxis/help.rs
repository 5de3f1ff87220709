//! `rototaxis --help` and `rototaxis <subcommand> --help`.

/// Each subcommand: its name, what it prints, and the flags of its own.
pub const SUBCOMMANDS: &[(&str, &str, &str)] = &[
    (
        "trajectory",
        "one trajectory: every sample series (t, x, y, x_rot, y_rot, phi, theta, …) as JSON arrays",
        "  --t T              simulated time (default 200)
  --samples N        samples evenly spaced on [0, T] (default 2001)
  --method M         dopri5 (default), etdrk4 (exponential RK4, friction solved exactly) or
                     rk4 (classical); with noise etdrk4 and dopri5 take the exponential Heun
                     step, rk4 Heun's
  --rtol R --atol A --dt-max H   dopri5 tolerances and largest step
  --dt H             the fixed step (default 0.01), capped at the scheme's stability limit
                     there; the JSON's \"integration\" says the step taken
  --r-stop R         stop once R passes this radius: escaped (default max(100, 20 R0), the
                     page's; none: run to T, and a run that passes the default radius fails)
  --format csv       the page's trajectory.csv rows instead of JSON (a column per series)",
    ),
    (
        "phase-diagram",
        "the map of initial conditions (Fig. 4): codes 0 confined, 1 escaped, 2 failed, row-major from the smallest R",
        "  --nx N --ny N      cells in phi and R (default 128)
  --phi-min A --phi-max B --r-min C --r-max D   the box (default (-pi, pi) x (0, 10))
  --t T --cutoff C   classification time and radial cut-off (default 200, 50)
  --method M         auto (default: classical RK4 where the friction does not limit its step,
                     else etdrk4; the JSON's integration.scheme says which ran), etdrk4
                     (exponential RK4 at a fixed step, friction solved exactly; overdamped:
                     RK4, and with --early settle the exact orbit of the invariant), rk4
                     (classical RK4 in the rest frame), dopri5 (adaptive DP5,
                     a step per cell, at --rtol, default 1e-4; noise-free only), or reference
                     (the convergence study's converged map: scalar DP5 at --rtol, default
                     1e-10, steps at most --dt-max, 0.05; no shortcut; steps = rhs evaluations)
  --dt H             the accuracy step in units of 1/max(1, |omega| + v0/cutoff,
                     |omega + M/gamma_R|) (default 0.09: the maps stay within 0.05 % of the
                     converged ones, docs/physics.md); with noise the exponential Heun step,
                     default 0.025. Every fixed step is capped at the scheme's stability limit
                     at these parameters: the JSON's integration says the step taken
  --early E          settle (default), all, escape or off (no shortcut)
                     brute force, the bench's baseline: --method rk4 --dt 0.025 --early off
  --refine S         boundary-only refinement stride 1 (off), 2, 4, 8, 16 (approximate)
  --realizations K   noisy maps: K realisations per cell; values = the confinement probability,
                     codes = the majority (realisation r of cell c: seed + r * 0x9E3779B97F4A7C15)
  --threads K        threads (the result does not depend on them)
  --tile N           tile side with refinement (default 32)
  --shard K/N        compute only part K of N of the rows, with or without --realizations (not
                     with --refine or --method reference; merge joins them)
  --png FILE         also write the map as a PNG
  --format csv       the page's phase-diagram.csv rows instead of JSON (a row per cell)",
    ),
    (
        "classify",
        "the fate of one initial condition: confined or escaped, R at the end, the escape time",
        "  --t T --cutoff C --method M --rtol R --dt H --early E --refine S   as for phase-diagram",
    ),
    (
        "ensemble",
        "N noisy swimmers: MSD, orientation correlation, confined fraction, P(R) at T, mean first-passage time",
        "  --n N              swimmers (default 512, at most 1e6)
  --t T --samples S  time and sample times on [0, T], both ends included (default 200, 201)
  --dt H             the exponential Heun step in time units as for phase-diagram (default
                     0.01), capped at its stability limit; \"integration\" says the step taken
  --cutoff C         radius whose first passage is an escape (default 50; none: no cut-off,
                     and a swimmer past max(100, 20 R0) has failed)
  --ic-spread-r DR --ic-spread-phi DPHI   starts uniform within R0 ± DR, phi0 ± DPHI
  --bins B           bins of P(R) at T (default 40)
  --cloud C          also \"cloud\": x, y of the first C swimmers at every sample (swimmer-major;
                     null after a swimmer's state stopped being finite; at most 4096)
  --threads K        threads (the result does not depend on them)
  --shard K/N        only part K of N of the blocks of 256 swimmers, their sums (merge joins them)
  noise: --noise-t D --noise-r D --seed K (f = gamma sqrt(2 D_t) xi, g = gamma_R sqrt(2 D_r) xi)",
    ),
    ("limit-cycles", "the circular limit cycles (branches A, B-, B+) with their stability", ""),
    ("stability", "as limit-cycles, with every eigenvalue of the linearisation (eq. 23)", ""),
    (
        "transition",
        "the masses m* where a branch gains or loses stability: Re lambda* crosses zero (crossing), or the pair B+- is born or dies stable (birth, death)",
        "  --m-min A --m-max B   the mass range (default 0.01, 1)
  --n N                 masses scanned before bisection (default 400; the scan is refined
                        where lambda* or the branches' existence changes between two masses)",
    ),
    (
        "stability-curve",
        "Fig. 6: per mass every circular branch with lambda* and R(T) from the initial condition",
        "  --m-list a,b,...   the masses (or --m-min A --m-max B --n N, both ends included)
  --t T              time of R(T) (default 200; DP5 at rtol 1e-8, stopped past R = 1000)
  --format csv       the page's stability.csv rows instead of JSON
  --shard K/N        compute only part K of N of the masses (merge joins the parts)",
    ),
    (
        "stability-map",
        "the stability plane: per (m, gamma_R) a bit mask, 1 A stable, 2 B- stable, 4 B+ stable, 8 B+- exist",
        "  --m-min A --m-max B --nx NX   NX masses, both ends included (default 0.02, 1, 32)
  --gr-min C --gr-max D --ny NY  NY values of gamma_R likewise (default 0.05, 1, 32); row 0 the
                     smallest; or --g-min --g-max: the (m, gamma) plane (v0 = 1/gamma unless --v0)
  --m-list a,b,... --gr-list ... --g-list ...   explicit values instead
  --shard K/N        compute only part K of N of the points, row-major (merge joins the parts)",
    ),
    (
        "fraction-map",
        "the confinement plane: per (m, gamma_R) the confined fraction of an N x N map of initial conditions",
        "  the axes of stability-map (--m-min/--m-max/--nx or --m-list; --gr-... or --g-...)
  --ic-n N           initial conditions per side of each point's map (default 32): the Fig. 4
                     box, or --phi-min --phi-max --r-min --r-max --theta0 --init-velocity
  --t T --cutoff C --dt H --early E   as phase-diagram; each fraction is phase-diagram's
                     confined_fraction at --nx N --ny N, bit for bit
  --threads K        threads (the result does not depend on them)
  --shard K/N        compute only part K of N of the points (merge joins the parts)",
    ),
    (
        "merge",
        "the shards of one phase-diagram, ensemble, fraction-map, stability-map or stability-curve run (--shard K/N), as files, joined into the JSON of one run",
        "  rototaxis merge shard-1.json shard-2.json ...   (any order; each part once)

  The joined JSON is the unsharded run's, byte for byte. Merge refuses, with exit 2 and one line:
  a shard given twice (naming both files); a missing shard (naming its number); a shard of
  another run (naming the first key that differs, e.g. params.m, and both values); a shard of
  another split (K/N with another N); a shard of another subcommand (naming both kinds); a
  shard edited after it was run (each carries SHA-256 digests of its inputs and of its data,
  shard.inputs and shard.data), or one without them.",
    ),
    ("overdamped", "the overdamped quantities: kappa0, R*, the linear frequency, the invariant (eq. 12)", ""),
    (
        "linear-accuracy",
        "Fig. 7 at one initial deviation: the linear theory's amplitude against the numerical one",
        "  --dr0 D --dalpha0 A   the deviation from (R*, pi/2) (default 0.1, 0.1)
  --periods P           linear periods integrated (default 3)",
    ),
    (
        "accuracy-map",
        "Fig. 7: |Delta_R - 1| on a grid of (dR0/R*, dalpha0/pi) within +-box, row 0 the smallest dalpha0",
        "  --nx N --ny N      cells per side (default 64; ny defaults to nx)
  --box X            half width of both axes (default 0.1, i.e. +-10 %)
  --periods P        linear periods integrated (default 3)
  --format csv       a row per cell: dR0_over_Rstar, dalpha0_over_pi, code (0 ok, 2 failed), value",
    ),
    (
        "portrait",
        "Fig. 2: the overdamped R-alpha plane, per cell the invariant I (eq. 12) and the flow (eqs. 10-11)",
        "  --nr N --na N      cells in R and alpha (default 140, 180); R in (0, max(2.6 R*, 1.25 R_int, 1))
  --format csv       a row per cell: R, alpha, invariant, R_dot, alpha_dot",
    ),
    (
        "bench",
        "cells per second of the tile kernel on the Fig. 4 grid, one thread",
        "  --m M --n N --t T --cutoff C --method M --rtol R --dt H --early E --refine S --tile N
  --isa I            auto, or baseline (no AVX2: the SIMD width of WASM's simd128)",
    ),
    (
        "fit",
        "the model fitted to a measured track: estimates, standard errors, noise, AIC/BIC, the fate and the page link (docs/fit.md)",
        "  --data FILE        the track: CSV with a header naming t, x, y and optionally phi (the
                     lab frame, paper units); other columns are ignored and named
  --model M          inertial (eqs. 1-2, default), overdamped (eqs. 5-6) or both (compared
                     by AIC and BIC)
  --free LIST        the parameters to fit, of m, gamma, gamma_r, mu, v0, l, omega, torque_m;
                     the parameter flags fix the others and give the free ones' first guess.
                     A set the track cannot tell apart is refused, naming what it can fit
  --windows K        shooting windows (default one per 2.5/omega of the track)
  --starts N         starts of the optimiser (default 3; the best goes on)
  --process-noise on also estimate D_t and D_r (inertial; an extended Kalman filter), with σ and
                     the free parameters fitted again with them (default off)
  The initial state (position, velocity, phi and its rate) is fitted: the initial-condition
  flags do not apply. Exit 1 if a fit did not converge (its JSON is printed all the same).",
    ),
    ("schema", "the allowed range of every input field, as the core validates it (JSON)", ""),
];

/// The flags every subcommand accepts.
pub const COMMON: &str = "  --model M          inertial (eqs. 1-2, default) or overdamped (eqs. 5-6)
  --m --mu --l --gamma --gamma-r --v0 --omega --torque-m   the parameters (paper units:
                     v0 = 1/gamma unless --v0 is given; default Fig. 4, m = 0.2)
  --noise-t D --noise-r D --seed K   noise: f = gamma sqrt(2 D_t) xi, g = gamma_R sqrt(2 D_r) xi
  --r0 R --theta0 T --phi0 P   the initial condition (default 2.5, 0, pi/4)
  --init-velocity V  rest (default), fluid or swim (docs/physics.md)";

/// The units of every number a subcommand reads or prints (docs/physics.md).
pub const UNITS: &str = "Units: the paper's. Lengths (--l, --r0, --cutoff, R, b) in units of l, times (--t, --dt, T)
in 1/omega, rates (omega0, Re and Im lambda, D_r) in omega, angles in radians; --v0 in l omega,
D_t in l^2 omega. With the defaults l = omega = 1.";

pub fn usage() -> String {
    let names: Vec<&str> = SUBCOMMANDS.iter().map(|s| s.0).collect();
    format!("usage: rototaxis <{}> [--flag value ...]; rototaxis <subcommand> --help", names.join("|"))
}

pub fn overview() -> String {
    let mut out =
        format!("{}\n\nThe physics core of Rototaxis Explorer on the command line; prints JSON.\n\n", usage());
    for (name, what, _) in SUBCOMMANDS {
        out += &format!("  {name:<16} {what}\n");
    }
    out += &format!("\nFlags of every subcommand:\n{COMMON}\n\n{UNITS}\n");
    out += "\nExit codes: 0 done; 1 the run finished but part of it failed (a trajectory that stopped,\nfailed cells or swimmers: the JSON, printed all the same, says which); 2 a bad flag or value,\nwith one line naming it and its allowed range.\n";
    out += &contract_text();
    out
}

/// What each run's JSON names (contract.rs), as a table of keys per subcommand.
fn contract_text() -> String {
    use crate::contract::{ALWAYS, KEYS};
    let mut out = format!(
        "\nWhat every run's JSON names: {} (the parameters a sweep scans are\nits axes, not params; unused lists the params the run does not read), and per subcommand:\n",
        ALWAYS.join(", ")
    );
    for (name, keys) in KEYS {
        let keys = if keys.is_empty() { "-".to_string() } else { keys.join(", ") };
        out += &format!("  {name:<16} {keys}\n");
    }
    out += "initial: r0, theta0, phi0, init_velocity; settings: as run (T, cut-off, method, rtol, dt, ...);\nintegration: the fixed step taken and its stability limit (null where the step adapts: the\nsettings hold the method and its tolerances);\naxes: per scanned quantity its values, in the order of the layout. merge prints the keys of\nthe run it joins; schema prints engine.\n";
    out
}

pub fn subcommand(name: &str) -> Option<String> {
    let (name, what, own) = SUBCOMMANDS.iter().find(|s| s.0 == name)?;
    let own = if own.is_empty() { String::new() } else { format!("\nFlags:\n{own}\n") };
    Some(format!(
        "rototaxis {name} [--flag value ...]\n\n{what}\n{own}\nFlags of every subcommand:\n{COMMON}\n\n{UNITS}\n"
    ))
}
