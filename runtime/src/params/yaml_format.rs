//! BicycleParameters' YAML parameter sets, as its `ParameterSet.to_yaml` writes them:
//! a mapping with `parameterization` (the set's kind) and `values` (name: number), beside
//! the metadata `description`, `parameters` and `rider`, which are not read.
//!
//! Three kinds are read ([`Parameterization`]): `Meijaard2007` (the benchmark parameters,
//! for the Whipple model), `Moore2019` (principal inertia with a separate rider, merged
//! into the rear frame: [`super::principal`]) and `MooreRiderLean2012` (Moore's leaning
//! rider, for the `rider_lean` model: [`super::leaning_rider`]). In every kind `v`, the
//! forward speed, is not a parameter (the commands take the speeds) and is ignored by rule;
//! so are `Moore2019`'s `lP` and `wP`, the rider's height and width in its drawings.
//! `Moore2019` files may also give the quantities that parameterisation fixes (a wheel's
//! second radius of gyration, the lateral mass centre offsets, the wheel centres), accepted
//! when they agree with it.

use generated::{rider_lean, whipple};
use saphyr::{LoadableYamlNode, MarkedYaml, Scalar, YamlData};

use super::leaning_rider::LeaningRiderSet;
use super::principal::PrincipalSet;
use super::{ParamError, ParameterSet};
use crate::models::{self, Model};

/// A kind of BicycleParameters parameter set that bikedyn reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Parameterization {
    /// `Meijaard2007`: the benchmark parameters of Meijaard et al. (2007).
    Meijaard2007,
    /// `Moore2019`: Moore & Hubbard's (2019) principal parameters, rider separate.
    Moore2019,
    /// `MooreRiderLean2012`: Moore's (2012) Whipple bicycle with a leaning rider.
    MooreRiderLean2012,
}

impl Parameterization {
    /// Every kind read, in the order messages list them.
    pub const ALL: [Parameterization; 3] =
        [Parameterization::Meijaard2007, Parameterization::Moore2019, Parameterization::MooreRiderLean2012];

    /// The `parameterization` value BicycleParameters writes.
    pub fn name(self) -> &'static str {
        match self {
            Parameterization::Meijaard2007 => "Meijaard2007",
            Parameterization::Moore2019 => "Moore2019",
            Parameterization::MooreRiderLean2012 => "MooreRiderLean2012",
        }
    }

    /// The name BicycleParameters' own older files (its test sets) give the kind.
    fn older_name(self) -> Option<&'static str> {
        match self {
            Parameterization::Meijaard2007 => Some("benchmark"),
            Parameterization::Moore2019 => Some("principal"),
            Parameterization::MooreRiderLean2012 => None,
        }
    }

    fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|kind| kind.name() == name || kind.older_name() == Some(name))
    }

    /// The keys of its `values`: parameters first, then the keys ignored by rule.
    fn keys(self) -> Vec<&'static str> {
        let parameters: Vec<&'static str> = match self {
            Parameterization::Meijaard2007 => MEIJAARD2007.iter().map(|(key, _)| *key).collect(),
            Parameterization::Moore2019 => MOORE2019.iter().map(|(key, _)| *key).collect(),
            Parameterization::MooreRiderLean2012 => MOORE_RIDER_LEAN2012.iter().map(|(key, _)| *key).collect(),
        };
        parameters.into_iter().chain(self.ignored().iter().copied()).collect()
    }

    fn ignored(self) -> &'static [&'static str] {
        match self {
            Parameterization::Moore2019 => &MOORE2019_NOT_PARAMETERS,
            _ => &NOT_PARAMETERS,
        }
    }
}

// ---------------------------------------------------------------------------------------
// BicycleParameters' keys. These names belong to the file format (BicycleParameters'
// `par_strings` of each parameter set class); each is paired with where its value goes in
// the typed set it is read into. bikedyn's own parameter names come from the generated
// models' `Parameters` structs, never from here.
// ---------------------------------------------------------------------------------------

/// Where one key's value goes.
type Setter<T> = fn(&mut T, f64);

