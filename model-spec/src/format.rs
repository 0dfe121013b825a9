//! The on-disk format: what a model file may say, deserialised as written.
//!
//! Names that refer to other items are [`Spanned`] so that validation errors can name the
//! line they are on.

use std::collections::BTreeMap;

use serde::Deserialize;
use toml::Spanned;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct File {
    pub model: ModelSection,
    #[serde(default)]
    pub parameters: Vec<Parameter>,
    pub ground: Ground,
    #[serde(default)]
    pub coordinates: Vec<Coordinate>,
    pub speeds: Speeds,
    #[serde(default)]
    pub frames: Vec<Frame>,
    #[serde(default)]
    pub points: Vec<Point>,
    #[serde(default)]
    pub bodies: Vec<Body>,
    #[serde(default)]
    pub wheels: Vec<Wheel>,
    #[serde(default)]
    pub inputs: Vec<Input>,
    #[serde(default)]
    pub joint_springs: Vec<JointSpring>,
    pub linearisation: Linearisation,
    #[serde(default)]
    pub roles: Roles,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelSection {
    pub name: Spanned<String>,
    pub description: String,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Parameter {
    pub name: Spanned<String>,
    pub unit: String,
    pub meaning: String,
    /// Exclusive lower bound of the physically possible values, beyond what the parameter's
    /// role (a mass, a radius, gravity, a spring) already requires.
    pub above: Option<Spanned<f64>>,
    /// Exclusive upper bound of the physically possible values.
    pub below: Option<Spanned<f64>>,
    /// `[lo, hi]`: the closed range of plausible values; a value outside is analysed with a
    /// warning.
    pub plausible: Option<Spanned<Vec<f64>>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Ground {
    /// Name of the inertial frame.
    pub frame: Spanned<String>,
    /// Axis of the ground frame pointing down into the ground (the ground plane is normal to it).
    pub down: Spanned<String>,
    /// Parameter holding the gravitational acceleration, acting along `down`.
    pub gravity: Spanned<String>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Coordinate {
    pub name: Spanned<String>,
    /// `independent`, `dependent` (fixed by a holonomic constraint) or `ignorable`
    /// (appears only through its rate).
    pub role: Spanned<String>,
    /// Name of the generalized speed that is this coordinate's time derivative.
    pub speed: Spanned<String>,
    pub meaning: String,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Speeds {
    pub independent: Vec<Spanned<String>>,
    pub dependent: Vec<Spanned<String>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Frame {
    pub name: Spanned<String>,
    pub parent: Spanned<String>,
    /// Axis of the parent frame the rotation is about: `x`, `y` or `z`.
    pub axis: Spanned<String>,
    /// Rotation angle: a coordinate or a parameter, optionally negated (`-lam`).
    pub angle: Spanned<String>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Point {
    pub name: Spanned<String>,
    /// The point this one is placed from.
    pub from: Spanned<String>,
    /// Frame in which the offset is fixed.
    pub frame: Spanned<String>,
    /// Offset from `from` in `frame` components: three expressions in the parameters.
    pub offset: Spanned<[String; 3]>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Body {
    pub name: Spanned<String>,
    /// What the body is, in words, for messages; the name with spaces when absent.
    pub meaning: Option<String>,
    pub frame: Spanned<String>,
    pub mass: Spanned<String>,
    pub mass_centre: Spanned<String>,
    /// Inertia tensor about the mass centre in the body frame: keys xx, yy, zz, xy, xz, yz
    /// (missing products are zero), each a parameter name.
    pub inertia: Spanned<BTreeMap<String, String>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Wheel {
    pub name: Spanned<String>,
    /// What the wheel is, in words, for messages; the name with spaces when absent.
    pub meaning: Option<String>,
    /// Frame the wheel spins in (its axle is fixed in it).
    pub carrier: Spanned<String>,
    /// Axis of the carrier frame the wheel spins about.
    pub spin_axis: Spanned<String>,
    /// Coordinate giving the wheel's rotation relative to the carrier (ignorable).
    pub angle: Spanned<String>,
    pub centre: Spanned<String>,
    pub radius: Spanned<String>,
    pub mass: Spanned<String>,
    pub axial_inertia: Spanned<String>,
    pub diametral_inertia: Spanned<String>,
    /// `root`: the velocity chain starts at this wheel's centre, rolling built in;
    /// `constrained`: its contact gives a holonomic and the no-slip constraints.
    pub contact: Spanned<String>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Input {
    pub name: Spanned<String>,
    /// The coordinate the generalized force acts on (a joint torque acts on its joint angle).
    pub coordinate: Spanned<String>,
    pub unit: String,
    pub meaning: String,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointSpring {
    pub coordinate: Spanned<String>,
    /// Parameter: torsional stiffness.
    pub stiffness: Spanned<String>,
    /// Parameter: torsional damping.
    pub damping: Spanned<String>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Linearisation {
    /// The canonical coordinates q, in order.
    pub coordinates: Vec<Spanned<String>>,
    /// Symbol for the forward speed in `equilibrium_speeds`.
    pub forward_speed: Spanned<String>,
    /// Independent speeds that are non-zero in the steady motion, as expressions in the
    /// parameters and the forward speed; every coordinate is zero there.
    pub equilibrium_speeds: Spanned<BTreeMap<String, String>>,
}

/// Which coordinates the analyses treat as the lean of the body the root wheel carries and
/// as the steer: fall limits, mode names and plots. Each names a canonical coordinate.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Roles {
    pub lean: Option<Spanned<String>>,
    pub steer: Option<Spanned<String>>,
}
