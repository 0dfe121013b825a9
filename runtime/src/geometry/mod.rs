//! Physical parameters from frame geometry and rider dimensions, after J. K. Moore and
//! M. Hubbard, "Parametric Study of Bicycle Stability" (2008), §2.2.
//!
//! The bicycle and its rider are built from 24 simple solids (tubes, prisms, cylinders,
//! tori, a sphere) placed between 25 geometry points, summed into the four rigid bodies of
//! the Whipple model (rear wheel, rear frame with a rigid rider, front frame, front wheel)
//! and converted to the Meijaard et al. (2007) benchmark parameters: inputs → points →
//! elements → element inertias → bodies → benchmark parameters.
//!
//! The generator frame G has its origin at the rear contact point, x forward, y to the
//! rider's left and z up; the benchmark frame is G turned 180° about x.
//!
//! # Geometry files
//!
//! TOML, SI units (m, kg, kg/m³), angles in degrees; `data/nominal-bicycle.toml`
//! documents every field.
//!
//! * `[frame]`: wheel diameters, wheelbase, bottom bracket height, chain stay, seat tube
//!   angle and length, trail, head tube angle, fork length above the wheel radius, seat
//!   post, hub widths, handlebar width and reach, stem height, tube density.
//! * `[rider]`: thigh, calf, torso, upper and lower arm lengths, hunch angle, head radius
//!   and mass.
//! * `[study]` (optional): `varied`, the inputs a parametric study varies.
//! * `[[element]]`: the element table, one entry per solid: `id`, `name`, the point
//!   numbers `from` and `to`, `shape`, `body`, `local_y`, the dimensions of the shape and
//!   its `mass_rule` with its coefficient.
//!
//! Other tables (`[points]`, `[paper]`) are documentation and are not read.

mod assembly;
mod elements;
mod error;
mod input;
mod points;
mod primitives;

use std::path::Path;

use nalgebra::Vector3;

pub use assembly::BodySummary;
pub use error::{ChainFailure, GeometryError, GeometryErrorKind, Joint};
pub use points::GeometryWarning;

use crate::ParameterSet;
use crate::params::Body;
use assembly::RigidBody;
use elements::ElementSpec;
use error::Fault;
use input::{Document, Input, Inputs};
use points::Points;

/// The nominal bicycle and rider of Moore & Hubbard (2008), from `bike_inertia.m`.
const NOMINAL_FILE: &str = include_str!("../../data/nominal-bicycle.toml");
const NOMINAL_SOURCE: &str = "nominal-bicycle.toml";

/// The nominal bicycle and rider (a 1982 Schwinn LeTour with a 70 kg rider).
pub fn nominal() -> Geometry {
    Geometry::from_toml_str(NOMINAL_FILE, NOMINAL_SOURCE).expect("the embedded nominal geometry is valid")
}

/// The inputs and element table of one bicycle and rider. Every derived quantity (fork
/// offset, fork length, points, elements, bodies) is computed from the inputs on demand,
/// so a changed input changes everything that depends on it.
#[derive(Debug, Clone, PartialEq)]
pub struct Geometry {
    /// The name of the file the geometry was read from.
    file_name: String,
    inputs: Inputs,
    elements: Vec<ElementSpec>,
    /// The inputs a parametric study varies, from the optional `[study]` table.
    study: Vec<Input>,
}

/// Everything computed from a geometry.
struct Build {
    points: Points,
    bodies: Vec<RigidBody>,
}

impl Build {
    /// The points and bodies of `inputs` with the element table `elements`; an error names
    /// the geometry as [`Geometry::source`] does.
    fn new(file_name: &str, elements: &[ElementSpec], inputs: &Inputs) -> Result<Self, GeometryError> {
        let located = |fault: Fault| fault.located(&source_of(file_name, inputs));
        let points = Points::compute(inputs).map_err(|kind| located(Fault::from(kind)))?;
        let elements = elements
            .iter()
            .map(|element| element.build(inputs, &points))
            .collect::<Result<Vec<_>, _>>()
            .map_err(located)?;
        let bodies = Body::ALL.into_iter().map(|body| RigidBody::assemble(body, &elements)).collect();
        Ok(Build { points, bodies })
    }

