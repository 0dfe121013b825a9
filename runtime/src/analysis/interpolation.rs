//! A polynomial of known degree from its values at the Chebyshev points of an interval.
//!
//! The event functions of the critical speeds are polynomials in the speed (or its square)
//! of a degree known from the structure of p, but their coefficients would take a symbolic
//! expansion; their values at one speed are cheap (a small determinant). Interpolating d + 1
//! values at the Chebyshev extreme points `x_j = −cos(jπ/d)` of `[−1, 1]`, mapped onto the
//! interval, gives the polynomial exactly up to rounding, with errors bounded by the values'
//! own times a Lebesgue constant below 4 (for d ≤ 30), unlike a monomial fit. The Chebyshev
//! coefficients (a discrete cosine transform of the values) evaluate it with its slope; a
//! fixed map per degree (the Bernstein coefficients of each T_k(2t − 1), Rababah 2003) gives
//! the Bernstein coefficients whose sign changes isolate its roots. Both maps are tables
//! computed once per degree.

use std::f64::consts::PI;
use std::sync::OnceLock;

use super::bernstein::{self, Isolated, Scratch};

/// Highest degree interpolated.
pub(super) const MAX_DEGREE: usize = bernstein::MAX_DEGREE;

/// How closely (relative) a root of an interpolant is polished: its values carry the
/// rounding of the largest on the interval, so its roots are estimates, which the critical
/// speeds refine on the event functions themselves (a first Newton step there settles one
/// within 1e-10).
const POLISH_TOLERANCE: f64 = 1e-12;

/// The maps of one degree d, row-major (d + 1)×(d + 1).
struct Table {
    /// The node positions in `[0, 1]`, ascending.
    nodes: Vec<f64>,
    /// `a_k = Σ_j chebyshev[k][j] f_j`: the Chebyshev coefficients from the values.
    chebyshev: Vec<f64>,
    /// `b_i = Σ_k bernstein[i][k] a_k`: the Bernstein coefficients from the Chebyshev ones.
    bernstein: Vec<f64>,
}

impl Table {
    fn of(degree: usize) -> &'static Self {
        static TABLES: [OnceLock<Table>; MAX_DEGREE + 1] = [const { OnceLock::new() }; MAX_DEGREE + 1];
        TABLES[degree].get_or_init(|| Self::new(degree))
    }

    fn new(d: usize) -> Self {
        let size = d + 1;
        if d == 0 {
            return Self { nodes: vec![0.5], chebyshev: vec![1.0], bernstein: vec![1.0] };
        }
        let nodes = (0..size).map(|j| 0.5 * (1.0 - (PI * j as f64 / d as f64).cos())).collect();
        // Interpolation at the extreme points: p = Σ a_k T_k with
        // a_k = (2/d) Σ''_j f_j T_k(x_j), the first and last terms of both sums halved, and
        // T_k(x_j) = (−1)^k cos(kjπ/d).
        let halved = |i: usize| if i == 0 || i == d { 0.5 } else { 1.0 };
        let mut chebyshev = vec![0.0; size * size];
        for k in 0..size {
            for j in 0..size {
                let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
                let cosine = (PI * ((k * j) % (2 * d)) as f64 / d as f64).cos();
                chebyshev[k * size + j] = 2.0 / d as f64 * halved(k) * halved(j) * sign * cosine;
            }
        }
        // T_k(2t − 1) = Σ_l (−1)^(k−l) C(2k, 2l)/C(k, l) B_l^k(t), raised to degree d:
        // coefficient i is Σ_l (−1)^(k−l) C(2k, 2l) C(d − k, i − l) / C(d, i).
        let mut bernstein = vec![0.0; size * size];
        for i in 0..size {
            for k in 0..size {
                let sum: f64 = (i.saturating_sub(d - k)..=i.min(k))
                    .map(|l| {
                        let sign = if (k - l) % 2 == 0 { 1.0 } else { -1.0 };
                        sign * binomial(2 * k, 2 * l) * binomial(d - k, i - l)
                    })
                    .sum();
                bernstein[i * size + k] = sum / binomial(d, i);
            }
        }
        Self { nodes, chebyshev, bernstein }
    }
}

