//! The nonlinear equations of motion, staged for evaluation.
//!
//! Kane's equations for all speeds u (independent, then dependent), unconstrained:
//! M(q) u̇ = f(q, u, T), with
//! M_rs = Σ_b m v_r·v_s + ω_r·(I ω_s) and f_r = Σ_b v_r·m (g − a⁰) − ω_r·Ḣ⁰ + Q_r,
//! where v_r, ω_r are the partial velocities, a⁰ and Ḣ⁰ the acceleration and angular
//! momentum rate with u̇ = 0, and Q_r the inputs and joint springs. The partial velocities,
//! the inertia-weighted partial angular velocities, the point accelerations (chained from
//! point to point), Ḣ⁰ and the contact arms and their rates are named intermediates
//! ("definitions"), so that the products in M, f and b stay short sums of named factors
//! instead of being multiplied out. The constraints (A(q) u = 0, its rate A u̇ + b = 0, the
//! contact heights) are eliminated at run time: a few small linear solves.

use model_spec::ir::{Contact, Model, Role};
use symbolica::atom::{Atom, AtomCore, AtomView};

use crate::GenerateError;
use crate::algebra::*;
use crate::calculus::Calculus;
use crate::expression::parse_expression;
use crate::kane::Dynamics;
use crate::kinematics::Kinematics;
use crate::symbols::Symbols;

pub struct NonlinearForm {
    /// Named intermediates in definition order; a value uses only earlier names.
    pub definitions: Vec<(Symbol, Atom)>,
    /// M (speeds × speeds).
    pub mass_matrix: Vec<Vec<Atom>>,
    /// f (one per speed).
    pub forcing: Vec<Atom>,
    /// A (constraints × speeds): the velocity constraints A u = 0.
    pub constraint_matrix: Vec<Vec<Atom>>,
    /// b = (dA/dt) u: the constraints' rate is A u̇ + b = 0.
    pub constraint_bias: Vec<Atom>,
    /// The root wheel's contact point velocity in ground components.
    pub contact_velocity: Vector,
    /// The constrained wheels' contact heights (zero in contact).
    pub holonomic: Vec<Atom>,
    /// ∂(contact heights)/∂q for every coordinate in spec order.
    pub holonomic_jacobian: Vec<Vec<Atom>>,
    /// Gravity's and the joint springs' potential energy.
    pub potential_energy: Atom,
    /// The kinetic energy ½ uᵀ M u, in the speeds and the named intermediates of M.
    pub kinetic_energy: Atom,
    /// The independent speeds of the steady motion at the forward speed.
    pub steady_speeds: Vec<Atom>,
    /// Every body's mass centre, then every wheel's centre, relative to the root wheel's
    /// contact point in working components.
    pub positions: Vec<Vector>,
}

/// `e` itself when it is a number or a single symbol, else a new named intermediate.
fn stage(definitions: &mut Vec<(Symbol, Atom)>, name: String, e: Atom) -> Atom {
    if matches!(e.as_view(), AtomView::Var(_) | AtomView::Num(_)) {
        return e;
    }
    let s = symbol(&name);
    definitions.push((s, e));
    var(s)
}

fn stage_vector(definitions: &mut Vec<(Symbol, Atom)>, name: &str, v: Vector) -> Vector {
    let mut k = 0;
    v.map(|c| {
        k += 1;
        stage(definitions, format!("{name}_{}", k - 1), c)
    })
}

/// The rate of a wheel's centre-to-contact arm r = ρ (n − (a·n) a)/√(1 − (a·n)²) as the axle
/// a turns with its carrier (ȧ = Ω × a):
/// ṙ = ρ [ (a·n)(ȧ·n) (n − (a·n) a)/√(…)³ − ((ȧ·n) a + (a·n) ȧ)/√(…) ].
fn arm_rate(
    definitions: &mut Vec<(Symbol, Atom)>,
    name: &str,
    model: &Model,
    symbols: &Symbols,
    algebra: &Algebra,
    kin: &Kinematics,
    wheel: usize,
) -> Vector {
    let contact = &kin.wheel_contact[wheel];
    let spec = &model.wheels[wheel];
    let carrier_rate = kin.angular_velocity[spec.carrier].as_ref().expect("carriers are below the heading frame");
    let axle = stage_vector(definitions, &format!("{name}_axle"), contact.axle.clone());
    let axle_rate =
        stage_vector(definitions, &format!("{name}_axle_rate"), algebra.reduce_vector(&cross(carrier_rate, &axle)));
    let tilt = stage(definitions, format!("{name}_tilt"), algebra.reduce(&dot(&axle, &kin.down)));
    let tilt_rate = stage(definitions, format!("{name}_tilt_rate"), algebra.reduce(&dot(&axle_rate, &kin.down)));
    let inverse_norm = stage(definitions, format!("{name}_inverse_norm"), contact.inverse_norm.clone());
    let radius = var(symbols.parameter[&spec.radius]);
    let towards_ground: Vector = [0, 1, 2].map(|i| &kin.down[i] - &tilt * &axle[i]);
    let turning: Vector = [0, 1, 2].map(|i| &tilt_rate * &axle[i] + &tilt * &axle_rate[i]);
    let stretch = &tilt * &tilt_rate * inverse_norm.pow(int(3));
    [0, 1, 2].map(|i| &radius * (&stretch * &towards_ground[i] - &inverse_norm * &turning[i]))
}

