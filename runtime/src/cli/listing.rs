//! `bikedyn models` and `bikedyn bicycles`: what can be selected.

use bikedyn::models::{self, Role};
use bikedyn::params::library;
use serde_json::json;

use super::print_json;

#[derive(Debug, clap::Args)]
pub struct ModelsArgs {
    /// Print JSON
    #[arg(long)]
    pub json: bool,
}

#[derive(Debug, clap::Args)]
pub struct BicyclesArgs {
    /// Print JSON
    #[arg(long)]
    pub json: bool,
}

fn role(role: Role) -> &'static str {
    match role {
        Role::Independent => "independent",
        Role::Dependent => "dependent",
        Role::Ignorable => "ignorable",
    }
}

/// The nonlinear equations' coordinates, speeds and inputs, as JSON.
fn nonlinear_json(n: &models::Nonlinear) -> serde_json::Value {
    let coordinates: Vec<_> = n
        .coordinates
        .iter()
        .map(|c| json!({ "name": c.name, "meaning": c.meaning, "role": role(c.role), "rate": n.speeds[c.speed] }))
        .collect();
    let inputs: Vec<_> = n
        .inputs
        .iter()
        .map(|i| json!({ "name": i.name, "unit": i.unit, "meaning": i.meaning, "coordinate": i.coordinate }))
        .collect();
    json!({
        "coordinates": coordinates,
        "independent_speeds": &n.speeds[..n.independent_speeds],
        "dependent_speeds": &n.speeds[n.independent_speeds..],
        "inputs": inputs,
    })
}

pub fn models(args: &ModelsArgs) -> Result<(), String> {
    let all = models::all();
    if args.json {
        let list: Vec<_> = all
            .iter()
            .map(|m| json!({ "name": m.name, "description": m.description, "coordinates": m.coordinates, "parameters": m.parameters.iter().map(|p| json!({"name": p.name, "unit": p.unit, "meaning": p.meaning})).collect::<Vec<_>>(), "nonlinear": nonlinear_json(&m.nonlinear) }))
            .collect();
        return print_json(&json!({ "models": list }));
    }
    for m in all {
        let default = if m.name == models::DEFAULT_MODEL { " (default)" } else { "" };
        println!("{}{default}: {}", m.name, m.description);
        println!("  q = ({}); {} parameters", m.coordinates.join(", "), m.parameters.len());
        let n = &m.nonlinear;
        let names = |role_wanted: Role| {
            n.coordinates.iter().filter(|c| c.role == role_wanted).map(|c| c.name).collect::<Vec<_>>().join(", ")
        };
        println!(
            "  nonlinear: state ({}), from the contact ({}), ignorable ({}); inputs ({})",
            names(Role::Independent),
            names(Role::Dependent),
            names(Role::Ignorable),
            n.inputs.iter().map(|i| i.name).collect::<Vec<_>>().join(", ")
        );
    }
    Ok(())
}

pub fn bicycles(args: &BicyclesArgs) -> Result<(), String> {
    let entries = library::entries();
    if args.json {
        let list: Vec<_> = entries
            .iter()
            .map(|e| json!({ "name": e.name, "description": e.description, "valid": e.valid.is_ok(), "problem": e.valid.as_ref().err() }))
            .collect();
        return print_json(&json!({ "bicycles": list }));
    }
    for e in &entries {
        match &e.valid {
            Ok(()) => println!("{:<22} {}", e.name, e.description),
            Err(problem) => println!("{:<22} {} — not usable: {problem}", e.name, e.description),
        }
    }
    Ok(())
}
