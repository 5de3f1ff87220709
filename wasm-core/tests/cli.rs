//! The `rototaxis` command line: its JSON and its errors.

use std::process::Command;

// the list of keys each subcommand prints, as the CLI holds it
#[allow(dead_code)]
#[path = "../src/bin/rototaxis/contract.rs"]
mod contract;

fn rototaxis(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_rototaxis")).args(args).output().expect("runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn json(args: &[&str]) -> serde_json::Value {
    let (code, out, err) = rototaxis(args);
    assert_eq!(code, 0, "{err}");
    serde_json::from_str(&out).expect("JSON on stdout")
}

#[test]
fn bad_flags_and_values_exit_2_with_one_line_naming_them() {
    let cases: &[(&[&str], &str)] = &[
        (&["classify", "--m", "-1"], "--m: -1 is not allowed: a finite number in (0, 1000]"),
        (&["classify", "--gamma", "abc"], "--gamma: 'abc' is not allowed: a finite number"),
        (&["classify", "--m", "1e999"], "--m: '1e999' is not allowed: a finite number"),
        (&["classify", "--mu", "2"], "--mu: 2 is not allowed: a finite number in [-1, 1]"),
        (&["classify", "--gamma-r", "0"], "--gamma-r: 0 is not allowed"),
        (&["classify", "--model", "quantum"], "--model: 'quantum' is not allowed: one of inertial, overdamped"),
        (&["classify", "--init-velocity", "up"], "--init-velocity: 'up' is not allowed: one of rest, fluid, swim"),
        (&["classify", "--cutoff", "-5"], "--cutoff: -5 is not allowed"),
        (&["classify", "--bogus", "1"], "--bogus: unknown flag"),
        // a flag of the subcommand that does not apply to what was asked says when it does
        (&["trajectory", "--dt", "0.5"], "--dt applies with --method rk4 or etdrk4"),
        (&["trajectory", "--method", "rk4", "--rtol", "1e-6"], "--rtol applies with --method dopri5"),
        (&["trajectory", "--method", "etdrk4", "--dt-max", "0.1"], "--dt-max applies with --method dopri5"),
        (
            &["phase-diagram", "--method", "reference", "--shard", "1/2"],
            "--shard applies to the maps of every --method but reference",
        ),
        (&["classify", "--m"], "--m: missing value"),
        (&["phase-diagram", "--nx", "0"], "--nx: '0' is not allowed: an integer in [1, 4096]"),
        (&["phase-diagram", "--r-min", "5", "--r-max", "2"], "--r-max: 2 is not allowed"),
        (&["trajectory", "--samples", "1"], "--samples: '1' is not allowed: an integer in [2, 10000000]"),
        (&["trajectory", "--t", "NaN"], "--t: 'NaN' is not allowed: a finite number"),
        (&["transition", "--m-min", "0.5", "--m-max", "0.1"], "--m-max: 0.1 is not allowed"),
        (&["ensemble", "--n", "0"], "--n: '0' is not allowed: an integer in [1, 1000000]"),
        (&["ensemble", "--samples", "1"], "--samples: '1' is not allowed: an integer in [2, 100000]"),
        (&["ensemble", "--noise-r", "-1"], "--noise-r: -1 is not allowed"),
        (&["ensemble", "--ic-spread-r", "-1"], "--ic-spread-r: -1 is not allowed"),
        (&["ensemble", "--dt", "0"], "--dt: 0 is not allowed"),
        (&["phase-diagram", "--realizations", "0"], "--realizations: '0' is not allowed: an integer in [1, 100000]"),
        (&["phase-diagram", "--method", "euler"], "--method: 'euler' is not allowed: one of auto, etdrk4, rk4, dopri5"),
        (&["fly"], "unknown subcommand 'fly'"),
    ];
    for (args, expected) in cases {
        let (code, out, err) = rototaxis(args);
        assert_eq!(code, 2, "{args:?}");
        assert!(out.is_empty());
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.contains(expected), "{args:?}: {err}");
    }
}

#[test]
fn trajectory_has_every_series() {
    let v = json(&["trajectory", "--m", "0.15", "--gamma-r", "0.25", "--t", "5", "--samples", "11"]);
    for name in ["t", "x", "y", "x_rot", "y_rot", "phi", "theta", "phi_dot", "theta_dot", "r", "r_dot", "torque", "v2"]
    {
        assert_eq!(v[name].as_array().map(|a| a.len()), Some(11), "{name}");
    }
    assert_eq!(v["r"][0], 2.5);
}

#[test]
fn phase_diagram_codes_are_row_major_from_small_r() {
    let args = ["phase-diagram", "--m", "0.2", "--nx", "8", "--ny", "6", "--t", "100", "--cutoff", "50"];
    let v = json(&args);
    let codes = v["codes"].as_array().unwrap();
    assert_eq!(codes.len(), 48);
    assert_eq!((v["nx"].as_u64(), v["ny"].as_u64()), (Some(8), Some(6)));
    // the top rows (largest R_int, φ_int ≈ 0) escape in Fig. 4 (d)
    assert_eq!(codes[5 * 8 + 4], 1);
    let frac = v["confined_fraction"].as_f64().unwrap();
    let zeros = codes.iter().filter(|c| c.as_u64() == Some(0)).count() as f64 / 48.0;
    assert_eq!(frac, zeros);
    // threads do not change the answer
    let mut threaded = args.to_vec();
    threaded.extend(["--threads", "2"]);
    assert_eq!(json(&threaded)["codes"], v["codes"]);
}

