//! Standard output of one command: buffered (a write a block, not a line), JSON laid out for a
//! reader at a terminal and compact for scripts, and a failed write an error —
//! `cannot write the output: …` — instead of a panic.
//!
//! Commands print with `outln!` (like `println!`) and [`print_json`], or stream large outputs
//! block by block with [`write_bytes`]; `main` calls [`flush`] last. After a failed write,
//! nothing more is written and the failure is what the command reports. (A reader that
//! closes the pipe early ends the program quietly by SIGPIPE, as for other Unix tools.)

use std::fmt;
use std::io::{self, BufWriter, IsTerminal, Write};
use std::sync::{Mutex, MutexGuard, OnceLock, PoisonError};

use serde_json::Value;

use super::warnings;

/// Bytes gathered before one write to standard output.
const BUFFER: usize = 1 << 16;

static SINK: Mutex<Sink> = Mutex::new(Sink { writer: None, failure: None });

/// Whether `--pretty` was given.
static PRETTY: OnceLock<bool> = OnceLock::new();

struct Sink {
    writer: Option<BufWriter<Box<dyn Write + Send>>>,
    failure: Option<String>,
}

impl Sink {
    fn write(
        &mut self,
        write: impl FnOnce(&mut BufWriter<Box<dyn Write + Send>>) -> io::Result<()>,
    ) -> Result<(), String> {
        if let Some(failure) = &self.failure {
            return Err(failure.clone());
        }
        let writer = self.writer.get_or_insert_with(|| BufWriter::with_capacity(BUFFER, unbuffered_stdout()));
        write(writer).map_err(|e| {
            let failure = cannot_write(&e);
            self.failure = Some(failure.clone());
            failure
        })
    }
}

/// Standard output without the standard library's line buffering, which would scan every
/// block for its last line end and copy the rest: a duplicate of its descriptor where there
/// is one.
fn unbuffered_stdout() -> Box<dyn Write + Send> {
    #[cfg(unix)]
    {
        use std::os::fd::AsFd;
        if let Ok(descriptor) = io::stdout().as_fd().try_clone_to_owned() {
            return Box::new(std::fs::File::from(descriptor));
        }
    }
    Box::new(io::stdout())
}

fn cannot_write(error: &io::Error) -> String {
    format!("cannot write the output: {error}")
}

fn sink() -> MutexGuard<'static, Sink> {
    // A panic elsewhere cannot leave the sink half-updated: each write completes or fails.
    SINK.lock().unwrap_or_else(PoisonError::into_inner)
}

/// Lays JSON out indented even when standard output is not a terminal.
pub fn force_pretty(pretty: bool) {
    // Set once, from the command line, before anything is printed.
    let _ = PRETTY.set(pretty);
}

/// Writes formatted text; used by `outln!`.
pub fn write_fmt(arguments: fmt::Arguments) {
    // A failure is kept and reported by `flush`.
    let _ = sink().write(|w| w.write_fmt(arguments));
}

/// Writes a block of bytes; `Err` (also for an earlier failed write) ends a streamed output.
pub fn write_bytes(bytes: &[u8]) -> Result<(), String> {
    sink().write(|w| w.write_all(bytes))
}

/// Flushes standard output; `Err` when any write of the command failed.
pub fn flush() -> Result<(), String> {
    sink().write(Write::flush)
}

/// The layout of JSON output: indented at a terminal or with `--pretty`, compact otherwise.
pub fn json_layout() -> JsonLayout {
    JsonLayout { pretty: *PRETTY.get().unwrap_or(&false) || io::stdout().is_terminal() }
}

/// Prints a JSON value and a newline; an object gains the command's `"warnings"`, when there
/// are any.
pub fn print_json(value: &Value) -> Result<(), String> {
    let warned = warnings::all();
    let with_warnings = value.as_object().filter(|_| !warned.is_empty()).map(|object| {
        let mut object = object.clone();
        object.insert("warnings".into(), serde_json::json!(warned));
        Value::Object(object)
    });
    let value = with_warnings.as_ref().unwrap_or(value);
    let layout = json_layout();
    sink().write(|w| {
        if layout.pretty {
            serde_json::to_writer_pretty(&mut *w, value)?;
        } else {
            serde_json::to_writer(&mut *w, value)?;
        }
        w.write_all(b"\n")
    })
}

/// Prints a line to standard output, like `println!`, through the command's buffered output.
macro_rules! outln {
    () => {
        $crate::cli::output::write_fmt(format_args!("\n"))
    };
    ($($arg:tt)*) => {
        $crate::cli::output::write_fmt(format_args!("{}\n", format_args!($($arg)*)))
    };
}

/// How JSON is laid out, for documents written piece by piece: as `serde_json` writes them,
/// indented by two spaces a level when pretty, with no white space when compact.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct JsonLayout {
    pretty: bool,
}

impl JsonLayout {
    /// Starts element `index` of an array or an object whose contents are at nesting `depth`.
    pub fn element(self, out: &mut Vec<u8>, index: usize, depth: usize) {
        if index > 0 {
            out.push(b',');
        }
        self.newline(out, depth);
    }

