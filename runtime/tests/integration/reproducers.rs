//! The reliability findings on the input side, one test each: caps on speeds, durations, work
//! and file sizes; outputs that stay meaningful at the edges; parameter sets and geometry files
//! that no bicycle can have refused by name, implausible ones analysed with a warning.

use std::path::Path;

use crate::common::{ScratchFile, benchmark_toml, bikedyn, failure, json, rejected};
use serde_json::Value;

const NOMINAL: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/data/nominal-bicycle.toml");

fn scratch(name: &str, contents: &str) -> ScratchFile {
    ScratchFile::new(name, contents)
}

/// The benchmark parameter file with `name`'s value replaced.
fn benchmark_with(name: &str, value: &str) -> ScratchFile {
    let text = benchmark_toml();
    let line = text.lines().find(|l| l.starts_with(&format!("{name} = "))).expect("the parameter is in the file");
    scratch(&format!("{name}-{value}.toml"), &text.replacen(line, &format!("{name} = {value}"), 1))
}

/// The nominal geometry file with `old` (once in it) replaced by `new`.
fn nominal_with(name: &str, old: &str, new: &str) -> ScratchFile {
    let text = std::fs::read_to_string(NOMINAL).unwrap();
    assert_eq!(text.matches(old).count(), 1, "`{old}` must occur once");
    scratch(name, &text.replacen(old, new, 1))
}

/// Stderr of a failing run, which must be exactly one `error: …` line containing `expected`.
fn one_error(stderr: &str, expected: &str) {
    let lines: Vec<&str> = stderr.lines().collect();
    assert_eq!(lines.len(), 1, "one line expected: {stderr}");
    assert!(lines[0].starts_with("error: "), "{stderr}");
    assert!(lines[0].contains(expected), "`{expected}` missing: {stderr}");
}

fn path(p: &Path) -> &str {
    p.to_str().unwrap()
}

#[test]
fn every_speed_option_is_capped_at_10000_m_s_and_refuses_subnormal_speeds() {
    for (args, expected) in [
        (
            &["simulate", "--speed", "1e6", "--lean-rate", "0.5", "--duration", "2"][..],
            "speed: must be at most 10000 m/s",
        ),
        (&["eom", "--speed", "-10000.5"], "speed: must be at most 10000 m/s in magnitude"),
        (&["eom", "--speed", "1e-320"], "speed: must be a finite number, 0 or at least 2.2250738585072014e-308"),
        (&["simulate", "--speed", "5", "--lean-rate", "1e-310", "--duration", "1"], "lean_rate: must be a finite"),
        (&["eig", "--speeds", "0:1:5e-324"], "STEP must be 0 or at least 2.2250738585072014e-308"),
        (&["eig", "--speeds", "1e-320:1:0.1"], "START must be 0 or at least"),
    ] {
        one_error(&failure(args), expected);
    }
    for option in ["--check-speed", "--max-speed"] {
        for bad in ["1e-320", "10001", "40000km/h"] {
            one_error(&rejected(&["stability", option, bad]), "is not a speed");
        }
    }
    one_error(&rejected(&["design", "--weave-below", "1e-310"]), "is not a speed");
    // Malformed command lines are one line too, naming what is missing.
    one_error(&rejected(&["simulate", "--speed", "5"]), "required arguments were not provided: --duration <T>");
    // The largest accepted speeds still work.
    json(&["eom", "--speed", "10000", "--json"]);
    json(&["stability", "--check-speed", "10000", "--json"]);
}

#[test]
fn sweeps_are_capped_in_points_times_the_highest_speed() {
    let stderr =
        failure(&["sweep", "--vary", "w", "--from", "0.9", "--to", "1.2", "--steps", "51", "--max-speed", "10000"]);
    one_error(&stderr, "more than the cap of 5e5: use fewer steps or a lower --max-speed");
    one_error(
        &failure(&["sweep", "--vary", "w", "--from", "0.9", "--to", "1.2", "--steps", "25001"]),
        "the cap of 5e5",
    );
}

#[test]
fn simulations_are_capped_in_duration_and_a_tiny_one_keeps_t_0() {
    one_error(&failure(&["simulate", "--speed", "5", "--duration", "3601"]), "duration: must be at most 3600 s");
    one_error(&failure(&["simulate", "--speed", "5", "--duration", "1e-320"]), "duration: must be a finite number");
    let out = json(&["simulate", "--speed", "5", "--duration", "1e-300", "--json"]);
    assert_eq!(out["t"], serde_json::json!([0.0, 1e-300]));
    assert_eq!(out["summary"]["end_time"], 1e-300);
}

#[test]
fn the_relative_energy_drift_is_null_with_a_reason_where_it_would_measure_round_off() {
    let creeping = json(&["simulate", "--speed", "1e-9", "--steer-rate", "1e-9", "--duration", "1", "--json"]);
    let summary = &creeping["summary"];
    assert!(summary["relative_energy_drift"].is_null(), "{summary}");
    let reason = summary["relative_energy_drift_unavailable"].as_str().unwrap();
    assert!(reason.contains("is below 1e-6 of the energy scale") && reason.contains("round-off"), "{reason}");
    let standing = json(&["simulate", "--speed", "0", "--duration", "1", "--json"]);
    assert_eq!(standing["summary"]["relative_energy_drift_unavailable"], "the initial kinetic energy is zero");
    let riding = json(&["simulate", "--speed", "5", "--lean-rate", "0.5", "--duration", "1", "--json"]);
    let drift = riding["summary"]["relative_energy_drift"].as_f64().expect("a number when it rides");
    assert!(drift < 1e-10, "{drift}");
    assert!(riding["summary"]["relative_energy_drift_unavailable"].is_null());
}

