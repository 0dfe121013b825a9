//! A rider as one rigid body joined to the bicycle's rear frame.
//!
//! BicycleParameters gives a rider (e.g. `riders/Jason/Parameters/JasonBrowserBenchmark.txt`)
//! as body `B` in the frame of the bicycle it sits on: mass, centre of mass and inertia
//! tensor about it. Rider and rear frame combine into one body with the total mass, the
//! combined centre of mass and both inertias moved there by the parallel-axis theorem.

use super::{Body, ParamError, ParameterSet};

/// The keys of a BicycleParameters rider file (SI units, benchmark axes).
pub const RIDER_PARAMETERS: [&str; 8] = ["mB", "xB", "yB", "zB", "IBxx", "IByy", "IBzz", "IBxz"];

/// Largest lateral offset (m) of a rider's centre of mass taken as lying in the plane of
/// symmetry. The riders come from a human body model whose posture round-off leaves
/// offsets of tens of nanometres (Jason on Rigid: yB = 2.8e-8 m), far below what moves
/// the dynamics; an offset of a micrometre or more is a rider leaning to one side.
const RIDER_LATERAL_TOLERANCE: f64 = 1e-6;

/// Mass properties of a body symmetric about the x–z plane (benchmark axes: x forward,
/// z down): mass (kg), centre of mass (m) and inertia tensor entries about it (kg m²),
/// `ixz` being the tensor's off-diagonal entry −∫ x z dm as in the benchmark's IBxz.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PlanarBody {
    /// Mass (kg).
    pub mass: f64,
    /// Forward coordinate of the centre of mass from the rear contact point (m).
    pub x: f64,
    /// Downward coordinate of the centre of mass from the rear contact point (m); negative
    /// above the ground.
    pub z: f64,
    /// Moment of inertia about the x axis through the centre of mass (kg m²).
    pub ixx: f64,
    /// Moment of inertia about the y axis through the centre of mass (kg m²).
    pub iyy: f64,
    /// Moment of inertia about the z axis through the centre of mass (kg m²).
    pub izz: f64,
    /// Product of inertia, the tensor's x–z entry −∫ x z dm about the centre of mass (kg m²).
    pub ixz: f64,
}

/// A body's mass properties with their standard uncertainties, when the source gave any
/// (a quantity without one then counts as exact).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MeasuredBody {
    /// The measured values.
    pub value: PlanarBody,
    /// The standard uncertainty of each value (0 for a value given without one), or `None`
    /// when the source gave no uncertainty at all.
    pub sigma: Option<PlanarBody>,
}

impl PlanarBody {
    fn to_array(self) -> [f64; 7] {
        [self.mass, self.x, self.z, self.ixx, self.iyy, self.izz, self.ixz]
    }

    fn from_array([mass, x, z, ixx, iyy, izz, ixz]: [f64; 7]) -> Self {
        PlanarBody { mass, x, z, ixx, iyy, izz, ixz }
    }
}

/// The parameter names of body `letter`, in [`PlanarBody::to_array`] order.
fn keys(letter: char) -> [String; 7] {
    [
        format!("m{letter}"),
        format!("x{letter}"),
        format!("z{letter}"),
        format!("I{letter}xx"),
        format!("I{letter}yy"),
        format!("I{letter}zz"),
        format!("I{letter}xz"),
    ]
}

impl MeasuredBody {
    /// Body `letter` of `set`.
    pub fn from_set(set: &ParameterSet, letter: char) -> Result<Self, ParamError> {
        let keys = keys(letter);
        let missing: Vec<String> = keys.iter().filter(|key| set.get(key).is_none()).cloned().collect();
        if !missing.is_empty() {
            return Err(ParamError::MissingKeys { source: set.source.clone(), missing });
        }
        let value = keys.each_ref().map(|key| set.get(key).unwrap_or_default());
        let has_sigma = keys.iter().any(|key| set.uncertainty(key).is_some());
        let sigma = keys.each_ref().map(|key| set.uncertainty(key).unwrap_or_default());
        Ok(MeasuredBody {
            value: PlanarBody::from_array(value),
            sigma: has_sigma.then(|| PlanarBody::from_array(sigma)),
        })
    }

    /// Writes the body into `set` as body `letter`.
    pub fn write_to(&self, set: &mut ParameterSet, letter: char) {
        for (index, key) in keys(letter).into_iter().enumerate() {
            set.set(key.clone(), self.value.to_array()[index]);
            if let Some(sigma) = self.sigma {
                set.set_uncertainty(key, sigma.to_array()[index]);
            }
        }
    }
}

