//! The CLI contract scripts rely on: JSON shapes, exit codes, and errors that name the file,
//! line and parameter.

use crate::common::{ScratchDir, ScratchFile, benchmark_toml, bikedyn, json, rejected as fails, rider_lean_toml};
use serde_json::Value;

/// A parameter file in a fresh temporary directory.
fn file(name: &str, contents: &str) -> ScratchFile {
    ScratchFile::new(name, contents)
}

#[test]
fn the_main_job_prints_the_stable_range_and_eigenvalues() {
    let out = bikedyn(&[]);
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("weave speed        4.292383 m/s"), "{text}");
    assert!(text.contains("capsize speed      6.024262 m/s"), "{text}");
    assert!(text.contains("Eigenvalues (1/s)"), "{text}");
}

#[test]
fn json_shapes() {
    let m = json(&["matrices", "--json"]);
    for key in ["M", "C1", "K0", "K2"] {
        assert_eq!(m[key].as_array().map(Vec::len), Some(2), "{key}");
    }
    assert!((m["M"][0][0].as_f64().unwrap() - 80.81722).abs() < 1e-12);
    let e = json(&["eig", "--speeds", "0:1:0.5", "--json"]);
    assert_eq!(e["speeds"], serde_json::json!([0.0, 0.5, 1.0]));
    assert_eq!(e["eigenvalues"].as_array().unwrap().len(), 3);
    assert_eq!(e["eigenvalues"][0].as_array().unwrap().len(), 4);
    let s = json(&["stability", "--json"]);
    for key in ["weave_speed", "capsize_speed", "weave_birth_speed", "stable_range", "stable_intervals"] {
        assert!(s.get(key).is_some(), "missing {key}");
    }
    let c = json(&["stability", "--check-speed", "10km/h", "--json"]);
    assert_eq!(c["self_stable"], Value::Bool(false));
    assert!((c["below_weave_by"].as_f64().unwrap() - (4.29238253634111 - 10.0 / 3.6)).abs() < 1e-9);
}

#[test]
fn bad_speed_grids_are_refused() {
    for grid in ["0:10", "0:10:0", "10:0:1", "0:x:1", "0:nan:1"] {
        let stderr = fails(&["eig", "--speeds", grid]);
        assert!(stderr.contains("--speeds"), "{grid}: {stderr}");
    }
}

#[test]
fn bad_parameter_files_name_the_file_line_and_parameter() {
    let base = benchmark_toml();
    let cases: [(&str, String, &[&str]); 5] = [
        ("nan.toml", base.replace("mB = 85.0", "mB = nan"), &["nan.toml", "mB"]),
        ("negative.toml", base.replace("mR = 2.0", "mR = -2.0"), &["mR", "> 0"]),
        ("inertia.toml", base.replace("IBxz = 2.4", "IBxz = 9.0"), &["IBxz", "positive semi-definite"]),
        ("unknown.toml", format!("{base}\nmZ = 1.0\n"), &["unknown.toml", "mZ"]),
        ("missing.toml", base.replace("IFyy = 0.28", ""), &["IFyy"]),
    ];
    for (name, contents, words) in cases {
        let path = file(name, &contents);
        let stderr = fails(&["stability", "--params", path.to_str().unwrap()]);
        for w in words {
            assert!(stderr.contains(w), "{name}: `{stderr}` should name `{w}`");
        }
    }
    let text = file("Bike.txt", "w = 1.02+/-0.01\nthis line is not a parameter\n");
    let stderr = fails(&["matrices", "--params", text.to_str().unwrap()]);
    assert!(stderr.contains("Bike.txt") && stderr.contains('2'), "{stderr}");
    let stderr = fails(&["stability", "--params", "/nonexistent/bike.toml"]);
    assert!(stderr.contains("/nonexistent/bike.toml"), "{stderr}");
}

