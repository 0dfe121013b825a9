//! BicycleParameters' YAML parameter sets (`runtime/data/bicycleparameters/parameter-sets`):
//! the benchmark set's published eigenvalues, the principal set's mass properties and round
//! trip, the leaning rider's eigenvalues against BicycleParameters' `MooreRiderLean2012Model`
//! (pinned in `tests/data/mooreriderlean2012-eigenvalues.json`), and bad files.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use bikedyn::params::library;
use bikedyn::params::principal::{PrincipalBody, PrincipalSet, PrincipalWheel};
use bikedyn::params::yaml_format::{self, Parameterization, YamlSet};
use generated::whipple;
use nalgebra::{Matrix3, Vector3};
use serde_json::Value;

use crate::common::{bikedyn, failure, json};

const SETS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/data/bicycleparameters/parameter-sets");

fn set_path(name: &str) -> String {
    format!("{SETS}/{name}")
}

fn scratch_file(name: &str, contents: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("bikedyn-yaml-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, contents).unwrap();
    path
}

/// The `values` of a YAML set as written, by a reader of its own (one `  key: number` a line).
fn written_values(path: &str) -> BTreeMap<String, f64> {
    let text = std::fs::read_to_string(path).unwrap();
    let values = text.split_once("values:\n").expect("a values mapping").1;
    values
        .lines()
        .map_while(|line| line.strip_prefix("  "))
        .map(|line| {
            let (key, value) = line.split_once(':').unwrap();
            (key.trim().to_string(), value.trim().parse().unwrap())
        })
        .collect()
}

fn read_set(path: &str) -> (Parameterization, YamlSet) {
    yaml_format::read(&std::fs::read_to_string(path).unwrap(), path).unwrap()
}

fn benchmark_of(path: &str) -> whipple::Parameters {
    match read_set(path) {
        (_, YamlSet::Benchmark(b)) => b,
        other => panic!("{path}: not a benchmark set: {other:?}"),
    }
}

/// Eigenvalues as [re, im] pairs from JSON.
fn pairs(value: &Value) -> Vec<(f64, f64)> {
    value.as_array().unwrap().iter().map(|e| (e[0].as_f64().unwrap(), e[1].as_f64().unwrap())).collect()
}

/// The largest distance from an eigenvalue of either list to the nearest of the other: the
/// lists compared as sets, matched by nearest.
fn set_distance(a: &[(f64, f64)], b: &[(f64, f64)]) -> f64 {
    let nearest = |from: &[(f64, f64)], to: &[(f64, f64)]| {
        from.iter()
            .map(|x| to.iter().map(|y| (x.0 - y.0).hypot(x.1 - y.1)).fold(f64::INFINITY, f64::min))
            .fold(0.0, f64::max)
    };
    nearest(a, b).max(nearest(b, a))
}

#[test]
fn the_meijaard2007_benchmark_set_gives_the_published_eigenvalues() {
    let path = set_path("meijaard2007-benchmark.yml");
    let (kind, _) = read_set(&path);
    assert_eq!(kind, Parameterization::Meijaard2007);
    let embedded = library::benchmark();
    let from_yaml = yaml_format::parse(&std::fs::read_to_string(&path).unwrap(), &path, &whipple_names()).unwrap().0;
    assert_eq!(from_yaml.iter().collect::<Vec<_>>(), embedded.iter().collect::<Vec<_>>());

    let published: Value = serde_json::from_str(include_str!("../../../tests/data/meijaard2007.json")).unwrap();
    let table = published["eigenvalue_table_v0_to_10"]["table"].as_array().unwrap().clone();
    let ours = json(&["eig", "--params", &path, "--speeds", "0:10:1", "--json"]);
    assert_eq!(table.len(), 11);
    for (row, got) in table.iter().zip(ours["eigenvalues"].as_array().unwrap()) {
        let (want, got) = (pairs(&row["eigenvalues_re_im"]), pairs(got));
        assert_eq!(want.len(), got.len());
        let error = set_distance(&want, &got);
        assert!(error <= 1e-11, "v = {}: {got:?}, published {want:?} (error {error:.2e})", row["v"]);
    }
}

fn whipple_names() -> Vec<&'static str> {
    whipple::PARAMETERS.iter().map(|p| p.name).collect()
}

