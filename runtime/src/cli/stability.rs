//! `bikedyn stability`: critical speeds, the self-stable range, and the speed check.

use bikedyn::analysis::{self, Stability};
use bikedyn::models;
use bikedyn::params::library;
use serde_json::{Value, json};

use std::path::{Path, PathBuf};

use bikedyn::Design;
use bikedyn::params::measured::Measurements;
use bikedyn::uncertainty::{
    CriticalSpeedUncertainty, MonteCarlo, MonteCarloSummary, SpeedUncertainty, UncertainInputs, UncertaintyError,
};
use indicatif::{ProgressBar, ProgressStyle};
use std::io::IsTerminal;

use super::batch::{Batch, Columns};
use super::output::{self, print_json};
use super::source::{Source, load_geometry};
use super::speed::{SpeedRange, parse_speed};

#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub source: Source,
    #[command(flatten)]
    pub speeds: SpeedRange,
    /// Is this speed self-stable? e.g. 10km/h, 2.5m/s, 6mph (bare numbers are m/s); the
    /// analysis extends to it when it is above --max-speed
    #[arg(long, value_name = "SPEED", value_parser = parse_speed, allow_negative_numbers = true)]
    pub check_speed: Option<f64>,
    /// With --check-speed: check every usable bicycle of the library
    #[arg(long, requires = "check_speed", conflicts_with_all = ["params", "bicycle", "geometry"])]
    pub all_bicycles: bool,
    /// Print JSON (speeds in m/s); with --batch `{"rows": [...]}`
    #[arg(long, conflicts_with = "csv")]
    pub json: bool,
    /// The critical speeds of many designs: a CSV file (or `-` for standard input) with a
    /// header naming the columns — every parameter of the model, or geometry inputs that
    /// override those of the --geometry file — and a design a row. Prints, in input order,
    /// each row's inputs, then weave_speed, capsize_speed, weave_birth_speed (m/s; empty
    /// where there is none), self_stable_at (with --check-speed) and error (empty, or why
    /// the row is not a design; an invalid row does not stop the batch)
    #[arg(long, value_name = "FILE.csv", conflicts_with_all = ["params", "bicycle", "all_bicycles"])]
    pub batch: Option<PathBuf>,
    /// With --batch: print CSV (the default)
    #[arg(long, requires = "batch")]
    pub csv: bool,
    /// With --batch: leave out the CSV header line, for outputs of parts of a file that are
    /// concatenated
    #[arg(long, requires = "batch")]
    pub no_header: bool,
    /// The weave and capsize speeds with their standard uncertainties, by first-order
    /// propagation through exact derivatives: from the `±` values of the parameter file or
    /// library bicycle (independent), or from the raw measurements of --measured (correlated)
    #[arg(long, conflicts_with_all = ["batch", "check_speed"])]
    pub uncertainty: bool,
    /// With --uncertainty: also sample the inputs N times (normal, independent; 1 to
    /// 100000) and give the mean, standard deviation and 5th and 95th percentiles of each speed
    #[arg(long, value_name = "N", requires = "uncertainty")]
    pub monte_carlo: Option<usize>,
    /// With --monte-carlo: the seed of the samples (default 0); a seed gives the same result
    /// on any number of threads
    #[arg(long, value_name = "S", requires = "monte_carlo")]
    pub seed: Option<u64>,
}

fn analyse(design: &Design, max_speed: f64) -> Result<Stability, String> {
    design.polynomial().stability(max_speed).map_err(|e| e.to_string())
}

pub(super) fn range_text(s: &Stability) -> String {
    match s.stable_range {
        Some((lo, Some(hi))) => {
            format!("self-stable from {lo:.4} m/s ({:.1} km/h) to {hi:.4} m/s ({:.1} km/h)", lo * 3.6, hi * 3.6)
        }
        Some((lo, None)) => {
            format!("self-stable from {lo:.4} m/s ({:.1} km/h) up to the highest speed considered", lo * 3.6)
        }
        None => "not self-stable at any speed considered".to_string(),
    }
}

