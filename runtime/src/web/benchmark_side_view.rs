//! The side view of the designer page, drawn from the benchmark parameter set (wheelbase,
//! trail, steer axis tilt, wheel radii, the frames' mass centres) and, for a geometry, its
//! points: the page draws the Whipple bicycle that the geometry and the library describe.

use serde_json::{Value, json};

use crate::ParameterSet;
use crate::geometry::{Geometry, GeometryError};

/// What the page needs to draw the bicycle from the side, in a frame with x forward and z
/// up from the rear contact (m): the benchmark parameters that place the wheels, the steer
/// axis and the two frames' mass centres, and for a geometry its 25 points.
pub(super) fn side_view(parameters: &ParameterSet, geometry: Option<&Geometry>) -> Result<Value, GeometryError> {
    let parameter = |name: &str| parameters.get(name);
    let points = match geometry {
        Some(geometry) => {
            let points = geometry.points()?;
            let named: serde_json::Map<String, Value> =
                points.into_iter().map(|(name, point)| (name.to_string(), json!([point.x, point.z]))).collect();
            Some(json!({ "points": named, "head_radius": geometry.get("head_radius").ok() }))
        }
        None => None,
    };
    // The benchmark frame's z points down.
    let centre = |x: &str, z: &str| Some([parameter(x)?, -parameter(z)?]);
    Ok(json!({
        "wheelbase": parameter("w"),
        "trail": parameter("c"),
        "steer_axis_tilt": parameter("lam"),
        "rear_wheel_radius": parameter("rR"),
        "front_wheel_radius": parameter("rF"),
        "rear_frame_centre": centre("xB", "zB"),
        "front_frame_centre": centre("xH", "zH"),
        "geometry": points,
    }))
}