/// The one rigid body that `a` and `b` make when joined. Uncertainties propagate to first
/// order, taking all inputs as independent.
pub fn combine(a: &MeasuredBody, b: &MeasuredBody) -> MeasuredBody {
    let (va, vb) = (a.value, b.value);
    let (sa, sb) = (a.sigma.unwrap_or_default(), b.sigma.unwrap_or_default());
    let mass = va.mass + vb.mass;
    // About the common centre of mass, Σ mᵢ dᵢ dᵢᵀ = μ Δ Δᵀ with Δ the offset between the
    // two centres and μ the reduced mass; ∂μ/∂ma = (mb/m)², ∂μ/∂mb = (ma/m)².
    let reduced = va.mass * vb.mass / mass;
    let (dx, dz) = (va.x - vb.x, va.z - vb.z);

    let centre = |pa: f64, pb: f64, spa: f64, spb: f64| {
        let offset = pa - pb;
        let value = (va.mass * pa + vb.mass * pb) / mass;
        let sigma = root_sum_square([
            va.mass / mass * spa,
            vb.mass / mass * spb,
            vb.mass * offset / (mass * mass) * sa.mass,
            va.mass * offset / (mass * mass) * sb.mass,
        ]);
        (value, sigma)
    };
    // An entry I = Ia + Ib + μ q(Δx, Δz), with the partial derivatives of q.
    let inertia = |ia: f64, ib: f64, sia: f64, sib: f64, q: f64, dq_ddx: f64, dq_ddz: f64| {
        let value = ia + ib + reduced * q;
        let sigma = root_sum_square([
            sia,
            sib,
            (vb.mass / mass).powi(2) * q * sa.mass,
            (va.mass / mass).powi(2) * q * sb.mass,
            reduced * dq_ddx * sa.x,
            reduced * dq_ddx * sb.x,
            reduced * dq_ddz * sa.z,
            reduced * dq_ddz * sb.z,
        ]);
        (value, sigma)
    };

    let (x, sx) = centre(va.x, vb.x, sa.x, sb.x);
    let (z, sz) = centre(va.z, vb.z, sa.z, sb.z);
    let (ixx, sixx) = inertia(va.ixx, vb.ixx, sa.ixx, sb.ixx, dz * dz, 0.0, 2.0 * dz);
    let (iyy, siyy) = inertia(va.iyy, vb.iyy, sa.iyy, sb.iyy, dx * dx + dz * dz, 2.0 * dx, 2.0 * dz);
    let (izz, sizz) = inertia(va.izz, vb.izz, sa.izz, sb.izz, dx * dx, 2.0 * dx, 0.0);
    // The off-diagonal entry's parallel-axis term is −m dx dz.
    let (ixz, sixz) = inertia(va.ixz, vb.ixz, sa.ixz, sb.ixz, -dx * dz, -dz, -dx);
    MeasuredBody {
        value: PlanarBody { mass, x, z, ixx, iyy, izz, ixz },
        sigma: (a.sigma.is_some() || b.sigma.is_some()).then(|| PlanarBody {
            mass: sa.mass.hypot(sb.mass),
            x: sx,
            z: sz,
            ixx: sixx,
            iyy: siyy,
            izz: sizz,
            ixz: sixz,
        }),
    }
}

fn root_sum_square<const N: usize>(terms: [f64; N]) -> f64 {
    terms.iter().map(|term| term * term).sum::<f64>().sqrt()
}

