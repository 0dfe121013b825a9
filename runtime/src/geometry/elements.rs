//! The element table (spec §4): reading the `[[element]]` entries, and each element's
//! length, centre, mass and inertia in global axes (§5–§7).

use nalgebra::{Matrix3, Vector3};

use super::error::{Fault, GeometryErrorKind};
use super::input::{Document, Domain, Input, Inputs, Section};
use super::points::{POINT_NAMES, Points, point_label};
use super::primitives::{Solid, rotate_to_global};
use crate::params::Body;

/// The body codes of the file, in benchmark order (R, B, H, F).
const BODY_CODES: [(&str, Body); 4] = [
    ("rear_wheel", Body::RearWheel),
    ("frame", Body::RearFrame),
    ("fork", Body::FrontFrame),
    ("front_wheel", Body::FrontWheel),
];

/// The elements of the method's table (spec §4), ids 1 to 24: each must be given once, as a
/// body without one of its parts is not the bicycle the method describes.
const ELEMENT_COUNT: i64 = 24;

/// How far the rider fractions may sum from 1: what a table written with the method's
/// decimals meets.
const FRACTION_SUM_TOLERANCE: f64 = 1e-9;

/// The largest plausible cross-section dimension of an element (m): a tube radius, a prism's
/// thickness or width, a cylinder's radius, a tyre's tube radius.
const PLAUSIBLE_CROSS_SECTION: f64 = 0.5;

/// One `[[element]]` entry.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct ElementSpec {
    /// `element 7 (down_tube)`, for messages.
    label: String,
    line: usize,
    from: usize,
    to: usize,
    body: Body,
    local_y: LocalY,
    shape: Shape,
    mass_rule: MassRule,
}

/// The shape and its dimensions (m).
#[derive(Debug, Clone, Copy, PartialEq)]
enum Shape {
    Torus {
        wheel: Wheel,
        tube_radius: f64,
    },
    Tube {
        outer_radius: f64,
        wall_thickness: f64,
    },
    Prism {
        thickness: f64,
        width: f64,
    },
    Cylinder {
        radius: f64,
    },
    /// A sphere whose radius is a rider input.
    Sphere {
        radius: Input,
    },
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Wheel {
    Rear,
    Front,
}

impl Wheel {
    fn radius(self, inputs: &Inputs) -> f64 {
        match self {
            Wheel::Rear => inputs.rear_wheel_radius(),
            Wheel::Front => inputs.front_wheel_radius(),
        }
    }

    fn diameter_key(self) -> &'static str {
        match self {
            Wheel::Rear => "frame.rear_wheel_diameter",
            Wheel::Front => "frame.front_wheel_diameter",
        }
    }
}

/// How the local y axis is chosen (spec §7). The plane rules are the normals of the
/// planes of the stays and the fork blades, from the points those elements join.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum LocalY {
    GlobalY,
    GlobalX,
    /// û_z(right seat stay) × û_z(right chain stay): (P10 − P4) × (P5 − P4), normalised.
    RightStayPlane,
    /// û_z(left seat stay) × û_z(left chain stay): (P10 − P3) × (P5 − P3), normalised.
    LeftStayPlane,
    /// û_z(left blade) × û_z(right blade): (P11 − P8) × (P11 − P9), normalised.
    ForkBladePlane,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum MassRule {
    /// Tube density ρ times the annulus area π (2 r_o t − t²) (m²) times the length.
    TubeDensity { cross_section: f64 },
    /// A coefficient (kg/m) times the wheel radius.
    PerWheelRadius { per_radius: f64, wheel: Wheel },
    /// A fraction of the rider mass.
    RiderFraction(f64),
}

