//! Property-based fuzzing of every web API body: random JSON, valid bodies with bytes
//! mutated, and valid bodies with one field given a random value. No answer is a 5xx (a
//! panic would leave the connection without one); every refusal is a JSON error, and one
//! caused by a single field names that field.
//!
//! `PROPTEST_CASES=N` sets the number of cases of each property.

use proptest::prelude::*;
use proptest::test_runner::{Config, FileFailurePersistence};
use serde_json::{Map, Value, json};

use crate::web_client::{Response, post_with_type};

const ROUTES: [&str; 3] = ["/api/analyse", "/api/design", "/api/simulate"];

/// Every field name of the API's bodies, and the sliders'.
const FIELDS: [&str; 16] = [
    "bicycle",
    "geometry",
    "max_speed",
    "check_speed",
    "weave_below",
    "capsize_above",
    "vary",
    "speed",
    "lean_rate",
    "duration",
    "trail",
    "head_tube_angle_deg",
    "front_wheel_diameter",
    "wheelbase",
    "rider_mass",
    "Benchmark",
];

/// A valid body of each route, cheap to answer, with the paths of its fields (`geometry.trail`
/// for the trail in `geometry`).
fn valid_body(route: &str) -> (Value, Vec<&'static str>) {
    match route {
        "/api/analyse" => (
            json!({ "geometry": { "trail": 0.07, "rider_mass": 80 }, "max_speed": 8, "check_speed": 5 }),
            vec!["geometry", "geometry.trail", "geometry.rider_mass", "max_speed", "check_speed", "bicycle"],
        ),
        "/api/design" => (
            json!({ "geometry": { "wheelbase": 1.1 }, "weave_below": 4.5, "capsize_above": 5, "vary": ["trail"] }),
            vec!["geometry", "geometry.wheelbase", "weave_below", "capsize_above", "vary"],
        ),
        _ => (
            json!({ "bicycle": "Benchmark", "speed": 5, "lean_rate": 0.5, "duration": 0.2 }),
            vec!["bicycle", "speed", "lean_rate", "duration"],
        ),
    }
}

fn config(cases: u32) -> Config {
    let cases = std::env::var("PROPTEST_CASES").ok().and_then(|text| text.parse().ok()).unwrap_or(cases);
    Config { cases, failure_persistence: Some(Box::new(FileFailurePersistence::Off)), ..Config::default() }
}

/// Numbers that JSON can carry, weighted toward the edges: zero, subnormal, huge, negative.
fn number() -> impl Strategy<Value = Value> {
    prop_oneof![
        prop::num::f64::NORMAL | prop::num::f64::SUBNORMAL | prop::num::f64::ZERO,
        -2.0..40.0_f64,
        Just(5e-324),
        Just(1e308),
        Just(-1e308),
    ]
    .prop_map(|number| json!(number))
    .boxed()
    .prop_union(any::<i64>().prop_map(|integer| json!(integer)).boxed())
}

/// Any JSON value, its strings and keys often the API's own names.
fn value() -> impl Strategy<Value = Value> {
    let name = prop_oneof![prop::sample::select(FIELDS.to_vec()).prop_map(String::from), "\\PC{0,12}"];
    let leaf = prop_oneof![
        Just(Value::Null),
        any::<bool>().prop_map(Value::Bool),
        number(),
        name.clone().prop_map(Value::String)
    ];
    leaf.prop_recursive(4, 24, 6, move |inner| {
        prop_oneof![
            prop::collection::vec(inner.clone(), 0..6).prop_map(Value::Array),
            prop::collection::btree_map(name.clone(), inner, 0..6)
                .prop_map(|entries| Value::Object(entries.into_iter().collect::<Map<String, Value>>())),
        ]
    })
}

/// Posts `body` to `route` and checks the answer: a success, or a 4xx JSON error.
fn answer(route: &str, body: &[u8]) -> Result<Response, TestCaseError> {
    let response = post_with_type(route, "application/json", body);
    let shown = || format!("{route} {}: {}", String::from_utf8_lossy(body), String::from_utf8_lossy(&response.body));
    prop_assert!(response.status < 500, "a server error: {}", shown());
    prop_assert!(response.content_type.starts_with("application/json"), "{}", shown());
    let answer: Value =
        serde_json::from_slice(&response.body).map_err(|e| TestCaseError::fail(format!("{e}: {}", shown())))?;
    if response.status != 200 {
        prop_assert!((400..500).contains(&response.status), "{}", shown());
        let message = answer.get("error").and_then(Value::as_str).unwrap_or_default();
        prop_assert!(answer.as_object().map(Map::len) == Some(1) && !message.is_empty(), "{}", shown());
    }
    Ok(response)
}

proptest! {
    #![proptest_config(config(300))]

    #[test]
    fn random_bodies_get_an_answer_or_a_json_error(
        route in prop::sample::select(ROUTES.to_vec()),
        body in prop::collection::btree_map(prop::sample::select(FIELDS.to_vec()), value(), 0..5),
    ) {
        let body: Map<String, Value> = body.into_iter().map(|(key, value)| (key.to_string(), value)).collect();
        answer(route, Value::Object(body).to_string().as_bytes())?;
    }

    #[test]
    fn any_json_value_gets_an_answer_or_a_json_error(route in prop::sample::select(ROUTES.to_vec()), body in value()) {
        answer(route, body.to_string().as_bytes())?;
    }

    #[test]
    fn mutated_bodies_get_an_answer_or_a_json_error(
        route in prop::sample::select(ROUTES.to_vec()),
        edits in prop::collection::vec((any::<prop::sample::Index>(), 0..4_u8, any::<u8>()), 1..6),
    ) {
        let mut body = valid_body(route).0.to_string().into_bytes();
        for (at, kind, byte) in edits {
            let position = at.index(body.len() + 1);
            match kind {
                0 => body.insert(position, byte),
                1 if position < body.len() => body[position] = byte,
                2 if position < body.len() => { body.remove(position); }
                _ => body.truncate(position),
            }
        }
        answer(route, &body)?;
    }

    #[test]
    fn a_wrong_field_is_named(
        route in prop::sample::select(ROUTES.to_vec()),
        field in any::<prop::sample::Index>(),
        replacement in value(),
    ) {
        let (mut body, fields) = valid_body(route);
        let path = fields[field.index(fields.len())];
        let target = path.split('.').try_fold(&mut body, |object, key| object.as_object_mut().map(|map| map.entry(key).or_insert(Value::Null)));
        *target.expect("a field of an object") = replacement;
        let response = answer(route, body.to_string().as_bytes())?;
        if response.status != 200 {
            let message = response.error(response.status);
            let name = path.rsplit('.').next().expect("a name");
            prop_assert!(message.contains(name), "{route} {body}: `{name}` missing from: {message}");
        }
    }
}
