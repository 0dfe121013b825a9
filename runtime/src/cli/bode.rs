//! `bikedyn bode`: the transfer function from an input to a coordinate, and its frequency
//! response.

use std::path::PathBuf;

use bikedyn::control::feedback::canonical_input;
use bikedyn::control::log_spaced;
use serde_json::json;

use super::source::Source;
use super::speed::parse_speed;
use super::{plot, print_json};

#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub source: Source,
    /// The speed, e.g. 10km/h, 2.78m/s, 6mph (bare numbers are m/s)
    #[arg(long, value_name = "SPEED", value_parser = parse_speed)]
    pub speed: f64,
    /// The input, e.g. steer_torque (see `bikedyn models`)
    #[arg(long, value_name = "INPUT")]
    pub input: String,
    /// The canonical coordinate whose response is sought, e.g. lean
    #[arg(long, value_name = "COORDINATE")]
    pub output: String,
    /// Angular frequencies START:STOP:N in rad/s, N points evenly spaced in log ω
    #[arg(long, value_name = "START:STOP:N", default_value = "0.1:100:200", allow_hyphen_values = true)]
    pub frequencies: String,
    /// Print JSON: {"speed", "input", "output", "numerator", "denominator" (descending powers
    /// of s, the denominator monic), "zeros", "poles" ([re, im] pairs), "frequencies",
    /// "magnitude", "magnitude_db", "phase_deg"}
    #[arg(long)]
    pub json: bool,
    /// Also draw the Bode diagram (magnitude in dB and phase against log ω) as SVG
    #[arg(long, value_name = "FILE.svg")]
    pub plot: Option<PathBuf>,
}

/// `START:STOP:N` of `--frequencies`.
fn frequencies(text: &str) -> Result<Vec<f64>, String> {
    let fail = |why: String| format!("--frequencies `{text}`: {why}");
    let parts: Vec<&str> = text.split(':').map(str::trim).collect();
    let [start, stop, count] = parts.as_slice() else {
        return Err(fail("expected START:STOP:N (rad/s, rad/s, a number of points), e.g. 0.1:100:200".into()));
    };
    let number = |s: &str| s.parse::<f64>().map_err(|_| fail(format!("`{s}` is not a number")));
    let count = count.parse::<usize>().map_err(|_| fail(format!("`{count}` is not a whole number of points")))?;
    log_spaced(number(start)?, number(stop)?, count).map_err(|e| fail(e.to_string()))
}

pub fn run(args: &Args) -> Result<(), String> {
    let omegas = frequencies(&args.frequencies)?;
    let design = args.source.load()?;
    let model = design.model();
    let (_, row) = canonical_input(model, &args.input).map_err(|e| format!("--input {e}"))?;
    let output = model.canonical_index(&args.output).ok_or_else(|| {
        format!(
            "--output `{}` is not a canonical coordinate of `{}` (they are: {})",
            args.output,
            model.name,
            model.coordinates.join(", ")
        )
    })?;
    let transfer = design.transfer_function(args.speed, row, output).map_err(|e| e.to_string())?;
    let response = transfer.response(&omegas);
    if let Some(path) = &args.plot {
        let title =
            format!("{} → {} of {} ({}) at {} m/s", args.input, args.output, model.name, design.source(), args.speed);
        plot::bode(path, &title, &response.frequencies, &response.magnitude_db, &response.phase_deg)?;
    }
    let pairs = |roots: &[(f64, f64)]| roots.iter().map(|&(re, im)| [re, im]).collect::<Vec<_>>();
    if args.json {
        return print_json(&json!({
            "speed": args.speed,
            "input": args.input,
            "output": args.output,
            "numerator": transfer.numerator,
            "denominator": transfer.denominator,
            "zeros": pairs(&transfer.zeros),
            "poles": pairs(&transfer.poles),
            "frequencies": response.frequencies,
            "magnitude": response.magnitude,
            "magnitude_db": response.magnitude_db,
            "phase_deg": response.phase_deg,
        }));
    }
    let polynomial = |c: &[f64]| {
        let degree = c.len().saturating_sub(1);
        let terms: Vec<String> = c.iter().enumerate().map(|(k, a)| format!("{a:+.6e} s^{}", degree - k)).collect();
        if terms.is_empty() { "0".to_string() } else { terms.join(" ") }
    };
    let roots = |r: &[(f64, f64)]| r.iter().map(|&(re, im)| format!("{re:.4}{im:+.4}i")).collect::<Vec<_>>().join(", ");
    outln!(
        "{} → {} of {} ({}) at {} m/s: X(s) = N(s) / D(s)",
        args.input,
        args.output,
        model.name,
        design.source(),
        args.speed
    );
    outln!("  N(s) = {}", polynomial(&transfer.numerator));
    outln!("  D(s) = {}", polynomial(&transfer.denominator));
    outln!("  zeros: {}", roots(&transfer.zeros));
    outln!("  poles: {}", roots(&transfer.poles));
    outln!("{:>14} {:>16} {:>12} {:>12}", "ω (rad/s)", "|X|", "|X| (dB)", "phase (°)");
    for k in 0..response.frequencies.len() {
        outln!(
            "{:>14.6} {:>16.6e} {:>12.4} {:>12.4}",
            response.frequencies[k],
            response.magnitude[k],
            response.magnitude_db[k],
            response.phase_deg[k]
        );
    }
    Ok(())
}
