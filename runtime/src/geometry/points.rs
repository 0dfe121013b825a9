//! The 25 geometry points of spec §3 in the generator frame G: origin at the rear contact
//! point, x forward, y to the rider's left, z up (m).

use std::fmt;

use nalgebra::{Vector2, Vector3};

use super::error::{ChainFailure, GeometryErrorKind, Joint};
use super::input::{Input, Inputs};

/// Names of the points; entry k − 1 is point k. The numbering is the spec's: the element
/// table refers to points by number.
pub(super) const POINT_NAMES: [&str; 25] = [
    "rear_contact",
    "rear_hub",
    "rear_hub_left",
    "rear_hub_right",
    "bottom_bracket",
    "front_contact",
    "front_hub",
    "front_hub_left",
    "front_hub_right",
    "seat_cluster",
    "fork_crown",
    "head_tube_top",
    "hip",
    "knee",
    "shoulder_mid",
    "handlebar_centre",
    "handlebar_left_end",
    "handlebar_right_end",
    "left_hand",
    "right_hand",
    "left_shoulder",
    "right_shoulder",
    "left_elbow",
    "right_elbow",
    "head_centre",
];

/// `point k (name)`, for messages; `number` must be in 1..=25.
pub(super) fn point_label(number: usize) -> String {
    format!("point {number} ({})", POINT_NAMES[number - 1])
}

/// Something unusual but admissible about the geometry, for the caller to report.
#[derive(Debug, Clone, PartialEq)]
pub enum GeometryWarning {
    /// The fork crown is above the head tube top, whose height is pinned to the seat
    /// cluster's (spec §10, caveat 1): the head tube runs down from the crown and the
    /// steerer is shortened. Heights in m.
    HeadTubeReversed {
        /// The height of the fork crown above the ground (m).
        crown_height: f64,
        /// The height of the head tube top above the ground (m).
        head_tube_top_height: f64,
    },
    /// The fork crown is above even the handlebar centre: the steerer runs downward too.
    SteererReversed {
        /// The height of the fork crown above the ground (m).
        crown_height: f64,
        /// The height of the handlebar centre above the ground (m).
        handlebar_height: f64,
    },
    /// An input or an element dimension outside its plausible range (a slip of unit or
    /// sign?), used as given: what it is and the range.
    Implausible {
        /// The value, where it is and the range, in words.
        message: String,
    },
}

impl fmt::Display for GeometryWarning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            GeometryWarning::HeadTubeReversed { crown_height, head_tube_top_height } => write!(
                f,
                "the fork crown ({crown_height:.4} m high) is above the head tube top ({head_tube_top_height:.4} m, \
                 the seat cluster height): the head tube runs downward from the crown; a smaller \
                 frame.front_wheel_diameter or a longer frame.seat_tube_length avoids this"
            ),
            GeometryWarning::SteererReversed { crown_height, handlebar_height } => write!(
                f,
                "the fork crown ({crown_height:.4} m high) is above the handlebar centre ({handlebar_height:.4} m): \
                 the steerer runs downward from the crown; a smaller frame.front_wheel_diameter or a \
                 longer frame.stem_height avoids this"
            ),
            GeometryWarning::Implausible { message } => f.write_str(message),
        }
    }
}

/// The points P1…P25.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Points([Vector3<f64>; 25]);

/// Point numbers that the computation and the checks refer to.
const HEAD_TUBE_TOP: usize = 12;
const FORK_CROWN: usize = 11;
const HANDLEBAR_CENTRE: usize = 16;

impl Points {
    /// Point `number` (1-based, 1..=25).
    pub fn get(&self, number: usize) -> Vector3<f64> {
        self.0[number - 1]
    }

