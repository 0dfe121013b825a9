//! Evaluators generated from the model specifications in `model-spec/models/`. Do not edit by hand.
//!
//! Regenerate with `cargo run -p bikedyn-codegen --release`.
//!
//! spec-sha256: 61626851d82856609330210b1ec4f52676f9b55100360e33aa5486ca5acd6f98
pub use model_description::*;
pub mod cargo_bike;
pub mod rider_lean;
pub mod whipple;
/// Every generated model, in spec-file order.
pub static MODELS: &[Model] = &[cargo_bike::MODEL, rider_lean::MODEL, whipple::MODEL];
