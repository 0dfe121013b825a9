//! Explicit adaptive integration of `y' = f(t, y)`: Dormand–Prince 5(4) with dense output
//! and terminal event location.
//!
//! The method and its constants follow Hairer, Nørsett & Wanner, *Solving Ordinary
//! Differential Equations I* (2nd ed.), II.4–II.6, and their code DOPRI5: the fifth-order
//! solution is propagated and the embedded fourth-order one only estimates the error; the
//! last stage of a step is the derivative at its end and is reused as the first stage of
//! the next (FSAL), so a step costs six evaluations. Output times are served by the
//! fourth-order continuous extension instead of by shortening steps, so a fine output grid
//! costs no extra evaluations and does not limit the step size.

use std::fmt;

use serde::Serialize;

/// Error tolerances: a component's local error must stay below absolute + relative·|y|.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Tolerances {
    /// The error allowed per unit of |y| (dimensionless).
    pub relative: f64,
    /// The error allowed at y = 0 (in the unit of each component of y).
    pub absolute: f64,
}

/// How accurately, and with how much work at most, to integrate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Control {
    /// The error tolerances of each step.
    pub tolerances: Tolerances,
    /// Most evaluations of the right-hand side: more end the integration with
    /// [`IntegrationError::TooMuchWork`], so that its run time stays bounded.
    pub max_evaluations: usize,
}

/// Work done by one integration.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct Statistics {
    /// Steps whose error estimate met the tolerances.
    pub accepted_steps: usize,
    /// Steps attempted and retried with a smaller size because their error estimate did not.
    pub rejected_steps: usize,
    /// Calls of the right-hand side: one at t0 and one more to choose the first step, then six
    /// per attempted step.
    pub evaluations: usize,
}

/// Why an integration ended early.
#[derive(Debug, Clone, PartialEq)]
pub enum IntegrationError<E> {
    /// The right-hand side failed (its own error), at time t.
    System {
        /// The time of the failing evaluation (s).
        t: f64,
        /// The right-hand side's error.
        error: E,
    },
    /// The right-hand side, the solution (at any stage of a step, even one that would have
    /// been rejected) or the event function became non-finite at time t.
    NonFinite {
        /// The time at which a value became non-finite (s).
        t: f64,
    },
    /// The step size fell below the resolution of t (stiff or singular problem).
    StepTooSmall {
        /// The time reached (s).
        t: f64,
        /// The step size that fell below the resolution of `t` (s).
        step: f64,
    },
    /// The right-hand side was evaluated [`Control::max_evaluations`] times before the last
    /// output time.
    TooMuchWork {
        /// The time reached (s).
        t: f64,
        /// The evaluations done, the cap.
        evaluations: usize,
    },
    /// Invalid arguments (non-finite or non-positive tolerances, output times not increasing
    /// or before t0, y0 non-finite, ...), with a message saying what is expected.
    Invalid(String),
}

impl<E: fmt::Display> fmt::Display for IntegrationError<E> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            IntegrationError::System { t, error } => write!(f, "the right-hand side failed at t = {t}: {error}"),
            IntegrationError::NonFinite { t } => {
                write!(f, "the solution or its derivative became infinite or NaN at t = {t}")
            }
            IntegrationError::StepTooSmall { t, step } => write!(
                f,
                "the step size {step:e} fell below the resolution of t = {t}: the problem is stiff or singular there"
            ),
            IntegrationError::TooMuchWork { t, evaluations } => write!(
                f,
                "stopped at t = {t} after {evaluations} evaluations of the equations, the cap: the motion is too fast \
                 or too stiff to integrate for this long"
            ),
            IntegrationError::Invalid(message) => write!(f, "invalid integration arguments: {message}"),
        }
    }
}

impl<E: std::error::Error + 'static> std::error::Error for IntegrationError<E> {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            IntegrationError::System { error, .. } => Some(error),
            _ => None,
        }
    }
}

/// How the integration ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Outcome {
    /// Every output time was reached.
    Completed,
    /// The event function changed sign at time `t` (located on the dense output to ~1e-12
    /// relative in t, on the side where the sign has already changed); integration stopped there.
    Event {
        /// The time of the event (s).
        t: f64,
    },
}

/// How an integration ended and what it cost.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Solution {
    /// Whether every output time was reached or an event stopped the integration.
    pub outcome: Outcome,
    /// The steps and evaluations the integration took.
    pub statistics: Statistics,
}

/// The right-hand side f(t, y), writing y' into its third argument.
pub type RightHandSide<'f, E> = dyn FnMut(f64, &[f64], &mut [f64]) -> Result<(), E> + 'f;

/// A function of (t, y) whose change of sign ends the integration.
pub type EventFunction<'g> = dyn FnMut(f64, &[f64]) -> f64 + 'g;

