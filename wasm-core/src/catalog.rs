//! Everything the core accepts and reports, as one JSON document: the ranges of `crate::schema`,
//! the enumerated values, how the page's maps integrate, the outcomes with their colours and the
//! planes' stability bits. `rototaxis schema` prints it, the WASM `schema()` returns it, and
//! `npm run gen` writes it into web/src/shared/core-schema.generated.ts for the page.

use crate::schema::{IntRange, Range, GROUPS};
use serde_json::{json, Map, Value};

fn group(ranges: &[Range], ints: &[IntRange]) -> Value {
    let mut m = Map::new();
    for r in ranges {
        let mut entry = json!({ "min": r.min, "max": r.max, "open_min": r.open_min, "allowed": r.allowed() });
        if let Some(from) = r.min_from {
            entry["min_from"] = from.into();
        }
        m.insert(r.field.into(), entry);
    }
    for r in ints {
        // u64::MAX is not a JSON-safe number: the page's integers end at 2^53 − 1
        let max = r.max.min((1 << 53) - 1);
        m.insert(
            r.field.into(),
            json!({ "min": r.min, "max": max, "open_min": false, "integer": true, "allowed": r.allowed() }),
        );
    }
    Value::Object(m)
}

/// Every range and every enumerated value the core accepts, as JSON.
pub fn schema() -> Value {
    let mut out = Map::new();
    for (name, ranges, ints) in GROUPS {
        out.insert(name.into(), group(ranges, ints));
    }
    let settings = crate::classify::ClassifySettings::default();
    let rest = json!({
        "enums": {
            "model": ["inertial", "overdamped"],
            "method": ["rk4", "dopri5"],
            "init_velocity": ["rest", "fluid", "swim"],
            "refine": crate::classify::refine::STRIDES,
        },
        "grid_side_max": crate::schema::SIDE_MAX,
        // the page's tiles at full resolution: from `from` cells per side on, `tile` a side
        "map_tiles": crate::classify::mosaic::TILE_SIDES
            .iter()
            .map(|(from, tile)| json!({ "from": from, "tile": tile }))
            .collect::<Vec<_>>(),
        // how the page's maps integrate (classify::ClassifySettings::default): the step and the
        // method of the convergence study (docs/physics.md, "Accuracy of the maps")
        "map_integration": {
            "method": settings.method,
            "dt": crate::classify::DEFAULT_DT,
            "noisy_dt": crate::classify::NOISY_DT,
            "rtol": crate::classify::DEFAULT_RTOL,
            "brute_force_dt": crate::classify::BRUTE_FORCE_DT,
        },
        "outcomes": crate::classify::Outcome::ALL
            .iter()
            .map(|o| json!({ "code": *o as u8, "name": o.name(), "rgb": o.colour() }))
            .collect::<Vec<_>>(),
        // the stability code of a plane's point (planes::stability_code)
        "plane_bits": {
            "a_stable": crate::planes::A_STABLE,
            "b_minus_stable": crate::planes::B_MINUS_STABLE,
            "b_plus_stable": crate::planes::B_PLUS_STABLE,
            "b_exist": crate::planes::B_EXIST,
            "stable_birth": crate::planes::STABLE_BIRTH,
        },
    });
    if let Value::Object(rest) = rest {
        out.extend(rest);
    }
    Value::Object(out)
}
