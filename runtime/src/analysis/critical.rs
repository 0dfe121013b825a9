//! Critical speeds and self-stable speed intervals.
//!
//! Stability can change with speed only where an eigenvalue crosses the imaginary axis. With
//! `p(s) = Σ c_k s^k` the characteristic polynomial at speed `v` (det M ≠ 0, so no eigenvalue
//! escapes to infinity), that happens at the roots in `v` of two smooth functions:
//!
//! - a real eigenvalue passes through 0 ⇔ `c_0 = det K(v) = 0`;
//! - a complex pair passes through ±iω ⇔ the Hurwitz determinant `Δ_{2n-1}` of `p` is 0
//!   (Δ_{2n-1} vanishes exactly when two roots sum to zero, Gantmacher ch. XV); it is
//!   evaluated as the resultant of the even and odd parts of `p`, which is the same up to
//!   a constant factor.
//!
//! Two real eigenvalues meet (and leave the real axis as a pair) at the roots of the
//! discriminant of `p`, the resultant of `p` and `p'` up to a constant factor. Both
//! resultants are determinants of Bézout matrices (order n and 2n).
//!
//! The coefficients of `p` are polynomials in `v`, so both functions and the discriminant are
//! too, of degrees known from the structure of `p` (n(2n − 1) and 2n(2n − 1) in v, or about
//! half that in v² when `p` is speed-symmetric). det K(v), a coefficient of p, is taken as it
//! is, a polynomial in v² (closed form when quadratic, as for two coordinates). The
//! resultants are never expanded: each is evaluated at degree + 1 Chebyshev points of the
//! speed range (a small numeric Bézout determinant each; private module `interpolation`),
//! which gives the polynomial exactly up to rounding, piece by piece above
//! [`DEFAULT_MAX_SPEED`]; its Bernstein coefficients isolate the roots by Descartes' rule of
//! signs (module `bernstein`) and Newton's method polishes them on the interpolant. Each root
//! is then refined on the function itself, evaluated from p's coefficients at one speed, since
//! the interpolant carries the rounding of the largest values on its interval: one Newton step
//! with the interpolant's slope, secant steps where that step is long, and a bracket with
//! Brent's method where those leave its neighbourhood. Where a degree exceeds what the
//! interpolation handles (the discriminant from four coordinates on), the function is sampled
//! instead on a grid of [`BRACKET_STEP`] and each sign change refined by Brent's method; the
//! tests compare both ways on 10 000 random designs.
//!
//! The intervals between consecutive crossings are classified at their midpoints by the
//! Liénard–Chipart criterion, the collisions below the weave speed by the number of real
//! eigenvalues on either side (a Sturm count). Which function vanished tells how the stability changed: a
//! `det K` root is a real crossing, a `Δ` root that bounds a stable interval is an
//! oscillatory one (a real pair ±a cannot bound one: a > 0 is unstable).

use std::iter;

use serde::Serialize;

use crate::CanonicalForm;

use super::bernstein::Scratch;
use super::characteristic::MAX_DOF;
use super::interpolation::{self, Interpolant};
use super::linalg::{bezout_determinant, determinant};
use super::polynomial::Polynomial;
use super::{AnalysisError, CharacteristicPolynomial};

/// Upper end (m/s) of the speed range analysed by default.
pub const DEFAULT_MAX_SPEED: f64 = 20.0;

/// Grid spacing (m/s) on which sign changes are bracketed where an event polynomial's
/// degree is too high to isolate its roots. Crossings of different kinds are
/// found however close (a weave and a capsize speed 1 mm/s apart give a 1 mm/s stable
/// range), but two roots of the same function closer than this can be missed together: a
/// mode whose real part just touches zero, or two collisions in one step.
pub const BRACKET_STEP: f64 = 0.1;

/// The refinement of a root of an event polynomial on its event function, all relative to the
/// speed (at least 1 m/s): a first Newton step (the function's value over the polynomial's
/// slope) no longer than `NEWTON_SETTLED` is the last, since the root is then off by that
/// step times the slope's relative error; otherwise secant steps follow, at most
/// `SECANT_STEPS`, none of which may move farther than `SECANT_REACH` from the estimate.
const NEWTON_SETTLED: f64 = 1e-10;
const SECANT_REACH: f64 = 1e-6;
const SECANT_STEPS: usize = 8;
/// How far (relative to the speed, at least 1 m/s) a root of the function is looked for
/// along the Newton step when the secant steps leave `SECANT_REACH`.
const BRACKET_REACH: f64 = 1e-2;

/// The first piece on which an event polynomial is interpolated ends at this speed (m/s),
/// where the critical speeds of bicycles lie; above it, each piece spans a ratio r of the
/// interpolation variable with r^d = `PIECE_GROWTH` for degree d, so that the polynomial's
/// largest value on a piece, whose rounding every interpolated value carries, stays within
/// about that factor of its values near the piece's lower end wherever its roots lie below.
const FIRST_PIECE: f64 = DEFAULT_MAX_SPEED;
const PIECE_GROWTH: f64 = 1e3;

/// Highest speed (m/s) the analysis accepts, 36 000 km/h, far beyond any bicycle. It bounds
/// the bracketing grid to 10⁵ intervals of [`BRACKET_STEP`]; a coarser grid would let the
/// weave and capsize speeds of a usual bicycle fall into one interval unseen.
pub const MAX_SPEED: f64 = 10_000.0;

