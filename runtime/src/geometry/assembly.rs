//! The four rigid bodies from their elements (spec §8) and their conversion to the
//! Meijaard et al. (2007) benchmark parameters (§9).

use nalgebra::{Matrix3, Vector3};

use super::elements::Element;
use super::input::{Input, Inputs};
use super::primitives::parallel_axis;
use crate::ParameterSet;
use crate::generated::whipple;
use crate::params::Body;

/// Gravitational acceleration of the benchmark convention (m/s²); the generator itself
/// has no gravity (spec §9).
const BENCHMARK_GRAVITY: f64 = 9.81;

/// One rigid body of the Whipple model in the generator frame G (origin at the rear
/// contact point, x forward, y to the rider's left, z up).
#[derive(Debug, Clone, PartialEq)]
pub struct BodySummary {
    /// `rear wheel`, `rear frame and rider`, `front frame` or `front wheel`.
    pub name: &'static str,
    /// Mass (kg).
    pub mass: f64,
    /// Centre of mass in G (m).
    pub centre_of_mass: [f64; 3],
    /// Inertia tensor about the centre of mass in G axes (kg·m², row by row): moments on
    /// the diagonal, minus the products of inertia off it.
    pub inertia: [[f64; 3]; 3],
}

/// A body summed from its elements.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct RigidBody {
    pub body: Body,
    /// kg.
    pub mass: f64,
    /// Centre of mass in G (m).
    pub centre: Vector3<f64>,
    /// Inertia about the centre of mass in G axes (kg·m²).
    pub inertia: Matrix3<f64>,
}

impl RigidBody {
    /// The sum of the elements of `body` about its centre of mass: masses add, the centre
    /// is the mass-weighted mean, and each element's inertia moves to the centre by the
    /// parallel-axis theorem. The element table gives every body an element of positive
    /// mass.
    pub fn assemble(body: Body, elements: &[Element]) -> Self {
        let members = || elements.iter().filter(move |element| element.body == body);
        let mass: f64 = members().map(|element| element.mass).sum();
        let centre = members().map(|element| element.mass * element.centre).sum::<Vector3<f64>>() / mass;
        let inertia =
            members().map(|element| element.inertia + parallel_axis(element.mass, &(element.centre - centre))).sum();
        Self { body, mass, centre, inertia }
    }

    pub fn summary(&self) -> BodySummary {
        BodySummary {
            name: match self.body {
                Body::RearWheel => "rear wheel",
                Body::RearFrame => "rear frame and rider",
                Body::FrontFrame => "front frame",
                Body::FrontWheel => "front wheel",
            },
            mass: self.mass,
            centre_of_mass: self.centre.into(),
            inertia: std::array::from_fn(|row| std::array::from_fn(|column| self.inertia[(row, column)])),
        }
    }
}

/// The benchmark parameters (spec §9), typed by the generated Whipple model's names: geometry
/// from the inputs, and each body's mass, centre and inertia turned into benchmark axes
/// (x forward, y right, z down), which is G turned 180° about x: p ↦ Q p, I ↦ Q I Q with
/// Q = diag(1, −1, −1).
pub(super) fn benchmark_parameters(bodies: &[RigidBody], inputs: &Inputs) -> whipple::Parameters {
    let zero = [0.0; whipple::PARAMETERS.len()];
    let mut p = whipple::Parameters::from_array(&zero);
    p.w = inputs[Input::Wheelbase];
    p.c = inputs[Input::Trail];
    p.lam = std::f64::consts::FRAC_PI_2 - inputs.radians(Input::HeadTubeAngle);
    p.rR = inputs.rear_wheel_radius();
    p.rF = inputs.front_wheel_radius();
    p.g = BENCHMARK_GRAVITY;
    let flip = Matrix3::from_diagonal(&Vector3::new(1.0, -1.0, -1.0));
    for body in bodies {
        let inertia = flip * body.inertia * flip;
        let (xx, yy, zz, xz) = (inertia[(0, 0)], inertia[(1, 1)], inertia[(2, 2)], inertia[(0, 2)]);
        let centre = flip * body.centre;
        let (m, x, z) = (body.mass, centre.x, centre.z);
        // The wheels are axisymmetric (Izz = Ixx) and centred on their hubs, which the wheel
        // radii already place.
        match body.body {
            Body::RearWheel => (p.mR, p.IRxx, p.IRyy) = (m, xx, yy),
            Body::FrontWheel => (p.mF, p.IFxx, p.IFyy) = (m, xx, yy),
            Body::RearFrame => (p.mB, p.xB, p.zB, p.IBxx, p.IByy, p.IBzz, p.IBxz) = (m, x, z, xx, yy, zz, xz),
            Body::FrontFrame => (p.mH, p.xH, p.zH, p.IHxx, p.IHyy, p.IHzz, p.IHxz) = (m, x, z, xx, yy, zz, xz),
        }
    }
    p
}

