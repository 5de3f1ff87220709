//! What a phase diagram is given, refused or taken as it says: the grid's sides and box, a
//! block of it, the settings and the spelling of the method; and a start the step cannot hold,
//! which fails at once rather than giving a number. Each case is one that cargo-mutants found
//! untested (issue #19).

use rototaxis_core::classify::{self, ClassifySettings, Grid, MapMethod, Outcome, TileRect};
use rototaxis_core::params::{FieldError, Initial, ModelKind, Params};
use rototaxis_core::step_limit;

fn field(e: FieldError) -> (&'static str, String) {
    (e.field, e.to_string())
}

#[test]
fn a_grid_side_is_1_to_4096_cells() {
    for n in [1, 2, 4095, 4096] {
        assert!(Grid { nx: n, ny: n, ..Grid::default() }.validate().is_ok(), "{n} cells");
    }
    for n in [0, 4097, u32::MAX] {
        let (f, message) = field(Grid { nx: n, ..Grid::default() }.validate().unwrap_err());
        assert_eq!(f, "nx");
        assert!(message.contains("an integer in [1, 4096]"), "{message}");
        assert_eq!(Grid { ny: n, ..Grid::default() }.validate().unwrap_err().field, "ny");
    }
}

#[test]
fn a_grid_box_has_its_upper_ends_above_its_lower() {
    let g = Grid::default();
    for (phi_min, phi_max) in [(1.0, 1.0), (1.0, 0.5)] {
        assert_eq!(Grid { phi_min, phi_max, ..g }.validate().unwrap_err().field, "phi_max");
    }
    for (r_min, r_max) in [(3.0, 3.0), (3.0, 2.0)] {
        assert_eq!(Grid { r_min, r_max, ..g }.validate().unwrap_err().field, "r_max");
    }
    assert!(Grid { phi_min: 0.0, phi_max: 1e-9, r_min: 2.0, r_max: 2.0 + 1e-9, ..g }.validate().is_ok());
}

#[test]
fn a_block_lies_inside_its_grid_and_holds_a_cell() {
    let g = Grid { nx: 10, ny: 6, ..Grid::default() };
    let ok = |col0, row0, cols, rows| TileRect { col0, row0, cols, rows }.validate(&g).is_ok();
    let refused = |col0, row0, cols, rows| TileRect { col0, row0, cols, rows }.validate(&g).unwrap_err().field;
    assert!(ok(0, 0, 10, 6) && ok(9, 5, 1, 1) && ok(3, 2, 7, 4));
    // no column, or one past the grid's side, however the block is placed
    assert_eq!(refused(0, 0, 0, 6), "cols");
    assert_eq!(refused(4, 0, 0, 3), "cols");
    assert_eq!(refused(4, 0, 7, 3), "cols");
    assert_eq!(refused(10, 0, 1, 1), "cols");
    assert_eq!(refused(u32::MAX, 0, 2, 1), "cols");
    assert_eq!(refused(0, 0, 10, 0), "rows");
    assert_eq!(refused(0, 2, 3, 0), "rows");
    assert_eq!(refused(0, 2, 3, 5), "rows");
    assert_eq!(refused(0, u32::MAX, 2, 2), "rows");
    // its size
    let block = TileRect { col0: 2, row0: 1, cols: 3, rows: 4 };
    assert_eq!((block.len(), block.is_empty()), (12, false));
    assert_eq!((TileRect { cols: 0, ..block }.len(), TileRect { cols: 0, ..block }.is_empty()), (0, true));
    assert!(TileRect::whole(&g) == TileRect { col0: 0, row0: 0, cols: 10, rows: 6 });
}

#[test]
fn the_method_is_spelled_auto_etdrk4_rk4_or_dopri5() {
    for m in [MapMethod::Auto, MapMethod::Etdrk4, MapMethod::Rk4, MapMethod::Dopri5] {
        assert_eq!(MapMethod::parse(m.name()), Some(m));
    }
    assert_eq!(MapMethod::parse("etdrk4"), Some(MapMethod::Etdrk4));
    assert_eq!(MapMethod::parse("rk4"), Some(MapMethod::Rk4));
    assert_eq!(MapMethod::parse("dopri5"), Some(MapMethod::Dopri5));
    for s in ["", "RK4", "Dopri5", "dp5", "rk45", " rk4", "rk4 ", "etd", "ETDRK4"] {
        assert_eq!(MapMethod::parse(s), None, "{s:?}");
    }
    assert_eq!(MapMethod::parse("auto"), Some(MapMethod::Auto));
    assert_eq!(MapMethod::ALLOWED, "one of auto, etdrk4, rk4, dopri5");
    assert_eq!(ClassifySettings::default().method, MapMethod::Auto);
}