    /// The points for `inputs`, or why the inputs admit none (spec §3.3).
    pub fn compute(inputs: &Inputs) -> Result<Self, GeometryErrorKind> {
        let value = |input| inputs[input];
        let r_rear = inputs.rear_wheel_radius();
        let r_front = inputs.front_wheel_radius();
        let seat_tube_angle = inputs.radians(Input::SeatTubeAngle);
        let head_tube_angle = inputs.radians(Input::HeadTubeAngle);
        let hunch_angle = inputs.radians(Input::HunchAngle);
        // Unit vectors in the sagittal plane: up the seat tube, up the steer axis (ŝ), its
        // forward normal (n̂) and up the torso.
        let seat_tube = Vector3::new(-seat_tube_angle.cos(), 0.0, seat_tube_angle.sin());
        let steer_axis = Vector3::new(-head_tube_angle.cos(), 0.0, head_tube_angle.sin());
        let steer_normal = Vector3::new(head_tube_angle.sin(), 0.0, head_tube_angle.cos());
        let torso = Vector3::new(hunch_angle.cos(), 0.0, hunch_angle.sin());
        let left = |half_width: f64| Vector3::new(0.0, half_width, 0.0);
        let back = |length: f64| Vector3::new(-length, 0.0, 0.0);

        let chain_stay = value(Input::ChainStayLength);
        let height_difference = r_rear - value(Input::BottomBracketHeight);
        if chain_stay <= height_difference.abs() {
            return Err(GeometryErrorKind::ChainStayTooShort {
                chain_stay_length: chain_stay,
                height_difference: height_difference.abs(),
            });
        }
        let fork_offset = r_front * head_tube_angle.cos() - value(Input::Trail) * head_tube_angle.sin();
        let fork_length = r_front + value(Input::ForkLengthAboveWheelRadius);
        if fork_offset.abs() >= fork_length {
            return Err(GeometryErrorKind::ForkOffsetTooLong { fork_offset, fork_length });
        }
        // Distance from the foot of the hub's perpendicular on the steer axis up to the crown.
        let crown_rise = (fork_length.powi(2) - fork_offset.powi(2)).sqrt();

        let rear_contact = Vector3::zeros();
        let rear_hub = Vector3::new(0.0, 0.0, r_rear);
        let rear_hub_left = rear_hub + left(value(Input::RearHubWidth) / 2.0);
        let rear_hub_right = rear_hub - left(value(Input::RearHubWidth) / 2.0);
        let bottom_bracket = Vector3::new(
            (chain_stay.powi(2) - height_difference.powi(2)).sqrt(),
            0.0,
            value(Input::BottomBracketHeight),
        );
        let front_contact = Vector3::new(value(Input::Wheelbase), 0.0, 0.0);
        let front_hub = Vector3::new(value(Input::Wheelbase), 0.0, r_front);
        let front_hub_left = front_hub + left(value(Input::FrontHubWidth) / 2.0);
        let front_hub_right = front_hub - left(value(Input::FrontHubWidth) / 2.0);
        let seat_cluster = bottom_bracket + value(Input::SeatTubeLength) * seat_tube;
        let fork_crown = front_hub - fork_offset * steer_normal + crown_rise * steer_axis;
        // The top tube is horizontal: the head tube top is the steer axis point at the
        // seat cluster's height.
        let head_tube_top =
            Vector3::new(fork_crown.x + (fork_crown.z - seat_cluster.z) / head_tube_angle.tan(), 0.0, seat_cluster.z);
        let hip = seat_cluster + value(Input::SeatPostLength) * seat_tube;
        let knee = from_xz(
            closed_chain(
                Joint::Knee,
                bottom_bracket,
                hip,
                value(Input::CalfLength),
                value(Input::ThighLength),
                Side::Clockwise,
            )?,
            0.0,
        );
        let shoulder_mid = hip + value(Input::TorsoLength) * torso;
        let handlebar_centre = head_tube_top + value(Input::StemHeight) * steer_axis;
        let half_bar = value(Input::HandlebarWidth) / 2.0;
        let handlebar_left_end = handlebar_centre + left(half_bar);
        let handlebar_right_end = handlebar_centre - left(half_bar);
        let left_hand = handlebar_left_end + back(value(Input::HandlebarLength));
        let right_hand = handlebar_right_end + back(value(Input::HandlebarLength));
        let left_shoulder = Vector3::new(shoulder_mid.x, half_bar, shoulder_mid.z);
        let right_shoulder = Vector3::new(shoulder_mid.x, -half_bar, shoulder_mid.z);
        let elbow = closed_chain(
            Joint::Elbow,
            left_hand,
            left_shoulder,
            value(Input::LowerArmLength),
            value(Input::UpperArmLength),
            Side::Anticlockwise,
        )?;
        let left_elbow = from_xz(elbow, half_bar);
        let right_elbow = from_xz(elbow, -half_bar);
        let head_centre = shoulder_mid + value(Input::HeadRadius) * torso;

        Ok(Points([
            rear_contact,
            rear_hub,
            rear_hub_left,
            rear_hub_right,
            bottom_bracket,
            front_contact,
            front_hub,
            front_hub_left,
            front_hub_right,
            seat_cluster,
            fork_crown,
            head_tube_top,
            hip,
            knee,
            shoulder_mid,
            handlebar_centre,
            handlebar_left_end,
            handlebar_right_end,
            left_hand,
            right_hand,
            left_shoulder,
            right_shoulder,
            left_elbow,
            right_elbow,
            head_centre,
        ]))
    }

