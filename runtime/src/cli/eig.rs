//! `bikedyn eig`: eigenvalues, and optionally eigenvectors, against forward speed.

use std::path::{Path, PathBuf};

use bikedyn::analysis::{self, CharacteristicPolynomial, Eigenvalue, Mode, ModeName, ModeShape, SpeedGrid};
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
    /// Also give each eigenvalue's eigenvector (mode shape): the complex amplitude of every
    /// coordinate, scaled so that the largest has modulus 1 and phase 0. JSON: a key
    /// "eigenvectors": [[[[re, im], ...], ...], ...] by speed, eigenvalue (in the order of
    /// "eigenvalues") and coordinate; CSV: columns v<k>_<coordinate>_re and _im for
    /// eigenvalue k after the eigenvalues; table: under each speed's row a line per
    /// eigenvalue with modulus∠phase (degrees) of each coordinate
    #[arg(long)]
    pub vectors: bool,
    /// Also draw the modulus and phase of lean and steer in the weave, capsize and caster
    /// modes over the range of --speeds as SVG
    #[arg(long, value_name = "FILE.svg")]
    pub plot_modes: Option<PathBuf>,
}

pub fn run(args: &Args) -> Result<(), String> {
    let design = args.source.load()?;
    let speeds = args.speeds.parse::<SpeedGrid>().map_err(|e| format!("--speeds `{}`: {e}", args.speeds))?.speeds();
    let polynomial = design.polynomial();
    let table: Vec<Vec<Eigenvalue>> = polynomial.sweep(&speeds);
    if let Some(path) = &args.plot {
        draw(path, &design, polynomial, &speeds)?;
    }
    if let Some(path) = &args.plot_modes {
        draw_modes(path, &design, polynomial, &speeds)?;
    }
    let shapes = if args.vectors { Some(shape_table(&design, &speeds, &table)?) } else { None };
    let coordinates = &design.canonical().coordinates;
    if args.json {
        let eigenvalues: Vec<Vec<[f64; 2]>> =
            table.iter().map(|row| row.iter().map(|&(re, im)| [re, im]).collect()).collect();
        return print_json(&match &shapes {
            None => json!({ "speeds": speeds, "eigenvalues": eigenvalues }),
            Some(shapes) => {
                let eigenvectors: Vec<Vec<&[[f64; 2]]>> =
                    shapes.iter().map(|row| row.iter().map(|shape| &shape.amplitudes[..]).collect()).collect();
                json!({ "speeds": speeds, "eigenvalues": eigenvalues, "eigenvectors": eigenvectors })
            }
        });
    }
    if args.csv {
        let n = table.first().map_or(0, Vec::len);
        let mut header: Vec<String> = (1..=n).flat_map(|k| [format!("re{k}_per_s"), format!("im{k}_per_s")]).collect();
        if shapes.is_some() {
            header.extend(
                (1..=n).flat_map(|k| {
                    coordinates.iter().flat_map(move |c| [format!("v{k}_{c}_re"), format!("v{k}_{c}_im")])
                }),
            );
        }
        println!("speed_m_per_s,{}", header.join(","));
        for (i, (v, row)) in speeds.iter().zip(&table).enumerate() {
            let mut cells: Vec<String> = row.iter().flat_map(|(re, im)| [re.to_string(), im.to_string()]).collect();
            if let Some(shapes) = &shapes {
                let amplitudes = shapes[i].iter().flat_map(|shape| shape.amplitudes.iter().flatten());
                cells.extend(amplitudes.map(f64::to_string));
            }
            println!("{v},{}", cells.join(","));
        }
        return Ok(());
    }
    println!("Eigenvalues (1/s) of {} ({}), sorted by real part:", design.model().name, design.source());
    match &shapes {
        None => print_table(&speeds, &table),
        Some(shapes) => {
            println!(
                "Under each speed, each eigenvalue's eigenvector: modulus∠phase (degrees) of each coordinate, \
                 the largest 1∠0°."
            );
            print_table_with_shapes(&speeds, &table, shapes, coordinates);
        }
    }
    Ok(())
}

