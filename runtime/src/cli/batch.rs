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
use std::ops::Range;
use std::path::Path;

use bikedyn::analysis::Stability;
use bikedyn::control::Feedback;
use bikedyn::design::ParameterVectors;
use bikedyn::generated::whipple;
use bikedyn::geometry::{Geometry, Overrides};
use bikedyn::models::Model;
use bikedyn::params::{ParamError, Strictness};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;

use super::output::{self, JsonLayout, JsonNumbers};
use super::warnings;

/// The source a row's design names in its messages.
const ROW: &str = "the row";

/// What the messages of a row start with.
const ROW_PREFIX: &str = "the row: ";

/// Rows read before they are analysed together on all cores and written.
const BLOCK: usize = 16_384;

/// Rows a core parses, analyses and formats in one go, with one set of buffers.
const PIECE: usize = 512;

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

/// How a row's numbers become the model's parameter vector, decided once from the header.
#[derive(Clone)]
enum RowDesign {
    /// Column k is parameter `index[k]` of the model.
    Parameters { index: Vec<usize> },
    /// The columns override the base geometry's inputs; parameter k of the model is the
    /// Whipple parameter `index[k]` of the geometry's benchmark parameters, or the model
    /// needs parameters a geometry does not give (`missing`, for every row's error).
    Geometry { overrides: Box<Overrides>, index: Vec<usize>, missing: Vec<String> },
}

/// What a core needs to analyse rows: the designs' buffers, its own.
#[derive(Clone)]
struct Analyser {
    designs: ParameterVectors,
    rows: RowDesign,
    /// The row's parameter vector, in the model's order.
    parameters: Vec<f64>,
}

/// One design's result: its stability, or why it is none, and whether it carried a warning.
struct Row {
    stability: Result<Stability, String>,
    warned: bool,
}

/// A row's inputs: its numbers, and its line as read (`trimmed`: no cell has white space
/// around it).
struct Inputs<'a> {
    values: &'a [f64],
    line: &'a str,
    trimmed: bool,
}

/// Rows of a block, parsed, analysed and formatted on one core.
#[derive(Default)]
struct Piece {
    out: Vec<u8>,
    /// The line and message of the first warning, and how many rows carried one.
    first_warning: Option<(usize, String)>,
    warned: usize,
}

/// The rows of a block: the text of their lines, one buffer, and where each line is in it.
#[derive(Default)]
struct Block {
    text: String,
    /// The line number and the byte range of each non-blank line.
    lines: Vec<(usize, Range<usize>)>,
}

impl Block {
    fn line(&self, k: usize) -> &str {
        &self.text[self.lines[k].1.clone()]
    }
}

/// The lines of the input as `BufRead::lines` reads them (`\n` or `\r\n` ends a line; each
/// must be UTF-8), numbered from 1, a block at a time into one buffer.
struct LineReader<R> {
    reader: R,
    number: usize,
    name: String,
    /// The bytes of the block being read, checked as UTF-8 once it is whole.
    bytes: Vec<u8>,
}

impl<R: BufRead> LineReader<R> {
    /// Appends the next line to the bytes read, without its line ending; its range, or
    /// `None` at the end of the input.
    fn next_line(&mut self) -> Result<Option<Range<usize>>, String> {
        let start = self.bytes.len();
        let read = self.reader.read_until(b'\n', &mut self.bytes).map_err(|e| self.read_error(e))?;
        if read == 0 {
            return Ok(None);
        }
        self.number += 1;
        if self.bytes.last() == Some(&b'\n') {
            self.bytes.pop();
            if self.bytes.last() == Some(&b'\r') {
                self.bytes.pop();
            }
        }
        Ok(Some(start..self.bytes.len()))
    }

    fn read_error(&self, e: io::Error) -> String {
        format!("{}: cannot read the file: {e}", self.name)
    }

    /// The bytes read, as text; a line that is not UTF-8 is the error `lines()` gives.
    fn text(&mut self, into: String) -> Result<String, String> {
        let mut buffer = into.into_bytes();
        buffer.clear();
        std::mem::swap(&mut buffer, &mut self.bytes);
        String::from_utf8(buffer).map_err(|_| {
            self.read_error(io::Error::new(io::ErrorKind::InvalidData, "stream did not contain valid UTF-8"))
        })
    }

    /// The first non-blank line.
    fn first_line(&mut self) -> Result<Option<String>, String> {
        while let Some(range) = self.next_line()? {
            if !is_blank(&self.bytes[range.clone()]) {
                let text = self.text(String::new())?;
                return Ok(Some(text[range].to_string()));
            }
            self.bytes.clear();
        }
        Ok(None)
    }

    /// The next block of at most [`BLOCK`] non-blank lines, into `block`, its buffers reused.
    fn next_block(&mut self, block: &mut Block) -> Result<(), String> {
        block.lines.clear();
        while block.lines.len() < BLOCK {
            let Some(range) = self.next_line()? else { break };
            if is_blank(&self.bytes[range.clone()]) {
                self.bytes.truncate(range.start);
            } else {
                block.lines.push((self.number, range));
            }
        }
        block.text = self.text(std::mem::take(&mut block.text))?;
        Ok(())
    }
}

