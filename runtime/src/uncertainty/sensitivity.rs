//! Exact parameter derivatives of the weave and capsize speeds, by the implicit-function
//! theorem.
//!
//! A critical speed v*(p) is a root of an event function: the capsize speed of
//! F(v, p) = det K(v) = det(g K0 + v² K2 + Ks), the weave speed of the Hurwitz
//! determinant H(v, p) of det(M s² + C(v) s + K(v)) (as the resultant of its even and odd
//! parts, see [`crate::analysis::critical`]). Where the root is simple,
//! dv*/dp = −(∂F/∂p)/(∂F/∂v). Both partial derivatives are exact: the generated canonical
//! evaluator runs on dual numbers seeded in one parameter (its matrices' derivatives), and
//! the determinants after it run on the same dual numbers. A constant factor of F (det M in
//! the resultant, the Bézout normalisation) cancels in the ratio.

use generated::{Dual, Scalar};

use crate::CanonicalForm;
use crate::analysis::Stability;
use crate::analysis::linalg::{bezout_determinant, determinant};
use crate::control::polynomial::determinant as polynomial_determinant;
use crate::models::Model;

use super::UncertaintyError;

/// The derivatives of one critical speed.
#[derive(Debug, Clone, PartialEq)]
pub struct SpeedSensitivity {
    /// The critical speed (m/s).
    pub speed: f64,
    /// ∂speed/∂parameter for every parameter of the model, in the model's order (m/s per the
    /// parameter's unit).
    pub gradient: Vec<f64>,
}

/// The derivatives of the weave and capsize speeds with respect to every parameter.
#[derive(Debug, Clone, PartialEq)]
pub struct CriticalSpeedSensitivities {
    /// The model's parameters, the order of every gradient.
    pub parameters: Vec<&'static str>,
    /// Of the weave speed, when there is one.
    pub weave: Option<SpeedSensitivity>,
    /// Of the capsize speed, when the stable range ends at one.
    pub capsize: Option<SpeedSensitivity>,
}

/// Which condition a critical speed is a root of.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Condition {
    /// det K(v) = 0: a real eigenvalue at 0 (capsize).
    RealCrossing,
    /// The Hurwitz determinant is 0: a pair at ±iω (weave).
    OscillatoryCrossing,
}

/// The canonical matrices M, C0, C1, K0, K2, Ks (row-major, in that order) and g as dual
/// numbers: values with their derivatives along one direction in parameter space.
struct DualForm {
    dof: usize,
    blocks: Vec<Dual>,
    g: Dual,
}

impl DualForm {
    /// The value and the derivative of `condition`'s function at speed `v`.
    fn condition(&self, condition: Condition, v: Dual) -> Dual {
        let n = self.dof;
        let at = |block: usize, row: usize, column: usize| self.blocks[block * n * n + row * n + column];
        let stiffness = |r: usize, c: usize| at(3, r, c) * self.g + v * v * at(4, r, c) + at(5, r, c);
        match condition {
            Condition::RealCrossing => {
                let mut k: Vec<Dual> = (0..n * n).map(|index| stiffness(index / n, index % n)).collect();
                determinant(&mut k, n)
            }
            Condition::OscillatoryCrossing => {
                let all: Vec<usize> = (0..n).collect();
                let entry = |r: usize, c: usize| [stiffness(r, c), v * at(2, r, c) + at(1, r, c), at(0, r, c)];
                let c = polynomial_determinant(&all, &all, entry);
                // p(s) = E(s²) + s O(s²); O padded to the length of E, as the critical speeds
                // take them.
                let even: Vec<Dual> = c.iter().step_by(2).copied().collect();
                let mut odd: Vec<Dual> = c.iter().skip(1).step_by(2).copied().collect();
                odd.resize(even.len(), Dual::constant(0.0));
                let mut scratch = vec![Dual::constant(0.0); n * n];
                bezout_determinant(&even, &odd, &mut scratch)
            }
        }
    }
}

