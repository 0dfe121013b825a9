//! `bikedyn design`: the command line of the inverse design.

use crate::common::{bikedyn, success as stdout};
use bikedyn::inverse_design::{self, DesignInput, Outcome, Target};
use bikedyn::{geometry, models};
use serde_json::Value;

const NOMINAL: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/data/nominal-bicycle.toml");

#[test]
fn json_gives_the_library_design_with_speeds_in_metres_per_second() {
    let text = stdout(&["design", "--geometry", NOMINAL, "--weave-below", "3.4m/s", "--vary", "trail", "--json"]);
    let answer: Value = serde_json::from_str(&text).unwrap();
    let model = models::find(models::DEFAULT_MODEL).unwrap();
    let target = Target::new(3.4, None).unwrap();
    let Outcome::Met(expected) =
        inverse_design::design(model, &geometry::nominal(), &[DesignInput::Trail], &target).unwrap()
    else {
        panic!("the library finds no design")
    };
    assert_eq!(answer["target"]["weave_below"].as_f64(), Some(3.4));
    assert_eq!(answer["geometry"], NOMINAL);
    assert_eq!(answer["bounds"]["trail"], serde_json::json!([0.0, 0.15]));
    let outcome = &answer["outcome"];
    assert_eq!(outcome["result"], "met");
    assert_eq!(outcome["inputs"][0]["input"], "trail");
    assert_eq!(outcome["inputs"][0]["designed"].as_f64(), Some(expected.inputs[0].designed));
    assert_eq!(outcome["stability"]["weave_speed"].as_f64(), expected.stability.weave_speed);
    let start = inverse_design::geometry_stability(model, &geometry::nominal()).unwrap();
    assert_eq!(answer["start_stability"]["weave_speed"].as_f64(), start.weave_speed);
}

#[test]
fn an_impossible_target_is_reported_with_the_bounds() {
    let text = stdout(&["design", "--weave-below", "1m/s"]);
    assert!(
        text.contains(
            "No design within bounds: no geometry tried with frame.trail 0–0.15 m, frame.head_tube_angle_deg 60–80 deg, \
             frame.front_wheel_diameter 0.3–0.9 m, frame.wheelbase 0.85–1.4 m meets the target."
        ),
        "{text}"
    );
    assert!(text.contains("The closest tried, frame.trail = "), "{text}");
}

#[test]
fn bad_arguments_are_refused_with_the_reason() {
    let refused = |args: &[&str], message: &str| {
        let output = bikedyn(args);
        assert!(!output.status.success(), "{args:?} should fail");
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(stderr.contains(message), "`{message}` missing from: {stderr}");
    };
    refused(&["design", "--weave-below", "3", "--vary", "trail,fork_rake"], "`fork_rake` is not a design input");
    refused(&["design", "--weave-below", "fast"], "`fast` is not a speed");
    refused(&["design", "--weave-below", "4", "--capsize-above", "3"], "the capsize speed bound is 3 m/s");
    refused(&["design", "--weave-below", "4", "--geometry", "no-such-file.toml"], "no-such-file.toml");
}
