//! Linear state feedback `INPUT = −K·STATE`, added to a model's inputs.
//!
//! INPUT is one of the model's inputs that acts on a canonical coordinate; STATE is a
//! canonical coordinate or its rate, named as the model names them (the rate by the speed
//! that is the coordinate's derivative). In the linearised equations
//! `M q̈ + C q̇ + K q = T` the feedback on the input acting on coordinate r moves to the left
//! side: a gain on coordinate c adds K to Ks(r, c), a gain on its rate adds K to C0(r, c). In
//! the nonlinear equations it is evaluated on the state at every step.

use std::fmt;

use generated::Scalar;

use crate::CanonicalForm;
use crate::models::Model;

/// A state of the linearised equations: a canonical coordinate, or its rate.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StateVariable {
    /// The coordinate's index among the canonical coordinates.
    pub coordinate: usize,
    /// Whether the state is the coordinate's rate rather than the coordinate.
    pub rate: bool,
}

/// A feedback path from a state to an input.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FeedbackPath {
    /// The input's index among the model's inputs.
    pub input: usize,
    /// The canonical index of the coordinate the input acts on: the row of the equations it
    /// enters.
    pub row: usize,
    /// The state fed back.
    pub state: StateVariable,
}

/// One gain: `input = −value · state`, in the input's unit per the state's.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gain {
    /// Where the gain acts.
    pub path: FeedbackPath,
    /// K.
    pub value: f64,
}

/// Every gain of a closed loop; gains on the same path add up.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Feedback {
    gains: Vec<Gain>,
}

/// A feedback path or gain that the model does not have, or a gain that is not a number.
#[derive(Debug, Clone, PartialEq)]
pub enum FeedbackError {
    /// The text is not `INPUT/STATE` (or `INPUT/STATE=K`).
    Syntax {
        /// The text given.
        text: String,
        /// What was expected, with an example of the model.
        expected: String,
    },
    /// No input of the model has this name.
    UnknownInput {
        /// The name given.
        name: String,
        /// The model.
        model: &'static str,
        /// The inputs that feedback can drive.
        known: Vec<&'static str>,
    },
    /// The input acts on a coordinate that is not canonical (not in the linearised equations).
    InputOffCanonical {
        /// The input.
        input: &'static str,
        /// The coordinate it acts on.
        coordinate: &'static str,
    },
    /// No canonical coordinate or rate of the model has this name.
    UnknownState {
        /// The name given.
        name: String,
        /// The model.
        model: &'static str,
        /// The states that can be fed back.
        known: Vec<String>,
    },
    /// The gain is not a finite number.
    BadGain {
        /// The text of the whole gain, e.g. `steer_torque/lean_rate=inf`.
        text: String,
    },
}

impl fmt::Display for FeedbackError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FeedbackError::Syntax { text, expected } => write!(f, "`{text}`: expected {expected}"),
            FeedbackError::UnknownInput { name, model, known } => {
                write!(
                    f,
                    "`{name}` is not an input of `{model}` that feedback can drive (they are: {})",
                    known.join(", ")
                )
            }
            FeedbackError::InputOffCanonical { input, coordinate } => write!(
                f,
                "the input `{input}` acts on `{coordinate}`, which is not a canonical coordinate of the linearised \
                 equations"
            ),
            FeedbackError::UnknownState { name, model, known } => write!(
                f,
                "`{name}` is not a state of `{model}` that can be fed back (the canonical coordinates and their \
                 rates: {})",
                known.join(", ")
            ),
            FeedbackError::BadGain { text } => write!(f, "`{text}`: the gain K must be a finite number"),
        }
    }
}

impl std::error::Error for FeedbackError {}

