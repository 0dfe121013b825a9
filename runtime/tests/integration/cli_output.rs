//! How every command writes: a failed write is an error line and exit 1, never a panic;
//! JSON compact for scripts and indented with `--pretty`; large outputs streamed with the
//! library's numbers exactly.

use std::fs::File;
use std::io::{BufRead, BufReader};
use std::process::{Command, Stdio};

use bikedyn::Design;
use bikedyn::models;
use bikedyn::params::library;
use serde_json::Value;

use super::common::{bikedyn, json, success};

const BIN: &str = env!("CARGO_BIN_EXE_bikedyn");

#[test]
fn a_full_disk_is_an_error_naming_the_failed_write_for_every_command() {
    let commands: &[&[&str]] = &[
        &[],
        &["stability", "--json"],
        &["stability", "--check-speed", "10km/h"],
        &["eig"],
        &["eig", "--json", "--speeds", "0:10:0.001"],
        &["eig", "--csv", "--vectors"],
        &["matrices", "--json"],
        &["models"],
        &["bicycles", "--json"],
        &["eom", "--speed", "5", "--lean", "0.1"],
        &["simulate", "--speed", "5", "--lean-rate", "0.5", "--duration", "1", "--csv"],
        &["sweep", "--vary", "c", "--from", "0", "--to", "0.2", "--steps", "3"],
    ];
    for args in commands {
        let full = File::options().write(true).open("/dev/full").expect("/dev/full");
        let output = Command::new(BIN).args(*args).stdout(full).output().expect("the built binary runs");
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(1), "{args:?}: {stderr}");
        assert!(!stderr.contains("panicked"), "{args:?} panicked: {stderr}");
        assert_eq!(stderr.lines().count(), 1, "{args:?}: {stderr}");
        assert!(stderr.starts_with("error: cannot write the output: "), "{args:?}: {stderr}");
    }
}

#[test]
fn a_reader_that_stops_early_ends_the_program_quietly() {
    let mut child = Command::new(BIN)
        .args(["eig", "--speeds", "0:10:0.0001", "--csv"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the built binary runs");
    let mut first = String::new();
    BufReader::new(child.stdout.take().unwrap()).read_line(&mut first).unwrap();
    assert!(first.starts_with("speed_m_per_s,"), "{first}");
    let output = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(stderr.is_empty(), "{stderr}");
}

#[test]
fn json_is_compact_for_scripts_and_indented_with_pretty() {
    for args in [&["stability", "--json"][..], &["eig", "--json", "--vectors", "--speeds", "0:2:1"]] {
        let compact = success(args);
        assert_eq!(compact.lines().count(), 1, "{args:?}: {compact}");
        let pretty = success(&[args, &["--pretty"]].concat());
        assert!(pretty.lines().count() > 10 && pretty.contains("\n  \""), "{args:?}: {pretty}");
        let (compact, pretty): (Value, Value) =
            (serde_json::from_str(&compact).unwrap(), serde_json::from_str(&pretty).unwrap());
        assert_eq!(compact, pretty);
    }
}

/// Speeds `0:10:0.0005`, more than a wave of blocks, as the CLI's grid gives them.
fn fine_grid() -> Vec<f64> {
    bikedyn::analysis::SpeedGrid::new(0.0, 10.0, 0.0005).unwrap().speeds()
}

#[test]
fn streamed_eigenvalues_are_the_librarys_exactly() {
    let design = Design::new(models::find(models::DEFAULT_MODEL).unwrap(), library::benchmark()).unwrap();
    let speeds = fine_grid();
    let expected = design.eigenvalue_sweep(&speeds);
    let document = json(&["eig", "--json", "--speeds", "0:10:0.0005"]);
    let got_speeds: Vec<f64> = serde_json::from_value(document["speeds"].clone()).unwrap();
    assert_eq!(got_speeds, speeds);
    let got: Vec<Vec<[f64; 2]>> = serde_json::from_value(document["eigenvalues"].clone()).unwrap();
    assert_eq!(got.len(), expected.len());
    for (row, expected) in got.iter().zip(&expected) {
        let expected: Vec<[f64; 2]> = expected.iter().map(|&(re, im)| [re, im]).collect();
        assert_eq!(row, &expected);
    }
    let csv = success(&["eig", "--csv", "--speeds", "0:10:0.0005"]);
    let rows: Vec<Vec<f64>> =
        csv.lines().skip(1).map(|line| line.split(',').map(|cell| cell.parse().unwrap()).collect()).collect();
    assert_eq!(rows.len(), speeds.len());
    for ((row, v), expected) in rows.iter().zip(&speeds).zip(&expected) {
        let flat: Vec<f64> = std::iter::once(*v).chain(expected.iter().flat_map(|&(re, im)| [re, im])).collect();
        assert_eq!(row, &flat);
    }
}

#[test]
fn streamed_json_carries_the_warnings_of_the_command() {
    let output = bikedyn(&["eig", "--json", "--bicycle", "Browser", "--speeds", "0:10:0.0005"]);
    assert!(output.status.success());
    let document: Value = serde_json::from_slice(&output.stdout).unwrap();
    let warnings = document["warnings"].as_array().unwrap();
    assert!(warnings[0].as_str().unwrap().contains("triangle inequality"), "{warnings:?}");
    assert_eq!(document["speeds"].as_array().unwrap().len(), fine_grid().len());
}

/// Peak resident memory (bytes) of one run of the binary with standard output discarded.
#[cfg(target_os = "linux")]
#[allow(clippy::zombie_processes, reason = "reaped by wait4, which also reports its peak memory")]
fn peak_memory(args: &[&str]) -> u64 {
    let child = Command::new(BIN).args(args).stdout(Stdio::null()).stderr(Stdio::null()).spawn().unwrap();
    let pid = child.id() as libc::pid_t;
    let mut status = 0;
    // SAFETY: `rusage` is plain data, written by wait4 for the child just spawned, which
    // nothing else waits for.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    let waited = unsafe { libc::wait4(pid, &mut status, 0, &mut usage) };
    assert_eq!(waited, pid, "wait4 failed");
    assert!(libc::WIFEXITED(status) && libc::WEXITSTATUS(status) == 0, "{args:?} failed");
    // ru_maxrss is in KiB on Linux.
    usage.ru_maxrss as u64 * 1024
}

#[test]
#[cfg(target_os = "linux")]
fn the_largest_eigenvalue_output_stays_within_64_mib() {
    let path = super::common::ScratchFile::new("rider-lean.toml", super::common::rider_lean_toml());
    let rider_lean = path.to_str().unwrap();
    let largest = bikedyn::analysis::grid::MAX_SPEEDS;
    let speeds = format!("0:{}:0.0001", (largest - 1) as f64 * 1e-4);
    // The largest output: every eigenvalue and eigenvector of the three-coordinate model.
    for format in [&["--json", "--pretty"][..], &["--csv"]] {
        let args =
            [&["eig", "--model", "rider_lean", "--params", rider_lean, "--vectors", "--speeds", &speeds], format]
                .concat();
        let peak = peak_memory(&args);
        assert!(peak <= 64 << 20, "{args:?}: peak memory {:.1} MiB", peak as f64 / (1 << 20) as f64);
    }
}