    /// [`Geometry::warnings`]: the points', the inputs' and the element table's.
    fn warnings(&self, inputs: &Inputs, element_warnings: &[GeometryWarning]) -> Vec<GeometryWarning> {
        let implausible = inputs.implausible().into_iter().map(|message| GeometryWarning::Implausible { message });
        self.points.warnings().into_iter().chain(implausible).chain(element_warnings.iter().cloned()).collect()
    }
}

/// The file name, followed by the inputs set since reading it.
fn source_of(file_name: &str, inputs: &Inputs) -> String {
    let changes = inputs.changes();
    if changes.is_empty() { file_name.to_string() } else { format!("{file_name} with {}", changes.join(", ")) }
}

/// A geometry with some of its inputs set again and again ([`Geometry::overrides`]).
#[derive(Debug, Clone)]
pub struct Overrides {
    base: Geometry,
    inputs: Vec<Input>,
    element_warnings: Vec<GeometryWarning>,
}

impl Overrides {
    /// The benchmark parameters, in the generated Whipple model's order, and the warnings of
    /// the base geometry with the inputs set to `values` (one a key, in order): the errors and
    /// warnings of [`Geometry::with_input`] key by key, then [`Geometry::warnings`] and
    /// [`Geometry::benchmark_parameters`], from one build.
    pub fn benchmark_parameters(
        &self,
        values: &[f64],
    ) -> Result<([f64; generated::whipple::PARAMETERS.len()], Vec<GeometryWarning>), GeometryError> {
        let mut inputs = self.base.inputs.clone();
        for (&input, &value) in self.inputs.iter().zip(values) {
            inputs
                .set(input, value)
                .map_err(|kind| Fault::from(kind).located(&source_of(&self.base.file_name, &inputs)))?;
        }
        let build = Build::new(&self.base.file_name, &self.base.elements, &inputs)?;
        let warnings = build.warnings(&inputs, &self.element_warnings);
        Ok((assembly::benchmark_parameters(&build.bodies, &inputs).to_array(), warnings))
    }
}

impl Geometry {
    /// Reads a geometry file's text; `source_name` names it in messages. Checks each
    /// input's range and the element table; whether the inputs admit a geometry (§3.3) is
    /// checked when the bodies are built.
    pub fn from_toml_str(text: &str, source_name: &str) -> Result<Self, GeometryError> {
        Self::parse(text, source_name).map_err(|fault| fault.located(source_name))
    }

    /// Reads a geometry file.
    pub fn from_file(path: impl AsRef<Path>) -> Result<Self, GeometryError> {
        let path = path.as_ref();
        let source = path.display().to_string();
        let text = crate::input_file::read_to_string(path).map_err(|error| {
            Fault::from(GeometryErrorKind::Unreadable { message: error.to_string() }).located(&source)
        })?;
        Self::from_toml_str(&text, &source)
    }

    fn parse(text: &str, source: &str) -> Result<Self, Fault> {
        let mut document = Document::parse(text)?;
        let inputs = Inputs::read(text, &mut document)?;
        input::check_tables(text)?;
        let study = input::read_study(text, &mut document)?;
        input::check_points(text, &mut document, &points::POINT_NAMES)?;
        input::check_paper(text, &mut document, crate::analysis::MAX_SPEED)?;
        let elements = elements::read_table(text, &mut document)?;
        Ok(Self { file_name: source.to_string(), inputs, elements, study })
    }

    /// The file name, followed by the inputs set since reading it, e.g.
    /// `nominal-bicycle.toml with frame.trail = 0.08 m`.
    pub fn source(&self) -> String {
        source_of(&self.file_name, &self.inputs)
    }

    /// Every numeric input, as `table.key` (e.g. `frame.trail`, `rider.mass`), in file order.
    pub fn input_keys(&self) -> Vec<String> {
        Input::ALL.map(Input::qualified_key).to_vec()
    }

    /// The inputs that the file's `[study]` table lists as varied, as `table.key`.
    pub fn study_inputs(&self) -> Vec<String> {
        self.study.iter().map(|input| input.qualified_key()).collect()
    }

    /// The value of an input (SI units, angles in degrees); `key` is `table.key` or, as
    /// every key is unique, the bare key.
    pub fn get(&self, key: &str) -> Result<f64, GeometryError> {
        Ok(self.inputs[self.find_input(key)?])
    }

