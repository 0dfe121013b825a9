//! Errors of reading, combining and validating parameter sets.

use std::fmt;
use std::path::PathBuf;

/// What is wrong with a parameter file or set. `source` is the file path or library name
/// the values came from; `line` is 1-based.
#[derive(Debug)]
pub enum ParamError {
    /// The file could not be read.
    Io {
        /// The file's path.
        path: PathBuf,
        /// The operating system's error.
        error: std::io::Error,
    },
    /// The text is not in the file format.
    Syntax {
        /// The file path or library name.
        source: String,
        /// The offending line.
        line: usize,
        /// What is malformed.
        message: String,
    },
    /// A key the model has no parameter for.
    UnknownKey {
        /// The file path or library name.
        source: String,
        /// The line of the key.
        line: usize,
        /// The key as written, with its table (`uncertainty.`) prefix in TOML.
        key: String,
        /// The model's parameter names.
        expected: Vec<String>,
    },
    /// A key given twice.
    DuplicateKey {
        /// The file path or library name.
        source: String,
        /// The line of the repetition.
        line: usize,
        /// The repeated key.
        key: String,
        /// The line where the key is first given.
        first_line: usize,
    },
    /// Parameters the model needs that the source does not give.
    MissingKeys {
        /// The file path or library name.
        source: String,
        /// The names of the absent parameters.
        missing: Vec<String>,
    },
    /// A value that is not what the key needs (`found` as written in the file).
    BadValue {
        /// The file path or library name.
        source: String,
        /// The line of the value.
        line: usize,
        /// The key whose value is bad.
        key: String,
        /// The value as written in the file.
        found: String,
        /// What the value must be, e.g. `a finite number`.
        expected: &'static str,
    },
    /// A value the source gives for a quantity the model fixes by its assumptions.
    Assumption {
        /// The file path or library name.
        source: String,
        /// The line of the value.
        line: usize,
        /// The key whose value is refused.
        key: String,
        /// The value given, in the key's SI unit.
        value: f64,
        /// The assumption the value contradicts.
        reason: String,
    },
    /// A value outside the physically possible range.
    Invalid {
        /// The file path or library name.
        source: String,
        /// The name of the parameter at fault.
        parameter: String,
        /// Its value, in the parameter's SI unit.
        value: f64,
        /// The condition the value violates.
        expected: String,
    },
    /// Raw measurements that do not determine the parameters (a missing or inconsistent
    /// measurement); `line` where one line is at fault.
    Measurements {
        /// The file path or library name.
        source: String,
        /// The line at fault, if one is.
        line: Option<usize>,
        /// What is missing or wrong, naming the key.
        message: String,
    },
    /// A name that is not in the library.
    UnknownBicycle {
        /// The name asked for.
        name: String,
        /// The library names that can be asked for instead.
        known: Vec<String>,
    },
    /// A library entry that is not a valid bicycle.
    UnusableBicycle {
        /// The entry's name.
        name: String,
        /// Why its parameters are not valid.
        reason: String,
    },
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ParamError::Io { path, error } => write!(f, "{}: cannot read the file: {error}", path.display()),
            ParamError::Syntax { source, line, message } => write!(f, "{source}:{line}: {message}"),
            ParamError::UnknownKey { source, line, key, expected } => {
                write!(f, "{source}:{line}: unknown parameter `{key}`; the parameters are: {}", expected.join(", "))
            }
            ParamError::DuplicateKey { source, line, key, first_line } => {
                write!(f, "{source}:{line}: `{key}` is given again (first on line {first_line})")
            }
            ParamError::MissingKeys { source, missing } => {
                write!(f, "{source}: missing parameters: {}", missing.join(", "))
            }
            ParamError::BadValue { source, line, key, found, expected } => {
                write!(f, "{source}:{line}: `{key}` = {found}: expected {expected}")
            }
            ParamError::Assumption { source, line, key, value, reason } => {
                write!(f, "{source}:{line}: `{key}` = {value:?} is not accepted: {reason}")
            }
            ParamError::Invalid { source, parameter, value, expected } => {
                write!(f, "{source}: {parameter} = {value:?}: {expected}")
            }
            ParamError::Measurements { source, line: Some(line), message } => write!(f, "{source}:{line}: {message}"),
            ParamError::Measurements { source, line: None, message } => write!(f, "{source}: {message}"),
            ParamError::UnknownBicycle { name, known } => {
                write!(f, "no bicycle `{name}` in the library; the bicycles are: {}", known.join(", "))
            }
            ParamError::UnusableBicycle { name, reason } => {
                write!(f, "the library bicycle `{name}` is not usable: {reason}")
            }
        }
    }
}

impl std::error::Error for ParamError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            ParamError::Io { error, .. } => Some(error),
            _ => None,
        }
    }
}
