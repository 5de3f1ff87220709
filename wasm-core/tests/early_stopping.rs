//! The exact shortcuts against the same integration without them: on the six Fig. 4 panels and
//! the Fig. 5 parameters at 128×128 the outcome codes must not differ in a single cell.

use rototaxis_core::classify::early::Attractors;
use rototaxis_core::classify::{compute_tile, ClassifySettings, EarlyStop, Grid, Outcome, TileRect};
use rototaxis_core::params::Params;

mod common;
use common::{no_shortcuts, panels};

#[test]
fn early_stopping_changes_no_cell() {
    let g = Grid { nx: 128, ny: 128, ..Grid::default() };
    let (mut steps_brute, mut steps_early) = (0u64, 0u64);
    for (name, p) in panels() {
        let brute = no_shortcuts(&p, &g);
        // the default (settled cycles) and every shortcut on
        let all = ClassifySettings { early: EarlyStop { escape: true, settle: true }, ..ClassifySettings::default() };
        let with_all = compute_tile(&p, &g, &TileRect::whole(&g), &all).unwrap();
        assert_eq!(with_all.codes, brute.codes, "{name} m = {}: escape certificates", p.m);
        let early = compute_tile(&p, &g, &TileRect::whole(&g), &ClassifySettings::default()).unwrap();
        let differing = brute.codes.iter().zip(&early.codes).filter(|(a, b)| a != b).count();
        eprintln!(
            "{name} m = {}: {differing} cells differ, {:.2}× fewer steps",
            p.m,
            brute.steps as f64 / early.steps as f64
        );
        assert_eq!(differing, 0, "{name} m = {}", p.m);
        // a confined cell stopped in a basin has its circle's R0 as value, within the basin's
        // radius of R(T) (the certificate's bound, checked against the full run)
        let basins = Attractors::new(&p, 50.0, 200.0).basins;
        let slack = basins.iter().map(|b| b.radius).fold(0.0, f64::max) + 1e-9;
        let mut settled = 0;
        for (k, (&c, &v)) in early.codes.iter().zip(&early.values).enumerate() {
            if c == Outcome::Confined as u8 {
                assert!((v - brute.values[k]).abs() <= slack, "cell {k}: R {v} vs {}", brute.values[k]);
                settled += basins.iter().any(|b| b.circle.r0 == v) as usize;
            }
        }
        eprintln!("  {settled} cells stopped in a basin of radius {slack:.1e}");
        steps_brute += brute.steps;
        steps_early += early.steps;
    }
    assert!(steps_early < steps_brute);
}

#[test]
fn certified_escape_times_bound_the_true_crossing() {
    // escaping cells of Fig. 4 (d): the early value is an upper bound on the brute-force crossing
    let p = Params { m: 0.2, gamma_r: 0.2, ..Params::default() };
    let g = Grid { nx: 32, ny: 32, ..Grid::default() };
    let brute = no_shortcuts(&p, &g);
    let all = ClassifySettings { early: EarlyStop { escape: true, settle: true }, ..ClassifySettings::default() };
    let early = compute_tile(&p, &g, &TileRect::whole(&g), &all).unwrap();
    assert_eq!(early.codes, brute.codes);
    let mut checked = 0;
    for k in 0..brute.codes.len() {
        if brute.codes[k] == Outcome::Escaped as u8 {
            assert!(
                early.values[k] >= brute.values[k] - 1e-9,
                "cell {k}: bound {} < crossing {}",
                early.values[k],
                brute.values[k]
            );
            checked += 1;
        }
    }
    assert!(checked > 100);
}
