//! The web server of `bikedyn serve`, started in this process on a free loopback port and
//! spoken to over TCP: its answers, and its JSON errors for malformed and hostile requests,
//! after which it must still answer.

use bikedyn::inverse_design::{self, DesignInput, Outcome, Target};
use bikedyn::{geometry, models, web};
use serde_json::{Value, json};

use crate::web_client::{exchange, get, post, post_json, post_with_type};

fn whipple() -> &'static models::Model {
    models::find(models::DEFAULT_MODEL).unwrap()
}

#[test]
fn the_page_and_its_files_are_served() {
    for (path, content_type, contains) in [
        ("/", "text/html", "<canvas id=\"plot\""),
        ("/app.js", "text/javascript", "/api/analyse"),
        ("/style.css", "text/css", ".card"),
    ] {
        let response = get(path);
        assert_eq!(response.status, 200, "{path}");
        assert!(response.content_type.starts_with(content_type), "{path}: {}", response.content_type);
        assert!(String::from_utf8_lossy(&response.body).contains(contains), "{path}");
    }
    let page = String::from_utf8(get("/").body).unwrap();
    assert!(!page.contains("http://") && !page.contains("https://"), "the page loads nothing from elsewhere");
}

#[test]
fn the_library_and_the_adjustable_inputs_are_listed() {
    let answer = get("/api/bicycles").json();
    let names: Vec<&str> = answer["bicycles"].as_array().unwrap().iter().map(|b| b["name"].as_str().unwrap()).collect();
    assert!(names.contains(&"Browser+Jason") && names.contains(&"Benchmark") && !names.contains(&"Tms"), "{names:?}");
    let inputs = answer["geometry"]["inputs"].as_array().unwrap();
    let trail = inputs.iter().find(|input| input["name"] == "trail").unwrap();
    assert_eq!(trail["value"], 0.0602);
    assert_eq!((trail["min"].as_f64(), trail["max"].as_f64()), (Some(0.0), Some(0.15)));
    let mass = inputs.iter().find(|input| input["name"] == "rider_mass").unwrap();
    assert_eq!((mass["value"].as_f64(), mass["min"].as_f64()), (Some(70.0), Some(web::RIDER_MASS_BOUNDS.0)));
}

#[test]
fn analyses_match_the_library() {
    let changed = geometry::nominal().with_input("trail", 0.08).unwrap().with_input("rider.mass", 90.0).unwrap();
    let expected = inverse_design::geometry_stability(whipple(), &changed).unwrap();
    let answer = post_json("/api/analyse", &json!({ "geometry": { "trail": 0.08, "rider_mass": 90 }, "max_speed": 8 }));
    assert_eq!(answer["stability"], serde_json::to_value(&expected).unwrap());
    assert_eq!(answer["source"], changed.source());
    let speeds = answer["speeds"].as_array().unwrap();
    assert_eq!(speeds.len(), web::SWEEP_POINTS);
    assert_eq!((speeds[0].as_f64(), speeds[web::SWEEP_POINTS - 1].as_f64()), (Some(0.0), Some(8.0)));
    assert_eq!(answer["eigenvalues"][0].as_array().unwrap().len(), 4);
    let view = &answer["side_view"];
    assert_eq!(view["trail"], 0.08);
    let points = view["geometry"]["points"].as_object().unwrap();
    assert_eq!(points.len(), 25);
    assert_eq!(points["front_contact"], json!([view["wheelbase"], 0.0]));
    assert_eq!(points["rear_hub"], json!([0.0, view["rear_wheel_radius"]]));

    let browser = post_json("/api/analyse", &json!({ "bicycle": "browser+jason" }));
    assert_eq!(browser["source"], "Browser+Jason");
    assert_eq!(browser["side_view"]["geometry"], Value::Null);
    assert_eq!(browser["speeds"].as_array().unwrap().last().and_then(Value::as_f64), Some(10.0));

    // The speed check is the library's: without a speed none, with one `Stability::at`.
    assert_eq!(browser["speed_check"], Value::Null);
    let library = bikedyn::Design::new(whipple(), bikedyn::params::library::bicycle("Browser+Jason").unwrap()).unwrap();
    for speed in [10.0 / 3.6, 5.0, 40.0_f64] {
        let checked = post_json("/api/analyse", &json!({ "bicycle": "Browser+Jason", "check_speed": speed }));
        let expected = library.stability(speed.max(20.0)).unwrap().at(speed);
        assert_eq!(checked["speed_check"], serde_json::to_value(expected).unwrap(), "{speed} m/s");
    }
    assert_eq!(
        post_json("/api/analyse", &json!({ "bicycle": "Browser+Jason", "check_speed": 5.0 }))["speed_check"]["self_stable"],
        true
    );
}

