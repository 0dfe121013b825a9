//! Steady turns of the nonlinear equations and their stability.
//!
//! In a steady turn the lean and steer are constant, their rates zero, and every speed is
//! proportional to the forward speed v: u_i = v ŝ with ŝ the model's steady speeds at unit
//! speed, the dependent speeds and coordinates following from the constraints. The
//! accelerations of the constrained equations are then exactly affine in v² (the velocity
//! products) and in the steer torque T (a generalized force), so the two conditions "lean
//! and steer accelerations zero" are two linear equations for (v², T); a turn exists where
//! v² > 0. Hands-free turns (T = 0) at a lean are the roots of T(δ) over the steer δ,
//! bracketed on a grid and refined by Brent's method.
//!
//! The turn is linearised with the forward speed as a state, x = (lean, steer, u_i), the
//! steer torque held at its steady value. Its Jacobian is exact: the generated evaluators are
//! generic over the scalar type and run on dual numbers (forward-mode automatic
//! differentiation), one direction of x per pass; the dependent coordinates move with
//! dq_d/dq = −(∂h/∂q_d)⁻¹ ∂h/∂q from the contact constraints. Dual numbers rather than
//! symbolic Jacobians: the derivatives come from the same code that is tested against the
//! benchmark, the generated crate grows by two wrappers rather than by the Jacobians'
//! expressions, and one pass costs about twice an evaluation. Neighbouring steady turns at
//! other speeds form a family through the turn, so one eigenvalue is 0 (the direction along
//! the family).

use std::fmt;

use generated::{Dual, Role, Scalar};
use nalgebra::DMatrix;

use crate::analysis::Eigenvalue;
use crate::analysis::critical::brent;
use crate::models::Model;
use crate::simulation::{Equations, EquationsError};

use super::feedback::Feedback;

/// Largest |steer| of a hands-free turn searched for (rad): beyond it the front wheel is
/// turned across the bicycle (the simulations' steer limit).
pub const STEER_LIMIT: f64 = 1.4;

/// Steer angles on which hands-free turns are bracketed over (−1.4, 1.4) rad.
const HANDS_FREE_GRID: usize = 560;