/// The benchmark parameters as a parameter set from `source`.
pub(super) fn parameter_set(p: &whipple::Parameters, source: &str) -> ParameterSet {
    let mut set = ParameterSet::new(source);
    for (parameter, value) in whipple::PARAMETERS.iter().zip(p.to_array()) {
        set.set_static(parameter.name, value);
    }
    set
}

#[cfg(test)]
mod tests {
    use approx::assert_relative_eq;

    use super::*;
    use crate::geometry::nominal;
    use crate::geometry::points::Points;
    use crate::geometry::test_support::assert_entries_near;
    use crate::params::BENCHMARK_PARAMETERS;

    fn nominal_elements_and_bodies() -> (Vec<Element>, Vec<RigidBody>) {
        let geometry = nominal();
        let points = Points::compute(&geometry.inputs).unwrap();
        let elements: Vec<Element> =
            geometry.elements.iter().map(|element| element.build(&geometry.inputs, &points).unwrap()).collect();
        let bodies = Body::ALL.into_iter().map(|body| RigidBody::assemble(body, &elements)).collect();
        (elements, bodies)
    }

    #[test]
    fn structural_invariants_hold() {
        let (_, bodies) = nominal_elements_and_bodies();
        let [rear_wheel, rear_frame, front_frame, front_wheel] = bodies.as_slice() else { panic!("four bodies") };
        let r_rear = nominal().inputs.rear_wheel_radius();
        let hub = |x: f64| Vector3::new(x, 0.0, r_rear);
        assert_entries_near(&rear_wheel.centre, &hub(0.0), 1e-15);
        assert_entries_near(&front_wheel.centre, &hub(nominal().inputs[Input::Wheelbase]), 1e-15);
        for wheel in [rear_wheel, front_wheel] {
            assert_eq!(wheel.inertia, Matrix3::from_diagonal(&wheel.inertia.diagonal()));
            assert_eq!(wheel.inertia[(0, 0)], wheel.inertia[(2, 2)]);
        }
        // The rear frame with the rider and the front frame are mirror-symmetric in y.
        for body in [rear_frame, front_frame] {
            assert!(body.centre.y.abs() < 1e-15, "{:?}: ȳ = {}", body.body, body.centre.y);
            for (row, column) in [(0, 1), (1, 2)] {
                assert!(body.inertia[(row, column)].abs() < 1e-15, "{:?}: J{row}{column} ≠ 0", body.body);
            }
        }
    }

    #[test]
    fn summing_about_the_origin_then_shifting_gives_the_same_tensors() {
        let (elements, bodies) = nominal_elements_and_bodies();
        for body in &bodies {
            let about_origin: Matrix3<f64> = elements
                .iter()
                .filter(|element| element.body == body.body)
                .map(|element| element.inertia + parallel_axis(element.mass, &element.centre))
                .sum();
            let shifted = about_origin - parallel_axis(body.mass, &body.centre);
            assert_entries_near(&shifted, &body.inertia, 1e-12);
        }
    }

    #[test]
    fn body_inertias_are_physical() {
        for body in nominal().bodies().unwrap() {
            let inertia = Matrix3::from_fn(|row, column| body.inertia[row][column]);
            assert!(body.mass > 0.0, "{}", body.name);
            assert_eq!(inertia, inertia.transpose(), "{}", body.name);
            let principal = inertia.symmetric_eigenvalues();
            let [a, b, c] = [principal[0], principal[1], principal[2]];
            assert!(a > 0.0 && b > 0.0 && c > 0.0, "{}: principal moments {principal}", body.name);
            assert!(a <= b + c && b <= c + a && c <= a + b, "{}: triangle inequality fails", body.name);
        }
    }

