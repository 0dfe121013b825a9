//! Reading geometry files, and the numeric inputs of the generator (spec §2).

use std::collections::BTreeMap;
use std::ops::Index;

use serde::Deserialize;
use toml::{Spanned, Value};

use super::error::{Fault, GeometryErrorKind};
use crate::params::line_of;

/// A TOML table with the position of every value.
pub(super) type SpannedTable = BTreeMap<String, Spanned<Value>>;

/// The sections of a geometry file; [`check_tables`] refuses any other.
#[derive(Deserialize)]
pub(super) struct Document {
    pub frame: Option<Spanned<SpannedTable>>,
    pub rider: Option<Spanned<SpannedTable>>,
    pub study: Option<Spanned<SpannedTable>>,
    pub points: Option<Spanned<SpannedTable>>,
    pub paper: Option<Spanned<SpannedTable>>,
    #[serde(default, rename = "element")]
    pub elements: Vec<Spanned<SpannedTable>>,
}

/// The top-level tables of a geometry file, as written.
const TABLES: [&str; 6] = ["frame", "rider", "study", "points", "paper", "element"];

/// Fails on the first top-level key of `text` (valid TOML) that is not one of [`TABLES`],
/// e.g. a misspelt `[studdy]` whose contents would otherwise go unread.
pub(super) fn check_tables(text: &str) -> Result<(), Fault> {
    let Ok(table) = text.parse::<toml::Table>() else { return Ok(()) };
    let Some(unknown) = table.keys().find(|key| !TABLES.contains(&key.as_str())) else { return Ok(()) };
    let line = text
        .lines()
        .position(|line| {
            let line = line.trim_start().trim_start_matches('[').trim_start();
            line.starts_with(unknown.as_str())
        })
        .map(|index| index + 1);
    Err(Fault {
        line,
        kind: GeometryErrorKind::InvalidTable {
            table: format!("`{unknown}`"),
            message: "not a table of a geometry file; the tables are [frame], [rider], [study], [points], [paper] \
                      and [[element]]"
                .to_string(),
        },
    })
}

impl Document {
    pub fn parse(text: &str) -> Result<Self, Fault> {
        toml::from_str(text).map_err(|error| Fault {
            line: error.span().map(|span| line_of(text, span.start)),
            kind: GeometryErrorKind::Syntax { message: error.message().trim_end().to_string() },
        })
    }
}

/// What values a number may take, with its unit.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Domain {
    /// A length > 0 (m).
    Length,
    /// A length ≥ 0 (m).
    LengthOrZero,
    /// A length of either sign (m).
    SignedLength,
    /// A frame angle from the horizontal in (0°, 90°]; 0° would put the tube flat.
    FrameAngle,
    /// The torso angle above the horizontal in [0°, 90°].
    TorsoAngle,
    /// A density > 0 (kg/m³).
    Density,
    /// A mass > 0 (kg).
    Mass,
    /// A mass per metre of wheel radius > 0 (kg/m).
    MassPerLength,
    /// A fraction of the rider mass in (0, 1].
    Fraction,
}

impl Domain {
    pub fn admits(self, value: f64) -> bool {
        value.is_finite()
            && match self {
                Domain::Length | Domain::Density | Domain::Mass | Domain::MassPerLength => value > 0.0,
                Domain::LengthOrZero => value >= 0.0,
                Domain::SignedLength => true,
                Domain::FrameAngle => value > 0.0 && value <= 90.0,
                Domain::TorsoAngle => (0.0..=90.0).contains(&value),
                Domain::Fraction => value > 0.0 && value <= 1.0,
            }
    }

