//! Eigenvalues of the benchmark bicycle from 0 to 10 m/s, with the named modes at each speed.
//!
//! ```console
//! $ cargo run --example eigenvalues
//! ```

use std::error::Error;

use bikedyn::params::library;
use bikedyn::{Design, models};

fn main() -> Result<(), Box<dyn Error>> {
    let design = Design::new(models::find(models::DEFAULT_MODEL)?, library::benchmark())?;
    let speeds: Vec<f64> = (0..=20).map(|k| 0.5 * f64::from(k)).collect();
    for (v, eigenvalues) in speeds.iter().zip(design.eigenvalue_sweep(&speeds)) {
        let shown: Vec<String> = eigenvalues.iter().map(|(re, im)| format!("{re:9.4} {im:+8.4}i")).collect();
        let modes: Vec<String> = design.modes(*v).iter().map(|mode| mode.name.to_string()).collect();
        println!("v = {v:4.1} m/s: {}  ({})", shown.join("  "), modes.join(", "));
    }
    Ok(())
}