impl StateVariable {
    /// The state's name: the canonical coordinate's, or the name of its rate.
    pub fn name(&self, model: &Model) -> &'static str {
        let coordinate = model.coordinates[self.coordinate];
        if self.rate { model.rate_of(coordinate).unwrap_or(coordinate) } else { coordinate }
    }

    /// Every state of `model` that feedback can use: each canonical coordinate, then each
    /// rate.
    pub fn all(model: &Model) -> Vec<StateVariable> {
        let n = model.coordinates.len();
        [false, true]
            .into_iter()
            .flat_map(|rate| (0..n).map(move |coordinate| StateVariable { coordinate, rate }))
            .collect()
    }

    /// The state called `name`.
    pub fn find(model: &'static Model, name: &str) -> Result<Self, FeedbackError> {
        let all = Self::all(model);
        all.iter().copied().find(|state| state.name(model) == name).ok_or_else(|| FeedbackError::UnknownState {
            name: name.to_string(),
            model: model.name,
            known: all.iter().map(|state| state.name(model).to_string()).collect(),
        })
    }

    /// Its value in the nonlinear state: the coordinate from `q` (every coordinate), the rate
    /// from `u` (every speed, or the independent ones, which come first).
    pub fn nonlinear_value<S: Scalar>(&self, model: &Model, q: &[S], u: &[S]) -> S {
        let name = model.coordinates[self.coordinate];
        let index = model.nonlinear.coordinates.iter().position(|c| c.name == name);
        let coordinate = &model.nonlinear.coordinates[index.expect("canonical coordinates are coordinates")];
        if self.rate { u[coordinate.speed] } else { q[index.expect("checked above")] }
    }
}

/// `, e.g. INPUT/STATE{suffix}` with the model's first input on a canonical coordinate and the
/// rate of its first canonical coordinate; empty when it has no such input.
fn example(model: &Model, suffix: &str) -> String {
    let input = model.nonlinear.inputs.iter().find(|i| model.canonical_index(i.coordinate).is_some());
    let state = StateVariable { coordinate: 0, rate: true };
    input.map_or(String::new(), |input| format!(", e.g. {}/{}{suffix}", input.name, state.name(model)))
}

/// The input called `name` and the canonical index of the coordinate it acts on.
pub fn canonical_input(model: &'static Model, name: &str) -> Result<(usize, usize), FeedbackError> {
    let inputs = model.nonlinear.inputs;
    let index = inputs.iter().position(|i| i.name == name).ok_or_else(|| FeedbackError::UnknownInput {
        name: name.to_string(),
        model: model.name,
        known: inputs.iter().filter(|i| model.canonical_index(i.coordinate).is_some()).map(|i| i.name).collect(),
    })?;
    let acting = &inputs[index];
    let row = model
        .canonical_index(acting.coordinate)
        .ok_or(FeedbackError::InputOffCanonical { input: acting.name, coordinate: acting.coordinate })?;
    Ok((index, row))
}

impl FeedbackPath {
    /// The path `INPUT/STATE` of `model`.
    pub fn parse(model: &'static Model, text: &str) -> Result<Self, FeedbackError> {
        let (input, state) = text.split_once('/').ok_or_else(|| FeedbackError::Syntax {
            text: text.to_string(),
            expected: format!("INPUT/STATE{}", example(model, "")),
        })?;
        let (input, row) = canonical_input(model, input.trim())?;
        Ok(FeedbackPath { input, row, state: StateVariable::find(model, state.trim())? })
    }

    /// The rider's balancing path, from the model's roles: the input on the steer fed the
    /// lean's rate (the steer torque against the lean rate of the Whipple model). `None` when
    /// the model declares no lean or steer, or has no input on the steer.
    pub fn steer_on_lean_rate(model: &Model) -> Option<Self> {
        let (lean, steer) = (model.lean_index()?, model.steer_index()?);
        let input = model.nonlinear.inputs.iter().position(|i| Some(i.coordinate) == model.roles.steer)?;
        Some(FeedbackPath { input, row: steer, state: StateVariable { coordinate: lean, rate: true } })
    }

    /// The input's name.
    pub fn input_name(&self, model: &Model) -> &'static str {
        model.nonlinear.inputs[self.input].name
    }

    /// `INPUT/STATE`.
    pub fn name(&self, model: &Model) -> String {
        format!("{}/{}", self.input_name(model), self.state.name(model))
    }
}

