//! The fate of one initial condition: confined, escaped or failed, and the map's colour for it.

use serde::{Deserialize, Serialize};

/// The fate of one initial condition.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[repr(u8)]
pub enum Outcome {
    /// R(T) ≤ cut-off: negative rototaxis (blue)
    Confined = 0,
    /// R crossed the cut-off before T: positive rototaxis (yellow)
    Escaped = 1,
    /// the state became non-finite
    Failed = 2,
}

impl Outcome {
    pub const ALL: [Outcome; 3] = [Outcome::Confined, Outcome::Escaped, Outcome::Failed];

    pub fn name(self) -> &'static str {
        match self {
            Outcome::Confined => "confined",
            Outcome::Escaped => "escaped",
            Outcome::Failed => "failed",
        }
    }

    /// The map colour (sRGB): the paper's blue and yellow, which stay apart under colour-vision
    /// deficiency (tested on the page's side), and red for a failure.
    pub fn colour(self) -> [u8; 3] {
        match self {
            Outcome::Confined => [33, 102, 172],
            Outcome::Escaped => [250, 210, 40],
            Outcome::Failed => [200, 30, 30],
        }
    }
}

/// The result for one cell.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CellResult {
    pub outcome: Outcome,
    /// escape time (escaped), R(T) (confined; for a cell stopped in a certified basin its
    /// circle's R0, within the basin's radius of R(T)) or the time of failure (failed)
    pub value: f64,
    /// the radius when the run stopped (finite or 0 when failed)
    pub r_final: f64,
    pub steps: u64,
}
