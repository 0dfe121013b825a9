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

/// The roles a model declares, by their serde names.
#[derive(serde::Serialize)]
struct RolesJson {
    lean: Option<&'static str>,
    steer: Option<&'static str>,
}

/// What the model is made of: gravity, bodies, wheels, joint springs and roles, as JSON.
fn structure_json(m: &models::Model) -> serde_json::Value {
    let bodies: Vec<_> = m
        .bodies
        .iter()
        .map(|b| {
            let inertia: serde_json::Map<String, serde_json::Value> =
                [("xx", 0, 0), ("yy", 1, 1), ("zz", 2, 2), ("xy", 0, 1), ("xz", 0, 2), ("yz", 1, 2)]
                    .into_iter()
                    .filter_map(|(key, i, j)| Some((key.to_string(), json!(b.inertia.entry(i, j)?))))
                    .collect();
            json!({ "name": b.name, "meaning": b.meaning, "mass": b.mass, "mass_centre": b.mass_centre,
                    "mass_centre_parameters": b.mass_centre_parameters, "inertia": inertia })
        })
        .collect();
    let wheels: Vec<_> = m
        .wheels
        .iter()
        .map(|w| {
            json!({ "name": w.name, "meaning": w.meaning, "radius": w.radius, "mass": w.mass,
                         "axial_inertia": w.axial_inertia, "diametral_inertia": w.diametral_inertia })
        })
        .collect();
    let springs: Vec<_> = m
        .joint_springs
        .iter()
        .map(|s| json!({ "coordinate": s.coordinate, "stiffness": s.stiffness, "damping": s.damping }))
        .collect();
    json!({
        "gravity": m.gravity,
        "bodies": bodies,
        "wheels": wheels,
        "joint_springs": springs,
        "roles": RolesJson { lean: m.roles.lean, steer: m.roles.steer },
    })
}

pub fn models(args: &ModelsArgs) -> Result<(), String> {
    let all = models::all();
    if args.json {
        let list: Vec<_> = all
            .iter()
            .map(|m| {
                let parameters: Vec<_> = m
                    .parameters
                    .iter()
                    .map(|p| json!({"name": p.name, "unit": p.unit, "meaning": p.meaning, "above": p.above, "below": p.below, "plausible": p.plausible.map(|(low, high)| [low, high])}))
                    .collect();
                let mut entry = json!({ "name": m.name, "description": m.description, "coordinates": m.coordinates,
                                        "parameters": parameters, "nonlinear": nonlinear_json(&m.nonlinear) });
                if let (Some(entry), serde_json::Value::Object(structure)) = (entry.as_object_mut(), structure_json(m)) {
                    entry.extend(structure);
                }
                entry
            })
            .collect();
        return print_json(&json!({ "models": list }));
    }
    for m in all {
        let default = if m.name == models::DEFAULT_MODEL { " (default)" } else { "" };
        outln!("{}{default}: {}", m.name, m.description);
        outln!("  q = ({}); {} parameters", m.coordinates.join(", "), m.parameters.len());
        let n = &m.nonlinear;
        let names = |role_wanted: Role| {
            n.coordinates.iter().filter(|c| c.role == role_wanted).map(|c| c.name).collect::<Vec<_>>().join(", ")
        };
        outln!(
            "  nonlinear: state ({}), from the contact ({}), ignorable ({}); inputs ({})",
            names(Role::Independent),
            names(Role::Dependent),
            names(Role::Ignorable),
            n.inputs.iter().map(|i| i.name).collect::<Vec<_>>().join(", ")
        );
        let bodies: Vec<String> = m.bodies.iter().map(|b| format!("{} ({})", b.name, b.mass)).collect();
        let wheels: Vec<String> =
            m.wheels.iter().map(|w| format!("{} ({}, radius {})", w.name, w.mass, w.radius)).collect();
        outln!("  bodies: {}; wheels: {}; gravity {}", bodies.join(", "), wheels.join(", "), m.gravity);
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
            Ok(()) => outln!("{:<22} {}", e.name, e.description),
            Err(problem) => outln!("{:<22} {} — not usable: {problem}", e.name, e.description),
        }
    }
    Ok(())
}
