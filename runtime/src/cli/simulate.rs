//! `bikedyn simulate`: the nonlinear motion from a start, under constant and pulsed torques.

use std::path::PathBuf;

use serde_json::{Map, Value, json};

use bikedyn::simulation::run::FallCause;
use bikedyn::simulation::run::{DEFAULT_FALL_LEAN, DEFAULT_STEER_LIMIT, DEFAULT_TOLERANCES};
use bikedyn::simulation::{Pulse, Settings, Tolerances, Trajectory, simulate};

use super::motion::{StartArgs, role_input};
use super::{plot, print_json};

#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub start: StartArgs,
    /// A steer torque pulse: amplitude (N·m), start (s) and duration (s)
    #[arg(long, value_name = "AMP,START,DURATION", allow_hyphen_values = true)]
    pub pulse: Option<String>,
    /// Simulated time (s)
    #[arg(long, value_name = "T", allow_hyphen_values = true)]
    pub duration: f64,
    /// Output interval (s); the integrator chooses its own, error-controlled steps
    #[arg(long, value_name = "DT", default_value_t = 0.01, allow_hyphen_values = true)]
    pub step: f64,
    /// |lean| at which the bicycle counts as fallen and the simulation stops (rad)
    #[arg(long, value_name = "RAD", default_value_t = DEFAULT_FALL_LEAN, allow_hyphen_values = true)]
    pub fall_lean: f64,
    /// |steer| at which the front wheel counts as turned across the bicycle, which then
    /// jack-knifes, and the simulation stops (rad)
    #[arg(long, value_name = "RAD", default_value_t = DEFAULT_STEER_LIMIT, allow_hyphen_values = true)]
    pub steer_limit: f64,
    /// Relative error tolerance of each integration step
    #[arg(long, value_name = "TOL", default_value_t = DEFAULT_TOLERANCES.relative, allow_hyphen_values = true)]
    pub rtol: f64,
    /// Absolute error tolerance of each integration step
    #[arg(long, value_name = "TOL", default_value_t = DEFAULT_TOLERANCES.absolute, allow_hyphen_values = true)]
    pub atol: f64,
    /// Print JSON: one array per column (t, x, y, the model's coordinates and rates, speed,
    /// energy), "units", and a "summary" object ("fell_over", "fall_cause", "fall_time",
    /// "max_constraint_residual", "energy_drift", …)
    #[arg(long, conflicts_with = "csv")]
    pub json: bool,
    /// Print CSV: a header of the columns, one row per sample, the summary as `#` lines at the end
    #[arg(long)]
    pub csv: bool,
    /// Also draw lean and steer against time as SVG
    #[arg(long, value_name = "FILE.svg")]
    pub plot: Option<PathBuf>,
}

/// A `--pulse` of the steer torque (the input on the model's steer coordinate).
fn parse_pulse(text: &str, input: &str) -> Result<Pulse, String> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    let expected = "expected AMP,START,DURATION: amplitude in N·m, start and duration in s, e.g. 2,0.5,0.1";
    let [amplitude, start, duration] = parts.as_slice() else {
        return Err(format!("--pulse `{text}`: {expected}"));
    };
    let number = |s: &str| s.parse::<f64>().map_err(|_| format!("--pulse `{text}`: `{s}` is not a number; {expected}"));
    Ok(Pulse {
        input: input.to_string(),
        amplitude: number(amplitude)?,
        start: number(start)?,
        duration: number(duration)?,
    })
}

pub fn run(args: &Args) -> Result<(), String> {
    let mut equations = args.start.equations()?;
    let mut loads = args.start.loads()?;
    if let Some(text) = &args.pulse {
        let model = equations.model;
        loads.pulse = Some(parse_pulse(text, role_input(model, "--pulse", model.roles.steer)?)?);
    }
    let mut settings = Settings::new(args.duration, args.step);
    settings.tolerances = Tolerances { relative: args.rtol, absolute: args.atol };
    settings.fall_lean = args.fall_lean;
    settings.steer_limit = args.steer_limit;
    let start = args.start.start(&equations)?;
    let trajectory = simulate(&mut equations, &start, &loads, &settings).map_err(|e| e.to_string())?;
    if let Some(path) = &args.plot {
        let title = format!("{}: {} m/s", args.start.source.model, args.start.speed);
        let roles = equations.model.roles;
        let angles: Vec<&str> = roles.lean.into_iter().chain(roles.steer).collect();
        plot::time_series(path, &title, &trajectory, &angles)?;
    }
    if args.json {
        return print_json(&to_json(&trajectory));
    }
    if args.csv {
        print_csv(&trajectory);
        return Ok(());
    }
    print_table(&trajectory);
    Ok(())
}

