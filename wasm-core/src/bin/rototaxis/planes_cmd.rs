//! `rototaxis stability-map`, `fraction-map` and `merge`: the parameter planes, and
//! the shards of a sweep run as array jobs joined into the JSON of one run, bit for bit.

use crate::args::{Flags, UsageError};
use crate::contract;
use rototaxis_core::classify::{ClassifySettings, Grid};
use rototaxis_core::params::{ModelKind, Params};
use rototaxis_core::planes::{self, PlaneAxes, PlaneY};
use rototaxis_core::schema;
use serde_json::{json, Value};

/// `--shard K/N`: this run computes part K (from 1) of N; None: the whole.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shard {
    pub index: u64,
    pub count: u64,
}

impl Shard {
    pub fn parse(f: &Flags) -> Result<Option<Shard>, UsageError> {
        let Some(v) = f.string("shard") else { return Ok(None) };
        let bad = || UsageError(format!("--shard: '{v}' is not allowed: K/N with 1 ≤ K ≤ N ≤ 100000"));
        let (k, n) = v.split_once('/').ok_or_else(bad)?;
        let (index, count) = (k.trim().parse::<u64>().map_err(|_| bad())?, n.trim().parse::<u64>().map_err(|_| bad())?);
        if index == 0 || index > count || count > 100_000 {
            return Err(bad());
        }
        Ok(Some(Shard { index, count }))
    }

    /// The items [from, to) of `total` this shard computes: contiguous, in order, every item in
    /// exactly one shard.
    pub fn range(self, total: usize) -> (usize, usize) {
        let part = |k: u64| (total as u128 * k as u128 / self.count as u128) as usize;
        (part(self.index - 1), part(self.index))
    }

    pub fn json(self, from: usize, to: usize, total: usize) -> Value {
        json!({ "index": self.index, "count": self.count, "from": from, "to": to, "total": total })
    }
}

/// The values of one axis: `--NAME-list a,b,…`, or `--NAME-min A --NAME-max B` with `count`
/// values evenly spaced, both ends included (as the page's plane: PlaneAxes).
pub fn axis(f: &Flags, name: &str, count_flag: &str, default: (f64, f64)) -> Result<Vec<f64>, UsageError> {
    if let Some(list) = f.string(&format!("{name}-list")) {
        let values: Result<Vec<f64>, _> = list.split(',').map(|v| v.trim().parse::<f64>()).collect();
        return match values {
            Ok(v) if schema::planes::NX.contains(v.len() as u64) && v.iter().all(|x| x.is_finite() && *x > 0.0) => {
                Ok(v)
            }
            _ => Err(UsageError(format!(
                "--{name}-list: '{list}' is not allowed: {} positive numbers, comma-separated",
                schema::planes::NX.max
            ))),
        };
    }
    let lo = f.f64(&format!("{name}-min"), default.0)?;
    let hi = f.f64(&format!("{name}-max"), default.1)?;
    let n = f.uint(count_flag, 32, schema::planes::NX)? as u32;
    let a = PlaneAxes {
        m_min: lo,
        m_max: hi,
        nx: n,
        y: PlaneY::GammaR,
        y_min: 1.0,
        y_max: 1.0,
        ny: 1,
        v0_follows_gamma: false,
    };
    a.validate().map_err(|e| {
        UsageError(format!(
            "--{name}-{}: {} is not allowed: {}",
            if e.field == "m_min" { "min" } else { "max" },
            e.value,
            e.allowed
        ))
    })?;
    Ok((0..n).map(|i| a.m(i)).collect())
}

/// The plane's vertical parameter: γ_R (`--gr-…`) unless `--g-min`, `--g-max` or `--g-list` is
/// given, then γ (with v0 = 1/γ in paper units, unless --v0 is given).
fn vertical(f: &Flags) -> Result<(PlaneY, Vec<f64>), UsageError> {
    let gamma = ["g-min", "g-max", "g-list"].iter().any(|k| f.has(k));
    if gamma {
        Ok((PlaneY::Gamma, axis(f, "g", "ny", (0.1, 1.0))?))
    } else {
        Ok((PlaneY::GammaR, axis(f, "gr", "ny", (0.05, 1.0))?))
    }
}

fn point(base: &Params, y: PlaneY, v0_follows: bool, m: f64, v: f64) -> Params {
    match y {
        PlaneY::GammaR => Params { m, gamma_r: v, ..*base },
        PlaneY::Gamma => Params { m, gamma: v, v0: if v0_follows { 1.0 / v } else { base.v0 }, ..*base },
    }
}

