//! Real polynomials in one variable (the forward speed) and their real roots on an interval.
//!
//! The coefficients of the characteristic polynomial, in `s` at one speed or in `v`, and
//! det K(v) among them, are such polynomials. Real roots on `(0, b)` are isolated in the
//! Bernstein basis (module `bernstein`) and each polished by Newton's method kept inside its
//! bracket (a step leaving it bisects instead) to a bracket of a few ulps. Quadratics take the
//! closed form. Roots of even multiplicity, where the sign does not change, are not reported.
//!
//! Every polynomial lives in a fixed array of [`CAPACITY`] coefficients, so that none is
//! allocated.

use super::bernstein::{self, Isolated, Scratch};
use super::characteristic::MAX_DOF;

/// Highest degree whose roots are isolated: beyond it the Bernstein coefficients on a long
/// speed interval from the monomial ones lose too much to rounding to be trusted.
pub(super) const MAX_DEGREE: usize = 16;

/// Most coefficients a polynomial holds: a coefficient of p(s, v) in v or p itself in s at
/// one speed has degree at most 2·[`MAX_DOF`].
pub(super) const CAPACITY: usize = 2 * MAX_DOF + 1;

/// A Sturm remainder whose leading coefficient is below this fraction of its largest one
/// (or that is this small against the divisor) is too close to degenerate to count on.
const STURM_TOLERANCE: f64 = 1e-9;

/// A polynomial `Σ c[k] x^k`, constant term first, with no trailing zero coefficients (the
/// zero polynomial has none at all); the slots beyond its length are zero.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Polynomial {
    coefficients: [f64; CAPACITY],
    length: usize,
}

impl Default for Polynomial {
    fn default() -> Self {
        Self { coefficients: [0.0; CAPACITY], length: 0 }
    }
}

impl Polynomial {
    /// The polynomial with `coefficients` (constant term first), at most [`CAPACITY`] of
    /// them: the callers bound the degrees from the model's size first.
    pub(super) fn new(coefficients: impl IntoIterator<Item = f64>) -> Self {
        let mut polynomial = Self::default();
        for (slot, c) in coefficients.into_iter().enumerate() {
            assert!(slot < CAPACITY, "a polynomial of more than {CAPACITY} coefficients");
            polynomial.coefficients[slot] = c;
            polynomial.length = slot + 1;
        }
        polynomial.trim();
        polynomial
    }

    /// The coefficients, constant term first.
    pub(super) fn coefficients(&self) -> &[f64] {
        &self.coefficients[..self.length]
    }

    /// The degree; `None` for the zero polynomial.
    pub(super) fn degree(&self) -> Option<usize> {
        self.length.checked_sub(1)
    }

    fn trim(&mut self) {
        self.length = trimmed_length(&self.coefficients[..self.length]);
    }

    /// `p(x)` and `p'(x)`.
    pub(super) fn value_and_slope(&self, x: f64) -> (f64, f64) {
        self.coefficients().iter().rev().fold((0.0, 0.0), |(value, slope), &c| (value * x + c, slope * x + value))
    }

    /// The number of distinct real roots, by Sturm's theorem: the sign changes of the
    /// leading coefficients of p, p', and the negated remainders of Euclid's algorithm on
    /// them, at −∞ less those at +∞. `None` when a remainder is close to losing its leading
    /// term to rounding (nearly multiple roots, or a degenerate sequence), where the count
    /// cannot be trusted.
    pub(super) fn real_root_count(&self) -> Option<usize> {
        let degree = self.degree()?;
        let mut derivative = [0.0; CAPACITY];
        for (k, slot) in derivative[..degree].iter_mut().enumerate() {
            *slot = (k + 1) as f64 * self.coefficients[k + 1];
        }
        // Every read below is within the current lengths, so the slots beyond them may hold
        // anything; the two buffers swap roles by reference.
        let (mut previous_length, mut current_length) = (self.length, trimmed_length(&derivative[..degree]));
        let mut first = self.coefficients;
        let (mut previous, mut current) = (&mut first, &mut derivative);
        let (mut at_minus_infinity, mut at_plus_infinity) = (0, 0);
        let signs = |coefficients: &[f64]| {
            let (lead, odd) = (coefficients[coefficients.len() - 1], (coefficients.len() - 1) % 2 == 1);
            (lead.signum(), if odd { -lead.signum() } else { lead.signum() })
        };
        let (mut plus, mut minus) = signs(&previous[..previous_length]);
        for _ in 0..degree {
            if current_length == 0 {
                // p shares a root with p': a multiple root.
                return None;
            }
            let current_part = &current[..current_length];
            let (next_plus, next_minus) = signs(current_part);
            at_plus_infinity += usize::from(plus != next_plus);
            at_minus_infinity += usize::from(minus != next_minus);
            (plus, minus) = (next_plus, next_minus);
            if current_length == 1 {
                return at_minus_infinity.checked_sub(at_plus_infinity);
            }
            // previous := −(previous mod current).
            let lead = current_part[current_length - 1];
            for shift in (0..previous_length - current_length + 1).rev() {
                let factor = previous[shift + current_length - 1] / lead;
                for (k, &c) in current_part.iter().enumerate() {
                    previous[shift + k] -= factor * c;
                }
            }
            previous_length = current_length - 1;
            let remainder = &mut previous[..previous_length];
            let size = remainder.iter().fold(0.0_f64, |m, c| m.max(c.abs()));
            let scale = current_part.iter().fold(0.0_f64, |m, c| m.max(c.abs()));
            remainder.iter_mut().for_each(|c| *c = -*c);
            if size <= STURM_TOLERANCE * scale {
                return None;
            }
            if remainder.last().is_some_and(|c| c.abs() <= STURM_TOLERANCE * size) {
                return None;
            }
            std::mem::swap(&mut previous, &mut current);
            std::mem::swap(&mut previous_length, &mut current_length);
        }
        None
    }

