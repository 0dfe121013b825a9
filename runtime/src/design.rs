//! The one entry point for analysing a design: a model with a parameter set, validated once.
//!
//! [`Design::new`] checks the parameter set against the model's description (see
//! [`params::validate`]), evaluates the canonical form and expands the
//! characteristic polynomial; every analysis — eigenvalues and mode shapes, critical speeds,
//! the speed check, the nonlinear equations — is then a method. The CLI, the web page, sweeps,
//! inverse design and the tests all go through it.
//!
//! ```
//! use bikedyn::{Design, models, params::library};
//!
//! let whipple = models::find(models::DEFAULT_MODEL)?;
//! let design = Design::new(whipple, library::benchmark())?;
//! let stability = design.stability(20.0)?;
//! assert!((stability.weave_speed.unwrap() - 4.2924).abs() < 1e-4);
//! assert!(!stability.at(10.0 / 3.6).self_stable); // 10 km/h
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use std::fmt;

use crate::analysis::{self, AnalysisError, CharacteristicPolynomial, Eigenvalue, Mode, ModeShape, Stability};
use crate::control::{self, Feedback, FeedbackPath, StabilisingGains, SteadyTurn, TransferFunction, TurnError, Turns};
use crate::models::{self, CanonicalEvaluator, Model, ModelError};
use crate::params::{self, ParamError, Rules, Strictness, Warning};
use crate::simulation::{Equations, EquationsError};
use crate::uncertainty::{
    self, Covariance, CriticalSpeedSensitivities, CriticalSpeedUncertainty, MonteCarlo, MonteCarloSummary,
    UncertainInputs, UncertaintyError,
};
use crate::{CanonicalForm, ParameterSet};

/// A validated design: private fields, so its canonical form and polynomial always belong to
/// its parameters.
#[derive(Debug, Clone)]
pub struct Design {
    model: &'static Model,
    parameters: ParameterSet,
    warnings: Vec<Warning>,
    feedback: Feedback,
    form: CanonicalForm,
    polynomial: CharacteristicPolynomial,
}

/// Why a design cannot be analysed.
#[derive(Debug)]
pub enum DesignError {
    /// The parameter set is incomplete or not physical.
    Parameters(ParamError),
    /// The model cannot be evaluated on the set.
    Model(ModelError),
    /// The canonical form cannot be analysed (e.g. a singular mass matrix); `source` names
    /// the parameter set.
    Analysis {
        /// Where the parameter set came from.
        source: String,
        /// What is wrong.
        error: AnalysisError,
    },
}

impl fmt::Display for DesignError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DesignError::Parameters(e) => write!(f, "{e}"),
            DesignError::Model(e) => write!(f, "{e}"),
            DesignError::Analysis { source, error } => write!(f, "{source}: {error}"),
        }
    }
}

impl std::error::Error for DesignError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            DesignError::Parameters(e) => Some(e),
            DesignError::Model(e) => Some(e),
            DesignError::Analysis { error, .. } => Some(error),
        }
    }
}

impl From<ParamError> for DesignError {
    fn from(e: ParamError) -> Self {
        DesignError::Parameters(e)
    }
}

impl From<ModelError> for DesignError {
    fn from(e: ModelError) -> Self {
        DesignError::Model(e)
    }
}

impl Design {
    /// Validates `parameters` for `model` (a missed triangle inequality is a warning) and
    /// prepares the analyses.
    pub fn new(model: &'static Model, parameters: ParameterSet) -> Result<Self, DesignError> {
        Self::with_strictness(model, parameters, Strictness::Lenient)
    }

    /// As [`Design::new`], with what is a warning and what an error chosen by `strictness`.
    pub fn with_strictness(
        model: &'static Model,
        parameters: ParameterSet,
        strictness: Strictness,
    ) -> Result<Self, DesignError> {
        let warnings = params::validate(model, &parameters, strictness)?;
        let form = models::canonical_form(model, &parameters)?;
        let polynomial = polynomial_of(&form, &parameters.source)?;
        Ok(Design { model, parameters, warnings, feedback: Feedback::default(), form, polynomial })
    }

