//! Simulations: a start given by names, constant and pulsed torques, integration with fall
//! detection, and the sampled time series with a summary.

use std::fmt;

use serde::Serialize;

use super::equations::{Equations, EquationsError};
use super::integrator::{Control, IntegrationError, Outcome, Statistics, Tolerances, integrate};
use crate::analysis::MAX_SPEED;
use crate::control::Feedback;

/// The lean beyond which the bicycle counts as fallen, by default (rad).
pub const DEFAULT_FALL_LEAN: f64 = std::f64::consts::FRAC_PI_3;

/// The steer beyond which the front wheel is turned across the bicycle, which then
/// jack-knifes and falls, by default (rad). The equations themselves turn singular at a
/// right angle of steer as the bicycle stops.
pub const DEFAULT_STEER_LIMIT: f64 = 1.4;

/// Tolerances that keep the energy of a 10 s free motion to 1e-9 of its kinetic energy.
pub const DEFAULT_TOLERANCES: Tolerances = Tolerances { relative: 1e-10, absolute: 1e-12 };

/// Bad arguments and failures, each saying what is expected or what happened.
#[derive(Debug, Clone, PartialEq)]
pub enum SimulationError {
    /// An argument out of its domain: which one, and what it must be.
    Argument {
        /// The argument, e.g. `step`, `pulse` or a coordinate's name.
        name: String,
        /// What it must be, or why it is refused.
        message: String,
    },
    /// The equations of motion cannot be set up or evaluated at the start.
    Equations(EquationsError),
    /// The integration ended early.
    Integration(IntegrationError<EquationsError>),
}

impl fmt::Display for SimulationError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SimulationError::Argument { name, message } => write!(f, "{name}: {message}"),
            SimulationError::Equations(e) => write!(f, "{e}"),
            SimulationError::Integration(e) => write!(f, "integration failed: {e}"),
        }
    }
}

impl std::error::Error for SimulationError {}

impl From<EquationsError> for SimulationError {
    fn from(e: EquationsError) -> Self {
        SimulationError::Equations(e)
    }
}

fn argument(name: &str, message: impl Into<String>) -> SimulationError {
    SimulationError::Argument { name: name.to_string(), message: message.into() }
}

/// `value` when it is finite and zero or normal: a subnormal value has too few digits to
/// compute with.
fn finite(name: &str, value: f64) -> Result<f64, SimulationError> {
    if value.is_finite() && !value.is_subnormal() {
        Ok(value)
    } else {
        Err(argument(
            name,
            format!("must be a finite number, 0 or at least {:e} in magnitude, got {value:e}", f64::MIN_POSITIVE),
        ))
    }
}

/// A starting motion: steady straight running at `speed` (m/s), with the named coordinates
/// (rad) and independent speeds (rad/s) set to the values given (the last value of a name
/// given twice). The dependent coordinates follow from the contact constraints.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Start {
    /// Forward speed of the steady straight running (m/s).
    pub speed: f64,
    /// Coordinates to set, by name (rad); dependent coordinates cannot be set.
    pub coordinates: Vec<(String, f64)>,
    /// Independent speeds to set, by name (rad/s), replacing their steady values.
    pub speeds: Vec<(String, f64)>,
}

/// A configuration and motion: coordinates q (every coordinate) and independent speeds u_i.
#[derive(Debug, Clone, PartialEq)]
pub struct State {
    /// Every coordinate, in the model's order (rad).
    pub coordinates: Vec<f64>,
    /// The independent speeds, in the model's order (rad/s).
    pub speeds: Vec<f64>,
}