/// C(n, k) as a float.
fn binomial(n: usize, k: usize) -> f64 {
    let k = k.min(n - k);
    (0..k).fold(1.0, |product, i| product * (n - i) as f64 / (i + 1) as f64)
}

/// The interpolation nodes of degree `degree` on `[lower, upper]`, ascending: the first is
/// `lower`, the last `upper`.
pub(super) fn nodes(degree: usize, lower: f64, upper: f64) -> impl Iterator<Item = f64> {
    let table = Table::of(degree);
    table.nodes.iter().enumerate().map(move |(j, &t)| match j {
        0 => lower,
        _ if j == degree => upper,
        _ => lower + (upper - lower) * t,
    })
}

/// The polynomial of degree at most d through d + 1 values at [`nodes`] of an interval.
#[derive(Debug, Clone, Copy)]
pub(super) struct Interpolant {
    lower: f64,
    width: f64,
    length: usize,
    chebyshev: [f64; MAX_DEGREE + 1],
    bernstein: [f64; MAX_DEGREE + 1],
}

impl Interpolant {
    /// The interpolant on `[lower, upper]` of `values` (at most [`MAX_DEGREE`] + 1), taken at
    /// the nodes of degree `values.len() − 1` in order.
    pub(super) fn new(lower: f64, upper: f64, values: &[f64]) -> Self {
        let length = values.len();
        let table = Table::of(length - 1);
        let mut chebyshev = [0.0; MAX_DEGREE + 1];
        for (a, row) in chebyshev.iter_mut().zip(table.chebyshev.chunks_exact(length)) {
            *a = row.iter().zip(values).map(|(w, f)| w * f).sum();
        }
        let mut bernstein = [0.0; MAX_DEGREE + 1];
        for (b, row) in bernstein.iter_mut().zip(table.bernstein.chunks_exact(length)) {
            *b = row.iter().zip(&chebyshev[..length]).map(|(e, a)| e * a).sum();
        }
        // The end coefficients are the end values themselves, which are data.
        bernstein[0] = values[0];
        bernstein[length - 1] = values[length - 1];
        Self { lower, width: upper - lower, length, chebyshev, bernstein }
    }

    /// The value and the slope at `u`, by the three-term recurrence of T_k and T_k'.
    pub(super) fn value_and_slope(&self, u: f64) -> (f64, f64) {
        let x = 2.0 * (u - self.lower) / self.width - 1.0;
        let a = &self.chebyshev[..self.length];
        let (mut value, mut slope) = (a[0], 0.0);
        let (mut t0, mut t1, mut d0, mut d1) = (1.0, x, 0.0, 1.0);
        for &coefficient in &a[1..] {
            value += coefficient * t1;
            slope += coefficient * d1;
            (t0, t1, d0, d1) = (t1, 2.0 * x * t1 - t0, d1, 2.0 * t1 + 2.0 * x * d1 - d0);
        }
        (value, slope * 2.0 / self.width)
    }

    /// The value at `u` from the Bernstein coefficients, by de Casteljau's algorithm.
    #[cfg(test)]
    pub(super) fn bernstein_value(&self, u: f64) -> f64 {
        let t = (u - self.lower) / self.width;
        let mut b = self.bernstein;
        for level in 1..self.length {
            for i in 0..self.length - level {
                b[i] = (1.0 - t) * b[i] + t * b[i + 1];
            }
        }
        b[0]
    }

    /// For a quadratic (the weave's Hurwitz determinant of two coordinates, in v²), its root
    /// in `(lower, upper)` of `[0, 1]` in closed form, where it has one there: the stable
    /// quadratic formula on a₀ + a₁x + a₂(2x² − 1) with x = 2t − 1, so that the polish
    /// starts at the root instead of stepping to it.
    fn quadratic_root(&self, lower: f64, upper: f64) -> Option<f64> {
        if self.length != 3 {
            return None;
        }
        let (a, b, c) = (2.0 * self.chebyshev[2], self.chebyshev[1], self.chebyshev[0] - self.chebyshev[2]);
        let discriminant = b * b - 4.0 * a * c;
        // A linear or root-free quadratic, or a NaN, keeps the bracket's own start.
        if a == 0.0 || discriminant.is_nan() || discriminant < 0.0 {
            return None;
        }
        let q = -0.5 * (b + discriminant.sqrt().copysign(b));
        if q == 0.0 {
            return None;
        }
        [q / a, c / q].into_iter().map(|x| 0.5 * (x + 1.0)).find(|&t| lower < t && t < upper)
    }

