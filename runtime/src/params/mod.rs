//! Parameter sets: named values (SI units) with optional measurement uncertainties.
//!
//! Three file formats are read: a flat TOML table ([`toml_format`]), the
//! `name = value+/-uncertainty` text files of BicycleParameters ([`text_format`]) and
//! BicycleParameters' YAML parameter sets ([`yaml_format`]: benchmark, principal
//! ([`principal`]) and leaning-rider ([`leaning_rider`]) sets, converted onto the parameters
//! of the model they are for).
//! [`library`] embeds the benchmark bicycle and the measured bicycles (and riders) of
//! BicycleParameters; [`validate`] checks a parameter set for physical sense against a
//! model's description.

mod benchmark_bodies;
mod error;
pub mod leaning_rider;
pub mod library;
pub mod measured;
mod placement;
pub mod principal;
pub mod rider;
pub mod text_format;
pub mod toml_format;
mod validate;
pub mod yaml_format;

pub(crate) use benchmark_bodies::Body;
pub use library::BENCHMARK_PARAMETERS;

use std::borrow::Cow;
use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};
use std::path::Path;

pub use error::ParamError;
pub use validate::{Rules, Strictness, Warning, validate};

/// A named set of model parameters, e.g. the 25 benchmark parameters and g.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ParameterSet {
    /// Where the values came from (a file path, `benchmark`, a library name), for messages.
    pub source: String,
    // Hashed, because validation and evaluation look every parameter up by name; a model's
    // names are kept borrowed, so a set built from them allocates no key.
    values: HashMap<Cow<'static, str>, f64, BuildHasherDefault<NameHasher>>,
    uncertainties: HashMap<Cow<'static, str>, f64, BuildHasherDefault<NameHasher>>,
}

impl ParameterSet {
    /// An empty set; `source` names where its values come from.
    pub fn new(source: impl Into<String>) -> Self {
        Self { source: source.into(), ..Self::default() }
    }

    /// Room for `additional` more parameters and uncertainties: a set filled at once
    /// allocates once.
    pub(crate) fn reserve(&mut self, additional: usize) {
        self.values.reserve(additional);
        self.uncertainties.reserve(additional);
    }

    /// The value of the parameter `name` (SI units), if the set has it.
    pub fn get(&self, name: &str) -> Option<f64> {
        self.values.get(name).copied()
    }

    /// Sets the parameter `name` to `value` (SI units), replacing any previous value.
    pub fn set(&mut self, name: impl Into<String>, value: f64) {
        self.values.insert(Cow::Owned(name.into()), value);
    }

    /// [`Self::set`] for a name that lives as long as the program (a model's parameter
    /// name), without copying it.
    pub fn set_static(&mut self, name: &'static str, value: f64) {
        self.values.insert(Cow::Borrowed(name), value);
    }

    /// The standard uncertainty of a measured value, when the source gave one.
    pub fn uncertainty(&self, name: &str) -> Option<f64> {
        self.uncertainties.get(name).copied()
    }

    /// Sets the standard uncertainty `sigma` of the parameter `name` (in the value's unit).
    pub fn set_uncertainty(&mut self, name: impl Into<String>, sigma: f64) {
        self.uncertainties.insert(Cow::Owned(name.into()), sigma);
    }

    /// [`Self::set_uncertainty`] for a name that lives as long as the program, without
    /// copying it.
    pub fn set_uncertainty_static(&mut self, name: &'static str, sigma: f64) {
        self.uncertainties.insert(Cow::Borrowed(name), sigma);
    }

    /// Removes the parameter `name` and its uncertainty; returns the value it had.
    pub fn remove(&mut self, name: &str) -> Option<f64> {
        self.uncertainties.remove(name);
        self.values.remove(name)
    }

    /// Names and values in name order.
    pub fn iter(&self) -> impl Iterator<Item = (&str, f64)> {
        in_name_order(&self.values)
    }

    /// Names and standard uncertainties, in name order, of the values that have one.
    pub fn uncertainties(&self) -> impl Iterator<Item = (&str, f64)> {
        in_name_order(&self.uncertainties)
    }
}

/// A table's entries sorted by name.
fn in_name_order<'a, S>(table: &'a HashMap<Cow<'static, str>, f64, S>) -> impl Iterator<Item = (&'a str, f64)> {
    let mut entries: Vec<(&str, f64)> = table.iter().map(|(k, v)| (k.as_ref(), *v)).collect();
    entries.sort_unstable_by(|a, b| a.0.cmp(b.0));
    entries.into_iter()
}

/// FNV-1a: parameter names (and the keys of raw measurement files) are a few bytes, for which it is several times quicker than the
/// standard library's keyed hash (whose protection against chosen collisions a parameter
/// set, a few dozen names, does not need).
#[derive(Debug, Clone, Copy)]
pub(crate) struct NameHasher(u64);

impl Default for NameHasher {
    fn default() -> Self {
        Self(0xcbf2_9ce4_8422_2325)
    }
}

impl Hasher for NameHasher {
    fn write(&mut self, bytes: &[u8]) {
        for &byte in bytes {
            self.0 = (self.0 ^ u64::from(byte)).wrapping_mul(0x0100_0000_01b3);
        }
    }

    /// A length prefix (of a hashed slice) in one step rather than byte by byte.
    fn write_usize(&mut self, n: usize) {
        self.0 = (self.0 ^ n as u64).wrapping_mul(0x0100_0000_01b3);
    }

    fn finish(&self) -> u64 {
        self.0
    }
}