/// `Meijaard2007ParameterSet`: the benchmark parameters, the same names as the Whipple
/// model's.
const MEIJAARD2007: [(&str, Setter<whipple::Parameters>); 26] = [
    ("IBxx", |p, v| p.IBxx = v),
    ("IBxz", |p, v| p.IBxz = v),
    ("IByy", |p, v| p.IByy = v),
    ("IBzz", |p, v| p.IBzz = v),
    ("IFxx", |p, v| p.IFxx = v),
    ("IFyy", |p, v| p.IFyy = v),
    ("IHxx", |p, v| p.IHxx = v),
    ("IHxz", |p, v| p.IHxz = v),
    ("IHyy", |p, v| p.IHyy = v),
    ("IHzz", |p, v| p.IHzz = v),
    ("IRxx", |p, v| p.IRxx = v),
    ("IRyy", |p, v| p.IRyy = v),
    ("c", |p, v| p.c = v),
    ("g", |p, v| p.g = v),
    ("lam", |p, v| p.lam = v),
    ("mB", |p, v| p.mB = v),
    ("mF", |p, v| p.mF = v),
    ("mH", |p, v| p.mH = v),
    ("mR", |p, v| p.mR = v),
    ("rF", |p, v| p.rF = v),
    ("rR", |p, v| p.rR = v),
    ("w", |p, v| p.w = v),
    ("xB", |p, v| p.xB = v),
    ("xH", |p, v| p.xH = v),
    ("zB", |p, v| p.zB = v),
    ("zH", |p, v| p.zH = v),
];

/// `Moore2019ParameterSet`: D rear frame, P rider, H front frame, R and F wheels.
const MOORE2019: [(&str, Setter<PrincipalSet>); 33] = [
    ("alphaD", |p, v| p.rear_frame.alpha = v),
    ("alphaH", |p, v| p.front_frame.alpha = v),
    ("alphaP", |p, v| p.rider.alpha = v),
    ("c", |p, v| p.c = v),
    ("g", |p, v| p.g = v),
    ("kDaa", |p, v| p.rear_frame.kaa = v),
    ("kDbb", |p, v| p.rear_frame.kbb = v),
    ("kDyy", |p, v| p.rear_frame.kyy = v),
    ("kFaa", |p, v| p.front_wheel.kaa = v),
    ("kFyy", |p, v| p.front_wheel.kyy = v),
    ("kHaa", |p, v| p.front_frame.kaa = v),
    ("kHbb", |p, v| p.front_frame.kbb = v),
    ("kHyy", |p, v| p.front_frame.kyy = v),
    ("kPaa", |p, v| p.rider.kaa = v),
    ("kPbb", |p, v| p.rider.kbb = v),
    ("kPyy", |p, v| p.rider.kyy = v),
    ("kRaa", |p, v| p.rear_wheel.kaa = v),
    ("kRyy", |p, v| p.rear_wheel.kyy = v),
    ("lam", |p, v| p.lam = v),
    ("mD", |p, v| p.rear_frame.mass = v),
    ("mF", |p, v| p.front_wheel.mass = v),
    ("mH", |p, v| p.front_frame.mass = v),
    ("mP", |p, v| p.rider.mass = v),
    ("mR", |p, v| p.rear_wheel.mass = v),
    ("rF", |p, v| p.front_wheel.radius = v),
    ("rR", |p, v| p.rear_wheel.radius = v),
    ("w", |p, v| p.w = v),
    ("xD", |p, v| p.rear_frame.x = v),
    ("xH", |p, v| p.front_frame.x = v),
    ("xP", |p, v| p.rider.x = v),
    ("zD", |p, v| p.rear_frame.z = v),
    ("zH", |p, v| p.front_frame.z = v),
    ("zP", |p, v| p.rider.z = v),
];

/// `Moore2019ParameterSet`'s `non_min_par_strings`: quantities the parameterisation fixes,
/// and what to.
const MOORE2019_FIXED: [(&str, Fixed); 13] = [
    ("alphaF", Fixed::Zero),
    ("alphaR", Fixed::Zero),
    ("kFbb", Fixed::Equal("kFaa")),
    ("kRbb", Fixed::Equal("kRaa")),
    ("yD", Fixed::Zero),
    ("yF", Fixed::Zero),
    ("yH", Fixed::Zero),
    ("yP", Fixed::Zero),
    ("yR", Fixed::Zero),
    ("xR", Fixed::Zero),
    ("xF", Fixed::Equal("w")),
    ("zR", Fixed::Negative("rR")),
    ("zF", Fixed::Negative("rF")),
];

