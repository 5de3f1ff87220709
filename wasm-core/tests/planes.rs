//! The parameter planes (issue #16) against exact results: the B+ stable bit switches at the m*
//! the transition finds (bisection of Re λ* of eq. 23), B± exist exactly where κ0 > 0 and eq.
//! (22) has its two roots, and a confinement-plane point is the phase diagram's confined fraction.

use rototaxis_core::classify::{mosaic, ClassifySettings, Grid, TileRect};
use rototaxis_core::limit_cycles::{circles, transitions, Branch};
use rototaxis_core::params::Params;
use rototaxis_core::planes::{self, FractionJob, PlaneAxes, PlaneY, B_EXIST, B_PLUS_STABLE};

#[test]
fn the_b_plus_bit_switches_at_the_transition_mass() {
    for gamma_r in [0.25, 0.2] {
        // Fig. 6: paper units, γ = 0.5, v0 = 1/γ
        let p = Params { gamma: 0.5, v0: 2.0, gamma_r, ..Params::default() };
        let ts: Vec<_> =
            transitions(&p, 0.02, 1.0, 400).unwrap().into_iter().filter(|t| t.branch == Branch::BPlus).collect();
        assert!(!ts.is_empty(), "γ_R = {gamma_r}: B+ has a transition in [0.02, 1]");
        for t in &ts {
            let at = |m: f64| planes::stability_code(&Params { m, ..p });
            let (below, above) = (at(t.m * (1.0 - 1e-6)), at(t.m * (1.0 + 1e-6)));
            let stable_above = t.direction == "stabilizes";
            assert_eq!(above & B_PLUS_STABLE != 0, stable_above, "γ_R = {gamma_r}, m* = {}", t.m);
            assert_eq!(below & B_PLUS_STABLE != 0, !stable_above, "γ_R = {gamma_r}, m* = {}", t.m);
            eprintln!("γ_R = {gamma_r}: B+ {} at m* = {:.6}", t.direction, t.m);
        }
        // and a plane's column of masses switches between the two grid points around m*
        let axes = PlaneAxes {
            m_min: 0.02,
            m_max: 1.0,
            nx: 99,
            y: PlaneY::GammaR,
            y_min: gamma_r,
            y_max: gamma_r,
            ny: 1,
            v0_follows_gamma: true,
        };
        let codes = planes::stability_tile(&p, &axes, &TileRect { col0: 0, row0: 0, cols: 99, rows: 1 }).unwrap();
        let switches: Vec<f64> = (1..99)
            .filter(|&i| (codes[i] ^ codes[i - 1]) & B_PLUS_STABLE != 0)
            .map(|i| (axes.m(i as u32 - 1) + axes.m(i as u32)) / 2.0)
            .collect();
        assert_eq!(switches.len(), ts.len(), "{switches:?}");
        for (s, t) in switches.iter().zip(&ts) {
            assert!((s - t.m).abs() <= 0.5 * (axes.m(1) - axes.m(0)) + 1e-12, "switch near {s}, m* = {}", t.m);
        }
    }
}

#[test]
fn b_plus_minus_exist_where_the_circles_do() {
    let p = Params { gamma: 0.5, v0: 2.0, ..Params::default() };
    for m in [0.02, 0.1, 0.3, 1.0, 3.0] {
        for gamma_r in [0.05, 0.2, 1.0, 5.0] {
            let q = Params { m, gamma_r, ..p };
            let exist = circles(&q).iter().any(|c| c.branch == Branch::BPlus);
            assert_eq!(planes::stability_code(&q) & B_EXIST != 0, exist, "m = {m}, γ_R = {gamma_r}");
        }
    }
    // without rotation there is no circle at all
    assert_eq!(planes::stability_code(&Params { omega: 0.0, ..p }), 0);
}

#[test]
fn a_point_of_the_confinement_plane_is_the_phase_diagrams_confined_fraction() {
    let base = Params { gamma: 0.5, v0: 2.0, ..Params::default() };
    let grid = Grid { nx: 12, ny: 12, ..Grid::default() };
    let settings = ClassifySettings { t_end: 100.0, ..ClassifySettings::default() };
    let axes = PlaneAxes {
        m_min: 0.1,
        m_max: 0.3,
        nx: 3,
        y: PlaneY::GammaR,
        y_min: 0.2,
        y_max: 0.25,
        ny: 2,
        v0_follows_gamma: true,
    };
    let rect = TileRect { col0: 0, row0: 0, cols: 3, rows: 2 };
    let mut job = FractionJob::new(&base, &axes, &rect, &grid, &settings).unwrap();
    while !job.run(20_000) {}
    for (k, (i, j)) in planes::points(&rect).enumerate() {
        let p = axes.params(&base, i, j);
        let map = mosaic::mosaic(&p, &grid, &settings, &mosaic::cli_tiles(&grid, &settings, 32), 1).unwrap();
        let confined = map.codes.iter().filter(|&&c| c == 0).count() as f64 / map.codes.len() as f64;
        assert_eq!(job.fractions[k].to_bits(), confined.to_bits(), "m = {}, γ_R = {}", p.m, p.gamma_r);
    }
    assert!(job.fractions.iter().any(|&f| f > 0.0 && f < 1.0), "{:?}", job.fractions);
    // a corner outside the parameters' range names its field
    let bad = PlaneAxes { y_min: 0.0, ..axes };
    assert_eq!(FractionJob::new(&base, &bad, &rect, &grid, &settings).err().unwrap().field, "y_min");
}