/// Reads a parameter file in any of the formats, keeping the parameters
/// `model_parameter_names` lists (all of which the file must give).
///
/// A file is read as a BicycleParameters YAML parameter set when its name ends in `.yml` or
/// `.yaml` or, not ending in `.toml`, it has a top-level `parameterization:` or `values:`
/// line; as TOML when
/// its name ends in `.toml` or when it has a TOML table header (`[…]`) or comment (`#`)
/// line, which the BicycleParameters text format has not; otherwise as BicycleParameters
/// text. Returns the set (its `source` is the path) and warnings about what was ignored, for
/// the caller to show.
pub fn load_file(path: &Path, model_parameter_names: &[&str]) -> Result<(ParameterSet, Vec<String>), ParamError> {
    let text =
        crate::input_file::read_to_string(path).map_err(|error| ParamError::Io { path: path.to_path_buf(), error })?;
    let source = path.display().to_string();
    if is_yaml(path, &text) {
        yaml_format::parse(&text, &source, model_parameter_names)
    } else if is_toml(path, &text) {
        toml_format::parse(&text, &source, model_parameter_names).map(|set| (set, Vec::new()))
    } else {
        text_format::parse(&text, &source, model_parameter_names)
    }
}

fn is_yaml(path: &Path, text: &str) -> bool {
    has_extension(path, &["yml", "yaml"]) || (!has_extension(path, &["toml"]) && yaml_format::looks_like(text))
}

fn is_toml(path: &Path, text: &str) -> bool {
    has_extension(path, &["toml"])
        || text.lines().map(str::trim_start).any(|line| line.starts_with('[') || line.starts_with('#'))
}

fn has_extension(path: &Path, extensions: &[&str]) -> bool {
    path.extension().is_some_and(|ext| extensions.iter().any(|wanted| ext.eq_ignore_ascii_case(wanted)))
}

/// The 1-based line of byte `offset` in `text`.
pub(crate) fn line_of(text: &str, offset: usize) -> usize {
    text.as_bytes()[..offset.min(text.len())].iter().filter(|&&b| b == b'\n').count() + 1
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A test's directory of files, removed when dropped.
    struct TestFiles(std::path::PathBuf);

    impl TestFiles {
        fn new(test: &str) -> Self {
            let dir = std::env::temp_dir().join(format!("bikedyn-params-{}-{test}", std::process::id()));
            std::fs::create_dir_all(&dir).unwrap();
            Self(dir)
        }

        fn write(&self, name: &str, contents: &str) -> std::path::PathBuf {
            let path = self.0.join(name);
            std::fs::write(&path, contents).unwrap();
            path
        }
    }

    impl Drop for TestFiles {
        fn drop(&mut self) {
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }

    const TEXT: &str = "w = 1.02+/-0.01\nc = 0.08\n";
    const NAMES: [&str; 2] = ["w", "c"];

    #[test]
    fn load_file_reads_text_format_and_keeps_uncertainties() {
        let files = TestFiles::new("text");
        let path = files.write("plain.txt", TEXT);
        let (set, warnings) = load_file(&path, &NAMES).unwrap();
        assert_eq!(set.source, path.display().to_string());
        assert_eq!(set.get("w"), Some(1.02));
        assert_eq!(set.uncertainty("w"), Some(0.01));
        assert!(warnings.is_empty());
    }

    #[test]
    fn load_file_detects_toml_by_extension_and_by_content() {
        let files = TestFiles::new("toml");
        let by_extension = files.write("set.toml", "w = 1.02\nc = 0.08\n");
        let by_content = files.write("set.params", "# a bicycle\nw = 1.02\nc = 0.08\n");
        for path in [by_extension, by_content] {
            let (set, _) = load_file(&path, &NAMES).unwrap();
            assert_eq!(set.get("c"), Some(0.08), "{}", path.display());
        }
        // `+/-` is not TOML: a `.toml` file must be read as TOML and fail.
        let not_toml = files.write("wrong.toml", TEXT);
        let error = load_file(&not_toml, &NAMES).unwrap_err().to_string();
        assert!(error.starts_with(&not_toml.display().to_string()), "{error}");
    }

    #[test]
    fn load_file_detects_yaml_by_extension_and_by_content() {
        let files = TestFiles::new("yaml");
        let yaml = "parameterization: Meijaard2007\nvalues:\n  w: 1.02\n";
        for name in ["set.yml", "set.YAML", "set.params"] {
            // Read as YAML: the set lacks most benchmark parameters, which the error lists.
            let error = load_file(&files.write(name, yaml), &BENCHMARK_PARAMETERS).unwrap_err().to_string();
            assert!(error.contains("missing parameters: IBxx"), "{name}: {error}");
        }
        let as_toml = load_file(&files.write("set.toml", yaml), &NAMES).unwrap_err().to_string();
        assert!(as_toml.contains("not valid TOML"), "{as_toml}");
    }

    #[test]
    fn load_file_names_the_missing_file() {
        let path = std::env::temp_dir().join("bikedyn-no-such-parameter-file.toml");
        let error = load_file(&path, &NAMES).unwrap_err();
        assert!(matches!(error, ParamError::Io { .. }));
        assert!(error.to_string().contains("bikedyn-no-such-parameter-file.toml"), "{error}");
    }

    #[test]
    fn line_of_counts_from_one() {
        let text = "a\nbc\nd";
        assert_eq!(line_of(text, 0), 1);
        assert_eq!(line_of(text, 3), 2);
        assert_eq!(line_of(text, 5), 3);
    }
}
