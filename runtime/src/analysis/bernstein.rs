//! Real roots of a polynomial given by its Bernstein coefficients on `[0, 1]`.
//!
//! Descartes' rule of signs in the Bernstein basis: the number of sign changes of the
//! coefficients on an interval bounds the number of roots there, and equals it when it is 0
//! or 1. The interval is halved by de Casteljau's algorithm until each piece holds at most one
//! sign change; [`polish`] takes each isolated root to a few ulps in its bracket. Roots of even
//! multiplicity, where the sign does not change, are not reported.

/// Highest degree isolated: the discriminant of a sextic (three coordinates) in the speed.
pub(super) const MAX_DEGREE: usize = 30;

/// A piece narrower than this (relative to its position) with several sign changes is a
/// cluster of roots closer than rounding separates: reported as one root when the sign
/// changes across it, as none otherwise.
const CLUSTER_WIDTH: f64 = 16.0 * f64::EPSILON;

/// Newton steps allowed in one bracket; each step at least halves the bracket or converges
/// quadratically, so this is never reached for a bracket of doubles.
const POLISH_STEPS: usize = 128;

/// An isolated root of the polynomial, in `t ∈ [0, 1]`.
#[derive(Debug, Clone, Copy)]
pub(super) enum Isolated {
    /// The only root in `(lower, upper)`, where the polynomial is negative just above
    /// `lower` when `rising`; `start` is where its control polygon (the Bernstein
    /// coefficients at t = i/d) crosses zero, close to the root.
    Bracket { lower: f64, upper: f64, rising: bool, start: f64 },
    /// A root exactly at a point where the interval was halved.
    At(f64),
}

/// A piece of `[0, 1]` still to examine, or a root found exactly at a split point.
#[derive(Debug, Clone, Copy)]
enum Piece {
    Interval { lower: f64, width: f64 },
    Root(f64),
}

/// The buffers of the isolation, kept by the caller across isolations so that none allocates.
#[derive(Debug, Default)]
pub(super) struct Scratch {
    pieces: Vec<Piece>,
    /// The Bernstein coefficients of the pending pieces, a piece after the other.
    stacked: Vec<f64>,
}

impl Scratch {
    /// Buffers for `pieces` pending pieces without growing.
    pub(super) fn with_capacity(pieces: usize) -> Self {
        Self { pieces: Vec::with_capacity(pieces), stacked: Vec::with_capacity(pieces * (MAX_DEGREE + 1)) }
    }
}

/// Calls `found` on each root of odd multiplicity of `Σ b[i] B_i(t)` in `(0, 1)`, ascending;
/// `b` holds at most [`MAX_DEGREE`] + 1 coefficients.
pub(super) fn isolate(b: &[f64], scratch: &mut Scratch, mut found: impl FnMut(Isolated)) {
    let length = b.len();
    let Some(degree) = length.checked_sub(1) else { return };
    let Scratch { pieces, stacked } = scratch;
    // Depth first, lower piece first, so the roots come out ascending.
    pieces.clear();
    stacked.clear();
    pieces.push(Piece::Interval { lower: 0.0, width: 1.0 });
    stacked.extend_from_slice(b);
    let (mut left, mut right) = ([0.0; MAX_DEGREE + 1], [0.0; MAX_DEGREE + 1]);
    let (left, right) = (&mut left[..length], &mut right[..length]);
    while let Some(piece) = pieces.pop() {
        let (lower, width) = match piece {
            Piece::Root(at) => {
                found(Isolated::At(at));
                continue;
            }
            Piece::Interval { lower, width } => (lower, width),
        };
        let coefficients = &stacked[stacked.len() - length..];
        let changes = sign_changes(coefficients);
        if changes == 1 || (changes > 1 && width <= CLUSTER_WIDTH * (lower + width)) {
            // An odd number of changes: the sign differs between the two ends.
            if changes % 2 == 1 {
                let rising = first_nonzero(coefficients.iter()) < 0.0;
                let start = lower + width * control_polygon_root(coefficients);
                found(Isolated::Bracket { lower, upper: lower + width, rising, start });
            }
        } else if changes > 1 {
            de_casteljau_halves(coefficients, left, right);
            let middle = lower + 0.5 * width;
            let across = first_nonzero(left.iter().rev()) * first_nonzero(right.iter());
            stacked.truncate(stacked.len() - length);
            pieces.push(Piece::Interval { lower: middle, width: 0.5 * width });
            stacked.extend_from_slice(right);
            // A root exactly at the split is an end value of both halves, found by neither.
            if left[degree] == 0.0 && across < 0.0 {
                pieces.push(Piece::Root(middle));
            }
            pieces.push(Piece::Interval { lower, width: 0.5 * width });
            stacked.extend_from_slice(left);
            continue;
        }
        stacked.truncate(stacked.len() - length);
    }
}

