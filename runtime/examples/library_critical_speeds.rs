//! The weave and capsize speeds of every usable bicycle of the embedded library, and whether
//! each balances itself at 10 km/h.
//!
//! ```console
//! $ cargo run --example library_critical_speeds
//! ```

use std::error::Error;

use bikedyn::analysis::DEFAULT_MAX_SPEED;
use bikedyn::params::library;
use bikedyn::{Design, models};

fn main() -> Result<(), Box<dyn Error>> {
    let model = models::find(models::DEFAULT_MODEL)?;
    let at = 10.0 / 3.6;
    println!("{:<22} {:>12} {:>14}  self-stable at 10 km/h", "bicycle", "weave (m/s)", "capsize (m/s)");
    for entry in library::entries().into_iter().filter(|entry| entry.valid.is_ok()) {
        let design = Design::new(model, library::bicycle(entry.name)?)?;
        let stability = design.stability(DEFAULT_MAX_SPEED)?;
        let speed = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.3}"));
        let check = stability.at(at);
        println!(
            "{:<22} {:>12} {:>14}  {}",
            entry.name,
            speed(stability.weave_speed),
            speed(stability.capsize_speed),
            if check.self_stable { "yes" } else { "no" }
        );
    }
    Ok(())
}