/// Critical speeds (m/s) of one design on `[0, max_speed]`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Stability {
    /// Lowest speed at which a complex pair (the weave) crosses into the left half-plane and
    /// leaves every eigenvalue there: the start of the self-stable range.
    pub weave_speed: Option<f64>,
    /// End of that stable interval when a real eigenvalue (capsize) crosses zero there.
    pub capsize_speed: Option<f64>,
    /// Highest speed below the weave speed at which two real eigenvalues meet and form a
    /// complex pair (the weave mode's birth).
    pub weave_birth_speed: Option<f64>,
    /// The stable interval that begins at the weave speed, `[weave, end]` with `end` `None`
    /// when it reaches `max_speed`; for a usual bicycle `end` is the capsize speed.
    pub stable_range: Option<(f64, Option<f64>)>,
    /// Every interval of `[0, max_speed]` in which all eigenvalues have negative real parts.
    pub stable_intervals: Vec<(f64, f64)>,
}

/// Whether a bicycle balances itself at one speed, and by how much it misses.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SpeedCheck {
    /// The speed checked (m/s).
    pub speed: f64,
    /// Every eigenvalue has a negative real part at `speed`.
    pub self_stable: bool,
    /// How far `speed` is below the weave speed (m/s), when it is.
    pub below_weave_by: Option<f64>,
    /// How far `speed` is above the capsize speed (m/s), when it is.
    pub above_capsize_by: Option<f64>,
}

impl Stability {
    /// The speed check at `speed` (m/s), which must lie in the analysed range.
    pub fn at(&self, speed: f64) -> SpeedCheck {
        SpeedCheck {
            speed,
            self_stable: self.stable_intervals.iter().any(|&(lo, hi)| lo <= speed && speed <= hi),
            below_weave_by: self.weave_speed.filter(|&w| speed < w).map(|w| w - speed),
            above_capsize_by: self.capsize_speed.filter(|&c| speed > c).map(|c| speed - c),
        }
    }
}

/// Roots an event function usually has on a speed range, to size its buffers once.
const FEW_ROOTS: usize = 8;

/// The critical speeds of `form` on `[0, max_speed]` (m/s).
pub fn stability(form: &CanonicalForm, max_speed: f64) -> Result<Stability, AnalysisError> {
    CharacteristicPolynomial::new(form)?.stability(max_speed)
}

impl CharacteristicPolynomial {
    /// The critical speeds on `[0, max_speed]` (m/s); `max_speed` must be positive and at
    /// most [`MAX_SPEED`].
    pub fn stability(&self, max_speed: f64) -> Result<Stability, AnalysisError> {
        self.stability_by(max_speed, None)
    }

    /// The critical speeds with every event function sampled on a grid of spacing
    /// `sampled` (m/s) when given, else from the roots of their polynomials.
    fn stability_by(&self, max_speed: f64, sampled: Option<f64>) -> Result<Stability, AnalysisError> {
        if !(max_speed.is_finite() && max_speed > 0.0) {
            return Err(AnalysisError::InvalidSpeed {
                what: "maximum speed",
                expected: "positive and finite",
                value: max_speed,
            });
        }
        if max_speed > MAX_SPEED {
            return Err(AnalysisError::SpeedAboveLimit { what: "maximum speed", value: max_speed });
        }
        let mut functions = EventFunctions::new(self, sampled);
        // One buffer for the roots of each function in turn; both sized once for the usual
        // few roots, so that they seldom grow.
        let mut speeds = Vec::with_capacity(FEW_ROOTS);
        let mut crossings = Vec::with_capacity(2 * FEW_ROOTS);
        for event in [Event::RealCrossing, Event::OscillatoryCrossing] {
            functions.roots(event, max_speed, &mut speeds);
            crossings.extend(speeds.iter().map(|&speed| Crossing { speed, event }));
        }
        crossings.sort_by(|a, b| a.speed.total_cmp(&b.speed).then(a.event.cmp(&b.event)));
        let intervals = functions.stable_intervals(&crossings, max_speed);
        let weave = intervals.iter().find(|interval| interval.entered_by == Some(Event::OscillatoryCrossing));
        let weave_speed = weave.map(|interval| interval.lower);
        Ok(Stability {
            weave_speed,
            capsize_speed: weave
                .filter(|interval| interval.left_by == Some(Event::RealCrossing))
                .map(|interval| interval.upper),
            weave_birth_speed: weave_speed.and_then(|speed| functions.weave_birth(speed, &mut speeds)),
            stable_range: weave.map(|interval| (interval.lower, interval.left_by.map(|_| interval.upper))),
            stable_intervals: intervals.iter().map(|interval| (interval.lower, interval.upper)).collect(),
        })
    }
}

/// What a root of an event function means.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Event {
    /// `det K(v) = 0`: a real eigenvalue at 0.
    RealCrossing,
    /// `Δ_{2n-1} = 0`: two eigenvalues summing to 0, e.g. a pair at ±iω.
    OscillatoryCrossing,
    /// Discriminant 0: a double eigenvalue.
    Collision,
}

#[derive(Debug, Clone, Copy)]
struct Crossing {
    speed: f64,
    event: Event,
}

#[derive(Debug, Clone, Copy)]
struct StableInterval {
    lower: f64,
    upper: f64,
    /// The crossing at `lower` (`None` at speed 0).
    entered_by: Option<Event>,
    /// The crossing at `upper` (`None` at the maximum speed).
    left_by: Option<Event>,
}

/// The event functions of one characteristic polynomial, with reusable scratch space.
struct EventFunctions<'a> {
    polynomial: &'a CharacteristicPolynomial,
    /// `Some(step)`: roots from sign changes on a grid of this spacing (m/s) rather than from
    /// the event polynomials.
    sampled: Option<f64>,
    /// Coefficients of p in s at the speed last evaluated, constant term first: the first
    /// 2n + 1.
    coefficients: [f64; 2 * MAX_DOF + 1],
    /// The two polynomials whose resultant is being taken: the even and odd parts E, O of
    /// p(s) = E(s²) + s O(s²), or p and p'; the second padded to the length of the first.
    pair: ([f64; 2 * MAX_DOF + 1], [f64; 2 * MAX_DOF + 1]),
    matrix: Vec<f64>,
    isolation: Scratch,
}