/// Integrates y' = f(t, y) from (t0, y0) within `control`, calling `output(t, y)` at each of `output_times`
/// (ascending, ≥ t0; an output time equal to t0 gets y0) with the dense-output state, and —
/// if `event` is Some — stopping at the first sign change of event(t, y) from its value at t0
/// (from the first non-zero value if it is zero at t0). The sign is checked after every
/// accepted step on the step's endpoints, so two sign changes within one step go unseen;
/// the change is then located by the Illinois method on the interpolant.
/// At an event the `output` callback is called once more with the event time and state, after
/// all the output times before it. Integration ends at the last output time: the last step is
/// shortened to end on it, so nothing after it is evaluated and no event after it is reported.
pub fn integrate<E>(
    f: &mut RightHandSide<'_, E>,
    t0: f64,
    y0: &[f64],
    output_times: &[f64],
    control: Control,
    event: Option<&mut EventFunction<'_>>,
    output: &mut dyn FnMut(f64, &[f64]),
) -> Result<Solution, IntegrationError<E>> {
    validate(t0, y0, output_times, control.tolerances).map_err(IntegrationError::Invalid)?;
    let t_end = output_times[output_times.len() - 1];
    let mut next_output = 0;
    if output_times[0] == t0 {
        output(t0, y0);
        next_output = 1;
    }
    if t_end == t0 {
        return Ok(Solution { outcome: Outcome::Completed, statistics: Statistics::default() });
    }

    let mut watch = event.map(|function| EventWatch::new(function, t0, y0)).transpose()?;
    let mut stepper = Stepper::new(f, t0, y0, t_end, control)?;
    let mut interpolated = vec![0.0; y0.len()];
    loop {
        stepper.step()?;
        if let Some(watch) = &mut watch
            && let Some(t_event) = watch.crossing(&stepper, &mut interpolated)?
        {
            for &t in output_times[next_output..].iter().take_while(|&&t| t < t_event) {
                output(t, stepper.state_at(t, &mut interpolated));
            }
            output(t_event, stepper.state_at(t_event, &mut interpolated));
            return Ok(Solution { outcome: Outcome::Event { t: t_event }, statistics: stepper.statistics });
        }
        while let Some(&t) = output_times.get(next_output)
            && t <= stepper.t_new
        {
            output(t, stepper.state_at(t, &mut interpolated));
            next_output += 1;
        }
        if stepper.t_new == t_end {
            return Ok(Solution { outcome: Outcome::Completed, statistics: stepper.statistics });
        }
        stepper.advance();
    }
}

/// Says what is wrong with the arguments, so that the step loop can rely on finite data and
/// positive error scales.
fn validate(t0: f64, y0: &[f64], output_times: &[f64], tolerances: Tolerances) -> Result<(), String> {
    let Tolerances { relative, absolute } = tolerances;
    if !(relative.is_finite() && relative > 0.0 && absolute.is_finite() && absolute > 0.0) {
        return Err(format!(
            "the tolerances must be finite and positive, got relative = {relative}, absolute = {absolute}"
        ));
    }
    if !t0.is_finite() {
        return Err(format!("t0 must be finite, got {t0}"));
    }
    if let Some(index) = y0.iter().position(|value| !value.is_finite()) {
        return Err(format!("y0 must be finite, component {index} is {}", y0[index]));
    }
    let Some(&first) = output_times.first() else {
        return Err("at least one output time is needed: the last one is where integration ends".into());
    };
    if let Some(index) = output_times.iter().position(|t| !t.is_finite()) {
        return Err(format!("output times must be finite, output time {index} is {}", output_times[index]));
    }
    if first < t0 {
        return Err(format!("output times must not precede t0 = {t0}, the first is {first}"));
    }
    if let Some(index) = output_times.windows(2).position(|pair| pair[1] <= pair[0]) {
        return Err(format!(
            "output times must be strictly increasing, output time {} is {} after {}",
            index + 1,
            output_times[index + 1],
            output_times[index]
        ));
    }
    Ok(())
}

/// Stages of the method; the last is evaluated at the new solution and reused (FSAL).
const STAGES: usize = 7;

/// Nodes c₂…c₇: stage s is evaluated at t + c_s·h.
const NODES: [f64; STAGES - 1] = [1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];

/// Coupling coefficients a_sj of stages 2…7; the last row is the fifth-order weights, so the
/// last stage is the derivative at the new solution.
const COUPLING: [[f64; STAGES - 1]; STAGES - 1] = [
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0, 0.0, 0.0],
    [9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0, 0.0],
    [35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0],
];

/// Fifth- minus fourth-order weights: h·Σ e_s k_s estimates the local error of the
/// fourth-order solution, which bounds that of the propagated fifth-order one.
const ERROR_WEIGHTS: [f64; STAGES] =
    [71.0 / 57600.0, 0.0, -71.0 / 16695.0, 71.0 / 1920.0, -17253.0 / 339200.0, 22.0 / 525.0, -1.0 / 40.0];

/// Weights of the highest term of Hairer's fourth-order continuous extension (d_s of DOPRI5).
const DENSE_WEIGHTS: [f64; STAGES] = [
    -12715105075.0 / 11282082432.0,
    0.0,
    87487479700.0 / 32700410799.0,
    -10690763975.0 / 1880347072.0,
    701980252875.0 / 199316789632.0,
    -1453857185.0 / 822651844.0,
    69997945.0 / 29380423.0,
];

