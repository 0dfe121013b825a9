//! Inverse design: the geometry closest to a given one whose self-stable speed range meets
//! a target.
//!
//! # The problem
//!
//! The varied inputs x (some of [`DesignInput`]) start at x₀, the given geometry's values.
//! The search minimises the relative change
//!
//! ‖u‖ = √Σ uᵢ², uᵢ = (xᵢ − x₀ᵢ) / sᵢ, sᵢ = max(|x₀ᵢ|, 10 % of the input's bounds),
//!
//! (the floor keeps a start at zero trail usable) over the box of [`DesignInput::bounds`],
//! subject to the [`Target`]: weave speed ≤ V₁ and, when given, capsize speed ≥ V₂. A stable
//! range that reaches [`DEFAULT_MAX_SPEED`] (no capsize speed below it) meets any V₂ below
//! it. A geometry that cannot be built (e.g. the arms no longer reach the handlebar), whose
//! parameters are not physical, or that is self-stable at no speed does not meet the target.
//!
//! # The method
//!
//! Whether a geometry meets the target is a yes/no question whose underlying speeds jump
//! where the stable range vanishes, so the search uses that answer only, along rays from
//! u = 0:
//!
//! 1. Survey: on each of the 3ⁿ − 1 rays from u = 0 to a corner, edge midpoint or face
//!    centre of the box (n varied inputs), [`SURVEY_SAMPLES`] evenly spaced points are
//!    tried outward; the first that meets the target is bisected back to the boundary of
//!    the region that meets it. Points farther than the best found so far are skipped.
//!    The nearest boundary point found is the start of step 2.
//! 2. Refinement: a compass search over the ray's direction. A turned direction is kept
//!    when a point along it, nearer than the current best, meets the target; then the
//!    boundary along it is bisected. Moves turn the direction along each axis and each
//!    pair of axes; the step halves when no move gains, down to [`MIN_TURN`].
//!
//! The result is a point that meets the target, within [`BOUNDARY_TOLERANCE`] (in ‖u‖) of
//! the boundary. Everything is deterministic. The survey cannot see a region that meets
//! the target and lies between its samples, and the refinement finds a local minimum; the
//! known-answer tests check both on targets whose answer is computed independently.

use std::fmt;

use serde::{Deserialize, Serialize};

use crate::analysis::{DEFAULT_MAX_SPEED, Stability};
use crate::geometry::Geometry;
use crate::models::Model;

/// Points tried on each survey ray.
pub const SURVEY_SAMPLES: usize = 16;

/// Bisection stops when the bracket is this short, in units of relative change ‖u‖.
pub const BOUNDARY_TOLERANCE: f64 = 1e-7;

/// Smallest turn of the ray direction (a unit vector) in the refinement.
pub const MIN_TURN: f64 = 1e-4;

/// First turn of the ray direction in the refinement.
const FIRST_TURN: f64 = 0.25;

/// A geometry input that the design may change; in JSON, its geometry key.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum DesignInput {
    /// The trail, `frame.trail` (m).
    #[serde(rename = "trail")]
    Trail,
    /// The head tube angle from the horizontal, `frame.head_tube_angle_deg` (degrees).
    #[serde(rename = "head_tube_angle_deg")]
    HeadTubeAngle,
    /// The front wheel's diameter, `frame.front_wheel_diameter` (m).
    #[serde(rename = "front_wheel_diameter")]
    FrontWheelDiameter,
    /// The wheelbase, `frame.wheelbase` (m).
    #[serde(rename = "wheelbase")]
    Wheelbase,
}

impl DesignInput {
    /// Every design input, in the order of the geometry file.
    pub const ALL: [DesignInput; 4] =
        [DesignInput::Trail, DesignInput::HeadTubeAngle, DesignInput::FrontWheelDiameter, DesignInput::Wheelbase];

