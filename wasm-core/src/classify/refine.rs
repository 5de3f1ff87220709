//! Boundary-only refinement (opt-in, approximate): a tile computes a coarse lattice of its cells
//! first, every `stride`-th column and row plus the tile's last column and row, then halves the
//! spacing level by level. A cell of a finer level is integrated unless the coarser lattice
//! points around it all agree: the corners of its block and of the eight blocks around it (a
//! ring, so a wall just outside the block still makes it integrate). Where they agree it takes
//! their code without being integrated, and its value is NaN ("not computed").
//!
//! This can miss an island smaller than a block that touches none of its corners — the issue's
//! warning (naive refinement misclassified up to 46 of 16,384 cells at m = 0.05) — so it is off
//! by default, the UI labels it approximate, and `tests/refinement.rs` reports how many cells it
//! changes against brute force. A tile's edges are always on the lattice, so a domain wall that
//! crosses a tile boundary is found on both sides of it.

use super::{Outcome, TileRect};
use crate::params::FieldError;

/// The strides allowed (powers of two: each level halves the spacing).
pub const STRIDES: [u32; 5] = [1, 2, 4, 8, 16];

pub fn validate(stride: u32) -> Result<(), FieldError> {
    if STRIDES.contains(&stride) {
        Ok(())
    } else {
        Err(FieldError { field: "refine", value: stride.to_string(), allowed: "one of 1 (off), 2, 4, 8, 16".into() })
    }
}

/// Is local coordinate x (of n) on the lattice of spacing h?
fn on_lattice(x: u32, h: u32, n: u32) -> bool {
    x.is_multiple_of(h) || x == n - 1
}

/// The lattice points of spacing 2h that bracket x: (lo, hi), equal when x is on that lattice.
fn bracket(x: u32, h2: u32, n: u32) -> (u32, u32) {
    if on_lattice(x, h2, n) {
        (x, x)
    } else {
        let lo = x / h2 * h2;
        (lo, (lo + h2).min(n - 1))
    }
}

/// The neighbouring lattice points of x (on the lattice of spacing h2) inside 0..n.
fn prev_on(x: u32, h2: u32) -> Option<u32> {
    if x == 0 {
        None
    } else if !x.is_multiple_of(h2) {
        Some(x / h2 * h2) // x is the closing point n - 1
    } else {
        Some(x - h2)
    }
}

fn next_on(x: u32, h2: u32, n: u32) -> Option<u32> {
    (x < n - 1).then(|| (x + h2).min(n - 1))
}

/// The lattice coordinates a cell at x consults: its bracket and one more on each side.
fn consulted(x: u32, h2: u32, n: u32) -> impl Iterator<Item = u32> {
    let (lo, hi) = bracket(x, h2, n);
    [prev_on(lo, h2), Some(lo), Some(hi), next_on(hi, h2, n)].into_iter().flatten()
}

/// The levels of one tile: which cells to integrate next, and which to fill from their corners.
pub struct Refinement {
    cols: u32,
    rows: u32,
    /// the spacing of the level being computed
    h: u32,
    /// cells integrated or filled so far
    known: Vec<bool>,
}

impl Refinement {
    pub fn new(rect: &TileRect, stride: u32) -> Self {
        Refinement { cols: rect.cols, rows: rect.rows, h: stride.max(1), known: vec![false; rect.len()] }
    }

    /// The cells of the first (coarsest) level, row-major.
    pub fn first_level(&mut self) -> Vec<u32> {
        let (h, cols, rows) = (self.h, self.cols, self.rows);
        let cells: Vec<u32> = (0..rows)
            .filter(|&r| on_lattice(r, h, rows))
            .flat_map(|r| (0..cols).filter(move |&c| on_lattice(c, h, cols)).map(move |c| r * cols + c))
            .collect();
        for &k in &cells {
            self.known[k as usize] = true;
        }
        cells
    }

