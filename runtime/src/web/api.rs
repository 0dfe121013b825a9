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
use crate::analysis::{DEFAULT_MAX_SPEED, MAX_SPEED};
use crate::control::FeedbackPath;
use crate::geometry::{Geometry, GeometryError};
use crate::inverse_design::{self, DesignInput, Target};
use crate::params::library;
use crate::simulation::{self, Loads, Settings, Start};
use crate::{Design, ParameterSet};

/// Speeds in an eigenvalue sweep, evenly spaced from 0 to the maximum speed.
pub const SWEEP_POINTS: usize = 201;

/// Rider masses the page offers (kg); the rider's body dimensions stay the nominal ones.
pub const RIDER_MASS_BOUNDS: (f64, f64) = (30.0, 150.0);

/// Maximum speed of the eigenvalue sweep when the request gives none (m/s).
const DEFAULT_SWEEP_SPEED: f64 = 10.0;

/// A geometry input that requests may change: its name in requests, its geometry key,
/// unit and bounds.
struct Adjustable {
    name: &'static str,
    key: &'static str,
    unit: &'static str,
    bounds: (f64, f64),
}

/// The design inputs and the rider mass.
fn adjustable() -> impl Iterator<Item = Adjustable> {
    DesignInput::ALL
        .into_iter()
        .map(|input| Adjustable { name: input.key(), key: input.key(), unit: input.unit(), bounds: input.bounds() })
        .chain([Adjustable { name: "rider_mass", key: "rider.mass", unit: "kg", bounds: RIDER_MASS_BOUNDS }])
}

/// The nominal geometry with `changes` (request names → values), each checked.
fn changed_geometry(nominal: &Geometry, changes: &BTreeMap<String, f64>) -> Result<Geometry, ApiError> {
    let known: Vec<Adjustable> = adjustable().collect();
    changes.iter().try_fold(nominal.clone(), |geometry, (name, &value)| {
        let Some(input) = known.iter().find(|input| input.name == name) else {
            let names: Vec<&str> = known.iter().map(|input| input.name).collect();
            return Err(ApiError::invalid(format!(
                "geometry.{name} is not an adjustable input; the inputs are: {}",
                names.join(", ")
            )));
        };
        let (low, high) = input.bounds;
        if !(low..=high).contains(&value) {
            let unit = input.unit;
            return Err(ApiError::invalid(format!(
                "geometry.{name} = {value} {unit} is out of range: expected {low} to {high} {unit}"
            )));
        }
        geometry.with_input(input.key, value).map_err(geometry_error)
    })
}

/// What is wrong with a changed geometry, without the geometry's description that starts
/// the error's message: the request itself lists the changes.
fn geometry_error(error: GeometryError) -> ApiError {
    ApiError::invalid(error.kind().to_string())
}

/// `GET /api/bicycles`.
pub(super) async fn bicycles(State(state): State<Arc<AppState>>) -> Json<Value> {
    let bicycles: Vec<Value> = library::entries()
        .into_iter()
        .filter(|entry| entry.valid.is_ok())
        .map(|entry| json!({ "name": entry.name, "description": entry.description }))
        .collect();
    let inputs: Vec<Value> = adjustable()
        .map(|input| {
            let value = state.nominal.get(input.key).ok();
            json!({ "name": input.name, "unit": input.unit, "min": input.bounds.0, "max": input.bounds.1, "value": value })
        })
        .collect();
    Json(json!({
        "bicycles": bicycles,
        "geometry": { "source": state.nominal.source(), "inputs": inputs },
    }))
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
    if !(max_speed > 0.0 && max_speed <= DEFAULT_MAX_SPEED) {
        return Err(ApiError::invalid(format!(
            "max_speed = {max_speed} m/s is out of range: expected more than 0 and at most {DEFAULT_MAX_SPEED} m/s"
        )));
    }
    if let Some(speed) = request.check_speed
        && !(0.0..=MAX_SPEED).contains(&speed)
    {
        return Err(ApiError::invalid(format!(
            "check_speed = {speed} m/s is out of range: expected 0 to {MAX_SPEED} m/s"
        )));
    }
    let (parameters, geometry) = chosen_bicycle(&state, request.bicycle.as_deref(), request.geometry.as_ref())?;
    let design = Design::new(state.model, parameters).map_err(|error| ApiError::invalid(error.to_string()))?;
    // Analysed up to the checked speed when that is higher, as `bikedyn stability` does.
    let analysed_to = request.check_speed.map_or(DEFAULT_MAX_SPEED, |speed| speed.max(DEFAULT_MAX_SPEED));
    let stability = design.stability(analysed_to).map_err(|error| ApiError::invalid(error.to_string()))?;
    let speed_check = request.check_speed.map(|speed| stability.at(speed));
    let rider_effort = match (request.check_speed, FeedbackPath::steer_on_lean_rate(state.model)) {
        (Some(speed), Some(path)) => {
            let gains = design.stabilising_gains(speed, path).map_err(|error| ApiError::invalid(error.to_string()))?;
            let model = design.model();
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
    let eigenvalues = design.eigenvalue_sweep(&speeds);
    let mut warnings: Vec<String> = match &geometry {
        Some(geometry) => geometry.warnings().map_err(geometry_error)?.iter().map(ToString::to_string).collect(),
        None => Vec::new(),
    };
    warnings.extend(design.warnings().iter().map(ToString::to_string));
    let parameters = design.parameters();
    Ok(Json(json!({
        "source": parameters.source,
        "stability": stability,
        "speed_check": speed_check,
        "rider_effort": rider_effort,
        "speeds": speeds,
        "eigenvalues": eigenvalues,
        "side_view": side_view(parameters, geometry.as_ref()).map_err(geometry_error)?,
        "warnings": warnings,
    })))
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
        (Some(name), None) => Ok((library::bicycle(name).map_err(|error| ApiError::invalid(error.to_string()))?, None)),
        (None, changes) => {
            let geometry = changed_geometry(&state.nominal, changes.unwrap_or(&BTreeMap::new()))?;
            Ok((geometry.benchmark_parameters().map_err(geometry_error)?, Some(geometry)))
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
    let start = changed_geometry(&state.nominal, &request.geometry)?;
    let target = Target::new(request.weave_below, request.capsize_above)
        .map_err(|error| ApiError::invalid(error.to_string()))?;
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
    let in_range = |name: &str, value: f64, low: f64, high: f64, unit: &str| {
        if (low..=high).contains(&value) {
            Ok(())
        } else {
            Err(ApiError::invalid(format!("{name} = {value} {unit} is out of range: expected {low} to {high} {unit}")))
        }
    };
    let model = state.model;
    let (Some(lean), Some(steer)) = (model.roles.lean, model.roles.steer) else {
        return Err(ApiError::invalid(format!("the model `{}` declares no lean and steer coordinates", model.name)));
    };
    // The push is the rate of the model's lean coordinate.
    let lean_rate = model.rate_of(lean).expect("every coordinate has a rate");
    in_range("speed", request.speed, 0.0, MAX_SIMULATED_SPEED, "m/s")?;
    in_range(lean_rate, request.lean_rate, -MAX_PUSH, MAX_PUSH, "rad/s")?;
    in_range("duration", request.duration, 0.0, MAX_DURATION, "s")?;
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