#[test]
fn phase_diagram_writes_a_png() {
    let path = std::env::temp_dir().join(format!("rototaxis-cli-{}.png", std::process::id()));
    let p = path.to_str().unwrap();
    json(&["phase-diagram", "--nx", "4", "--ny", "3", "--t", "10", "--png", p]);
    let bytes = std::fs::read(&path).unwrap();
    assert_eq!(&bytes[1..4], b"PNG");
    assert_eq!(u32::from_be_bytes(bytes[16..20].try_into().unwrap()), 4);
    let _ = std::fs::remove_file(&path);
}

#[test]
fn classify_limit_cycles_stability_transition_overdamped() {
    let v = json(&["classify", "--m", "0.2", "--gamma-r", "0.2", "--r0", "9", "--phi0", "0", "--theta0", "0"]);
    assert_eq!(v["class"], "escaped");
    assert!(v["t_escape"].as_f64().unwrap() > 0.0);
    let v = json(&["classify", "--m", "0.2", "--gamma-r", "0.2", "--r0", "2.5", "--phi0", "-2.5"]);
    assert_eq!(v["class"], "confined");
    assert!(v["t_escape"].is_null());

    let v = json(&["limit-cycles", "--m", "0.15", "--gamma", "0.5", "--gamma-r", "0.25"]);
    let sols = v["solutions"].as_array().unwrap();
    let names: Vec<_> = sols.iter().map(|s| s["branch"].as_str().unwrap()).collect();
    assert_eq!(names, ["A", "B-", "B+"]);
    let bplus = &sols[2];
    assert!((bplus["b"].as_f64().unwrap() - 2.582).abs() < 1e-3);
    assert_eq!(bplus["stable"], true);
    assert!(bplus["lambda_star"]["re"].as_f64().unwrap() < 0.0);

    let v = json(&["stability", "--m", "0.15", "--gamma", "0.5", "--gamma-r", "0.25"]);
    assert_eq!(v["solutions"][2]["eigenvalues"].as_array().unwrap().len(), 6);

    let v = json(&["transition", "--gamma", "0.5", "--gamma-r", "0.25", "--m-min", "0.01", "--m-max", "1"]);
    let ms: Vec<f64> = v["m_star"].as_array().unwrap().iter().map(|t| t["m"].as_f64().unwrap()).collect();
    assert_eq!(ms.len(), 2, "{v}");
    assert!(ms[0] > 0.05 && ms[0] < 0.15 && ms[1] > 0.15 && ms[1] < 1.0);
    // the mass is scanned: the output names the scan and leaves the unused --m out of params
    assert_eq!((v["axes"]["m"]["min"].as_f64(), v["axes"]["m"]["max"].as_f64()), (Some(0.01), Some(1.0)));
    assert!(v["params"].get("m").is_none() && v["params"]["gamma_r"] == 0.25, "{v}");

    // Fig. 3 preset: κ0 = 1, v0 = 1 → R* = 1, frequency √2
    let v = json(&[
        "overdamped",
        "--m",
        "2",
        "--gamma-r",
        "1",
        "--v0",
        "1",
        "--r0",
        "5",
        "--theta0",
        "0.7853981633974483",
        "--phi0",
        "0",
    ]);
    assert_eq!(v["kappa0"], 1.0);
    assert_eq!(v["r_star"], 1.0);
    assert!((v["linear_frequency"].as_f64().unwrap() - 2f64.sqrt()).abs() < 1e-15);
}

#[test]
fn every_subcommand_accepts_the_common_flags_and_has_help() {
    let subcommands = [
        "trajectory",
        "phase-diagram",
        "classify",
        "limit-cycles",
        "stability",
        "transition",
        "overdamped",
        "linear-accuracy",
        "schema",
    ];
    for cmd in subcommands {
        let (code, out, err) = rototaxis(&[cmd, "--help"]);
        assert_eq!(code, 0, "{cmd} --help: {err}");
        assert!(out.starts_with(&format!("rototaxis {cmd} ")) && out.contains("--init-velocity"), "{out}");
        // every help states the units of what it reads and prints
        assert!(out.contains("Units: the paper's. Lengths") && out.contains("in 1/omega"), "{cmd}: {out}");
        // the model, parameter and initial-condition flags, in both spellings
        let mut args =
            vec![cmd, "--model", "overdamped", "--m=2", "--gamma-r", "1", "--v0", "1", "--r0", "5", "--phi0", "0"];
        if cmd == "phase-diagram" {
            args.extend(["--nx", "4", "--ny", "4", "--t", "5"]);
        }
        if cmd == "trajectory" || cmd == "classify" {
            args.extend(["--t", "5"]);
        }
        let (code, _, err) = rototaxis(&args);
        assert_eq!(code, 0, "{args:?}: {err}");
        // and a bad one is refused by every subcommand, naming it
        let (code, _, err) = rototaxis(&[cmd, "--gamma-r", "-1"]);
        assert_eq!((code, err.lines().count()), (2, 1), "{cmd}: {err}");
        assert!(err.contains("--gamma-r: -1 is not allowed"), "{err}");
    }
    let (code, out, _) = rototaxis(&["--help"]);
    assert_eq!(code, 0);
    for cmd in subcommands {
        assert!(out.contains(cmd), "{out}");
    }
}

