//! Running the built `bikedyn` binary from the CLI tests.

#![allow(dead_code)] // each test module uses its own subset

use std::ops::Deref;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::atomic::{AtomicUsize, Ordering};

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

pub fn benchmark_toml() -> String {
    std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/data/benchmark.toml")).expect("benchmark.toml")
}

/// A `cargo_bike` parameter file: the benchmark bicycle with a 30 kg load box on the front
/// frame and a 20 kg child with seat on the rear frame.
pub fn cargo_bike_toml() -> String {
    benchmark_toml()
        + "mL = 30.0\nxL = 1.1\nzL = -0.6\nILxx = 0.9\nILyy = 0.8\nILzz = 0.7\nILxz = 0.1\n"
        + "mC = 20.0\nxC = -0.1\nzC = -1.1\nICxx = 0.6\nICyy = 0.6\nICzz = 0.3\nICxz = 0.05\n"
}

/// A `rider_lean` parameter file: the rider's upper body split off the benchmark's rear
/// frame (see tests/tests/rider_lean.rs), on a hip spring of 1000 N m/rad and 50 N m s/rad.
pub fn rider_lean_toml() -> String {
    benchmark_toml()
        .replace("mB = 85.0", "mB = 55.0")
        .replace("zB = -0.9", "zB = -0.7363636363636363")
        .replace("IBxx = 9.2", "IBxx = 3.8272727272727274")
        .replace("IByy = 11.0", "IByy = 5.627272727272727")
        .replace("IBzz = 2.8", "IBzz = 2.4")
        .replace("IBxz = 2.4", "IBxz = 2.3")
        + "mU = 30.0\nxU = 0.3\nzU = -1.2\nIUxx = 1.2\nIUyy = 1.2\nIUzz = 0.4\nIUxz = 0.1\nzP = -0.9\nkP = 1000.0\ncP = 50.0\n"
}

/// A fresh temporary directory, removed with its contents when dropped, so the tests leave
/// nothing behind.
pub struct ScratchDir(PathBuf);

impl ScratchDir {
    /// A new empty directory whose name starts with `label`, unique within the test run.
    pub fn new(label: &str) -> Self {
        static COUNT: AtomicUsize = AtomicUsize::new(0);
        let unique = COUNT.fetch_add(1, Ordering::Relaxed);
        let dir = std::env::temp_dir().join(format!("bikedyn-{label}-{}-{unique}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("a temporary directory");
        Self(dir)
    }

    /// Writes `contents` to the file `name` in the directory; returns its path.
    pub fn write(&self, name: &str, contents: impl AsRef<[u8]>) -> PathBuf {
        let path = self.0.join(name);
        std::fs::write(&path, contents).expect("a temporary file");
        path
    }
}

impl Deref for ScratchDir {
    type Target = Path;

    fn deref(&self) -> &Path {
        &self.0
    }
}

impl Drop for ScratchDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// A file in its own [`ScratchDir`], removed when dropped; derefs to its path.
pub struct ScratchFile {
    path: PathBuf,
    _dir: ScratchDir,
}

impl ScratchFile {
    /// The file `name` holding `contents`.
    pub fn new(name: &str, contents: impl AsRef<[u8]>) -> Self {
        let dir = ScratchDir::new("file");
        Self { path: dir.write(name, contents), _dir: dir }
    }
}

impl Deref for ScratchFile {
    type Target = Path;

    fn deref(&self) -> &Path {
        &self.path
    }
}
