//! The independent uncertain inputs of a design's parameters, and the covariance of the
//! parameters they give.

use nalgebra::DMatrix;

use crate::ParameterSet;
use crate::models::Model;
use crate::params::ParamError;
use crate::params::measured::{MeasuredInput, Measurements};

use super::UncertaintyError;

/// Independent, normally distributed inputs and how a design's parameters follow from them:
/// what both the first-order propagation (through [`UncertainInputs::covariance`]) and a
/// Monte Carlo run (through [`UncertainInputs::parameters_at`]) need.
#[derive(Debug, Clone)]
pub struct UncertainInputs {
    inputs: Vec<MeasuredInput>,
    nominal: ParameterSet,
    origin: Origin,
}

/// What the inputs are.
#[derive(Debug, Clone)]
enum Origin {
    /// Parameters themselves, independent.
    Parameters,
    /// Raw measurements, with the parameters' derivatives in them.
    Measurements { measurements: Box<Measurements>, sensitivities: Vec<(&'static str, Vec<f64>)> },
}

impl UncertainInputs {
    /// The parameters of `set` that carry a standard uncertainty (a file's `±`), as
    /// independent inputs, in `model`'s parameter order; the other parameters are exact.
    pub fn from_parameter_set(model: &Model, set: &ParameterSet) -> Result<Self, UncertaintyError> {
        let inputs: Vec<MeasuredInput> = model
            .parameters
            .iter()
            .filter_map(|p| {
                let (value, std) = (set.get(p.name)?, set.uncertainty(p.name)?);
                Some(MeasuredInput { name: p.name.to_string(), value, std })
            })
            .collect();
        if inputs.is_empty() {
            return Err(UncertaintyError::NoUncertainty { source: set.source.clone() });
        }
        if let Some(bad) = inputs.iter().find(|input| !(input.std.is_finite() && input.std >= 0.0)) {
            return Err(UncertaintyError::BadStandardUncertainty {
                source: set.source.clone(),
                name: bad.name.clone(),
                value: bad.std,
            });
        }
        Ok(Self { inputs, nominal: set.clone(), origin: Origin::Parameters })
    }

    /// The raw measurements of a bicycle as inputs: the parameters are Moore's estimate from
    /// them, correlated through the measurements they share.
    pub fn from_measurements(measurements: Measurements) -> Result<Self, ParamError> {
        let estimate = measurements.estimate()?;
        Ok(Self {
            inputs: measurements.inputs().to_vec(),
            nominal: estimate.parameters,
            origin: Origin::Measurements {
                measurements: Box::new(measurements),
                sensitivities: estimate.sensitivities,
            },
        })
    }

    /// The inputs, in a fixed order.
    pub fn inputs(&self) -> &[MeasuredInput] {
        &self.inputs
    }

    /// The parameter set at the inputs' values.
    pub fn nominal(&self) -> &ParameterSet {
        &self.nominal
    }

    /// The covariance of the parameters: diagonal for independent parameters, J diag(σ²) Jᵀ
    /// from raw measurements.
    pub fn covariance(&self) -> Covariance {
        let named_std = self.inputs.iter().map(|input| (input.name.clone(), input.std));
        match &self.origin {
            Origin::Parameters => Covariance::independent(named_std),
            Origin::Measurements { sensitivities, .. } => {
                Covariance::from_sensitivities(&named_std.collect::<Vec<_>>(), sensitivities)
                    .expect("the estimate gives one derivative per input")
            }
        }
    }

    /// The parameter set at other input values (in [`UncertainInputs::inputs`] order).
    pub fn parameters_at(&self, values: &[f64]) -> Result<ParameterSet, ParamError> {
        match &self.origin {
            Origin::Parameters => {
                let mut set = self.nominal.clone();
                for (input, &value) in self.inputs.iter().zip(values) {
                    set.set(input.name.as_str(), value);
                }
                Ok(set)
            }
            Origin::Measurements { measurements, .. } => measurements.parameters_at(values),
        }
    }
}

/// The covariance of parameters that are functions of independent inputs, to first order:
/// Σ = J diag(σ²) Jᵀ with J = ∂parameter/∂input. It keeps the factors rather than Σ, so
/// that a critical speed's variance splits into each input's share.
#[derive(Debug, Clone, PartialEq)]
pub struct Covariance {
    parameters: Vec<String>,
    inputs: Vec<String>,
    input_std: Vec<f64>,
    /// Parameters × inputs.
    jacobian: DMatrix<f64>,
}

impl Covariance {
    /// Independent parameters with these standard uncertainties.
    pub fn independent(uncertainties: impl IntoIterator<Item = (String, f64)>) -> Self {
        let (names, std): (Vec<String>, Vec<f64>) = uncertainties.into_iter().unzip();
        let jacobian = DMatrix::identity(names.len(), names.len());
        Covariance { parameters: names.clone(), inputs: names, input_std: std, jacobian }
    }

    /// Parameters that are functions of the independent `inputs` (name and standard
    /// uncertainty), with `sensitivities` ∂parameter/∂input: (parameter, one entry per input).
    pub fn from_sensitivities(
        inputs: &[(String, f64)],
        sensitivities: &[(&str, Vec<f64>)],
    ) -> Result<Self, UncertaintyError> {
        if let Some((name, row)) = sensitivities.iter().find(|(_, row)| row.len() != inputs.len()) {
            return Err(UncertaintyError::Shape {
                parameter: name.to_string(),
                derivatives: row.len(),
                inputs: inputs.len(),
            });
        }
        let jacobian = DMatrix::from_fn(sensitivities.len(), inputs.len(), |i, k| sensitivities[i].1[k]);
        Ok(Covariance {
            parameters: sensitivities.iter().map(|(name, _)| name.to_string()).collect(),
            inputs: inputs.iter().map(|(name, _)| name.clone()).collect(),
            input_std: inputs.iter().map(|&(_, std)| std).collect(),
            jacobian,
        })
    }

    /// The parameters, the rows and columns of [`Covariance::matrix`].
    pub fn parameters(&self) -> &[String] {
        &self.parameters
    }

    /// The independent inputs.
    pub fn inputs(&self) -> &[String] {
        &self.inputs
    }

    /// The inputs' standard uncertainties.
    pub fn input_std(&self) -> &[f64] {
        &self.input_std
    }

    /// ∂parameter/∂input (parameters × inputs).
    pub fn jacobian(&self) -> &DMatrix<f64> {
        &self.jacobian
    }

    /// The symmetric covariance matrix J diag(σ²) Jᵀ of the parameters.
    pub fn matrix(&self) -> DMatrix<f64> {
        let mut scaled = self.jacobian.clone();
        for (mut column, &std) in scaled.column_iter_mut().zip(&self.input_std) {
            column *= std;
        }
        &scaled * scaled.transpose()
    }
}
