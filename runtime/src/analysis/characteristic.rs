//! The characteristic polynomial `p(s, v) = det(M s² + (v C1 + C0) s + (g K0 + v² K2 + Ks))`.
//!
//! Each matrix entry is a polynomial of degree ≤ 2 in `s` and in `v`, so `p` has degree 2n in
//! `s` (leading coefficient det M, independent of `v`) and at most 2n in `v`. It is expanded
//! exactly, by minors over column subsets (a sum of products of entries: no division, so no
//! pivoting error), which costs O(2ⁿ n³) once per canonical form; evaluating the coefficients
//! in `s` at a speed is then a Horner sum per coefficient.

use crate::CanonicalForm;

use super::AnalysisError;
use super::polynomial::Polynomial;

/// Most degrees of freedom the expansion by minors accepts (its table has 2ⁿ entries).
pub const MAX_DOF: usize = 10;

/// `p(s, v)` of one canonical form, ready to be evaluated at many speeds.
#[derive(Debug, Clone, PartialEq)]
pub struct CharacteristicPolynomial {
    dof: usize,
    /// Coefficient of `s^k v^j` at `j * (2n + 1) + k`: by power of v, so that all powers
    /// of s are updated together in each Horner step.
    coefficients: Vec<f64>,
}

impl CharacteristicPolynomial {
    /// Expands `det(M s² + C(v) s + K(v))` for `form`, after checking that its matrices are
    /// square of one size, finite, and that M is not singular.
    pub fn new(form: &CanonicalForm) -> Result<Self, AnalysisError> {
        let dof = checked_dof(form)?;
        let width = 2 * dof + 1;
        let entries: Vec<EntryPolynomial> =
            (0..dof * dof).map(|index| EntryPolynomial::of(form, index / dof, index % dof)).collect();

        // minors[mask]: the determinant of the rows 0..|mask| restricted to the columns in
        // `mask`, as a polynomial in (s, v). Subsets are processed in increasing order, so
        // each is complete before it is extended by one more row and column.
        let mut minors = vec![0.0; (1 << dof) * width * width];
        minors[0] = 1.0;
        for mask in 0..(1usize << dof) - 1 {
            let row = mask.count_ones() as usize;
            let (done, rest) = minors.split_at_mut((mask + 1) * width * width);
            let minor = &done[mask * width * width..];
            for column in (0..dof).filter(|c| mask & (1 << c) == 0) {
                // Placing `column` after the columns already used adds one inversion per
                // used column to its right.
                let sign = if (mask >> column).count_ones() % 2 == 0 { 1.0 } else { -1.0 };
                let extended = mask | (1 << column);
                let target = &mut rest[(extended - mask - 1) * width * width..][..width * width];
                entries[row * dof + column].multiply_accumulate(minor, 2 * row, sign, target, width);
            }
        }
        let determinant = &minors[((1 << dof) - 1) * width * width..];
        let coefficients =
            (0..width * width).map(|index| determinant[(index % width) * width + index / width]).collect();

        let polynomial = Self { dof, coefficients };
        if polynomial.coefficients.iter().any(|c| !c.is_finite()) {
            return Err(AnalysisError::CoefficientOverflow);
        }
        let det_m = polynomial.leading_coefficient();
        // Hadamard's bound |det M| ≤ Π ‖row i‖ gives the scale against which det M is zero.
        let hadamard: f64 = form.m.row_iter().map(|row| row.norm()).product();
        if det_m.is_nan() || det_m.abs() <= (dof as f64) * f64::EPSILON * hadamard {
            return Err(AnalysisError::SingularMassMatrix { determinant: det_m });
        }
        Ok(polynomial)
    }

    /// Number of degrees of freedom n.
    pub fn dof(&self) -> usize {
        self.dof
    }

    /// Degree 2n in `s`: the number of eigenvalues.
    pub fn degree(&self) -> usize {
        2 * self.dof
    }

    /// det M, the coefficient of `s^2n` at every speed.
    pub fn leading_coefficient(&self) -> f64 {
        self.coefficient(self.degree(), 0.0)
    }

