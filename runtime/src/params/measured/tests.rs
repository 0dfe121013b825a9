//! Moore's method against BicycleParameters: its stored results and values computed with it.

use std::path::PathBuf;

use super::*;
use crate::params::text_format;

/// The bicycles of `data/bicycleparameters` with both raw data and stored parameters.
const WITH_STORED_PARAMETERS: [&str; 10] =
    ["Balanceassistv1", "Browser", "Browserins", "Crescendo", "Fisher", "Pista", "Rigid", "Silver", "Yellow", "Yellowrev"];

fn bicycle_file(name: &str, folder: &str, suffix: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(format!("data/bicycleparameters/bicycles/{name}/{folder}/{name}{suffix}.txt"))
}

fn measured(name: &str) -> Result<Measurements, ParamError> {
    Measurements::from_file(&bicycle_file(name, "RawData", "Measured"))
}

#[test]
fn print_all() {
    for name in WITH_STORED_PARAMETERS {
        let m = match measured(name) { Ok(m) => m, Err(e) => { println!("{name}: {e}"); continue } };
        let est = m.estimate().unwrap();
        let text = std::fs::read_to_string(bicycle_file(name, "Parameters", "Benchmark")).unwrap();
        let names: Vec<&str> = text.lines().filter_map(|l| l.split('=').next()).map(str::trim).filter(|s| !s.is_empty()).collect();
        let (stored, _) = text_format::parse(&text, name, &names).unwrap();
        for (key, value) in est.parameters.iter() {
            let s = stored.get(key).unwrap();
            let su = stored.uncertainty(key).unwrap_or(0.0);
            let u = est.parameters.uncertainty(key).unwrap();
            println!("{name} {key}: {:.3e} {:.3e}", (value - s) / s.abs().max(1e-300), (u - su) / su.max(1e-300));
        }
        for (key, value, u) in &est.extra {
            let s = stored.get(key).unwrap_or(f64::NAN);
            let su = stored.uncertainty(key).unwrap_or(0.0);
            println!("{name} extra {key}: {:.3e} {:.3e}", (value - s) / s.abs(), (u - su) / su);
        }
    }
}