    /// The roots of odd multiplicity in the open interval `(0, upper)`, ascending, appended
    /// to `roots`; `None` when the degree exceeds [`MAX_DEGREE`].
    pub(super) fn roots_below(&self, upper: f64, scratch: &mut Scratch, roots: &mut Vec<f64>) -> Option<()> {
        let c = self.coefficients();
        // An even polynomial (det K(v) always, the resultants without speed-independent
        // damping) is one of half the degree in x².
        if c.len() > 2 && c.iter().skip(1).step_by(2).all(|&c| c == 0.0) {
            let start = roots.len();
            Self::new(c.iter().step_by(2).copied()).roots_below(upper * upper, scratch, roots)?;
            roots[start..].iter_mut().for_each(|square| *square = square.sqrt());
            return Some(());
        }
        // Roots at 0 itself are not wanted: divide them out.
        let zeros_at_origin = c.iter().take_while(|&&c| c == 0.0).count();
        let reduced = Self::new(c[zeros_at_origin..].iter().copied());
        match reduced.degree() {
            None | Some(0) => Some(()),
            Some(1) => {
                let root = -reduced.coefficients[0] / reduced.coefficients[1];
                roots.extend(Some(root).filter(|&r| 0.0 < r && r < upper));
                Some(())
            }
            Some(2) => {
                reduced.quadratic_roots(upper, roots);
                Some(())
            }
            Some(degree) if degree <= MAX_DEGREE => {
                reduced.isolate(upper, scratch, roots);
                Some(())
            }
            Some(_) => None,
        }
    }

    /// The closed form for `c0 + c1 x + c2 x²`, with the root of larger modulus taken without
    /// cancellation and the other from the product of the roots.
    fn quadratic_roots(&self, upper: f64, roots: &mut Vec<f64>) {
        let [c0, c1, c2] = self.coefficients()[..] else { unreachable!("a quadratic") };
        let discriminant = c1 * c1 - 4.0 * c2 * c0;
        // A double root does not change the sign (and NaN has no roots).
        let two_roots = discriminant > 0.0;
        if !two_roots {
            return;
        }
        let q = -0.5 * (c1 + discriminant.sqrt().copysign(c1));
        let (mut first, mut second) = (q / c2, c0 / q);
        if first > second {
            (first, second) = (second, first);
        }
        roots.extend([first, second].into_iter().filter(|&r| 0.0 < r && r < upper));
    }

    /// Descartes' rule in the Bernstein basis on `[0, upper]`, then Newton in each bracket.
    fn isolate(&self, upper: f64, scratch: &mut Scratch, roots: &mut Vec<f64>) {
        let degree = self.length - 1;
        let length = degree + 1;
        // p(upper · t) in the Bernstein basis of degree d on t ∈ [0, 1]:
        // b_i = Σ_{j ≤ i} C(i, j) / C(d, j) · c_j upper^j.
        let mut scaled = self.coefficients;
        let mut power = 1.0;
        for c in &mut scaled[..length] {
            *c *= power;
            power *= upper;
        }
        let mut bernstein = [0.0; MAX_DEGREE + 1];
        let mut ratio = [0.0; MAX_DEGREE + 1]; // C(i, j) / C(d, j) for the current i
        for i in 0..=degree {
            // From row i − 1: C(i, j)/C(d, j) = C(i − 1, j)/C(d, j) · i / (i − j), and
            // C(i, i)/C(d, i) = 1 / C(d, i).
            for (j, r) in ratio[..i].iter_mut().enumerate() {
                *r *= i as f64 / (i - j) as f64;
            }
            ratio[i] = binomial_reciprocal(degree, i);
            bernstein[i] = (0..=i).map(|j| ratio[j] * scaled[j]).sum();
        }
        bernstein::isolate(&bernstein[..length], scratch, |root| {
            roots.push(match root {
                Isolated::Bracket { lower, upper: end, rising, start } => bernstein::polish(
                    |x| self.value_and_slope(x),
                    (upper * lower, upper * end),
                    rising,
                    upper * start,
                    f64::EPSILON,
                ),
                Isolated::At(t) => upper * t,
            })
        });
    }
}

