//! Moore's method against BicycleParameters: its stored results, values computed with it
//! (`runtime/tests/data/bicycleparameters-measured.json`, written by
//! `python/tests/test_measured.py`, which also checks them live), and the derivatives
//! against finite differences.

use std::collections::BTreeMap;
use std::path::PathBuf;

use super::*;

/// The bicycles of `data/bicycleparameters` with both raw data and stored parameters
/// (Silver's raw data has no pendulum measurements: see `silver_has_no_periods`).
const WITH_STORED_PARAMETERS: [&str; 9] =
    ["Balanceassistv1", "Browser", "Browserins", "Crescendo", "Fisher", "Pista", "Rigid", "Yellow", "Yellowrev"];

/// Bicycles with only raw data.
const RAW_ONLY: [&str; 3] = ["Gyro", "Rigidcl", "Stratos"];

/// The keys of the table-height geometry, from which BicycleParameters solves the steer
/// axis tilt.
const TABLE_HEIGHT_KEYS: [&str; 10] = ["h1", "h2", "h3", "h4", "h5", "d1", "d2", "d3", "d4", "d"];

fn data_file(name: &str, folder: &str, suffix: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join(format!("data/bicycleparameters/bicycles/{name}/{folder}/{name}{suffix}.txt"))
}

fn measured(name: &str) -> Measurements {
    Measurements::from_file(&data_file(name, "RawData", "Measured")).unwrap()
}

/// A stored value as written: value, uncertainty, and the decimals each was written with.
struct Written {
    value: f64,
    std: f64,
    value_decimals: usize,
    std_decimals: usize,
}

fn decimals(text: &str) -> usize {
    text.trim().split_once('.').map_or(0, |(_, fraction)| fraction.chars().take_while(char::is_ascii_digit).count())
}

fn stored(name: &str) -> BTreeMap<String, Written> {
    let text = std::fs::read_to_string(data_file(name, "Parameters", "Benchmark")).unwrap();
    text.lines()
        .filter_map(|line| line.split_once('='))
        .map(|(key, rest)| {
            let (value, std) = rest.split_once("+/-").unwrap_or((rest, "0"));
            let written = Written {
                value: value.trim().parse().unwrap(),
                std: std.trim().parse().unwrap(),
                value_decimals: decimals(value),
                std_decimals: decimals(std),
            };
            (key.trim().to_string(), written)
        })
        .collect()
}

/// Every quantity of an estimate, benchmark and extra: (value, std).
fn quantities(estimate: &Estimate) -> BTreeMap<String, (f64, f64)> {
    let parameters = &estimate.parameters;
    parameters
        .iter()
        .map(|(name, value)| (name.to_string(), (value, parameters.uncertainty(name).unwrap())))
        .chain(estimate.extra.iter().map(|(name, value, std)| (name.clone(), (*value, *std))))
        .collect()
}

/// Whether BicycleParameters' steer axis tilt, a new independent variable when solved from
/// the table heights, enters the uncertainty of `name`: for such bicycles every quantity
/// computed from λ (all but the wheels' radii and inertias, the masses, g and the clamp
/// position), found here as those that depend on a table-height reading.
fn depends_on_solved_tilt(measurements: &Measurements, estimate: &Estimate, name: &str) -> bool {
    let Some((_, gradient)) = estimate.sensitivities.iter().find(|(parameter, _)| *parameter == name) else {
        // An extra quantity: of the split fork's parts all but the masses depend on λ.
        return measurements.readings.key("h1").is_some() && !name.starts_with('m') && !name.ends_with("cl");
    };
    measurements.inputs().iter().zip(gradient).any(|(input, derivative)| {
        let key = input.name.split('[').next().unwrap();
        TABLE_HEIGHT_KEYS.contains(&key) && *derivative != 0.0
    })
}

