//! The text of a BicycleParameters `Measured.txt` file: `name = value+/-sigma` lines, exact
//! values without `+/-`, `#` comments, and comma lists of repeated measurements
//! (`dF = a+/-s, b+/-s`), each reading an independent input.

use std::collections::HashMap;
use std::collections::hash_map::Entry;
use std::hash::BuildHasherDefault;

use super::MeasuredInput;
use crate::params::{NameHasher, ParamError};

/// Separates a reading from its standard uncertainty.
const UNCERTAINTY_SEPARATOR: &[u8] = b"+/-";

/// A key of the file: its line and its readings, `inputs[first..first + count]`.
#[derive(Debug, Clone, Copy)]
pub(super) struct Key {
    pub line: usize,
    pub first: usize,
    pub count: usize,
}

/// The readings of one file, in file order, and its keys.
#[derive(Debug, Clone)]
pub(super) struct Readings {
    pub source: String,
    pub inputs: Vec<MeasuredInput>,
    pub keys: HashMap<String, Key, BuildHasherDefault<NameHasher>>,
}

/// Readings that cannot be physical, by key: what they must be.
fn positive_quantity(key: &str) -> Option<&'static str> {
    let part_quantity = |prefix: &str| key.len() == prefix.len() + 1 && key.starts_with(prefix);
    if key.starts_with("Tc") || key.starts_with("Tt") {
        Some("a positive period (s)")
    } else if part_quantity("m") {
        Some("a positive mass (kg)")
    } else if matches!(key, "nF" | "nR") {
        Some("a positive number of wheel revolutions")
    } else if matches!(key, "dF" | "dR") {
        Some("a positive rolled distance (m)")
    } else if matches!(key, "lP" | "dP") {
        Some("a positive length of the calibration rod (m)")
    } else if key == "g" {
        Some("a positive acceleration of gravity (m/s^2)")
    } else {
        None
    }
}

impl Readings {
    pub fn parse(text: &str, source: &str) -> Result<Self, ParamError> {
        // About one key a line: a line is rarely shorter than 16 bytes.
        let expected_keys = text.len() / 16;
        let mut readings = Self {
            source: source.to_string(),
            inputs: Vec::with_capacity(expected_keys),
            keys: HashMap::with_capacity_and_hasher(expected_keys, BuildHasherDefault::default()),
        };
        let mut rest = text;
        let mut line = 0;
        while !rest.is_empty() {
            line += 1;
            let raw;
            (raw, rest) = split_at_byte(rest, b'\n').unwrap_or((rest, ""));
            let content = split_at_byte(raw, b'#').map_or(raw, |(content, _)| content).trim();
            if !content.is_empty() {
                readings.add_line(line, content)?;
            }
        }
        Ok(readings)
    }

    fn add_line(&mut self, line: usize, content: &str) -> Result<(), ParamError> {
        let malformed = || ParamError::Syntax {
            source: self.source.clone(),
            line,
            message: format!(
                "malformed line `{content}`: expected `name = value`, `name = value+/-sigma` or a comma list of them"
            ),
        };
        let (key, list) = split_at_byte(content, b'=').ok_or_else(malformed)?;
        let key = key.trim_end();
        if !key.starts_with(|c: char| c.is_ascii_alphabetic())
            || !key.bytes().all(|c| c.is_ascii_alphanumeric() || c == b'_')
        {
            return Err(malformed());
        }
        let first = self.inputs.len();
        let count = list.bytes().filter(|&byte| byte == b',').count() + 1;
        match self.keys.entry(key.to_string()) {
            Entry::Occupied(entry) => {
                return Err(ParamError::DuplicateKey {
                    source: self.source.clone(),
                    line,
                    key: key.to_string(),
                    first_line: entry.get().line,
                });
            }
            Entry::Vacant(entry) => {
                entry.insert(Key { line, first, count });
            }
        }
        let mut items = list;
        for index in 0..count {
            let item;
            (item, items) = split_at_byte(items, b',').unwrap_or((items, ""));
            let (value, std) = self.reading(line, key, item)?;
            let name = if count == 1 { key.to_string() } else { format!("{key}[{index}]") };
            self.inputs.push(MeasuredInput { name, value, std });
        }
        Ok(())
    }

