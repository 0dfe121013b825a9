//! `bikedyn._bikedyn`: the extension module under the Python package `bikedyn`.
//!
//! Every analysis is the library's own (`bikedyn::Design` and `bikedyn::simulation`); this
//! module only converts between Python objects, numpy arrays and the library's types, and
//! turns the library's errors into Python exceptions carrying their `Display` text, which is
//! what the command line prints. The batch entry points release the GIL and spread the
//! designs over the cores with rayon.

use std::path::Path;

use bikedyn::analysis::{self, AnalysisError as LibAnalysisError, Eigenvalue, MAX_SPEED, Stability};
use bikedyn::geometry::{self, Geometry, GeometryError as LibGeometryError};
use bikedyn::models::{self, Model, ModelError};
use bikedyn::params::{self, ParamError, Strictness, library};
use bikedyn::simulation::run::{DEFAULT_FALL_LEAN, DEFAULT_STEER_LIMIT, DEFAULT_TOLERANCES};
use bikedyn::simulation::{Loads, Pulse, Settings, SimulationError as LibSimulationError, Start, motion_at, simulate};
use bikedyn::{Design, DesignError, ParameterSet};
use numpy::{Complex64, PyArray1, PyArrayMethods, PyReadonlyArray1};
use pyo3::create_exception;
use pyo3::exceptions::{PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use rayon::prelude::*;

create_exception!(_bikedyn, BikedynError, PyValueError, "Base class of bikedyn's errors (a ValueError).");
create_exception!(_bikedyn, ParameterError, BikedynError, "A parameter set that is incomplete or not physical; the message names the parameter.");
create_exception!(_bikedyn, UnknownBicycleError, ParameterError, "A bicycle name that is not in the embedded library.");
create_exception!(_bikedyn, UnknownModelError, BikedynError, "A model name that is not generated.");
create_exception!(_bikedyn, GeometryError, BikedynError, "A geometry (frame and rider dimensions) that is malformed or admits no bicycle.");
create_exception!(_bikedyn, AnalysisError, BikedynError, "A speed or canonical form the analysis cannot take.");
create_exception!(_bikedyn, SimulationError, BikedynError, "A simulation argument out of its domain, or an integration that failed.");

fn param_error(e: ParamError) -> PyErr {
    let message = e.to_string();
    match e {
        ParamError::UnknownBicycle { .. } => UnknownBicycleError::new_err(message),
        _ => ParameterError::new_err(message),
    }
}

fn model_error(e: ModelError) -> PyErr {
    let message = e.to_string();
    match e {
        ModelError::UnknownModel { .. } => UnknownModelError::new_err(message),
        ModelError::MissingParameters { .. } => ParameterError::new_err(message),
    }
}

fn design_error(e: DesignError) -> PyErr {
    match e {
        DesignError::Parameters(e) => param_error(e),
        DesignError::Model(e) => model_error(e),
        e @ DesignError::Analysis { .. } => AnalysisError::new_err(e.to_string()),
    }
}

fn geometry_error(e: LibGeometryError) -> PyErr {
    GeometryError::new_err(e.to_string())
}

fn analysis_error(e: LibAnalysisError) -> PyErr {
    AnalysisError::new_err(e.to_string())
}

fn simulation_error(e: LibSimulationError) -> PyErr {
    SimulationError::new_err(e.to_string())
}

fn find_model(name: &str) -> PyResult<&'static Model> {
    models::find(name).map_err(model_error)
}

fn strictness(strict: bool) -> Strictness {
    if strict { Strictness::Strict } else { Strictness::Lenient }
}

/// The library's checks of a speed (m/s) to analyse at.
fn check_speed(v: f64) -> Result<(), LibAnalysisError> {
    if !v.is_finite() {
        Err(LibAnalysisError::InvalidSpeed { what: "speed", expected: "finite", value: v })
    } else if v.abs() > MAX_SPEED {
        Err(LibAnalysisError::SpeedAboveLimit { what: "speed", value: v })
    } else {
        Ok(())
    }
}

/// The library's checks of the highest speed of a stability analysis (m/s).
fn check_max_speed(max_speed: f64) -> Result<(), LibAnalysisError> {
    if !(max_speed.is_finite() && max_speed > 0.0) {
        Err(LibAnalysisError::InvalidSpeed { what: "maximum speed", expected: "positive and finite", value: max_speed })
    } else if max_speed > MAX_SPEED {
        Err(LibAnalysisError::SpeedAboveLimit { what: "maximum speed", value: max_speed })
    } else {
        Ok(())
    }
}

