//! Confined or escaping (Fig. 4): a radial cut-off at time T, and phase-diagram tiles.
//!
//! A tile is a pure function of its inputs: fixed steps with cos φ and sin φ carried in the
//! state, no libm inside the loop, so the same inputs give the same bits natively and in WASM.
//!
//! The modules, from the outcome of one cell up to a tile:
//! - `outcome`, `settings`, `grid`: what a cell becomes, how a map classifies, the box of cells;
//! - `decide`: the rules that end a cell's run, shared by every path;
//! - `cell`: one cell at a time (every model, method and noise);
//! - `lanes`, `batch`, `adaptive`, `kernel`: the batched noise-free inertial kernels;
//! - `early`, `basin`, `approach`, `orbit`: the shortcuts; `refine`: the boundary refinement;
//! - `job`: a tile in chunks; `mosaic`, `realization`, `reference`: whole maps for the CLI.
//!
//! This file only declares and re-exports.

mod adaptive;
pub mod approach;
pub mod basin;
mod batch;
mod cell;
mod decide;
pub mod early;
mod grid;
mod job;
mod kernel;
mod lanes;
pub mod mosaic;
pub mod orbit;
mod outcome;
pub mod realization;
pub mod reference;
pub mod refine;
mod settings;

pub use crate::step_limit::Scheme as StepScheme;
pub(crate) use cell::MapModel;
pub use cell::{cell_step, classify};
pub use grid::{Grid, Tile, TileRect, GRID_MAX};
pub use job::{compute_tile, TileJob};
#[cfg(not(target_arch = "wasm32"))]
pub use kernel::BASELINE_ONLY;
pub use lanes::LANES;
pub use outcome::{CellResult, Outcome};
#[cfg(not(target_arch = "wasm32"))]
pub use realization::{realizations, realizations_rows};
pub use settings::{
    steps_of, ClassifySettings, EarlyStop, MapMethod, BRUTE_FORCE_DT, DEFAULT_DT, DEFAULT_RTOL, NOISY_DT,
};