impl Start {
    /// The state this start describes.
    pub fn state(&self, equations: &mut Equations) -> Result<State, SimulationError> {
        let speed = finite("speed", self.speed)?;
        if speed.abs() > MAX_SPEED {
            return Err(argument("speed", format!("must be at most {MAX_SPEED} m/s in magnitude, got {speed:e}")));
        }
        let n = &equations.model.nonlinear;
        let mut q = vec![0.0; n.coordinates.len()];
        for (name, value) in &self.coordinates {
            let k = equations.coordinate_index(name).ok_or_else(|| {
                let known: Vec<&str> = n.coordinates.iter().map(|c| c.name).collect();
                argument(
                    name,
                    format!("not a coordinate of `{}` (its coordinates: {})", equations.model.name, known.join(", ")),
                )
            })?;
            if n.coordinates[k].role == generated::Role::Dependent {
                return Err(argument(name, "is fixed by the contact constraints and cannot be set"));
            }
            let value = finite(name, *value)?;
            // Beyond a right angle a joint angle lays the bicycle on the ground (lean), turns
            // its front wheel back to front (steer) or folds the rider; the heading and the
            // wheels' rotations may be anything.
            if n.coordinates[k].role == generated::Role::Independent
                && !n.coordinates[k].wheel
                && value.abs() >= std::f64::consts::FRAC_PI_2
            {
                return Err(argument(
                    name,
                    format!("{value} rad is unreachable: beyond a right angle (|{name}| < π/2 rad expected)"),
                ));
            }
            q[k] = value;
        }
        equations.solve_contact(&mut q)?;
        let mut u = equations.steady_speeds(speed);
        for (name, value) in &self.speeds {
            let k = equations.independent_speed_index(name).ok_or_else(|| {
                let known = &n.speeds[..n.independent_speeds];
                argument(
                    name,
                    format!("not an independent speed of `{}` (they are: {})", equations.model.name, known.join(", ")),
                )
            })?;
            u[k] = finite(name, *value)?;
        }
        Ok(State { coordinates: q, speeds: u })
    }
}

/// Torques: constant ones on named inputs (N·m), an optional steer torque pulse and linear
/// state feedback.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Loads {
    /// Constant torques by input name (N·m); torques on the same input add up.
    pub constant: Vec<(String, f64)>,
    /// A torque pulse on top of the constant torques, if any.
    pub pulse: Option<Pulse>,
    /// Feedback `input = −K·state` on the nonlinear state, on top of the torques.
    pub feedback: Feedback,
}

/// A torque `amplitude` (N·m) on an input from `start` for `duration` (s).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Pulse {
    /// The name of the input the pulse acts on, e.g. the steer torque.
    pub input: String,
    /// The torque while the pulse is on (N·m).
    pub amplitude: f64,
    /// When the pulse begins (s, ≥ 0).
    pub start: f64,
    /// How long the pulse lasts (s, > 0); it is on over [start, start + duration).
    pub duration: f64,
}

/// Loads resolved to input indices.
struct InputSchedule {
    constant: Vec<f64>,
    pulse: Option<(usize, f64, f64, f64)>,
}

impl InputSchedule {
    fn new(loads: &Loads, equations: &Equations) -> Result<Self, SimulationError> {
        let n = &equations.model.nonlinear;
        let index = |name: &str| {
            equations.input_index(name).ok_or_else(|| {
                let known: Vec<&str> = n.inputs.iter().map(|i| i.name).collect();
                argument(name, format!("not an input of `{}` (its inputs: {})", equations.model.name, known.join(", ")))
            })
        };
        let mut constant = vec![0.0; n.inputs.len()];
        for (name, value) in &loads.constant {
            constant[index(name)?] += finite(name, *value)?;
        }
        let pulse = match &loads.pulse {
            None => None,
            Some(p) => {
                let amplitude = finite("pulse amplitude", p.amplitude)?;
                let start = finite("pulse start", p.start)?;
                let duration = finite("pulse duration", p.duration)?;
                if start < 0.0 || duration <= 0.0 {
                    return Err(argument("pulse", "start must be ≥ 0 s and duration > 0 s"));
                }
                Some((index(&p.input)?, amplitude, start, start + duration))
            }
        };
        Ok(Self { constant, pulse })
    }

    /// Inputs at time `t` (the pulse is on over [start, end)).
    fn at(&self, t: f64, inputs: &mut [f64]) {
        inputs.copy_from_slice(&self.constant);
        if let Some((k, amplitude, start, end)) = self.pulse
            && t >= start
            && t < end
        {
            inputs[k] += amplitude;
        }
    }

    /// Times where the inputs jump.
    fn switches(&self) -> Vec<f64> {
        self.pulse.map(|(_, _, start, end)| vec![start, end]).unwrap_or_default()
    }
}