/// The principal set as written in the file, read here without the library.
fn written_principal_set(values: &BTreeMap<String, f64>) -> PrincipalSet {
    let v = |key: &str| values[key];
    let body = |letter: &str| PrincipalBody {
        mass: v(&format!("m{letter}")),
        x: v(&format!("x{letter}")),
        z: v(&format!("z{letter}")),
        kaa: v(&format!("k{letter}aa")),
        kbb: v(&format!("k{letter}bb")),
        kyy: v(&format!("k{letter}yy")),
        alpha: v(&format!("alpha{letter}")),
    };
    let wheel = |letter: &str| PrincipalWheel {
        mass: v(&format!("m{letter}")),
        radius: v(&format!("r{letter}")),
        kaa: v(&format!("k{letter}aa")),
        kyy: v(&format!("k{letter}yy")),
    };
    PrincipalSet {
        w: v("w"),
        c: v("c"),
        lam: v("lam"),
        g: v("g"),
        rear_frame: body("D"),
        rider: body("P"),
        front_frame: body("H"),
        rear_wheel: wheel("R"),
        front_wheel: wheel("F"),
    }
}

/// The inertia tensor of a body about point `about`: principal moments m k² along the axes
/// a = (cos α, 0, −sin α), y and b = (sin α, 0, cos α), moved by the parallel-axis theorem.
fn tensor_about(mass: f64, centre: Vector3<f64>, moments: [f64; 3], alpha: f64, about: Vector3<f64>) -> Matrix3<f64> {
    let (sin, cos) = alpha.sin_cos();
    let axes = [Vector3::new(cos, 0.0, -sin), Vector3::y(), Vector3::new(sin, 0.0, cos)];
    let own: Matrix3<f64> = axes.iter().zip(moments).map(|(e, moment)| moment * e * e.transpose()).sum();
    let d = centre - about;
    own + mass * (d.norm_squared() * Matrix3::identity() - d * d.transpose())
}

fn benchmark_tensor(xx: f64, yy: f64, zz: f64, xz: f64) -> Matrix3<f64> {
    Matrix3::new(xx, 0.0, xz, 0.0, yy, 0.0, xz, 0.0, zz)
}

#[track_caller]
fn assert_close(got: f64, want: f64, what: &str) {
    assert!((got - want).abs() <= 1e-12 * want.abs().max(1.0), "{what}: {got:e}, expected {want:e}");
}

#[test]
fn a_moore2019_set_keeps_its_mass_centres_and_inertias() {
    let path = set_path("moore2019-browser-jason.yml");
    let p = written_principal_set(&written_values(&path));
    let b = benchmark_of(&path);
    let centre = |body: &PrincipalBody| Vector3::new(body.x, 0.0, body.z);
    let moments = |body: &PrincipalBody| [body.kaa, body.kyy, body.kbb].map(|k| body.mass * k * k);

    // Rear frame and rider: mass, first moment and inertia about the rear contact add up.
    let (frame, rider) = (&p.rear_frame, &p.rider);
    assert_close(b.mB, frame.mass + rider.mass, "mB");
    let first_moment = frame.mass * centre(frame) + rider.mass * centre(rider);
    assert_close(b.mB * b.xB, first_moment.x, "mB xB");
    assert_close(b.mB * b.zB, first_moment.z, "mB zB");
    let origin = Vector3::zeros();
    let parts = tensor_about(frame.mass, centre(frame), moments(frame), frame.alpha, origin)
        + tensor_about(rider.mass, centre(rider), moments(rider), rider.alpha, origin);
    let whole = tensor_about(b.mB, Vector3::new(b.xB, 0.0, b.zB), [0.0; 3], 0.0, origin)
        + benchmark_tensor(b.IBxx, b.IByy, b.IBzz, b.IBxz);
    for (got, want) in whole.iter().zip(parts.iter()) {
        assert_close(*got, *want, "rear frame and rider inertia about the rear contact");
    }

    // The front frame about its own mass centre; the wheels axisymmetric.
    let front = &p.front_frame;
    let own = tensor_about(front.mass, centre(front), moments(front), front.alpha, centre(front));
    for (got, want) in benchmark_tensor(b.IHxx, b.IHyy, b.IHzz, b.IHxz).iter().zip(own.iter()) {
        assert_close(*got, *want, "front frame inertia");
    }
    assert_eq!((b.mH, b.xH, b.zH), (front.mass, front.x, front.z));
    for (wheel, (m, r, ixx, iyy)) in
        [(p.rear_wheel, (b.mR, b.rR, b.IRxx, b.IRyy)), (p.front_wheel, (b.mF, b.rF, b.IFxx, b.IFyy))]
    {
        assert_eq!((m, r), (wheel.mass, wheel.radius));
        assert_close(ixx, wheel.mass * wheel.kaa * wheel.kaa, "wheel diametral moment");
        assert_close(iyy, wheel.mass * wheel.kyy * wheel.kyy, "wheel axial moment");
    }
    assert_eq!((b.w, b.c, b.lam, b.g), (p.w, p.c, p.lam, p.g));
}