/// Step-size controller of DOPRI5: the proposed step is h·SAFETY·err^(−α)·err_prev^β,
/// within [MIN_STEP_FACTOR, MAX_STEP_FACTOR]·h. The β term (Gustafsson's PI control)
/// damps the oscillation of step sizes where stability rather than accuracy limits them.
const SAFETY: f64 = 0.9;
const MIN_STEP_FACTOR: f64 = 0.2;
const MAX_STEP_FACTOR: f64 = 10.0;
const STABILIZATION_EXPONENT: f64 = 0.04;
const ERROR_EXPONENT: f64 = 0.2 - 0.75 * STABILIZATION_EXPONENT;
/// Floor of the previous error in the PI term (DOPRI5's value): after a nearly exact step the
/// term would otherwise vanish and shrink the next step for no reason.
const MIN_PREVIOUS_ERROR: f64 = 1e-4;

/// A step no larger than this many ulps of |t| cannot move t reliably (DOPRI5's test).
const STEP_RESOLUTION: f64 = 10.0 * f64::EPSILON;

/// Relative width in t to which an event's sign change is bracketed.
const EVENT_TIME_TOLERANCE: f64 = 1e-12;
/// Bound on the root finder's work; the Illinois method needs far fewer iterations to reach
/// [`EVENT_TIME_TOLERANCE`] from a bracket of one step.
const MAX_EVENT_ITERATIONS: usize = 100;

/// The integration state and the buffers of a step, allocated once per integration.
///
/// Between [`Stepper::step`] and [`Stepper::advance`], `t`/`y` is the start of the last
/// accepted step, `t_new`/`y_new` its end, and `interpolant` its continuous extension.
struct Stepper<'f, E> {
    rhs: &'f mut RightHandSide<'f, E>,
    tolerances: Tolerances,
    max_evaluations: usize,
    t_end: f64,
    max_step: f64,
    t: f64,
    y: Vec<f64>,
    /// Size to try for the next step.
    proposed_step: f64,
    /// Size of the last accepted step.
    accepted_step: f64,
    /// Stage derivatives k₁…k₇ of the last attempted step; k₁ = f(t, y).
    stages: [Vec<f64>; STAGES],
    stage_state: Vec<f64>,
    t_new: f64,
    y_new: Vec<f64>,
    /// y(t + θh) = y + θ(r₁ + (1−θ)(r₂ + θ(r₃ + (1−θ)r₄))) with these r₁…r₄.
    interpolant: [Vec<f64>; 4],
    previous_error: f64,
    /// The step after a rejection may not grow, or it would likely be rejected again.
    after_rejection: bool,
    statistics: Statistics,
}

impl<'f, E> Stepper<'f, E> {
    fn new(
        rhs: &'f mut RightHandSide<'f, E>,
        t0: f64,
        y0: &[f64],
        t_end: f64,
        control: Control,
    ) -> Result<Self, IntegrationError<E>> {
        let n = y0.len();
        let mut stepper = Stepper {
            rhs,
            tolerances: control.tolerances,
            max_evaluations: control.max_evaluations,
            t_end,
            max_step: t_end - t0,
            t: t0,
            y: y0.to_vec(),
            proposed_step: 0.0,
            accepted_step: 0.0,
            stages: std::array::from_fn(|_| vec![0.0; n]),
            stage_state: vec![0.0; n],
            t_new: t0,
            y_new: vec![0.0; n],
            interpolant: std::array::from_fn(|_| vec![0.0; n]),
            previous_error: MIN_PREVIOUS_ERROR,
            after_rejection: false,
            statistics: Statistics::default(),
        };
        evaluate(
            stepper.rhs,
            &mut stepper.statistics,
            stepper.max_evaluations,
            t0,
            &stepper.y,
            &mut stepper.stages[0],
        )?;
        stepper.proposed_step = stepper.initial_step()?;
        Ok(stepper)
    }

    /// Hairer's starting step (Solving ODEs I, II.4): a guess that moves y by 1 % of its size
    /// (in the error norm), refined so that h⁵ times the size of f or of f' (estimated by an
    /// Euler step of the guess) is 1 % of the tolerance.
    fn initial_step(&mut self) -> Result<f64, IntegrationError<E>> {
        let Tolerances { relative, absolute } = self.tolerances;
        let y = &self.y;
        let scale = |i: usize| absolute + relative * y[i].abs();
        let state_size = scaled_rms(y.len(), |i| y[i] / scale(i));
        let slope_size = scaled_rms(y.len(), |i| self.stages[0][i] / scale(i));
        let euler_step = if state_size < 1e-5 || slope_size < 1e-5 { 1e-6 } else { 0.01 * state_size / slope_size }
            .min(self.max_step);

        for ((state, &y), &slope) in self.stage_state.iter_mut().zip(y).zip(&self.stages[0]) {
            *state = y + euler_step * slope;
        }
        let (initial_slope, rest) = self.stages.split_at_mut(1);
        evaluate(
            self.rhs,
            &mut self.statistics,
            self.max_evaluations,
            self.t + euler_step,
            &self.stage_state,
            &mut rest[0],
        )?;
        let slope_change = scaled_rms(y.len(), |i| (rest[0][i] - initial_slope[0][i]) / scale(i)) / euler_step;

        let derivative_size = slope_size.max(slope_change);
        let from_derivatives = if derivative_size <= 1e-15 {
            (euler_step * 1e-3).max(1e-6)
        } else {
            // The embedded solution's local error is O(h⁵).
            (0.01 / derivative_size).powf(1.0 / 5.0)
        };
        Ok((100.0 * euler_step).min(from_derivatives).min(self.max_step))
    }

