//! Nonlinear motion: the equations of motion on the generated evaluators, and their integration.

mod elimination;
pub mod equations;
pub mod integrator;
pub mod run;

pub use equations::{Equations, EquationsError};
pub use integrator::Tolerances;
pub use run::{
    Loads, Motion, Pulse, Settings, SimulationError, Start, State, Summary, Trajectory, motion_at, simulate,
};
