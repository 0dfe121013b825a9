//! Parametric studies after Moore & Hubbard (2008): the weave and capsize speeds and
//! the self-stable speed intervals as one design quantity varies, all others held.
//!
//! A study varies either one input of a geometry ([`Geometry::with_input`], which
//! recomputes every dependent quantity as the generation spec's §10 prescribes) or one
//! parameter of a parameter set. The points of a [`Sweep`] are analysed independently and
//! in parallel. A point whose design is invalid (a geometry with no knee or elbow position,
//! a parameter set that fails [`params::validate`](crate::params::validate), …) carries its [`PointError`] instead of
//! ending the study, so one infeasible end of a range does not hide the rest; only a badly
//! posed study (an unknown name, a model whose parameters the baseline does not give, fewer
//! than two or more than [`MAX_POINTS`] points, non-finite bounds) is a [`StudyError`].

use std::fmt;

use rayon::prelude::*;
use serde::Serialize;
use serde::ser::{SerializeStruct, Serializer};

use crate::analysis::{AnalysisError, MAX_SPEED, Stability};
use crate::geometry::{Geometry, GeometryError};
use crate::models::{Model, ModelError};
use crate::params::BENCHMARK_PARAMETERS;
use crate::{Design, DesignError, ParameterSet};

/// Most points one sweep may have, so that a slip in the count fails at once instead of
/// exhausting memory and hours of computation.
pub const MAX_POINTS: usize = 100_000;

/// The design a study starts from and varies.
#[derive(Debug, Clone)]
pub enum Baseline {
    /// A bicycle and rider from geometry: the varied name is a geometry input key.
    Geometry(Box<Geometry>),
    /// A parameter set: the varied name is one of the model's parameters.
    Parameters(ParameterSet),
}

impl Baseline {
    fn source(&self) -> String {
        match self {
            Baseline::Geometry(geometry) => geometry.source(),
            Baseline::Parameters(set) => set.source.clone(),
        }
    }

    /// Whether the designs derived from the baseline give the parameter `name`: a
    /// geometry gives the benchmark parameters.
    fn provides(&self, name: &str) -> bool {
        match self {
            Baseline::Geometry(_) => BENCHMARK_PARAMETERS.contains(&name),
            Baseline::Parameters(set) => set.get(name).is_some(),
        }
    }
}

/// One quantity of a baseline design, to be varied.
#[derive(Debug, Clone)]
pub struct Study {
    model: &'static Model,
    baseline: Baseline,
    parameter: String,
    nominal_value: f64,
    unit: &'static str,
    label: String,
}

/// The values a study visits and the speeds it analyses.
#[derive(Debug, Clone, PartialEq)]
pub struct Sweep {
    values: Vec<f64>,
    max_speed: f64,
}

/// The analysis of one value of the varied quantity.
#[derive(Debug)]
pub struct StudyPoint {
    /// The value of the varied quantity (its unit is [`Study::unit`]).
    pub value: f64,
    /// The critical speeds on `[0, max_speed]`, or why the design at this value is invalid.
    pub outcome: Result<Stability, PointError>,
    /// Unusual but admissible features of a geometry at this value (spec §10, caveat 1).
    pub warnings: Vec<String>,
}

