//! The geometry commands of the `bikedyn` binary: `estimate`, `--geometry` on the analysis
//! commands, `sweep`, and the SVG plots.

use std::path::{Path, PathBuf};

use crate::common::{ScratchDir, bikedyn, failure, json, success};
use bikedyn::analysis::CharacteristicPolynomial;
use bikedyn::geometry::Geometry;
use bikedyn::models;
use bikedyn::params::BENCHMARK_PARAMETERS;
use serde_json::Value;

const NOMINAL: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/data/nominal-bicycle.toml");
const BENCHMARK: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/data/benchmark.toml");

/// A fresh directory for this test's files.
fn scratch_dir(test: &str) -> ScratchDir {
    ScratchDir::new(&format!("cli-geometry-{test}"))
}

/// The nominal geometry file with one line's text replaced.
fn nominal_with(dir: &Path, name: &str, old: &str, new: &str) -> PathBuf {
    let text = std::fs::read_to_string(NOMINAL).unwrap();
    assert_eq!(text.matches(old).count(), 1, "`{old}` must occur once in the nominal file");
    let path = dir.join(name);
    std::fs::write(&path, text.replacen(old, new, 1)).unwrap();
    path
}

/// The arguments of `sweep --geometry GEOMETRY --vary VARY --from A --to B --steps N`
/// (`[A, B, N]` in `range`), then `extra`.
fn sweep_args<'a>(geometry: &'a str, vary: &'a str, range: [&'a str; 3], extra: &[&'a str]) -> Vec<&'a str> {
    let [from, to, steps] = range;
    let mut args = vec!["sweep", "--geometry", geometry, "--vary", vary, "--from", from, "--to", to, "--steps", steps];
    args.extend_from_slice(extra);
    args
}

/// The published weave speed of the benchmark bicycle (m/s).
fn published_weave_speed() -> f64 {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/data/meijaard2007.json");
    let data: Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    number(&data["critical_speeds"]["weave_speed_vw"])
}

fn number(value: &Value) -> f64 {
    value.as_f64().unwrap_or_else(|| panic!("{value} is not a number"))
}

/// Asserts that a number printed as JSON is `expected`, up to the last bit that JSON
/// parsing may round differently.
#[track_caller]
fn assert_printed(value: &Value, expected: f64, what: &str) {
    let got = number(value);
    assert!((got - expected).abs() <= f64::EPSILON * expected.abs(), "{what}: {got} printed for {expected}");
}

#[test]
fn estimate_prints_the_generated_benchmark_parameters_and_bodies() {
    let geometry = Geometry::from_file(NOMINAL).unwrap();
    let expected = geometry.benchmark_parameters().unwrap();
    let output = json(&["estimate", "--geometry", NOMINAL, "--json"]);
    let benchmark = output["benchmark"].as_object().unwrap();
    let mut names: Vec<&str> = benchmark.keys().map(String::as_str).collect();
    let mut all = BENCHMARK_PARAMETERS.to_vec();
    names.sort_unstable();
    all.sort_unstable();
    assert_eq!(names, all);
    for (name, value) in expected.iter() {
        assert_printed(&benchmark[name], value, name);
    }
    let bodies = output["bodies"].as_object().unwrap();
    for (key, body) in
        ["rear_wheel", "rear_frame_and_rider", "front_frame", "front_wheel"].iter().zip(geometry.bodies().unwrap())
    {
        assert_printed(&bodies[*key]["mass"], body.mass, key);
        assert_printed(&bodies[*key]["centre_of_mass"][2], body.centre_of_mass[2], key);
        assert_printed(&bodies[*key]["inertia"][0][2], body.inertia[0][2], key);
    }

    let table = success(&["estimate", "--geometry", NOMINAL]);
    for heading in ["mass (kg)", "centre of mass x, y, z (m)", "(kg m^2)", "rear frame and rider", "front wheel"] {
        assert!(table.contains(heading), "`{heading}` missing from:\n{table}");
    }
    let rider_mass = format!("{:.4}", bodies["rear_frame_and_rider"]["mass"].as_f64().unwrap());
    assert!(table.contains(&rider_mass), "{table}");
    assert!(table.contains("lam   =     0.29670597 rad"), "{table}");
}

#[test]
fn geometry_is_accepted_wherever_params_is() {
    let parameters = Geometry::from_file(NOMINAL).unwrap().benchmark_parameters().unwrap();
    let form = models::canonical_form(models::find("whipple").unwrap(), &parameters).unwrap();
    let expected = CharacteristicPolynomial::new(&form).unwrap().stability(20.0).unwrap();

    let stability = json(&["stability", "--geometry", NOMINAL, "--json"]);
    assert_printed(&stability["weave_speed"], expected.weave_speed.unwrap(), "weave speed");
    assert_printed(&stability["capsize_speed"], expected.capsize_speed.unwrap(), "capsize speed");

    let matrices = json(&["matrices", "--geometry", NOMINAL, "--json"]);
    assert_printed(&matrices["M"][0][1], form.m[(0, 1)], "M");
    assert_printed(&matrices["K2"][1][1], form.k2[(1, 1)], "K2");

    let eig = json(&["eig", "--geometry", NOMINAL, "--speeds", "0:6:3", "--json"]);
    assert_eq!(eig["speeds"].as_array().unwrap().len(), 3);

    let check = json(&["stability", "--geometry", NOMINAL, "--check-speed", "16km/h", "--json"]);
    assert_eq!(check["self_stable"], Value::Bool(true));

    for other in [["--params", BENCHMARK], ["--bicycle", "Benchmark"]] {
        let output = bikedyn(&["stability", "--geometry", NOMINAL, other[0], other[1]]);
        assert_eq!(output.status.code(), Some(2), "{other:?}");
        assert!(String::from_utf8_lossy(&output.stderr).contains("cannot be used with"), "{other:?}");
    }
}

#[test]
fn bad_geometry_files_name_the_key_and_fail() {
    let dir = scratch_dir("bad-files");
    let cases = [
        ("missing.toml", "trail = 0.0602 ", "# trail removed ", "[frame]: missing key `trail`"),
        (
            "wrong-type.toml",
            "wheelbase = 1.0287 ",
            "wheelbase = \"long\" ",
            "`wheelbase` must be a number (found: string)",
        ),
        (
            "negative.toml",
            "seat_tube_length = 0.5779 ",
            "seat_tube_length = -0.5779 ",
            "`seat_tube_length` = -0.5779 is out of range: expected a length > 0 (m)",
        ),
        (
            "angle.toml",
            "head_tube_angle_deg = 73.0 ",
            "head_tube_angle_deg = 105.0 ",
            "`head_tube_angle_deg` = 105 is out of range: expected an angle in (0, 90] degrees",
        ),
    ];
    for (name, old, new, message) in cases {
        let path = nominal_with(&dir, name, old, new);
        let path = path.to_str().unwrap();
        for command in [
            vec!["estimate", "--geometry", path],
            vec!["stability", "--geometry", path],
            sweep_args(path, "rider.mass", ["60", "80", "3"], &[]),
        ] {
            let stderr = failure(&command);
            assert!(stderr.starts_with(&format!("error: {path}, line ")), "{command:?}: {stderr}");
            assert!(stderr.contains(message), "{command:?}: `{message}` missing from: {stderr}");
        }
    }
    let stderr = failure(&["estimate", "--geometry", "no-such-geometry.toml"]);
    assert!(stderr.contains("no-such-geometry.toml: cannot read the geometry file"), "{stderr}");
}

#[test]
fn infeasible_geometry_is_an_error_naming_the_inputs_to_change() {
    let dir = scratch_dir("infeasible");
    let path = nominal_with(&dir, "long.toml", "wheelbase = 1.0287 ", "wheelbase = 1.5 ");
    let stderr = failure(&["estimate", "--geometry", path.to_str().unwrap()]);
    assert!(stderr.contains("the arms cannot reach the handlebar"), "{stderr}");
    assert!(stderr.contains("change rider.upper_arm_length"), "{stderr}");
}

#[test]
fn sweep_rows_span_the_range_with_the_critical_speeds() {
    let output = json(&sweep_args(NOMINAL, "trail", ["0", "0.12", "7"], &["--json"]));
    assert_eq!(output["parameter"], "trail");
    assert_eq!(output["unit"], "m");
    assert_eq!(number(&output["nominal"]), 0.0602);
    let rows = output["rows"].as_array().unwrap();
    let values: Vec<f64> = rows.iter().map(|row| number(&row["value"])).collect();
    assert_eq!(values.len(), 7);
    assert_eq!((values[0], values[6]), (0.0, 0.12));
    // No trail, no self-stability.
    assert_eq!(rows[0]["weave_speed"], Value::Null);
    assert_eq!(rows[0]["stable_intervals"], serde_json::json!([]));
    for row in &rows[1..] {
        let (weave, capsize) = (number(&row["weave_speed"]), number(&row["capsize_speed"]));
        assert!(weave < capsize, "{row}");
        assert_eq!(row["stable_intervals"][0], serde_json::json!([weave, capsize]), "{row}");
        assert!(row.get("error").is_none());
    }
    // A sweep starting at the nominal value starts at the nominal design.
    let from_nominal = json(&sweep_args(NOMINAL, "trail", ["0.0602", "0.1", "2"], &["--json"]));
    let stability = json(&["stability", "--geometry", NOMINAL, "--json"]);
    assert_eq!(from_nominal["rows"][0]["weave_speed"], stability["weave_speed"]);
    assert_eq!(from_nominal["rows"][0]["capsize_speed"], stability["capsize_speed"]);
}

#[test]
fn infeasible_points_are_rows_with_an_error() {
    let wheelbases = ["1.0", "1.5", "3"];
    let output = json(&sweep_args(NOMINAL, "wheelbase", wheelbases, &["--json"]));
    let rows = output["rows"].as_array().unwrap();
    assert!(rows[0]["weave_speed"].is_f64() && rows[1]["weave_speed"].is_f64());
    assert_eq!(rows[2]["weave_speed"], Value::Null);
    assert_eq!(rows[2]["capsize_speed"], Value::Null);
    assert!(rows[2]["error"].as_str().unwrap().contains("the arms cannot reach the handlebar"), "{}", rows[2]);

    let table = success(&sweep_args(NOMINAL, "wheelbase", wheelbases, &[]));
    assert!(table.contains("invalid: "), "{table}");
    let csv = success(&sweep_args(NOMINAL, "frame.wheelbase", wheelbases, &["--csv"]));
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines[0], "frame.wheelbase,weave_speed_m_per_s,capsize_speed_m_per_s,stable_intervals_m_per_s,error");
    assert_eq!(lines.len(), 4);
    assert!(lines[3].starts_with("1.5,,,,\""), "{}", lines[3]);
}