fn summary_lines(t: &Trajectory) -> Vec<String> {
    let s = &t.summary;
    let mut lines = vec![match (s.fall_time, s.fall_cause) {
        (Some(at), Some(FallCause::Steer)) => format!(
            "fell over: yes, |steer| reached {:.4} rad at t = {at:.6} s: the front wheel turned across the bicycle",
            s.steer_limit
        ),
        (Some(at), _) => format!("fell over: yes, |lean| reached {:.4} rad at t = {at:.6} s", s.fall_lean),
        (None, _) => format!(
            "fell over: no (|lean| stayed below {:.4} rad and |steer| below {:.4} rad)",
            s.fall_lean, s.steer_limit
        ),
    }];
    lines.push(format!("end time: {} s", s.end_time));
    lines.push(format!("max constraint residual: {:.3e} m", s.max_constraint_residual));
    let work = if s.inputs_applied { " (the inputs do work)" } else { "" };
    let relative = match (s.relative_energy_drift, &s.relative_energy_drift_unavailable) {
        (Some(r), _) => format!(", {r:.3e} of the initial kinetic energy"),
        (None, reason) => format!(", {}", reason.as_deref().unwrap_or_default()),
    };
    lines.push(format!("energy drift: {:.3e} J{relative}{work}", s.energy_drift));
    lines.push(format!("tolerances: relative {:e}, absolute {:e}", s.tolerances.relative, s.tolerances.absolute));
    lines.push(format!(
        "steps: {} accepted, {} rejected, {} evaluations (Dormand–Prince 8(5,3))",
        s.statistics.accepted_steps, s.statistics.rejected_steps, s.statistics.evaluations
    ));
    lines
}

fn to_json(t: &Trajectory) -> Value {
    let mut map: Map<String, Value> = t.columns.iter().map(|c| (c.name.clone(), json!(c.values))).collect();
    let units: Map<String, Value> = t.columns.iter().map(|c| (c.name.clone(), json!(c.unit))).collect();
    map.insert("units".into(), Value::Object(units));
    map.insert("summary".into(), json!(t.summary));
    Value::Object(map)
}

/// The shortest text that reads back as `x`, with an exponent where plain digits would be long.
fn number(x: f64) -> String {
    if x != 0.0 && !(1e-5..1e16).contains(&x.abs()) { format!("{x:e}") } else { x.to_string() }
}

fn print_csv(t: &Trajectory) {
    let names: Vec<&str> = t.columns.iter().map(|c| c.name.as_str()).collect();
    outln!("{}", names.join(","));
    let rows = t.columns.first().map_or(0, |c| c.values.len());
    for i in 0..rows {
        let cells: Vec<String> = t.columns.iter().map(|c| number(c.values[i])).collect();
        outln!("{}", cells.join(","));
    }
    let units: Vec<String> = t.columns.iter().map(|c| format!("{} {}", c.name, c.unit)).collect();
    outln!("# units: {}", units.join(", "));
    for line in summary_lines(t) {
        outln!("# {line}");
    }
}

fn print_table(t: &Trajectory) {
    let titles: Vec<String> = t.columns.iter().map(|c| format!("{} ({})", c.name, c.unit)).collect();
    let widths: Vec<usize> = titles.iter().map(|h| h.chars().count().max(11) + 2).collect();
    let header: Vec<String> = titles.iter().zip(&widths).map(|(h, &w)| format!("{h:>w$}")).collect();
    outln!("{}", header.join(""));
    let rows = t.columns.first().map_or(0, |c| c.values.len());
    for i in 0..rows {
        let cells: Vec<String> =
            t.columns.iter().zip(&widths).map(|(c, &w)| format!("{:>w$.6}", c.values[i])).collect();
        outln!("{}", cells.join(""));
    }
    outln!();
    for line in summary_lines(t) {
        outln!("{line}");
    }
}