/// The value a parameterisation fixes a quantity to.
#[derive(Debug, Clone, Copy)]
enum Fixed {
    Zero,
    /// That of another key.
    Equal(&'static str),
    /// The negative of another key's.
    Negative(&'static str),
}

/// `MooreRiderLean2012ParameterSet`: C rear frame with the rider's legs, D rear wheel,
/// E front frame, F front wheel, G the rider's upper body.
const MOORE_RIDER_LEAN2012: [(&str, Setter<LeaningRiderSet>); 36] = [
    ("c9", |p, v| p.c9 = v),
    ("d1", |p, v| p.d1 = v),
    ("d2", |p, v| p.d2 = v),
    ("d3", |p, v| p.d3 = v),
    ("d4", |p, v| p.d4 = v),
    ("g", |p, v| p.g = v),
    ("ic11", |p, v| p.rear_frame.i11 = v),
    ("ic22", |p, v| p.rear_frame.i22 = v),
    ("ic31", |p, v| p.rear_frame.i31 = v),
    ("ic33", |p, v| p.rear_frame.i33 = v),
    ("id11", |p, v| p.rear_wheel.i11 = v),
    ("id22", |p, v| p.rear_wheel.i22 = v),
    ("ie11", |p, v| p.front_frame.i11 = v),
    ("ie22", |p, v| p.front_frame.i22 = v),
    ("ie31", |p, v| p.front_frame.i31 = v),
    ("ie33", |p, v| p.front_frame.i33 = v),
    ("if11", |p, v| p.front_wheel.i11 = v),
    ("if22", |p, v| p.front_wheel.i22 = v),
    ("ig11", |p, v| p.upper_body.i11 = v),
    ("ig22", |p, v| p.upper_body.i22 = v),
    ("ig31", |p, v| p.upper_body.i31 = v),
    ("ig33", |p, v| p.upper_body.i33 = v),
    ("k9", |p, v| p.k9 = v),
    ("l1", |p, v| p.rear_frame.offset1 = v),
    ("l2", |p, v| p.rear_frame.offset3 = v),
    ("l3", |p, v| p.front_frame.offset1 = v),
    ("l4", |p, v| p.front_frame.offset3 = v),
    ("l5", |p, v| p.upper_body.offset1 = v),
    ("l6", |p, v| p.upper_body.offset3 = v),
    ("mc", |p, v| p.rear_frame.mass = v),
    ("md", |p, v| p.rear_wheel.mass = v),
    ("me", |p, v| p.front_frame.mass = v),
    ("mf", |p, v| p.front_wheel.mass = v),
    ("mg", |p, v| p.upper_body.mass = v),
    ("rf", |p, v| p.rf = v),
    ("rr", |p, v| p.rr = v),
];

/// Keys that are not parameters, ignored: the forward speed every kind carries; and
/// `Moore2019`'s rider height and width, which only draw the rider.
const NOT_PARAMETERS: [&str; 1] = ["v"];
const MOORE2019_NOT_PARAMETERS: [&str; 3] = ["v", "lP", "wP"];

/// The top-level keys: the two read, then the metadata `to_yaml` writes.
const TOP_LEVEL: [&str; 5] = ["parameterization", "values", "description", "parameters", "rider"];

/// Agreement asked of a fixed quantity: absolute for zero (SI units), else relative; what
/// a file written from the parameterisation's own values meets.
const ZERO_TOLERANCE: f64 = 1e-12;
const RELATIVE_TOLERANCE: f64 = 1e-9;

// ---------------------------------------------------------------------------------------

/// A parameter set read from a YAML file: the parameters of the model it is for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum YamlSet {
    /// The Whipple model's (benchmark) parameters, from `Meijaard2007` or `Moore2019`.
    Benchmark(whipple::Parameters),
    /// The `rider_lean` model's parameters, from `MooreRiderLean2012`.
    RiderLean(rider_lean::Parameters),
}

impl YamlSet {
    /// The model the parameters are for.
    pub fn model(&self) -> &'static Model {
        match self {
            YamlSet::Benchmark(_) => &whipple::MODEL,
            YamlSet::RiderLean(_) => &rider_lean::MODEL,
        }
    }