#[test]
fn models_are_selected_by_name_and_missing_parameters_are_listed() {
    let list = json(&["models", "--json"]);
    let names: Vec<&str> = list["models"].as_array().unwrap().iter().map(|m| m["name"].as_str().unwrap()).collect();
    assert!(names.contains(&"whipple") && names.contains(&"rider_lean"), "{names:?}");
    for command in ["matrices", "eig", "stability"] {
        let stderr = fails(&[command, "--model", "rider_lean"]);
        assert!(stderr.contains("missing") && stderr.contains("mU") && stderr.contains("kP"), "{command}: {stderr}");
    }
    let stderr = fails(&["stability", "--model", "tandem"]);
    assert!(stderr.contains("unknown model `tandem`") && stderr.contains("whipple"), "{stderr}");

    let path = file("rider.toml", &rider_lean_toml());
    let p = path.to_str().unwrap();
    let e = json(&["eig", "--model", "rider_lean", "--params", p, "--speeds", "5:5:1", "--json"]);
    assert_eq!(e["eigenvalues"][0].as_array().unwrap().len(), 6, "2n eigenvalues for n = 3");
    let m = json(&["matrices", "--model", "rider_lean", "--params", p, "--json"]);
    assert_eq!(m["M"].as_array().unwrap().len(), 3);
    assert!(m["Ks"][2][2].as_f64().unwrap() == 1000.0 && m["C0"][2][2].as_f64().unwrap() == 50.0, "{m}");
    let s = json(&["stability", "--model", "rider_lean", "--params", p, "--json"]);
    assert!(s["weave_speed"].as_f64().unwrap() > 4.0);
}

#[test]
fn the_upper_body_and_the_hip_spring_are_validated() {
    let base = rider_lean_toml();
    let cases = [
        ("upper-mass.toml", ("mU = 30.0", "mU = -30.0"), ["mU = -30.0", "rider upper body mass must be > 0 kg"]),
        ("upper-inertia.toml", ("IUxz = 0.1", "IUxz = 5.0"), ["IUxz = 5.0", "upper body inertia tensor"]),
        ("stiffness.toml", ("kP = 1000.0", "kP = -1000.0"), ["kP = -1000.0", "stiffness must be ≥ 0 N m/rad"]),
        ("damping.toml", ("cP = 50.0", "cP = -50.0"), ["cP = -50.0", "damping must be ≥ 0 N m s/rad"]),
    ];
    for (name, (old, new), words) in cases {
        let path = file(name, &base.replace(old, new));
        let stderr = fails(&["stability", "--model", "rider_lean", "--params", path.to_str().unwrap()]);
        for w in std::iter::once(name).chain(words) {
            assert!(stderr.contains(w), "{name}: `{stderr}` should name `{w}`");
        }
    }
    // A free hip (no spring, no damper) is a physical model.
    let free = file("free-hip.toml", &base.replace("kP = 1000.0", "kP = 0.0").replace("cP = 50.0", "cP = 0.0"));
    let m = json(&["matrices", "--model", "rider_lean", "--params", free.to_str().unwrap(), "--json"]);
    assert_eq!(m["M"].as_array().map(Vec::len), Some(3), "{m}");
}

#[test]
fn parameter_sets_beyond_the_analysis_name_the_file() {
    let base = benchmark_toml();
    let cases: [(&str, String, &[&str]); 3] = [
        (
            "no-gravity.toml",
            base.replace("g = 9.81", "g = 0.0"),
            &["g = 0.0", "gravitational acceleration must be > 0"],
        ),
        ("upside-down.toml", base.replace("g = 9.81", "g = -9.81"), &["g = -9.81", "> 0 m/s²"]),
        ("huge.toml", base.replace("mB = 85.0", "mB = 1e300"), &["huge.toml", "overflows"]),
    ];
    for (name, contents, words) in cases {
        let path = file(name, &contents);
        let stderr = fails(&["stability", "--params", path.to_str().unwrap()]);
        for w in words {
            assert!(stderr.contains(w), "{name}: `{stderr}` should name `{w}`");
        }
        assert!(!stderr.contains("NaN") && !stderr.contains("inf"), "{name}: {stderr}");
    }
    // Finite parameters whose canonical matrices overflow.
    let path = file("overflowing.toml", &base.replace("mB = 85.0", "mB = 1.7e308").replace("zB = -0.9", "zB = -9.0"));
    for (command, words) in [("matrices", "M has entries that overflow"), ("stability", "M has a non-finite entry")] {
        let stderr = fails(&[command, "--params", path.to_str().unwrap()]);
        assert!(stderr.contains("overflowing.toml") && stderr.contains(words), "{command}: {stderr}");
    }
}

