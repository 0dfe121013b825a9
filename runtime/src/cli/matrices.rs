//! `bikedyn matrices`: the canonical matrices.

use nalgebra::DMatrix;
use serde_json::{Value, json};

use super::print_json;
use super::source::Source;

#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub source: Source,
    /// Print JSON: {"M": [[..]], "C1": .., "K0": .., "K2": ..} (and "C0", "Ks" for models with joint dampers or springs)
    #[arg(long)]
    pub json: bool,
}

fn rows(m: &DMatrix<f64>) -> Value {
    json!((0..m.nrows()).map(|i| (0..m.ncols()).map(|j| m[(i, j)]).collect::<Vec<_>>()).collect::<Vec<_>>())
}

pub fn run(args: &Args) -> Result<(), String> {
    let design = args.source.load()?;
    let f = design.canonical();
    let mut named = vec![("M", &f.m), ("C1", &f.c1), ("K0", &f.k0), ("K2", &f.k2)];
    // Speed-independent damping and stiffness exist only in models with joint springs.
    let has_springs = f.c0.iter().any(|x| *x != 0.0) || f.ks.iter().any(|x| *x != 0.0);
    let equation = if has_springs {
        named.extend([("C0", &f.c0), ("Ks", &f.ks)]);
        "M q̈ + (v C1 + C0) q̇ + (g K0 + v² K2 + Ks) q = T"
    } else {
        "M q̈ + v C1 q̇ + (g K0 + v² K2) q = T"
    };
    if args.json {
        let map: serde_json::Map<String, Value> = named.iter().map(|(n, m)| (n.to_string(), rows(m))).collect();
        return print_json(&Value::Object(map));
    }
    outln!("{} ({}), q = ({})", design.model().name, design.source(), f.coordinates.join(", "));
    outln!("{equation}, g = {} m/s²", f.g);
    for (name, m) in named {
        outln!("\n{name}:");
        for i in 0..m.nrows() {
            let row: Vec<String> = (0..m.ncols()).map(|j| format!("{:>22.14}", m[(i, j)])).collect();
            outln!("{}", row.join(""));
        }
    }
    Ok(())
}