/// The accelerations and dependent quantities at one state.
#[derive(Debug, Clone, PartialEq)]
pub struct Motion {
    /// The state of the start, with its dependent coordinates solved from the contact.
    pub state: State,
    /// Every speed, independent then dependent (rad/s).
    pub speeds: Vec<f64>,
    /// The rate of each speed in `speeds`, in the same order (rad/s²).
    pub accelerations: Vec<f64>,
    /// Rate of the forward speed (m/s²).
    pub speed_rate: f64,
    /// The root wheel's contact point velocity in ground axes (m/s).
    pub contact_velocity: [f64; 3],
    /// The kinetic energy (J).
    pub kinetic_energy: f64,
    /// Gravity's and the joint springs' potential energy (J).
    pub potential_energy: f64,
}

impl Motion {
    /// Every quantity of this state by name with its unit, in the order `bikedyn eom` shows
    /// them: the coordinates (wheel angles left out), every speed, the accelerations of the
    /// independent speeds' coordinates (`<coordinate>_acc`), the forward speed and its rate,
    /// the root contact's ground velocity, and the energies.
    pub fn quantities(&self, equations: &Equations) -> Vec<(String, f64, &'static str)> {
        let n = &equations.model.nonlinear;
        let mut rows: Vec<(String, f64, &'static str)> = Vec::new();
        for (c, &value) in n.coordinates.iter().zip(&self.state.coordinates) {
            if !c.wheel {
                rows.push((c.name.to_string(), value, "rad"));
            }
        }
        for (s, &value) in n.speeds.iter().zip(&self.speeds) {
            rows.push((s.to_string(), value, "rad/s"));
        }
        for (k, &value) in self.accelerations.iter().enumerate().take(n.independent_speeds) {
            if let Some(c) = n.coordinates.iter().find(|c| c.speed == k) {
                rows.push((format!("{}_acc", c.name), value, "rad/s²"));
            }
        }
        rows.push(("speed".into(), equations.forward_speed(&self.state.speeds), "m/s"));
        rows.push(("speed_rate".into(), self.speed_rate, "m/s²"));
        rows.push(("contact_x_rate".into(), self.contact_velocity[0], "m/s"));
        rows.push(("contact_y_rate".into(), self.contact_velocity[1], "m/s"));
        rows.push(("kinetic_energy".into(), self.kinetic_energy, "J"));
        rows.push(("potential_energy".into(), self.potential_energy, "J"));
        rows
    }
}

/// The equations of motion at a start with constant loads.
pub fn motion_at(equations: &mut Equations, start: &Start, loads: &Loads) -> Result<Motion, SimulationError> {
    let state = start.state(equations)?;
    let mut inputs = vec![0.0; equations.model.nonlinear.inputs.len()];
    InputSchedule::new(loads, equations)?.at(0.0, &mut inputs);
    let potential_energy = equations.potential_energy(&state.coordinates);
    let ni = equations.model.nonlinear.independent_speeds;
    loads.feedback.add_inputs(equations.model, &state.coordinates, &state.speeds, &mut inputs);
    let rates = equations.rates(&state.coordinates, &state.speeds, &inputs)?.clone();
    let speed_rate = equations.forward_speed(&rates.accelerations[..ni]);
    Ok(Motion {
        state,
        speeds: rates.speeds,
        accelerations: rates.accelerations,
        speed_rate,
        contact_velocity: rates.contact_velocity,
        kinetic_energy: rates.kinetic_energy,
        potential_energy,
    })
}

/// How long and how finely to simulate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// Simulated time (s).
    pub duration: f64,
    /// Output interval (s); the integrator chooses its own steps.
    pub step: f64,
    /// The integrator's error tolerances.
    pub tolerances: Tolerances,
    /// |lean| beyond which the bicycle has fallen (rad).
    pub fall_lean: f64,
    /// |steer| beyond which the front wheel is across the bicycle and it has fallen (rad).
    pub steer_limit: f64,
}

/// Most samples one simulation may return.
pub const MAX_SAMPLES: usize = 1_000_000;

