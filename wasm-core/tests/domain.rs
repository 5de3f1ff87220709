//! The maps are right everywhere a user can go (docs/physics.md, "Accuracy of the maps"): at
//! every point of the domain study (tests/fixtures/domain.jsonl, written by `npm run
//! convergence`: the stiffest corners of the sliders and the planes, and a seeded sample of the
//! whole allowed box, both models, μ̃ of both signs, every initial-velocity convention, M ≠ 0,
//! ω ≠ 1), the map as the page computes it differs from the converged one in at most 0.5 % of
//! its decided cells, and in at most 0.05 % of all of them. The converged codes are DP5 at rtol
//! 1e-10 where it agrees with classical RK4 at a quarter of its stable step; the cells where the
//! two disagree are undecided (9) and left out.
//!
//! Where the references themselves disagree on more than 5 % of a map's cells, the map is
//! sensitive to its starts at that T (chaotic: one point of the study, d046, with 21 %
//! undecided). No cell-wise bound holds for a chaotic map at any step; there the map must differ
//! from the converged codes in no larger a share of its decided cells than the references differ
//! from one another, and such points are counted apart from the bounds above.

use rototaxis_core::classify::{mosaic, ClassifySettings, Grid, Outcome};
use rototaxis_core::params::{ModelKind, Params};
use serde::Deserialize;

/// At most this share of a map's decided cells may differ from the converged map.
const MAP_BOUND: f64 = 0.005;
/// At most this share of all decided cells of the study.
const OVERALL_BOUND: f64 = 0.0005;
/// A map with more of its cells undecided than this is sensitive (chaotic at T).
const SENSITIVE: f64 = 0.05;
/// The code of an undecided cell in the fixtures.
const UNDECIDED: u8 = 9;

#[derive(Deserialize)]
struct Settings {
    t_end: f64,
    cutoff: f64,
}

#[derive(Deserialize)]
struct Point {
    name: String,
    model: ModelKind,
    params: Params,
    grid: Grid,
    settings: Settings,
    codes: String,
}

fn points() -> Vec<Point> {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/domain.jsonl"))
        .expect("the domain study's fixtures (npm run convergence)");
    text.lines().filter(|l| !l.starts_with('#') && !l.is_empty()).map(|l| serde_json::from_str(l).unwrap()).collect()
}

#[test]
fn the_default_maps_meet_the_bound_at_every_point_of_the_domain_study() {
    let points = points();
    assert!(points.len() >= 200, "{} points: the study samples at least 200", points.len());
    // the study reaches the sliders' and the planes' ends
    let smallest_m = points.iter().map(|p| p.params.m).fold(f64::INFINITY, f64::min);
    let largest_gr = points.iter().map(|p| p.params.gamma_r).fold(0.0, f64::max);
    let largest_g = points.iter().map(|p| p.params.gamma).fold(0.0, f64::max);
    assert!(smallest_m <= 0.001 && largest_gr >= 5.0 && largest_g >= 5.0, "{smallest_m} {largest_gr} {largest_g}");
    assert!(points.iter().any(|p| p.model == ModelKind::Overdamped) && points.iter().any(|p| p.params.mu < 0.0));
    let (mut off, mut decided) = (0usize, 0usize);
    let mut worst: Vec<(f64, usize, usize, &str)> = Vec::new();
    let mut sensitive = Vec::new();
    for p in &points {
        let s = ClassifySettings {
            model: p.model,
            t_end: p.settings.t_end,
            cutoff: p.settings.cutoff,
            ..ClassifySettings::default()
        };
        let map = mosaic::mosaic(&p.params, &p.grid, &s, &mosaic::cli_tiles(&p.grid, &s, 32), 2).unwrap();
        let want: Vec<u8> = p.codes.bytes().map(|b| b - b'0').collect();
        assert_eq!(want.len(), map.codes.len(), "{}", p.name);
        // a blow-up is a failure, never a result: the default step fails no cell anywhere
        let failed = map.codes.iter().filter(|&&c| c == Outcome::Failed as u8).count();
        assert_eq!(failed, 0, "{}: {failed} cells failed", p.name);
        let cells = want.iter().filter(|&&c| c != UNDECIDED).count();
        let d = want.iter().zip(&map.codes).filter(|(w, c)| **w != UNDECIDED && w != c).count();
        let undecided = (want.len() - cells) as f64 / want.len() as f64;
        if undecided > SENSITIVE {
            eprintln!(
                "{}: sensitive, {:.1} % undecided, {d} of {cells} decided cells differ",
                p.name,
                100.0 * undecided
            );
            assert!(
                d as f64 / cells as f64 <= undecided,
                "{}: {d} of {cells} differ, more than the references do",
                p.name
            );
            sensitive.push(&p.name);
            continue;
        }
        off += d;
        decided += cells;
        worst.push((d as f64 / cells.max(1) as f64, d, cells, &p.name));
    }
    worst.sort_by(|a, b| b.0.total_cmp(&a.0));
    for (share, d, cells, name) in worst.iter().take(5) {
        eprintln!("{name}: {d} of {cells} decided cells differ ({:.3} %)", 100.0 * share);
    }
    eprintln!("overall: {off} of {decided} decided cells ({:.4} %)", 100.0 * off as f64 / decided as f64);
    for (share, d, cells, name) in &worst {
        assert!(*share <= MAP_BOUND, "{name}: {d} of {cells} cells differ, beyond {} %", 100.0 * MAP_BOUND);
    }
    assert!(off as f64 <= OVERALL_BOUND * decided as f64, "{off} of {decided} cells differ");
    assert!(sensitive.len() * 50 <= points.len(), "{sensitive:?}: more than 2 % of the study is chaotic");
}