impl<'a> EventFunctions<'a> {
    fn new(polynomial: &'a CharacteristicPolynomial, sampled: Option<f64>) -> Self {
        let degree = polynomial.degree();
        Self {
            polynomial,
            sampled,
            coefficients: [0.0; 2 * MAX_DOF + 1],
            pair: ([0.0; 2 * MAX_DOF + 1], [0.0; 2 * MAX_DOF + 1]),
            matrix: vec![0.0; degree * degree],
            isolation: Scratch::with_capacity(FEW_ROOTS),
        }
    }

    fn value(&mut self, event: Event, v: f64) -> f64 {
        if event == Event::RealCrossing {
            return self.polynomial.coefficient(0, v);
        }
        self.polynomial.coefficients_at(v, &mut self.coefficients[..=self.polynomial.degree()]);
        self.evaluate(event)
    }

    /// The event function on the coefficients last computed.
    fn evaluate(&mut self, event: Event) -> f64 {
        let degree = self.polynomial.degree();
        let c = &self.coefficients[..=degree];
        let (f, g) = &mut self.pair;
        let length = match event {
            Event::RealCrossing => return c[0],
            // The Bézout determinant of E and O is ± det M times their resultant, which is
            // Δ_{2n-1} up to a constant factor: both vanish exactly when p(s) and p(-s)
            // share a root.
            Event::OscillatoryCrossing => {
                let n = degree / 2;
                for k in 0..=n {
                    f[k] = c[2 * k];
                    g[k] = if k < n { c[2 * k + 1] } else { 0.0 };
                }
                n + 1
            }
            // The Bézout determinant of p and p' is ± (det M)² times the discriminant of p.
            Event::Collision => {
                for k in 0..=degree {
                    f[k] = c[k];
                    g[k] = if k < degree { (k + 1) as f64 * c[k + 1] } else { 0.0 };
                }
                degree + 1
            }
        };
        bezout_determinant(&f[..length], &g[..length], &mut self.matrix)
    }

    /// The roots of `event`'s function in `(0, max_speed)`, ascending, into `speeds` (cleared
    /// first): those of its polynomial in the speed, or where its degree is too high, the sign
    /// changes on the grid.
    fn roots(&mut self, event: Event, max_speed: f64, speeds: &mut Vec<f64>) {
        speeds.clear();
        let found = match (self.sampled, event) {
            (Some(_), _) => None,
            (None, Event::RealCrossing) => {
                self.polynomial.speed_polynomial(0).roots_below(max_speed, &mut self.isolation, speeds)
            }
            (None, _) => self.interpolated_roots(event, max_speed, speeds),
        };
        if found.is_none() {
            speeds.clear();
            self.sampled_roots(event, max_speed, self.sampled.unwrap_or(BRACKET_STEP), speeds);
        }
    }

    /// Appends the roots of `event`'s function (a resultant) in `(0, max_speed)`, ascending:
    /// those of its polynomial interpolated piece by piece, each refined on the function;
    /// `None` when the degree is too high to interpolate.
    fn interpolated_roots(&mut self, event: Event, max_speed: f64, speeds: &mut Vec<f64>) -> Option<()> {
        let shape = EventShape::of(self.polynomial, event);
        let degree = shape.degree;
        if degree > interpolation::MAX_DEGREE {
            return None;
        }
        let upper = shape.variable(max_speed);
        let (mut lower, mut end) = (0.0, shape.variable(FIRST_PIECE.min(max_speed)));
        let mut values = [0.0; interpolation::MAX_DEGREE + 1];
        values[0] = self.reduced_value(event, &shape, 0.0);
        loop {
            // The first node is the previous piece's last.
            for (value, u) in values[..=degree].iter_mut().zip(interpolation::nodes(degree, lower, end)).skip(1) {
                *value = self.reduced_value(event, &shape, u);
            }
            let interpolant = Interpolant::new(lower, end, &values[..=degree]);
            let start = speeds.len();
            interpolant.roots(&mut self.isolation, speeds);
            for speed in &mut speeds[start..] {
                let estimate = shape.speed(*speed);
                *speed = self.refined(event, estimate, shape.slope(&interpolant, estimate));
            }
            if end >= upper {
                return Some(());
            }
            if values[degree] == 0.0 {
                speeds.push(shape.speed(end));
            }
            values[0] = values[degree];
            let growth = PIECE_GROWTH.powf(1.0 / degree.max(1) as f64);
            (lower, end) = (end, (end * growth).min(upper));
        }
    }

    /// The value of `event`'s reduced polynomial q at `u` (see [`EventShape`]).
    fn reduced_value(&mut self, event: Event, shape: &EventShape, u: f64) -> f64 {
        match (shape.in_square, event) {
            (false, _) => self.value(event, u),
            // E and O built from ĉ_k (c_k = v^(k mod 2) ĉ_k(v²)): O is divided by v, so the
            // Bézout determinant, linear in each of its n rows of O terms, by v^n.
            (true, Event::OscillatoryCrossing) => {
                let degree = self.polynomial.degree();
                self.polynomial.reduced_coefficients_at(u, &mut self.coefficients[..=degree]);
                self.evaluate(event)
            }
            (true, _) => self.value(event, u.sqrt()),
        }
    }

