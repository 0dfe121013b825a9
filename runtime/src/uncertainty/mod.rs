//! The uncertainty of the weave and capsize speeds.
//!
//! Measured parameters carry standard uncertainties, from independent inputs (a parameter
//! file's `±` values, or raw measurements of which the parameters are functions). Two ways
//! take them to the critical speeds:
//!
//! - first order ([`Design::critical_speed_uncertainty`](crate::Design::critical_speed_uncertainty)):
//!   the exact gradient of each speed in the parameters ([`sensitivity`], the
//!   implicit-function theorem on the conditions the speeds are roots of) against the
//!   parameters' covariance ([`Covariance`], J diag(σ²) Jᵀ), with each input's share of the
//!   variance;
//! - Monte Carlo ([`Design::monte_carlo`](crate::Design::monte_carlo), [`monte_carlo`]):
//!   the inputs sampled, the parameters and the critical speeds recomputed for each sample.

pub mod inputs;
pub mod monte_carlo;
pub mod sensitivity;

use std::fmt;

use serde::Serialize;

use crate::analysis::AnalysisError;
use crate::models::ModelError;

pub use inputs::{Covariance, UncertainInputs};
pub use monte_carlo::{MAX_SAMPLES, MonteCarlo, MonteCarloSummary, SampleStatistics};
pub use sensitivity::{CriticalSpeedSensitivities, SpeedSensitivity};

/// A critical speed with its first-order standard uncertainty.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SpeedUncertainty {
    /// The speed (m/s).
    pub speed: f64,
    /// Its standard uncertainty (m/s).
    pub std: f64,
    /// ∂speed/∂input for every input of the covariance, in its order (m/s per the input's
    /// unit).
    pub gradient: Vec<f64>,
    /// Each input's share of the variance, largest first; inputs that contribute nothing are
    /// left out (all of them when the variance is 0).
    pub contributors: Vec<(String, f64)>,
}

/// The first-order uncertainty of the weave and capsize speeds.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CriticalSpeedUncertainty {
    /// Of the weave speed, when there is one.
    pub weave: Option<SpeedUncertainty>,
    /// Of the capsize speed, when the stable range ends at one.
    pub capsize: Option<SpeedUncertainty>,
}

/// The first-order uncertainty of the speeds whose gradients `sensitivities` holds, for
/// parameters with `covariance`.
pub fn propagate(
    sensitivities: &CriticalSpeedSensitivities,
    covariance: &Covariance,
    model: &'static str,
) -> Result<CriticalSpeedUncertainty, UncertaintyError> {
    let indices = covariance
        .parameters()
        .iter()
        .map(|name| {
            sensitivities
                .parameters
                .iter()
                .position(|p| p == name)
                .ok_or_else(|| UncertaintyError::UnknownParameter { name: name.clone(), model })
        })
        .collect::<Result<Vec<usize>, _>>()?;
    let of = |sensitivity: &SpeedSensitivity| {
        // dv/dx_k = Σ_i ∂v/∂p_i ∂p_i/∂x_k; each input's variance term (dv/dx_k σ_k)².
        let jacobian = covariance.jacobian();
        let gradient: Vec<f64> = (0..covariance.inputs().len())
            .map(|k| indices.iter().enumerate().map(|(i, &p)| sensitivity.gradient[p] * jacobian[(i, k)]).sum())
            .collect();
        let terms: Vec<f64> =
            gradient.iter().zip(covariance.input_std()).map(|(derivative, std)| (derivative * std).powi(2)).collect();
        let variance: f64 = terms.iter().sum();
        let mut contributors: Vec<(String, f64)> = covariance
            .inputs()
            .iter()
            .zip(&terms)
            .filter(|&(_, &term)| term > 0.0)
            .map(|(name, &term)| (name.clone(), term / variance))
            .collect();
        contributors.sort_by(|a, b| b.1.total_cmp(&a.1));
        SpeedUncertainty { speed: sensitivity.speed, std: variance.sqrt(), gradient, contributors }
    };
    Ok(CriticalSpeedUncertainty {
        weave: sensitivities.weave.as_ref().map(of),
        capsize: sensitivities.capsize.as_ref().map(of),
    })
}

/// Why the uncertainty of the critical speeds cannot be given.
#[derive(Debug)]
pub enum UncertaintyError {
    /// The parameter set carries no standard uncertainties.
    NoUncertainty {
        /// Where the set came from.
        source: String,
    },
    /// A standard uncertainty that is negative or not finite.
    BadStandardUncertainty {
        /// Where the set came from.
        source: String,
        /// The parameter or input.
        name: String,
        /// The value given.
        value: f64,
    },
    /// A covariance of a parameter the model does not have.
    UnknownParameter {
        /// The parameter.
        name: String,
        /// The model.
        model: &'static str,
    },
    /// Sensitivities with a number of derivatives other than the number of inputs.
    Shape {
        /// The parameter whose row is wrong.
        parameter: String,
        /// Its number of derivatives.
        derivatives: usize,
        /// The number of inputs.
        inputs: usize,
    },
    /// A critical speed at which its condition's speed derivative vanishes (a double root):
    /// it does not move smoothly with the parameters.
    NotSimpleRoot {
        /// `weave speed` or `capsize speed`.
        speed: &'static str,
        /// Its value (m/s).
        value: f64,
    },
    /// A Monte Carlo sample count outside 1 to [`MAX_SAMPLES`].
    SampleCount {
        /// The count asked for.
        requested: usize,
    },
    /// The critical speeds cannot be computed.
    Analysis(AnalysisError),
    /// The model cannot be evaluated on the parameter set.
    Model(ModelError),
}

impl fmt::Display for UncertaintyError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            UncertaintyError::NoUncertainty { source } => write!(
                f,
                "{source} carries no uncertainties: they come from a parameter file with \
                 `value+/-sigma` values (BicycleParameters text) or an [uncertainty] table (TOML)"
            ),
            UncertaintyError::BadStandardUncertainty { source, name, value } => write!(
                f,
                "{source}: the standard uncertainty of `{name}` is {value:e}; expected a finite, \
                 non-negative number"
            ),
            UncertaintyError::UnknownParameter { name, model } => {
                write!(f, "a covariance of `{name}`, which the model `{model}` has no parameter for")
            }
            UncertaintyError::Shape { parameter, derivatives, inputs } => write!(
                f,
                "the sensitivities of `{parameter}` have {derivatives} derivatives; expected one per \
                 input, {inputs}"
            ),
            UncertaintyError::NotSimpleRoot { speed, value } => write!(
                f,
                "the {speed} {value} m/s is a double root of its condition, so it does not move \
                 smoothly with the parameters and has no first-order uncertainty; use --monte-carlo"
            ),
            UncertaintyError::SampleCount { requested } => write!(
                f,
                "a Monte Carlo run of {requested} samples: expected 1 to {MAX_SAMPLES} samples \
                 (the cap keeps a run within seconds)"
            ),
            UncertaintyError::Analysis(e) => write!(f, "{e}"),
            UncertaintyError::Model(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for UncertaintyError {}

impl From<AnalysisError> for UncertaintyError {
    fn from(e: AnalysisError) -> Self {
        UncertaintyError::Analysis(e)
    }
}

impl From<ModelError> for UncertaintyError {
    fn from(e: ModelError) -> Self {
        UncertaintyError::Model(e)
    }
}
