//! Small dense kernels on caller-owned buffers, for the loops that evaluate a determinant at
//! hundreds of speeds without allocating.

use generated::{Dual, Scalar};

/// A number the kernels that pivot can run on: f64, or a dual number (derivatives ride
/// along; pivots are chosen by the value alone).
pub(crate) trait Real: Scalar + PartialEq {
    /// The magnitude of the value, by which pivots are chosen.
    fn magnitude(self) -> f64;
}

impl Real for f64 {
    #[inline(always)]
    fn magnitude(self) -> f64 {
        self.abs()
    }
}

impl Real for Dual {
    #[inline]
    fn magnitude(self) -> f64 {
        self.value.abs()
    }
}

/// Determinant of the `n`×`n` row-major matrix in `a` by Gaussian elimination with partial
/// pivoting; `a` is overwritten.
pub(crate) fn determinant<S: Real>(a: &mut [S], n: usize) -> S {
    eliminate(a, n)
}

/// [`determinant`], inlined where the order is a constant.
#[inline(always)]
fn eliminate<S: Real>(a: &mut [S], n: usize) -> S {
    let zero = S::constant(0.0);
    let mut det = S::constant(1.0);
    for pivot in 0..n {
        let best = (pivot..n)
            .max_by(|&i, &j| a[i * n + pivot].magnitude().total_cmp(&a[j * n + pivot].magnitude()))
            .unwrap_or(pivot);
        if best != pivot {
            for column in pivot..n {
                a.swap(pivot * n + column, best * n + column);
            }
            det = -det;
        }
        let head = a[pivot * n + pivot];
        // Only an exact zero ends the elimination: a dual pivot whose value is 0 still
        // carries the derivative, as the last one does at a root of the determinant.
        if head == zero {
            return zero;
        }
        det = det * head;
        let inverse = S::constant(1.0) / head;
        for row in pivot + 1..n {
            let below = a[row * n + pivot];
            // Bézout and Hurwitz matrices are partly zero: skip rows with nothing to eliminate.
            if below != zero {
                let factor = below * inverse;
                for column in pivot + 1..n {
                    a[row * n + column] = a[row * n + column] - factor * a[pivot * n + column];
                }
            }
        }
    }
    det
}

/// LU factorisation with partial pivoting of the `n`×`n` row-major matrix in `a`, in place
/// (unit lower factor below the diagonal); `pivots[k]` is the row swapped into row k.
/// `false` when the matrix is singular to working precision.
pub(crate) fn lu_factor(a: &mut [f64], n: usize, pivots: &mut [usize]) -> bool {
    let scale = a[..n * n].iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    for pivot in 0..n {
        let best =
            (pivot..n).max_by(|&i, &j| a[i * n + pivot].abs().total_cmp(&a[j * n + pivot].abs())).unwrap_or(pivot);
        pivots[pivot] = best;
        if best != pivot {
            for column in 0..n {
                a.swap(pivot * n + column, best * n + column);
            }
        }
        let head = a[pivot * n + pivot];
        // NaN entries count as singular too.
        if head.is_nan() || head.abs() <= f64::EPSILON * scale {
            return false;
        }
        for row in pivot + 1..n {
            let factor = a[row * n + pivot] / head;
            a[row * n + pivot] = factor;
            for column in pivot + 1..n {
                a[row * n + column] -= factor * a[pivot * n + column];
            }
        }
    }
    true
}

/// Solves A x = b in place in `b`, from [`lu_factor`]'s result.
pub(crate) fn lu_solve(a: &[f64], n: usize, pivots: &[usize], b: &mut [f64]) {
    for (k, &pivot) in pivots.iter().enumerate().take(n) {
        b.swap(k, pivot);
    }
    for row in 0..n {
        let mut x = b[row];
        for column in 0..row {
            x -= a[row * n + column] * b[column];
        }
        b[row] = x;
    }
    for row in (0..n).rev() {
        let mut x = b[row];
        for column in row + 1..n {
            x -= a[row * n + column] * b[column];
        }
        b[row] = x / a[row * n + row];
    }
}