    /// A copy with one input changed (`key` as for [`Geometry::get`]). Everything derived
    /// is recomputed from the inputs as spec §10 describes: changing the front wheel
    /// diameter leaves the rear wheel as it is; the trail stays at its input value while
    /// the fork offset r_F cos α_H − c sin α_H and the fork length r_F + Δ_F follow the
    /// wheel and the head tube angle; the rear frame and the rider stay put while the front
    /// end, the handlebar and the arms move.
    pub fn with_input(&self, key: &str, value: f64) -> Result<Geometry, GeometryError> {
        let input = self.find_input(key)?;
        let mut changed = self.clone();
        changed.inputs.set(input, value).map_err(|kind| self.error(kind))?;
        Ok(changed)
    }

    /// The four bodies, in the order rear wheel, rear frame and rider, front frame, front
    /// wheel, in the generator frame.
    pub fn bodies(&self) -> Result<Vec<BodySummary>, GeometryError> {
        Ok(self.build()?.bodies.iter().map(RigidBody::summary).collect())
    }

    /// The 25 Meijaard et al. (2007) benchmark parameters and g = 9.81 m/s² (SI units;
    /// inertias about each body's centre of mass in benchmark axes: x forward, y right,
    /// z down).
    pub fn benchmark_parameters(&self) -> Result<ParameterSet, GeometryError> {
        let build = self.build()?;
        Ok(assembly::parameter_set(&assembly::benchmark_parameters(&build.bodies, &self.inputs), &self.source()))
    }

    /// The 25 geometry points with their names (`rear_contact`, `rear_hub`, …, in the
    /// spec's numbering) in the generator frame (m), e.g. to draw the bicycle.
    pub fn points(&self) -> Result<Vec<(&'static str, Vector3<f64>)>, GeometryError> {
        let points = Points::compute(&self.inputs).map_err(|kind| self.error(kind))?;
        Ok(points::POINT_NAMES.iter().enumerate().map(|(index, &name)| (name, points.get(index + 1))).collect())
    }

    /// Unusual but admissible features of the geometry (spec §10, caveat 1), and inputs and
    /// element dimensions outside their plausible ranges.
    pub fn warnings(&self) -> Result<Vec<GeometryWarning>, GeometryError> {
        Ok(self.build()?.warnings(&self.inputs, &self.element_warnings()))
    }

    /// The element table's dimensions outside their plausible ranges, which no input changes.
    fn element_warnings(&self) -> Vec<GeometryWarning> {
        let messages = self.elements.iter().flat_map(|e| e.implausible_dimensions());
        messages.map(|message| GeometryWarning::Implausible { message }).collect()
    }

    fn build(&self) -> Result<Build, GeometryError> {
        Build::new(&self.file_name, &self.elements, &self.inputs)
    }

    /// The same geometry with the inputs `keys` (as for [`Geometry::get`]) set again and again:
    /// the keys resolved once, for a batch of designs that each override them.
    pub fn overrides(&self, keys: &[&str]) -> Result<Overrides, GeometryError> {
        let inputs = keys.iter().map(|key| self.find_input(key)).collect::<Result<_, _>>()?;
        Ok(Overrides { base: self.clone(), inputs, element_warnings: self.element_warnings() })
    }

    fn find_input(&self, key: &str) -> Result<Input, GeometryError> {
        Input::find(key).ok_or_else(|| {
            self.error(GeometryErrorKind::UnknownInput { key: key.to_string(), known: self.input_keys() })
        })
    }

    fn error(&self, kind: GeometryErrorKind) -> GeometryError {
        Fault::from(kind).located(&self.source())
    }
}

#[cfg(test)]
mod test_support {
    use nalgebra::SMatrix;

    use super::NOMINAL_FILE;

    /// The nominal file with each `(old, new)` replacement made; each `old` must occur
    /// exactly once.
    pub fn nominal_text_with(replacements: &[(&str, &str)]) -> String {
        replacements.iter().fold(NOMINAL_FILE.to_string(), |text, (old, new)| {
            assert_eq!(text.matches(old).count(), 1, "`{old}` must occur once in the nominal file");
            text.replacen(old, new, 1)
        })
    }

