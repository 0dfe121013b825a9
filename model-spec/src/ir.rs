//! The validated model: every name resolved, frames and points in dependency order.
//!
//! This is what the generator consumes. Indices refer into the vectors of [`Model`].

use std::path::PathBuf;

/// An axis of a frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Axis {
    X,
    Y,
    Z,
}

impl Axis {
    pub fn index(self) -> usize {
        match self {
            Axis::X => 0,
            Axis::Y => 1,
            Axis::Z => 2,
        }
    }
}

/// How a coordinate enters the equations.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    /// Free: its value is part of the state.
    Independent,
    /// Fixed by a holonomic constraint (e.g. the rear frame pitch by the front contact).
    Dependent,
    /// Appears only through its rate (position and heading on the ground, wheel angles).
    Ignorable,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Parameter {
    pub name: String,
    pub unit: String,
    pub meaning: String,
    /// Exclusive bounds of the physically possible values, where the spec declares them.
    pub above: Option<f64>,
    pub below: Option<f64>,
    /// The closed range `(lo, hi)` of plausible values, where the spec declares one.
    pub plausible: Option<(f64, f64)>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Coordinate {
    pub name: String,
    pub role: Role,
    /// The generalized speed equal to this coordinate's time derivative.
    pub speed: String,
    pub meaning: String,
}

/// What a frame rotation angle is.
#[derive(Debug, Clone, PartialEq)]
pub enum AngleSource {
    Coordinate(String),
    Parameter(String),
}

#[derive(Debug, Clone, PartialEq)]
pub struct Angle {
    pub source: AngleSource,
    pub negated: bool,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Frame {
    pub name: String,
    /// `None` only for the ground frame (index 0).
    pub parent: Option<usize>,
    pub axis: Axis,
    pub angle: Option<Angle>,
}

/// An expression in the parameters (and, where allowed, the forward speed), as written,
/// with the names it uses already checked.
#[derive(Debug, Clone, PartialEq)]
pub struct Expr {
    pub text: String,
    pub names: Vec<String>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Point {
    pub name: String,
    /// `None` for the root wheel's centre, where the velocity chain starts.
    pub from: Option<usize>,
    /// Frame the offset is fixed in.
    pub frame: usize,
    pub offset: [Expr; 3],
}

#[derive(Debug, Clone, PartialEq)]
pub struct Body {
    pub name: String,
    /// What the body is, in words.
    pub meaning: String,
    pub frame: usize,
    pub mass: String,
    pub mass_centre: usize,
    /// Inertia tensor about the mass centre in body-frame components; `None` entries are zero.
    pub inertia: [[Option<String>; 3]; 3],
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Contact {
    /// Rolling is built into the velocity of its centre; the velocity chain starts there.
    Root,
    /// Its contact with the ground gives one holonomic and the no-slip constraints.
    Constrained,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Wheel {
    pub name: String,
    /// What the wheel is, in words.
    pub meaning: String,
    pub carrier: usize,
    pub spin_axis: Axis,
    /// Index into [`Model::coordinates`] of the wheel's rotation angle.
    pub angle: usize,
    pub centre: usize,
    pub radius: String,
    pub mass: String,
    pub axial_inertia: String,
    pub diametral_inertia: String,
    pub contact: Contact,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Input {
    pub name: String,
    /// Index into [`Model::coordinates`].
    pub coordinate: usize,
    pub unit: String,
    pub meaning: String,
}

#[derive(Debug, Clone, PartialEq)]
pub struct JointSpring {
    pub coordinate: usize,
    pub stiffness: String,
    pub damping: String,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Linearisation {
    /// Indices into [`Model::coordinates`] of the canonical coordinates q.
    pub coordinates: Vec<usize>,
    pub forward_speed: String,
    /// (speed name, value) for the independent speeds that are non-zero in the steady motion.
    pub equilibrium_speeds: Vec<(String, Expr)>,
}

/// A validated model specification.
#[derive(Debug, Clone, PartialEq)]
pub struct Model {
    pub name: String,
    pub description: String,
    /// The file it was read from.
    pub source: PathBuf,
    pub parameters: Vec<Parameter>,
    /// Axis of the ground frame pointing down; gravity acts along it.
    pub down: Axis,
    pub gravity: String,
    pub coordinates: Vec<Coordinate>,
    pub independent_speeds: Vec<String>,
    pub dependent_speeds: Vec<String>,
    /// Frame 0 is the ground; every frame comes after its parent.
    pub frames: Vec<Frame>,
    /// Every point comes after the point it is placed from.
    pub points: Vec<Point>,
    pub bodies: Vec<Body>,
    pub wheels: Vec<Wheel>,
    pub inputs: Vec<Input>,
    pub joint_springs: Vec<JointSpring>,
    pub linearisation: Linearisation,
    pub roles: Roles,
}

/// The coordinates with a meaning for the analyses, as indices into [`Model::coordinates`];
/// each is one of the canonical coordinates.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Roles {
    /// The lean (roll) of the body the root wheel is carried by.
    pub lean: Option<usize>,
    /// The steer angle.
    pub steer: Option<usize>,
}

impl Model {
    pub fn coordinate(&self, name: &str) -> Option<usize> {
        self.coordinates.iter().position(|c| c.name == name)
    }

    /// The coordinate whose rate is the speed `speed`.
    pub fn coordinate_of_speed(&self, speed: &str) -> Option<usize> {
        self.coordinates.iter().position(|c| c.speed == speed)
    }

    /// The chain of frames from the ground down to `frame` (ground first).
    pub fn frame_chain(&self, frame: usize) -> Vec<usize> {
        let mut chain = vec![frame];
        let mut f = frame;
        while let Some(p) = self.frames[f].parent {
            chain.push(p);
            f = p;
        }
        chain.reverse();
        chain
    }
}
