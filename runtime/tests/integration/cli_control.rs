//! `bikedyn control`, `bode`, `turn` and `--gain`: their JSON contracts, agreement between
//! commands, and errors for bad input.

use crate::common::{ScratchDir, failure, json, number, success};
use serde_json::Value;

fn pairs(value: &Value) -> Vec<(f64, f64)> {
    value.as_array().unwrap().iter().map(|p| (p[0].as_f64().unwrap(), p[1].as_f64().unwrap())).collect()
}

#[test]
fn control_at_10_kmh_needs_lean_rate_feedback_and_none_in_the_self_stable_range() {
    let answer = json(&["control", "--speed", "10km/h", "--gain-on", "steer_torque/lean_rate", "--json"]);
    let keys: Vec<&str> = answer.as_object().unwrap().keys().map(String::as_str).collect();
    assert_eq!(keys, ["input", "least_gain", "speed", "stabilising_gains", "state"]);
    assert_eq!((answer["input"].as_str(), answer["state"].as_str()), (Some("steer_torque"), Some("lean_rate")));
    assert!((number(&answer, "speed") - 10.0 / 3.6).abs() < 1e-15);
    let least = number(&answer, "least_gain");
    assert!(least < 0.0, "the rider steers into the lean: {answer}");
    assert_eq!(answer["stabilising_gains"], serde_json::json!([[null, least]]));
    // At the threshold the closed loop has a pair on the imaginary axis.
    let gain = format!("steer_torque/lean_rate={least}");
    let eig = json(&["eig", "--speeds", "2.7777777777777777:2.7777777777777777:1", "--gain", &gain, "--json"]);
    let max_re = pairs(&eig["eigenvalues"][0]).iter().fold(f64::NEG_INFINITY, |m, e| m.max(e.0));
    assert!(max_re.abs() <= 1e-9, "{eig}");

    let inside = json(&["control", "--speed", "5", "--gain-on", "steer_torque/lean_rate", "--json"]);
    assert_eq!(inside["least_gain"], 0.0);

    let rows = json(&["control", "--speeds", "1:18km/h:1", "--gain-on", "steer_torque/lean_rate", "--json"]);
    let rows = rows["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 5);
    assert_eq!(rows.last().unwrap()["least_gain"], 0.0, "{:?}", rows.last());
    let dir = ScratchDir::new("control");
    let plot = dir.join("control.svg");
    success(&[
        "control",
        "--speeds",
        "0.5:8:0.5",
        "--gain-on",
        "steer_torque/lean_rate",
        "--plot",
        plot.to_str().unwrap(),
    ]);
    assert!(std::fs::read_to_string(&plot).unwrap().contains("least stabilising gain"));
}

#[test]
fn gains_close_the_loop_of_stability_and_zero_gains_change_nothing() {
    let open = json(&["stability", "--json"]);
    let zero = json(&["stability", "--json", "--gain", "steer_torque/lean_rate=0", "--gain", "lean_torque/steer=0"]);
    assert_eq!(open, zero);
    let closed = json(&["stability", "--json", "--gain", "steer_torque/lean_rate=-50"]);
    assert!(number(&closed, "weave_speed") < 1.0, "{closed}");
    let check = json(&["stability", "--check-speed", "10km/h", "--json", "--gain", "steer_torque/lean_rate=-50"]);
    assert_eq!(check["self_stable"], true);
    let simulated = json(&[
        "simulate",
        "--speed",
        "2.78",
        "--lean-rate",
        "0.5",
        "--duration",
        "5",
        "--json",
        "--gain",
        "steer_torque/lean_rate=-50",
    ]);
    assert_eq!(simulated["summary"]["fell_over"], false);
    let hands_free = json(&["simulate", "--speed", "2.78", "--lean-rate", "0.5", "--duration", "5", "--json"]);
    assert_eq!(hands_free["summary"]["fell_over"], true);
}

#[test]
fn bode_poles_are_the_eigenvalues_of_eig() {
    for gains in [vec![], vec!["--gain", "steer_torque/lean_rate=-20"]] {
        let mut args = vec!["bode", "--speed", "3", "--input", "steer_torque", "--output", "lean", "--json"];
        args.extend(&gains);
        let bode = json(&args);
        let keys: Vec<&str> = bode.as_object().unwrap().keys().map(String::as_str).collect();
        assert_eq!(
            keys,
            [
                "denominator",
                "frequencies",
                "input",
                "magnitude",
                "magnitude_db",
                "numerator",
                "output",
                "phase_deg",
                "poles",
                "speed",
                "zeros"
            ]
        );
        assert_eq!(bode["frequencies"].as_array().unwrap().len(), 200);
        assert_eq!(bode["denominator"][0], 1.0);
        let mut eig_args = vec!["eig", "--speeds", "3:3:1", "--json"];
        eig_args.extend(&gains);
        let eig = json(&eig_args);
        for (pole, eigenvalue) in pairs(&bode["poles"]).iter().zip(pairs(&eig["eigenvalues"][0])) {
            assert!((pole.0 - eigenvalue.0).abs() <= 1e-10 && (pole.1 - eigenvalue.1).abs() <= 1e-10);
        }
        let phase: Vec<f64> = bode["phase_deg"].as_array().unwrap().iter().map(|p| p.as_f64().unwrap()).collect();
        assert!(phase.windows(2).all(|w| (w[1] - w[0]).abs() < 180.0), "the phase is continuous");
    }
    let dir = ScratchDir::new("bode");
    let plot = dir.join("bode.svg");
    success(&[
        "bode",
        "--speed",
        "10km/h",
        "--input",
        "steer_torque",
        "--output",
        "steer",
        "--plot",
        plot.to_str().unwrap(),
    ]);
    assert!(std::fs::read_to_string(&plot).unwrap().contains("phase (degrees)"));
}

#[test]
fn turns_report_their_steady_state_or_why_there_is_none() {
    let turn = json(&["turn", "--lean", "0.1", "--steer", "0.05", "--json"]);
    let keys: Vec<&str> = turn.as_object().unwrap().keys().map(String::as_str).collect();
    assert_eq!(
        keys,
        ["eigenvalues", "lean", "pitch", "radius", "speed", "steady", "steer", "steer_torque", "yaw_rate"]
    );
    assert_eq!(turn["steady"], true);
    assert_eq!(turn["eigenvalues"].as_array().unwrap().len(), 5);
    let none = json(&["turn", "--lean", "0.1", "--steer", "-0.05", "--json"]);
    assert_eq!(none["steady"], false);
    assert!(none["reason"].as_str().unwrap().contains("negative squared speed"), "{none}");
    let hands_free = json(&["turn", "--lean", "0.05", "--hands-free", "--max-speed", "30km/h", "--json"]);
    let speeds: Vec<f64> = hands_free["turns"].as_array().unwrap().iter().map(|t| number(t, "speed")).collect();
    assert!(!speeds.is_empty() && speeds.windows(2).all(|w| w[0] <= w[1]) && speeds.iter().all(|&v| v <= 30.0 / 3.6));
    for t in hands_free["turns"].as_array().unwrap() {
        assert_eq!(t["steer_torque"], 0.0);
    }
}

#[test]
fn bad_control_input_is_refused_by_name() {
    let cases: [(&[&str], &str); 9] = [
        (
            &["control", "--speed", "3", "--gain-on", "hip_torque/lean_rate"],
            "`hip_torque` is not an input of `whipple`",
        ),
        (&["control", "--speed", "3", "--gain-on", "steer_torque/pitch"], "`pitch` is not a state of `whipple`"),
        (&["control", "--speed", "3", "--gain-on", "steer_torque"], "expected INPUT/STATE"),
        (&["eig", "--gain", "steer_torque/lean_rate=inf"], "the gain K must be a finite number"),
        (&["simulate", "--speed", "3", "--duration", "1", "--gain", "steer_torque/lean_rate=nan"], "finite number"),
        (&["turn", "--lean", "1.6", "--steer", "0"], "|lean| < π/2 rad"),
        (&["turn", "--lean", "nan", "--hands-free"], "expected a finite angle"),
        (
            &["bode", "--speed", "3", "--input", "steer_torque", "--output", "lean", "--frequencies", "0:10:5"],
            "above 0 rad/s",
        ),
        (
            &["bode", "--speed", "3", "--input", "steer_torque", "--output", "pitch"],
            "`pitch` is not a canonical coordinate",
        ),
    ];
    for (args, expected) in cases {
        let stderr = failure(args);
        assert!(stderr.starts_with("error: ") && stderr.trim_end().lines().count() == 1, "{args:?}: {stderr}");
        assert!(stderr.contains(expected), "{args:?}: `{expected}` missing from {stderr}");
    }
}
