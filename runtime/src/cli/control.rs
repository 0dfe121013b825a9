//! `bikedyn control`: the gains of one feedback path that balance the bicycle, and the least.

use std::path::PathBuf;

use bikedyn::Design;
use bikedyn::control::{FeedbackPath, StabilisingGains};
use serde_json::{Value, json};

use super::source::Source;
use super::speed::{parse_speed, parse_speed_grid};
use super::{plot, print_json};

#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub source: Source,
    /// The speed, e.g. 10km/h, 2.78m/s, 6mph (bare numbers are m/s)
    #[arg(long, value_name = "SPEED", value_parser = parse_speed, required_unless_present = "speeds", conflicts_with = "speeds")]
    pub speed: Option<f64>,
    /// Speeds START:STOP:STEP, each with an optional unit (e.g. 1:30km/h:0.1)
    #[arg(long, value_name = "START:STOP:STEP")]
    pub speeds: Option<String>,
    /// The feedback path INPUT/STATE whose gain K (INPUT = −K·STATE) is sought, e.g.
    /// steer_torque/lean_rate; on top of any --gain
    #[arg(long, value_name = "INPUT/STATE")]
    pub gain_on: String,
    /// Print JSON: {"speed", "input", "state", "stabilising_gains": [[lo|null, hi|null], ...],
    /// "least_gain"} (null for ±∞); with --speeds {"input", "state", "rows": [...]}
    #[arg(long)]
    pub json: bool,
    /// With --speeds: also draw the least gain against speed as SVG, the self-stable range
    /// shaded
    #[arg(long, value_name = "FILE.svg", requires = "speeds")]
    pub plot: Option<PathBuf>,
}

pub fn run(args: &Args) -> Result<(), String> {
    let design = args.source.load()?;
    let model = design.model();
    let path = FeedbackPath::parse(model, &args.gain_on).map_err(|e| format!("--gain-on {e}"))?;
    let speeds = match (&args.speeds, args.speed) {
        (Some(text), _) => parse_speed_grid(text)?,
        (None, speed) => vec![speed.expect("clap requires --speed without --speeds")],
    };
    let rows = speeds
        .iter()
        .map(|&v| design.stabilising_gains(v, path).map_err(|e| e.to_string()))
        .collect::<Result<Vec<_>, String>>()?;
    let (input, state) = (path.input_name(model), path.state.name(model));
    if let Some(file) = &args.plot {
        let &last = speeds.last().expect("a grid has a speed");
        let stability = design.stability(last.max(f64::MIN_POSITIVE)).map_err(|e| e.to_string())?;
        let least: Vec<Option<f64>> = rows.iter().map(|row| row.least_gain).collect();
        let title = format!("Least {input}/{state} gain of {} ({})", model.name, design.source());
        plot::least_gain(file, &title, &speeds, &least, &stability, &format!("K ({})", gain_unit(&design, path)))?;
    }
    if args.json {
        return print_json(&match args.speeds {
            None => row_json(&rows[0], Some((input, state))),
            Some(_) => json!({
                "input": input,
                "state": state,
                "rows": rows.iter().map(|row| row_json(row, None)).collect::<Vec<_>>(),
            }),
        });
    }
    let unit = gain_unit(&design, path);
    outln!(
        "{} ({}), feedback {input} = −K·{state}, K in {unit}, on top of {} other gain(s):",
        model.name,
        design.source(),
        design.feedback().gains().len()
    );
    outln!("{:>9}  {:>16}  stabilising K", "v (m/s)", "least K");
    for row in &rows {
        let least = row.least_gain.map_or("none".to_string(), |k| format!("{k:.6}"));
        outln!("{:>9.3}  {least:>16}  {}", row.speed, intervals_text(&row.intervals));
    }
    Ok(())
}

/// The JSON object of one speed; `names` adds the input and state after the speed.
fn row_json(row: &StabilisingGains, names: Option<(&str, &str)>) -> Value {
    let intervals: Vec<[Option<f64>; 2]> = row.intervals.iter().map(|&(lo, hi)| [lo, hi]).collect();
    let mut map = serde_json::Map::new();
    map.insert("speed".into(), json!(row.speed));
    if let Some((input, state)) = names {
        map.insert("input".into(), json!(input));
        map.insert("state".into(), json!(state));
    }
    map.insert("stabilising_gains".into(), json!(intervals));
    map.insert("least_gain".into(), json!(row.least_gain));
    Value::Object(map)
}

fn intervals_text(intervals: &[(Option<f64>, Option<f64>)]) -> String {
    if intervals.is_empty() {
        return "none".to_string();
    }
    let end = |x: Option<f64>, infinite: &str| x.map_or(infinite.to_string(), |x| format!("{x:.6}"));
    let parts: Vec<String> =
        intervals.iter().map(|&(lo, hi)| format!("({}, {})", end(lo, "−∞"), end(hi, "∞"))).collect();
    parts.join(" ∪ ")
}

/// The unit of a gain on `path`: the input's per the state's.
fn gain_unit(design: &Design, path: FeedbackPath) -> String {
    let input = &design.model().nonlinear.inputs[path.input];
    format!("{} per {}", input.unit, if path.state.rate { "rad/s" } else { "rad" })
}