/// `bicycle` with `rider` (a set with the keys of [`RIDER_PARAMETERS`]; `yB` optional)
/// joined to its rear frame.
pub fn add_rider(bicycle: &ParameterSet, rider: &ParameterSet) -> Result<ParameterSet, ParamError> {
    if let Some(lateral) = rider.get("yB")
        && lateral.abs() > RIDER_LATERAL_TOLERANCE
    {
        return Err(ParamError::Invalid {
            source: rider.source.clone(),
            parameter: "yB".to_string(),
            value: lateral,
            expected: format!(
                "the rider's centre of mass must lie in the bicycle's plane of symmetry (|yB| ≤ {RIDER_LATERAL_TOLERANCE} m)"
            ),
        });
    }
    let letter = Body::RearFrame.letter();
    let combined = combine(&MeasuredBody::from_set(bicycle, letter)?, &MeasuredBody::from_set(rider, letter)?);
    let mut with_rider = bicycle.clone();
    with_rider.source = format!("{} with rider {}", bicycle.source, rider.source);
    combined.write_to(&mut with_rider, letter);
    Ok(with_rider)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn exact(value: PlanarBody) -> MeasuredBody {
        MeasuredBody { value, sigma: None }
    }

    fn point_mass(mass: f64, x: f64, z: f64) -> PlanarBody {
        PlanarBody { mass, x, z, ..PlanarBody::default() }
    }

    const FRAME: PlanarBody =
        PlanarBody { mass: 9.86, x: 0.276, z: -0.538, ixx: 0.53, iyy: 1.32, izz: 0.757, ixz: -0.116 };
    const RIDER: PlanarBody =
        PlanarBody { mass: 72.0, x: 0.2909, z: -1.1091, ixx: 7.9985, iyy: 8.0689, izz: 2.3624, ixz: -1.9272 };

    #[test]
    fn two_point_masses() {
        // 1 kg at the origin and 3 kg at (4, −2): centre (3, −1.5); offsets (−3, 1.5) and
        // (1, −0.5); Ixx = Σ m dz² = 3, Izz = Σ m dx² = 12, Ixz = −Σ m dx dz = 6.
        let body = combine(&exact(point_mass(1.0, 0.0, 0.0)), &exact(point_mass(3.0, 4.0, -2.0))).value;
        let expected = PlanarBody { mass: 4.0, x: 3.0, z: -1.5, ixx: 3.0, iyy: 15.0, izz: 12.0, ixz: 6.0 };
        for (got, want) in body.to_array().into_iter().zip(expected.to_array()) {
            assert_relative_eq!(got, want, max_relative = 1e-15);
        }
    }

    /// Mass, first moment and the inertia tensor about the origin are additive.
    #[test]
    fn conserves_mass_first_moment_and_inertia_about_the_origin() {
        let about_origin = |b: PlanarBody| {
            [
                b.mass,
                b.mass * b.x,
                b.mass * b.z,
                b.ixx + b.mass * b.z * b.z,
                b.iyy + b.mass * (b.x * b.x + b.z * b.z),
                b.izz + b.mass * b.x * b.x,
                b.ixz - b.mass * b.x * b.z,
            ]
        };
        let combined = about_origin(combine(&exact(FRAME), &exact(RIDER)).value);
        let parts: Vec<f64> = about_origin(FRAME).iter().zip(about_origin(RIDER)).map(|(a, b)| a + b).collect();
        for (got, want) in combined.into_iter().zip(parts) {
            assert_relative_eq!(got, want, max_relative = 1e-14);
        }
    }

    /// Each input's uncertainty alone propagates as |∂output/∂input|·σ; the derivative is
    /// checked against a central difference.
    #[test]
    fn uncertainties_propagate_to_first_order() {
        let inputs: Vec<f64> = FRAME.to_array().into_iter().chain(RIDER.to_array()).collect();
        let combined = |p: &[f64]| {
            let body = |range: std::ops::Range<usize>| {
                PlanarBody::from_array(p[range].try_into().expect("seven mass properties"))
            };
            combine(&exact(body(0..7)), &exact(body(7..14))).value.to_array()
        };
        for input in 0..inputs.len() {
            let sigma = 1e-3;
            let mut sigmas = [PlanarBody::default(); 2];
            let mut one_sigma = [0.0; 7];
            one_sigma[input % 7] = sigma;
            sigmas[input / 7] = PlanarBody::from_array(one_sigma);
            let propagated = combine(
                &MeasuredBody { value: FRAME, sigma: Some(sigmas[0]) },
                &MeasuredBody { value: RIDER, sigma: Some(sigmas[1]) },
            )
            .sigma
            .expect("inputs have uncertainties");

            let step = 1e-6 * inputs[input].abs().max(1.0);
            let (mut up, mut down) = (inputs.clone(), inputs.clone());
            up[input] += step;
            down[input] -= step;
            let (high, low) = (combined(&up), combined(&down));
            for output in 0..7 {
                let derivative = (high[output] - low[output]) / (2.0 * step);
                assert_relative_eq!(
                    propagated.to_array()[output],
                    derivative.abs() * sigma,
                    epsilon = 1e-12,
                    max_relative = 1e-6
                );
            }
        }
    }

    #[test]
    fn no_uncertainty_in_gives_none_out() {
        assert_eq!(combine(&exact(FRAME), &exact(RIDER)).sigma, None);
    }

    fn set_of(source: &str, body: PlanarBody) -> ParameterSet {
        let mut set = ParameterSet::new(source);
        exact(body).write_to(&mut set, 'B');
        set
    }

    #[test]
    fn rider_joins_the_rear_frame_and_nothing_else() {
        let mut bicycle = set_of("bicycle", FRAME);
        bicycle.set("mH", 4.0);
        let rider = set_of("rider", RIDER);
        let with_rider = add_rider(&bicycle, &rider).unwrap();
        assert_eq!(with_rider.get("mB"), Some(FRAME.mass + RIDER.mass));
        assert_eq!(with_rider.get("mH"), Some(4.0));
        assert_eq!(with_rider.iter().count(), bicycle.iter().count());
    }

    #[test]
    fn rider_off_the_plane_of_symmetry_is_refused() {
        let bicycle = set_of("bicycle", FRAME);
        let mut rider = set_of("rider", RIDER);
        rider.set("yB", 2.8e-8);
        assert!(add_rider(&bicycle, &rider).is_ok());
        rider.set("yB", 0.01);
        let message = add_rider(&bicycle, &rider).unwrap_err().to_string();
        assert!(message.starts_with("rider: yB = 0.01:") && message.contains("plane of symmetry"), "{message}");
    }

    #[test]
    fn missing_rear_frame_keys_are_listed() {
        let mut rider = set_of("rider", RIDER);
        rider.remove("IBxz");
        rider.remove("zB");
        let error = add_rider(&set_of("bicycle", FRAME), &rider).unwrap_err();
        assert!(matches!(error, ParamError::MissingKeys { ref missing, .. } if *missing == ["zB", "IBxz"]), "{error}");
    }
}