#[test]
fn empty_files_and_directories_are_refused_with_their_name() {
    let empty = file("empty.toml", "");
    let empty = empty.to_str().unwrap();
    let stderr = fails(&["matrices", "--params", empty]);
    assert!(stderr.contains(empty) && stderr.contains("missing parameters: w, c, lam"), "{stderr}");
    let stderr = fails(&["estimate", "--geometry", empty]);
    assert!(stderr.contains(empty) && stderr.contains("missing section [frame]"), "{stderr}");

    let dir = std::env::temp_dir();
    let dir = dir.to_str().unwrap();
    let cases = [
        ["stability", "--params", dir],
        ["estimate", "--geometry", dir],
        ["eig", "--plot", dir],
        ["eig", "--plot-modes", dir],
    ];
    for args in cases {
        let stderr = fails(&args);
        assert!(stderr.starts_with(&format!("error: {dir}: cannot ")), "{args:?}: {stderr}");
        assert_eq!(stderr.lines().count(), 1, "{args:?}: {stderr}");
    }
}

#[test]
fn option_values_out_of_range_name_the_option_and_what_it_expects() {
    let cases: [(&[&str], &str, &str); 12] = [
        (
            &["stability", "--max-speed", "-1"],
            "--max-speed",
            "`-1` is not a speed: expected a number from 0 to 10000 m/s",
        ),
        (&["stability", "--max-speed", "0"], "--max-speed", "must be above 0 m/s"),
        (&["stability", "--max-speed", "1e6"], "--max-speed", "from 0 to 10000 m/s"),
        (&["stability", "--check-speed", "-3"], "--check-speed", "`-3` is not a speed"),
        (&["stability", "--check-speed", "10 furlongs"], "--check-speed", "with a unit km/h, m/s or mph"),
        (&["design", "--weave-below", "-1"], "--weave-below", "`-1` is not a speed"),
        (&["sweep", "--vary", "c", "--from", "0", "--to", "1", "--steps", "1"], "--steps", "from 2 to 100000"),
        (&["sweep", "--vary", "c", "--from", "0", "--to", "1", "--steps", "-3"], "--steps", "a whole number"),
        (&["sweep", "--vary", "c", "--from", "0", "--to", "1", "--steps", "100000000000"], "--steps", "to 100000"),
        (
            &["sweep", "--vary", "c", "--from", "0", "--to", "1", "--steps", "3", "--max-speed", "-1"],
            "--max-speed",
            "is not a speed",
        ),
        (&["serve", "--port", "-1"], "--port", "expected a whole number from 0 to 65535"),
        (&["serve", "--port", "99999"], "--port", "expected a whole number from 0 to 65535"),
    ];
    for (args, option, expected) in cases {
        let stderr = fails(args);
        let first = stderr.lines().next().unwrap_or_default();
        assert!(first.contains(option) && first.contains(expected), "{args:?}: {stderr}");
    }
    for grid in ["0:1e300:1e299", "-2e4:0:1"] {
        let stderr = fails(&["eig", "--speeds", grid]);
        assert!(stderr.contains("--speeds") && stderr.contains("within ±10000 m/s"), "{grid}: {stderr}");
    }
}

