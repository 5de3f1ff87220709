//! The choice of the phase-diagram step: halving DEFAULT_DT changes no cell of the six Fig. 4
//! panels at 64×64 (T = 200, cut-off 50), while the step before it (2 × DEFAULT_DT) is not yet
//! converged everywhere — so DEFAULT_DT is the largest step of the halving sequence that passes.

use rototaxis_core::classify::{compute_tile, ClassifySettings, Grid, TileRect, DEFAULT_DT};
use rototaxis_core::params::Params;

fn codes(m: f64, dt: f64) -> Vec<u8> {
    let p = Params { m, gamma_r: 0.2, ..Params::default() };
    let g = Grid { nx: 64, ny: 64, ..Grid::default() };
    let s = ClassifySettings { dt, ..ClassifySettings::default() };
    compute_tile(&p, &g, &TileRect::whole(&g), &s).unwrap().codes
}

#[test]
fn halving_the_default_step_changes_no_cell_of_the_fig4_panels() {
    let mut coarse_changes = 0;
    for m in [0.08, 0.10, 0.15, 0.20, 0.25, 0.40] {
        let fine = codes(m, DEFAULT_DT / 2.0);
        let default = codes(m, DEFAULT_DT);
        let changed = fine.iter().zip(&default).filter(|(a, b)| a != b).count();
        assert_eq!(changed, 0, "m = {m}: {changed} cells change when dt is halved");
        let coarse = codes(m, DEFAULT_DT * 2.0);
        coarse_changes += coarse.iter().zip(&default).filter(|(a, b)| a != b).count();
        eprintln!("m = {m}: confined {:.3}", default.iter().filter(|&&c| c == 0).count() as f64 / 4096.0);
    }
    eprintln!("cells that change from dt = {} to {DEFAULT_DT}: {coarse_changes}", DEFAULT_DT * 2.0);
    assert!(coarse_changes > 0, "a larger step would do: revisit DEFAULT_DT");
}