    /// The values as a parameter set named by the model's parameters.
    pub fn to_set(&self, source: &str) -> ParameterSet {
        let values: Vec<f64> = match self {
            YamlSet::Benchmark(p) => p.to_array().to_vec(),
            YamlSet::RiderLean(p) => p.to_array().to_vec(),
        };
        let mut set = ParameterSet::new(source);
        for (parameter, value) in self.model().parameters.iter().zip(values) {
            set.set_static(parameter.name, value);
        }
        set
    }
}

/// One number of `values`, with the line it is on.
struct Entry<'a> {
    key: &'a str,
    line: usize,
    value: f64,
}

/// Reads a parameter set of any of the kinds, converted onto the parameters of the model
/// it is for.
pub fn read(text: &str, source: &str) -> Result<(Parameterization, YamlSet), ParamError> {
    let syntax = |line: usize, message: String| ParamError::Syntax { source: source.to_string(), line, message };
    let documents = MarkedYaml::load_from_str(text).map_err(|error| {
        let line = error.marker().line().max(1);
        syntax(line, format!("not valid YAML: {}{}", error.info(), quoted_line(text, line)))
    })?;
    let [root] = documents.as_slice() else {
        return Err(syntax(1, format!("expected one YAML document, found {}", documents.len())));
    };
    let YamlData::Mapping(top) = &root.data else {
        return Err(syntax(line(root), format!("expected a mapping with the keys {}", TOP_LEVEL[..2].join(" and "))));
    };
    let mut kind = None;
    let mut values = None;
    for (key, value) in top {
        match key.data.as_str() {
            Some("parameterization") => kind = Some(parameterization(value, source)?),
            Some("values") => values = Some(value),
            Some(other) if TOP_LEVEL.contains(&other) => {}
            _ => {
                return Err(syntax(
                    line(key),
                    format!("unknown key {}; a parameter set has the keys {}", shown(key), TOP_LEVEL.join(", ")),
                ));
            }
        }
    }
    let missing = |key: &str| syntax(line(root), format!("no `{key}` key: expected {}", TOP_LEVEL[..2].join(" and ")));
    let kind = kind.ok_or_else(|| missing("parameterization"))?;
    let values = values.ok_or_else(|| missing("values"))?;
    let entries = numbers(values, kind, source)?;
    let set = match kind {
        Parameterization::Meijaard2007 => {
            let zero = whipple::Parameters::from_array(&[0.0; whipple::PARAMETERS.len()]);
            YamlSet::Benchmark(filled(zero, &MEIJAARD2007, &entries, source)?)
        }
        Parameterization::Moore2019 => {
            check_fixed(&entries, source)?;
            YamlSet::Benchmark(filled(PrincipalSet::default(), &MOORE2019, &entries, source)?.to_benchmark())
        }
        Parameterization::MooreRiderLean2012 => YamlSet::RiderLean(
            filled(LeaningRiderSet::default(), &MOORE_RIDER_LEAN2012, &entries, source)?.to_rider_lean(source)?,
        ),
    };
    Ok((kind, set))
}

/// Reads a parameter set for the model whose parameters are `parameter_names`; a set for
/// another model is an error that names the model it is for. The warnings are empty: what
/// is ignored is ignored by rule.
pub fn parse(text: &str, source: &str, parameter_names: &[&str]) -> Result<(ParameterSet, Vec<String>), ParamError> {
    let (kind, set) = read(text, source)?;
    let target = set.model();
    let same = |a: &[&str], b: &[&str]| a.len() == b.len() && a.iter().all(|name| b.contains(name));
    let target_names: Vec<&str> = target.parameters.iter().map(|p| p.name).collect();
    if !same(&target_names, parameter_names) {
        return Err(ParamError::ForModel {
            source: source.to_string(),
            parameterization: kind.name(),
            model: target.name,
            asked: models::all()
                .iter()
                .find(|model| same(&model.parameters.iter().map(|p| p.name).collect::<Vec<_>>(), parameter_names))
                .map(|model| model.name),
        });
    }
    Ok((set.to_set(source), Vec::new()))
}

