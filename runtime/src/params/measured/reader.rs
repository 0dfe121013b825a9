//! The text of a BicycleParameters `Measured.txt` file: `name = value+/-sigma` lines, exact
//! values without `+/-`, `#` comments, and comma lists of repeated measurements
//! (`dF = a+/-s, b+/-s`), each reading an independent input.

use std::borrow::Borrow;
use std::collections::HashMap;
use std::collections::hash_map::Entry;
use std::fmt;
use std::hash::{BuildHasherDefault, Hash, Hasher};
use std::ops::Deref;

use crate::params::{NameHasher, ParamError};

/// A key of the file: its line and its readings, `values[first..first + count]`.
#[derive(Debug, Clone, Copy)]
pub(super) struct Key {
    pub line: usize,
    pub first: usize,
    pub count: usize,
}

/// The readings of one file, in file order (their values and standard uncertainties), and its
/// keys.
#[derive(Debug, Clone)]
pub(super) struct Readings {
    pub source: String,
    pub values: Vec<f64>,
    pub stds: Vec<f64>,
    pub keys: HashMap<KeyName, Key, BuildHasherDefault<NameHasher>>,
}

/// The name of a key, inline when it is as short as the keys of the files are (`alphaB1`,
/// `TcH1`), so that reading a file and planning it allocate none; a longer one on the heap.
/// Tables of them are looked up by the bytes of the name sought.
#[derive(Clone, PartialEq, Eq)]
pub(super) struct KeyName(Spelling);

#[derive(Clone, PartialEq, Eq)]
enum Spelling {
    Short { len: u8, bytes: [u8; SHORT_KEY] },
    Long(Box<str>),
}

/// The longest key kept inline.
const SHORT_KEY: usize = 22;

impl KeyName {
    /// The name that is `pieces` one after another.
    pub fn joined(pieces: &[&str]) -> Self {
        let len: usize = pieces.iter().map(|piece| piece.len()).sum();
        if len > SHORT_KEY {
            return Self(Spelling::Long(pieces.concat().into_boxed_str()));
        }
        let (mut bytes, mut end) = ([0; SHORT_KEY], 0);
        for piece in pieces {
            bytes[end..end + piece.len()].copy_from_slice(piece.as_bytes());
            end += piece.len();
        }
        Self(Spelling::Short { len: len as u8, bytes })
    }

    pub fn as_bytes(&self) -> &[u8] {
        match &self.0 {
            Spelling::Short { len, bytes } => &bytes[..usize::from(*len)],
            Spelling::Long(name) => name.as_bytes(),
        }
    }

    pub fn as_str(&self) -> &str {
        match &self.0 {
            // Copied whole from `str`s, so valid UTF-8: the fallback is never taken.
            Spelling::Short { len, bytes } => std::str::from_utf8(&bytes[..usize::from(*len)]).unwrap_or_default(),
            Spelling::Long(name) => name,
        }
    }
}

impl From<&str> for KeyName {
    fn from(name: &str) -> Self {
        Self::joined(&[name])
    }
}

impl Deref for KeyName {
    type Target = str;
    fn deref(&self) -> &str {
        self.as_str()
    }
}

/// Hashed and compared as its bytes, so that a table of them is looked up by `&[u8]`.
impl Hash for KeyName {
    fn hash<H: Hasher>(&self, state: &mut H) {
        self.as_bytes().hash(state);
    }
}

impl Borrow<[u8]> for KeyName {
    fn borrow(&self) -> &[u8] {
        self.as_bytes()
    }
}

impl AsRef<[u8]> for KeyName {
    fn as_ref(&self) -> &[u8] {
        self.as_bytes()
    }
}

impl fmt::Display for KeyName {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str(self)
    }
}

