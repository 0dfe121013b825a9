//! The nonlinear motion of the benchmark bicycle after a sideways push (a lean rate of
//! 0.5 rad/s) at 5 m/s, inside its self-stable range, and at 3 m/s, below it.
//!
//! ```console
//! $ cargo run --example simulate
//! ```

use std::error::Error;

use bikedyn::params::library;
use bikedyn::simulation::{Loads, Settings, Start, simulate};
use bikedyn::{Design, models};

fn main() -> Result<(), Box<dyn Error>> {
    let model = models::find(models::DEFAULT_MODEL)?;
    let design = Design::new(model, library::benchmark())?;
    // The push acts on the rate of the coordinate the model declares as its lean.
    let lean = model.roles.lean.ok_or("the model declares no lean coordinate")?;
    let lean_rate = model.rate_of(lean).ok_or("the lean coordinate has no rate")?;
    for speed in [5.0, 3.0] {
        let mut equations = design.equations()?;
        let start = Start { speed, coordinates: vec![], speeds: vec![(lean_rate.to_string(), 0.5)] };
        let trajectory = simulate(&mut equations, &start, &Loads::default(), &Settings::new(10.0, 1.0))?;
        let summary = &trajectory.summary;
        let leans = trajectory.column(lean).ok_or("no lean column")?;
        let peak = leans.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        match summary.fall_time {
            Some(t) => println!("{speed} m/s: falls after {t:.2} s"),
            None => println!(
                "{speed} m/s: stays up for {} s, largest lean {peak:.4} rad, energy kept to {:.1e} of the kinetic energy",
                summary.end_time,
                summary.relative_energy_drift.unwrap_or(0.0)
            ),
        }
    }
    Ok(())
}
