//! The speed grid `START:STOP:STEP` (m/s) of a sweep.

use std::fmt;
use std::str::FromStr;

use super::MAX_SPEED;

/// Most speeds one grid may hold, so that a slip in STEP fails instead of exhausting memory
/// and time: 100 001, e.g. `0:10:0.0001` (`eig` with eigenvectors takes about a second).
pub const MAX_SPEEDS: usize = 100_001;

/// `(STOP - START) / STEP` closer than this to an integer puts STOP on the grid, so that
/// `0:1:0.1` ends at 1 although 1 / 0.1 rounds to 9.999999999999998.
const STOP_TOLERANCE: f64 = 1e-9;

/// Speeds `START + i·STEP`, i = 0, 1, …, up to STOP (m/s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpeedGrid {
    start: f64,
    step: f64,
    /// Index of the last speed.
    last: usize,
    /// Whether the last speed is STOP itself.
    ends_at_stop: bool,
    stop: f64,
}

impl SpeedGrid {
    /// The grid from `start` to `stop` in steps of `step` (m/s): all finite, `start` and
    /// `stop` within ±[`MAX_SPEED`], `step > 0`, `stop ≥ start`, and at most [`MAX_SPEEDS`]
    /// speeds.
    pub fn new(start: f64, stop: f64, step: f64) -> Result<Self, SpeedGridError> {
        for (field, value) in [("START", start), ("STOP", stop), ("STEP", step)] {
            if !value.is_finite() {
                return Err(SpeedGridError::NotFinite { field, value });
            }
        }
        for (field, value) in [("START", start), ("STOP", stop), ("STEP", step)] {
            if value.is_subnormal() {
                return Err(SpeedGridError::Subnormal { field, value });
            }
        }
        for (field, value) in [("START", start), ("STOP", stop)] {
            if value.abs() > MAX_SPEED {
                return Err(SpeedGridError::AboveLimit { field, value });
            }
        }
        if step <= 0.0 {
            return Err(SpeedGridError::NonPositiveStep { step });
        }
        if stop < start {
            return Err(SpeedGridError::StopBeforeStart { start, stop });
        }
        let steps = (stop - start) / step;
        let nearest = steps.round();
        let ends_at_stop = (steps - nearest).abs() <= STOP_TOLERANCE;
        let last = if ends_at_stop { nearest } else { steps.floor() };
        if last >= MAX_SPEEDS as f64 {
            return Err(SpeedGridError::TooManySpeeds { count: last + 1.0 });
        }
        Ok(Self { start, step, last: last as usize, ends_at_stop, stop })
    }

    /// The speeds in increasing order; the last one is STOP exactly when STOP is on the grid.
    pub fn speeds(&self) -> Vec<f64> {
        (0..=self.last)
            .map(|i| if i == self.last && self.ends_at_stop { self.stop } else { self.start + i as f64 * self.step })
            .collect()
    }
}

impl FromStr for SpeedGrid {
    type Err = SpeedGridError;

    /// Parses `START:STOP:STEP`, e.g. `0:10:0.1`.
    fn from_str(text: &str) -> Result<Self, Self::Err> {
        let fields: Vec<&str> = text.split(':').collect();
        let [start, stop, step] = fields[..] else {
            return Err(SpeedGridError::Format { text: text.to_string() });
        };
        let number = |field: &'static str, text: &str| {
            text.trim().parse::<f64>().map_err(|_| SpeedGridError::NotANumber { field, text: text.to_string() })
        };
        Self::new(number("START", start)?, number("STOP", stop)?, number("STEP", step)?)
    }
}

/// Why a speed grid is invalid.
#[derive(Debug, Clone, PartialEq)]
pub enum SpeedGridError {
    /// Not three fields separated by `:`.
    Format {
        /// The text given.
        text: String,
    },
    /// A field that does not parse as a number.
    NotANumber {
        /// Which field: `START`, `STOP` or `STEP`.
        field: &'static str,
        /// The field's text.
        text: String,
    },
    /// A field that is NaN or infinite.
    NotFinite {
        /// Which field: `START`, `STOP` or `STEP`.
        field: &'static str,
        /// Its value.
        value: f64,
    },
    /// A field that is non-zero but below the smallest normal double in magnitude.
    Subnormal {
        /// Which field: `START`, `STOP` or `STEP`.
        field: &'static str,
        /// Its value.
        value: f64,
    },
    /// START or STOP beyond ±[`MAX_SPEED`].
    AboveLimit {
        /// Which field: `START` or `STOP`.
        field: &'static str,
        /// Its value (m/s).
        value: f64,
    },
    /// STEP is zero or negative.
    NonPositiveStep {
        /// The step given (m/s).
        step: f64,
    },
    /// STOP is below START.
    StopBeforeStart {
        /// START (m/s).
        start: f64,
        /// STOP (m/s).
        stop: f64,
    },
    /// The grid would hold more than [`MAX_SPEEDS`] speeds.
    TooManySpeeds {
        /// The number of speeds it would hold.
        count: f64,
    },
}

