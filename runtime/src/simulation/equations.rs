//! The constrained nonlinear equations of motion on a model's generated evaluators.
//!
//! The generated code gives the unconstrained equations M u̇ = f for all speeds u (independent
//! u_i, then dependent u_d), the velocity constraints A u = 0 with their rate A u̇ + b = 0, and
//! the contact heights h(q) = 0. Here they are eliminated numerically:
//! u_d = B u_i with B = −A_d⁻¹ A_i, u̇ = T u̇_i + t with T = [I; B], t = [0; −A_d⁻¹ b], and
//! Kane's constrained equations (Tᵀ M T) u̇_i = Tᵀ (f − M t), on stack matrices of the
//! model's sizes (the private module `elimination`). The dependent coordinates are found
//! from h(q) = 0 by Newton's method.

use std::fmt;

use generated::{Model, Role};

use crate::ParameterSet;
use crate::analysis::linalg::{lu_factor, lu_solve};
use crate::models::{ModelError, parameter_vector};

use super::elimination::{self, Elimination, MAX_SPEEDS};

/// Largest contact height accepted as "in contact" (m).
pub const CONTACT_TOLERANCE: f64 = 1e-12;
const NEWTON_ITERATIONS: usize = 50;

/// Why the equations of motion cannot be set up or evaluated.
#[derive(Debug, Clone, PartialEq)]
pub enum EquationsError {
    /// The parameter set lacks parameters the model needs.
    Model(ModelError),
    /// The model's generated equations cannot be eliminated as this module does.
    Unsupported {
        /// The model's name.
        model: &'static str,
        /// Which structural requirement the model does not meet.
        reason: String,
    },
    /// No configuration puts every wheel on the ground.
    NoContact {
        /// Why Newton's method found no contact configuration.
        reason: String,
    },
    /// The velocity constraints or the reduced mass matrix are singular here.
    Singular {
        /// The singular matrix, e.g. `velocity constraint matrix`.
        what: &'static str,
    },
    /// A value became non-finite.
    NonFinite {
        /// What became non-finite, e.g. `equations of motion`.
        what: &'static str,
    },
}

impl fmt::Display for EquationsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            EquationsError::Model(e) => write!(f, "{e}"),
            EquationsError::Unsupported { model, reason } => write!(f, "model `{model}`: {reason}"),
            EquationsError::NoContact { reason } => write!(f, "no contact configuration: {reason}"),
            EquationsError::Singular { what } => write!(f, "the {what} is singular in this configuration"),
            EquationsError::NonFinite { what } => write!(f, "the {what} became non-finite in this configuration"),
        }
    }
}

impl std::error::Error for EquationsError {}

impl From<ModelError> for EquationsError {
    fn from(e: ModelError) -> Self {
        EquationsError::Model(e)
    }
}

/// Everything the equations give at one state.
#[derive(Debug, Clone, PartialEq)]
pub struct Rates {
    /// Every speed, independent then dependent.
    pub speeds: Vec<f64>,
    /// Every speed's time derivative.
    pub accelerations: Vec<f64>,
    /// The root wheel's contact point velocity in ground axes (m/s).
    pub contact_velocity: [f64; 3],
    /// The kinetic energy ½ uᵀ M u (J).
    pub kinetic_energy: f64,
}

/// A model's equations of motion for one parameter set, with their workspace.
pub struct Equations {
    /// The model whose generated evaluators the equations use.
    pub model: &'static Model,
    parameters: Vec<f64>,
    dependent_coordinates: Vec<usize>,
    /// Unit forward speed's independent speeds: u_i = v · steady.
    steady: Vec<f64>,
    dynamics: Vec<f64>,
    elimination: Box<dyn Elimination>,
    contact: Vec<f64>,
    /// Newton's method on the contact heights: the Jacobian in the dependent coordinates,
    /// its pivots and the step.
    contact_factor: Vec<f64>,
    contact_pivots: Vec<usize>,
    contact_step: Vec<f64>,
    rates: Rates,
}