    /// The root of `event`'s function next to `estimate`, a root of its interpolated
    /// polynomial whose slope there is `slope`. The interpolant's values carry the rounding
    /// of the largest values on its interval, so the root is refined on the function itself,
    /// evaluated from the coefficients of p at one speed: a Newton step with the
    /// interpolant's slope, which is accurate far beyond the estimate's error, usually settles
    /// it with one evaluation; secant steps on the function alone follow where it does not,
    /// and where those leave the neighbourhood of `estimate` (near the lower end of a long
    /// interval, where the function is small against its largest values, the interpolant's
    /// root can be off by more), a bracket on the function along the Newton step.
    fn refined(&mut self, event: Event, estimate: f64, slope: f64) -> f64 {
        let scale = estimate.abs().max(1.0);
        let value = self.value(event, estimate);
        let (mut x0, mut f0) = (estimate, value);
        if f0 == 0.0 {
            return x0;
        }
        let step = f0 / slope;
        // Written so that a NaN step (a zero slope) brackets too.
        let near = step.abs() <= SECANT_REACH * scale;
        if !near {
            return self.bracketed(event, (estimate, value), step);
        }
        let mut x1 = estimate - step;
        if step.abs() <= NEWTON_SETTLED * scale {
            return x1;
        }
        let mut f1 = self.value(event, x1);
        for _ in 0..SECANT_STEPS {
            if f0 == 0.0 {
                return x0;
            }
            if f1 == f0 {
                break;
            }
            let next = x1 - f1 * (x1 - x0) / (f1 - f0);
            let within = (next - estimate).abs() <= SECANT_REACH * scale;
            if !within {
                return self.bracketed(event, (estimate, value), step);
            }
            (x0, f0) = (x1, f1);
            x1 = next;
            if (x1 - x0).abs() <= 4.0 * f64::EPSILON * scale {
                return x1;
            }
            f1 = self.value(event, x1);
        }
        if f1.abs() < f0.abs() { x1 } else { x0 }
    }

    /// The first sign change of `event`'s function from `estimate` (where it is `value`) in
    /// the direction of the Newton step `step`, at distances doubling from the step's up to
    /// `BRACKET_REACH` (relative to the speed, at least 1 m/s), then the other way (the
    /// interpolant's slope can be wrong where it is as small as its rounding), refined by
    /// Brent's method; `estimate` itself where there is none (no root of the function near
    /// it).
    fn bracketed(&mut self, event: Event, (estimate, value): (f64, f64), step: f64) -> f64 {
        let reach = BRACKET_REACH * estimate.abs().max(1.0);
        for direction in [1.0, -1.0] {
            let (mut near, mut distance) = ((estimate, value), direction * step.abs().min(reach).copysign(step));
            while distance.abs() <= reach && estimate - distance >= 0.0 {
                let x = estimate - distance;
                let at = self.value(event, x);
                if at == 0.0 {
                    return x;
                }
                if (at < 0.0) != (value < 0.0) {
                    return brent(|v| self.value(event, v), near, (x, at));
                }
                near = (x, at);
                distance *= 2.0;
            }
        }
        estimate
    }

    /// The roots of `event`'s function in `(0, max_speed)`, ascending, from its sign changes on
    /// a grid of spacing `step` (m/s) refined by Brent's method.
    fn sampled_roots(&mut self, event: Event, max_speed: f64, step: f64, roots: &mut Vec<f64>) {
        let steps = (max_speed / step).ceil().max(1.0) as usize;
        let speed = |i: usize| max_speed * i as f64 / steps as f64;
        let mut before = self.value(event, 0.0);
        for i in 1..=steps {
            let value = self.value(event, speed(i));
            if value == 0.0 && i < steps {
                roots.push(speed(i));
            } else if before * value < 0.0 {
                roots.push(brent(|v| self.value(event, v), (speed(i - 1), before), (speed(i), value)));
            }
            before = value;
        }
    }

    /// Whether every root of p at `v` lies in the open left half-plane, by the
    /// Liénard–Chipart criterion (Gantmacher ch. XV §13): all coefficients of one sign and the
    /// Hurwitz minors Δ_{2n-1}, Δ_{2n-3}, … positive. Exact zeros, such as the odd
    /// coefficients of an undamped system, count as unstable rather than as rounding noise.
    fn is_stable(&mut self, v: f64) -> bool {
        let degree = self.polynomial.degree();
        let c = &mut self.coefficients[..=degree];
        self.polynomial.coefficients_at(v, c);
        let sign = c[degree].signum();
        if !c.iter().all(|&a| a * sign > 0.0) {
            return false;
        }
        // Hurwitz matrix H[r][k] = a_{2k - r + 1} (0-based) with a_i = c_{degree - i}; Δ_1 =
        // a_1 is a coefficient, checked above.
        let a = |i: usize| if i <= degree { sign * c[degree - i] } else { 0.0 };
        (2..degree).rev().step_by(2).all(|order| {
            let minor = &mut self.matrix[..order * order];
            for r in 0..order {
                for k in 0..order {
                    minor[r * order + k] = (2 * k + 1).checked_sub(r).map_or(0.0, a);
                }
            }
            determinant(minor, order) > 0.0
        })
    }

    /// Maximal stable intervals between consecutive crossings (sorted by speed).
    fn stable_intervals(&mut self, crossings: &[Crossing], max_speed: f64) -> Vec<StableInterval> {
        let mut intervals: Vec<StableInterval> = Vec::new();
        let mut from = (0.0, None);
        let boundaries = crossings.iter().map(|crossing| (crossing.speed, Some(crossing.event)));
        for to in boundaries.chain(iter::once((max_speed, None))) {
            let ((lower, entered_by), (upper, left_by)) = (from, to);
            from = to;
            // Crossings a few ulps apart (two events at one speed) bound no interval.
            if upper - lower <= 8.0 * f64::EPSILON * upper || !self.is_stable(0.5 * (lower + upper)) {
                continue;
            }
            match intervals.last_mut() {
                Some(last) if last.upper == lower => {
                    last.upper = upper;
                    last.left_by = left_by;
                }
                _ => intervals.push(StableInterval { lower, upper, entered_by, left_by }),
            }
        }
        intervals
    }