/// Whether `text` looks like a YAML parameter set: a top-level `parameterization:` or
/// `values:` line, which neither TOML nor BicycleParameters' text format has.
pub fn looks_like(text: &str) -> bool {
    text.lines().any(|line| line.starts_with("parameterization:") || line.starts_with("values:"))
}

/// `: `the line`` for a message, the line trimmed, cut at [`QUOTED_LINE_CHARS`] and its
/// control characters shown as spaces (the message stays one line); empty for a blank or
/// absent line.
fn quoted_line(text: &str, line: usize) -> String {
    let written = text.lines().nth(line - 1).map(str::trim).unwrap_or_default();
    let mut quoted: String =
        written.chars().take(QUOTED_LINE_CHARS).map(|c| if c.is_control() { ' ' } else { c }).collect();
    if written.chars().count() > QUOTED_LINE_CHARS {
        quoted.push('…');
    }
    if quoted.is_empty() { String::new() } else { format!(": `{quoted}`") }
}

/// The longest stretch of a line an error message quotes.
const QUOTED_LINE_CHARS: usize = 60;

fn line(node: &MarkedYaml) -> usize {
    node.span.start.line().max(1)
}

/// A node as written, for messages: a scalar's text, or what kind of node it is.
fn shown(node: &MarkedYaml) -> String {
    match &node.data {
        YamlData::Value(Scalar::String(text)) => format!("`{text}`"),
        YamlData::Value(Scalar::FloatingPoint(x)) => format!("`{}`", x.0),
        YamlData::Value(Scalar::Integer(n)) => format!("`{n}`"),
        YamlData::Value(Scalar::Boolean(b)) => format!("`{b}`"),
        YamlData::Value(Scalar::Null) => "null".to_string(),
        YamlData::Sequence(_) => "a sequence".to_string(),
        YamlData::Mapping(_) => "a mapping".to_string(),
        YamlData::Representation(text, ..) => format!("`{text}`"),
        _ => "an unreadable value".to_string(),
    }
}

fn parameterization(node: &MarkedYaml, source: &str) -> Result<Parameterization, ParamError> {
    node.data.as_str().and_then(Parameterization::from_name).ok_or_else(|| {
        let known: Vec<String> = Parameterization::ALL
            .iter()
            .map(|kind| match kind.older_name() {
                Some(older) => format!("{} (or {older})", kind.name()),
                None => kind.name().to_string(),
            })
            .collect();
        ParamError::Syntax {
            source: source.to_string(),
            line: line(node),
            message: format!(
                "unknown parameterization {}; the parameter sets read are {}",
                shown(node),
                known.join(", ")
            ),
        }
    })
}

/// The numbers of `values`, each a key of `kind`.
fn numbers<'a>(values: &'a MarkedYaml, kind: Parameterization, source: &str) -> Result<Vec<Entry<'a>>, ParamError> {
    let YamlData::Mapping(map) = &values.data else {
        return Err(ParamError::Syntax {
            source: source.to_string(),
            line: line(values),
            message: format!("`values` is {}: expected a mapping of parameter names to numbers", shown(values)),
        });
    };
    let keys = kind.keys();
    let fixed = |key: &str| kind == Parameterization::Moore2019 && MOORE2019_FIXED.iter().any(|(k, _)| *k == key);
    let mut entries = Vec::with_capacity(map.len());
    for (key_node, value_node) in map {
        let key = key_node.data.as_str().filter(|key| keys.contains(key) || fixed(key)).ok_or_else(|| {
            ParamError::UnknownKey {
                source: source.to_string(),
                line: line(key_node),
                key: shown(key_node).trim_matches('`').to_string(),
                expected: keys.iter().map(|key| key.to_string()).collect(),
            }
        })?;
        let value = match &value_node.data {
            YamlData::Value(Scalar::FloatingPoint(x)) => Some(x.0),
            YamlData::Value(Scalar::Integer(n)) => Some(*n as f64),
            _ => None,
        };
        let value = value.filter(|x| x.is_finite()).ok_or_else(|| ParamError::BadValue {
            source: source.to_string(),
            line: line(value_node),
            key: key.to_string(),
            found: shown(value_node).trim_matches('`').to_string(),
            expected: "a finite number",
        })?;
        entries.push(Entry { key, line: line(key_node), value });
    }
    Ok(entries)
}