impl Equations {
    /// The equations of `model` with the parameters of `set` (SI units). Fails when `set`
    /// lacks a parameter of the model, or when the model's constraints and dependent
    /// coordinates do not admit the elimination, or its steady speeds are not proportional
    /// to the forward speed.
    pub fn new(model: &'static Model, set: &ParameterSet) -> Result<Self, EquationsError> {
        let unsupported = |reason: String| EquationsError::Unsupported { model: model.name, reason };
        let n = &model.nonlinear;
        let (nq, nu, ni) = (n.coordinates.len(), n.speeds.len(), n.independent_speeds);
        let nd = nu - ni;
        if n.constraints != nd {
            return Err(unsupported(format!(
                "{} velocity constraints for {nd} dependent speeds; elimination needs as many of each",
                n.constraints
            )));
        }
        let dependent_coordinates: Vec<usize> = (0..nq).filter(|&k| n.coordinates[k].role == Role::Dependent).collect();
        if dependent_coordinates.len() != n.holonomic {
            return Err(unsupported(format!(
                "{} dependent coordinates for {} contact constraints",
                dependent_coordinates.len(),
                n.holonomic
            )));
        }
        let elimination = elimination::for_sizes(ni, nd).ok_or_else(|| {
            unsupported(format!(
                "{ni} independent and {nd} dependent speeds; the elimination takes 1 to {MAX_SPEEDS} of each"
            ))
        })?;
        let parameters = parameter_vector(model, set)?;
        let mut steady = vec![0.0; ni];
        (n.steady_speeds_into)(&parameters, 1.0, &mut steady);
        let mut at_rest = vec![0.0; ni];
        (n.steady_speeds_into)(&parameters, 0.0, &mut at_rest);
        if at_rest.iter().any(|&x| x != 0.0)
            || steady.iter().all(|&x| x == 0.0)
            || steady.iter().any(|x| !x.is_finite())
        {
            return Err(unsupported("the steady speeds are not proportional to the forward speed".into()));
        }
        Ok(Self {
            model,
            parameters,
            dependent_coordinates,
            steady,
            dynamics: vec![0.0; nu * nu + nu + nd + 3],
            elimination,
            contact: vec![0.0; n.holonomic * (1 + nq)],
            contact_factor: vec![0.0; n.holonomic * n.holonomic],
            contact_pivots: vec![0; n.holonomic],
            contact_step: vec![0.0; n.holonomic],
            rates: Rates {
                speeds: vec![0.0; nu],
                accelerations: vec![0.0; nu],
                contact_velocity: [0.0; 3],
                kinetic_energy: 0.0,
            },
        })
    }

    /// The parameter values in the order the model's evaluators take them (SI units).
    pub fn parameters(&self) -> &[f64] {
        &self.parameters
    }

    /// The independent speeds of steady straight running at forward speed `v`.
    pub fn steady_speeds(&self, v: f64) -> Vec<f64> {
        self.steady.iter().map(|s| s * v).collect()
    }

    /// The forward speed of independent speeds `u_i`: their component along the steady motion.
    pub fn forward_speed(&self, independent_speeds: &[f64]) -> f64 {
        let norm: f64 = self.steady.iter().map(|s| s * s).sum();
        self.steady.iter().zip(independent_speeds).map(|(s, u)| s * u).sum::<f64>() / norm
    }

    /// The largest contact height |h(q)| (m).
    pub fn contact_residual(&mut self, q: &[f64]) -> f64 {
        let heights = &mut self.contact[..self.model.nonlinear.holonomic];
        (self.model.nonlinear.contact_heights_into)(&self.parameters, q, heights);
        heights.iter().fold(0.0, |m, r| m.max(r.abs()))
    }

    /// Sets the dependent coordinates of `q` so that every wheel touches the ground, by
    /// Newton's method from their current values.
    pub fn solve_contact(&mut self, q: &mut [f64]) -> Result<(), EquationsError> {
        let n = &self.model.nonlinear;
        let (h, nq) = (n.holonomic, n.coordinates.len());
        let names = || self.dependent_coordinates.iter().map(|&k| n.coordinates[k].name).collect::<Vec<_>>().join(", ");
        for _ in 0..NEWTON_ITERATIONS {
            (n.contact_into)(&self.parameters, q, &mut self.contact);
            let (residual, jacobian) = self.contact.split_at(h);
            if residual.iter().any(|r| !r.is_finite()) {
                return Err(EquationsError::NoContact {
                    reason: "the contact geometry is undefined here (a wheel's axle is vertical)".into(),
                });
            }
            if residual.iter().all(|r| r.abs() <= CONTACT_TOLERANCE) {
                return Ok(());
            }
            for (i, row) in jacobian.chunks(nq).enumerate() {
                for (j, &k) in self.dependent_coordinates.iter().enumerate() {
                    self.contact_factor[i * h + j] = row[k];
                }
            }
            let step = &mut self.contact_step;
            step.copy_from_slice(residual);
            if !lu_factor(&mut self.contact_factor, h, &mut self.contact_pivots) {
                return Err(EquationsError::NoContact {
                    reason: format!("the contact heights do not depend on {} here", names()),
                });
            }
            lu_solve(&self.contact_factor, h, &self.contact_pivots, step);
            for (&k, dx) in self.dependent_coordinates.iter().zip(step.iter()) {
                q[k] -= dx;
            }
        }
        Err(EquationsError::NoContact {
            reason: format!("no value of {} puts every wheel on the ground from this configuration", names()),
        })
    }

