//! The cross-crate tests, one test binary: the generated models against the published tables,
//! an independent derivation, limits, identities between models and conservation laws.

mod appendix_a_reference;
mod benchmark_reference;
mod cargo_bike;
mod control;
mod independent_derivation;
mod nonlinear_consistency;
mod rider_lean;
mod simulation;
mod uncertainty;