impl fmt::Debug for KeyName {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        fmt::Debug::fmt(self.as_str(), f)
    }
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
        // About one reading a line: a line is rarely shorter than 16 bytes.
        let expected = text.len() / 16;
        let mut readings = Self {
            source: source.to_string(),
            values: Vec::with_capacity(expected),
            stds: Vec::with_capacity(expected),
            keys: HashMap::with_capacity_and_hasher(expected, BuildHasherDefault::default()),
        };
        // One scan of the text finds each line's end, comment and first `=`.
        let bytes = text.as_bytes();
        let (mut start, mut line) = (0, 0);
        while start < bytes.len() {
            line += 1;
            let (mut end, mut comment, mut equals) = (start, None, None);
            while let Some(&byte) = bytes.get(end).filter(|&&byte| byte != b'\n') {
                match byte {
                    b'#' if comment.is_none() => comment = Some(end),
                    b'=' if equals.is_none() && comment.is_none() => equals = Some(end - start),
                    _ => {}
                }
                end += 1;
            }
            let content = &text[start..comment.unwrap_or(end)];
            if !content.trim_ascii().is_empty() {
                readings.add_line(line, content, equals)?;
            }
            start = end + 1;
        }
        Ok(readings)
    }

    /// A line without its comment, `equals` the position of its first `=`.
    fn add_line(&mut self, line: usize, content: &str, equals: Option<usize>) -> Result<(), ParamError> {
        let malformed = || ParamError::Syntax {
            source: self.source.clone(),
            line,
            message: format!(
                "malformed line `{}`: expected `name = value`, `name = value+/-sigma` or a comma list of them",
                content.trim_ascii()
            ),
        };
        let equals = equals.ok_or_else(malformed)?;
        let (key, list) = (content[..equals].trim_ascii(), &content[equals + 1..]);
        if !key.starts_with(|c: char| c.is_ascii_alphabetic())
            || !key.bytes().all(|c| c.is_ascii_alphanumeric() || c == b'_')
        {
            return Err(malformed());
        }
        let first = self.values.len();
        let positive = positive_quantity(key);
        let mut rest = Some(list);
        while let Some(items) = rest {
            let item;
            (item, rest) = match items.bytes().position(|byte| byte == b',') {
                Some(at) => (&items[..at], Some(&items[at + 1..])),
                None => (items, None),
            };
            let (value, std) = self.reading(line, key, positive, item)?;
            self.values.push(value);
            self.stds.push(std);
        }
        let count = self.values.len() - first;
        match self.keys.entry(KeyName::from(key)) {
            Entry::Occupied(entry) => Err(ParamError::DuplicateKey {
                source: self.source.clone(),
                line,
                key: key.to_string(),
                first_line: entry.get().line,
            }),
            Entry::Vacant(entry) => {
                entry.insert(Key { line, first, count });
                Ok(())
            }
        }
    }

    /// One `value[+/-sigma]` of `key`'s list; `positive` says what the value must be when
    /// only positive values are physical.
    fn reading(
        &self,
        line: usize,
        key: &str,
        positive: Option<&'static str>,
        item: &str,
    ) -> Result<(f64, f64), ParamError> {
        let bad_value = |found: &str, expected| ParamError::BadValue {
            source: self.source.clone(),
            line,
            key: key.to_string(),
            found: found.trim().to_string(),
            expected,
        };
        // `/` appears only in the separator `+/-`: one byte to look for.
        let separator = item.bytes().position(|byte| byte == b'/').filter(|&at| {
            let bytes = item.as_bytes();
            at > 0 && bytes[at - 1] == b'+' && bytes.get(at + 1) == Some(&b'-')
        });
        let (value, std) = match separator {
            Some(at) => (&item[..at - 1], Some(&item[at + 2..])),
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
        match positive {
            Some(expected) if value <= 0.0 => Err(bad_value(item, expected)),
            _ => Ok((value, std)),
        }
    }

    /// The entry of the key `name`, if the file has it.
    pub fn key(&self, name: &(impl AsRef<[u8]> + ?Sized)) -> Option<Key> {
        self.keys.get(name.as_ref()).copied()
    }

    /// The name of every reading, in file order: its key, with its index in a list (`dF[1]`).
    pub fn names(&self) -> Vec<String> {
        let mut names = vec![String::new(); self.values.len()];
        for (key, entry) in &self.keys {
            for (index, name) in names[entry.first..entry.first + entry.count].iter_mut().enumerate() {
                *name = if entry.count == 1 { key.to_string() } else { format!("{key}[{index}]") };
            }
        }
        names
    }
}

fn finite(text: &str) -> Option<f64> {
    let text = text.trim_ascii();
    exact_decimal(text).or_else(|| text.parse::<f64>().ok()).filter(|x| x.is_finite())
}

