//! Generator tests. symbolica allows one thread in one process without a licence, so this
//! is a `harness = false` target that runs its cases one after another on the main thread.

use std::path::Path;
use std::process::ExitCode;

use std::collections::HashMap;

use codegen::algebra::{Algebra, substitute};
use codegen::expression::parse_expression;
use symbolica::atom::AtomCore;

type Outcome = Result<(), String>;

/// A named test case.
type Case = (&'static str, fn() -> Outcome);

fn main() -> ExitCode {
    let cases: [Case; 5] = [
        ("generated/ is what model-spec/ gives", checked_in_code_is_fresh),
        ("rolling disc: canonical form equals the hand derivation", rolling_disc_matches_hand_derivation),
        ("a spec the generator cannot linearise is refused with the reason", unbalanced_steady_motion_is_refused),
        ("a body added to the Whipple spec equals merging it into the rear frame", added_body_equals_merged_rear_frame),
        ("staged nonlinear equations equal Kane's equations multiplied out", staged_nonlinear_equations_are_exact),
    ];
    let mut failed = 0;
    for (name, case) in cases {
        match case() {
            Ok(()) => eprintln!("test {name} ... ok"),
            Err(e) => {
                failed += 1;
                eprintln!("test {name} ... FAILED\n{e}\n");
            }
        }
    }
    eprintln!("generator tests: {} passed, {failed} failed", cases.len() - failed);
    if failed == 0 { ExitCode::SUCCESS } else { ExitCode::FAILURE }
}

fn checked_in_code_is_fresh() -> Outcome {
    let (spec_dir, generated_dir) = codegen::workspace_dirs();
    let files = codegen::generate(&spec_dir).map_err(|e| e.to_string())?;
    let stale = codegen::stale(&generated_dir, &files);
    if stale.is_empty() {
        return Ok(());
    }
    let list: Vec<String> = stale.iter().map(|p| format!("  {}", p.display())).collect();
    Err(format!(
        "these generated files differ from what the specs give (stale or edited by hand):\n{}\nregenerate with: {}",
        list.join("\n"),
        codegen::emit::REGENERATE
    ))
}

/// A uniform disc rolling upright on flat ground: yaw ψ, lean φ, spin θ relative to the
/// rolled frame; forward speed v = −r θ̇.
const ROLLING_DISC: &str = r#"
[model]
name = "disc"
description = "rolling disc"
[ground]
frame = "ground"
down = "z"
gravity = "g"
[[parameters]]
name = "r"
unit = "m"
meaning = "radius"
[[parameters]]
name = "m"
unit = "kg"
meaning = "mass"
[[parameters]]
name = "Ia"
unit = "kg m^2"
meaning = "axial moment of inertia"
[[parameters]]
name = "Id"
unit = "kg m^2"
meaning = "diametral moment of inertia"
[[parameters]]
name = "g"
unit = "m/s^2"
meaning = "gravity"
[[coordinates]]
name = "yaw"
role = "ignorable"
speed = "yaw_rate"
meaning = "heading"
[[coordinates]]
name = "lean"
role = "independent"
speed = "lean_rate"
meaning = "lean"
[[coordinates]]
name = "spin"
role = "ignorable"
speed = "spin_rate"
meaning = "rotation about the axle"
[speeds]
independent = ["lean_rate", "yaw_rate", "spin_rate"]
dependent = []
[[frames]]
name = "heading"
parent = "ground"
axis = "z"
angle = "yaw"
[[frames]]
name = "rolled"
parent = "heading"
axis = "x"
angle = "lean"
[[wheels]]
name = "disc"
carrier = "rolled"
spin_axis = "y"
angle = "spin"
centre = "centre"
radius = "r"
mass = "m"
axial_inertia = "Ia"
diametral_inertia = "Id"
contact = "root"
[linearisation]
coordinates = ["lean", "yaw"]
forward_speed = "v"
equilibrium_speeds = { spin_rate = "-v/r" }
"#;

/// By hand (Newton–Euler about the mass centre, linearised about upright rolling at
/// spin rate Ω = −v/r):
///   lean: (Id + m r²) φ̈ + (Ia + m r²) (v/r) ψ̇ − m g r φ = 0
///   yaw:  Id ψ̈ − Ia (v/r) φ̇ = 0
fn rolling_disc_matches_hand_derivation() -> Outcome {
    let model = model_spec::parse(ROLLING_DISC, Path::new("disc.toml")).map_err(|e| e.to_string())?;
    let derived = codegen::derive(&model).map_err(|e| e.to_string())?;
    let expected: [(&str, [[&str; 2]; 2]); 6] = [
        ("M", [["Id + m*r*r", "0"], ["0", "Id"]]),
        ("C0", [["0", "0"], ["0", "0"]]),
        ("C1", [["0", "(Ia + m*r*r)/r"], ["-Ia/r", "0"]]),
        ("K0", [["-m*r", "0"], ["0", "0"]]),
        ("K2", [["0", "0"], ["0", "0"]]),
        ("Ks", [["0", "0"], ["0", "0"]]),
    ];
    let c = &derived.canonical;
    let algebra = Algebra::new(derived.symbols.all_trig());
    for ((name, want), got) in expected.iter().zip([&c.m, &c.c0, &c.c1, &c.k0, &c.k2, &c.ks]) {
        for i in 0..2 {
            for j in 0..2 {
                let w = parse_expression(want[i][j], &derived.symbols)?;
                if !algebra.reduce(&(&got[i][j] - &w)).is_zero() {
                    return Err(format!(
                        "{name}[{i}][{j}] = {} but the hand derivation gives {}",
                        got[i][j], want[i][j]
                    ));
                }
            }
        }
    }
    Ok(())
}

/// A disc whose centre of mass is off its axle, along the axle: upright rolling is then not
/// an equilibrium, and the generator must say so rather than linearise.
fn unbalanced_steady_motion_is_refused() -> Outcome {
    let text = ROLLING_DISC.replace(
        "[linearisation]",
        "[[points]]\nname = \"offset_mass\"\nfrom = \"centre\"\nframe = \"rolled\"\noffset = [\"0\", \"r\", \"0\"]\n\
         [[bodies]]\nname = \"weight\"\nframe = \"rolled\"\nmass = \"m\"\nmass_centre = \"offset_mass\"\n\
         inertia = { xx = \"Id\", yy = \"Ia\", zz = \"Id\" }\n[linearisation]",
    );
    let model = model_spec::parse(&text, Path::new("unbalanced.toml")).map_err(|e| e.to_string())?;
    match codegen::derive(&model) {
        Ok(_) => Err("an unbalanced model was linearised as if upright rolling were an equilibrium".into()),
        Err(e) if e.message.contains("not an equilibrium") && e.message.contains("lean_rate") => Ok(()),
        Err(e) => Err(format!("refused for the wrong reason: {e}")),
    }
}

/// Adds a rigid body K (a loaded rack) fixed to the rear frame to the Whipple spec, generates
/// the new model, and checks its canonical form against the Whipple model's with K merged
/// into the rear frame (total mass, combined mass centre, parallel-axis theorem):
/// symbolically, as an identity in all parameters.
fn added_body_equals_merged_rear_frame() -> Outcome {
    let (spec_dir, _) = codegen::workspace_dirs();
    let whipple_text = std::fs::read_to_string(spec_dir.join("whipple.toml")).map_err(|e| e.to_string())?;
    let mut added = String::new();
    for (name, unit) in [
        ("mK", "kg"),
        ("xK", "m"),
        ("zK", "m"),
        ("IKxx", "kg m^2"),
        ("IKyy", "kg m^2"),
        ("IKzz", "kg m^2"),
        ("IKxz", "kg m^2"),
    ] {
        added += &format!("[[parameters]]\nname = \"{name}\"\nunit = \"{unit}\"\nmeaning = \"rack\"\n");
    }
    added += "[[points]]\nname = \"rack_mass_centre\"\nfrom = \"rear_hub\"\nframe = \"rear_frame\"\noffset = [\"xK\", \"0\", \"zK + rR\"]\n\
              [[bodies]]\nname = \"rack\"\nframe = \"rear_frame\"\nmass = \"mK\"\nmass_centre = \"rack_mass_centre\"\n\
              inertia = { xx = \"IKxx\", yy = \"IKyy\", zz = \"IKzz\", xz = \"IKxz\" }\n";
    let with_rack = whipple_text
        .replacen("[[coordinates]]", &format!("{added}\n[[coordinates]]"), 1)
        .replace("name = \"whipple\"", "name = \"rack\"");
    let dir = std::env::temp_dir().join(format!("bikedyn-added-body-{}", std::process::id()));
    std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    let spec = dir.join("rack.toml");
    std::fs::write(&spec, &with_rack).map_err(|e| e.to_string())?;
    let files = codegen::generate(&dir).map_err(|e| e.to_string());
    let rack = model_spec::load(&spec).map_err(|e| e.to_string());
    std::fs::remove_dir_all(&dir).map_err(|e| e.to_string())?;
    let files = files?;
    if !files.iter().any(|f| f.path.ends_with("rack.rs") && f.contents.contains("pub fn canonical(")) {
        return Err("the generator emitted no evaluator for the new model".into());
    }
    let rack = codegen::derive(&rack?).map_err(|e| e.to_string())?;
    let whipple = codegen::derive(&model_spec::load(&spec_dir.join("whipple.toml")).map_err(|e| e.to_string())?)
        .map_err(|e| e.to_string())?;

    // The merged rear frame, in the new model's symbols.
    let p = |name: &str| -> Result<symbolica::atom::Atom, String> { parse_expression(name, &rack.symbols) };
    let merged = [
        ("mB", "mB + mK"),
        ("xB", "(mB*xB + mK*xK)/(mB + mK)"),
        ("zB", "(mB*zB + mK*zK)/(mB + mK)"),
        ("IBxx", "IBxx + IKxx + mB*mK/(mB + mK)*(zB - zK)*(zB - zK)"),
        ("IByy", "IByy + IKyy + mB*mK/(mB + mK)*((xB - xK)*(xB - xK) + (zB - zK)*(zB - zK))"),
        ("IBzz", "IBzz + IKzz + mB*mK/(mB + mK)*(xB - xK)*(xB - xK)"),
        ("IBxz", "IBxz + IKxz - mB*mK/(mB + mK)*(xB - xK)*(zB - zK)"),
    ];
    let mut map = HashMap::new();
    for (name, value) in merged {
        map.insert(whipple.symbols.parameter[name], p(value)?);
    }
    for (name, symbol) in &whipple.symbols.parameter {
        map.entry(*symbol).or_insert(symbolica::atom::Atom::var(rack.symbols.parameter[name]));
    }
    for (angle, trig) in &whipple.symbols.trig {
        map.insert(trig.sin, symbolica::atom::Atom::var(rack.symbols.trig[angle].sin));
        map.insert(trig.cos, symbolica::atom::Atom::var(rack.symbols.trig[angle].cos));
    }
    let algebra = Algebra::new(rack.symbols.all_trig());
    let (a, b) = (&rack.canonical, &whipple.canonical);
    for (name, x, y) in [("M", &a.m, &b.m), ("C1", &a.c1, &b.c1), ("K0", &a.k0, &b.k0), ("K2", &a.k2, &b.k2)] {
        for i in 0..2 {
            for j in 0..2 {
                let difference = (&x[i][j] - substitute(&y[i][j], &map)).together().cancel();
                if !algebra.reduce(&difference).is_zero() {
                    return Err(format!(
                        "{name}[{i}][{j}] of the model with the added body differs from the merged Whipple model by {difference}"
                    ));
                }
            }
        }
    }
    Ok(())
}

/// The emitted nonlinear equations are staged through named intermediates (partial
/// velocities, chained point accelerations, the contact arm's rate); multiplied back out they
/// are Kane's equations as derived directly, for both models.
fn staged_nonlinear_equations_are_exact() -> Outcome {
    let (spec_dir, _) = codegen::workspace_dirs();
    for name in ["whipple", "rider_lean"] {
        let model = model_spec::load(&spec_dir.join(format!("{name}.toml"))).map_err(|e| e.to_string())?;
        codegen::verify_nonlinear(&model).map_err(|e| format!("{name}: {e}"))?;
    }
    Ok(())
}