    /// The 1-based line of the first occurrence of `needle` in `text`.
    pub fn line_containing(text: &str, needle: &str) -> usize {
        let offset = text.find(needle).unwrap_or_else(|| panic!("`{needle}` is not in the text"));
        text[..offset].matches('\n').count() + 1
    }

    /// Asserts that every entry of `actual` is within `tolerance` of `expected`.
    #[track_caller]
    pub fn assert_entries_near<const R: usize, const C: usize>(
        actual: &SMatrix<f64, R, C>,
        expected: &SMatrix<f64, R, C>,
        tolerance: f64,
    ) {
        let deviation = (actual - expected).amax();
        assert!(deviation <= tolerance, "off by {deviation:e} (> {tolerance:e}): {actual} instead of {expected}");
    }
}

#[cfg(test)]
mod tests {
    use approx::assert_relative_eq;
    use nalgebra::Vector3;

    use super::test_support::{line_containing, nominal_text_with};
    use super::*;
    use crate::geometry::points::POINT_NAMES;

    fn read_error(replacements: &[(&str, &str)]) -> (GeometryError, String) {
        let text = nominal_text_with(replacements);
        (Geometry::from_toml_str(&text, "bike.toml").unwrap_err(), text)
    }

    #[test]
    fn bad_inputs_are_reported_with_key_line_and_expectation() {
        let wheelbase = "wheelbase = 1.0287 ";
        let cases: [(&str, &str, &str, &str); 5] = [
            (wheelbase, "wheelbase = \"long\" ", "wheelbase", "[frame]: `wheelbase` must be a number (found: string)"),
            (
                wheelbase,
                "wheelbase = -1.0287 ",
                "wheelbase",
                "[frame]: `wheelbase` = -1.0287 is out of range: expected a length > 0 (m)",
            ),
            (
                "head_tube_angle_deg = 73.0 ",
                "head_tube_angle_deg = 95.0 ",
                "head_tube_angle_deg",
                "`head_tube_angle_deg` = 95 is out of range: expected an angle in (0, 90] degrees",
            ),
            (
                "mass = 70.0 ",
                "mass = nan ",
                "mass = nan",
                "[rider]: `mass` = NaN is out of range: expected a mass > 0 (kg)",
            ),
            ("hunch_angle_deg = 45.0 ", "hunch_angel_deg = 45.0 ", "[rider]", "[rider]: missing key `hunch_angle_deg`"),
        ];
        for (old, new, offending_line, message) in cases {
            let (error, text) = read_error(&[(old, new)]);
            assert_eq!(error.line(), Some(line_containing(&text, offending_line)), "{error}");
            assert!(error.to_string().starts_with("bike.toml, line "), "{error}");
            assert!(error.to_string().contains(message), "`{message}` missing from: {error}");
        }
    }

    #[test]
    fn unknown_keys_and_missing_sections_are_reported() {
        let (error, text) = read_error(&[("stem_height = 0.1334 ", "stem_height = 0.1334\nstem_angle = 6\n#")]);
        assert_eq!(error.line(), Some(line_containing(&text, "stem_angle")));
        assert!(
            error.to_string().contains("[frame]: unknown key `stem_angle`; the keys are: front_wheel_diameter"),
            "{error}"
        );
        let (error, _) = read_error(&[("[rider]", "[cyclist]")]);
        assert_eq!(error.to_string(), "bike.toml: missing section [rider]");
        let (error, _) = read_error(&[("[frame]", "[frame")]);
        assert!(matches!(error.kind(), GeometryErrorKind::Syntax { .. }), "{error}");
        assert_eq!(error.line(), Some(line_containing(NOMINAL_FILE, "[frame]")));
        let (error, _) = read_error(&[("varied = [\"front_wheel_diameter\"", "varied = [\"front_wheel_radius\"")]);
        assert!(error.to_string().contains("`front_wheel_radius` is not a geometry input"), "{error}");
    }

    #[test]
    fn integers_are_accepted_as_numbers() {
        let geometry =
            Geometry::from_toml_str(&nominal_text_with(&[("mass = 70.0 ", "mass = 70 ")]), "bike.toml").unwrap();
        assert_eq!(geometry.get("rider.mass").unwrap(), 70.0);
    }