    /// One `value[+/-sigma]` of `key`'s list.
    fn reading(&self, line: usize, key: &str, item: &str) -> Result<(f64, f64), ParamError> {
        let bad_value = |found: &str, expected| ParamError::BadValue {
            source: self.source.clone(),
            line,
            key: key.to_string(),
            found: found.trim().to_string(),
            expected,
        };
        // A byte search: the general substring search costs more to set up than this scan.
        let separator = item.as_bytes().windows(UNCERTAINTY_SEPARATOR.len()).position(|w| w == UNCERTAINTY_SEPARATOR);
        let (value, std) = match separator {
            Some(at) => (&item[..at], Some(&item[at + UNCERTAINTY_SEPARATOR.len()..])),
            None => (item, None),
        };
        let value =
            finite(value).ok_or_else(|| bad_value(item, "a finite number, optionally +/- its standard uncertainty"))?;
        let std = match std {
            Some(std) => {
                finite(std).filter(|s| *s >= 0.0).ok_or_else(|| bad_value(std, "a finite standard uncertainty ≥ 0"))?
            }
            None => 0.0,
        };
        match positive_quantity(key) {
            Some(expected) if value <= 0.0 => Err(bad_value(item, expected)),
            _ => Ok((value, std)),
        }
    }
}

/// `text` before and after the first `byte` (ASCII), if it has one. A plain scan: the lines
/// and fields of these files are a few dozen bytes, shorter than a vectorised search pays for.
fn split_at_byte(text: &str, byte: u8) -> Option<(&str, &str)> {
    let at = text.bytes().position(|b| b == byte)?;
    Some((&text[..at], &text[at + 1..]))
}

fn finite(text: &str) -> Option<f64> {
    text.trim().parse::<f64>().ok().filter(|x| x.is_finite())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lists_comments_and_exact_values() {
        let text = "# a comment\nnF = 4, 4\n\ndF = 8.825+/-0.005, 8.884+/-0.005  # rolled twice\ng = 9.81 +/- 0.01\n";
        let readings = Readings::parse(text, "Bike.txt").unwrap();
        let names: Vec<&str> = readings.inputs.iter().map(|input| input.name.as_str()).collect();
        assert_eq!(names, ["nF[0]", "nF[1]", "dF[0]", "dF[1]", "g"]);
        assert_eq!(readings.inputs[3], MeasuredInput { name: "dF[1]".into(), value: 8.884, std: 0.005 });
        assert_eq!(readings.inputs[0].std, 0.0);
        let key = readings.keys["dF"];
        assert_eq!((key.line, key.first, key.count), (4, 2, 2));
    }

    #[test]
    fn bad_readings_name_file_key_and_line() {
        for (text, key, expected) in [
            ("mB = 3.0\nTcB1 = -1.2+/-0.01\n", "TcB1", "positive period"),
            ("mB = 0.0+/-0.01\n", "mB", "positive mass"),
            ("dF = 28.06+/-0.01, abc\n", "dF", "finite number"),
            ("aB1 = 0.1+/--0.003\n", "aB1", "standard uncertainty"),
        ] {
            let error = Readings::parse(text, "Bike.txt").unwrap_err();
            let message = error.to_string();
            assert!(matches!(error, ParamError::BadValue { key: ref k, .. } if k == key), "{message}");
            assert!(message.starts_with("Bike.txt:") && message.contains(expected), "{message}");
        }
        let error = Readings::parse("mB = 3\nmB = 4\n", "Bike.txt").unwrap_err();
        assert_eq!(error.to_string(), "Bike.txt:2: `mB` is given again (first on line 1)");
        let error = Readings::parse("mB 3\n", "Bike.txt").unwrap_err();
        assert!(error.to_string().starts_with("Bike.txt:1: malformed line `mB 3`"), "{error}");
    }
}