/// Reads the `[[element]]` entries and checks that every body has an element.
pub(super) fn read_table(text: &str, document: &mut Document) -> Result<Vec<ElementSpec>, Fault> {
    let tables = std::mem::take(&mut document.elements);
    if tables.is_empty() {
        return Err(GeometryErrorKind::MissingSection { section: "[[element]]" }.into());
    }
    let mut ids: Vec<(i64, usize)> = Vec::new();
    let mut elements = Vec::new();
    for (position, table) in tables.into_iter().enumerate() {
        let mut section = Section::new(text, format!("[[element]] number {} in the file", position + 1), table);
        let (id, line) = section.integer("id")?;
        let label = format!("element {id} ({})", section.string("name")?);
        if let Some((_, first_line)) = ids.iter().find(|(other, _)| *other == id) {
            return Err(invalid(line, &label, format!("the id {id} is already used at line {first_line}")));
        }
        if !(1..=ELEMENT_COUNT).contains(&id) {
            return Err(invalid(
                line,
                &label,
                format!("the id must be one of the method's elements, 1 to {ELEMENT_COUNT}"),
            ));
        }
        ids.push((id, line));
        section.relabel(label);
        elements.push(ElementSpec::read(section)?);
    }
    let missing: Vec<String> =
        (1..=ELEMENT_COUNT).filter(|id| ids.iter().all(|(other, _)| other != id)).map(|id| id.to_string()).collect();
    if !missing.is_empty() {
        return Err(GeometryErrorKind::InvalidElement {
            element: "the element table".to_string(),
            message: format!(
                "element(s) {} missing: the method's table has the elements 1 to {ELEMENT_COUNT}, each once",
                missing.join(", ")
            ),
        }
        .into());
    }
    let fractions: f64 = elements
        .iter()
        .map(|element| match element.mass_rule {
            MassRule::RiderFraction(fraction) => fraction,
            _ => 0.0,
        })
        .sum();
    if (fractions - 1.0).abs() > FRACTION_SUM_TOLERANCE {
        return Err(GeometryErrorKind::InvalidElement {
            element: "the element table".to_string(),
            message: format!(
                "the rider fractions sum to {fractions}, not 1 (within {FRACTION_SUM_TOLERANCE:e}): the rider's \
                 segments would weigh {:.4} % of rider.mass",
                100.0 * fractions
            ),
        }
        .into());
    }
    for (code, body) in BODY_CODES {
        if !elements.iter().any(|element| element.body == body) {
            return Err(GeometryErrorKind::InvalidElement {
                element: "the element table".to_string(),
                message: format!("no element belongs to the body `{code}`; every body needs one"),
            }
            .into());
        }
    }
    Ok(elements)
}

fn invalid(line: usize, label: &str, message: String) -> Fault {
    Fault::at(line, GeometryErrorKind::InvalidElement { element: label.to_string(), message })
}

/// The mass, centre and inertia of one element.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Element {
    pub body: Body,
    /// kg.
    pub mass: f64,
    /// Centre of mass in frame G (m).
    pub centre: Vector3<f64>,
    /// The local axes (columns) in frame G.
    pub axes: Matrix3<f64>,
    /// Inertia about the centre in G axes (kg·m²).
    pub inertia: Matrix3<f64>,
}