#[test]
fn schema_prints_the_ranges_the_core_validates() {
    let v = json(&["schema"]);
    assert_eq!(v["params"]["m"]["min"], 0.0);
    assert_eq!(v["params"]["m"]["open_min"], true);
    assert_eq!(v["params"]["mu"]["max"], 1.0);
    assert_eq!(v["enums"]["model"], serde_json::json!(["inertial", "overdamped"]));
    // a value just past a bound is refused with exactly the message the schema states
    let (code, _, err) = rototaxis(&["classify", "--mu", "1.0000001"]);
    assert_eq!(code, 2);
    assert!(err.contains(v["params"]["mu"]["allowed"].as_str().unwrap()), "{err}");
}

#[test]
fn ensemble_prints_the_contracted_keys() {
    let v = json(&[
        "ensemble",
        "--m",
        "0.2",
        "--gamma-r",
        "0.2",
        "--noise-r",
        "0.01",
        "--n",
        "50",
        "--t",
        "10",
        "--samples",
        "6",
        "--seed",
        "3",
        "--cutoff",
        "8",
        "--ic-spread-r",
        "0.5",
        "--ic-spread-phi",
        "0.5",
    ]);
    let times: Vec<f64> = serde_json::from_value(v["times"].clone()).unwrap();
    assert_eq!(times, vec![0.0, 2.0, 4.0, 6.0, 8.0, 10.0]);
    for key in ["msd", "orientation_correlation", "confined_fraction"] {
        assert_eq!(v[key].as_array().map(|a| a.len()), Some(6), "{key}");
    }
    assert_eq!(v["msd"][0], 0.0);
    assert_eq!(v["orientation_correlation"][0], 1.0);
    let counts: Vec<u32> = serde_json::from_value(v["r_histogram"]["counts"].clone()).unwrap();
    let edges = v["r_histogram"]["edges"].as_array().unwrap();
    assert_eq!(edges.len(), counts.len() + 1);
    assert_eq!(counts.iter().sum::<u32>() + v["r_histogram"]["beyond"].as_u64().unwrap() as u32, 50);
    let escaped = v["mfpt"]["escaped"].as_u64().unwrap();
    let last = v["confined_fraction"][5].as_f64().unwrap();
    assert!((last - (50 - escaped) as f64 / 50.0).abs() < 1e-12);
    assert!(v["mfpt"].get("mean").is_some() && v["mfpt"].get("ci95").is_some());
}

