//! `bikedyn estimate`: the benchmark parameters and the four bodies generated from a
//! geometry file (Moore & Hubbard 2008, §2.2), or the benchmark parameters with their
//! standard uncertainties from raw pendulum measurements (Moore's method).

use std::path::{Path, PathBuf};

use bikedyn::geometry::BodySummary;
use bikedyn::models;
use serde_json::{Map, Value, json};

use super::print_json;
use super::source::{estimate_from_measured, load_geometry};

#[derive(Debug, clap::Args)]
#[command(group = clap::ArgGroup::new("input").required(true).args(["geometry", "measured"]))]
pub struct Args {
    /// Geometry file: frame and rider dimensions and the element table (TOML, SI units,
    /// angles in degrees)
    #[arg(long, value_name = "FILE")]
    pub geometry: Option<PathBuf>,
    /// Raw measurement file (BicycleParameters' `NAMEMeasured.txt`: `name = value+/-sigma`
    /// lines of masses, lengths, angles in degrees and pendulum periods)
    #[arg(long, value_name = "FILE")]
    pub measured: Option<PathBuf>,
    /// Print JSON: {"benchmark": {w: .., c: .., lam: .., ...}, "bodies": {rear_wheel:
    /// {"mass": kg, "centre_of_mass": [x, y, z] m, "inertia": [[..], [..], [..]] kg m^2}, ...}};
    /// benchmark parameters in SI units (lam in rad) and benchmark axes (x forward, y right,
    /// z down); bodies in the generator frame (origin at the rear contact, x forward, y left,
    /// z up), inertia about the centre of mass. With --measured: {"source", "benchmark",
    /// "uncertainty": {name: standard uncertainty}, "extra": {name: {"value", "std"}}}, extra
    /// being the parts that are not bodies of the Whipple model (a flywheel, the parts of a
    /// split fork, a clamp position)
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: &Args) -> Result<(), String> {
    match (&args.geometry, &args.measured) {
        (Some(geometry), _) => from_geometry(geometry, args.json),
        (None, Some(measured)) => from_measured(measured, args.json),
        // clap requires one of them; said again rather than assumed.
        (None, None) => Err("give --geometry FILE or --measured FILE".to_string()),
    }
}

fn from_measured(path: &Path, json: bool) -> Result<(), String> {
    let estimate = estimate_from_measured(path)?;
    let parameters = &estimate.parameters;
    if json {
        let benchmark: Map<String, Value> =
            parameters.iter().map(|(name, value)| (name.to_string(), json!(value))).collect();
        let uncertainty: Map<String, Value> =
            parameters.uncertainties().map(|(name, std)| (name.to_string(), json!(std))).collect();
        let extra: Map<String, Value> = estimate
            .extra
            .iter()
            .map(|(name, value, std)| (name.clone(), json!({ "value": value, "std": std })))
            .collect();
        return print_json(&json!({
            "source": parameters.source, "benchmark": benchmark, "uncertainty": uncertainty, "extra": extra
        }));
    }
    outln!("Benchmark parameters from the raw measurements in {}", parameters.source);
    outln!("(Moore's method; ± one standard uncertainty to first order, correlations kept):");
    let model = models::find(models::DEFAULT_MODEL).map_err(|e| e.to_string())?;
    for declared in model.parameters {
        if let (Some(value), Some(std)) = (parameters.get(declared.name), parameters.uncertainty(declared.name)) {
            outln!("  {:<5} = {value:>14.8} ± {std:<12.3e} {:<7} {}", declared.name, declared.unit, declared.meaning);
        }
    }
    if !estimate.extra.is_empty() {
        outln!("\nParts that are not bodies of the Whipple model (SI units; the analyses ignore them):");
        for (name, value, std) in &estimate.extra {
            outln!("  {name:<5} = {value:>14.8} ± {std:.3e}");
        }
    }
    Ok(())
}

fn from_geometry(path: &Path, json: bool) -> Result<(), String> {
    let geometry = load_geometry(path)?;
    let bodies = geometry.bodies().map_err(|e| e.to_string())?;
    let parameters = geometry.benchmark_parameters().map_err(|e| e.to_string())?;
    if json {
        let benchmark: Map<String, Value> =
            parameters.iter().map(|(name, value)| (name.to_string(), json!(value))).collect();
        let bodies: Map<String, Value> = bodies
            .iter()
            .map(|body| {
                let entry =
                    json!({ "mass": body.mass, "centre_of_mass": body.centre_of_mass, "inertia": body.inertia });
                (body.name.replace(' ', "_"), entry)
            })
            .collect();
        return print_json(&json!({ "source": geometry.source(), "benchmark": benchmark, "bodies": bodies }));
    }
    outln!("Bodies generated from {}", geometry.source());
    outln!("(frame G: origin at the rear contact point, x forward, y to the rider's left, z up)\n");
    print_bodies(&bodies);
    outln!("\nBenchmark parameters (Meijaard et al. 2007; axes x forward, y right, z down):");
    // The Whipple model declares the benchmark parameters with their units and meanings.
    let model = models::find(models::DEFAULT_MODEL).map_err(|e| e.to_string())?;
    for declared in model.parameters {
        if let Some(value) = parameters.get(declared.name) {
            outln!("  {:<5} = {value:>14.8} {:<7} {}", declared.name, declared.unit, declared.meaning);
        }
    }
    Ok(())
}

fn print_bodies(bodies: &[BodySummary]) {
    outln!("{:<22} {:>9}   {:>26}", "body", "mass (kg)", "centre of mass x, y, z (m)");
    for body in bodies {
        let [x, y, z] = body.centre_of_mass;
        outln!("{:<22} {:>9.4}   {x:>8.4} {y:>8.4} {z:>8.4}", body.name, body.mass);
    }
    // Off-diagonal entries as the benchmark's IBxz: entries of the tensor, not ∫xz dm.
    outln!("\nInertia tensors about the centres of mass, G axes (kg m^2), entries (x, x), (y, y), …:");
    outln!("{:<22} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9}", "body", "Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz");
    for body in bodies {
        let i = body.inertia;
        outln!(
            "{:<22} {:>9.5} {:>9.5} {:>9.5} {:>9.5} {:>9.5} {:>9.5}",
            body.name,
            i[0][0],
            i[1][1],
            i[2][2],
            i[0][1],
            i[0][2],
            i[1][2]
        );
    }
}
