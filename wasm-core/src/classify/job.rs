//! A tile in progress, run in chunks of a step budget so that a worker can drop it between two
//! chunks: its cells in order or by refinement level, the noise-free inertial ones through the
//! batched kernels, the others one at a time.

use super::cell::classify_unchecked;
use super::refine::Refinement;
use super::{early, kernel, ClassifySettings, Grid, Tile, TileRect};
use crate::models::Inertial;
use crate::params::{FieldError, ModelKind, Params};

/// A tile in progress: the caller runs it in chunks and can drop it between chunks.
pub struct TileJob {
    p: Params,
    grid: Grid,
    rect: TileRect,
    settings: ClassifySettings,
    /// the early-stopping certificates, worked out once per tile (they need the limit cycles)
    certificates: early::Certificates,
    /// the cells of the current level (refinement), or None: every cell in order
    order: Option<(Refinement, Vec<u32>)>,
    /// the next position in the order
    next: usize,
    finished: usize,
    /// cells given a code from their neighbours without being integrated (refinement)
    pub filled: usize,
    pub tile: Tile,
}

impl TileJob {
    /// The cell centres of the tile: φ_int of each column and R_int of each row.
    pub fn centres(&self) -> (Vec<f64>, Vec<f64>) {
        self.rect.centres(&self.grid)
    }

    pub fn new(p: &Params, grid: &Grid, rect: &TileRect, settings: &ClassifySettings) -> Result<Self, FieldError> {
        p.validate()?;
        grid.validate()?;
        rect.validate(grid)?;
        settings.validate_for(p)?;
        let n = rect.len();
        let order = (settings.refine > 1).then(|| {
            let mut r = Refinement::new(rect, settings.refine);
            let first = r.first_level();
            (r, first)
        });
        Ok(TileJob {
            p: *p,
            grid: *grid,
            rect: *rect,
            settings: *settings,
            certificates: early::Certificates::new(p, settings.cutoff, settings.t_end, settings.early),
            order,
            next: 0,
            finished: 0,
            filled: 0,
            tile: Tile { codes: vec![0; n], values: vec![0.0; n], steps: 0 },
        })
    }

    pub fn cells_done(&self) -> usize {
        self.finished
    }

    pub fn is_done(&self) -> bool {
        self.finished >= self.rect.len()
    }

    /// Compute cells until at least `step_budget` integration steps are spent or the tile is
    /// complete; every cell started is finished. Returns true when the tile is complete.
    pub fn run(&mut self, step_budget: u64) -> bool {
        let start = self.tile.steps;
        loop {
            let level_len = self.order.as_ref().map_or(self.rect.len(), |(_, l)| l.len());
            if self.next < level_len {
                let spent = self.tile.steps - start;
                if spent >= step_budget {
                    break;
                }
                self.run_level(step_budget - spent);
                continue;
            }
            // this level is complete: the next one, if refining
            let Some((refinement, list)) = self.order.as_mut() else {
                break;
            };
            let mut filled = 0;
            match refinement.next_level(&mut self.tile.codes, &mut self.tile.values, &mut filled) {
                Some(l) => {
                    *list = l;
                    self.next = 0;
                    self.filled += filled;
                    self.finished += filled;
                }
                None => break,
            }
        }
        self.is_done()
    }

    /// Cells of the current level, from `next` on, until about `step_budget` steps are spent.
    fn run_level(&mut self, step_budget: u64) {
        let list: Option<&[u32]> = self.order.as_ref().map(|(_, l)| l.as_slice());
        let level_len = list.map_or(self.rect.len(), |l| l.len());
        let cell = |i: usize| list.map_or(i, |l| l[i] as usize);
        let batched = self.settings.model == ModelKind::Inertial && !self.p.has_noise();
        let (grid, rect) = (self.grid, self.rect);
        let position = |k: usize| (rect.col0 + k as u32 % rect.cols, rect.row0 + k as u32 / rect.cols);
        if batched {
            let sys = Inertial::new(self.p);
            let mut next = self.next;
            let tile = &mut self.tile;
            let mut finished = 0usize;
            kernel::run_cells(
                &self.p,
                &self.settings,
                &self.certificates,
                || {
                    let i = next;
                    next += 1;
                    (i < level_len).then(|| cell(i))
                },
                |k| {
                    let (col, row) = position(k);
                    sys.initial_state(&grid.initial(col, row))
                },
                |steps| steps < step_budget,
                |k, r| {
                    tile.codes[k] = r.outcome as u8;
                    tile.values[k] = r.value;
                    tile.steps += r.steps;
                    finished += 1;
                },
            );
            self.next = next.min(level_len);
            self.finished += finished;
        } else {
            let start = self.tile.steps;
            while self.next < level_len && self.tile.steps - start < step_budget {
                let k = cell(self.next);
                let (col, row) = position(k);
                let stream = row as u64 * self.grid.nx as u64 + col as u64;
                let c = classify_unchecked(&self.p, &self.grid.initial(col, row), &self.settings, stream);
                self.tile.codes[k] = c.outcome as u8;
                self.tile.values[k] = c.value;
                self.tile.steps += c.steps;
                self.next += 1;
                self.finished += 1;
            }
        }
    }
}

/// A whole tile at once.
pub fn compute_tile(p: &Params, grid: &Grid, rect: &TileRect, settings: &ClassifySettings) -> Result<Tile, FieldError> {
    let mut job = TileJob::new(p, grid, rect, settings)?;
    job.run(u64::MAX);
    Ok(job.tile)
}
