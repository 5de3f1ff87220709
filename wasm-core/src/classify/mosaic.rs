//! A whole grid computed as a mosaic of tiles (the CLI's `phase-diagram`, the tests). The result
//! does not depend on the number of threads; with refinement it depends on the tiles (their edges
//! are always integrated), so it is cut as the page cuts it.

use super::{ClassifySettings, Grid, Tile, TileRect};
#[cfg(not(target_arch = "wasm32"))]
use {
    super::compute_tile,
    crate::params::{FieldError, Params},
};

/// The rectangles of `cols` × `rows` cells (the last ones smaller) that cover the grid, row-major.
pub fn tiles(g: &Grid, cols: u32, rows: u32) -> Vec<TileRect> {
    let (cols, rows) = (cols.max(1), rows.max(1));
    (0..g.ny)
        .step_by(rows as usize)
        .flat_map(|row0| {
            (0..g.nx).step_by(cols as usize).map(move |col0| TileRect {
                col0,
                row0,
                cols: cols.min(g.nx - col0),
                rows: rows.min(g.ny - row0),
            })
        })
        .collect()
}

/// An empty whole-grid result, to `place` tiles into.
pub fn empty(g: &Grid) -> Tile {
    let n = g.nx as usize * g.ny as usize;
    Tile { codes: vec![0; n], values: vec![0.0; n], steps: 0 }
}

/// Copy tile `t` of `rect` into the whole-grid result `all` (row-major, row 0 = smallest R).
pub fn place(all: &mut Tile, g: &Grid, rect: &TileRect, t: &Tile) {
    let (nx, cols) = (g.nx as usize, rect.cols as usize);
    for row in 0..rect.rows as usize {
        let at = (rect.row0 as usize + row) * nx + rect.col0 as usize;
        all.codes[at..at + cols].copy_from_slice(&t.codes[row * cols..(row + 1) * cols]);
        all.values[at..at + cols].copy_from_slice(&t.values[row * cols..(row + 1) * cols]);
    }
    all.steps += t.steps;
}

/// The side of the page's tiles at full resolution, by the map's side: (from this side on, this
/// tile). A refined map depends on its tiles, so the CLI's `--tile` defaults to the same
/// (`tile_side`); the page reads this table from `rototaxis schema`.
pub const TILE_SIDES: [(u32, u32); 2] = [(0, 16), (256, 32)];

/// The page's tile side for a map of `side` cells per side.
pub fn tile_side(side: u32) -> u32 {
    TILE_SIDES.iter().rev().find(|(from, _)| side >= *from).map_or(TILE_SIDES[0].1, |t| t.1)
}

/// The tiles the CLI cuts a grid into: bands of two rows for brute force and the exact
/// shortcuts, `side` × `side` squares with refinement (as the page does).
pub fn cli_tiles(g: &Grid, s: &ClassifySettings, side: u32) -> Vec<TileRect> {
    if s.refine > 1 {
        tiles(g, side, side)
    } else {
        tiles(g, g.nx, 2)
    }
}

/// Every tile of `rects` computed on `threads` threads and assembled into one grid.
#[cfg(not(target_arch = "wasm32"))]
pub fn mosaic(
    p: &Params,
    g: &Grid,
    s: &ClassifySettings,
    rects: &[TileRect],
    threads: usize,
) -> Result<Tile, FieldError> {
    use rayon::prelude::*;
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().map_err(|_| FieldError {
        field: "threads",
        value: threads.to_string(),
        allowed: "a thread count this machine can start".into(),
    })?;
    let done: Vec<Result<Tile, FieldError>> =
        pool.install(|| rects.par_iter().map(|r| compute_tile(p, g, r, s)).collect());
    let mut all = empty(g);
    for (t, r) in done.into_iter().zip(rects) {
        place(&mut all, g, r, &t?);
    }
    Ok(all)
}
