//! Benchmark parameters from raw measurements: BicycleParameters' `RawData/NAMEMeasured.txt`
//! (masses, lengths, angles and the periods of each part hung as a compound and a torsional
//! pendulum) through Moore's method, with first-order uncertainties.
//!
//! Every reading of the file is an independent input with its standard uncertainty (a
//! repeated measurement `dF = a+/-s, b+/-s` gives two, averaged). Each derived quantity
//! carries its gradient over the inputs (forward mode, on the stack, a block of inputs an
//! evaluation, in the private `first_order` module), so quantities computed from shared
//! measurements stay correlated, and the steer axis tilt solved from the
//! table-height geometry is a function of the measurements (implicit-function theorem).
//! BicycleParameters instead makes that tilt a new independent variable with the
//! uncertainty of its initial guess atan(c / (a + b)) (`bicycle.lambda_from_abc`): for the
//! bicycles measured that way (Balanceassistv1, Gyro, Rigid, Rigidcl) the uncertainties of
//! λ and of everything computed from it differ from BicycleParameters'.

mod first_order;
mod moore;
mod reader;

use std::path::Path;
use std::sync::OnceLock;

use first_order::{FirstOrder, LANES, standard_uncertainty};
use moore::{Derived, Plan, Quantities};
use reader::Readings;

use super::{BENCHMARK_PARAMETERS, ParamError, ParameterSet};

/// One independent measured quantity: a single reading of a raw file (a repeated-measurement
/// list `dF = a+/-s, b+/-s` gives inputs `dF[0]`, `dF[1]`), its value and standard
/// uncertainty (0 when exact).
#[derive(Debug, Clone, PartialEq)]
pub struct MeasuredInput {
    /// The key, with the reading's index in a list (`dF[1]`).
    pub name: String,
    /// The reading, in the file's unit (SI; angles in degrees).
    pub value: f64,
    /// Its standard uncertainty (0 when written without `+/-`).
    pub std: f64,
}

/// The raw measurements of one bicycle, checked to determine its benchmark parameters.
#[derive(Debug, Clone)]
pub struct Measurements {
    readings: Readings,
    plan: Plan,
    /// The readings with their names, built when first asked for: the estimate needs no names.
    inputs: OnceLock<Vec<MeasuredInput>>,
}

/// The benchmark parameters derived from raw measurements, with their first-order
/// uncertainties and sensitivities.
#[derive(Debug, Clone)]
pub struct Estimate {
    /// Values, each with its standard uncertainty set (`ParameterSet::set_uncertainty`).
    pub parameters: ParameterSet,
    /// ∂parameter/∂input for every benchmark parameter: (parameter name, one entry per input).
    pub sensitivities: Vec<(&'static str, Vec<f64>)>,
    /// Quantities of parts that are not bodies of the Whipple model (JSON `"extra"`).
    pub extra: Vec<(String, f64, f64)>, // name, value, std
}

impl Measurements {
    /// Reads the text of a `Measured.txt` file; `source` names it in messages and becomes the
    /// parameter set's source.
    pub fn parse(text: &str, source: &str) -> Result<Self, ParamError> {
        let readings = Readings::parse(text, source)?;
        let plan = Plan::new(&readings)?;
        // What the values cannot give (no steer axis, parallel hanging lines) is found here,
        // once, rather than in every later evaluation.
        moore::derive::<f64>(&plan, &Quantities::values(&readings, &readings.values))?;
        Ok(Self { readings, plan, inputs: OnceLock::new() })
    }

    /// Reads a `Measured.txt` file (at most 1 MiB).
    pub fn from_file(path: &Path) -> Result<Self, ParamError> {
        let text = crate::input_file::read_to_string(path)
            .map_err(|error| ParamError::Io { path: path.to_path_buf(), error })?;
        Self::parse(&text, &path.display().to_string())
    }

    /// The independent inputs, in a fixed order.
    pub fn inputs(&self) -> &[MeasuredInput] {
        self.inputs.get_or_init(|| {
            let Readings { values, stds, .. } = &self.readings;
            let names = self.readings.names().into_iter();
            names.zip(values).zip(stds).map(|((name, &value), &std)| MeasuredInput { name, value, std }).collect()
        })
    }