    /// The same design with the loop closed by `feedback` (replacing any feedback it had):
    /// its canonical form, eigenvalues, critical speeds and transfer functions are then the
    /// closed loop's, and its simulations apply the feedback to the nonlinear state.
    ///
    /// ```
    /// use bikedyn::{Design, control::{Feedback, Gain}, models, params::library};
    ///
    /// let whipple = models::find(models::DEFAULT_MODEL)?;
    /// let open = Design::new(whipple, library::benchmark())?;
    /// let gain = Gain::parse(whipple, "steer_torque/lean_rate=-50")?;
    /// let closed = open.clone().with_feedback(Feedback::new(vec![gain]))?;
    /// assert!(closed.eigenvalues(2.0).iter().all(|&(re, _)| re < 0.0));
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn with_feedback(self, feedback: Feedback) -> Result<Self, DesignError> {
        let open = models::canonical_form(self.model, &self.parameters)?;
        let form = feedback.close(&open);
        let polynomial = polynomial_of(&form, &self.parameters.source)?;
        Ok(Design { feedback, form, polynomial, ..self })
    }

    /// The feedback that closes the loop (empty for the hands-free bicycle).
    pub fn feedback(&self) -> &Feedback {
        &self.feedback
    }

    /// The model.
    pub fn model(&self) -> &'static Model {
        self.model
    }

    /// The parameter set.
    pub fn parameters(&self) -> &ParameterSet {
        &self.parameters
    }

    /// Where the parameter set came from (a file path, a library name).
    pub fn source(&self) -> &str {
        &self.parameters.source
    }

    /// What validation found possible but implausible.
    pub fn warnings(&self) -> &[Warning] {
        &self.warnings
    }

    /// The canonical matrices M, C0, C1, K0, K2, Ks (of the closed loop, with feedback).
    pub fn canonical(&self) -> &CanonicalForm {
        &self.form
    }

    /// The characteristic polynomial det(M s² + C(v) s + K(v)).
    pub fn polynomial(&self) -> &CharacteristicPolynomial {
        &self.polynomial
    }

    /// The eigenvalues (1/s) at forward speed `v` (m/s), sorted by real part.
    pub fn eigenvalues(&self, v: f64) -> Vec<Eigenvalue> {
        self.polynomial.eigenvalues(v)
    }

    /// The eigenvalues at each of `speeds` (m/s), on all cores.
    pub fn eigenvalue_sweep(&self, speeds: &[f64]) -> Vec<Vec<Eigenvalue>> {
        self.polynomial.par_sweep(speeds)
    }

    /// The named modes (weave, capsize, caster, …) at forward speed `v` (m/s).
    pub fn modes(&self, v: f64) -> Vec<Mode> {
        analysis::named_modes(&self.form, v, &self.eigenvalues(v))
    }

    /// The eigenvectors (mode shapes) of the eigenvalues at forward speed `v` (m/s), in their
    /// order: complex amplitudes of the canonical coordinates, the largest 1.
    pub fn mode_shapes(&self, v: f64) -> Result<Vec<ModeShape>, AnalysisError> {
        analysis::mode_shapes(&self.form, v, &self.eigenvalues(v))
    }

    /// The critical speeds and self-stable intervals on `[0, max_speed]` (m/s).
    pub fn stability(&self, max_speed: f64) -> Result<Stability, AnalysisError> {
        self.polynomial.stability(max_speed)
    }

    /// The exact derivatives of the weave and capsize speeds on `[0, max_speed]` (m/s) with
    /// respect to every parameter of the model (the implicit-function theorem on the
    /// conditions they are roots of).
    pub fn critical_speed_sensitivities(&self, max_speed: f64) -> Result<CriticalSpeedSensitivities, UncertaintyError> {
        let stability = self.stability(max_speed)?;
        let parameters = models::parameter_vector(self.model, &self.parameters)?;
        uncertainty::sensitivity::sensitivities(self.model, &parameters, &self.form, &stability)
    }

    /// The first-order standard uncertainties of the weave and capsize speeds on
    /// `[0, max_speed]` (m/s) for parameters with `covariance`, and each input's share.
    ///
    /// ```
    /// use bikedyn::{Design, models, uncertainty::Covariance, params::library};
    ///
    /// let whipple = models::find(models::DEFAULT_MODEL)?;
    /// let design = Design::new(whipple, library::benchmark())?;
    /// let trail = Covariance::independent([("c".to_string(), 0.001)]);
    /// let weave = design.critical_speed_uncertainty(&trail, 20.0)?.weave.unwrap();
    /// assert!(weave.std > 0.0 && weave.contributors[0].0 == "c");
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn critical_speed_uncertainty(
        &self,
        covariance: &Covariance,
        max_speed: f64,
    ) -> Result<CriticalSpeedUncertainty, UncertaintyError> {
        uncertainty::propagate(&self.critical_speed_sensitivities(max_speed)?, covariance, self.model.name)
    }

    /// The critical speeds on `[0, max_speed]` (m/s) of `plan.samples` samples of `inputs`
    /// (which must give this design's parameters at their values), with this design's model
    /// and feedback; `progress` is called once per sample done.
    pub fn monte_carlo(
        &self,
        inputs: &UncertainInputs,
        plan: MonteCarlo,
        max_speed: f64,
        progress: &(dyn Fn() + Sync),
    ) -> Result<MonteCarloSummary, UncertaintyError> {
        uncertainty::monte_carlo::run(self, inputs, plan, max_speed, progress)
    }

    /// The gains of `path` that make every eigenvalue's real part negative at speed `v`
    /// (m/s), on top of this design's feedback, and the least of them.
    pub fn stabilising_gains(&self, v: f64, path: FeedbackPath) -> Result<StabilisingGains, AnalysisError> {
        analysis::eigen::check_speed(v)?;
        Ok(control::stabilising_gains(&self.form, v, path))
    }

    /// The transfer function at speed `v` (m/s) from an input acting on canonical coordinate
    /// `input_row` to canonical coordinate `output`.
    pub fn transfer_function(
        &self,
        v: f64,
        input_row: usize,
        output: usize,
    ) -> Result<TransferFunction, AnalysisError> {
        analysis::eigen::check_speed(v)?;
        Ok(TransferFunction::new(&self.form, &self.polynomial, v, input_row, output))
    }

    /// The steady turn of the nonlinear equations with this lean and steer (rad), with its
    /// eigenvalues; the feedback, if any, acts on top of the steer torque found.
    pub fn steady_turn(&self, lean: f64, steer: f64) -> Result<SteadyTurn, TurnError> {
        Turns::new(self.equations()?, &self.feedback)?.turn(lean, steer)
    }

    /// Every hands-free steady turn at `lean` (rad) with |steer| < 1.4 rad and speed in
    /// (0, `max_speed`] (m/s), ordered by speed.
    pub fn hands_free_turns(&self, lean: f64, max_speed: f64) -> Result<Vec<SteadyTurn>, TurnError> {
        Turns::new(self.equations()?, &self.feedback)?.hands_free(lean, max_speed)
    }

    /// The constrained nonlinear equations of motion on the generated evaluators.
    pub fn equations(&self) -> Result<Equations, EquationsError> {
        Equations::new(self.model, &self.parameters)
    }
}

