//! Raw measurements on the command line: `estimate --measured`, `--measured` on the analysis
//! commands, and the library's bicycles computed from raw data (`--bicycle Gyro`).

use crate::common::{failure, json, number, rejected, success};
use bikedyn::params::BENCHMARK_PARAMETERS;
use bikedyn::params::text_format;

fn raw(name: &str) -> String {
    format!("{}/data/bicycleparameters/bicycles/{name}/RawData/{name}Measured.txt", env!("CARGO_MANIFEST_DIR"))
}

fn stored(name: &str) -> bikedyn::ParameterSet {
    let path =
        format!("{}/data/bicycleparameters/bicycles/{name}/Parameters/{name}Benchmark.txt", env!("CARGO_MANIFEST_DIR"));
    let names: Vec<&str> = BENCHMARK_PARAMETERS.to_vec();
    text_format::parse(&std::fs::read_to_string(path).unwrap(), name, &names).unwrap().0
}

#[test]
fn estimate_measured_json_gives_values_uncertainties_and_extra_parts() {
    let browser = raw("Browser");
    let output = json(&["estimate", "--measured", &browser, "--json"]);
    assert_eq!(output["source"], browser.as_str());
    let keys: Vec<&str> = output.as_object().unwrap().keys().map(String::as_str).collect();
    assert_eq!(keys, ["benchmark", "extra", "source", "uncertainty"]);
    let stored = stored("Browser");
    for name in BENCHMARK_PARAMETERS {
        let (value, std) = (number(&output["benchmark"], name), number(&output["uncertainty"], name));
        let (theirs, their_std) = (stored.get(name).unwrap(), stored.uncertainty(name).unwrap());
        assert!((value - theirs).abs() <= 1e-9 * theirs.abs(), "{name}: {value} against {theirs}");
        assert!((std - their_std).abs() <= 0.01 * their_std, "{name}: ±{std} against ±{their_std}");
    }
    assert_eq!(output["extra"], serde_json::json!({}));

    // A split fork: its parts are extra, never benchmark parameters.
    let rigidcl = json(&["estimate", "--measured", &raw("Rigidcl"), "--json"]);
    assert_eq!(rigidcl["benchmark"].as_object().unwrap().len(), BENCHMARK_PARAMETERS.len());
    for part in ["mS", "IGxx", "xcl"] {
        assert!(rigidcl["benchmark"].get(part).is_none(), "{part}");
        assert!(number(&rigidcl["extra"][part], "value").is_finite(), "{part}");
        assert!(number(&rigidcl["extra"][part], "std") >= 0.0, "{part}");
    }
    assert_eq!(number(&rigidcl["extra"]["mS"], "value"), 2.05);
}

#[test]
fn estimate_measured_text_shows_value_uncertainty_unit_and_meaning() {
    let text = success(&["estimate", "--measured", &raw("Gyro")]);
    let lam = text.lines().find(|line| line.trim_start().starts_with("lam ")).unwrap();
    assert!(lam.contains("0.29319978 ± 1.0") && lam.contains("rad") && lam.contains("steer axis tilt"), "{lam}");
    assert!(text.contains("Parts that are not bodies of the Whipple model"), "{text}");
    assert!(text.lines().any(|line| line.trim_start().starts_with("mD ")), "{text}");
}

#[test]
fn measured_is_accepted_like_params() {
    // Browser's raw data give its stored parameters, so the same speeds, and the same warning
    // about its frame's triangle inequality.
    let from_raw = json(&["stability", "--measured", &raw("Browser"), "--json"]);
    let from_library = json(&["stability", "--bicycle", "Browser", "--json"]);
    for key in ["weave_speed", "capsize_speed"] {
        let (a, b) = (number(&from_raw, key), number(&from_library, key));
        assert!((a - b).abs() <= 1e-8 * b, "{key}: {a} against {b}");
    }
    assert!(from_raw["warnings"][0].as_str().unwrap().contains("triangle inequality"), "{from_raw}");
    let error = rejected(&["stability", "--measured", &raw("Browser"), "--params", &raw("Browser")]);
    assert!(error.contains("cannot be used with"), "{error}");
    success(&["eig", "--measured", &raw("Stratos"), "--speeds", "0:10:5"]);
}

#[test]
fn library_bicycles_from_raw_data() {
    let listing = success(&["bicycles"]);
    for name in ["Gyro", "Rigidcl", "Stratos"] {
        assert!(listing.lines().any(|line| line.starts_with(name)), "{name} is not listed:\n{listing}");
        let from_library = json(&["stability", "--bicycle", name, "--json"]);
        let from_raw = json(&["stability", "--measured", &raw(name), "--json"]);
        assert_eq!(from_library["weave_speed"], from_raw["weave_speed"], "{name}");
        assert_eq!(from_library["capsize_speed"], from_raw["capsize_speed"], "{name}");
    }
    let gyro = json(&["stability", "--bicycle", "Gyro", "--json"]);
    assert!((number(&gyro, "weave_speed") - 2.908886).abs() < 1e-6, "{gyro}");
}

#[test]
fn raw_data_without_periods_is_one_error_line() {
    let silver = raw("Silver");
    for args in [vec!["estimate", "--measured", &silver], vec!["stability", "--measured", &silver, "--json"]] {
        let error = failure(&args);
        assert_eq!(error.lines().count(), 1, "{error}");
        assert!(error.starts_with(&format!("error: {silver}: no pendulum periods")), "{error}");
        assert!(error.contains("out of scope"), "{error}");
    }
}
