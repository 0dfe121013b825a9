//! Every command that takes `--model` on every generated model, the `cargo_bike` model's
//! added bodies validated by their spec names: nothing in the runtime is written for a model.

use serde_json::Value;

use crate::common::{ScratchFile, cargo_bike_toml, json, rejected, rider_lean_toml, success};

fn file(name: &str, contents: &str) -> ScratchFile {
    ScratchFile::new(name, contents)
}

/// A parameter file for each generated model other than the default, by name.
fn parameter_file(model: &str) -> ScratchFile {
    match model {
        "cargo_bike" => file("cargo.toml", &cargo_bike_toml()),
        "rider_lean" => file("rider.toml", &rider_lean_toml()),
        other => panic!("no parameter file for the model `{other}`: add one to this test"),
    }
}

#[test]
fn every_command_with_model_runs_on_every_generated_model() {
    let listed = json(&["models", "--json"]);
    let models: Vec<&Value> = listed["models"].as_array().unwrap().iter().collect();
    let name = |m: &Value| m["name"].as_str().unwrap().to_string();
    assert!(models.iter().any(|m| name(m) == "cargo_bike"), "{listed}");
    for entry in models.into_iter().filter(|m| name(m) != "whipple") {
        let model = entry["name"].as_str().unwrap();
        let params = parameter_file(model);
        let p = params.to_str().unwrap();
        let with = |args: &[&str]| -> Vec<String> {
            args.iter().map(ToString::to_string).chain(["--model", model, "--params", p].map(String::from)).collect()
        };
        let run = |args: &[&str]| {
            let args = with(args);
            json(&args.iter().map(String::as_str).collect::<Vec<_>>())
        };
        let m = run(&["matrices", "--json"]);
        let n = m["M"].as_array().unwrap().len();
        let eig = run(&["eig", "--speeds", "0:6:2", "--json", "--vectors"]);
        assert_eq!(eig["eigenvalues"][0].as_array().unwrap().len(), 2 * n, "{model}");
        assert_eq!(eig["eigenvectors"][0][0].as_array().unwrap().len(), n, "{model}");
        let stability = run(&["stability", "--json"]);
        assert!(stability["weave_speed"].is_number(), "{model}: {stability}");
        let check = run(&["stability", "--check-speed", "10km/h", "--json"]);
        assert_eq!(check["self_stable"], Value::Bool(false), "{model}: {check}");
        let eom = run(&["eom", "--speed", "5", "--lean", "0.05", "--json"]);
        assert!(eom["lean_acc"].is_number(), "{model}: {eom}");
        let motion = run(&[
            "simulate",
            "--speed",
            "5",
            "--lean-rate",
            "0.5",
            "--steer-torque",
            "0",
            "--duration",
            "2",
            "--json",
        ]);
        // Energy is conserved where no joint damper dissipates it.
        if entry["joint_springs"].as_array().is_some_and(Vec::is_empty) {
            let drift = motion["summary"]["relative_energy_drift"].as_f64().unwrap();
            assert!(drift < 1e-9, "{model}: {}", motion["summary"]);
        }
        let sweep = run(&["sweep", "--vary", "c", "--from", "0.06", "--to", "0.1", "--steps", "3", "--json"]);
        assert_eq!(sweep["rows"].as_array().map(Vec::len), Some(3), "{model}: {sweep}");
        let control = run(&["control", "--speed", "10km/h", "--gain-on", "steer_torque/lean_rate", "--json"]);
        assert!(control["least_gain"].is_number(), "{model}: lean-rate feedback balances it at 10 km/h: {control}");
        let bode = run(&["bode", "--speed", "3", "--input", "steer_torque", "--output", "lean", "--json"]);
        assert_eq!(bode["poles"].as_array().map(Vec::len), Some(2 * n), "{model}");
        if n == 2 {
            let turn = run(&["turn", "--lean", "0.1", "--steer", "0.05", "--json"]);
            assert_eq!(turn["steady"], true, "{model}: {turn}");
        } else {
            let refused = rejected(
                &with(&["turn", "--lean", "0.1", "--steer", "0.05"]).iter().map(String::as_str).collect::<Vec<_>>(),
            );
            assert!(refused.contains("canonical coordinates are"), "{model}: {refused}");
        }
        let table = success(&with(&["stability"]).iter().map(String::as_str).collect::<Vec<_>>());
        assert!(table.starts_with(&format!("{model} (")), "{table}");
    }
}

#[test]
fn the_load_box_is_refused_by_name() {
    let base = cargo_bike_toml();
    for (edit, words) in [
        (("mL = 30.0", "mL = -10.0"), ["mL = -10.0", "the load box mass must be > 0 kg"]),
        (
            ("ILxz = 0.1", "ILxz = 3.0"),
            ["ILxz = 3.0", "the load box inertia tensor (ILxx, ILyy, ILzz, ILxz) is not positive semi-definite"],
        ),
        (("ILyy = 0.8", "ILyy = -3.0"), ["ILyy = -3.0", "load box inertia tensor"]),
    ] {
        let path = file("bad-load.toml", &base.replace(edit.0, edit.1));
        let stderr = rejected(&["stability", "--model", "cargo_bike", "--params", path.to_str().unwrap()]);
        assert_eq!(stderr.lines().count(), 1, "{stderr}");
        for w in words {
            assert!(stderr.contains(w), "`{stderr}` should name `{w}`");
        }
    }
}
