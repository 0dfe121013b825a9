//! Shared helpers for the cross-crate tests: an independent closed-form derivation of the
//! benchmark canonical matrices (Meijaard et al. 2007, Appendix A) and random, physically
//! valid parameter sets around the benchmark bicycle; rigid bodies merged by the
//! parallel-axis theorem.

pub mod appendix_a;
pub mod random_parameters;
pub mod rigid_body;