impl Study {
    /// A study of `parameter` of `baseline` analysed with `model`: a geometry input key
    /// (`table.key`, or the bare key where it is unique) or a model parameter name. The
    /// baseline must give every parameter of the model.
    pub fn new(model: &'static Model, baseline: Baseline, parameter: &str) -> Result<Self, StudyError> {
        // A parameter the baseline lacks would fail every point alike.
        let missing: Vec<&'static str> =
            model.parameters.iter().map(|p| p.name).filter(|&name| !baseline.provides(name)).collect();
        if !missing.is_empty() {
            return Err(StudyError::Model(ModelError::MissingParameters {
                model: model.name,
                source: baseline.source(),
                missing,
            }));
        }
        let (nominal_value, unit, label) = match &baseline {
            Baseline::Geometry(geometry) => {
                let value = geometry.get(parameter).map_err(StudyError::UnknownInput)?;
                // A known input has exactly one qualified key, equal to it or ending in it.
                let qualified = geometry
                    .input_keys()
                    .into_iter()
                    .find(|key| key == parameter || key.split_once('.').is_some_and(|(_, bare)| bare == parameter))
                    .unwrap_or_else(|| parameter.to_string());
                (value, geometry_input_unit(&qualified), geometry_input_label(&qualified))
            }
            Baseline::Parameters(set) => {
                let unknown = || StudyError::UnknownParameter {
                    name: parameter.to_string(),
                    model: model.name,
                    known: model.parameters.iter().map(|p| p.name).collect(),
                };
                let declared = model.parameters.iter().find(|p| p.name == parameter).ok_or_else(unknown)?;
                let label = format!("{} {parameter}", declared.meaning);
                (set.get(parameter).ok_or_else(unknown)?, declared.unit, label)
            }
        };
        Ok(Self { model, baseline, parameter: parameter.to_string(), nominal_value, unit, label })
    }

    /// The varied quantity's name as given to [`Study::new`].
    pub fn parameter(&self) -> &str {
        &self.parameter
    }

    /// The baseline's value of the varied quantity.
    pub fn nominal_value(&self) -> f64 {
        self.nominal_value
    }

    /// The unit of the varied quantity (SI; geometry angles in degrees).
    pub fn unit(&self) -> &'static str {
        self.unit
    }

    /// The varied quantity in words, e.g. `head tube angle` or `trail c`.
    pub fn label(&self) -> &str {
        &self.label
    }

    /// Where the baseline came from (a file path or library name).
    pub fn source(&self) -> String {
        self.baseline.source()
    }

    /// The design with the varied quantity at `value`, and any geometry warnings.
    pub fn design_at(&self, value: f64) -> Result<(Design, Vec<String>), PointError> {
        let (parameters, warnings) = match &self.baseline {
            Baseline::Geometry(geometry) => {
                let varied = geometry.with_input(&self.parameter, value)?;
                let warnings = varied.warnings()?.iter().map(ToString::to_string).collect();
                (varied.benchmark_parameters()?, warnings)
            }
            Baseline::Parameters(set) => {
                let mut varied = set.clone();
                varied.set(self.parameter.as_str(), value);
                varied.source = format!("{} with {} = {value} {}", set.source, self.parameter, self.unit);
                (varied, Vec::new())
            }
        };
        let design = Design::new(self.model, parameters)?;
        let mut warnings = warnings;
        warnings.extend(design.warnings().iter().map(ToString::to_string));
        Ok((design, warnings))
    }

    /// The analysis at one value of the varied quantity.
    pub fn point(&self, value: f64, max_speed: f64) -> StudyPoint {
        let (outcome, warnings) = match self.design_at(value) {
            Ok((design, warnings)) => (design.stability(max_speed).map_err(PointError::from), warnings),
            Err(error) => (Err(error), Vec::new()),
        };
        StudyPoint { value, outcome, warnings }
    }

    /// Every point of `sweep`, in order, computed in parallel; `on_point` is called once as
    /// each point is done (from any thread), e.g. to advance a progress bar.
    pub fn run(&self, sweep: &Sweep, on_point: impl Fn() + Sync) -> Vec<StudyPoint> {
        sweep.values.par_iter().map(|&value| self.point(value, sweep.max_speed)).inspect(|_| on_point()).collect()
    }
}