/// The parameters a plane scans: m and its vertical one (and v0 where it follows γ).
fn swept(y: PlaneY, v0_follows: bool) -> Vec<&'static str> {
    let mut keys = vec!["m", y_key(y)];
    if y == PlaneY::Gamma && v0_follows {
        keys.push("v0");
    }
    keys
}

fn y_key(y: PlaneY) -> &'static str {
    match y {
        PlaneY::GammaR => "gamma_r",
        PlaneY::Gamma => "gamma",
    }
}

pub fn cmd_stability_map(f: &Flags) -> Result<Value, UsageError> {
    let base = f.params()?;
    let v0_follows = !f.has("v0");
    let ms = axis(f, "m", "nx", (0.02, 1.0))?;
    let (y, ys) = vertical(f)?;
    let mut codes = Vec::with_capacity(ms.len() * ys.len());
    for &v in &ys {
        for (i, &m) in ms.iter().enumerate() {
            let p = point(&base, y, v0_follows, m, v);
            p.validate()?;
            // the point's interval of m: half the gaps to its neighbours (the list may be uneven)
            let gap = |j: Option<&f64>| j.map_or(0.0, |&n| (n - m).abs());
            let spacing = gap(ms.get(i + 1)).max(gap(i.checked_sub(1).and_then(|k| ms.get(k))));
            codes.push(planes::stability_code(&p) | planes::stable_birth_bit(&p, spacing));
        }
    }
    let out = json!({
        "axes": {"m": ms, y_key(y): ys}, "codes": codes,
        "bits": {"A_stable": planes::A_STABLE, "B_minus_stable": planes::B_MINUS_STABLE, "B_plus_stable": planes::B_PLUS_STABLE, "B_exist": planes::B_EXIST, "stable_birth": planes::STABLE_BIRTH},
        "layout": "row-major, row 0 = the smallest of the vertical axis",
    });
    Ok(contract::stamp(out, ModelKind::Inertial, &base, &swept(y, v0_follows), &contract::NOISE))
}

pub fn cmd_fraction_map(f: &Flags) -> Result<Value, UsageError> {
    use rayon::prelude::*;
    let base = f.params()?;
    let v0_follows = !f.has("v0");
    let ms = axis(f, "m", "nx", (0.02, 1.0))?;
    let (y, ys) = vertical(f)?;
    let n = f.uint("ic-n", 32, schema::grid::NX)? as u32;
    let d = Grid::default();
    let grid = Grid {
        nx: n,
        ny: n,
        phi_min: f.f64("phi-min", d.phi_min)?,
        phi_max: f.f64("phi-max", d.phi_max)?,
        r_min: f.f64("r-min", d.r_min)?,
        r_max: f.f64("r-max", d.r_max)?,
        theta0: f.f64("theta0", d.theta0)?,
        init_velocity: f.init_velocity()?,
    };
    grid.validate()?;
    let settings: ClassifySettings = f.classify_settings()?;
    let threads = f.uint("threads", 1, schema::run::THREADS)? as usize;
    let shard = Shard::parse(f)?;
    let total = ms.len() * ys.len();
    let (from, to) = shard.map_or((0, total), |s| s.range(total));
    let points: Vec<Params> =
        (from..to).map(|k| point(&base, y, v0_follows, ms[k % ms.len()], ys[k / ms.len()])).collect();
    for p in &points {
        p.validate()?;
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| UsageError(format!("--threads: {e}")))?;
    let results: Result<Vec<(f64, u64)>, _> =
        pool.install(|| points.par_iter().map(|p| planes::confined_fraction(p, &grid, &settings)).collect());
    let results = results?;
    let out = json!({
        "axes": {"m": ms, y_key(y): ys},
        "confined_fraction": results.iter().map(|r| r.0).collect::<Vec<f64>>(),
        "steps": results.iter().map(|r| r.1).sum::<u64>(),
        "layout": "row-major, row 0 = the smallest of the vertical axis",
        "grid": grid, "settings": settings,
        // the step depends on the point (its stability limit): one per point, in the layout
        "integration": points.iter().map(|p| settings.step(p)).collect::<Vec<_>>(),
    });
    let mut out = contract::stamp(out, settings.model, &base, &swept(y, v0_follows), &[]);
    if let Some(s) = shard {
        out["shard"] = s.json(from, to, total);
    }
    Ok(out)
}

