//! Physical sense of a parameter set, for any generated model: the rules come from the model's
//! description (its gravity parameter, bodies, wheels, joint springs, positions, declared
//! bounds and plausible ranges), never from parameter names.

use nalgebra::{Matrix3, SymmetricEigen};

use super::placement;
use std::sync::OnceLock;

use super::{ParamError, ParameterSet};
use crate::models::{Body, Model, Parameter, Wheel};

/// Relative slack (of the tensor's trace) for the inequalities that hold with equality in
/// limiting shapes, e.g. a wheel's axial moment = 2 × its diametral one when its mass lies in
/// its mid-plane: it absorbs round-off in the source's decimals, not physical error.
const EQUALITY_TOLERANCE: f64 = 1e-12;

/// How strictly [`validate`] treats what is possible but implausible: values outside their
/// plausible range, and what measured data can miss within its uncertainty.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Strictness {
    /// Values outside their plausible range, and principal moments that miss the triangle
    /// inequality, are warnings.
    #[default]
    Lenient,
    /// They are errors.
    Strict,
}

/// A parameter value that is possible but implausible; shown on standard error and in a JSON
/// `warnings` array.
#[derive(Debug, Clone, PartialEq)]
pub struct Warning {
    /// The parameter set's source.
    pub source: String,
    /// The parameter blamed.
    pub parameter: String,
    /// The value.
    pub value: f64,
    /// What is implausible about it.
    pub message: String,
}

impl std::fmt::Display for Warning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {} = {:?}: {}", self.source, self.parameter, self.value, self.message)
    }
}

/// Checks that `set` gives `model` a physically possible system: every parameter of the model
/// present, finite and not subnormal; within the bounds its spec declares; gravity positive;
/// every body's and wheel's mass, and every wheel's radius, positive; joint stiffness and
/// damping non-negative (a negative spring or damper is an actuator, not a passive joint);
/// every inertia tensor positive semi-definite, and no wheel's axial moment above its mass
/// times its radius squared; in the upright reference configuration every body's mass centre
/// above the ground and no two wheels overlapping. A value outside the plausible range its
/// spec declares is a warning, and so are principal moments that miss the triangle inequality
/// (which no rigid body has, but measured data can within its uncertainty), or with
/// [`Strictness::Strict`] an error. Errors name the parameter and, for a body, the body as the
/// spec names it.
pub fn validate(model: &Model, set: &ParameterSet, strictness: Strictness) -> Result<Vec<Warning>, ParamError> {
    let missing: Vec<String> =
        model.parameters.iter().filter(|p| set.get(p.name).is_none()).map(|p| p.name.to_string()).collect();
    if !missing.is_empty() {
        return Err(ParamError::MissingKeys { source: set.source.clone(), missing });
    }
    let values: Vec<f64> = model.parameters.iter().filter_map(|p| set.get(p.name)).collect();
    let uncertainty = |k: usize| set.uncertainty(model.parameters[k].name);
    let mut warnings = Vec::new();
    let mut check = |rules: &Rules| rules.check_with(&values, &set.source, &uncertainty, strictness, &mut warnings);
    match Rules::of_registered(model) {
        Some(rules) => check(rules),
        None => check(&Rules::new(model)),
    }?;
    Ok(warnings)
}

/// The rules of [`validate`] for one model, every parameter they read resolved once to its
/// index in the model's parameter vector, so that many vectors (a batch's rows) are checked
/// without looking a name up.
#[derive(Debug, Clone)]
pub struct Rules<'m> {
    model: &'m Model,
    signs: Vec<SignRule>,
    tensors: Vec<TensorLayout>,
    /// (wheel, axial moment, mass, radius).
    wheels: Vec<(&'m Wheel, usize, usize, usize)>,
    placement: placement::Layout,
}

impl<'m> Rules<'m> {
    /// The rules of `model`'s description.
    pub fn new(model: &'m Model) -> Self {
        let index = |name| parameter_index(model, name);
        let tensors = model
            .bodies
            .iter()
            .map(|b| TensorLayout::of_body(b, model))
            .chain(model.wheels.iter().map(|w| TensorLayout::of_wheel(w, model)))
            .collect();
        let wheels = model.wheels.iter().map(|w| (w, index(w.axial_inertia), index(w.mass), index(w.radius))).collect();
        Rules { model, signs: sign_rules(model).collect(), tensors, wheels, placement: placement::Layout::new(model) }
    }

    /// The rules of a generated model, resolved once per process; `None` for a description
    /// that is not in the registry.
    fn of_registered(model: &Model) -> Option<&'static Rules<'static>> {
        static REGISTERED: OnceLock<Vec<Rules<'static>>> = OnceLock::new();
        let position = crate::models::all().iter().position(|m| std::ptr::eq(m, model))?;
        REGISTERED.get_or_init(|| crate::models::all().iter().map(Rules::new).collect()).get(position)
    }