#[test]
fn the_planes_print_their_contract_and_agree_with_phase_diagram() {
    let s = json(&[
        "stability-map",
        "--gamma",
        "0.5",
        "--mu",
        "1",
        "--m-min",
        "0.05",
        "--m-max",
        "0.45",
        "--gr-min",
        "0.2",
        "--gr-max",
        "0.3",
        "--nx",
        "5",
        "--ny",
        "3",
    ]);
    assert_eq!(s["axes"]["m"].as_array().unwrap().len(), 5);
    assert_eq!(s["axes"]["m"][0], 0.05);
    assert_eq!(s["axes"]["m"][4], 0.45);
    assert_eq!(
        s["axes"]["gamma_r"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect::<Vec<_>>(),
        vec![0.2, 0.25, 0.3]
    );
    let codes = s["codes"].as_array().unwrap();
    assert_eq!(codes.len(), 15);
    assert!(codes.iter().all(|c| c.as_u64().unwrap() < 16));
    // fraction-map's point (m = 0.2, γ_R = 0.25) is phase-diagram's confined_fraction, bit for bit
    let f = json(&[
        "fraction-map",
        "--gamma",
        "0.5",
        "--m-list",
        "0.1,0.2",
        "--gr-list",
        "0.25",
        "--ic-n",
        "10",
        "--t",
        "60",
        "--threads",
        "2",
    ]);
    let pd = json(&[
        "phase-diagram",
        "--gamma",
        "0.5",
        "--m",
        "0.2",
        "--gamma-r",
        "0.25",
        "--nx",
        "10",
        "--ny",
        "10",
        "--t",
        "60",
    ]);
    assert_eq!(f["confined_fraction"][1], pd["confined_fraction"]);
    assert_eq!(f["axes"]["gamma_r"][0], 0.25);
    for (args, expected) in [
        (&["stability-map", "--m-min", "-1"][..], "--m-min: -1 is not allowed"),
        (&["stability-map", "--gr-min", "0.5", "--gr-max", "0.1"][..], "--gr-max: 0.1 is not allowed"),
        (&["fraction-map", "--ic-n", "0"][..], "--ic-n: '0' is not allowed"),
        (&["fraction-map", "--m-list", "0.1,x"][..], "--m-list: '0.1,x' is not allowed"),
        (&["fraction-map", "--shard", "4/3"][..], "--shard: '4/3' is not allowed"),
    ] {
        let (code, out, err) = rototaxis(args);
        assert_eq!((code, out.is_empty(), err.lines().count()), (2, true, 1), "{args:?}: {err}");
        assert!(err.contains(expected), "{args:?}: {err}");
    }
}

#[test]
fn shards_merge_into_the_bits_of_one_run() {
    let dir = std::env::temp_dir().join(format!("rototaxis-shards-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let runs: [&[&str]; 6] = [
        &["phase-diagram", "--nx", "14", "--ny", "11", "--m", "0.15", "--t", "80"],
        // the stability plane by points (the stable-birth bit reads each point's neighbours)
        &["stability-map", "--nx", "5", "--ny", "4", "--m-min", "0.05", "--m-max", "0.5"],
        // Fig. 6 by masses
        &["stability-curve", "--m-list", "0.05,0.1,0.15,0.2,0.3", "--t", "20"],
        // a noisy map: three realisations per cell
        &[
            "phase-diagram",
            "--nx",
            "7",
            "--ny",
            "5",
            "--t",
            "30",
            "--noise-t",
            "0.001",
            "--noise-r",
            "0.001",
            "--realizations",
            "3",
        ],
        // 600 noisy swimmers: three blocks of 256, the first 300 in the cloud
        &[
            "ensemble",
            "--n",
            "600",
            "--t",
            "4",
            "--samples",
            "9",
            "--noise-t",
            "0.001",
            "--noise-r",
            "0.01",
            "--seed",
            "3",
            "--cloud",
            "300",
            "--threads",
            "2",
        ],
        &[
            "fraction-map",
            "--m-min",
            "0.1",
            "--m-max",
            "0.3",
            "--nx",
            "3",
            "--gr-list",
            "0.2,0.25",
            "--ic-n",
            "8",
            "--t",
            "60",
        ],
    ];
    for (r, args) in runs.iter().enumerate() {
        let (code, whole, err) = rototaxis(args);
        assert_eq!(code, 0, "{err}");
        let mut files = Vec::new();
        // three shards, given to merge out of order
        for k in [3, 1, 2] {
            let shard = format!("{k}/3");
            let (code, out, err) = rototaxis(&[args, &["--shard", &shard][..]].concat());
            assert_eq!(code, 0, "{err}");
            let path = dir.join(format!("run{r}-{k}.json"));
            std::fs::write(&path, out).unwrap();
            files.push(path.to_string_lossy().into_owned());
        }
        let mut merge = vec!["merge"];
        merge.extend(files.iter().map(String::as_str));
        let (code, merged, err) = rototaxis(&merge);
        assert_eq!(code, 0, "{err}");
        assert_eq!(merged, whole, "{}: the merged JSON is the one run's, byte for byte", args[0]);
        // a missing shard is named: the files given are shards 3 and 1
        let (code, _, err) = rototaxis(&merge[..3]);
        assert_eq!(code, 2);
        assert!(err.contains("shard 2 of 3 missing"), "{err}");
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn merge_names_what_it_refuses() {
    let dir = std::env::temp_dir().join(format!("rototaxis-refusals-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let write = |name: &str, args: &[&str]| {
        let (code, out, err) = rototaxis(args);
        assert_eq!(code, 0, "{args:?}: {err}");
        let path = dir.join(name).to_string_lossy().into_owned();
        std::fs::write(&path, out).unwrap();
        path
    };
    let map = ["phase-diagram", "--nx", "6", "--ny", "6", "--t", "20"];
    fn shard<'a>(map: &[&'a str], k: &'a str) -> Vec<&'a str> {
        [map, &["--shard", k]].concat()
    }
    let a1 = write("a1.json", &shard(&map, "1/2"));
    let a2 = write("a2.json", &shard(&map, "2/2"));
    let again = write("a2-again.json", &shard(&map, "2/2"));
    let other = write("b2.json", &[&shard(&map, "2/2")[..], &["--m", "0.16"]].concat());
    let of3 = write("c2.json", &shard(&map, "2/3"));
    let ensemble = write("e1.json", &["ensemble", "--n", "300", "--t", "2", "--samples", "3", "--shard", "1/2"]);
    // a shard edited after it was run: one code flipped, one parameter changed, the digests gone
    let edit = |name: &str, change: &dyn Fn(&mut serde_json::Value)| {
        let mut v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&a2).unwrap()).unwrap();
        change(&mut v);
        let path = dir.join(name).to_string_lossy().into_owned();
        std::fs::write(&path, v.to_string()).unwrap();
        path
    };
    let flipped = edit("a2-code.json", &|v| v["codes"][0] = serde_json::json!(1 - v["codes"][0].as_u64().unwrap()));
    let retuned = edit("a2-param.json", &|v| v["params"]["gamma_r"] = serde_json::json!(0.21));
    let unsealed = edit("a2-unsealed.json", &|v| {
        v["shard"].as_object_mut().unwrap().remove("data");
    });
    // and each kind of shard is sealed: a fraction-map's and an ensemble's edit is refused too
    let plane =
        write("f2.json", &["fraction-map", "--nx", "2", "--ny", "1", "--ic-n", "2", "--t", "1", "--shard", "2/2"]);
    let mut f: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&plane).unwrap()).unwrap();
    f["confined_fraction"][0] = serde_json::json!(0.5);
    std::fs::write(&plane, f.to_string()).unwrap();
    let mut e: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&ensemble).unwrap()).unwrap();
    e["settings"]["t_end"] = serde_json::json!(3.0);
    let ensemble_edited = dir.join("e1-edited.json").to_string_lossy().into_owned();
    std::fs::write(&ensemble_edited, e.to_string()).unwrap();
    let cases: [(&[&str], String); 10] = [
        (
            &[&a1, &flipped],
            format!("merge: {flipped}: edited after it was run: its data do not match the digest shard.data"),
        ),
        (
            &[&a1, &retuned],
            format!("merge: {retuned}: edited after it was run: its inputs (params, settings, …) do not match"),
        ),
        (&[&a1, &unsealed], format!("merge: {unsealed}: its \"shard\" carries no digests")),
        (&[&plane], format!("merge: {plane}: edited after it was run: its data")),
        (&[&ensemble_edited], format!("merge: {ensemble_edited}: edited after it was run: its inputs")),
        (&[&a1, &a2, &again], format!("merge: {a2} and {again} are both shard 2 of 2")),
        (&[&a1, &other], format!("merge: {other}: not a shard of the same run: params.m is 0.16 in it, 0.2 in {a1}")),
        (&[&a1, &of3], format!("merge: {of3} is shard 2 of 3 (36 items), {a1} one of 2 (36 items): not the same run")),
        (&[&a1, &ensemble], "is a shard of an ensemble".into()),
        (&[&a1], "merge: shard 2 of 2 missing".into()),
    ];
    for (files, expected) in cases {
        let (code, out, err) = rototaxis(&[&["merge"][..], files].concat());
        assert_eq!((code, out.is_empty(), err.lines().count()), (2, true, 1), "{files:?}: {err}");
        assert!(err.contains(&expected), "{files:?}: {err}\nexpected: {expected}");
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// What a run computed: a map's values, a cell's final radius (R(T) or at the escape).
fn result(v: &serde_json::Value) -> String {
    if v["values"].is_array() {
        v["values"].to_string()
    } else {
        v["r_final"].to_string()
    }
}

#[test]
fn every_method_flag_is_honoured_or_refused() {
    // each subcommand that takes --method, with each method it allows, in both models: the output
    // names the method it used, and two methods never give the same numbers (they are different
    // integrations); a method a path does not have is refused with exit 2 naming the flag
    let maps = ["--nx", "4", "--ny", "3", "--t", "30"];
    for model in ["inertial", "overdamped"] {
        for cmd in ["phase-diagram", "classify"] {
            let mut seen: Vec<(String, String)> = Vec::new();
            for method in ["auto", "etdrk4", "rk4", "dopri5"] {
                let mut args = vec![cmd, "--model", model, "--method", method, "--early", "off", "--t", "30"];
                if cmd == "phase-diagram" {
                    args.extend(&maps[..4]);
                }
                let (code, out, err) = rototaxis(&args);
                assert!(code == 0 || code == 1, "{args:?}: {err}");
                let v: serde_json::Value = serde_json::from_str(&out).unwrap();
                let settings = &v["settings"];
                assert_eq!(settings["method"], method, "{args:?}");
                // the fixed-step methods state their scheme and step, dopri5 none
                let integration = &v["integration"];
                assert_eq!(integration.is_null(), method == "dopri5", "{args:?}: {integration}");
                // auto says which kernel it ran: at Fig. 4 the friction does not limit RK4's step,
                // so classical RK4 (the faster at that step); on the overdamped model RK4
                if method == "auto" && model == "inertial" {
                    assert_eq!(integration["scheme"], "rk4", "{args:?}");
                }
                seen.push((method.to_string(), result(&v)));
            }
            // the kernel each ran: on the overdamped model etdrk4 and rk4 are one scheme (it has
            // no linear part), and auto is one of them; the same kernel gives the same bits, and
            // every other pair differs
            let kernel = |m: &str| match (model, m) {
                (_, "dopri5") => "dopri5",
                ("overdamped", _) => "rk4",
                (_, "auto") => "rk4",
                (_, other) => {
                    if other == "etdrk4" {
                        "etdrk4"
                    } else {
                        "rk4"
                    }
                }
            };
            for (i, a) in seen.iter().enumerate() {
                for b in &seen[i + 1..] {
                    let same = kernel(&a.0) == kernel(&b.0);
                    assert_eq!(a.1 == b.1, same, "{cmd} {model}: {a:?} against {b:?}");
                }
            }
        }
        // a trajectory's three methods (r_stop none: every run goes to T)
        let mut steps = Vec::new();
        for method in ["dopri5", "etdrk4", "rk4"] {
            let v = json(&["trajectory", "--model", model, "--method", method, "--t", "20", "--samples", "5"]);
            assert_eq!(v["settings"]["method"]["kind"], method);
            assert_eq!(v["integration"].is_null(), method == "dopri5");
            steps.push(v["integration"]["used"].as_f64());
        }
    }
    // refused: noisy maps have no dopri5; the reference is a map's alone; ensembles take no method
    let refused: &[(&[&str], &str)] = &[
        (
            &["phase-diagram", "--noise-r", "0.01", "--method", "dopri5", "--nx", "2", "--ny", "2"],
            "--method: dopri5 is not allowed",
        ),
        (&["classify", "--noise-t", "0.01", "--method", "dopri5"], "--method: dopri5 is not allowed"),
        (&["classify", "--method", "reference"], "--method: 'reference' is not allowed"),
        (&["trajectory", "--method", "reference"], "--method: 'reference' is not allowed"),
        (&["ensemble", "--method", "rk4"], "--method: unknown flag"),
        (&["fraction-map", "--method", "euler"], "--method: 'euler' is not allowed"),
    ];
    for (args, expected) in refused {
        let (code, out, err) = rototaxis(args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(out.is_empty() && err.contains(expected), "{args:?}: {err}");
    }
}

#[test]
fn a_failed_run_exits_1_with_its_json_and_says_why() {
    // an escaping swimmer with a fixed step and no r_stop passes the radius its step is stable
    // to: a failure, exit 1, with the JSON up to there; with the default r_stop: an escape, exit 0
    let args = ["trajectory", "--m", "0.2", "--t", "200", "--r-stop", "none", "--method", "etdrk4", "--samples", "3"];
    let (code, out, err) = rototaxis(&args);
    assert_eq!(code, 1, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!(v["failure"].as_str().unwrap().contains("beyond which its fixed step is not stable"), "{v}");
    assert!(err.contains("the run failed"), "{err}");
    let v = json(&["trajectory", "--m", "0.2", "--t", "200", "--samples", "3"]);
    assert!(v["failure"].is_null());
    let t_esc = v["escaped"].as_f64().expect("the escape is stated");
    assert!(t_esc > 0.0 && t_esc < 200.0, "{t_esc}");
    assert_eq!(v["settings"]["r_stop"], 100.0, "the page's escape radius, max(100, 20 R_int)");
    // the page's reported point, a light swimmer: confined, not a blow-up counted as an escape
    let v = json(&["classify", "--m", "0.02", "--gamma-r", "0.3033", "--r0", "5", "--phi0", "0"]);
    assert_eq!(v["class"], "confined", "{v}");
    assert!(v["r_final"].as_f64().unwrap() < 50.0);
}

#[test]
fn the_sweep_script_of_the_docs_reads_a_merged_sweep() {
    // docs/examples/sweep.py (shown in docs/cli.md) on a small sweep made as its comment says:
    // two masses, each map in 4 shards, merged; its summary names each run's numbers
    let dir = std::env::temp_dir().join(format!("rototaxis-sweep-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut expected = Vec::new();
    for m in ["0.1", "0.2"] {
        let map = ["phase-diagram", "--m", m, "--nx", "12", "--ny", "10", "--t", "40"];
        let mut merge = vec!["merge".to_string()];
        for k in 1..=4 {
            let (code, out, err) = rototaxis(&[&map[..], &["--shard", &format!("{k}/4")]].concat());
            assert_eq!(code, 0, "{err}");
            let path = dir.join(format!("m{m}-{k}.json"));
            std::fs::write(&path, out).unwrap();
            merge.push(path.to_string_lossy().into_owned());
        }
        let (code, merged, err) = rototaxis(&merge.iter().map(String::as_str).collect::<Vec<_>>());
        assert_eq!(code, 0, "{err}");
        std::fs::write(dir.join(format!("m{m}.json")), &merged).unwrap();
        let v: serde_json::Value = serde_json::from_str(&merged).unwrap();
        expected.push(format!(
            "m = {m}: confined {:.4}, failed {}",
            v["confined_fraction"].as_f64().unwrap(),
            v["failed"]
        ));
    }
    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/examples/sweep.py");
    let out = Command::new("python3").arg(script).arg(&dir).output().expect("python3 runs");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let lines: Vec<String> = String::from_utf8_lossy(&out.stdout).lines().map(str::to_string).collect();
    assert_eq!(lines.len(), 2, "{lines:?}");
    for (line, want) in lines.iter().zip(&expected) {
        assert!(line.starts_with(want), "{line}\nexpected it to start with: {want}");
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn every_run_names_what_made_it_under_the_same_keys() {
    // a small run of every subcommand the contract lists
    let runs: &[&[&str]] = &[
        &["trajectory", "--t", "1", "--samples", "3"],
        &["phase-diagram", "--nx", "3", "--ny", "2", "--t", "1"],
        &["classify", "--t", "1"],
        &["ensemble", "--n", "4", "--t", "1", "--samples", "3", "--noise-r", "0.1"],
        &["limit-cycles"],
        &["stability"],
        &["transition", "--n", "20"],
        &["stability-curve", "--m-list", "0.1,0.2", "--t", "5"],
        &["stability-map", "--nx", "3", "--ny", "2"],
        &["fraction-map", "--nx", "3", "--ny", "2", "--ic-n", "2", "--t", "1"],
        &["overdamped", "--model", "overdamped", "--m", "2", "--v0", "1"],
        &["linear-accuracy", "--m", "2", "--v0", "1", "--gamma-r", "1"],
        &["accuracy-map", "--m", "2", "--v0", "1", "--gamma-r", "1", "--nx", "3", "--ny", "2"],
        &["portrait", "--m", "2", "--v0", "1", "--nr", "2", "--na", "3"],
        &["bench", "--n", "4", "--t", "1"],
        &["fit", "--data", "../public/fit-example.csv", "--free", "m,gamma_r", "--m", "0.15"],
    ];
    let listed: Vec<&str> = contract::KEYS.iter().map(|k| k.0).collect();
    assert_eq!(runs.iter().map(|r| r[0]).collect::<Vec<_>>(), listed, "every subcommand of the contract is run");
    let engine = json(&["schema"])["engine"].clone();
    assert!(engine.is_string());
    let optional = ["initial", "settings", "integration", "axes"];
    for (args, (name, keys)) in runs.iter().zip(contract::KEYS) {
        let v = json(args);
        let o = v.as_object().unwrap();
        for key in contract::ALWAYS.iter().chain(keys.iter()) {
            assert!(o.contains_key(*key), "{name}: no \"{key}\"");
        }
        // the list is exact: a key it does not give is not printed
        for key in optional.iter().filter(|k| !keys.contains(k)) {
            assert!(!o.contains_key(*key), "{name}: \"{key}\" is not in its list");
        }
        assert_eq!(v["engine"], engine, "{name}");
        assert!(["inertial", "overdamped"].contains(&v["model"].as_str().unwrap()), "{name}");
        let params = v["params"].as_object().unwrap();
        for key in ["mu", "l", "gamma_r", "v0", "omega"].iter().filter(|k| v["axes"].get(**k).is_none()) {
            assert!(params[*key].is_number(), "{name}: params.{key}");
        }
        // a scanned parameter is an axis, not a parameter; unused names parameters that are there
        if let Some(axes) = v["axes"].as_object() {
            assert!(!axes.is_empty(), "{name}");
            for axis in axes.keys() {
                assert!(!params.contains_key(axis), "{name}: {axis} is both an axis and a parameter");
            }
        }
        for u in v["unused"].as_array().unwrap() {
            assert!(params.contains_key(u.as_str().unwrap()), "{name}: unused {u} is not a parameter");
        }
        if keys.contains(&"initial") {
            for key in ["r0", "theta0", "phi0", "init_velocity"] {
                assert!(v["initial"].get(key).is_some(), "{name}: initial.{key}");
            }
        }
        if let Some(step) = v.get("integration").filter(|s| s.is_object()) {
            assert!(step["used"].as_f64().unwrap() > 0.0, "{name}: {step}");
        }
    }
    // the overdamped model does not read γ, a noise-free run not its seed
    let od = json(&["overdamped", "--m", "2", "--v0", "1"]);
    assert_eq!(od["unused"], serde_json::json!(["gamma", "seed", "noise_t", "noise_r"]));
    let noisy = json(&["classify", "--t", "1", "--noise-t", "0.01"]);
    assert_eq!(noisy["unused"], serde_json::json!([]));
    // the axes are the run's: a plane's values, the map's cell centres
    let pd = json(&["phase-diagram", "--nx", "4", "--ny", "2", "--t", "1", "--r-min", "0", "--r-max", "10"]);
    assert_eq!(pd["axes"]["R_int"], serde_json::json!([2.5, 7.5]));
    assert_eq!(pd["axes"]["phi_int"].as_array().unwrap().len(), 4);
    let plane = json(&["stability-map", "--nx", "3", "--ny", "2", "--g-min", "0.2", "--g-max", "0.4"]);
    assert_eq!(plane["axes"]["gamma"], serde_json::json!([0.2, 0.4]));
    // v0 = 1/γ follows the axis in paper units: it is scanned too, so not a parameter
    assert!(plane["params"].get("v0").is_none() && plane["params"].get("gamma").is_none(), "{plane}");
}

/// A file in the test's scratch directory with `text`.
fn scratch_file(name: &str, text: &str) -> String {
    let dir = std::env::temp_dir().join(format!("rototaxis-fit-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path.to_string_lossy().into_owned()
}

#[test]
fn fit_prints_the_estimates_their_errors_the_fate_and_the_link() {
    // both models: m is fixed (the overdamped model sees m and gamma_r only as kappa0)
    let v = json(&[
        "fit",
        "--data",
        "../public/fit-example.csv",
        "--model",
        "both",
        "--free",
        "gamma_r,v0",
        "--m",
        "0.15",
        "--gamma-r",
        "0.25",
    ]);
    let fits = v["fits"].as_array().unwrap();
    assert_eq!(fits.len(), 2);
    let inertial = &fits[0];
    assert_eq!(inertial["model"], "inertial");
    // the example's truth (its header): m = 0.15, gamma_r = 0.2, v0 = 2
    for (name, truth) in [("gamma_r", 0.2), ("v0", 2.0)] {
        let (est, se) =
            (inertial["estimates"][name].as_f64().unwrap(), inertial["standard_errors"][name].as_f64().unwrap());
        assert!((est - truth).abs() < 4.0 * se && se > 0.0, "{name}: {est} ± {se}");
        assert!((inertial["correlation"][name][name].as_f64().unwrap() - 1.0).abs() < 1e-12);
    }
    assert!((inertial["sigma"].as_f64().unwrap() - 0.02).abs() < 0.004, "{}", inertial["sigma"]);
    assert!((inertial["sigma_phi"].as_f64().unwrap() - 0.05).abs() < 0.01, "{}", inertial["sigma_phi"]);
    assert_eq!(inertial["converged"], true);
    assert_eq!(inertial["residuals"]["x"].as_array().unwrap().len(), 301);
    assert_eq!(inertial["fitted"]["phi"].as_array().unwrap().len(), 301);
    // the example swimmer is Fig. 5's confined one: on the stable circle B+
    assert_eq!(inertial["outcome"]["class"], "confined");
    assert_eq!(inertial["outcome"]["circle"]["branch"], "B+");
    assert_eq!(inertial["outcome"]["circle"]["stable"], true);
    let link = inertial["page_link"].as_str().unwrap();
    assert!(link.starts_with("?v=1&model=inertial&pu=0&m=0.1") && link.contains("&iv=rest"), "{link}");
    // the inertial model made the track: both criteria say so, and the overdamped model does
    // not follow it (its σ far above the track's own noise), which is no failure beside it
    assert_eq!((fits[1]["follows_track"].as_bool(), fits[1]["termination"].as_str()), (Some(false), Some("Misfit")));
    assert!(v["failure"].is_null(), "{}", v["failure"]);
    assert_eq!(v["preferred"]["bic"], "inertial");
    assert_eq!(v["preferred"]["aic"], "inertial");
    assert_eq!(v["data"]["ignored_columns"].as_array().unwrap().len(), 0);
    // a column it does not read is named
    let path = scratch_file(
        "extra.csv",
        "t,x,y,frame\n0,2.5,0,1\n0.1,2.52,0.06,2\n0.2,2.57,0.21,3\n0.3,2.64,0.44,4\n0.4,2.7,0.73,5\n",
    );
    // (five made-up points that no overdamped path follows: the fit says so, exit 1, and the
    // JSON is printed all the same)
    let (code, out, _) = rototaxis(&["fit", "--data", &path, "--free", "v0", "--model", "overdamped"]);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["data"]["ignored_columns"], serde_json::json!(["frame"]));
    assert_eq!((code, v["fits"][0]["termination"].as_str()), (1, Some("Misfit")), "{}", v["failure"]);
    assert!(v["failure"].as_str().unwrap().contains("does not follow the track"), "{}", v["failure"]);
}

#[test]
fn fit_with_process_noise_adds_the_kalman_filters_estimates() {
    // the example is noise-free in its motion: D_t and D_r come out small, σ stays the measured one
    let v = json(&[
        "fit",
        "--data",
        "../public/fit-example.csv",
        "--free",
        "m,gamma_r",
        "--m",
        "0.15",
        "--process-noise",
        "on",
    ]);
    let pn = &v["fits"][0]["process_noise"];
    assert!(pn["noise_t"].as_f64().unwrap() < 1e-3, "{pn}");
    assert!(pn["noise_r"].as_f64().unwrap() < 1e-2, "{pn}");
    assert!((pn["sigma"].as_f64().unwrap() - 0.02).abs() < 0.005, "{pn}");
    assert!(pn["estimates"]["m"].is_number() && pn["estimate_errors"]["gamma_r"].is_number(), "{pn}");
    let (code, _, err) =
        rototaxis(&["fit", "--data", "../public/fit-example.csv", "--free", "m", "--process-noise", "yes"]);
    assert_eq!(code, 2);
    assert!(err.contains("--process-noise: 'yes' is not allowed: on or off"), "{err}");
}

#[test]
fn fit_refuses_a_bad_file_in_one_line_naming_the_row_and_the_problem() {
    let cases = [
        ("empty.csv", "", "the file is empty"),
        ("nocol.csv", "t,x\n0,1\n", "no column y"),
        ("nan.csv", "t,x,y\n0,1,2\n0.1,abc,2\n", "row 3"),
        ("order.csv", "t,x,y\n0,1,2\n0.2,1,2\n0.1,1,2\n", "row 4"),
        ("few.csv", "t,x,y\n0,1,2\n0.1,1,2\n0.2,1,2\n", "too few"),
    ];
    for (name, text, says) in cases {
        let path = scratch_file(name, text);
        let (code, _, err) = rototaxis(&["fit", "--data", &path, "--free", "m,gamma_r"]);
        assert_eq!((code, err.lines().count()), (2, 1), "{name}: {err}");
        assert!(err.contains(says), "{name}: {err}");
    }
    let (code, _, err) = rototaxis(&["fit", "--data", "no-such-file.csv", "--free", "m"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--data: cannot read 'no-such-file.csv'"), "{err}");
    // free parameters the track cannot tell apart, named with the combination it can fit
    let (code, _, err) = rototaxis(&["fit", "--data", "../public/fit-example.csv", "--free", "m,gamma,gamma_r"]);
    assert_eq!((code, err.lines().count()), (2, 1), "{err}");
    assert!(err.starts_with("rototaxis: --free: m, gamma and gamma_r"), "{err}");
    let (code, _, err) = rototaxis(&["fit", "--data", "../public/fit-example.csv", "--free", "m,nu"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("nu"), "{err}");
    // the initial condition is fitted, not given
    let (code, _, err) = rototaxis(&["fit", "--data", "../public/fit-example.csv", "--free", "m", "--r0", "3"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--r0 applies to runs from an initial condition"), "{err}");
}
