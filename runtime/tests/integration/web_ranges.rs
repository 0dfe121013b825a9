//! The ranges of the web API: every slider that `/api/bicycles` advertises can be analysed
//! from one end to the other, and every speed and duration field is bounded and refuses
//! subnormal values, naming the field.

use bikedyn::{geometry, inverse_design, models};
use serde_json::{Value, json};

use crate::web_client::{get, post, post_json};

/// Values tried on each slider, both ends included.
const WALK_STEPS: usize = 24;

#[test]
fn every_slider_can_be_analysed_from_end_to_end() {
    let answer = get("/api/bicycles").json();
    let inputs = answer["geometry"]["inputs"].as_array().expect("inputs");
    assert_eq!(inputs.len(), 5);
    for input in inputs {
        let name = input["name"].as_str().expect("a name");
        let (min, max) = (input["min"].as_f64().expect("min"), input["max"].as_f64().expect("max"));
        let nominal = input["value"].as_f64().expect("a value");
        assert!(min < nominal && nominal < max, "{input}");
        for k in 0..=WALK_STEPS {
            let value = if k == WALK_STEPS { max } else { min + (max - min) * k as f64 / WALK_STEPS as f64 };
            let body = json!({ "geometry": { name: value } });
            let response = post("/api/analyse", &body.to_string());
            assert_eq!(response.status, 200, "{body}: {}", String::from_utf8_lossy(&response.body));
        }
    }
}

#[test]
fn a_narrowed_slider_ends_where_the_bicycle_can_no_longer_be_analysed() {
    let whipple = models::find(models::DEFAULT_MODEL).unwrap();
    let answer = get("/api/bicycles").json();
    let wheelbase = answer["geometry"]["inputs"].as_array().unwrap().iter().find(|i| i["name"] == "wheelbase").unwrap();
    let max = wheelbase["max"].as_f64().unwrap();
    // The design box reaches 1.40 m; the nominal rider's arms stop reaching the bars before.
    assert!(max > 1.3 && max < inverse_design::DesignInput::Wheelbase.bounds().1, "{max}");
    let beyond = geometry::nominal().with_input("wheelbase", max + 2e-4).unwrap();
    let error = inverse_design::geometry_stability(whipple, &beyond).unwrap_err();
    assert!(error.contains("the arms cannot reach the handlebar"), "{error}");
    // The API takes any value of the box, and says why this one cannot be built.
    let message = post("/api/analyse", &json!({ "geometry": { "wheelbase": max + 2e-4 } }).to_string()).error(422);
    assert!(message.starts_with("the arms cannot reach the handlebar"), "{message}");
}

/// The message of the 422 answer to `body` on `route`, checked to name `field`.
#[track_caller]
fn refused(route: &str, body: Value, field: &str, part: &str) {
    let message = post(route, &body.to_string()).error(422);
    assert!(message.contains(field) && message.contains(part), "{body}: `{field}`, `{part}` missing from: {message}");
}

#[test]
fn speeds_and_durations_are_bounded_and_never_subnormal() {
    let subnormal = 5e-324;
    refused("/api/analyse", json!({ "max_speed": subnormal }), "max_speed = 5e-324 m/s", "subnormal");
    refused("/api/analyse", json!({ "max_speed": -1 }), "max_speed = -1 m/s", "out of range");
    refused("/api/analyse", json!({ "check_speed": 1e-310 }), "check_speed = 1e-310 m/s", "subnormal");
    refused("/api/analyse", json!({ "check_speed": 10001 }), "check_speed = 10001 m/s", "expected 0 to 10000 m/s");
    refused("/api/analyse", json!({ "geometry": { "trail": subnormal } }), "geometry.trail", "subnormal");
    refused("/api/design", json!({ "weave_below": 1e308 }), "weave_below = 1e308 m/s", "expected 0 to 10000 m/s");
    refused("/api/design", json!({ "weave_below": subnormal }), "weave_below = 5e-324 m/s", "subnormal");
    refused("/api/design", json!({ "weave_below": 0 }), "weave_below", "the weave speed bound is 0 m/s");
    refused("/api/design", json!({ "weave_below": 4, "capsize_above": 1e308 }), "capsize_above", "1e308");
    refused("/api/simulate", json!({ "speed": subnormal }), "speed = 5e-324 m/s", "subnormal");
    refused("/api/simulate", json!({ "speed": 5, "duration": subnormal }), "duration = 5e-324 s", "subnormal");
    refused("/api/simulate", json!({ "speed": 5, "lean_rate": -1e-320 }), "lean_rate = -1e-320 rad/s", "subnormal");
    refused("/api/analyse", json!({ "bicycle": "Tms" }), "bicycle", "wheel radius");

    // Zero and the smallest normal double are values like any other.
    let normal = f64::MIN_POSITIVE;
    assert_eq!(post_json("/api/analyse", &json!({ "check_speed": 0 }))["speed_check"]["self_stable"], false);
    assert_eq!(post_json("/api/analyse", &json!({ "max_speed": normal }))["speeds"][200].as_f64(), Some(normal));
    assert_eq!(post_json("/api/simulate", &json!({ "speed": 5, "duration": 0 }))["t"], json!([0.0]));
}
