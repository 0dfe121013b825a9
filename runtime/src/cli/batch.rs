//! `bikedyn stability --batch FILE.csv`: the critical speeds of many designs, a CSV row each.
//!
//! The header names the columns: every parameter of the model, or with `--geometry BASE`
//! geometry inputs that override BASE's. Rows are read a block at a time, analysed on all
//! cores and written in input order, so memory stays bounded however long the file; a row's
//! output depends on that row alone, so a file split into parts (the first with its header,
//! the others with `--no-header`) gives, concatenated, the output of the whole.

use std::collections::HashSet;
use std::fs::File;
use std::io::{self, BufRead, BufReader, Read};
use std::path::Path;

use bikedyn::analysis::Stability;
use bikedyn::control::Feedback;
use bikedyn::geometry::Geometry;
use bikedyn::models::Model;
use bikedyn::params::Strictness;
use bikedyn::{Design, ParameterSet};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;

use super::output::{self, JsonLayout, JsonNumbers};
use super::warnings;

/// The source a row's parameter set names in its messages.
const ROW: &str = "the row";

/// What the messages of a row start with.
const ROW_PREFIX: &str = "the row: ";

/// Rows analysed together on all cores before they are written.
const BLOCK: usize = 16_384;

/// Rows a core formats into one piece of output.
const WRITE_PIECE: usize = 1024;

/// What the columns of a batch file set.
pub enum Columns {
    /// The model's parameters, every one.
    Parameters,
    /// Inputs of this geometry, which each row overrides.
    Geometry(Box<Geometry>),
}

/// How a batch is analysed and written.
pub struct Batch<'a> {
    /// The model the designs are of.
    pub model: &'static Model,
    /// What the columns set.
    pub columns: Columns,
    /// Whether warnings refuse a design.
    pub strictness: Strictness,
    /// The `--gain` feedback closed on every design.
    pub feedback: Feedback,
    /// The highest speed analysed (m/s).
    pub max_speed: f64,
    /// The speed of the `self_stable_at` column (m/s), if asked for.
    pub check_speed: Option<f64>,
    /// JSON (`{"rows": [...]}`) instead of CSV.
    pub json: Option<JsonLayout>,
    /// Whether the CSV output starts with its header line.
    pub header: bool,
    /// The file, or `-` for standard input.
    pub path: &'a Path,
}

/// One design's result.
struct Row {
    stability: Result<Stability, String>,
    warnings: Vec<String>,
}

