//! Property-based fuzzing of every reader of user input: the model-spec parser, the parameter
//! readers (TOML and BicycleParameters text), the geometry reader with what it generates, the
//! raw-measurement reader (BicycleParameters' `Measured.txt`) with the parameters it derives, and
//! the speed grid. Inputs are random texts and mutations of the shipped files (bytes deleted,
//! fragments and extreme numbers inserted, numbers replaced); no input may panic, and every
//! error must name the file it came from (and, through it, the line or key).
//!
//! The short run (`cargo test`) takes [`SHORT_RUN`] cases per reader, 16 000 in all; the long
//! run, `cargo test -p bikedyn --test integration --release fuzz_long -- --ignored`, takes
//! [`LONG_RUN`] per reader, 1.6 million in all.

use std::path::Path;

use bikedyn::analysis::SpeedGrid;
use bikedyn::geometry::Geometry;
use bikedyn::models;
use bikedyn::params::measured::Measurements;
use bikedyn::params::{BENCHMARK_PARAMETERS, text_format, toml_format};
use bikedyn::{Design, ParameterSet};
use proptest::prelude::*;
use proptest::test_runner::{Config, TestRunner};

const SHORT_RUN: u32 = 2_000;
const LONG_RUN: u32 = 200_000;

/// The name every input is read under: errors must name it.
const SOURCE: &str = "fuzzed.toml";

const BENCHMARK: &str = include_str!("../../data/benchmark.toml");
const NOMINAL: &str = include_str!("../../data/nominal-bicycle.toml");
/// Raw measurements of both geometry styles: head tube (Browser), table heights with a split
/// fork and repeated measurements (Rigidcl).
const BROWSER_MEASURED: &str =
    include_str!("../../data/bicycleparameters/bicycles/Browser/RawData/BrowserMeasured.txt");
const RIGIDCL_MEASURED: &str =
    include_str!("../../data/bicycleparameters/bicycles/Rigidcl/RawData/RigidclMeasured.txt");

fn whipple_spec() -> String {
    std::fs::read_to_string(model_spec::models_dir().join("whipple.toml")).expect("the Whipple spec")
}

/// Fragments that parsers treat specially, and numbers at the edges of f64.
const FRAGMENTS: [&str; 28] = [
    "=",
    "[",
    "]",
    "[[",
    "]]",
    "\"",
    "'",
    "#",
    "\n",
    ",",
    ".",
    "-",
    "+/-",
    "e",
    "{",
    "}",
    "0",
    "-0.0",
    "1e308",
    "-1e308",
    "1e-320",
    "5e-324",
    "nan",
    "inf",
    "-inf",
    "9007199254740993",
    "é",
    "\u{0}",
];

/// One edit of a text: where (a fraction of its length), what (0: delete up to 8 bytes, 1:
/// insert a fragment, 2: replace the number there by a fragment) and which fragment.
type Edit = (f64, u8, usize);

fn edits() -> impl Strategy<Value = Vec<Edit>> {
    prop::collection::vec((0.0..1.0, 0u8..3, 0..FRAGMENTS.len()), 1..6)
}

/// `text` with `edits` applied, at character boundaries.
fn mutated(text: &str, edits: &[Edit]) -> String {
    let mut text = text.to_string();
    for &(at, kind, fragment) in edits {
        let mut position = (at * text.len() as f64) as usize;
        while !text.is_char_boundary(position) {
            position -= 1;
        }
        let fragment = FRAGMENTS[fragment];
        match kind {
            0 => {
                let mut end = (position + 8).min(text.len());
                while !text.is_char_boundary(end) {
                    end -= 1;
                }
                text.replace_range(position..end, "");
            }
            1 => text.insert_str(position, fragment),
            _ => {
                let end = text[position..]
                    .find(|c: char| !(c.is_ascii_digit() || c == '.' || c == 'e' || c == '-'))
                    .map_or(text.len(), |n| position + n);
                text.replace_range(position..end, fragment);
            }
        }
    }
    text
}

/// Random text from the fragments and printable characters, or a mutation of `base`.
fn text_around(base: String) -> impl Strategy<Value = String> {
    let random = prop::collection::vec(
        prop_oneof![prop::sample::select(FRAGMENTS.to_vec()).prop_map(str::to_string), "[a-zA-Z0-9_ .=]{1,8}"],
        0..40,
    )
    .prop_map(|parts| parts.concat());
    prop_oneof![1 => random, 4 => edits().prop_map(move |e| mutated(&base, &e))]
}

fn run(cases: u32, strategy: impl Strategy<Value = String>, property: impl Fn(&str)) {
    let mut runner = TestRunner::new(Config { cases, failure_persistence: None, ..Config::default() });
    runner
        .run(&strategy, |text| {
            property(&text);
            Ok(())
        })
        .unwrap_or_else(|failure| panic!("{failure}"));
}

fn names_the_source(error: impl std::fmt::Display, text: &str) {
    let message = error.to_string();
    assert!(message.starts_with(SOURCE), "the error does not name the file: {message}\n--- input:\n{text}");
    assert!(!message.contains('\n'), "a multi-line message: {message}");
}