/// The characteristic polynomial of `form`; an error names `source`, the parameter set.
fn polynomial_of(form: &CanonicalForm, source: &str) -> Result<CharacteristicPolynomial, DesignError> {
    CharacteristicPolynomial::new(form).map_err(|error| DesignError::Analysis { source: source.to_string(), error })
}

/// Many designs of one model, each given as a parameter vector in the model's order (a
/// batch's rows): checked by the rules of [`Design::new`], resolved once, and the canonical
/// form evaluated into the same buffers each time, without a parameter set. Each design's
/// characteristic polynomial is all a batch's critical speeds need; everything else about a
/// design goes through [`Design`].
///
/// ```
/// use bikedyn::{Design, design::ParameterVectors, models, params::{library, Strictness}};
///
/// let whipple = models::find(models::DEFAULT_MODEL)?;
/// let mut designs = ParameterVectors::new(whipple, Strictness::Lenient, Default::default());
/// let benchmark = models::parameter_vector(whipple, &library::benchmark())?;
/// let design = designs.design(&benchmark, "benchmark")?;
/// let weave = design.polynomial.stability(20.0)?.weave_speed.unwrap();
/// assert_eq!(weave, Design::new(whipple, library::benchmark())?.stability(20.0)?.weave_speed.unwrap());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone)]
pub struct ParameterVectors {
    rules: Rules<'static>,
    strictness: Strictness,
    feedback: Feedback,
    evaluator: CanonicalEvaluator,
}

