//! No input makes the crate panic, and no output is NaN or infinite: invalid input gives an
//! error naming the field, valid input gives finite numbers or a `failed` code.

use proptest::prelude::*;
use rototaxis_core::classify::{self, ClassifySettings, EarlyStop, Grid, MapMethod, TileRect};
use rototaxis_core::limit_cycles;
use rototaxis_core::overdamped;
use rototaxis_core::params::{InitVelocity, Initial, ModelKind, Params};
use rototaxis_core::trajectory::{Method, Progress, Series, Simulation, TrajectorySettings};

/// Any f64, including NaN, infinities, zero, huge and tiny values.
fn any_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        Just(0.0),
        Just(-0.0),
        Just(1e-300),
        Just(1e300),
        -2.0..2.0f64,
        -2000.0..2000.0f64,
        any::<f64>(),
    ]
}

/// The most integration steps a tile of `tiles_complete_with_valid_codes` may take (a few seconds
/// of the debug build).
const MAX_TILE_STEPS: f64 = 4e6;

/// Mostly valid parameters near the sliders' ranges, sometimes at or beyond their edges.
fn params() -> impl Strategy<Value = Params> {
    (
        prop_oneof![9 => 0.001..2.0f64, 1 => any_f64()],
        prop_oneof![9 => -1.0..=1.0f64, 1 => any_f64()],
        prop_oneof![9 => 0.1..3.0f64, 1 => any_f64()],
        prop_oneof![9 => 0.05..5.0f64, 1 => any_f64()],
        prop_oneof![9 => 0.01..5.0f64, 1 => any_f64()],
        prop_oneof![9 => 0.0..10.0f64, 1 => any_f64()],
        prop_oneof![9 => -3.0..3.0f64, 1 => any_f64()],
        prop_oneof![5 => Just(0.0), 4 => -1.0..1.0f64, 1 => any_f64()],
        prop_oneof![Just(0.0), 0.0..1.0f64],
        prop_oneof![Just(0.0), 0.0..1.0f64],
        any::<u64>(),
    )
        .prop_map(|(m, mu, l, gamma, gamma_r, v0, omega, torque_m, noise_t, noise_r, seed)| Params {
            m,
            mu,
            l,
            gamma,
            gamma_r,
            v0,
            omega,
            torque_m,
            noise_t,
            noise_r,
            seed,
        })
}

fn initial() -> impl Strategy<Value = Initial> {
    (prop_oneof![9 => 0.0..12.0f64, 1 => any_f64()], any_f64(), any_f64(), 0..3u8).prop_map(|(r0, theta0, phi0, iv)| {
        Initial {
            r0,
            theta0,
            phi0,
            init_velocity: [InitVelocity::Rest, InitVelocity::Fluid, InitVelocity::Swim][iv as usize],
        }
    })
}