#[test]
fn speeds_print_finite_eigenvalues_over_the_whole_range_analysed() {
    // Backwards and up to the highest speed analysed: four finite eigenvalues at every speed.
    let csv = String::from_utf8(bikedyn(&["eig", "--speeds", "-10000:10000:2500", "--csv"]).stdout).unwrap();
    let rows: Vec<&str> = csv.lines().skip(1).collect();
    assert_eq!(rows.len(), 9, "{csv}");
    for row in rows {
        let cells: Vec<f64> = row.split(',').map(|cell| cell.parse().unwrap()).collect();
        assert!(cells.len() == 9 && cells.iter().all(|x| x.is_finite()), "{row}");
    }
    let stderr = fails(&["eig", "--speeds", "-5:-1:1", "--plot", "backwards.svg"]);
    assert!(stderr.contains("--plot") && stderr.contains("must end above 0"), "{stderr}");
}

#[test]
fn a_checked_speed_above_the_maximum_speed_is_analysed() {
    // The benchmark is self-stable from 4.29 to 6.02 m/s: 5.5 m/s is, though above 5 m/s.
    let c = json(&["stability", "--max-speed", "5", "--check-speed", "5.5", "--json"]);
    assert_eq!(c["self_stable"], Value::Bool(true), "{c}");
    // Analysed up to 5.5 m/s only, the range has no end yet.
    assert_eq!(c["capsize_speed"], Value::Null, "{c}");
    let text =
        String::from_utf8(bikedyn(&["stability", "--max-speed", "18km/h", "--check-speed", "25km/h"]).stdout).unwrap();
    assert!(text.starts_with("No: 6.944 m/s (25.0 km/h) is above the capsize speed 6.024 m/s"), "{text}");
}

#[test]
fn matrices_of_a_model_with_joint_springs_show_its_full_equation() {
    let path = file("springs.toml", &rider_lean_toml());
    let text =
        String::from_utf8(bikedyn(&["matrices", "--model", "rider_lean", "--params", path.to_str().unwrap()]).stdout)
            .unwrap();
    assert!(text.contains("M q̈ + (v C1 + C0) q̇ + (g K0 + v² K2 + Ks) q = T"), "{text}");
    assert!(text.contains("\nC0:\n") && text.contains("\nKs:\n"), "{text}");
    let text = String::from_utf8(bikedyn(&["matrices"]).stdout).unwrap();
    assert!(text.contains("M q̈ + v C1 q̇ + (g K0 + v² K2) q = T") && !text.contains("C0"), "{text}");
}

/// `‖P(λ) x‖ / (‖P(λ)‖_F ‖x‖)` for P(λ) = M λ² + v C1 λ + g K0 + v² K2 from `matrices --json`
/// (the benchmark: g = 9.81 m/s², no C0 or Ks).
fn eigenproblem_residual(matrices: &Value, v: f64, (re, im): (f64, f64), x: &[(f64, f64)]) -> f64 {
    let entry = |name: &str, i: usize, j: usize| matrices[name][i][j].as_f64().unwrap();
    let mul = |a: (f64, f64), b: (f64, f64)| (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0);
    let square = mul((re, im), (re, im));
    let n = x.len();
    let (mut residual, mut norm, mut length) = (0.0, 0.0, 0.0);
    for i in 0..n {
        let mut row = (0.0, 0.0);
        for (j, &xj) in x.iter().enumerate() {
            let m = entry("M", i, j);
            let c = v * entry("C1", i, j);
            let k = 9.81 * entry("K0", i, j) + v * v * entry("K2", i, j);
            let p = (m * square.0 + c * re + k, m * square.1 + c * im);
            norm += p.0 * p.0 + p.1 * p.1;
            let px = mul(p, xj);
            row = (row.0 + px.0, row.1 + px.1);
        }
        residual += row.0 * row.0 + row.1 * row.1;
        length += x[i].0 * x[i].0 + x[i].1 * x[i].1;
    }
    (residual / (norm * length)).sqrt()
}