impl ElementSpec {
    /// Reads the entry after its `id` and `name`.
    fn read(mut section: Section<'_>) -> Result<Self, Fault> {
        let line = section.line();
        let label = section.label().to_string();
        let mut point = |key| -> Result<usize, Fault> {
            let (number, line) = section.integer(key)?;
            usize::try_from(number).ok().filter(|n| (1..=POINT_NAMES.len()).contains(n)).ok_or_else(|| {
                Fault::at(
                    line,
                    GeometryErrorKind::OutOfRange {
                        table: label.clone(),
                        key: key.to_string(),
                        value: number as f64,
                        expected: "a point number from 1 to 25",
                    },
                )
            })
        };
        let (from, to) = (point("from")?, point("to")?);
        let shape_name = section.choice(
            "shape",
            &[("torus", "torus"), ("tube", "tube"), ("prism", "prism"), ("cylinder", "cylinder"), ("sphere", "sphere")],
        )?;
        let body = section.choice("body", &BODY_CODES)?;
        let local_y = section.choice(
            "local_y",
            &[
                ("global_y", LocalY::GlobalY),
                ("global_x", LocalY::GlobalX),
                ("right_stay_plane", LocalY::RightStayPlane),
                ("left_stay_plane", LocalY::LeftStayPlane),
                ("fork_blade_plane", LocalY::ForkBladePlane),
            ],
        )?;
        let length = |section: &mut Section<'_>, key| section.number(key, Domain::Length).map(|(value, _)| value);
        let shape = match shape_name {
            "torus" => Shape::Torus {
                wheel: section.choice(
                    "outer_radius_from",
                    &[("rear_wheel_radius", Wheel::Rear), ("front_wheel_radius", Wheel::Front)],
                )?,
                tube_radius: length(&mut section, "tube_radius")?,
            },
            "tube" => {
                let outer_radius = length(&mut section, "outer_radius")?;
                let (wall_thickness, thickness_line) = section.number("wall_thickness", Domain::Length)?;
                if wall_thickness > outer_radius {
                    return Err(invalid(
                        thickness_line,
                        &label,
                        format!("wall_thickness = {wall_thickness} m exceeds outer_radius = {outer_radius} m"),
                    ));
                }
                Shape::Tube { outer_radius, wall_thickness }
            }
            "prism" => {
                Shape::Prism { thickness: length(&mut section, "thickness")?, width: length(&mut section, "width")? }
            }
            "cylinder" => Shape::Cylinder { radius: length(&mut section, "radius")? },
            // "sphere", the remaining choice.
            _ => Shape::Sphere { radius: section.choice("radius_from", &[("head_radius", Input::HeadRadius)])? },
        };
        let centred = matches!(shape, Shape::Torus { .. } | Shape::Sphere { .. });
        if centred != (from == to) {
            let message = if centred {
                format!("a {shape_name} sits at one point: `from` and `to` must be equal (they are {from} and {to})")
            } else {
                format!("a {shape_name} joins two points: `from` and `to` must differ (both are {from})")
            };
            return Err(invalid(line, &label, message));
        }
        let mass_rule = section.choice(
            "mass_rule",
            &[
                ("tube_density", "tube_density"),
                ("per_wheel_radius", "per_wheel_radius"),
                ("rider_fraction", "rider_fraction"),
            ],
        )?;
        let mass_rule = match (mass_rule, shape) {
            ("tube_density", Shape::Tube { outer_radius, wall_thickness }) => MassRule::TubeDensity {
                cross_section: std::f64::consts::PI * (2.0 * outer_radius * wall_thickness - wall_thickness.powi(2)),
            },
            ("per_wheel_radius", Shape::Torus { wheel, .. }) => MassRule::PerWheelRadius {
                per_radius: section.number("mass_per_radius", Domain::MassPerLength)?.0,
                wheel,
            },
            ("rider_fraction", _) => MassRule::RiderFraction(section.number("rider_fraction", Domain::Fraction)?.0),
            (rule, _) => {
                let needs = if rule == "tube_density" { "tube" } else { "torus" };
                return Err(invalid(
                    line,
                    &label,
                    format!("the mass rule `{rule}` applies to a {needs}, not to a {shape_name}"),
                ));
            }
        };
        section.finish()?;
        Ok(ElementSpec { label, line, from, to, body, local_y, shape, mass_rule })
    }

    /// The element's cross-section dimensions above [`PLAUSIBLE_CROSS_SECTION`], as
    /// `element 7 (down_tube): outer_radius = 11 m`.
    pub fn implausible_dimensions(&self) -> Vec<String> {
        let dimensions: Vec<(&str, f64)> = match self.shape {
            Shape::Torus { tube_radius, .. } => vec![("tube_radius", tube_radius)],
            Shape::Tube { outer_radius, wall_thickness } => {
                vec![("outer_radius", outer_radius), ("wall_thickness", wall_thickness)]
            }
            Shape::Prism { thickness, width } => vec![("thickness", thickness), ("width", width)],
            Shape::Cylinder { radius } => vec![("radius", radius)],
            Shape::Sphere { .. } => Vec::new(),
        };
        dimensions
            .into_iter()
            .filter(|(_, value)| *value > PLAUSIBLE_CROSS_SECTION)
            .map(|(key, value)| {
                format!(
                    "{}: {key} = {value} m is above the plausible {PLAUSIBLE_CROSS_SECTION} m of a bicycle part's \
                     cross-section (a slip of unit?); used as given",
                    self.label
                )
            })
            .collect()
    }