/// A validated design: a model with a parameter set (the library's `Design`), and the
/// warnings of reading and validating it.
#[pyclass(frozen, name = "Design", module = "bikedyn._bikedyn")]
struct PyDesign {
    design: Design,
    warnings: Vec<String>,
}

impl PyDesign {
    fn new(model: &'static Model, parameters: ParameterSet, strict: bool, mut warnings: Vec<String>) -> PyResult<Self> {
        let design = Design::with_strictness(model, parameters, strictness(strict)).map_err(design_error)?;
        warnings.extend(design.warnings().iter().map(ToString::to_string));
        Ok(PyDesign { design, warnings })
    }
}

fn stability_dict<'py>(py: Python<'py>, s: &Stability) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("weave_speed", s.weave_speed)?;
    d.set_item("capsize_speed", s.capsize_speed)?;
    d.set_item("weave_birth_speed", s.weave_birth_speed)?;
    d.set_item("stable_range", s.stable_range)?;
    d.set_item("stable_intervals", s.stable_intervals.clone())?;
    Ok(d)
}

/// (name, value) pairs of a start's role: the coordinate a role names, for an argument.
fn role_coordinate(model: &Model, argument: &str, role: Option<&'static str>) -> PyResult<&'static str> {
    role.ok_or_else(|| {
        SimulationError::new_err(format!(
            "{argument}: the model `{}` declares no such coordinate (see `[roles]` in its spec)",
            model.name
        ))
    })
}

/// The input acting on the coordinate a role names.
fn role_input(model: &Model, argument: &str, role: Option<&'static str>) -> PyResult<&'static str> {
    let coordinate = role_coordinate(model, argument, role)?;
    model.inputs_on(coordinate).next().map(|input| input.name).ok_or_else(|| {
        SimulationError::new_err(format!("{argument}: the model `{}` has no input acting on `{coordinate}`", model.name))
    })
}

/// The start and constant loads of `eom` and `simulate`, the lean and steer arguments on the
/// coordinates the model's roles name.
#[allow(clippy::too_many_arguments)]
fn start_and_loads(
    equations: &bikedyn::simulation::Equations,
    speed: f64,
    angles: [f64; 2],
    rates: [f64; 2],
    torques: [f64; 2],
    set: Vec<(String, f64)>,
    inputs: Vec<(String, f64)>,
) -> PyResult<(Start, Loads)> {
    let model = equations.model;
    let mut start = Start { speed, coordinates: Vec::new(), speeds: Vec::new() };
    let roles = [("lean", "lean_rate", model.roles.lean, 0), ("steer", "steer_rate", model.roles.steer, 1)];
    for (argument, rate_argument, role, k) in roles {
        if angles[k] != 0.0 {
            start.coordinates.push((role_coordinate(model, argument, role)?.to_string(), angles[k]));
        }
        if rates[k] != 0.0 {
            let name = role_coordinate(model, rate_argument, role)?;
            let rate = model
                .rate_of(name)
                .ok_or_else(|| SimulationError::new_err(format!("{rate_argument}: `{name}` has no rate")))?;
            start.speeds.push((rate.to_string(), rates[k]));
        }
    }
    for (name, value) in set {
        if equations.coordinate_index(&name).is_some() {
            start.coordinates.push((name, value));
        } else if equations.independent_speed_index(&name).is_some() {
            start.speeds.push((name, value));
        } else {
            let n = &model.nonlinear;
            let coordinates: Vec<&str> = n.coordinates.iter().map(|c| c.name).collect();
            return Err(SimulationError::new_err(format!(
                "set: `{name}` is not a coordinate of `{}` ({}) nor an independent speed ({})",
                model.name,
                coordinates.join(", "),
                n.speeds[..n.independent_speeds].join(", ")
            )));
        }
    }
    let mut constant = Vec::new();
    for (argument, role, torque) in
        [("lean_torque", model.roles.lean, torques[0]), ("steer_torque", model.roles.steer, torques[1])]
    {
        if torque != 0.0 {
            constant.push((role_input(model, argument, role)?.to_string(), torque));
        }
    }
    constant.extend(inputs);
    Ok((start, Loads { constant, ..Loads::default() }))
}

#[pymethods]
impl PyDesign {
    /// The model's name.
    #[getter]
    fn model(&self) -> &'static str {
        self.design.model().name
    }

    /// Where the parameter set came from (a file path, a library name, `parameters`).
    #[getter]
    fn source(&self) -> &str {
        self.design.source()
    }

    /// The canonical coordinates, in matrix order.
    #[getter]
    fn coordinates(&self) -> Vec<&'static str> {
        self.design.model().coordinates.to_vec()
    }

    /// The coordinates the model's roles name lean and steer (None when it declares none).
    #[getter]
    fn roles(&self) -> (Option<&'static str>, Option<&'static str>) {
        let roles = self.design.model().roles;
        (roles.lean, roles.steer)
    }

    /// What reading and validation found possible but implausible.
    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.warnings.clone()
    }

    /// The model's parameters and their values (SI units), in the evaluators' order.
    fn parameters<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for p in self.design.model().parameters {
            d.set_item(p.name, self.design.parameters().get(p.name))?;
        }
        Ok(d)
    }

    /// The canonical matrices M, C0, C1, K0, K2, Ks (n×n each) and g.
    fn canonical<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let form = self.design.canonical();
        let d = PyDict::new(py);
        for (name, m) in
            [("M", &form.m), ("C0", &form.c0), ("C1", &form.c1), ("K0", &form.k0), ("K2", &form.k2), ("Ks", &form.ks)]
        {
            let (rows, columns) = (m.nrows(), m.ncols());
            let flat: Vec<f64> = (0..rows).flat_map(|i| (0..columns).map(move |j| m[(i, j)])).collect();
            d.set_item(name, PyArray1::from_vec(py, flat).reshape([rows, columns])?)?;
        }
        d.set_item("g", form.g)?;
        Ok(d)
    }

    /// Eigenvalues (1/s) at each speed (m/s), sorted by real part as the CLI's `eig`; with
    /// `vectors`, also the mode shapes: (speeds, 2n, n) complex amplitudes of the coordinates.
    #[pyo3(signature = (speeds, vectors = false))]
    fn eig<'py>(&self, py: Python<'py>, speeds: PyReadonlyArray1<'py, f64>, vectors: bool) -> PyResult<Bound<'py, PyAny>> {
        let speeds = speeds.as_slice()?.to_vec();
        speeds.iter().try_for_each(|&v| check_speed(v)).map_err(analysis_error)?;
        let design = &self.design;
        let n = design.model().coordinates.len();
        let (table, shapes) = py.detach(|| {
            let table: Vec<Vec<Eigenvalue>> = design.eigenvalue_sweep(&speeds);
            let shapes = vectors.then(|| {
                speeds
                    .par_iter()
                    .zip(table.par_iter())
                    .map(|(&v, row)| {
                        analysis::mode_shapes(design.canonical(), v, row)
                            .map_err(|e| format!("{} at {v} m/s: {e}", design.source()))
                    })
                    .collect::<Result<Vec<_>, String>>()
            });
            (table, shapes)
        });
        let values: Vec<Complex64> = table.iter().flatten().map(|&(re, im)| Complex64::new(re, im)).collect();
        let values = PyArray1::from_vec(py, values).reshape([speeds.len(), 2 * n])?;
        match shapes {
            None => Ok(values.into_any()),
            Some(shapes) => {
                let shapes = shapes.map_err(AnalysisError::new_err)?;
                let amplitudes: Vec<Complex64> = shapes
                    .iter()
                    .flatten()
                    .flat_map(|shape| shape.amplitudes.iter().map(|&[re, im]| Complex64::new(re, im)))
                    .collect();
                let amplitudes = PyArray1::from_vec(py, amplitudes).reshape([speeds.len(), 2 * n, n])?;
                Ok((values, amplitudes).into_pyobject(py)?.into_any())
            }
        }
    }

    /// The critical speeds and self-stable intervals on [0, max_speed] (m/s).
    #[pyo3(signature = (max_speed = analysis::DEFAULT_MAX_SPEED))]
    fn stability<'py>(&self, py: Python<'py>, max_speed: f64) -> PyResult<Bound<'py, PyDict>> {
        let s = py.detach(|| self.design.stability(max_speed)).map_err(analysis_error)?;
        stability_dict(py, &s)
    }

    /// Whether the design balances itself at `speed` (m/s), analysed up to the larger of
    /// `speed` and `max_speed`, as the CLI's `stability --check-speed`.
    #[pyo3(signature = (speed, max_speed = analysis::DEFAULT_MAX_SPEED))]
    fn check_speed<'py>(&self, py: Python<'py>, speed: f64, max_speed: f64) -> PyResult<Bound<'py, PyDict>> {
        check_speed(speed).map_err(analysis_error)?;
        let s = py.detach(|| self.design.stability(speed.max(max_speed))).map_err(analysis_error)?;
        let c = s.at(speed);
        let d = stability_dict(py, &s)?;
        d.set_item("speed", c.speed)?;
        d.set_item("self_stable", c.self_stable)?;
        d.set_item("below_weave_by", c.below_weave_by)?;
        d.set_item("above_capsize_by", c.above_capsize_by)?;
        Ok(d)
    }

    /// The nonlinear equations of motion at one state: a list of (name, value, unit) in the
    /// CLI's `eom` order.
    #[pyo3(signature = (speed, angles, rates, torques, set, inputs))]
    fn eom(
        &self,
        py: Python<'_>,
        speed: f64,
        angles: [f64; 2],
        rates: [f64; 2],
        torques: [f64; 2],
        set: Vec<(String, f64)>,
        inputs: Vec<(String, f64)>,
    ) -> PyResult<Vec<(String, f64, &'static str)>> {
        let mut equations =
            self.design.equations().map_err(|e| SimulationError::new_err(format!("{}: {e}", self.design.source())))?;
        let (start, loads) = start_and_loads(&equations, speed, angles, rates, torques, set, inputs)?;
        let motion = py.detach(|| motion_at(&mut equations, &start, &loads)).map_err(simulation_error)?;
        Ok(motion.quantities(&equations))
    }

    /// The nonlinear motion from a start: a list of (column, unit, values) and the summary
    /// as JSON text (the CLI's `simulate --json`).
    #[pyo3(signature = (speed, angles, rates, torques, set, inputs, duration, step, fall_lean, steer_limit, rtol, atol, pulse))]
    #[allow(clippy::too_many_arguments)]
    fn simulate<'py>(
        &self,
        py: Python<'py>,
        speed: f64,
        angles: [f64; 2],
        rates: [f64; 2],
        torques: [f64; 2],
        set: Vec<(String, f64)>,
        inputs: Vec<(String, f64)>,
        duration: f64,
        step: f64,
        fall_lean: f64,
        steer_limit: f64,
        rtol: f64,
        atol: f64,
        pulse: Option<(f64, f64, f64)>,
    ) -> PyResult<(Vec<(String, &'static str, Bound<'py, PyArray1<f64>>)>, String)> {
        let mut equations =
            self.design.equations().map_err(|e| SimulationError::new_err(format!("{}: {e}", self.design.source())))?;
        let (start, mut loads) = start_and_loads(&equations, speed, angles, rates, torques, set, inputs)?;
        if let Some((amplitude, start, duration)) = pulse {
            let model = equations.model;
            let input = role_input(model, "pulse", model.roles.steer)?;
            loads.pulse = Some(Pulse { input: input.to_string(), amplitude, start, duration });
        }
        let mut settings = Settings::new(duration, step);
        settings.tolerances = bikedyn::simulation::Tolerances { relative: rtol, absolute: atol };
        settings.fall_lean = fall_lean;
        settings.steer_limit = steer_limit;
        let trajectory =
            py.detach(|| simulate(&mut equations, &start, &loads, &settings)).map_err(simulation_error)?;
        let summary = serde_json::to_string(&trajectory.summary).map_err(|e| SimulationError::new_err(e.to_string()))?;
        let columns = trajectory
            .columns
            .into_iter()
            .map(|c| (c.name, c.unit, PyArray1::from_vec(py, c.values)))
            .collect();
        Ok((columns, summary))
    }
}