/// The value of a plain decimal `[-]digits[.digits][e[±]digits]` whose digits, read as an
/// integer m, are below 2⁵³ and whose power of ten 10^k has |k| ≤ 22: then m and 10^|k| are
/// exact doubles and one multiplication or division rounds correctly (Clinger's fast path).
/// Every other text is left to the general parser.
fn exact_decimal(text: &str) -> Option<f64> {
    const POWERS: [f64; 23] = [
        1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19,
        1e20, 1e21, 1e22,
    ];
    let bytes = text.as_bytes();
    let negative = bytes.first() == Some(&b'-');
    let mut at = usize::from(negative);
    let (mut mantissa, mut digits, mut exponent, mut fraction) = (0_u64, 0, 0_i32, false);
    while let Some(&byte) = bytes.get(at) {
        if byte.is_ascii_digit() {
            if digits == 16 {
                return None;
            }
            mantissa = mantissa * 10 + u64::from(byte - b'0');
            digits += 1;
            exponent -= i32::from(fraction);
        } else if byte == b'.' && !fraction {
            fraction = true;
        } else {
            break;
        }
        at += 1;
    }
    if digits == 0 || mantissa >= 1 << 53 {
        return None;
    }
    match bytes.get(at) {
        // A written exponent of at most three digits and a sign; longer ones are out of range.
        Some(b'e' | b'E') if bytes.len() - at <= 5 => exponent += text[at + 1..].parse::<i32>().ok()?,
        None => {}
        Some(_) => return None,
    }
    let power = *POWERS.get(usize::try_from(exponent.unsigned_abs()).ok()?)?;
    let magnitude = if exponent < 0 { mantissa as f64 / power } else { mantissa as f64 * power };
    Some(if negative { -magnitude } else { magnitude })
}

#[cfg(test)]
mod tests {
    use proptest::strategy::Strategy;

    use super::*;

    #[test]
    fn lists_comments_and_exact_values() {
        let text = "# a comment\nnF = 4, 4\n\ndF = 8.825+/-0.005, 8.884+/-0.005  # rolled twice\ng = 9.81 +/- 0.01\n";
        let readings = Readings::parse(text, "Bike.txt").unwrap();
        assert_eq!(readings.names(), ["nF[0]", "nF[1]", "dF[0]", "dF[1]", "g"]);
        assert_eq!((readings.values[3], readings.stds[3]), (8.884, 0.005));
        assert_eq!(readings.stds[0], 0.0);
        let key = readings.key("dF").unwrap();
        assert_eq!((key.line, key.first, key.count), (4, 2, 2));
    }

    #[test]
    fn keys_longer_than_the_inline_ones_are_kept_too() {
        let long = "a_key_longer_than_twenty_two_bytes";
        let text = format!("{long} = 1.5+/-0.1\nmB = 3\n{long}x = 2, 3\n");
        let readings = Readings::parse(&text, "Bike.txt").unwrap();
        let entry = readings.key(long).expect("the long key");
        assert_eq!((entry.line, entry.first, entry.count), (1, 0, 1));
        assert_eq!(readings.key(&format!("{long}x")).map(|entry| entry.count), Some(2));
        assert_eq!(readings.key("mB").map(|entry| entry.first), Some(1));
        assert!(readings.key(&long[..22]).is_none() && readings.key(&long[..23]).is_none());
        let error = Readings::parse(&format!("{long} = 1\n{long} = 2\n"), "Bike.txt").unwrap_err();
        assert_eq!(error.to_string(), format!("Bike.txt:2: `{long}` is given again (first on line 1)"));
    }

    proptest::proptest! {
        #![proptest_config(proptest::test_runner::Config { cases: 5_000, failure_persistence: None, ..Default::default() })]

        /// The fast path and the general parser agree bit for bit on every text, decimal or
        /// not: written doubles in both notations and with few digits, and random text.
        #[test]
        fn numbers_read_as_the_general_parser_reads_them(
            text in proptest::prop_oneof![
                proptest::num::f64::ANY.prop_map(|x| format!("{x}")),
                proptest::num::f64::ANY.prop_map(|x| format!("{x:e}")),
                (proptest::num::f64::NORMAL, 0_usize..18).prop_map(|(x, digits)| format!("{x:.digits$}")),
                (-1e6_f64..1e6, 0_usize..12).prop_map(|(x, digits)| format!("{x:.digits$e}")),
                "[-+]?[0-9]{0,18}[.]?[0-9]{0,18}([eE][-+]?[0-9]{0,4})?",
                "[-+0-9.eE /a-z]{0,12}",
            ]
        ) {
            let general = text.trim_ascii().parse::<f64>().ok().filter(|x| x.is_finite());
            proptest::prop_assert_eq!(finite(&text).map(f64::to_bits), general.map(f64::to_bits), "{}", text);
        }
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
