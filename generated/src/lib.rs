//! Evaluators generated from the model specifications in `model-spec/models/`. Do not edit by hand.
//!
//! Regenerate with `cargo run -p bikedyn-codegen --release`.
//!
//! spec-sha256: aa65eb7205276f8cec2b26648d0acb1339fad894f5f04e646fed5209111aebc7
pub use model_description::*;
pub mod cargo_bike;
pub mod rider_lean;
pub mod whipple;
/// Every generated model, in spec-file order.
pub static MODELS: &[Model] = &[cargo_bike::MODEL, rider_lean::MODEL, whipple::MODEL];