/// A shard as merge reads it: its first item, its "shard" key, its JSON and its file.
type ReadShard = (u64, Value, Value, String);

/// `rototaxis merge FILE…`: the shards of one run (any order) joined into its JSON. Every shard
/// must come from the same run (all other keys equal) and the shards must cover it once
/// (`check_cover`); then one join per kind (fraction map, map, ensemble).
pub fn merge(files: &[String]) -> Result<Value, UsageError> {
    if files.is_empty() {
        return Err(UsageError("merge: no files; usage: rototaxis merge shard-1.json shard-2.json …".into()));
    }
    let mut shards = Vec::new();
    for path in files {
        let text = std::fs::read_to_string(path).map_err(|e| UsageError(format!("merge: {path}: {e}")))?;
        let v: Value = serde_json::from_str(&text).map_err(|e| UsageError(format!("merge: {path}: not JSON: {e}")))?;
        let s = v
            .get("shard")
            .cloned()
            .ok_or_else(|| UsageError(format!("merge: {path}: not a shard (no \"shard\" key)")))?;
        let from = s["from"].as_u64().ok_or_else(|| UsageError(format!("merge: {path}: a bad \"shard\"")))?;
        shards.push((from, s, v, path.clone()));
    }
    shards.sort_by_key(|s| s.0);
    let kinds = check_cover(&shards)?;
    // the keys that are split, per kind of run; everything else must agree
    let first = &shards[0].2;
    let split: &[&str] = match kinds[0] {
        Some("an ensemble") => &["blocks"],
        Some("a fraction-map") => &["confined_fraction", "integration"],
        _ => &["codes", "values"],
    };
    // summed, or worked out again from the joined codes
    let derived: &[&str] = &["steps", "confined_fraction", "escaped_fraction", "failed"];
    let mut out = first.clone();
    let o = out.as_object_mut().expect("a JSON object");
    o.remove("shard");
    for key in split.iter().chain(derived) {
        o.remove(*key);
    }
    for (_, _, v, path) in &shards {
        let mut rest = v.clone();
        let r = rest.as_object_mut().expect("a JSON object");
        r.remove("shard");
        for key in split.iter().chain(derived) {
            r.remove(*key);
        }
        if r != o {
            let (key, in_first, in_this) = first_difference(&Value::Object(o.clone()), &rest, "").unwrap_or_default();
            return Err(UsageError(format!(
                "merge: {path}: not a shard of the same run: {key} is {in_this} in it, {in_first} in {}",
                shards[0].3
            )));
        }
    }
    for key in split {
        let joined: Vec<Value> =
            shards.iter().flat_map(|s| s.2[*key].as_array().cloned().unwrap_or_default()).collect();
        o.insert((*key).into(), Value::Array(joined));
    }
    if split[0] == "blocks" {
        return merge_ensemble(o);
    }
    o.insert("steps".into(), json!(shards.iter().map(|s| s.2["steps"].as_u64().unwrap_or(0)).sum::<u64>()));
    if split[0] == "codes" {
        // a phase diagram's fractions, from every code
        let codes: Vec<u64> =
            o["codes"].as_array().map(|a| a.iter().filter_map(Value::as_u64).collect()).unwrap_or_default();
        let n = codes.len() as f64;
        let count = |c: u64| codes.iter().filter(|&&x| x == c).count();
        o.insert("confined_fraction".into(), json!(count(0) as f64 / n));
        o.insert("escaped_fraction".into(), json!(count(1) as f64 / n));
        o.insert("failed".into(), json!(count(2)));
    }
    Ok(out)
}

