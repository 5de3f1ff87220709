//! Noisy phase diagrams: the probability that a cell stays confined, estimated from
//! realisations `r_from..r_to` of its noise. Realisation r of cell k draws from
//! `Rng::stream(seed + r·φ64, k)` (`realization_seed`), so a map refines by adding realisations:
//! the counts of `0..8` and `8..16` add up to those of `0..16`, bit for bit, in any tile layout.

use super::cell::classify_realization;
use super::{ClassifySettings, Grid, Outcome, TileRect};
use crate::params::{FieldError, Initial, Params};

/// Realisations per tile request at most: the counts fit the page's byte per cell.
pub const MAX_REALIZATIONS_PER_JOB: u32 = crate::schema::classify::REALIZATIONS_PER_JOB.max_u32();

/// The realisations of one cell from `r_from` to `r_to`: (confined at T, counted), where a
/// failed run (non-finite state) is not counted.
pub fn count_cell(
    p: &Params,
    ic: &Initial,
    settings: &ClassifySettings,
    cell: u64,
    r: std::ops::Range<u32>,
) -> (u32, u32, u64) {
    let (mut confined, mut counted, mut steps) = (0, 0, 0);
    for k in r {
        let c = classify_realization(p, ic, settings, cell, k, None);
        steps += c.steps;
        match c.outcome {
            Outcome::Confined => {
                confined += 1;
                counted += 1;
            }
            Outcome::Escaped => counted += 1,
            Outcome::Failed => {}
        }
    }
    (confined, counted, steps)
}

/// A tile of a probability map in progress, run in chunks like `TileJob`: per cell of the block
/// (row-major), the realisations confined and those counted.
pub struct RealizationJob {
    p: Params,
    grid: Grid,
    rect: TileRect,
    settings: ClassifySettings,
    r_from: u32,
    r_to: u32,
    /// the next (cell, realisation) to run, cell-major
    next_cell: usize,
    next_r: u32,
    pub confined: Vec<u32>,
    pub counted: Vec<u32>,
    pub steps: u64,
}

impl RealizationJob {
    pub fn new(
        p: &Params,
        grid: &Grid,
        rect: &TileRect,
        settings: &ClassifySettings,
        r_from: u32,
        r_to: u32,
    ) -> Result<Self, FieldError> {
        p.validate()?;
        grid.validate()?;
        rect.validate(grid)?;
        settings.validate()?;
        let per_job = crate::schema::classify::REALIZATIONS_PER_JOB;
        if r_to <= r_from || !per_job.contains((r_to - r_from).into()) {
            let allowed = format!("r_from < r_to, r_to − r_from {}", per_job.allowed());
            return Err(FieldError::new("realizations", format!("{r_from}..{r_to}"), allowed));
        }
        let n = rect.len();
        Ok(RealizationJob {
            p: *p,
            grid: *grid,
            rect: *rect,
            settings: *settings,
            r_from,
            r_to,
            next_cell: 0,
            next_r: r_from,
            confined: vec![0; n],
            counted: vec![0; n],
            steps: 0,
        })
    }

    /// The cell centres of the tile: φ_int of each column and R_int of each row.
    pub fn centres(&self) -> (Vec<f64>, Vec<f64>) {
        self.rect.centres(&self.grid)
    }

    pub fn is_done(&self) -> bool {
        self.next_cell >= self.rect.len()
    }

    /// Run realisations until at least `step_budget` steps are spent or the tile is complete;
    /// every realisation started is finished. True when the tile is complete.
    pub fn run(&mut self, step_budget: u64) -> bool {
        let start = self.steps;
        while !self.is_done() && self.steps - start < step_budget {
            let k = self.next_cell;
            let (col, row) = (self.rect.col0 + k as u32 % self.rect.cols, self.rect.row0 + k as u32 / self.rect.cols);
            let cell = row as u64 * self.grid.nx as u64 + col as u64;
            let r = self.next_r;
            let (confined, counted, steps) =
                count_cell(&self.p, &self.grid.initial(col, row), &self.settings, cell, r..r + 1);
            self.confined[k] += confined;
            self.counted[k] += counted;
            self.steps += steps;
            self.next_r += 1;
            if self.next_r == self.r_to {
                self.next_r = self.r_from;
                self.next_cell += 1;
            }
        }
        self.is_done()
    }
}

/// The confinement probability of every cell of a noisy map over realisations
/// `r_from..r_to` (`rototaxis phase-diagram --realizations K`): per cell, the
/// realisations confined at T and those that did not fail. Without noise every realisation is
/// the same run. Also the integration steps spent.
#[cfg(not(target_arch = "wasm32"))]
pub fn realizations(
    p: &Params,
    grid: &Grid,
    settings: &ClassifySettings,
    r_from: u32,
    r_to: u32,
    threads: usize,
) -> Result<(Vec<(u32, u32)>, u64), FieldError> {
    realizations_rows(p, grid, settings, 0..grid.ny, r_from, r_to, threads)
}

