//! Sweeps run as array jobs: `--shard K/N` computes part K of N, and `rototaxis merge` joins the
//! shards into the JSON of the whole run, bit for bit. Each shard carries a digest of its run's
//! inputs and one of its data (SHA-256 of their JSON), and merge refuses a shard whose content
//! no longer matches them, as it refuses a missing, repeated or foreign one.

use crate::args::{Flags, UsageError};
use rototaxis_core::params::Params;
use serde_json::{json, Value};
use sha2::{Digest, Sha256};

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

/// A shard as merge reads it: its first item, its "shard" key, its JSON and its file.
type ReadShard = (u64, Value, Value, String);

/// The keys a shard holds of its own part, per kind of run (`kind_of`): joined in order by merge.
fn split_keys(kind: &str) -> &'static [&'static str] {
    match kind {
        "an ensemble" => &["blocks"],
        "a fraction-map" => &["confined_fraction", "integration"],
        "a stability-map" => &["codes"],
        "a stability-curve" => &["rows"],
        _ => &["codes", "values"],
    }
}

/// The keys of a shard's part that merge sums or works out again from the joined codes.
const DERIVED: &[&str] = &["steps", "confined_fraction", "escaped_fraction", "failed"];

/// A shard's two halves: the run's inputs (every key but its part and `shard`), and its part
/// (the split and derived keys, and where it lies: `shard` without its digests).
fn halves(v: &Value, kind: &str) -> (Value, Value) {
    let mut inputs = v.clone();
    let mut part = serde_json::Map::new();
    if let Some(o) = inputs.as_object_mut() {
        for key in split_keys(kind).iter().chain(DERIVED) {
            if let Some(x) = o.remove(*key) {
                part.insert((*key).into(), x);
            }
        }
        if let Some(mut at) = o.remove("shard") {
            if let Some(a) = at.as_object_mut() {
                a.remove("inputs");
                a.remove("data");
            }
            part.insert("shard".into(), at);
        }
    }
    (inputs, Value::Object(part))
}

/// SHA-256 of a value's JSON, in hex. serde_json writes an object's keys sorted and each double
/// as its shortest round-trip form, so the same value gives the same text and the same digest.
fn digest(v: &Value) -> String {
    format!("{:x}", Sha256::digest(v.to_string().as_bytes()))
}

/// `out`, a shard's JSON with its `shard` key, sealed: `shard.inputs` and `shard.data` are the
/// digests of its two halves (`halves`), which merge checks.
pub fn seal(mut out: Value) -> Value {
    let kind = kind_of(&out).unwrap_or("a phase-diagram");
    let (inputs, data) = halves(&out, kind);
    out["shard"]["inputs"] = json!(digest(&inputs));
    out["shard"]["data"] = json!(digest(&data));
    out
}

/// A shard is as it was written: both digests match its halves.
fn check_seal(v: &Value, path: &str) -> Result<(), UsageError> {
    let Some(kind) = kind_of(v) else { return Ok(()) }; // check_cover names it
    let (inputs, data) = halves(v, kind);
    let carried = |key: &str| v["shard"][key].as_str().map(String::from);
    let (Some(want_inputs), Some(want_data)) = (carried("inputs"), carried("data")) else {
        return Err(UsageError(format!(
            "merge: {path}: its \"shard\" carries no digests (written by an older rototaxis, or edited): run it again"
        )));
    };
    if digest(&data) != want_data {
        return Err(UsageError(format!(
            "merge: {path}: edited after it was run: its data do not match the digest shard.data"
        )));
    }
    if digest(&inputs) != want_inputs {
        return Err(UsageError(format!(
            "merge: {path}: edited after it was run: its inputs (params, settings, …) do not match the digest shard.inputs"
        )));
    }
    Ok(())
}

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
        check_seal(&v, path)?;
        shards.push((from, s, v, path.clone()));
    }
    shards.sort_by_key(|s| s.0);
    let kinds = check_cover(&shards)?;
    // the keys that are split, per kind of run; everything else must agree
    let first = &shards[0].2;
    let split = split_keys(kinds[0].unwrap_or("a phase-diagram"));
    let derived = DERIVED;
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
    let kind = kinds[0].unwrap_or("a phase-diagram");
    if kind == "an ensemble" {
        return merge_ensemble(o);
    }
    if first.get("steps").is_some() {
        o.insert("steps".into(), json!(shards.iter().map(|s| s.2["steps"].as_u64().unwrap_or(0)).sum::<u64>()));
    }
    if kind == "a phase-diagram" {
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
                "merge: {path}: not a shard of a phase-diagram, an ensemble, a fraction-map, a stability-map or a stability-curve"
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
    } else if v.get("bits").is_some() {
        Some("a stability-map")
    } else if v.get("rows").is_some() {
        Some("a stability-curve")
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