    /// Warnings about admissible but unusual front ends (spec §10, caveat 1).
    pub fn warnings(&self) -> Vec<GeometryWarning> {
        let crown_height = self.get(FORK_CROWN).z;
        let head_tube_top_height = self.get(HEAD_TUBE_TOP).z;
        let handlebar_height = self.get(HANDLEBAR_CENTRE).z;
        let mut warnings = Vec::new();
        if crown_height > head_tube_top_height {
            warnings.push(GeometryWarning::HeadTubeReversed { crown_height, head_tube_top_height });
        }
        if crown_height > handlebar_height {
            warnings.push(GeometryWarning::SteererReversed { crown_height, handlebar_height });
        }
        warnings
    }
}

/// The side of the line from a chain's lower end to its upper end on which the joint
/// lies, in the x–z plane (x forward, z up). For a line rising backwards (the usual case)
/// clockwise is the forward side and anticlockwise the rear side.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Side {
    /// Along (e_z, −e_x), with ê the unit vector from the lower to the upper end.
    Clockwise,
    /// Along (−e_z, e_x).
    Anticlockwise,
}

/// The joint of a two-segment chain in the x–z plane (spec §3.1–3.2, closed form): the
/// segment from `lower` has length `lower_segment`, the one from `upper` `upper_segment`.
/// Errors when the circles do not meet, or when the joint on `side` would lie below
/// `lower`, outside the spec's parametrisation (joint above the lower end).
fn closed_chain(
    joint: Joint,
    lower: Vector3<f64>,
    upper: Vector3<f64>,
    lower_segment: f64,
    upper_segment: f64,
    side: Side,
) -> Result<Vector2<f64>, GeometryErrorKind> {
    let lower = Vector2::new(lower.x, lower.z);
    let span = Vector2::new(upper.x, upper.z) - lower;
    let distance = span.norm();
    let reach = lower_segment + upper_segment;
    let least = (lower_segment - upper_segment).abs();
    let failure = if distance > reach {
        Some(ChainFailure::TooFar { distance, reach })
    } else if distance < least || distance == 0.0 {
        Some(ChainFailure::TooClose { distance, least })
    } else {
        None
    };
    if let Some(failure) = failure {
        return Err(GeometryErrorKind::NoJointPosition { joint, failure });
    }
    let along = span / distance;
    let normal = match side {
        Side::Clockwise => Vector2::new(along.y, -along.x),
        Side::Anticlockwise => Vector2::new(-along.y, along.x),
    };
    let a = (lower_segment.powi(2) - upper_segment.powi(2) + distance.powi(2)) / (2.0 * distance);
    // Rounding can make the radicand slightly negative when the chain is just straight.
    let h = (lower_segment.powi(2) - a.powi(2)).max(0.0).sqrt();
    let position = lower + a * along + h * normal;
    if position.y < lower.y {
        return Err(GeometryErrorKind::NoJointPosition { joint, failure: ChainFailure::BelowLowerEnd });
    }
    Ok(position)
}

