//! The page's sliders: the inputs of the nominal geometry that requests may change, and the
//! range each offers. A range is the input's realistic box ([`DesignInput::bounds`],
//! [`RIDER_MASS_BOUNDS`]) narrowed to the part around the nominal value on which the bicycle
//! can be analysed with the other inputs nominal: e.g. the nominal rider's arms stop
//! reaching the handlebar at a wheelbase of about 1.36 m, short of the box's 1.40 m.

use std::collections::BTreeMap;

use super::error::ApiError;
use crate::geometry::{Geometry, GeometryError};
use crate::inverse_design::DesignInput;

/// Rider masses the page offers (kg); the rider's body dimensions stay the nominal ones.
pub const RIDER_MASS_BOUNDS: (f64, f64) = (30.0, 150.0);

/// Points tried from the nominal value out to each end of the box; the first that cannot
/// be analysed is bisected back to the edge of the analysable part.
const SURVEY_SAMPLES: usize = 32;

/// A narrowed end lies on a grid of this many points per unit of the input (m, degrees,
/// kg), rounded toward the nominal value: short, readable bounds, finer than any slider step.
const GRID_PER_UNIT: f64 = 1e4;

/// One input that requests may change: its name in requests, its geometry key and unit,
/// the box of values requests may give (a designed shape lies within it) and the range the
/// page's slider offers.
#[derive(Debug, Clone)]
pub(super) struct Slider {
    pub name: &'static str,
    pub key: &'static str,
    pub unit: &'static str,
    pub bounds: (f64, f64),
    pub range: (f64, f64),
}

/// The sliders of `nominal`, each range narrowed to where `analysable` holds with the
/// other inputs at their nominal values.
pub(super) fn sliders(
    nominal: &Geometry,
    analysable: impl Fn(&Geometry) -> bool,
) -> Result<Vec<Slider>, GeometryError> {
    let boxes = DesignInput::ALL
        .into_iter()
        .map(|input| (input.key(), input.key(), input.unit(), input.bounds()))
        .chain([("rider_mass", "rider.mass", "kg", RIDER_MASS_BOUNDS)]);
    boxes
        .map(|(name, key, unit, bounds)| {
            let centre = nominal.get(key)?;
            let works = |value: f64| nominal.with_input(key, value).is_ok_and(|geometry| analysable(&geometry));
            let range = (analysable_end(centre, bounds.0, works), analysable_end(centre, bounds.1, works));
            Ok(Slider { name, key, unit, bounds, range })
        })
        .collect()
}

/// How far from `centre` toward `end` every surveyed value works: `end` itself, or the edge
/// where values stop working, found by bisection and rounded toward `centre`.
fn analysable_end(centre: f64, end: f64, works: impl Fn(f64) -> bool) -> f64 {
    let mut good = centre;
    for k in 1..=SURVEY_SAMPLES {
        let value = centre + (end - centre) * k as f64 / SURVEY_SAMPLES as f64;
        if works(value) {
            good = value;
            continue;
        }
        let mut bad = value;
        while (bad - good).abs() * GRID_PER_UNIT > 0.1 {
            let middle = 0.5 * (good + bad);
            if works(middle) { good = middle } else { bad = middle }
        }
        let grid = good * GRID_PER_UNIT;
        return if end > centre { grid.floor() } else { grid.ceil() } / GRID_PER_UNIT;
    }
    end
}

/// `nominal` with `changes` (request names → values), each a known slider's within its
/// bounds: beyond its range, the geometry says why it cannot be built.
pub(super) fn changed_geometry(
    sliders: &[Slider],
    nominal: &Geometry,
    changes: &BTreeMap<String, f64>,
) -> Result<Geometry, ApiError> {
    changes.iter().try_fold(nominal.clone(), |geometry, (name, &value)| {
        let Some(slider) = sliders.iter().find(|slider| slider.name == name) else {
            let names: Vec<&str> = sliders.iter().map(|slider| slider.name).collect();
            return Err(ApiError::invalid(format!(
                "geometry.{name} is not an adjustable input; the inputs are: {}",
                names.join(", ")
            )));
        };
        let (low, high) = slider.bounds;
        super::api::bounded(&format!("geometry.{name}"), value, low, high, slider.unit)?;
        Ok(geometry.with_input(slider.key, value)?)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_end_that_works_is_kept_and_one_that_does_not_is_found_from_the_centre() {
        assert_eq!(analysable_end(1.0, 2.0, |_| true), 2.0);
        assert_eq!(analysable_end(1.0, 2.0, |x| x <= 1.73219), 1.7321);
        assert_eq!(analysable_end(1.0, 0.0, |x| x >= 0.41234), 0.4124);
        // A failure between the centre and the first sample is found too.
        assert_eq!(analysable_end(1.0, 2.0, |x| x <= 1.01234), 1.0123);
    }
}