    /// Starts member `index` of an object at nesting `depth - 1`: its key and the colon.
    pub fn key(self, out: &mut Vec<u8>, index: usize, depth: usize, key: &str) {
        self.element(out, index, depth);
        out.push(b'"');
        out.extend_from_slice(key.as_bytes());
        out.extend_from_slice(if self.pretty { b"\": " } else { b"\":" });
    }

    /// Closes an array or object with `bracket` after `count` elements at nesting `depth + 1`.
    pub fn close(self, out: &mut Vec<u8>, count: usize, depth: usize, bracket: u8) {
        if count > 0 {
            self.newline(out, depth);
        }
        out.push(bracket);
    }

    fn newline(self, out: &mut Vec<u8>, depth: usize) {
        if self.pretty {
            out.push(b'\n');
            out.extend(std::iter::repeat_n(b' ', 2 * depth));
        }
    }
}

/// Numbers and nested arrays of numbers as JSON, numbers in the shortest form that reads
/// back exactly (as `serde_json` writes them; non-finite ones as `null`).
pub trait JsonNumbers {
    /// Appends `self`, an element at nesting `depth`.
    fn write_json(&self, out: &mut Vec<u8>, layout: JsonLayout, depth: usize);
}

impl JsonNumbers for f64 {
    fn write_json(&self, out: &mut Vec<u8>, _: JsonLayout, _: usize) {
        if self.is_finite() {
            out.extend_from_slice(zmij::Buffer::new().format_finite(*self).as_bytes());
        } else {
            out.extend_from_slice(b"null");
        }
    }
}

impl<T: JsonNumbers> JsonNumbers for [T] {
    fn write_json(&self, out: &mut Vec<u8>, layout: JsonLayout, depth: usize) {
        out.push(b'[');
        for (i, element) in self.iter().enumerate() {
            layout.element(out, i, depth + 1);
            element.write_json(out, layout, depth + 1);
        }
        layout.close(out, self.len(), depth, b']');
    }
}

impl<T: JsonNumbers, const N: usize> JsonNumbers for [T; N] {
    fn write_json(&self, out: &mut Vec<u8>, layout: JsonLayout, depth: usize) {
        self[..].write_json(out, layout, depth);
    }
}

impl JsonNumbers for Option<f64> {
    fn write_json(&self, out: &mut Vec<u8>, layout: JsonLayout, depth: usize) {
        match self {
            Some(value) => value.write_json(out, layout, depth),
            None => out.extend_from_slice(b"null"),
        }
    }
}

impl JsonNumbers for (f64, f64) {
    fn write_json(&self, out: &mut Vec<u8>, layout: JsonLayout, depth: usize) {
        [self.0, self.1].write_json(out, layout, depth);
    }
}

impl<T: JsonNumbers> JsonNumbers for Vec<T> {
    fn write_json(&self, out: &mut Vec<u8>, layout: JsonLayout, depth: usize) {
        self[..].write_json(out, layout, depth);
    }
}

/// Appends `text` as a JSON string.
pub fn write_json_string(out: &mut Vec<u8>, text: &str) {
    // Serialising a string into a vector cannot fail.
    let _ = serde_json::to_writer(&mut *out, text);
}

/// Ends a JSON object written piece by piece at the top level, after its first `members`
/// members: the command's `"warnings"` when there are any, `}` and a newline.
pub fn close_json_document(layout: JsonLayout, members: usize) -> Result<(), String> {
    let mut out = Vec::new();
    let warned = warnings::all();
    if !warned.is_empty() {
        layout.key(&mut out, members, 1, "warnings");
        out.push(b'[');
        for (i, warning) in warned.iter().enumerate() {
            layout.element(&mut out, i, 2);
            write_json_string(&mut out, warning);
        }
        layout.close(&mut out, warned.len(), 1, b']');
    }
    layout.close(&mut out, members + usize::from(!warned.is_empty()), 0, b'}');
    out.push(b'\n');
    write_bytes(&out)
}

/// Appends `value` in the shortest form that reads back exactly, for CSV cells.
pub fn write_number(out: &mut Vec<u8>, value: f64) {
    if value.is_finite() {
        out.extend_from_slice(zmij::Buffer::new().format_finite(value).as_bytes());
    } else {
        out.extend_from_slice(if value.is_nan() {
            b"NaN"
        } else if value > 0.0 {
            b"inf"
        } else {
            b"-inf"
        });
    }
}