/// The point with x–z coordinates `xz` and lateral coordinate `y`.
fn from_xz(xz: Vector2<f64>, y: f64) -> Vector3<f64> {
    Vector3::new(xz.x, y, xz.y)
}

#[cfg(test)]
mod tests {
    use approx::assert_relative_eq;

    use super::*;
    use crate::geometry::nominal;
    use crate::geometry::test_support::assert_entries_near;

    fn nominal_points() -> Points {
        Points::compute(&nominal().inputs).unwrap()
    }

    /// Reference values: the algorithm of `bike_inertia.m` (moorepants/MAE-223), with its
    /// knee and elbow from a local root finder started at d = 0.25 m, evaluated in double
    /// precision for the nominal inputs.
    #[test]
    fn nominal_points_match_the_original_algorithm() {
        let reference = [
            (5, [0.43411642159678776, 0.0, 0.2794]),
            (10, [0.2651548134375182, 0.0, 0.8320485184710381]),
            (11, [0.8605176249361083, 0.0, 0.7470050894933571]),
            (12, [0.8345172394411807, 0.0, 0.8320485184710381]),
            (13, [0.2001605834776538, 0.0, 1.0446350657216208]),
            (14, [0.5342007026638896, 0.0, 0.7283801072244531]),
            (15, [0.5395718384471966, 0.0, 1.3840463206911635]),
            (16, [0.7955148540311676, 0.0, 0.959619572916507]),
            (19, [0.6431148540311676, 0.1905, 0.959619572916507]),
            (23, [0.3778256946237262, 0.1905, 1.156225020198349]),
            (24, [0.3778256946237262, -0.1905, 1.156225020198349]),
            (25, [0.6102825165658513, 0.0, 1.4547569988098183]),
        ];
        let points = nominal_points();
        for (number, expected) in reference {
            assert_entries_near(&points.get(number), &Vector3::from(expected), 1e-12);
        }
    }

    #[test]
    fn steer_axis_reproduces_the_trail_and_the_fork_length() {
        let geometry = nominal();
        let inputs = &geometry.inputs;
        let points = nominal_points();
        let angle = inputs.radians(Input::HeadTubeAngle);
        let axis = Vector3::new(-angle.cos(), 0.0, angle.sin());
        // Crown, head tube top and handlebar centre all lie on the steer axis.
        for number in [HEAD_TUBE_TOP, HANDLEBAR_CENTRE] {
            let along = points.get(number) - points.get(FORK_CROWN);
            assert_relative_eq!(along.cross(&axis).norm(), 0.0, epsilon = 1e-15);
        }
        // The axis meets the ground the trail ahead of the front contact point (6).
        let crown = points.get(FORK_CROWN);
        let ground = crown - (crown.z / axis.z) * axis;
        assert_relative_eq!(ground.x - points.get(6).x, inputs[Input::Trail], epsilon = 1e-15);
        // The fork, hub (7) to crown, is r_F + Δ_F long.
        let fork_length = inputs.front_wheel_radius() + inputs[Input::ForkLengthAboveWheelRadius];
        assert_relative_eq!((crown - points.get(7)).norm(), fork_length, epsilon = 1e-15);
    }

    #[test]
    fn frame_lines_are_as_specified() {
        let points = nominal_points();
        assert_eq!(points.get(10).z, points.get(HEAD_TUBE_TOP).z, "the top tube is horizontal");
        let seat_tube = points.get(10) - points.get(5);
        assert_relative_eq!(seat_tube.cross(&(points.get(13) - points.get(5))).norm(), 0.0, epsilon = 1e-15);
        let chain_stay = nominal().inputs[Input::ChainStayLength];
        assert_relative_eq!((points.get(5) - points.get(2)).norm(), chain_stay, epsilon = 1e-15);
    }

