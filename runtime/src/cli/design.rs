//! `bikedyn design`: the geometry nearest a given one that is self-stable over a wanted
//! speed range.

use std::path::PathBuf;

use bikedyn::analysis::Stability;
use bikedyn::geometry::{self, Geometry};
use bikedyn::inverse_design::{self, DesignInput, Outcome, Target};
use bikedyn::models;
use serde_json::json;

use super::print_json;
use super::source::load_geometry;
use super::speed::parse_speed;
use super::stability::range_text;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Geometry file to start from (default: the nominal bicycle and rider of Moore &
    /// Hubbard 2008); see `bikedyn estimate`
    #[arg(long, value_name = "FILE")]
    pub geometry: Option<PathBuf>,
    /// Self-stability must begin at or below this speed (the weave speed), e.g. 10km/h
    #[arg(long, value_name = "SPEED", value_parser = parse_speed, allow_negative_numbers = true)]
    pub weave_below: f64,
    /// Self-stability must last at least up to this speed (the capsize speed), e.g. 20km/h
    #[arg(long, value_name = "SPEED", value_parser = parse_speed, allow_negative_numbers = true)]
    pub capsize_above: Option<f64>,
    /// Inputs the design may change, comma-separated
    #[arg(
        long,
        value_name = "INPUTS",
        value_delimiter = ',',
        value_parser = parse_input,
        default_value = "trail,head_tube_angle_deg,front_wheel_diameter,wheelbase"
    )]
    pub vary: Vec<DesignInput>,
    /// Print JSON (speeds in m/s, lengths in m, angles in degrees)
    #[arg(long)]
    pub json: bool,
}

fn parse_input(key: &str) -> Result<DesignInput, String> {
    DesignInput::from_key(key).ok_or_else(|| {
        format!("`{key}` is not a design input: expected one of {}", DesignInput::ALL.map(DesignInput::key).join(", "))
    })
}

pub fn run(args: &Args) -> Result<(), String> {
    let start = match &args.geometry {
        Some(path) => load_geometry(path)?,
        None => geometry::nominal(),
    };
    let model = models::find(models::DEFAULT_MODEL).map_err(|e| e.to_string())?;
    let target = Target::new(args.weave_below, args.capsize_above).map_err(|e| e.to_string())?;
    let outcome = inverse_design::design(model, &start, &args.vary, &target).map_err(|e| e.to_string())?;
    let start_stability = inverse_design::geometry_stability(model, &start)?;
    if args.json {
        let bounds: serde_json::Map<String, serde_json::Value> =
            args.vary.iter().map(|input| (input.key().to_string(), json!(input.bounds()))).collect();
        return print_json(&json!({
            "geometry": start.source(),
            "target": target,
            "bounds": bounds,
            "start_stability": start_stability,
            "outcome": outcome,
        }));
    }
    print_outcome(&start, &start_stability, &target, &args.vary, &outcome);
    Ok(())
}

fn speed_text(speed: f64) -> String {
    format!("{speed:.3} m/s ({:.1} km/h)", speed * 3.6)
}

fn print_outcome(
    start: &Geometry,
    start_stability: &Stability,
    target: &Target,
    vary: &[DesignInput],
    outcome: &Outcome,
) {
    let wanted = match target.capsize_above {
        Some(capsize) => {
            format!("from {} or lower to {} or higher", speed_text(target.weave_below), speed_text(capsize))
        }
        None => format!("from {} or lower", speed_text(target.weave_below)),
    };
    outln!("Wanted: self-stable {wanted}.");
    outln!("{} is {}.", start.source(), range_text(start_stability));
    match outcome {
        Outcome::AlreadyMet { .. } => outln!("It meets the target as it is: nothing to change."),
        Outcome::Met(design) => {
            outln!("Nearest design (relative change {:.2} %):", 100.0 * design.relative_change);
            for input in &design.inputs {
                let unit = input.input.unit();
                outln!(
                    "  {:<28} {:>10.6} {unit:<3} -> {:>10.6} {unit:<3} ({:+.2} %)",
                    input.input.to_string(),
                    input.original,
                    input.designed,
                    100.0 * input.relative_change
                );
            }
            outln!("It is {}.", range_text(&design.stability));
        }
        Outcome::NoDesignWithinBounds { closest, shortfall } => {
            let bounds: Vec<String> = vary
                .iter()
                .map(|input| {
                    let (low, high) = input.bounds();
                    format!("{input} {low}–{high} {}", input.unit())
                })
                .collect();
            outln!("No design within bounds: no geometry tried with {} meets the target.", bounds.join(", "));
            if let (Some(closest), Some(shortfall)) = (closest, shortfall) {
                let values: Vec<String> = closest
                    .inputs
                    .iter()
                    .map(|input| format!("{} = {:.6} {}", input.input, input.designed, input.input.unit()))
                    .collect();
                outln!(
                    "The closest tried, {}, is {}: short by {shortfall:.3} m/s.",
                    values.join(", "),
                    range_text(&closest.stability)
                );
            }
        }
    }
}