/// A steady turn and its eigenvalues.
#[derive(Debug, Clone, PartialEq)]
pub struct SteadyTurn {
    /// The lean (rad).
    pub lean: f64,
    /// The steer (rad).
    pub steer: f64,
    /// The dependent coordinates fixed by the contact, in the model's order (for the Whipple
    /// model the pitch, rad).
    pub dependent: Vec<(&'static str, f64)>,
    /// The forward speed v = component of the independent speeds along the steady motion (m/s).
    pub speed: f64,
    /// The steer torque that holds the turn, on top of any feedback (N·m).
    pub steer_torque: f64,
    /// The heading's rate (rad/s), positive turning right.
    pub yaw_rate: f64,
    /// The radius of the root wheel's contact path (m): its ground speed over the yaw rate.
    pub radius: f64,
    /// The eigenvalues of the equations linearised about the turn (1/s), sorted by real part.
    pub eigenvalues: Vec<Eigenvalue>,
}

/// Why there is no turn, or why it cannot be computed.
#[derive(Debug, Clone, PartialEq)]
pub enum TurnError {
    /// The model lacks what a turn needs (lean and steer roles, an input on the steer, a
    /// heading).
    Unsupported(String),
    /// A lean or steer that is not finite or beyond a right angle.
    Argument(String),
    /// No steady turn has this lean and steer.
    NoTurn(String),
    /// The equations cannot be evaluated here (e.g. no contact configuration).
    Equations(EquationsError),
}

impl fmt::Display for TurnError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TurnError::Unsupported(why) | TurnError::Argument(why) | TurnError::NoTurn(why) => f.write_str(why),
            TurnError::Equations(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for TurnError {}

impl From<EquationsError> for TurnError {
    fn from(e: EquationsError) -> Self {
        TurnError::Equations(e)
    }
}

/// A generated evaluator of the velocity constraints on numbers S: (p, q, out).
type ConstraintsInto<S> = fn(&[S], &[S], &mut [S]);
/// A generated evaluator of the dynamics on numbers S: (p, q, u, inputs, out).
type DynamicsInto<S> = fn(&[S], &[S], &[S], &[S], &mut [S]);

/// The numbers the constrained equations are evaluated on: f64, and dual numbers for
/// derivatives.
trait Number: Scalar + Default {
    fn value(self) -> f64;
    fn constraints(model: &Model) -> ConstraintsInto<Self>;
    fn dynamics(model: &Model) -> DynamicsInto<Self>;
}

impl Number for f64 {
    fn value(self) -> f64 {
        self
    }
    fn constraints(model: &Model) -> ConstraintsInto<f64> {
        model.nonlinear.velocity_constraints_into
    }
    fn dynamics(model: &Model) -> DynamicsInto<f64> {
        model.nonlinear.dynamics_into
    }
}

impl Number for Dual {
    fn value(self) -> f64 {
        self.value
    }
    fn constraints(model: &Model) -> ConstraintsInto<Dual> {
        model.nonlinear.velocity_constraints_dual_into
    }
    fn dynamics(model: &Model) -> DynamicsInto<Dual> {
        model.nonlinear.dynamics_dual_into
    }
}

/// `x` with `b` solved in place for `a x = b` (`a` n×n row-major, overwritten) by Gaussian
/// elimination, pivoting on the values; `false` when `a` is singular.
fn solve<S: Number>(a: &mut [S], n: usize, b: &mut [S], columns: usize) -> bool {
    for pivot in 0..n {
        let best =
            (pivot..n).max_by(|&i, &j| a[i * n + pivot].value().abs().total_cmp(&a[j * n + pivot].value().abs()));
        let best = best.unwrap_or(pivot);
        if a[best * n + pivot].value() == 0.0 {
            return false;
        }
        for k in 0..n {
            a.swap(pivot * n + k, best * n + k);
        }
        for k in 0..columns {
            b.swap(pivot * columns + k, best * columns + k);
        }
        for row in pivot + 1..n {
            let factor = a[row * n + pivot] / a[pivot * n + pivot];
            for k in pivot..n {
                a[row * n + k] = a[row * n + k] - factor * a[pivot * n + k];
            }
            for k in 0..columns {
                b[row * columns + k] = b[row * columns + k] - factor * b[pivot * columns + k];
            }
        }
    }
    for row in (0..n).rev() {
        for k in 0..columns {
            let mut x = b[row * columns + k];
            for j in row + 1..n {
                x = x - a[row * n + j] * b[j * columns + k];
            }
            b[row * columns + k] = x / a[row * n + row];
        }
    }
    true
}

/// What the constrained equations give at one state.
struct Rates<S> {
    /// Every speed.
    speeds: Vec<S>,
    /// The independent speeds' rates.
    accelerations: Vec<S>,
    /// The root contact's ground velocity.
    contact_velocity: [S; 3],
}

/// The constrained equations of motion on any [`Number`]: u_d = B u_i with
/// B = −A_d⁻¹A_i, t_d = −A_d⁻¹ b, and (Tᵀ M T) u̇_i = Tᵀ (f − M t) with T = [I; B], as in
/// [`crate::simulation::equations`], written once for f64 and dual numbers.
fn rates<S: Number>(model: &Model, p: &[S], q: &[S], independent: &[S], inputs: &[S]) -> Result<Rates<S>, TurnError> {
    let n = &model.nonlinear;
    let (nu, ni) = (n.speeds.len(), n.independent_speeds);
    let nd = nu - ni;
    let singular = |what| TurnError::Equations(EquationsError::Singular { what });
    let mut a = vec![S::default(); nd * nu];
    S::constraints(model)(p, q, &mut a);
    let mut dependent = vec![S::default(); nd * nd];
    // Right-hand sides: −A_i (ni columns), then −b once the dynamics are known.
    let mut elimination = vec![S::default(); nd * ni];
    for r in 0..nd {
        for c in 0..nd {
            dependent[r * nd + c] = a[r * nu + ni + c];
        }
        for c in 0..ni {
            elimination[r * ni + c] = -a[r * nu + c];
        }
    }
    let factor = dependent.clone();
    if !solve(&mut dependent, nd, &mut elimination, ni) {
        return Err(singular("velocity constraint matrix"));
    }
    let mut speeds: Vec<S> = independent.to_vec();
    for d in 0..nd {
        speeds.push((0..ni).fold(S::constant(0.0), |sum, i| sum + elimination[d * ni + i] * independent[i]));
    }
    let mut out = vec![S::default(); nu * nu + nu + nd + 3];
    S::dynamics(model)(p, q, &speeds, inputs, &mut out);
    let (mass, rest) = out.split_at(nu * nu);
    let (forcing, rest) = rest.split_at(nu);
    let (bias, velocity) = rest.split_at(nd);
    let mut offset: Vec<S> = bias.iter().map(|&b| -b).collect();
    solve(&mut factor.clone(), nd, &mut offset, 1);
    let weighted: Vec<S> =
        (0..nu).map(|r| (0..nd).fold(forcing[r], |sum, d| sum - mass[r * nu + ni + d] * offset[d])).collect();
    let transformed: Vec<S> = (0..nu * ni)
        .map(|k| {
            let (r, j) = (k / ni, k % ni);
            (0..nd).fold(mass[r * nu + j], |sum, d| sum + mass[r * nu + ni + d] * elimination[d * ni + j])
        })
        .collect();
    let mut reduced = vec![S::default(); ni * ni];
    let mut accelerations = vec![S::default(); ni];
    for i in 0..ni {
        accelerations[i] = (0..nd).fold(weighted[i], |sum, d| sum + elimination[d * ni + i] * weighted[ni + d]);
        for j in 0..ni {
            reduced[i * ni + j] = (0..nd)
                .fold(transformed[i * ni + j], |sum, d| sum + elimination[d * ni + i] * transformed[(ni + d) * ni + j]);
        }
    }
    if !solve(&mut reduced, ni, &mut accelerations, 1) {
        return Err(singular("reduced mass matrix"));
    }
    Ok(Rates { speeds, accelerations, contact_velocity: [velocity[0], velocity[1], velocity[2]] })
}

/// A model's steady turns for one parameter set and feedback.
pub struct Turns<'a> {
    model: &'static Model,
    equations: Equations,
    feedback: &'a Feedback,
    lean: usize,
    steer: usize,
    heading: usize,
    steer_input: usize,
}

/// (v², T) of the turn at one configuration, and the configuration.
struct Balance {
    q: Vec<f64>,
    speed_squared: f64,
    steer_torque: f64,
}

impl<'a> Turns<'a> {
    /// The turns of `equations`' model with `feedback` closed. The model must have exactly
    /// two canonical coordinates, lean and steer by its roles, an input on the steer and one
    /// heading (an ignorable coordinate that is not a wheel's rotation).
    pub fn new(equations: Equations, feedback: &'a Feedback) -> Result<Self, TurnError> {
        let model = equations.model;
        let unsupported = |why: String| TurnError::Unsupported(format!("model `{}`: {why}", model.name));
        let (Some(lean), Some(steer)) = (model.roles.lean, model.roles.steer) else {
            return Err(unsupported("steady turns need the lean and steer roles ([roles] in its spec)".into()));
        };
        if model.coordinates.len() != 2 {
            return Err(unsupported(format!(
                "steady turns are solved for lean and steer alone; its canonical coordinates are {}",
                model.coordinates.join(", ")
            )));
        }
        let coordinates = model.nonlinear.coordinates;
        let index = |name: &str| coordinates.iter().position(|c| c.name == name).expect("canonical coordinates exist");
        let headings: Vec<usize> = (0..coordinates.len())
            .filter(|&k| coordinates[k].role == Role::Ignorable && !coordinates[k].wheel)
            .collect();
        let [heading] = headings[..] else {
            return Err(unsupported("a turn's yaw rate needs exactly one heading coordinate".into()));
        };
        let steer_input = model
            .nonlinear
            .inputs
            .iter()
            .position(|i| i.coordinate == steer)
            .ok_or_else(|| unsupported(format!("no input acts on `{steer}`")))?;
        Ok(Turns { model, equations, feedback, lean: index(lean), steer: index(steer), heading, steer_input })
    }