    /// The model the rules are of.
    pub fn model(&self) -> &'m Model {
        self.model
    }

    /// [`validate`] of the parameter vector `values` (the model's order, one value a
    /// parameter), without uncertainties; `source` names the vector in messages.
    pub fn check(&self, values: &[f64], source: &str, strictness: Strictness) -> Result<Vec<Warning>, ParamError> {
        let mut warnings = Vec::new();
        self.check_with(values, source, &|_| None, strictness, &mut warnings)?;
        Ok(warnings)
    }

    /// As [`Rules::check`], with the number of warnings instead of their messages, which are
    /// not written: for many vectors of which few warnings are shown.
    pub fn count_warnings(&self, values: &[f64], source: &str, strictness: Strictness) -> Result<usize, ParamError> {
        let mut count = 0;
        self.check_with(values, source, &|_| None, strictness, &mut count)?;
        Ok(count)
    }

    /// [`validate`] of `values` with its warnings into `warnings`, with the standard
    /// uncertainty of parameter `k` from `uncertainty(k)` where the source gives one (the
    /// triangle inequality's message says by how many of them it is missed).
    fn check_with(
        &self,
        values: &[f64],
        source: &str,
        uncertainty: &dyn Fn(usize) -> Option<f64>,
        strictness: Strictness,
        warnings: &mut impl Warnings,
    ) -> Result<(), ParamError> {
        let parameters = self.model.parameters;
        assert_eq!(values.len(), parameters.len(), "one value per parameter of the model");
        let invalid = |k: usize, expected: String| ParamError::Invalid {
            source: source.to_string(),
            parameter: parameters[k].name.to_string(),
            value: values[k],
            expected,
        };
        let warning = |k: usize, message: String| Warning {
            source: source.to_string(),
            parameter: parameters[k].name.to_string(),
            value: values[k],
            message,
        };

        if let Some(k) = values.iter().position(|v| !v.is_finite()) {
            return Err(invalid(k, "every parameter must be a finite number".to_string()));
        }
        if let Some(k) = values.iter().position(|v| v.is_subnormal()) {
            return Err(invalid(
                k,
                format!(
                    "a subnormal number (non-zero, below {:e} in magnitude) carries too few digits to compute with; \
                     every parameter must be 0 or at least that large",
                    f64::MIN_POSITIVE
                ),
            ));
        }
        for (k, p) in parameters.iter().enumerate() {
            if let Some(expected) = outside_bounds(p, values[k]) {
                return Err(invalid(k, expected));
            }
        }
        for rule in &self.signs {
            if !rule.admits(values[rule.parameter]) {
                return Err(invalid(rule.parameter, rule.expected(self.model)));
            }
        }

        for layout in &self.tensors {
            let tensor = InertiaTensor::new(layout, values);
            tensor.positive_semi_definite().map_err(|(entry, expected)| invalid(entry, expected))?;
            if tensor.misses_triangle() {
                let violation = || tensor.triangle_violation(uncertainty);
                match strictness {
                    Strictness::Strict => {
                        let (entry, message) = violation();
                        return Err(invalid(entry, message));
                    }
                    Strictness::Lenient => warnings.add(|| {
                        let (entry, message) = violation();
                        warning(entry, format!("{message}: no rigid body has such moments, though a measurement can"))
                    }),
                }
            }
        }
        for &(wheel, axial, mass, radius) in &self.wheels {
            let (axial_moment, radius_value) = (values[axial], values[radius]);
            let rim = values[mass] * radius_value * radius_value;
            if axial_moment > rim * (1.0 + EQUALITY_TOLERANCE) {
                return Err(invalid(
                    axial,
                    format!(
                        "the {} axial moment must not exceed {}·{}² = {rim} kg m², its moment with all its mass at \
                         the rim (its mass lies within its radius {} = {radius_value} m)",
                        wheel.meaning, wheel.mass, wheel.radius, wheel.radius
                    ),
                ));
            }
        }
        self.placement
            .check(self.model, values)
            .map_err(|misplaced| invalid(parameter_index(self.model, misplaced.parameter), misplaced.expected))?;
        for (k, parameter) in parameters.iter().enumerate() {
            if !plausible(parameter, values[k]) {
                if strictness == Strictness::Strict {
                    return Err(invalid(k, implausible(parameter)));
                }
                warnings.add(|| warning(k, implausible(parameter)));
            }
        }
        Ok(())
    }
}

/// Where a check puts the warnings it finds.
trait Warnings {
    /// One more warning, written by `warning` if it is kept.
    fn add(&mut self, warning: impl FnOnce() -> Warning);
}

/// Every warning with its message.
impl Warnings for Vec<Warning> {
    fn add(&mut self, warning: impl FnOnce() -> Warning) {
        self.push(warning());
    }
}

/// How many warnings there are; their messages are not written.
impl Warnings for usize {
    fn add(&mut self, _: impl FnOnce() -> Warning) {
        *self += 1;
    }
}

/// The index of parameter `name` in the model's parameter vector; the description names only
/// its own parameters.
fn parameter_index(model: &Model, name: &str) -> usize {
    model.parameters.iter().position(|p| p.name == name).expect("a model's description names its own parameters")
}