    /// The geometry file's key (in `[frame]`), e.g. `head_tube_angle_deg`.
    pub fn key(self) -> &'static str {
        match self {
            DesignInput::Trail => "trail",
            DesignInput::HeadTubeAngle => "head_tube_angle_deg",
            DesignInput::FrontWheelDiameter => "front_wheel_diameter",
            DesignInput::Wheelbase => "wheelbase",
        }
    }

    /// The input given by its geometry key, bare or as `frame.KEY`.
    pub fn from_key(key: &str) -> Option<DesignInput> {
        let bare = key.strip_prefix("frame.").unwrap_or(key);
        DesignInput::ALL.into_iter().find(|input| input.key() == bare)
    }

    /// The input's unit: `deg` for the head tube angle, `m` for the others.
    pub fn unit(self) -> &'static str {
        match self {
            DesignInput::HeadTubeAngle => "deg",
            _ => "m",
        }
    }

    /// The realistic range of values a design may use (m; degrees for the head tube angle):
    /// from no trail to the 0.15 m of some cargo and touring bicycles; head tube angles of
    /// 60° (a long-travel mountain bike) to 80° (steeper than any road frame); front
    /// wheels from folding-bicycle (0.30 m) to 29-inch (0.90 m) size; wheelbases from a
    /// small folding bicycle's 0.85 m to a long-tail's 1.40 m. Within the box some
    /// combinations are not buildable for the rider (e.g. a long wheelbase with short arms);
    /// those do not meet any target.
    pub fn bounds(self) -> (f64, f64) {
        match self {
            DesignInput::Trail => (0.0, 0.15),
            DesignInput::HeadTubeAngle => (60.0, 80.0),
            DesignInput::FrontWheelDiameter => (0.30, 0.90),
            DesignInput::Wheelbase => (0.85, 1.40),
        }
    }
}

impl fmt::Display for DesignInput {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "frame.{}", self.key())
    }
}

/// The stable speed range wanted (m/s).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Target {
    /// The weave speed, where self-stability begins, must not exceed this.
    pub weave_below: f64,
    /// The capsize speed, where it ends, must be at least this.
    pub capsize_above: Option<f64>,
}

impl Target {
    /// Checks that the speeds are finite, `weave_below` positive and `capsize_above` above
    /// it and below [`DEFAULT_MAX_SPEED`], the highest speed analysed.
    pub fn new(weave_below: f64, capsize_above: Option<f64>) -> Result<Target, DesignError> {
        if !(weave_below.is_finite() && weave_below > 0.0) {
            return Err(DesignError::TargetSpeed {
                what: "the weave speed bound",
                value: weave_below,
                expected: "a positive number of m/s".to_string(),
            });
        }
        if let Some(capsize) = capsize_above
            && !(capsize.is_finite() && capsize > weave_below && capsize < DEFAULT_MAX_SPEED)
        {
            return Err(DesignError::TargetSpeed {
                what: "the capsize speed bound",
                value: capsize,
                expected: format!(
                    "above the weave speed bound ({weave_below} m/s) and below {DEFAULT_MAX_SPEED} m/s, \
                     the highest speed analysed"
                ),
            });
        }
        Ok(Target { weave_below, capsize_above })
    }

    /// How far (m/s) the stability misses the target: positive when it does, zero or
    /// negative when the target is met; `None` when there is no stable range.
    pub fn shortfall(&self, stability: &Stability) -> Option<f64> {
        let (weave, end) = stability.stable_range?;
        let weave_shortfall = weave - self.weave_below;
        Some(match self.capsize_above {
            Some(capsize) => weave_shortfall.max(capsize - end.unwrap_or(DEFAULT_MAX_SPEED)),
            None => weave_shortfall,
        })
    }

    /// Whether `stability` meets the target: it has a stable range and no shortfall.
    pub fn is_met_by(&self, stability: &Stability) -> bool {
        self.shortfall(stability).is_some_and(|shortfall| shortfall <= 0.0)
    }
}

/// One varied input's value before and after the design.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DesignedInput {
    /// The input.
    pub input: DesignInput,
    /// Its value in the given geometry ([`DesignInput::unit`]).
    pub original: f64,
    /// Its value in the design ([`DesignInput::unit`]).
    pub designed: f64,
    /// (designed − original) / sᵢ, see the module documentation.
    pub relative_change: f64,
}

/// A geometry and its stability, as the search found it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Design {
    /// The geometry with the designed inputs.
    #[serde(skip)]
    pub geometry: Geometry,
    /// Each varied input before and after, in the order given.
    pub inputs: Vec<DesignedInput>,
    /// ‖u‖, the objective.
    pub relative_change: f64,
    /// The geometry's stability under the model.
    pub stability: Stability,
}