fn check_json(s: &Stability, speed: f64) -> serde_json::Map<String, Value> {
    let c = s.at(speed);
    let mut map = serde_json::Map::new();
    map.insert("self_stable".into(), json!(c.self_stable));
    map.insert("weave_speed".into(), json!(s.weave_speed));
    map.insert("capsize_speed".into(), json!(s.capsize_speed));
    map.insert("below_weave_by".into(), json!(c.below_weave_by));
    map
}

/// The answer to the speed check; `closed_loop` when feedback (`--gain`) does the balancing.
fn check_sentence(s: &Stability, speed: f64, closed_loop: bool) -> String {
    let c = s.at(speed);
    let at = format!("{speed:.3} m/s ({:.1} km/h)", speed * 3.6);
    match (c.self_stable, c.below_weave_by, c.above_capsize_by.and(s.capsize_speed)) {
        (true, _, _) if closed_loop => format!("Yes: at {at} this bicycle balances with the feedback given."),
        (true, _, _) => format!("Yes: at {at} this bicycle balances itself (hands free)."),
        (false, Some(d), _) => {
            format!("No: {at} is {d:.3} m/s ({:.1} km/h) below the weave speed, where self-stability begins.", d * 3.6)
        }
        (false, None, Some(cap)) => format!(
            "No: {at} is above the capsize speed {cap:.3} m/s: a slow fall (capsize) must be corrected by the rider."
        ),
        (false, _, _) => format!("No: at {at} this bicycle is not self-stable."),
    }
}

pub fn run(args: &Args) -> Result<(), String> {
    // clap makes --all-bicycles require --check-speed.
    if let Some(speed) = args.check_speed.filter(|_| args.all_bicycles) {
        return all_bicycles(args, speed);
    }
    if let Some(path) = &args.batch {
        return batch(args, path);
    }
    let design = args.source.load()?;
    let s = analyse(&design, analysed_up_to(args))?;
    if let Some(speed) = args.check_speed {
        if args.json {
            let mut map = check_json(&s, speed);
            map.insert("speed".into(), json!(speed));
            return print_json(&Value::Object(map));
        }
        outln!("{}", check_sentence(&s, speed, !design.feedback().is_empty()));
        outln!("{} ({}) is {}.", design.model().name, design.source(), range_text(&s));
        return Ok(());
    }
    let uncertainty = args.uncertainty.then(|| uncertainty(args, &design)).transpose()?;
    if args.json {
        let mut json = serde_json::to_value(&s).map_err(|e| e.to_string())?;
        if let (Some(found), Some(object)) = (&uncertainty, json.as_object_mut()) {
            object.insert("uncertainty".into(), uncertainty_json(found));
        }
        return print_json(&json);
    }
    print_stability(&design, &s, uncertainty.as_ref());
    Ok(())
}

/// What `--uncertainty` (and `--monte-carlo`) found.
struct Uncertainty {
    first_order: CriticalSpeedUncertainty,
    monte_carlo: Option<MonteCarloSummary>,
}

/// Samples from which a progress bar is shown on a terminal.
const PROGRESS_MIN_SAMPLES: usize = 2000;

fn uncertainty(args: &Args, design: &Design) -> Result<Uncertainty, String> {
    let inputs = match &args.source.measured {
        Some(path) => {
            Measurements::from_file(path).and_then(UncertainInputs::from_measurements).map_err(|e| e.to_string())?
        }
        None => UncertainInputs::from_parameter_set(design.model(), design.parameters()).map_err(|e| match e {
            UncertaintyError::NoUncertainty { .. } => format!("{e}; {}", sources_with_uncertainty()),
            e => e.to_string(),
        })?,
    };
    let max_speed = analysed_up_to(args);
    let first_order = design.critical_speed_uncertainty(&inputs.covariance(), max_speed).map_err(|e| e.to_string())?;
    let monte_carlo = match args.monte_carlo {
        Some(samples) => {
            let plan = MonteCarlo { samples, seed: args.seed.unwrap_or(0) };
            let progress = if std::io::stderr().is_terminal() && samples >= PROGRESS_MIN_SAMPLES {
                ProgressBar::new(samples as u64).with_style(
                    ProgressStyle::with_template("{bar:40} {pos}/{len} samples, {eta} left")
                        .map_err(|e| e.to_string())?,
                )
            } else {
                ProgressBar::hidden()
            };
            let summary = design.monte_carlo(&inputs, plan, max_speed, &|| progress.inc(1));
            progress.finish_and_clear();
            Some(summary.map_err(|e| e.to_string())?)
        }
        None => None,
    };
    Ok(Uncertainty { first_order, monte_carlo })
}

