//! The gains of one feedback path that stabilise a design at one speed.
//!
//! A gain K on the path from state x_c to the input acting on coordinate r adds K (or K s,
//! for a rate) to entry (r, c) of `A(s) = M s² + C s + K`, and a determinant is affine in
//! each entry: the closed loop's characteristic polynomial is `p(s; K) = p₀(s) + K p₁(s)`
//! with p₁ the cofactor of that entry (times s for a rate). Its leading coefficient, det M,
//! does not depend on K, so the eigenvalues move continuously with K and stability can
//! change only where one reaches the imaginary axis:
//!
//! - at 0, where the Routh–Hurwitz condition `a₀(K) = p₀(0) + K p₁(0) = 0`, a linear equation;
//! - at ±iω, where the Hurwitz determinant `Δ_{2n−1}(K)` vanishes. With the even and odd parts
//!   `p(s) = E(s²) + s O(s²)`, `p(iω) = 0` needs `E₀ + K E₁ = 0` and `O₀ + K O₁ = 0` at
//!   y = −ω², so y is a negative root of `E₀ O₁ − E₁ O₀`, a polynomial whose roots give every
//!   such K at once. Each K is then bracketed on `Δ_{2n−1}` and refined by Brent's method to
//!   full double precision.
//!
//! Between consecutive thresholds stability is constant and is decided at one gain by the
//! Routh–Hurwitz criterion.

use nalgebra::Complex;

use crate::CanonicalForm;
use crate::analysis::critical::brent;
use crate::analysis::eigen::polynomial_roots;
use crate::analysis::linalg::determinant;

use super::feedback::FeedbackPath;
use super::polynomial::{characteristic, cofactor, even_odd, multiply, trimmed};

/// The gains of one path that make every eigenvalue's real part negative at one speed.
#[derive(Debug, Clone, PartialEq)]
pub struct StabilisingGains {
    /// The forward speed (m/s).
    pub speed: f64,
    /// The feedback path.
    pub path: FeedbackPath,
    /// The stabilising gains as disjoint open intervals `(lo, hi)` in increasing order;
    /// `None` is −∞ as `lo` and +∞ as `hi`. Empty when no gain stabilises.
    pub intervals: Vec<(Option<f64>, Option<f64>)>,
    /// The stabilising gain of least magnitude: 0 when an interval contains 0, otherwise the
    /// finite end of an interval nearest 0 (the negative one on a tie), a threshold where an
    /// eigenvalue is on the imaginary axis; `None` when no gain stabilises.
    pub least_gain: Option<f64>,
}

/// `p₀ + K p₁` of one path at one speed.
struct Loop {
    open: Vec<f64>,
    path: Vec<f64>,
}

impl Loop {
    fn at(&self, gain: f64, out: &mut [f64]) {
        for ((c, &a), &b) in out.iter_mut().zip(&self.open).zip(&self.path) {
            *c = a + gain * b;
        }
    }
}

