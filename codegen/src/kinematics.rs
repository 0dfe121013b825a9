//! Frames and points: orientations, angular velocities, positions and velocities, all in
//! components of the working frame (the heading frame: the deepest frame rotated only by
//! ignorable coordinates about the downward vertical). Ignorable coordinates therefore
//! never appear; their rates enter through the working frame's angular velocity.

use model_spec::ir::{AngleSource, Axis, Contact, Model, Role};
use symbolica::atom::{Atom, AtomCore};

use crate::GenerateError;
use crate::algebra::*;
use crate::symbols::Symbols;

/// A quantity 1/√(radicand) that has no polynomial form, kept as a symbol.
pub struct InverseRoot {
    pub symbol: Symbol,
    pub radicand: Atom,
}

/// One rolling wheel's contact with the ground.
pub struct WheelContact {
    /// Contact point relative to the wheel centre: radius · inverse_norm · (n − (a·n) a).
    pub centre_to_contact: Vector,
    /// The axle direction a, in working components.
    pub axle: Vector,
    /// 1/√(1 − (a·n)²), n the downward vertical.
    pub inverse_norm: Atom,
}

pub struct Kinematics {
    pub working_frame: usize,
    /// The working frame's components → ground components (rotations by the ignorable
    /// coordinates about the downward vertical).
    pub heading: Matrix,
    /// Per frame (descendants of the working frame, and itself): its components → working
    /// components. `None` for the frames above.
    pub rotation: Vec<Option<Matrix>>,
    /// Per frame, angular velocity in working components (`None` above the working frame).
    pub angular_velocity: Vec<Option<Vector>>,
    /// Per point, position relative to the root wheel's contact point.
    pub position: Vec<Vector>,
    /// Per point, velocity.
    pub velocity: Vec<Vector>,
    /// Per wheel, angular velocity.
    pub wheel_angular_velocity: Vec<Vector>,
    /// Per wheel, its contact geometry.
    pub wheel_contact: Vec<WheelContact>,
    /// The downward vertical in working components.
    pub down: Vector,
    pub inverse_roots: Vec<InverseRoot>,
}

fn rotation_about(axis: Axis, sin: &Atom, cos: &Atom) -> Matrix {
    let (o, l) = (int(0), int(1));
    match axis {
        Axis::X => [[l, o.clone(), o.clone()], [o.clone(), cos.clone(), -sin], [o, sin.clone(), cos.clone()]],
        Axis::Y => [[cos.clone(), o.clone(), sin.clone()], [o.clone(), l, o.clone()], [-sin, o, cos.clone()]],
        Axis::Z => [[cos.clone(), -sin, o.clone()], [sin.clone(), cos.clone(), o.clone()], [o.clone(), o, l]],
    }
}