/// The longest simulated time (s): an hour.
pub const MAX_DURATION: f64 = 3600.0;

/// Most evaluations of the equations in one simulation, about 0.7 s of work for the Whipple
/// model on an idle machine: what the step size control needs grows with the speed
/// and the stiffness of joint springs, so the cap bounds the run time whatever the options.
/// A 10 s run at 5 m/s takes about 5 700.
pub const MAX_EVALUATIONS: usize = 500_000;

/// The initial kinetic energy must be at least this fraction of the energy scale (kinetic
/// plus the magnitude of the potential) for the drift relative to it to mean more than the
/// round-off of the total energy.
const RELATIVE_DRIFT_FLOOR: f64 = 1e-6;

impl Settings {
    /// `duration` (s) sampled every `step` (s), with [`DEFAULT_TOLERANCES`],
    /// [`DEFAULT_FALL_LEAN`] and [`DEFAULT_STEER_LIMIT`].
    pub fn new(duration: f64, step: f64) -> Self {
        Self {
            duration,
            step,
            tolerances: DEFAULT_TOLERANCES,
            fall_lean: DEFAULT_FALL_LEAN,
            steer_limit: DEFAULT_STEER_LIMIT,
        }
    }

    /// Every setting in its domain, or the first that is not.
    pub fn validate(&self) -> Result<(), SimulationError> {
        let duration = finite("duration", self.duration)?;
        let step = finite("step", self.step)?;
        if duration < 0.0 {
            return Err(argument("duration", format!("must be ≥ 0 s, got {duration}")));
        }
        if duration > MAX_DURATION {
            return Err(argument("duration", format!("must be at most {MAX_DURATION} s, got {duration}")));
        }
        if step <= 0.0 {
            return Err(argument("step", format!("must be > 0 s, got {step}")));
        }
        let samples = duration / step;
        if samples >= MAX_SAMPLES as f64 {
            return Err(argument("step", format!("{samples:.3e} samples; at most {MAX_SAMPLES} (use a longer step)")));
        }
        for (name, limit) in [("fall lean", self.fall_lean), ("steer limit", self.steer_limit)] {
            let limit = finite(name, limit)?;
            if limit <= 0.0 || limit >= std::f64::consts::FRAC_PI_2 {
                return Err(argument(name, format!("must be in (0, π/2) rad, got {limit}")));
            }
        }
        let Tolerances { relative, absolute } = self.tolerances;
        for (name, tolerance) in [("relative tolerance", relative), ("absolute tolerance", absolute)] {
            if !(tolerance.is_finite() && tolerance > 0.0) {
                return Err(argument(name, format!("must be a number above 0, got {tolerance}")));
            }
        }
        if relative < 1e-14 {
            return Err(argument("relative tolerance", format!("{relative} is below what f64 can honour (≥ 1e-14)")));
        }
        Ok(())
    }

    /// 0, step, 2·step, … up to the duration, and the duration itself when it is off that grid.
    fn output_times(&self) -> Vec<f64> {
        let (duration, step) = (self.duration, self.step);
        // A grid point within rounding of the duration is the duration.
        let whole = (duration / step * (1.0 + 1e-12)).floor() as usize;
        let mut times: Vec<f64> = (0..=whole).map(|k| (k as f64 * step).min(duration)).collect();
        let last = *times.last().expect("t = 0");
        // t = 0 stays, however short the duration.
        if duration - last > 1e-12 * duration.max(step) || (last == 0.0 && duration > 0.0) {
            times.push(duration);
        } else if let Some(end) = times.last_mut() {
            *end = duration;
        }
        times
    }
}

/// Which limit a fall reached: the lean or the steer coordinate of the model's roles.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum FallCause {
    /// |lean| reached the fall lean.
    Lean,
    /// |steer| reached the steer limit.
    Steer,
}

/// One sampled quantity.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Column {
    /// The quantity's name, e.g. `t`, `x`, a coordinate's or a speed's name, `speed`, `energy`.
    pub name: String,
    /// Its unit: `s`, `m`, `rad`, `rad/s`, `m/s` or `J`.
    pub unit: &'static str,
    /// Its value at each sample time.
    pub values: Vec<f64>,
}