/// A design from the embedded library (any letter case).
#[pyfunction]
#[pyo3(signature = (name, model = models::DEFAULT_MODEL, strict = false))]
fn design_from_library(name: &str, model: &str, strict: bool) -> PyResult<PyDesign> {
    let model = find_model(model)?;
    let parameters = library::bicycle(name).map_err(param_error)?;
    PyDesign::new(model, parameters, strict, Vec::new())
}

/// A design from a parameter file: TOML, BicycleParameters text or a BicycleParameters YAML
/// parameter set.
#[pyfunction]
#[pyo3(signature = (path, model = models::DEFAULT_MODEL, strict = false))]
fn design_from_file(path: &str, model: &str, strict: bool) -> PyResult<PyDesign> {
    let model = find_model(model)?;
    let names: Vec<&str> = model.parameters.iter().map(|p| p.name).collect();
    let (parameters, ignored) = params::load_file(Path::new(path), &names).map_err(param_error)?;
    let warnings = ignored.iter().map(|w| format!("{path}: {w}")).collect();
    PyDesign::new(model, parameters, strict, warnings)
}

/// The geometry in `path` (the nominal bicycle and rider when None) with `changes` to its
/// inputs, in order.
fn changed_geometry(path: Option<&str>, changes: &[(String, f64)]) -> Result<Geometry, LibGeometryError> {
    let mut geometry = match path {
        Some(path) => Geometry::from_file(path)?,
        None => geometry::nominal(),
    };
    for (key, value) in changes {
        geometry = geometry.with_input(key, *value)?;
    }
    Ok(geometry)
}