    /// Length, centre, axes, mass and inertia for the given inputs and points.
    pub fn build(&self, inputs: &Inputs, points: &Points) -> Result<Element, Fault> {
        let (start, end) = (points.get(self.from), points.get(self.to));
        let centre = (start + end) / 2.0;
        let length = (end - start).norm();
        let axial = match self.shape {
            Shape::Torus { .. } | Shape::Sphere { .. } => Vector3::z(),
            _ if length > 0.0 => (end - start) / length,
            _ => {
                return Err(Fault::at(
                    self.line,
                    GeometryErrorKind::ZeroLengthElement {
                        element: self.label.clone(),
                        from: point_label(self.from),
                        to: point_label(self.to),
                    },
                ));
            }
        };
        let axes = self.axes(points, axial)?;
        let mass = match self.mass_rule {
            MassRule::TubeDensity { cross_section } => inputs[Input::TubeDensity] * cross_section * length,
            MassRule::PerWheelRadius { per_radius, wheel } => per_radius * wheel.radius(inputs),
            MassRule::RiderFraction(fraction) => fraction * inputs[Input::RiderMass],
        };
        let solid = match self.shape {
            Shape::Torus { wheel, tube_radius } => {
                let wheel_radius = wheel.radius(inputs);
                if wheel_radius < 2.0 * tube_radius {
                    return Err(Fault::at(
                        self.line,
                        GeometryErrorKind::WheelTooSmall {
                            element: self.label.clone(),
                            wheel_radius,
                            tube_radius,
                            key: wheel.diameter_key(),
                        },
                    ));
                }
                Solid::Torus { outer_radius: wheel_radius, tube_radius }
            }
            Shape::Tube { outer_radius, wall_thickness } => {
                Solid::Tube { outer_radius, inner_radius: outer_radius - wall_thickness, length }
            }
            Shape::Prism { thickness, width } => Solid::Prism { thickness, width, length },
            Shape::Cylinder { radius } => Solid::Cylinder { radius, length },
            Shape::Sphere { radius } => Solid::Sphere { radius: inputs[radius] },
        };
        let inertia = rotate_to_global(&axes, &solid.principal_moments(mass));
        Ok(Element { body: self.body, mass, centre, axes, inertia })
    }

    /// The local axes [û_x û_y û_z] (spec §7), checked to be orthonormal.
    fn axes(&self, points: &Points, axial: Vector3<f64>) -> Result<Matrix3<f64>, Fault> {
        let plane_normal = |apex: usize, a: usize, b: usize| {
            (points.get(a) - points.get(apex)).cross(&(points.get(b) - points.get(apex)))
        };
        let (rule, lateral) = match self.local_y {
            LocalY::GlobalY => ("global_y", Vector3::y()),
            LocalY::GlobalX => ("global_x", Vector3::x()),
            LocalY::RightStayPlane => ("right_stay_plane", plane_normal(4, 10, 5)),
            LocalY::LeftStayPlane => ("left_stay_plane", plane_normal(3, 10, 5)),
            LocalY::ForkBladePlane => ("fork_blade_plane", plane_normal(11, 8, 9)),
        };
        let bad_axes = |why: &str| invalid(self.line, &self.label, format!("local_y = \"{rule}\" {why}"));
        let lateral =
            lateral.try_normalize(0.0).ok_or_else(|| bad_axes("is undefined: the plane's points are collinear"))?;
        // The rules suit elements that lie in the chosen plane; anything else would give a
        // skew, non-orthonormal triad.
        if lateral.dot(&axial).abs() > 1e-9 {
            return Err(bad_axes("is not perpendicular to the element's axis"));
        }
        Ok(Matrix3::from_columns(&[lateral.cross(&axial), lateral, axial]))
    }
}

#[cfg(test)]
mod tests {
    use approx::assert_relative_eq;

    use super::*;
    use crate::geometry::test_support::{line_containing, nominal_text_with};
    use crate::geometry::{Geometry, GeometryError, nominal};

    fn nominal_elements() -> Vec<Element> {
        let geometry = nominal();
        let points = Points::compute(&geometry.inputs).unwrap();
        geometry.elements.iter().map(|element| element.build(&geometry.inputs, &points).unwrap()).collect()
    }

