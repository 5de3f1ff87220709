//! Boundary-only refinement (opt-in, approximate) against brute force on the six Fig. 4 panels
//! and the Fig. 5 parameters at 128×128, tiled as the page tiles them. Every cell it integrates
//! must carry the brute-force bits; only cells it filled from their neighbours may differ, and how
//! many do is printed (the UI labels the mode approximate for that reason).

use rototaxis_core::classify::{compute_tile, mosaic, ClassifySettings, Grid, Tile, TileRect};
use rototaxis_core::params::Params;

mod common;
use common::panels;

/// The whole grid in side×side tiles, assembled row-major.
fn tiled(p: &Params, g: &Grid, s: &ClassifySettings, side: u32) -> (Tile, usize) {
    let mut all = mosaic::empty(g);
    let mut filled = 0;
    for rect in mosaic::tiles(g, side, side) {
        let mut job = rototaxis_core::classify::TileJob::new(p, g, &rect, s).unwrap();
        // small chunks: a level boundary falls inside a chunk and between chunks
        while !job.run(5_000) {}
        filled += job.filled;
        mosaic::place(&mut all, g, &rect, &job.tile);
    }
    (all, filled)
}

#[test]
fn refinement_integrates_exactly_and_reports_what_it_fills() {
    let g = Grid { nx: 128, ny: 128, ..Grid::default() };
    let exact = ClassifySettings::default();
    // the most cells changed in one map, per (tile side, stride)
    let mut worst = std::collections::BTreeMap::<(u32, u32), usize>::new();
    for (name, p) in panels() {
        let brute = compute_tile(&p, &g, &TileRect::whole(&g), &exact).unwrap();
        for (side, stride) in [(16, 2), (16, 4), (32, 4), (16, 8)] {
            let (refined, filled) = tiled(&p, &g, &ClassifySettings { refine: stride, ..exact }, side);
            let mut differing = 0;
            for k in 0..brute.codes.len() {
                if refined.values[k].is_nan() {
                    differing += (refined.codes[k] != brute.codes[k]) as usize;
                } else {
                    // integrated: the brute-force bits
                    assert_eq!(refined.codes[k], brute.codes[k], "{name} m = {} cell {k}", p.m);
                    assert_eq!(refined.values[k].to_bits(), brute.values[k].to_bits(), "{name} m = {} cell {k}", p.m);
                }
            }
            assert_eq!(refined.values.iter().filter(|v| v.is_nan()).count(), filled);
            eprintln!(
                "{name} m = {}: tiles {side}, stride {stride}: {filled} of {} cells filled, {differing} differ, {:.2}× fewer steps",
                p.m,
                brute.codes.len(),
                brute.steps as f64 / refined.steps as f64
            );
            assert!(refined.steps < brute.steps);
            let w = worst.entry((side, stride)).or_default();
            *w = (*w).max(differing);
        }
    }
    eprintln!("most cells changed in one map, by (tile side, stride): {worst:?}");
    // what the page offers (strides 2 and 4; 16-cell tiles at 128², 32 from 256² on), as
    // measured when written (6 and 39 of 16,384 at m = 0.08, the finest spirals, 0 from m = 0.2
    // on); a rise means the refinement rule changed, not the physics
    assert!(worst[&(16, 2)] <= 8, "stride 2 changed {} cells of a 128×128 map", worst[&(16, 2)]);
    assert!(worst[&(16, 4)] <= 45, "stride 4 changed {} cells of a 128×128 map", worst[&(16, 4)]);
    assert!(worst[&(32, 4)] <= 60, "stride 4 changed {} cells of a 128×128 map", worst[&(32, 4)]);
}