/// The derivatives of the critical speeds in `stability` (of `form`, the canonical form of
/// `model` at `parameters`, with any feedback closed) with respect to every parameter.
pub(crate) fn sensitivities(
    model: &Model,
    parameters: &[f64],
    form: &CanonicalForm,
    stability: &Stability,
) -> Result<CriticalSpeedSensitivities, UncertaintyError> {
    let n = form.dof();
    // The values are the design's own matrices (feedback gains included: they are constants,
    // so the derivatives are the open loop's).
    let values: Vec<f64> = [&form.m, &form.c0, &form.c1, &form.k0, &form.k2, &form.ks]
        .iter()
        .flat_map(|matrix| (0..n * n).map(move |k| matrix[(k / n, k % n)]))
        .collect();
    let constant =
        DualForm { dof: n, blocks: values.iter().map(|&x| Dual::constant(x)).collect(), g: Dual::constant(form.g) };
    let roots: Vec<(Condition, f64)> = [
        stability.weave_speed.map(|v| (Condition::OscillatoryCrossing, v)),
        stability.capsize_speed.map(|v| (Condition::RealCrossing, v)),
    ]
    .into_iter()
    .flatten()
    .collect();
    let by_speed: Vec<f64> =
        roots.iter().map(|&(condition, v)| constant.condition(condition, Dual::new(v, 1.0)).derivative).collect();
    for (&(condition, v), &slope) in roots.iter().zip(&by_speed) {
        if !(slope.is_finite() && slope != 0.0) {
            return Err(UncertaintyError::NotSimpleRoot { speed: speed_name(condition), value: v });
        }
    }

    let gravity = model.parameters.iter().position(|p| p.name == model.gravity);
    let mut seeded: Vec<Dual> = parameters.iter().map(|&x| Dual::constant(x)).collect();
    let mut derivatives = vec![Dual::default(); 6 * n * n];
    let mut gradients = vec![Vec::with_capacity(parameters.len()); roots.len()];
    let mut along = DualForm { dof: n, blocks: constant.blocks.clone(), g: constant.g };
    for j in 0..parameters.len() {
        seeded[j].derivative = 1.0;
        (model.canonical_dual_into)(&seeded, &mut derivatives);
        seeded[j].derivative = 0.0;
        for (entry, computed) in along.blocks.iter_mut().zip(&derivatives) {
            entry.derivative = computed.derivative;
        }
        along.g.derivative = if Some(j) == gravity { 1.0 } else { 0.0 };
        for ((gradient, &(condition, v)), &slope) in gradients.iter_mut().zip(&roots).zip(&by_speed) {
            let derivative = -along.condition(condition, Dual::constant(v)).derivative / slope;
            // A pivot of value 0 before the last (a condition singular twice over) gives no
            // derivative: say so rather than return NaN.
            if !derivative.is_finite() {
                return Err(UncertaintyError::NotSimpleRoot { speed: speed_name(condition), value: v });
            }
            gradient.push(derivative);
        }
    }
    let mut result = CriticalSpeedSensitivities {
        parameters: model.parameters.iter().map(|p| p.name).collect(),
        weave: None,
        capsize: None,
    };
    for (&(condition, speed), gradient) in roots.iter().zip(gradients) {
        let slot = match condition {
            Condition::OscillatoryCrossing => &mut result.weave,
            Condition::RealCrossing => &mut result.capsize,
        };
        *slot = Some(SpeedSensitivity { speed, gradient });
    }
    Ok(result)
}

fn speed_name(condition: Condition) -> &'static str {
    match condition {
        Condition::RealCrossing => "capsize speed",
        Condition::OscillatoryCrossing => "weave speed",
    }
}

#[cfg(test)]
mod tests {
    use crate::analysis::{DEFAULT_MAX_SPEED, stability};
    use crate::models::{self, Model};
    use crate::params::library;
    use crate::{Design, ParameterSet};

    /// The rider's upper body split off the benchmark's rear frame, on a hip spring and damper.
    fn rider_lean_set() -> ParameterSet {
        let mut set = library::benchmark();
        for (name, value) in [
            ("mB", 55.0),
            ("zB", -0.7363636363636363),
            ("IBxx", 3.8272727272727274),
            ("IByy", 5.627272727272727),
            ("IBzz", 2.4),
            ("IBxz", 2.3),
            ("mU", 30.0),
            ("xU", 0.3),
            ("zU", -1.2),
            ("IUxx", 1.2),
            ("IUyy", 1.2),
            ("IUzz", 0.4),
            ("IUxz", 0.1),
            ("zP", -0.9),
            ("kP", 1000.0),
            ("cP", 50.0),
        ] {
            set.set(name, value);
        }
        set
    }

    /// The weave and capsize speeds of `set`, straight from the canonical form (no validation:
    /// a perturbed zero may be out of bounds).
    fn speeds(model: &Model, set: &ParameterSet) -> (f64, f64) {
        let result = stability(&models::canonical_form(model, set).unwrap(), DEFAULT_MAX_SPEED).unwrap();
        (result.weave_speed.unwrap(), result.capsize_speed.unwrap())
    }