/// What the search found; in JSON, `"result"` names the variant (`already_met`, `met`,
/// `no_design_within_bounds`) beside its fields.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "result", rename_all = "snake_case")]
pub enum Outcome {
    /// The given geometry already meets the target.
    AlreadyMet {
        /// The given geometry's stability.
        stability: Stability,
    },
    /// The nearest geometry found that meets it.
    Met(Design),
    /// No geometry within the bounds that the search tried meets it. `closest` is the
    /// tried geometry with the smallest [`Target::shortfall`], if any was self-stable.
    NoDesignWithinBounds {
        /// The self-stable tried geometry that came nearest to the target, if any.
        closest: Option<Design>,
        /// Its [`Target::shortfall`] (m/s), positive; `None` when `closest` is.
        shortfall: Option<f64>,
    },
}

/// Why a design problem cannot be solved.
#[derive(Debug, Clone, PartialEq)]
pub enum DesignError {
    /// A target speed that is not finite or not in its range.
    TargetSpeed {
        /// Which bound: `the weave speed bound` or `the capsize speed bound`.
        what: &'static str,
        /// The value given (m/s).
        value: f64,
        /// What it must be.
        expected: String,
    },
    /// No input to vary was given.
    NoInputs,
    /// An input is listed more than once among those to vary.
    RepeatedInput(DesignInput),
    /// The given geometry's value lies outside the input's bounds.
    OutsideBounds {
        /// The input.
        input: DesignInput,
        /// The given geometry's value ([`DesignInput::unit`]).
        value: f64,
    },
    /// The given geometry cannot be analysed.
    Unanalysable {
        /// Why: the geometry cannot be built, its parameters are not valid, or its
        /// stability cannot be computed.
        reason: String,
    },
}

impl fmt::Display for DesignError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DesignError::TargetSpeed { what, value, expected } => {
                write!(f, "{what} is {value} m/s: expected {expected}")
            }
            DesignError::NoInputs => {
                write!(f, "no input to vary: choose from {}", DesignInput::ALL.map(DesignInput::key).join(", "))
            }
            DesignError::RepeatedInput(input) => write!(f, "{} is listed twice among the inputs to vary", input.key()),
            DesignError::OutsideBounds { input, value } => {
                let (low, high) = input.bounds();
                let unit = input.unit();
                write!(
                    f,
                    "the given {input} = {value} {unit} is outside the design bounds {low}–{high} {unit}; \
                     start from a geometry within them"
                )
            }
            DesignError::Unanalysable { reason } => write!(f, "the given geometry cannot be analysed: {reason}"),
        }
    }
}

impl std::error::Error for DesignError {}

/// The stability of `geometry` under `model` on `[0, DEFAULT_MAX_SPEED]`.
pub fn geometry_stability(model: &'static Model, geometry: &Geometry) -> Result<Stability, String> {
    let set = geometry.benchmark_parameters().map_err(|error| error.to_string())?;
    crate::Design::new(model, set)
        .map_err(|error| error.to_string())?
        .stability(DEFAULT_MAX_SPEED)
        .map_err(|error| error.to_string())
}

/// The geometry nearest `start` (see the module documentation) whose stable range under
/// `model` meets `target`, changing only `inputs`.
pub fn design(
    model: &'static Model,
    start: &Geometry,
    inputs: &[DesignInput],
    target: &Target,
) -> Result<Outcome, DesignError> {
    let problem = Problem::new(model, start, inputs, *target)?;
    let stability = geometry_stability(model, start).map_err(|reason| DesignError::Unanalysable { reason })?;
    if target.is_met_by(&stability) {
        return Ok(Outcome::AlreadyMet { stability });
    }
    Ok(problem.solve())
}

/// A varied input in the search's coordinates.
struct Variable {
    input: DesignInput,
    start: f64,
    scale: f64,
    /// Bounds of u for this input: `lower ≤ 0 ≤ upper`.
    lower: f64,
    upper: f64,
}

impl Variable {
    fn value(&self, u: f64) -> f64 {
        // Clamped because u·scale + start can round just past a bound.
        let (low, high) = self.input.bounds();
        (self.start + u * self.scale).clamp(low, high)
    }
}

struct Problem<'a> {
    model: &'static Model,
    start: &'a Geometry,
    variables: Vec<Variable>,
    target: Target,
}

/// A geometry the search tried, with its stability.
struct Tried {
    geometry: Geometry,
    stability: Stability,
}

/// A point `radius · direction` on the boundary of the region that meets the target, on
/// the side that meets it.
struct Boundary {
    direction: Vec<f64>,
    radius: f64,
    tried: Tried,
}