/// The eigenvectors of the eigenvalues in `table`, speed by speed.
fn shape_table(design: &Design, speeds: &[f64], table: &[Vec<Eigenvalue>]) -> Result<Vec<Vec<ModeShape>>, String> {
    speeds
        .iter()
        .zip(table)
        .map(|(&v, row)| {
            analysis::mode_shapes(design.canonical(), v, row)
                .map_err(|e| format!("--vectors: {} at {v} m/s: {e}", design.source()))
        })
        .collect()
}

/// The canonical indices of the coordinates the model's roles name lean and steer, for the
/// mode shape plot; `None` when it declares either not.
fn lean_and_steer(design: &Design) -> Option<(usize, usize)> {
    Some((design.model().lean_index()?, design.model().steer_index()?))
}

/// Speeds from `first` to `last` at which plots evaluate, so that their curves are smooth
/// whatever the step of `--speeds`.
fn plotted_speeds(first: f64, last: f64) -> Vec<f64> {
    (0..PLOT_SPEEDS).map(|i| first + (last - first) * i as f64 / (PLOT_SPEEDS - 1) as f64).collect()
}

/// Plots the lean and steer amplitudes of the weave, capsize and caster of `design` from the
/// first to the last of `speeds`.
fn draw_modes(
    path: &Path,
    design: &Design,
    polynomial: &CharacteristicPolynomial,
    speeds: &[f64],
) -> Result<(), String> {
    let &[first, .., last] = speeds else {
        return Err("--plot-modes needs a range of speeds: --speeds START:STOP:STEP with STOP > START".to_string());
    };
    let form = design.canonical();
    let Some((lean, steer)) = lean_and_steer(design) else {
        return Err(format!(
            "--plot-modes: the {} model declares no lean and steer coordinates ([roles] in its spec)",
            design.model().name
        ));
    };
    let plotted = plotted_speeds(first, last);
    let modes = plotted
        .iter()
        .zip(polynomial.sweep(&plotted))
        .map(|(&v, eigenvalues)| {
            analysis::named_modes(form, v, &eigenvalues)
                .into_iter()
                .filter(|mode| matches!(mode.name, ModeName::Weave | ModeName::Capsize | ModeName::Caster))
                .map(|mode| {
                    let shapes = analysis::mode_shapes(form, v, &mode.eigenvalues)
                        .map_err(|e| format!("--plot-modes: {} at {v} m/s: {e}", design.source()))?;
                    Ok((mode.name, shapes))
                })
                .collect::<Result<Vec<_>, String>>()
        })
        .collect::<Result<Vec<_>, String>>()?;
    let title = format!("Mode shapes of the {} model ({})", design.model().name, design.source());
    let shown = [(lean, form.coordinates[lean]), (steer, form.coordinates[steer])];
    plot::mode_shapes(path, &title, &plotted, &modes, shown)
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
    let plotted = plotted_speeds(first, last);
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
        print_row(*v, row);
    }
}

/// [`print_table`] with, under each speed's row, a line per eigenvalue: the eigenvalue and
/// `name modulus∠phase°` of each of `coordinates` in its eigenvector.
fn print_table_with_shapes(speeds: &[f64], table: &[Vec<Eigenvalue>], shapes: &[Vec<ModeShape>], coordinates: &[&str]) {
    println!("{:>9}  eigenvalues", "v (m/s)");
    for ((v, row), shapes) in speeds.iter().zip(table).zip(shapes) {
        print_row(*v, row);
        for shape in shapes {
            let amplitudes: Vec<String> = coordinates
                .iter()
                .enumerate()
                .map(|(k, name)| {
                    let (modulus, phase) = (shape.modulus(k).unwrap_or(0.0), shape.phase_degrees(k).unwrap_or(0.0));
                    format!("{name} {modulus:.4}∠{phase:>6.1}°")
                })
                .collect();
            println!("{:>11}{}  {}", "", cell(shape.eigenvalue), amplitudes.join("  "));
        }
    }
}

fn print_row(v: f64, row: &[Eigenvalue]) {
    let cells: Vec<String> = row.iter().map(|&e| cell(e)).collect();
    println!("{v:>9.3}  {}", cells.join(" "));
}

/// An eigenvalue in a column 20 characters wide.
fn cell((re, im): Eigenvalue) -> String {
    if im == 0.0 { format!("{re:>10.4}          ") } else { format!("{re:>10.4} {:>+8.4}i", im) }
}