/// Where uncertainties come from, with the library bicycles that carry some.
fn sources_with_uncertainty() -> String {
    let carrying: Vec<&str> = library::entries()
        .into_iter()
        .filter(|entry| entry.valid.is_ok())
        .filter(|entry| library::bicycle(entry.name).is_ok_and(|set| set.uncertainties().any(|(_, std)| std > 0.0)))
        .map(|entry| entry.name)
        .collect();
    format!(
        "so do raw measurements (--measured FILE) and these library bicycles (--bicycle NAME): {}",
        carrying.join(", ")
    )
}

fn uncertainty_json(found: &Uncertainty) -> Value {
    let contributors = |speed: &Option<SpeedUncertainty>| {
        speed
            .as_ref()
            .map_or(Vec::new(), |speed| speed.contributors.iter().map(|(name, share)| json!([name, share])).collect())
    };
    let weave = &found.first_order.weave;
    let capsize = &found.first_order.capsize;
    json!({
        "weave_speed_std": weave.as_ref().map(|speed| speed.std),
        "capsize_speed_std": capsize.as_ref().map(|speed| speed.std),
        "largest_contributors": contributors(weave),
        "capsize_largest_contributors": contributors(capsize),
        "monte_carlo": found.monte_carlo.as_ref().map(|summary| json!(summary)),
    })
}

/// `value ± std` with the digits the uncertainty supports: the uncertainty to two significant
/// digits when they read below 30, else to one, and the value to the same decimal.
pub(super) fn with_uncertainty(value: f64, std: f64) -> String {
    if !(std > 0.0 && std.is_finite()) {
        return format!("{value:.6} ± 0");
    }
    let exponent = std.log10().floor() as i32;
    let leading = std / 10f64.powi(exponent - 1);
    let significant = if leading.round() < 30.0 { 2 } else { 1 };
    let decimals = (significant - 1 - exponent).max(0) as usize;
    format!("{value:.decimals$} ± {std:.decimals$}")
}

fn print_uncertainty(found: &Uncertainty) {
    for (what, speed) in [("weave", &found.first_order.weave), ("capsize", &found.first_order.capsize)] {
        let Some(speed) = speed else { continue };
        let shares: Vec<String> =
            speed.contributors.iter().take(5).map(|(name, share)| format!("{name} {:.0} %", 100.0 * share)).collect();
        if !shares.is_empty() {
            outln!("  {what} speed's variance: {}", shares.join(", "));
        }
    }
    let Some(summary) = &found.monte_carlo else { return };
    outln!("  Monte Carlo, {} samples (seed {}):", summary.samples, summary.seed);
    for (what, statistics) in [("weave speed  ", &summary.weave_speed), ("capsize speed", &summary.capsize_speed)] {
        match statistics {
            Some(s) => outln!(
                "    {what}  mean {:.4} m/s, std {:.4} m/s, 5–95 % {:.4}–{:.4} m/s ({} samples)",
                s.mean,
                s.std,
                s.p5,
                s.p95,
                s.samples
            ),
            None => outln!("    {what}  in no sample"),
        }
    }
    let percent = |fraction: f64| 100.0 * fraction;
    outln!(
        "    no self-stable range in {:.2} % of the samples, no capsize speed in range in {:.2} %, invalid parameters in {:.2} %",
        percent(summary.no_stable_range_fraction),
        percent(summary.no_capsize_fraction),
        percent(summary.invalid_fraction)
    );
}