/// The self-stable point with the least shortfall among those that missed the target.
#[derive(Default)]
struct ClosestMiss {
    point: Option<(Vec<f64>, Tried)>,
    shortfall: f64,
}

impl<'a> Problem<'a> {
    fn new(
        model: &'static Model,
        start: &'a Geometry,
        inputs: &[DesignInput],
        target: Target,
    ) -> Result<Self, DesignError> {
        if inputs.is_empty() {
            return Err(DesignError::NoInputs);
        }
        let mut variables: Vec<Variable> = Vec::with_capacity(inputs.len());
        for &input in inputs {
            if variables.iter().any(|variable| variable.input == input) {
                return Err(DesignError::RepeatedInput(input));
            }
            let value =
                start.get(input.key()).map_err(|error| DesignError::Unanalysable { reason: error.to_string() })?;
            let (low, high) = input.bounds();
            if !(low..=high).contains(&value) {
                return Err(DesignError::OutsideBounds { input, value });
            }
            let scale = value.abs().max(0.1 * (high - low));
            variables.push(Variable {
                input,
                start: value,
                scale,
                lower: (low - value) / scale,
                upper: (high - value) / scale,
            });
        }
        Ok(Problem { model, start, variables, target })
    }

    /// The geometry at `u` and its stability, or `None` when it cannot be built or analysed.
    fn try_at(&self, u: &[f64]) -> Option<Tried> {
        let geometry = self
            .variables
            .iter()
            .zip(u)
            .try_fold(self.start.clone(), |geometry, (variable, &ui)| {
                geometry.with_input(variable.input.key(), variable.value(ui))
            })
            .ok()?;
        let stability = geometry_stability(self.model, &geometry).ok()?;
        Some(Tried { geometry, stability })
    }

    /// The geometry at `radius · direction` if it meets the target.
    fn meets(&self, direction: &[f64], radius: f64, closest: &mut ClosestMiss) -> Option<Tried> {
        let u: Vec<f64> = direction.iter().map(|d| d * radius).collect();
        let tried = self.try_at(&u)?;
        let shortfall = self.target.shortfall(&tried.stability)?;
        if shortfall <= 0.0 {
            return Some(tried);
        }
        if closest.point.is_none() || shortfall < closest.shortfall {
            *closest = ClosestMiss { point: Some((u, tried)), shortfall };
        }
        None
    }

    /// The largest radius along the unit vector `direction` that stays in the box.
    fn reach(&self, direction: &[f64]) -> f64 {
        self.variables
            .iter()
            .zip(direction)
            .map(|(variable, &d)| match d {
                d if d > 0.0 => variable.upper / d,
                d if d < 0.0 => variable.lower / d,
                _ => f64::INFINITY,
            })
            .fold(f64::INFINITY, f64::min)
    }

    /// Bisects between a radius that misses the target and one that meets it.
    fn bisect(
        &self,
        direction: &[f64],
        mut missed: f64,
        mut met: f64,
        mut tried: Tried,
        closest: &mut ClosestMiss,
    ) -> Boundary {
        while met - missed > BOUNDARY_TOLERANCE {
            let middle = 0.5 * (missed + met);
            match self.meets(direction, middle, closest) {
                Some(found) => (met, tried) = (middle, found),
                None => missed = middle,
            }
        }
        Boundary { direction: direction.to_vec(), radius: met, tried }
    }

    fn solve(&self) -> Outcome {
        let mut closest = ClosestMiss::default();
        match self.survey(&mut closest) {
            Some(surveyed) => {
                // With one input the survey's two rays are all the directions there are.
                let best = if self.variables.len() > 1 { self.refine(surveyed, &mut closest) } else { surveyed };
                let u: Vec<f64> = best.direction.iter().map(|d| d * best.radius).collect();
                Outcome::Met(self.design_at(&u, best.tried))
            }
            None => Outcome::NoDesignWithinBounds {
                shortfall: closest.point.is_some().then_some(closest.shortfall),
                closest: closest.point.map(|(u, tried)| self.design_at(&u, tried)),
            },
        }
    }