#[test]
fn the_rider_effort_is_the_least_lean_rate_gain_of_the_library() {
    assert_eq!(post_json("/api/analyse", &json!({ "bicycle": "Benchmark" }))["rider_effort"], Value::Null);
    let library = bikedyn::Design::new(whipple(), bikedyn::params::library::benchmark()).unwrap();
    let path = bikedyn::control::FeedbackPath::parse(whipple(), "steer_torque/lean_rate").unwrap();
    for speed in [10.0 / 3.6, 5.0, 7.0] {
        let effort =
            &post_json("/api/analyse", &json!({ "bicycle": "Benchmark", "check_speed": speed }))["rider_effort"];
        let expected = library.stabilising_gains(speed, path).unwrap();
        assert_eq!(effort["input"], "steer_torque");
        assert_eq!(effort["state"], "lean_rate");
        assert_eq!(effort["least_gain"], json!(expected.least_gain), "{speed} m/s: {effort}");
        let intervals: Vec<[Option<f64>; 2]> = expected.intervals.iter().map(|&(lo, hi)| [lo, hi]).collect();
        assert_eq!(effort["stabilising_gains"], json!(intervals));
    }
}

#[test]
fn a_design_matches_the_library() {
    let target = Target::new(3.4, None).unwrap();
    let Outcome::Met(expected) =
        inverse_design::design(whipple(), &geometry::nominal(), &[DesignInput::Trail], &target).unwrap()
    else {
        panic!("the library finds no design")
    };
    let answer = post_json("/api/design", &json!({ "weave_below": 3.4, "vary": ["trail"] }));
    assert_eq!(answer["outcome"]["result"], "met");
    assert_eq!(answer["outcome"]["inputs"][0]["designed"].as_f64(), Some(expected.inputs[0].designed));
    let impossible = post_json("/api/design", &json!({ "weave_below": 0.5 }));
    assert_eq!(impossible["outcome"]["result"], "no_design_within_bounds");
}

#[test]
fn bad_requests_get_json_errors_and_the_server_keeps_serving() {
    let analyse_error = |body: &str, status: u16| post("/api/analyse", body).error(status);
    let contains = |message: String, part: &str| assert!(message.contains(part), "`{part}` missing from: {message}");

    // Not JSON, or JSON of the wrong shape.
    analyse_error("{\"geometry\": {\"trail\": 0.07", 400);
    analyse_error("{\"geometry\": {\"trail\": NaN}}", 400);
    contains(analyse_error("{\"geometry\": {\"trail\": 1e999}}", 400), "number out of range");
    contains(analyse_error("{\"geometry\": {\"trail\": \"NaN\"}}", 422), "invalid type: string \"NaN\"");
    contains(analyse_error("{\"geometri\": {}}", 422), "unknown field `geometri`");
    contains(
        analyse_error(&format!("{{\"geometry\": {{\"trail\": {}0{}}}}}", "[".repeat(4000), "]".repeat(4000)), 422),
        "invalid type",
    );
    assert_eq!(post_with_type("/api/analyse", "application/json", &[0xff, 0xfe, b'{']).status, 400);

    // Values out of range, unknown names.
    contains(
        analyse_error("{\"geometry\": {\"trail\": 0.5}}", 422),
        "geometry.trail = 0.5 m is out of range: expected 0 to 0.15 m",
    );
    contains(
        analyse_error("{\"geometry\": {\"rider_mass\": -70}}", 422),
        "geometry.rider_mass = -70 kg is out of range",
    );
    contains(
        analyse_error("{\"geometry\": {\"fork_rake\": 0.04}}", 422),
        "geometry.fork_rake is not an adjustable input",
    );
    contains(analyse_error("{\"geometry\": {\"wheelbase\": 1.4}}", 422), "the arms cannot reach the handlebar");
    contains(analyse_error("{\"bicycle\": \"Tandem\"}", 422), "no bicycle `Tandem` in the library");
    contains(analyse_error("{\"bicycle\": \"Tms\"}", 422), "wheel radius");
    contains(analyse_error("{\"bicycle\": \"Benchmark\", \"geometry\": {}}", 422), "not both");
    contains(analyse_error("{\"max_speed\": 0}", 422), "max_speed = 0 m/s is out of range");
    contains(analyse_error("{\"max_speed\": 1e300}", 422), "max_speed");

    let design_error = |body: &str| post("/api/design", body).error(422);
    contains(design_error("{\"weave_below\": -1}"), "the weave speed bound is -1 m/s");
    contains(design_error("{\"weave_below\": 4, \"capsize_above\": 3}"), "the capsize speed bound is 3 m/s");
    contains(design_error("{\"weave_below\": 4, \"vary\": []}"), "no input to vary");
    contains(design_error("{\"weave_below\": 4, \"vary\": [\"fork_rake\"]}"), "unknown variant `fork_rake`");
    contains(design_error("{\"vary\": [\"trail\"]}"), "missing field `weave_below`");
    contains(
        design_error("{\"weave_below\": 4, \"geometry\": {\"trail\": 0.2}}"),
        "geometry.trail = 0.2 m is out of range",
    );

    // The wrong content type, a body too large (with and without its length), wrong routes.
    let wrong_type = post_with_type("/api/analyse", "text/plain", b"{}").error(415);
    contains(wrong_type, "Content-Type: application/json");
    let padded = format!("{{\"geometry\": {{}}{}}}", " ".repeat(web::BODY_LIMIT));
    contains(post("/api/analyse", &padded).error(413), "length limit exceeded");
    let chunk = " ".repeat(web::BODY_LIMIT + 1);
    let chunked = format!("{:x}\r\n{chunk}\r\n0\r\n\r\n", chunk.len());
    let response = exchange(
        "POST /api/analyse HTTP/1.1\r\nContent-Type: application/json\r\nTransfer-Encoding: chunked",
        chunked.as_bytes(),
    );
    contains(response.error(413), "length limit exceeded");
    contains(get("/api/analyse").error(405), "method not allowed");
    contains(exchange("DELETE /api/bicycles HTTP/1.1", b"").error(405), "method not allowed");
    contains(get("/etc/passwd").error(404), "no such page");

    // Still serving.
    assert_eq!(get("/api/bicycles").status, 200);
    assert_eq!(post_json("/api/analyse", &json!({}))["source"], "nominal-bicycle.toml");
}

