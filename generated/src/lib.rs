//! Evaluators generated from the model specifications in `model-spec/models/`. Do not edit by hand.
//!
//! Regenerate with `cargo run -p bikedyn-codegen --release`.
//!
//! spec-sha256: 33e361e15f34609074276c777f285becafd1952ed3782898eb88fe575f3b9e26
/// A model parameter as declared in its spec.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Parameter {
    pub name: &'static str,
    pub unit: &'static str,
    pub meaning: &'static str,
}
/// The canonical form M q̈ + (v C1 + C0) q̇ + (g K0 + v² K2 + Ks) q = T of a model
/// with N canonical coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Canonical<const N: usize> {
    pub m: [[f64; N]; N],
    pub c0: [[f64; N]; N],
    pub c1: [[f64; N]; N],
    pub k0: [[f64; N]; N],
    pub k2: [[f64; N]; N],
    pub ks: [[f64; N]; N],
}
impl<const N: usize> Canonical<N> {
    /// Writes M, C0, C1, K0, K2, Ks, each row-major, into the first 6·N² entries of `out`.
    pub fn write_row_major(&self, out: &mut [f64]) {
        let blocks = [&self.m, &self.c0, &self.c1, &self.k0, &self.k2, &self.ks];
        for (slot, value) in out.iter_mut().zip(blocks.into_iter().flatten().flatten()) {
            *slot = *value;
        }
    }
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
    pub name: &'static str,
    pub meaning: &'static str,
    pub role: Role,
    /// Index of its rate among the speeds: q̇ = u[speed].
    pub speed: usize,
    /// A wheel's rotation relative to its carrier.
    pub wheel: bool,
}
/// An input (a generalized force on one coordinate).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Input {
    pub name: &'static str,
    pub unit: &'static str,
    pub meaning: &'static str,
    pub coordinate: &'static str,
}
/// The unconstrained equations M u̇ = f for all U speeds, the rate A u̇ + b = 0 of the
/// C velocity constraints, and the root wheel's contact velocity in ground axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dynamics<const U: usize, const C: usize> {
    pub mass_matrix: [[f64; U]; U],
    pub forcing: [f64; U],
    pub constraint_bias: [f64; C],
    pub contact_velocity: [f64; 3],
}
impl<const U: usize, const C: usize> Dynamics<U, C> {
    /// Writes M (row-major), f, b and the contact velocity into the first U² + U + C + 3 entries of `out`.
    pub fn write_into(&self, out: &mut [f64]) {
        let values = self
            .mass_matrix
            .iter()
            .flatten()
            .chain(&self.forcing)
            .chain(&self.constraint_bias)
            .chain(&self.contact_velocity);
        for (slot, value) in out.iter_mut().zip(values) {
            *slot = *value;
        }
    }
}
/// The H constrained wheels' contact heights (zero in contact) and their Jacobian in the Q coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Contact<const H: usize, const Q: usize> {
    pub residual: [f64; H],
    pub jacobian: [[f64; Q]; H],
}
impl<const H: usize, const Q: usize> Contact<H, Q> {
    /// Writes the residual and the Jacobian (row-major) into the first H + H·Q entries of `out`.
    pub fn write_into(&self, out: &mut [f64]) {
        for (slot, value) in out
            .iter_mut()
            .zip(self.residual.iter().chain(self.jacobian.iter().flatten()))
        {
            *slot = *value;
        }
    }
}
/// A model's nonlinear evaluators on slices: `p` parameters, `q` coordinates, `u` speeds
/// and `inputs`, each in declaration order.
#[derive(Debug, Clone, Copy)]
#[allow(clippy::type_complexity)]
pub struct Nonlinear {
    pub coordinates: &'static [Coordinate],
    /// Independent speeds first, then the dependent ones.
    pub speeds: &'static [&'static str],
    pub independent_speeds: usize,
    pub inputs: &'static [Input],
    /// Number of velocity constraints (rows of A).
    pub constraints: usize,
    /// Number of holonomic contact constraints.
    pub holonomic: usize,
    /// Writes A (constraints × speeds, row-major).
    pub velocity_constraints_into: fn(p: &[f64], q: &[f64], out: &mut [f64]),
    /// Writes M, f, b and the contact velocity as [`Dynamics::write_into`].
    pub dynamics_into: fn(
        p: &[f64],
        q: &[f64],
        u: &[f64],
        inputs: &[f64],
        out: &mut [f64],
    ),
    /// Writes the contact heights and their Jacobian as [`Contact::write_into`].
    pub contact_into: fn(p: &[f64], q: &[f64], out: &mut [f64]),
    pub potential_energy: fn(p: &[f64], q: &[f64]) -> f64,
    /// Writes the independent speeds of the steady motion at a forward speed.
    pub steady_speeds_into: fn(p: &[f64], v: f64, out: &mut [f64]),
}
/// A generated model.
#[derive(Debug, Clone, Copy)]
pub struct Model {
    pub name: &'static str,
    pub description: &'static str,
    pub parameters: &'static [Parameter],
    /// The canonical coordinates, in matrix order.
    pub coordinates: &'static [&'static str],
    /// Writes M, C0, C1, K0, K2, Ks (each n×n, row-major) into `out` (6·n² values),
    /// from `p` in `parameters` order.
    pub canonical_into: fn(p: &[f64], out: &mut [f64]),
    pub nonlinear: Nonlinear,
}
pub mod rider_lean;
pub mod whipple;
/// Every generated model, in spec-file order.
pub static MODELS: &[Model] = &[rider_lean::MODEL, whipple::MODEL];