/// The stabilising gains of `path` for `form` (which may already carry other gains) at speed
/// `v` (m/s).
pub fn stabilising_gains(form: &CanonicalForm, v: f64, path: FeedbackPath) -> StabilisingGains {
    let open = characteristic(form, v);
    let cofactor = cofactor(form, v, path.row, path.state.coordinate);
    let mut through = if path.state.rate { multiply(&[0.0, 1.0], &cofactor) } else { cofactor };
    through.resize(open.len(), 0.0);
    let closed = Loop { open, path: through };

    let mut thresholds = oscillatory_thresholds(&closed);
    if closed.path[0] != 0.0 {
        thresholds.push(-closed.open[0] / closed.path[0]);
    }
    thresholds.sort_by(f64::total_cmp);
    thresholds.dedup();

    let mut scratch = Scratch::new(closed.open.len());
    let stable_at = |gain: f64, scratch: &mut Scratch| {
        closed.at(gain, &mut scratch.coefficients);
        hurwitz_stable(&scratch.coefficients, &mut scratch.matrix)
    };
    // One gain inside each stretch between thresholds, and beyond the outer ones.
    let mut intervals: Vec<(Option<f64>, Option<f64>)> = Vec::new();
    let bounds: Vec<Option<f64>> =
        std::iter::once(None).chain(thresholds.iter().copied().map(Some)).chain(std::iter::once(None)).collect();
    for pair in bounds.windows(2) {
        let inside = match (pair[0], pair[1]) {
            (None, None) => 0.0,
            (None, Some(hi)) => hi - hi.abs().max(1.0),
            (Some(lo), None) => lo + lo.abs().max(1.0),
            (Some(lo), Some(hi)) => 0.5 * (lo + hi),
        };
        if !stable_at(inside, &mut scratch) {
            continue;
        }
        match intervals.last_mut() {
            // A threshold where stability does not change (a tangency) joins two stretches.
            Some(last) if last.1 == pair[0] => last.1 = pair[1],
            _ => intervals.push((pair[0], pair[1])),
        }
    }
    StabilisingGains { speed: v, path, least_gain: least_gain(&intervals), intervals }
}

fn least_gain(intervals: &[(Option<f64>, Option<f64>)]) -> Option<f64> {
    if intervals.iter().any(|&(lo, hi)| lo.is_none_or(|lo| lo < 0.0) && hi.is_none_or(|hi| hi > 0.0)) {
        return Some(0.0);
    }
    intervals
        .iter()
        .flat_map(|&(lo, hi)| [lo, hi])
        .flatten()
        .min_by(|a, b| a.abs().total_cmp(&b.abs()).then(a.total_cmp(b)))
}

/// Every gain at which a pair of eigenvalues is at ±iω, ω > 0: from the negative real roots
/// y = −ω² of `E₀ O₁ − E₁ O₀`, each refined as a root of `Δ_{2n−1}(K)`.
fn oscillatory_thresholds(closed: &Loop) -> Vec<f64> {
    let ((e0, o0), (e1, o1)) = (even_odd(&closed.open), even_odd(&closed.path));
    let (a, b) = (multiply(&e0, &o1), multiply(&e1, &o0));
    let eliminant: Vec<f64> = (0..a.len().max(b.len()))
        .map(|k| a.get(k).copied().unwrap_or(0.0) - b.get(k).copied().unwrap_or(0.0))
        .collect();
    let eliminant = trimmed(&eliminant);
    if eliminant.len() < 2 {
        return Vec::new();
    }
    let value = |c: &[f64], y: f64| c.iter().rev().fold(0.0, |sum, &x| sum * y + x);
    let estimates: Vec<f64> = polynomial_roots(eliminant)
        .into_iter()
        .filter(|y: &Complex<f64>| y.im == 0.0 && y.re < 0.0)
        .filter_map(|y| {
            let (even, odd) = (value(&e1, y.re), value(&o1, y.re));
            // The better conditioned of the two equations for K.
            if even.abs() >= odd.abs() && even != 0.0 {
                Some(-value(&e0, y.re) / even)
            } else if odd != 0.0 {
                Some(-value(&o0, y.re) / odd)
            } else {
                None
            }
        })
        .filter(|k| k.is_finite())
        .collect();
    let mut scratch = Scratch::new(closed.open.len());
    estimates.iter().map(|&estimate| refine(closed, estimate, &estimates, &mut scratch)).collect()
}

