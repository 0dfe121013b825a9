//! Rider feedback, frequency response and steady turns of a design.
//!
//! - [`feedback`]: linear state feedback `INPUT = −K·STATE` (BicycleParameters' u = −K x),
//!   with inputs and states named by the model; closed into the canonical form (a gain on a
//!   coordinate adds to Ks, on a rate to C0) and into the nonlinear inputs.
//! - [`polynomial`]: polynomials in s with real coefficients, the determinant of a matrix of
//!   them, and the cofactors of `M s² + C s + K`.
//! - [`gains`]: the gains of one feedback path that make every eigenvalue's real part
//!   negative, as intervals bounded by roots of Routh–Hurwitz conditions.
//! - [`transfer`]: the transfer function from an input to a coordinate, exact as
//!   polynomials, and its frequency response.
//! - [`turn`]: steady turns of the nonlinear equations and their eigenvalues.

pub mod feedback;
pub mod gains;
pub mod polynomial;
pub mod transfer;
pub mod turn;

pub use feedback::{Feedback, FeedbackError, FeedbackPath, Gain, StateVariable};
pub use gains::{StabilisingGains, stabilising_gains};
pub use transfer::{FrequencyResponse, TransferFunction, log_spaced};
pub use turn::{SteadyTurn, TurnError, Turns};
