//! `bikedyn stability --batch`: a design a row, in input order; parts of a file concatenate
//! to the whole; an invalid row gets its error and the others their speeds; bad files are
//! refused naming the column and the line.

use std::io::Write;
use std::path::Path;
use std::process::{Command, Stdio};

use bikedyn::geometry::Geometry;
use bikedyn::models;
use bikedyn::params::library;
use bikedyn::{Design, ParameterSet};
use serde_json::Value;

use super::common::{ScratchDir, failure, json, success};

const NOMINAL: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/data/nominal-bicycle.toml");

fn scratch_dir(test: &str) -> ScratchDir {
    ScratchDir::new(&format!("batch-{test}"))
}

fn whipple() -> &'static models::Model {
    models::find(models::DEFAULT_MODEL).unwrap()
}

/// The benchmark's parameters scaled row by row (a few percent, deterministically), as CSV
/// lines under a header; row `invalid` has a negative front wheel mass.
fn designs(rows: usize, invalid: usize) -> (String, Vec<ParameterSet>) {
    let names: Vec<&str> = whipple().parameters.iter().map(|p| p.name).collect();
    let benchmark = library::benchmark();
    let mut text = names.join(",") + "\n";
    let mut sets = Vec::new();
    for row in 0..rows {
        let mut set = ParameterSet::new("row");
        let cells: Vec<String> = names
            .iter()
            .enumerate()
            .map(|(k, name)| {
                let scale = 1.0 + 0.03 * (((row * 7 + k * 3) % 11) as f64 / 10.0 - 0.5);
                let mut value = benchmark.get(name).unwrap() * if *name == "g" { 1.0 } else { scale };
                if row == invalid && *name == "mF" {
                    value = -3.0;
                }
                set.set(*name, value);
                value.to_string()
            })
            .collect();
        text += &(cells.join(",") + "\n");
        sets.push(set);
    }
    (text, sets)
}

fn write(dir: &Path, name: &str, text: &str) -> String {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path.to_str().unwrap().to_string()
}

fn cell(text: &str) -> Option<f64> {
    (!text.is_empty()).then(|| text.parse().unwrap())
}

#[test]
fn rows_get_the_librarys_speeds_and_an_invalid_row_its_error() {
    let dir = scratch_dir("rows");
    let (text, sets) = designs(12, 5);
    let path = write(&dir, "designs.csv", &text);
    let output = success(&["stability", "--batch", &path, "--check-speed", "5"]);
    let lines: Vec<&str> = output.lines().collect();
    assert_eq!(lines.len(), 13);
    let header: Vec<&str> = lines[0].split(',').collect();
    let inputs = whipple().parameters.len();
    assert_eq!(header[inputs..], ["weave_speed", "capsize_speed", "weave_birth_speed", "self_stable_at", "error"]);
    for (row, (line, set)) in lines[1..].iter().zip(sets).enumerate() {
        let cells: Vec<&str> = line.splitn(inputs + 5, ',').collect();
        assert_eq!(cells[..inputs].join(",") + "\n", text.lines().nth(row + 1).unwrap().to_string() + "\n");
        if row == 5 {
            assert!(cells[inputs..inputs + 4].iter().all(|c| c.is_empty()), "{line}");
            assert!(cells[inputs + 4].starts_with("the row: mF = -3"), "{line}");
            continue;
        }
        let stability = Design::new(whipple(), set).unwrap().stability(20.0).unwrap();
        assert_eq!(cell(cells[inputs]), stability.weave_speed, "{line}");
        assert_eq!(cell(cells[inputs + 1]), stability.capsize_speed, "{line}");
        assert_eq!(cell(cells[inputs + 2]), stability.weave_birth_speed, "{line}");
        assert_eq!(cells[inputs + 3], stability.at(5.0).self_stable.to_string());
        assert_eq!(cells[inputs + 4], "");
    }
}

#[test]
fn a_file_split_in_three_concatenates_to_the_whole() {
    let dir = scratch_dir("split");
    let (text, _) = designs(40, 17);
    let lines: Vec<&str> = text.lines().collect();
    let header = lines[0];
    let whole = success(&["stability", "--batch", &write(&dir, "whole.csv", &text)]);
    let mut parts = String::new();
    for (k, range) in [1..15, 15..16, 16..41].into_iter().enumerate() {
        let part = std::iter::once(header).chain(lines[range].iter().copied()).collect::<Vec<_>>().join("\n") + "\n";
        let path = write(&dir, &format!("part{k}.csv"), &part);
        let mut args = vec!["stability", "--batch", &path];
        if k > 0 {
            args.push("--no-header");
        }
        parts += &success(&args);
    }
    assert_eq!(parts, whole);
}