    /// Coefficient of `s^k` at speed `v` (m/s); `k = 0` gives det K(v).
    pub fn coefficient(&self, k: usize, v: f64) -> f64 {
        let width = self.degree() + 1;
        self.coefficients[k..].iter().step_by(width).rev().fold(0.0, |sum, &a| sum * v + a)
    }

    /// Whether p(s, −v) = p(−s, v), as without speed-independent damping C0: every
    /// coefficient of `s^k v^j` with j + k odd is zero, and the resultants of the critical
    /// speeds are even in v.
    pub(super) fn is_speed_symmetric(&self) -> bool {
        let width = self.degree() + 1;
        self.coefficients
            .iter()
            .enumerate()
            .all(|(index, &c)| c == 0.0 || (index / width + index % width).is_multiple_of(2))
    }

    /// The coefficient of `s^k` as a polynomial in `v`.
    pub(super) fn speed_polynomial(&self, k: usize) -> Polynomial {
        let width = self.degree() + 1;
        Polynomial::new(self.coefficients[k..].iter().step_by(width).copied())
    }

    /// For a speed-symmetric p, where the coefficient of `s^k` is `c_k = v^(k mod 2) ĉ_k(v²)`:
    /// writes `ĉ_k(w)` into `out` (length 2n + 1).
    pub(super) fn reduced_coefficients_at(&self, w: f64, out: &mut [f64]) {
        let width = out.len();
        for (k, slot) in out.iter_mut().enumerate() {
            *slot = self.coefficients[k + (k % 2) * width..]
                .iter()
                .step_by(2 * width)
                .rev()
                .fold(0.0, |sum, &a| sum * w + a);
        }
    }

    /// Writes the coefficients of `p(s, v)` in `s` at speed `v` (m/s), constant term first,
    /// into `out` (length 2n + 1).
    pub fn coefficients_at(&self, v: f64, out: &mut [f64]) {
        out.fill(0.0);
        for by_power_of_s in self.coefficients.chunks_exact(out.len()).rev() {
            for (coefficient, &a) in out.iter_mut().zip(by_power_of_s) {
                *coefficient = *coefficient * v + a;
            }
        }
    }
}

/// One entry of `M s² + C(v) s + K(v)` as coefficients `[s power][v power]`.
struct EntryPolynomial([[f64; 3]; 3]);

impl EntryPolynomial {
    fn of(form: &CanonicalForm, row: usize, column: usize) -> Self {
        let at = |matrix: &nalgebra::DMatrix<f64>| matrix[(row, column)];
        Self([
            [form.g * at(&form.k0) + at(&form.ks), 0.0, at(&form.k2)],
            [at(&form.c0), at(&form.c1), 0.0],
            [at(&form.m), 0.0, 0.0],
        ])
    }

    /// `target += sign · minor · self`, both polynomials in (s, v) stored `width` per s power;
    /// `minor` has degree ≤ `minor_degree` in each variable.
    fn multiply_accumulate(&self, minor: &[f64], minor_degree: usize, sign: f64, target: &mut [f64], width: usize) {
        for k in 0..=minor_degree {
            for j in 0..=minor_degree {
                let term = sign * minor[k * width + j];
                if term == 0.0 {
                    continue;
                }
                for (ds, by_v) in self.0.iter().enumerate() {
                    for (dv, &entry) in by_v.iter().enumerate() {
                        target[(k + ds) * width + j + dv] += term * entry;
                    }
                }
            }
        }
    }
}