impl fmt::Display for SpeedGridError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SpeedGridError::Format { text } => {
                write!(f, "speed grid `{text}`: expected START:STOP:STEP in m/s, e.g. 0:10:0.1")
            }
            SpeedGridError::NotANumber { field, text } => {
                write!(f, "speed grid {field} `{text}` is not a number")
            }
            SpeedGridError::NotFinite { field, value } => {
                write!(f, "speed grid {field} must be finite, got {value}")
            }
            SpeedGridError::Subnormal { field, value } => {
                write!(
                    f,
                    "speed grid {field} must be 0 or at least {:e} in magnitude, got {value:e}",
                    f64::MIN_POSITIVE
                )
            }
            SpeedGridError::AboveLimit { field, value } => {
                write!(f, "speed grid {field} must lie within ±{MAX_SPEED} m/s, got {value:e}")
            }
            SpeedGridError::NonPositiveStep { step } => {
                write!(f, "speed grid STEP must be positive, got {step}")
            }
            SpeedGridError::StopBeforeStart { start, stop } => {
                write!(f, "speed grid STOP ({stop}) must not be below START ({start})")
            }
            SpeedGridError::TooManySpeeds { count } => {
                write!(f, "speed grid has {count} speeds, more than the {MAX_SPEEDS} allowed: use a larger STEP")
            }
        }
    }
}

impl std::error::Error for SpeedGridError {}

#[cfg(test)]
mod tests {
    use super::*;

    fn speeds(text: &str) -> Vec<f64> {
        text.parse::<SpeedGrid>().unwrap().speeds()
    }

    #[test]
    fn includes_stop_when_on_the_grid() {
        assert_eq!(speeds("0:10:1"), (0..=10).map(f64::from).collect::<Vec<_>>());
        let tenths = speeds("0:1:0.1");
        assert_eq!(tenths.len(), 11);
        assert_eq!(tenths[3], 3.0 * 0.1);
        assert_eq!(tenths[10], 1.0);
        assert_eq!(speeds(" 2 : 2 : 0.5 "), [2.0]);
        for subnormal in ["1e-320:1:0.1", "0:1e-310:0.1", "0:1:5e-324"] {
            let error = subnormal.parse::<SpeedGrid>().unwrap_err().to_string();
            assert!(error.contains("must be 0 or at least 2.2250738585072014e-308 in magnitude"), "{error}");
        }
    }

    #[test]
    fn stops_below_stop_when_off_the_grid() {
        assert_eq!(speeds("0:1:0.3"), [0.0, 0.3, 0.6, 0.8999999999999999]);
        assert_eq!(speeds("1:2:5"), [1.0]);
    }

    #[test]
    fn speeds_are_start_plus_multiples_of_step() {
        let speeds = speeds("0.5:20:0.25");
        assert_eq!(speeds.len(), 79);
        assert!(speeds.iter().enumerate().all(|(i, &v)| v == 0.5 + i as f64 * 0.25));
    }

    #[test]
    fn rejects_malformed_grids() {
        let error = |text: &str| text.parse::<SpeedGrid>().unwrap_err();
        assert_eq!(error("0:10"), SpeedGridError::Format { text: "0:10".into() });
        assert_eq!(error("0:1:2:3"), SpeedGridError::Format { text: "0:1:2:3".into() });
        assert_eq!(error("0:ten:1"), SpeedGridError::NotANumber { field: "STOP", text: "ten".into() });
        assert_eq!(error("0:10:0"), SpeedGridError::NonPositiveStep { step: 0.0 });
        assert_eq!(error("0:10:-1"), SpeedGridError::NonPositiveStep { step: -1.0 });
        assert_eq!(error("5:1:1"), SpeedGridError::StopBeforeStart { start: 5.0, stop: 1.0 });
        assert_eq!(error("0:inf:1"), SpeedGridError::NotFinite { field: "STOP", value: f64::INFINITY });
        assert!(matches!(error("NaN:1:1"), SpeedGridError::NotFinite { field: "START", .. }));
        assert!(matches!(error("0:1e3:1e-4"), SpeedGridError::TooManySpeeds { .. }));
        assert_eq!(error("0:1e300:1e299"), SpeedGridError::AboveLimit { field: "STOP", value: 1e300 });
        assert_eq!(error("-2e4:0:1"), SpeedGridError::AboveLimit { field: "START", value: -2e4 });
    }

    #[test]
    fn messages_name_the_offending_field() {
        let message = "0:10:-1".parse::<SpeedGrid>().unwrap_err().to_string();
        assert_eq!(message, "speed grid STEP must be positive, got -1");
        let message = "a:10:1".parse::<SpeedGrid>().unwrap_err().to_string();
        assert_eq!(message, "speed grid START `a` is not a number");
    }
}