    /// Step 1 of the method: the nearest boundary point on the survey rays.
    fn survey(&self, closest: &mut ClosestMiss) -> Option<Boundary> {
        let mut best: Option<Boundary> = None;
        for end in self.survey_ray_ends() {
            let length = norm(&end);
            let direction: Vec<f64> = end.iter().map(|x| x / length).collect();
            let mut missed = 0.0;
            for k in 1..=SURVEY_SAMPLES {
                let radius = length * k as f64 / SURVEY_SAMPLES as f64;
                if best.as_ref().is_some_and(|best| radius >= best.radius) {
                    break;
                }
                if let Some(tried) = self.meets(&direction, radius, closest) {
                    best = Some(self.bisect(&direction, missed, radius, tried, closest));
                    break;
                }
                missed = radius;
            }
        }
        best
    }

    /// Corners, edge midpoints and face centres of the box in u: each coordinate at its
    /// lower bound, 0 or its upper bound, leaving out the points at u = 0 (an input whose
    /// start is at a bound adds no ray that way).
    fn survey_ray_ends(&self) -> Vec<Vec<f64>> {
        let mut ends = vec![Vec::new()];
        for variable in &self.variables {
            ends = ends
                .into_iter()
                .flat_map(|end| {
                    [variable.lower, 0.0, variable.upper].map(|x| end.iter().copied().chain([x]).collect::<Vec<_>>())
                })
                .collect();
        }
        ends.retain(|end| norm(end) > 0.0);
        ends.dedup();
        ends
    }

    /// Step 2 of the method: compass search on the direction of the boundary point.
    fn refine(&self, mut best: Boundary, closest: &mut ClosestMiss) -> Boundary {
        let turns = self.turns();
        let mut step = FIRST_TURN;
        while step >= MIN_TURN {
            let mut gained = false;
            for turn in &turns {
                let turned: Vec<f64> = best.direction.iter().zip(turn).map(|(d, t)| d + step * t).collect();
                let length = norm(&turned);
                let direction: Vec<f64> = turned.iter().map(|x| x / length).collect();
                let radius = best.radius.min(self.reach(&direction));
                let Some(tried) = self.meets(&direction, radius, closest) else { continue };
                // u = 0 misses the target, so [0, radius] brackets a boundary; trying a
                // nearer lower end first saves most of the bisection.
                let near = radius * (1.0 - 2.0 * step);
                let missed = if self.meets(&direction, near, closest).is_none() { near } else { 0.0 };
                let found = self.bisect(&direction, missed, radius, tried, closest);
                // Gains within the bisection's tolerance are noise, not progress.
                if found.radius < best.radius - BOUNDARY_TOLERANCE {
                    best = found;
                    gained = true;
                }
            }
            if !gained {
                step *= 0.5;
            }
        }
        best
    }

    /// Unit turns of the direction: along each axis and each pair of axes, both ways.
    fn turns(&self) -> Vec<Vec<f64>> {
        let n = self.variables.len();
        let unit = |weights: &[(usize, f64)]| {
            (0..n).map(|k| weights.iter().filter(|(i, _)| *i == k).map(|(_, w)| w).sum()).collect::<Vec<f64>>()
        };
        let diagonal = std::f64::consts::FRAC_1_SQRT_2;
        let mut turns = Vec::new();
        for i in 0..n {
            turns.extend([unit(&[(i, 1.0)]), unit(&[(i, -1.0)])]);
            for j in i + 1..n {
                for (a, b) in [(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)] {
                    turns.push(unit(&[(i, a * diagonal), (j, b * diagonal)]));
                }
            }
        }
        turns
    }

    fn design_at(&self, u: &[f64], tried: Tried) -> Design {
        let inputs: Vec<DesignedInput> = self
            .variables
            .iter()
            .zip(u)
            .map(|(variable, &ui)| {
                let designed = variable.value(ui);
                DesignedInput {
                    input: variable.input,
                    original: variable.start,
                    designed,
                    relative_change: (designed - variable.start) / variable.scale,
                }
            })
            .collect();
        let relative_change = norm(&inputs.iter().map(|input| input.relative_change).collect::<Vec<_>>());
        Design { geometry: tried.geometry, inputs, relative_change, stability: tried.stability }
    }
}