    /// Attempts steps until one is accepted, leaving its end in `t_new`/`y_new`, k₇ = f(t_new, y_new)
    /// and its interpolant ready.
    fn step(&mut self) -> Result<(), IntegrationError<E>> {
        loop {
            if self.proposed_step <= STEP_RESOLUTION * self.t.abs() {
                return Err(IntegrationError::StepTooSmall { t: self.t, step: self.proposed_step });
            }
            // Stretch a step that would end just short of t_end rather than leave a sliver.
            let reaches_end = self.t + 1.01 * self.proposed_step >= self.t_end;
            let h = if reaches_end { self.t_end - self.t } else { self.proposed_step };
            let error = self.attempt(h)?;
            let error_factor = SAFETY * error.powf(-ERROR_EXPONENT);
            if error <= 1.0 {
                let factor = (error_factor * self.previous_error.powf(STABILIZATION_EXPONENT))
                    .clamp(MIN_STEP_FACTOR, MAX_STEP_FACTOR);
                let mut next = (h * factor).min(self.max_step);
                if self.after_rejection {
                    next = next.min(h);
                }
                self.proposed_step = next;
                self.previous_error = error.max(MIN_PREVIOUS_ERROR);
                self.after_rejection = false;
                self.accepted_step = h;
                self.t_new = if reaches_end { self.t_end } else { self.t + h };
                self.statistics.accepted_steps += 1;
                self.prepare_interpolant();
                return Ok(());
            }
            self.proposed_step = h * error_factor.max(MIN_STEP_FACTOR);
            self.after_rejection = true;
            self.statistics.rejected_steps += 1;
        }
    }

    /// Computes stages 2…7 of a step of size h (stage 7 at the fifth-order solution `y_new`)
    /// and returns the RMS of the scaled error estimate: the step is acceptable when it is ≤ 1.
    fn attempt(&mut self, h: f64) -> Result<f64, IntegrationError<E>> {
        for (index, (node, coupling)) in NODES.iter().zip(&COUPLING).enumerate() {
            let stage = index + 1;
            let (known, unknown) = self.stages.split_at_mut(stage);
            let state = if stage == STAGES - 1 { &mut self.y_new } else { &mut self.stage_state };
            for (i, (value, &y)) in state.iter_mut().zip(&self.y).enumerate() {
                let slope: f64 = known.iter().zip(coupling).map(|(k, a)| a * k[i]).sum();
                *value = y + h * slope;
            }
            evaluate(self.rhs, &mut self.statistics, self.max_evaluations, self.t + node * h, state, &mut unknown[0])?;
        }
        let Tolerances { relative, absolute } = self.tolerances;
        Ok(scaled_rms(self.y.len(), |i| {
            let error: f64 = ERROR_WEIGHTS.iter().zip(&self.stages).map(|(e, k)| e * k[i]).sum();
            h * error / (absolute + relative * self.y[i].abs().max(self.y_new[i].abs()))
        }))
    }

    /// The continuous extension of the accepted step (Hairer's DOPRI5 `CONTD5`), which
    /// matches y, f at both ends and has O(h⁵) local error in between.
    fn prepare_interpolant(&mut self) {
        let h = self.accepted_step;
        let [change, start_bend, end_bend, correction] = &mut self.interpolant;
        for i in 0..self.y.len() {
            change[i] = self.y_new[i] - self.y[i];
            start_bend[i] = h * self.stages[0][i] - change[i];
            end_bend[i] = change[i] - h * self.stages[STAGES - 1][i] - start_bend[i];
            correction[i] = h * DENSE_WEIGHTS.iter().zip(&self.stages).map(|(d, k)| d * k[i]).sum::<f64>();
        }
    }

    /// The interpolated state at t in [self.t, self.t_new].
    fn interpolate(&self, t: f64, state: &mut [f64]) {
        let theta = (t - self.t) / self.accepted_step;
        let rest = 1.0 - theta;
        let [change, start_bend, end_bend, correction] = &self.interpolant;
        for (i, value) in state.iter_mut().enumerate() {
            *value =
                self.y[i] + theta * (change[i] + rest * (start_bend[i] + theta * (end_bend[i] + rest * correction[i])));
        }
    }

    /// The state at t in the last accepted step: exactly `y_new` at its end, else interpolated
    /// into `scratch`.
    fn state_at<'a>(&'a self, t: f64, scratch: &'a mut [f64]) -> &'a [f64] {
        if t == self.t_new {
            &self.y_new
        } else {
            self.interpolate(t, scratch);
            scratch
        }
    }

    /// Moves to the end of the accepted step; its last stage is the next step's first.
    fn advance(&mut self) {
        self.t = self.t_new;
        std::mem::swap(&mut self.y, &mut self.y_new);
        self.stages.swap(0, STAGES - 1);
    }
}