#[test]
fn standard_input_and_json_give_the_same_rows() {
    let (text, _) = designs(6, 2);
    let mut child = Command::new(env!("CARGO_BIN_EXE_bikedyn"))
        .args(["stability", "--batch", "-", "--json"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    child.stdin.take().unwrap().write_all(text.as_bytes()).unwrap();
    let output = child.wait_with_output().unwrap();
    assert!(output.status.success());
    let document: Value = serde_json::from_slice(&output.stdout).unwrap();
    let rows = document["rows"].as_array().unwrap();
    let dir = scratch_dir("stdin");
    let csv = success(&["stability", "--batch", &write(&dir, "designs.csv", &text)]);
    for (row, line) in rows.iter().zip(csv.lines().skip(1)) {
        let cells: Vec<&str> = line.split(',').collect();
        let inputs = whipple().parameters.len();
        assert_eq!(row["mF"].as_f64(), cell(cells[inputs - 3]));
        assert_eq!(row["weave_speed"].as_f64(), cell(cells[inputs]));
        assert_eq!(row["capsize_speed"].as_f64(), cell(cells[inputs + 1]));
        assert_eq!(row["error"].is_null(), cells[inputs + 3].is_empty());
    }
    assert!(rows[2]["error"].as_str().unwrap().contains("mF"));
}

#[test]
fn geometry_rows_override_the_base_inputs() {
    let dir = scratch_dir("geometry");
    let text = "frame.wheelbase,frame.trail\n1.0287,0.0602\n1.1,0.07\n0.9,0.05\n";
    let path = write(&dir, "geometry.csv", text);
    let output = json(&["stability", "--batch", &path, "--geometry", NOMINAL, "--json"]);
    let base = Geometry::from_file(NOMINAL).unwrap();
    for (row, line) in output["rows"].as_array().unwrap().iter().zip(text.lines().skip(1)) {
        let [wheelbase, trail] = [0, 1].map(|k| line.split(',').nth(k).unwrap().parse::<f64>().unwrap());
        let geometry = base.with_input("frame.wheelbase", wheelbase).unwrap().with_input("frame.trail", trail).unwrap();
        let design = Design::new(whipple(), geometry.benchmark_parameters().unwrap()).unwrap();
        let stability = design.stability(20.0).unwrap();
        assert_eq!(row["frame.wheelbase"].as_f64(), Some(wheelbase));
        assert_eq!(row["weave_speed"].as_f64(), stability.weave_speed, "{row}");
        assert_eq!(row["capsize_speed"].as_f64(), stability.capsize_speed, "{row}");
    }
}

#[test]
fn bad_files_are_refused_naming_the_column_and_the_line() {
    let dir = scratch_dir("bad");
    let (text, _) = designs(3, usize::MAX);
    let header = text.lines().next().unwrap();
    let cases = [
        ("empty.csv", String::new(), "the file is empty"),
        ("missing.csv", text.replacen(",IFyy", "", 1), "line 1: no column for the parameter `IFyy`"),
        ("unknown.csv", text.replacen("IFyy", "IFzz", 1), "line 1: column `IFzz` is not a parameter"),
        ("twice.csv", text.replacen("IFyy", "IFxx", 1), "line 1: column `IFxx` appears twice"),
        ("word.csv", text.replacen("\n1", "\nheavy", 1), "line 2, column `w`: `heavy"),
        ("short.csv", format!("{header}\n1,2,3\n"), "line 2: 3 cells, expected 26"),
    ];
    for (name, content, expected) in cases {
        let path = write(&dir, name, &content);
        let stderr = failure(&["stability", "--batch", &path]);
        assert_eq!(stderr.lines().count(), 1, "{name}: {stderr}");
        assert!(stderr.contains(&path) && stderr.contains(expected), "{name}: {stderr}");
    }
    let stderr = failure(&["stability", "--batch", &write(&dir, "g.csv", "frame.bogus\n1\n"), "--geometry", NOMINAL]);
    assert!(stderr.contains("column `frame.bogus` is not a geometry input"), "{stderr}");
}
