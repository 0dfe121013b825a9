//! Mode shapes: the eigenvector that goes with each eigenvalue.
//!
//! A solution `q(t) = Re(x e^{λt})` of `M q̈ + C(v) q̇ + K(v) q = 0` needs
//! `P(λ) x = (M λ² + C(v) λ + K(v)) x = 0`: x holds the complex amplitude of every canonical
//! coordinate in the mode of eigenvalue λ (what BicycleParameters' `plot_eigenvectors` shows).
//!
//! x is the right singular vector of P(λ) for its smallest singular value σ_min. Of all unit
//! vectors it minimises `‖P(λ) x‖` (to σ_min), so it is as near a null vector as λ allows, and
//! the singular value decomposition is backward stable: the residual
//! `‖P(λ) x‖ / (‖P(λ)‖ ‖x‖)` is σ_min / σ_max plus rounding. It exists at a double or
//! defective eigenvalue too (the weave birth speed), where a shifted solve with P(λ) is
//! singular.
//!
//! Each vector is scaled so that its entry of largest modulus (the first one, on a tie) is
//! exactly 1: modulus 1 and phase 0. A real eigenvalue has a real P(λ), which is decomposed in
//! real arithmetic: its amplitudes are real (phase 0° or 180°). The vector of λ̄ is the exact
//! conjugate of that of λ, as a real motion needs.

use nalgebra::{Complex, ComplexField, DMatrix, DVector, SVD};
use serde::Serialize;

use crate::CanonicalForm;

use super::characteristic::checked_dof;
use super::eigen::check_speed;
use super::{AnalysisError, Eigenvalue};

/// Convergence tolerance of the singular value iteration, relative to the largest entry
/// (nalgebra's default).
const SVD_EPSILON: f64 = 5.0 * f64::EPSILON;

/// Sweeps the singular value iteration may take before it gives up; a matrix of at most
/// [`MAX_DOF`](super::characteristic::MAX_DOF) rows converges in a few dozen.
const SVD_ITERATIONS: usize = 10_000;

/// The eigenvector of one eigenvalue: the complex amplitudes of the canonical coordinates.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModeShape {
    /// The eigenvalue `(re, im)` (1/s) the shape belongs to.
    pub eigenvalue: Eigenvalue,
    /// `[re, im]` of the amplitude of each canonical coordinate, in the order of
    /// [`CanonicalForm::coordinates`]; the entry of largest modulus is `[1, 0]`.
    pub amplitudes: Vec<[f64; 2]>,
    /// `‖P(λ) x‖ / (‖P(λ)‖ ‖x‖)` in 2-norms: 0 for an exact eigenpair, about 1e-16 for a
    /// well-computed one, large when `eigenvalue` is not an eigenvalue.
    pub residual: f64,
}

impl ModeShape {
    /// Modulus of the amplitude of coordinate `index` (at most 1); `None` past the last.
    pub fn modulus(&self, index: usize) -> Option<f64> {
        self.amplitudes.get(index).map(|&[re, im]| re.hypot(im))
    }

    /// Phase of the amplitude of coordinate `index` in degrees, in [-180, 180], relative to
    /// the coordinate of largest modulus; `None` past the last.
    pub fn phase_degrees(&self, index: usize) -> Option<f64> {
        self.amplitudes.get(index).map(|&[re, im]| im.atan2(re).to_degrees())
    }
}

/// The shape of each of `eigenvalues` of `form` at forward speed `v` (m/s), in their order:
/// as [`eigenvalues`](super::eigenvalues) or
/// [`CharacteristicPolynomial::sweep`](super::CharacteristicPolynomial::sweep) give them, or
/// any others (a value that is not an eigenvalue gets the vector P(λ) shrinks most, and a
/// large [`ModeShape::residual`]).
pub fn mode_shapes(form: &CanonicalForm, v: f64, eigenvalues: &[Eigenvalue]) -> Result<Vec<ModeShape>, AnalysisError> {
    checked_dof(form)?;
    check_speed(v)?;
    let (damping, stiffness) = (form.damping(v), form.stiffness(v));
    eigenvalues.iter().map(|&eigenvalue| shape(form, &damping, &stiffness, eigenvalue)).collect()
}

/// The shape of one eigenvalue of `form` at forward speed `v` (m/s), as by [`mode_shapes`].
pub fn mode_shape(form: &CanonicalForm, v: f64, eigenvalue: Eigenvalue) -> Result<ModeShape, AnalysisError> {
    mode_shapes(form, v, &[eigenvalue]).map(|mut shapes| shapes.remove(0))
}

