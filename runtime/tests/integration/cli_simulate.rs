//! `bikedyn eom` and `bikedyn simulate`: the JSON and CSV contracts, and bad input refused
//! with the reason.

use crate::common::{ScratchDir, ScratchFile, failure, json, number, rider_lean_toml, success};
use serde_json::Value;

const COLUMNS: [&str; 11] =
    ["t", "x", "y", "yaw", "lean", "pitch", "steer", "lean_rate", "steer_rate", "speed", "energy"];

#[test]
fn eom_gives_the_accelerations_and_the_dependent_quantities() {
    let args =
        ["eom", "--lean", "0.1", "--steer", "0", "--lean-rate", "0", "--steer-rate", "0", "--speed", "5", "--json"];
    let eom = json(&args);
    for key in ["pitch", "lean_acc", "steer_acc", "speed_rate", "yaw_rate", "pitch_rate", "front_wheel_rate"] {
        assert!(eom[key].is_number(), "`{key}` missing in {eom}");
    }
    // Leaning right from upright, the bicycle falls further right and steers into the lean.
    assert!(number(&eom, "lean_acc") > 0.0 && number(&eom, "steer_acc") > 0.0, "{eom}");
    assert!(number(&eom, "speed_rate").abs() < 1e-12, "{eom}");
    assert!((number(&eom, "rear_wheel_rate") + 5.0 / 0.3).abs() < 1e-12, "{eom}");
    assert_eq!(eom["units"]["lean_acc"], "rad/s²");
    // Upright with no steer the pitch is zero; leaning and steering it is not.
    assert_eq!(number(&eom, "pitch"), 0.0);
    let steered = json(&["eom", "--lean", "0.1", "--steer", "0.3", "--speed", "5", "--json"]);
    assert!(number(&steered, "pitch").abs() > 1e-4, "{steered}");
    let text = success(&["eom", "--lean", "0.1", "--speed", "5"]);
    assert!(text.contains("lean_acc") && text.contains("rad/s²"), "{text}");
}

#[test]
fn simulate_json_has_one_array_per_column_and_a_summary() {
    let out = json(&["simulate", "--speed", "5", "--lean-rate", "0.5", "--duration", "1", "--step", "0.1", "--json"]);
    for name in COLUMNS {
        let values = out[name].as_array().unwrap_or_else(|| panic!("`{name}` is not an array"));
        assert_eq!(values.len(), 11, "{name}");
    }
    let t: Vec<f64> = out["t"].as_array().expect("t").iter().map(|x| x.as_f64().expect("number")).collect();
    assert!(t.iter().enumerate().all(|(k, &t)| (t - 0.1 * k as f64).abs() < 1e-12), "{t:?}");
    let summary = &out["summary"];
    assert_eq!(summary["fell_over"], false);
    assert!(summary["fall_time"].is_null() && summary["fall_cause"].is_null());
    for key in ["max_constraint_residual", "energy_drift", "relative_energy_drift", "accepted_steps", "evaluations"] {
        assert!(summary[key].is_number(), "`{key}` missing in {summary}");
    }
    assert_eq!(summary["tolerances"]["relative"].as_f64(), Some(1e-10));
    assert_eq!(out["units"]["lean"], "rad");
}

#[test]
fn simulate_csv_has_the_columns_and_the_summary_as_comments() {
    let text = success(&[
        "simulate",
        "--speed",
        "4",
        "--steer-torque",
        "0.5",
        "--pulse",
        "2,0.2,0.1",
        "--duration",
        "0.5",
        "--csv",
    ]);
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some(COLUMNS.join(",").as_str()));
    let rows: Vec<&str> = lines.clone().take_while(|l| !l.starts_with('#')).collect();
    assert_eq!(rows.len(), 51);
    assert!(
        rows.iter().all(|r| r.split(',').count() == COLUMNS.len() && r.split(',').all(|x| x.parse::<f64>().is_ok()))
    );
    let comments: Vec<&str> = lines.filter(|l| l.starts_with('#')).collect();
    assert!(comments.iter().any(|l| l.contains("fell over: no")), "{comments:?}");
    assert!(comments.iter().any(|l| l.contains("tolerances")), "{comments:?}");
    assert!(text.trim_end().lines().last().is_some_and(|l| l.starts_with('#')));
}