    #[test]
    fn knee_closes_the_leg_chain_on_the_forward_side() {
        let geometry = nominal();
        let (calf, thigh) = (geometry.inputs[Input::CalfLength], geometry.inputs[Input::ThighLength]);
        let points = nominal_points();
        let (foot, hip, knee) = (points.get(5), points.get(13), points.get(14));
        assert_relative_eq!((knee - foot).norm(), calf, epsilon = 1e-14);
        assert_relative_eq!((knee - hip).norm(), thigh, epsilon = 1e-14);
        // F_k(d) of spec §3.1 vanishes at d = x14 − x5 ...
        let d = knee.x - foot.x;
        let (dz, dx) = (hip.z - foot.z, foot.x - hip.x);
        let f_k = |d: f64| {
            thigh.powi(2) - calf.powi(2) - dz.powi(2) - dx.powi(2) + 2.0 * dz * (calf.powi(2) - d.powi(2)).sqrt()
                - 2.0 * dx * d
        };
        assert_relative_eq!(f_k(d), 0.0, epsilon = 1e-14);
        // ... and it is the larger root: the knee mirrored in the foot-hip line, the other
        // root, has a smaller d.
        let line = (hip - foot).normalize();
        let mirrored = foot + 2.0 * (knee - foot).dot(&line) * line - (knee - foot);
        assert_relative_eq!(f_k(mirrored.x - foot.x), 0.0, epsilon = 1e-14);
        assert!(mirrored.x - foot.x < d);
        assert!((knee - foot).cross(&line).y < 0.0, "the knee lies forward of the foot-hip line");
    }

    #[test]
    fn elbows_close_the_arm_chains_behind_the_hand_shoulder_line() {
        let geometry = nominal();
        let (forearm, upper_arm) = (geometry.inputs[Input::LowerArmLength], geometry.inputs[Input::UpperArmLength]);
        let points = nominal_points();
        for (hand, shoulder, elbow) in [(19, 21, 23), (20, 22, 24)] {
            let (hand, shoulder, elbow) = (points.get(hand), points.get(shoulder), points.get(elbow));
            assert_eq!(elbow.y, hand.y, "each arm lies in a plane y = ±w_hb/2");
            assert_relative_eq!((elbow - hand).norm(), forearm, epsilon = 1e-14);
            assert_relative_eq!((elbow - shoulder).norm(), upper_arm, epsilon = 1e-14);
            let d = hand.x - elbow.x;
            let (dz, dx) = (shoulder.z - hand.z, hand.x - shoulder.x);
            let f_e = dz.powi(2) + dx.powi(2) + forearm.powi(2)
                - 2.0 * dz * (forearm.powi(2) - d.powi(2)).sqrt()
                - 2.0 * dx * d
                - upper_arm.powi(2);
            assert_relative_eq!(f_e, 0.0, epsilon = 1e-14);
            let line = shoulder - hand;
            assert!((elbow - hand).cross(&line).y > 0.0, "the elbow lies behind the hand-shoulder line");
        }
    }

    #[test]
    fn closed_chain_reports_each_failure() {
        let at = |x, z| Vector3::new(x, 0.0, z);
        let failure = |upper, side| match closed_chain(Joint::Knee, at(0.0, 0.0), upper, 0.4, 0.3, side) {
            Err(GeometryErrorKind::NoJointPosition { failure, .. }) => failure,
            other => panic!("expected a failure, got {other:?}"),
        };
        assert_eq!(failure(at(0.0, 0.8), Side::Clockwise), ChainFailure::TooFar { distance: 0.8, reach: 0.7 });
        assert!(matches!(failure(at(0.0, 0.05), Side::Clockwise), ChainFailure::TooClose { .. }));
        // Upper end level with the lower one: the joint on the clockwise side is below both.
        assert_eq!(failure(at(0.5, 0.0), Side::Clockwise), ChainFailure::BelowLowerEnd);
        // A 3-4-5 triangle: lower segment 0.4 and upper 0.3 over a span of 0.5 along x.
        let joint = closed_chain(Joint::Knee, at(0.0, 0.0), at(0.5, 0.0), 0.4, 0.3, Side::Anticlockwise).unwrap();
        assert_entries_near(&joint, &Vector2::new(0.32, 0.24), 1e-15);
    }

    #[test]
    fn nominal_front_end_gives_no_warning() {
        assert!(nominal_points().warnings().is_empty());
    }
}