fn shape(
    form: &CanonicalForm,
    damping: &DMatrix<f64>,
    stiffness: &DMatrix<f64>,
    eigenvalue: Eigenvalue,
) -> Result<ModeShape, AnalysisError> {
    let (re, im) = eigenvalue;
    let unavailable = AnalysisError::NoEigenvector { re, im };
    if !(re.is_finite() && im.is_finite()) {
        return Err(unavailable);
    }
    let (vector, residual) = if im == 0.0 {
        let matrix = &form.m * (re * re) + damping * re + stiffness;
        null_vector(matrix).map(|(x, residual)| (x.map(|a| Complex::new(a, 0.0)), residual))
    } else {
        // Computed for the upper half-plane and conjugated for the lower, so that a pair's
        // vectors are exact conjugates.
        let s = Complex::new(re, im.abs());
        let complex = |matrix: &DMatrix<f64>| matrix.map(|a| Complex::new(a, 0.0));
        let matrix = complex(&form.m) * (s * s) + complex(damping) * s + complex(stiffness);
        null_vector(matrix).map(|(x, residual)| (if im < 0.0 { x.map(|a| a.conj()) } else { x }, residual))
    }
    .ok_or(unavailable)?;
    Ok(ModeShape { eigenvalue, amplitudes: normalised(&vector), residual })
}

/// The right singular vector of the smallest singular value of the square `matrix`, and
/// `‖matrix x‖ / (σ_max ‖x‖)`; `None` when an entry is not finite (P(λ) overflowed) or the
/// iteration does not converge.
fn null_vector<T: ComplexField<RealField = f64>>(matrix: DMatrix<T>) -> Option<(DVector<T>, f64)> {
    if matrix.iter().any(|a| !(a.clone().real().is_finite() && a.clone().imaginary().is_finite())) {
        return None;
    }
    let svd = SVD::try_new(matrix.clone(), false, true, SVD_EPSILON, SVD_ITERATIONS)?;
    let last = svd.singular_values.len().checked_sub(1)?;
    // try_new sorts the singular values in decreasing order; the rows of V^H are the
    // conjugated right singular vectors.
    let x: DVector<T> = svd.v_t?.row(last).adjoint();
    let largest = svd.singular_values[0];
    // A zero matrix has every vector as null vector.
    let residual = if largest > 0.0 { (&matrix * &x).norm() / (largest * x.norm()) } else { 0.0 };
    residual.is_finite().then_some((x, residual))
}