    /// The highest collision of two real eigenvalues below `weave_speed` after which fewer
    /// eigenvalues are real, judged at the midpoints between consecutive collisions;
    /// `collisions` is a buffer for them.
    fn weave_birth(&mut self, weave_speed: f64, collisions: &mut Vec<f64>) -> Option<f64> {
        self.roots(Event::Collision, weave_speed, collisions);
        // Sturm's count of the real roots of p, or the eigenvalues' where it is unreliable.
        let mut real_eigenvalues = |lower: f64, upper: f64| {
            let speed = 0.5 * (lower + upper);
            let coefficients = &mut self.coefficients[..=self.polynomial.degree()];
            self.polynomial.coefficients_at(speed, coefficients);
            Polynomial::new(coefficients.iter().copied())
                .real_root_count()
                .unwrap_or_else(|| self.polynomial.eigenvalues(speed).iter().filter(|e| e.1 == 0.0).count())
        };
        // From the top down, each interval's count computed once: usually only the two about
        // the highest collision are needed.
        let mut upper = weave_speed;
        let mut above = None;
        for (index, &collision) in collisions.iter().enumerate().rev() {
            let above_count = *above.get_or_insert_with(|| real_eigenvalues(collision, upper));
            let lower = if index == 0 { 0.0 } else { collisions[index - 1] };
            let below = real_eigenvalues(lower, collision);
            if above_count < below {
                return Some(collision);
            }
            (upper, above) = (collision, Some(below));
        }
        None
    }
}

/// How an event function F(v) (a resultant) is interpolated: as F(v) = v^power · q(u) with
/// u = v² when p is speed-symmetric (every coefficient of s^k v^j with j + k odd zero), else
/// as q(u) = F(u) with u = v, and `degree` the degree of q known from the structure: c_k has
/// degree at most 2n − k in v, which bounds the Hurwitz determinant by n(2n − 1) and the
/// discriminant by 2n(2n − 1). With c_k = v^(k mod 2) ĉ_k(v²), the Hurwitz determinant is
/// v^n times that of ĉ's even and odd parts, and the discriminant, the determinant of a
/// Bézout matrix whose entry (i, j) has the parity of i + j in v, is even.
#[derive(Debug, Clone, Copy)]
struct EventShape {
    in_square: bool,
    power: usize,
    degree: usize,
}

impl EventShape {
    fn of(polynomial: &CharacteristicPolynomial, event: Event) -> Self {
        let n = polynomial.dof();
        let in_square = polynomial.is_speed_symmetric();
        let (degree, power) = match event {
            Event::RealCrossing => unreachable!("det K is a coefficient of p"),
            Event::OscillatoryCrossing => (n * (2 * n - 1), if in_square { n } else { 0 }),
            Event::Collision => (2 * n * (2 * n - 1), 0),
        };
        Self { in_square, power, degree: if in_square { (degree - power) / 2 } else { degree } }
    }

    /// The interpolation variable u at speed `v`.
    fn variable(&self, v: f64) -> f64 {
        if self.in_square { v * v } else { v }
    }

    /// The speed at `u`.
    fn speed(&self, u: f64) -> f64 {
        if self.in_square { u.sqrt() } else { u }
    }

    /// dF/dv at `v` from the interpolant of q.
    fn slope(&self, q: &Interpolant, v: f64) -> f64 {
        if !self.in_square {
            return q.value_and_slope(v).1;
        }
        let (value, slope) = q.value_and_slope(v * v);
        let power = self.power as i32;
        v.powi(power - 1) * (f64::from(power) * value + 2.0 * v * v * slope)
    }
}

