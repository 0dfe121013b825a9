//! `bikedyn sweep`: a parametric study (Moore & Hubbard 2008) of the weave and capsize
//! speeds as one input varies.

use std::io::IsTerminal;
use std::path::PathBuf;

use bikedyn::models;
use bikedyn::study::{Baseline, MAX_POINTS, Study, StudyPoint, Sweep};
use indicatif::{ProgressBar, ProgressStyle};
use serde_json::json;

use super::plot;
use super::print_json;
use super::source::{Source, load_geometry};
use super::speed::SpeedRange;

/// Sweeps with more points than this show a progress bar (when stderr is a terminal).
const PROGRESS_MIN_POINTS: usize = 50;

#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub source: Source,
    /// Quantity to vary: with --geometry an input key as in the file, bare where unique
    /// (`trail`) or with its table (`rider.mass`); otherwise a model parameter (`c`)
    #[arg(long, value_name = "NAME")]
    pub vary: String,
    /// First value (in the quantity's unit: m, kg, kg/m^3, geometry angles in degrees,
    /// benchmark angles in rad)
    #[arg(long, value_name = "A", allow_negative_numbers = true)]
    pub from: f64,
    /// Last value
    #[arg(long, value_name = "B", allow_negative_numbers = true)]
    pub to: f64,
    /// Number of values, evenly spaced from A to B, both included (at least 2)
    #[arg(long, value_name = "N", value_parser = parse_point_count, allow_negative_numbers = true)]
    pub steps: usize,
    #[command(flatten)]
    pub speeds: SpeedRange,
    /// Print JSON: {"parameter": NAME, "unit": .., "nominal": .., "rows": [{"value": x,
    /// "weave_speed": m/s or null, "capsize_speed": m/s or null, "stable_intervals": [[lo, hi],
    /// ..], "error": ".." (invalid points only), "warnings": [..] (when any)}, ..]}
    #[arg(long, conflicts_with = "csv")]
    pub json: bool,
    /// Print CSV: value, weave and capsize speed (m/s, empty when none), the stable intervals
    /// (`lo..hi`, space-separated) and the error of an invalid point
    #[arg(long)]
    pub csv: bool,
    /// Also draw weave and capsize speed against the value, the stable band shaded, as SVG
    #[arg(long, value_name = "FILE.svg")]
    pub plot: Option<PathBuf>,
}

/// The number of values of a sweep.
fn parse_point_count(text: &str) -> Result<usize, String> {
    text.trim()
        .parse::<usize>()
        .ok()
        .filter(|count| (2..=MAX_POINTS).contains(count))
        .ok_or_else(|| format!("`{text}` is not a number of points: expected a whole number from 2 to {MAX_POINTS}"))
}

/// The most work one sweep may ask for: points × highest speed analysed (m/s), as the cost of
/// a point's critical speeds grows with the speed range. 5·10⁵ admits 25 000 points to the
/// default 20 m/s, or 50 to 10 000 m/s, each about a second's work on two cores.
const MAX_POINT_SPEEDS: f64 = 5e5;

pub fn run(args: &Args) -> Result<(), String> {
    if !args.source.gain.is_empty() {
        return Err("--gain: sweep varies the hands-free bicycle; for a closed loop use eig, stability or control at \
                    each design"
            .to_string());
    }
    let work = args.steps as f64 * args.speeds.max_speed;
    if work > MAX_POINT_SPEEDS {
        return Err(format!(
            "--steps {} up to --max-speed {} m/s is {work:e} point·m/s of work, more than the cap of \
             {MAX_POINT_SPEEDS:e}: use fewer steps or a lower --max-speed",
            args.steps, args.speeds.max_speed
        ));
    }
    let sweep =
        Sweep::evenly_spaced(args.from, args.to, args.steps, args.speeds.max_speed).map_err(|e| e.to_string())?;
    let study = match &args.source.geometry {
        Some(path) => {
            let model = models::find(&args.source.model).map_err(|e| e.to_string())?;
            Study::new(model, Baseline::Geometry(Box::new(load_geometry(path)?)), &args.vary)
        }
        None => {
            let design = args.source.load()?;
            Study::new(design.model(), Baseline::Parameters(design.parameters().clone()), &args.vary)
        }
    }
    .map_err(|e| e.to_string())?;

    let progress = if std::io::stderr().is_terminal() && sweep.values().len() > PROGRESS_MIN_POINTS {
        ProgressBar::new(sweep.values().len() as u64).with_style(
            ProgressStyle::with_template("{bar:40} {pos}/{len} points, {eta} left").map_err(|e| e.to_string())?,
        )
    } else {
        ProgressBar::hidden()
    };
    let points = study.run(&sweep, || progress.inc(1));
    progress.finish_and_clear();

    if let Some(path) = &args.plot {
        let title = format!("Self-stable speeds against {} ({})", study.label(), study.source());
        plot::study(path, &title, &study, &points, sweep.max_speed())?;
    }
    if args.json {
        return print_json(&json!({
            "parameter": study.parameter(),
            "unit": study.unit(),
            "nominal": study.nominal_value(),
            "rows": points,
        }));
    }
    if args.csv {
        print_csv(&study, &points);
    } else {
        print_table(&study, &points);
    }
    Ok(())
}

/// The stable intervals as `[lo, hi]` (table) or `lo..hi` (CSV) speeds in m/s.
fn intervals_text(point: &StudyPoint, format: fn(f64, f64) -> String, separator: &str) -> String {
    let intervals = point.stability().map(|s| s.stable_intervals.as_slice()).unwrap_or_default();
    intervals.iter().map(|&(lower, upper)| format(lower, upper)).collect::<Vec<_>>().join(separator)
}

fn print_csv(study: &Study, points: &[StudyPoint]) {
    outln!("{},weave_speed_m_per_s,capsize_speed_m_per_s,stable_intervals_m_per_s,error", study.parameter());
    let number = |v: Option<f64>| v.map_or(String::new(), |v| v.to_string());
    for point in points {
        let error = point
            .outcome
            .as_ref()
            .err()
            .map_or(String::new(), |e| format!("\"{}\"", e.to_string().replace('"', "\"\"")));
        outln!(
            "{},{},{},{},{error}",
            point.value,
            number(point.weave_speed()),
            number(point.capsize_speed()),
            intervals_text(point, |lower, upper| format!("{lower}..{upper}"), " ")
        );
    }
}

fn print_table(study: &Study, points: &[StudyPoint]) {
    outln!(
        "Weave and capsize speeds of {} as {} varies (nominal {} {}):",
        study.source(),
        study.parameter(),
        study.nominal_value(),
        study.unit()
    );
    let value_header = format!("{} ({})", study.parameter(), study.unit());
    outln!("{value_header:>24} {:>12} {:>14}  stable intervals (m/s)", "weave (m/s)", "capsize (m/s)");
    let number = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.4}"));
    for point in points {
        let rest = match &point.outcome {
            Ok(_) => intervals_text(point, |lower, upper| format!("[{lower:.4}, {upper:.4}]"), ", "),
            Err(error) => format!("invalid: {error}"),
        };
        outln!(
            "{:>24} {:>12} {:>14}  {rest}",
            format!("{:.6}", point.value),
            number(point.weave_speed()),
            number(point.capsize_speed())
        );
        for warning in &point.warnings {
            outln!("{:>24} warning: {warning}", "");
        }
    }
}