#[test]
fn a_push_is_simulated_like_the_command_line() {
    use bikedyn::simulation::{Equations, Loads, Settings, Start, simulate};
    let answer = post_json("/api/simulate", &json!({ "bicycle": "Benchmark", "speed": 5.0 }));
    let t = answer["t"].as_array().expect("t");
    assert_eq!(t.len(), 501, "10 s every 0.02 s");
    assert_eq!(answer["summary"]["fell_over"], false);

    let mut equations = Equations::new(whipple(), &bikedyn::params::library::benchmark()).expect("equations");
    let start = Start { speed: 5.0, coordinates: vec![], speeds: vec![("lean_rate".into(), 0.5)] };
    let direct = simulate(&mut equations, &start, &Loads::default(), &Settings::new(10.0, 0.02)).expect("runs");
    let lean: Vec<f64> = answer["lean"].as_array().expect("lean").iter().map(|x| x.as_f64().expect("number")).collect();
    let expected = direct.column("lean").expect("lean");
    assert_eq!(lean.len(), expected.len());
    // Equal up to the last bit that JSON's decimal text may change.
    assert!(lean.iter().zip(expected).all(|(a, b)| (a - b).abs() <= 1e-15 * b.abs()), "{lean:?}");

    // Slow, the adjustable bicycle falls; a push to the left makes the lean negative.
    let slow = post_json("/api/simulate", &json!({ "speed": 2.0, "lean_rate": -0.5 }));
    assert_eq!(slow["summary"]["fell_over"], true);
    assert!(slow["summary"]["fall_time"].as_f64().expect("a fall time") < 10.0);
    assert!(slow["lean"][5].as_f64().expect("number") < 0.0);

    let error = |body: &str| post("/api/simulate", body).error(422);
    let contains = |message: String, part: &str| assert!(message.contains(part), "`{part}` missing from: {message}");
    contains(error("{\"speed\": 25}"), "speed = 25 m/s is out of range: expected 0 to 20 m/s");
    contains(error("{\"speed\": 5, \"lean_rate\": 3}"), "lean_rate = 3 rad/s is out of range");
    contains(error("{\"speed\": 5, \"duration\": 100}"), "duration = 100 s is out of range");
    contains(error("{\"speed\": 5, \"bicycle\": \"Tandem\"}"), "no bicycle `Tandem` in the library");
    contains(error("{}"), "missing field `speed`");
}

#[test]
fn the_analysis_gives_the_uncertainty_band_where_the_bicycle_carries_one() {
    let browser = post_json("/api/analyse", &json!({ "bicycle": "Browser" }));
    let model = whipple();
    let set = bikedyn::params::library::bicycle("Browser").unwrap();
    let inputs = bikedyn::uncertainty::UncertainInputs::from_parameter_set(model, &set).unwrap();
    let design = bikedyn::Design::new(model, set).unwrap();
    let expected = design.critical_speed_uncertainty(&inputs.covariance(), 20.0).unwrap();
    assert_eq!(browser["uncertainty"]["weave_speed_std"], json!(expected.weave.unwrap().std));
    assert_eq!(browser["uncertainty"]["capsize_speed_std"], json!(expected.capsize.unwrap().std));
    // The benchmark's values are exact, and the adjustable bicycle's computed.
    assert_eq!(post_json("/api/analyse", &json!({ "bicycle": "Benchmark" }))["uncertainty"], Value::Null);
    assert_eq!(post_json("/api/analyse", &json!({}))["uncertainty"], Value::Null);
}
