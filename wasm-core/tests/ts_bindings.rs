//! The wire types' TypeScript declarations, generated from the Rust types with ts-rs: the page
//! and the workers import them from web/src/shared/core-types.generated.ts. This test fails when
//! that committed file differs from what the types generate (`npm run gen` rewrites it).
#![cfg(feature = "ts")]

use rototaxis_core::classify::{ClassifySettings, EarlyStop, Grid, MapMethod, TileRect};
use rototaxis_core::ensemble::{EnsembleSettings, EnsembleStats, FirstPassage, Histogram};
use rototaxis_core::limit_cycles::{Branch, Circle, Eigen, Stability, Transition};
use rototaxis_core::overdamped::{LinearAccuracy, Summary};
use rototaxis_core::params::{InitVelocity, Initial, ModelKind, Params};
use rototaxis_core::planes::{PlaneAxes, PlaneY};
use rototaxis_core::step_limit::StepChoice;
use rototaxis_core::trajectory::{Method, TrajectorySettings};
use rototaxis_core::Analysis;
use ts_rs::{Config, TS};

const FILE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../web/src/shared/core-types.generated.ts");

fn generated() -> String {
    // u64 (the seed) is a JS number: seeds stay below 2^53 (the URL field says so)
    let cfg = Config::new().with_large_int("number");
    let decls = [
        Params::decl(&cfg),
        ModelKind::decl(&cfg),
        InitVelocity::decl(&cfg),
        Initial::decl(&cfg),
        ClassifySettings::decl(&cfg),
        EarlyStop::decl(&cfg),
        MapMethod::decl(&cfg),
        Grid::decl(&cfg),
        TileRect::decl(&cfg),
        Method::decl(&cfg),
        TrajectorySettings::decl(&cfg),
        Summary::decl(&cfg),
        LinearAccuracy::decl(&cfg),
        Branch::decl(&cfg),
        Circle::decl(&cfg),
        Eigen::decl(&cfg),
        Stability::decl(&cfg),
        Transition::decl(&cfg),
        Analysis::decl(&cfg),
        EnsembleSettings::decl(&cfg),
        EnsembleStats::decl(&cfg),
        Histogram::decl(&cfg),
        FirstPassage::decl(&cfg),
        PlaneAxes::decl(&cfg),
        PlaneY::decl(&cfg),
        StepChoice::decl(&cfg),
    ];
    let mut out = String::from(
        "// Generated from the Rust types by ts-rs (wasm-core/tests/ts_bindings.rs; `npm run gen`): do not edit.\n\
         // The types that cross the worker boundary as JSON, as the core reads and writes them.\n\n",
    );
    for d in decls {
        out += &format!("export {d}\n\n");
    }
    out.trim_end().to_string() + "\n"
}

#[test]
fn the_committed_typescript_declarations_match_the_rust_types() {
    let want = generated();
    if std::env::var_os("UPDATE_TS").is_some() {
        std::fs::write(FILE, &want).unwrap();
    }
    let have = std::fs::read_to_string(FILE).unwrap_or_default();
    assert!(have == want, "{FILE} is out of date: run `npm run gen`\n--- generated ---\n{want}");
}