    pub fn expected(self) -> &'static str {
        match self {
            Domain::Length => "a length > 0 (m)",
            Domain::LengthOrZero => "a length >= 0 (m)",
            Domain::SignedLength => "a finite length (m)",
            Domain::FrameAngle => "an angle in (0, 90] degrees from the horizontal",
            Domain::TorsoAngle => "an angle in [0, 90] degrees from the horizontal",
            Domain::Density => "a density > 0 (kg/m^3)",
            Domain::Mass => "a mass > 0 (kg)",
            Domain::MassPerLength => "a mass per metre of wheel radius > 0 (kg/m)",
            Domain::Fraction => "a fraction of the rider mass in (0, 1]",
        }
    }

    /// The closed range of plausible values, where the domain has one narrower than itself:
    /// lengths within 10 m, tubing between balsa and tungsten, masses to a tonne.
    fn plausible(self) -> Option<(f64, f64)> {
        match self {
            Domain::Length | Domain::LengthOrZero => Some((0.0, 10.0)),
            Domain::SignedLength => Some((-10.0, 10.0)),
            Domain::Density => Some((100.0, 20000.0)),
            Domain::Mass => Some((0.0, 1000.0)),
            Domain::MassPerLength => Some((0.0, 100.0)),
            Domain::FrameAngle | Domain::TorsoAngle | Domain::Fraction => None,
        }
    }

    fn unit(self) -> &'static str {
        match self {
            Domain::Length | Domain::LengthOrZero | Domain::SignedLength => "m",
            Domain::FrameAngle | Domain::TorsoAngle => "deg",
            Domain::Density => "kg/m^3",
            Domain::Mass => "kg",
            Domain::MassPerLength => "kg/m",
            Domain::Fraction => "",
        }
    }
}

/// The two input tables.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum InputTable {
    Frame,
    Rider,
}

impl InputTable {
    pub fn name(self) -> &'static str {
        match self {
            InputTable::Frame => "frame",
            InputTable::Rider => "rider",
        }
    }

    /// The table's header, `[frame]` or `[rider]`.
    fn header(self) -> &'static str {
        match self {
            InputTable::Frame => "[frame]",
            InputTable::Rider => "[rider]",
        }
    }
}

/// The numeric inputs of spec §2, in file order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Input {
    FrontWheelDiameter,
    RearWheelDiameter,
    Wheelbase,
    BottomBracketHeight,
    ChainStayLength,
    SeatTubeAngle,
    SeatTubeLength,
    Trail,
    HeadTubeAngle,
    ForkLengthAboveWheelRadius,
    SeatPostLength,
    RearHubWidth,
    FrontHubWidth,
    HandlebarWidth,
    HandlebarLength,
    StemHeight,
    TubeDensity,
    ThighLength,
    CalfLength,
    TorsoLength,
    HunchAngle,
    UpperArmLength,
    LowerArmLength,
    HeadRadius,
    RiderMass,
}

impl Input {
    pub const ALL: [Input; 25] = [
        Input::FrontWheelDiameter,
        Input::RearWheelDiameter,
        Input::Wheelbase,
        Input::BottomBracketHeight,
        Input::ChainStayLength,
        Input::SeatTubeAngle,
        Input::SeatTubeLength,
        Input::Trail,
        Input::HeadTubeAngle,
        Input::ForkLengthAboveWheelRadius,
        Input::SeatPostLength,
        Input::RearHubWidth,
        Input::FrontHubWidth,
        Input::HandlebarWidth,
        Input::HandlebarLength,
        Input::StemHeight,
        Input::TubeDensity,
        Input::ThighLength,
        Input::CalfLength,
        Input::TorsoLength,
        Input::HunchAngle,
        Input::UpperArmLength,
        Input::LowerArmLength,
        Input::HeadRadius,
        Input::RiderMass,
    ];