fn pinned() -> serde_json::Value {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/bicycleparameters-measured.json");
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn pinned_set(which: &str, name: &str) -> BTreeMap<String, (f64, f64)> {
    let set = &pinned()[which][name];
    set.as_object()
        .unwrap_or_else(|| panic!("no {which} {name} in the pinned values"))
        .iter()
        .map(|(key, pair)| (key.clone(), (pair[0].as_f64().unwrap(), pair[1].as_f64().unwrap())))
        .collect()
}

fn assert_relative(ours: f64, theirs: f64, tolerance: f64, what: &str) {
    assert!((ours - theirs).abs() <= tolerance * theirs.abs(), "{what}: {ours} against {theirs}");
}

#[test]
fn raw_data_reproduces_the_stored_benchmark_parameters() {
    for name in WITH_STORED_PARAMETERS {
        let measurements = measured(name);
        let estimate = measurements.estimate().unwrap();
        let ours = quantities(&estimate);
        let stored = stored(name);
        for (key, written) in &stored {
            let (value, std) = ours[key];
            let what = format!("{name} {key}");
            // Balanceassistv1's file is rounded to its uncertainty's digits: compared at the
            // precision written (half a unit of the last digit); the others are written in full.
            if name == "Balanceassistv1" {
                assert!(
                    (value - written.value).abs() <= 0.5 * 10f64.powi(-(written.value_decimals as i32)) * (1.0 + 1e-9),
                    "{what}: {value} against {}",
                    written.value
                );
            } else {
                assert_relative(value, written.value, 1e-9, &what);
            }
            if depends_on_solved_tilt(&measurements, &estimate, key) {
                continue; // against BicycleParameters with the tilt correlated, below
            }
            if name == "Balanceassistv1" {
                assert!(
                    (std - written.std).abs() <= 0.5 * 10f64.powi(-(written.std_decimals as i32)) * (1.0 + 1e-9),
                    "{what} std: {std} against {}",
                    written.std
                );
            } else {
                assert_relative(std, written.std, 0.01, &format!("{what} std"));
            }
        }
        // Every benchmark parameter is stored (extra quantities such as the clamp's may not be).
        assert!(estimate.parameters.iter().all(|(key, _)| stored.contains_key(key)), "{name}");
    }
}

#[test]
fn tilt_dependent_uncertainties_agree_with_bicycleparameters_when_its_tilt_is_correlated() {
    // Balanceassistv1, Gyro, Rigid and Rigidcl are measured with the table heights. Where
    // BicycleParameters makes λ a new variable its uncertainties of λ-dependent quantities
    // differ from ours (Rigid's stored c by 30 %, λ's itself by 0.04 %; Balanceassistv1's
    // xH by 36 %); with λ a function of the measurements they agree.
    let mut compared = 0;
    for name in ["Balanceassistv1", "Gyro", "Rigid", "Rigidcl"] {
        let measurements = measured(name);
        let estimate = measurements.estimate().unwrap();
        let ours = quantities(&estimate);
        for (key, (value, std)) in pinned_set("correlated_tilt", name) {
            let (our_value, our_std) = ours[&key];
            assert_relative(our_value, value, 1e-9, &format!("{name} {key}"));
            assert_relative(our_std, std, 1e-6, &format!("{name} {key} std"));
            compared += depends_on_solved_tilt(&measurements, &estimate, &key) as usize;
        }
    }
    assert!(compared > 60, "{compared}");
}

#[test]
fn raw_only_bicycles_agree_with_bicycleparameters() {
    for name in RAW_ONLY {
        let measurements = measured(name);
        let estimate = measurements.estimate().unwrap();
        let ours = quantities(&estimate);
        let theirs = pinned_set("stock", name);
        assert_eq!(ours.keys().collect::<Vec<_>>(), theirs.keys().collect::<Vec<_>>(), "{name}");
        for (key, (value, std)) in theirs {
            let (our_value, our_std) = ours[&key];
            assert_relative(our_value, value, 1e-9, &format!("{name} {key}"));
            if !depends_on_solved_tilt(&measurements, &estimate, &key) {
                assert_relative(our_std, std, 0.01, &format!("{name} {key} std"));
            }
        }
    }
}

#[test]
fn parameters_at_the_measured_values_are_the_estimate() {
    for name in ["Browser", "Rigidcl", "Gyro"] {
        let measurements = measured(name);
        let values: Vec<f64> = measurements.inputs().iter().map(|input| input.value).collect();
        let at = measurements.parameters_at(&values).unwrap();
        let estimate = measurements.estimate().unwrap();
        assert_eq!(at.iter().collect::<Vec<_>>(), estimate.parameters.iter().collect::<Vec<_>>(), "{name}");
        assert!(measurements.parameters_at(&values[1..]).unwrap_err().to_string().contains("input values"));
    }
}

#[test]
fn gradients_agree_with_central_differences() {
    // Every parameter against every input, for one bicycle of each geometry style and fork.
    for name in ["Browser", "Rigidcl", "Gyro"] {
        let measurements = measured(name);
        let estimate = measurements.estimate().unwrap();
        let values: Vec<f64> = measurements.inputs().iter().map(|input| input.value).collect();
        for (index, input) in measurements.inputs().iter().enumerate() {
            let h = 1e-6 * input.value.abs().max(1e-3);
            let at = |shift: f64| {
                let mut shifted = values.clone();
                shifted[index] += shift;
                measurements.parameters_at(&shifted).unwrap()
            };
            let (plus, minus) = (at(h), at(-h));
            for (parameter, gradient) in &estimate.sensitivities {
                let difference = (plus.get(parameter).unwrap() - minus.get(parameter).unwrap()) / (2.0 * h);
                let exact = gradient[index];
                // 1e-6 of the derivative, beside the differences' own round-off (the
                // parameter's, amplified by cancellations, over 2h), which is what a
                // derivative that is exactly zero is compared with.
                let round_off = 1e3 * f64::EPSILON * estimate.parameters.get(parameter).unwrap().abs() / h;
                assert!(
                    (exact - difference).abs() <= 1e-6 * exact.abs() + round_off,
                    "{name}: ∂{parameter}/∂{}: {exact} against {difference}",
                    input.name
                );
            }
        }
    }
}

#[test]
fn repeated_measurements_are_averaged_as_independent_inputs() {
    let measurements = measured("Rigidcl");
    let names: Vec<&str> = measurements.inputs().iter().map(|input| input.name.as_str()).collect();
    assert_eq!(names[..4], ["dF[0]", "dF[1]", "dF[2]", "dR[0]"]);
    let estimate = measurements.estimate().unwrap();
    let (_, gradient) = estimate.sensitivities.iter().find(|(name, _)| *name == "rF").unwrap();
    // rF = mean(dF) / (2π mean(nF)): each of the three rolled distances weighs a third.
    let n_f = 10.0;
    for derivative in &gradient[..3] {
        assert_relative(*derivative, 1.0 / (3.0 * 2.0 * std::f64::consts::PI * n_f), 1e-14, "∂rF/∂dF[i]");
    }
}

#[test]
fn split_fork_and_flywheel_parts_are_extra() {
    let rigid = measured("Rigidcl").estimate().unwrap();
    let extra: Vec<&str> = rigid.extra.iter().map(|(name, _, _)| name.as_str()).collect();
    assert_eq!(
        extra,
        [
            "mS", "xS", "zS", "ISxx", "ISyy", "ISzz", "ISxz", "mG", "xG", "zG", "IGxx", "IGyy", "IGzz", "IGxz", "xcl",
            "zcl"
        ]
    );
    let gyro = measured("Gyro").estimate().unwrap();
    let extra: Vec<&str> = gyro.extra.iter().map(|(name, _, _)| name.as_str()).collect();
    assert_eq!(extra, ["mD", "IDxx", "IDyy"]);
    assert_eq!(gyro.parameters.iter().count(), BENCHMARK_PARAMETERS.len());
}

fn error_of(text: &str) -> String {
    Measurements::parse(text, "Bike.txt").unwrap_err().to_string()
}

/// Browser's raw file with `key`'s line replaced (or removed, for an empty replacement).
fn browser_with(key: &str, replacement: &str) -> String {
    let text = std::fs::read_to_string(data_file("Browser", "RawData", "Measured")).unwrap();
    let lines: Vec<&str> = text
        .lines()
        .map(|line| if line.split('=').next().unwrap().trim() == key { replacement } else { line })
        .collect();
    lines.join("\n")
}

#[test]
fn silver_has_no_periods() {
    let error = Measurements::from_file(&data_file("Silver", "RawData", "Measured")).unwrap_err().to_string();
    assert!(error.contains("SilverMeasured.txt: no pendulum periods"), "{error}");
    assert!(error.contains("fitting them to raw oscillation recordings is out of scope"), "{error}");
}

#[test]
fn bad_inputs_name_the_file_key_and_line() {
    let text = std::fs::read_to_string(data_file("Browser", "RawData", "Measured")).unwrap();
    let line_of = |key: &str| text.lines().position(|line| line.split('=').next().unwrap().trim() == key).unwrap() + 1;
    for (text, expected) in [
        (browser_with("aB2", ""), format!("Bike.txt:{}: `alphaB2` is given but not `aB2`", line_of("alphaB2"))),
        (browser_with("TtH3", ""), format!("Bike.txt:{}: `alphaH3` is given but not `TtH3`", line_of("alphaH3"))),
        (
            browser_with("TcB1", "TcB1 = -1.7+/-0.001"),
            format!("Bike.txt:{}: `TcB1` = -1.7+/-0.001: expected a positive period", line_of("TcB1")),
        ),
        (browser_with("mH", "mH = 0"), format!("Bike.txt:{}: `mH` = 0: expected a positive mass", line_of("mH"))),
        (
            browser_with("lF", "lF = 0.29.3"),
            format!("Bike.txt:{}: `lF` = 0.29.3: expected a finite number", line_of("lF")),
        ),
        (
            browser_with("mP", "mB = 9.0"),
            format!("Bike.txt:{}: `mB` is given again (first on line {})", line_of("mB"), line_of("mP")),
        ),
        (
            browser_with("TcH1", ""),
            "Bike.txt: missing `TcH1`, the fork and handlebar's compound period (s)".to_string(),
        ),
        (browser_with("gamma", ""), "Bike.txt: missing `gamma`, the head tube angle (deg)".to_string()),
        (
            browser_with("alphaB3", "alphaB3 = 138.7+/-0.2"),
            format!(
                "Bike.txt:{}: `alphaB2` and `alphaB3` hang the rear frame along parallel lines",
                line_of("alphaB3")
            ),
        ),
        (
            browser_with("alphaH3", "alphaX3 = 287.0+/-0.2"),
            format!("Bike.txt:{}: `alphaX3`: no part `X`", line_of("alphaH3")),
        ),
        (
            browser_with("alphaH3", ""),
            format!("Bike.txt:{}: the fork and handlebar (part H) hangs in 2 orientation(s)", line_of("alphaH1")),
        ),
    ] {
        let error = error_of(&text);
        assert!(error.starts_with(&expected), "{error}\nexpected: {expected}");
    }
    let no_periods: String = text.lines().filter(|line| !line.starts_with('T')).collect::<Vec<_>>().join("\n");
    assert!(error_of(&no_periods).starts_with("Bike.txt: no pendulum periods"));
}
