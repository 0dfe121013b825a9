//! The start and torque flags shared by `bikedyn eom` and `bikedyn simulate`.

use bikedyn::models::Model;
use bikedyn::simulation::{Equations, Loads, Start};

use super::source::Source;

#[derive(Debug, Clone, clap::Args)]
pub struct StartArgs {
    #[command(flatten)]
    pub source: Source,
    /// Forward speed v = −rR·θ̇R, the rear wheel centre's forward speed (m/s; |v| at most
    /// 10 000 m/s)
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
    /// Any other coordinate (rad) or independent speed (rad/s) of the model by name, e.g.
    /// `--set rider_lean=0.05` (repeatable; see `bikedyn models`)
    #[arg(long = "set", value_name = "NAME=VALUE", allow_hyphen_values = true)]
    pub set: Vec<String>,
    /// Any other input's constant torque (N·m) by name, e.g. `--input hip_torque=1`
    /// (repeatable; see `bikedyn models`)
    #[arg(long = "input", value_name = "NAME=VALUE", allow_hyphen_values = true)]
    pub input: Vec<String>,
}

/// `NAME=VALUE` of `--{option}`.
fn assignment(option: &str, text: &str) -> Result<(String, f64), String> {
    let expected = "expected NAME=VALUE with a number as the value";
    let (name, value) = text.split_once('=').ok_or_else(|| format!("--{option} `{text}`: {expected}"))?;
    let value = value.trim().parse::<f64>().map_err(|_| format!("--{option} `{text}`: {expected}"))?;
    Ok((name.trim().to_string(), value))
}

impl StartArgs {
    /// The model's equations for the chosen parameter set.
    pub fn equations(&self) -> Result<Equations, String> {
        let design = self.source.load()?;
        design.equations().map_err(|e| format!("{}: {e}", design.source()))
    }

    /// The start: the lean and steer options on the coordinates the model's roles name, then
    /// each `--set` by name.
    pub fn start(&self, equations: &Equations) -> Result<Start, String> {
        let model = equations.model;
        let mut start = Start { speed: self.speed, coordinates: Vec::new(), speeds: Vec::new() };
        let roles = [
            ("--lean", "--lean-rate", model.roles.lean, self.lean, self.lean_rate),
            ("--steer", "--steer-rate", model.roles.steer, self.steer, self.steer_rate),
        ];
        for (option, rate_option, role, value, rate) in roles {
            if value != 0.0 {
                start.coordinates.push((role_coordinate(model, option, role)?.to_string(), value));
            }
            if rate != 0.0 {
                let name = role_coordinate(model, rate_option, role)?;
                let speed = model.rate_of(name).ok_or_else(|| format!("{rate_option}: `{name}` has no rate"))?;
                start.speeds.push((speed.to_string(), rate));
            }
        }
        for text in &self.set {
            let (name, value) = assignment("set", text)?;
            if equations.coordinate_index(&name).is_some() {
                start.coordinates.push((name, value));
            } else if equations.independent_speed_index(&name).is_some() {
                start.speeds.push((name, value));
            } else {
                let n = &equations.model.nonlinear;
                let coordinates: Vec<&str> = n.coordinates.iter().map(|c| c.name).collect();
                return Err(format!(
                    "--set `{text}`: `{name}` is not a coordinate of `{}` ({}) nor an independent speed ({})",
                    equations.model.name,
                    coordinates.join(", "),
                    n.speeds[..n.independent_speeds].join(", ")
                ));
            }
        }
        Ok(start)
    }

    /// Constant inputs: the lean and steer torques on the inputs acting on the roles'
    /// coordinates, then each `--input` by name; and the `--gain` feedback.
    pub fn loads(&self) -> Result<Loads, String> {
        let model = self.source.model()?;
        let mut constant = Vec::new();
        for (option, role, torque) in [
            ("--lean-torque", model.roles.lean, self.lean_torque),
            ("--steer-torque", model.roles.steer, self.steer_torque),
        ] {
            if torque != 0.0 {
                constant.push((role_input(model, option, role)?.to_string(), torque));
            }
        }
        for text in &self.input {
            constant.push(assignment("input", text)?);
        }
        Ok(Loads { constant, pulse: None, feedback: self.source.feedback(model)? })
    }
}

/// The coordinate a role names, for an option that sets it.
fn role_coordinate(model: &Model, option: &str, role: Option<&'static str>) -> Result<&'static str, String> {
    role.ok_or_else(|| {
        format!("{option}: the model `{}` declares no such coordinate (see `[roles]` in its spec)", model.name)
    })
}

/// The input acting on the coordinate a role names.
pub fn role_input(model: &Model, option: &str, role: Option<&'static str>) -> Result<&'static str, String> {
    let coordinate = role_coordinate(model, option, role)?;
    model
        .inputs_on(coordinate)
        .next()
        .map(|input| input.name)
        .ok_or_else(|| format!("{option}: the model `{}` has no input acting on `{coordinate}`", model.name))
}
