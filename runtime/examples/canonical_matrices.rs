//! The canonical matrices M, C1, K0, K2 of a parameter file (TOML or BicycleParameters
//! text), or of the benchmark bicycle without one:
//!
//! ```console
//! $ cargo run --example canonical_matrices -- runtime/data/benchmark.toml
//! ```

use std::error::Error;
use std::path::PathBuf;

use bikedyn::params::{self, library};
use bikedyn::{Design, models};

fn main() -> Result<(), Box<dyn Error>> {
    let model = models::find(models::DEFAULT_MODEL)?;
    let parameters = match std::env::args_os().nth(1).map(PathBuf::from) {
        Some(path) => {
            let names: Vec<&str> = model.parameters.iter().map(|p| p.name).collect();
            params::load_file(&path, &names)?.0
        }
        None => library::benchmark(),
    };
    let design = Design::new(model, parameters)?;
    for warning in design.warnings() {
        eprintln!("warning: {warning}");
    }
    let form = design.canonical();
    println!("{} ({}), q = ({})", model.name, design.source(), form.coordinates.join(", "));
    for (name, matrix) in [("M", &form.m), ("C1", &form.c1), ("K0", &form.k0), ("K2", &form.k2)] {
        println!("{name} ={matrix}");
    }
    Ok(())
}