impl Batch<'_> {
    /// Reads, analyses and writes the whole batch.
    pub fn run(&self) -> Result<(), String> {
        let from_stdin = self.path == Path::new("-");
        let name = if from_stdin { "standard input".to_string() } else { self.path.display().to_string() };
        let (reader, length): (Box<dyn Read>, Option<u64>) = if from_stdin {
            (Box::new(io::stdin().lock()), None)
        } else {
            let file = File::open(self.path).map_err(|e| format!("{name}: cannot read the file: {e}"))?;
            let length = file.metadata().ok().map(|m| m.len());
            (Box::new(file), length)
        };
        let progress = progress_bar(length);
        let mut lines = BufReader::with_capacity(1 << 16, progress.wrap_read(reader)).lines();
        let read_error = |e: io::Error| format!("{name}: cannot read the file: {e}");
        let mut line_number = 0;
        let header = loop {
            line_number += 1;
            match lines.next().transpose().map_err(read_error)? {
                None => return Err(format!("{name}: the file is empty: expected a header line naming the columns")),
                Some(line) if line.trim().is_empty() => continue,
                Some(line) => break line,
            }
        };
        let columns = self.header_columns(&name, line_number, &header)?;
        let parameters = self.parameter_names(&columns);
        let mut written = 0;
        let mut warned = 0;
        self.start(&columns)?;
        loop {
            let mut block = Vec::with_capacity(BLOCK);
            while block.len() < BLOCK {
                let Some(line) = lines.next().transpose().map_err(read_error)? else { break };
                line_number += 1;
                if !line.trim().is_empty() {
                    block.push((line_number, line));
                }
            }
            if block.is_empty() {
                break;
            }
            // Rows are parsed, analysed and written on all cores; a file error (a bad cell)
            // is the first in file order.
            let cells = block
                .par_iter()
                .map(|(number, line)| parse_row(&name, *number, line, &columns))
                .collect::<Result<Vec<_>, String>>()?;
            let rows: Vec<Row> = cells.par_iter().map(|values| self.analyse(&columns, &parameters, values)).collect();
            for (row, (number, _)) in rows.iter().zip(&block) {
                if let Some(first) = row.warnings.first() {
                    if warned == 0 {
                        warnings::warn(format!("{name} line {number}: {}", first.trim_start_matches(ROW_PREFIX)));
                    }
                    warned += 1;
                }
            }
            let pieces: Vec<Vec<u8>> = (0..rows.len())
                .into_par_iter()
                .step_by(WRITE_PIECE)
                .map(|first| {
                    let last = (first + WRITE_PIECE).min(rows.len());
                    let mut out = Vec::with_capacity(256 * (last - first));
                    for k in first..last {
                        self.write_row(&mut out, written + k, &columns, &cells[k], &block[k].1, &rows[k]);
                    }
                    out
                })
                .collect();
            for piece in pieces {
                output::write_bytes(&piece)?;
            }
            written += rows.len();
        }
        progress.finish_and_clear();
        if warned > 1 {
            warnings::warn(format!(
                "{name}: {warned} designs carry warnings (the first is above; --strict refuses them)"
            ));
        }
        self.end(written)
    }

    /// The column names of the header, each checked against what the columns may set.
    fn header_columns(&self, name: &str, line: usize, header: &str) -> Result<Vec<String>, String> {
        let columns: Vec<String> = header.split(',').map(|c| c.trim().to_string()).collect();
        let mut seen = HashSet::new();
        for column in &columns {
            if column.is_empty() {
                return Err(format!("{name}: line {line}: an empty column name in the header"));
            }
            if !seen.insert(column.as_str()) {
                return Err(format!("{name}: line {line}: column `{column}` appears twice"));
            }
        }
        match &self.columns {
            Columns::Parameters => {
                let known: Vec<&str> = self.model.parameters.iter().map(|p| p.name).collect();
                if let Some(unknown) = columns.iter().find(|c| !known.contains(&c.as_str())) {
                    return Err(format!(
                        "{name}: line {line}: column `{unknown}` is not a parameter of the {} model (its parameters: {})",
                        self.model.name,
                        known.join(", ")
                    ));
                }
                if let Some(missing) = known.iter().find(|p| !seen.contains(*p)) {
                    return Err(format!(
                        "{name}: line {line}: no column for the parameter `{missing}`: a batch of the {} model gives \
                         every parameter (or geometry inputs with --geometry)",
                        self.model.name
                    ));
                }
            }
            Columns::Geometry(base) => {
                if let Some(unknown) = columns.iter().find(|c| base.get(c).is_err()) {
                    return Err(format!(
                        "{name}: line {line}: column `{unknown}` is not a geometry input (the inputs: {})",
                        base.input_keys().join(", ")
                    ));
                }
            }
        }
        Ok(columns)
    }

    /// The design a row describes, and its critical speeds. Its messages name "the row", not
    /// the file and line, so that a row's output is the same in any part of a split file.
    fn analyse(&self, columns: &[String], parameters: &[&'static str], values: &[f64]) -> Row {
        let mut warned = Vec::new();
        let parameters = match &self.columns {
            Columns::Parameters => {
                let mut set = ParameterSet::new(ROW);
                for (&name, &value) in parameters.iter().zip(values) {
                    set.set_static(name, value);
                }
                Ok(set)
            }
            Columns::Geometry(base) => geometry_parameters(base, columns, values, &mut warned),
        };
        let stability = parameters.and_then(|parameters| {
            let mut design =
                Design::with_strictness(self.model, parameters, self.strictness).map_err(|e| e.to_string())?;
            warned.extend(design.warnings().iter().map(ToString::to_string));
            if !self.feedback.is_empty() {
                design = design.with_feedback(self.feedback.clone()).map_err(|e| e.to_string())?;
            }
            design.stability(self.max_speed).map_err(|e| e.to_string())
        });
        Row { stability, warnings: warned }
    }

    /// The model's own names of the parameters the (checked) columns set, which a parameter
    /// set keeps without copying; none for geometry columns.
    fn parameter_names(&self, columns: &[String]) -> Vec<&'static str> {
        let names = self.model.parameters.iter().map(|p| p.name);
        match self.columns {
            Columns::Parameters => columns.iter().filter_map(|c| names.clone().find(|name| name == c)).collect(),
            Columns::Geometry(_) => Vec::new(),
        }
    }

    /// The CSV header or the JSON opening.
    fn start(&self, columns: &[String]) -> Result<(), String> {
        match self.json {
            Some(layout) => {
                let mut out = b"{".to_vec();
                layout.key(&mut out, 0, 1, "rows");
                out.push(b'[');
                output::write_bytes(&out)
            }
            None if self.header => {
                let mut names = columns.join(",") + ",weave_speed,capsize_speed,weave_birth_speed";
                if self.check_speed.is_some() {
                    names += ",self_stable_at";
                }
                output::write_bytes((names + ",error\n").as_bytes())
            }
            None => Ok(()),
        }
    }

    /// The JSON closing, with the command's warnings.
    fn end(&self, rows: usize) -> Result<(), String> {
        let Some(layout) = self.json else { return Ok(()) };
        let mut out = Vec::new();
        layout.close(&mut out, rows, 1, b']');
        output::write_bytes(&out)?;
        output::close_json_document(layout, 1)
    }

    /// Row `index` of the output: its inputs as given, then its speeds or its error.
    fn write_row(&self, out: &mut Vec<u8>, index: usize, columns: &[String], values: &[f64], line: &str, row: &Row) {
        let stability = row.stability.as_ref().ok();
        let speeds = [
            ("weave_speed", stability.and_then(|s| s.weave_speed)),
            ("capsize_speed", stability.and_then(|s| s.capsize_speed)),
            ("weave_birth_speed", stability.and_then(|s| s.weave_birth_speed)),
        ];
        let self_stable = self.check_speed.map(|v| stability.map(|s| s.at(v).self_stable));
        let error = row.stability.as_ref().err();
        let Some(layout) = self.json else {
            for (k, cell) in line.split(',').enumerate() {
                if k > 0 {
                    out.push(b',');
                }
                out.extend_from_slice(cell.trim().as_bytes());
            }
            for (_, speed) in speeds {
                out.push(b',');
                if let Some(speed) = speed {
                    output::write_number(out, speed);
                }
            }
            if let Some(self_stable) = self_stable {
                out.push(b',');
                out.extend_from_slice(self_stable.map_or(b"" as &[u8], |yes| if yes { b"true" } else { b"false" }));
            }
            out.push(b',');
            if let Some(error) = error {
                write_csv_text(out, error);
            }
            out.push(b'\n');
            return;
        };
        layout.element(out, index, 2);
        out.push(b'{');
        let mut member = 0;
        let mut key = |out: &mut Vec<u8>, name: &str| {
            layout.key(out, member, 3, name);
            member += 1;
        };
        for (column, value) in columns.iter().zip(values) {
            key(out, column);
            value.write_json(out, layout, 3);
        }
        for (name, speed) in speeds {
            key(out, name);
            speed.write_json(out, layout, 3);
        }
        if let Some(self_stable) = self_stable {
            key(out, "self_stable_at");
            out.extend_from_slice(self_stable.map_or(b"null" as &[u8], |yes| if yes { b"true" } else { b"false" }));
        }
        key(out, "error");
        match error {
            Some(error) => output::write_json_string(out, error),
            None => out.extend_from_slice(b"null"),
        }
        layout.close(out, member, 2, b'}');
    }
}