/// A parameter set the readers accepted goes through the validation and the analyses
/// without a panic, NaN in a result, or an error that does not name it.
fn designed(set: ParameterSet, text: &str) {
    let whipple = models::find(models::DEFAULT_MODEL).unwrap();
    match Design::new(whipple, set) {
        Ok(design) => {
            if let Ok(stability) = design.stability(20.0) {
                assert!(stability.weave_speed.is_none_or(f64::is_finite), "{text}");
            }
            for (re, im) in design.eigenvalues(5.0) {
                assert!(re.is_finite() && im.is_finite(), "{text}");
            }
        }
        Err(error) => names_the_source(error, text),
    }
}

fn toml_parameters(text: &str) {
    match toml_format::parse(text, SOURCE, &BENCHMARK_PARAMETERS) {
        Ok(set) => designed(set, text),
        Err(error) => names_the_source(error, text),
    }
}

fn text_parameters(text: &str) {
    match text_format::parse(text, SOURCE, &BENCHMARK_PARAMETERS) {
        Ok((set, _)) => designed(set, text),
        Err(error) => names_the_source(error, text),
    }
}

/// The benchmark file in BicycleParameters' text format, `name = value+/-sigma`.
fn benchmark_text() -> String {
    BENCHMARK
        .lines()
        .map(|line| line.split('#').next().unwrap_or_default().trim())
        .filter(|line| !line.is_empty())
        .map(|line| format!("{line}+/-0.001\n"))
        .collect()
}

fn geometry(text: &str) {
    match Geometry::from_toml_str(text, SOURCE) {
        Ok(geometry) => {
            if let Err(error) = geometry.warnings() {
                names_the_source(error, text);
            }
            match geometry.benchmark_parameters() {
                Ok(set) => designed(set, text),
                Err(error) => names_the_source(error, text),
            }
        }
        Err(error) => names_the_source(error, text),
    }
}

fn measured(text: &str) {
    match Measurements::parse(text, SOURCE).and_then(|measurements| measurements.estimate()) {
        Ok(estimate) => {
            for (name, value) in estimate.parameters.iter() {
                let std = estimate.parameters.uncertainty(name);
                assert!(value.is_finite() && std.is_some_and(f64::is_finite), "{name} = {value} ± {std:?}\n{text}");
            }
            designed(estimate.parameters, text)
        }
        Err(error) => names_the_source(error, text),
    }
}

fn spec(text: &str) {
    if let Err(error) = model_spec::parse(text, Path::new(SOURCE)) {
        names_the_source(error, text);
    }
}

fn speed_grid(text: &str) {
    match text.parse::<SpeedGrid>() {
        Ok(grid) => {
            let speeds = grid.speeds();
            assert!(!speeds.is_empty() && speeds.len() <= bikedyn::analysis::MAX_SPEEDS, "{text}");
            assert!(speeds.iter().all(|v| v.is_finite() && v.abs() <= bikedyn::analysis::MAX_SPEED), "{text}");
        }
        Err(error) => assert!(error.to_string().starts_with("speed grid"), "{error}"),
    }
}

/// START:STOP:STEP from numbers at the edges, or mutations of a valid grid.
fn grids() -> impl Strategy<Value = String> {
    let number = prop_oneof![
        prop::sample::select(FRAGMENTS.to_vec()).prop_map(str::to_string),
        any::<f64>().prop_map(|x| x.to_string()),
        (-20.0..20.0f64).prop_map(|x| x.to_string()),
    ];
    prop_oneof![
        (number.clone(), number.clone(), number).prop_map(|(a, b, c)| format!("{a}:{b}:{c}")),
        text_around("0:10:0.01".to_string()),
    ]
}

fn all_readers(cases: u32) {
    run(cases, text_around(BENCHMARK.to_string()), toml_parameters);
    run(cases, text_around(benchmark_text()), text_parameters);
    run(cases, text_around(NOMINAL.to_string()), geometry);
    run(cases, text_around(BROWSER_MEASURED.to_string()), measured);
    run(cases, text_around(RIGIDCL_MEASURED.to_string()), measured);
    run(cases, text_around(whipple_spec()), spec);
    run(cases, grids(), speed_grid);
    // Parameter values anywhere in f64, in both formats.
    let values = prop::collection::vec((0..BENCHMARK_PARAMETERS.len(), any::<f64>()), 1..4).prop_map(|changes| {
        let mut text = BENCHMARK.to_string();
        for (k, value) in changes {
            let name = BENCHMARK_PARAMETERS[k];
            let line = text.lines().find(|l| l.starts_with(&format!("{name} = "))).unwrap().to_string();
            text = text.replacen(&line, &format!("{name} = {value:?}"), 1);
        }
        text
    });
    run(cases, values, toml_parameters);
}

#[test]
fn fuzzed_inputs_never_panic_and_errors_name_the_file() {
    all_readers(SHORT_RUN);
}

#[test]
#[ignore = "the long run: a million cases, minutes in release"]
fn fuzz_long() {
    all_readers(LONG_RUN);
}