pub fn nonlinear(
    model: &Model,
    symbols: &Symbols,
    algebra: &Algebra,
    kin: &Kinematics,
    calculus: &Calculus,
    dynamics: &Dynamics,
) -> Result<NonlinearForm, GenerateError> {
    let fail = |m: String| GenerateError::new(model, m);
    let speeds: Vec<Symbol> = dynamics.speeds.iter().map(|s| symbols.speed[s]).collect();
    let n = speeds.len();
    let at_rest: std::collections::HashMap<Symbol, Atom> =
        symbols.acceleration.values().map(|&a| (a, int(0))).collect();
    let without_accelerations = |v: &Vector| algebra.reduce_vector(&v.clone().map(|c| substitute(&c, &at_rest)));

    let mut definitions = Vec::new();
    for root in &kin.inverse_roots {
        definitions.push((root.symbol, root.radicand.pow(Atom::num((-1, 2)))));
    }
    let working_rate = kin.angular_velocity[kin.working_frame].as_ref().expect("working frame");
    let ground_rate = |v: &Vector| add(&calculus.d_dt_vector(v), &cross(working_rate, v));

    // Point accelerations (u̇ = 0) along the point chain: a = a_from + α × r + ω × (ω × r)
    // for a point fixed at r from its predecessor in a frame turning at ω.
    let mut point_acceleration: Vec<Vector> = Vec::new();
    for (k, point) in model.points.iter().enumerate() {
        let a = match point.from {
            None => without_accelerations(&ground_rate(&kin.velocity[k])),
            Some(from) => {
                let arm = algebra.reduce_vector(&add(&kin.position[k], &kin.position[from].clone().map(|c| -c)));
                let arm = stage_vector(&mut definitions, &format!("arm_{k}"), arm);
                let omega =
                    kin.angular_velocity[point.frame].as_ref().expect("points are in frames below the heading frame");
                let alpha =
                    stage_vector(&mut definitions, &format!("alpha_{k}"), without_accelerations(&ground_rate(omega)));
                let omega = stage_vector(&mut definitions, &format!("point_omega_{k}"), omega.clone());
                let whirl =
                    stage_vector(&mut definitions, &format!("whirl_{k}"), algebra.reduce_vector(&cross(&omega, &arm)));
                algebra
                    .reduce_vector(&add(&point_acceleration[from], &add(&cross(&alpha, &arm), &cross(&omega, &whirl))))
            }
        };
        point_acceleration.push(stage_vector(&mut definitions, &format!("a_{k}"), a));
    }

    let g = var(symbols.parameter[&model.gravity]);
    let mut mass_matrix = vec![vec![int(0); n]; n];
    let mut forcing = dynamics.applied.clone();
    let partial = |v: &Vector, u: Symbol| algebra.reduce_vector(&v.clone().map(|c| c.derivative(u)));
    for (b, body) in dynamics.bodies.iter().enumerate() {
        let mut v_r = Vec::new();
        let mut w_r = Vec::new();
        let mut iw_r = Vec::new();
        for (r, &u) in speeds.iter().enumerate() {
            v_r.push(stage_vector(&mut definitions, &format!("v_{b}_{r}"), partial(&body.velocity, u)));
            let w = stage_vector(&mut definitions, &format!("w_{b}_{r}"), partial(&body.angular_velocity, u));
            iw_r.push(stage_vector(
                &mut definitions,
                &format!("iw_{b}_{r}"),
                algebra.reduce_vector(&apply(&body.inertia, &w)),
            ));
            w_r.push(w);
        }
        let acceleration = &point_acceleration[body.centre];
        let load: Vector = [0, 1, 2].map(|k| &body.mass * (&g * &kin.down[k] - &acceleration[k]));
        let load = stage_vector(&mut definitions, &format!("load_{b}"), algebra.reduce_vector(&load));
        // Ḣ⁰ = I (dω/dt)⁰ + Ω × (I ω), ω and its rate in the components of the frame (rate Ω)
        // where I is constant.
        let omega = stage_vector(&mut definitions, &format!("omega_{b}"), body.angular_velocity.clone());
        let omega_rate = stage_vector(
            &mut definitions,
            &format!("omega_rate_{b}"),
            without_accelerations(&calculus.d_dt_vector(&body.angular_velocity)),
        );
        let frame_rate = stage_vector(&mut definitions, &format!("frame_rate_{b}"), body.frame_rate.clone());
        let momentum = stage_vector(
            &mut definitions,
            &format!("momentum_{b}"),
            algebra.reduce_vector(&apply(&body.inertia, &omega)),
        );
        let momentum_rate = stage_vector(
            &mut definitions,
            &format!("hdot_{b}"),
            algebra.reduce_vector(&add(&apply(&body.inertia, &omega_rate), &cross(&frame_rate, &momentum))),
        );
        for r in 0..n {
            for s in 0..n {
                let entry = &body.mass * dot(&v_r[r], &v_r[s]) + dot(&w_r[r], &iw_r[s]);
                mass_matrix[r][s] = algebra.reduce(&(&mass_matrix[r][s] + entry));
            }
            forcing[r] = algebra.reduce(&(&forcing[r] + dot(&v_r[r], &load) - dot(&w_r[r], &momentum_rate)));
        }
    }

    // Column r of A is the contact material point's partial velocity: v_c,r + ω_r × r.
    let mut constraint_matrix: Vec<Vec<Atom>> = Vec::new();
    let mut contact_arms = Vec::new();
    for (k, contact) in dynamics.contacts.iter().enumerate() {
        let arm = stage_vector(&mut definitions, &format!("contact_arm_{k}"), contact.arm.clone());
        contact_arms.push(arm.clone());
        let mut rows = vec![Vec::new(), Vec::new(), Vec::new()];
        for (r, &u) in speeds.iter().enumerate() {
            let centre = partial(&kin.velocity[contact.centre], u);
            let centre = stage_vector(&mut definitions, &format!("contact_v_{k}_{r}"), centre);
            let spin =
                stage_vector(&mut definitions, &format!("contact_w_{k}_{r}"), partial(&contact.angular_velocity, u));
            let column = algebra.reduce_vector(&add(&centre, &cross(&spin, &arm)));
            for (row, entry) in rows.iter_mut().zip(column) {
                row.push(entry);
            }
        }
        constraint_matrix.extend(rows);
    }

    // With A u = 0 holding, the constraints' rate is the rate of the contact material point's
    // velocity v_c + ω × r: b = a⁰_c + α⁰ × r + ω × ṙ, with ṙ the rate of the arm r.
    let mut constraint_bias = Vec::new();
    for (k, contact) in dynamics.contacts.iter().enumerate() {
        let omega = stage_vector(&mut definitions, &format!("contact_omega_{k}"), contact.angular_velocity.clone());
        let alpha = stage_vector(
            &mut definitions,
            &format!("contact_alpha_{k}"),
            without_accelerations(&ground_rate(&contact.angular_velocity)),
        );
        let arm = &contact_arms[k];
        let arm_rate = arm_rate(&mut definitions, &format!("contact_{k}"), model, symbols, algebra, kin, contact.wheel);
        let rate = add(&point_acceleration[contact.centre], &add(&cross(&alpha, arm), &cross(&omega, &arm_rate)));
        constraint_bias.extend(algebra.reduce_vector(&rate));
    }

    // The root contact point as a geometric point: the wheel centre's velocity minus the
    // rate of the centre-to-contact arm (taken in the working frame, which turns).
    let root = model.wheels.iter().position(|w| w.contact == Contact::Root).expect("validated: one root wheel");
    let arm_rate = arm_rate(&mut definitions, "root", model, symbols, algebra, kin, root);
    let contact_working = add(&kin.velocity[model.wheels[root].centre], &arm_rate);
    let contact_velocity = algebra.reduce_vector(&apply(&kin.heading, &contact_working));

    let holonomic_jacobian = dynamics
        .holonomic
        .iter()
        .map(|h| {
            model
                .coordinates
                .iter()
                .map(|c| if c.role == Role::Ignorable { int(0) } else { calculus.d_dq(h, &c.name) })
                .collect()
        })
        .collect();

    let mut potential_energy = int(0);
    for body in &dynamics.bodies {
        potential_energy -= &body.mass * &g * dot(&kin.position[body.centre], &kin.down);
    }
    for spring in &model.joint_springs {
        let q = var(symbols.coordinate[&model.coordinates[spring.coordinate].name]);
        potential_energy += Atom::num((1, 2)) * var(symbols.parameter[&spring.stiffness]) * q.pow(int(2));
    }
    let potential_energy = algebra.reduce(&potential_energy);
    let mut kinetic_energy = int(0);
    for (row, &u_r) in mass_matrix.iter().zip(&speeds) {
        for (m, &u_s) in row.iter().zip(&speeds) {
            kinetic_energy += Atom::num((1, 2)) * var(u_r) * var(u_s) * m;
        }
    }

    let steady_speeds = model
        .independent_speeds
        .iter()
        .map(|s| match model.linearisation.equilibrium_speeds.iter().find(|(name, _)| name == s) {
            Some((_, e)) => {
                parse_expression(&e.text, symbols).map_err(|m| fail(format!("equilibrium speed `{s}`: {m}")))
            }
            None => Ok(int(0)),
        })
        .collect::<Result<Vec<_>, _>>()?;

    let positions = model
        .bodies
        .iter()
        .map(|b| b.mass_centre)
        .chain(model.wheels.iter().map(|w| w.centre))
        .map(|point| algebra.reduce_vector(&kin.position[point]))
        .collect();

    Ok(NonlinearForm {
        definitions,
        mass_matrix,
        forcing,
        constraint_matrix,
        constraint_bias,
        contact_velocity,
        holonomic: dynamics.holonomic.clone(),
        holonomic_jacobian,
        potential_energy,
        kinetic_energy,
        steady_speeds,
        positions,
    })
}
