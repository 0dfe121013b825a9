//! Kane's method: generalized active and inertia forces for every generalized speed, and
//! the contact constraints.
//!
//! For each speed u_r: F_r = Σ v_r·R + ω_r·T over the applied forces (gravity at each mass
//! centre, the inputs and joint springs on their coordinates), and
//! F*_r = −Σ m v_r·a + ω_r·(dH/dt) over the bodies. Each body's angular momentum is taken in a
//! frame where its inertia is constant: its own frame, or for a wheel its carrier (the wheel
//! is axisymmetric), so wheel angles never appear.

use model_spec::ir::{Contact, Model};
use symbolica::atom::{Atom, AtomCore};

use crate::algebra::*;
use crate::calculus::Calculus;
use crate::kinematics::Kinematics;
use crate::symbols::Symbols;

/// A body with mass: a rigid body or a wheel.
struct Massive {
    mass: Atom,
    centre: usize,
    /// Frame in which `inertia` is constant.
    inertia_frame: usize,
    inertia: Matrix,
    angular_velocity: Vector,
}

pub struct Dynamics {
    /// All generalized speeds: the independent ones, then the dependent ones.
    pub speeds: Vec<String>,
    /// Each body's motion, from which the generalized inertia forces are formed.
    pub bodies: Vec<BodyMotion>,
    /// The generalized active forces of the inputs and joint springs, per speed.
    pub applied: Vec<Atom>,
    /// F_r + F*_r for each speed, unconstrained, as a sum of the bodies' and the applied
    /// forces' contributions, not multiplied out: its users differentiate it and evaluate it
    /// at the steady motion first, where it is small.
    pub generalized_forces: Vec<Atom>,
    /// Height of each constrained wheel's contact point above the ground (zero when in contact).
    pub holonomic: Vec<Atom>,
    /// Velocity components of each constrained wheel's contact point (zero when rolling
    /// without slip), linear in the speeds.
    pub velocity_constraints: Vec<Atom>,
    /// The constrained wheels, whose contact points give those constraints.
    pub contacts: Vec<RollingContact>,
}

/// A constrained wheel's contact: the material point at `centre + arm` has velocity
/// v_centre + ω × arm, zero when rolling.
pub struct RollingContact {
    pub wheel: usize,
    pub centre: usize,
    pub arm: Vector,
    /// The wheel's angular velocity, in working components.
    pub angular_velocity: Vector,
}

/// One body's motion. Vectors with a mass-centre meaning are in working components; the
/// rotational ones in the components of the frame where the inertia is constant.
pub struct BodyMotion {
    pub mass: Atom,
    /// The mass centre's point.
    pub centre: usize,
    pub velocity: Vector,
    /// The mass centre's acceleration, linear in the speeds' time derivatives.
    pub acceleration: Vector,
    pub inertia: Matrix,
    pub angular_velocity: Vector,
    /// The angular velocity of the frame where the inertia is constant, in its components.
    pub frame_rate: Vector,
    /// dH/dt of the angular momentum about the mass centre.
    pub momentum_rate: Vector,
}

fn massive_bodies(model: &Model, symbols: &Symbols, kin: &Kinematics) -> Vec<Massive> {
    let p = |name: &String| var(symbols.parameter[name]);
    let mut out = Vec::new();
    for body in &model.bodies {
        let inertia =
            [0, 1, 2].map(|i| [0, 1, 2].map(|j| body.inertia[i][j].as_ref().map(p).unwrap_or_else(|| int(0))));
        out.push(Massive {
            mass: p(&body.mass),
            centre: body.mass_centre,
            inertia_frame: body.frame,
            inertia,
            angular_velocity: kin.angular_velocity[body.frame]
                .clone()
                .expect("body frames are below the heading frame"),
        });
    }
    for (w, wheel) in model.wheels.iter().enumerate() {
        let mut inertia = [0, 1, 2].map(|_| zero_vector());
        for (i, row) in inertia.iter_mut().enumerate() {
            row[i] = if i == wheel.spin_axis.index() { p(&wheel.axial_inertia) } else { p(&wheel.diametral_inertia) };
        }
        out.push(Massive {
            mass: p(&wheel.mass),
            centre: wheel.centre,
            inertia_frame: wheel.carrier,
            inertia,
            angular_velocity: kin.wheel_angular_velocity[w].clone(),
        });
    }
    out
}

