//! `stability --uncertainty [--monte-carlo N] [--seed S]`: the JSON contract, the text, the
//! sources that carry uncertainties and the bounds.

use std::process::Command;

use crate::common::{benchmark_toml, failure, json, number, rejected, success};

fn raw(name: &str) -> String {
    format!("{}/data/bicycleparameters/bicycles/{name}/RawData/{name}Measured.txt", env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn json_keeps_every_stability_key_and_adds_the_uncertainty() {
    let plain = json(&["stability", "--bicycle", "Rigid", "--json"]);
    let uncertain = json(&["stability", "--bicycle", "Rigid", "--json", "--uncertainty"]);
    let object = uncertain.as_object().unwrap();
    for (key, value) in plain.as_object().unwrap() {
        assert_eq!(&object[key], value, "{key}");
    }
    assert_eq!(object.len(), plain.as_object().unwrap().len() + 1);
    let uncertainty = &uncertain["uncertainty"];
    let keys: Vec<&str> = uncertainty.as_object().unwrap().keys().map(String::as_str).collect();
    assert_eq!(
        keys,
        ["capsize_largest_contributors", "capsize_speed_std", "largest_contributors", "monte_carlo", "weave_speed_std"]
    );
    assert_eq!(uncertainty["monte_carlo"], serde_json::Value::Null);
    let (weave, capsize) = (number(uncertainty, "weave_speed_std"), number(uncertainty, "capsize_speed_std"));
    assert!(weave > 0.01 && weave < 0.1 && capsize > 0.01 && capsize < 0.1, "{uncertainty}");
    for key in ["largest_contributors", "capsize_largest_contributors"] {
        let shares: Vec<f64> =
            uncertainty[key].as_array().unwrap().iter().map(|pair| pair[1].as_f64().unwrap()).collect();
        assert!((shares.iter().sum::<f64>() - 1.0).abs() <= 1e-12, "{key}: {shares:?}");
        assert!(shares.windows(2).all(|pair| pair[0] >= pair[1]), "{key}: largest first");
    }
}

#[test]
fn monte_carlo_json_reports_the_distribution_and_agrees_with_the_first_order() {
    let args = ["stability", "--bicycle", "Rigid", "--json", "--uncertainty", "--monte-carlo", "3000", "--seed", "5"];
    let output = json(&args);
    let uncertainty = &output["uncertainty"];
    let monte_carlo = &uncertainty["monte_carlo"];
    assert_eq!((number(monte_carlo, "samples"), number(monte_carlo, "seed")), (3000.0, 5.0));
    for (speed, std_key) in [("weave_speed", "weave_speed_std"), ("capsize_speed", "capsize_speed_std")] {
        let sampled = &monte_carlo[speed];
        let first_order = number(uncertainty, std_key);
        assert!(
            (number(sampled, "std") / first_order - 1.0).abs() <= 0.05,
            "{speed}: {sampled} against ±{first_order}"
        );
        assert!((number(sampled, "mean") - number(&output, speed)).abs() <= 0.2 * first_order, "{speed}: {sampled}");
        assert!(number(sampled, "p5") < number(&output, speed) && number(&output, speed) < number(sampled, "p95"));
    }
    for key in ["no_stable_range_fraction", "no_capsize_fraction", "invalid_fraction"] {
        assert_eq!(number(monte_carlo, key), 0.0, "{key}");
    }
}

#[test]
fn a_seed_gives_the_same_output_on_one_thread_and_on_two() {
    let on = |threads: &str| {
        let output = Command::new(env!("CARGO_BIN_EXE_bikedyn"))
            .args([
                "stability",
                "--bicycle",
                "Browser",
                "--uncertainty",
                "--monte-carlo",
                "400",
                "--seed",
                "11",
                "--json",
            ])
            .env("RAYON_NUM_THREADS", threads)
            .output()
            .unwrap();
        assert!(output.status.success());
        output.stdout
    };
    assert_eq!(on("1"), on("2"));
}

#[test]
fn raw_measurements_give_the_correlated_uncertainty_and_name_the_readings() {
    let output = json(&["stability", "--measured", &raw("Browser"), "--uncertainty", "--json"]);
    let independent = json(&["stability", "--bicycle", "Browser", "--uncertainty", "--json"]);
    let (correlated, from_parameters) =
        (number(&output["uncertainty"], "weave_speed_std"), number(&independent["uncertainty"], "weave_speed_std"));
    // Shared measurements make the parameters' errors partly cancel in the weave speed.
    assert!(correlated < 0.8 * from_parameters, "{correlated} against {from_parameters}");
    let largest = &output["uncertainty"]["largest_contributors"][0];
    assert_eq!(largest[0], "mF", "{largest}");
}

#[test]
fn text_gives_the_digits_the_uncertainty_supports() {
    let text = success(&["stability", "--bicycle", "Browser", "--uncertainty", "--monte-carlo", "200"]);
    assert!(text.contains("weave speed        4.20 ± 0.06 m/s (15.10 ± 0.23 km/h)"), "{text}");
    assert!(text.contains("capsize speed      4.35 ± 0.09 m/s"), "{text}");
    assert!(text.contains("weave speed's variance: lam 48 %"), "{text}");
    assert!(text.contains("Monte Carlo, 200 samples (seed 0):"), "{text}");
    // Exact parameters (the benchmark's file gives every one as ±0) give no spread.
    let exact = success(&["stability", "--bicycle", "Benchmark", "--uncertainty"]);
    assert!(exact.contains("weave speed        4.292383 ± 0 m/s"), "{exact}");
}

#[test]
fn sources_without_uncertainties_and_bad_counts_are_refused() {
    let error = failure(&["stability", "--uncertainty"]);
    assert!(error.starts_with("error: benchmark carries no uncertainties:"), "{error}");
    assert!(error.contains("--measured FILE") && error.contains("Browser, Browserins"), "{error}");
    assert_eq!(error.lines().count(), 1, "{error}");

    let dir = std::env::temp_dir().join(format!("bikedyn-uncertainty-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("plain.toml");
    std::fs::write(&file, benchmark_toml()).unwrap();
    let error = failure(&["stability", "--params", file.to_str().unwrap(), "--uncertainty"]);
    assert!(error.contains("plain.toml carries no uncertainties"), "{error}");

    for samples in ["0", "100001"] {
        let error = failure(&["stability", "--bicycle", "Rigid", "--uncertainty", "--monte-carlo", samples]);
        assert!(error.contains(&format!("a Monte Carlo run of {samples} samples: expected 1 to 100000")), "{error}");
    }
    let error = rejected(&["stability", "--bicycle", "Rigid", "--monte-carlo", "10"]);
    assert!(error.contains("--uncertainty"), "{error}");
    let error = rejected(&["stability", "--bicycle", "Rigid", "--uncertainty", "--monte-carlo", "-5"]);
    assert!(error.starts_with("error:"), "{error}");
}
