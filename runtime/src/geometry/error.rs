//! Errors of the geometry file and of the parameter generation.

use std::fmt;

/// Why a geometry file or input set was rejected. The message names the file (and any
/// inputs set programmatically), the line when there is one, the key or inputs to change
/// and what is expected.
#[derive(Debug, Clone, PartialEq)]
pub struct GeometryError(Box<ErrorDetail>);

#[derive(Debug, Clone, PartialEq)]
struct ErrorDetail {
    origin: String,
    line: Option<usize>,
    kind: GeometryErrorKind,
}

impl GeometryError {
    /// The file the geometry came from, with the inputs changed since, if any.
    pub fn origin(&self) -> &str {
        &self.0.origin
    }

    /// The 1-based line of the offending entry, when the problem is tied to one.
    pub fn line(&self) -> Option<usize> {
        self.0.line
    }

    /// What is wrong.
    pub fn kind(&self) -> &GeometryErrorKind {
        &self.0.kind
    }
}

/// What is wrong; see [`GeometryError`].
#[derive(Debug, Clone, PartialEq)]
pub enum GeometryErrorKind {
    /// The file could not be read.
    Unreadable {
        /// The operating system's reason.
        message: String,
    },
    /// The text is not valid TOML, or a section has the wrong form.
    Syntax {
        /// The TOML parser's description of the problem.
        message: String,
    },
    /// A required section (`[frame]`, `[rider]`, `[[element]]`) is absent.
    MissingSection {
        /// The absent section's header, e.g. `[rider]`.
        section: &'static str,
    },
    /// A required key is absent from `table`.
    MissingKey {
        /// The table as named in messages, e.g. `[frame]` or `element 6 (seat_tube_and_post)`.
        table: String,
        /// The absent key.
        key: String,
    },
    /// `table` has a key that the format does not define.
    UnknownKey {
        /// The table as named in messages.
        table: String,
        /// The undefined key.
        key: String,
        /// The keys the table does define.
        known: Vec<String>,
    },
    /// A value of the wrong TOML type (`found` is the TOML type name).
    WrongType {
        /// The table as named in messages.
        table: String,
        /// The key whose value has the wrong type.
        key: String,
        /// What the value must be, e.g. `a number`.
        expected: &'static str,
        /// The TOML type of the value given, e.g. `string`.
        found: &'static str,
    },
    /// A number outside its admissible range.
    OutOfRange {
        /// The table as named in messages.
        table: String,
        /// The key whose value is out of range.
        key: String,
        /// The value given, in the file's units (SI, angles in degrees).
        value: f64,
        /// The admissible range with its unit, e.g. `a length > 0 (m)`.
        expected: &'static str,
    },
    /// A word that is not one of the admissible ones.
    UnknownChoice {
        /// The table as named in messages.
        table: String,
        /// The key whose value is not admissible.
        key: String,
        /// The word given.
        value: String,
        /// The admissible words.
        choices: Vec<&'static str>,
    },
    /// `get` or `with_input` was given a key that is not an input.
    UnknownInput {
        /// The key given.
        key: String,
        /// Every input, as `table.key`.
        known: Vec<String>,
    },
    /// An optional table (`[points]`, `[paper]`) that says something other than what it must.
    InvalidTable {
        /// The table, e.g. `[points]`.
        table: String,
        /// What it must say.
        message: String,
    },
    /// An element of the table is inconsistent: a repeated id, end points that do not suit
    /// the shape, a mass rule for another shape, a wall thicker than the tube's radius,
    /// local axes that cannot be formed, or a body without elements.
    InvalidElement {
        /// The element as named in messages, e.g. `element 6 (seat_tube_and_post)`, or
        /// `the element table` when no single element is at fault.
        element: String,
        /// What is inconsistent.
        message: String,
    },
    /// No bottom bracket position: the chain stay cannot span the height from the rear
    /// hub to the bottom bracket (both in m).
    ChainStayTooShort {
        /// The chain stay length (m).
        chain_stay_length: f64,
        /// The height of the rear hub above the bottom bracket, as a magnitude (m).
        height_difference: f64,
    },
    /// The fork offset is not shorter than the fork (both in m), so no fork crown exists.
    ForkOffsetTooLong {
        /// The fork offset r_F cos α_H − c sin α_H (m).
        fork_offset: f64,
        /// The fork length r_F + Δ_F (m).
        fork_length: f64,
    },
    /// The closed chain of the legs or arms has no solution of the kind specified.
    NoJointPosition {
        /// The joint that cannot be placed.
        joint: Joint,
        /// Why the chain has no solution.
        failure: ChainFailure,
    },
    /// An element other than a torus or a sphere has coincident end points.
    ZeroLengthElement {
        /// The element as named in messages.
        element: String,
        /// The start point, e.g. `point 10 (seat_cluster)`.
        from: String,
        /// The end point.
        to: String,
    },
    /// A wheel too small for its torus tube: the centre-circle radius would be less than
    /// the tube radius (radii in m; `key` is the diameter input to increase).
    WheelTooSmall {
        /// The torus element as named in messages.
        element: String,
        /// The wheel radius, half the wheel diameter input (m).
        wheel_radius: f64,
        /// The radius of the torus tube (m).
        tube_radius: f64,
        /// The wheel diameter input to increase, e.g. `frame.front_wheel_diameter`.
        key: &'static str,
    },
}

