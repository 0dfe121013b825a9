//! The start and torque flags shared by `bikedyn eom` and `bikedyn simulate`.

use bikedyn::simulation::{Equations, Loads, Start};

use super::source::Source;

#[derive(Debug, Clone, clap::Args)]
pub struct StartArgs {
    #[command(flatten)]
    pub source: Source,
    /// Forward speed v = −rR·θ̇R, the rear wheel centre's forward speed (m/s)
    #[arg(long, value_name = "M/S", allow_hyphen_values = true)]
    pub speed: f64,
    /// Lean (roll) of the rear frame, positive to the right (rad)
    #[arg(long, value_name = "RAD", default_value_t = 0.0, allow_hyphen_values = true)]
    pub lean: f64,
    /// Steer angle, positive to the right (rad)
    #[arg(long, value_name = "RAD", default_value_t = 0.0, allow_hyphen_values = true)]
    pub steer: f64,
    /// Lean rate (rad/s)
    #[arg(long, value_name = "RAD/S", default_value_t = 0.0, allow_hyphen_values = true)]
    pub lean_rate: f64,
    /// Steer rate (rad/s)
    #[arg(long, value_name = "RAD/S", default_value_t = 0.0, allow_hyphen_values = true)]
    pub steer_rate: f64,
    /// Constant torque on the lean coordinate (N·m)
    #[arg(long, value_name = "N·M", default_value_t = 0.0, allow_hyphen_values = true)]
    pub lean_torque: f64,
    /// Constant steer torque between the rear and front frames, positive to the right (N·m)
    #[arg(long, value_name = "N·M", default_value_t = 0.0, allow_hyphen_values = true)]
    pub steer_torque: f64,
}

impl StartArgs {
    /// The model's equations for the chosen parameter set.
    pub fn equations(&self) -> Result<Equations, String> {
        let design = self.source.load()?;
        Equations::new(design.model, &design.parameters).map_err(|e| format!("{}: {e}", design.parameters.source))
    }

    pub fn start(&self) -> Start {
        let named = |pairs: [(&str, f64); 2]| {
            pairs.into_iter().filter(|(_, v)| *v != 0.0).map(|(n, v)| (n.to_string(), v)).collect()
        };
        Start {
            speed: self.speed,
            coordinates: named([("lean", self.lean), ("steer", self.steer)]),
            speeds: named([("lean_rate", self.lean_rate), ("steer_rate", self.steer_rate)]),
        }
    }

    pub fn loads(&self) -> Loads {
        let constant = [("lean_torque", self.lean_torque), ("steer_torque", self.steer_torque)]
            .into_iter()
            .filter(|(_, v)| *v != 0.0)
            .map(|(n, v)| (n.to_string(), v))
            .collect();
        Loads { constant, pulse: None }
    }
}
