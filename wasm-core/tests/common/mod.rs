//! What the map tests share: the maps every shortcut is compared on, and brute force itself.

use rototaxis_core::classify::{compute_tile, ClassifySettings, EarlyStop, Grid, Tile, TileRect};
use rototaxis_core::params::Params;

/// The six Fig. 4 panels (γ_R = 0.2) and the Fig. 5 parameters.
pub fn panels() -> Vec<(&'static str, Params)> {
    let mut v: Vec<(&str, Params)> = [0.08, 0.10, 0.15, 0.20, 0.25, 0.40]
        .iter()
        .map(|&m| ("Fig. 4", Params { m, gamma_r: 0.2, ..Params::default() }))
        .collect();
    v.push(("Fig. 5", Params { m: 0.15, gamma: 0.5, v0: 2.0, gamma_r: 0.25, ..Params::default() }));
    v
}

/// The whole grid at the maps' step, every cell integrated to T or the cut-off, no shortcut.
#[allow(dead_code)] // not every test file uses it
pub fn no_shortcuts(p: &Params, g: &Grid) -> Tile {
    let s = ClassifySettings { early: EarlyStop::OFF, ..ClassifySettings::default() };
    compute_tile(p, g, &TileRect::whole(g), &s).unwrap()
}