impl Kinematics {
    pub fn new(model: &Model, symbols: &Symbols, algebra: &Algebra) -> Result<Self, GenerateError> {
        let fail = |message: String| GenerateError::new(model, message);
        let role_of = |name: &str| model.coordinates.iter().find(|c| c.name == name).map(|c| c.role);

        // Descend from the ground through frames rotated by ignorable coordinates.
        let mut working = 0;
        let mut heading_rates = Vec::new();
        let mut heading = identity();
        loop {
            let children: Vec<usize> = (0..model.frames.len())
                .filter(|&f| model.frames[f].parent == Some(working))
                .filter(|&f| matches!(&model.frames[f].angle, Some(a) if matches!(&a.source, AngleSource::Coordinate(c) if role_of(c) == Some(Role::Ignorable))))
                .collect();
            match children.as_slice() {
                [] => break,
                [f] => {
                    let frame = &model.frames[*f];
                    if frame.axis != model.down {
                        return Err(fail(format!(
                            "frame `{}` is rotated by an ignorable coordinate about an axis other than the ground's downward axis",
                            frame.name
                        )));
                    }
                    let angle = frame.angle.as_ref().expect("filtered on angle");
                    let AngleSource::Coordinate(c) = &angle.source else { unreachable!("filtered on coordinate") };
                    let speed = &model.coordinates[model.coordinate(c).expect("validated")].speed;
                    let rate = var(symbols.speed[speed]);
                    heading_rates.push(if angle.negated { -rate } else { rate });
                    let trig = symbols.trig[c];
                    let sin = if angle.negated { -var(trig.sin) } else { var(trig.sin) };
                    heading =
                        algebra.reduce_matrix(&matmul(&heading, &rotation_about(frame.axis, &sin, &var(trig.cos))));
                    working = *f;
                }
                _ => {
                    return Err(fail(format!(
                        "frame `{}` has more than one child rotated by an ignorable coordinate",
                        model.frames[working].name
                    )));
                }
            }
        }
        let down = unit_vector(model.down.index());
        let working_rate = scale(&Atom::add_many(heading_rates.iter().chain([int(0)].iter())), &down);

        let n = model.frames.len();
        let mut rotation: Vec<Option<Matrix>> = vec![None; n];
        let mut angular_velocity: Vec<Option<Vector>> = vec![None; n];
        rotation[working] = Some(identity());
        angular_velocity[working] = Some(working_rate);
        for f in 0..n {
            if f == working {
                continue;
            }
            let frame = &model.frames[f];
            let Some(parent) = frame.parent else { continue };
            let (Some(parent_rotation), Some(parent_rate)) =
                (rotation[parent].clone(), angular_velocity[parent].clone())
            else {
                continue;
            };
            let angle = frame.angle.as_ref().expect("every frame but the ground has an angle");
            let (name, rate) = match &angle.source {
                AngleSource::Coordinate(c) => {
                    let speed = &model.coordinates[model.coordinate(c).expect("validated")].speed;
                    (c, var(symbols.speed[speed]))
                }
                AngleSource::Parameter(p) => (p, int(0)),
            };
            let trig = symbols.trig[name];
            let sin = if angle.negated { -var(trig.sin) } else { var(trig.sin) };
            let rate = if angle.negated { -rate } else { rate };
            let axis_in_working = [0, 1, 2].map(|i| parent_rotation[i][frame.axis.index()].clone());
            rotation[f] = Some(
                algebra.reduce_matrix(&matmul(&parent_rotation, &rotation_about(frame.axis, &sin, &var(trig.cos)))),
            );
            angular_velocity[f] = Some(algebra.reduce_vector(&add(&parent_rate, &scale(&rate, &axis_in_working))));
        }
        for (f, r) in rotation.iter().enumerate() {
            let frame = &model.frames[f];
            if r.is_none() && f != 0 && !model.frame_chain(working).contains(&f) {
                return Err(fail(format!(
                    "frame `{}` does not descend from the heading frame `{}`",
                    frame.name, model.frames[working].name
                )));
            }
        }
        let frame_rotation = |f: usize| -> Result<&Matrix, GenerateError> {
            rotation[f].as_ref().ok_or_else(|| {
                fail(format!(
                    "frame `{}` is above the heading frame: points, bodies and wheels must be in frames below it",
                    model.frames[f].name
                ))
            })
        };

        let mut inverse_roots = Vec::new();
        let mut wheel_angular_velocity = Vec::new();
        let mut wheel_contact = Vec::new();
        for wheel in &model.wheels {
            let carrier = frame_rotation(wheel.carrier)?;
            let axle = [0, 1, 2].map(|i| carrier[i][wheel.spin_axis.index()].clone());
            let spin_speed = &model.coordinates[wheel.angle].speed;
            let carrier_rate = angular_velocity[wheel.carrier].clone().expect("carrier has a rotation");
            wheel_angular_velocity
                .push(algebra.reduce_vector(&add(&carrier_rate, &scale(&var(symbols.speed[spin_speed]), &axle))));
            // The contact point is the lowest point of the wheel's rim:
            // centre + r (n − (a·n) a) / √(1 − (a·n)²), n the downward vertical, a the axle.
            let a_dot_n = algebra.reduce(&dot(&axle, &down));
            let radicand = algebra.reduce(&(int(1) - a_dot_n.pow(int(2))));
            let inverse_norm = match perfect_square_cosine(&radicand, symbols) {
                Some(cos) => var(cos).pow(int(-1)),
                None => {
                    let s = symbol(&format!("inverse_norm_{}", wheel.name));
                    inverse_roots.push(InverseRoot { symbol: s, radicand: radicand.clone() });
                    var(s)
                }
            };
            let radius = var(symbols.parameter[&wheel.radius]);
            let towards_ground = [0, 1, 2].map(|i| &down[i] - &a_dot_n * &axle[i]);
            wheel_contact.push(WheelContact {
                centre_to_contact: algebra.reduce_vector(&scale(&(radius * &inverse_norm), &towards_ground)),
                axle,
                inverse_norm,
            });
        }

        // Points, from the root wheel's centre: position relative to the root contact,
        // velocity with rolling built in (v = ω × (centre − contact)).
        let root = model.wheels.iter().position(|w| w.contact == Contact::Root).expect("validated: one root wheel");
        let mut position: Vec<Vector> = Vec::new();
        let mut velocity: Vec<Vector> = Vec::new();
        for point in &model.points {
            let (p, v) = match point.from {
                None => {
                    let contact_to_centre = wheel_contact[root].centre_to_contact.clone().map(|c| -c);
                    let v = cross(&wheel_angular_velocity[root], &contact_to_centre);
                    (contact_to_centre, v)
                }
                Some(from) => {
                    let offset = point.offset.clone().map(|e| crate::expression::parse_expression(&e.text, symbols));
                    let offset = offset
                        .into_iter()
                        .collect::<Result<Vec<_>, _>>()
                        .map_err(|e| fail(format!("point `{}`: {e}", point.name)))?;
                    let arm =
                        apply(frame_rotation(point.frame)?, &[offset[0].clone(), offset[1].clone(), offset[2].clone()]);
                    let rate = angular_velocity[point.frame].as_ref().expect("frame has a rotation");
                    (add(&position[from], &arm), add(&velocity[from], &cross(rate, &arm)))
                }
            };
            position.push(algebra.reduce_vector(&p));
            velocity.push(algebra.reduce_vector(&v));
        }

        Ok(Self {
            working_frame: working,
            heading,
            rotation,
            angular_velocity,
            position,
            velocity,
            wheel_angular_velocity,
            wheel_contact,
            down,
            inverse_roots,
        })
    }
}

/// `Some(cos)` when the radicand is exactly cos², so that its root is cos (for angles below
/// 90°, as for a wheel carrier tilted by lean alone).
fn perfect_square_cosine(radicand: &Atom, symbols: &Symbols) -> Option<Symbol> {
    symbols.trig.values().map(|t| t.cos).find(|&c| (radicand - var(c).pow(int(2))).expand().is_zero())
}