/// Appends `value` with `decimals` decimals right-aligned in `width` characters, with a `+`
/// on non-negative values when `plus`: the text of `format!("{value:>width$.decimals$}")`
/// (or `{:>+…}`), several times faster. The product `value · 10^decimals` is rounded to an
/// integer and the exact residual (a fused multiply-add) confirms it; a value within 1e-9 of
/// a rounding tie, too large, or not finite goes to the standard formatter.
pub fn write_fixed(out: &mut Vec<u8>, value: f64, decimals: usize, width: usize, plus: bool) {
    const SCALES: [f64; 7] = [1.0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6];
    let standard = |out: &mut Vec<u8>| {
        // Writing to a vector cannot fail.
        let _ = if plus { write!(out, "{value:>+width$.decimals$}") } else { write!(out, "{value:>width$.decimals$}") };
    };
    let Some(&scale) = SCALES.get(decimals) else { return standard(out) };
    let rounded = (value.abs() * scale).round();
    // `value · scale − rounded`, exact: within a tie's neighbourhood, or past it (the product's
    // own rounding crossed a tie), the standard formatter decides.
    let residual = value.abs().mul_add(scale, -rounded).abs();
    if !value.is_finite() || rounded >= 1e15 || residual > 0.5 - 1e-9 {
        return standard(out);
    }
    let units = rounded as u64;
    let scale = scale as u64;
    let mut digits = [0u8; 40];
    let mut at = digits.len();
    let mut push = |byte: u8| {
        at -= 1;
        digits[at] = byte;
    };
    let (mut whole, mut fraction) = (units / scale, units % scale);
    for _ in 0..decimals {
        push(b'0' + (fraction % 10) as u8);
        fraction /= 10;
    }
    if decimals > 0 {
        push(b'.');
    }
    loop {
        push(b'0' + (whole % 10) as u8);
        whole /= 10;
        if whole == 0 {
            break;
        }
    }
    if value.is_sign_negative() {
        push(b'-');
    } else if plus {
        push(b'+');
    }
    let text = &digits[at..];
    out.extend(std::iter::repeat_n(b' ', width.saturating_sub(text.len())));
    out.extend_from_slice(text);
}

#[cfg(test)]
mod tests {
    use super::*;

    fn streamed(layout: JsonLayout, rows: &[Vec<[f64; 2]>], speeds: &[f64]) -> String {
        let mut out = b"{".to_vec();
        layout.key(&mut out, 0, 1, "eigenvalues");
        rows.write_json(&mut out, layout, 1);
        layout.key(&mut out, 1, 1, "speeds");
        speeds.write_json(&mut out, layout, 1);
        layout.close(&mut out, 2, 0, b'}');
        String::from_utf8(out).unwrap()
    }

    #[test]
    fn pieces_are_laid_out_as_serde_json_lays_out_the_whole() {
        let rows = vec![vec![[-1.5, 0.0], [0.25, 3.0e-20]], vec![], vec![[f64::NAN, 1e300]]];
        let speeds = [0.0, 0.1, 1e-7];
        let value = serde_json::json!({ "eigenvalues": rows, "speeds": speeds });
        let compact = streamed(JsonLayout { pretty: false }, &rows, &speeds);
        assert_eq!(compact, serde_json::to_string(&value).unwrap());
        let pretty = streamed(JsonLayout { pretty: true }, &rows, &speeds);
        assert_eq!(pretty, serde_json::to_string_pretty(&value).unwrap());
    }

    #[test]
    fn fixed_point_text_is_the_standard_formatters() {
        let mut state = 0x2545_f491_4f6c_dd1d_u64;
        let mut random = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        let mut values = vec![0.0, -0.0, 0.5, -0.5, 1.5, 2.5, 0.00005, -0.00005, 1.03125, 9.99995, 1e14, 1e16];
        values.extend([f64::NAN, f64::INFINITY, f64::NEG_INFINITY, f64::MIN_POSITIVE, -1e-300]);
        for _ in 0..200_000 {
            let bits = random();
            let magnitude = 10f64.powi((bits % 13) as i32 - 6);
            let sign = if bits & (1 << 40) == 0 { 1.0 } else { -1.0 };
            values.push(sign * magnitude * (random() as f64 / u64::MAX as f64));
            // Decimal ties and their neighbours.
            let tie = ((random() % 2_000_000) as f64 - 1e6 + 0.5) / 1e4;
            values.extend([tie, f64::from_bits(tie.to_bits() + 1), f64::from_bits(tie.to_bits() - 1)]);
        }
        for value in values {
            for (decimals, width, plus) in [(4, 10, false), (4, 8, true), (3, 9, false), (0, 3, false), (6, 12, true)] {
                let mut out = Vec::new();
                write_fixed(&mut out, value, decimals, width, plus);
                let expected =
                    if plus { format!("{value:>+width$.decimals$}") } else { format!("{value:>width$.decimals$}") };
                assert_eq!(String::from_utf8(out).unwrap(), expected, "{value:e} ({decimals}, {width}, {plus})");
            }
        }
    }

    #[test]
    fn numbers_read_back_exactly() {
        for value in [0.1, -2.0 / 3.0, 6.024262015388354, 1e-310, f64::MAX, -0.0] {
            let mut out = Vec::new();
            write_number(&mut out, value);
            let text = String::from_utf8(out).unwrap();
            assert_eq!(text.parse::<f64>().unwrap().to_bits(), value.to_bits(), "{text}");
        }
    }
}
