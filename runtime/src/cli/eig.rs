//! `bikedyn eig`: eigenvalues, and optionally eigenvectors, against forward speed.

use std::io::Write;
use std::path::{Path, PathBuf};

use bikedyn::Design;
use bikedyn::analysis::eigen::SWEEP_RUN;
use bikedyn::analysis::{self, CharacteristicPolynomial, Eigenvalue, Mode, ModeName, ModeShape, SpeedGrid};
use rayon::prelude::*;

use super::output::{self, JsonLayout, JsonNumbers};
use super::plot;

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
    if let Some(path) = &args.plot {
        draw(path, &design, polynomial, &speeds)?;
    }
    if let Some(path) = &args.plot_modes {
        draw_modes(path, &design, polynomial, &speeds)?;
    }
    let table = Table { design: &design, speeds: &speeds, vectors: args.vectors };
    if args.json {
        table.write_json(output::json_layout())
    } else if args.csv {
        table.write_csv()
    } else {
        outln!("Eigenvalues (1/s) of {} ({}), sorted by real part:", design.model().name, design.source());
        if args.vectors {
            outln!(
                "Under each speed, each eigenvalue's eigenvector: modulus∠phase (degrees) of each coordinate, \
                 the largest 1∠0°."
            );
        }
        table.write_text()
    }
}

/// Speeds a wave of blocks spans: the blocks of a wave are computed and formatted on all
/// cores, then written in order, so that memory stays bounded however long the grid.
const WAVE: usize = 16 * SWEEP_RUN;

/// About the bytes a number takes in the output, for sizing a block's buffer.
const BYTES_PER_NUMBER: usize = 24;

/// What a pass over the speeds computes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Needs {
    Speeds,
    Eigenvalues,
    /// Eigenvalues and eigenvectors.
    Shapes,
}

/// The eigenvalues (and eigenvectors) of a design at each of a grid of speeds, streamed to
/// standard output as they are computed.
struct Table<'a> {
    design: &'a Design,
    speeds: &'a [f64],
    vectors: bool,
}