#[test]
fn a_steer_torque_pulse_turns_the_bicycle() {
    let column = |out: &Value, name: &str| -> Vec<f64> {
        out[name].as_array().expect("array").iter().map(|x| x.as_f64().expect("number")).collect()
    };
    let base = ["simulate", "--speed", "5", "--duration", "3", "--step", "0.05", "--json"];
    let still = json(&base);
    assert!(column(&still, "yaw").iter().all(|y| y.abs() < 1e-12));
    let mut pushed = base.to_vec();
    pushed.extend(["--pulse", "1,0.5,0.2"]);
    let pushed = json(&pushed);
    let yaw = column(&pushed, "yaw");
    let t = column(&pushed, "t");
    // Nothing happens before the pulse; afterwards the heading has changed.
    assert!(t.iter().zip(&yaw).filter(|(t, _)| **t <= 0.5).all(|(_, y)| y.abs() < 1e-12));
    assert!(yaw.last().expect("samples").abs() > 1e-3, "{yaw:?}");
}

#[test]
fn other_models_take_their_own_coordinates_and_inputs_by_name() {
    let path = ScratchFile::new("rider-lean.toml", rider_lean_toml());
    let file = path.to_str().expect("UTF-8 path");
    let out = json(&[
        "simulate",
        "--model",
        "rider_lean",
        "--params",
        file,
        "--speed",
        "5",
        "--set",
        "rider_lean=0.05",
        "--input",
        "hip_torque=0.5",
        "--duration",
        "1",
        "--step",
        "0.5",
        "--json",
    ]);
    let hip: Vec<f64> = out["rider_lean"]
        .as_array()
        .expect("a rider_lean column")
        .iter()
        .map(|x| x.as_f64().expect("number"))
        .collect();
    assert_eq!(hip[0], 0.05);
    assert!(hip[2] != 0.05, "{hip:?}");
    assert!(out["rider_lean_rate"].is_array(), "{out}");
}

/// The "t" column of a `simulate --json` run.
fn times(args: &[&str]) -> Vec<f64> {
    let out = json(args);
    out["t"].as_array().expect("t").iter().map(|x| x.as_f64().expect("number")).collect()
}

#[test]
fn the_series_ends_at_the_duration_whatever_the_step() {
    let base = ["simulate", "--speed", "5", "--lean-rate", "0.5", "--json", "--duration"];
    let with = |extra: &[&str]| times(&[base.as_slice(), extra].concat());
    let t = with(&["1", "--step", "0.3"]);
    assert_eq!(t.len(), 5, "{t:?}");
    assert_eq!(t.last(), Some(&1.0));
    assert_eq!(with(&["1", "--step", "10"]), [0.0, 1.0]);
    assert_eq!(with(&["0", "--step", "0.1"]), [0.0]);
    // A pulse edge on the end, and pulses too short to resolve, change nothing of the grid.
    assert_eq!(with(&["0.7", "--step", "0.1", "--pulse", "1,0.3,0.4"]).len(), 8);
    assert_eq!(with(&["1", "--pulse", "1,0.5,1e-16"]).len(), 101);
    let late = json(&["simulate", "--speed", "5", "--duration", "1", "--pulse", "1,2,1", "--json"]);
    assert_eq!(late["summary"]["inputs_applied"], false, "a pulse after the end does not act");
}

#[test]
fn standing_still_gives_no_nan() {
    let out = json(&["simulate", "--speed", "0", "--duration", "1", "--json"]);
    assert!(out["summary"]["relative_energy_drift"].is_null(), "no kinetic energy to compare with");
    let text = success(&["simulate", "--speed", "0", "--lean", "0.1", "--duration", "3", "--csv"]);
    assert!(!text.contains("NaN") && !text.contains("inf"), "{text}");
    assert!(text.contains("fell over: yes"), "standing still it falls");
}

#[test]
fn set_gives_a_speed_its_value() {
    let eom = json(&["eom", "--speed", "5", "--set", "rear_wheel_rate=-10", "--json"]);
    assert_eq!(number(&eom, "rear_wheel_rate"), -10.0);
    assert!((number(&eom, "speed") - 3.0).abs() < 1e-12, "{eom}");
    let eom = json(&["eom", "--speed", "5", "--lean-rate", "1", "--set", "lean_rate=2", "--json"]);
    assert_eq!(number(&eom, "lean_rate"), 2.0);
}

