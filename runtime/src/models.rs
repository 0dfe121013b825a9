//! The generated models, looked up by name, evaluated on parameter sets.

use std::fmt;

use nalgebra::DMatrix;

pub use generated::{Coordinate, Input, Model, Nonlinear, Parameter, Role};

use crate::{CanonicalForm, ParameterSet};

/// Name of the model used when none is given.
pub const DEFAULT_MODEL: &str = "whipple";

/// All generated models, in spec order.
pub fn all() -> &'static [Model] {
    generated::MODELS
}

/// The model called `name`.
pub fn find(name: &str) -> Result<&'static Model, ModelError> {
    all().iter().find(|m| m.name == name).ok_or_else(|| ModelError::UnknownModel {
        name: name.to_string(),
        known: all().iter().map(|m| m.name).collect(),
    })
}

/// The parameter values of `set` in the order the model's evaluators take them.
pub fn parameter_vector(model: &Model, set: &ParameterSet) -> Result<Vec<f64>, ModelError> {
    let missing: Vec<&str> = model.parameters.iter().map(|p| p.name).filter(|n| set.get(n).is_none()).collect();
    if !missing.is_empty() {
        return Err(ModelError::MissingParameters { model: model.name, source: set.source.clone(), missing });
    }
    Ok(model.parameters.iter().filter_map(|p| set.get(p.name)).collect())
}

/// The canonical matrices of `model` for the parameter set.
pub fn canonical_form(model: &Model, set: &ParameterSet) -> Result<CanonicalForm, ModelError> {
    let p = parameter_vector(model, set)?;
    let n = model.coordinates.len();
    let mut out = vec![0.0; 6 * n * n];
    (model.canonical_into)(&p, &mut out);
    let block = |k: usize| DMatrix::from_row_slice(n, n, &out[k * n * n..(k + 1) * n * n]);
    Ok(CanonicalForm {
        coordinates: model.coordinates.to_vec(),
        m: block(0),
        c0: block(1),
        c1: block(2),
        k0: block(3),
        k2: block(4),
        ks: block(5),
        g: set.get("g").unwrap_or(0.0),
    })
}

#[derive(Debug, Clone, PartialEq)]
pub enum ModelError {
    UnknownModel { name: String, known: Vec<&'static str> },
    MissingParameters { model: &'static str, source: String, missing: Vec<&'static str> },
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModelError::UnknownModel { name, known } => {
                write!(f, "unknown model `{name}`; the models are: {}", known.join(", "))
            }
            ModelError::MissingParameters { model, source, missing } => {
                write!(f, "{source}: the model `{model}` needs parameters that are missing: {}", missing.join(", "))
            }
        }
    }
}

impl std::error::Error for ModelError {}