#[test]
fn the_settings_refuse_each_field_out_of_its_range() {
    let s = ClassifySettings::default();
    assert!(s.validate().is_ok());
    let cases: [(ClassifySettings, &str); 9] = [
        (ClassifySettings { t_end: 0.0, ..s }, "t"),
        (ClassifySettings { t_end: f64::NAN, ..s }, "t"),
        (ClassifySettings { cutoff: 0.0, ..s }, "cutoff"),
        (ClassifySettings { cutoff: 2e6, ..s }, "cutoff"),
        (ClassifySettings { dt: Some(0.0), ..s }, "dt"),
        (ClassifySettings { dt: Some(1.5), ..s }, "dt"),
        (ClassifySettings { rtol: 0.1, ..s }, "rtol"),
        (ClassifySettings { refine: 3, ..s }, "refine"),
        (ClassifySettings { t_end: 1e6, dt: Some(1e-4), ..s }, "t"),
    ];
    for (bad, name) in cases {
        assert_eq!(bad.validate().unwrap_err().field, name, "{bad:?}");
    }
    for refine in [1, 2, 4, 8, 16] {
        assert!(ClassifySettings { refine, ..s }.validate().is_ok());
    }
}

#[test]
fn the_stiffest_start_is_the_overdamped_limit_for_etdrk4_refused_for_rk4_and_failed_by_dopri5() {
    // m = 1e-200 with γ = 1000: γ/m = 1e203 and γ_R/J = 4γ_R/(ml²) = 8e199. ETDRK4 solves the
    // friction exactly, so its step is not limited by them: it takes dt, and the swimmer is the
    // massless one of eqs. (5)–(6) to rounding (the singular limit m → 0, where κ0 → 0 too)
    let p = Params { m: 1e-200, gamma: 1000.0, ..Params::default() };
    assert!(p.validate().is_ok(), "every ratio of the equations is finite");
    let s = ClassifySettings { t_end: 10.0, early: classify::EarlyStop::OFF, ..ClassifySettings::default() };
    let step = s.step(&p).unwrap();
    // the requested step in time units of these parameters (step_limit::time_unit), not the limit
    assert!(step.used == step.accuracy && step.used < step.limit && step.used <= s.dt_for(&p), "{step:?}");
    let ic = Initial { r0: 2.0, ..Initial::default() };
    let c = classify::classify(&p, &ic, &s, 0).unwrap();
    let od = classify::classify(&p, &ic, &ClassifySettings { model: ModelKind::Overdamped, ..s }, 0).unwrap();
    assert_eq!((c.outcome, od.outcome), (Outcome::Confined, Outcome::Confined));
    // κ0 ≈ 0: in the rotating frame the swimmer runs straight from R_int along β = φ_int − θ_int,
    // R(T)² = R_int² + 2 R_int v0 T cos β + v0² T²; both runs meet it to RK4's accuracy at dt, and
    // each other to the first interval's graded layer (without it the inertial run is 0.03 off)
    let exact = (4.0 + 2.0 * 2.0 * p.v0 * 10.0 * std::f64::consts::FRAC_PI_4.cos() + (p.v0 * 10.0).powi(2)).sqrt();
    assert!((od.value - exact).abs() < 1e-4 * exact, "overdamped R(T) {} against {exact}", od.value);
    assert!((c.value - od.value).abs() < 1e-6 * exact, "R(T) {} against the overdamped {}", c.value, od.value);
    let g = Grid { nx: 3, ny: 2, r_min: 1.0, r_max: 5.0, ..Grid::default() };
    let tile = classify::compute_tile(&p, &g, &TileRect::whole(&g), &s).unwrap();
    assert_eq!(tile.codes, [Outcome::Confined as u8; 6]);
    // classical RK4 would need dt < 2/(γ/m): 5e203 steps, refused with the field and why
    let rk4 = ClassifySettings { method: MapMethod::Rk4, ..s };
    assert!(rk4.step(&p).unwrap().used < 1e-200);
    let e = classify::classify(&p, &ic, &rk4, 0).unwrap_err();
    assert_eq!(e.field, "t");
    assert!(e.allowed.contains("at most 1e9 steps"), "{e}");
    // the adaptive kernel rejects and shrinks its step from 0.05 until it falls below 1e-12 of
    // max(1, t): failed at t = 0, after a few dozen trials, not its ten million
    let dp5 = ClassifySettings { method: MapMethod::Dopri5, ..s };
    let c = classify::classify(&p, &ic, &dp5, 0).unwrap();
    assert_eq!((c.outcome, c.value, c.r_final), (Outcome::Failed, 0.0, 0.0));
    assert!(c.steps > 10 && c.steps < 100, "{} trials", c.steps);
    let tile = classify::compute_tile(&p, &g, &TileRect::whole(&g), &dp5).unwrap();
    assert_eq!(tile.codes, [Outcome::Failed as u8; 6]);
    assert!(tile.steps < 600, "{} trials", tile.steps);
}