    /// The table, key and domain of the input.
    fn spec(self) -> (InputTable, &'static str, Domain) {
        use Domain::*;
        use InputTable::*;
        match self {
            Input::FrontWheelDiameter => (Frame, "front_wheel_diameter", Length),
            Input::RearWheelDiameter => (Frame, "rear_wheel_diameter", Length),
            Input::Wheelbase => (Frame, "wheelbase", Length),
            Input::BottomBracketHeight => (Frame, "bottom_bracket_height", Length),
            Input::ChainStayLength => (Frame, "chain_stay_length", Length),
            Input::SeatTubeAngle => (Frame, "seat_tube_angle_deg", FrameAngle),
            Input::SeatTubeLength => (Frame, "seat_tube_length", Length),
            Input::Trail => (Frame, "trail", SignedLength),
            Input::HeadTubeAngle => (Frame, "head_tube_angle_deg", FrameAngle),
            Input::ForkLengthAboveWheelRadius => (Frame, "fork_length_above_wheel_radius", Length),
            Input::SeatPostLength => (Frame, "seat_post_length", LengthOrZero),
            Input::RearHubWidth => (Frame, "rear_hub_width", Length),
            Input::FrontHubWidth => (Frame, "front_hub_width", Length),
            Input::HandlebarWidth => (Frame, "handlebar_width", Length),
            Input::HandlebarLength => (Frame, "handlebar_length", Length),
            Input::StemHeight => (Frame, "stem_height", LengthOrZero),
            Input::TubeDensity => (Frame, "tube_density", Density),
            Input::ThighLength => (Rider, "thigh_length", Length),
            Input::CalfLength => (Rider, "calf_length", Length),
            Input::TorsoLength => (Rider, "torso_length", Length),
            Input::HunchAngle => (Rider, "hunch_angle_deg", TorsoAngle),
            Input::UpperArmLength => (Rider, "upper_arm_length", Length),
            Input::LowerArmLength => (Rider, "lower_arm_length", Length),
            Input::HeadRadius => (Rider, "head_radius", Length),
            Input::RiderMass => (Rider, "mass", Mass),
        }
    }

    pub fn table(self) -> InputTable {
        self.spec().0
    }

    /// The key as written in its table.
    pub fn key(self) -> &'static str {
        self.spec().1
    }

    pub fn domain(self) -> Domain {
        self.spec().2
    }

    /// `table.key`, e.g. `rider.mass`.
    pub fn qualified_key(self) -> String {
        format!("{}.{}", self.table().name(), self.key())
    }

    /// The input called `key`: `table.key`, or the bare key.
    pub fn find(key: &str) -> Option<Input> {
        Input::ALL.into_iter().find(|input| match key.split_once('.') {
            Some((table, bare)) => input.table().name() == table && input.key() == bare,
            None => input.key() == key,
        })
    }

    fn index(self) -> usize {
        self as usize
    }
}

/// Values of all inputs (SI units, angles in degrees as in the file), and which of them
/// were set after reading the file.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Inputs {
    values: [f64; Input::ALL.len()],
    changed: [bool; Input::ALL.len()],
}

impl Index<Input> for Inputs {
    type Output = f64;

    fn index(&self, input: Input) -> &f64 {
        &self.values[input.index()]
    }
}

impl Inputs {
    /// Reads `[frame]` and `[rider]`.
    pub fn read(text: &str, document: &mut Document) -> Result<Inputs, Fault> {
        let mut inputs = Inputs { values: [0.0; Input::ALL.len()], changed: [false; Input::ALL.len()] };
        for (table, section) in [(InputTable::Frame, document.frame.take()), (InputTable::Rider, document.rider.take())]
        {
            let section = section.ok_or(GeometryErrorKind::MissingSection { section: table.header() })?;
            let mut reader = Section::new(text, table.header().to_string(), section);
            for input in Input::ALL.into_iter().filter(|input| input.table() == table) {
                inputs.values[input.index()] = reader.number(input.key(), input.domain())?.0;
            }
            reader.finish()?;
        }
        Ok(inputs)
    }

    /// Sets `input` after checking its domain.
    pub fn set(&mut self, input: Input, value: f64) -> Result<(), GeometryErrorKind> {
        if !input.domain().admits(value) {
            return Err(out_of_range(input.table().header(), input.key(), value, input.domain()));
        }
        self.values[input.index()] = value;
        self.changed[input.index()] = true;
        Ok(())
    }

    /// `key = value unit` for each input set after reading the file, in file order.
    pub fn changes(&self) -> Vec<String> {
        Input::ALL
            .into_iter()
            .filter(|input| self.changed[input.index()])
            .map(|input| format!("{} = {} {}", input.qualified_key(), self[input], input.domain().unit()))
            .collect()
    }

    /// `table.key = value unit is outside the plausible range …` for each input outside its
    /// domain's plausible range.
    pub fn implausible(&self) -> Vec<String> {
        Input::ALL
            .into_iter()
            .filter_map(|input| {
                let (low, high) = input.domain().plausible()?;
                let value = self[input];
                let unit = input.domain().unit();
                (!(low..=high).contains(&value)).then(|| {
                    format!(
                        "{} = {value} {unit} is outside the plausible range [{low}, {high}] {unit} (a slip of unit?); \
                         used as given",
                        input.qualified_key()
                    )
                })
            })
            .collect()
    }

