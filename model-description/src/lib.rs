//! The vocabulary a generated model describes itself with.
//!
//! `bikedyn-codegen` emits, per model, a [`Model`]: what the spec declares (parameters with
//! their units and bounds, bodies, wheels, joint springs, inputs, coordinates and the roles
//! the analyses need) and the evaluators derived from it. These types are written by hand and
//! shared by every generated model, so changing them never needs the generator; the runtime
//! takes every piece of model meaning from them and names no quantity of a particular model.

#![warn(missing_docs)]

use std::collections::{BTreeMap, HashMap};
use std::fmt;

mod scalar;

pub use scalar::{Dual, Scalar};

/// A model parameter as declared in its spec.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Parameter {
    /// The name, as in parameter files.
    pub name: &'static str,
    /// SI unit, e.g. `kg m^2`.
    pub unit: &'static str,
    /// What it is, in words.
    pub meaning: &'static str,
    /// Exclusive lower bound of the physically possible values, where the spec declares one
    /// beyond what the parameter's role (a mass, a radius, gravity, a spring) requires.
    pub above: Option<f64>,
    /// Exclusive upper bound of the physically possible values, where the spec declares one.
    pub below: Option<f64>,
    /// The closed range `(lo, hi)` of plausible values, where the spec declares one: a value
    /// outside it is possible but suspect (a slip of unit or sign), and analysed with a warning.
    pub plausible: Option<(f64, f64)>,
}

/// How a coordinate is determined.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    /// Free: part of the state.
    Independent,
    /// Fixed by the holonomic contact constraints.
    Dependent,
    /// Absent from the equations of motion (position, heading, wheel angles).
    Ignorable,
}

/// A coordinate as declared in its spec.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Coordinate {
    /// The name, e.g. as a column of a simulation.
    pub name: &'static str,
    /// What it is, in words, with its unit.
    pub meaning: &'static str,
    /// How it is determined.
    pub role: Role,
    /// Index of its rate among the speeds: `q̇ = u[speed]`.
    pub speed: usize,
    /// A wheel's rotation relative to its carrier.
    pub wheel: bool,
}

/// An input (a generalized force on one coordinate).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Input {
    /// The name, e.g. `--input NAME=VALUE`.
    pub name: &'static str,
    /// SI unit.
    pub unit: &'static str,
    /// What it is, in words.
    pub meaning: &'static str,
    /// The coordinate it acts on.
    pub coordinate: &'static str,
}

/// The parameters of a rigid body's inertia tensor about its mass centre in body axes;
/// `None` products are zero.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Inertia {
    /// Moment about x.
    pub xx: &'static str,
    /// Moment about y.
    pub yy: &'static str,
    /// Moment about z.
    pub zz: &'static str,
    /// Product xy.
    pub xy: Option<&'static str>,
    /// Product xz.
    pub xz: Option<&'static str>,
    /// Product yz.
    pub yz: Option<&'static str>,
}

impl Inertia {
    /// The parameter name of entry (i, j) of the symmetric tensor, `None` for a zero product.
    pub fn entry(&self, i: usize, j: usize) -> Option<&'static str> {
        match (i.min(j), i.max(j)) {
            (0, 0) => Some(self.xx),
            (1, 1) => Some(self.yy),
            (2, 2) => Some(self.zz),
            (0, 1) => self.xy,
            (0, 2) => self.xz,
            (1, 2) => self.yz,
            _ => None,
        }
    }
}

/// A rigid body as declared in its spec.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Body {
    /// The name in the spec.
    pub name: &'static str,
    /// What it is, in words, for messages.
    pub meaning: &'static str,
    /// The mass parameter.
    pub mass: &'static str,
    /// The point that is its mass centre.
    pub mass_centre: &'static str,
    /// The parameters the mass centre's offset from its reference point is written in.
    pub mass_centre_parameters: &'static [&'static str],
    /// Its inertia tensor about the mass centre.
    pub inertia: Inertia,
}

/// How a wheel touches the ground.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WheelContact {
    /// Its rolling is built into its centre's velocity; the velocity chain starts there.
    Root,
    /// Its contact gives one holonomic and three velocity constraints.
    Constrained,
}