#[test]
fn the_cli_cuts_bands_of_two_rows_or_squares_when_refining() {
    use classify::mosaic::cli_tiles;
    let g = Grid { nx: 10, ny: 5, ..Grid::default() };
    let bands = cli_tiles(&g, &ClassifySettings::default(), 4);
    let rows: Vec<(u32, u32, u32, u32)> = bands.iter().map(|t| (t.col0, t.row0, t.cols, t.rows)).collect();
    assert_eq!(rows, [(0, 0, 10, 2), (0, 2, 10, 2), (0, 4, 10, 1)]);
    let squares = cli_tiles(&g, &ClassifySettings { refine: 2, ..ClassifySettings::default() }, 4);
    assert!(squares.iter().all(|t| t.cols <= 4 && t.rows <= 4), "{squares:?}");
    assert_eq!(squares.len(), 3 * 2);
    assert_eq!(squares.iter().map(|t| t.len()).sum::<usize>(), 50);
}

#[test]
fn the_reference_cells_fate_is_the_straight_lines() {
    // the convergence study's reference (tight DP5, scalar), on the one motion known exactly:
    // without rotation a swimmer started with its swimming velocity goes straight, R = R_int +
    // v0 t radially; starts at 3.5 and 4.5, cut-off 20: out at t = 12.69 and 11.92
    use classify::reference::{cell, Reference, H_MAX};
    use rototaxis_core::params::InitVelocity;
    let p = Params { omega: 0.0, v0: 1.3, ..Params::default() };
    let g = Grid {
        nx: 1,
        ny: 2,
        phi_min: 0.2,
        phi_max: 0.4,
        r_min: 3.0,
        r_max: 5.0,
        theta0: 0.3,
        init_velocity: InitVelocity::Swim,
    };
    let r = Reference { rtol: 1e-8, h_max: H_MAX };
    for model in [ModelKind::Inertial, ModelKind::Overdamped] {
        let (inner, evals) = cell(&p, model, &g, 0, 0, 12.3, 20.0, r);
        let (outer, _) = cell(&p, model, &g, 0, 1, 12.3, 20.0, r);
        assert_eq!((inner, outer), (Outcome::Confined, Outcome::Escaped), "{model:?}");
        assert!(evals > (12.3 / H_MAX) as u64, "{model:?}: {evals} evaluations, at most h_max a step");
        // a start beyond the cut-off has escaped before any step; one inside it runs
        assert_eq!(cell(&p, model, &g, 0, 1, 12.3, 4.0, r), (Outcome::Escaped, 0));
        let (o, evals) = cell(&p, model, &g, 0, 0, 12.3, 4.0, r);
        assert!(o == Outcome::Escaped && evals > 0);
    }
    // too stiff for any step: failed
    let stiff = Params { m: 1e-200, gamma: 1000.0, ..Params::default() };
    assert_eq!(cell(&stiff, ModelKind::Inertial, &Grid::default(), 3, 30, 10.0, 50.0, r).0, Outcome::Failed);
}

#[test]
fn auto_runs_classical_rk4_where_the_friction_does_not_limit_it_and_etdrk4_where_it_would() {
    let s = ClassifySettings::default();
    let etd = ClassifySettings { method: MapMethod::Etdrk4, ..s };
    // Fig. 4 d: RK4's limit 2/max(γ/m, γ_R/J) = 0.5 is above ETDRK4's step: the same step, RK4
    let fig4 = Params::default();
    assert_eq!(s.resolved(&fig4), MapMethod::Rk4);
    assert_eq!(s.step(&fig4).unwrap().used, etd.step(&fig4).unwrap().used);
    assert_eq!(s.step(&fig4).unwrap().scheme, step_limit::Scheme::Rk4);
    // the sliders' corner: γ_R/J = 2e5 would cap RK4 at 1e-5; ETDRK4 keeps its step
    let corner = Params { m: 0.01, gamma: 5.0, gamma_r: 5.0, l: 0.1, omega: 3.0, v0: 10.0, ..Params::default() };
    assert_eq!(s.resolved(&corner), MapMethod::Etdrk4);
    assert_eq!(s.step(&corner).unwrap().used, etd.step(&corner).unwrap().used);
    // noise and the overdamped model: the exponential Heun step and the orbit, as etdrk4
    assert_eq!(s.resolved(&Params { noise_r: 0.01, ..fig4 }), MapMethod::Etdrk4);
    assert_eq!(ClassifySettings { model: ModelKind::Overdamped, ..s }.resolved(&fig4), MapMethod::Etdrk4);
    // a forced method is kept
    for m in [MapMethod::Etdrk4, MapMethod::Rk4, MapMethod::Dopri5] {
        assert_eq!(ClassifySettings { method: m, ..s }.resolved(&corner), m);
    }
}