/// Determinant of the Bézout matrix of `f` and `g` (coefficients constant term first, `g`
/// padded with zeros to the length of `f`), which vanishes exactly when they have a common
/// root: it is ±f_m^(m - deg g) times their resultant, with m = deg f (Sylvester's matrix
/// for the same resultant has order m + deg g). `scratch` holds m² values.
pub(crate) fn bezout_determinant<S: Real>(f: &[S], g: &[S], scratch: &mut [S]) -> S {
    // The orders of the critical speeds of one to three coordinates on stack matrices of
    // their size, so that the loops are unrolled for it.
    match f.len() - 1 {
        1 => fixed_bezout_determinant::<S, 1>(f, g),
        2 => fixed_bezout_determinant::<S, 2>(f, g),
        3 => fixed_bezout_determinant::<S, 3>(f, g),
        4 => fixed_bezout_determinant::<S, 4>(f, g),
        6 => fixed_bezout_determinant::<S, 6>(f, g),
        m => {
            let matrix = &mut scratch[..m * m];
            bezout_matrix(f, g, matrix, m);
            determinant(matrix, m)
        }
    }
}

fn fixed_bezout_determinant<S: Real, const M: usize>(f: &[S], g: &[S]) -> S {
    let mut matrix = [[S::constant(0.0); M]; M];
    let matrix = matrix.as_flattened_mut();
    bezout_matrix(f, g, matrix, M);
    eliminate(matrix, M)
}

/// The order-`m` Bézout matrix of `f` and `g`, row-major into `matrix`, defined by
/// (f(x) g(y) - f(y) g(x)) / (x - y) = Σ B[i][j] x^i y^j: entry (i, j) is the sum of
/// f_h g_l - f_l g_h over (h, l) = (j + k + 1, i − k), k = 0 ..= min(i, m − 1 − j), of which
/// all but the first (k = 0) make entry (i − 1, j + 1).
#[inline(always)]
fn bezout_matrix<S: Real>(f: &[S], g: &[S], matrix: &mut [S], m: usize) {
    for i in 0..m {
        for j in 0..m {
            let first = f[j + 1] * g[i] - f[i] * g[j + 1];
            matrix[i * m + j] = if i > 0 && j + 1 < m { matrix[(i - 1) * m + j + 1] + first } else { first };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bezout_determinant_is_the_resultant_up_to_sign() {
        // f = 2x² + 3x - 1 and g = 5x + 4: Res = 25 f(-4/5) = 2·16 - 3·4·5 - 25 = -53.
        let mut scratch = [0.0; 4];
        let got = bezout_determinant(&[-1.0, 3.0, 2.0], &[4.0, 5.0, 0.0], &mut scratch);
        assert!((got.abs() - 2.0 * 53.0).abs() <= 1e-12, "{got}");
        // With a common root x = 1 it vanishes.
        let got = bezout_determinant(&[-1.0, -1.0, 2.0], &[-5.0, 5.0, 0.0], &mut scratch);
        assert!(got.abs() <= 1e-12, "{got}");
    }

    #[test]
    fn determinant_matches_nalgebra() {
        let values = [2.0, -1.0, 0.5, 3.0, 0.0, 4.0, -2.0, 1.0, 1.0, 7.0, -3.0, 2.0, 0.25, 5.0, 1.5, -1.0];
        let expected = nalgebra::DMatrix::from_row_slice(4, 4, &values).determinant();
        let mut a = values;
        let got = determinant(&mut a, 4);
        assert!((got - expected).abs() <= 1e-12 * expected.abs(), "{got} vs {expected}");
    }

    #[test]
    fn lu_solves_like_nalgebra() {
        let values = [2.0, -1.0, 0.5, 3.0, 0.0, 4.0, -2.0, 1.0, 1.0, 7.0, -3.0, 2.0, 0.25, 5.0, 1.5, -1.0];
        let rhs = [1.0, -2.0, 0.5, 3.0];
        let expected = nalgebra::DMatrix::from_row_slice(4, 4, &values)
            .lu()
            .solve(&nalgebra::DVector::from_row_slice(&rhs))
            .expect("nonsingular");
        let (mut a, mut b, mut pivots) = (values, rhs, [0; 4]);
        assert!(lu_factor(&mut a, 4, &mut pivots));
        lu_solve(&a, 4, &pivots, &mut b);
        for (got, want) in b.iter().zip(expected.iter()) {
            assert!((got - want).abs() <= 1e-13 * want.abs().max(1.0), "{got} vs {want}");
        }
        let mut singular = [1.0, 2.0, 2.0, 4.0];
        assert!(!lu_factor(&mut singular, 2, &mut pivots));
    }

    #[test]
    fn singular_matrix_has_zero_determinant() {
        let mut a = [1.0, 2.0, 3.0, 2.0, 4.0, 6.0, 0.0, 1.0, 5.0];
        assert_eq!(determinant(&mut a, 3), 0.0);
    }
}