/// What happened over the whole simulation.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    /// Whether |lean| or |steer| reached its limit.
    pub fell_over: bool,
    /// What made it fall: the lean coordinate reaching the fall lean or the steer reaching
    /// the steer limit (the front wheel turned across the bicycle); `lean` or `steer` in JSON.
    pub fall_cause: Option<FallCause>,
    /// When |lean| or |steer| reached its limit (s).
    pub fall_time: Option<f64>,
    /// The |lean| limit of the fall (rad).
    pub fall_lean: f64,
    /// The |steer| limit of the fall (rad).
    pub steer_limit: f64,
    /// The last time simulated (s): the duration, or the fall's time.
    pub end_time: f64,
    /// Largest contact height over the samples (m).
    pub max_constraint_residual: f64,
    /// Largest |E(t) − E(0)| over the samples (J).
    pub energy_drift: f64,
    /// The same relative to the initial kinetic energy; none when that is below a millionth
    /// of the energy scale (the initial kinetic energy plus the magnitude of the potential),
    /// where the ratio would measure round-off, not conservation.
    pub relative_energy_drift: Option<f64>,
    /// Why there is no relative drift, when there is none.
    pub relative_energy_drift_unavailable: Option<String>,
    /// Whether any input acted. E is kinetic energy plus the potential of gravity and the
    /// joint springs, so the drift measures conservation only without inputs or joint dampers.
    pub inputs_applied: bool,
    /// The integrator's error tolerances.
    pub tolerances: Tolerances,
    /// The integrator's work over the whole simulation.
    #[serde(flatten)]
    pub statistics: Statistics,
}

/// The sampled time series of a simulation and its summary.
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    /// The sampled quantities, in order: time `t` (s); the root wheel's contact point `x`
    /// and `y` (m); every coordinate but the wheel rotations (rad); the independent speeds
    /// that are zero in steady running (rad/s); the forward `speed` (m/s); the `energy`,
    /// kinetic plus potential (J).
    pub columns: Vec<Column>,
    /// What happened over the whole simulation.
    pub summary: Summary,
}

impl Trajectory {
    /// The name of the time column, the first.
    pub fn time_column(&self) -> &str {
        &self.columns[0].name
    }

    /// The values of the column called `name`.
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        self.columns.iter().find(|c| c.name == name).map(|c| c.values.as_slice())
    }
}

/// Where each sampled quantity comes from.
enum Source {
    Time,
    Contact(usize),
    Coordinate(usize),
    Speed(usize),
    ForwardSpeed,
    Energy,
}

fn layout(equations: &Equations) -> Vec<(String, &'static str, Source)> {
    let n = &equations.model.nonlinear;
    let mut out = vec![
        ("t".to_string(), "s", Source::Time),
        ("x".to_string(), "m", Source::Contact(0)),
        ("y".to_string(), "m", Source::Contact(1)),
    ];
    for (k, c) in n.coordinates.iter().enumerate() {
        if !c.wheel {
            out.push((c.name.to_string(), "rad", Source::Coordinate(k)));
        }
    }
    let steady = equations.steady_speeds(1.0);
    for (k, s) in n.speeds[..n.independent_speeds].iter().enumerate() {
        if steady[k] == 0.0 {
            out.push((s.to_string(), "rad/s", Source::Speed(k)));
        }
    }
    out.push(("speed".to_string(), "m/s", Source::ForwardSpeed));
    out.push(("energy".to_string(), "J", Source::Energy));
    out
}

/// Why the drift relative to the initial kinetic energy `kinetic` (J) would not mean anything
/// against the energy `scale` (J), or `None` when it does.
fn relative_drift_unavailable(kinetic: f64, scale: f64) -> Option<String> {
    if kinetic == 0.0 {
        Some("the initial kinetic energy is zero".to_string())
    } else if kinetic < RELATIVE_DRIFT_FLOOR * scale {
        Some(format!(
            "the initial kinetic energy, {kinetic:.3e} J, is below {RELATIVE_DRIFT_FLOOR:e} of the energy scale {scale:.3e} J \
             (kinetic plus the magnitude of the potential): the ratio would measure round-off"
        ))
    } else {
        None
    }
}

