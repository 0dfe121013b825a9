//! The transfer function from an input to a canonical coordinate of the linearised equations,
//! exact as polynomials, and its frequency response.
//!
//! With `A(s) = M s² + C(v) s + K(v)` and the input acting on coordinate j, the response of
//! coordinate k is `X_k(s) = (A⁻¹)[k][j] = cof_jk A(s) / det A(s)`: the numerator is the
//! cofactor of entry (j, k) and the denominator the characteristic polynomial, both expanded
//! exactly and divided by det M, which makes the denominator monic. Its roots, the poles,
//! are the eigenvalues at that speed.

use std::fmt;

use nalgebra::Complex;

use crate::CanonicalForm;
use crate::analysis::eigen::polynomial_roots;
use crate::analysis::{CharacteristicPolynomial, Eigenvalue};

use super::polynomial::{cofactor, trimmed};

/// Most frequencies one response is evaluated at.
pub const MAX_FREQUENCIES: usize = 1_000_000;

/// A transfer function at one speed, coefficients in descending powers of s.
#[derive(Debug, Clone, PartialEq)]
pub struct TransferFunction {
    /// The forward speed (m/s).
    pub speed: f64,
    /// The numerator, divided by det M, without leading zeros (empty when it is 0).
    pub numerator: Vec<f64>,
    /// The denominator det A(s) / det M, monic.
    pub denominator: Vec<f64>,
    /// The roots of the numerator (1/s), sorted by real part.
    pub zeros: Vec<Eigenvalue>,
    /// The roots of the denominator: the eigenvalues at the speed (1/s), sorted by real part.
    pub poles: Vec<Eigenvalue>,
}

/// The frequency response `X(iω)` at a list of angular frequencies.
#[derive(Debug, Clone, PartialEq)]
pub struct FrequencyResponse {
    /// ω (rad/s).
    pub frequencies: Vec<f64>,
    /// |X(iω)| (the output's unit per the input's, e.g. rad/(N·m)).
    pub magnitude: Vec<f64>,
    /// 20 log₁₀ |X(iω)| (dB).
    pub magnitude_db: Vec<f64>,
    /// arg X(iω) in degrees, continuous along the frequencies: each value within 180° of
    /// the one before, the first in (−180°, 180°].
    pub phase_deg: Vec<f64>,
}

/// A frequency range that cannot be evaluated.
#[derive(Debug, Clone, PartialEq)]
pub struct FrequencyRangeError(String);

impl fmt::Display for FrequencyRangeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for FrequencyRangeError {}

/// `count` angular frequencies from `start` to `stop` (rad/s), evenly spaced in log ω.
pub fn log_spaced(start: f64, stop: f64, count: usize) -> Result<Vec<f64>, FrequencyRangeError> {
    let fail = |message: String| Err(FrequencyRangeError(message));
    if !(start.is_finite() && start > 0.0) {
        return fail(format!("the lowest frequency must be a number above 0 rad/s, got {start}"));
    }
    if !(stop.is_finite() && stop >= start) {
        return fail(format!(
            "the highest frequency must be finite and at least the lowest, {start} rad/s; got {stop}"
        ));
    }
    if count == 0 || count > MAX_FREQUENCIES || (count == 1 && stop != start) {
        return fail(format!(
            "{count} frequencies: expected 1 (with START = STOP) to {MAX_FREQUENCIES}, or 2 or more for a range"
        ));
    }
    let (low, high) = (start.ln(), stop.ln());
    let last = (count - 1).max(1) as f64;
    Ok((0..count).map(|i| if i + 1 == count { stop } else { (low + (high - low) * i as f64 / last).exp() }).collect())
}

impl TransferFunction {
    /// The transfer function of `form` (with `polynomial` its characteristic polynomial) at
    /// speed `v` (m/s), from an input acting on canonical coordinate `input_row` to canonical
    /// coordinate `output`.
    pub fn new(
        form: &CanonicalForm,
        polynomial: &CharacteristicPolynomial,
        v: f64,
        input_row: usize,
        output: usize,
    ) -> Self {
        let mut denominator = vec![0.0; polynomial.degree() + 1];
        polynomial.coefficients_at(v, &mut denominator);
        let det_m = polynomial.leading_coefficient();
        let cofactor = cofactor(form, v, input_row, output);
        let numerator = trimmed(&cofactor);
        let mut zeros: Vec<Eigenvalue> = if numerator.len() > 1 {
            polynomial_roots(numerator).iter().map(|z| (z.re, z.im)).collect()
        } else {
            Vec::new()
        };
        zeros.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
        TransferFunction {
            speed: v,
            numerator: numerator.iter().rev().map(|a| a / det_m).collect(),
            denominator: denominator.iter().rev().map(|a| a / det_m).collect(),
            zeros,
            poles: polynomial.eigenvalues(v),
        }
    }

    /// X(iω) at the angular frequency `omega` (rad/s).
    pub fn at(&self, omega: f64) -> Complex<f64> {
        let s = Complex::new(0.0, omega);
        descending(&self.numerator, s) / descending(&self.denominator, s)
    }

    /// The response at each of `frequencies` (rad/s, increasing).
    pub fn response(&self, frequencies: &[f64]) -> FrequencyResponse {
        let mut phase_deg: Vec<f64> = Vec::with_capacity(frequencies.len());
        let mut magnitude = Vec::with_capacity(frequencies.len());
        for &omega in frequencies {
            let x = self.at(omega);
            let principal = x.im.atan2(x.re).to_degrees();
            let phase = match phase_deg.last() {
                Some(&previous) => principal + 360.0 * ((previous - principal) / 360.0).round(),
                None => principal,
            };
            phase_deg.push(phase);
            magnitude.push(x.norm());
        }
        FrequencyResponse {
            frequencies: frequencies.to_vec(),
            magnitude_db: magnitude.iter().map(|m| 20.0 * m.log10()).collect(),
            magnitude,
            phase_deg,
        }
    }
}

/// The polynomial with coefficients `c` in descending powers at `z`, by Horner's rule.
fn descending(c: &[f64], z: Complex<f64>) -> Complex<f64> {
    c.iter().fold(Complex::new(0.0, 0.0), |sum, &a| sum * z + a)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frequencies_are_log_spaced_and_bad_ranges_refused() {
        let f = log_spaced(0.1, 100.0, 4).unwrap();
        for (got, want) in f.iter().zip([0.1, 1.0, 10.0, 100.0]) {
            assert!((got - want).abs() <= 1e-14 * want, "{f:?}");
        }
        assert_eq!(log_spaced(2.0, 2.0, 1).unwrap(), vec![2.0]);
        for (start, stop, n) in [(0.0, 1.0, 10), (-1.0, 1.0, 10), (1.0, 0.5, 10), (1.0, 2.0, 0), (1.0, f64::NAN, 3)] {
            assert!(log_spaced(start, stop, n).is_err(), "{start}:{stop}:{n}");
        }
    }
}