/// Whether `value` is inside the parameter's declared plausible range, if it has one.
fn plausible(p: &Parameter, value: f64) -> bool {
    p.plausible.is_none_or(|(low, high)| (low..=high).contains(&value))
}

/// What the warning says of a value outside the parameter's declared plausible range.
fn implausible(p: &Parameter) -> String {
    let (low, high) = p.plausible.unwrap_or((f64::NEG_INFINITY, f64::INFINITY));
    format!(
        "outside the plausible range [{low}, {high}] {} of the {} (a slip of sign or unit?)",
        written(p.unit),
        p.meaning
    )
}

/// A spec's unit as messages write it: `m/s^2` as `m/s²`.
fn written(unit: &str) -> String {
    unit.replace("^2", "²").replace("^3", "³")
}

/// What a parameter's declared bounds expect, when `value` is outside them.
fn outside_bounds(p: &Parameter, value: f64) -> Option<String> {
    let inside = p.above.is_none_or(|low| value > low) && p.below.is_none_or(|high| value < high);
    if inside {
        return None;
    }
    let (what, unit) = (format!("the {} must", p.meaning), written(p.unit));
    Some(match (p.above, p.below) {
        (Some(low), Some(high)) => format!("{what} lie in ({low}, {high}) {unit}"),
        (Some(low), None) => format!("{what} be > {low} {unit}"),
        (_, high) => format!("{what} be < {} {unit}", high.unwrap_or(f64::INFINITY)),
    })
}

/// What a scalar parameter is, for the message when its sign is wrong.
#[derive(Debug, Clone, Copy)]
enum Quantity {
    /// A parameter named by its declared meaning (gravity, a spring, a damper).
    Declared,
    /// The radius of the wheel with this meaning.
    Radius(&'static str),
    /// The mass of the body or wheel with this meaning.
    Mass(&'static str),
}

/// A scalar parameter that must be positive or, where zero is physical (no spring, no
/// damper), non-negative. Messages are written only for a parameter that fails.
#[derive(Debug, Clone, Copy)]
struct SignRule {
    /// Its index in the parameter vector.
    parameter: usize,
    quantity: Quantity,
    zero_allowed: bool,
}

impl SignRule {
    fn admits(&self, value: f64) -> bool {
        if self.zero_allowed { value >= 0.0 } else { value > 0.0 }
    }

    fn expected(&self, model: &Model) -> String {
        let declared = &model.parameters[self.parameter];
        let quantity = match self.quantity {
            Quantity::Declared => format!("the {}", declared.meaning),
            Quantity::Radius(of) => format!("the {of} radius"),
            Quantity::Mass(of) => format!("the {of} mass"),
        };
        let bound = if self.zero_allowed { "≥ 0" } else { "> 0" };
        format!("{quantity} must be {bound} {}", written(declared.unit))
    }
}

/// Gravity, masses and wheel radii positive; joint stiffness and damping non-negative. Units
/// and meanings come from the spec's declarations.
fn sign_rules(model: &Model) -> impl Iterator<Item = SignRule> + '_ {
    let rule = move |name, quantity, zero_allowed| SignRule {
        parameter: parameter_index(model, name),
        quantity,
        zero_allowed,
    };
    let gravity = rule(model.gravity, Quantity::Declared, false);
    let wheels = model.wheels.iter().flat_map(move |w| {
        [rule(w.radius, Quantity::Radius(w.meaning), false), rule(w.mass, Quantity::Mass(w.meaning), false)]
    });
    let bodies = model.bodies.iter().map(move |b| rule(b.mass, Quantity::Mass(b.meaning), false));
    let springs = model
        .joint_springs
        .iter()
        .flat_map(move |s| [rule(s.stiffness, Quantity::Declared, true), rule(s.damping, Quantity::Declared, true)]);
    std::iter::once(gravity).chain(wheels).chain(bodies).chain(springs)
}

/// Where a body's inertia tensor about its mass centre comes from: the parameter behind each
/// entry (`None`: a zero product), by name for messages and by index for values.
#[derive(Debug, Clone)]
struct TensorLayout {
    /// The body's or wheel's meaning.
    of: &'static str,
    /// Whether it is a wheel's diag(diametral, axial, diametral).
    wheel: bool,
    names: [[Option<&'static str>; 3]; 3],
    indices: [[Option<usize>; 3]; 3],
}

impl TensorLayout {
    fn of_body(body: &Body, model: &Model) -> Self {
        let names = std::array::from_fn(|i| std::array::from_fn(|j| body.inertia.entry(i, j)));
        Self::new(body.meaning, false, names, model)
    }

    /// diag(diametral, axial, diametral): a wheel is axisymmetric about its axle.
    fn of_wheel(wheel: &Wheel, model: &Model) -> Self {
        let (d, a) = (Some(wheel.diametral_inertia), Some(wheel.axial_inertia));
        Self::new(wheel.meaning, true, [[d, None, None], [None, a, None], [None, None, d]], model)
    }

    fn new(of: &'static str, wheel: bool, names: [[Option<&'static str>; 3]; 3], model: &Model) -> Self {
        let indices = names.map(|row| row.map(|name| name.map(|n| parameter_index(model, n))));
        TensorLayout { of, wheel, names, indices }
    }
}

/// A body's inertia tensor about its mass centre, from one parameter vector. Descriptions for
/// messages are written only on failure.
struct InertiaTensor<'a> {
    layout: &'a TensorLayout,
    matrix: Matrix3<f64>,
    /// Ascending.
    principal_moments: [f64; 3],
}