    /// The accelerations of the lean and steer at configuration `q`, forward speed `v` and
    /// steer torque `torque`, with the feedback.
    fn lean_and_steer_accelerations(&self, q: &[f64], v: f64, torque: f64) -> Result<[f64; 2], TurnError> {
        let rates = self.rates_at(q, &self.equations.steady_speeds(v), torque)?;
        let coordinates = self.model.nonlinear.coordinates;
        Ok([rates.accelerations[coordinates[self.lean].speed], rates.accelerations[coordinates[self.steer].speed]])
    }

    fn rates_at(&self, q: &[f64], independent: &[f64], torque: f64) -> Result<Rates<f64>, TurnError> {
        let mut inputs = vec![0.0; self.model.nonlinear.inputs.len()];
        inputs[self.steer_input] = torque;
        self.feedback.add_inputs(self.model, q, independent, &mut inputs);
        rates(self.model, self.equations.parameters(), q, independent, &inputs)
    }

    /// Every coordinate with this lean and steer, the dependent ones putting the wheels on
    /// the ground.
    fn configuration(&mut self, lean: f64, steer: f64) -> Result<Vec<f64>, TurnError> {
        for (name, value) in [("lean", lean), ("steer", steer)] {
            if !(value.is_finite() && value.abs() < std::f64::consts::FRAC_PI_2) {
                return Err(TurnError::Argument(format!(
                    "{name} {value} rad: expected a finite angle with |{name}| < π/2 rad (beyond, the bicycle lies on \
                     the ground or its front wheel is turned back to front)"
                )));
            }
        }
        let mut q = vec![0.0; self.model.nonlinear.coordinates.len()];
        q[self.lean] = lean;
        q[self.steer] = steer;
        self.equations.solve_contact(&mut q).map_err(|e| match e {
            EquationsError::NoContact { reason } => {
                TurnError::Argument(format!("lean {lean} rad with steer {steer} rad: beyond contact: {reason}"))
            }
            other => TurnError::Equations(other),
        })?;
        Ok(q)
    }