#[test]
fn benchmark_to_principal_to_benchmark_is_the_identity() {
    let path = set_path("moore2019-browser-jason.yml");
    let principal = written_principal_set(&written_values(&path));
    let benchmark = library::benchmark();
    let benchmark = whipple::Parameters::from_set(&benchmark).unwrap();
    // A compact 60 kg rider near the benchmark rear frame's mass centre.
    let compact_rider = PrincipalBody { mass: 60.0, x: 0.3, z: -0.95, kaa: 0.1, kbb: 0.05, kyy: 0.1, alpha: 0.3 };
    for (b, rider) in [(principal.to_benchmark(), principal.rider), (benchmark, compact_rider)] {
        let there = PrincipalSet::from_benchmark(&b, &rider, "round trip").unwrap();
        for (got, want) in there.to_benchmark().to_array().into_iter().zip(b.to_array()) {
            assert_close(got, want, "benchmark → principal → benchmark");
        }
    }
    // And the other way, principal → benchmark → principal, with the file's own axes.
    let back = PrincipalSet::from_benchmark(&principal.to_benchmark(), &principal.rider, "round trip").unwrap();
    for (got, want) in [
        (back.rear_frame, principal.rear_frame),
        (back.front_frame, principal.front_frame),
        (back.rider, principal.rider),
    ] {
        for (g, w) in [(got.kaa, want.kaa), (got.kbb, want.kbb), (got.kyy, want.kyy), (got.alpha, want.alpha)] {
            assert_close(g, w, "principal → benchmark → principal");
        }
    }
}

#[test]
fn the_leaning_rider_matches_bicycleparameters_to_1e_8() {
    let reference: Value =
        serde_json::from_str(include_str!("../../../tests/data/mooreriderlean2012-eigenvalues.json")).unwrap();
    let sets = reference["sets"].as_object().unwrap();
    assert_eq!(sets.len(), 2, "without and with the hip spring and damper");
    let mut at_five = Vec::new();
    for (name, rows) in sets {
        let rows = rows.as_array().unwrap();
        assert_eq!(rows.len(), 21);
        let ours =
            json(&["eig", "--model", "rider_lean", "--params", &set_path(name), "--speeds", "0:10:0.5", "--json"]);
        for (row, got) in rows.iter().zip(ours["eigenvalues"].as_array().unwrap()) {
            let (want, got) = (pairs(&row["eigenvalues_re_im"]), pairs(got));
            assert_eq!(want.len(), 6, "the non-zero eigenvalues");
            assert_eq!(got.len(), 6);
            let error = set_distance(&want, &got);
            assert!(error <= 1e-8, "{name}, v = {}: {got:?}, BicycleParameters {want:?} ({error:.1e})", row["v"]);
        }
        at_five.push(pairs(&rows[10]["eigenvalues_re_im"]));
    }
    assert!(set_distance(&at_five[0], &at_five[1]) > 0.1, "the hip spring and damper change the eigenvalues");
}