/// An axisymmetric rolling wheel as declared in its spec: its inertia tensor is
/// diag(diametral, axial, diametral) in axes whose y is the axle.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Wheel {
    /// The name in the spec.
    pub name: &'static str,
    /// What it is, in words, for messages.
    pub meaning: &'static str,
    /// The radius parameter.
    pub radius: &'static str,
    /// The mass parameter.
    pub mass: &'static str,
    /// The moment of inertia about the axle.
    pub axial_inertia: &'static str,
    /// The moment of inertia about a diameter.
    pub diametral_inertia: &'static str,
    /// How it touches the ground.
    pub contact: WheelContact,
}

/// A torsional spring and damper, −k q − c q̇, on a coordinate.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct JointSpring {
    /// The coordinate it acts on.
    pub coordinate: &'static str,
    /// The stiffness parameter (N m/rad).
    pub stiffness: &'static str,
    /// The damping parameter (N m s/rad).
    pub damping: &'static str,
}

/// The canonical coordinates the analyses give a meaning, as the spec's `[roles]` declares
/// them: fall limits, mode names and plots use them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Roles {
    /// The lean (roll) of the body the root wheel is carried by.
    pub lean: Option<&'static str>,
    /// The steer angle.
    pub steer: Option<&'static str>,
}

/// The canonical form M q̈ + (v C1 + C0) q̇ + (g K0 + v² K2 + Ks) q = T of a model
/// with N canonical coordinates, in numbers of type S (f64, or [`Dual`] for parameter
/// derivatives).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Canonical<const N: usize, S = f64> {
    /// Mass matrix.
    pub m: [[S; N]; N],
    /// Speed-independent damping (joint dampers).
    pub c0: [[S; N]; N],
    /// Damping proportional to the forward speed.
    pub c1: [[S; N]; N],
    /// Stiffness proportional to gravity.
    pub k0: [[S; N]; N],
    /// Stiffness proportional to the forward speed squared.
    pub k2: [[S; N]; N],
    /// Speed-independent stiffness (joint springs).
    pub ks: [[S; N]; N],
}

impl<const N: usize, S: Copy> Canonical<N, S> {
    /// Writes M, C0, C1, K0, K2, Ks, each row-major, into the first 6·N² entries of `out`.
    pub fn write_row_major(&self, out: &mut [S]) {
        let blocks = [&self.m, &self.c0, &self.c1, &self.k0, &self.k2, &self.ks];
        for (slots, block) in out.chunks_exact_mut(N * N).zip(blocks) {
            slots.copy_from_slice(block.as_flattened());
        }
    }
}

/// The unconstrained equations M u̇ = f for all U speeds, the rate A u̇ + b = 0 of the
/// C velocity constraints, and the root wheel's contact velocity in ground axes, in numbers
/// of type S (f64, or [`Dual`] for derivatives).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dynamics<const U: usize, const C: usize, S = f64> {
    /// M.
    pub mass_matrix: [[S; U]; U],
    /// f.
    pub forcing: [S; U],
    /// b.
    pub constraint_bias: [S; C],
    /// The root wheel's contact velocity in ground axes (m/s).
    pub contact_velocity: [S; 3],
}

impl<const U: usize, const C: usize, S: Copy> Dynamics<U, C, S> {
    /// Writes M (row-major), f, b and the contact velocity into the first U² + U + C + 3 entries of `out`.
    pub fn write_into(&self, out: &mut [S]) {
        // Part by part: a chained iterator checks at every value which part it is in.
        let (mass_matrix, rest) = out.split_at_mut(U * U);
        let (forcing, rest) = rest.split_at_mut(U);
        let (constraint_bias, rest) = rest.split_at_mut(C);
        mass_matrix.copy_from_slice(self.mass_matrix.as_flattened());
        forcing.copy_from_slice(&self.forcing);
        constraint_bias.copy_from_slice(&self.constraint_bias);
        rest[..3].copy_from_slice(&self.contact_velocity);
    }
}

/// A one-pass evaluator's callback on arrays from [`Nonlinear::motion_into`]'s on slices: A(q)
/// row-major in, the D dependent speeds out, `None` where `solve` returns false.
pub fn fixed_size_speeds<const C: usize, const U: usize, const D: usize>(
    solve: &mut dyn FnMut(&[f64], &mut [f64]) -> bool,
) -> impl FnOnce(&[[f64; U]; C]) -> Option<[f64; D]> + '_ {
    move |a| {
        let mut speeds = [0.0; D];
        solve(a.as_flattened(), &mut speeds).then_some(speeds)
    }
}

