//! Eigenvalues, critical speeds and stable speed ranges of a canonical form.
//!
//! Everything here works on the characteristic polynomial
//! `p(s, v) = det(M s² + C(v) s + K(v))` of `M q̈ + C(v) q̇ + K(v) q = 0`, whose roots in `s`
//! at forward speed `v` are the 2n eigenvalues of the state matrix A(v) (n degrees of
//! freedom). [`CharacteristicPolynomial`] expands it once per canonical form; after that an
//! eigenvalue set costs a polynomial root-finding of degree 2n, and the critical speeds are
//! roots in `v` of smooth functions of its coefficients (see [`critical`]).
//!
//! - [`characteristic`]: the expansion of `p(s, v)` and the checks on the canonical form.
//! - [`eigen`]: eigenvalues at a speed and over a sweep of speeds.
//! - [`critical`]: weave, capsize and weave-birth speeds and the self-stable intervals.
//! - [`modes`](mod@modes): names (weave, capsize, caster, …) for the eigenvalues at a speed.
//! - [`shapes`]: the eigenvector (mode shape) of each eigenvalue.
//! - [`grid`]: the `START:STOP:STEP` speed grid.

pub mod characteristic;
pub mod critical;
pub mod eigen;
pub mod grid;
pub mod modes;
pub mod shapes;

mod bernstein;
mod interpolation;
pub(crate) mod linalg;
mod polynomial;
#[cfg(test)]
mod test_data;

use std::fmt;

pub use characteristic::CharacteristicPolynomial;
pub use critical::{DEFAULT_MAX_SPEED, MAX_SPEED, SpeedCheck, Stability, stability};
pub use eigen::{Eigenvalue, eigenvalue_sweep, eigenvalues};
pub use grid::{MAX_SPEEDS, SpeedGrid, SpeedGridError};
pub use modes::{Mode, ModeName, modes, named_modes};
pub use shapes::{ModeShape, mode_shape, mode_shapes};

/// Why a canonical form or a speed cannot be analysed.
#[derive(Debug, Clone, PartialEq)]
pub enum AnalysisError {
    /// A matrix is not n×n, with n the size of M.
    MatrixShape {
        /// The matrix's name: `M`, `C0`, `C1`, `K0`, `K2` or `Ks`.
        matrix: &'static str,
        /// Its number of rows.
        rows: usize,
        /// Its number of columns.
        columns: usize,
        /// The degrees of freedom n, the number of rows of M.
        dof: usize,
    },
    /// A matrix entry (or g) is NaN or infinite.
    NonFiniteEntry {
        /// The matrix's name, or `gravity` for g.
        matrix: &'static str,
        /// The entry's row, from 0 (0 for g).
        row: usize,
        /// The entry's column, from 0 (0 for g).
        column: usize,
    },
    /// The model has no coordinates, or more than the expansion handles.
    UnsupportedDof {
        /// The model's degrees of freedom.
        dof: usize,
    },
    /// det M vanishes (relative to the size of M's rows): some eigenvalues are infinite.
    SingularMassMatrix {
        /// det M.
        determinant: f64,
    },
    /// A speed that is NaN or infinite, or a maximum speed that is not positive.
    InvalidSpeed {
        /// Which speed: `speed` or `maximum speed`.
        what: &'static str,
        /// What it must be, e.g. `positive and finite`.
        expected: &'static str,
        /// The value given (m/s).
        value: f64,
    },
    /// A speed (m/s) whose magnitude exceeds [`MAX_SPEED`].
    SpeedAboveLimit {
        /// Which speed: `speed` or `maximum speed`.
        what: &'static str,
        /// The value given (m/s).
        value: f64,
    },
    /// A coefficient of the characteristic polynomial is not finite: the canonical matrices'
    /// entries are too large for their products.
    CoefficientOverflow,
    /// No eigenvector for the eigenvalue `re + im i`: it is not finite, `M λ² + C(v) λ + K(v)`
    /// overflows there, or its singular value decomposition does not converge.
    NoEigenvector {
        /// The eigenvalue's real part (1/s).
        re: f64,
        /// The eigenvalue's imaginary part (rad/s).
        im: f64,
    },
}

impl fmt::Display for AnalysisError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            AnalysisError::MatrixShape { matrix, rows, columns, dof } => {
                write!(f, "canonical matrix {matrix} is {rows}×{columns}, expected {dof}×{dof} like M")
            }
            AnalysisError::NonFiniteEntry { matrix, row, column } => write!(
                f,
                "canonical matrix {matrix} has a non-finite entry at row {}, column {} ({matrix} has entries that \
                 overflow: the parameters are too large to evaluate)",
                row + 1,
                column + 1
            ),
            AnalysisError::UnsupportedDof { dof } => write!(
                f,
                "a model with {dof} degrees of freedom cannot be analysed: expected 1 to {}",
                characteristic::MAX_DOF
            ),
            AnalysisError::SingularMassMatrix { determinant } => write!(
                f,
                "the mass matrix M is singular (det M = {determinant:e}): the equations of motion \
                 do not determine all accelerations"
            ),
            AnalysisError::InvalidSpeed { what, expected, value } => {
                write!(f, "{what} must be {expected} (m/s), got {value}")
            }
            AnalysisError::SpeedAboveLimit { what, value } => {
                write!(f, "{what} {value:e} m/s is above the {MAX_SPEED} m/s the analysis covers")
            }
            AnalysisError::CoefficientOverflow => f.write_str(
                "the characteristic polynomial det(M s² + C(v) s + K(v)) overflows: \
                 the canonical matrices' entries are too large to analyse",
            ),
            AnalysisError::NoEigenvector { re, im } => write!(
                f,
                "no eigenvector for the eigenvalue {re} {im:+}i (1/s): it is not finite, \
                 M λ² + C(v) λ + K(v) overflows there, or its singular value decomposition does not converge"
            ),
        }
    }
}

impl std::error::Error for AnalysisError {}