#[test]
fn eigenvectors_come_with_the_eigenvalues_when_asked() {
    let args = ["eig", "--speeds", "0:10:2.5", "--json"];
    let plain = json(&args);
    let with = json(&[&args[..], &["--vectors"]].concat());
    assert!(plain.get("eigenvectors").is_none(), "{plain}");
    assert_eq!((&with["speeds"], &with["eigenvalues"]), (&plain["speeds"], &plain["eigenvalues"]));
    let matrices = json(&["matrices", "--json"]);
    let vectors = with["eigenvectors"].as_array().expect("an array of speeds");
    assert_eq!(vectors.len(), 5);
    for (s, (at_speed, values)) in vectors.iter().zip(plain["eigenvalues"].as_array().unwrap()).enumerate() {
        let v = plain["speeds"][s].as_f64().unwrap();
        let (at_speed, values) = (at_speed.as_array().unwrap(), values.as_array().unwrap());
        assert_eq!(at_speed.len(), values.len(), "one eigenvector per eigenvalue");
        for (vector, value) in at_speed.iter().zip(values) {
            let pair = |p: &Value| (p[0].as_f64().unwrap(), p[1].as_f64().unwrap());
            let x: Vec<(f64, f64)> = vector.as_array().unwrap().iter().map(pair).collect();
            assert_eq!(x.len(), 2, "lean and steer: {vector}");
            assert!(x.contains(&(1.0, 0.0)) && x.iter().all(|a| a.0.hypot(a.1) <= 1.0 + 1e-15), "{vector}");
            let residual = eigenproblem_residual(&matrices, v, pair(value), &x);
            assert!(residual <= 1e-10, "v = {v}, λ = {value}: residual {residual:e}");
        }
    }

    let path = file("rider-vectors.toml", &rider_lean_toml());
    let e = json(&[
        "eig",
        "--model",
        "rider_lean",
        "--params",
        path.to_str().unwrap(),
        "--speeds",
        "5:5:1",
        "--json",
        "--vectors",
    ]);
    assert!(e["eigenvectors"][0].as_array().unwrap().iter().all(|x| x.as_array().unwrap().len() == 3), "{e}");

    let csv = String::from_utf8(bikedyn(&["eig", "--speeds", "0:10:5", "--csv", "--vectors"]).stdout).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    assert_eq!(header.len(), 1 + 4 * 2 + 4 * 2 * 2, "{csv}");
    assert_eq!(header[9..13], ["v1_lean_re", "v1_lean_im", "v1_steer_re", "v1_steer_im"], "{csv}");
    assert!(csv.lines().skip(1).all(|row| row.split(',').count() == header.len()), "{csv}");
    let table = String::from_utf8(bikedyn(&["eig", "--speeds", "5:5:1", "--vectors"]).stdout).unwrap();
    assert_eq!(table.lines().filter(|line| line.contains("lean") && line.contains("steer 1.0000∠   0.0°")).count(), 3);
}

#[test]
fn mode_shapes_are_plotted_with_the_mode_names() {
    let dir = ScratchDir::new("cli-modes");
    let path = dir.join("modes.svg");
    let out = bikedyn(&["eig", "--speeds", "0:10:1", "--plot-modes", path.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let svg = std::fs::read_to_string(&path).expect("the plot is written");
    assert!(svg.starts_with("<svg"), "{}", &svg[..100.min(svg.len())]);
    // Each label is the text of an SVG <text> element, on a line of its own.
    for label in ["weave", "capsize", "caster", "lean (solid)", "steer (dashed)"] {
        assert!(svg.lines().any(|line| line == label), "no label `{label}` in the plot");
    }
    let stderr = fails(&["eig", "--speeds", "5:5:1", "--plot-modes", path.to_str().unwrap()]);
    assert!(stderr.contains("--plot-modes") && stderr.contains("range of speeds"), "{stderr}");
}