#[test]
fn a_set_for_another_model_is_refused_naming_the_model() {
    let leaning = set_path("mooreriderlean2012-browser-jason.yml");
    let message = failure(&["eig", "--params", &leaning]);
    assert_eq!(
        message,
        format!(
            "error: {leaning}: a MooreRiderLean2012 parameter set is for the model `rider_lean`, not for `whipple`\n"
        )
    );
    let benchmark = set_path("moore2019-browser-jason.yml");
    let message = failure(&["stability", "--model", "rider_lean", "--params", &benchmark]);
    assert!(
        message.contains("a Moore2019 parameter set is for the model `whipple`, not for `rider_lean`"),
        "{message}"
    );
}

#[test]
fn yaml_is_recognised_by_its_content_too() {
    let text = std::fs::read_to_string(set_path("meijaard2007-browser-jason.yml")).unwrap();
    let path = scratch_file("browser-jason.params", &text);
    let by_content = json(&["stability", "--params", path.to_str().unwrap(), "--json"]);
    let by_name = json(&["stability", "--params", &set_path("meijaard2007-browser-jason.yml"), "--json"]);
    assert_eq!(by_content["weave_speed"], by_name["weave_speed"]);
    assert!(by_name["weave_speed"].is_number());
}

#[test]
fn bad_files_give_one_error_naming_file_line_and_key() {
    let good = std::fs::read_to_string(set_path("meijaard2007-benchmark.yml")).unwrap();
    let leaning = std::fs::read_to_string(set_path("mooreriderlean2012-browser-jason.yml")).unwrap();
    let cases: [(&str, String, &str); 8] = [
        ("malformed.yml", good.replace("  c: 0.08", "  c: [0.08"), ":19: not valid YAML"),
        ("missing.yml", good.replace("  xH: 0.9\n", ""), ": missing parameters: xH"),
        ("word.yml", good.replace("  c: 0.08", "  c: eight"), ":18: `c` = eight: expected a finite number"),
        ("nan.yml", good.replace("  c: 0.08", "  c: .nan"), ":18: `c` = NaN: expected a finite number"),
        ("kind.yml", good.replace("Meijaard2007", "Meijaard2008"), ":2: unknown parameterization `Meijaard2008`"),
        ("unknown.yml", good.replace("  c: 0.08", "  cc: 0.08"), ":18: unknown parameter `cc`"),
        ("no-values.yml", good.split("values:").next().unwrap().to_string(), ": no `values` key"),
        ("leaning.yml", leaning.replace("  l5: ", "  l5: x"), ": `l5` = x0.231223496809401: expected a finite number"),
    ];
    for (name, text, expected) in cases {
        let path = scratch_file(name, &text);
        let model = if name == "leaning.yml" { "rider_lean" } else { "whipple" };
        let message = failure(&["eig", "--model", model, "--params", path.to_str().unwrap()]);
        let prefix = format!("error: {}", path.display());
        assert!(message.starts_with(&prefix) && message.contains(expected), "{name}: {message}");
        assert_eq!(message.lines().count(), 1, "{name}: {message}");
    }
}

#[test]
fn a_fixed_quantity_of_a_principal_set_must_agree() {
    let text = std::fs::read_to_string(set_path("moore2019-browser-jason.yml")).unwrap();
    assert!(text.contains("  yD: 0.0\n"), "the file gives the fixed lateral offset");
    let path = scratch_file("lateral.yml", &text.replace("  yD: 0.0\n", "  yD: 0.01\n"));
    let message = failure(&["eig", "--params", path.to_str().unwrap()]);
    assert!(message.contains("`yD` = 0.01 is not accepted: the Moore2019 parameterisation fixes yD = 0"), "{message}");
}

#[test]
fn the_speed_in_a_set_is_not_a_parameter() {
    let text = std::fs::read_to_string(set_path("meijaard2007-benchmark.yml")).unwrap();
    let faster = scratch_file("faster.yml", &text.replace("  v: 5.0", "  v: 50.0"));
    let plain = scratch_file("plain.yml", &text);
    for path in [&faster, &plain] {
        assert!(Path::new(path).exists());
    }
    let run = |path: &PathBuf| bikedyn(&["stability", "--params", path.to_str().unwrap(), "--json"]);
    let (a, b) = (run(&faster), run(&plain));
    assert!(a.status.success() && a.stderr.is_empty(), "{}", String::from_utf8_lossy(&a.stderr));
    assert_eq!(a.stdout, b.stdout);
}