    /// Appends the roots of odd multiplicity in the open interval, ascending, each to
    /// `POLISH_TOLERANCE` relative.
    pub(super) fn roots(&self, scratch: &mut Scratch, roots: &mut Vec<f64>) {
        let to_u = |t: f64| self.lower + self.width * t;
        bernstein::isolate(&self.bernstein[..self.length], scratch, |root| {
            roots.push(match root {
                Isolated::Bracket { lower, upper, rising, start } => bernstein::polish(
                    |u| self.value_and_slope(u),
                    (to_u(lower), to_u(upper)),
                    rising,
                    to_u(self.quadratic_root(lower, upper).unwrap_or(start)),
                    POLISH_TOLERANCE,
                ),
                Isolated::At(t) => to_u(t),
            })
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A polynomial with the given roots, by its values.
    fn product(roots: &[f64], x: f64) -> f64 {
        roots.iter().map(|r| x - r).product()
    }

    #[test]
    fn reproduces_a_polynomial_of_its_degree() {
        let roots = [0.3, 2.5, 4.0, 7.25, 9.0, 13.5];
        for degree in [roots.len(), 15, MAX_DEGREE] {
            let values: Vec<f64> = nodes(degree, 0.0, 20.0).map(|x| product(&roots, x)).collect();
            let largest = values.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
            let interpolant = Interpolant::new(0.0, 20.0, &values);
            for x in [0.1, 3.3, 11.0, 19.9] {
                let (value, slope) = interpolant.value_and_slope(x);
                let h = 1e-6;
                let expected_slope = (product(&roots, x + h) - product(&roots, x - h)) / (2.0 * h);
                assert!((value - product(&roots, x)).abs() <= 1e-13 * largest, "degree {degree} at {x}: {value}");
                assert!((slope - expected_slope).abs() <= 1e-5 * expected_slope.abs(), "degree {degree} at {x}");
            }
            let mut found = Vec::new();
            interpolant.roots(&mut Scratch::default(), &mut found);
            assert_eq!(found.len(), roots.len(), "degree {degree}: {found:?}");
            for (got, expected) in found.iter().zip(roots) {
                assert!((got - expected).abs() <= 1e-11 * expected, "degree {degree}: {found:?}");
            }
        }
    }

    #[test]
    fn a_quadratic_has_its_roots_in_closed_form() {
        for (roots, lower, upper) in [([3.0, 11.0], 0.0, 20.0), ([-4.0, 0.7], 0.0, 1.0), ([2.5, 2.5000001], 2.0, 3.0)] {
            let values: Vec<f64> = nodes(2, lower, upper).map(|x| product(&roots, x)).collect();
            let interpolant = Interpolant::new(lower, upper, &values);
            for root in roots.into_iter().filter(|root| (lower..upper).contains(root)) {
                let t = (root - lower) / (upper - lower);
                let got = interpolant.quadratic_root(t - 1e-9, t + 1e-9).expect("a root in the bracket");
                assert!((got - t).abs() <= 1e-14, "{roots:?}: {got} against {t}");
            }
            let mut found = Vec::new();
            interpolant.roots(&mut Scratch::default(), &mut found);
            let inside: Vec<f64> = roots.into_iter().filter(|root| lower < *root && *root < upper).collect();
            assert_eq!(found.len(), inside.len(), "{roots:?}: {found:?}");
            for (got, expected) in found.iter().zip(&inside) {
                assert!((got - expected).abs() <= 1e-13 * expected.abs().max(1.0), "{roots:?}: {found:?}");
            }
        }
    }

    #[test]
    fn the_nodes_are_the_ends_and_chebyshev_points_between() {
        let nodes: Vec<f64> = nodes(4, 2.0, 6.0).collect();
        let expected = [2.0, 4.0 - 2.0 * 0.5f64.sqrt(), 4.0, 4.0 + 2.0 * 0.5f64.sqrt(), 6.0];
        for (got, expected) in nodes.iter().zip(expected) {
            assert!((got - expected).abs() <= 1e-15, "{nodes:?}");
        }
    }
}