/// The root of `Δ_{2n−1}(K)` at `estimate`, bracketed within half the distance to the other
/// estimates and refined by Brent's method; the estimate itself where Δ does not change sign
/// (a double root, at which stability does not change).
fn refine(closed: &Loop, estimate: f64, others: &[f64], scratch: &mut Scratch) -> f64 {
    let degree = closed.open.len() - 1;
    let mut delta = |gain: f64| {
        closed.at(gain, &mut scratch.coefficients);
        hurwitz_minor(&scratch.coefficients, degree - 1, &mut scratch.matrix)
    };
    let room =
        others.iter().filter(|&&k| k != estimate).map(|&k| 0.5 * (k - estimate).abs()).fold(f64::INFINITY, f64::min);
    let mut half_width = 64.0 * f64::EPSILON * estimate.abs().max(f64::MIN_POSITIVE);
    while half_width < room.min(estimate.abs().max(1.0)) {
        let (lo, hi) = (estimate - half_width, estimate + half_width);
        let (at_lo, at_hi) = (delta(lo), delta(hi));
        if at_lo == 0.0 {
            return lo;
        }
        if at_hi == 0.0 {
            return hi;
        }
        if at_lo * at_hi < 0.0 {
            return brent(delta, (lo, at_lo), (hi, at_hi));
        }
        half_width *= 4.0;
    }
    estimate
}

/// Buffers for the coefficients of one closed loop and a Hurwitz matrix.
struct Scratch {
    coefficients: Vec<f64>,
    matrix: Vec<f64>,
}

impl Scratch {
    fn new(length: usize) -> Self {
        Scratch { coefficients: vec![0.0; length], matrix: vec![0.0; length * length] }
    }
}

/// The Hurwitz minor Δ_order of `c` (constant term first) with the leading coefficient made
/// positive: the determinant of H[r][k] = a_{2k−r+1}, a_i the coefficient of s^(degree−i).
fn hurwitz_minor(c: &[f64], order: usize, matrix: &mut [f64]) -> f64 {
    let degree = c.len() - 1;
    let sign = c[degree].signum();
    let a = |i: usize| if i <= degree { sign * c[degree - i] } else { 0.0 };
    let minor = &mut matrix[..order * order];
    for r in 0..order {
        for k in 0..order {
            minor[r * order + k] = (2 * k + 1).checked_sub(r).map_or(0.0, a);
        }
    }
    determinant(minor, order)
}

/// Whether every root of `c` has a negative real part (Liénard–Chipart: every coefficient of
/// the leading one's sign and the Hurwitz minors of the orders of the degree's parity
/// positive).
fn hurwitz_stable(c: &[f64], matrix: &mut [f64]) -> bool {
    let degree = c.len() - 1;
    let sign = c[degree].signum();
    c.iter().all(|&a| a * sign > 0.0) && (2..degree).rev().step_by(2).all(|order| hurwitz_minor(c, order, matrix) > 0.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_least_gain_is_zero_inside_an_interval_and_else_the_nearest_end() {
        assert_eq!(least_gain(&[(None, Some(-3.0)), (Some(-1.0), Some(2.0))]), Some(0.0));
        assert_eq!(least_gain(&[(None, Some(-3.0)), (Some(2.0), None)]), Some(2.0));
        assert_eq!(least_gain(&[(Some(-2.0), Some(-1.5)), (Some(2.0), None)]), Some(-1.5));
        assert_eq!(least_gain(&[(None, Some(-2.0)), (Some(2.0), None)]), Some(-2.0));
        assert_eq!(least_gain(&[]), None);
    }

    #[test]
    fn a_damped_oscillator_is_stabilised_by_positive_rate_gains() {
        // s² + K s + 4 (p₀ = s² + 4, p₁ = s): stable exactly for K > 0.
        let closed = Loop { open: vec![4.0, 0.0, 1.0], path: vec![0.0, 1.0, 0.0] };
        let mut scratch = Scratch::new(3);
        for (gain, stable) in [(0.5, true), (-0.5, false), (1e-6, true)] {
            closed.at(gain, &mut scratch.coefficients);
            assert_eq!(hurwitz_stable(&scratch.coefficients, &mut scratch.matrix), stable, "{gain}");
        }
        let thresholds = oscillatory_thresholds(&closed);
        assert!(thresholds.len() == 1 && thresholds[0].abs() < 1e-12, "{thresholds:?}");
    }
}
