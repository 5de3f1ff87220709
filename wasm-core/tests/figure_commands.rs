//! The figures' commands (`stability-curve`, `accuracy-map`, `portrait`) and `--format csv`,
//! which the figure bundles' README names (issue #16), against exact results: the circle's radius
//! R* = √(2γ_R v0/(m μ̃ l ω²)) and the transition m*, the linear-accuracy of each cell, the
//! invariant of eq. (12) and the radial flow Ṙ = v0 cos α; and the CSV rows against the JSON.

use std::f64::consts::PI;
use std::process::Command;

fn rototaxis(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_rototaxis")).args(args).output().expect("runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn stdout(args: &[&str]) -> String {
    let (code, out, err) = rototaxis(args);
    assert_eq!(code, 0, "{args:?}: {err}");
    out
}

fn json(args: &[&str]) -> serde_json::Value {
    serde_json::from_str(&stdout(args)).expect("JSON on stdout")
}

/// The rows of a CSV as maps from the header's names; every row ends with a line break.
fn csv(text: &str) -> Vec<std::collections::HashMap<String, String>> {
    assert!(text.ends_with('\n'), "the rows end with a line break");
    let mut lines = text.lines();
    let header: Vec<String> = lines.next().expect("a header").split(',').map(String::from).collect();
    lines.map(|l| header.iter().cloned().zip(l.split(',').map(String::from)).collect()).collect()
}

fn num(s: &str) -> f64 {
    s.parse().unwrap_or_else(|_| panic!("a number: {s}"))
}

/// Fig. 5/6: γ = 0.5, γ_R = 0.25, v0 = 1/γ = 2, μ̃ = l = ω = 1, from R = 2.5, φ = π/4.
const FIG5: [&str; 4] = ["--gamma", "0.5", "--gamma-r", "0.25"];

#[test]
fn the_stability_curve_has_the_exact_circle_and_flips_at_the_transition() {
    let m_star = json(&["transition", "--gamma", "0.5", "--gamma-r", "0.25", "--m-min", "0.02", "--m-max", "0.5"])
        ["m_star"]
        .as_array()
        .unwrap()
        .iter()
        .find(|t| t["branch"] == "B+")
        .expect("a B+ transition")["m"]
        .as_f64()
        .unwrap();
    let (below, above) = (m_star - 2e-3, m_star + 2e-3);
    let list = format!("{below},{above},0.15");
    let mut args = vec!["stability-curve", "--m-list", &list, "--format", "csv"];
    args.extend(FIG5);
    let rows = csv(&stdout(&args));
    let b_plus: Vec<_> = rows.iter().filter(|r| r["branch"] == "B+").collect();
    assert_eq!(b_plus.len(), 3);
    for (r, m) in b_plus.iter().zip([below, above, 0.15]) {
        // B± lie on R* = √(2γ_R v0/(m μ̃ l ω²)); b of eq. (22) is that radius
        let r_star = (2.0 * 0.25 * 2.0 / m).sqrt();
        assert!((num(&r["b"]) - r_star).abs() < 1e-9 * r_star, "m = {m}: b {} against R* {r_star}", r["b"]);
        assert_eq!(num(&r["m"]), m);
    }
    // the circle turns stable at m* (Re λ* of B+ crosses zero there)
    assert_eq!(b_plus[0]["stable"], "false", "below m* = {m_star}");
    assert_eq!(b_plus[1]["stable"], "true", "above m* = {m_star}");
    assert!(num(&b_plus[0]["re_lambda_star"]) > 0.0 && num(&b_plus[1]["re_lambda_star"]) < 0.0);
    // Fig. 5 right: m = 0.15 settles on the circle b ≈ 2.582
    let r_t = num(&b_plus[2]["R_T"]);
    assert!((r_t / num(&b_plus[2]["b"]) - 1.0).abs() < 1e-4, "R(T) = {r_t}");
    assert_eq!(b_plus[2]["escaped"], "false");
    // the JSON holds the same numbers
    args.truncate(3);
    args.extend(FIG5);
    let j = json(&args);
    assert_eq!(j["rows"][2]["R_T"].as_f64().unwrap(), r_t);
}

#[test]
fn each_cell_of_the_accuracy_map_is_linear_accuracy_at_its_centre() {
    let fig7 = ["--model", "overdamped", "--m", "1", "--mu", "1", "--gamma", "1", "--gamma-r", "2", "--v0", "1"];
    let mut args = vec!["accuracy-map", "--nx", "4", "--box", "0.1", "--format", "csv"];
    args.extend(fig7);
    let rows = csv(&stdout(&args));
    assert_eq!(rows.len(), 16);
    let r_star = 2.0; // √(v0/κ0) with κ0 = (m/2) μ̃ l ω²/γ_R = 1/4
    let mut worst: f64 = 0.0;
    for r in &rows {
        assert_eq!(r["code"], "0");
        let (x, y) = (num(&r["dR0_over_Rstar"]), num(&r["dalpha0_over_pi"]));
        assert!(x.abs() < 0.1 && y.abs() < 0.1);
        let (dr, da) = (format!("{}", r_star * x), format!("{}", PI * y));
        let mut one = vec!["linear-accuracy", "--dr0", &dr, "--dalpha0", &da];
        one.extend(fig7);
        let a = json(&one);
        assert_eq!(num(&r["value"]), a["deviation"].as_f64().unwrap(), "cell ({x}, {y})");
        worst = worst.max(num(&r["value"]));
    }
    // the paper: the linear amplitude is within 5 % inside ±10 %
    assert!(worst < 0.05, "largest |Δ_R − 1| = {worst}");
}

#[test]
fn the_portrait_holds_the_invariant_of_eq_12_and_the_radial_flow() {
    let rows = csv(&stdout(&[
        "portrait",
        "--model",
        "overdamped",
        "--m",
        "2",
        "--gamma-r",
        "1",
        "--gamma",
        "1",
        "--v0",
        "1.5",
        "--nr",
        "5",
        "--na",
        "7",
        "--format",
        "csv",
    ]));
    assert_eq!(rows.len(), 35);
    let kappa0 = 2.0 / 2.0; // (m/2) μ̃ l ω²/γ_R
    let v0 = 1.5;
    for r in &rows {
        let (big_r, a) = (num(&r["R"]), num(&r["alpha"]));
        let i = big_r * a.sin() * (-kappa0 * big_r * big_r / (2.0 * v0)).exp();
        assert!((num(&r["invariant"]) - i).abs() < 1e-13, "I({big_r}, {a})");
        assert!((num(&r["R_dot"]) - v0 * a.cos()).abs() < 1e-13, "Ṙ({big_r}, {a})");
    }
}

#[test]
fn the_csv_rows_are_the_json() {
    let base = ["phase-diagram", "--nx", "4", "--ny", "3", "--t", "40"];
    let j = json(&base);
    let mut args = base.to_vec();
    args.extend(["--format", "csv"]);
    let rows = csv(&stdout(&args));
    assert_eq!(rows.len(), 12);
    for (k, r) in rows.iter().enumerate() {
        assert_eq!(num(&r["code"]), j["codes"][k].as_f64().unwrap());
        assert_eq!(num(&r["value"]), j["values"][k].as_f64().unwrap());
        assert_eq!(r["fate"], if r["code"] == "0" { "confined" } else { "escaped" });
    }
    let t = json(&["trajectory", "--t", "2", "--samples", "5"]);
    let rows = csv(&stdout(&["trajectory", "--t", "2", "--samples", "5", "--format", "csv"]));
    for (k, r) in rows.iter().enumerate() {
        for name in ["t", "x", "y", "phi", "torque", "v2"] {
            assert_eq!(num(&r[name]), t[name][k].as_f64().unwrap(), "{name}[{k}]");
        }
    }
}

#[test]
fn a_bad_format_is_named() {
    for (args, expected) in [
        (&["trajectory", "--format", "xml"][..], "--format: 'xml' is not allowed: json or csv"),
        (&["limit-cycles", "--format", "csv"][..], "--format: csv is not available for limit-cycles"),
        (&["accuracy-map", "--box", "2"][..], "--box: 2 is not allowed: a finite number in (0, 0.99]"),
        (&["stability-curve", "--m-list", "0.1,-2"][..], "--m-list: '0.1,-2' is not allowed"),
    ] {
        let (code, out, err) = rototaxis(args);
        assert_eq!((code, out.is_empty(), err.lines().count()), (2, true, 1), "{args:?}: {err}");
        assert!(err.contains(expected), "{args:?}: {err}");
    }
}