/// Calls the right-hand side, turning its failure, or a non-finite state or derivative, into
/// an error at t instead of letting NaN spread through the solution.
fn evaluate<E>(
    rhs: &mut RightHandSide<'_, E>,
    statistics: &mut Statistics,
    max_evaluations: usize,
    t: f64,
    y: &[f64],
    derivative: &mut [f64],
) -> Result<(), IntegrationError<E>> {
    if y.iter().any(|value| !value.is_finite()) {
        return Err(IntegrationError::NonFinite { t });
    }
    if statistics.evaluations >= max_evaluations {
        return Err(IntegrationError::TooMuchWork { t, evaluations: statistics.evaluations });
    }
    statistics.evaluations += 1;
    rhs(t, y, derivative).map_err(|error| IntegrationError::System { t, error })?;
    if derivative.iter().any(|value| !value.is_finite()) {
        return Err(IntegrationError::NonFinite { t });
    }
    Ok(())
}

/// √(mean of component(i)²) over n components (0 for none): the norm of the error control.
fn scaled_rms(n: usize, component: impl Fn(usize) -> f64) -> f64 {
    ((0..n).map(|i| component(i).powi(2)).sum::<f64>() / n.max(1) as f64).sqrt()
}

/// The sign of the event function across accepted steps.
struct EventWatch<'g> {
    function: &'g mut EventFunction<'g>,
    /// Sign at t0, or the first non-zero sign if the function was zero there (0 until then).
    initial_sign: f64,
    /// Value at the start of the current step.
    start_value: f64,
}

impl<'g> EventWatch<'g> {
    fn new<E>(function: &'g mut EventFunction<'g>, t0: f64, y0: &[f64]) -> Result<Self, IntegrationError<E>> {
        let start_value = finite_event_value(function(t0, y0), t0)?;
        Ok(EventWatch { function, initial_sign: sign(start_value), start_value })
    }

    /// The time at which the function first changes sign in the last accepted step, if it does
    /// so between the step's ends.
    fn crossing<E>(
        &mut self,
        stepper: &Stepper<'_, E>,
        scratch: &mut [f64],
    ) -> Result<Option<f64>, IntegrationError<E>> {
        let end_value = finite_event_value((self.function)(stepper.t_new, &stepper.y_new), stepper.t_new)?;
        if self.initial_sign == 0.0 {
            self.initial_sign = sign(end_value);
        } else if sign(end_value) != self.initial_sign {
            let function = &mut *self.function;
            let t = locate_sign_change((stepper.t, self.start_value), (stepper.t_new, end_value), |t| {
                stepper.interpolate(t, scratch);
                finite_event_value(function(t, scratch), t)
            })?;
            return Ok(Some(t));
        }
        self.start_value = end_value;
        Ok(None)
    }
}

fn finite_event_value<E>(value: f64, t: f64) -> Result<f64, IntegrationError<E>> {
    if value.is_finite() { Ok(value) } else { Err(IntegrationError::NonFinite { t }) }
}

/// −1, 0 or 1 (`f64::signum` gives 1 for +0).
fn sign(value: f64) -> f64 {
    if value == 0.0 { 0.0 } else { value.signum() }
}

#[derive(Clone, Copy, PartialEq)]
enum BracketEnd {
    Lower,
    Upper,
}

/// Narrows [t_lower, t_upper], where g is non-zero at the lower end and of the other sign or
/// zero at the upper one, by the Illinois method: regula falsi, which keeps the bracket, with
/// the value at an end kept twice in a row halved, which makes it converge superlinearly.
/// Returns the upper end: a time at which the sign has already changed.
fn locate_sign_change<X>(
    (mut t_lower, mut g_lower): (f64, f64),
    (mut t_upper, mut g_upper): (f64, f64),
    mut g: impl FnMut(f64) -> Result<f64, X>,
) -> Result<f64, X> {
    let mut last_moved = None;
    for _ in 0..MAX_EVENT_ITERATIONS {
        if g_upper == 0.0 || t_upper - t_lower <= EVENT_TIME_TOLERANCE * t_lower.abs().max(t_upper.abs()) {
            break;
        }
        let secant = t_upper - g_upper * (t_upper - t_lower) / (g_upper - g_lower);
        let t = if t_lower < secant && secant < t_upper { secant } else { 0.5 * (t_lower + t_upper) };
        if t <= t_lower || t >= t_upper {
            break; // The bracket is as narrow as f64 allows.
        }
        let value = g(t)?;
        if sign(value) == sign(g_lower) {
            if last_moved == Some(BracketEnd::Lower) {
                g_upper *= 0.5;
            }
            (t_lower, g_lower) = (t, value);
            last_moved = Some(BracketEnd::Lower);
        } else {
            if last_moved == Some(BracketEnd::Upper) {
                g_lower *= 0.5;
            }
            (t_upper, g_upper) = (t, value);
            last_moved = Some(BracketEnd::Upper);
        }
    }
    Ok(t_upper)
}

#[cfg(test)]
mod tests {
    use std::convert::Infallible;

    use super::*;

    /// The tolerances, with no cap on the work.
    fn tolerances(relative: f64, absolute: f64) -> Control {
        Control { tolerances: Tolerances { relative, absolute }, max_evaluations: usize::MAX }
    }

    /// `count` + 1 equally spaced times from `start` to `end`.
    fn grid(start: f64, end: f64, count: usize) -> Vec<f64> {
        (0..=count).map(|i| start + (end - start) * i as f64 / count as f64).collect()
    }