/// The benchmark parameters of `base` with the row's inputs; its warnings go to `warned`.
fn geometry_parameters(
    base: &Geometry,
    columns: &[String],
    values: &[f64],
    warned: &mut Vec<String>,
) -> Result<ParameterSet, String> {
    let in_row = |e: &dyn std::fmt::Display| format!("{ROW_PREFIX}{e}");
    let mut geometry = base.clone();
    for (column, &value) in columns.iter().zip(values) {
        geometry = geometry.with_input(column, value).map_err(|e| in_row(&e))?;
    }
    warned.extend(geometry.warnings().map_err(|e| in_row(&e))?.iter().map(|w| in_row(w)));
    let mut parameters = geometry.benchmark_parameters().map_err(|e| in_row(&e))?;
    parameters.source = ROW.to_string();
    Ok(parameters)
}

/// The numbers of one row, as many as there are columns.
fn parse_row(name: &str, line: usize, text: &str, columns: &[String]) -> Result<Vec<f64>, String> {
    let count = text.split(',').count();
    if count != columns.len() {
        return Err(format!("{name}: line {line}: {count} cells, expected {} (one a column)", columns.len()));
    }
    text.split(',')
        .map(str::trim)
        .zip(columns)
        .map(|(cell, column)| {
            cell.parse::<f64>().map_err(|_| format!("{name}: line {line}, column `{column}`: `{cell}` is not a number"))
        })
        .collect()
}

/// A progress bar on standard error (drawn only when that is a terminal): bytes of the file
/// read, or a spinner for standard input.
fn progress_bar(length: Option<u64>) -> ProgressBar {
    match length {
        Some(length) => ProgressBar::new(length).with_style(
            ProgressStyle::with_template("{bar:40} {bytes}/{total_bytes} {elapsed} (ETA {eta})")
                .expect("a valid progress template"),
        ),
        None => ProgressBar::new_spinner(),
    }
}

/// `text` as a CSV cell, quoted when it holds a comma, a quote or a line break.
fn write_csv_text(out: &mut Vec<u8>, text: &str) {
    if text.contains([',', '"', '\n', '\r']) {
        out.push(b'"');
        out.extend_from_slice(text.replace('"', "\"\"").as_bytes());
        out.push(b'"');
    } else {
        out.extend_from_slice(text.as_bytes());
    }
}