impl<'a> InertiaTensor<'a> {
    fn new(layout: &'a TensorLayout, values: &[f64]) -> Self {
        let matrix = Matrix3::from_fn(|i, j| layout.indices[i][j].map_or(0.0, |k| values[k]));
        InertiaTensor { layout, matrix, principal_moments: symmetric_eigenvalues(&matrix) }
    }

    /// The index of the parameter behind diagonal entry `i`.
    fn moment(&self, i: usize) -> usize {
        self.layout.indices[i][i].expect("moments are declared")
    }

    /// e.g. `the rear frame inertia tensor (IBxx, IByy, IBzz, IBxz)`.
    fn tensor(&self) -> String {
        let entries = if self.layout.wheel {
            let [d, a] = [self.layout.names[0][0], self.layout.names[1][1]].map(|n| n.unwrap_or_default());
            format!("diag({d}, {a}, {d})")
        } else {
            let listed: Vec<&str> = [(0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)]
                .into_iter()
                .filter_map(|(i, j)| self.layout.names[i][j])
                .collect();
            format!("({})", listed.join(", "))
        };
        format!("the {} inertia tensor {entries}", self.layout.of)
    }

    fn slack(&self) -> f64 {
        EQUALITY_TOLERANCE * self.matrix.trace().abs()
    }

    /// `Err` names the entry to blame and what is expected of it.
    fn positive_semi_definite(&self) -> Result<(), (usize, String)> {
        let not_psd = || format!("{} is not positive semi-definite", self.tensor());
        if let Some(i) = (0..3).find(|&i| self.matrix[(i, i)] < 0.0) {
            return Err((self.moment(i), format!("{}: a moment of inertia must be ≥ 0 kg m²", not_psd())));
        }
        for (i, j) in [(0, 2), (0, 1), (1, 2)] {
            let Some(product) = self.layout.indices[i][j] else { continue };
            let bound = (self.matrix[(i, i)] * self.matrix[(j, j)]).sqrt();
            if self.matrix[(i, j)].abs() > bound + self.slack() {
                let names = &self.layout.names;
                let (a, b, p) =
                    (names[i][i].unwrap_or_default(), names[j][j].unwrap_or_default(), names[i][j].unwrap_or_default());
                let expected = format!("|{p}| must not exceed √({a}·{b}) = {bound} kg m²");
                return Err((product, format!("{}: {expected}", not_psd())));
            }
        }
        let smallest = self.principal_moments[0];
        if smallest < -self.slack() {
            let blamed = [(0, 1), (0, 2), (1, 2)]
                .into_iter()
                .find_map(|(i, j)| self.layout.indices[i][j])
                .unwrap_or(self.moment(0));
            return Err((blamed, format!("{}: its smallest principal moment is {smallest} kg m²", not_psd())));
        }
        Ok(())
    }

    /// Whether the largest principal moment exceeds the sum of the other two.
    fn misses_triangle(&self) -> bool {
        let [low, middle, high] = self.principal_moments;
        high > low + middle + self.slack()
    }