    /// Reference values: lengths and masses from the algorithm of `bike_inertia.m`
    /// (moorepants/MAE-223) evaluated in double precision for the nominal inputs.
    #[test]
    fn nominal_masses_match_the_original_algorithm() {
        let reference = [
            (1, 2.3294975),
            (2, 0.2547537932449804),
            (4, 0.24128990630892894),
            (6, 0.7348991563049736),
            (7, 0.5811865490132962),
            (8, 0.4639256355762344),
            (9, 0.09395360285280441),
            (10, 0.1811574079419863),
            (11, 0.30882953180472106),
            (13, 2.9930725000000002),
            (14, 0.27098157406960366),
            (15, 0.10839262962784145),
            (17, 10.5),
            (19, 21.0),
            (20, 7.0),
            (21, 5.25),
        ];
        let elements = nominal_elements();
        for (id, mass) in reference {
            assert_relative_eq!(elements[id - 1].mass, mass, max_relative = 1e-13);
        }
    }

    #[test]
    fn element_frames_are_orthonormal_and_right_handed() {
        for (index, element) in nominal_elements().iter().enumerate() {
            let gram = element.axes.transpose() * element.axes;
            assert!((gram - Matrix3::identity()).amax() < 1e-14, "element {}: CᵀC = {gram}", index + 1);
            assert_relative_eq!(element.axes.determinant(), 1.0, epsilon = 1e-14);
        }
    }

    #[test]
    fn prisms_are_wide_across_the_bicycle_and_wheels_turn_about_y() {
        let elements = nominal_elements();
        // Elements 17-19 are the leg and torso prisms, 0.40 m wide along global y.
        for element in &elements[16..19] {
            assert_eq!(element.axes.column(1), Vector3::y());
        }
        // Elements 1 and 13 are the wheels: diag(I1, I2, I1) with I2 about the axle.
        for element in [&elements[0], &elements[12]] {
            let inertia = element.inertia;
            assert_eq!(inertia, Matrix3::from_diagonal(&inertia.diagonal()));
            assert_eq!(inertia[(0, 0)], inertia[(2, 2)]);
            assert!(inertia[(1, 1)] > inertia[(0, 0)]);
        }
        // The handlebar cross-piece (14) runs from the left to the right bar end, with
        // local y along global x.
        assert_eq!(elements[13].axes.column(2), -Vector3::y());
        assert_eq!(elements[13].axes.column(1), Vector3::x());
    }

    fn table_error(replacements: &[(&str, &str)]) -> (GeometryError, String) {
        let text = nominal_text_with(replacements);
        (Geometry::from_toml_str(&text, "bike.toml").unwrap_err(), text)
    }

    #[test]
    fn element_table_errors_name_the_element_key_and_line() {
        let down_tube = "id = 7\nname = \"down_tube\"\nfrom = 5\nto = 11\nshape = \"tube\"";
        let cases: [(&str, &str, &str, &[&str]); 6] = [
            (
                down_tube,
                "id = 7\nname = \"down_tube\"\nfrom = 5\nto = 11\nshape = \"tub\"",
                "shape = \"tub\"",
                &["element 7 (down_tube)", "`shape` = \"tub\"", "torus, tube, prism, cylinder, sphere"],
            ),
            (
                down_tube,
                "id = 7\nname = \"down_tube\"\nfrom = 5\nto = 26\nshape = \"tube\"",
                "to = 26",
                &["element 7 (down_tube)", "`to` = 26", "a point number from 1 to 25"],
            ),
            (
                "tube_radius = 0.0215                 # m, radius of the torus cross-section",
                "tube_radius = \"thin\"",
                "tube_radius = \"thin\"",
                &["element 1 (rear_wheel)", "`tube_radius` must be a number (found: string)"],
            ),
            (
                "id = 9\nname = \"head_tube\"\nfrom = 11\nto = 12",
                "id = 9\nname = \"head_tube\"\nfrom = 11\nto = 11",
                "[[element]]\nid = 9\n",
                &["element 9 (head_tube)", "a tube joins two points"],
            ),
            (
                "mass_rule = \"rider_fraction\"\nrider_fraction = 0.30",
                "mass_rule = \"tube_density\"",
                "[[element]]\nid = 19\n",
                &["element 19 (torso)", "the mass rule `tube_density` applies to a tube, not to a prism"],
            ),
            (
                "id = 12\n",
                "id = 11\n",
                "id = 11\nname = \"right_fork_blade\"",
                &["element 11 (right_fork_blade)", "the id 11 is already used"],
            ),
        ];
        for (old, new, offending_line, fragments) in cases {
            let (error, text) = table_error(&[(old, new)]);
            assert_eq!(error.line(), Some(line_containing(&text, offending_line)), "{error}");
            let message = error.to_string();
            assert!(message.starts_with("bike.toml, line "), "{message}");
            for fragment in fragments {
                assert!(message.contains(fragment), "`{fragment}` missing from: {message}");
            }
        }
    }

