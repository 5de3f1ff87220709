//! The (φ_int, R_int) grid of a phase diagram, a block of it, and a computed block.

use crate::params::{FieldError, InitVelocity, Initial};
use crate::schema;
use serde::{Deserialize, Serialize};

/// The (φ_int, R_int) grid of a phase diagram: nx columns in φ, ny rows in R, cell centres.
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Grid {
    pub nx: u32,
    pub ny: u32,
    pub phi_min: f64,
    pub phi_max: f64,
    pub r_min: f64,
    pub r_max: f64,
    /// θ_int of every cell (the paper: 0)
    pub theta0: f64,
    pub init_velocity: InitVelocity,
}

impl Default for Grid {
    fn default() -> Self {
        Grid {
            nx: 128,
            ny: 128,
            phi_min: -std::f64::consts::PI,
            phi_max: std::f64::consts::PI,
            r_min: 0.0,
            r_max: 10.0,
            theta0: 0.0,
            init_velocity: InitVelocity::Rest,
        }
    }
}

/// Largest grid side.
pub const GRID_MAX: u32 = schema::grid::NX.max_u32();

impl Grid {
    pub fn validate(&self) -> Result<(), FieldError> {
        use schema::grid::{NX, NY, PHI_MAX, PHI_MIN, R_MAX_, R_MIN, THETA0};
        NX.check(self.nx.into())?;
        NY.check(self.ny.into())?;
        PHI_MIN.check(self.phi_min)?;
        PHI_MAX.check(self.phi_max)?;
        if !(self.phi_max > self.phi_min) {
            return Err(FieldError::number("phi_max", self.phi_max, PHI_MAX.allowed()));
        }
        R_MIN.check(self.r_min)?;
        R_MAX_.check(self.r_max)?;
        if !(self.r_max > self.r_min) {
            return Err(FieldError::number("r_max", self.r_max, R_MAX_.allowed()));
        }
        THETA0.check(self.theta0)
    }

    /// φ_int at the centre of column j: φ_j = φ_min + (j + ½)Δφ.
    pub fn phi(&self, col: u32) -> f64 {
        self.phi_min + (col as f64 + 0.5) * (self.phi_max - self.phi_min) / self.nx as f64
    }

    /// R_int at the centre of row i: R_i = R_min + (i + ½)ΔR (row 0 = smallest R).
    pub fn r(&self, row: u32) -> f64 {
        self.r_min + (row as f64 + 0.5) * (self.r_max - self.r_min) / self.ny as f64
    }

    pub fn initial(&self, col: u32, row: u32) -> Initial {
        Initial { r0: self.r(row), theta0: self.theta0, phi0: self.phi(col), init_velocity: self.init_velocity }
    }
}

/// A rectangular block of the grid.
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct TileRect {
    pub col0: u32,
    pub row0: u32,
    pub cols: u32,
    pub rows: u32,
}

impl TileRect {
    pub fn whole(g: &Grid) -> Self {
        TileRect { col0: 0, row0: 0, cols: g.nx, rows: g.ny }
    }

    pub fn validate(&self, g: &Grid) -> Result<(), FieldError> {
        let bad = |field, value: u32| FieldError {
            field,
            value: value.to_string(),
            allowed: "a block inside the grid".into(),
        };
        if self.cols == 0 || self.col0 as u64 + self.cols as u64 > g.nx as u64 {
            return Err(bad("cols", self.cols));
        }
        if self.rows == 0 || self.row0 as u64 + self.rows as u64 > g.ny as u64 {
            return Err(bad("rows", self.rows));
        }
        Ok(())
    }

    pub fn len(&self) -> usize {
        self.cols as usize * self.rows as usize
    }

    /// The cell centres of the block in `grid`: φ_int of each column and R_int of each row.
    pub fn centres(&self, grid: &Grid) -> (Vec<f64>, Vec<f64>) {
        (
            (self.col0..self.col0 + self.cols).map(|c| grid.phi(c)).collect(),
            (self.row0..self.row0 + self.rows).map(|i| grid.r(i)).collect(),
        )
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// A computed tile, row-major within the block.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Tile {
    pub codes: Vec<u8>,
    pub values: Vec<f64>,
    pub steps: u64,
}
