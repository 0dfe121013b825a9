//! The generated models, looked up by name, evaluated on parameter sets.

use std::fmt;

use nalgebra::DMatrix;

pub use generated::{
    Body, Coordinate, Inertia, Input, JointSpring, MissingParameter, Model, Nonlinear, Parameter, ParameterSource,
    Role, Roles, Wheel, WheelContact,
};

use crate::{CanonicalForm, ParameterSet};

/// Name of the model used when none is given: the one the embedded library's benchmark
/// parameter sets describe.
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
    let mut evaluator = CanonicalEvaluator::new(model);
    evaluator.evaluate(&p);
    Ok(evaluator.form)
}

/// The canonical form of one model evaluated again and again into the same buffers: for
/// many parameter vectors (a batch's rows) without allocating.
#[derive(Debug, Clone)]
pub struct CanonicalEvaluator {
    evaluate: fn(&[f64], &mut [f64]),
    gravity: usize,
    /// M, C0, C1, K0, K2, Ks row by row, as the generated evaluator writes them.
    flat: Vec<f64>,
    form: CanonicalForm,
}

impl CanonicalEvaluator {
    /// Buffers for `model`'s canonical form.
    pub fn new(model: &Model) -> Self {
        let n = model.coordinates.len();
        let zero = DMatrix::zeros(n, n);
        CanonicalEvaluator {
            evaluate: model.canonical_into,
            gravity: gravity_index(model),
            flat: vec![0.0; 6 * n * n],
            form: CanonicalForm {
                coordinates: model.coordinates.to_vec(),
                mode_coordinates: model.lean_index().into_iter().chain(model.steer_index()).collect(),
                m: zero.clone(),
                c0: zero.clone(),
                c1: zero.clone(),
                k0: zero.clone(),
                k2: zero.clone(),
                ks: zero,
                g: 0.0,
            },
        }
    }

    /// The canonical form for the parameter vector `p` (the model's order).
    pub fn evaluate(&mut self, p: &[f64]) -> &CanonicalForm {
        (self.evaluate)(p, &mut self.flat);
        let form = &mut self.form;
        let n = form.m.nrows();
        for (block, matrix) in
            [&mut form.m, &mut form.c0, &mut form.c1, &mut form.k0, &mut form.k2, &mut form.ks].into_iter().enumerate()
        {
            let rows = &self.flat[block * n * n..][..n * n];
            // Row by row into nalgebra's column-major storage.
            for (i, row) in rows.chunks_exact(n).enumerate() {
                for (j, &value) in row.iter().enumerate() {
                    matrix[(i, j)] = value;
                }
            }
        }
        form.g = p[self.gravity];
        &self.form
    }
}

/// The index in the parameter vector of the model's gravity parameter.
fn gravity_index(model: &Model) -> usize {
    model
        .parameters
        .iter()
        .position(|p| p.name == model.gravity)
        .expect("the generator declares the gravity parameter among the parameters")
}

impl ParameterSource for ParameterSet {
    fn parameter(&self, name: &str) -> Option<f64> {
        self.get(name)
    }
}

/// A model that is not generated, or a parameter set that lacks some of its parameters.
#[derive(Debug, Clone, PartialEq)]
pub enum ModelError {
    /// No generated model has this name.
    UnknownModel {
        /// The name asked for.
        name: String,
        /// The generated models.
        known: Vec<&'static str>,
    },
    /// The parameter set lacks parameters the model needs.
    MissingParameters {
        /// The model.
        model: &'static str,
        /// Where the set came from.
        source: String,
        /// What it lacks.
        missing: Vec<&'static str>,
    },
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::library;

    #[test]
    fn the_typed_parameters_are_the_slice_api_by_name() {
        let set = library::benchmark();
        let typed = generated::whipple::Parameters::from_set(&set).unwrap();
        let model = find("whipple").unwrap();
        assert_eq!(typed.to_array().to_vec(), parameter_vector(model, &set).unwrap());
        assert_eq!((typed.w, typed.lam, typed.mB), (1.02, 0.3141592653589793, 85.0));
        assert_eq!(generated::whipple::Parameters::from_array(&typed.to_array()), typed);
        let form = canonical_form(model, &set).unwrap();
        let canonical = typed.canonical();
        for (i, j) in [(0, 0), (0, 1), (1, 0), (1, 1)] {
            assert_eq!((canonical.m[i][j], canonical.k0[i][j]), (form.m[(i, j)], form.k0[(i, j)]));
        }
        let mut partial = set.clone();
        partial.remove("IHxz");
        let missing = generated::whipple::Parameters::from_set(&partial).unwrap_err();
        assert_eq!(missing.to_string(), "the model `whipple` needs the parameter `IHxz`, which is missing");
    }
}