/// A joint found from a closed chain of two segments.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Joint {
    /// The knee: calf from the bottom bracket, thigh from the hip.
    Knee,
    /// The elbows: forearm from the hand, upper arm from the shoulder.
    Elbow,
}

/// Why a closed chain has no solution.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ChainFailure {
    /// The chain's ends are further apart (m) than the two segments reach.
    TooFar {
        /// The distance between the chain's ends in the side (x–z) plane (m).
        distance: f64,
        /// The sum of the two segment lengths (m).
        reach: f64,
    },
    /// The chain's ends are closer (m) than the difference of the two segment lengths.
    TooClose {
        /// The distance between the chain's ends in the side (x–z) plane (m).
        distance: f64,
        /// The magnitude of the difference of the two segment lengths (m).
        least: f64,
    },
    /// The specified root would put the joint below the chain's lower end (the knee below
    /// the bottom bracket, the elbow below the hand), outside the chain's parametrisation.
    BelowLowerEnd,
}

impl Joint {
    /// The chain's lower end, upper end, lower segment and upper segment.
    fn parts(self) -> [&'static str; 4] {
        match self {
            Joint::Knee => ["bottom bracket", "hip", "calf", "thigh"],
            Joint::Elbow => ["hand", "shoulder", "forearm", "upper arm"],
        }
    }

    /// The inputs that set the chain.
    fn inputs(self) -> &'static str {
        match self {
            Joint::Knee => {
                "rider.thigh_length, rider.calf_length, frame.seat_tube_length, frame.seat_post_length \
                 or frame.seat_tube_angle_deg"
            }
            Joint::Elbow => {
                "rider.upper_arm_length, rider.lower_arm_length, frame.wheelbase, frame.stem_height, \
                 frame.handlebar_length, frame.head_tube_angle_deg, rider.torso_length or rider.hunch_angle_deg"
            }
        }
    }
}

impl fmt::Display for GeometryError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let ErrorDetail { origin, line, kind } = self.0.as_ref();
        match line {
            Some(line) => write!(f, "{origin}, line {line}: {kind}"),
            None => write!(f, "{origin}: {kind}"),
        }
    }
}

impl std::error::Error for GeometryError {}