impl Table<'_> {
    /// What a pass that writes every speed's eigenvalues (and eigenvectors) needs.
    fn needs(&self) -> Needs {
        if self.vectors { Needs::Shapes } else { Needs::Eigenvalues }
    }

    /// Writes `format(row, out)` of each speed, with what `needs` asks for computed (and the
    /// rest empty): block by block of [`SWEEP_RUN`] speeds on all cores, each block's
    /// eigenvalues formatted as the sweep finds them, without a table.
    fn stream<F>(&self, needs: Needs, format: F) -> Result<(), String>
    where
        F: Fn(Row, &mut Vec<u8>) + Sync,
    {
        let n = self.design.canonical().coordinates.len();
        for (w, wave) in self.speeds.chunks(WAVE).enumerate() {
            let blocks: Vec<Result<Vec<u8>, String>> = wave
                .par_chunks(SWEEP_RUN)
                .enumerate()
                .map(|(b, block)| {
                    let first = w * WAVE + b * SWEEP_RUN;
                    let mut out = Vec::with_capacity(BYTES_PER_NUMBER * (1 + 4 * n) * block.len());
                    if needs == Needs::Speeds {
                        for (i, &speed) in block.iter().enumerate() {
                            format(Row { index: first + i, speed, eigenvalues: &[], shapes: &[] }, &mut out);
                        }
                        return Ok(out);
                    }
                    let mut failure = None;
                    self.design.polynomial().sweep_with(block, |i, eigenvalues| {
                        let speed = block[i];
                        let shapes = match needs {
                            Needs::Shapes if failure.is_none() => match shapes_at(self.design, speed, eigenvalues) {
                                Ok(shapes) => shapes,
                                Err(error) => {
                                    failure = Some(error);
                                    return;
                                }
                            },
                            _ => Vec::new(),
                        };
                        format(Row { index: first + i, speed, eigenvalues, shapes: &shapes }, &mut out);
                    });
                    failure.map_or(Ok(out), Err)
                })
                .collect();
            for block in blocks {
                output::write_bytes(&block?)?;
            }
        }
        Ok(())
    }

    /// `{"eigenvalues": [...], "eigenvectors": [...], "speeds": [...]}` (keys in the order
    /// `serde_json` writes them, and the command's `"warnings"` last).
    fn write_json(&self, layout: JsonLayout) -> Result<(), String> {
        let mut members = vec![("eigenvalues", Needs::Eigenvalues)];
        if self.vectors {
            members.push(("eigenvectors", Needs::Shapes));
        }
        members.push(("speeds", Needs::Speeds));
        for (index, &(name, needs)) in members.iter().enumerate() {
            self.write_json_array(layout, index, name, needs)?;
        }
        output::close_json_document(layout, members.len())
    }

    /// Member `index` of the top-level object: `name` and an array of what `needs` asks for,
    /// an element a speed.
    fn write_json_array(&self, layout: JsonLayout, index: usize, name: &str, needs: Needs) -> Result<(), String> {
        let mut out = if index == 0 { b"{".to_vec() } else { Vec::new() };
        layout.key(&mut out, index, 1, name);
        out.push(b'[');
        output::write_bytes(&out)?;
        self.stream(needs, |row, out| {
            layout.element(out, row.index, 2);
            match needs {
                Needs::Speeds => row.speed.write_json(out, layout, 2),
                Needs::Eigenvalues => row.eigenvalues.write_json(out, layout, 2),
                Needs::Shapes => row.shapes.write_json(out, layout, 2),
            }
        })?;
        let mut out = Vec::new();
        layout.close(&mut out, self.speeds.len(), 1, b']');
        output::write_bytes(&out)
    }

    /// A header line, then the speed and `re`, `im` of each eigenvalue a line (and with
    /// `--vectors` the amplitudes of each eigenvector).
    fn write_csv(&self) -> Result<(), String> {
        let n = 2 * self.design.canonical().coordinates.len();
        let mut header: Vec<String> = (1..=n).flat_map(|k| [format!("re{k}_per_s"), format!("im{k}_per_s")]).collect();
        if self.vectors {
            let coordinates = &self.design.canonical().coordinates;
            header.extend(
                (1..=n).flat_map(|k| {
                    coordinates.iter().flat_map(move |c| [format!("v{k}_{c}_re"), format!("v{k}_{c}_im")])
                }),
            );
        }
        outln!("speed_m_per_s,{}", header.join(","));
        self.stream(self.needs(), |row, out| {
            output::write_number(out, row.speed);
            for &(re, im) in row.eigenvalues {
                for part in [re, im] {
                    out.push(b',');
                    output::write_number(out, part);
                }
            }
            for amplitude in row.shapes.iter().flat_map(|shape| shape.amplitudes.iter().flatten()) {
                out.push(b',');
                output::write_number(out, *amplitude);
            }
            out.push(b'\n');
        })
    }

    /// A fixed-width table, with `--vectors` a line per eigenvalue under each speed's row:
    /// the eigenvalue and `name modulus∠phase°` of each coordinate in its eigenvector.
    fn write_text(&self) -> Result<(), String> {
        outln!("{:>9}  eigenvalues", "v (m/s)");
        let coordinates = &self.design.canonical().coordinates;
        self.stream(self.needs(), |row, out| {
            write_row(out, row.speed, row.eigenvalues);
            for shape in row.shapes {
                let _ = write!(out, "{:>11}", "");
                write_cell(out, shape.eigenvalue);
                for (k, name) in coordinates.iter().enumerate() {
                    let (modulus, phase) = (shape.modulus(k).unwrap_or(0.0), shape.phase_degrees(k).unwrap_or(0.0));
                    let _ = write!(out, "  {name} {modulus:.4}∠{phase:>6.1}°");
                }
                out.push(b'\n');
            }
        })
    }
}

impl JsonNumbers for ModeShape {
    fn write_json(&self, out: &mut Vec<u8>, layout: JsonLayout, depth: usize) {
        self.amplitudes.write_json(out, layout, depth);
    }
}

/// One speed of a streamed table: its index in the grid, the speed (m/s), and what the pass
/// computed of its eigenvalues and eigenvectors.
struct Row<'r> {
    index: usize,
    speed: f64,
    eigenvalues: &'r [Eigenvalue],
    shapes: &'r [ModeShape],
}

/// The eigenvectors of `eigenvalues`, those at speed `v`.
fn shapes_at(design: &Design, v: f64, eigenvalues: &[Eigenvalue]) -> Result<Vec<ModeShape>, String> {
    analysis::mode_shapes(design.canonical(), v, eigenvalues)
        .map_err(|e| format!("--vectors: {} at {v} m/s: {e}", design.source()))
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
    let mut out = format!("{:>9}  eigenvalues\n", "v (m/s)").into_bytes();
    for (v, row) in speeds.iter().zip(table) {
        write_row(&mut out, *v, row);
    }
    // A failure is kept and reported by `output::flush`.
    let _ = output::write_bytes(&out);
}

fn write_row(out: &mut Vec<u8>, v: f64, row: &[Eigenvalue]) {
    output::write_fixed(out, v, 3, 9, false);
    out.push(b' ');
    for &eigenvalue in row {
        out.push(b' ');
        write_cell(out, eigenvalue);
    }
    out.push(b'\n');
}

/// An eigenvalue in a column 20 characters wide.
fn write_cell(out: &mut Vec<u8>, (re, im): Eigenvalue) {
    output::write_fixed(out, re, 4, 10, false);
    if im == 0.0 {
        out.extend_from_slice(&[b' '; 10]);
    } else {
        out.push(b' ');
        output::write_fixed(out, im, 4, 8, true);
        out.push(b'i');
    }
}