/// A design whose benchmark parameters are generated from a geometry file (the nominal
/// bicycle and rider when `path` is None) with `changes` to its inputs.
#[pyfunction]
#[pyo3(signature = (path, changes, model = models::DEFAULT_MODEL, strict = false))]
fn design_from_geometry(path: Option<&str>, changes: Vec<(String, f64)>, model: &str, strict: bool) -> PyResult<PyDesign> {
    let model = find_model(model)?;
    let geometry = changed_geometry(path, &changes).map_err(geometry_error)?;
    let warnings = geometry
        .warnings()
        .map_err(geometry_error)?
        .iter()
        .map(|w| format!("{}: {w}", geometry.source()))
        .collect();
    let parameters = geometry.benchmark_parameters().map_err(geometry_error)?;
    PyDesign::new(model, parameters, strict, warnings)
}

/// The parameter set `source` of `values` for `model`; names the model has not are an error
/// unless `ignore_unknown`.
fn parameter_set(model: &Model, values: &[(String, f64)], source: &str, ignore_unknown: bool) -> PyResult<ParameterSet> {
    let mut set = ParameterSet::new(source);
    for (name, value) in values {
        if model.parameter(name).is_none() {
            if ignore_unknown {
                continue;
            }
            let known: Vec<&str> = model.parameters.iter().map(|p| p.name).collect();
            return Err(ParameterError::new_err(format!(
                "{source}: unknown parameter `{name}`; the parameters of `{}` are: {}",
                model.name,
                known.join(", ")
            )));
        }
        set.set(name.clone(), *value);
    }
    Ok(set)
}