    #[test]
    fn from_file_reads_the_shipped_nominal_file_and_names_a_missing_one() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("data/nominal-bicycle.toml");
        let geometry = Geometry::from_file(&path).unwrap();
        assert_eq!(geometry.source(), path.display().to_string());
        assert_eq!(geometry.inputs, nominal().inputs);
        let missing = path.with_file_name("no-such-bicycle.toml");
        let error = Geometry::from_file(&missing).unwrap_err();
        assert!(matches!(error.kind(), GeometryErrorKind::Unreadable { .. }), "{error}");
        assert!(error.to_string().starts_with(&missing.display().to_string()), "{error}");
    }

    #[test]
    fn the_point_names_of_the_file_are_the_spec_numbering() {
        let document: toml::Table = toml::from_str(NOMINAL_FILE).unwrap();
        let names: Vec<&str> =
            document["points"]["names"].as_array().unwrap().iter().map(|name| name.as_str().unwrap()).collect();
        assert_eq!(names, POINT_NAMES);
    }

    #[test]
    fn input_keys_are_qualified_unique_when_bare_and_readable() {
        let geometry = nominal();
        let keys = geometry.input_keys();
        assert_eq!(keys.len(), 25);
        assert_eq!(keys[0], "frame.front_wheel_diameter");
        assert_eq!(keys[24], "rider.mass");
        for key in &keys {
            let (_, bare) = key.split_once('.').unwrap();
            // A bare key names one input only if no other table has the same key.
            assert_eq!(keys.iter().filter(|other| other.ends_with(&format!(".{bare}"))).count(), 1, "{key}");
            assert_eq!(geometry.get(bare).unwrap(), geometry.get(key).unwrap());
        }
        assert_eq!(geometry.get("trail").unwrap(), 0.0602);
        assert_eq!(geometry.get("rider.mass").unwrap(), 70.0);
        assert_eq!(
            geometry.study_inputs(),
            ["frame.front_wheel_diameter", "frame.head_tube_angle_deg", "frame.trail", "frame.wheelbase"]
        );
    }

    #[test]
    fn with_input_rejects_unknown_keys_and_bad_values() {
        let geometry = nominal();
        for key in ["rider.trail", "front_wheel_radius", "frame."] {
            let error = geometry.with_input(key, 1.0).unwrap_err();
            assert!(error.to_string().contains(&format!("`{key}` is not a geometry input")), "{error}");
            assert!(geometry.get(key).is_err());
        }
        let error = geometry.with_input("head_tube_angle_deg", 0.0).unwrap_err();
        assert_eq!(error.line(), None);
        assert!(error.to_string().contains("expected an angle in (0, 90] degrees"), "{error}");
        let error = geometry.with_input("frame.wheelbase", -1.0).unwrap_err();
        assert!(error.to_string().contains("`wheelbase` = -1 is out of range: expected a length > 0 (m)"), "{error}");
    }

    #[test]
    fn changed_inputs_are_named_in_the_source() {
        let geometry = nominal().with_input("trail", 0.08).unwrap().with_input("rider.mass", 75.0).unwrap();
        assert_eq!(geometry.source(), "nominal-bicycle.toml with frame.trail = 0.08 m, rider.mass = 75 kg");
        assert_eq!(geometry.benchmark_parameters().unwrap().source, geometry.source());
        assert_eq!(geometry.get("frame.trail").unwrap(), 0.08);
    }

    fn points(geometry: &Geometry) -> Points {
        Points::compute(&geometry.inputs).unwrap()
    }

    /// Points of the rear frame and the rider, which depend on rear-frame and rider inputs only.
    const REAR_AND_RIDER_POINTS: [usize; 12] = [1, 2, 3, 4, 5, 10, 13, 14, 15, 21, 22, 25];

    /// Spec §10: for each varied input, the trail stays at its input value (the steer
    /// axis meets the ground c ahead of the front contact), the fork is r_F + Δ_F long,
    /// the head tube top stays at the seat cluster's height, and the rear frame, the
    /// rider's trunk and legs, and the rear wheel do not move.
    #[test]
    fn parametric_changes_rebuild_the_front_end_only() {
        let nominal = nominal();
        let nominal_points = points(&nominal);
        let nominal_set = nominal.benchmark_parameters().unwrap();
        for (key, value) in
            [("front_wheel_diameter", 0.8), ("head_tube_angle_deg", 70.0), ("trail", 0.1), ("wheelbase", 1.1)]
        {
            let changed = nominal.with_input(key, value).unwrap();
            let moved = points(&changed);
            for number in REAR_AND_RIDER_POINTS {
                assert_eq!(moved.get(number), nominal_points.get(number), "{key}: point {number} moved");
            }
            let inputs = &changed.inputs;
            let angle = inputs.radians(Input::HeadTubeAngle);
            let crown = moved.get(11);
            let ground_x = crown.x + crown.z / angle.tan();
            assert_relative_eq!(ground_x - moved.get(6).x, inputs[Input::Trail], epsilon = 1e-14);
            let fork_length = inputs.front_wheel_radius() + inputs[Input::ForkLengthAboveWheelRadius];
            assert_relative_eq!((crown - moved.get(7)).norm(), fork_length, epsilon = 1e-14);
            assert_eq!(moved.get(12).z, moved.get(10).z, "{key}");

            let set = changed.benchmark_parameters().unwrap();
            for name in ["rR", "mR", "IRxx", "IRyy"] {
                assert_eq!(set.get(name), nominal_set.get(name), "{key}: {name} changed");
            }
            assert_eq!(set.get("c"), Some(inputs[Input::Trail]));
            assert_eq!(set.get("w"), Some(inputs[Input::Wheelbase]));
            assert_relative_eq!(set.get("lam").unwrap(), std::f64::consts::FRAC_PI_2 - angle, epsilon = 1e-15);
            assert_eq!(set.get("rF"), Some(inputs.front_wheel_radius()));
            assert_relative_eq!(set.get("mF").unwrap(), 8.57 * inputs.front_wheel_radius(), max_relative = 1e-15);
            assert_ne!(set.get("xH"), nominal_set.get("xH"), "{key}: the front frame must move");
        }
    }

    #[test]
    fn a_longer_wheelbase_translates_the_front_end_but_not_the_elbows() {
        let nominal_points = points(&nominal());
        let moved = points(&nominal().with_input("wheelbase", 1.1).unwrap());
        let shift = Vector3::new(1.1 - 1.0287, 0.0, 0.0);
        for number in [6, 7, 8, 9, 11, 12, 16, 17, 18, 19, 20] {
            assert_relative_eq!((moved.get(number) - nominal_points.get(number) - shift).norm(), 0.0, epsilon = 1e-14);
        }
        // The elbows re-close the arm chains: they move, but not rigidly with the bars.
        let elbow_shift = moved.get(23) - nominal_points.get(23);
        assert!(elbow_shift.norm() > 0.0 && (elbow_shift - shift).norm() > 1e-3);
    }

    #[test]
    fn a_large_front_wheel_reverses_the_head_tube_with_a_warning() {
        let nominal = nominal();
        assert!(nominal.warnings().unwrap().is_empty());
        // d_F = 0.9 m puts the crown above the head tube top, not yet above the bars.
        let large = nominal.with_input("front_wheel_diameter", 0.9).unwrap();
        let warnings = large.warnings().unwrap();
        assert!(matches!(warnings.as_slice(), [GeometryWarning::HeadTubeReversed { .. }]), "{warnings:?}");
        let moved = points(&large);
        let angle = large.inputs.radians(Input::HeadTubeAngle);
        let head_tube = moved.get(11) - moved.get(12);
        assert!(head_tube.z > 0.0, "the head tube runs down from the crown");
        assert_relative_eq!(head_tube.norm(), (moved.get(11).z - moved.get(10).z) / angle.sin(), epsilon = 1e-15);
        assert!(large.bodies().unwrap().iter().all(|body| body.mass > 0.0));
        // d_F = 1.0 m puts it above the handlebar centre as well.
        let larger = nominal.with_input("front_wheel_diameter", 1.0).unwrap().warnings().unwrap();
        assert!(matches!(
            larger.as_slice(),
            [GeometryWarning::HeadTubeReversed { .. }, GeometryWarning::SteererReversed { .. }]
        ));
        assert!(larger[0].to_string().contains("frame.front_wheel_diameter"));
    }

    #[test]
    fn infeasible_geometries_are_errors() {
        let nominal = nominal();
        let failure = |key, value| nominal.with_input(key, value).unwrap().benchmark_parameters().unwrap_err();
        let error = failure("wheelbase", 1.5);
        assert!(matches!(
            error.kind(),
            GeometryErrorKind::NoJointPosition { joint: Joint::Elbow, failure: ChainFailure::TooFar { .. } }
        ));
        let message = error.to_string();
        assert!(
            message.starts_with("nominal-bicycle.toml with frame.wheelbase = 1.5 m: the arms cannot reach"),
            "{message}"
        );
        assert!(
            message.contains("more than forearm + upper arm = 0.6096 m; change rider.upper_arm_length"),
            "{message}"
        );

        let error = failure("thigh_length", 0.3);
        assert!(matches!(error.kind(), GeometryErrorKind::NoJointPosition { joint: Joint::Knee, .. }), "{error}");
        assert!(
            error.to_string().contains(
                "no knee position: the hip is 0.8002 m from the bottom bracket, more than calf + thigh = 0.7600 m"
            ),
            "{error}"
        );

        let error = failure("trail", 0.6);
        assert!(matches!(error.kind(), GeometryErrorKind::ForkOffsetTooLong { .. }), "{error}");
        assert!(error.to_string().contains("change frame.trail"), "{error}");

        let error = failure("chain_stay_length", 0.05);
        assert!(error.to_string().contains("frame.chain_stay_length = 0.05 m does not exceed"), "{error}");
    }

    #[test]
    fn overrides_give_what_input_by_input_changes_give() {
        let nominal = nominal();
        let keys = ["frame.wheelbase", "trail", "frame.head_tube_angle_deg"];
        let overrides = nominal.overrides(&keys).unwrap();
        // Feasible, infeasible (the arms cannot reach; the fork offset), out of an input's
        // domain at the first and at a later key, and with a reversed head tube's warning.
        for row in [
            [1.0287, 0.0559, 73.0],
            [1.05, 0.07, 70.0],
            [1.5, 0.0559, 73.0],
            [1.0287, 0.6, 73.0],
            [-1.0, 0.0559, 73.0],
            [1.0287, 0.0559, 150.0],
            [1.0287, -0.2, 60.0],
        ] {
            let expected = keys.iter().zip(row).try_fold(nominal.clone(), |g, (key, value)| g.with_input(key, value));
            let expected = expected.and_then(|g| {
                let warnings = g.warnings()?;
                let set = g.benchmark_parameters()?;
                let values = generated::whipple::PARAMETERS.map(|p| set.get(p.name).unwrap());
                Ok((values, warnings))
            });
            let found = overrides.benchmark_parameters(&row);
            match (found, expected) {
                (Ok(found), Ok(expected)) => assert_eq!(found, expected, "{row:?}"),
                (Err(found), Err(expected)) => assert_eq!(found.to_string(), expected.to_string(), "{row:?}"),
                (found, expected) => panic!("{row:?}: {found:?} against {expected:?}"),
            }
        }
        assert!(nominal.overrides(&["frame.bogus"]).is_err());
    }

    #[test]
    fn generated_parameter_sets_pass_the_benchmark_checks() {
        let variants =
            [("front_wheel_diameter", 0.9), ("head_tube_angle_deg", 65.0), ("trail", 0.15), ("wheelbase", 1.3)];
        let geometries =
            std::iter::once(nominal()).chain(variants.map(|(key, value)| nominal().with_input(key, value).unwrap()));
        for geometry in geometries {
            let set = geometry.benchmark_parameters().unwrap();
            let whipple = crate::models::find(crate::models::DEFAULT_MODEL).unwrap();
            let warnings = crate::params::validate(whipple, &set, crate::params::Strictness::Strict)
                .unwrap_or_else(|error| panic!("{error}"));
            assert!(warnings.is_empty(), "{warnings:?}");
        }
    }

    #[test]
    fn a_negative_fork_offset_is_admissible() {
        // With c = 0.15 m, f_o = r_F cos α_H − c sin α_H < 0: the hub lies behind the steer axis.
        let geometry = nominal().with_input("trail", 0.15).unwrap();
        let inputs = &geometry.inputs;
        let angle = inputs.radians(Input::HeadTubeAngle);
        assert!(inputs.front_wheel_radius() * angle.cos() - 0.15 * angle.sin() < 0.0);
        let set = geometry.benchmark_parameters().unwrap();
        assert_eq!(set.get("c"), Some(0.15));
    }
}
