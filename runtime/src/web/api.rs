//! The JSON routes: requests, their validation and the answers.

use std::collections::BTreeMap;
use std::sync::Arc;

use axum::Json;
use axum::extract::State;
use axum::extract::rejection::JsonRejection;
use serde::Deserialize;
use serde_json::{Value, json};

use super::AppState;
use super::benchmark_side_view::side_view;
use super::error::ApiError;
use super::sliders::{Slider, changed_geometry};
use crate::analysis::{DEFAULT_MAX_SPEED, MAX_SPEED, Stability};
use crate::control::FeedbackPath;
use crate::geometry::Geometry;
use crate::inverse_design::{self, DesignInput, Target};
use crate::models::Model;
use crate::params::library;
use crate::simulation::{self, Loads, Settings, Start};
use crate::uncertainty::UncertainInputs;
use crate::{Design, ParameterSet};

/// Speeds in an eigenvalue sweep, evenly spaced from 0 to the maximum speed.
pub const SWEEP_POINTS: usize = 201;

/// Maximum speed of the eigenvalue sweep when the request gives none (m/s).
const DEFAULT_SWEEP_SPEED: f64 = 10.0;

/// `value` of the request field `name`, checked to lie within `low..=high` (in `unit`) and
/// not to be subnormal: a speed, duration or length of 5e-324 is no physical quantity, and
/// only makes every later figure meaningless.
pub(super) fn bounded(name: &str, value: f64, low: f64, high: f64, unit: &str) -> Result<f64, ApiError> {
    let shown = shown(value);
    if !(low..=high).contains(&value) {
        return Err(ApiError::invalid(format!(
            "{name} = {shown} {unit} is out of range: expected {low} to {high} {unit}"
        )));
    }
    if value != 0.0 && !value.is_normal() {
        return Err(ApiError::invalid(format!(
            "{name} = {shown} {unit} is subnormal: expected 0 or a magnitude of at least {:e} {unit}",
            f64::MIN_POSITIVE
        )));
    }
    Ok(value)
}

/// `value` as people write it: `0.5`, `25`, and in exponent form when very large or small
/// (`1e308`, not its 309 digits).
fn shown(value: f64) -> String {
    if value == 0.0 || (1e-6..1e15).contains(&value.abs()) { value.to_string() } else { format!("{value:e}") }
}

/// `GET /api/bicycles`: the listing made once, when the router is.
pub(super) async fn bicycles(State(state): State<Arc<AppState>>) -> Json<Value> {
    Json(state.listing.clone())
}

