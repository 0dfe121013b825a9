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

/// The positions of the bodies' mass centres, then the wheels' centres, relative to the root
/// contact point, with every coordinate zero.
fn reference_positions(model: &Model, p: &[f64]) -> Vec<[f64; 3]> {
    let n = &model.nonlinear;
    let q = vec![0.0; n.coordinates.len()];
    let mut flat = vec![0.0; 3 * (model.bodies.len() + model.wheels.len())];
    (n.positions_into)(p, &q, &mut flat);
    flat.chunks(3).map(|c| [c[0], c[1], c[2]]).collect()
}

/// The first body whose mass centre is on or below the ground, or two wheels that overlap.
pub(super) fn check(model: &Model, p: &[f64]) -> Result<(), Misplaced> {
    let positions = reference_positions(model, p);
    let down = model.nonlinear.down;
    let (bodies, wheels) = positions.split_at(model.bodies.len());
    for (k, (body, position)) in model.bodies.iter().zip(bodies).enumerate() {
        let depth = position[down];
        if depth >= 0.0 {
            let parameter =
                most_lowering(model, p, body.mass_centre_parameters, |x| reference_positions(model, x)[k][down])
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
        for (b, bt) in model.wheels.iter().zip(wheels).skip(i + 1) {
            let distance = (0..3).map(|k| (at[k] - bt[k]).powi(2)).sum::<f64>().sqrt();
            let (ra, rb) = (value(model, p, a.radius), value(model, p, b.radius));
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

fn value(model: &Model, p: &[f64], name: &str) -> f64 {
    p[model.parameters.iter().position(|x| x.name == name).expect("a parameter of the model")]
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