/// The H constrained wheels' contact heights (zero in contact) and their Jacobian in the Q coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Contact<const H: usize, const Q: usize> {
    /// The heights (m).
    pub residual: [f64; H],
    /// Their derivatives in the coordinates.
    pub jacobian: [[f64; Q]; H],
}

impl<const H: usize, const Q: usize> Contact<H, Q> {
    /// Writes the residual and the Jacobian (row-major) into the first H + H·Q entries of `out`.
    pub fn write_into(&self, out: &mut [f64]) {
        let (residual, jacobian) = out.split_at_mut(H);
        residual.copy_from_slice(&self.residual);
        jacobian[..H * Q].copy_from_slice(self.jacobian.as_flattened());
    }
}

/// A model's nonlinear evaluators on slices: `p` parameters, `q` coordinates, `u` speeds
/// and `inputs`, each in declaration order.
#[derive(Debug, Clone, Copy)]
#[allow(clippy::type_complexity)]
pub struct Nonlinear {
    /// Every coordinate, in the order `q` takes them.
    pub coordinates: &'static [Coordinate],
    /// Independent speeds first, then the dependent ones.
    pub speeds: &'static [&'static str],
    /// How many of `speeds` are independent.
    pub independent_speeds: usize,
    /// The inputs, in the order `inputs` takes them.
    pub inputs: &'static [Input],
    /// Number of velocity constraints (rows of A).
    pub constraints: usize,
    /// Number of holonomic contact constraints.
    pub holonomic: usize,
    /// Writes A (constraints × speeds, row-major).
    pub velocity_constraints_into: fn(p: &[f64], q: &[f64], out: &mut [f64]),
    /// Writes M, f, b and the contact velocity as [`Dynamics::write_into`].
    pub dynamics_into: fn(p: &[f64], q: &[f64], u: &[f64], inputs: &[f64], out: &mut [f64]),
    /// [`Nonlinear::velocity_constraints_into`] on dual numbers: values and derivatives.
    pub velocity_constraints_dual_into: fn(p: &[Dual], q: &[Dual], out: &mut [Dual]),
    /// [`Nonlinear::dynamics_into`] on dual numbers: values and derivatives.
    pub dynamics_dual_into: fn(p: &[Dual], q: &[Dual], u: &[Dual], inputs: &[Dual], out: &mut [Dual]),
    /// The velocity constraints and the dynamics in one pass: A(q) (row-major) goes to
    /// `dependent_speeds`, which writes the dependent speeds for the independent ones (and
    /// returns false when it has none, which ends the evaluation with false); then M, f, b and
    /// the contact velocity at all the speeds go to `out` as [`Dynamics::write_into`].
    pub motion_into: fn(
        p: &[f64],
        q: &[f64],
        independent_speeds: &[f64],
        inputs: &[f64],
        dependent_speeds: &mut dyn FnMut(&[f64], &mut [f64]) -> bool,
        out: &mut [f64],
    ) -> bool,
    /// The kinetic energy ½ uᵀ M u (J) in one pass with the velocity constraints: A(q)
    /// (row-major) goes to `dependent_speeds` as in [`Nonlinear::motion_into`]; `None` when it
    /// gives no dependent speeds.
    pub kinetic_energy: fn(
        p: &[f64],
        q: &[f64],
        independent_speeds: &[f64],
        dependent_speeds: &mut dyn FnMut(&[f64], &mut [f64]) -> bool,
    ) -> Option<f64>,
    /// Writes the contact heights (m, zero in contact).
    pub contact_heights_into: fn(p: &[f64], q: &[f64], out: &mut [f64]),
    /// Writes the contact heights and their Jacobian as [`Contact::write_into`].
    pub contact_into: fn(p: &[f64], q: &[f64], out: &mut [f64]),
    /// The potential energy of gravity and the joint springs (J).
    pub potential_energy: fn(p: &[f64], q: &[f64]) -> f64,
    /// Writes the independent speeds of the steady motion at a forward speed.
    pub steady_speeds_into: fn(p: &[f64], v: f64, out: &mut [f64]),
    /// Writes the positions (m) of every body's mass centre, then every wheel's centre, in
    /// [`Model::bodies`] and [`Model::wheels`] order, 3 values each: relative to the root
    /// wheel's contact point, in heading axes (the ground's axes turned by the heading).
    pub positions_into: fn(p: &[f64], q: &[f64], out: &mut [f64]),
    /// The heading axis pointing down into the ground (0, 1, 2 for x, y, z): a point is above
    /// the ground where this component of its position is negative.
    pub down: usize,
}