/// The usable library bicycles and the sliders of the `nominal` geometry.
pub(super) fn listing(nominal: &Geometry, sliders: &[Slider]) -> Value {
    let bicycles: Vec<Value> = library::entries()
        .into_iter()
        .filter(|entry| entry.valid.is_ok())
        .map(|entry| json!({ "name": entry.name, "description": entry.description }))
        .collect();
    let inputs: Vec<Value> = sliders
        .iter()
        .map(|slider| {
            let value = nominal.get(slider.key).ok();
            let (min, max) = slider.range;
            json!({ "name": slider.name, "unit": slider.unit, "min": min, "max": max, "value": value })
        })
        .collect();
    json!({
        "bicycles": bicycles,
        "geometry": { "source": nominal.source(), "inputs": inputs },
    })
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct AnalyseRequest {
    bicycle: Option<String>,
    geometry: Option<BTreeMap<String, f64>>,
    max_speed: Option<f64>,
    /// A speed to check (m/s): is the bicycle self-stable there, and by how much not?
    check_speed: Option<f64>,
}

/// `POST /api/analyse`.
pub(super) async fn analyse(
    State(state): State<Arc<AppState>>,
    request: Result<Json<AnalyseRequest>, JsonRejection>,
) -> Result<Json<Value>, ApiError> {
    let Json(request) = request?;
    let max_speed = request.max_speed.unwrap_or(DEFAULT_SWEEP_SPEED);
    if max_speed <= 0.0 {
        return Err(ApiError::invalid(format!(
            "max_speed = {max_speed} m/s is out of range: expected more than 0 and at most {DEFAULT_MAX_SPEED} m/s"
        )));
    }
    bounded("max_speed", max_speed, 0.0, DEFAULT_MAX_SPEED, "m/s")?;
    if let Some(speed) = request.check_speed {
        bounded("check_speed", speed, 0.0, MAX_SPEED, "m/s")?;
    }
    let (parameters, geometry) = chosen_bicycle(&state, request.bicycle.as_deref(), request.geometry.as_ref())?;
    Ok(Json(analysis_with_eigenvalues(state.model, parameters, geometry.as_ref(), max_speed, request.check_speed)?))
}

/// The answer of `POST /api/analyse` for a validated request: the [`Analysis`] and the
/// eigenvalues from 0 to `max_speed`.
fn analysis_with_eigenvalues(
    model: &'static Model,
    parameters: ParameterSet,
    geometry: Option<&Geometry>,
    max_speed: f64,
    check_speed: Option<f64>,
) -> Result<Value, ApiError> {
    let Analysis { design, stability, side_view, warnings } = Analysis::new(model, parameters, geometry, check_speed)?;
    let rider_effort = match (check_speed, FeedbackPath::steer_on_lean_rate(model)) {
        (Some(speed), Some(path)) => {
            let gains = design.stabilising_gains(speed, path).map_err(|error| ApiError::invalid(error.to_string()))?;
            let intervals: Vec<[Option<f64>; 2]> = gains.intervals.iter().map(|&(lo, hi)| [lo, hi]).collect();
            json!({
                "speed": speed,
                "input": path.input_name(model),
                "state": path.state.name(model),
                "stabilising_gains": intervals,
                "least_gain": gains.least_gain,
            })
        }
        _ => Value::Null,
    };
    let speeds: Vec<f64> = (0..SWEEP_POINTS).map(|k| max_speed * k as f64 / (SWEEP_POINTS - 1) as f64).collect();
    let uncertainty = speed_uncertainty(&design, check_speed);
    Ok(json!({
        "source": design.parameters().source,
        "stability": stability,
        "speed_check": check_speed.map(|speed| stability.at(speed)),
        "rider_effort": rider_effort,
        "speeds": speeds,
        "eigenvalues": design.eigenvalue_sweep(&speeds),
        "side_view": side_view,
        "warnings": warnings,
        "uncertainty": uncertainty,
    }))
}

/// The first-order standard uncertainties (m/s) of the weave and capsize speeds,
/// `{"weave_speed_std", "capsize_speed_std"}`, where the bicycle's parameters carry
/// uncertainties that are not all zero; else null.
fn speed_uncertainty(design: &Design, check_speed: Option<f64>) -> Value {
    let Ok(inputs) = UncertainInputs::from_parameter_set(design.model(), design.parameters()) else {
        return Value::Null;
    };
    if inputs.inputs().iter().all(|input| input.std == 0.0) {
        return Value::Null;
    }
    match design.critical_speed_uncertainty(&inputs.covariance(), analysed_to(check_speed)) {
        Ok(found) => json!({
            "weave_speed_std": found.weave.map(|speed| speed.std),
            "capsize_speed_std": found.capsize.map(|speed| speed.std),
        }),
        // A double root has no first-order band: the page shows the speeds alone.
        Err(_) => Value::Null,
    }
}

/// The highest speed analysed: the checked speed when that is above the default range, as
/// `bikedyn stability` does.
fn analysed_to(check_speed: Option<f64>) -> f64 {
    check_speed.map_or(DEFAULT_MAX_SPEED, |speed| speed.max(DEFAULT_MAX_SPEED))
}

/// Everything of an analysis that can fail.
struct Analysis {
    design: Design,
    stability: Stability,
    side_view: Value,
    warnings: Vec<String>,
}

impl Analysis {
    fn new(
        model: &'static Model,
        parameters: ParameterSet,
        geometry: Option<&Geometry>,
        check_speed: Option<f64>,
    ) -> Result<Analysis, ApiError> {
        let design = Design::new(model, parameters).map_err(|error| ApiError::invalid(error.to_string()))?;
        let stability =
            design.stability(analysed_to(check_speed)).map_err(|error| ApiError::invalid(error.to_string()))?;
        let mut warnings: Vec<String> = match geometry {
            Some(geometry) => geometry.warnings()?.iter().map(ToString::to_string).collect(),
            None => Vec::new(),
        };
        warnings.extend(design.warnings().iter().map(ToString::to_string));
        let side_view = side_view(design.parameters(), geometry)?;
        Ok(Analysis { design, stability, side_view, warnings })
    }
}

/// Whether the nominal geometry changed to `geometry` can be analysed.
pub(super) fn analysable(model: &'static Model, geometry: &Geometry) -> bool {
    geometry
        .benchmark_parameters()
        .is_ok_and(|parameters| Analysis::new(model, parameters, Some(geometry), None).is_ok())
}

/// The parameters of a library bicycle or of the nominal geometry with changes, and that
/// geometry.
fn chosen_bicycle(
    state: &AppState,
    bicycle: Option<&str>,
    changes: Option<&BTreeMap<String, f64>>,
) -> Result<(ParameterSet, Option<Geometry>), ApiError> {
    match (bicycle, changes) {
        (Some(_), Some(_)) => Err(ApiError::invalid("give either a bicycle or geometry changes, not both")),
        (Some(name), None) => {
            let parameters = library::bicycle(name).map_err(|error| ApiError::invalid(format!("bicycle: {error}")))?;
            Ok((parameters, None))
        }
        (None, changes) => {
            let geometry = changed_geometry(&state.sliders, &state.nominal, changes.unwrap_or(&BTreeMap::new()))?;
            Ok((geometry.benchmark_parameters()?, Some(geometry)))
        }
    }
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct DesignRequest {
    #[serde(default)]
    geometry: BTreeMap<String, f64>,
    weave_below: f64,
    capsize_above: Option<f64>,
    #[serde(default = "all_design_inputs")]
    vary: Vec<DesignInput>,
}

fn all_design_inputs() -> Vec<DesignInput> {
    DesignInput::ALL.to_vec()
}

/// `POST /api/design`.
pub(super) async fn design(
    State(state): State<Arc<AppState>>,
    request: Result<Json<DesignRequest>, JsonRejection>,
) -> Result<Json<Value>, ApiError> {
    let Json(request) = request?;
    let start = changed_geometry(&state.sliders, &state.nominal, &request.geometry)?;
    // The weave bound alone first, so that each error is the one of its field.
    Target::new(request.weave_below, None).map_err(|error| ApiError::invalid(format!("weave_below: {error}")))?;
    bounded("weave_below", request.weave_below, 0.0, MAX_SPEED, "m/s")?;
    if let Some(capsize) = request.capsize_above {
        bounded("capsize_above", capsize, 0.0, MAX_SPEED, "m/s")?;
    }
    let target = Target::new(request.weave_below, request.capsize_above)
        .map_err(|error| ApiError::invalid(format!("capsize_above: {error}")))?;
    // The search takes up to a second of computation: off the threads that serve requests.
    let outcome =
        tokio::task::spawn_blocking(move || inverse_design::design(state.model, &start, &request.vary, &target))
            .await
            .map_err(|error| ApiError::internal(format!("the design failed: {error}")))?
            .map_err(|error| ApiError::invalid(error.to_string()))?;
    Ok(Json(json!({ "target": target, "outcome": outcome })))
}

/// The push of `POST /api/simulate`: a lean rate (rad/s) from upright, at most this.
const MAX_PUSH: f64 = 2.0;
/// Longest simulation a request may ask for (s).
const MAX_DURATION: f64 = 30.0;
/// Fastest speed a request may simulate (m/s).
const MAX_SIMULATED_SPEED: f64 = 20.0;
/// Output interval of the page's simulations (s).
const SIMULATION_STEP: f64 = 0.02;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct SimulateRequest {
    bicycle: Option<String>,
    geometry: Option<BTreeMap<String, f64>>,
    speed: f64,
    #[serde(default = "default_push")]
    lean_rate: f64,
    #[serde(default = "default_duration")]
    duration: f64,
}

fn default_push() -> f64 {
    0.5
}

fn default_duration() -> f64 {
    10.0
}

/// `POST /api/simulate`: the nonlinear motion after a push.
pub(super) async fn simulate(
    State(state): State<Arc<AppState>>,
    request: Result<Json<SimulateRequest>, JsonRejection>,
) -> Result<Json<Value>, ApiError> {
    let Json(request) = request?;
    let model = state.model;
    let (Some(lean), Some(steer)) = (model.roles.lean, model.roles.steer) else {
        return Err(ApiError::invalid(format!("the model `{}` declares no lean and steer coordinates", model.name)));
    };
    // The push is the rate of the model's lean coordinate.
    let lean_rate = model.rate_of(lean).expect("every coordinate has a rate");
    bounded("speed", request.speed, 0.0, MAX_SIMULATED_SPEED, "m/s")?;
    bounded(lean_rate, request.lean_rate, -MAX_PUSH, MAX_PUSH, "rad/s")?;
    bounded("duration", request.duration, 0.0, MAX_DURATION, "s")?;
    let (parameters, _) = chosen_bicycle(&state, request.bicycle.as_deref(), request.geometry.as_ref())?;
    let design = Design::new(model, parameters).map_err(|error| ApiError::invalid(error.to_string()))?;
    let start =
        Start { speed: request.speed, coordinates: vec![], speeds: vec![(lean_rate.into(), request.lean_rate)] };
    let settings = Settings::new(request.duration, SIMULATION_STEP);
    let trajectory = tokio::task::spawn_blocking(move || {
        let mut equations = design.equations().map_err(|error| error.to_string())?;
        simulation::simulate(&mut equations, &start, &Loads::default(), &settings).map_err(|error| error.to_string())
    })
    .await
    .map_err(|error| ApiError::internal(format!("the simulation failed: {error}")))?
    .map_err(ApiError::invalid)?;
    let column = |name: &str| json!(trajectory.column(name).unwrap_or_default());
    let mut answer = serde_json::Map::new();
    for name in [trajectory.time_column(), lean, steer] {
        answer.insert(name.to_string(), column(name));
    }
    answer.insert("summary".into(), json!(trajectory.summary));
    Ok(Json(Value::Object(answer)))
}