/// `start` with every key of `table` set from `entries`, all of which must be there.
fn filled<T>(mut start: T, table: &[(&str, Setter<T>)], entries: &[Entry], source: &str) -> Result<T, ParamError> {
    let mut missing = Vec::new();
    for (key, set) in table {
        match entries.iter().find(|entry| entry.key == *key) {
            Some(entry) => set(&mut start, entry.value),
            None => missing.push(key.to_string()),
        }
    }
    if missing.is_empty() { Ok(start) } else { Err(ParamError::MissingKeys { source: source.to_string(), missing }) }
}

/// The fixed quantities a `Moore2019` file gives must agree with the parameterisation.
fn check_fixed(entries: &[Entry], source: &str) -> Result<(), ParamError> {
    let value_of = |key: &str| entries.iter().find(|entry| entry.key == key);
    for (key, fixed) in MOORE2019_FIXED {
        let Some(entry) = value_of(key) else { continue };
        let (expected, rule) = match fixed {
            Fixed::Zero => (Some(0.0), "0".to_string()),
            Fixed::Equal(other) => (value_of(other).map(|e| e.value), other.to_string()),
            Fixed::Negative(other) => (value_of(other).map(|e| -e.value), format!("−{other}")),
        };
        let agrees = expected.is_some_and(|expected| {
            let tolerance = if expected == 0.0 { ZERO_TOLERANCE } else { RELATIVE_TOLERANCE * expected.abs() };
            (entry.value - expected).abs() <= tolerance
        });
        if !agrees {
            let fixes = format!("the Moore2019 parameterisation fixes {key} = {rule}");
            let reason = match (fixed, expected) {
                (Fixed::Zero, _) => fixes,
                (_, Some(expected)) => format!("{fixes} = {expected}"),
                (_, None) => format!("{fixes}, which is not given"),
            };
            return Err(ParamError::Assumption {
                source: source.to_string(),
                line: entry.line,
                key: key.to_string(),
                value: entry.value,
                reason,
            });
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    const BENCHMARK: &str = include_str!("../../data/bicycleparameters/parameter-sets/meijaard2007-benchmark.yml");

    fn benchmark_names() -> Vec<&'static str> {
        whipple::PARAMETERS.iter().map(|p| p.name).collect()
    }

    fn error_of(text: &str) -> String {
        read(text, "set.yml").unwrap_err().to_string()
    }

    #[test]
    fn the_meijaard2007_keys_are_the_benchmark_parameters() {
        let mut keys: Vec<&str> = MEIJAARD2007.iter().map(|(key, _)| *key).collect();
        let mut names = crate::params::BENCHMARK_PARAMETERS.to_vec();
        keys.sort_unstable();
        names.sort_unstable();
        assert_eq!(keys, names);
        // Each key sets the parameter of its own name.
        for (index, (key, set)) in MEIJAARD2007.iter().enumerate() {
            let mut p = whipple::Parameters::from_array(&[0.0; whipple::PARAMETERS.len()]);
            set(&mut p, index as f64 + 1.0);
            let position = benchmark_names().iter().position(|name| name == key).unwrap();
            assert_eq!(p.to_array()[position], index as f64 + 1.0, "{key}");
        }
    }

    #[test]
    fn every_key_sets_its_own_value() {
        fn distinct<T: Default + PartialEq + std::fmt::Debug + Copy>(table: &[(&str, Setter<T>)]) {
            let mut seen: Vec<T> = Vec::new();
            for (key, set) in table {
                let mut value = T::default();
                set(&mut value, 1.0);
                assert!(value != T::default() && !seen.contains(&value), "{key} sets nothing or what another sets");
                seen.push(value);
            }
        }
        distinct(&MOORE2019);
        distinct(&MOORE_RIDER_LEAN2012);
    }

    #[test]
    fn the_older_names_and_integers_are_read() {
        let older = BENCHMARK.replace("parameterization: Meijaard2007", "parameterization: benchmark");
        let older = older.replace("  mB: 85.0", "  mB: 85");
        let (kind, set) = read(&older, "set.yml").unwrap();
        assert_eq!(kind, Parameterization::Meijaard2007);
        let YamlSet::Benchmark(p) = set else { panic!("a benchmark set") };
        assert_eq!(p.mB, 85.0);
    }

    #[test]
    fn the_document_must_be_one_mapping_with_known_keys() {
        assert_eq!(error_of(""), "set.yml:1: expected one YAML document, found 0");
        assert!(error_of(&format!("{BENCHMARK}---\n{BENCHMARK}")).contains("found 2"));
        assert!(error_of("- 1\n- 2\n").starts_with("set.yml:1: expected a mapping"));
        let extra = format!("{BENCHMARK}speed: 5\n");
        let message = error_of(&extra);
        assert!(
            message.contains(":33: unknown key `speed`; a parameter set has the keys parameterization"),
            "{message}"
        );
        assert!(
            error_of("parameterization: Meijaard2007\nvalues: 5\n").contains(":2: `values` is `5`: expected a mapping")
        );
        assert!(error_of("values: {}\n").contains("no `parameterization` key"));
    }

    #[test]
    fn a_yaml_error_quotes_its_line() {
        let twice = BENCHMARK.replace("  mR: 2.0\n", "  mR: 2.0\n  mR: 2.1\n");
        assert_eq!(error_of(&twice), "set.yml:25: not valid YAML: duplicated key in mapping: `mR: 2.1`");
        let digits = "1".repeat(80);
        let long = BENCHMARK.replace("  mR: 2.0\n", &format!("  mR: 2.0\n  mR: 2.{digits}\n"));
        let message = error_of(&long);
        assert!(message.ends_with(&format!(": `mR: 2.{}…`", &digits[..54])), "{message}");
    }

    #[test]
    fn a_set_for_another_model_names_both_models() {
        let error = parse(BENCHMARK, "set.yml", &["w", "c"]).unwrap_err().to_string();
        assert_eq!(
            error,
            "set.yml: a Meijaard2007 parameter set is for the model `whipple`, not for the model asked for"
        );
        assert!(parse(BENCHMARK, "set.yml", &benchmark_names()).is_ok());
    }

    #[test]
    fn fixed_quantities_of_a_principal_set_must_agree() {
        let principal = include_str!("../../data/bicycleparameters/parameter-sets/moore2019-browser-jason.yml");
        let with = |extra: &str| principal.replace("values:\n", &format!("values:\n{extra}"));
        // The wheel centres and second radii of gyration, as the parameterisation fixes them.
        assert!(read(&with("  zF: -0.34352982332\n  xF: 1.121\n  kRbb: 0.17050278555427911\n"), "p.yml").is_ok());
        let message = read(&with("  zF: 0.34352982332\n"), "p.yml").unwrap_err().to_string();
        assert!(message.contains(":6: `zF` = 0.34352982332 is not accepted: the Moore2019 parameterisation fixes zF = −rF = -0.34352982332"), "{message}");
        let message = read(&with("  alphaR: 0.1\n"), "p.yml").unwrap_err().to_string();
        assert!(message.ends_with("fixes alphaR = 0"), "{message}");
        let without_radius = with("  kFbb: 0.2\n").replace("  kFaa: 0.20917410328468122\n", "");
        let message = read(&without_radius, "p.yml").unwrap_err().to_string();
        assert!(message.ends_with("fixes kFbb = kFaa, which is not given"), "{message}");
    }

    #[test]
    fn yaml_is_told_from_the_other_formats_by_its_top_level_keys() {
        assert!(looks_like(BENCHMARK));
        assert!(!looks_like("w = 1.02\nc = 0.08\n"));
        assert!(!looks_like("# values: in the text\nw = 1.02\n"));
    }
}