    /// The entry to blame and the message when the tensor [misses the triangle
    /// inequality](Self::misses_triangle); `uncertainty(k)` is parameter k's standard
    /// uncertainty, where known.
    fn triangle_violation(&self, uncertainty: &dyn Fn(usize) -> Option<f64>) -> (usize, String) {
        let [low, middle, high] = self.principal_moments;
        let not_triangle = format!("{} violates the triangle inequality of its principal moments", self.tensor());
        let names = &self.layout.names;
        let (m, slack) = (&self.matrix, self.slack());
        if names[0][1].is_none() && names[1][2].is_none() {
            // Lateral symmetry: y is a principal axis, and its moment is the one to blame,
            // against the in-plane pair (xx + zz)/2 ± spread/2.
            let [x, y, z] = [0, 1, 2].map(|i| names[i][i].unwrap_or_default());
            let spread = (m[(0, 0)] - m[(2, 2)]).hypot(2.0 * m[(0, 2)]);
            let sigma = |i: usize, j: usize| self.layout.indices[i][j].map_or(Some(0.0), uncertainty);
            let (expected, excess, variance) = if m[(1, 1)] > m[(0, 0)] + m[(2, 2)] + slack {
                let variance =
                    [sigma(0, 0), sigma(1, 1), sigma(2, 2)].into_iter().try_fold(0.0, |sum, s| Some(sum + s? * s?));
                let bound = m[(0, 0)] + m[(2, 2)];
                (format!("{y} must not exceed {x} + {z} = {bound} kg m²"), m[(1, 1)] - bound, variance)
            } else {
                let product = names[0][2].map_or(String::new(), |p| format!(" + 4·{p}²"));
                // First order: ∂spread/∂xx = −∂spread/∂zz = (xx − zz)/spread, ∂spread/∂xz = 4 xz/spread.
                let slope = (m[(0, 0)] - m[(2, 2)]) / spread;
                let terms = [
                    (1.0, sigma(1, 1)),
                    (slope, sigma(0, 0)),
                    (slope, sigma(2, 2)),
                    (4.0 * m[(0, 2)] / spread, sigma(0, 2)),
                ];
                let variance = terms.into_iter().try_fold(0.0, |sum, (d, s)| Some(sum + (d * s?).powi(2)));
                let expected = format!(
                    "{y} must be at least the difference of the in-plane principal moments, √(({x} − {z})²{product}) \
                     = {spread} kg m²"
                );
                (expected, spread - m[(1, 1)], variance)
            };
            let by = match variance.map(f64::sqrt).filter(|sigma| *sigma > 0.0) {
                Some(sigma) => format!(
                    ", missed by {excess:.3e} kg m², {:.1} standard uncertainties of that difference (first order, \
                     the entries' uncertainties taken as independent)",
                    excess / sigma
                ),
                None => format!(", missed by {excess:.3e} kg m²"),
            };
            return (self.moment(1), format!("{not_triangle}: {expected}{by}"));
        }
        // Otherwise blame the moment about the axis nearest the largest principal axis.
        let eigen = SymmetricEigen::new(self.matrix);
        let largest = eigen.eigenvalues.iter().enumerate().max_by(|a, b| a.1.total_cmp(b.1)).map_or(0, |(k, _)| k);
        let direction = eigen.eigenvectors.column(largest);
        let nearest = (0..3).max_by(|&a, &b| direction[a].abs().total_cmp(&direction[b].abs())).unwrap_or(0);
        (
            self.moment(nearest),
            format!(
                "{not_triangle}: the largest, {high} kg m², exceeds the sum of the other two, {} kg m²",
                low + middle
            ),
        )
    }
}