/// A design from parameter values by name (SI units).
#[pyfunction]
#[pyo3(signature = (values, source = "parameters", model = models::DEFAULT_MODEL, strict = false, ignore_unknown = false))]
fn design_from_parameters(
    values: Vec<(String, f64)>,
    source: &str,
    model: &str,
    strict: bool,
    ignore_unknown: bool,
) -> PyResult<PyDesign> {
    let model = find_model(model)?;
    let parameters = parameter_set(model, &values, source, ignore_unknown)?;
    PyDesign::new(model, parameters, strict, Vec::new())
}

/// The generated models: name, description, canonical coordinates, roles and parameters
/// (name, unit, meaning).
#[pyfunction]
fn models_list<'py>(py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
    let list = PyList::empty(py);
    for m in models::all() {
        let d = PyDict::new(py);
        d.set_item("name", m.name)?;
        d.set_item("description", m.description)?;
        d.set_item("default", m.name == models::DEFAULT_MODEL)?;
        d.set_item("coordinates", m.coordinates.to_vec())?;
        d.set_item("lean", m.roles.lean)?;
        d.set_item("steer", m.roles.steer)?;
        d.set_item("gravity", m.gravity)?;
        let parameters: Vec<(&str, &str, &str)> = m.parameters.iter().map(|p| (p.name, p.unit, p.meaning)).collect();
        d.set_item("parameters", parameters)?;
        let inputs: Vec<(&str, &str, &str)> = m.nonlinear.inputs.iter().map(|i| (i.name, i.unit, i.coordinate)).collect();
        d.set_item("inputs", inputs)?;
        list.append(d)?;
    }
    Ok(list)
}