    /// Every parameter's exact derivative against central differences of the critical speeds.
    fn check_against_central_differences(model: &'static Model, set: ParameterSet) {
        let design = Design::new(model, set.clone()).unwrap();
        let exact = design.critical_speed_sensitivities(DEFAULT_MAX_SPEED).unwrap();
        let (weave, capsize) = (exact.weave.unwrap(), exact.capsize.unwrap());
        assert_eq!((weave.speed, capsize.speed), speeds(model, &set));
        let mut largest_error: f64 = 0.0;
        for (index, name) in exact.parameters.iter().enumerate() {
            let value = set.get(name).unwrap();
            let step = 1e-5 * value.abs().max(1e-2);
            let at = |x: f64| {
                let mut perturbed = set.clone();
                perturbed.set(*name, x);
                speeds(model, &perturbed)
            };
            let ((weave_up, capsize_up), (weave_down, capsize_down)) = (at(value + step), at(value - step));
            for (what, derivative, difference) in [
                ("weave", weave.gradient[index], (weave_up - weave_down) / (2.0 * step)),
                ("capsize", capsize.gradient[index], (capsize_up - capsize_down) / (2.0 * step)),
            ] {
                // Relative to the derivative, or to the speed's scale for a derivative near 0.
                let scale = derivative.abs().max(1e-3);
                let error = (derivative - difference).abs() / scale;
                largest_error = largest_error.max(error);
                assert!(
                    error <= 1e-6,
                    "{} {what} ∂/∂{name}: exact {derivative:e}, central differences {difference:e}",
                    model.name
                );
            }
        }
        eprintln!("{}: largest relative difference {largest_error:.1e}", model.name);
    }

    #[test]
    fn every_library_bicycle_has_exact_derivatives_of_its_speeds() {
        // At a root the last pivot of the determinant is 0 or nearly: its derivative must
        // survive (Browser+Jason's capsize condition has an exactly zero one).
        let whipple = models::find("whipple").unwrap();
        for entry in library::entries().into_iter().filter(|entry| entry.valid.is_ok()) {
            let design = Design::new(whipple, library::bicycle(entry.name).unwrap()).unwrap();
            let sensitivities = design.critical_speed_sensitivities(DEFAULT_MAX_SPEED).unwrap();
            for speed in sensitivities.weave.iter().chain(&sensitivities.capsize) {
                assert!(speed.gradient.iter().all(|d| d.is_finite()), "{}", entry.name);
                assert!(speed.gradient.iter().any(|&d| d != 0.0), "{}", entry.name);
            }
        }
        check_against_central_differences(whipple, library::bicycle("Browser+Jason").unwrap());
    }

    #[test]
    fn benchmark_derivatives_match_central_differences() {
        check_against_central_differences(models::find("whipple").unwrap(), library::benchmark());
    }

    #[test]
    fn rider_lean_derivatives_match_central_differences() {
        check_against_central_differences(models::find("rider_lean").unwrap(), rider_lean_set());
    }

    #[test]
    fn feedback_moves_the_speeds_but_keeps_the_derivatives_exact() {
        use crate::control::{Feedback, Gain};
        let whipple = models::find("whipple").unwrap();
        let gain = Gain::parse(whipple, "steer_torque/steer=-0.5").unwrap();
        let feedback = Feedback::new(vec![gain]);
        let design = Design::new(whipple, library::benchmark()).unwrap().with_feedback(feedback.clone()).unwrap();
        let exact = design.critical_speed_sensitivities(DEFAULT_MAX_SPEED).unwrap();
        let closed = |set: &ParameterSet| {
            let form = feedback.close(&models::canonical_form(whipple, set).unwrap());
            let result = stability(&form, DEFAULT_MAX_SPEED).unwrap();
            (result.weave_speed.unwrap(), result.capsize_speed.unwrap())
        };
        let open = Design::new(whipple, library::benchmark()).unwrap().stability(DEFAULT_MAX_SPEED).unwrap();
        assert_ne!(exact.weave.as_ref().unwrap().speed, open.weave_speed.unwrap());
        let index = exact.parameters.iter().position(|&p| p == "c").unwrap();
        let mut up = library::benchmark();
        up.set("c", 0.08 + 1e-6);
        let mut down = library::benchmark();
        down.set("c", 0.08 - 1e-6);
        let (high, low) = (closed(&up), closed(&down));
        let weave = (high.0 - low.0) / 2e-6;
        let capsize = (high.1 - low.1) / 2e-6;
        assert!((exact.weave.unwrap().gradient[index] - weave).abs() <= 1e-6 * weave.abs());
        assert!((exact.capsize.unwrap().gradient[index] - capsize).abs() <= 1e-6 * capsize.abs());
    }
}