/// Root of `f` in `[a, b]`, given `(a, f(a))` and `(b, f(b))` of opposite signs, by Brent's
/// method (Brent 1973, ch. 4: inverse quadratic interpolation safeguarded by bisection),
/// to a bracket of a few ulps.
pub(crate) fn brent(mut f: impl FnMut(f64) -> f64, (mut a, mut fa): (f64, f64), (mut b, mut fb): (f64, f64)) -> f64 {
    let (mut c, mut fc) = (a, fa);
    let mut step = b - a;
    let mut previous_step = step;
    // Bisection alone would need ~60 halvings; this bounds the loop whatever f does.
    for _ in 0..200 {
        if (fb > 0.0) == (fc > 0.0) {
            (c, fc) = (a, fa);
            step = b - a;
            previous_step = step;
        }
        if fc.abs() < fb.abs() {
            (a, fa) = (b, fb);
            (b, fb) = (c, fc);
            (c, fc) = (a, fa);
        }
        let tolerance = 2.0 * f64::EPSILON * b.abs();
        let half = 0.5 * (c - b);
        if half.abs() <= tolerance || fb == 0.0 {
            break;
        }
        if previous_step.abs() >= tolerance && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q) = if a == c {
                (2.0 * half * s, 1.0 - s)
            } else {
                let (q, r) = (fa / fc, fb / fc);
                (s * (2.0 * half * q * (q - r) - (b - a) * (r - 1.0)), (q - 1.0) * (r - 1.0) * (s - 1.0))
            };
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            if 2.0 * p < (3.0 * half * q - (tolerance * q).abs()).min((previous_step * q).abs()) {
                previous_step = step;
                step = p / q;
            } else {
                step = half;
                previous_step = half;
            }
        } else {
            step = half;
            previous_step = half;
        }
        (a, fa) = (b, fb);
        b += if step.abs() > tolerance { step } else { tolerance.copysign(half) };
        fb = f(b);
    }
    b
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::test_data::{benchmark_form, published, with_extra_coordinate};

    fn published_speed(key: &str) -> f64 {
        published()["critical_speeds"][key].as_f64().unwrap()
    }

    fn assert_close(got: Option<f64>, expected: f64, tolerance: f64, what: &str) {
        let got = got.unwrap_or_else(|| panic!("no {what}"));
        assert!((got - expected).abs() <= tolerance, "{what}: {got} vs {expected} (error {:e})", got - expected);
    }

    fn max_real_part(form: &CanonicalForm, v: f64) -> f64 {
        // The state matrix's QR eigenvalues: an independent route.
        form.state_matrix(v).unwrap().complex_eigenvalues().iter().map(|z| z.re).fold(f64::NEG_INFINITY, f64::max)
    }

    #[test]
    fn benchmark_critical_speeds_match_published_values() {
        // Up to the highest speed accepted the grid is as fine as up to the default one.
        for max_speed in [DEFAULT_MAX_SPEED, MAX_SPEED] {
            let result = stability(&benchmark_form(), max_speed).unwrap();
            let (weave, capsize) = (published_speed("weave_speed_vw"), published_speed("capsize_speed_vc"));
            assert_close(result.weave_speed, weave, 1e-11, "weave speed");
            assert_close(result.capsize_speed, capsize, 1e-11, "capsize speed");
            let birth = published_speed("bifurcation_speed_vd");
            assert_close(result.weave_birth_speed, birth, 1e-10, "weave birth speed");
            let (vw, vc) = (result.weave_speed.unwrap(), result.capsize_speed.unwrap());
            assert_eq!(result.stable_range, Some((vw, Some(vc))), "up to {max_speed} m/s");
            assert_eq!(result.stable_intervals, [(vw, vc)], "up to {max_speed} m/s");
        }
    }

    #[test]
    fn eigenvalues_at_the_critical_speeds_match_published_values() {
        let polynomial = CharacteristicPolynomial::new(&benchmark_form()).unwrap();
        let result = polynomial.stability(DEFAULT_MAX_SPEED).unwrap();
        let frequency = published()["critical_speeds"]["weave_imaginary_part_at_vw_rad_s"].as_f64().unwrap();
        let at_weave = polynomial.eigenvalues(result.weave_speed.unwrap());
        let weave = at_weave.iter().find(|e| e.1 > 0.0).unwrap();
        assert!(weave.0.abs() <= 1e-12 && (weave.1 - frequency).abs() <= 1e-11, "{at_weave:?}");
        let at_capsize = polynomial.eigenvalues(result.capsize_speed.unwrap());
        assert!(at_capsize.iter().any(|e| e.1 == 0.0 && e.0.abs() <= 1e-12), "{at_capsize:?}");
        // At the birth the weave pair is a double real root; its position is only
        // determined to about the square root of the rounding error.
        let double = published()["critical_speeds"]["double_real_eigenvalue_at_vd"].as_f64().unwrap();
        let at_birth = polynomial.eigenvalues(result.weave_birth_speed.unwrap());
        assert!(at_birth.iter().filter(|e| (e.0 - double).abs() <= 1e-6).count() == 2, "{at_birth:?}");
    }

    #[test]
    fn stable_up_to_the_maximum_speed_leaves_the_range_open() {
        let result = stability(&benchmark_form(), 5.0).unwrap();
        let vw = result.weave_speed.unwrap();
        assert_eq!(result.capsize_speed, None);
        assert_eq!(result.stable_range, Some((vw, None)));
        assert_eq!(result.stable_intervals, [(vw, 5.0)]);
    }

    #[test]
    fn stable_range_narrower_than_the_grid_is_found() {
        // A stiffer steer self-alignment (v² K2[δ][δ]) squeezes weave and capsize together.
        let mut form = benchmark_form();
        form.k2[(1, 1)] *= 1.25;
        let result = stability(&form, DEFAULT_MAX_SPEED).unwrap();
        let Some((weave, Some(capsize))) = result.stable_range else { panic!("{result:?}") };
        assert!(capsize - weave < BRACKET_STEP, "{result:?}");
        assert!(max_real_part(&form, 0.5 * (weave + capsize)) < 0.0);
        assert!(max_real_part(&form, weave - 1e-6) > 0.0 && max_real_part(&form, capsize + 1e-6) > 0.0);
    }

    #[test]
    fn design_without_self_stability_has_no_stable_range() {
        // Flipping the sign of the steer self-aligning term v² K2[δ][δ] (like negative trail).
        let mut form = benchmark_form();
        form.k2[(1, 1)] = -form.k2[(1, 1)];
        let result = stability(&form, DEFAULT_MAX_SPEED).unwrap();
        assert_eq!(result.weave_speed, None);
        assert_eq!(result.capsize_speed, None);
        assert_eq!(result.weave_birth_speed, None);
        assert_eq!(result.stable_range, None);
        assert!(result.stable_intervals.is_empty());
        assert!((0..=400).all(|i| max_real_part(&form, 0.05 * i as f64) > 0.0));
    }

    #[test]
    fn design_without_speed_coupling_has_no_stable_range() {
        // With C1 = 0 the polynomial is even in s at every speed: the oscillatory event
        // function vanishes identically and the eigenvalues come in pairs ±s, so at best
        // (purely imaginary pairs) the real parts are zero up to rounding.
        let mut form = benchmark_form();
        form.c1.fill(0.0);
        let result = stability(&form, DEFAULT_MAX_SPEED).unwrap();
        assert_eq!((result.weave_speed, result.stable_range), (None, None));
        assert!(result.stable_intervals.is_empty());
        assert!((0..=400).all(|i| max_real_part(&form, 0.05 * i as f64) > -1e-9));
    }

    #[test]
    fn decoupled_third_coordinate_keeps_the_critical_speeds() {
        let benchmark = stability(&benchmark_form(), DEFAULT_MAX_SPEED).unwrap();
        let extended = stability(&with_extra_coordinate(benchmark_form(), 0.0), DEFAULT_MAX_SPEED).unwrap();
        assert_close(extended.weave_speed, benchmark.weave_speed.unwrap(), 1e-12, "weave speed");
        assert_close(extended.capsize_speed, benchmark.capsize_speed.unwrap(), 1e-12, "capsize speed");
        assert_close(extended.weave_birth_speed, benchmark.weave_birth_speed.unwrap(), 1e-10, "weave birth speed");
    }

    #[test]
    fn coupled_third_coordinate_changes_stability_where_the_state_matrix_says() {
        let form = with_extra_coordinate(benchmark_form(), 0.3);
        let result = stability(&form, DEFAULT_MAX_SPEED).unwrap();
        let [(lower, upper)] = result.stable_intervals[..] else { panic!("{result:?}") };
        assert_eq!(result.weave_speed, Some(lower));
        assert_eq!(result.capsize_speed, Some(upper));
        for (speed, unstable_side) in [(lower, -1.0), (upper, 1.0)] {
            assert!(max_real_part(&form, speed + unstable_side * 1e-6) > 0.0);
            assert!(max_real_part(&form, speed - unstable_side * 1e-6) < 0.0);
        }
    }

    #[test]
    fn serialises_to_the_documented_keys() {
        let json = serde_json::to_value(stability(&benchmark_form(), DEFAULT_MAX_SPEED).unwrap()).unwrap();
        let mut keys: Vec<&str> = json.as_object().unwrap().keys().map(String::as_str).collect();
        keys.sort();
        let mut expected = ["weave_speed", "capsize_speed", "weave_birth_speed", "stable_range", "stable_intervals"];
        expected.sort();
        assert_eq!(keys, expected);
        assert_eq!(json["stable_range"], serde_json::json!([json["weave_speed"], json["capsize_speed"]]));
        assert_eq!(json["stable_intervals"], serde_json::json!([[json["weave_speed"], json["capsize_speed"]]]));

        let open = serde_json::to_value(stability(&benchmark_form(), 5.0).unwrap()).unwrap();
        assert_eq!(open["stable_range"], serde_json::json!([open["weave_speed"], null]));
        assert_eq!(open["capsize_speed"], serde_json::Value::Null);
    }

    #[test]
    fn rejects_invalid_maximum_speed() {
        for max_speed in [0.0, -1.0, f64::INFINITY, f64::NAN] {
            let error = stability(&benchmark_form(), max_speed).unwrap_err();
            assert!(matches!(error, AnalysisError::InvalidSpeed { what: "maximum speed", .. }), "{error}");
        }
        let error = stability(&benchmark_form(), 1e6).unwrap_err();
        assert_eq!(error, AnalysisError::SpeedAboveLimit { what: "maximum speed", value: 1e6 });
        assert_eq!(error.to_string(), "maximum speed 1e6 m/s is above the 10000 m/s the analysis covers");
    }

    /// SplitMix64: uniform numbers in [0, 1), reproducible without a dependency.
    struct Uniform(u64);

    impl Uniform {
        fn next(&mut self) -> f64 {
            self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            (z ^ (z >> 31)) as f64 / 2f64.powi(64)
        }

        fn between(&mut self, lower: f64, upper: f64) -> f64 {
            lower + (upper - lower) * self.next()
        }
    }

    /// A random design of the default model: every parameter but gravity of the benchmark
    /// bicycle scaled by a factor in [0.5, 2] (log-uniform), retried until `Design::new`
    /// accepts it; then, by `index`, as it is, with steer damping and stiffness (C0, Ks), with
    /// a coupled third coordinate, or (every other design) with the entries of C1, K0 and K2
    /// scaled by factors in [-1, 3]. The Whipple structure gives a det K linear in v² and, from parameters alone,
    /// never several stable intervals; the last variant does, and is stable at low speeds.
    fn random_form(random: &mut Uniform, index: usize) -> CanonicalForm {
        let model = crate::models::find(crate::models::DEFAULT_MODEL).unwrap();
        let mut form = loop {
            let mut set = crate::params::library::benchmark();
            for parameter in model.parameters.iter().filter(|p| p.name != model.gravity) {
                let value = set.get(parameter.name).unwrap();
                set.set(parameter.name, value * random.between(-1.0, 1.0).exp2());
            }
            if let Ok(design) = crate::Design::new(model, set) {
                break design.canonical().clone();
            }
        };
        let steer = model.steer_index().unwrap();
        match index % 6 {
            0 => form,
            1 => {
                form.c0[(steer, steer)] = random.between(0.0, 2.0);
                form.ks[(steer, steer)] = random.between(-2.0, 5.0);
                form
            }
            2 => with_extra_coordinate(form, random.between(-0.5, 0.5)),
            _ => {
                for matrix in [&mut form.c1, &mut form.k0, &mut form.k2] {
                    matrix.iter_mut().for_each(|entry| *entry *= random.between(-1.0, 3.0));
                }
                form
            }
        }
    }

    /// `got` equals `expected` to 1e-12 m/s in every speed, or says where it does not.
    fn compare(got: &Stability, expected: &Stability) -> Result<(), String> {
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-12;
        let option = |a: Option<f64>, b: Option<f64>| match (a, b) {
            (Some(a), Some(b)) => close(a, b),
            (a, b) => a == b,
        };
        let same = option(got.weave_speed, expected.weave_speed)
            && option(got.capsize_speed, expected.capsize_speed)
            && option(got.weave_birth_speed, expected.weave_birth_speed)
            && option(got.stable_range.map(|r| r.0), expected.stable_range.map(|r| r.0))
            && option(got.stable_range.and_then(|r| r.1), expected.stable_range.and_then(|r| r.1))
            && got.stable_range.map(|r| r.1.is_some()) == expected.stable_range.map(|r| r.1.is_some())
            && got.stable_intervals.len() == expected.stable_intervals.len()
            && got
                .stable_intervals
                .iter()
                .zip(&expected.stable_intervals)
                .all(|(a, b)| close(a.0, b.0) && close(a.1, b.1));
        if same { Ok(()) } else { Err(format!("{got:?}\n   vs {expected:?}")) }
    }

    #[test]
    fn polynomial_roots_give_the_sampled_critical_speeds_for_random_designs() {
        use rayon::prelude::*;
        /// How one design's speeds compare, and what kind of design it is.
        #[derive(Default)]
        struct Tally {
            never_stable: usize,
            several_intervals: usize,
            stable_at_rest: usize,
            decided_on_the_fine_grid: usize,
        }
        let tally = (0..10_000usize)
            .into_par_iter()
            .map(|index| {
                let mut random = Uniform(14 + 7919 * index as u64);
                let form = random_form(&mut random, index);
                let polynomial = CharacteristicPolynomial::new(&form).unwrap();
                let got = polynomial.stability(DEFAULT_MAX_SPEED).unwrap();
                let sampled = polynomial.stability_by(DEFAULT_MAX_SPEED, Some(BRACKET_STEP)).unwrap();
                let mut fine = 0;
                if compare(&got, &sampled).is_err() {
                    // Two roots of one function within a grid step are missed together by the
                    // sampling: then a grid a thousand times finer decides.
                    let dense = polynomial.stability_by(DEFAULT_MAX_SPEED, Some(BRACKET_STEP / 1000.0)).unwrap();
                    if let Err(difference) = compare(&got, &dense) {
                        panic!("design {index}: {difference}\n   (the 0.1 m/s grid: {sampled:?})\n{form:?}");
                    }
                    fine = 1;
                }
                Tally {
                    never_stable: usize::from(got.stable_intervals.is_empty()),
                    several_intervals: usize::from(got.stable_intervals.len() > 1),
                    stable_at_rest: usize::from(got.stable_intervals.first().is_some_and(|interval| interval.0 == 0.0)),
                    decided_on_the_fine_grid: fine,
                }
            })
            .reduce(Tally::default, |a, b| Tally {
                never_stable: a.never_stable + b.never_stable,
                several_intervals: a.several_intervals + b.several_intervals,
                stable_at_rest: a.stable_at_rest + b.stable_at_rest,
                decided_on_the_fine_grid: a.decided_on_the_fine_grid + b.decided_on_the_fine_grid,
            });
        let Tally { never_stable, several_intervals, stable_at_rest, decided_on_the_fine_grid } = tally;
        eprintln!(
            "{never_stable} designs never stable, {several_intervals} with several stable intervals, \
             {stable_at_rest} stable from 0 m/s, {decided_on_the_fine_grid} decided on the fine grid"
        );
        assert!(never_stable > 1000 && several_intervals > 5 && stable_at_rest > 10);
    }

    #[test]
    fn polynomial_roots_give_the_sampled_critical_speeds_for_the_library() {
        let model = crate::models::find(crate::models::DEFAULT_MODEL).unwrap();
        let entries = crate::params::library::entries();
        for entry in entries.iter().filter(|entry| entry.valid.is_ok()) {
            let set = crate::params::library::bicycle(entry.name).unwrap();
            let design = crate::Design::new(model, set).unwrap();
            for max_speed in [DEFAULT_MAX_SPEED, MAX_SPEED] {
                let got = design.polynomial().stability(max_speed).unwrap();
                let sampled = design.polynomial().stability_by(max_speed, Some(BRACKET_STEP)).unwrap();
                compare(&got, &sampled)
                    .unwrap_or_else(|difference| panic!("{} to {max_speed} m/s: {difference}", entry.name));
            }
        }
        let benchmark = CharacteristicPolynomial::new(&benchmark_form()).unwrap();
        let got = benchmark.stability(DEFAULT_MAX_SPEED).unwrap();
        compare(&got, &benchmark.stability_by(DEFAULT_MAX_SPEED, Some(BRACKET_STEP)).unwrap()).unwrap();
    }

    #[test]
    fn interpolated_event_polynomials_equal_the_event_functions() {
        // Random designs of every kind (in v², and in v with C0 or three coordinates), each
        // event's interpolant on the first piece against the function between the nodes,
        // relative to the largest value at the nodes, whose rounding every value carries.
        let mut worst: f64 = 0.0;
        for index in 0..600 {
            let mut random = Uniform(5 + 104_729 * index as u64);
            let form = random_form(&mut random, index);
            let polynomial = CharacteristicPolynomial::new(&form).unwrap();
            let mut functions = EventFunctions::new(&polynomial, None);
            for event in [Event::OscillatoryCrossing, Event::Collision] {
                let shape = EventShape::of(&polynomial, event);
                let upper = shape.variable(FIRST_PIECE);
                let values: Vec<f64> = interpolation::nodes(shape.degree, 0.0, upper)
                    .map(|u| functions.reduced_value(event, &shape, u))
                    .collect();
                let largest = values.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
                let interpolant = Interpolant::new(0.0, upper, &values);
                for _ in 0..8 {
                    let u = random.between(0.0, upper);
                    let expected = functions.reduced_value(event, &shape, u);
                    let by_chebyshev = interpolant.value_and_slope(u).0;
                    let by_bernstein = interpolant.bernstein_value(u);
                    for got in [by_chebyshev, by_bernstein] {
                        let error = (got - expected).abs() / largest;
                        worst = worst.max(error);
                        assert!(error <= 1e-9, "design {index}, {event:?} at {u}: {got} vs {expected} ({largest})");
                    }
                }
            }
        }
        eprintln!("largest interpolation error relative to the largest node value: {worst:e}");
    }

    #[test]
    fn brent_converges_to_a_few_ulps() {
        let root = brent(|x| x * x - 2.0, (1.0, -1.0), (2.0, 2.0));
        assert!((root - std::f64::consts::SQRT_2).abs() <= 4.0 * f64::EPSILON);
    }
}