    /// Integrates an infallible system, with an event or without, returning every output.
    fn solve_with(
        mut rhs: impl FnMut(f64, &[f64], &mut [f64]),
        y0: &[f64],
        output_times: &[f64],
        tolerances: Control,
        event: Option<&mut EventFunction<'_>>,
    ) -> (Vec<(f64, Vec<f64>)>, Solution) {
        let mut outputs = Vec::new();
        let solution = integrate::<Infallible>(
            &mut |t, y, dy| {
                rhs(t, y, dy);
                Ok(())
            },
            0.0,
            y0,
            output_times,
            tolerances,
            event,
            &mut |t, y| outputs.push((t, y.to_vec())),
        )
        .unwrap_or_else(|error| panic!("integration failed: {error}"));
        (outputs, solution)
    }

    /// Integrates an infallible system without events.
    fn solve(
        rhs: impl FnMut(f64, &[f64], &mut [f64]),
        y0: &[f64],
        output_times: &[f64],
        tolerances: Control,
    ) -> (Vec<(f64, Vec<f64>)>, Solution) {
        solve_with(rhs, y0, output_times, tolerances, None)
    }

    fn decay(_: f64, y: &[f64], dy: &mut [f64]) {
        dy[0] = -y[0];
    }

    fn oscillator(_: f64, y: &[f64], dy: &mut [f64]) {
        dy[0] = y[1];
        dy[1] = -y[0];
    }

    /// y' = cos(t)·y, whose solution from y(0) = 1 is exp(sin t).
    fn modulated_growth(t: f64, y: &[f64], dy: &mut [f64]) {
        dy[0] = t.cos() * y[0];
    }

    /// Largest |y(t) − exp(−t)| over the outputs of y' = −y at t = 1…10.
    fn decay_error(tolerances: Control) -> f64 {
        let (outputs, _) = solve(decay, &[1.0], &grid(1.0, 10.0, 9), tolerances);
        assert_eq!(outputs.len(), 10, "one output per output time");
        outputs.iter().map(|(t, y)| (y[0] - (-t).exp()).abs()).fold(0.0, f64::max)
    }

    #[test]
    fn exponential_decay_is_within_the_tolerance_and_tracks_it() {
        let tight = tolerances(1e-10, 1e-12);
        let (outputs, _) = solve(decay, &[1.0], &grid(1.0, 10.0, 9), tight);
        for (t, y) in &outputs {
            let exact = (-t).exp();
            let bound = 10.0 * (tight.tolerances.absolute + tight.tolerances.relative * exact);
            let error = (y[0] - exact).abs();
            assert!(error <= bound, "y({t}) = {} is off by {error:e}, more than {bound:e}", y[0]);
        }

        // A local-error-per-step controller with h ∝ tol^(1/5) gives a global error ∝ tol^(4/5):
        // 1000× tighter tolerances should gain about 250×, certainly between 1000^0.6 and 1000^1.2.
        let loose_error = decay_error(tolerances(1e-6, 1e-8));
        let tight_error = decay_error(tolerances(1e-9, 1e-11));
        let gain = loose_error / tight_error;
        assert!(
            (63.0..4000.0).contains(&gain),
            "1000× tighter tolerances cut the error from {loose_error:e} to {tight_error:e}, {gain:.0}×"
        );
    }

    #[test]
    fn harmonic_oscillator_dense_output_follows_cos_and_sin_and_keeps_energy() {
        let times = grid(0.0, 20.0, 2000);
        let (outputs, solution) = solve(oscillator, &[1.0, 0.0], &times, tolerances(1e-12, 1e-12));
        assert_eq!(outputs.len(), times.len(), "an output at each of the {} times", times.len());
        let (_, final_only) = solve(oscillator, &[1.0, 0.0], &[20.0], tolerances(1e-12, 1e-12));
        assert_eq!(solution.statistics, final_only.statistics, "outputs must be interpolated, not stepped onto");
        let mut worst_error: f64 = 0.0;
        let mut worst_drift: f64 = 0.0;
        for ((t, y), &expected_t) in outputs.iter().zip(&times) {
            assert_eq!(*t, expected_t, "outputs in the order of the output times");
            worst_error = worst_error.max((y[0] - t.cos()).abs()).max((y[1] + t.sin()).abs());
            worst_drift = worst_drift.max((y[0].powi(2) + y[1].powi(2) - 1.0).abs());
        }
        assert!(worst_error < 1e-10, "the state differs from (cos t, −sin t) by up to {worst_error:e}");
        assert!(worst_drift < 1e-10, "the energy x² + v² drifts from 1 by up to {worst_drift:e}");
    }

    #[test]
    fn step_count_scales_as_the_fifth_root_of_the_tolerance() {
        let steps = |tolerance: f64| {
            let (_, solution) = solve(oscillator, &[1.0, 0.0], &[20.0], tolerances(tolerance, tolerance));
            solution.statistics.accepted_steps
        };
        let (loose, tight) = (steps(1e-6), steps(1e-11));
        // Fifth order: (1e5)^(1/5) = 10; a fourth-order method would need 18× more.
        let ratio = tight as f64 / loose as f64;
        assert!((7.0..14.0).contains(&ratio), "{loose} steps at 1e-6 but {tight} at 1e-11, {ratio:.1}×");
    }