/// The shards (sorted by their first item) are of one kind of run and one split, and cover it
/// once; each refusal names the files and numbers at fault. Returns each shard's kind.
fn check_cover(shards: &[ReadShard]) -> Result<Vec<Option<&'static str>>, UsageError> {
    // one kind of run: each shard's kind, the first file's the reference
    let kinds: Vec<Option<&'static str>> = shards.iter().map(|s| kind_of(&s.2)).collect();
    for ((_, _, _, path), kind) in shards.iter().zip(&kinds) {
        let Some(kind) = kind else {
            return Err(UsageError(format!(
                "merge: {path}: not a shard of a fraction-map, a phase-diagram or an ensemble"
            )));
        };
        if Some(*kind) != kinds[0] {
            return Err(UsageError(format!(
                "merge: {path} is a shard of {kind}, {} one of {}",
                shards[0].3,
                kinds[0].unwrap_or("?")
            )));
        }
    }
    let total = shards[0].1["total"].as_u64().unwrap_or(0);
    let count = shards[0].1["count"].as_u64().unwrap_or(0);
    for (_, s, _, path) in shards {
        if s["count"].as_u64() != Some(count) || s["total"].as_u64() != Some(total) {
            return Err(UsageError(format!(
                "merge: {path} is shard {} of {} ({} items), {} one of {count} ({total} items): not the same run",
                s["index"], s["count"], s["total"], shards[0].3
            )));
        }
    }
    // each part once: a part given twice is named with both files, a part not given by its number
    let mut seen: std::collections::BTreeMap<u64, &str> = Default::default();
    for (_, s, _, path) in shards {
        let index = s["index"].as_u64().unwrap_or(0);
        if let Some(other) = seen.insert(index, path) {
            return Err(UsageError(format!("merge: {other} and {path} are both shard {index} of {count}")));
        }
    }
    let missing: Vec<String> = (1..=count).filter(|k| !seen.contains_key(k)).map(|k| k.to_string()).collect();
    if !missing.is_empty() {
        let which = if missing.len() == 1 { "shard" } else { "shards" };
        return Err(UsageError(format!("merge: {which} {} of {count} missing", missing.join(", "))));
    }
    let mut next = 0;
    for (from, s, _, path) in shards {
        if *from != next {
            return Err(UsageError(format!("merge: {path}: shard {} starts at {from}, not at {next}", s["index"])));
        }
        next = s["to"].as_u64().unwrap_or(0);
    }
    if next != total {
        return Err(UsageError(format!("merge: the shards end at {next} of {total}")));
    }
    Ok(kinds)
}

/// What run a shard is of: an ensemble (its blocks), a fraction-map (its list of fractions) or a
/// phase-diagram (its codes); None: none of them.
fn kind_of(v: &Value) -> Option<&'static str> {
    if v.get("blocks").is_some() {
        Some("an ensemble")
    } else if v.get("confined_fraction").is_some_and(Value::is_array) {
        Some("a fraction-map")
    } else if v.get("codes").is_some() {
        Some("a phase-diagram")
    } else {
        None
    }
}

/// The first place two JSON values differ: its path (`params.m`, `grid.nx`) and both values.
fn first_difference(a: &Value, b: &Value, at: &str) -> Option<(String, String, String)> {
    let here = |key: &str| if at.is_empty() { key.to_string() } else { format!("{at}.{key}") };
    match (a, b) {
        (Value::Object(x), Value::Object(y)) => {
            let keys: std::collections::BTreeSet<&String> = x.keys().chain(y.keys()).collect();
            keys.into_iter().find_map(|k| match (x.get(k), y.get(k)) {
                (Some(p), Some(q)) => first_difference(p, q, &here(k)),
                (p, q) => Some((here(k), show(p), show(q))),
            })
        }
        _ if a == b => None,
        _ => Some((if at.is_empty() { "the run".into() } else { at.to_string() }, a.to_string(), b.to_string())),
    }
}

fn show(v: Option<&Value>) -> String {
    v.map_or_else(|| "absent".into(), Value::to_string)
}

/// An ensemble's blocks, joined: the statistics of one run, bit for bit (ensemble.rs merges the
/// blocks in order however they were computed).
fn merge_ensemble(o: &serde_json::Map<String, Value>) -> Result<Value, UsageError> {
    use rototaxis_core::ensemble::{Block, EnsembleRun, EnsembleSettings};
    use rototaxis_core::params::Initial;
    let bad = |what: &str, e: serde_json::Error| UsageError(format!("merge: the shards' {what} do not parse: {e}"));
    let s: EnsembleSettings = serde_json::from_value(o["settings"].clone()).map_err(|e| bad("settings", e))?;
    let p: Params = serde_json::from_value(o["params"].clone()).map_err(|e| bad("params", e))?;
    let ic: Initial = serde_json::from_value(o["initial"].clone()).map_err(|e| bad("initial", e))?;
    let blocks: Vec<Block> = serde_json::from_value(o["blocks"].clone()).map_err(|e| bad("blocks", e))?;
    let run = EnsembleRun::from_blocks(&p, &ic, &s, &blocks)?;
    Ok(crate::ensemble_json(&run, &s, &p, &ic))
}