fn body_motion(body: Massive, algebra: &Algebra, kin: &Kinematics, calculus: &Calculus) -> BodyMotion {
    let working_rate = kin.angular_velocity[kin.working_frame].as_ref().expect("working frame");
    let v = &kin.velocity[body.centre];
    let acceleration = algebra.reduce_vector(&add(&calculus.d_dt_vector_unexpanded(v), &cross(working_rate, v)));
    let to_body = kin.rotation[body.inertia_frame].as_ref().expect("below the heading frame");
    let omega = algebra.reduce_vector(&apply_transpose(to_body, &body.angular_velocity));
    let frame_rate = algebra.reduce_vector(&apply_transpose(
        to_body,
        kin.angular_velocity[body.inertia_frame].as_ref().expect("below the heading frame"),
    ));
    let momentum = algebra.reduce_vector(&apply(&body.inertia, &omega));
    let momentum_rate =
        algebra.reduce_vector(&add(&calculus.d_dt_vector_unexpanded(&momentum), &cross(&frame_rate, &momentum)));
    BodyMotion {
        mass: body.mass,
        centre: body.centre,
        velocity: v.clone(),
        acceleration,
        inertia: body.inertia,
        angular_velocity: omega,
        frame_rate,
        momentum_rate,
    }
}

impl Dynamics {
    pub fn new(model: &Model, symbols: &Symbols, algebra: &Algebra, kin: &Kinematics, calculus: &Calculus) -> Self {
        let speeds: Vec<String> = model.independent_speeds.iter().chain(&model.dependent_speeds).cloned().collect();
        let speed_symbols: Vec<Symbol> = speeds.iter().map(|s| symbols.speed[s]).collect();
        let gravity = scale(&var(symbols.parameter[&model.gravity]), &kin.down);

        let bodies: Vec<BodyMotion> =
            massive_bodies(model, symbols, kin).into_iter().map(|b| body_motion(b, algebra, kin, calculus)).collect();
        let mut forces = vec![int(0); speeds.len()];
        for body in &bodies {
            let weight = scale(&body.mass, &gravity);
            let inertia_force = scale(&body.mass, &body.acceleration);
            for (r, &u) in speed_symbols.iter().enumerate() {
                let v_r = body.velocity.clone().map(|c| c.derivative(u));
                let omega_r = body.angular_velocity.clone().map(|c| c.derivative(u));
                let contribution = dot(&v_r, &weight) - dot(&v_r, &inertia_force) - dot(&omega_r, &body.momentum_rate);
                forces[r] = &forces[r] + contribution;
            }
        }
        // A generalized force Q on a coordinate q contributes Q ∂q̇/∂u_r: Q on q's own speed.
        let on_coordinate = |coordinate: usize| {
            speeds.iter().position(|s| *s == model.coordinates[coordinate].speed).expect("validated")
        };
        let mut applied = vec![int(0); speeds.len()];
        for input in &model.inputs {
            let r = on_coordinate(input.coordinate);
            applied[r] = &applied[r] + var(symbols.input[&input.name]);
        }
        for spring in &model.joint_springs {
            let c = &model.coordinates[spring.coordinate];
            let r = on_coordinate(spring.coordinate);
            let torque = -var(symbols.parameter[&spring.stiffness]) * var(symbols.coordinate[&c.name])
                - var(symbols.parameter[&spring.damping]) * var(symbols.speed[&c.speed]);
            applied[r] = algebra.reduce(&(&applied[r] + torque));
        }
        for (force, q) in forces.iter_mut().zip(&applied) {
            *force = &*force + q;
        }

        let mut holonomic = Vec::new();
        let mut velocity_constraints = Vec::new();
        let mut contacts = Vec::new();
        for (w, wheel) in model.wheels.iter().enumerate() {
            if wheel.contact != Contact::Constrained {
                continue;
            }
            let arm = &kin.wheel_contact[w].centre_to_contact;
            let contact = add(&kin.position[wheel.centre], arm);
            holonomic.push(algebra.reduce(&dot(&contact, &kin.down)));
            let contact_velocity = add(&kin.velocity[wheel.centre], &cross(&kin.wheel_angular_velocity[w], arm));
            velocity_constraints.extend(algebra.reduce_vector(&contact_velocity));
            contacts.push(RollingContact {
                wheel: w,
                centre: wheel.centre,
                arm: arm.clone(),
                angular_velocity: kin.wheel_angular_velocity[w].clone(),
            });
        }
        Self { speeds, bodies, applied, generalized_forces: forces, holonomic, velocity_constraints, contacts }
    }
}