impl Gain {
    /// The gain `INPUT/STATE=K` of `model`.
    pub fn parse(model: &'static Model, text: &str) -> Result<Self, FeedbackError> {
        let (path, value) = text.split_once('=').ok_or_else(|| FeedbackError::Syntax {
            text: text.to_string(),
            expected: format!("INPUT/STATE=K{}", example(model, "=K")),
        })?;
        let path = FeedbackPath::parse(model, path)?;
        match value.trim().parse::<f64>() {
            Ok(value) if value.is_finite() => Ok(Gain { path, value }),
            _ => Err(FeedbackError::BadGain { text: text.to_string() }),
        }
    }
}

impl Feedback {
    /// The closed loop of `gains`.
    pub fn new(gains: Vec<Gain>) -> Self {
        Feedback { gains }
    }

    /// The gains.
    pub fn gains(&self) -> &[Gain] {
        &self.gains
    }

    /// Whether there is no gain at all.
    pub fn is_empty(&self) -> bool {
        self.gains.is_empty()
    }

    /// `form` with the loop closed: each gain added to C0 (a rate) or Ks (a coordinate).
    pub fn close(&self, form: &CanonicalForm) -> CanonicalForm {
        let mut closed = form.clone();
        for gain in &self.gains {
            let entry = (gain.path.row, gain.path.state.coordinate);
            let matrix = if gain.path.state.rate { &mut closed.c0 } else { &mut closed.ks };
            matrix[entry] += gain.value;
        }
        closed
    }

    /// Adds the feedback at the nonlinear state (`q` every coordinate, `u` the speeds,
    /// independent first) to `inputs` (the model's inputs in order).
    /// `S` is f64, or [`generated::Dual`] for the derivatives of the closed loop.
    pub fn add_inputs<S: Scalar>(&self, model: &Model, q: &[S], u: &[S], inputs: &mut [S]) {
        for gain in &self.gains {
            let input = &mut inputs[gain.path.input];
            *input = *input - S::constant(gain.value) * gain.path.state.nonlinear_value(model, q, u);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models;

    #[test]
    fn paths_and_gains_are_named_by_the_model() {
        let whipple = models::find("whipple").unwrap();
        let gain = Gain::parse(whipple, "steer_torque/lean_rate=-50").unwrap();
        assert_eq!(gain.value, -50.0);
        assert_eq!(gain.path.name(whipple), "steer_torque/lean_rate");
        assert_eq!(gain.path.row, whipple.steer_index().unwrap());
        assert_eq!(gain.path.state, StateVariable { coordinate: whipple.lean_index().unwrap(), rate: true });
        assert_eq!(FeedbackPath::steer_on_lean_rate(whipple), Some(gain.path));
        let lean = FeedbackPath::parse(whipple, "lean_torque/steer").unwrap();
        assert_eq!(lean.state.name(whipple), "steer");

        let error = Gain::parse(whipple, "steer_torque/lean_rate=nan").unwrap_err();
        assert!(error.to_string().contains("must be a finite number"), "{error}");
        let error = FeedbackPath::parse(whipple, "hip_torque/lean").unwrap_err();
        assert!(error.to_string().contains("they are: lean_torque, steer_torque"), "{error}");
        let error = FeedbackPath::parse(whipple, "steer_torque/pitch").unwrap_err();
        assert!(error.to_string().contains("lean, steer, lean_rate, steer_rate"), "{error}");
        assert!(matches!(Gain::parse(whipple, "steer_torque/lean"), Err(FeedbackError::Syntax { .. })));
    }

    #[test]
    fn closing_the_loop_adds_the_gain_to_one_entry() {
        let whipple = models::find("whipple").unwrap();
        let form = models::canonical_form(whipple, &crate::params::library::benchmark()).unwrap();
        let gains = ["steer_torque/lean_rate=-50", "lean_torque/steer=3", "lean_torque/steer=1"];
        let feedback = Feedback::new(gains.iter().map(|g| Gain::parse(whipple, g).unwrap()).collect());
        let closed = feedback.close(&form);
        let (lean, steer) = (whipple.lean_index().unwrap(), whipple.steer_index().unwrap());
        assert_eq!(closed.c0[(steer, lean)], form.c0[(steer, lean)] - 50.0);
        assert_eq!(closed.ks[(lean, steer)], form.ks[(lean, steer)] + 4.0);
        assert_eq!((closed.m, closed.c1, closed.k0, closed.k2), (form.m, form.c1, form.k0, form.k2));
    }
}