/// A generated model: what its spec declares, and its evaluators.
#[derive(Debug, Clone, Copy)]
pub struct Model {
    /// The name (`--model NAME`).
    pub name: &'static str,
    /// What it models, in words.
    pub description: &'static str,
    /// Every parameter, in the order the evaluators take them (`p`).
    pub parameters: &'static [Parameter],
    /// The parameter holding the gravitational acceleration.
    pub gravity: &'static str,
    /// The rigid bodies other than the wheels.
    pub bodies: &'static [Body],
    /// The rolling wheels.
    pub wheels: &'static [Wheel],
    /// The torsional springs and dampers on joints.
    pub joint_springs: &'static [JointSpring],
    /// The canonical coordinates the analyses give a meaning.
    pub roles: Roles,
    /// The canonical coordinates, in matrix order.
    pub coordinates: &'static [&'static str],
    /// Writes M, C0, C1, K0, K2, Ks (each n×n, row-major) into `out` (6·n² values),
    /// from `p` in `parameters` order.
    pub canonical_into: fn(p: &[f64], out: &mut [f64]),
    /// [`Model::canonical_into`] on dual numbers: the matrices and their derivatives along
    /// the direction the parameters are seeded with.
    pub canonical_dual_into: fn(p: &[Dual], out: &mut [Dual]),
    /// The nonlinear equations of motion.
    pub nonlinear: Nonlinear,
}

impl Model {
    /// The parameter called `name`.
    pub fn parameter(&self, name: &str) -> Option<&'static Parameter> {
        self.parameters.iter().find(|p| p.name == name)
    }

    /// The index among the canonical coordinates of the one called `name`.
    pub fn canonical_index(&self, name: &str) -> Option<usize> {
        self.coordinates.iter().position(|c| *c == name)
    }

    /// The canonical index of the lean coordinate, when the spec declares one.
    pub fn lean_index(&self) -> Option<usize> {
        self.roles.lean.and_then(|name| self.canonical_index(name))
    }

    /// The canonical index of the steer coordinate, when the spec declares one.
    pub fn steer_index(&self) -> Option<usize> {
        self.roles.steer.and_then(|name| self.canonical_index(name))
    }

    /// The coordinate called `name`.
    pub fn coordinate(&self, name: &str) -> Option<&'static Coordinate> {
        self.nonlinear.coordinates.iter().find(|c| c.name == name)
    }

    /// The name of the rate of the coordinate called `name` (the speed equal to its derivative).
    pub fn rate_of(&self, name: &str) -> Option<&'static str> {
        self.coordinate(name).map(|c| self.nonlinear.speeds[c.speed])
    }

    /// The inputs acting on the coordinate called `name`.
    pub fn inputs_on<'a>(&self, name: &'a str) -> impl Iterator<Item = &'static Input> + 'a {
        self.nonlinear.inputs.iter().filter(move |i| i.coordinate == name)
    }
}

/// Where a typed parameter struct takes its values from, by parameter name.
pub trait ParameterSource {
    /// The value of the parameter called `name`, if the source has one.
    fn parameter(&self, name: &str) -> Option<f64>;
}

impl ParameterSource for BTreeMap<String, f64> {
    fn parameter(&self, name: &str) -> Option<f64> {
        self.get(name).copied()
    }
}

impl ParameterSource for HashMap<String, f64> {
    fn parameter(&self, name: &str) -> Option<f64> {
        self.get(name).copied()
    }
}

/// A parameter a source does not give.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MissingParameter {
    /// The model.
    pub model: &'static str,
    /// The parameter.
    pub name: &'static str,
}

impl fmt::Display for MissingParameter {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "the model `{}` needs the parameter `{}`, which is missing", self.model, self.name)
    }
}

impl std::error::Error for MissingParameter {}