    /// Reference values: the bodies of `bike_inertia.m` (moorepants/MAE-223) for the
    /// nominal inputs, evaluated in double precision before its rotation of the front
    /// frame into steer-axis axes, converted as in spec §9.
    #[test]
    fn nominal_benchmark_parameters_match_the_original_algorithm() {
        let reference = [
            ("w", 1.0287),
            ("c", 0.0602),
            ("lam", 0.296705972839036),
            ("rR", 0.34925),
            ("rF", 0.34925),
            ("mR", 2.3294975),
            ("IRxx", 0.12579038990890623),
            ("IRyy", 0.25104237470812496),
            ("xB", 0.44290945764803075),
            ("zB", -1.04875166713642),
            ("mB", 72.86605234285513),
            ("IBxx", 8.349085533715463),
            ("IByy", 8.082572700825786),
            ("IBzz", 2.435104676890087),
            ("IBxz", 0.3606086824488417),
            ("xH", 0.8588283327907632),
            ("zH", -0.7471031162520412),
            ("mH", 1.286583304876715),
            ("IHxx", 0.06900816990947074),
            ("IHyy", 0.06940057373872738),
            ("IHzz", 0.023639442695369065),
            ("IHxz", -0.024845365701207055),
            ("mF", 2.9930725000000002),
            ("IFxx", 0.16162273486046874),
            ("IFyy", 0.322553695839375),
            ("g", 9.81),
        ];
        let set = nominal().benchmark_parameters().unwrap();
        let mut names: Vec<&str> = set.iter().map(|(name, _)| name).collect();
        let mut expected_names = BENCHMARK_PARAMETERS.to_vec();
        names.sort_unstable();
        expected_names.sort_unstable();
        assert_eq!(names, expected_names);
        for (name, value) in reference {
            assert_relative_eq!(set.get(name).unwrap(), value, max_relative = 1e-12);
        }
    }

    #[test]
    fn nominal_benchmark_parameters_follow_the_spec_definitions() {
        let geometry = nominal();
        let set = geometry.benchmark_parameters().unwrap();
        let value = |name| set.get(name).unwrap();
        assert_relative_eq!(value("lam"), (90.0_f64 - 73.0).to_radians(), epsilon = 1e-15);
        assert_eq!(value("rR"), 0.6985 / 2.0);
        assert_eq!(value("mR"), 6.67 * value("rR"));
        assert_eq!(value("mF"), 8.57 * value("rF"));
        // Torus with R = r − 0.0215 m: about a diameter m(4R² + 5a²)/8, about the axle m(R² + 3a²/4).
        let (mass, a) = (value("mF"), 0.0215);
        let centre_circle = value("rF") - a;
        assert_relative_eq!(
            value("IFxx"),
            mass / 8.0 * (4.0 * centre_circle.powi(2) + 5.0 * a * a),
            max_relative = 1e-15
        );
        assert_relative_eq!(value("IFyy"), mass * (centre_circle.powi(2) + 0.75 * a * a), max_relative = 1e-15);
        // Benchmark axes point down: both frames' centres have z < 0. The forward-leaning
        // torso makes IBxz positive, the parts along the backward-leaning steer axis make
        // IHxz negative, as for the benchmark bicycle.
        assert!(value("zB") < 0.0 && value("zH") < 0.0);
        assert!(value("IBxz") > 0.0 && value("IHxz") < 0.0);
        assert_eq!(set.source, "nominal-bicycle.toml");
    }

    #[test]
    fn the_rear_frame_carries_the_whole_rider() {
        let mass_of =
            |geometry: &crate::geometry::Geometry| geometry.benchmark_parameters().unwrap().get("mB").unwrap();
        let nominal = nominal();
        let heavier = nominal.with_input("rider.mass", 80.0).unwrap();
        assert_relative_eq!(mass_of(&heavier) - mass_of(&nominal), 10.0, max_relative = 1e-12);
    }
}