    /// The benchmark parameters at the measured values, with their first-order uncertainties.
    pub fn estimate(&self) -> Result<Estimate, ParamError> {
        let Readings { values, stds, .. } = &self.readings;
        let count = values.len();
        let mut benchmark = vec![vec![0.0; count]; BENCHMARK_PARAMETERS.len()];
        let mut extra: Vec<Vec<f64>> = Vec::new();
        let mut evaluated = None;
        // Derivatives only for the inputs the method reads, LANES of them an evaluation; every
        // evaluation gives the same values.
        let read_inputs: Vec<usize> = (0..count).filter(|&i| self.plan.ranks[i].is_some()).collect();
        for block in (0..read_inputs.len()).step_by(LANES) {
            let lanes = block..read_inputs.len().min(block + LANES);
            let quantities = Quantities::with_derivatives(&self.readings, &self.plan, lanes.clone());
            let derived: Derived<FirstOrder> = moore::derive(&self.plan, &quantities)?;
            extra.resize_with(derived.extra.len(), || vec![0.0; count]);
            let quantities = derived.benchmark.iter().chain(derived.extra.iter().map(|(_, quantity)| quantity));
            for (gradient, quantity) in benchmark.iter_mut().chain(extra.iter_mut()).zip(quantities) {
                for (&input, &derivative) in read_inputs[lanes.clone()].iter().zip(&quantity.gradient) {
                    gradient[input] = derivative;
                }
            }
            evaluated.get_or_insert(derived);
        }
        let derived = evaluated.expect("a file has readings");
        let std = |name: &str, value: f64, gradient: &[f64]| {
            let std = standard_uncertainty(gradient, stds);
            if std.is_finite() {
                Ok(std)
            } else {
                Err(ParamError::Measurements {
                    source: self.readings.source.clone(),
                    line: None,
                    message: format!(
                        "{name} = {value} has no finite first-order uncertainty: the measurements are at a singular configuration"
                    ),
                })
            }
        };
        let mut parameters = ParameterSet::new(&self.readings.source);
        parameters.reserve(BENCHMARK_PARAMETERS.len());
        let mut sensitivities = Vec::with_capacity(BENCHMARK_PARAMETERS.len());
        for ((name, quantity), gradient) in BENCHMARK_PARAMETERS.iter().zip(&derived.benchmark).zip(benchmark) {
            parameters.set_static(name, quantity.value);
            parameters.set_uncertainty_static(name, std(name, quantity.value, &gradient)?);
            sensitivities.push((*name, gradient));
        }
        let extra = derived
            .extra
            .iter()
            .zip(&extra)
            .map(|((name, quantity), gradient)| {
                Ok((name.to_string(), quantity.value, std(name, quantity.value, gradient)?))
            })
            .collect::<Result<_, ParamError>>()?;
        Ok(Estimate { parameters, sensitivities, extra })
    }

    /// The benchmark parameters at other input values (in `inputs()` order), without
    /// derivatives: what a Monte Carlo sample needs, fast.
    pub fn parameters_at(&self, values: &[f64]) -> Result<ParameterSet, ParamError> {
        if values.len() != self.readings.values.len() {
            return Err(ParamError::Measurements {
                source: self.readings.source.clone(),
                line: None,
                message: format!(
                    "{} input values given for the {} readings of the file",
                    values.len(),
                    self.readings.values.len()
                ),
            });
        }
        let derived = moore::derive::<f64>(&self.plan, &Quantities::values(&self.readings, values))?;
        let mut parameters = ParameterSet::new(&self.readings.source);
        parameters.reserve(BENCHMARK_PARAMETERS.len());
        for (name, value) in BENCHMARK_PARAMETERS.iter().zip(derived.benchmark) {
            parameters.set_static(name, value);
        }
        Ok(parameters)
    }
}

#[cfg(test)]
mod tests;