/// The root in `(a, b)` of a function whose value and slope `value_and_slope` gives, which
/// changes sign there (negative just above `a` when `rising`), by Newton's method from
/// `start`, falling back to bisection whenever a step would leave the bracket, until a step
/// or the bracket is below `tolerance` relative to the root (and to `b`, so that a root at 0
/// ends the halving too).
pub(super) fn polish(
    value_and_slope: impl Fn(f64) -> (f64, f64),
    (mut a, mut b): (f64, f64),
    rising: bool,
    start: f64,
    tolerance: f64,
) -> f64 {
    let resolution = 2.0 * tolerance * b.abs();
    let mut x = if a < start && start < b { start } else { 0.5 * (a + b) };
    for _ in 0..POLISH_STEPS {
        let (value, slope) = value_and_slope(x);
        if value == 0.0 {
            return x;
        }
        if (value < 0.0) == rising {
            a = x;
        } else {
            b = x;
        }
        let newton = x - value / slope;
        // A step below the rounding of x: x is the root (stepping on could land on the far
        // side of the bracket end just set to x, and bisect away from it).
        if (newton - x).abs() <= f64::EPSILON * x.abs() {
            return newton;
        }
        let next = if a < newton && newton < b { newton } else { 0.5 * (a + b) };
        let settled =
            (next - x).abs() <= f64::EPSILON * next.abs() || b - a <= resolution.max(2.0 * f64::EPSILON * b.abs());
        x = next;
        if settled {
            break;
        }
    }
    x
}

/// Where the control polygon of `coefficients` (the points (i/d, b_i)) first crosses zero,
/// in `[0, 1]`.
fn control_polygon_root(coefficients: &[f64]) -> f64 {
    let degree = (coefficients.len() - 1) as f64;
    coefficients
        .windows(2)
        .enumerate()
        .find(|(_, pair)| pair[0] * pair[1] <= 0.0 && pair[0] != pair[1])
        .map_or(0.5, |(i, pair)| (i as f64 + pair[0] / (pair[0] - pair[1])) / degree)
}

/// The first non-zero value (0 when all are zero): the sign of the polynomial just inside
/// the end of a piece where the coefficients start.
fn first_nonzero<'a>(mut coefficients: impl Iterator<Item = &'a f64>) -> f64 {
    coefficients.find(|&&c| c != 0.0).copied().unwrap_or(0.0)
}

/// Sign changes along `coefficients`, zeros skipped.
fn sign_changes(coefficients: &[f64]) -> usize {
    let mut previous = 0.0;
    let mut changes = 0;
    for &c in coefficients.iter().filter(|&&c| c != 0.0) {
        if previous * c < 0.0 {
            changes += 1;
        }
        previous = c;
    }
    changes
}

/// The Bernstein coefficients of the same polynomial on the two halves of the interval.
fn de_casteljau_halves(coefficients: &[f64], left: &mut [f64], right: &mut [f64]) {
    let degree = coefficients.len() - 1;
    right.copy_from_slice(coefficients);
    left[0] = right[0];
    for (level, first) in left.iter_mut().enumerate().skip(1) {
        for i in 0..=degree - level {
            right[i] = 0.5 * (right[i] + right[i + 1]);
        }
        *first = right[0];
    }
}