/// 1 / C(n, k).
fn binomial_reciprocal(n: usize, k: usize) -> f64 {
    let k = k.min(n - k);
    (0..k).fold(1.0, |product, i| product * (i + 1) as f64 / (n - i) as f64)
}

/// Length of `coefficients` without its trailing zeros.
fn trimmed_length(coefficients: &[f64]) -> usize {
    coefficients.iter().rposition(|&c| c != 0.0).map_or(0, |last| last + 1)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The polynomial with the given roots and leading coefficient.
    fn with_roots(leading: f64, roots: &[f64]) -> Polynomial {
        let mut coefficients = vec![leading];
        for &root in roots {
            let mut next = vec![0.0; coefficients.len() + 1];
            for (k, &c) in coefficients.iter().enumerate() {
                next[k + 1] += c;
                next[k] -= root * c;
            }
            coefficients = next;
        }
        Polynomial::new(coefficients)
    }

    fn roots_below(polynomial: &Polynomial, upper: f64) -> Vec<f64> {
        let mut roots = Vec::new();
        polynomial.roots_below(upper, &mut Scratch::default(), &mut roots).expect("a degree the isolation handles");
        roots
    }

    fn assert_roots(got: &[f64], expected: &[f64]) {
        assert_eq!(got.len(), expected.len(), "{got:?} vs {expected:?}");
        for (g, e) in got.iter().zip(expected) {
            // The coefficients of the products are rounded: the roots move by ~1e-14.
            assert!((g - e).abs() <= 1e-12 * e.abs(), "{got:?} vs {expected:?}");
        }
    }

    #[test]
    fn finds_the_roots_inside_the_interval_in_order() {
        let polynomial = with_roots(-3.0, &[7.5, 0.25, 19.0, 3.0, -2.0, 25.0, 11.0]);
        assert_roots(&roots_below(&polynomial, 20.0), &[0.25, 3.0, 7.5, 11.0, 19.0]);
    }

    #[test]
    fn separates_a_close_pair_and_skips_a_double_root() {
        // Dyadic roots keep every coefficient exact, so the double root stays double.
        let pair = 4.0 + 2f64.powi(-20);
        let polynomial = with_roots(1.0, &[4.0, pair, 9.0, 9.0, 12.0]);
        let roots = roots_below(&polynomial, 20.0);
        assert_roots(&roots[2..], &[12.0]);
        // The pair is ill-conditioned (p' ~ 2e-4 there): each root to 3 % of their distance.
        assert!(
            (roots[0] - 4.0).abs() < 0.03 * (pair - 4.0) && (roots[1] - pair).abs() < 0.03 * (pair - 4.0),
            "{roots:?}"
        );
    }

    #[test]
    fn finds_a_root_exactly_at_a_split_point() {
        // 10 halves [0, 20]; the other roots force the split.
        assert_roots(&roots_below(&with_roots(2.0, &[9.0, 10.0, 11.0]), 20.0), &[9.0, 10.0, 11.0]);
    }

    #[test]
    fn leaves_out_roots_at_zero_and_takes_even_polynomials_in_the_square() {
        // x² (x² - 4)(x² - 9): roots ±2, ±3 and a double one at 0.
        let polynomial = Polynomial::new([0.0, 0.0, 36.0, 0.0, -13.0, 0.0, 1.0]);
        assert_roots(&roots_below(&polynomial, 20.0), &[2.0, 3.0]);
        // The closed form of a quadratic, both roots and neither.
        assert_roots(&roots_below(&with_roots(-1.5, &[1e-3, 5.0]), 20.0), &[1e-3, 5.0]);
        assert!(roots_below(&Polynomial::new([1.0, 0.0, 1.0]), 20.0).is_empty());
        assert!(roots_below(&Polynomial::default(), 20.0).is_empty());
    }

    #[test]
    fn counts_real_roots_by_sturm_sequences() {
        assert_eq!(with_roots(2.0, &[-3.0, 0.5, 1.0, 7.0]).real_root_count(), Some(4));
        // (x² + 1)(x - 2)(x + 5)
        let polynomial = Polynomial::new([-10.0, 3.0, -9.0, 3.0, 1.0]);
        assert_eq!(polynomial.real_root_count(), Some(2));
        assert_eq!(Polynomial::new([1.0, 0.0, 1.0, 0.0, 1.0]).real_root_count(), Some(0));
        assert_eq!(with_roots(1.0, &[1.0, 1.0, 3.0]).real_root_count(), None);
    }

    #[test]
    fn refuses_degrees_above_the_limit() {
        let roots: Vec<f64> = (1..=MAX_DEGREE + 1).map(|k| k as f64 / 2.0).collect();
        assert_eq!(with_roots(1.0, &roots).roots_below(20.0, &mut Scratch::default(), &mut Vec::new()), None);
    }
}