    #[test]
    fn element_table_rejects_unknown_and_missing_keys() {
        let (error, text) = table_error(&[("wall_thickness = 0.0014              # m\n", "wall_thicknes = 0.0014\n")]);
        assert!(
            matches!(error.kind(), GeometryErrorKind::MissingKey { key, .. } if key == "wall_thickness"),
            "{error}"
        );
        assert_eq!(error.line(), Some(line_containing(&text, "id = 2\n") - 1), "the [[element]] header");
        let (error, text) = table_error(&[("rider_fraction = 0.10\n", "rider_fraction = 0.10\ncolour = \"red\"\n")]);
        assert!(matches!(error.kind(), GeometryErrorKind::UnknownKey { key, .. } if key == "colour"), "{error}");
        assert_eq!(error.line(), Some(line_containing(&text, "colour")));
        let (error, _) = table_error(&[(
            "outer_radius = 0.009                 # m\nwall_thickness = 0.0014              # m",
            "outer_radius = 0.001\nwall_thickness = 0.0014",
        )]);
        assert!(error.to_string().contains("wall_thickness = 0.0014 m exceeds outer_radius = 0.001 m"), "{error}");
    }

    #[test]
    fn every_body_needs_an_element() {
        let text = crate::geometry::NOMINAL_FILE.replace("body = \"fork\"", "body = \"frame\"");
        let error = Geometry::from_toml_str(&text, "bike.toml").unwrap_err();
        assert!(error.to_string().contains("no element belongs to the body `fork`"), "{error}");
    }

    #[test]
    fn zero_length_element_is_rejected_when_built() {
        // A seat tube drawn from the seat cluster to the saddle, with no seat post.
        let text = nominal_text_with(&[
            ("seat_post_length = 0.2223", "seat_post_length = 0.0"),
            (
                "id = 6\nname = \"seat_tube_and_post\"          # one tube from bottom bracket to saddle\nfrom = 5",
                "id = 6\nname = \"seat_tube_and_post\"\nfrom = 10",
            ),
        ]);
        let error = Geometry::from_toml_str(&text, "bike.toml").unwrap().benchmark_parameters().unwrap_err();
        assert_eq!(error.line(), Some(line_containing(&text, "id = 6\n") - 1), "the [[element]] header");
        assert!(matches!(error.kind(), GeometryErrorKind::ZeroLengthElement { .. }), "{error}");
        assert!(error.to_string().contains("element 6 (seat_tube_and_post) has zero length"), "{error}");
        assert!(error.to_string().contains("point 10 (seat_cluster) and point 13 (hip) coincide"), "{error}");
    }

    #[test]
    fn skew_local_axes_are_rejected() {
        // The left chain stay runs inwards from the hub end, so global y is not
        // perpendicular to it.
        let text = nominal_text_with(&[(
            "body = \"frame\"\nlocal_y = \"left_stay_plane\"\nouter_radius = 0.009",
            "body = \"frame\"\nlocal_y = \"global_y\"\nouter_radius = 0.009",
        )]);
        let error = Geometry::from_toml_str(&text, "bike.toml").unwrap().bodies().unwrap_err();
        assert!(
            error.to_string().contains("element 2 (left_chain_stay): local_y = \"global_y\" is not perpendicular"),
            "{error}"
        );
    }

    #[test]
    fn wheel_smaller_than_its_torus_tube_is_rejected() {
        let error = nominal().with_input("front_wheel_diameter", 0.08).unwrap().bodies().unwrap_err();
        assert!(matches!(error.kind(), GeometryErrorKind::WheelTooSmall { .. }), "{error}");
        assert!(error.to_string().contains("increase frame.front_wheel_diameter"), "{error}");
    }
}