/// One design of [`ParameterVectors`].
#[derive(Debug, Clone)]
pub struct VectorDesign {
    /// det(M s² + C(v) s + K(v)), with the feedback's loop closed.
    pub polynomial: CharacteristicPolynomial,
    /// How many warnings validation gave ([`ParameterVectors::warnings`] writes them).
    pub warnings: usize,
}

impl ParameterVectors {
    /// Designs of `model`, validated with `strictness`, with the loop closed by `feedback`
    /// (none when it is empty).
    pub fn new(model: &'static Model, strictness: Strictness, feedback: Feedback) -> Self {
        ParameterVectors { rules: Rules::new(model), strictness, feedback, evaluator: CanonicalEvaluator::new(model) }
    }

    /// The model.
    pub fn model(&self) -> &'static Model {
        self.rules.model()
    }

    /// The design with the parameter vector `values` (one value a parameter of the model, in
    /// its order), with the errors [`Design::with_strictness`] gives and the number of its
    /// warnings; `source` names the vector in the errors.
    pub fn design(&mut self, values: &[f64], source: &str) -> Result<VectorDesign, DesignError> {
        let warnings = self.rules.count_warnings(values, source, self.strictness)?;
        let open = self.evaluator.evaluate(values);
        let polynomial = if self.feedback.is_empty() {
            polynomial_of(open, source)?
        } else {
            polynomial_of(&self.feedback.close(open), source)?
        };
        Ok(VectorDesign { polynomial, warnings })
    }

    /// The warnings of the parameter vector `values` that [`Design::warnings`] gives.
    pub fn warnings(&self, values: &[f64], source: &str) -> Result<Vec<Warning>, ParamError> {
        self.rules.check(values, source, self.strictness)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::library;

    /// A design, its critical speeds and its warnings, or the error, as text.
    fn outcome(design: Result<(Stability, Vec<String>), String>) -> String {
        format!("{design:?}")
    }

    #[test]
    fn parameter_vectors_give_what_design_new_gives() {
        let whipple = models::find(models::DEFAULT_MODEL).unwrap();
        let benchmark = library::benchmark();
        // Valid, implausible, a missed triangle inequality, a wrong sign, a mass centre below
        // the ground, overlapping wheels, not positive semi-definite, not finite, subnormal.
        let changes: [&[(&str, f64)]; 11] = [
            &[],
            &[("w", 1e6)],
            &[("IRyy", 0.13)],
            &[("IByy", 14.0), ("c", 1000.0)],
            &[("mF", -3.0)],
            &[("zB", 0.9)],
            &[("rR", 1.9)],
            &[("IBxz", 9.0)],
            &[("xH", f64::NAN)],
            &[("mB", 1e-320)],
            &[("c", -0.2), ("lam", 0.0)],
        ];
        let gain = control::Gain::parse(whipple, "steer_torque/lean_rate=-50").unwrap();
        for feedback in [Feedback::default(), Feedback::new(vec![gain])] {
            for strictness in [Strictness::Lenient, Strictness::Strict] {
                let mut vectors = ParameterVectors::new(whipple, strictness, feedback.clone());
                for change in changes {
                    let mut set = benchmark.clone();
                    change.iter().for_each(|&(name, value)| set.set(name, value));
                    set.source = "the row".to_string();
                    let expected = Design::with_strictness(whipple, set.clone(), strictness)
                        .and_then(|design| design.with_feedback(feedback.clone()))
                        .map_err(|e| e.to_string())
                        .and_then(|design| {
                            let stability = design.stability(20.0).map_err(|e| e.to_string())?;
                            Ok((stability, design.warnings().iter().map(ToString::to_string).collect()))
                        });
                    let values = models::parameter_vector(whipple, &set).unwrap();
                    let found = vectors.design(&values, "the row").map_err(|e| e.to_string()).and_then(|design| {
                        let warnings = vectors.warnings(&values, "the row").unwrap();
                        assert_eq!(design.warnings, warnings.len(), "{change:?}");
                        let stability = design.polynomial.stability(20.0).map_err(|e| e.to_string())?;
                        Ok((stability, warnings.iter().map(ToString::to_string).collect()))
                    });
                    assert_eq!(outcome(found), outcome(expected), "{change:?}, {strictness:?}");
                }
            }
        }
    }
}