/// The embedded library: name, description, whether it is usable and why not, warnings.
#[pyfunction]
fn bicycles_list<'py>(py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
    let list = PyList::empty(py);
    for e in library::entries() {
        let d = PyDict::new(py);
        d.set_item("name", e.name)?;
        d.set_item("description", e.description)?;
        d.set_item("valid", e.valid.is_ok())?;
        d.set_item("problem", e.valid.err())?;
        d.set_item("warnings", e.warnings)?;
        list.append(d)?;
    }
    Ok(list)
}

/// Columns of a batch as owned vectors, all of the same length (the error names the first
/// key whose length differs).
fn batch_columns(names: &[String], columns: &[PyReadonlyArray1<'_, f64>]) -> PyResult<(Vec<Vec<f64>>, usize)> {
    if names.len() != columns.len() {
        return Err(PyValueError::new_err("one name per column is needed"));
    }
    let owned: Vec<Vec<f64>> = columns.iter().map(|c| c.as_array().to_vec()).collect();
    let n = owned.first().map_or(0, Vec::len);
    if let Some((name, column)) = names.iter().zip(&owned).find(|(_, c)| c.len() != n) {
        return Err(PyValueError::new_err(format!(
            "`{name}` has {} values, but `{}` has {n}: every column needs one value per design",
            column.len(),
            names[0]
        )));
    }
    Ok((owned, n))
}

type BatchOutput<'py> = (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>, Vec<Option<String>>);

fn batch_output<'py>(py: Python<'py>, rows: Vec<Result<Stability, String>>) -> BatchOutput<'py> {
    let pick = |f: fn(&Stability) -> Option<f64>| -> Vec<f64> {
        rows.iter().map(|r| r.as_ref().ok().and_then(f).unwrap_or(f64::NAN)).collect()
    };
    let weave = pick(|s| s.weave_speed);
    let capsize = pick(|s| s.capsize_speed);
    let birth = pick(|s| s.weave_birth_speed);
    let errors = rows.into_iter().map(|r| r.err()).collect();
    (PyArray1::from_vec(py, weave), PyArray1::from_vec(py, capsize), PyArray1::from_vec(py, birth), errors)
}

/// Critical speeds of many parameter sets: column `names[k]` holds parameter k of every
/// design. An invalid design gets NaN speeds and its error message; `first_index` numbers the
/// designs in messages (`design 0`, …).
#[pyfunction]
#[pyo3(signature = (names, columns, model = models::DEFAULT_MODEL, max_speed = analysis::DEFAULT_MAX_SPEED, strict = false, first_index = 0))]
fn stability_batch<'py>(
    py: Python<'py>,
    names: Vec<String>,
    columns: Vec<PyReadonlyArray1<'py, f64>>,
    model: &str,
    max_speed: f64,
    strict: bool,
    first_index: usize,
) -> PyResult<BatchOutput<'py>> {
    let model = find_model(model)?;
    check_max_speed(max_speed).map_err(analysis_error)?;
    let known: Vec<&str> = model.parameters.iter().map(|p| p.name).collect();
    if let Some(unknown) = names.iter().find(|n| !known.contains(&n.as_str())) {
        return Err(ParameterError::new_err(format!(
            "stability_batch: unknown parameter `{unknown}`; the parameters of `{}` are: {}",
            model.name,
            known.join(", ")
        )));
    }
    let missing: Vec<String> = known.iter().filter(|k| !names.iter().any(|n| n == *k)).map(|k| k.to_string()).collect();
    if !missing.is_empty() {
        return Err(param_error(ParamError::MissingKeys { source: "stability_batch".to_string(), missing }));
    }
    let (columns, n) = batch_columns(&names, &columns)?;
    let rows = py.detach(|| {
        (0..n)
            .into_par_iter()
            .map(|i| {
                let mut set = ParameterSet::new(format!("design {}", first_index + i));
                for (name, column) in names.iter().zip(&columns) {
                    set.set(name.clone(), column[i]);
                }
                let design = Design::with_strictness(model, set, strictness(strict)).map_err(|e| e.to_string())?;
                design.stability(max_speed).map_err(|e| format!("{}: {e}", design.source()))
            })
            .collect::<Vec<_>>()
    });
    Ok(batch_output(py, rows))
}

