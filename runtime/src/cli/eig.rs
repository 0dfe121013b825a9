//! `bikedyn eig`: eigenvalues against forward speed.

use std::path::{Path, PathBuf};

use bikedyn::analysis::{self, CharacteristicPolynomial, Eigenvalue, Mode, SpeedGrid};
use serde_json::json;

use super::plot;
use super::print_json;
use bikedyn::Design;

use super::source::Source;

/// Speeds at which the plot evaluates the eigenvalues, so that its curves are smooth
/// whatever the step of `--speeds`.
const PLOT_SPEEDS: usize = 501;

#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub source: Source,
    /// Speeds START:STOP:STEP in m/s (STOP included when it falls on the grid; negative
    /// speeds are riding backwards)
    #[arg(long, value_name = "START:STOP:STEP", default_value = "0:10:1", allow_hyphen_values = true)]
    pub speeds: String,
    /// Print JSON: {"speeds": [v, ...], "eigenvalues": [[[re, im], ...], ...]}
    #[arg(long, conflicts_with = "csv")]
    pub json: bool,
    /// Print CSV: speed, then re and im of each eigenvalue
    #[arg(long)]
    pub csv: bool,
    /// Also draw the eigenvalues over the range of --speeds (Meijaard et al. 2007,
    /// Fig. 3) as SVG: real parts solid, imaginary parts dashed, the self-stable range shaded
    #[arg(long, value_name = "FILE.svg")]
    pub plot: Option<PathBuf>,
}

pub fn run(args: &Args) -> Result<(), String> {
    let design = args.source.load()?;
    let speeds = args.speeds.parse::<SpeedGrid>().map_err(|e| format!("--speeds `{}`: {e}", args.speeds))?.speeds();
    let polynomial = design.polynomial();
    let table: Vec<Vec<Eigenvalue>> = polynomial.sweep(&speeds);
    if let Some(path) = &args.plot {
        draw(path, &design, polynomial, &speeds)?;
    }
    if args.json {
        let eigenvalues: Vec<Vec<[f64; 2]>> =
            table.iter().map(|row| row.iter().map(|&(re, im)| [re, im]).collect()).collect();
        return print_json(&json!({ "speeds": speeds, "eigenvalues": eigenvalues }));
    }
    if args.csv {
        let n = table.first().map_or(0, Vec::len);
        let header: Vec<String> = (1..=n).flat_map(|k| [format!("re{k}_per_s"), format!("im{k}_per_s")]).collect();
        println!("speed_m_per_s,{}", header.join(","));
        for (v, row) in speeds.iter().zip(&table) {
            let cells: Vec<String> = row.iter().flat_map(|(re, im)| [re.to_string(), im.to_string()]).collect();
            println!("{v},{}", cells.join(","));
        }
        return Ok(());
    }
    println!("Eigenvalues (1/s) of {} ({}), sorted by real part:", design.model().name, design.source());
    print_table(&speeds, &table);
    Ok(())
}

/// Plots the eigenvalues of `design` from the first to the last of `speeds`.
fn draw(path: &Path, design: &Design, polynomial: &CharacteristicPolynomial, speeds: &[f64]) -> Result<(), String> {
    let (first, last) = match speeds {
        [first, .., last] if *last > 0.0 => (*first, *last),
        [_, _, ..] => {
            return Err("--plot shades the self-stable speeds from 0 m/s on: --speeds must end above 0".to_string());
        }
        _ => return Err("--plot needs a range of speeds: --speeds START:STOP:STEP with STOP > START".to_string()),
    };
    let stability = polynomial.stability(last).map_err(|e| e.to_string())?;
    let plotted: Vec<f64> =
        (0..PLOT_SPEEDS).map(|i| first + (last - first) * i as f64 / (PLOT_SPEEDS - 1) as f64).collect();
    let modes: Vec<Vec<Mode>> = plotted
        .iter()
        .zip(polynomial.sweep(&plotted))
        .map(|(&v, eigenvalues)| analysis::named_modes(design.canonical(), v, &eigenvalues))
        .collect();
    let title = format!("Eigenvalues of the {} model ({})", design.model().name, design.source());
    plot::eigenvalues(path, &title, &plotted, &modes, &stability)
}

/// Speeds and eigenvalues as a fixed-width table.
pub fn print_table(speeds: &[f64], table: &[Vec<Eigenvalue>]) {
    println!("{:>9}  eigenvalues", "v (m/s)");
    for (v, row) in speeds.iter().zip(table) {
        let cells: Vec<String> = row
            .iter()
            .map(
                |&(re, im)| {
                    if im == 0.0 { format!("{re:>10.4}          ") } else { format!("{re:>10.4} {:>+8.4}i", im) }
                },
            )
            .collect();
        println!("{v:>9.3}  {}", cells.join(" "));
    }
}