    /// The input in radians (for the angle inputs, which the file gives in degrees).
    pub fn radians(&self, input: Input) -> f64 {
        self[input].to_radians()
    }

    /// r_R = d_R / 2 (m).
    pub fn rear_wheel_radius(&self) -> f64 {
        self[Input::RearWheelDiameter] / 2.0
    }

    /// r_F = d_F / 2 (m).
    pub fn front_wheel_radius(&self) -> f64 {
        self[Input::FrontWheelDiameter] / 2.0
    }
}

fn out_of_range(table: &str, key: &str, value: f64, domain: Domain) -> GeometryErrorKind {
    GeometryErrorKind::OutOfRange { table: table.to_string(), key: key.to_string(), value, expected: domain.expected() }
}

/// The inputs that the optional `[study]` table lists as `varied`.
pub(super) fn read_study(text: &str, document: &mut Document) -> Result<Vec<Input>, Fault> {
    let Some(section) = document.study.take() else { return Ok(Vec::new()) };
    let mut reader = Section::new(text, "[study]".to_string(), section);
    let (names, line) = reader.take("varied")?;
    let not_a_list = |found| {
        Fault::at(
            line,
            GeometryErrorKind::WrongType {
                table: "[study]".to_string(),
                key: "varied".to_string(),
                expected: "a list of input keys",
                found,
            },
        )
    };
    let Value::Array(names) = names else { return Err(not_a_list(names.type_str())) };
    let inputs = names
        .iter()
        .map(|name| {
            let name = name.as_str().ok_or_else(|| not_a_list(name.type_str()))?;
            Input::find(name).ok_or_else(|| {
                Fault::at(
                    line,
                    GeometryErrorKind::UnknownInput {
                        key: name.to_string(),
                        known: Input::ALL.map(Input::qualified_key).to_vec(),
                    },
                )
            })
        })
        .collect::<Result<Vec<Input>, _>>()?;
    if let Some(twice) = inputs.iter().enumerate().find_map(|(k, input)| inputs[..k].contains(input).then_some(input)) {
        return Err(Fault::at(
            line,
            GeometryErrorKind::InvalidTable {
                table: "[study]".to_string(),
                message: format!("`varied` lists `{}` twice", twice.key()),
            },
        ));
    }
    reader.finish()?;
    Ok(inputs)
}

/// Checks the optional `[points]` table: its `names` must be the method's point names in
/// order, so that the element table's point numbers mean what the file says they mean.
pub(super) fn check_points(text: &str, document: &mut Document, names: &[&str]) -> Result<(), Fault> {
    let Some(section) = document.points.take() else { return Ok(()) };
    let mut reader = Section::new(text, "[points]".to_string(), section);
    let (value, line) = reader.take("names")?;
    let given: Option<Vec<&str>> = value.as_array().and_then(|list| list.iter().map(Value::as_str).collect());
    if given.as_deref() != Some(names) {
        let expected = format!("the method's {} point names in order: {}", names.len(), names.join(", "));
        return Err(Fault::at(
            line,
            GeometryErrorKind::InvalidTable {
                table: "[points]".to_string(),
                message: format!("`names` must be {expected}"),
            },
        ));
    }
    reader.finish()
}

/// Checks the optional `[paper]` table: `nominal_stable_speed_range = [low, high]`, the
/// published weave and capsize speeds, 0 ≤ low < high ≤ `max_speed` (m/s).
pub(super) fn check_paper(text: &str, document: &mut Document, max_speed: f64) -> Result<(), Fault> {
    let Some(section) = document.paper.take() else { return Ok(()) };
    let mut reader = Section::new(text, "[paper]".to_string(), section);
    let (value, line) = reader.take("nominal_stable_speed_range")?;
    let speeds: Option<Vec<f64>> = value
        .as_array()
        .and_then(|list| list.iter().map(|v| v.as_float().or_else(|| v.as_integer().map(|i| i as f64))).collect());
    match speeds.as_deref() {
        Some(&[low, high]) if 0.0 <= low && low < high && high <= max_speed => reader.finish(),
        _ => Err(Fault::at(
            line,
            GeometryErrorKind::InvalidTable {
                table: "[paper]".to_string(),
                message: format!(
                    "`nominal_stable_speed_range` must be [weave, capsize]: two speeds with \
                     0 <= weave < capsize <= {max_speed} m/s"
                ),
            },
        )),
    }
}

