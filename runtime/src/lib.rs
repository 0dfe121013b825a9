//! bikedyn: linear stability of the Whipple bicycle (and models built from the same
//! spec format) on evaluators generated from `model-spec/`.

#![warn(missing_docs)]

pub mod analysis;
pub mod canonical;
pub mod control;
pub mod design;
pub mod geometry;
pub mod input_file;
pub mod inverse_design;
pub mod models;
pub mod params;
pub mod simulation;
pub mod study;
pub mod uncertainty;
#[cfg(feature = "web")]
pub mod web;

/// The generated crate: per model its evaluators on arrays, its typed `Parameters` and its
/// description (see [`models`] for the registry).
pub use generated;

pub use canonical::CanonicalForm;
pub use design::{Design, DesignError};
pub use params::ParameterSet;