impl Sweep {
    /// `count` values evenly spaced from `from` to `to`, both included (2 to [`MAX_POINTS`]),
    /// each analysed on speeds `[0, max_speed]` (m/s, at most [`MAX_SPEED`]).
    pub fn evenly_spaced(from: f64, to: f64, count: usize, max_speed: f64) -> Result<Self, StudyError> {
        for (bound, value) in [("start", from), ("end", to)] {
            if !value.is_finite() {
                return Err(StudyError::NonFiniteBound { bound, value });
            }
        }
        if from == to {
            return Err(StudyError::EmptyRange { value: from });
        }
        if count < 2 {
            return Err(StudyError::TooFewPoints { count });
        }
        if count > MAX_POINTS {
            return Err(StudyError::TooManyPoints { count });
        }
        if !(max_speed.is_finite() && max_speed > 0.0 && max_speed <= MAX_SPEED) {
            return Err(StudyError::InvalidMaxSpeed { value: max_speed });
        }
        let last = (count - 1) as f64;
        // The weighted form gives the ends exactly.
        let values = (0..count)
            .map(|i| {
                let t = i as f64 / last;
                from * (1.0 - t) + to * t
            })
            .collect();
        Ok(Self { values, max_speed })
    }

    /// The values of the varied quantity, in order.
    pub fn values(&self) -> &[f64] {
        &self.values
    }

    /// The highest speed analysed (m/s).
    pub fn max_speed(&self) -> f64 {
        self.max_speed
    }
}

impl StudyPoint {
    /// The critical speeds, when the design at this value is valid.
    pub fn stability(&self) -> Option<&Stability> {
        self.outcome.as_ref().ok()
    }

    /// The weave speed (m/s), where the self-stable range begins.
    pub fn weave_speed(&self) -> Option<f64> {
        self.stability().and_then(|s| s.weave_speed)
    }

    /// The capsize speed (m/s), where the self-stable range ends.
    pub fn capsize_speed(&self) -> Option<f64> {
        self.stability().and_then(|s| s.capsize_speed)
    }
}

/// `{"value", "weave_speed", "capsize_speed", "stable_intervals"}` with speeds in m/s
/// (`null` when absent), plus `"error"` for an invalid design and `"warnings"` when there
/// are any.
impl Serialize for StudyPoint {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let fields = 4 + usize::from(self.outcome.is_err()) + usize::from(!self.warnings.is_empty());
        let mut row = serializer.serialize_struct("StudyPoint", fields)?;
        row.serialize_field("value", &self.value)?;
        row.serialize_field("weave_speed", &self.weave_speed())?;
        row.serialize_field("capsize_speed", &self.capsize_speed())?;
        let no_intervals = Vec::new();
        row.serialize_field("stable_intervals", self.stability().map_or(&no_intervals, |s| &s.stable_intervals))?;
        if let Err(error) = &self.outcome {
            row.serialize_field("error", &error.to_string())?;
        }
        if !self.warnings.is_empty() {
            row.serialize_field("warnings", &self.warnings)?;
        }
        row.end()
    }
}

/// The unit of a geometry input (`table.key`), by the file format's conventions: angles
/// carry `_deg`, the rider's mass is in kg, the tube density in kg/m³ and every other input
/// is a length.
fn geometry_input_unit(qualified_key: &str) -> &'static str {
    match qualified_key {
        "rider.mass" => "kg",
        "frame.tube_density" => "kg/m^3",
        _ if qualified_key.ends_with("_deg") => "deg",
        _ => "m",
    }
}

/// A geometry input (`table.key`) in words: `rider.hunch_angle_deg` → `rider hunch angle`;
/// the frame's inputs are named without their table.
fn geometry_input_label(qualified_key: &str) -> String {
    let words = qualified_key.strip_prefix("frame.").unwrap_or(qualified_key).replace(['.', '_'], " ");
    words.strip_suffix(" deg").unwrap_or(&words).to_string()
}