fn field_named(e: &rototaxis_core::FieldError) -> bool {
    !e.field.is_empty() && e.to_string().starts_with(e.field) && e.to_string().contains("not allowed")
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    #[test]
    fn trajectories_are_finite_or_report_failure(p in params(), ic in initial(), od in any::<bool>(), rk in any::<bool>()) {
        let method = if rk { Method::Rk4 { dt: 0.02 } } else { Method::default() };
        let model = if od { ModelKind::Overdamped } else { ModelKind::Inertial };
        let s = TrajectorySettings { model, method, t_end: 3.0, samples: 31, r_stop: Some(1e4), max_steps: 2_000_000 };
        match Simulation::new(&p, &ic, &s) {
            Err(e) => prop_assert!(field_named(&e), "{e}"),
            Ok(mut sim) => {
                let mut series = Series::default();
                while sim.advance(3.0, 100_000, &mut series) != Progress::Done {}
                for col in series.columns() {
                    prop_assert!(col.iter().all(|v| v.is_finite()));
                }
                // complete, or ended for a stated reason
                prop_assert!(series.len() == 31 || sim.failure().is_some() || sim.escaped().is_some());
            }
        }
    }

    #[test]
    fn tiles_complete_with_valid_codes(p in params(), t in prop_oneof![9 => 1.0..30.0f64, 1 => any_f64()], cutoff in prop_oneof![9 => 1.0..100.0f64, 1 => any_f64()], od in any::<bool>(), dp5 in any::<bool>(), refine in prop_oneof![6 => Just(1u32), 2 => Just(2u32), 2 => Just(4u32), 1 => 0..40u32]) {
        let model = if od { ModelKind::Overdamped } else { ModelKind::Inertial };
        let method = if dp5 { MapMethod::Dopri5 } else { MapMethod::Rk4 };
        let s = ClassifySettings { model, t_end: t, cutoff, method, rtol: 1e-4, dt: Some(0.05), early: EarlyStop { escape: true, settle: true }, refine };
        let g = Grid { nx: 5, ny: 4, ..Grid::default() };
        // valid parameters so stiff that the tile's 20 cells take more than MAX_TILE_STEPS steps
        // (the core allows 1e9 a cell: an hour of this debug build, which one unseeded CI run
        // drew) run the same code as the rest, only longer: left out, by RK4's count of steps
        let rk4 = ClassifySettings { method: MapMethod::Rk4, ..s };
        prop_assume!(rk4.validate_for(&p).is_err() || p.validate().is_err() || rk4.steps(&p).0 as f64 * 20.0 <= MAX_TILE_STEPS);
        match classify::compute_tile(&p, &g, &TileRect::whole(&g), &s) {
            Err(e) => prop_assert!(field_named(&e), "{e}"),
            Ok(tile) => {
                prop_assert_eq!(tile.codes.len(), 20);
                prop_assert!(tile.codes.iter().all(|&c| c <= 2));
                // NaN marks a cell the refinement filled instead of integrating; nothing else is
                prop_assert!(tile.values.iter().all(|v| v.is_finite() || (refine > 1 && v.is_nan())));
            }
        }
    }

    #[test]
    fn analysis_never_panics_nor_returns_nan(p in params(), ic in initial()) {
        match limit_cycles::stability(&p) {
            Err(e) => prop_assert!(field_named(&e)),
            Ok(list) => for s in list {
                prop_assert!(s.circle.r0.is_finite() && s.circle.omega0.is_finite() && s.circle.b.is_finite());
                if let Some(l) = s.lambda_star {
                    prop_assert!(l.re.is_finite() && l.im.is_finite());
                }
            }
        }
        match overdamped::summary(&p, &ic) {
            Err(e) => prop_assert!(field_named(&e)),
            Ok(s) => {
                prop_assert!(s.kappa0.is_finite() && s.alpha_int.is_finite());
                prop_assert!(s.r_star.is_none_or(f64::is_finite));
                prop_assert!(s.invariant.is_none_or(f64::is_finite));
                prop_assert!(s.linear_frequency.is_none_or(f64::is_finite));
                prop_assert!(s.epicycle_amplitude.is_none_or(f64::is_finite));
            }
        }
    }

    #[test]
    fn transitions_never_panic(p in params(), a in any_f64(), b in any_f64()) {
        if let Err(e) = limit_cycles::transitions(&p, a, b, 8) {
            prop_assert!(field_named(&e));
        }
    }

    #[test]
    fn grids_are_validated(nx in 0..5000u32, ny in 0..5000u32, a in any_f64(), b in any_f64(), c in any_f64(), d in any_f64()) {
        let g = Grid { nx, ny, phi_min: a, phi_max: b, r_min: c, r_max: d, ..Grid::default() };
        if let Err(e) = g.validate() {
            prop_assert!(field_named(&e));
        } else {
            prop_assert!(g.phi(0).is_finite() && g.r(ny - 1).is_finite());
        }
    }
}