/// Reads the keys of one table, each at most once, with errors naming the table, the key
/// and the line.
pub(super) struct Section<'a> {
    text: &'a str,
    label: String,
    line: usize,
    entries: SpannedTable,
    taken: Vec<String>,
}

impl<'a> Section<'a> {
    /// `label` names the table in messages, e.g. `[frame]`.
    pub fn new(text: &'a str, label: String, table: Spanned<SpannedTable>) -> Self {
        let line = line_of(text, table.span().start);
        Self { text, label, line, entries: table.into_inner(), taken: Vec::new() }
    }

    /// The line of the table's header.
    pub fn line(&self) -> usize {
        self.line
    }

    /// The table's name in messages.
    pub fn label(&self) -> &str {
        &self.label
    }

    pub fn relabel(&mut self, label: String) {
        self.label = label;
    }

    /// The raw value of `key` and its line.
    pub fn take(&mut self, key: &str) -> Result<(Value, usize), Fault> {
        self.taken.push(key.to_string());
        let value = self.entries.remove(key).ok_or_else(|| {
            Fault::at(self.line, GeometryErrorKind::MissingKey { table: self.label.clone(), key: key.to_string() })
        })?;
        let line = line_of(self.text, value.span().start);
        Ok((value.into_inner(), line))
    }

    /// A number (a TOML float or integer) in `domain`, and its line.
    pub fn number(&mut self, key: &str, domain: Domain) -> Result<(f64, usize), Fault> {
        let (value, line) = self.take(key)?;
        let number = match value {
            Value::Float(number) => number,
            Value::Integer(number) => number as f64,
            other => return Err(self.wrong_type(key, line, "a number", &other)),
        };
        if !domain.admits(number) {
            return Err(Fault::at(line, out_of_range(&self.label, key, number, domain)));
        }
        Ok((number, line))
    }

    /// A TOML integer, and its line.
    pub fn integer(&mut self, key: &str) -> Result<(i64, usize), Fault> {
        let (value, line) = self.take(key)?;
        match value {
            Value::Integer(number) => Ok((number, line)),
            other => Err(self.wrong_type(key, line, "an integer", &other)),
        }
    }

    /// A string.
    pub fn string(&mut self, key: &str) -> Result<String, Fault> {
        self.string_and_line(key).map(|(text, _)| text)
    }

    fn string_and_line(&mut self, key: &str) -> Result<(String, usize), Fault> {
        let (value, line) = self.take(key)?;
        match value {
            Value::String(text) => Ok((text, line)),
            other => Err(self.wrong_type(key, line, "a string", &other)),
        }
    }

    /// A string that must be one of `choices`, returned as its paired value.
    pub fn choice<T: Copy>(&mut self, key: &str, choices: &[(&'static str, T)]) -> Result<T, Fault> {
        let (word, line) = self.string_and_line(key)?;
        choices.iter().find(|(name, _)| *name == word).map(|&(_, choice)| choice).ok_or_else(|| {
            Fault::at(
                line,
                GeometryErrorKind::UnknownChoice {
                    table: self.label.clone(),
                    key: key.to_string(),
                    value: word,
                    choices: choices.iter().map(|(name, _)| *name).collect(),
                },
            )
        })
    }

    /// Fails on the first key that was not read.
    pub fn finish(self) -> Result<(), Fault> {
        match self.entries.into_iter().next() {
            None => Ok(()),
            Some((key, value)) => Err(Fault::at(
                line_of(self.text, value.span().start),
                GeometryErrorKind::UnknownKey { table: self.label, key, known: self.taken },
            )),
        }
    }

    fn wrong_type(&self, key: &str, line: usize, expected: &'static str, found: &Value) -> Fault {
        Fault::at(
            line,
            GeometryErrorKind::WrongType {
                table: self.label.clone(),
                key: key.to_string(),
                expected,
                found: found.type_str(),
            },
        )
    }
}