    #[test]
    fn dense_output_between_steps_is_as_accurate_as_the_steps() {
        let tolerance = tolerances(1e-8, 1e-10);
        let times = grid(0.0, 10.0, 10_000);
        let (outputs, solution) = solve(modulated_growth, &[1.0], &times, tolerance);
        assert!(solution.statistics.accepted_steps < 500, "few steps for {} outputs", times.len());
        let (_, at_step_end) = solve(modulated_growth, &[1.0], &[10.0], tolerance);
        assert_eq!(solution.statistics, at_step_end.statistics, "the output grid must not change the steps");
        for (t, y) in &outputs {
            let exact = t.sin().exp();
            let bound = 10.0 * (tolerance.tolerances.absolute + tolerance.tolerances.relative * exact);
            let error = (y[0] - exact).abs();
            assert!(error <= bound, "dense y({t}) is off by {error:e}, more than {bound:e}");
        }
    }

    #[test]
    fn continuous_extension_has_fifth_order_local_error() {
        // One step of size h from the exact y(0) = 1 of y' = cos(t)·y: the interpolant's error
        // at mid-step is O(h⁵), so halving h divides it by about 32 (16 for a cubic Hermite).
        let midstep_error = |h: f64| {
            let mut rhs = |t: f64, y: &[f64], dy: &mut [f64]| {
                modulated_growth(t, y, dy);
                Ok::<(), Infallible>(())
            };
            let mut stepper = Stepper::new(&mut rhs, 0.0, &[1.0], h, tolerances(1.0, 1.0)).unwrap();
            stepper.step().unwrap();
            assert_eq!((stepper.t_new, stepper.statistics.rejected_steps), (h, 0), "one accepted step of {h}");
            let mut state = [0.0];
            stepper.interpolate(0.5 * h, &mut state);
            (state[0] - (0.5 * h).sin().exp()).abs()
        };
        let errors: Vec<f64> = [0.2, 0.1, 0.05].into_iter().map(midstep_error).collect();
        for pair in errors.windows(2) {
            let ratio = pair[0] / pair[1];
            assert!((24.0..45.0).contains(&ratio), "halving h cut the mid-step error {ratio:.1}× ({errors:?})");
        }
    }

    /// Integrates with an event, returning the solution and the outputs.
    fn solve_until_event(
        rhs: impl FnMut(f64, &[f64], &mut [f64]),
        y0: &[f64],
        output_times: &[f64],
        mut event: impl FnMut(f64, &[f64]) -> f64,
    ) -> (Vec<(f64, Vec<f64>)>, Solution) {
        solve_with(rhs, y0, output_times, tolerances(1e-10, 1e-12), Some(&mut event))
    }

    #[test]
    fn event_on_a_ramp_stops_at_its_crossing_after_the_earlier_outputs() {
        let ramp = |_: f64, _: &[f64], dy: &mut [f64]| dy[0] = 1.0;
        let (outputs, solution) = solve_until_event(ramp, &[0.0], &[0.0, 0.25, 0.75, 1.0], |_, y| y[0] - 0.5);
        let Outcome::Event { t } = solution.outcome else { panic!("no event: {solution:?}") };
        assert!((t - 0.5).abs() <= 1e-12, "event at {t}, not 0.5");
        let times: Vec<f64> = outputs.iter().map(|(t, _)| *t).collect();
        assert_eq!(times, [0.0, 0.25, t], "outputs before the event, then the event");
        let (_, event_state) = &outputs[2];
        assert!((event_state[0] - 0.5).abs() <= 1e-12, "event state {event_state:?}");
    }

    #[test]
    fn ballistic_fall_hits_the_ground_at_the_analytic_time() {
        let fall = |_: f64, y: &[f64], dy: &mut [f64]| {
            dy[0] = y[1];
            dy[1] = -9.81;
        };
        let (outputs, solution) = solve_until_event(fall, &[1.0, 0.0], &[2.0], |_, y| y[0]);
        let exact = (2.0 / 9.81_f64).sqrt();
        let Outcome::Event { t } = solution.outcome else { panic!("no event: {solution:?}") };
        assert!((t - exact).abs() <= 1e-10, "ground hit at {t}, not {exact}");
        assert_eq!(outputs.len(), 1, "only the event state is output: {outputs:?}");
        assert!(outputs[0].1[0].abs() <= 1e-10, "height at the event {:?}", outputs[0].1);
    }

    #[test]
    fn event_after_the_last_output_time_is_not_reported() {
        let ramp = |_: f64, _: &[f64], dy: &mut [f64]| dy[0] = 1.0;
        let (outputs, solution) = solve_until_event(ramp, &[0.0], &[1.0], |_, y| y[0] - 1.5);
        assert_eq!(solution.outcome, Outcome::Completed);
        assert_eq!(outputs.len(), 1, "only the last output time is output: {outputs:?}");
        let (t, y) = &outputs[0];
        assert!(*t == 1.0 && (y[0] - 1.0).abs() <= 1e-14, "the state at the last output time is y({t}) = {y:?}");
    }