/// The eigenvalues of a symmetric 3×3 matrix, ascending. For a laterally symmetric tensor
/// (y a principal axis: no xy, yz products), the usual case, in closed form: yy and the in-plane
/// pair (xx + zz)/2 ± √(((xx − zz)/2)² + xz²), accurate to a few ulps even for repeated moments;
/// otherwise by nalgebra's iterative decomposition.
fn symmetric_eigenvalues(a: &Matrix3<f64>) -> [f64; 3] {
    let mut values = if a[(0, 1)] == 0.0 && a[(1, 2)] == 0.0 {
        let (mean, half_spread) = ((a[(0, 0)] + a[(2, 2)]) / 2.0, ((a[(0, 0)] - a[(2, 2)]) / 2.0).hypot(a[(0, 2)]));
        [mean - half_spread, a[(1, 1)], mean + half_spread]
    } else {
        SymmetricEigen::new(*a).eigenvalues.into()
    };
    values.sort_by(f64::total_cmp);
    values
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::{Inertia, JointSpring, Roles, WheelContact};
    use crate::params::library;

    /// A model description with names unlike any generated model's; its evaluators are never
    /// called.
    fn ballast_model() -> Model {
        fn unused<S>(_: &[S], _: &mut [S]) {}
        /// The ballast's mass centre 1 m above the ground, the roller's centre at its radius.
        fn positions(p: &[f64], _: &[f64], out: &mut [f64]) {
            out[..6].copy_from_slice(&[0.0, 0.0, -1.0, 0.0, 0.0, -p[6]]);
        }
        static PARAMETERS: [Parameter; 14] = [
            Parameter {
                name: "grav",
                unit: "m/s^2",
                meaning: "local gravity",
                above: None,
                below: None,
                plausible: None,
            },
            Parameter { name: "mQ", unit: "kg", meaning: "ballast mass", above: None, below: None, plausible: None },
            Parameter {
                name: "IQxx",
                unit: "kg m^2",
                meaning: "ballast Ixx",
                above: None,
                below: None,
                plausible: None,
            },
            Parameter {
                name: "IQyy",
                unit: "kg m^2",
                meaning: "ballast Iyy",
                above: None,
                below: None,
                plausible: None,
            },
            Parameter {
                name: "IQzz",
                unit: "kg m^2",
                meaning: "ballast Izz",
                above: None,
                below: None,
                plausible: None,
            },
            Parameter {
                name: "IQxz",
                unit: "kg m^2",
                meaning: "ballast Ixz",
                above: None,
                below: None,
                plausible: None,
            },
            Parameter { name: "hub", unit: "m", meaning: "roller radius", above: None, below: None, plausible: None },
            Parameter { name: "mW", unit: "kg", meaning: "roller mass", above: None, below: None, plausible: None },
            Parameter {
                name: "Jax",
                unit: "kg m^2",
                meaning: "roller axial moment",
                above: None,
                below: None,
                plausible: None,
            },
            Parameter {
                name: "Jdi",
                unit: "kg m^2",
                meaning: "roller diametral moment",
                above: None,
                below: None,
                plausible: None,
            },
            Parameter {
                name: "stiff",
                unit: "N m/rad",
                meaning: "tail spring stiffness",
                above: None,
                below: None,
                plausible: None,
            },
            Parameter {
                name: "damp",
                unit: "N m s/rad",
                meaning: "tail spring damping",
                above: None,
                below: None,
                plausible: None,
            },
            Parameter {
                name: "tilt",
                unit: "rad",
                meaning: "tilt",
                above: Some(-1.0),
                below: Some(1.0),
                plausible: None,
            },
            Parameter { name: "span", unit: "m", meaning: "span", above: Some(0.0), below: None, plausible: None },
        ];
        static BODIES: [Body; 1] = [Body {
            name: "ballast",
            meaning: "ballast",
            mass: "mQ",
            mass_centre: "ballast_centre",
            mass_centre_parameters: &[],
            inertia: Inertia { xx: "IQxx", yy: "IQyy", zz: "IQzz", xy: None, xz: Some("IQxz"), yz: None },
        }];
        static WHEELS: [Wheel; 1] = [Wheel {
            name: "roller",
            meaning: "roller",
            radius: "hub",
            mass: "mW",
            axial_inertia: "Jax",
            diametral_inertia: "Jdi",
            contact: WheelContact::Root,
        }];
        static SPRINGS: [JointSpring; 1] = [JointSpring { coordinate: "tail", stiffness: "stiff", damping: "damp" }];
        let whipple = crate::models::find(crate::models::DEFAULT_MODEL).unwrap();
        Model {
            name: "ballast_cart",
            description: "a hand-written description",
            parameters: &PARAMETERS,
            gravity: "grav",
            bodies: &BODIES,
            wheels: &WHEELS,
            joint_springs: &SPRINGS,
            roles: Roles::default(),
            coordinates: &[],
            canonical_into: unused,
            canonical_dual_into: unused,
            nonlinear: crate::models::Nonlinear { positions_into: positions, down: 2, ..whipple.nonlinear },
        }
    }

    fn ballast_set(changes: &[(&str, f64)]) -> ParameterSet {
        let mut set = ParameterSet::new("ballast.toml");
        let values = [
            ("grav", 9.5),
            ("mQ", 20.0),
            ("IQxx", 2.0),
            ("IQyy", 3.0),
            ("IQzz", 1.5),
            ("IQxz", 0.4),
            ("hub", 0.3),
            ("mW", 2.0),
            ("Jax", 0.1),
            ("Jdi", 0.06),
            ("stiff", 10.0),
            ("damp", 1.0),
            ("tilt", 0.2),
            ("span", 1.0),
        ];
        for (name, value) in values.into_iter().chain(changes.iter().copied()) {
            set.set(name, value);
        }
        set
    }

    /// The parameter `validate` blames, and its message.
    fn invalid_parameter(model: &Model, set: &ParameterSet) -> (String, String) {
        let error = validate(model, set, Strictness::Lenient).expect_err("the set should be invalid");
        let message = error.to_string();
        match error {
            ParamError::Invalid { parameter, .. } => (parameter, message),
            other => panic!("expected an invalid parameter, got {other}"),
        }
    }

    #[test]
    fn a_hand_written_description_is_validated_by_its_own_names() {
        let model = ballast_model();
        assert_eq!(validate(&model, &ballast_set(&[]), Strictness::Lenient).unwrap(), vec![]);
        // Gravity is read from `grav`.
        let (parameter, message) = invalid_parameter(&model, &ballast_set(&[("grav", 0.0)]));
        assert_eq!(parameter, "grav");
        assert!(message.contains("the local gravity must be > 0 m/s²"), "{message}");
        // |IQxz| above √(IQxx·IQzz) = 1.73 kg m²: not positive semi-definite, by name.
        let (parameter, message) = invalid_parameter(&model, &ballast_set(&[("IQxz", 1.8)]));
        assert_eq!(parameter, "IQxz");
        assert!(
            message.contains("the ballast inertia tensor (IQxx, IQyy, IQzz, IQxz) is not positive semi-definite"),
            "{message}"
        );
        for (name, value, expected) in [
            ("mQ", -10.0, "the ballast mass must be > 0 kg"),
            ("hub", 0.0, "the roller radius must be > 0 m"),
            ("mW", 0.0, "the roller mass must be > 0 kg"),
            ("stiff", -1.0, "the tail spring stiffness must be ≥ 0 N m/rad"),
            ("damp", -1.0, "the tail spring damping must be ≥ 0 N m s/rad"),
            ("tilt", 1.0, "the tilt must lie in (-1, 1) rad"),
            ("span", 0.0, "the span must be > 0 m"),
            ("IQyy", -3.0, "a moment of inertia must be ≥ 0 kg m²"),
            ("Jax", f64::NAN, "finite"),
        ] {
            let (parameter, message) = invalid_parameter(&model, &ballast_set(&[(name, value)]));
            assert_eq!(parameter, name, "{message}");
            assert!(message.contains(expected), "{message}");
        }
        // Zero springs are physical.
        assert!(validate(&model, &ballast_set(&[("stiff", 0.0), ("damp", 0.0)]), Strictness::Lenient).is_ok());
    }

    #[test]
    fn a_missed_triangle_inequality_is_a_warning_or_with_strict_an_error() {
        let model = ballast_model();
        // IQyy above the sum of the in-plane principal moments, 3.5 kg m².
        let set = ballast_set(&[("IQyy", 3.6)]);
        let [warning] = validate(&model, &set, Strictness::Lenient).unwrap().try_into().unwrap();
        assert_eq!(warning.parameter, "IQyy");
        assert!(
            warning
                .to_string()
                .contains("the ballast inertia tensor (IQxx, IQyy, IQzz, IQxz) violates the triangle inequality"),
            "{warning}"
        );
        let (parameter, message) = {
            let error = validate(&model, &set, Strictness::Strict).unwrap_err();
            let message = error.to_string();
            let ParamError::Invalid { parameter, .. } = error else { panic!("{message}") };
            (parameter, message)
        };
        assert_eq!(parameter, "IQyy");
        assert!(message.contains("violates the triangle inequality"), "{message}");
        // A wheel's axial moment above twice its diametral one.
        let [warning] =
            validate(&model, &ballast_set(&[("Jax", 0.13)]), Strictness::Lenient).unwrap().try_into().unwrap();
        assert_eq!(warning.parameter, "Jax", "{warning}");
    }

    #[test]
    fn a_missed_triangle_inequality_says_by_how_much_and_by_how_many_standard_uncertainties() {
        // The Browser's rear frame: IByy above IBxx + IBzz, each with its measured uncertainty.
        let set = library::bicycle("Browser").unwrap();
        let [warning] = validate(whipple(), &set, Strictness::Lenient).unwrap().try_into().unwrap();
        let entry = |name: &str| (set.get(name).unwrap(), set.uncertainty(name).unwrap());
        let [(xx, sxx), (yy, syy), (zz, szz)] = ["IBxx", "IByy", "IBzz"].map(entry);
        let excess = yy - xx - zz;
        let sigma = (sxx * sxx + syy * syy + szz * szz).sqrt();
        let expected = format!("missed by {excess:.3e} kg m², {:.1} standard uncertainties", excess / sigma);
        assert!(warning.message.contains(&expected), "{warning}\nexpected: {expected}");
        // Without uncertainties, the amount alone.
        let mut exact = ParameterSet::new("exact");
        set.iter().for_each(|(name, value)| exact.set(name, value));
        let [warning] = validate(whipple(), &exact, Strictness::Lenient).unwrap().try_into().unwrap();
        assert!(warning.message.contains(&format!("missed by {excess:.3e} kg m²:")), "{warning}");
    }

    #[test]
    fn closed_form_principal_moments_equal_an_iterative_decomposition() {
        let tensors = [
            Matrix3::new(9.2, 0.0, 2.4, 0.0, 11.0, 0.0, 2.4, 0.0, 2.8),
            Matrix3::new(1.0, 0.0, 1.0, 0.0, 2.0, 0.0, 1.0, 0.0, 1.0),
            Matrix3::new(3.0, 0.0, 0.0, 0.0, 3.0, 0.0, 0.0, 0.0, 0.0),
            Matrix3::new(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0),
            Matrix3::new(2.0, 0.3, -0.4, 0.3, 1.5, 0.2, -0.4, 0.2, 1.1),
        ];
        for tensor in tensors {
            let mut expected: [f64; 3] = SymmetricEigen::new(tensor).eigenvalues.into();
            expected.sort_by(f64::total_cmp);
            let found = symmetric_eigenvalues(&tensor);
            for (a, b) in found.iter().zip(expected) {
                assert!((a - b).abs() <= 1e-14 * tensor.norm(), "{found:?} vs {expected:?}");
            }
        }
    }

    #[test]
    fn a_missing_parameter_is_named() {
        let model = ballast_model();
        let mut set = ballast_set(&[]);
        set.remove("grav");
        let error = validate(&model, &set, Strictness::Lenient).unwrap_err();
        assert!(matches!(error, ParamError::MissingKeys { ref missing, .. } if missing == &["grav"]), "{error}");
    }

    fn whipple() -> &'static Model {
        crate::models::find(crate::models::DEFAULT_MODEL).unwrap()
    }

    fn benchmark_with(name: &str, value: f64) -> ParameterSet {
        let mut set = library::benchmark();
        set.set(name, value);
        set
    }

    #[test]
    fn benchmark_is_valid_without_warnings() {
        assert_eq!(validate(whipple(), &library::benchmark(), Strictness::Strict).unwrap(), vec![]);
    }

    #[test]
    fn whipple_rules_come_from_its_description() {
        for (name, value, expected) in [
            ("mB", -1.0, "the rear frame mass must be > 0 kg"),
            ("mF", 0.0, "the front wheel mass must be > 0 kg"),
            ("rF", 0.0, "the front wheel radius must be > 0 m"),
            ("w", -1.02, "the wheelbase must be > 0 m"),
            ("g", 0.0, "gravitational acceleration must be > 0"),
            ("lam", -2.0, "steer axis tilt from vertical must lie in"),
            ("IHzz", -0.001, "front frame inertia tensor (IHxx, IHyy, IHzz, IHxz) is not positive semi-definite"),
            ("IBxz", 9.0, "rear frame inertia tensor (IBxx, IByy, IBzz, IBxz) is not positive semi-definite"),
        ] {
            let (parameter, message) = invalid_parameter(whipple(), &benchmark_with(name, value));
            assert_eq!(parameter, name, "{message}");
            assert!(message.contains(expected), "{message}");
        }
        assert!(validate(whipple(), &benchmark_with("lam", -1.5), Strictness::Lenient).is_ok());
        assert_eq!(invalid_parameter(whipple(), &benchmark_with("lam", std::f64::consts::FRAC_PI_2)).0, "lam");
    }

    #[test]
    fn limiting_shapes_are_allowed() {
        // A planar wheel's IRyy = 2·IRxx, with round-off from the source's decimals.
        let mut set = benchmark_with("IRyy", 2.0 * 0.0603 * (1.0 + 1e-14));
        // A rod along z: IBzz = IBxz = 0, IByy = IBxx.
        for (name, value) in [("IBxx", 3.0), ("IByy", 3.0), ("IBzz", 0.0), ("IBxz", 0.0)] {
            set.set(name, value);
        }
        assert_eq!(validate(whipple(), &set, Strictness::Strict).unwrap(), vec![]);
        let [warning] = validate(whipple(), &benchmark_with("IRyy", 2.0 * 0.0603 * (1.0 + 1e-9)), Strictness::Lenient)
            .unwrap()
            .try_into()
            .unwrap();
        assert_eq!(warning.parameter, "IRyy");
        assert!(warning.message.contains("diag(IRxx, IRyy, IRxx) violates the triangle inequality"), "{warning}");
    }

    #[test]
    fn impossible_placements_and_tiny_values_are_errors_naming_the_parameter() {
        for (name, value, expected) in [
            ("zB", 0.9, "the rear frame mass centre is 0.8999999999999999 m below the ground"),
            ("zB", 0.0, "the rear frame mass centre is 0 m below the ground"),
            ("zH", 0.1, "the front frame mass centre is"),
            ("rR", 1.9, "the rear wheel and the front wheel overlap"),
            ("mB", 1e-320, "a subnormal number"),
            ("xH", -1e-310, "a subnormal number"),
            ("rR", 1e-100, "the rear wheel axial moment must not exceed mR·rR²"),
        ] {
            let (parameter, message) = invalid_parameter(whipple(), &benchmark_with(name, value));
            let blamed = if name == "rR" && value < 1.0 { "IRyy" } else { name };
            assert_eq!(parameter, blamed, "{message}");
            assert!(message.contains(expected), "{message}");
        }
        // Wheels (radii 0.3 and 0.35 m) whose centres are 0.652 m apart clear each other;
        // at 0.642 m they overlap, and the larger wheel's radius is named.
        assert!(validate(whipple(), &benchmark_with("w", 0.65), Strictness::Lenient).is_ok());
        assert_eq!(invalid_parameter(whipple(), &benchmark_with("w", 0.64)).0, "rF");
    }

    #[test]
    fn values_outside_the_plausible_range_are_warnings_naming_value_and_range() {
        for (name, value, range) in [
            ("g", 1e6, "[0.1, 100] m/s²"),
            ("c", 1000.0, "[-2, 2] m"),
            ("w", 1e6, "[0.1, 10] m"),
            ("mB", 2e4, "[0, 10000] kg"),
        ] {
            let warnings = validate(whipple(), &benchmark_with(name, value), Strictness::Lenient).unwrap();
            let [warning] = warnings.as_slice() else { panic!("{name}: {warnings:?}") };
            assert_eq!((warning.parameter.as_str(), warning.value), (name, value));
            assert!(warning.message.contains(&format!("outside the plausible range {range}")), "{warning}");
            let (parameter, message) = {
                let error = validate(whipple(), &benchmark_with(name, value), Strictness::Strict).unwrap_err();
                let message = error.to_string();
                let ParamError::Invalid { parameter, .. } = error else { panic!("{message}") };
                (parameter, message)
            };
            assert_eq!(parameter, name, "{message}");
            assert!(message.contains("outside the plausible range"), "{message}");
        }
    }

    #[test]
    fn a_hand_written_description_places_its_bodies_by_its_own_positions() {
        // The hand-written positions put the roller's centre at its radius `hub` and the
        // ballast 1 m up: a second roller is absent, so only the ground matters.
        let model = ballast_model();
        assert!(validate(&model, &ballast_set(&[("hub", 1.0)]), Strictness::Lenient).is_ok());
        let (parameter, message) = invalid_parameter(&model, &ballast_set(&[("Jax", 1.0)]));
        assert_eq!(parameter, "Jax");
        assert!(message.contains("the roller axial moment must not exceed mW·hub² = 0.18"), "{message}");
    }
}
