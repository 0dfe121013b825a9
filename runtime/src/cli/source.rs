//! Where a command's model and parameter set come from: `--model`, and one of `--params`,
//! `--bicycle` (the embedded library), `--geometry` (parameters generated from frame and
//! rider dimensions), `--measured` (parameters from raw pendulum measurements) or the
//! embedded benchmark bicycle.

use std::path::{Path, PathBuf};

use bikedyn::control::{Feedback, Gain};
use bikedyn::geometry::Geometry;
use bikedyn::models::{self, Model};
use bikedyn::params::measured::{Estimate, Measurements};
use bikedyn::params::{self, Strictness, library};
use bikedyn::{Design, ParameterSet};
use clap::Args;

use super::warnings;

#[derive(Debug, Clone, Args)]
pub struct Source {
    /// Model to analyse (see `bikedyn models`)
    #[arg(long, value_name = "NAME", default_value = models::DEFAULT_MODEL)]
    pub model: String,
    /// Parameter file: TOML (`name = value`) or BicycleParameters text (`name = value+/-sigma`)
    #[arg(long, value_name = "FILE", conflicts_with = "bicycle")]
    pub params: Option<PathBuf>,
    /// A bicycle from the embedded library (see `bikedyn bicycles`), e.g. `Browser+Jason`
    #[arg(long, value_name = "NAME")]
    pub bicycle: Option<String>,
    /// Geometry file (frame and rider dimensions, Moore & Hubbard 2008), from which the
    /// benchmark parameters are generated; see `bikedyn estimate`
    #[arg(long, value_name = "FILE", conflicts_with_all = ["params", "bicycle"])]
    pub geometry: Option<PathBuf>,
    /// Raw measurements (BicycleParameters' `NAMEMeasured.txt`: masses, lengths, angles and
    /// pendulum periods), from which the benchmark parameters and their standard
    /// uncertainties are computed by Moore's method; see `bikedyn estimate --measured`
    #[arg(long, value_name = "FILE", conflicts_with_all = ["params", "bicycle", "geometry"])]
    pub measured: Option<PathBuf>,
    /// Refuse, instead of warning about, values outside the plausible range the model's spec
    /// declares and inertias whose principal moments miss the triangle inequality (which
    /// measured data can, within its uncertainty)
    #[arg(long)]
    pub strict: bool,
    /// Close the loop with linear state feedback INPUT = −K·STATE (BicycleParameters'
    /// u = −K x), e.g. `steer_torque/lean_rate=-50`: INPUT one of the model's inputs on a
    /// canonical coordinate, STATE a canonical coordinate or its rate (see `bikedyn models`);
    /// repeatable, gains on one path add up
    #[arg(long = "gain", value_name = "INPUT/STATE=K", allow_hyphen_values = true)]
    pub gain: Vec<String>,
}

impl Source {
    /// The model `--model` names.
    pub fn model(&self) -> Result<&'static Model, String> {
        models::find(&self.model).map_err(|e| e.to_string())
    }

    /// The model and parameter set, validated; warnings go to [`warnings`].
    pub fn load(&self) -> Result<Design, String> {
        let model = self.model()?;
        let parameters = self.parameters(model)?;
        self.design(model, parameters)
    }

    /// `parameters` validated for `model` as this source's options say.
    pub fn design(&self, model: &'static Model, parameters: ParameterSet) -> Result<Design, String> {
        let mut design = Design::with_strictness(model, parameters, self.strictness()).map_err(|e| e.to_string())?;
        design.warnings().iter().for_each(warnings::warn);
        let feedback = self.feedback(model)?;
        if !feedback.is_empty() {
            design = design.with_feedback(feedback).map_err(|e| e.to_string())?;
        }
        Ok(design)
    }

    /// Whether `--strict` makes warnings errors.
    pub fn strictness(&self) -> Strictness {
        if self.strict { Strictness::Strict } else { Strictness::Lenient }
    }

    /// The `--gain` feedback for `model`.
    pub fn feedback(&self, model: &'static Model) -> Result<Feedback, String> {
        let gains = self.gain.iter().map(|text| Gain::parse(model, text).map_err(|e| format!("--gain {e}")));
        Ok(Feedback::new(gains.collect::<Result<_, _>>()?))
    }

    fn parameters(&self, model: &Model) -> Result<ParameterSet, String> {
        let names: Vec<&str> = model.parameters.iter().map(|p| p.name).collect();
        Ok(match (&self.params, &self.bicycle, &self.geometry, &self.measured) {
            (Some(path), ..) => {
                let (set, ignored) = params::load_file(path, &names).map_err(|e| e.to_string())?;
                ignored.iter().for_each(|w| warnings::warn(format!("{}: {w}", path.display())));
                set
            }
            (None, Some(name), ..) => library::bicycle(name).map_err(|e| e.to_string())?,
            (None, None, Some(path), _) => load_geometry(path)?.benchmark_parameters().map_err(|e| e.to_string())?,
            (None, None, None, Some(path)) => estimate_from_measured(path)?.parameters,
            (None, None, None, None) => library::benchmark(),
        })
    }
}

/// The benchmark parameters, with their uncertainties, from a raw measurement file.
pub fn estimate_from_measured(path: &Path) -> Result<Estimate, String> {
    Measurements::from_file(path).and_then(|measurements| measurements.estimate()).map_err(|e| e.to_string())
}

/// Reads a geometry file; its warnings go to [`warnings`].
pub fn load_geometry(path: &Path) -> Result<Geometry, String> {
    let geometry = Geometry::from_file(path).map_err(|e| e.to_string())?;
    for warning in geometry.warnings().map_err(|e| e.to_string())? {
        warnings::warn(format!("{}: {warning}", geometry.source()));
    }
    Ok(geometry)
}
