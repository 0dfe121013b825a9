//! `bikedyn turn`: steady turns of the nonlinear equations and their eigenvalues.

use bikedyn::control::{SteadyTurn, TurnError};
use serde_json::{Map, Value, json};

use super::print_json;
use super::source::Source;
use super::speed::parse_max_speed;

#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub source: Source,
    /// Lean of the turn, positive to the right (rad)
    #[arg(long, value_name = "RAD", allow_hyphen_values = true)]
    pub lean: f64,
    /// Steer of the turn, positive to the right (rad)
    #[arg(long, value_name = "RAD", allow_hyphen_values = true, required_unless_present = "hands_free")]
    pub steer: Option<f64>,
    /// Every hands-free turn (no steer torque) at --lean with |steer| < 1.4 rad and speed up
    /// to --max-speed, instead of the turn at one --steer
    #[arg(long, conflicts_with = "steer")]
    pub hands_free: bool,
    /// With --hands-free: the highest speed, e.g. 72km/h (bare numbers are m/s)
    #[arg(long, value_name = "SPEED", default_value = "20", value_parser = parse_max_speed, requires = "hands_free")]
    pub max_speed: f64,
    /// Print JSON: {"steady": true, "lean", "steer", the dependent coordinates by name (e.g.
    /// "pitch"), "speed", "steer_torque", "yaw_rate", "radius", "eigenvalues"}, or
    /// {"steady": false, "lean", "steer", "reason"}; with --hands-free {"lean", "turns": [...]}
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: &Args) -> Result<(), String> {
    let design = args.source.load()?;
    let failed = |e: TurnError| format!("{}: {e}", design.source());
    let Some(steer) = args.steer else {
        let turns = design.hands_free_turns(args.lean, args.max_speed).map_err(failed)?;
        if args.json {
            return print_json(&json!({ "lean": args.lean, "turns": turns.iter().map(turn_json).collect::<Vec<_>>() }));
        }
        outln!(
            "Hands-free steady turns of {} ({}) at lean {} rad, speeds up to {} m/s:",
            design.model().name,
            design.source(),
            args.lean,
            args.max_speed
        );
        if turns.is_empty() {
            outln!("  none");
        }
        turns.iter().for_each(print_turn);
        return Ok(());
    };
    match design.steady_turn(args.lean, steer) {
        Ok(turn) if args.json => print_json(&turn_json(&turn)),
        Ok(turn) => {
            outln!("Steady turn of {} ({}):", design.model().name, design.source());
            print_turn(&turn);
            Ok(())
        }
        Err(TurnError::NoTurn(reason)) if args.json => {
            print_json(&json!({ "steady": false, "lean": args.lean, "steer": steer, "reason": reason }))
        }
        Err(TurnError::NoTurn(reason)) => {
            outln!("No steady turn: {reason}.");
            Ok(())
        }
        Err(e) => Err(failed(e)),
    }
}

fn turn_json(turn: &SteadyTurn) -> Value {
    let mut map = Map::new();
    map.insert("steady".into(), json!(true));
    map.insert("lean".into(), json!(turn.lean));
    map.insert("steer".into(), json!(turn.steer));
    for (name, value) in &turn.dependent {
        map.insert(name.to_string(), json!(value));
    }
    map.insert("speed".into(), json!(turn.speed));
    map.insert("steer_torque".into(), json!(turn.steer_torque));
    map.insert("yaw_rate".into(), json!(turn.yaw_rate));
    map.insert("radius".into(), json!(turn.radius));
    let eigenvalues: Vec<[f64; 2]> = turn.eigenvalues.iter().map(|&(re, im)| [re, im]).collect();
    map.insert("eigenvalues".into(), json!(eigenvalues));
    Value::Object(map)
}

fn print_turn(turn: &SteadyTurn) {
    outln!("  lean {:.6} rad, steer {:.6} rad", turn.lean, turn.steer);
    for (name, value) in &turn.dependent {
        outln!("  {name} {value:.6} rad");
    }
    outln!("  speed {:.6} m/s ({:.2} km/h)", turn.speed, turn.speed * 3.6);
    outln!("  steer torque {:.6} N·m", turn.steer_torque);
    outln!(
        "  yaw rate {:.6} rad/s ({}), radius {:.4} m",
        turn.yaw_rate,
        if turn.yaw_rate >= 0.0 { "right" } else { "left" },
        turn.radius
    );
    let eigenvalues: Vec<String> = turn
        .eigenvalues
        .iter()
        .map(|&(re, im)| if im == 0.0 { format!("{re:.4}") } else { format!("{re:.4}{im:+.4}i") })
        .collect();
    let stable = turn.eigenvalues.iter().filter(|e| e.0 > 1e-9).count() == 0;
    outln!(
        "  eigenvalues (1/s): {}; {} (one eigenvalue is 0: the family of turns at other speeds)",
        eigenvalues.join(", "),
        if stable { "no growing mode" } else { "unstable" }
    );
}
