//! Where a parameter set puts the bodies in the reference configuration (every coordinate
//! zero: upright, straight ahead), from the model's generated positions: every body's mass
//! centre above the ground, and no two wheels overlapping. Both are impossible for a real
//! bicycle, and typical of a slipped sign (z points down) or unit.

use crate::models::Model;

/// A parameter to blame, with what is expected of it.
pub(super) struct Misplaced {
    pub parameter: &'static str,
    pub expected: String,
}

/// Room on the stack for the reference positions of this many bodies and wheels, and as many
/// coordinates: more than any bicycle model has, so that a check allocates nothing.
const ON_STACK: usize = 16;

/// The positions of the bodies' mass centres, then the wheels' centres, relative to the root
/// contact point, with every coordinate zero, handed to `f`.
fn with_reference_positions<R>(model: &Model, p: &[f64], f: impl FnOnce(&[[f64; 3]]) -> R) -> R {
    let n = &model.nonlinear;
    let points = model.bodies.len() + model.wheels.len();
    let (q_stack, mut flat_stack) = ([0.0; ON_STACK], [[0.0; 3]; ON_STACK]);
    let (mut q_heap, mut flat_heap) = (Vec::new(), Vec::new());
    let q: &[f64] = if n.coordinates.len() <= ON_STACK {
        &q_stack[..n.coordinates.len()]
    } else {
        q_heap.resize(n.coordinates.len(), 0.0);
        &q_heap
    };
    let flat: &mut [[f64; 3]] = if points <= ON_STACK {
        &mut flat_stack[..points]
    } else {
        flat_heap.resize(points, [0.0; 3]);
        &mut flat_heap
    };
    (n.positions_into)(p, q, flat.as_flattened_mut());
    f(flat)
}

/// What the placement check reads of a model, resolved once: the index of each wheel's radius
/// in the parameter vector.
#[derive(Debug, Clone)]
pub(super) struct Layout {
    wheel_radii: Vec<usize>,
}

impl Layout {
    pub fn new(model: &Model) -> Self {
        let index =
            |name: &str| model.parameters.iter().position(|x| x.name == name).expect("a parameter of the model");
        Layout { wheel_radii: model.wheels.iter().map(|w| index(w.radius)).collect() }
    }

    /// The first body whose mass centre is on or below the ground, or two wheels that overlap.
    pub fn check(&self, model: &Model, p: &[f64]) -> Result<(), Misplaced> {
        with_reference_positions(model, p, |positions| self.check_positions(model, p, positions))
    }

    fn check_positions(&self, model: &Model, p: &[f64], positions: &[[f64; 3]]) -> Result<(), Misplaced> {
        let down = model.nonlinear.down;
        let (bodies, wheels) = positions.split_at(model.bodies.len());
        for (k, (body, position)) in model.bodies.iter().zip(bodies).enumerate() {
            let depth = position[down];
            if depth >= 0.0 {
                let parameter = most_lowering(model, p, body.mass_centre_parameters, |x| {
                    with_reference_positions(model, x, |positions| positions[k][down])
                })
                .unwrap_or(body.mass);
                return Err(Misplaced {
                    parameter,
                    expected: format!(
                        "the {} mass centre is {depth} m below the ground in the upright reference configuration \
                         ({}); it must be above the ground",
                        body.meaning,
                        direction(down)
                    ),
                });
            }
        }
        for (i, (a, at)) in model.wheels.iter().zip(wheels).enumerate() {
            for (j, (b, bt)) in model.wheels.iter().zip(wheels).enumerate().skip(i + 1) {
                let distance = (0..3).map(|k| (at[k] - bt[k]).powi(2)).sum::<f64>().sqrt();
                let (ra, rb) = (p[self.wheel_radii[i]], p[self.wheel_radii[j]]);
                if distance < ra + rb {
                    let parameter = if ra >= rb { a.radius } else { b.radius };
                    return Err(Misplaced {
                        parameter,
                        expected: format!(
                            "the {} and the {} overlap: their centres are {distance} m apart in the upright reference \
                             configuration, less than the sum of their radii {} + {} = {} m",
                            a.meaning,
                            b.meaning,
                            a.radius,
                            b.radius,
                            ra + rb
                        ),
                    });
                }
            }
        }
        Ok(())
    }
}

/// How the messages say which way is down.
fn direction(down: usize) -> String {
    format!("{} points down", ["x", "y", "z"][down])
}

/// Among `candidates`, the parameter whose increase moves `depth` down the most (the one the
/// mass centre's height depends on most), by central differences.
fn most_lowering(
    model: &Model,
    p: &[f64],
    candidates: &[&'static str],
    depth: impl Fn(&[f64]) -> f64,
) -> Option<&'static str> {
    let mut varied = p.to_vec();
    let slope = |varied: &mut Vec<f64>, k: usize| {
        let h = 1e-6 * p[k].abs().max(1.0);
        varied[k] = p[k] + h;
        let up = depth(varied);
        varied[k] = p[k] - h;
        let down = depth(varied);
        varied[k] = p[k];
        ((up - down) / (2.0 * h)).abs()
    };
    candidates
        .iter()
        .filter_map(|&name| model.parameters.iter().position(|x| x.name == name).map(|k| (name, k)))
        .map(|(name, k)| (name, slope(&mut varied, k)))
        .filter(|(_, s)| *s > 0.0)
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(name, _)| name)
}
