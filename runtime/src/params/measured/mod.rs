//! Benchmark parameters from raw measurements: BicycleParameters' `RawData/NAMEMeasured.txt`
//! (masses, lengths, angles and the periods of each part hung as a compound and a torsional
//! pendulum) through Moore's method, with first-order uncertainties.
//!
//! Every reading of the file is an independent input with its standard uncertainty (a
//! repeated measurement `dF = a+/-s, b+/-s` gives two, averaged). Each derived quantity
//! carries its gradient over all inputs (forward mode, in the private `first_order` module), so quantities computed from
//! shared measurements stay correlated, and the steer axis tilt solved from the
//! table-height geometry is a function of the measurements (implicit-function theorem).
//! BicycleParameters instead makes that tilt a new independent variable with the
//! uncertainty of its initial guess atan(c / (a + b)) (`bicycle.lambda_from_abc`): for the
//! bicycles measured that way (Balanceassistv1, Gyro, Rigid, Rigidcl) the uncertainties of
//! λ and of everything computed from it differ from BicycleParameters'.

mod first_order;
mod moore;
mod reader;

use std::path::Path;

use first_order::FirstOrder;
use moore::{Plan, Quantities};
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
}

/// The benchmark parameters derived from raw measurements, with their first-order
/// uncertainties and sensitivities.
#[derive(Debug, Clone)]
pub struct Estimate {
    /// Values, each with its standard uncertainty set (`ParameterSet::set_uncertainty`).
    pub parameters: ParameterSet,
    /// ∂parameter/∂input for every benchmark parameter: (parameter name, one entry per input).
    pub sensitivities: Vec<(String, Vec<f64>)>,
    /// Quantities of parts that are not bodies of the Whipple model (JSON `"extra"`).
    pub extra: Vec<(String, f64, f64)>, // name, value, std
}

impl Measurements {
    /// Reads the text of a `Measured.txt` file; `source` names it in messages and becomes the
    /// parameter set's source.
    pub fn parse(text: &str, source: &str) -> Result<Self, ParamError> {
        let readings = Readings::parse(text, source)?;
        let plan = Plan::new(&readings)?;
        let measurements = Self { readings, plan };
        // What the values cannot give (no steer axis, parallel hanging lines) is found here,
        // once, rather than in every later evaluation.
        let values = measurements.values();
        moore::derive(&measurements.plan, &Quantities { readings: &measurements.readings, inputs: &values })?;
        Ok(measurements)
    }

    /// Reads a `Measured.txt` file (at most 1 MiB).
    pub fn from_file(path: &Path) -> Result<Self, ParamError> {
        let text = crate::input_file::read_to_string(path)
            .map_err(|error| ParamError::Io { path: path.to_path_buf(), error })?;
        Self::parse(&text, &path.display().to_string())
    }

    /// The independent inputs, in a fixed order.
    pub fn inputs(&self) -> &[MeasuredInput] {
        &self.readings.inputs
    }

    /// The benchmark parameters at the measured values, with their first-order uncertainties.
    pub fn estimate(&self) -> Result<Estimate, ParamError> {
        let count = self.readings.inputs.len();
        let seeds: Vec<FirstOrder> = self
            .readings
            .inputs
            .iter()
            .enumerate()
            .map(|(i, input)| FirstOrder::input(input.value, i, count))
            .collect();
        let derived = moore::derive(&self.plan, &Quantities { readings: &self.readings, inputs: &seeds })?;
        let stds: Vec<f64> = self.readings.inputs.iter().map(|input| input.std).collect();
        let mut parameters = ParameterSet::new(&self.readings.source);
        let mut sensitivities = Vec::with_capacity(BENCHMARK_PARAMETERS.len());
        let std = |name: &str, quantity: &FirstOrder| {
            let std = quantity.std(&stds);
            if std.is_finite() {
                Ok(std)
            } else {
                Err(ParamError::Measurements {
                    source: self.readings.source.clone(),
                    line: None,
                    message: format!(
                        "{name} = {} has no finite first-order uncertainty: the measurements are at a singular configuration",
                        quantity.value
                    ),
                })
            }
        };
        for (name, mut quantity) in BENCHMARK_PARAMETERS.iter().zip(derived.benchmark) {
            parameters.set_static(name, quantity.value);
            parameters.set_uncertainty_static(name, std(name, &quantity)?);
            // A constant's gradient is empty: its derivatives are zeros.
            let mut gradient = quantity.take_gradient();
            gradient.resize(count, 0.0);
            sensitivities.push((name.to_string(), gradient));
        }
        let extra = derived
            .extra
            .iter()
            .map(|(name, quantity)| Ok((name.to_string(), quantity.value, std(name, quantity)?)))
            .collect::<Result<_, ParamError>>()?;
        Ok(Estimate { parameters, sensitivities, extra })
    }

    /// The benchmark parameters at other input values (in `inputs()` order), without
    /// derivatives: what a Monte Carlo sample needs, fast.
    pub fn parameters_at(&self, values: &[f64]) -> Result<ParameterSet, ParamError> {
        if values.len() != self.readings.inputs.len() {
            return Err(ParamError::Measurements {
                source: self.readings.source.clone(),
                line: None,
                message: format!(
                    "{} input values given for the {} readings of the file",
                    values.len(),
                    self.readings.inputs.len()
                ),
            });
        }
        let derived = moore::derive(&self.plan, &Quantities { readings: &self.readings, inputs: values })?;
        let mut parameters = ParameterSet::new(&self.readings.source);
        for (name, value) in BENCHMARK_PARAMETERS.iter().zip(derived.benchmark) {
            parameters.set_static(name, value);
        }
        Ok(parameters)
    }

    /// The measured values of the inputs.
    fn values(&self) -> Vec<f64> {
        self.readings.inputs.iter().map(|input| input.value).collect()
    }
}

#[cfg(test)]
mod tests;