#[test]
fn sweeps_of_benchmark_parameters() {
    for source in [["--params", BENCHMARK], ["--bicycle", "Benchmark"]] {
        let output = json(&[
            "sweep", source[0], source[1], "--vary", "c", "--from", "0.02", "--to", "0.08", "--steps", "4", "--json",
        ]);
        let rows = output["rows"].as_array().unwrap();
        assert_eq!(output["unit"], "m");
        // The last point is the benchmark itself.
        assert!((number(&rows[3]["weave_speed"]) - published_weave_speed()).abs() < 1e-9, "{}", rows[3]);
    }
    let output = json(&["sweep", "--vary", "mB", "--from", "-5", "--to", "85", "--steps", "2", "--json"]);
    let error = output["rows"][0]["error"].as_str().unwrap();
    assert!(error.contains("mB"), "{error}");
    assert!(output["rows"][1]["weave_speed"].is_f64());
}

#[test]
fn badly_posed_sweeps_fail() {
    let sweep = |vary: &str, range: [&str; 3]| failure(&sweep_args(NOMINAL, vary, range, &[]));
    let stderr = sweep("fork_offset", ["0", "1", "5"]);
    assert!(
        stderr.contains("`fork_offset` is not a geometry input; the inputs are: frame.front_wheel_diameter"),
        "{stderr}"
    );
    assert!(sweep("trail", ["nan", "0.1", "5"]).contains("the start of the range must be a finite number"));
    assert!(sweep("trail", ["0", "inf", "5"]).contains("the end of the range must be a finite number"));
    assert!(sweep("trail", ["0.1", "0.1", "5"]).contains("nothing to vary"));
    let stderr =
        failure(&["sweep", "--params", BENCHMARK, "--vary", "trail", "--from", "0", "--to", "1", "--steps", "3"]);
    assert!(stderr.contains("`trail` is not a parameter of the model `whipple`"), "{stderr}");
}