/// Why a study cannot be run as posed.
#[derive(Debug, Clone, PartialEq)]
pub enum StudyError {
    /// The varied name is not an input of the geometry.
    UnknownInput(GeometryError),
    /// The varied name is not a parameter of the model (or the set lacks it).
    UnknownParameter {
        /// The varied name.
        name: String,
        /// The model's name.
        model: &'static str,
        /// The model's parameter names.
        known: Vec<&'static str>,
    },
    /// The baseline does not give every parameter of the model.
    Model(ModelError),
    /// A bound of the range is NaN or infinite.
    NonFiniteBound {
        /// Which bound: `start` or `end`.
        bound: &'static str,
        /// Its value, in the varied quantity's unit.
        value: f64,
    },
    /// The range starts and ends at the same value.
    EmptyRange {
        /// The value both bounds have, in the varied quantity's unit.
        value: f64,
    },
    /// Fewer than two points: a sweep includes both ends.
    TooFewPoints {
        /// The number of points asked for.
        count: usize,
    },
    /// More than [`MAX_POINTS`] points.
    TooManyPoints {
        /// The number of points asked for.
        count: usize,
    },
    /// The highest speed is not positive and at most [`MAX_SPEED`].
    InvalidMaxSpeed {
        /// The highest speed given (m/s).
        value: f64,
    },
}

impl fmt::Display for StudyError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StudyError::UnknownInput(error) => error.fmt(f),
            StudyError::Model(error) => error.fmt(f),
            StudyError::UnknownParameter { name, model, known } => {
                write!(
                    f,
                    "`{name}` is not a parameter of the model `{model}`; the parameters are: {}",
                    known.join(", ")
                )
            }
            StudyError::NonFiniteBound { bound, value } => {
                write!(f, "the {bound} of the range must be a finite number, got {value}")
            }
            StudyError::EmptyRange { value } => write!(f, "the range starts and ends at {value}: nothing to vary"),
            StudyError::TooFewPoints { count } => {
                write!(f, "a sweep needs at least 2 points (both ends of the range), got {count}")
            }
            StudyError::TooManyPoints { count } => {
                write!(f, "a sweep may have at most {MAX_POINTS} points, got {count}")
            }
            StudyError::InvalidMaxSpeed { value } => {
                write!(f, "the highest speed must be positive and at most {MAX_SPEED} m/s, got {value}")
            }
        }
    }
}

impl std::error::Error for StudyError {}

/// Why the design at one point of a study cannot be analysed.
#[derive(Debug)]
pub enum PointError {
    /// The geometry admits no bicycle at this value (e.g. the arms cannot reach the bars).
    Geometry(GeometryError),
    /// The parameter set is not a physical bicycle, or cannot be analysed.
    Design(DesignError),
    /// The stability analysis failed.
    Analysis(AnalysisError),
}

impl fmt::Display for PointError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PointError::Geometry(error) => error.fmt(f),
            PointError::Design(error) => error.fmt(f),
            PointError::Analysis(error) => error.fmt(f),
        }
    }
}

impl std::error::Error for PointError {}

impl From<GeometryError> for PointError {
    fn from(error: GeometryError) -> Self {
        PointError::Geometry(error)
    }
}

impl From<DesignError> for PointError {
    fn from(error: DesignError) -> Self {
        PointError::Design(error)
    }
}

impl From<AnalysisError> for PointError {
    fn from(error: AnalysisError) -> Self {
        PointError::Analysis(error)
    }
}

#[cfg(test)]
mod tests {
    use std::sync::atomic::{AtomicUsize, Ordering};

    use serde_json::{Value, json};

    use super::*;
    use crate::geometry::{GeometryErrorKind, nominal};
    use crate::params::library;
    use crate::{analysis, models};