impl fmt::Display for GeometryErrorKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use GeometryErrorKind::*;
        match self {
            Unreadable { message } => write!(f, "cannot read the geometry file: {message}"),
            Syntax { message } => write!(f, "not a valid geometry file: {message}"),
            MissingSection { section } => write!(f, "missing section {section}"),
            MissingKey { table, key } => write!(f, "{table}: missing key `{key}`"),
            UnknownKey { table, key, known } => {
                write!(f, "{table}: unknown key `{key}`; the keys are: {}", known.join(", "))
            }
            WrongType { table, key, expected, found } => {
                write!(f, "{table}: `{key}` must be {expected} (found: {found})")
            }
            OutOfRange { table, key, value, expected } => {
                write!(f, "{table}: `{key}` = {value} is out of range: expected {expected}")
            }
            UnknownChoice { table, key, value, choices } => {
                write!(f, "{table}: `{key}` = \"{value}\" is not one of: {}", choices.join(", "))
            }
            UnknownInput { key, known } => {
                write!(f, "`{key}` is not a geometry input; the inputs are: {}", known.join(", "))
            }
            InvalidElement { element, message } => write!(f, "{element}: {message}"),
            InvalidTable { table, message } => write!(f, "{table}: {message}"),
            ChainStayTooShort { chain_stay_length, height_difference } => write!(
                f,
                "frame.chain_stay_length = {chain_stay_length} m does not exceed the height difference \
                 {height_difference:.4} m between the rear hub and the bottom bracket; lengthen \
                 frame.chain_stay_length or change frame.bottom_bracket_height or frame.rear_wheel_diameter"
            ),
            ForkOffsetTooLong { fork_offset, fork_length } => write!(
                f,
                "the fork offset r_F cos(alpha_H) - c sin(alpha_H) = {fork_offset:.4} m is not shorter than the \
                 fork length r_F + Delta_F = {fork_length:.4} m, so the fork crown cannot be placed; change \
                 frame.trail or frame.head_tube_angle_deg, or lengthen frame.fork_length_above_wheel_radius"
            ),
            NoJointPosition { joint, failure } => {
                let [lower_end, upper_end, lower_segment, upper_segment] = joint.parts();
                match (joint, failure) {
                    (Joint::Elbow, ChainFailure::TooFar { .. }) => write!(f, "the arms cannot reach the handlebar: ")?,
                    (Joint::Knee, _) => write!(f, "no knee position: ")?,
                    (Joint::Elbow, _) => write!(f, "no elbow position: ")?,
                }
                match failure {
                    ChainFailure::TooFar { distance, reach } => write!(
                        f,
                        "the {upper_end} is {distance:.4} m from the {lower_end}, more than \
                         {lower_segment} + {upper_segment} = {reach:.4} m"
                    )?,
                    ChainFailure::TooClose { distance, least } => write!(
                        f,
                        "the {upper_end} is {distance:.4} m from the {lower_end}, less than \
                         |{lower_segment} - {upper_segment}| = {least:.4} m"
                    )?,
                    ChainFailure::BelowLowerEnd => write!(
                        f,
                        "the bent {} would lie below the {lower_end}",
                        if *joint == Joint::Knee { "knee" } else { "elbow" }
                    )?,
                }
                write!(f, "; change {}", joint.inputs())
            }
            ZeroLengthElement { element, from, to } => write!(
                f,
                "{element} has zero length: its end points {from} and {to} coincide; every element \
                 except a torus or a sphere needs a positive length"
            ),
            WheelTooSmall { element, wheel_radius, tube_radius, key } => write!(
                f,
                "{element}: the wheel radius {wheel_radius:.4} m is less than twice the torus tube radius \
                 {tube_radius} m; increase {key}"
            ),
        }
    }
}

/// An error not yet tied to its source: the line, when there is one, and what is wrong.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Fault {
    pub line: Option<usize>,
    pub kind: GeometryErrorKind,
}

impl Fault {
    pub fn at(line: usize, kind: GeometryErrorKind) -> Self {
        Self { line: Some(line), kind }
    }

    pub fn located(self, origin: &str) -> GeometryError {
        GeometryError(Box::new(ErrorDetail { origin: origin.to_string(), line: self.line, kind: self.kind }))
    }
}

impl From<GeometryErrorKind> for Fault {
    fn from(kind: GeometryErrorKind) -> Self {
        Self { line: None, kind }
    }
}