    /// The configuration with this lean and steer on the ground, and the (v², T) that balance it.
    fn balance(&mut self, lean: f64, steer: f64) -> Result<Balance, TurnError> {
        let q = self.configuration(lean, steer)?;
        let at_rest = self.lean_and_steer_accelerations(&q, 0.0, 0.0)?;
        let moving = self.lean_and_steer_accelerations(&q, 1.0, 0.0)?;
        let torqued = self.lean_and_steer_accelerations(&q, 0.0, 1.0)?;
        let by_speed = [moving[0] - at_rest[0], moving[1] - at_rest[1]];
        let by_torque = [torqued[0] - at_rest[0], torqued[1] - at_rest[1]];
        let det = by_speed[0] * by_torque[1] - by_speed[1] * by_torque[0];
        let scale = (by_speed[0].abs() + by_speed[1].abs()) * (by_torque[0].abs() + by_torque[1].abs());
        // Also refuses a NaN determinant.
        if det.is_nan() || det.abs() <= 1e-12 * scale {
            return Err(TurnError::NoTurn(if lean == 0.0 && steer == 0.0 {
                "lean 0 and steer 0 is straight running, steady at every speed with no steer torque".into()
            } else if steer == 0.0 {
                format!("steer 0 does not turn the bicycle, so no speed balances a lean of {lean} rad")
            } else {
                format!("lean {lean} rad with steer {steer} rad: the balance does not depend on the speed here")
            }));
        }
        let speed_squared = (-at_rest[0] * by_torque[1] + at_rest[1] * by_torque[0]) / det;
        let steer_torque = (-by_speed[0] * at_rest[1] + by_speed[1] * at_rest[0]) / det;
        Ok(Balance { q, speed_squared, steer_torque })
    }