    fn whipple() -> &'static Model {
        models::find(models::DEFAULT_MODEL).unwrap()
    }

    fn geometry_study(key: &str) -> Study {
        Study::new(whipple(), Baseline::Geometry(Box::new(nominal())), key).unwrap()
    }

    /// Weave and capsize speeds (m/s) over `count` evenly spaced values of a nominal input;
    /// every point must have both.
    fn critical_speeds(key: &str, from: f64, to: f64, count: usize) -> Vec<(f64, f64)> {
        let sweep = Sweep::evenly_spaced(from, to, count, analysis::DEFAULT_MAX_SPEED).unwrap();
        geometry_study(key)
            .run(&sweep, || {})
            .iter()
            .map(|point| match (point.weave_speed(), point.capsize_speed()) {
                (Some(weave), Some(capsize)) => (weave, capsize),
                _ => panic!("{key} = {}: no stable range: {:?}", point.value, point.outcome),
            })
            .collect()
    }

    /// Whether each entry exceeds the one before.
    fn rising(values: impl IntoIterator<Item = f64>) -> bool {
        values.into_iter().collect::<Vec<_>>().windows(2).all(|pair| pair[1] > pair[0])
    }

    fn falling(values: impl IntoIterator<Item = f64>) -> bool {
        rising(values.into_iter().map(|value| -value))
    }

    #[test]
    fn sweeps_include_both_ends_evenly_spaced() {
        let sweep = Sweep::evenly_spaced(0.4, 0.9, 6, 10.0).unwrap();
        assert_eq!(sweep.values().len(), 6);
        assert_eq!((sweep.values()[0], sweep.values()[5]), (0.4, 0.9));
        for (value, expected) in sweep.values().iter().zip([0.4, 0.5, 0.6, 0.7, 0.8, 0.9]) {
            assert!((value - expected).abs() < 1e-15, "{value} instead of {expected}");
        }
        assert_eq!(sweep.max_speed(), 10.0);
        // A falling range is visited from its start.
        assert_eq!(Sweep::evenly_spaced(72.0, 65.0, 2, 10.0).unwrap().values(), [72.0, 65.0]);
    }

    #[test]
    fn badly_posed_sweeps_are_refused() {
        use StudyError::*;
        let refused = |from, to, count, max_speed| Sweep::evenly_spaced(from, to, count, max_speed).unwrap_err();
        assert!(matches!(refused(0.0, 1.0, 1, 10.0), TooFewPoints { count: 1 }));
        assert!(matches!(refused(0.0, 1.0, 0, 10.0), TooFewPoints { count: 0 }));
        assert!(matches!(refused(f64::NAN, 1.0, 5, 10.0), NonFiniteBound { bound: "start", .. }));
        assert!(matches!(refused(0.0, f64::INFINITY, 5, 10.0), NonFiniteBound { bound: "end", .. }));
        assert!(matches!(refused(0.5, 0.5, 5, 10.0), EmptyRange { value: 0.5 }));
        assert!(matches!(refused(0.0, 1.0, 5, 0.0), InvalidMaxSpeed { .. }));
        assert!(matches!(refused(0.0, 1.0, 5, 2.0 * MAX_SPEED), InvalidMaxSpeed { .. }));
        assert!(matches!(refused(0.0, 1.0, MAX_POINTS + 1, 10.0), TooManyPoints { .. }));
        assert!(Sweep::evenly_spaced(0.0, 1.0, MAX_POINTS, MAX_SPEED).is_ok());
        assert!(refused(0.0, 1.0, 1, 10.0).to_string().contains("at least 2 points"));
    }

    #[test]
    fn unknown_names_are_refused_with_the_known_ones() {
        let error = Study::new(whipple(), Baseline::Geometry(Box::new(nominal())), "front_wheel_radius").unwrap_err();
        let StudyError::UnknownInput(inner) = &error else { panic!("{error:?}") };
        assert!(matches!(inner.kind(), GeometryErrorKind::UnknownInput { .. }));
        assert!(error.to_string().contains("`front_wheel_radius` is not a geometry input"), "{error}");
        let error = Study::new(whipple(), Baseline::Parameters(library::benchmark()), "trail").unwrap_err();
        assert!(
            error
                .to_string()
                .starts_with("`trail` is not a parameter of the model `whipple`; the parameters are: w, c"),
            "{error}"
        );
    }

    #[test]
    fn a_model_the_baseline_has_no_parameters_for_is_refused() {
        let rider_lean = models::find("rider_lean").unwrap();
        for baseline in [Baseline::Geometry(Box::new(nominal())), Baseline::Parameters(library::benchmark())] {
            let error = Study::new(rider_lean, baseline, "trail").unwrap_err();
            let StudyError::Model(ModelError::MissingParameters { ref missing, .. }) = error else {
                panic!("{error:?}")
            };
            assert_eq!(missing[..2], ["mU", "xU"], "{error}");
            assert!(
                error.to_string().contains("the model `rider_lean` needs parameters that are missing: mU"),
                "{error}"
            );
        }
    }

    #[test]
    fn names_resolve_to_nominal_values_and_units() {
        let study = geometry_study("head_tube_angle_deg");
        assert_eq!((study.nominal_value(), study.unit()), (73.0, "deg"));
        let study = geometry_study("mass");
        assert_eq!((study.nominal_value(), study.unit()), (70.0, "kg"));
        assert_eq!(geometry_study("frame.trail").unit(), "m");
        assert_eq!(geometry_study("tube_density").unit(), "kg/m^3");
        assert_eq!(study.label(), "rider mass");
        assert_eq!(geometry_study("frame.head_tube_angle_deg").label(), "head tube angle");
        assert_eq!(geometry_study("hunch_angle_deg").label(), "rider hunch angle");
        assert_eq!(geometry_study("front_wheel_diameter").label(), "front wheel diameter");
        let study = Study::new(whipple(), Baseline::Parameters(library::benchmark()), "lam").unwrap();
        assert_eq!((study.nominal_value(), study.unit()), (std::f64::consts::PI / 10.0, "rad"));
        assert_eq!(study.label(), "steer axis tilt from vertical lam");
    }

    /// Regression pin of the nominal bicycle's self-stable range (docs/nominal-range.md
    /// compares it with the paper's 3.59–4.88 m/s).
    #[test]
    fn nominal_geometry_stable_range_is_pinned() {
        let study = geometry_study("trail");
        let point = study.point(study.nominal_value(), analysis::DEFAULT_MAX_SPEED);
        let stability = point.stability().unwrap();
        let (weave, capsize) = (3.6516654723508344, 5.194628468968982);
        assert_eq!(stability.stable_intervals.len(), 1, "{stability:?}");
        let (lower, upper) = stability.stable_intervals[0];
        assert!((lower - weave).abs() < 1e-9 && (upper - capsize).abs() < 1e-9, "[{lower}, {upper}] m/s");
        assert_eq!(stability.stable_range, Some((lower, Some(upper))));
        assert!(point.warnings.is_empty());
    }

    #[test]
    fn a_larger_front_wheel_lowers_both_speeds_the_capsize_speed_faster() {
        let speeds = critical_speeds("front_wheel_diameter", 0.40, 0.90, 11);
        assert!(falling(speeds.iter().map(|s| s.0)), "weave: {speeds:?}");
        assert!(falling(speeds.iter().map(|s| s.1)), "capsize: {speeds:?}");
        // The range shrinks at every step: the capsize speed falls by more than the weave speed.
        assert!(falling(speeds.iter().map(|s| s.1 - s.0)), "range: {speeds:?}");
    }

    #[test]
    fn a_slacker_head_tube_raises_the_weave_speed_and_barely_moves_the_capsize_speed() {
        let speeds = critical_speeds("head_tube_angle_deg", 65.0, 72.0, 11);
        // From 65° (slackest) to 72°, so the weave speed falls along the sweep.
        assert!(falling(speeds.iter().map(|s| s.0)), "weave: {speeds:?}");
        let capsize: Vec<f64> = speeds.iter().map(|s| s.1).collect();
        let (lowest, highest) = capsize.iter().fold((f64::INFINITY, 0.0_f64), |(lo, hi), &v| (lo.min(v), hi.max(v)));
        assert!(highest - lowest < 0.05 * lowest, "capsize: {capsize:?}");
    }

    #[test]
    fn more_trail_raises_the_weave_speed_and_widens_the_range() {
        let speeds = critical_speeds("trail", 0.005, 0.12, 11);
        assert!(rising(speeds.iter().map(|s| s.0)), "weave: {speeds:?}");
        assert!(rising(speeds.iter().map(|s| s.1 - s.0)), "range: {speeds:?}");
        let untrailed = geometry_study("trail").point(0.0, analysis::DEFAULT_MAX_SPEED);
        let stability = untrailed.stability().unwrap();
        assert!(stability.stable_intervals.is_empty() && stability.weave_speed.is_none(), "{stability:?}");
    }

    #[test]
    fn a_longer_wheelbase_raises_both_speeds() {
        let speeds = critical_speeds("wheelbase", 0.90, 1.30, 11);
        assert!(rising(speeds.iter().map(|s| s.0)), "weave: {speeds:?}");
        assert!(rising(speeds.iter().map(|s| s.1)), "capsize: {speeds:?}");
    }

    #[test]
    fn infeasible_points_carry_their_error_and_the_rest_are_analysed() {
        // Between w = 1.3 m and 1.4 m the rider's arms stop reaching the handlebar.
        let sweep = Sweep::evenly_spaced(1.0, 1.5, 6, analysis::DEFAULT_MAX_SPEED).unwrap();
        let points = geometry_study("wheelbase").run(&sweep, || {});
        let (valid, failed): (Vec<&StudyPoint>, Vec<&StudyPoint>) = points.iter().partition(|p| p.outcome.is_ok());
        assert_eq!(valid.len(), 4);
        assert!(valid.iter().all(|p| p.value < 1.35 && p.weave_speed().is_some()));
        assert!(failed.iter().all(|p| p.value > 1.35));
        let last = serde_json::to_value(&points[5]).unwrap();
        assert_eq!(last["weave_speed"], Value::Null);
        assert_eq!(last["stable_intervals"], json!([]));
        let message = last["error"].as_str().unwrap();
        assert!(message.contains("frame.wheelbase = 1.5 m: the arms cannot reach the handlebar"), "{message}");
    }

    #[test]
    fn geometry_warnings_follow_the_point() {
        let point = geometry_study("front_wheel_diameter").point(0.9, analysis::DEFAULT_MAX_SPEED);
        assert!(point.weave_speed().is_some());
        assert_eq!(point.warnings.len(), 1, "{:?}", point.warnings);
        let row = serde_json::to_value(&point).unwrap();
        assert!(row["warnings"][0].as_str().unwrap().contains("head tube runs downward"), "{row}");
        assert!(row.get("error").is_none());
    }

    #[test]
    fn a_parameter_study_of_the_benchmark_reproduces_its_published_weave_speed() {
        let study = Study::new(whipple(), Baseline::Parameters(library::benchmark()), "c").unwrap();
        let point = study.point(study.nominal_value(), analysis::DEFAULT_MAX_SPEED);
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/data/meijaard2007.json");
        let published: Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
        let weave = published["critical_speeds"]["weave_speed_vw"].as_f64().unwrap();
        assert!((point.weave_speed().unwrap() - weave).abs() < 1e-9, "{:?}", point.outcome);

        let mass_study = Study::new(whipple(), Baseline::Parameters(library::benchmark()), "mB").unwrap();
        let point = mass_study.point(-1.0, analysis::DEFAULT_MAX_SPEED);
        assert!(matches!(point.outcome, Err(PointError::Design(DesignError::Parameters(_)))), "{:?}", point.outcome);
        assert!(point.outcome.unwrap_err().to_string().contains("with mB = -1 kg"));
    }

    #[test]
    fn run_reports_every_point_once_and_keeps_the_order() {
        let sweep = Sweep::evenly_spaced(0.02, 0.1, 9, analysis::DEFAULT_MAX_SPEED).unwrap();
        let done = AtomicUsize::new(0);
        let points = geometry_study("trail").run(&sweep, || {
            done.fetch_add(1, Ordering::Relaxed);
        });
        assert_eq!(done.into_inner(), 9);
        let values: Vec<f64> = points.iter().map(|p| p.value).collect();
        assert_eq!(values, sweep.values());
    }
}
