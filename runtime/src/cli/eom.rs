//! `bikedyn eom`: the nonlinear equations of motion evaluated at one state.

use serde_json::{Map, Value, json};

use bikedyn::simulation::motion_at;

use super::motion::StartArgs;
use super::print_json;

#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub start: StartArgs,
    /// Print JSON: each coordinate, speed and `<coordinate>_acc` by name (e.g. pitch, lean_acc,
    /// yaw_rate), "speed", "speed_rate", the contact rates and energies, and "units"
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: &Args) -> Result<(), String> {
    let mut equations = args.start.equations()?;
    let (start, loads) = (args.start.start(&equations)?, args.start.loads()?);
    let motion = motion_at(&mut equations, &start, &loads).map_err(|e| e.to_string())?;
    // (name, value, unit), in the order shown.
    let rows = motion.quantities(&equations);
    if args.json {
        let mut map: Map<String, Value> = rows.iter().map(|(name, value, _)| (name.clone(), json!(value))).collect();
        let units: Map<String, Value> = rows.iter().map(|(name, _, unit)| (name.clone(), json!(unit))).collect();
        map.insert("units".into(), Value::Object(units));
        return print_json(&Value::Object(map));
    }
    outln!("{} at this state: independent speeds set, the rest from the constraints", equations.model.name);
    let width = rows.iter().map(|(name, _, _)| name.len()).max().unwrap_or(0);
    for (name, value, unit) in rows {
        outln!("  {name:<width$}  {value:>22.15e} {unit}");
    }
    Ok(())
}
