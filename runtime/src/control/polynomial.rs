//! Polynomials in s with real coefficients, constant term first, and the determinants and
//! cofactors of `A(s) = M s² + C(v) s + K(v)` as exact polynomials (sums of products of the
//! entries, no division).

use crate::CanonicalForm;
use crate::analysis::linalg::Real;

/// The product of two polynomials.
pub fn multiply(a: &[f64], b: &[f64]) -> Vec<f64> {
    let mut product = vec![0.0; (a.len() + b.len()).saturating_sub(1)];
    for (i, &x) in a.iter().enumerate() {
        for (j, &y) in b.iter().enumerate() {
            product[i + j] += x * y;
        }
    }
    product
}

/// The polynomial without its exact zero coefficients of highest degree.
pub fn trimmed(c: &[f64]) -> &[f64] {
    let degree = c.iter().rposition(|&a| a != 0.0).map_or(0, |k| k + 1);
    &c[..degree]
}

/// The even and odd parts E, O of `p(s) = E(s²) + s O(s²)`.
pub fn even_odd(p: &[f64]) -> (Vec<f64>, Vec<f64>) {
    (p.iter().step_by(2).copied().collect(), p.iter().skip(1).step_by(2).copied().collect())
}

/// The entry (row, column) of `A(s) = M s² + C(v) s + K(v)`.
pub fn entry(form: &CanonicalForm, v: f64, row: usize, column: usize) -> [f64; 3] {
    let at = (row, column);
    [form.g * form.k0[at] + v * v * form.k2[at] + form.ks[at], v * form.c1[at] + form.c0[at], form.m[at]]
}

/// `det A(s)` of the square matrix whose entries are `entry(row, column)` for the given rows
/// and columns, expanded over column subsets: `minors[mask]` is the determinant of the first
/// |mask| rows on the columns in `mask`. On f64, or on dual numbers for derivatives.
pub(crate) fn determinant<S: Real>(
    rows: &[usize],
    columns: &[usize],
    entry: impl Fn(usize, usize) -> [S; 3],
) -> Vec<S> {
    let n = rows.len();
    let width = 2 * n + 1;
    let zero = S::constant(0.0);
    let mut minors = vec![zero; (1 << n) * width];
    minors[0] = S::constant(1.0);
    for mask in 0..(1usize << n).saturating_sub(1) {
        let row = mask.count_ones() as usize;
        for column in (0..n).filter(|c| mask & (1 << c) == 0) {
            // Placing `column` after the columns already used adds one inversion per used
            // column to its right.
            let sign = S::constant(if (mask >> column).count_ones() % 2 == 0 { 1.0 } else { -1.0 });
            let a = entry(rows[row], columns[column]);
            let extended = mask | (1 << column);
            for k in 0..=2 * row {
                let term = sign * minors[mask * width + k];
                if term != zero {
                    for (d, &x) in a.iter().enumerate() {
                        let slot = &mut minors[extended * width + k + d];
                        *slot = *slot + term * x;
                    }
                }
            }
        }
    }
    minors[((1 << n) - 1) * width..].to_vec()
}

/// The cofactor `(−1)^(row+column) det A_(row, column)(s)` of `A(s)` at speed `v`: the
/// determinant with that row and column struck out. `(A⁻¹)[column][row] = cofactor / det A`.
pub fn cofactor(form: &CanonicalForm, v: f64, row: usize, column: usize) -> Vec<f64> {
    let n = form.dof();
    let rows: Vec<usize> = (0..n).filter(|&r| r != row).collect();
    let columns: Vec<usize> = (0..n).filter(|&c| c != column).collect();
    let sign = if (row + column).is_multiple_of(2) { 1.0 } else { -1.0 };
    determinant(&rows, &columns, |r, c| entry(form, v, r, c)).into_iter().map(|a| sign * a).collect()
}

/// `det A(s)` at speed `v`.
pub fn characteristic(form: &CanonicalForm, v: f64) -> Vec<f64> {
    let all: Vec<usize> = (0..form.dof()).collect();
    determinant(&all, &all, |r, c| entry(form, v, r, c))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::CharacteristicPolynomial;
    use crate::models;
    use crate::params::library;

    #[test]
    fn the_determinant_is_the_characteristic_polynomial_and_cofactors_expand_it() {
        let model = models::find("rider_lean").unwrap();
        let mut set = library::benchmark();
        for (name, value) in [
            ("mU", 40.0),
            ("xU", 0.3),
            ("zU", -1.3),
            ("IUxx", 2.0),
            ("IUyy", 2.0),
            ("IUzz", 1.0),
            ("IUxz", 0.2),
            ("zP", -0.9),
            ("kP", 300.0),
            ("cP", 20.0),
        ] {
            set.set(name, value);
        }
        let form = models::canonical_form(model, &set).unwrap();
        let v = 3.7;
        let expected = {
            let polynomial = CharacteristicPolynomial::new(&form).unwrap();
            let mut c = vec![0.0; polynomial.degree() + 1];
            polynomial.coefficients_at(v, &mut c);
            c
        };
        let det = characteristic(&form, v);
        for (a, b) in det.iter().zip(&expected) {
            assert!((a - b).abs() <= 1e-12 * b.abs().max(1.0), "{det:?} vs {expected:?}");
        }
        // Laplace along row 1: det = Σ_c A[1][c] · cofactor(1, c).
        let laplace = (0..form.dof())
            .map(|c| multiply(&entry(&form, v, 1, c), &cofactor(&form, v, 1, c)))
            .fold(vec![0.0; det.len()], |sum, term| sum.iter().zip(&term).map(|(a, b)| a + b).collect());
        for (a, b) in laplace.iter().zip(&det) {
            assert!((a - b).abs() <= 1e-10 * b.abs().max(1.0), "{laplace:?} vs {det:?}");
        }
    }
}