#[test]
fn plots_are_written_as_svg_with_labelled_axes() {
    let dir = scratch_dir("plots");
    let eigenvalues = dir.join("eigenvalues.svg");
    success(&["eig", "--speeds", "0:10:1", "--plot", eigenvalues.to_str().unwrap()]);
    let svg = std::fs::read_to_string(&eigenvalues).unwrap();
    assert!(svg.starts_with("<svg"), "{}", &svg[..80]);
    for text in
        ["forward speed v (m/s)", "eigenvalue (1/s)", "weave 4.29 m/s", "capsize 6.02 m/s", "caster", "self-stable"]
    {
        assert!(svg.contains(text), "`{text}` missing from the eigenvalue plot");
    }

    let sweep = dir.join("trail.svg");
    success(&sweep_args(NOMINAL, "trail", ["0.005", "0.12", "5"], &["--plot", sweep.to_str().unwrap()]));
    let svg = std::fs::read_to_string(&sweep).unwrap();
    for text in ["trail (m)", "forward speed v (m/s)", "nominal 0.0602 m", "weave speed", "capsize speed"] {
        assert!(svg.contains(text), "`{text}` missing from the sweep plot");
    }

    let stderr = failure(&["eig", "--speeds", "2:2:1", "--plot", dir.join("none.svg").to_str().unwrap()]);
    assert!(stderr.contains("--plot needs a range of speeds"), "{stderr}");
    let stderr = failure(&["eig", "--plot", dir.join("missing-dir/x.svg").to_str().unwrap()]);
    assert!(stderr.contains("cannot write the plot"), "{stderr}");
}