/// Critical speeds of a geometry (the nominal one when `base` is None) with input `keys[k]`
/// set to `columns[k][i]` in design i; parameters generated as `Bicycle.from_geometry`.
#[pyfunction]
#[pyo3(signature = (base, keys, columns, model = models::DEFAULT_MODEL, max_speed = analysis::DEFAULT_MAX_SPEED, strict = false))]
fn geometry_stability_batch<'py>(
    py: Python<'py>,
    base: Option<&str>,
    keys: Vec<String>,
    columns: Vec<PyReadonlyArray1<'py, f64>>,
    model: &str,
    max_speed: f64,
    strict: bool,
) -> PyResult<BatchOutput<'py>> {
    let model = find_model(model)?;
    check_max_speed(max_speed).map_err(analysis_error)?;
    let base = changed_geometry(base, &[]).map_err(geometry_error)?;
    for key in &keys {
        base.get(key).map_err(geometry_error)?;
    }
    let (columns, n) = batch_columns(&keys, &columns)?;
    let rows = py.detach(|| {
        (0..n)
            .into_par_iter()
            .map(|i| {
                let mut geometry = base.clone();
                for (key, column) in keys.iter().zip(&columns) {
                    geometry = geometry.with_input(key, column[i]).map_err(|e| e.to_string())?;
                }
                let parameters = geometry.benchmark_parameters().map_err(|e| e.to_string())?;
                let design = Design::with_strictness(model, parameters, strictness(strict)).map_err(|e| e.to_string())?;
                design.stability(max_speed).map_err(|e| format!("{}: {e}", design.source()))
            })
            .collect::<Vec<_>>()
    });
    Ok(batch_output(py, rows))
}

/// The geometry input keys (`table.key`, SI units, angles in degrees) and their values in
/// the geometry `path` (the nominal one when None).
#[pyfunction]
#[pyo3(signature = (path = None))]
fn geometry_inputs(path: Option<&str>) -> PyResult<Vec<(String, f64)>> {
    let geometry = changed_geometry(path, &[]).map_err(geometry_error)?;
    geometry.input_keys().into_iter().map(|k| Ok((k.clone(), geometry.get(&k).map_err(geometry_error)?))).collect()
}

#[pymodule]
fn _bikedyn(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("BikedynError", py.get_type::<BikedynError>())?;
    m.add("ParameterError", py.get_type::<ParameterError>())?;
    m.add("UnknownBicycleError", py.get_type::<UnknownBicycleError>())?;
    m.add("UnknownModelError", py.get_type::<UnknownModelError>())?;
    m.add("GeometryError", py.get_type::<GeometryError>())?;
    m.add("AnalysisError", py.get_type::<AnalysisError>())?;
    m.add("SimulationError", py.get_type::<SimulationError>())?;
    m.add_class::<PyDesign>()?;
    m.add_function(wrap_pyfunction!(design_from_library, m)?)?;
    m.add_function(wrap_pyfunction!(design_from_file, m)?)?;
    m.add_function(wrap_pyfunction!(design_from_geometry, m)?)?;
    m.add_function(wrap_pyfunction!(design_from_parameters, m)?)?;
    m.add_function(wrap_pyfunction!(models_list, m)?)?;
    m.add_function(wrap_pyfunction!(bicycles_list, m)?)?;
    m.add_function(wrap_pyfunction!(stability_batch, m)?)?;
    m.add_function(wrap_pyfunction!(geometry_stability_batch, m)?)?;
    m.add_function(wrap_pyfunction!(geometry_inputs, m)?)?;
    m.add("DEFAULT_MAX_SPEED", analysis::DEFAULT_MAX_SPEED)?;
    m.add("MAX_SPEED", MAX_SPEED)?;
    m.add("DEFAULT_FALL_LEAN", DEFAULT_FALL_LEAN)?;
    m.add("DEFAULT_STEER_LIMIT", DEFAULT_STEER_LIMIT)?;
    m.add("DEFAULT_RTOL", DEFAULT_TOLERANCES.relative)?;
    m.add("DEFAULT_ATOL", DEFAULT_TOLERANCES.absolute)?;
    Ok(())
}
