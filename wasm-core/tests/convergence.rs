//! The accuracy criterion of the maps (docs/physics.md, "Accuracy of the maps"): on the nine test
//! maps, the maps as the page computes them (ETDRK4 at DEFAULT_DT in the parameters' time unit,
//! capped at its stability limit, with the exact shortcuts), brute force (classical RK4 at
//! dt = 0.025, no shortcut) and the adaptive DP5 kernel each differ from the
//! converged map in at most 0.05 % of the cells. The converged maps — RK4 at dt = 0.00625 and DP5
//! at rtol 1e-10, equal in every cell — are committed in tests/fixtures/converged/ by
//! `npm run convergence`, which also prints the study behind DEFAULT_DT.

use rototaxis_core::classify::{mosaic, ClassifySettings, EarlyStop, Grid, MapMethod, BRUTE_FORCE_DT, DEFAULT_DT};
use rototaxis_core::params::Params;
use serde::Deserialize;

/// At most this share of the cells may differ from the converged map.
const BOUND: f64 = 0.0005;

#[derive(Deserialize)]
struct Header {
    name: String,
    params: Params,
    grid: Grid,
}

struct Converged {
    name: String,
    params: Params,
    grid: Grid,
    codes: Vec<u8>,
}

fn converged() -> Vec<Converged> {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/converged");
    let mut maps: Vec<Converged> = std::fs::read_dir(dir)
        .expect("the converged maps (npm run convergence)")
        .map(|e| {
            let text = std::fs::read_to_string(e.unwrap().path()).unwrap();
            let mut lines = text.lines().filter(|l| !l.starts_with('#'));
            let h: Header = serde_json::from_str(lines.next().unwrap()).unwrap();
            let codes: Vec<u8> = lines.flat_map(|l| l.bytes().map(|b| b - b'0')).collect();
            assert_eq!(codes.len(), (h.grid.nx * h.grid.ny) as usize, "{}", h.name);
            Converged { name: h.name, params: h.params, grid: h.grid, codes }
        })
        .collect();
    maps.sort_by(|a, b| a.name.cmp(&b.name));
    assert_eq!(maps.len(), 9, "the nine test maps");
    maps
}

/// The map of `s` on two threads (the result does not depend on them), as the CLI cuts it.
fn map(c: &Converged, s: &ClassifySettings) -> Vec<u8> {
    mosaic::mosaic(&c.params, &c.grid, s, &mosaic::cli_tiles(&c.grid, s, 32), 2).unwrap().codes
}

fn differing(c: &Converged, codes: &[u8]) -> usize {
    c.codes.iter().zip(codes).filter(|(a, b)| a != b).count()
}

fn within_bound(label: &str, s: &ClassifySettings, maps: &[Converged]) {
    let mut worst = 0.0f64;
    for c in maps {
        let d = differing(c, &map(c, s));
        let share = d as f64 / c.codes.len() as f64;
        eprintln!(
            "{label}, {}: {d} of {} cells differ from the converged map ({:.3} %)",
            c.name,
            c.codes.len(),
            100.0 * share
        );
        assert!(share <= BOUND, "{label}, {}: {d} cells differ, more than 0.05 %", c.name);
        worst = worst.max(share);
    }
    eprintln!("{label}: worst {:.3} % (bound 0.05 %)", 100.0 * worst);
}

#[test]
fn the_maps_as_the_page_computes_them_are_within_the_bound() {
    let s = ClassifySettings::default();
    assert_eq!((s.method, s.dt_for(&Params::default()), s.early), (MapMethod::Auto, DEFAULT_DT, EarlyStop::default()));
    // on the paper's panels the friction does not limit classical RK4: auto runs it
    for c in &converged() {
        assert_eq!(s.resolved(&c.params), MapMethod::Rk4, "{}", c.name);
    }
    within_bound("default (auto: RK4 dt = 0.09, settle)", &s, &converged());
    let etd = ClassifySettings { method: MapMethod::Etdrk4, ..s };
    within_bound("ETDRK4 dt = 0.09, settle", &etd, &converged());
}

#[test]
fn brute_force_is_within_the_bound() {
    let s = ClassifySettings {
        method: MapMethod::Rk4,
        dt: Some(BRUTE_FORCE_DT),
        early: EarlyStop::OFF,
        ..ClassifySettings::default()
    };
    within_bound("brute force (RK4 dt = 0.025, no shortcut)", &s, &converged());
}

#[test]
fn the_adaptive_kernel_is_within_the_bound() {
    let s = ClassifySettings { method: MapMethod::Dopri5, ..ClassifySettings::default() };
    let maps: Vec<Converged> = converged().into_iter().filter(|c| c.grid.nx == 128).collect();
    within_bound("DP5 rtol 1e-4 (per-lane steps)", &s, &maps);
}

#[test]
fn the_largest_step_a_user_can_ask_for_is_capped_at_the_stability_limit_and_keeps_the_bound() {
    // dt = 1, the schema's end, is ten times the default: at Fig. 4 the step taken is the
    // limit ETDRK4_C/ρ (ρ = ω + 2√(k R_c) ≈ 21, limit ≈ 0.095), and the maps keep the bound
    let maps = converged();
    let s = ClassifySettings {
        method: MapMethod::Etdrk4,
        dt: Some(1.0),
        early: EarlyStop::OFF,
        ..ClassifySettings::default()
    };
    for c in &maps {
        let step = s.step(&c.params).unwrap();
        assert!(step.used == step.limit && step.limit < 0.1, "{}: {step:?}", c.name);
    }
    within_bound("ETDRK4 asked for dt = 1 (the stability limit)", &s, &maps);
}

#[test]
fn the_maps_grid_is_the_one_of_the_fixtures() {
    // the fixtures were written for the Fig. 4 box the page uses; a change of it needs new ones
    for c in converged() {
        let g = Grid { nx: c.grid.nx, ny: c.grid.ny, ..Grid::default() };
        assert_eq!(c.grid, g, "{}", c.name);
    }
}
