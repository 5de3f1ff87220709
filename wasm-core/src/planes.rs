//! Parameter planes: over (m, γ_R), or (m, γ), which circular limit cycles exist and
//! which are stable (eq. 23), and the fraction of a grid of initial conditions (the Fig. 4 box)
//! that stays confined. The parameter plane beside the initial-condition plane, as the
//! Mandelbrot set beside its Julia sets.

use crate::classify::{compute_tile, ClassifySettings, Grid, Outcome, TileRect};
use crate::limit_cycles::{self, circles, eigenvalues, lambda_star, linear_matrix, Branch};
use crate::params::{FieldError, Params};
use crate::schema::planes as ranges;
use serde::{Deserialize, Serialize};

/// The stability code's bits: which circles are stable (Re λ* < 0 of eq. 23), and whether B±
/// exist (R* = √(v0/κ0) with the two roots ω0 of eq. 22).
pub const A_STABLE: u8 = 1;
pub const B_MINUS_STABLE: u8 = 2;
pub const B_PLUS_STABLE: u8 = 4;
pub const B_EXIST: u8 = 8;
/// A stable B− or B+ is born (or dies) within the point's interval of m, half the spacing either
/// side: a window of stability narrower than the plane's spacing is marked, not lost between two
/// points (its edges from `limit_cycles::b_pair_edges`, exact).
pub const STABLE_BIRTH: u8 = 16;

/// The parameter on the plane's vertical axis.
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PlaneY {
    GammaR,
    Gamma,
}

/// A plane: `nx` masses from `m_min` to `m_max` and `ny` values of γ_R (or γ) from `y_min` to
/// `y_max`, both ends included; row 0 the smallest. With `v0_follows_gamma` (paper units) a
/// point of the (m, γ) plane swims at v0 = 1/γ.
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlaneAxes {
    pub m_min: f64,
    pub m_max: f64,
    pub nx: u32,
    pub y: PlaneY,
    pub y_min: f64,
    pub y_max: f64,
    pub ny: u32,
    pub v0_follows_gamma: bool,
}

impl PlaneAxes {
    pub fn validate(&self) -> Result<(), FieldError> {
        ranges::M_MIN.check(self.m_min)?;
        ranges::M_MAX.check_above(self.m_max, self.m_min)?;
        ranges::Y_MIN.check(self.y_min)?;
        ranges::Y_MAX.check_above(self.y_max, self.y_min)?;
        ranges::NX.check(self.nx.into())?;
        ranges::NY.check(self.ny.into())
    }

    fn spaced(lo: f64, hi: f64, n: u32, i: u32) -> f64 {
        if n == 1 {
            lo
        } else {
            lo + (hi - lo) * i as f64 / (n - 1) as f64
        }
    }

    /// The mass of column i.
    pub fn m(&self, i: u32) -> f64 {
        Self::spaced(self.m_min, self.m_max, self.nx, i)
    }

    /// γ_R (or γ) of row j.
    pub fn y_value(&self, j: u32) -> f64 {
        Self::spaced(self.y_min, self.y_max, self.ny, j)
    }

    /// The masses of a block's columns and the γ_R (or γ) of its rows.
    pub fn block_values(&self, rect: &TileRect) -> (Vec<f64>, Vec<f64>) {
        (
            (rect.col0..rect.col0 + rect.cols).map(|i| self.m(i)).collect(),
            (rect.row0..rect.row0 + rect.rows).map(|j| self.y_value(j)).collect(),
        )
    }

    /// The parameters of point (i, j): `base` with its m and γ_R (or γ, and v0 with it).
    pub fn params(&self, base: &Params, i: u32, j: u32) -> Params {
        let (m, y) = (self.m(i), self.y_value(j));
        match self.y {
            PlaneY::GammaR => Params { m, gamma_r: y, ..*base },
            PlaneY::Gamma => Params { m, gamma: y, v0: if self.v0_follows_gamma { 1.0 / y } else { base.v0 }, ..*base },
        }
    }
}

/// The stability code of one parameter set: A_STABLE | B_MINUS_STABLE | B_PLUS_STABLE | B_EXIST.
/// A circle whose eigenvalues cannot be computed counts as not stable.
pub fn stability_code(p: &Params) -> u8 {
    let mut code = 0;
    for c in circles(p) {
        let stable = eigenvalues(&linear_matrix(p, &c)).and_then(|e| lambda_star(&e)).is_some_and(|l| l.re < 0.0);
        code |= match c.branch {
            Branch::A if stable => A_STABLE,
            Branch::BMinus => B_EXIST | if stable { B_MINUS_STABLE } else { 0 },
            Branch::BPlus => B_EXIST | if stable { B_PLUS_STABLE } else { 0 },
            _ => 0,
        };
    }
    code
}

/// `STABLE_BIRTH` when a stable B± member is born or dies within (m − Δ/2, m + Δ/2] at the
/// parameters of `p` (m = p.m, Δ the spacing of the masses), else 0.
pub fn stable_birth_bit(p: &Params, spacing: f64) -> u8 {
    let Some((dies, born)) = limit_cycles::b_pair_edges(p) else { return 0 };
    let within = |x: f64| x > p.m - 0.5 * spacing && x <= p.m + 0.5 * spacing;
    let stable = |m: f64| {
        [Branch::BMinus, Branch::BPlus].iter().any(|&b| limit_cycles::re_lambda_star(p, b, m).is_some_and(|r| r < 0.0))
    };
    let marked = (within(born) && stable(born * (1.0 + 1e-9))) || (within(dies) && stable(dies * (1.0 - 1e-9)));
    if marked {
        STABLE_BIRTH
    } else {
        0
    }
}

