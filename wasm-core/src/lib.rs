//! Physics core of Rototaxis Explorer: the self-propelled dumbbell under global rotation of
//! Zheng & Löwen, "Rototaxis: localization of active motion under rotation",
//! Phys. Rev. Research 2, 023079 (2020). Plain Rust; the WASM binding lives in `wasm.rs`.

pub mod integrate;
pub mod models;
pub mod params;
pub mod physical;
pub mod rng;
pub mod schema;
pub mod step_limit;
pub mod system;
pub mod trajectory;

pub use params::{InitVelocity, Initial, ModelKind, Params};
pub use schema::FieldError;

/// The theory panel's answer: the overdamped quantities and every circle with its stability.
#[derive(Debug, Clone, serde::Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Analysis {
    pub overdamped: overdamped::Summary,
    pub circles: Vec<limit_cycles::Stability>,
    pub engine: String,
}

impl Analysis {
    pub fn new(p: &Params, ic: &Initial) -> Result<Self, FieldError> {
        Ok(Analysis {
            overdamped: overdamped::summary(p, ic)?,
            circles: limit_cycles::stability(p)?,
            engine: ENGINE_VERSION.to_string(),
        })
    }
}

/// The engine version carried by exported data.
pub const ENGINE_VERSION: &str = env!("CARGO_PKG_VERSION");

pub mod catalog;
pub mod classify;
pub mod ensemble;
pub mod fit;
pub mod limit_cycles;
pub mod overdamped;
pub mod planes;

#[cfg(target_arch = "wasm32")]
mod wasm;
