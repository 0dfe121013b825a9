//! Running the built `bikedyn` binary from the CLI tests.

#![allow(dead_code)] // each test file uses its own subset

use std::process::{Command, Output};

use serde_json::Value;

pub fn bikedyn(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_bikedyn")).args(args).output().expect("the built binary runs")
}

/// Stdout of a run that must succeed.
pub fn success(args: &[&str]) -> String {
    let output = bikedyn(args);
    assert!(output.status.success(), "{args:?} failed: {}", String::from_utf8_lossy(&output.stderr));
    String::from_utf8(output.stdout).expect("stdout is UTF-8")
}

/// Stdout of a run that must succeed, parsed as JSON.
pub fn json(args: &[&str]) -> Value {
    let text = success(args);
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{args:?}: not JSON ({e}): {text}"))
}

/// Stderr of a run that must fail with exit code 1 (an error of the input, not of the
/// command line's syntax), without a panic.
pub fn failure(args: &[&str]) -> String {
    let output = bikedyn(args);
    let stderr = String::from_utf8_lossy(&output.stderr).into_owned();
    assert_eq!(output.status.code(), Some(1), "{args:?} should fail with exit code 1: {stderr}");
    assert!(!stderr.contains("panicked"), "{args:?} panicked: {stderr}");
    stderr
}

/// Stderr of a run that must fail (any non-zero status, command-line syntax errors
/// included), without a panic.
pub fn rejected(args: &[&str]) -> String {
    let output = bikedyn(args);
    let stderr = String::from_utf8_lossy(&output.stderr).into_owned();
    assert!(!output.status.success(), "{args:?} should fail");
    assert!(!stderr.contains("panicked"), "{args:?} panicked: {stderr}");
    stderr
}

pub fn number(value: &Value, key: &str) -> f64 {
    value[key].as_f64().unwrap_or_else(|| panic!("`{key}` is not a number in {value}"))
}