fn print_stability(design: &Design, s: &Stability, uncertainty: Option<&Uncertainty>) {
    let speed = |v: Option<f64>| v.map_or("none".to_string(), |v| format!("{v:.6} m/s ({:.2} km/h)", v * 3.6));
    let uncertain = |v: Option<f64>, found: Option<&SpeedUncertainty>| match found {
        Some(found) => format!(
            "{} m/s ({} km/h)",
            with_uncertainty(found.speed, found.std),
            with_uncertainty(3.6 * found.speed, 3.6 * found.std)
        ),
        None => speed(v),
    };
    let first_order = uncertainty.map(|found| &found.first_order);
    outln!("{} ({}):", design.model().name, design.source());
    outln!("  weave speed        {}", uncertain(s.weave_speed, first_order.and_then(|u| u.weave.as_ref())));
    outln!("  capsize speed      {}", uncertain(s.capsize_speed, first_order.and_then(|u| u.capsize.as_ref())));
    outln!("  weave born at      {}", speed(s.weave_birth_speed));
    outln!("  {}", range_text(s));
    if s.stable_intervals.len() > 1 {
        let list: Vec<String> = s.stable_intervals.iter().map(|(lo, hi)| format!("[{lo:.4}, {hi:.4}]")).collect();
        outln!("  stable intervals   {} m/s", list.join(", "));
    }
    if let Some(found) = uncertainty {
        print_uncertainty(found);
    }
}

/// The highest speed to analyse: --max-speed, or the checked speed when that is higher.
fn analysed_up_to(args: &Args) -> f64 {
    args.check_speed.map_or(args.speeds.max_speed, |speed| speed.max(args.speeds.max_speed))
}

fn all_bicycles(args: &Args, speed: f64) -> Result<(), String> {
    let model = models::find(&args.source.model).map_err(|e| e.to_string())?;
    let mut rows = Vec::new();
    for entry in library::entries().into_iter().filter(|e| e.valid.is_ok()) {
        let parameters = library::bicycle(entry.name).map_err(|e| e.to_string())?;
        let d = args.source.design(model, parameters)?;
        rows.push((entry.name, analyse(&d, analysed_up_to(args))?));
    }
    if args.json {
        let bicycles: Vec<Value> = rows
            .iter()
            .map(|(name, s)| {
                let mut map = check_json(s, speed);
                map.insert("name".into(), json!(name));
                Value::Object(map)
            })
            .collect();
        return print_json(&json!({ "speed": speed, "bicycles": bicycles }));
    }
    outln!("Is {speed:.3} m/s ({:.1} km/h) self-stable?", speed * 3.6);
    outln!("{:<22} {:>12} {:>14} {:>15}  self-stable", "bicycle", "weave (m/s)", "capsize (m/s)", "below weave by");
    let number = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.3}"));
    for (name, s) in &rows {
        let c = s.at(speed);
        outln!(
            "{name:<22} {:>12} {:>14} {:>15}  {}",
            number(s.weave_speed),
            number(s.capsize_speed),
            number(c.below_weave_by),
            if c.self_stable { "yes" } else { "no" }
        );
    }
    Ok(())
}

fn batch(args: &Args, path: &Path) -> Result<(), String> {
    let columns = match &args.source.geometry {
        Some(base) => Columns::Geometry(Box::new(load_geometry(base)?)),
        None => Columns::Parameters,
    };
    Batch {
        model: args.source.model()?,
        columns,
        strictness: args.source.strictness(),
        feedback: args.source.feedback(args.source.model()?)?,
        max_speed: analysed_up_to(args),
        check_speed: args.check_speed,
        json: args.json.then(output::json_layout),
        header: !args.no_header,
        path,
    }
    .run()
}

/// The main job: the benchmark bicycle's stable range and eigenvalue table.
pub fn summary() -> Result<(), String> {
    let source = Source {
        model: models::DEFAULT_MODEL.to_string(),
        params: None,
        bicycle: None,
        geometry: None,
        measured: None,
        strict: false,
        gain: Vec::new(),
    };
    let design = source.load()?;
    let s = analyse(&design, analysis::DEFAULT_MAX_SPEED)?;
    outln!("The Meijaard et al. (2007) benchmark bicycle, linearised Whipple model:");
    print_stability(&design, &s, None);
    outln!();
    let speeds: Vec<f64> = (0..=10).map(f64::from).collect();
    let table = design.polynomial().sweep(&speeds);
    outln!("Eigenvalues (1/s):");
    super::eig::print_table(&speeds, &table);
    Ok(())
}