/// `x` divided by its first entry of largest modulus, which becomes exactly `[1, 0]`.
fn normalised(x: &DVector<Complex<f64>>) -> Vec<[f64; 2]> {
    let pivot = (0..x.len()).fold(0, |best, k| if x[k].norm() > x[best].norm() { k } else { best });
    let scale = x[pivot].inv();
    x.iter()
        .enumerate()
        // `+ 0.0` turns a negative zero (from a conjugate) into 0, so it prints as 0.
        .map(|(k, &a)| if k == pivot { [1.0, 0.0] } else { [(a * scale).re + 0.0, (a * scale).im + 0.0] })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::test_data::{benchmark_form, published, with_extra_coordinate};
    use crate::analysis::{CharacteristicPolynomial, eigenvalues};
    use crate::models;
    use crate::params::library;

    /// `‖P(λ) x‖ / (‖P(λ)‖₂ ‖x‖)` recomputed from the canonical matrices.
    fn relative_residual(form: &CanonicalForm, v: f64, shape: &ModeShape) -> f64 {
        let s = Complex::new(shape.eigenvalue.0, shape.eigenvalue.1);
        let complex = |matrix: &DMatrix<f64>| matrix.map(|a| Complex::new(a, 0.0));
        let p = complex(&form.m) * (s * s) + complex(&form.damping(v)) * s + complex(&form.stiffness(v));
        let x = DVector::from_iterator(
            shape.amplitudes.len(),
            shape.amplitudes.iter().map(|&[re, im]| Complex::new(re, im)),
        );
        let norm = p.singular_values().max();
        (&p * &x).norm() / (norm * x.norm())
    }

    /// Checks residual, normalisation and conjugate pairs of every eigenvalue of `form` at
    /// `speeds`; returns the largest residual.
    fn check(form: &CanonicalForm, speeds: &[f64], what: &str) -> f64 {
        let polynomial = CharacteristicPolynomial::new(form).unwrap();
        let mut worst: f64 = 0.0;
        for (&v, values) in speeds.iter().zip(polynomial.sweep(speeds)) {
            let shapes = mode_shapes(form, v, &values).unwrap();
            assert_eq!(shapes.len(), values.len());
            for (shape, &value) in shapes.iter().zip(&values) {
                assert_eq!(shape.eigenvalue, value);
                assert_eq!(shape.amplitudes.len(), form.dof());
                let residual = relative_residual(form, v, shape);
                assert!(residual <= 1e-10, "{what}, v = {v}, λ = {value:?}: residual {residual:e}");
                assert!(shape.residual <= 1e-10, "{what}, v = {v}: reported residual {:e}", shape.residual);
                worst = worst.max(residual);
                check_normalised(shape, &format!("{what}, v = {v}"));
            }
            check_conjugates(&shapes, &format!("{what}, v = {v}"));
        }
        worst
    }

    fn check_normalised(shape: &ModeShape, what: &str) {
        let moduli: Vec<f64> = (0..shape.amplitudes.len()).map(|k| shape.modulus(k).unwrap()).collect();
        let pivot = moduli.iter().position(|&m| m == 1.0).unwrap_or_else(|| panic!("{what}: {shape:?}"));
        assert_eq!(shape.amplitudes[pivot], [1.0, 0.0], "{what}: {shape:?}");
        assert_eq!(shape.phase_degrees(pivot), Some(0.0));
        // Entries before the pivot are strictly smaller (it is the first largest), the
        // others no larger but for rounding.
        assert!(moduli[..pivot].iter().all(|&m| m < 1.0), "{what}: {shape:?}");
        assert!(moduli.iter().all(|&m| m <= 1.0 + 4.0 * f64::EPSILON), "{what}: {shape:?}");
        assert!(shape.amplitudes.iter().flatten().all(|a| a.is_finite()), "{what}: {shape:?}");
        if shape.eigenvalue.1 == 0.0 {
            assert!(shape.amplitudes.iter().all(|a| a[1] == 0.0), "{what}: a real mode is real: {shape:?}");
        }
    }

    fn check_conjugates(shapes: &[ModeShape], what: &str) {
        for shape in shapes.iter().filter(|s| s.eigenvalue.1 > 0.0) {
            let (re, im) = shape.eigenvalue;
            let partner =
                shapes.iter().find(|s| s.eigenvalue == (re, -im)).unwrap_or_else(|| panic!("{what}: no conjugate"));
            for (a, b) in shape.amplitudes.iter().zip(&partner.amplitudes) {
                assert_eq!((a[0], a[1]), (b[0], -b[1] + 0.0), "{what}: {shape:?} vs {partner:?}");
            }
        }
    }

    fn whipple(set: &crate::ParameterSet) -> CanonicalForm {
        models::canonical_form(models::find("whipple").unwrap(), set).unwrap()
    }

    #[test]
    fn benchmark_shapes_solve_the_eigenproblem_from_0_to_10_m_per_s() {
        let form = whipple(&library::benchmark());
        let speeds: Vec<f64> = (0..=1000).map(|i| 0.01 * i as f64).collect();
        let worst = check(&form, &speeds, "benchmark");
        assert!(worst > 0.0, "the residual is measured");
    }

    #[test]
    fn library_bicycles_shapes_solve_the_eigenproblem() {
        let speeds: Vec<f64> = (0..=40).map(|i| 0.25 * i as f64).collect();
        let usable: Vec<_> = library::entries().into_iter().filter(|e| e.valid.is_ok()).collect();
        assert!(usable.len() > 5, "{usable:?}");
        for entry in usable {
            check(&whipple(&library::bicycle(entry.name).unwrap()), &speeds, entry.name);
        }
    }

    #[test]
    fn a_third_coordinate_is_solved_too_and_decoupled_stays_apart() {
        let speeds = [0.0, 2.0, 5.0, 9.0];
        check(&with_extra_coordinate(benchmark_form(), 0.3), &speeds, "coupled");
        let form = with_extra_coordinate(benchmark_form(), 0.0);
        check(&form, &speeds, "decoupled");
        // The extra oscillator alone: s = -7.5 ± 30.7i moves only the third coordinate.
        let values = eigenvalues(&form, 5.0).unwrap();
        let extra = values.iter().copied().find(|e| (e.0 + 7.5).abs() < 1e-9 && e.1 > 0.0).unwrap();
        let shape = mode_shape(&form, 5.0, extra).unwrap();
        assert_eq!(shape.amplitudes[2], [1.0, 0.0]);
        assert!(shape.modulus(0).unwrap() <= 1e-12 && shape.modulus(1).unwrap() <= 1e-12, "{shape:?}");
        // And the Whipple modes do not move it.
        for value in values.iter().filter(|e| (e.0 + 7.5).abs() > 1e-6) {
            let shape = mode_shape(&form, 5.0, *value).unwrap();
            assert!(shape.modulus(2).unwrap() <= 1e-12, "{shape:?}");
        }
    }

    #[test]
    fn the_defective_double_eigenvalue_at_the_weave_birth_speed_has_a_shape() {
        let form = benchmark_form();
        let data = published();
        let (vd, double) = (
            data["critical_speeds"]["bifurcation_speed_vd"].as_f64().unwrap(),
            data["critical_speeds"]["double_real_eigenvalue_at_vd"].as_f64().unwrap(),
        );
        // The published double root, and the pair the root finder gives there (√ε apart).
        let mut values = eigenvalues(&form, vd).unwrap();
        values.push((double, 0.0));
        for shape in mode_shapes(&form, vd, &values).unwrap() {
            let residual = relative_residual(&form, vd, &shape);
            assert!(residual <= 1e-10, "λ = {:?}: residual {residual:e}", shape.eigenvalue);
            check_normalised(&shape, "birth speed");
        }
        // P(λ) has rank 1 there: its null vector is the one eigenvector of the Jordan block,
        // which both merging eigenvalues approach.
        let at_double = mode_shape(&form, vd, (double, 0.0)).unwrap();
        let weave: Vec<_> = values.iter().filter(|e| (e.0 - double).abs() < 1e-6).collect();
        assert_eq!(weave.len(), 3, "{values:?}");
        for value in weave {
            let shape = mode_shape(&form, vd, *value).unwrap();
            for (a, b) in shape.amplitudes.iter().zip(&at_double.amplitudes) {
                assert!((a[0] - b[0]).hypot(a[1] - b[1]) <= 1e-6, "{shape:?} vs {at_double:?}");
            }
        }
    }

    #[test]
    fn a_value_that_is_not_an_eigenvalue_shows_in_the_residual() {
        let shape = mode_shape(&benchmark_form(), 5.0, (1.0, 0.0)).unwrap();
        assert!(shape.residual > 1e-3, "{shape:?}");
        assert!((relative_residual(&benchmark_form(), 5.0, &shape) - shape.residual).abs() <= 1e-12);
    }

    #[test]
    fn capsize_is_mostly_lean_and_caster_mostly_steer() {
        // Physical sense at 5 m/s, independent of the algebra: the capsize mode is a slow fall
        // in lean with the steer turned into it (same sign); the caster mode is mostly steer.
        let form = benchmark_form();
        let values = eigenvalues(&form, 5.0).unwrap();
        let modes = crate::analysis::named_modes(&form, 5.0, &values);
        let shape_of = |name| {
            let mode = modes.iter().find(|m| m.name == name).unwrap();
            mode_shape(&form, 5.0, mode.eigenvalues[mode.eigenvalues.len() - 1]).unwrap()
        };
        let capsize = shape_of(crate::analysis::ModeName::Capsize);
        assert_eq!(capsize.amplitudes[0], [1.0, 0.0]);
        assert!(capsize.amplitudes[1][0] > 0.0, "{capsize:?}");
        let caster = shape_of(crate::analysis::ModeName::Caster);
        assert_eq!(caster.amplitudes[1], [1.0, 0.0], "{caster:?}");
    }

    #[test]
    fn refuses_what_has_no_eigenvector() {
        let form = benchmark_form();
        for value in [(f64::NAN, 0.0), (0.0, f64::INFINITY), (1e300, 1.0)] {
            let error = mode_shape(&form, 5.0, value).unwrap_err();
            assert!(matches!(error, AnalysisError::NoEigenvector { .. }), "{value:?}: {error:?}");
        }
        assert!(matches!(mode_shape(&form, f64::NAN, (1.0, 0.0)), Err(AnalysisError::InvalidSpeed { .. })));
        let mut broken = form.clone();
        broken.k2 = DMatrix::zeros(3, 3);
        assert!(matches!(mode_shapes(&broken, 1.0, &[]), Err(AnalysisError::MatrixShape { matrix: "K2", .. })));
        assert_eq!(mode_shapes(&form, 1.0, &[]).unwrap(), []);
    }

    #[test]
    fn serialises_amplitudes_as_pairs() {
        let shape = mode_shape(&benchmark_form(), 5.0, (-0.775, 0.0)).unwrap();
        let json = serde_json::to_value(&shape).unwrap();
        assert_eq!(json["amplitudes"].as_array().unwrap().len(), 2);
        assert!(json["amplitudes"][0][1].is_number() && json["eigenvalue"][0] == -0.775);
    }
}