/// Times within rounding of each other or of the ends count as one.
fn distinct(a: f64, b: f64) -> bool {
    (a - b).abs() > 1e-12 * a.abs().max(b.abs()).max(1.0)
}

/// Simulates from `start` under `loads`, sampling every `settings.step` seconds up to
/// `settings.duration`; a fall ends the series with one more sample, at the fall.
pub fn simulate(
    equations: &mut Equations,
    start: &Start,
    loads: &Loads,
    settings: &Settings,
) -> Result<Trajectory, SimulationError> {
    settings.validate()?;
    let times = settings.output_times();
    let end = *times.last().expect("at least t = 0");
    let state = start.state(equations)?;
    let schedule = InputSchedule::new(loads, equations)?;
    let n = &equations.model.nonlinear;
    let (nq, ni) = (n.coordinates.len(), n.independent_speeds);
    let roles = equations.model.roles;
    let limits: Vec<(usize, f64, FallCause, &'static str)> =
        [(roles.lean, settings.fall_lean, FallCause::Lean), (roles.steer, settings.steer_limit, FallCause::Steer)]
            .into_iter()
            .filter_map(|(name, limit, cause)| {
                let name = name?;
                equations.coordinate_index(name).map(|k| (k, limit, cause, name))
            })
            .collect();
    for &(k, limit, _, name) in &limits {
        if state.coordinates[k].abs() >= limit {
            return Err(argument(name, format!("the start is already beyond the fall limit of {limit} rad")));
        }
    }
    let speed_of: Vec<usize> = n.coordinates.iter().map(|c| c.speed).collect();
    let layout = layout(equations);
    let mut columns: Vec<Column> =
        layout.iter().map(|(name, unit, _)| Column { name: name.clone(), unit, values: Vec::new() }).collect();

    // y = (contact x, contact y, q, u_i).
    let width = 2 + nq + ni;
    let mut y: Vec<f64> =
        [0.0, 0.0].into_iter().chain(state.coordinates.iter().copied()).chain(state.speeds.iter().copied()).collect();
    let mut inputs = vec![0.0; n.inputs.len()];
    let mut closed_loop_inputs = inputs.clone();
    let model = equations.model;

    // Integrate piecewise between the inputs' jumps, so that no step straddles one. Jumps
    // within rounding of another or of an end merge; each piece's inputs are those at its
    // middle, so a pulse shorter than rounding has no piece of its own and no effect.
    let mut breaks: Vec<f64> = vec![0.0];
    for t in schedule.switches() {
        if t > 0.0 && t < end && breaks.iter().all(|&b| distinct(b, t)) && distinct(t, end) {
            breaks.push(t);
        }
    }
    breaks.sort_by(f64::total_cmp);
    breaks.push(end);
    let mut inputs_applied = loads.feedback.gains().iter().any(|gain| gain.value != 0.0);

    let mut statistics = Statistics::default();
    let mut fall: Option<(f64, FallCause)> = None;
    // Samples as one flat buffer of states, `width` values each.
    let mut sampled: Vec<f64> = Vec::with_capacity(times.len() * width);
    let mut sample_times: Vec<f64> = Vec::with_capacity(times.len());
    let mut next_sample = 0;
    for piece in breaks.windows(2) {
        let (t0, t1) = (piece[0], piece[1]);
        schedule.at(0.5 * (t0 + t1), &mut inputs);
        inputs_applied |= inputs.iter().any(|&x| x != 0.0);
        let mut outputs: Vec<f64> = times[next_sample..].iter().copied().take_while(|&t| t <= t1).collect();
        if outputs.last() != Some(&t1) {
            outputs.push(t1);
        }
        let mut rhs = |_t: f64, y: &[f64], dy: &mut [f64]| -> Result<(), EquationsError> {
            let (q, u) = (&y[2..2 + nq], &y[2 + nq..]);
            closed_loop_inputs.copy_from_slice(&inputs);
            loads.feedback.add_inputs(model, q, u, &mut closed_loop_inputs);
            let rates = equations.rates(q, u, &closed_loop_inputs)?;
            dy[0] = rates.contact_velocity[0];
            dy[1] = rates.contact_velocity[1];
            for (k, &s) in speed_of.iter().enumerate() {
                dy[2 + k] = rates.speeds[s];
            }
            dy[2 + nq..].copy_from_slice(&rates.accelerations[..ni]);
            Ok(())
        };
        // Positive once any limit is passed.
        let beyond = |y: &[f64]| limits.iter().map(|&(k, limit, _, _)| y[2 + k].abs() - limit).fold(-1.0, f64::max);
        let mut fall_event = |_t: f64, y: &[f64]| beyond(y);
        let mut piece_end = y.clone();
        let mut record = |t: f64, state: &[f64]| {
            if next_sample < times.len() && t == times[next_sample] {
                next_sample += 1;
                sample_times.push(t);
                sampled.extend_from_slice(state);
            }
            piece_end.copy_from_slice(state);
        };
        let control = Control {
            tolerances: settings.tolerances,
            max_evaluations: MAX_EVALUATIONS.saturating_sub(statistics.evaluations),
        };
        let solution = integrate(&mut rhs, t0, &y, &outputs, control, Some(&mut fall_event), &mut record)
            .map_err(|error| match error {
                // Report the work of the whole simulation, not of its last piece.
                IntegrationError::TooMuchWork { t, .. } => {
                    IntegrationError::TooMuchWork { t, evaluations: MAX_EVALUATIONS }
                }
                other => other,
            })
            .map_err(SimulationError::Integration)?;
        statistics.accepted_steps += solution.statistics.accepted_steps;
        statistics.rejected_steps += solution.statistics.rejected_steps;
        statistics.evaluations += solution.statistics.evaluations;
        if let Outcome::Event { t } = solution.outcome {
            // The last state recorded is the one at the fall.
            let cause = limits
                .iter()
                .max_by(|a, b| (piece_end[2 + a.0].abs() - a.1).total_cmp(&(piece_end[2 + b.0].abs() - b.1)))
                .map_or(FallCause::Lean, |&(_, _, cause, _)| cause);
            fall = Some((t, cause));
            if sample_times.last() != Some(&t) {
                sample_times.push(t);
                sampled.extend_from_slice(&piece_end);
            }
            break;
        }
        y = piece_end;
    }

    let mut summary = Summary {
        fell_over: fall.is_some(),
        fall_cause: fall.map(|(_, cause)| cause),
        fall_time: fall.map(|(t, _)| t),
        fall_lean: settings.fall_lean,
        steer_limit: settings.steer_limit,
        end_time: *sample_times.last().expect("t = 0 is always sampled"),
        max_constraint_residual: 0.0,
        energy_drift: 0.0,
        relative_energy_drift: None,
        relative_energy_drift_unavailable: None,
        inputs_applied,
        tolerances: settings.tolerances,
        statistics,
    };
    let mut initial = None;
    for (t, state) in sample_times.iter().zip(sampled.chunks(width)) {
        let (q, u) = (&state[2..2 + nq], &state[2 + nq..]);
        let kinetic = equations.kinetic_energy(q, u)?;
        let potential = equations.potential_energy(q);
        let energy = kinetic + potential;
        let (e0, k0) = *initial.get_or_insert_with(|| {
            summary.relative_energy_drift_unavailable = relative_drift_unavailable(kinetic, kinetic + potential.abs());
            (energy, kinetic)
        });
        summary.energy_drift = summary.energy_drift.max((energy - e0).abs());
        summary.max_constraint_residual = summary.max_constraint_residual.max(equations.contact_residual(q));
        if summary.relative_energy_drift_unavailable.is_none() {
            summary.relative_energy_drift = Some(summary.energy_drift / k0);
        }
        for (column, (_, _, source)) in columns.iter_mut().zip(&layout) {
            column.values.push(match source {
                Source::Time => *t,
                Source::Contact(i) => state[*i],
                Source::Coordinate(k) => q[*k],
                Source::Speed(k) => u[*k],
                Source::ForwardSpeed => equations.forward_speed(u),
                Source::Energy => energy,
            });
        }
    }
    Ok(Trajectory { columns, summary })
}