    /// The steady turn with this lean and steer (rad).
    pub fn turn(&mut self, lean: f64, steer: f64) -> Result<SteadyTurn, TurnError> {
        let balance = self.balance(lean, steer)?;
        if balance.speed_squared < 0.0 {
            return Err(TurnError::NoTurn(format!(
                "lean {lean} rad with steer {steer} rad would need a negative squared speed, v² = {:.6e} m²/s²",
                balance.speed_squared
            )));
        }
        self.steady(balance)
    }

    fn steady(&mut self, balance: Balance) -> Result<SteadyTurn, TurnError> {
        let Balance { q, speed_squared, steer_torque } = balance;
        let speed = speed_squared.sqrt();
        let independent = self.equations.steady_speeds(speed);
        let (jacobian, rates) = self.jacobian(&q, &independent, steer_torque)?;
        let mut eigenvalues: Vec<Eigenvalue> = jacobian.complex_eigenvalues().iter().map(|z| (z.re, z.im)).collect();
        eigenvalues.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
        let coordinates = self.model.nonlinear.coordinates;
        let yaw_rate = rates.speeds[coordinates[self.heading].speed];
        let ground_speed = rates.contact_velocity[0].hypot(rates.contact_velocity[1]);
        Ok(SteadyTurn {
            lean: q[self.lean],
            steer: q[self.steer],
            dependent: (0..q.len())
                .filter(|&k| coordinates[k].role == Role::Dependent)
                .map(|k| (coordinates[k].name, q[k]))
                .collect(),
            speed,
            steer_torque,
            yaw_rate,
            radius: ground_speed / yaw_rate.abs(),
            eigenvalues,
        })
    }

    /// The Jacobian of ẋ = (q̇_lean, q̇_steer, u̇_i) in x = (lean, steer, u_i) at a state, by dual
    /// numbers, one column per pass, and the rates there (the passes' values).
    fn jacobian(&self, q: &[f64], independent: &[f64], torque: f64) -> Result<(DMatrix<f64>, Rates<f64>), TurnError> {
        let n = &self.model.nonlinear;
        let (nq, ni) = (n.coordinates.len(), n.independent_speeds);
        let dependent: Vec<usize> = (0..nq).filter(|&k| n.coordinates[k].role == Role::Dependent).collect();
        // dq_d/dq_k = −(∂h/∂q_d)⁻¹ ∂h/∂q_k for the lean and the steer.
        let h = n.holonomic;
        let mut contact = vec![0.0; h * (1 + nq)];
        (n.contact_into)(self.equations.parameters(), q, &mut contact);
        let jacobian = &contact[h..];
        let mut by_dependent: Vec<f64> = (0..h * h).map(|k| jacobian[(k / h) * nq + dependent[k % h]]).collect();
        let mut sensitivity: Vec<f64> =
            (0..h * 2).map(|k| -jacobian[(k / 2) * nq + [self.lean, self.steer][k % 2]]).collect();
        if !solve(&mut by_dependent, h, &mut sensitivity, 2) {
            return Err(TurnError::Equations(EquationsError::Singular { what: "contact Jacobian" }));
        }
        let p: Vec<Dual> = self.equations.parameters().iter().map(|&x| Dual::constant(x)).collect();
        let size = 2 + ni;
        let mut matrix = DMatrix::zeros(size, size);
        let mut values = None;
        for column in 0..size {
            let mut dq: Vec<Dual> = q.iter().map(|&x| Dual::constant(x)).collect();
            let mut du: Vec<Dual> = independent.iter().map(|&x| Dual::constant(x)).collect();
            if column < 2 {
                dq[[self.lean, self.steer][column]].derivative = 1.0;
                for (j, &k) in dependent.iter().enumerate() {
                    dq[k].derivative = sensitivity[j * 2 + column];
                }
            } else {
                du[column - 2].derivative = 1.0;
            }
            let mut inputs = vec![Dual::constant(0.0); n.inputs.len()];
            inputs[self.steer_input] = Dual::constant(torque);
            self.feedback.add_inputs(self.model, &dq, &du, &mut inputs);
            let rates = rates(self.model, &p, &dq, &du, &inputs)?;
            for (row, k) in [self.lean, self.steer].into_iter().enumerate() {
                matrix[(row, column)] = du[n.coordinates[k].speed].derivative;
            }
            for (i, a) in rates.accelerations.iter().enumerate() {
                matrix[(2 + i, column)] = a.derivative;
            }
            values.get_or_insert_with(|| Rates {
                speeds: rates.speeds.iter().map(|x| x.value).collect(),
                accelerations: rates.accelerations.iter().map(|x| x.value).collect(),
                contact_velocity: rates.contact_velocity.map(|x| x.value),
            });
        }
        Ok((matrix, values.expect("the state has at least one direction")))
    }