/// Whether a line is empty or white space only (as `str::trim` sees it; a line that is not
/// UTF-8 is not blank, and refused with its block).
fn is_blank(line: &[u8]) -> bool {
    line.iter().all(u8::is_ascii_whitespace) || std::str::from_utf8(line).is_ok_and(|line| line.trim().is_empty())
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
        let reader = BufReader::with_capacity(1 << 16, progress.wrap_read(reader));
        let mut lines = LineReader { reader, number: 0, name: name.clone(), bytes: Vec::new() };
        let mut block = Block::default();
        let Some(header) = lines.first_line()? else {
            return Err(format!("{name}: the file is empty: expected a header line naming the columns"));
        };
        let columns = self.header_columns(&name, lines.number, &header)?;
        let analyser = self.analyser(&columns)?;
        let mut written = 0;
        let mut warned = 0;
        self.start(&columns)?;
        let mut next = Block::default();
        lines.next_block(&mut block)?;
        while !block.lines.is_empty() {
            // The next block is read while this one is analysed; a read error comes after
            // this block's output, as it would reading line by line.
            let mut pieces = Ok(Vec::new());
            let read = rayon::in_place_scope(|scope| {
                scope.spawn(|_| pieces = self.pieces(&name, &columns, &block, written, &analyser));
                lines.next_block(&mut next)
            });
            let pieces = pieces?;
            for piece in &pieces {
                if let Some((number, first)) = &piece.first_warning
                    && warned == 0
                {
                    warnings::warn(format!("{name} line {number}: {}", first.trim_start_matches(ROW_PREFIX)));
                }
                warned += piece.warned;
            }
            for piece in &pieces {
                output::write_bytes(&piece.out)?;
            }
            written += block.lines.len();
            read?;
            std::mem::swap(&mut block, &mut next);
        }
        progress.finish_and_clear();
        if warned > 1 {
            warnings::warn(format!(
                "{name}: {warned} designs carry warnings (the first is above; --strict refuses them)"
            ));
        }
        self.end(written)
    }

    /// How the rows of `columns` become designs.
    fn analyser(&self, columns: &[String]) -> Result<Analyser, String> {
        let parameters = self.model.parameters;
        let rows = match &self.columns {
            Columns::Parameters => RowDesign::Parameters {
                // The header names every parameter once, and nothing else.
                index: columns
                    .iter()
                    .map(|c| parameters.iter().position(|p| p.name == c).expect("a checked column"))
                    .collect(),
            },
            Columns::Geometry(base) => {
                let keys: Vec<&str> = columns.iter().map(String::as_str).collect();
                let overrides = base.overrides(&keys).map_err(|e| e.to_string())?;
                let given = |name: &str| whipple::PARAMETERS.iter().position(|p| p.name == name);
                let index = parameters.iter().filter_map(|p| given(p.name)).collect();
                let missing =
                    parameters.iter().filter(|p| given(p.name).is_none()).map(|p| p.name.to_string()).collect();
                RowDesign::Geometry { overrides: Box::new(overrides), index, missing }
            }
        };
        Ok(Analyser {
            designs: ParameterVectors::new(self.model, self.strictness, self.feedback.clone()),
            rows,
            parameters: vec![0.0; parameters.len()],
        })
    }

    /// The rows of `block` (its first is row `written` of the output) in pieces parsed,
    /// analysed and formatted on all cores, in order; a file error (a bad cell) is the first
    /// in file order, and stops the batch before the block is written.
    fn pieces(
        &self,
        name: &str,
        columns: &[String],
        block: &Block,
        written: usize,
        analyser: &Analyser,
    ) -> Result<Vec<Piece>, String> {
        let pieces: Vec<Result<Piece, String>> = (0..block.lines.len())
            .into_par_iter()
            .step_by(PIECE)
            .map_init(
                || analyser.clone(),
                |analyser, first| {
                    let rows = first..(first + PIECE).min(block.lines.len());
                    self.piece(name, columns, block, rows, written, analyser)
                },
            )
            .collect();
        // In file order: a parallel collect into a `Result` may keep any of several errors.
        pieces.into_iter().collect()
    }

    /// Rows `rows` of `block` (the first of the block is row `written` of the output): each
    /// parsed, analysed and formatted.
    fn piece(
        &self,
        name: &str,
        columns: &[String],
        block: &Block,
        rows: Range<usize>,
        written: usize,
        analyser: &mut Analyser,
    ) -> Result<Piece, String> {
        let mut piece = Piece { out: Vec::with_capacity(256 * rows.len()), ..Piece::default() };
        let mut values = Vec::with_capacity(columns.len());
        for k in rows {
            let (number, line) = (block.lines[k].0, block.line(k));
            let trimmed = parse_row(name, number, line, columns, &mut values)?;
            let row = analyser.analyse(&values, self.max_speed);
            if row.warned {
                piece.warned += 1;
                if piece.first_warning.is_none() {
                    piece.first_warning = Some((number, analyser.first_warning(&values)));
                }
            }
            let inputs = Inputs { values: &values, line, trimmed };
            self.write_row(&mut piece.out, written + k, columns, &inputs, &row);
        }
        Ok(piece)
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
    fn write_row(&self, out: &mut Vec<u8>, index: usize, columns: &[String], inputs: &Inputs, row: &Row) {
        let stability = row.stability.as_ref().ok();
        let speeds = [
            ("weave_speed", stability.and_then(|s| s.weave_speed)),
            ("capsize_speed", stability.and_then(|s| s.capsize_speed)),
            ("weave_birth_speed", stability.and_then(|s| s.weave_birth_speed)),
        ];
        let self_stable = self.check_speed.map(|v| stability.map(|s| s.at(v).self_stable));
        let error = row.stability.as_ref().err();
        let Some(layout) = self.json else {
            if inputs.trimmed {
                out.extend_from_slice(inputs.line.as_bytes());
            } else {
                for (k, cell) in cells(inputs.line).enumerate() {
                    if k > 0 {
                        out.push(b',');
                    }
                    out.extend_from_slice(cell.trim().as_bytes());
                }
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
        for (column, value) in columns.iter().zip(inputs.values) {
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

impl Analyser {
    /// The design a row describes, and its critical speeds. Its messages name "the row", not
    /// the file and line, so that a row's output is the same in any part of a split file.
    fn analyse(&mut self, values: &[f64], max_speed: f64) -> Row {
        let mut warned = false;
        let parameters = &mut self.parameters;
        let ready = match &self.rows {
            RowDesign::Parameters { index } => {
                for (&k, &value) in index.iter().zip(values) {
                    parameters[k] = value;
                }
                Ok(())
            }
            RowDesign::Geometry { overrides, index, missing } => overrides
                .benchmark_parameters(values)
                .map_err(|e| format!("{ROW_PREFIX}{e}"))
                .and_then(|(given, warnings)| {
                    warned |= !warnings.is_empty();
                    if !missing.is_empty() {
                        let error = ParamError::MissingKeys { source: ROW.to_string(), missing: missing.clone() };
                        return Err(error.to_string());
                    }
                    for (parameter, &k) in parameters.iter_mut().zip(index) {
                        *parameter = given[k];
                    }
                    Ok(())
                }),
        };
        let stability = ready.and_then(|()| {
            let design = self.designs.design(parameters, ROW).map_err(|e| e.to_string())?;
            warned |= design.warnings > 0;
            design.polynomial.stability(max_speed).map_err(|e| e.to_string())
        });
        Row { stability, warned }
    }

    /// The first warning of a row that [`Analyser::analyse`] found warned, written out: the
    /// geometry's, else the design's. Its parameter vector is the one last analysed.
    fn first_warning(&self, values: &[f64]) -> String {
        if let RowDesign::Geometry { overrides, .. } = &self.rows
            && let Some(first) = overrides.benchmark_parameters(values).ok().and_then(|(_, w)| w.into_iter().next())
        {
            return format!("{ROW_PREFIX}{first}");
        }
        let warnings = self.designs.warnings(&self.parameters, ROW);
        warnings.ok().and_then(|w| w.into_iter().next()).map_or_else(String::new, |first| first.to_string())
    }
}

/// The numbers of one row into `values`, as many as there are columns, in one pass over the
/// line; whether its cells need no trimming (so that the line is its own echo). A wrong number
/// of cells is reported before a cell that is not a number.
fn parse_row(name: &str, line: usize, text: &str, columns: &[String], values: &mut Vec<f64>) -> Result<bool, String> {
    values.clear();
    let (mut count, mut trimmed, mut not_a_number) = (0, true, None);
    for cell in cells(text) {
        let value = trim(cell);
        trimmed &= value.len() == cell.len();
        if let (Some(column), None) = (columns.get(count), &not_a_number) {
            match value.parse::<f64>() {
                Ok(number) => values.push(number),
                Err(_) => not_a_number = Some((column, value)),
            }
        }
        count += 1;
    }
    if count != columns.len() {
        return Err(format!("{name}: line {line}: {count} cells, expected {} (one a column)", columns.len()));
    }
    match not_a_number {
        Some((column, cell)) => Err(format!("{name}: line {line}, column `{column}`: `{cell}` is not a number")),
        None => Ok(trimmed),
    }
}

/// `str::trim`, at once for a cell that starts and ends with a visible ASCII character.
fn trim(cell: &str) -> &str {
    match cell.as_bytes() {
        [first, .., last] if first.is_ascii_graphic() && last.is_ascii_graphic() => cell,
        [only] if only.is_ascii_graphic() => cell,
        _ => cell.trim(),
    }
}

/// The cells of a line, as `str::split(',')` gives them; a byte loop, which for cells of a
/// few characters is quicker than the searcher's `memchr`.
fn cells(line: &str) -> impl Iterator<Item = &str> {
    let ends = line.bytes().enumerate().filter(|&(_, b)| b == b',').map(|(end, _)| end);
    let mut start = 0;
    // A comma byte is never inside a multi-byte character, so each cell is whole characters.
    ends.chain(std::iter::once(line.len())).map(move |end| {
        let cell = &line[start..end];
        start = end + 1;
        cell
    })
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