/// The stability codes of a block of the plane, row-major within it, with `STABLE_BIRTH` where a
/// stable window is born within a point's interval of m.
pub fn stability_tile(base: &Params, axes: &PlaneAxes, rect: &TileRect) -> Result<Vec<u8>, FieldError> {
    base.validate()?;
    axes.validate()?;
    check_rect(axes, rect)?;
    let spacing = if axes.nx > 1 { (axes.m_max - axes.m_min) / (axes.nx - 1) as f64 } else { 0.0 };
    Ok(points(rect)
        .map(|(i, j)| {
            let p = axes.params(base, i, j);
            stability_code(&p) | stable_birth_bit(&p, spacing)
        })
        .collect())
}

/// The confined fraction of one parameter set: the fraction of the cells of `grid` (its
/// initial conditions) that are confined at T, as `rototaxis phase-diagram` reports it.
/// Also the integration steps spent.
pub fn confined_fraction(p: &Params, grid: &Grid, settings: &ClassifySettings) -> Result<(f64, u64), FieldError> {
    let all = TileRect { col0: 0, row0: 0, cols: grid.nx, rows: grid.ny };
    let tile = compute_tile(p, grid, &all, settings)?;
    let confined = tile.codes.iter().filter(|&&c| c == Outcome::Confined as u8).count();
    Ok((confined as f64 / tile.codes.len() as f64, tile.steps))
}

/// The points (column, row) of a block of the plane, row-major.
pub fn points(rect: &TileRect) -> impl Iterator<Item = (u32, u32)> + '_ {
    (rect.row0..rect.row0 + rect.rows).flat_map(move |j| (rect.col0..rect.col0 + rect.cols).map(move |i| (i, j)))
}

fn check_rect(axes: &PlaneAxes, rect: &TileRect) -> Result<(), FieldError> {
    let grid = Grid { nx: axes.nx, ny: axes.ny, ..Grid::default() };
    rect.validate(&grid)
}

/// A block of a confinement plane in progress, a point at a time (each point is a whole map of
/// initial conditions): the caller runs it in chunks and can drop it between them.
pub struct FractionJob {
    base: Params,
    axes: PlaneAxes,
    rect: TileRect,
    grid: Grid,
    settings: ClassifySettings,
    next: usize,
    pub fractions: Vec<f64>,
    pub steps: u64,
}

impl FractionJob {
    pub fn new(
        base: &Params,
        axes: &PlaneAxes,
        rect: &TileRect,
        grid: &Grid,
        settings: &ClassifySettings,
    ) -> Result<Self, FieldError> {
        base.validate()?;
        axes.validate()?;
        check_rect(axes, rect)?;
        grid.validate()?;
        settings.validate()?;
        // every point must be a valid parameter set: the corners bound each axis
        for (i, j) in [(0, 0), (axes.nx - 1, axes.ny - 1)] {
            axes.params(base, i, j).validate()?;
        }
        Ok(FractionJob {
            base: *base,
            axes: *axes,
            rect: *rect,
            grid: *grid,
            settings: *settings,
            next: 0,
            fractions: vec![f64::NAN; rect.len()],
            steps: 0,
        })
    }

    pub fn is_done(&self) -> bool {
        self.next >= self.rect.len()
    }

    /// Compute points until at least `step_budget` steps are spent; true when the block is done.
    pub fn run(&mut self, step_budget: u64) -> bool {
        let start = self.steps;
        while !self.is_done() && self.steps - start < step_budget {
            let k = self.next as u32;
            let (i, j) = (self.rect.col0 + k % self.rect.cols, self.rect.row0 + k / self.rect.cols);
            let p = self.axes.params(&self.base, i, j);
            let (fraction, steps) = confined_fraction(&p, &self.grid, &self.settings).expect("validated in new");
            self.fractions[self.next] = fraction;
            self.steps += steps;
            self.next += 1;
        }
        self.is_done()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_plane_spaces_both_axes_with_both_ends() {
        let a = PlaneAxes {
            m_min: 0.1,
            m_max: 0.5,
            nx: 5,
            y: PlaneY::GammaR,
            y_min: 0.2,
            y_max: 0.3,
            ny: 2,
            v0_follows_gamma: true,
        };
        assert_eq!((0..5).map(|i| a.m(i)).collect::<Vec<_>>(), vec![0.1, 0.2, 0.30000000000000004, 0.4, 0.5]);
        assert_eq!((a.y_value(0), a.y_value(1)), (0.2, 0.3));
        let g = PlaneAxes { y: PlaneY::Gamma, ..a };
        let p = g.params(&Params::default(), 0, 1);
        assert_eq!((p.gamma, p.v0), (0.3, 1.0 / 0.3));
        assert_eq!(
            PlaneAxes { v0_follows_gamma: false, ..g }.params(&Params::default(), 0, 1).v0,
            Params::default().v0
        );
    }

    #[test]
    fn bad_axes_name_their_field() {
        let a = PlaneAxes {
            m_min: 0.1,
            m_max: 0.5,
            nx: 5,
            y: PlaneY::GammaR,
            y_min: 0.2,
            y_max: 0.3,
            ny: 2,
            v0_follows_gamma: true,
        };
        assert_eq!(PlaneAxes { m_min: 0.0, ..a }.validate().unwrap_err().field, "m_min");
        assert_eq!(PlaneAxes { m_max: 0.05, ..a }.validate().unwrap_err().field, "m_max");
        assert_eq!(PlaneAxes { y_max: f64::NAN, ..a }.validate().unwrap_err().field, "y_max");
        assert_eq!(PlaneAxes { ny: 0, ..a }.validate().unwrap_err().field, "ny");
    }
}
