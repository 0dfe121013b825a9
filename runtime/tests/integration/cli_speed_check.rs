//! `bikedyn stability --check-speed`: is a speed inside the self-stable range, for one
//! bicycle and for the whole library.

use crate::common::{json, number, success as bikedyn};
use bikedyn::analysis::eigenvalues;
use bikedyn::params::library;
use bikedyn::{CanonicalForm, models};
use serde_json::Value;

/// The published weave and capsize speeds of the benchmark bicycle (m/s).
fn published_critical_speeds() -> (f64, f64) {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/data/meijaard2007.json");
    let data: Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let speeds = &data["critical_speeds"];
    (number(speeds, "weave_speed_vw"), number(speeds, "capsize_speed_vc"))
}

const TEN_KMH: f64 = 10.0 / 3.6;

#[test]
fn the_benchmark_bicycle_is_not_self_stable_at_10_kmh() {
    let (weave, capsize) = published_critical_speeds();
    let check = json(&["stability", "--check-speed", "10km/h", "--json"]);
    assert!((number(&check, "speed") - TEN_KMH).abs() < 1e-15, "{check}");
    assert_eq!(format!("{:.2}", number(&check, "speed")), "2.78");
    assert_eq!(check["self_stable"], false);
    assert!((number(&check, "weave_speed") - weave).abs() < 1e-9 * weave, "{check}");
    assert_eq!(format!("{:.2}", number(&check, "weave_speed")), "4.29");
    assert!((number(&check, "capsize_speed") - capsize).abs() < 1e-9 * capsize, "{check}");
    let below = number(&check, "below_weave_by");
    assert!((below - (number(&check, "weave_speed") - TEN_KMH)).abs() < 1e-15, "{check}");

    let text = bikedyn(&["stability", "--check-speed", "10km/h"]);
    let expected = format!(
        "No: {TEN_KMH:.3} m/s (10.0 km/h) is {:.3} m/s ({:.1} km/h) below the weave speed",
        weave - TEN_KMH,
        (weave - TEN_KMH) * 3.6
    );
    assert!(text.starts_with(&expected), "`{expected}` missing from:\n{text}");
}

#[test]
fn speeds_in_the_stable_range_and_other_units_are_checked() {
    let (weave, capsize) = published_critical_speeds();
    // 11 mph = 4.917 m/s and 5 m/s lie between the weave and the capsize speed.
    for speed in ["11mph", "5m/s", "5"] {
        let check = json(&["stability", "--check-speed", speed, "--json"]);
        let v = number(&check, "speed");
        assert!(weave < v && v < capsize, "{speed}: {v}");
        assert_eq!(check["self_stable"], true, "{speed}");
        assert_eq!(check["below_weave_by"], Value::Null, "{speed}");
    }
    let above = bikedyn(&["stability", "--check-speed", "25km/h"]);
    assert!(above.starts_with("No: 6.944 m/s (25.0 km/h) is above the capsize speed 6.024 m/s"), "{above}");
}

/// The canonical form of a library bicycle, for checks independent of the critical-speed
/// search: the eigenvalues themselves.
fn library_form(name: &str) -> CanonicalForm {
    let model = models::find(models::DEFAULT_MODEL).unwrap();
    models::canonical_form(model, &library::bicycle(name).unwrap()).unwrap()
}

fn is_stable(form: &CanonicalForm, speed: f64) -> bool {
    eigenvalues(form, speed).unwrap().iter().all(|&(re, _)| re < 0.0)
}

#[test]
fn browser_with_its_rider_is_not_self_stable_at_10_kmh() {
    let check = json(&["stability", "--bicycle", "Browser+Jason", "--check-speed", "10km/h", "--json"]);
    assert_eq!(check["self_stable"], false, "{check}");
    let (weave, capsize) = (number(&check, "weave_speed"), number(&check, "capsize_speed"));
    // With the rider (72 kg) the Batavus Browser balances itself from 4.99 m/s to 7.11 m/s.
    assert_eq!((format!("{weave:.2}"), format!("{capsize:.2}")), ("4.99".to_string(), "7.11".to_string()));
    assert!((number(&check, "below_weave_by") - (weave - TEN_KMH)).abs() < 1e-15);
    let form = library_form("Browser+Jason");
    assert!(!is_stable(&form, TEN_KMH));
    assert!(!is_stable(&form, weave * (1.0 - 1e-6)) && is_stable(&form, weave * (1.0 + 1e-6)), "weave {weave}");
    assert!(is_stable(&form, capsize * (1.0 - 1e-6)) && !is_stable(&form, capsize * (1.0 + 1e-6)), "capsize {capsize}");
}

#[test]
fn all_bicycles_lists_every_usable_library_bicycle() {
    let usable: Vec<&str> =
        library::entries().into_iter().filter(|entry| entry.valid.is_ok()).map(|entry| entry.name).collect();
    assert!(usable.contains(&"Browser+Jason") && !usable.contains(&"Tms"));

    let all = json(&["stability", "--check-speed", "10km/h", "--all-bicycles", "--json"]);
    assert!((number(&all, "speed") - TEN_KMH).abs() < 1e-15);
    let rows = all["bicycles"].as_array().unwrap();
    let names: Vec<&str> = rows.iter().map(|row| row["name"].as_str().unwrap()).collect();
    assert_eq!(names, usable);
    for name in ["Benchmark", "Browser+Jason"] {
        let single = json(&["stability", "--bicycle", name, "--check-speed", "10km/h", "--json"]);
        let row = rows.iter().find(|row| row["name"] == name).unwrap();
        for key in ["self_stable", "weave_speed", "capsize_speed", "below_weave_by"] {
            assert_eq!(row[key], single[key], "{name}: {key}");
        }
    }

    let table = bikedyn(&["stability", "--check-speed", "10km/h", "--all-bicycles"]);
    assert!(table.starts_with("Is 2.778 m/s (10.0 km/h) self-stable?"), "{table}");
    for (name, row) in usable.iter().zip(rows) {
        let line = table.lines().find(|line| line.split_whitespace().next() == Some(name)).unwrap_or_else(|| {
            panic!("no row for {name} in:\n{table}");
        });
        let answer = if row["self_stable"] == true { "yes" } else { "no" };
        assert!(line.ends_with(answer), "{line}");
    }
}