#[test]
fn a_fall_is_reported_and_stops_the_series() {
    let out = json(&["simulate", "--speed", "3", "--lean-rate", "0.5", "--duration", "10", "--json"]);
    let summary = &out["summary"];
    assert_eq!(summary["fell_over"], true);
    assert!(summary["fall_cause"] == "lean" || summary["fall_cause"] == "steer", "{summary}");
    let fall = number(summary, "fall_time");
    assert!(fall > 0.5 && fall < 5.0, "{summary}");
    let t = out["t"].as_array().expect("t");
    assert_eq!(t.last().and_then(Value::as_f64), Some(fall), "the fall is the last sample");
    assert_eq!(number(summary, "end_time"), fall);
    let text = success(&["simulate", "--speed", "3", "--lean-rate", "0.5", "--duration", "10"]);
    assert!(text.contains("fell over: yes"), "{text}");
}

#[test]
fn the_plot_is_an_svg_of_lean_and_steer() {
    let dir = ScratchDir::new("simulate-plot");
    let path = dir.join("simulate.svg");
    let path_text = path.to_str().expect("UTF-8 path");
    success(&["simulate", "--speed", "3", "--lean-rate", "0.5", "--duration", "5", "--plot", path_text]);
    let svg = std::fs::read_to_string(&path).expect("the plot was written");
    assert!(svg.starts_with("<svg") && svg.contains("time t (s)") && svg.contains("lean") && svg.contains("fell at"));
}

#[test]
fn bad_input_is_refused_with_the_reason() {
    let cases: [(&[&str], &str); 13] = [
        (&["simulate", "--speed", "NaN", "--duration", "1"], "speed: must be a finite number"),
        (&["simulate", "--speed", "inf", "--duration", "1"], "speed: must be a finite number"),
        (&["simulate", "--speed", "5", "--duration", "-1"], "duration: must be ≥ 0 s"),
        (&["simulate", "--speed", "5", "--duration", "1", "--step", "0"], "step: must be > 0 s"),
        (&["simulate", "--speed", "5", "--duration", "1", "--step", "-0.1"], "step: must be > 0 s"),
        (
            &["simulate", "--speed", "5", "--duration", "1", "--lean", "2"],
            "lean: 2 rad is unreachable: beyond a right angle",
        ),
        (&["eom", "--speed", "5", "--lean", "-1.6"], "lean: -1.6 rad is unreachable"),
        (
            &["simulate", "--speed", "5", "--duration", "1", "--pulse", "1,2"],
            "--pulse `1,2`: expected AMP,START,DURATION",
        ),
        (&["simulate", "--speed", "5", "--duration", "1", "--lean", "1.2"], "beyond the fall limit"),
        (
            &["simulate", "--speed", "5", "--duration", "1", "--steer-limit", "2"],
            "steer limit: must be in (0, π/2) rad",
        ),
        (
            &["simulate", "--speed", "5", "--duration", "1", "--rtol", "0"],
            "relative tolerance: must be a number above 0",
        ),
        (
            &["simulate", "--speed", "5", "--duration", "1", "--atol", "-1"],
            "absolute tolerance: must be a number above 0",
        ),
        (&["simulate", "--speed", "5", "--duration", "1", "--step", "1e-7"], "step: 1.000e7 samples; at most 1000000"),
    ];
    for (args, expected) in cases {
        let stderr = failure(args);
        assert!(stderr.contains(expected), "{args:?}: `{expected}` missing from: {stderr}");
    }
    let stderr = failure(&["eom", "--speed", "5", "--set", "nope=1"]);
    assert!(stderr.contains("`nope` is not a coordinate of `whipple`") && stderr.contains("lean_rate"), "{stderr}");
    let stderr = failure(&["eom", "--speed", "5", "--input", "hip_torque=1"]);
    assert!(stderr.contains("hip_torque: not an input of `whipple`"), "{stderr}");
    let stderr = failure(&["simulate", "--speed", "5", "--duration", "1", "--set", "pitch=0.1"]);
    assert!(stderr.contains("pitch: is fixed by the contact constraints"), "{stderr}");
    // A lean the geometry cannot reach with the wheels on the ground.
    let stderr = failure(&["eom", "--speed", "5", "--lean", "1.55", "--steer", "1.5"]);
    assert!(stderr.contains("no contact configuration") || stderr.contains("singular"), "{stderr}");
}