fn norm(x: &[f64]) -> f64 {
    x.iter().map(|xi| xi * xi).sum::<f64>().sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{geometry, models};

    fn whipple() -> &'static Model {
        models::find(models::DEFAULT_MODEL).unwrap()
    }

    fn met(outcome: Outcome) -> Design {
        match outcome {
            Outcome::Met(design) => design,
            other => panic!("expected a design, got {other:?}"),
        }
    }

    /// The value of `input` between `low` and `high` at which `speed` (of the nominal
    /// geometry with that value) equals `wanted`, by bisection on the speed itself.
    fn value_where(input: DesignInput, speed: fn(&Stability) -> f64, wanted: f64, low: f64, high: f64) -> f64 {
        let nominal = geometry::nominal();
        let speed_at =
            |value| speed(&geometry_stability(whipple(), &nominal.with_input(input.key(), value).unwrap()).unwrap());
        let (mut below, mut above) = if speed_at(low) < wanted { (low, high) } else { (high, low) };
        assert!(speed_at(below) < wanted && wanted < speed_at(above), "the bracket must contain the answer");
        while (above - below).abs() > 1e-12 {
            let middle = 0.5 * (below + above);
            if speed_at(middle) < wanted { below = middle } else { above = middle }
        }
        0.5 * (below + above)
    }

    fn weave(stability: &Stability) -> f64 {
        stability.weave_speed.unwrap()
    }

    fn capsize(stability: &Stability) -> f64 {
        stability.capsize_speed.unwrap()
    }

    /// The designed value of the one varied input, checked to be within the bisection's
    /// tolerance of `expected` (on either side: the design's own bisection stops on the
    /// side that meets the target).
    #[track_caller]
    fn assert_single_input_near(design: &Design, input: DesignInput, expected: f64) {
        let [designed] = design.inputs.as_slice() else { panic!("{:?}", design.inputs) };
        assert_eq!(designed.input, input);
        let tolerance = BOUNDARY_TOLERANCE * designed.original.abs();
        assert!((designed.designed - expected).abs() <= tolerance, "{} vs {expected}", designed.designed);
        assert_eq!(design.geometry.get(input.key()).unwrap(), designed.designed);
        let relative = (designed.designed - designed.original) / designed.original;
        assert!((design.relative_change - relative.abs()).abs() < 1e-15);
    }

    #[test]
    fn a_lower_weave_speed_by_trail_alone_is_the_trail_where_the_weave_speed_is_the_bound() {
        let nominal = geometry::nominal();
        let bound = 3.4;
        assert!(
            weave(&geometry_stability(whipple(), &nominal).unwrap()) > bound,
            "the nominal bicycle must miss the target"
        );
        let target = Target::new(bound, None).unwrap();
        let design = met(design(whipple(), &nominal, &[DesignInput::Trail], &target).unwrap());
        assert_single_input_near(
            &design,
            DesignInput::Trail,
            value_where(DesignInput::Trail, weave, bound, 0.02, 0.0602),
        );
        let weave = design.stability.weave_speed.unwrap();
        assert!(weave <= bound && bound - weave < 1e-5, "weave speed {weave}");
    }

    /// Self-stable from 4.45 m/s to 8.5 m/s: a longer trail raises the capsize speed faster
    /// than the weave speed; a smaller front wheel raises both, and the weave speed passes
    /// 4.45 m/s before the capsize speed reaches 8.5 m/s; the head tube angle and the
    /// wheelbase cannot raise the capsize speed that far.
    #[test]
    fn a_target_that_only_a_trail_change_meets() {
        let nominal = geometry::nominal();
        let target = Target::new(4.45, Some(8.5)).unwrap();
        let found = met(design(whipple(), &nominal, &[DesignInput::Trail], &target).unwrap());
        assert_single_input_near(
            &found,
            DesignInput::Trail,
            value_where(DesignInput::Trail, capsize, 8.5, 0.0602, 0.15),
        );
        assert!(found.stability.weave_speed.unwrap() <= 4.45);

        let wheel = DesignInput::FrontWheelDiameter;
        let largest_for_capsize = value_where(wheel, capsize, 8.5, 0.3, 0.6985);
        let smallest_for_weave = value_where(wheel, weave, 4.45, 0.3, 0.6985);
        assert!(largest_for_capsize < smallest_for_weave, "no front wheel meets both");
        for input in [DesignInput::HeadTubeAngle, wheel, DesignInput::Wheelbase] {
            let outcome = design(whipple(), &nominal, &[input], &target).unwrap();
            assert!(matches!(outcome, Outcome::NoDesignWithinBounds { .. }), "{input}: {outcome:?}");
        }
    }

    #[test]
    fn a_geometry_that_meets_the_target_is_left_as_it_is() {
        let outcome = design(whipple(), &geometry::nominal(), &DesignInput::ALL, &Target::new(4.0, Some(5.0)).unwrap());
        assert!(matches!(outcome, Ok(Outcome::AlreadyMet { .. })), "{outcome:?}");
    }

    #[test]
    fn an_impossible_target_has_no_design_within_bounds() {
        // A weave speed of 1 m/s is out of reach of any geometry in the box; a capsize speed
        // of 19 m/s with self-stability from 3 m/s too.
        for target in [Target::new(1.0, None).unwrap(), Target::new(3.0, Some(19.0)).unwrap()] {
            let outcome = design(whipple(), &geometry::nominal(), &DesignInput::ALL, &target).unwrap();
            let Outcome::NoDesignWithinBounds { closest: Some(closest), shortfall: Some(shortfall) } = outcome else {
                panic!("{outcome:?}")
            };
            assert!(shortfall > 0.0);
            assert_eq!(target.shortfall(&closest.stability), Some(shortfall));
        }
    }

    /// With two inputs, the design is the point of the target's boundary nearest the start:
    /// along no other direction in their plane is the boundary nearer (each found by
    /// bisection along the ray).
    #[test]
    fn two_inputs_give_the_nearest_point_of_the_boundary() {
        let nominal = geometry::nominal();
        let target = Target::new(3.4, None).unwrap();
        let inputs = [DesignInput::Trail, DesignInput::HeadTubeAngle];
        let design = met(design(whipple(), &nominal, &inputs, &target).unwrap());
        assert!(target.is_met_by(&design.stability));
        let problem = Problem::new(whipple(), &nominal, &inputs, target).unwrap();
        let mut closest = ClosestMiss::default();
        for k in 0..72 {
            let angle = std::f64::consts::TAU * k as f64 / 72.0;
            let direction = [angle.cos(), angle.sin()];
            let reach = problem.reach(&direction);
            let Some(tried) = problem.meets(&direction, reach, &mut closest) else { continue };
            let boundary = problem.bisect(&direction, 0.0, reach, tried, &mut closest);
            assert!(
                boundary.radius >= design.relative_change - 1e-6,
                "at {angle} rad the boundary is at {} < {}",
                boundary.radius,
                design.relative_change
            );
        }
    }

    #[test]
    fn four_inputs_change_less_than_any_one() {
        let nominal = geometry::nominal();
        let target = Target::new(3.3, Some(5.0)).unwrap();
        let all = met(design(whipple(), &nominal, &DesignInput::ALL, &target).unwrap());
        assert!(target.is_met_by(&all.stability), "{:?}", all.stability);
        for input in DesignInput::ALL {
            if let Outcome::Met(single) = design(whipple(), &nominal, &[input], &target).unwrap() {
                assert!(all.relative_change <= single.relative_change, "{input}");
            }
        }
    }

    #[test]
    fn bad_problems_are_refused_with_reasons() {
        let nominal = geometry::nominal();
        let target = Target::new(3.0, None).unwrap();
        let error =
            |inputs: &[DesignInput], geometry: &Geometry| design(whipple(), geometry, inputs, &target).unwrap_err();
        assert_eq!(error(&[], &nominal), DesignError::NoInputs);
        assert_eq!(
            error(&[DesignInput::Trail, DesignInput::Trail], &nominal),
            DesignError::RepeatedInput(DesignInput::Trail)
        );
        let long_trail = nominal.with_input("trail", 0.2).unwrap();
        let outside = error(&[DesignInput::Trail], &long_trail);
        assert_eq!(
            outside.to_string(),
            "the given frame.trail = 0.2 m is outside the design bounds 0–0.15 m; start from a geometry within them"
        );
        let unbuildable = nominal.with_input("wheelbase", 1.5).unwrap();
        assert!(error(&[DesignInput::Trail], &unbuildable).to_string().contains("the arms cannot reach"));

        for (weave, capsize) in
            [(0.0, None), (f64::NAN, None), (3.0, Some(2.0)), (3.0, Some(20.0)), (3.0, Some(f64::INFINITY))]
        {
            assert!(matches!(Target::new(weave, capsize), Err(DesignError::TargetSpeed { .. })), "{weave} {capsize:?}");
        }
        assert_eq!(DesignInput::from_key("frame.head_tube_angle_deg"), Some(DesignInput::HeadTubeAngle));
        assert_eq!(DesignInput::from_key("rider.trail"), None);
    }
}