    /// Speeds, accelerations, contact velocity and kinetic energy at coordinates `q`,
    /// independent speeds `u_i` and inputs, each as long as the model has them.
    pub fn rates(&mut self, q: &[f64], independent_speeds: &[f64], inputs: &[f64]) -> Result<&Rates, EquationsError> {
        let mut singular = None;
        // One pass of the generated code: the dependent speeds are solved from A(q) between
        // the constraints and the dynamics, which share their sines, cosines and intermediates.
        let solved = (self.model.nonlinear.motion_into)(
            &self.parameters,
            q,
            independent_speeds,
            inputs,
            &mut dependent_speeds(&mut *self.elimination, independent_speeds, &mut self.rates.speeds, &mut singular),
            &mut self.dynamics,
        );
        if let Some(e) = singular {
            return Err(e);
        }
        debug_assert!(solved, "the dependent speeds were given");
        self.elimination.accelerations(&self.dynamics, &mut self.rates)?;
        let rates = &self.rates;
        if rates.accelerations.iter().chain(&rates.speeds).any(|x| !x.is_finite()) || !rates.kinetic_energy.is_finite()
        {
            return Err(EquationsError::NonFinite { what: "equations of motion" });
        }
        Ok(&self.rates)
    }

    /// The kinetic energy ½ uᵀ M u at coordinates `q` and independent speeds `u_i` (J), with
    /// less work than [`Equations::rates`] (no forcing, no accelerations).
    pub fn kinetic_energy(&mut self, q: &[f64], independent_speeds: &[f64]) -> Result<f64, EquationsError> {
        let mut singular = None;
        let energy = (self.model.nonlinear.kinetic_energy)(
            &self.parameters,
            q,
            independent_speeds,
            &mut dependent_speeds(&mut *self.elimination, independent_speeds, &mut self.rates.speeds, &mut singular),
        );
        if let Some(e) = singular {
            return Err(e);
        }
        energy.filter(|e| e.is_finite()).ok_or(EquationsError::NonFinite { what: "kinetic energy" })
    }

    /// Gravity's and the joint springs' potential energy at `q` (J).
    pub fn potential_energy(&self, q: &[f64]) -> f64 {
        (self.model.nonlinear.potential_energy)(&self.parameters, q)
    }
}

impl Equations {
    /// Index of the coordinate `name` in `q`.
    pub fn coordinate_index(&self, name: &str) -> Option<usize> {
        self.model.nonlinear.coordinates.iter().position(|c| c.name == name)
    }

    /// Index of the independent speed `name` in `u_i`.
    pub fn independent_speed_index(&self, name: &str) -> Option<usize> {
        let n = &self.model.nonlinear;
        n.speeds[..n.independent_speeds].iter().position(|s| *s == name)
    }

    /// Index of the speed `name` among all speeds.
    pub fn speed_index(&self, name: &str) -> Option<usize> {
        self.model.nonlinear.speeds.iter().position(|s| *s == name)
    }

    /// Index of the input `name`.
    pub fn input_index(&self, name: &str) -> Option<usize> {
        self.model.nonlinear.inputs.iter().position(|i| i.name == name)
    }
}

/// The callback of a one-pass evaluator: the elimination's first step, from A(q) and the
/// independent speeds, writes every speed into `speeds` and hands back the dependent ones; a
/// singular A_d goes to `singular` and ends the pass.
fn dependent_speeds<'a>(
    elimination: &'a mut dyn Elimination,
    independent_speeds: &'a [f64],
    speeds: &'a mut [f64],
    singular: &'a mut Option<EquationsError>,
) -> impl FnMut(&[f64], &mut [f64]) -> bool + 'a {
    move |a, dependent| match elimination.dependent_speeds(a, independent_speeds, speeds) {
        Ok(()) => {
            dependent.copy_from_slice(&speeds[independent_speeds.len()..]);
            true
        }
        Err(e) => {
            *singular = Some(e);
            false
        }
    }
}