#[test]
fn every_command_validates_a_parameter_set_alike() {
    let overflowing = benchmark_with("mF", "1e308");
    let below_ground = benchmark_with("zB", "0.9");
    for (file, expected) in [
        (&overflowing, "overflows"),
        (&below_ground, "zB = 0.9: the rear frame mass centre is 0.8999999999999999 m below"),
    ] {
        let messages: Vec<String> = [
            &["matrices", "--params"][..],
            &["stability", "--params"],
            &["eig", "--params"],
            &["eom", "--speed", "5", "--params"],
            &["simulate", "--speed", "5", "--duration", "1", "--params"],
        ]
        .iter()
        .map(|args| {
            let mut args = args.to_vec();
            args.push(path(file));
            let stderr = failure(&args);
            one_error(&stderr, expected);
            stderr
        })
        .collect();
        assert!(messages.iter().all(|m| *m == messages[0]), "{messages:?}");
    }
}

#[test]
fn impossible_parameter_values_are_errors_naming_the_parameter() {
    for (name, value, expected) in [
        ("rR", "1e-100", "IRyy = 0.12: the rear wheel axial moment must not exceed mR·rR²"),
        ("rR", "1.9", "rR = 1.9: the rear wheel and the front wheel overlap"),
        ("zH", "0.0", "zH = 0.0: the front frame mass centre is"),
        ("mB", "1e-320", "mB = 1e-320: a subnormal number"),
        ("IHxz", "-4e-310", "IHxz = -4e-310: a subnormal number"),
    ] {
        let file = benchmark_with(name, value);
        one_error(&failure(&["eom", "--speed", "5", "--params", path(&file)]), expected);
    }
}

#[test]
fn implausible_values_are_analysed_with_a_warning_and_refused_with_strict() {
    for (name, value, range) in
        [("g", "1e6", "[0.1, 100] m/s²"), ("c", "1000", "[-2, 2] m"), ("w", "1e6", "[0.1, 10] m")]
    {
        let file = benchmark_with(name, value);
        let output = bikedyn(&["matrices", "--json", "--params", path(&file)]);
        assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(stderr.starts_with("warning: ") && stderr.contains(&format!("plausible range {range}")), "{stderr}");
        let out: Value = serde_json::from_slice(&output.stdout).unwrap();
        assert!(out["warnings"].to_string().contains(&format!("{name} = ")), "{out}");
        one_error(&failure(&["matrices", "--strict", "--params", path(&file)]), "outside the plausible range");
    }
}

#[test]
fn a_malformed_negative_or_non_finite_uncertainty_is_an_error() {
    // The benchmark file in BicycleParameters' text format: no comments.
    let text: String = benchmark_toml()
        .lines()
        .map(|line| line.split('#').next().unwrap_or_default().trim())
        .filter(|line| !line.is_empty())
        .map(|line| format!("{line}\n"))
        .collect();
    for sigma in ["-0.01", "inf", "NaN", "abc", ""] {
        let file = scratch(&format!("sigma{sigma}.txt"), &text.replacen("w = 1.02", &format!("w = 1.02+/-{sigma}"), 1));
        one_error(&failure(&["stability", "--params", path(&file)]), "a finite standard uncertainty ≥ 0");
    }
}

#[test]
fn input_files_are_capped_at_1_mib() {
    for option in ["--params", "--geometry"] {
        one_error(&failure(&["stability", option, "/dev/zero"]), "larger than 1048576 bytes (1 MiB)");
    }
}

#[test]
fn geometry_files_are_checked_in_every_table() {
    let cases = [
        (
            "fractions.toml",
            "rider_fraction = 0.10",
            "rider_fraction = 0.0001",
            "the rider fractions sum to 0.9000999999999998, not 1 (within 1e-9)",
        ),
        (
            "points.toml",
            "\"rear_contact\",",
            "\"rear_contct\",",
            "[points]: `names` must be the method's 25 point names",
        ),
        ("paper.toml", "[3.59, 4.88]", "[4.88, 3.59]", "[paper]: `nominal_stable_speed_range` must be"),
        ("unknown.toml", "[study]", "[studdy]", "`studdy`: not a table of a geometry file"),
        ("twice.toml", "\"trail\", \"wheelbase\"]", "\"trail\", \"trail\"]", "[study]: `varied` lists `trail` twice"),
    ];
    for (name, old, new, expected) in cases {
        one_error(&failure(&["stability", "--geometry", path(&nominal_with(name, old, new))]), expected);
    }
    let text = std::fs::read_to_string(NOMINAL).unwrap();
    let elements: Vec<&str> = text.split("[[element]]").collect();
    let deleted = scratch("deleted.toml", &[&elements[..6], &elements[7..]].concat().join("[[element]]"));
    one_error(&failure(&["stability", "--geometry", path(&deleted)]), "element(s) 6 missing");

    let wide = nominal_with("wide.toml", "outer_radius = 0.016", "outer_radius = 11.0");
    let output = bikedyn(&["stability", "--json", "--geometry", path(&wide)]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(stderr.contains("outer_radius = 11 m is above the plausible 0.5 m"), "{stderr}");
}