    /// Once a level's cells are all computed: fill the cells of the next level whose block
    /// corners agree (code written, value NaN) and return the ones to integrate, row-major.
    /// Returns None when the finest level is done. `filled` counts the cells filled.
    pub fn next_level(&mut self, codes: &mut [u8], values: &mut [f64], filled: &mut usize) -> Option<Vec<u32>> {
        if self.h <= 1 {
            return None;
        }
        let h2 = self.h;
        let h = self.h / 2;
        self.h = h;
        let (cols, rows) = (self.cols, self.rows);
        let mut todo = Vec::new();
        for r in (0..rows).filter(|&r| on_lattice(r, h, rows)) {
            for c in (0..cols).filter(|&c| on_lattice(c, h, cols)) {
                let k = (r * cols + c) as usize;
                if self.known[k] {
                    continue;
                }
                // the corners of its block and of the eight blocks around it (within the tile)
                let first = codes[(bracket(r, h2, rows).0 * cols + bracket(c, h2, cols).0) as usize];
                let agree = first != Outcome::Failed as u8
                    && consulted(r, h2, rows)
                        .all(|rr| consulted(c, h2, cols).all(|cc| codes[(rr * cols + cc) as usize] == first));
                if agree {
                    codes[k] = first;
                    values[k] = f64::NAN;
                    *filled += 1;
                } else {
                    todo.push(k as u32);
                }
                self.known[k] = true;
            }
        }
        Some(todo)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_cell_is_visited_once() {
        for (cols, rows, stride) in [(32, 32, 8), (16, 16, 16), (7, 5, 4), (1, 1, 2), (33, 2, 16)] {
            let rect = TileRect { col0: 0, row0: 0, cols, rows };
            let mut r = Refinement::new(&rect, stride);
            let n = rect.len();
            let mut codes = vec![0u8; n];
            let mut values = vec![0.0; n];
            let mut seen = vec![0u32; n];
            let mut level = r.first_level();
            let mut filled = 0;
            loop {
                for &k in &level {
                    seen[k as usize] += 1;
                    // failed cells never vouch for their neighbours: every cell is integrated
                    codes[k as usize] = Outcome::Failed as u8;
                }
                match r.next_level(&mut codes, &mut values, &mut filled) {
                    Some(l) => level = l,
                    None => break,
                }
            }
            assert_eq!(filled, 0);
            assert!(seen.iter().all(|&s| s == 1), "{cols}x{rows}/{stride}: {seen:?}");
        }
    }

    #[test]
    fn a_level_integrates_exactly_the_cells_whose_neighbourhood_holds_two_codes() {
        // two half-planes, split by a diagonal: a cell whose consulted lattice points (its block
        // and the blocks around it) all lie on one side lies on that side too, so each level
        // fills those and integrates the rest; every cell ends with its half-plane's code
        let (cols, rows) = (32u32, 24u32);
        let side = |r: u32, c: u32| (r + 2 * c >= 40) as u8;
        let rect = TileRect { col0: 0, row0: 0, cols, rows };
        let mut refinement = Refinement::new(&rect, 8);
        let n = rect.len();
        let (mut codes, mut values) = (vec![0u8; n], vec![0.0; n]);
        let mut known = vec![false; n];
        let mut level = refinement.first_level();
        let mut h2 = 8;
        let mut filled = 0;
        loop {
            for &k in &level {
                let (r, c) = (k / cols, k % cols);
                codes[k as usize] = side(r, c);
                values[k as usize] = 1.0;
                known[k as usize] = true;
            }
            let Some(next) = refinement.next_level(&mut codes, &mut values, &mut filled) else { break };
            let h = h2 / 2;
            let mut expected = Vec::new();
            for r in (0..rows).filter(|&r| on_lattice(r, h, rows)) {
                for c in (0..cols).filter(|&c| on_lattice(c, h, cols)) {
                    let k = (r * cols + c) as usize;
                    if known[k] {
                        continue;
                    }
                    let first = side(consulted(r, h2, rows).next().unwrap(), consulted(c, h2, cols).next().unwrap());
                    let two = consulted(r, h2, rows).any(|rr| consulted(c, h2, cols).any(|cc| side(rr, cc) != first));
                    if two {
                        expected.push(k as u32);
                    } else {
                        known[k] = true;
                    }
                }
            }
            assert_eq!(next, expected, "the level of spacing {h}");
            level = next;
            h2 = h;
        }
        assert!(known.iter().all(|&k| k));
        for k in 0..n as u32 {
            assert_eq!(codes[k as usize], side(k / cols, k % cols), "cell {k}");
        }
        let integrated = values.iter().filter(|v| **v == 1.0).count();
        assert_eq!(integrated + filled, n);
        assert!(filled > n / 2 && integrated > 100, "{integrated} integrated, {filled} filled");
    }

    #[test]
    fn a_uniform_tile_integrates_only_its_lattice() {
        let rect = TileRect { col0: 0, row0: 0, cols: 32, rows: 32 };
        let mut r = Refinement::new(&rect, 8);
        let mut codes = vec![0u8; 1024];
        let mut values = vec![0.0; 1024];
        let first = r.first_level();
        // columns and rows 0, 8, 16, 24, 31
        assert_eq!(first.len(), 25);
        assert_eq!(consulted(31, 8, 32).collect::<Vec<_>>(), [24, 31, 31]);
        assert_eq!(consulted(29, 8, 32).collect::<Vec<_>>(), [16, 24, 31]);
        assert_eq!(consulted(3, 8, 32).collect::<Vec<_>>(), [0, 8, 16]);
        let mut filled = 0;
        let mut integrated = first.len();
        while let Some(l) = r.next_level(&mut codes, &mut values, &mut filled) {
            integrated += l.len();
        }
        assert_eq!((integrated, filled), (25, 1024 - 25));
        assert_eq!(values.iter().filter(|v| v.is_nan()).count(), 1024 - 25);
    }
}
