//! `bikedyn estimate`: the benchmark parameters and the four bodies generated from a
//! geometry file (Moore & Hubbard 2008, §2.2).

use std::path::PathBuf;

use bikedyn::geometry::BodySummary;
use bikedyn::models;
use serde_json::{Map, Value, json};

use super::print_json;
use super::source::load_geometry;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Geometry file: frame and rider dimensions and the element table (TOML, SI units,
    /// angles in degrees)
    #[arg(long, value_name = "FILE")]
    pub geometry: PathBuf,
    /// Print JSON: {"benchmark": {w: .., c: .., lam: .., ...}, "bodies": {rear_wheel:
    /// {"mass": kg, "centre_of_mass": [x, y, z] m, "inertia": [[..], [..], [..]] kg m^2}, ...}};
    /// benchmark parameters in SI units (lam in rad) and benchmark axes (x forward, y right,
    /// z down); bodies in the generator frame (origin at the rear contact, x forward, y left,
    /// z up), inertia about the centre of mass
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: &Args) -> Result<(), String> {
    let geometry = load_geometry(&args.geometry)?;
    let bodies = geometry.bodies().map_err(|e| e.to_string())?;
    let parameters = geometry.benchmark_parameters().map_err(|e| e.to_string())?;
    if args.json {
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