/// n, after checking every matrix is n×n and finite and g is finite.
pub(super) fn checked_dof(form: &CanonicalForm) -> Result<usize, AnalysisError> {
    let dof = form.m.nrows();
    if dof == 0 || dof > MAX_DOF {
        return Err(AnalysisError::UnsupportedDof { dof });
    }
    let matrices =
        [("M", &form.m), ("C0", &form.c0), ("C1", &form.c1), ("K0", &form.k0), ("K2", &form.k2), ("Ks", &form.ks)];
    for (name, matrix) in matrices {
        if matrix.shape() != (dof, dof) {
            return Err(AnalysisError::MatrixShape {
                matrix: name,
                rows: matrix.nrows(),
                columns: matrix.ncols(),
                dof,
            });
        }
        if let Some(index) = matrix.iter().position(|x| !x.is_finite()) {
            // nalgebra stores columns contiguously.
            return Err(AnalysisError::NonFiniteEntry { matrix: name, row: index % dof, column: index / dof });
        }
    }
    if !form.g.is_finite() {
        return Err(AnalysisError::NonFiniteEntry { matrix: "gravity", row: 0, column: 0 });
    }
    Ok(dof)
}

#[cfg(test)]
mod tests {
    use nalgebra::DMatrix;

    use super::*;
    use crate::analysis::test_data::{benchmark_form, with_extra_coordinate};

    /// p(s, v) at one point by an independent route: the determinant of the numeric matrix.
    fn determinant_at(form: &CanonicalForm, s: f64, v: f64) -> f64 {
        (&form.m * (s * s) + form.damping(v) * s + form.stiffness(v)).determinant()
    }

    fn polynomial_value(polynomial: &CharacteristicPolynomial, s: f64, v: f64) -> f64 {
        let mut c = vec![0.0; polynomial.degree() + 1];
        polynomial.coefficients_at(v, &mut c);
        c.iter().rev().fold(0.0, |sum, &a| sum * s + a)
    }

    #[test]
    fn expansion_matches_numeric_determinants() {
        for form in [benchmark_form(), with_extra_coordinate(benchmark_form(), 0.3)] {
            let polynomial = CharacteristicPolynomial::new(&form).unwrap();
            assert_eq!(polynomial.degree(), 2 * form.dof());
            for (s, v) in [(0.0, 0.0), (1.5, 2.0), (-3.0, 5.5), (0.7, 12.0)] {
                let expected = determinant_at(&form, s, v);
                let got = polynomial_value(&polynomial, s, v);
                assert!(
                    (got - expected).abs() <= 1e-12 * expected.abs().max(1.0),
                    "p({s}, {v}) = {got}, det = {expected}"
                );
            }
        }
    }

    #[test]
    fn leading_coefficient_is_det_m() {
        let form = benchmark_form();
        let polynomial = CharacteristicPolynomial::new(&form).unwrap();
        let det_m = form.m.determinant();
        assert!((polynomial.leading_coefficient() - det_m).abs() <= 1e-13 * det_m.abs());
    }

    #[test]
    fn rejects_singular_mass_matrix() {
        let mut form = benchmark_form();
        form.m = DMatrix::from_row_slice(2, 2, &[1.0, 2.0, 2.0, 4.0]);
        assert!(matches!(CharacteristicPolynomial::new(&form), Err(AnalysisError::SingularMassMatrix { .. })));
    }

    #[test]
    fn rejects_coefficients_that_overflow() {
        // Finite entries whose products are not: det M alone is about 1e400.
        let mut form = benchmark_form();
        form.m *= 1e200;
        assert_eq!(CharacteristicPolynomial::new(&form), Err(AnalysisError::CoefficientOverflow));
    }

    #[test]
    fn rejects_mismatched_and_non_finite_matrices() {
        let mut form = benchmark_form();
        form.k2 = DMatrix::zeros(3, 2);
        let error = CharacteristicPolynomial::new(&form).unwrap_err();
        assert_eq!(error, AnalysisError::MatrixShape { matrix: "K2", rows: 3, columns: 2, dof: 2 });
        assert!(error.to_string().contains("K2 is 3×2, expected 2×2"), "{error}");

        let mut form = benchmark_form();
        form.c1[(0, 1)] = f64::NAN;
        let error = CharacteristicPolynomial::new(&form).unwrap_err();
        assert_eq!(error, AnalysisError::NonFiniteEntry { matrix: "C1", row: 0, column: 1 });
        assert!(error.to_string().contains("row 1, column 2"), "{error}");
    }
}