    #[test]
    fn failing_right_hand_side_is_reported_with_its_time() {
        let result = integrate(
            &mut |t, y, dy| {
                if t > 0.5 {
                    return Err("beyond the table");
                }
                decay(t, y, dy);
                Ok(())
            },
            0.0,
            &[1.0],
            &[1.0],
            tolerances(1e-8, 1e-10),
            None,
            &mut |_, _| {},
        );
        let Err(IntegrationError::System { t, error }) = result else { panic!("not a System error: {result:?}") };
        assert!(t > 0.5 && t <= 1.0, "failure reported at t = {t}");
        assert_eq!(error, "beyond the table");
    }

    #[test]
    fn nan_derivative_is_reported_as_non_finite() {
        let result = integrate::<Infallible>(
            &mut |t, y, dy| {
                dy[0] = if t > 0.3 { f64::NAN } else { -y[0] };
                Ok(())
            },
            0.0,
            &[1.0],
            &[1.0],
            tolerances(1e-8, 1e-10),
            None,
            &mut |_, _| {},
        );
        let Err(IntegrationError::NonFinite { t }) = result else { panic!("not NonFinite: {result:?}") };
        assert!(t > 0.3 && t <= 1.0, "NaN reported at t = {t}");
    }

    #[test]
    fn the_work_cap_ends_the_integration_where_it_is_reached() {
        let capped = Control { max_evaluations: 100, ..tolerances(1e-12, 1e-12) };
        let result = integrate::<Infallible>(
            &mut |_, y, dy| {
                oscillator(0.0, y, dy);
                Ok(())
            },
            0.0,
            &[1.0, 0.0],
            &[1000.0],
            capped,
            None,
            &mut |_, _| {},
        );
        let Err(IntegrationError::TooMuchWork { t, evaluations: 100 }) = result else { panic!("{result:?}") };
        assert!(t > 0.0 && t < 1000.0, "{t}");
    }

    #[test]
    fn invalid_arguments_are_refused_with_what_is_expected() {
        let attempt = |y0: &[f64], output_times: &[f64], tolerances: Control| {
            let result = integrate::<Infallible>(
                &mut |_, _, _| panic!("the right-hand side must not be called"),
                0.0,
                y0,
                output_times,
                tolerances,
                None,
                &mut |_, _| panic!("nothing must be output"),
            );
            match result {
                Err(IntegrationError::Invalid(message)) => message,
                other => panic!("not Invalid: {other:?}"),
            }
        };
        let good = tolerances(1e-8, 1e-10);
        let cases = [
            (attempt(&[1.0], &[1.0, 0.5], good), "strictly increasing"),
            (attempt(&[1.0], &[0.5, 0.5], good), "strictly increasing"),
            (attempt(&[1.0], &[-1.0, 1.0], good), "must not precede t0"),
            (attempt(&[1.0], &[], good), "at least one output time"),
            (attempt(&[1.0], &[f64::NAN], good), "output times must be finite"),
            (attempt(&[f64::INFINITY], &[1.0], good), "y0 must be finite"),
            (attempt(&[1.0], &[1.0], tolerances(0.0, 1e-10)), "finite and positive"),
            (attempt(&[1.0], &[1.0], tolerances(1e-8, -1.0)), "finite and positive"),
            (attempt(&[1.0], &[1.0], tolerances(f64::NAN, 1e-10)), "finite and positive"),
        ];
        for (message, expected) in cases {
            assert!(message.contains(expected), "message {message:?} does not say {expected:?}");
        }
    }

    #[test]
    fn blow_up_ends_with_an_error_near_the_singularity() {
        // y' = y², y(0) = 1 has the solution 1/(1 − t), infinite at t = 1.
        let result = integrate::<Infallible>(
            &mut |_, y, dy| {
                dy[0] = y[0] * y[0];
                Ok(())
            },
            0.0,
            &[1.0],
            &[2.0],
            tolerances(1e-8, 1e-10),
            None,
            &mut |_, _| {},
        );
        match result {
            Err(IntegrationError::StepTooSmall { t, .. } | IntegrationError::NonFinite { t }) => {
                assert!((t - 1.0).abs() < 1e-6, "stopped at t = {t}, not near the singularity at 1")
            }
            other => panic!("not StepTooSmall or NonFinite: {other:?}"),
        }
    }

    #[test]
    fn fsal_costs_six_evaluations_per_attempted_step() {
        // A pulse in the forcing makes the controller reject steps that run into it.
        let mut calls = 0;
        let (_, solution) = solve(
            |t, y, dy| {
                calls += 1;
                dy[0] = -y[0] + 100.0 * (-((t - 5.0) / 0.05).powi(2)).exp();
            },
            &[1.0],
            &[10.0],
            tolerances(1e-8, 1e-10),
        );
        let Statistics { accepted_steps, rejected_steps, evaluations } = solution.statistics;
        assert!(rejected_steps > 0, "the test needs rejected steps: {:?}", solution.statistics);
        assert_eq!(evaluations, calls, "evaluations must count the calls");
        assert_eq!(
            evaluations,
            6 * (accepted_steps + rejected_steps) + 2,
            "six evaluations per attempt plus two for the starting step: {:?}",
            solution.statistics
        );
    }
}