    /// Every hands-free steady turn (no steer torque beyond the feedback) at `lean` (rad) with
    /// |steer| < [`STEER_LIMIT`] and speed in (0, `max_speed`] (m/s), ordered by speed.
    pub fn hands_free(&mut self, lean: f64, max_speed: f64) -> Result<Vec<SteadyTurn>, TurnError> {
        if !(max_speed.is_finite() && max_speed > 0.0) {
            return Err(TurnError::Argument(format!("maximum speed {max_speed} m/s: expected a number above 0")));
        }
        self.configuration(lean, 0.0)?;
        // δ = c·sinh(s), s evenly spaced: steps of about c near 0, where the turns of a small
        // lean have a steer proportional to it, and of a few per cent of δ beyond.
        let c = (0.01 * lean.abs()).max(1e-6);
        let reach = (STEER_LIMIT / c).asinh();
        let steer_at = |k: usize| c * (reach * (2.0 * k as f64 / HANDS_FREE_GRID as f64 - 1.0)).sinh();
        // T(δ), NaN where the balance is singular or there is no contact.
        let torque = |turns: &mut Self, steer: f64| turns.balance(lean, steer).map_or(f64::NAN, |b| b.steer_torque);
        let mut roots = Vec::new();
        let mut previous = (steer_at(1), torque(self, steer_at(1)));
        for k in 2..HANDS_FREE_GRID {
            let next = (steer_at(k), torque(self, steer_at(k)));
            if next.1 == 0.0 {
                roots.push(next.0);
            } else if previous.1 * next.1 < 0.0 {
                roots.push(brent(|steer| torque(self, steer), previous, next));
            }
            previous = next;
        }
        let mut turns = Vec::new();
        for steer in roots {
            let Ok(balance) = self.balance(lean, steer) else { continue };
            // A sign change across a pole of T(δ) is no root: the torque there is not small.
            let small = balance.steer_torque.abs() <= 1e-8 * (1.0 + balance.speed_squared.abs());
            if small && balance.speed_squared > 0.0 && balance.speed_squared <= max_speed * max_speed {
                let mut turn = self.steady(Balance { steer_torque: 0.0, ..balance })?;
                turn.steer_torque = 0.0;
                turns.push(turn);
            }
        }
        turns.sort_by(|a, b| a.speed.total_cmp(&b.speed));
        Ok(turns)
    }
}