/// As `realizations`, for the rows `rows` of the grid only (a shard of a noisy map): each cell
/// is the same run, with the same seeds, as in the whole map, so the shards joined are its bits.
#[cfg(not(target_arch = "wasm32"))]
pub fn realizations_rows(
    p: &Params,
    grid: &Grid,
    settings: &ClassifySettings,
    rows: std::ops::Range<u32>,
    r_from: u32,
    r_to: u32,
    threads: usize,
) -> Result<(Vec<(u32, u32)>, u64), FieldError> {
    use rayon::prelude::*;
    p.validate()?;
    grid.validate()?;
    settings.validate_for(p)?;
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().map_err(|_| FieldError {
        field: "threads",
        value: threads.to_string(),
        allowed: "a thread count this machine can start".into(),
    })?;
    let cells: Vec<(u32, u32, u64)> = pool.install(|| {
        (rows.start.min(grid.ny) * grid.nx..rows.end.min(grid.ny) * grid.nx)
            .into_par_iter()
            .map(|k| count_cell(p, &grid.initial(k % grid.nx, k / grid.nx), settings, k as u64, r_from..r_to))
            .collect()
    });
    Ok((cells.iter().map(|&(c, n, _)| (c, n)).collect(), cells.iter().map(|c| c.2).sum()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::classify::realizations;

    fn noisy() -> (Params, Grid, ClassifySettings) {
        let p = Params { noise_t: 1e-3, noise_r: 1e-3, seed: 11, ..Params::default() };
        // not a whole turn in φ: a cell taken from the wrong column is another start
        let g = Grid { nx: 6, ny: 5, r_max: 8.0, phi_min: -2.0, phi_max: 2.5, ..Grid::default() };
        let s = ClassifySettings { t_end: 30.0, dt: Some(0.025), ..ClassifySettings::default() };
        (p, g, s)
    }

    #[test]
    fn tiles_in_chunks_count_what_the_whole_map_counts() {
        let (p, g, s) = noisy();
        let whole = realizations(&p, &g, &s, 0, 6, 1).unwrap().0;
        // two passes (0..2, 2..6) over two tiles, in chunks of a few steps, add up to the whole
        let mut sum = vec![(0u32, 0u32); (g.nx * g.ny) as usize];
        for (from, to) in [(0, 2), (2, 6)] {
            for rect in
                [TileRect { col0: 0, row0: 0, cols: 4, rows: 5 }, TileRect { col0: 4, row0: 0, cols: 2, rows: 5 }]
            {
                let mut job = RealizationJob::new(&p, &g, &rect, &s, from, to).unwrap();
                while !job.run(500) {}
                for k in 0..rect.len() {
                    let (col, row) = (rect.col0 + k as u32 % rect.cols, rect.row0 + k as u32 / rect.cols);
                    let i = (row * g.nx + col) as usize;
                    sum[i].0 += job.confined[k];
                    sum[i].1 += job.counted[k];
                }
            }
        }
        assert_eq!(sum, whole);
        // the noise makes a difference somewhere: not every cell is all or nothing
        assert!(whole.iter().any(|&(c, n)| c > 0 && c < n), "{whole:?}");
    }

    #[test]
    fn without_noise_every_realisation_is_the_deterministic_cell() {
        let (mut p, g, s) = noisy();
        p.noise_t = 0.0;
        p.noise_r = 0.0;
        let rect = TileRect { col0: 0, row0: 0, cols: 6, rows: 5 };
        let mut job = RealizationJob::new(&p, &g, &rect, &s, 0, 3).unwrap();
        job.run(u64::MAX);
        let tile = super::super::compute_tile(&p, &g, &rect, &s).unwrap();
        for k in 0..rect.len() {
            let confined = tile.codes[k] == Outcome::Confined as u8;
            assert_eq!((job.confined[k], job.counted[k]), (if confined { 3 } else { 0 }, 3), "cell {k}");
        }
    }

    #[test]
    fn a_range_of_no_or_too_many_realisations_names_the_field() {
        let (p, g, s) = noisy();
        let rect = TileRect { col0: 0, row0: 0, cols: 1, rows: 1 };
        for (a, b) in [(3, 3), (5, 2), (0, 256)] {
            let e = RealizationJob::new(&p, &g, &rect, &s, a, b).err().unwrap();
            assert_eq!(e.field, "realizations");
        }
        assert!(RealizationJob::new(&p, &g, &rect, &s, 0, 255).is_ok());
    }
}
